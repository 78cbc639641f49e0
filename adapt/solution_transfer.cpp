#include "adapt/solution_transfer.hpp"

#include <map>
#include <vector>

#include "core/neighbour_search.hpp"

namespace meshfree {

Eigen::VectorXd transfer_field(const NodeSet& from, const Eigen::Ref<const Eigen::VectorXd>& u,
                               const NodeSet& to, int degree) {
  const NeighbourSearch search(from);
  Eigen::VectorXd out(to.size());
  std::vector<Index> fresh;
  for (Index i = 0; i < to.size(); ++i) {
    const std::vector<Index> nn = search.nearest(to.point_data(i), 1);
    if (!nn.empty() && (from.point(nn[0]) - to.point(i)).norm() <= 1e-12 * to.spacing(i))
      out[i] = u[nn[0]];
    else
      fresh.push_back(i);
  }
  if (fresh.empty()) return out;
  Eigen::MatrixXd pts(to.dim(), static_cast<Eigen::Index>(fresh.size()));
  for (std::size_t k = 0; k < fresh.size(); ++k) pts.col(static_cast<Eigen::Index>(k)) = to.point(fresh[k]);
  const Eigen::VectorXd v = rbf_interpolation_matrix(from, pts, degree) * u;
  for (std::size_t k = 0; k < fresh.size(); ++k) out[fresh[k]] = v[static_cast<Eigen::Index>(k)];
  return out;
}

}  // namespace meshfree
