// Refinement indicators (paper, adaptive section; SPEC §6.7): a non-negative value per node that
// marking compares with a threshold. The paper's rule is |second derivative| from the core's own
// operators; another indicator is one more class behind this interface.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/operators/operators.hpp"

namespace meshfree {

class RefinementIndicator {
 public:
  virtual ~RefinementIndicator() = default;
  virtual std::string name() const = 0;
  virtual Eigen::VectorXd evaluate(const NodeSet& nodes, const Operators& ops,
                                   const Eigen::Ref<const Eigen::VectorXd>& u) const = 0;
};

// max over the second derivatives d2u/dx_a dx_b of |.| at each node (|u_xx| in 1D).
class SecondDerivativeIndicator final : public RefinementIndicator {
 public:
  std::string name() const override { return "second-derivative"; }
  Eigen::VectorXd evaluate(const NodeSet& nodes, const Operators& ops,
                           const Eigen::Ref<const Eigen::VectorXd>& u) const override;
};

// "second-derivative" (the paper's) | "scaled-second-derivative" (adapt/
// scaled_second_derivative_indicator.hpp, which needs the initial spacing); InputError naming
// --indicator otherwise.
std::unique_ptr<RefinementIndicator> make_refinement_indicator(const std::string& name,
                                                               double initial_spacing);

}  // namespace meshfree
