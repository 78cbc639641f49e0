#include "problems/steady_solver.hpp"

#include "core/errors.hpp"

namespace meshfree {

SteadySolver steady_solver_from_name(const std::string& name) {
  if (name == "newton") return SteadySolver::Newton;
  if (name == "march") return SteadySolver::March;
  throw InputError("invalid parameter --solver = " + name + ": must be newton or march");
}

std::string steady_solver_name(SteadySolver s) { return s == SteadySolver::Newton ? "newton" : "march"; }

Json newton_level_json(int n, Index nodes, const std::vector<ContinuationStep>& steps, SteadyNewtonTotals& totals) {
  Json solves = Json::array();
  for (const ContinuationStep& s : steps) {
    solves.push_back({{"parameter", s.parameter}, {"converged", s.report.converged}, {"reason", s.report.reason},
                      {"newton_iterations", s.report.iterations}, {"linear_iterations", s.report.linear_iterations},
                      {"factorizations", s.report.factorizations}, {"seconds", s.seconds},
                      {"residuals", s.report.residuals}});
    totals.newton_iterations += s.report.iterations;
    totals.linear_iterations += s.report.linear_iterations;
    totals.factorizations += s.report.factorizations;
    ++totals.solves;
  }
  return {{"n", n}, {"nodes", nodes}, {"solves", solves}};
}

}  // namespace meshfree
