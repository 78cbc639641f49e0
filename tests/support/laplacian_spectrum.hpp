// Test support: the largest real part of the Dirichlet heat operator's eigenvalues (the
// Laplacian's interior-interior block), times dx_min^2, for a method on a node set (SPEC §5);
// and the same for the advection operator -(a . grad) with Dirichlet walls, times dx_min.
#pragma once

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "core/operators/operators.hpp"
#include "core/weights/engine_registry.hpp"

namespace meshfree::test {

// The interior-interior block of a dense copy of op.
inline Eigen::MatrixXd interior_block(const NodeSet& nodes, const Eigen::MatrixXd& op) {
  std::vector<Index> inner;
  for (Index i = 0; i < nodes.size(); ++i)
    if (!nodes.is_boundary(i)) inner.push_back(i);
  Eigen::MatrixXd a(inner.size(), inner.size());
  for (std::size_t r = 0; r < inner.size(); ++r)
    for (std::size_t c = 0; c < inner.size(); ++c) a(r, c) = op(inner[r], inner[c]);
  return a;
}

inline double max_real_part(const Eigen::MatrixXd& a) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  return es.eigenvalues().real().maxCoeff();
}

inline double max_real_eigenvalue(const NodeSet& nodes, const MethodParams& p) {
  auto engine = make_engine(p, nodes.dim());
  const Op ops[] = {Op::Laplacian};
  const Operators D = build_operators(nodes, *engine, ops);
  return max_real_part(interior_block(nodes, Eigen::MatrixXd(D[Op::Laplacian]))) *
         std::pow(nodes.min_spacing(), 2);
}

// 2D: the advection operator -(a_x d/dx + a_y d/dy).
inline double max_real_advection_eigenvalue(const NodeSet& nodes, const MethodParams& p, double ax,
                                            double ay) {
  auto engine = make_engine(p, nodes.dim());
  const Op ops[] = {Op::Dx, Op::Dy};
  const Operators D = build_operators(nodes, *engine, ops);
  const Eigen::MatrixXd adv = -(ax * Eigen::MatrixXd(D[Op::Dx]) + ay * Eigen::MatrixXd(D[Op::Dy]));
  return max_real_part(interior_block(nodes, adv)) * nodes.min_spacing();
}

}  // namespace meshfree::test
