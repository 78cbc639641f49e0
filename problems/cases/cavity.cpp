#include "problems/cases/cavity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/common/progress_display.hpp"
#include "core/flow/steady_flow_system.hpp"
#include "core/time/time_loop.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/output_lock.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/cases/cavity_domain.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/distributed_profile.hpp"
#include "problems/common/line_profile.hpp"
#include "problems/common/march_agreement.hpp"
#include "problems/common/reference_table.hpp"
#include "problems/common/run_record.hpp"
#include "problems/common/steady_march.hpp"
#include "problems/common/steady_solver.hpp"

namespace meshfree {

void CavityParams::validate() const {
  require_param(re > 0.0 && re <= 20000.0, "--re", re, "in (0, 20000]");
  require_param(n >= 9 && n <= 1025, "--n", n, "an integer in [9, 1025]");
  require_param(grading == Grading::Uniform || n % 2 == 1, "--n", n,
                "odd with --grading chebyshev (x = 0.5 must be a node line)");
  require_param(std::abs(lid_velocity) >= 1e-6 && std::abs(lid_velocity) <= 1e6, "--lid-velocity",
                lid_velocity, "a magnitude in [1e-6, 1e6] (either sign)");
  validate_steady_options(steady_tol, max_time, safety, vtk_interval, newton_coarsest,
                          continuation_start);
  refuse_unused_solver_options(*this, "lid");
  method.validate();
  flow.validate();
  newton.validate();
  extrapolation.validate();
  validate_steady_run(solver, checkpoint, method, n);
}

namespace {

// The solver's state: w = v - V (N x 2) and p / rho of w.
struct CavityState {
  Fields w;
  Eigen::VectorXd p;
};

// A VTK frame of the physical flow: u, v, p (with the singular part's pressure), vorticity.
PointFields cavity_frame(const CavityDomain& domain, const Fields& w, const Eigen::VectorXd& p,
                         double nu) {
  const Fields v = domain.total_velocity(w);
  PointFields f;
  f.scalars = {{"u", v.col(0)},
               {"v", v.col(1)},
               {"p", domain.total_pressure(p, nu)},
               {"vorticity", domain.vorticity(w)}};
  f.vectors = {{"velocity", Eigen::MatrixXd(v.transpose())}};
  return f;
}

// Newton on the steady equations (core/flow/steady_flow_system), grid-sequenced: Re continuation
// from rest on the coarsest level, then each finer level from the interpolated solution.
// On several processes every level is split over them (one distributed system, MPIAIJ Jacobian).
SolveOutcome solve_newton(const CavityParams& params, const ProcessGroup& group,
                          std::unique_ptr<CavityDomain>& domain, CavityState& state,
                          RunRecord& record) {
  const double speed = std::abs(params.lid_velocity);
  const GridSequenceParams seq = grid_sequence("cavity", params, params.re, 2.0, group);
  SteadyLevel<CavityDomain> level;
  const SolveOutcome out = solve_grid_sequence<CavityDomain>(
      seq, level, record, [&](int n) { return std::make_unique<CavityDomain>(params, n, group); },
      [&](CavityDomain& d) {
        FlowParams fp = params.flow;
        fp.nu = speed / params.re;
        auto system = std::make_unique<SteadyFlowSystem>(
            d.row_nodes(), d.operators(), d.walls(), [&d](Index i) { return d.wall_velocity(i); },
            fp, nullptr, d.background(), d.partition());
        system->set_residual_scales(speed, speed * speed, 1.0);
        return system;
      },
      [](CavityDomain&, const SteadyFlowSystem& system) {
        return Eigen::VectorXd(Eigen::VectorXd::Zero(system.size()));
      },
      [&](SteadyFlowSystem& system, double re) { system.set_viscosity(speed / re); });
  take_finest_level(level, domain, state.w, state.p);
  return out;
}

// The march's physical parameters: a restart must match them.
Json cavity_march_physical(const CavityParams& params, const CavityDomain& domain,
                           const FlowParams& fp, bool local_dt) {
  return {
      {"re", params.re},
      {"n", params.n},
      {"grading", grading_name(params.grading)},
      {"lid_velocity", params.lid_velocity},
      {"wall_pressure", params.flow.wall_pressure == WallPressure::Momentum ? "momentum" : "zero"},
      {"corner_singularity", params.subtract_corner_singularity ? "subtract" : "none"},
      {"method", method_json(domain.method(), domain.engine())},
      {"scheme", time_scheme_name(fp.scheme)},
      {"pressure", fp.pressure == PressureMode::Direct ? "direct" : "iterate"},
      {"safety", params.safety},
      {"step_limit", local_dt ? "local" : "lid"},
      {"extrapolation",
       {{"interval", params.extrapolation.interval}, {"window", params.extrapolation.window}}}};
}

// The extrapolation's states (one a column, packed as the march packs them: the velocity rows,
// then the pressure, this process's rows) as a field of the owned nodes, a row (u, v, p) per
// state (none: no columns), and back; the node file then holds them in node-set order, so any
// process count restarts them.
Fields states_field(const Eigen::MatrixXd& states, Index m) {
  Fields f(m, states.rows() == 0 ? 0 : 3 * states.cols());
  for (Eigen::Index j = 0; j < f.cols() / 3; ++j)
    for (Index r = 0; r < m; ++r) {
      f(r, 3 * j) = states(2 * r, j);
      f(r, 3 * j + 1) = states(2 * r + 1, j);
      f(r, 3 * j + 2) = states(2 * m + r, j);
    }
  return f;
}

Eigen::MatrixXd field_states(const Fields& f, Index m) {
  if (f.cols() % 3 != 0)
    throw InputError("invalid parameter --restart: the extrapolation's snapshots have " +
                     std::to_string(f.cols()) + " values a node, not 3 a snapshot");
  Eigen::MatrixXd states(f.cols() == 0 ? 0 : 3 * m, f.cols() / 3);
  for (Eigen::Index j = 0; j < states.cols(); ++j)
    for (Index r = 0; r < m; ++r) {
      states(2 * r, j) = f(r, 3 * j);
      states(2 * r + 1, j) = f(r, 3 * j + 1);
      states(2 * m + r, j) = f(r, 3 * j + 2);
    }
  return states;
}

// The extrapolation in a checkpoint: its clock in the history, its snapshots as node fields.
void save_extrapolation(const SteadyStateExtrapolation& extrapolation, Index owned,
                        Checkpoint& cp) {
  const SteadyStateExtrapolation::State ex = extrapolation.state();
  cp.history["extrapolation"] = {
      {"next", ex.next},   {"residual", ex.residual}, {"rate_at_jump", ex.rate_at_jump},
      {"jumps", ex.jumps}, {"checking", ex.checking}, {"off", ex.off}};
  cp.node_fields["snapshots"] = states_field(ex.snapshots, owned);
  cp.node_fields["before_jump"] = states_field(ex.before_jump, owned);
}

void restore_extrapolation(const ProcessGroup& group, const DistributedBlock& block,
                           const Checkpoint& cp, SteadyStateExtrapolation& extrapolation) {
  const Json& e = cp.history.at("extrapolation");
  SteadyStateExtrapolation::State ex;
  ex.next = e.at("next").get<double>();
  ex.residual = e.at("residual").get<double>();
  ex.rate_at_jump = e.at("rate_at_jump").get<double>();
  ex.jumps = e.at("jumps").get<int>();
  ex.checking = e.at("checking").get<bool>();
  ex.off = e.at("off").get<bool>();
  const Index m = block.owned_count();
  ex.snapshots = field_states(read_node_field(group, block, cp, "snapshots"), m);
  const Eigen::MatrixXd before_jump =
      field_states(read_node_field(group, block, cp, "before_jump"), m);
  if (before_jump.cols() > 0) ex.before_jump = before_jump.col(0);
  extrapolation.set_state(ex);
}

// A restart of the march: its parameters checked, the state, the clocks and the
// extrapolation's snapshots read.
void restore_march(const Json& physical, const ProcessGroup& group, const DistributedBlock& block,
                   const Checkpoint& restart, IncompressibleFlow& flow, SteadyMarchClock& clock,
                   SteadyStateExtrapolation& extrapolation) {
  require_same_parameters(restart, physical);
  flow.velocity() = read_node_field(group, block, restart, "w");
  flow.pressure() = read_node_field(group, block, restart, "p").col(0);
  clock.restore(restart);
  restore_extrapolation(group, block, restart, extrapolation);
}

// Steady-state extrapolation (RRE) of the march towards its limit, undone if it made it worse.
// It works on the state, velocity (w) and pressure: this process's rows.
void offer_extrapolation(const CavityParams& params, bool local_dt, double time_unit,
                         IncompressibleFlow& flow, SteadyStateExtrapolation& extrapolation,
                         SteadyMarchClock& c, ProgressDisplay& progress) {
  if (!extrapolation.due(c.t / time_unit)) return;
  const Index nv = flow.velocity().size(), np = flow.pressure().size();
  Eigen::VectorXd packed(nv + np);
  packed.head(nv) = Eigen::Map<const Eigen::VectorXd>(flow.velocity().data(), nv);
  packed.tail(np) = flow.pressure();
  const auto action = extrapolation.offer(c.t / time_unit, packed, c.rate);
  if (action == SteadyStateExtrapolation::Action::None) return;
  Eigen::Map<Eigen::VectorXd>(flow.velocity().data(), nv) = packed.head(nv);
  flow.pressure() = packed.tail(np);
  if (local_dt) c.dt = flow.local_stable_dt(params.safety);  // the step for the new state
  progress.clear();
  if (action == SteadyStateExtrapolation::Action::Jumped)
    std::printf(
        "cavity: t = %7.2f  extrapolated towards the steady state (RRE over %d snapshots, "
        "residual %.3f)\n",
        c.t / time_unit, params.extrapolation.window + 1, extrapolation.last_residual());
  else
    std::printf(
        "cavity: t = %7.2f  the last extrapolation raised max|dv/dt|: undone, extrapolation "
        "off\n",
        c.t / time_unit);
  std::fflush(stdout);
}

// The march's record in the summary's parameters: its step limits and its settings.
Json march_parameters(const CavityParams& params, const IncompressibleFlow& flow,
                      const SteadyMarchClock& clock, double lid_dt, bool local_dt) {
  const double speed = std::abs(params.lid_velocity);
  return {{"solver", "march"},
          {"step_limit", local_dt ? "local" : "lid"},
          {"dt", clock.dt},
          {"dt_min", clock.dt_min},
          {"dt_max", clock.dt_max},
          {"dt_lid", lid_dt},
          {"steady_tol", params.steady_tol},
          {"max_time", params.max_time},
          {"extrapolation_interval", params.extrapolation.interval},
          {"extrapolation_window", params.extrapolation.window},
          {"step_limit_radii",
           {{"diffusion", flow.step_radii(speed).diffusion},
            {"advection", flow.local_radii().advection},
            {"advection_lid", flow.step_radii(speed).advection}}},
          {"scheme", time_scheme_name(params.flow.scheme)},
          {"pressure", params.flow.pressure == PressureMode::Direct ? "direct" : "iterate"}};
}

// The explicit march of IncompressibleFlow to max|dv/dt| L/U^2 < steady_tol. On several
// processes every step's rate, checks and signals are agreed over them, so all stop together.
SolveOutcome march_to_steady(const CavityParams& params, const CavityDomain& domain,
                             CavityState& state, RunRecord& record, VtkSeriesWriter& vtk,
                             const std::optional<Checkpoint>& restart) {
  SolveOutcome out;
  const double U = params.lid_velocity, speed = std::abs(U), nu = speed / params.re;
  const ProcessGroup& group = domain.group();
  const DistributedBlock& block = domain.block();
  const NodeSet& nodes = domain.row_nodes();
  const NodeSet piece = domain.piece();
  vtk.close_seams(domain.block(), domain.nodes());
  FlowParams fp = params.flow;
  fp.nu = nu;
  IncompressibleFlow flow(
      nodes, domain.operators(), domain.walls(),
      [&domain](Index i) { return domain.wall_velocity(i); }, fp, nullptr, domain.background(),
      domain.partition());
  const double lid_dt = flow.stable_dt(params.safety, speed);
  const bool local_dt = is_local_step_limit(params.step_limit, params.grading == Grading::Uniform);
  SteadyMarchClock clock(local_dt ? flow.local_stable_dt(params.safety) : lid_dt,
                         params.vtk_interval, params.checkpoint.interval);
  record.lap("operator_build");
  const double time_unit = 1.0 / speed;  // L / U: the series' times are in it
  // The closing frame is not written again when the loop's last one was at t.
  double last_vtk = -1.0;
  auto write_vtk = [&](double t) {
    if (!params.write_vtk || t == last_vtk) return;
    vtk.write(t / time_unit, piece, cavity_frame(domain, flow.velocity(), flow.pressure(), nu));
    last_vtk = t;
  };
  Fields previous = flow.velocity();
  SteadyStateExtrapolation extrapolation(params.extrapolation, group.comm);

  // Checkpoints at the end of a step: the state, the clocks and the extrapolation's snapshots;
  // the step size follows from the state (or is the lid's), so a restart continues exactly.
  const Json physical = cavity_march_physical(params, domain, fp, local_dt);
  auto save_checkpoint = [&] {
    Checkpoint cp("cavity", clock.t / time_unit, clock.steps, physical);
    clock.save(cp.history);
    // Each process writes its own rows, in node-set order: any process count restarts it.
    cp.node_fields["w"] = flow.velocity();
    cp.node_fields["p"] = Fields(flow.pressure());
    save_extrapolation(extrapolation, block.owned_count(), cp);
    write_checkpoint(group, block, params.out, cp);
  };
  if (restart) {
    restore_march(physical, group, block, *restart, flow, clock, extrapolation);
    clock.dt = local_dt ? flow.local_stable_dt(params.safety) : lid_dt;
    last_vtk = clock.t;  // the frame at the checkpoint's time is in the series
    print_restart("cavity", params.checkpoint, *restart, block.global_count);
  } else {
    write_vtk(0.0);
  }
  SteadyMarchSteps steps;
  steps.step = [&](SteadyMarchClock& c) {
    previous = flow.velocity();
    c.pressure_iterations += flow.step(c.t, c.dt);
  };
  steps.check = [&](const SteadyMarchClock& c) {
    check_fields(flow.velocity(), nodes, {"u", "v"}, c.steps, c.t, 1e3 * speed, "reduce --safety");
  };
  steps.measure = [&](SteadyMarchClock& c) {
    c.rate = (flow.velocity() - previous).cwiseAbs().maxCoeff() / (c.dt * speed * speed);
    if (group.size > 1) c.rate = group.max(c.rate);
    if (local_dt) {
      c.dt = flow.local_stable_dt(params.safety);
      c.dt_min = std::min(c.dt_min, c.dt);
      c.dt_max = std::max(c.dt_max, c.dt);
    }
  };
  steps.report = [&](const SteadyMarchClock& c) {
    std::printf("cavity: t = %7.2f  step %7ld  max|dv/dt| %.3e  max|div v| %.2e\n", c.t / time_unit,
                c.steps, c.rate, flow.max_divergence());
    std::fflush(stdout);
  };
  steps.write_vtk = write_vtk;
  steps.after_step = [&](SteadyMarchClock& c, ProgressDisplay& progress) {
    offer_extrapolation(params, local_dt, time_unit, flow, extrapolation, c, progress);
  };
  steps.save_checkpoint = save_checkpoint;
  const SteadyMarch march{"cavity",
                          time_unit,
                          params.max_time,
                          params.steady_tol,
                          params.vtk_interval,
                          5.0,
                          params.checkpoint.interval,
                          step_agreement(group)};
  out = march_outcome(march_to_steady_state(record, march, steps, clock), clock, time_unit);
  write_vtk(clock.t);
  state.w = flow.velocity();
  state.p = flow.pressure();
  out.parameters = march_parameters(params, flow, clock, lid_dt, local_dt);
  out.metrics = {{"pressure_iterations", clock.pressure_iterations},
                 {"extrapolations", extrapolation.jumps()},
                 {"predictor_seconds", flow.timings().predictor},
                 {"projection_seconds", flow.timings().projection}};
  return out;
}

std::vector<CenterlineTable> reference_tables(const CavityParams& params) {
  const std::filesystem::path dir =
      params.reference_dir.empty() ? reference_directory() : params.reference_dir;
  std::vector<CenterlineTable> refs;
  if (std::abs(params.re - 100.0) < 1e-9)
    refs.push_back(read_centerline_table(dir / "ghia1982_re100.csv"));
  if (std::abs(params.re - 1000.0) < 1e-9) {
    refs.push_back(read_centerline_table(dir / "ghia1982_re1000.csv"));
    refs.push_back(read_centerline_table(dir / "erturk2005_re1000.csv"));
  }
  return refs;
}

// Centrelines in the +x convention (mirror x for a lid moving in -x), deviations from the
// tables, extrema; the CSV profiles.
void centerline_results(const CavityParams& params, const CavityDomain& domain,
                        const CavityState& state, const std::vector<CenterlineTable>& refs,
                        CavityResult& result, Json& dev) {
  const double U = params.lid_velocity, speed = std::abs(U);
  const DistributedProfile vertical(grid_line_profile(domain.nodes(), 0, 0.5), domain.group(),
                                    domain.block());  // x = 0.5: u(y)
  const DistributedProfile horizontal(grid_line_profile(domain.nodes(), 1, 0.5), domain.group(),
                                      domain.block());  // y = 0.5: v(x)
  const double sign = U > 0 ? 1.0 : -1.0;
  const Fields final_velocity = domain.total_velocity(state.w);
  std::vector<double> uy = vertical.sample(final_velocity.col(0)),
                      vx = horizontal.sample(final_velocity.col(1));
  const std::vector<double>& ys = vertical.line().s;
  std::vector<double> xs = horizontal.line().s;
  for (double& val : uy) val *= sign / speed;
  for (double& val : vx) val /= speed;
  if (U < 0) {
    std::reverse(vx.begin(), vx.end());
    for (double& x : xs) x = 1.0 - x;
    std::reverse(xs.begin(), xs.end());
  }
  CsvTable cu({"y", "u"}, {"meshfree cavity: u/U on x = 0.5 (lid moving in +x convention)"});
  for (std::size_t k = 0; k < uy.size(); ++k) cu.add_row({ys[k], uy[k]});
  CsvTable cv({"x", "v"}, {"meshfree cavity: v/U on y = 0.5 (lid moving in +x convention)"});
  for (std::size_t k = 0; k < vx.size(); ++k) cv.add_row({xs[k], vx[k]});
  domain.group().on_root([&] {
    cu.write(params.out / "centerline_u.csv");
    cv.write(params.out / "centerline_v.csv");
  });
  dev = Json::array();
  for (const auto& ref : refs) {
    const std::vector<double> ui = interpolate_profile(ys, uy, ref.y);
    const std::vector<double> vi = interpolate_profile(xs, vx, ref.x);
    ProfileDeviation d{ref.source, 0.0, 0.0};
    for (std::size_t k = 0; k < ui.size(); ++k)
      d.max_u = std::max(d.max_u, std::abs(ui[k] - ref.u[k]));
    for (std::size_t k = 0; k < vi.size(); ++k)
      d.max_v = std::max(d.max_v, std::abs(vi[k] - ref.v[k]));
    result.deviations.push_back(d);
    dev.push_back({{"source", d.source},
                   {"max_abs_u", d.max_u},
                   {"max_abs_v", d.max_v},
                   {"points", ref.y.size()}});
  }
  const ProfileExtremum umin = profile_extremum(ys, uy, false),
                        vmax = profile_extremum(xs, vx, true),
                        vmin = profile_extremum(xs, vx, false);
  result.y_u_min = umin.s;
  result.u_min = umin.value;
  result.x_v_max = vmax.s;
  result.v_max = vmax.value;
  result.x_v_min = vmin.s;
  result.v_min = vmin.value;
  result.u_centerline = uy;
  result.v_centerline = vx;
}

}  // namespace

static CavityResult run_cavity_steps(CaseRun& run, const CavityParams& params) {
  const ProcessGroup& group = run.group();
  RunRecord& record = run.record();
  CavityResult result;
  const double speed = std::abs(params.lid_velocity), nu = speed / params.re;
  const std::vector<CenterlineTable> refs = reference_tables(params);
  record.lap("setup");

  // 1-2. Nodes, operators and the solve: Newton on the steady equations (grid-sequenced, so
  // the domain is the finest level's at the end) or the march to steady state.
  std::unique_ptr<CavityDomain> domain;
  CavityState state;
  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "cavity");
  VtkSeriesWriter vtk(params.out, "cavity", params.vtk_cells, restart_time(restart), &group);
  SolveOutcome outcome;
  if (params.solver == SteadySolver::Newton) {
    outcome = record.run([&] { return solve_newton(params, group, domain, state, record); });
  } else {
    domain = std::make_unique<CavityDomain>(params, params.n, group);
    outcome = march_to_steady(params, *domain, state, record, vtk, restart);
  }
  record.summary()["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  if (params.solver == SteadySolver::Newton && params.write_vtk) {
    vtk.close_seams(domain->block(), domain->nodes());
    vtk.write(0.0, domain->piece(), cavity_frame(*domain, state.w, state.p, nu));
  }
  result.steady = outcome.steady;
  result.time = outcome.time;
  result.steps = outcome.steps;

  // 3. Centrelines, deviations, extrema and the summary.
  Json dev;
  centerline_results(params, *domain, state, refs, result, dev);
  Json& s = record.summary();
  record_steady_outcome(
      s, outcome,
      {{"re", params.re},
       {"n", params.n},
       {"grading", grading_name(params.grading)},
       {"nodes", domain->nodes().size()},
       {"lid_velocity", params.lid_velocity},
       {"nu", nu},
       {"wall_pressure", params.flow.wall_pressure == WallPressure::Momentum ? "momentum" : "zero"},
       {"corner_singularity", params.subtract_corner_singularity ? "subtract" : "none"},
       {"method", method_json(domain->method(), domain->engine())},
       {"out", params.out.string()}},
      {{"max_divergence", domain->max_divergence(state.w)},
       {"deviation", dev},
       {"u_min", result.u_min},
       {"y_u_min", result.y_u_min},
       {"v_max", result.v_max},
       {"x_v_max", result.x_v_max},
       {"v_min", result.v_min},
       {"x_v_min", result.x_v_min}});
  s["processes"] = processes_json(group, domain->block());
  for (const auto& d : result.deviations)
    if (group.is_root())
      std::printf("cavity: deviation from %s: max |u| %.4f, max |v| %.4f\n", d.source.c_str(),
                  d.max_u, d.max_v);
  // A converged solve can still be no cavity flow: where the operators leave a pressure mode
  // uncontrolled (a near-singular pressure coupling, docs/methods.md) Newton converges to a
  // field faster than the lid. A cavity flow stays below the lid speed, so 1.5 |U| fails the run.
  const Fields v = domain->total_velocity(state.w);
  double local_speed = 0.0;
  for (Index i = 0; i < domain->rows(); ++i)
    local_speed = std::max(local_speed, v.row(i).head<2>().norm());
  const double max_speed = group.max(local_speed);
  s["metrics"]["max_speed"] = max_speed;
  const double lid = std::abs(params.lid_velocity);
  record.run([&] {
    if (!(max_speed <= kCavitySpeedBound * lid)) {
      std::ostringstream msg;
      msg << "cavity: the solution's max |v| is " << max_speed << ", " << max_speed / lid
          << " times the lid speed (bound " << kCavitySpeedBound
          << "): no cavity flow is faster than its lid, so the discrete problem is ill-posed with "
             "this method on "
             "these nodes (the output is kept for inspection)";
      throw RunError(msg.str());
    }
    return 0;
  });
  return result;
}

CavityResult run_cavity(const CavityParams& params) {
  return run_case("cavity", params, [&](CaseRun& run) { return run_cavity_steps(run, params); });
}

}  // namespace meshfree
