// The steady cases' choice of solver (cavity, natconv): Newton on the steady equations
// (core/flow/steady_flow_system, PETSc SNES), grid-sequenced with continuation, or the explicit
// march to steady state; and the summary.json record of a Newton run: per grid level, each
// continuation solve's parameter, Newton and linear iterations, factorisations, time and
// residual history.
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/flow/steady_flow_system.hpp"
#include "core/solvers/newton_continuation.hpp"
#include "output/json_summary.hpp"
#include "problems/common/run_record.hpp"
#include "problems/common/steady_march.hpp"

namespace meshfree {

enum class SteadySolver { Newton, March };
SteadySolver steady_solver_from_name(const std::string& name);  // newton | march
std::string steady_solver_name(SteadySolver s);

// The checks a steady case (cavity, natconv) shares: checkpoints and restarts only with
// --solver march (a Newton solve has no time to continue from), and the memory estimate of an
// n x n run with that solver. InputError naming the option otherwise.
void validate_steady_run(SteadySolver solver, const CheckpointParams& checkpoint,
                         const MethodParams& method, int n);
// InputError for an option set (away from the case's default) that the chosen solver does not
// use: the march's (pressure coupling, integrator, step limit, steady tolerance, frames,
// extrapolation) under --solver newton, Newton's (tolerances, grid sequencing, continuation)
// under --solver march. P: CavityParams or NatconvParams; bound_name: its --step-limit bound.
template <class P>
void refuse_unused_solver_options(const P& p, const std::string& bound_name) {
  const P d;
  if (p.solver == SteadySolver::Newton) {
    const std::string a = "applies only with --solver march (this run: --solver newton)";
    refuse_unused(p.flow.pressure != d.flow.pressure, "--pressure",
                  p.flow.pressure == PressureMode::Iterate ? "iterate" : "direct", a);
    refuse_unused(p.flow.gamma != d.flow.gamma, "--gamma", p.flow.gamma, a);
    refuse_unused(p.flow.div_tol != d.flow.div_tol, "--div-tol", p.flow.div_tol, a);
    refuse_unused(p.flow.max_iterations != d.flow.max_iterations, "--max-iterations",
                  p.flow.max_iterations, a);
    refuse_unused(p.flow.scheme != d.flow.scheme, "--scheme", time_scheme_name(p.flow.scheme), a);
    refuse_unused(p.safety != d.safety, "--safety", p.safety, a);
    refuse_unused(p.steady_tol != d.steady_tol, "--steady-tol", p.steady_tol, a);
    refuse_unused(p.max_time != d.max_time, "--max-time", p.max_time, a);
    refuse_unused(p.vtk_interval != d.vtk_interval, "--vtk-interval", p.vtk_interval, a);
    refuse_unused(p.step_limit != d.step_limit, "--step-limit",
                  step_limit_name(p.step_limit, bound_name), a);
    if constexpr (requires { p.extrapolation; }) {
      refuse_unused(p.extrapolation.interval != d.extrapolation.interval,
                    "--extrapolation-interval", p.extrapolation.interval, a);
      refuse_unused(p.extrapolation.window != d.extrapolation.window, "--extrapolation-window",
                    p.extrapolation.window, a);
    }
    return;
  }
  const std::string a = "applies only with --solver newton (this run: --solver march)";
  refuse_unused(p.newton.tol != d.newton.tol, "--newton-tol", p.newton.tol, a);
  refuse_unused(p.newton.max_iterations != d.newton.max_iterations, "--newton-max-iterations",
                p.newton.max_iterations, a);
  refuse_unused(p.newton.refactor_after != d.newton.refactor_after, "--refactor-after",
                p.newton.refactor_after, a);
  refuse_unused(p.newton.max_solves != d.newton.max_solves, "--max-solves", p.newton.max_solves, a);
  refuse_unused(p.newton_coarsest != d.newton_coarsest, "--newton-coarsest", p.newton_coarsest, a);
  refuse_unused(p.continuation_start != d.continuation_start, "--continuation-start",
                p.continuation_start, a);
}
// The ranges of the options both steady cases take (the march's and the Newton solve's).
void validate_steady_options(double steady_tol, double max_time, double safety, double vtk_interval,
                             int newton_coarsest, double continuation_start);

struct SteadyNewtonTotals {
  long newton_iterations = 0, linear_iterations = 0, factorizations = 0, solves = 0;
};

// The node counts of the grid-sequencing levels, coarsest first: n, then (n + 1) / 2 made odd
// (so that x = 0.5 stays a node line) while at least coarsest (0: n alone).
std::vector<int> sequencing_levels(int n, int coarsest);

// Runs the continuation of one grid level from start to target and checks its outcome: the
// finest level must reach the target; a coarser one may stop short (a fold of the coarse
// discrete branch), the next level continuing from the parameter it reached. Throws RunError
// (stage and last parameter) when a level converges nowhere or the finest misses the target.
ContinuationResult solve_grid_level(NewtonSolver& newton, Eigen::VectorXd& x,
                                    const std::function<void(double)>& set_parameter, double start,
                                    double target, double growth, int max_solves,
                                    const std::string& stage, bool finest);

// One level's record {n, nodes, solves: [...]}; adds its counts to totals.
Json newton_level_json(int n, Index nodes, const ContinuationResult& result,
                       SteadyNewtonTotals& totals);

// What a solver reports beside the state: the summary's solver parameters and metrics.
struct SolveOutcome {
  bool steady = false;
  double time = 0.0;  // marched time; 0 for Newton
  long steps = 0;     // time steps, or Newton steps over all solves
  double final_rate = 0.0;
  Json parameters = Json::object(), metrics = Json::object();
};

// A march's outcome: whether it reached the steady state, its steps, its time in the case's
// unit (time_unit of the flow's) and its last residual.
SolveOutcome march_outcome(bool steady, const SteadyMarchClock& clock, double time_unit);

// A steady case's summary: its own parameters and metrics, the solve's (steady, time, steps,
// final_rate and the solver's own) merged in, and a note when max_time came before the steady
// state.
void record_steady_outcome(Json& summary, const SolveOutcome& outcome, Json parameters,
                           const Json& metrics);

// A state of stacked fields [f0; f1; ...] (N each) moved to another node set, field by field.
Eigen::VectorXd transfer_stacked_fields(const NodeSet& from, const Eigen::VectorXd& x,
                                        const NodeSet& to);
// The same for distributed states (each process's owned rows, stacked by field): each process
// builds the transfer's rows of its owned nodes of `to_block` (those of the serial transfer)
// and fetches the coarser values they read from their owners (core/parallel/node_values), so no
// process holds the whole coarser state. On one process: the serial transfer.
Eigen::VectorXd transfer_stacked_fields(const ProcessGroup& group,
                                        const DistributedBlock& from_block, const NodeSet& from,
                                        const Eigen::VectorXd& x, const DistributedBlock& to_block,
                                        const NodeSet& to);

// A grid sequence's setting: the case's name (for the stage names), the node counts of the
// levels (sequencing_levels), the continuation parameter's start (coarsest level), target and
// first growth ratio, and Newton's parameters.
struct GridSequenceParams {
  std::string name;
  std::vector<int> levels;
  double start = 1.0, target = 1.0, growth = 2.0;
  NewtonParams newton;
  MPI_Comm comm = PETSC_COMM_SELF;  // the processes the Newton solves run on
};

// The grid sequence of a steady case's parameters (n, newton_coarsest, continuation_start,
// newton): its levels, the continuation from continuation_start to target growing by growth
// a solve, on the group's processes.
template <class Params>
GridSequenceParams grid_sequence(std::string name, const Params& params, double target,
                                 double growth, const ProcessGroup& group) {
  return {std::move(name),
          sequencing_levels(params.n, params.newton_coarsest),
          params.continuation_start,
          target,
          growth,
          params.newton,
          group.comm};
}

// The finest level solved so far: its domain, its system (which refers to the domain) and the
// state.
template <class Domain>
struct SteadyLevel {
  std::unique_ptr<Domain> domain;
  std::unique_ptr<SteadyFlowSystem> system;
  Eigen::VectorXd x;
};

// After the sequence: the finest level's state unpacked into the case's fields, and its
// domain the case's (the system, which refers to the domain, released first).
template <class Domain, class VelocityFields>
void take_finest_level(SteadyLevel<Domain>& level, std::unique_ptr<Domain>& domain,
                       VelocityFields& v, Eigen::VectorXd& p) {
  level.system->unpack(level.x, v, p);
  level.system.reset();
  domain = std::move(level.domain);
}

// Newton grid sequencing: the coarsest level from rest_state with continuation from start to
// target, each finer level from the coarser solution interpolated (adapt/solution_transfer) and
// continued from the parameter the coarser level reached. Domain has nodes(). The record gets an
// operator_build lap per domain and a solve lap per level; level holds the finest at the end.
// A coarser level's state moves to the next by transfer_stacked_fields of the domains' blocks
// and node sets (on one process, of the node sets).
template <class Domain>
SolveOutcome solve_grid_sequence(
    const GridSequenceParams& p, SteadyLevel<Domain>& level, RunRecord& record,
    const std::function<std::unique_ptr<Domain>(int n)>& make_domain,
    const std::function<std::unique_ptr<SteadyFlowSystem>(Domain&)>& make_system,
    const std::function<Eigen::VectorXd(Domain&, const SteadyFlowSystem&)>& rest_state,
    const std::function<void(SteadyFlowSystem&, double)>& set_parameter) {
  const ProcessGroup group(p.comm);
  SolveOutcome out;
  Json log = Json::array();
  SteadyNewtonTotals totals;
  double reached = 0.0;  // the parameter the previous level reached
  for (std::size_t l = 0; l < p.levels.size(); ++l) {
    std::unique_ptr<Domain> domain = make_domain(p.levels[l]);
    record.lap("operator_build");
    std::unique_ptr<SteadyFlowSystem> system = make_system(*domain);
    Eigen::VectorXd x =
        !level.domain ? rest_state(*domain, *system)
                      : transfer_stacked_fields(group, level.domain->block(), level.domain->nodes(),
                                                level.x, domain->block(), domain->nodes());
    level.system.reset();  // before the domain it refers to
    level.domain = std::move(domain);
    level.system = std::move(system);
    SteadyFlowSystem& sys = *level.system;
    NewtonSolver newton(p.comm, sys, p.newton);
    const std::string stage = p.name + " newton " + std::to_string(p.levels[l]) + "^2";
    const ContinuationResult r = solve_grid_level(
        newton, x, [&](double value) { set_parameter(sys, value); },
        l == 0 ? std::min(p.start, p.target) : reached, p.target, p.growth, p.newton.max_solves,
        stage, l + 1 == p.levels.size());
    reached = r.reached;
    log.push_back(newton_level_json(p.levels[l], level.domain->nodes().size(), r, totals));
    level.x = x;
    out.final_rate =
        r.steps.back().report.residuals.empty() ? 0.0 : r.steps.back().report.residuals.back();
    record.lap("solve");
  }
  out.steady = true;
  out.steps = totals.newton_iterations;
  out.parameters = {{"solver", "newton"},
                    {"newton_tol", p.newton.tol},
                    {"levels", p.levels},
                    {"continuation_start", std::min(p.start, p.target)}};
  out.metrics = {{"newton",
                  {{"levels", log},
                   {"newton_iterations", totals.newton_iterations},
                   {"linear_iterations", totals.linear_iterations},
                   {"factorizations", totals.factorizations},
                   {"solves", totals.solves}}},
                 {"pressure_iterations", 0},
                 {"predictor_seconds", 0.0},
                 {"projection_seconds", 0.0}};
  return out;
}

}  // namespace meshfree
