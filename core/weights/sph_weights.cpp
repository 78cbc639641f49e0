#include "core/weights/sph_weights.hpp"

#include <cmath>

#include "core/common/errors.hpp"

namespace meshfree {

StencilRule SphWeights::stencil_rule(const NodeSet& nodes, Index i) const {
  return kernel_stencil_rule(nodes, i, 0, 2);
}

bool SphWeights::provides(Op op) const {
  return op == Op::Dx || op == Op::Dy || op == Op::Dz || op == Op::Laplacian || op == Op::Value;
}

void SphWeights::compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
                         Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace&) const {
  const int d = nodes.dim();
  const double h = smoothing_length(nodes, i);
  const double* gh = grad_h(nodes, i);
  double r[3], g[3];
  Eigen::Index self = -1;
  for (std::size_t k = 0; k < stencil.size(); ++k) {
    const Index j = stencil[k];
    if (j == i) {
      self = static_cast<Eigen::Index>(k);
      continue;
    }
    double rho2 = 0.0;
    for (int a = 0; a < d; ++a) {
      r[a] = nodes.coord(j, a) - nodes.coord(i, a);
      rho2 += r[a] * r[a];
    }
    const double rho = std::sqrt(rho2);
    const double vj = nodes.volume(j);
    kernel_gradient(kernel(), d, r, h, gh, g);
    for (int a = 0; a < d; ++a) out(op_index(first_derivative(a)), k) = vj * g[a];
    // (x_i - x_j).grad_i W / rho^2 = W'(rho)/rho (the radial part only, as in Brookshaw).
    out(op_index(Op::Laplacian), k) = -2.0 * vj * kernel().dw_dr(rho, h, d) / rho;
  }
  if (self >= 0) out.col(self) = -out.rowwise().sum();
  // Standard SPH interpolation (not normalised): f_i = sum_j f_j W_ij V_j.
  for (std::size_t k = 0; k < stencil.size(); ++k) {
    double rho2 = 0.0;
    for (int a = 0; a < d; ++a) rho2 += std::pow(nodes.coord(stencil[k], a) - nodes.coord(i, a), 2);
    out(op_index(Op::Value), static_cast<Eigen::Index>(k)) =
        kernel().w(std::sqrt(rho2), h, d) * nodes.volume(stencil[k]);
  }
}

}  // namespace meshfree
