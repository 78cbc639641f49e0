#include "adapt/refinement_indicator.hpp"

namespace meshfree {

Eigen::VectorXd SecondDerivativeIndicator::evaluate(const NodeSet& nodes, const Operators& ops,
                                                    const Eigen::Ref<const Eigen::VectorXd>& u) const {
  Eigen::VectorXd ind = Eigen::VectorXd::Zero(nodes.size());
  for (const auto& p : second_derivative_pairs(nodes.dim())) {
    const Eigen::VectorXd d2 = ops.get(second_derivative(p[0], p[1])) * u;
    ind = ind.cwiseMax(d2.cwiseAbs());
  }
  return ind;
}

}  // namespace meshfree
