#include "core/weights/multiquadric_rbf.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/weights/scaled_rbf_rows.hpp"

namespace meshfree {

void MultiquadricParams::validate() const {
  require_param(q > 0.0 && q < 10.0 && std::abs(q - std::round(q)) > 1e-12, "--rbf-q", q,
                "in (0, 10) and not an integer (an integer q makes phi a polynomial)");
  require_param(c_factor > 0.0 && c_factor <= 100.0, "--rbf-c", c_factor,
                "in (0, 100] (units of dx)");
  require_param(support_factor > 0.0 && support_factor <= 10.0, "--rbf-support", support_factor,
                "in (0, 10] (units of dx)");
}

MultiquadricRbf::MultiquadricRbf(const MultiquadricParams& params) : params_(params) {
  params_.validate();
}

std::string MultiquadricRbf::name() const {
  std::ostringstream s;
  s << "rbf-" << params_.support_factor << "dx";
  return s.str();
}

StencilRule MultiquadricRbf::stencil_rule(const NodeSet& nodes, Index i) const {
  return {params_.support_factor * nodes.spacing(i), 0, 0, 2};
}

void MultiquadricRbf::compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
                              Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace& ws) const {
  const int d = nodes.dim();
  const Eigen::Index n = static_cast<Eigen::Index>(stencil.size());
  // Work in coordinates scaled by s = dx_i: phi scales by s^(2q), a k-th derivative by s^-k.
  const double s = nodes.spacing(i);
  const double c2 = params_.c_factor * params_.c_factor;  // (c / s)^2
  const double q = params_.q;
  // Scaled offsets x_j - x_i, one column per stencil node.
  Eigen::Block<Eigen::MatrixXd> y = LocalWorkspace::block(ws.coords, d, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (int k = 0; k < d; ++k) y(k, j) = (nodes.coord(stencil[j], k) - nodes.coord(i, k)) / s;

  Eigen::Block<Eigen::MatrixXd> M = LocalWorkspace::block(ws.system, n + 1, n + 1);
  // Squared distances, then phi = exp(q log(r^2 + c^2)) vectorised over each column.
  for (Eigen::Index b = 0; b < n; ++b) {
    for (Eigen::Index a = 0; a < n; ++a) {
      double r2 = 0.0;
      for (int k = 0; k < d; ++k) r2 += (y(k, a) - y(k, b)) * (y(k, a) - y(k, b));
      M(a, b) = r2 + c2;
    }
    M.col(b).head(n) = (q * M.col(b).head(n).array().log()).exp().matrix();
    M(n, b) = M(b, n) = 1.0;
  }
  M(n, n) = 0.0;
  const auto pairs = second_derivative_pairs(d);
  Eigen::Block<Eigen::MatrixXd> rhs = LocalWorkspace::block(ws.rhs, n + 1, kOpCount);
  rhs.setZero();  // L 1 = 0 in the last row
  for (Eigen::Index j = 0; j < n; ++j) {
    // z = x_i - x_j = -y_j
    double r2 = 0.0;
    for (int k = 0; k < d; ++k) r2 += y(k, j) * y(k, j);
    const double t = r2 + c2;
    const double tq1 = std::exp((q - 1.0) * std::log(t));
    const double p1 = 2.0 * q * tq1;                  // 2q t^(q-1)
    const double p2 = 4.0 * q * (q - 1.0) * tq1 / t;  // 4q(q-1) t^(q-2)
    for (int a = 0; a < d; ++a) rhs(j, op_index(first_derivative(a))) = -p1 * y(a, j);
    for (const auto& p : pairs)
      rhs(j, op_index(second_derivative(p[0], p[1]))) =
          (p[0] == p[1] ? p1 : 0.0) + p2 * y(p[0], j) * y(p[1], j);
    rhs(j, op_index(Op::Laplacian)) = d * p1 + p2 * r2;
  }
  Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>> lu(M);  // in place, no allocation
  const double rc = lu.rcond();
  if (!(rc > 1e-16)) {
    std::ostringstream msg;
    msg << "multiquadric local system singular (rcond " << rc << ", " << n << " nodes)";
    throw StencilError{i, msg.str()};
  }
  Eigen::Block<Eigen::MatrixXd> w = LocalWorkspace::block(ws.solution, n + 1, kOpCount);
  w = lu.solve(rhs);
  store_scaled_rbf_rows(w, n, d, s, i, stencil, out);
}

}  // namespace meshfree
