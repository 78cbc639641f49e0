// Test support: the largest real part of the Dirichlet heat operator's eigenvalues (the
// Laplacian's interior-interior block), times dx_min^2, for a method on a node set (SPEC §5);
// and the same for the advection operator -(a . grad) with Dirichlet walls, times dx_min. The
// eigenvalues are LAPACK's (dgeev): for the 1,000-2,000 rows of these blocks it takes a tenth of
// Eigen's EigenSolver's time (1.2 s against 12.7 s on 1654 rows).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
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

extern "C" void dgeev_(const char* jobvl, const char* jobvr, const int* n, double* a,
                       const int* lda, double* wr, double* wi, double* vl, const int* ldvl,
                       double* vr, const int* ldvr, double* work, const int* lwork, int* info);

// The largest real part of the eigenvalues of the square matrix a.
inline double max_real_part(Eigen::MatrixXd a) {
  const int n = static_cast<int>(a.rows()), one = 1;
  if (n == 0 || a.cols() != a.rows()) throw std::invalid_argument("max_real_part: not square");
  std::vector<double> wr(n), wi(n);
  int lwork = -1, info = 0;
  double size = 0.0;
  dgeev_("N", "N", &n, a.data(), &n, wr.data(), wi.data(), nullptr, &one, nullptr, &one, &size,
         &lwork, &info);
  lwork = static_cast<int>(size);
  std::vector<double> work(static_cast<std::size_t>(lwork));
  dgeev_("N", "N", &n, a.data(), &n, wr.data(), wi.data(), nullptr, &one, nullptr, &one,
         work.data(), &lwork, &info);
  if (info != 0) throw std::runtime_error("dgeev failed: info " + std::to_string(info));
  return *std::max_element(wr.begin(), wr.end());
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
