#include "core/weights/rbf_fd_weights.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/weights/scaled_rbf_rows.hpp"

namespace meshfree {

void RbfFdParams::validate() const {
  require_param(phs_power >= 1 && phs_power <= 9 && phs_power % 2 == 1, "--rbf-fd-power", phs_power,
                "an odd integer in [1, 9]");
  require_param(poly_degree >= std::max(1, (phs_power - 1) / 2) && poly_degree <= 6,
                "--rbf-fd-degree", poly_degree, "an integer in [max(1, (k-1)/2), 6]");
  require_param(support_factor > 0.0 && support_factor <= 10.0, "--rbf-fd-support", support_factor,
                "in (0, 10] (units of dx)");
  require_param(min_size_factor >= 1.0 && min_size_factor <= 5.0, "--rbf-fd-min-size",
                min_size_factor, "in [1, 5] (multiples of the monomial count)");
  require_param(max_size_factor >= min_size_factor && max_size_factor <= 50.0, "--rbf-fd-max-size",
                max_size_factor, "in [--rbf-fd-min-size, 50] (multiples of the monomial count)");
}

std::vector<std::array<int, 3>> monomial_exponents(int dim, int degree) {
  std::vector<std::array<int, 3>> out;
  for (int total = 0; total <= degree; ++total)
    for (int a = total; a >= 0; --a)
      for (int b = (dim >= 2 ? total - a : 0); b >= 0; --b) {
        const int c = total - a - b;
        if ((dim < 2 && b != 0) || (dim < 3 && c != 0)) continue;
        out.push_back({a, b, c});
      }
  return out;
}

RbfFdWeights::RbfFdWeights(const RbfFdParams& params) : params_(params) { params_.validate(); }

StencilRule RbfFdWeights::stencil_rule(const NodeSet& nodes, Index i) const {
  const Index np = static_cast<Index>(monomial_exponents(nodes.dim(), params_.poly_degree).size());
  return {params_.support_factor * nodes.spacing(i),
          static_cast<Index>(std::ceil(params_.min_size_factor * np)),
          static_cast<Index>(std::ceil(params_.max_size_factor * np)), np + 1};
}

namespace {

double int_pow(double x, int k) {
  double r = 1.0;
  for (int e = 0; e < k; ++e) r *= x;
  return r;
}

}  // namespace

bool RbfFdWeights::stencil_acceptable(const NodeSet& nodes, Index i,
                                      std::span<const Index> stencil) const {
  const int d = nodes.dim();
  const auto mono = monomial_exponents(d, params_.poly_degree);
  const Eigen::Index n = static_cast<Eigen::Index>(stencil.size());
  const Eigen::Index np = static_cast<Eigen::Index>(mono.size());
  if (n < np) return false;
  const double s = nodes.spacing(i);
  Eigen::MatrixXd P(n, np);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index l = 0; l < np; ++l) {
      double v = 1.0;
      for (int c = 0; c < d; ++c)
        v *= int_pow((nodes.coord(stencil[j], c) - nodes.coord(i, c)) / s, mono[l][c]);
      P(j, l) = v;
    }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(P);
  qr.setThreshold(1e-12);
  return qr.rank() == np;
}

void RbfFdWeights::compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
                           Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace& ws) const {
  const int d = nodes.dim();
  const int k = params_.phs_power;
  const auto mono = monomial_exponents(d, params_.poly_degree);
  const Eigen::Index n = static_cast<Eigen::Index>(stencil.size());
  const Eigen::Index np = static_cast<Eigen::Index>(mono.size());
  const double s = nodes.spacing(i);  // coordinates centred at x_i and scaled by dx_i
  Eigen::Block<Eigen::MatrixXd> y = LocalWorkspace::block(ws.coords, d, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (int a = 0; a < d; ++a) y(a, j) = (nodes.coord(stencil[j], a) - nodes.coord(i, a)) / s;

  Eigen::Block<Eigen::MatrixXd> M = LocalWorkspace::block(ws.system, n + np, n + np);
  M.bottomRightCorner(np, np).setZero();
  for (Eigen::Index b = 0; b < n; ++b) {
    M(b, b) = 0.0;
    for (Eigen::Index a = b + 1; a < n; ++a) {
      double r2 = 0.0;
      for (int c = 0; c < d; ++c) r2 += (y(c, a) - y(c, b)) * (y(c, a) - y(c, b));
      M(a, b) = M(b, a) = int_pow(std::sqrt(r2), k);
    }
    for (Eigen::Index l = 0; l < np; ++l) {
      double v = 1.0;
      for (int c = 0; c < d; ++c) v *= int_pow(y(c, b), mono[l][c]);
      M(b, n + l) = M(n + l, b) = v;
    }
  }
  // Right-hand sides: L applied to r^k(|x - x_j|) at x = x_i (z = x_i - x_j = -y_j), and to
  // the monomials at the origin (only the monomial matching the derivative survives).
  const auto pairs = second_derivative_pairs(d);
  Eigen::Block<Eigen::MatrixXd> rhs = LocalWorkspace::block(ws.rhs, n + np, kOpCount);
  rhs.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double r = y.col(j).norm();
    if (r == 0.0) continue;  // all first and second derivatives of r^k vanish at r = 0 (k >= 3)
    const double rk2 = k >= 2 ? int_pow(r, k - 2) : 1.0 / r;
    const double rk4 = rk2 / (r * r);
    for (int a = 0; a < d; ++a) rhs(j, op_index(first_derivative(a))) = -k * rk2 * y(a, j);
    for (const auto& p : pairs)
      rhs(j, op_index(second_derivative(p[0], p[1]))) =
          k * ((p[0] == p[1] ? rk2 : 0.0) + (k - 2) * rk4 * y(p[0], j) * y(p[1], j));
    rhs(j, op_index(Op::Laplacian)) = k * (d + k - 2) * rk2;
  }
  for (Eigen::Index l = 0; l < np; ++l) {
    const auto& e = mono[l];
    const int deg = e[0] + e[1] + e[2];
    if (deg == 1)
      for (int a = 0; a < d; ++a)
        if (e[a] == 1) rhs(n + l, op_index(first_derivative(a))) = 1.0;
    if (deg == 2) {
      for (const auto& p : pairs) {
        std::array<int, 3> want{0, 0, 0};
        ++want[p[0]];
        ++want[p[1]];
        if (want == e)
          rhs(n + l, op_index(second_derivative(p[0], p[1]))) = p[0] == p[1] ? 2.0 : 1.0;
      }
      for (int a = 0; a < d; ++a)
        if (e[a] == 2) rhs(n + l, op_index(Op::Laplacian)) = 2.0;
    }
  }
  Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>> lu(M);  // in place, no allocation
  const double rc = lu.rcond();
  if (!(rc > 1e-15)) {
    std::ostringstream msg;
    msg << "RBF-FD local system singular (rcond " << rc << ", " << n << " nodes, " << np
        << " monomials): the stencil is not unisolvent";
    throw StencilError{i, msg.str()};
  }
  Eigen::Block<Eigen::MatrixXd> w = LocalWorkspace::block(ws.solution, n + np, kOpCount);
  w = lu.solve(rhs);
  store_scaled_rbf_rows(w, n, d, s, i, stencil, out);
}

}  // namespace meshfree
