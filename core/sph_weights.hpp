// SphWeights: standard (uncorrected) SPH estimates, kept as the baseline for the grad-h study
// of paper eq 11: grad f_i = sum_j V_j (f_j - f_i) grad_i W_ij and Brookshaw's Laplacian
// lap f_i = 2 sum_j V_j (f_i - f_j) (x_i - x_j).grad_i W_ij / |x_i - x_j|^2. Invariant: exact
// for nothing in general (not even linears at boundaries); provides first derivatives and the
// Laplacian only.
#pragma once

#include "core/gsph_weights.hpp"

namespace meshfree {

class SphWeights final : public WeightEngine {
 public:
  SphWeights(const GsphParams& params, int dim);  // kernel, kappa and grad_h are used

  std::string name() const override { return "sph-" + kernel_.name(); }
  std::string radius_parameter() const override { return "--kappa"; }
  double radius_parameter_value() const override { return kappa_; }
  StencilRule stencil_rule(const NodeSet& nodes, Index i) const override;
  bool provides(Op op) const override;
  void prepare(const NodeSet& nodes, const Stencils& stencils) override;
  void compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
               Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace& ws) const override;

 private:
  GsphParams params_;
  Kernel kernel_;
  double kappa_;
  SmoothingLengthField h_field_;
  bool use_grad_h_ = false;
};

}  // namespace meshfree
