#include "adapt/solution_transfer.hpp"

#include <map>
#include <vector>

#include "core/nodes/neighbour_search.hpp"

namespace meshfree {

SparseMatrix transfer_matrix(const NodeSet& from, const NodeSet& to, int degree) {
  const NeighbourSearch search(from);
  std::vector<Index> same(static_cast<std::size_t>(to.size()), -1), fresh;
  for (Index i = 0; i < to.size(); ++i) {
    const std::vector<Index> nn = search.nearest(to.point_data(i), 1);
    if (!nn.empty() && (from.point(nn[0]) - to.point(i)).norm() <= 1e-12 * to.spacing(i))
      same[i] = nn[0];
    else
      fresh.push_back(i);
  }
  SparseMatrix interpolation;
  if (!fresh.empty()) {
    Eigen::MatrixXd pts(to.dim(), static_cast<Eigen::Index>(fresh.size()));
    for (std::size_t k = 0; k < fresh.size(); ++k)
      pts.col(static_cast<Eigen::Index>(k)) = to.point(fresh[k]);
    interpolation = rbf_interpolation_matrix(from, pts, degree);
  }
  SparseMatrix t(to.size(), from.size());
  t.reserve(static_cast<Eigen::Index>(to.size() - static_cast<Index>(fresh.size())) +
            interpolation.nonZeros());
  std::size_t k = 0;  // the next fresh row
  for (Index i = 0; i < to.size(); ++i) {
    t.startVec(i);
    if (same[i] >= 0) {
      t.insertBack(i, same[i]) = 1.0;
    } else {
      for (SparseMatrix::InnerIterator it(interpolation, static_cast<Eigen::Index>(k)); it; ++it)
        t.insertBack(i, it.col()) = it.value();
      ++k;
    }
  }
  t.finalize();
  return t;
}

Eigen::VectorXd transfer_field(const NodeSet& from, const Eigen::Ref<const Eigen::VectorXd>& u,
                               const NodeSet& to, int degree) {
  return transfer_matrix(from, to, degree) * u;
}

}  // namespace meshfree
