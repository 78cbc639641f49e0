// Test support: how well a method's operators couple pressure to velocity on a 2D node set with
// no-slip walls (its boundary nodes): the second-smallest singular value of the projection's
// pressure matrix (core/flow/pressure_projection's pressure_matrix; the smallest belongs to the
// pinned constant). Near zero, a pressure mode has almost no divergence of its gradient: the
// projection then amplifies it (the march diverges) and the steady system is near-singular (Newton
// fails). Found by subspace inverse iteration on A^T A with A's sparse LU.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/flow/pressure_projection.hpp"
#include "core/operators/operators.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/weights/engine_registry.hpp"

namespace meshfree::test {

inline double pressure_coupling(const NodeSet& nodes, const MethodParams& p) {
  auto engine = make_engine(p, nodes.dim());
  const Op wanted[] = {Op::Dx, Op::Dy};
  const Operators ops = build_operators(nodes, *engine, wanted);
  std::vector<Index> walls;
  for (Index i = 0; i < nodes.size(); ++i)
    if (nodes.is_boundary(i)) walls.push_back(i);
  Eigen::SparseMatrix<double> a =
      pressure_matrix(nodes, ops, walls, pinned_wall(FlowPartition{}, walls));
  a.makeCompressed();
  Eigen::SparseMatrix<double> at = a.transpose();
  at.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a), lut(at);
  const Index n = a.rows();
  constexpr int k = 4, sweeps = 40;  // subspace size, inverse iterations
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, k), y(n, k);
  for (Index i = 0; i < n; ++i) x(i, i % k) = 1.0 + 0.1 * double(i % 7);
  auto apply_inverse = [&]() {  // y = (A^T A)^-1 x, the k columns in one pass
    const Eigen::MatrixXd z = lut.solve(x);
    y = lu.solve(z);
  };
  for (int s = 0; s < sweeps; ++s) {
    apply_inverse();
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(y);
    x = qr.householderQ() * Eigen::MatrixXd::Identity(n, k);
  }
  apply_inverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(x.transpose() * y);
  std::vector<double> sigma;
  for (int c = 0; c < k; ++c) sigma.push_back(1.0 / std::sqrt(ritz.eigenvalues()[c]));
  std::sort(sigma.begin(), sigma.end());
  return sigma[1];
}

}  // namespace meshfree::test
