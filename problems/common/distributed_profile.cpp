#include "problems/common/distributed_profile.hpp"

#include <algorithm>
#include <cmath>

namespace meshfree {

DistributedProfile::DistributedProfile(const LineProfile& line, const ProcessGroup& group,
                                       const DistributedBlock& block)
    : line_(line), compact_(line), group_(group) {
  // The node-set indices the profile reads, ascending (so that a remapped interpolation row
  // sums its terms in the same order as the original).
  std::vector<Index> read(line.lo.begin(), line.lo.end());
  read.insert(read.end(), line.hi.begin(), line.hi.end());
  const auto& m = line.interpolation;
  read.insert(read.end(), m.innerIndexPtr(), m.innerIndexPtr() + m.nonZeros());
  std::sort(read.begin(), read.end());
  read.erase(std::unique(read.begin(), read.end()), read.end());
  auto position = [&](Index i) {
    return static_cast<Index>(std::lower_bound(read.begin(), read.end(), i) - read.begin());
  };
  for (Index& i : compact_.lo) i = position(i);
  for (Index& i : compact_.hi) i = position(i);
  if (m.nonZeros() > 0) {
    Eigen::SparseMatrix<double, Eigen::RowMajor> c = m;
    c.makeCompressed();
    for (int k = 0; k < c.nonZeros(); ++k)
      c.innerIndexPtr()[k] = static_cast<int>(position(c.innerIndexPtr()[k]));
    compact_.interpolation = Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>>(
        m.rows(), static_cast<Index>(read.size()), c.nonZeros(), c.outerIndexPtr(),
        c.innerIndexPtr(), c.valuePtr());
  }
  // The owned rows among them (block.owned is in new-index order, not sorted by node).
  for (Index r = 0; r < block.owned_count(); ++r) {
    const Index i = block.owned[r];
    const auto it = std::lower_bound(read.begin(), read.end(), i);
    if (it != read.end() && *it == i) mine_.emplace_back(static_cast<Index>(it - read.begin()), r);
  }
  values_ = Eigen::VectorXd::Zero(static_cast<Index>(read.size()));
}

std::vector<double> DistributedProfile::sample(
    const Eigen::Ref<const Eigen::VectorXd>& owned) const {
  values_.setZero();
  for (const auto& [k, r] : mine_) values_[k] = owned[r];
  if (group_.size > 1 && values_.size() > 0)
    MPI_Allreduce(MPI_IN_PLACE, values_.data(), static_cast<int>(values_.size()), MPI_DOUBLE,
                  MPI_SUM, group_.comm);
  return compact_.sample(values_);
}

ErrorNorms error_norms(const ProcessGroup& group, const NodeSet& owned_nodes,
                       const Eigen::Ref<const Eigen::VectorXd>& approx,
                       const Eigen::Ref<const Eigen::VectorXd>& exact) {
  if (group.size == 1) return error_norms(owned_nodes, approx, exact);
  const Index n = approx.size();
  double max[3] = {0, 0, 0};  // all, interior, boundary
  double sums[7] = {
      0, 0, 0, 0,
      0, 0, 0};  // squares all / interior / boundary, l1, counts all / interior / boundary
  for (Index i = 0; i < n; ++i) {
    const double d = std::abs(approx[i] - exact[i]);
    const int part = owned_nodes.is_boundary(i) ? 2 : 1;
    max[0] = std::max(max[0], d);
    max[part] = std::max(max[part], d);
    sums[0] += d * d;
    sums[part] += d * d;
    sums[3] += d;
    sums[4] += 1.0;
    sums[3 + part + 1] += 1.0;
  }
  MPI_Allreduce(MPI_IN_PLACE, max, 3, MPI_DOUBLE, MPI_MAX, group.comm);
  MPI_Allreduce(MPI_IN_PLACE, sums, 7, MPI_DOUBLE, MPI_SUM, group.comm);
  ErrorNorms e;
  e.max_all = max[0];
  e.max_interior = max[1];
  e.max_boundary = max[2];
  if (sums[4] > 0) {
    e.rms_all = std::sqrt(sums[0] / sums[4]);
    e.mean_abs_all = sums[3] / sums[4];
  }
  if (sums[5] > 0) e.rms_interior = std::sqrt(sums[1] / sums[5]);
  if (sums[6] > 0) e.rms_boundary = std::sqrt(sums[2] / sums[6]);
  return e;
}

}  // namespace meshfree
