// KernelEngineBase: what the kernel-based engines (GSPH, standard SPH) share: the kernel, the
// smoothing length h_i = kappa dx_i with its SPEC §3 default, the support radius, and the
// grad-h pre-pass of paper eq 11. Invariant: compute() may use h_field() only for the node-set
// version prepare() saw.
#pragma once

#include "core/gsph_weights.hpp"

namespace meshfree {

class KernelEngineBase : public WeightEngine {
 public:
  KernelEngineBase(const GsphParams& params, int dim);

  std::string radius_parameter() const override { return "--kappa"; }
  double radius_parameter_value() const override { return kappa_; }
  void prepare(const NodeSet& nodes, const Stencils& stencils) override;
  bool grad_h_active() const { return use_grad_h_; }
  const GsphParams& params() const { return params_; }

 protected:
  double smoothing_length(const NodeSet& nodes, Index i) const { return kappa_ * nodes.spacing(i); }
  // grad h at node i when the term is on, else nullptr; throws if prepare() saw another version.
  const double* grad_h(const NodeSet& nodes, Index i) const;
  const Kernel& kernel() const { return kernel_; }

 private:
  GsphParams params_;
  Kernel kernel_;
  double kappa_;
  SmoothingLengthField h_field_;
  bool use_grad_h_ = false;
};

}  // namespace meshfree
