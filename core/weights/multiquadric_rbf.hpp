// MultiquadricRbf: the paper's local RBF (eqs 4-5, SPEC §4). phi(r) = (r^2 + c^2)^q on the
// nodes within support_factor * dx_i, augmented with a constant polynomial; for each operator
// L the weights solve [Phi 1; 1^T 0][w; mu] = [L phi(|x_i - x_j|); L 1]. Invariant: exact for
// constants (derivative rows sum to zero); accuracy saturates with the paper's q = 1.03, c = dx.
#pragma once

#include "core/weights/weight_engine.hpp"

namespace meshfree {

struct MultiquadricParams {
  double q = 1.03;              // exponent (paper: 1.03, after Liu et al. 2005)
  double c_factor = 1.0;        // shape parameter c = c_factor * dx_i (paper: nodal spacing)
  double support_factor = 3.0;  // stencil radius in units of dx_i (paper: 2 or 3, prefers 3)
  void validate() const;
};

class MultiquadricRbf final : public LocalWeightEngine {
 public:
  explicit MultiquadricRbf(const MultiquadricParams& params);

  std::string name() const override;
  std::string radius_parameter() const override { return "--rbf-support"; }
  double radius_parameter_value() const override { return params_.support_factor; }
  StencilRule stencil_rule(const NodeSet& nodes, Index i) const override;
  void compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
               Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace& ws) const override;

 private:
  MultiquadricParams params_;
};

}  // namespace meshfree
