// RbfFdWeights: RBF-FD with polyharmonic splines r^k and all monomials of total degree <= m
// (Flyer, Fornberg & Bayona 2016; SPEC §4), the project's route beyond the paper's accuracy.
// [A P; P^T 0][w; mu] = [L r^k(|x_i - x_j|); L p(x_i)]. Invariant: exact for every polynomial
// of degree <= m, on any stencil with at least as many (unisolvent) nodes as monomials.
#pragma once

#include <array>
#include <vector>

#include "core/weights/weight_engine.hpp"

namespace meshfree {

struct RbfFdParams {
  int phs_power = 3;             // k, odd
  int poly_degree = 3;           // m
  double support_factor = 3.0;   // stencil radius in units of dx_i
  double min_size_factor = 2.0;  // at least this many times the monomial count (nearest nodes)
  // At most this many times the monomial count (the nearest): on graded and adaptive node sets a
  // coarse node's radius can reach hundreds of nodes of a finer neighbour region (measured: 377
  // at a 3-level transition); uniform stencils (2D 29, 3D 123 nodes at radius 3 dx) stay under it.
  double max_size_factor = 8.0;
  void validate() const;
};

// Exponents of all monomials of total degree <= degree in dim variables, by increasing degree.
std::vector<std::array<int, 3>> monomial_exponents(int dim, int degree);

class RbfFdWeights final : public LocalWeightEngine {
 public:
  explicit RbfFdWeights(const RbfFdParams& params);

  std::string name() const override { return "rbf-fd"; }
  std::string radius_parameter() const override { return "--rbf-fd-support"; }
  double radius_parameter_value() const override { return params_.support_factor; }
  StencilRule stencil_rule(const NodeSet& nodes, Index i) const override;
  void compute(const NodeSet& nodes, Index i, std::span<const Index> stencil,
               Eigen::Ref<Eigen::MatrixXd> out, LocalWorkspace& ws) const override;
  // False unless the monomials are independent on the stencil (unisolvent): on adapted 3D
  // node sets a face node's stencil can span only three layers, on which z^3 is a combination
  // of 1, z and z^2; the builder then widens it.
  bool stencil_acceptable(const NodeSet& nodes, Index i,
                          std::span<const Index> stencil) const override;

 private:
  RbfFdParams params_;
};

}  // namespace meshfree
