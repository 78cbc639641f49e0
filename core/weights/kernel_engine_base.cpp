#include "core/weights/kernel_engine_base.hpp"

#include <algorithm>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/weights/stencils.hpp"

namespace meshfree {

KernelEngineBase::KernelEngineBase(const GsphParams& params, int dim)
    : params_(params), kernel_(params.kernel), kappa_(params.effective_kappa(dim)) {
  params_.validate();
}

StencilRule KernelEngineBase::kernel_stencil_rule(const NodeSet& nodes, Index i, Index min_nodes,
                                                  Index required_nodes) const {
  StencilRule rule{kernel_.support() * nominal_smoothing_length(nodes, i), min_nodes, 0,
                   required_nodes};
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
  set_h_field(nodes, stencils, nullptr);
}

void KernelEngineBase::prepare_after_change(const NodeSet& nodes, const Stencils& stencils,
                                            const History& history) {
  const auto* prev = dynamic_cast<const KernelEngineBase*>(history.engine);
  const Index n = nodes.size();
  if (!prev || prev == this || prev->name() != name() || prev->kappa_ != kappa_ ||
      !prev->h_field_.variable || static_cast<Index>(history.old_of_new.size()) != n ||
      static_cast<Index>(history.stencil_kept.size()) != n) {
    prepare(nodes, stencils);
    return;
  }
  const std::function<const double*(Index, const Eigen::VectorXd&)> kept =
      [&](Index i, const Eigen::VectorXd& h) -> const double* {
    const Index old = history.old_of_new[i];
    if (!history.stencil_kept[i] || old < 0 || old >= prev->h_field_.h.size()) return nullptr;
    for (Index j : stencils.of(i)) {
      const Index oj = history.old_of_new[j];
      if (oj < 0 || prev->h_field_.h[oj] != h[j]) return nullptr;
    }
    return prev->h_field_.grad.col(old).data();
  };
  set_h_field(nodes, stencils, &kept);
}

bool KernelEngineBase::same_h_at(const WeightEngine& previous, Index old, Index i) const {
  const auto* prev = dynamic_cast<const KernelEngineBase*>(&previous);
  if (!prev || prev == this || prev->use_grad_h_ != use_grad_h_ || old < 0 ||
      old >= prev->h_field_.h.size() || prev->h_field_.h[old] != h_field_.h[i])
    return false;
  return !use_grad_h_ || prev->h_field_.grad.col(old) == h_field_.grad.col(i);
}

void KernelEngineBase::set_h_field(
    const NodeSet& nodes, const Stencils& stencils,
    const std::function<const double*(Index, const Eigen::VectorXd&)>* kept) {
  // Per-node h: where the builder widened a node's stencil (too few nodes in its nominal
  // support, or a local system that needed more), h follows the stencil.
  Eigen::VectorXd h(nodes.size());
  for (Index i = 0; i < nodes.size(); ++i)
    h[i] = stencil_smoothing_length(nodes, i, stencils.of(i));
  try {
    h_field_ = smoothing_length_field(nodes, stencils, kernel_, h, kept);
  } catch (const StencilError& e) {
    std::ostringstream msg;
    msg << "invalid parameter --kappa = " << kappa_ << ": " << name()
        << " cannot build the gradient of h at node " << e.node << " (" << e.what
        << "); a larger --kappa helps when the stencil is too small";
    throw InputError(msg.str());
  }
  use_grad_h_ =
      params_.grad_h == GradHMode::On || (params_.grad_h == GradHMode::Auto && h_field_.variable);
}

const double* KernelEngineBase::grad_h(const NodeSet& nodes, Index i) const {
  if (h_field_.version != nodes.version())
    throw RunError(name() + ": prepare() was not called for this node-set version");
  return use_grad_h_ ? h_field_.grad.col(i).data() : nullptr;
}

}  // namespace meshfree
