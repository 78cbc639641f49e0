#include "core/kernel_engine_base.hpp"

#include "core/errors.hpp"

namespace meshfree {

KernelEngineBase::KernelEngineBase(const GsphParams& params, int dim)
    : params_(params), kernel_(params.kernel), kappa_(params.effective_kappa(dim)) {
  params_.validate();
}

void KernelEngineBase::prepare(const NodeSet& nodes, const Stencils& stencils) {
  h_field_ = smoothing_length_field(nodes, stencils, kernel_, kappa_);
  use_grad_h_ = params_.grad_h == GradHMode::On ||
                (params_.grad_h == GradHMode::Auto && h_field_.variable);
}

const double* KernelEngineBase::grad_h(const NodeSet& nodes, Index i) const {
  if (h_field_.version != nodes.version())
    throw RunError(name() + ": prepare() was not called for this node-set version");
  return use_grad_h_ ? h_field_.grad.col(i).data() : nullptr;
}

}  // namespace meshfree
