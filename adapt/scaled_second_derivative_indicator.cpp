#include "adapt/scaled_second_derivative_indicator.hpp"

#include "core/common/errors.hpp"

namespace meshfree {

ScaledSecondDerivativeIndicator::ScaledSecondDerivativeIndicator(double initial_spacing)
    : dx0_(initial_spacing) {
  require_param(initial_spacing > 0.0, "initial spacing", initial_spacing, "> 0");
}

Eigen::VectorXd ScaledSecondDerivativeIndicator::evaluate(
    const NodeSet& nodes, const Operators& ops, const Eigen::Ref<const Eigen::VectorXd>& u) const {
  Eigen::VectorXd ind = SecondDerivativeIndicator().evaluate(nodes, ops, u);
  for (Index i = 0; i < nodes.size(); ++i)
    ind[i] *= (nodes.spacing(i) / dx0_) * (nodes.spacing(i) / dx0_);
  return ind;
}

}  // namespace meshfree
