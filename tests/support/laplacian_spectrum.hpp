// Test support: the largest real part of the Dirichlet heat operator's eigenvalues (the
// Laplacian's interior-interior block), times dx_min^2, for a method on a node set (SPEC §5).
#pragma once

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "core/engine_registry.hpp"
#include "core/operators.hpp"

namespace meshfree::test {

inline double max_real_eigenvalue(const NodeSet& nodes, const MethodParams& p) {
  auto engine = make_engine(p, nodes.dim());
  const Op ops[] = {Op::Laplacian};
  const Operators D = build_operators(nodes, *engine, ops);
  std::vector<Index> inner;
  for (Index i = 0; i < nodes.size(); ++i)
    if (!nodes.is_boundary(i)) inner.push_back(i);
  const Eigen::MatrixXd full = Eigen::MatrixXd(D[Op::Laplacian]);
  Eigen::MatrixXd a(inner.size(), inner.size());
  for (std::size_t r = 0; r < inner.size(); ++r)
    for (std::size_t c = 0; c < inner.size(); ++c) a(r, c) = full(inner[r], inner[c]);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  return es.eigenvalues().real().maxCoeff() * std::pow(nodes.min_spacing(), 2);
}

}  // namespace meshfree::test
