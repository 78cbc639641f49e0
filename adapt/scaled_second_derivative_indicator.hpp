// A refinement indicator beyond the paper's (adapt/refinement_indicator.hpp): the second
// derivative scaled by the square of the local spacing relative to the initial one,
// |d2u| (dx_i / dx_0)^2. It equals the paper's |u_xx| on the initial nodes, so the same threshold
// makes the first halving where |u_xx| exceeds it; each further halving needs four times the
// curvature, i.e. a node is refined while its interpolation error ~ dx^2 |u_xx| / 8 exceeds that
// of the threshold's curvature on the initial spacing. The paper's rule refines to the finest level
// wherever |u_xx| > threshold, also far out on a shock's flanks.
#pragma once

#include "adapt/refinement_indicator.hpp"

namespace meshfree {

class ScaledSecondDerivativeIndicator final : public RefinementIndicator {
 public:
  explicit ScaledSecondDerivativeIndicator(double initial_spacing);
  std::string name() const override { return "scaled-second-derivative"; }
  Eigen::VectorXd evaluate(const NodeSet& nodes, const Operators& ops,
                           const Eigen::Ref<const Eigen::VectorXd>& u) const override;

 private:
  double dx0_;
};

}  // namespace meshfree
