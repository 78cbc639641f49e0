// Natural-parameter continuation for Newton's method (global convergence from a poor start,
// e.g. a cavity at Re 1000 from the fluid at rest): solve at a parameter the start converges
// at, then step it geometrically towards the target, each solve starting from the last
// converged state; a failed solve is retried from that state with the step's ratio square-
// rooted. Invariant: x ends at the solution of the last parameter reached (the target's when
// reached); at most max_solves solves.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/solvers/newton_solver.hpp"

namespace meshfree {

struct ContinuationStep {
  double parameter = 0.0;
  NewtonReport report;
  double seconds = 0.0;
};

struct ContinuationResult {
  std::vector<ContinuationStep> steps;
  double target = 0.0;
  double reached = 0.0;  // the last parameter converged at (0: none)
  bool at_target() const { return reached > 0.0 && reached >= target; }
};

// start, target > 0; growth > 1 is the first ratio tried between successive parameters. stage
// names the solves in the progress lines.
ContinuationResult solve_with_continuation(NewtonSolver& newton, Eigen::VectorXd& x,
                                           const std::function<void(double)>& set_parameter,
                                           double start, double target, double growth,
                                           int max_solves, const std::string& stage);

// The RunError message of a continuation that stopped short of its target.
std::string continuation_failure(const std::string& stage, double target,
                                 const ContinuationResult& result);

}  // namespace meshfree
