#include "adapt/refinement_indicator.hpp"

namespace meshfree {

Eigen::VectorXd SecondDerivativeIndicator::evaluate(const NodeSet& nodes, const Operators& ops,
                                                    const Eigen::Ref<const Eigen::VectorXd>& u) const {
  Eigen::VectorXd ind = Eigen::VectorXd::Zero(nodes.size());
  for (const auto& p : second_derivative_pairs(nodes.dim())) {
    // In 1D the Laplacian is u_xx: methods without separate second derivatives (standard SPH) use it.
    const Op op = (nodes.dim() == 1 && !ops.has(Op::Dxx)) ? Op::Laplacian : second_derivative(p[0], p[1]);
    const Eigen::VectorXd d2 = ops.get(op) * u;
    ind = ind.cwiseMax(d2.cwiseAbs());
  }
  return ind;
}

}  // namespace meshfree
