// KernelEngineBase: what the kernel-based engines (GSPH, standard SPH) share: the kernel, the
// smoothing length h_i = kappa dx_i with its SPEC §3 default (larger at nodes whose support
// holds too few nodes: per-node h), the support radius, and the grad-h pre-pass of
// paper eq 11. Invariant: compute() may use h_field() only for the node-set
// version prepare() saw.
#pragma once

#include "core/weights/gsph_weights.hpp"

#include <functional>
#include <span>

namespace meshfree {

class KernelEngineBase : public WeightEngine {
 public:
  KernelEngineBase(const GsphParams& params, int dim);

  std::string radius_parameter() const override { return "--kappa"; }
  double radius_parameter_value() const override { return kappa_; }
  void prepare(const NodeSet& nodes, const Stencils& stencils) override;
  // grad h kept from the previous engine at nodes whose stencil was kept and whose stencil
  // members' h are unchanged (then every input of the gradient is the same).
  void prepare_after_change(const NodeSet& nodes, const Stencils& stencils,
                            const History& history) override;
  bool grad_h_active() const { return use_grad_h_; }
  const GsphParams& params() const { return params_; }

 protected:
  // kappa dx_i: the smoothing length a node's stencil radius is chosen from.
  double nominal_smoothing_length(const NodeSet& nodes, Index i) const {
    return kappa_ * nodes.spacing(i);
  }
  // The smoothing length of node i after prepare(): kappa dx_i, or larger where the support
  // held fewer than min_support_nodes() nodes and the stencil was widened (per-node h).
  double smoothing_length(const NodeSet& nodes, Index i) const;
  // The stencil rule of a kernel engine: the kernel's support at kappa dx_i, widened where it
  // holds fewer than min_nodes (0: never; boundary nodes of scattered layouts), at least
  // required_nodes.
  StencilRule kernel_stencil_rule(const NodeSet& nodes, Index i, Index min_nodes,
                                  Index required_nodes) const;
  static constexpr double kWiden = 1.25;  // widened support: 1.25 x the min_nodes-th distance
  // The smoothing length node i gets on this stencil: kappa dx_i, or, where the stencil reaches
  // beyond that support (widened by the builder, or cut by a caller), its farthest node's
  // distance over the kernel's support.
  double stencil_smoothing_length(const NodeSet& nodes, Index i,
                                  std::span<const Index> stencil) const;
  // grad h at node i when the term is on, else nullptr; throws if prepare() saw another version.
  const double* grad_h(const NodeSet& nodes, Index i) const;
  const Kernel& kernel() const { return kernel_; }
  // True when `previous` is another kernel engine whose node `old` had this engine's h and
  // grad h (or neither used grad h) at node i.
  bool same_h_at(const WeightEngine& previous, Index old, Index i) const;

 private:
  void set_h_field(const NodeSet& nodes, const Stencils& stencils,
                   const std::function<const double*(Index, const Eigen::VectorXd&)>* kept);
  GsphParams params_;
  Kernel kernel_;
  double kappa_;
  SmoothingLengthField h_field_;
  bool use_grad_h_ = false;
};

}  // namespace meshfree
