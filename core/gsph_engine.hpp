// GsphWeights: generalised SPH of Chen & Beraun (2000), paper eqs (1)-(3) and SPEC §3. Kernel
// derivatives act as weighting functions on the Taylor series about node i; the joint form
// solves gradient and Hessian together (exact for quadratics on any stencil, the default), the
// sequential form is the paper's (gradient first, eq 2, then Hessian, eq 3).
#pragma once

#include "core/kernel_engine_base.hpp"

namespace meshfree {

class GsphWeights final : public KernelEngineBase {
 public:
  using KernelEngineBase::KernelEngineBase;

  std::string name() const override;
  StencilRule stencil_rule(const NodeSet& nodes, Index i) const override;
  bool provides(Op) const override { return true; }
  void compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
               Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace& ws) const override;
};

}  // namespace meshfree
