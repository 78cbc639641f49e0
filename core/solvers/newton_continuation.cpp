#include "core/solvers/newton_continuation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/common/errors.hpp"

namespace meshfree {

ContinuationResult solve_with_continuation(NewtonSolver& newton, Eigen::VectorXd& x,
                                           const std::function<void(double)>& set_parameter,
                                           double start, double target, double growth,
                                           int max_solves, const std::string& stage) {
  require_param(start > 0.0 && target > 0.0, "continuation start", start, "> 0 with a target > 0");
  require_param(growth > 1.0, "continuation growth", growth, "> 1");
  ContinuationResult result;
  result.target = target;
  std::vector<ContinuationStep>& steps = result.steps;
  double& reached = result.reached;  // the last converged parameter (0: none yet)
  double next = std::min(start, target);
  double ratio = growth;
  Eigen::VectorXd last_good = x;
  while (int(steps.size()) < max_solves) {
    set_parameter(next);
    const auto t0 = std::chrono::steady_clock::now();
    ContinuationStep step;
    step.parameter = next;
    step.report = newton.solve(x);
    step.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    steps.push_back(step);
    if (newton.is_root()) {
      std::printf(
          "%s: parameter %.6g  Newton %s in %d steps (%d linear, %d factorisations), residual "
          "%.2e, %.2f s\n",
          stage.c_str(), next, step.report.converged ? "converged" : "failed",
          step.report.iterations, step.report.linear_iterations, step.report.factorizations,
          step.report.residuals.empty() ? NAN : step.report.residuals.back(), step.seconds);
      std::fflush(stdout);
    }
    if (step.report.converged) {
      reached = next;
      last_good = x;
      if (reached >= target) return result;
      next = std::min(target, reached * ratio);
      continue;
    }
    x = last_good;
    newton.refresh_preconditioner();
    if (reached == 0.0) break;  // the start itself does not converge
    ratio = std::sqrt(ratio);
    if (ratio < 1.01) break;  // steps this small do not pass a fold of the branch
    next = std::min(target, reached * ratio);
  }
  set_parameter(reached > 0.0 ? reached : start);
  return result;
}

std::string continuation_failure(const std::string& stage, double target,
                                 const ContinuationResult& result) {
  std::ostringstream msg;
  msg << stage << ": Newton did not reach the target " << target << " (last converged: "
      << (result.reached > 0.0 ? std::to_string(result.reached) : std::string("none")) << ", "
      << result.steps.size() << " solves, last reason "
      << (result.steps.empty() ? "-" : result.steps.back().report.reason) << ")";
  return msg.str();
}

}  // namespace meshfree
