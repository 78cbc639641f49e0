#include "problems/common/split_domain.hpp"

#include <algorithm>
#include <cmath>

namespace meshfree {

void SplitDomain::split(WeightEngine& engine, const WeightEngine* also, std::span<const Op> ops,
                        bool (*is_wall)(const BoundaryTag&)) {
  const WeightEngine* engines[] = {&engine, also};
  block_ = make_distributed_block(group_, nodes_,
                                  std::span<const WeightEngine* const>(engines, also ? 2 : 1));
  const NodeSet& rows = row_nodes();
  for (Index i = 0; i < block_.owned_count(); ++i)
    if (is_wall(rows.tag(i))) walls_.push_back(i);
  if (!block_.split) {
    ops_ = build_operators(nodes_, engine, ops);
    return;
  }
  const std::vector<SparseMatrix> m = owned_row_operators(block_, nodes_, engine, ops);
  Operators::Matrices mats;
  for (std::size_t k = 0; k < m.size(); ++k)
    mats[op_index(ops[k])] = std::make_shared<const SparseMatrix>(m[k]);
  ops_ = Operators(block_.local, mats);
  ghosted_ = std::make_unique<GhostedFields>(group_, block_, 1);
}

double SplitDomain::max_divergence(const Fields& v) const {
  const Eigen::VectorXd div = apply(Op::Dx, v.col(0)) + apply(Op::Dy, v.col(1));
  std::vector<char> wall(static_cast<std::size_t>(div.size()), 0);
  for (Index i : walls_) wall[i] = 1;
  double m = 0.0;
  for (Index i = 0; i < div.size(); ++i)
    if (!wall[i]) m = std::max(m, std::abs(div[i]));
  return group_.max(m);
}

Eigen::VectorXd SplitDomain::apply(Op op, const Eigen::VectorXd& owned) const {
  return block_.split ? ghosted_->product(ops_[op], owned) : Eigen::VectorXd(ops_[op] * owned);
}

}  // namespace meshfree
