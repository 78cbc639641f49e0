#include "adapt/refinement_indicator.hpp"

#include "adapt/scaled_second_derivative_indicator.hpp"
#include "core/common/errors.hpp"

namespace meshfree {

Eigen::VectorXd SecondDerivativeIndicator::evaluate(
    const NodeSet& nodes, const Operators& ops, const Eigen::Ref<const Eigen::VectorXd>& u) const {
  Eigen::VectorXd ind = Eigen::VectorXd::Zero(nodes.size());
  for (const auto& p : second_derivative_pairs(nodes.dim())) {
    // In 1D the Laplacian is u_xx: methods without separate second derivatives (standard SPH) use
    // it.
    const Op op =
        (nodes.dim() == 1 && !ops.has(Op::Dxx)) ? Op::Laplacian : second_derivative(p[0], p[1]);
    const Eigen::VectorXd d2 = ops.get(op) * u;
    ind = ind.cwiseMax(d2.cwiseAbs());
  }
  return ind;
}

std::unique_ptr<RefinementIndicator> make_refinement_indicator(const std::string& name,
                                                               double initial_spacing) {
  if (name == "second-derivative") return std::make_unique<SecondDerivativeIndicator>();
  if (name == "scaled-second-derivative")
    return std::make_unique<ScaledSecondDerivativeIndicator>(initial_spacing);
  throw InputError("invalid parameter --indicator = " + name +
                   ": must be second-derivative or scaled-second-derivative");
}

}  // namespace meshfree
