// GsphWeights: generalised SPH of Chen & Beraun (2000), paper eqs (1)-(3) and SPEC §3. Kernel
// derivatives act as weighting functions on the Taylor series about node i; the joint form
// solves gradient and Hessian together (exact for quadratics on any stencil, the default), the
// sequential form is the paper's (gradient first, eq 2, then Hessian, eq 3).
#pragma once

#include <array>
#include <optional>

#include "core/weights/kernel_engine_base.hpp"

namespace meshfree {

class GsphWeights final : public KernelEngineBase {
 public:
  using KernelEngineBase::KernelEngineBase;

  std::string name() const override;
  StencilRule stencil_rule(const NodeSet& nodes, Index i) const override;
  bool provides(Op) const override { return true; }
  void compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
               Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace& ws) const override;
  // On scattered and adapted nodes: false where no positive Laplacian exists on the stencil,
  // or where an interior node's joint system is near-singular: gradient rows with
  // h_i sum_j |D_ij| above the bound (core/weights/gsph_weights.cpp kGradientWeightSumBound).
  bool stencil_acceptable(const NodeSet& nodes, Index i,
                          std::span<const Index> stencil) const override;
  // A row reads, beyond its stencil's positions and volumes and its own node's data, h_i and
  // grad h_i only (compute below), so a kept stencil with these unchanged is the same row.
  bool same_row_inputs(const WeightEngine& previous, Index old, Index i) const override {
    return same_h_at(previous, old, i);
  }

 private:
  bool uses_positive_laplacian(const NodeSet& nodes, Index i) const;
  // Interior nodes of scattered and adapted sets, joint form: the rows whose gradient the bound
  // holds.
  bool bounded_gradient(const NodeSet& nodes, Index i) const;
  // The positive Laplacian's weights on f_j - f_i (stencil order, 0 at the node itself), or
  // nullopt where none exists; quartic: made fourth order where the stencil is point-symmetric
  // (core/weights/fourth_order_laplacian.hpp).
  std::optional<Eigen::VectorXd> positive_weights(const NodeSet& nodes, Index i,
                                                  std::span<const Index> stencil, double h,
                                                  const std::array<double, 3>& sc,
                                                  bool quartic = false) const;
};

}  // namespace meshfree
