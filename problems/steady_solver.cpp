#include "problems/steady_solver.hpp"

#include <algorithm>
#include <cstdio>

#include "core/errors.hpp"

namespace meshfree {

SteadySolver steady_solver_from_name(const std::string& name) {
  if (name == "newton") return SteadySolver::Newton;
  if (name == "march") return SteadySolver::March;
  throw InputError("invalid parameter --solver = " + name + ": must be newton or march");
}

std::string steady_solver_name(SteadySolver s) { return s == SteadySolver::Newton ? "newton" : "march"; }

std::vector<int> sequencing_levels(int n, int coarsest) {
  std::vector<int> levels{n};
  while (coarsest > 0) {
    const int c = ((levels.back() + 1) / 2) | 1;
    if (c < coarsest || c >= levels.back()) break;
    levels.push_back(c);
  }
  std::reverse(levels.begin(), levels.end());
  return levels;
}

ContinuationResult solve_grid_level(NewtonSolver& newton, Eigen::VectorXd& x,
                                    const std::function<void(double)>& set_parameter, double start, double target,
                                    double growth, int max_solves, const std::string& stage, bool finest) {
  ContinuationResult r = solve_with_continuation(newton, x, set_parameter, start, target, growth, max_solves, stage);
  if (r.reached == 0.0 || (finest && !r.at_target())) throw RunError(continuation_failure(stage, target, r));
  if (!r.at_target()) {
    std::printf("%s: stopped at %.6g; the next level continues from there\n", stage.c_str(), r.reached);
    std::fflush(stdout);
  }
  return r;
}

Json newton_level_json(int n, Index nodes, const ContinuationResult& result, SteadyNewtonTotals& totals) {
  Json solves = Json::array();
  for (const ContinuationStep& s : result.steps) {
    solves.push_back({{"parameter", s.parameter}, {"converged", s.report.converged}, {"reason", s.report.reason},
                      {"newton_iterations", s.report.iterations}, {"linear_iterations", s.report.linear_iterations},
                      {"factorizations", s.report.factorizations}, {"seconds", s.seconds},
                      {"residuals", s.report.residuals}});
    totals.newton_iterations += s.report.iterations;
    totals.linear_iterations += s.report.linear_iterations;
    totals.factorizations += s.report.factorizations;
    ++totals.solves;
  }
  return {{"n", n}, {"nodes", nodes}, {"reached", result.reached}, {"solves", solves}};
}

}  // namespace meshfree
