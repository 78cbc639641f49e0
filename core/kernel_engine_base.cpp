#include "core/kernel_engine_base.hpp"

#include <algorithm>
#include <sstream>

#include "core/errors.hpp"
#include "core/stencils.hpp"

namespace meshfree {

KernelEngineBase::KernelEngineBase(const GsphParams& params, int dim)
    : params_(params), kernel_(params.kernel), kappa_(params.effective_kappa(dim)) {
  params_.validate();
}

StencilRule KernelEngineBase::kernel_stencil_rule(const NodeSet& nodes, Index i, Index min_nodes,
                                                  Index required_nodes) const {
  StencilRule rule{kernel_.support() * nominal_smoothing_length(nodes, i), min_nodes, 0, required_nodes};
  rule.widen = kWiden;
  return rule;
}

double KernelEngineBase::smoothing_length(const NodeSet& nodes, Index i) const {
  if (h_field_.version != nodes.version())
    throw RunError(name() + ": prepare() was not called for this node-set version");
  return h_field_.h[i];
}

double KernelEngineBase::stencil_smoothing_length(const NodeSet& nodes, Index i,
                                                  std::span<const Index> stencil) const {
  const double h0 = nominal_smoothing_length(nodes, i);
  double far = 0.0;
  for (Index j : stencil) far = std::max(far, (nodes.point(j) - nodes.point(i)).norm());
  return far > kernel_.support() * h0 * (1.0 + 1e-9) ? far * (1.0 + 1e-6) / kernel_.support() : h0;
}

void KernelEngineBase::prepare(const NodeSet& nodes, const Stencils& stencils) {
  // Per-node h: where the builder widened a node's stencil (too few nodes in its nominal
  // support, or a local system that needed more), h follows the stencil.
  Eigen::VectorXd h(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i) h[i] = stencil_smoothing_length(nodes, i, stencils.of(i));
  try {
    h_field_ = smoothing_length_field(nodes, stencils, kernel_, h);
  } catch (const StencilError& e) {
    std::ostringstream msg;
    msg << "invalid parameter --kappa = " << kappa_ << ": " << name() << " cannot build the gradient of h at node "
        << e.node << " (" << e.what << "); a larger --kappa helps when the stencil is too small";
    throw InputError(msg.str());
  }
  use_grad_h_ = params_.grad_h == GradHMode::On ||
                (params_.grad_h == GradHMode::Auto && h_field_.variable);
}

const double* KernelEngineBase::grad_h(const NodeSet& nodes, Index i) const {
  if (h_field_.version != nodes.version())
    throw RunError(name() + ": prepare() was not called for this node-set version");
  return use_grad_h_ ? h_field_.grad.col(i).data() : nullptr;
}

}  // namespace meshfree
