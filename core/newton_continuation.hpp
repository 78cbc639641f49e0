// Natural-parameter continuation for Newton's method (global convergence from a poor start,
// e.g. a cavity at Re 1000 from the fluid at rest): solve at a parameter the start converges
// at, then step it geometrically towards the target, each solve starting from the last
// converged state; a failed solve is retried from that state with the step's ratio square-
// rooted. Invariant: x ends at the target's solution, or a RunError names the stage and the
// last parameter reached; at most max_solves solves.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/newton_solver.hpp"

namespace meshfree {

struct ContinuationStep {
  double parameter = 0.0;
  NewtonReport report;
  double seconds = 0.0;
};

// start, target > 0; growth > 1 is the first ratio tried between successive parameters.
std::vector<ContinuationStep> solve_with_continuation(NewtonSolver& newton, Eigen::VectorXd& x,
                                                      const std::function<void(double)>& set_parameter,
                                                      double start, double target, double growth,
                                                      int max_solves, const std::string& stage);

}  // namespace meshfree
