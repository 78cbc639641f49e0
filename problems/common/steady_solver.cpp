#include "problems/common/steady_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "adapt/solution_transfer.hpp"
#include "core/common/errors.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/parallel/node_values.hpp"

namespace meshfree {

void validate_steady_options(double steady_tol, double max_time, double safety, double vtk_interval,
                             int newton_coarsest, double continuation_start) {
  require_param(steady_tol > 0.0, "--steady-tol", steady_tol, "> 0");
  require_param(max_time > 0.0 && std::isfinite(max_time), "--max-time", max_time,
                "> 0 and finite");
  require_param(safety > 0.0 && safety <= 1.0, "--safety", safety, "in (0, 1]");
  require_param(vtk_interval > 0.0, "--vtk-interval", vtk_interval, "> 0");
  require_param(newton_coarsest == 0 || (newton_coarsest >= 9 && newton_coarsest <= 1025),
                "--newton-coarsest", newton_coarsest,
                "0 (no grid sequencing) or an integer in [9, 1025]");
  require_param(continuation_start > 0.0 && std::isfinite(continuation_start),
                "--continuation-start", continuation_start, "> 0");
}

void validate_steady_run(SteadySolver solver, const CheckpointParams& checkpoint,
                         const MethodParams& method, int n) {
  checkpoint.validate();
  require_param(solver == SteadySolver::March || checkpoint.interval == 0.0,
                "--checkpoint-interval", checkpoint.interval,
                "0 with --solver newton (checkpoints are for --solver march)");
  require_param(solver == SteadySolver::March || checkpoint.restart.empty(), "--restart",
                checkpoint.restart.string(),
                "empty with --solver newton (restarts are for --solver march)");
  require_memory_fits(
      double(n) * n, 2,
      solver == SteadySolver::Newton ? MemoryModel::SteadyNewton : MemoryModel::Projection,
      method.method == "rbf-fd", "--n", std::to_string(n));
}

SteadySolver steady_solver_from_name(const std::string& name) {
  if (name == "newton") return SteadySolver::Newton;
  if (name == "march") return SteadySolver::March;
  throw InputError("invalid parameter --solver = " + name + ": must be newton or march");
}

std::string steady_solver_name(SteadySolver s) {
  return s == SteadySolver::Newton ? "newton" : "march";
}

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
                                    const std::function<void(double)>& set_parameter, double start,
                                    double target, double growth, int max_solves,
                                    const std::string& stage, bool finest) {
  ContinuationResult r =
      solve_with_continuation(newton, x, set_parameter, start, target, growth, max_solves, stage);
  if (r.reached == 0.0 || (finest && !r.at_target()))
    throw RunError(continuation_failure(stage, target, r));
  if (!r.at_target() && newton.is_root()) {
    std::printf("%s: stopped at %.6g; the next level continues from there\n", stage.c_str(),
                r.reached);
    std::fflush(stdout);
  }
  return r;
}

Json newton_level_json(int n, Index nodes, const ContinuationResult& result,
                       SteadyNewtonTotals& totals) {
  Json solves = Json::array();
  for (const ContinuationStep& s : result.steps) {
    solves.push_back({{"parameter", s.parameter},
                      {"converged", s.report.converged},
                      {"reason", s.report.reason},
                      {"newton_iterations", s.report.iterations},
                      {"linear_iterations", s.report.linear_iterations},
                      {"factorizations", s.report.factorizations},
                      {"seconds", s.seconds},
                      {"residuals", s.report.residuals}});
    totals.newton_iterations += s.report.iterations;
    totals.linear_iterations += s.report.linear_iterations;
    totals.factorizations += s.report.factorizations;
    ++totals.solves;
  }
  return {{"n", n}, {"nodes", nodes}, {"reached", result.reached}, {"solves", solves}};
}

Eigen::VectorXd transfer_stacked_fields(const NodeSet& from, const Eigen::VectorXd& x,
                                        const NodeSet& to) {
  const Index n = from.size(), fields = x.size() / n;
  if (fields * n != x.size())
    throw RunError("transfer_stacked_fields: the state is not a stack of node fields");
  const SparseMatrix t = transfer_matrix(from, to);
  Eigen::VectorXd out(fields * to.size());
  for (Index f = 0; f < fields; ++f)
    out.segment(f * to.size(), to.size()) = t * x.segment(f * n, n);
  return out;
}

Eigen::VectorXd transfer_stacked_fields(const ProcessGroup& group,
                                        const DistributedBlock& from_block, const NodeSet& from,
                                        const Eigen::VectorXd& x, const DistributedBlock& to_block,
                                        const NodeSet& to) {
  if (!from_block.split && !to_block.split) return transfer_stacked_fields(from, x, to);
  const Index owned = from_block.owned_count(), fields = owned > 0 ? x.size() / owned : 0;
  if (owned == 0 || fields * owned != x.size())
    throw RunError("transfer_stacked_fields: the state is not a stack of owned-row fields");
  // The transfer's rows of this process's nodes of `to` (each row is the serial one), and the
  // coarser nodes they read, fetched from their owners: no process holds the whole state.
  SparseMatrix t = transfer_matrix(from, owned_node_set(to_block, to));
  std::vector<Index> read(t.innerIndexPtr(), t.innerIndexPtr() + t.nonZeros());
  std::sort(read.begin(), read.end());
  read.erase(std::unique(read.begin(), read.end()), read.end());
  for (Eigen::Index k = 0; k < t.nonZeros(); ++k)  // columns renumbered in the same order
    t.innerIndexPtr()[k] = static_cast<int>(
        std::lower_bound(read.begin(), read.end(), t.innerIndexPtr()[k]) - read.begin());
  const Eigen::Map<const SparseMatrix> rows_read(t.rows(), static_cast<Eigen::Index>(read.size()),
                                                 t.nonZeros(), t.outerIndexPtr(), t.innerIndexPtr(),
                                                 t.valuePtr());
  Fields mine(owned, fields);
  for (Index f = 0; f < fields; ++f) mine.col(f) = x.segment(f * owned, owned);
  const Fields values = values_at_nodes(group, from_block, mine, read);
  const Index rows = t.rows();
  Eigen::VectorXd out(fields * rows);
  for (Index f = 0; f < fields; ++f)
    out.segment(f * rows, rows) = rows_read * Eigen::VectorXd(values.col(f));
  return out;
}

SolveOutcome march_outcome(bool steady, const SteadyMarchClock& clock, double time_unit) {
  SolveOutcome out;
  out.steady = steady;
  out.steps = clock.steps;
  out.time = clock.t / time_unit;
  out.final_rate = clock.rate;
  return out;
}

void record_steady_outcome(Json& summary, const SolveOutcome& outcome, Json parameters,
                           const Json& metrics) {
  parameters.update(outcome.parameters);
  summary["parameters"] = std::move(parameters);
  Json m = {{"steady", outcome.steady},
            {"time", outcome.time},
            {"steps", outcome.steps},
            {"final_rate", outcome.final_rate}};
  m.update(metrics);
  m.update(outcome.metrics);
  summary["metrics"] = std::move(m);
  if (!outcome.steady) summary["status_note"] = "max_time reached before steady state";
}

}  // namespace meshfree
