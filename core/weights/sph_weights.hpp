// SphWeights: standard (uncorrected) SPH estimates, kept as the baseline for the grad-h study
// of paper eq 11: grad f_i = sum_j V_j (f_j - f_i) grad_i W_ij and Brookshaw's Laplacian
// lap f_i = 2 sum_j V_j (f_i - f_j) (x_i - x_j).grad_i W_ij / |x_i - x_j|^2. Invariant: exact
// for nothing in general (not even linears at boundaries); provides first derivatives and the
// Laplacian only.
#pragma once

#include "core/weights/kernel_engine_base.hpp"

namespace meshfree {

class SphWeights final : public KernelEngineBase {
 public:
  using KernelEngineBase::KernelEngineBase;  // kernel, kappa and grad_h of GsphParams are used

  std::string name() const override { return "sph-" + kernel().name(); }
  StencilRule stencil_rule(const NodeSet& nodes, Index i) const override;
  bool provides(Op op) const override;
  void compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
               Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace& ws) const override;
};

}  // namespace meshfree
