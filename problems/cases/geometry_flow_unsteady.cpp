#include "problems/cases/geometry_flow_unsteady.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "core/common/errors.hpp"
#include "output/checkpoint.hpp"
#include "output/csv_writer.hpp"
#include "problems/cases/flow_steps.hpp"
#include "problems/common/flow_march.hpp"
#include "problems/common/run_record.hpp"
#include "problems/common/shedding.hpp"

namespace meshfree {

namespace {

// forces.csv: the march's record, a row per step.
void write_forces(const GeometryFlowParams& params, const FlowMarchRecord& r) {
  CsvTable csv({"t", "drag", "lift", "c_d", "c_l", "delta_p"},
               {"meshfree flow: the force on --force-part and the probes' pressure difference "
                "after every step; nan where not measured"});
  const double scale = coefficient_scale(params);
  for (std::size_t k = 0; k < r.t.size(); ++k)
    csv.add_row({r.t[k], r.drag[k], r.lift[k], scale * r.drag[k], scale * r.lift[k], r.delta_p[k]});
  csv.write(params.out / "forces.csv");
}

// What the unsteady march computes with: a restart must give the same (its length included:
// the steps are t_end / ceil(t_end / dt); the method with its options, which make the operators).
Json march_parameters(const GeometryFlowParams& params, const WeightEngine& engine) {
  return {{"geometry", params.geometry.string()},
          {"nu", params.nu},
          {"method", method_json(params.method, engine)},
          {"seed", params.seed},
          {"force_part", params.force_part},
          {"probes", params.probes},
          {"t_end", params.t_end},
          {"dt", params.dt},
          {"safety", params.safety},
          {"scheme", params.scheme},
          {"disturbance", params.disturbance},
          {"hyperviscosity", params.hyperviscosity},
          {"wall_pressure_smoothing", params.wall_pressure_smoothing},
          {"frames", params.frames}};
}

// A restart's state and record from its checkpoint, after checking its parameters.
void restore_march(const Checkpoint& cp, const Json& physical, const FlowDomain& d,
                   Eigen::VectorXd& x, FlowMarchRecord& r, NewtonReport& steady) {
  require_same_parameters(cp, physical);
  const auto state = cp.arrays.find("state");
  if (state == cp.arrays.end() || state->second.size() != x.size())
    throw InputError("invalid parameter --restart: its state is not one of these " +
                     std::to_string(d.nodes.size()) + " nodes");
  x = Eigen::Map<const Eigen::VectorXd>(state->second.data(), x.size());
  const Json& h = cp.history;
  r.t = h.at("t").get<std::vector<double>>();
  r.drag = h.at("drag").get<std::vector<double>>();
  r.lift = h.at("lift").get<std::vector<double>>();
  r.delta_p = h.at("delta_p").get<std::vector<double>>();
  steady.converged = true;
  steady.reason = "the restart's start";
  steady.iterations = h.at("steady_newton_iterations").get<int>();
}

// The march's parameters from the options (a restart's first step and the checkpoints).
FlowMarchParams march_params(const GeometryFlowParams& params, const FlowDomain& d, int part,
                             const std::optional<Checkpoint>& restart) {
  FlowMarchParams mp;
  mp.first_step = restart ? restart->step : 0;
  mp.checkpoint_interval = params.checkpoint.interval;
  mp.nu = params.nu;
  mp.t_end = params.t_end;
  mp.dt = params.dt;
  mp.safety = params.safety;
  mp.scheme = time_scheme_from_name(params.scheme);
  mp.force_part = part;
  if (params.probes.size() >= 4)
    mp.probes = Eigen::Map<const Eigen::Matrix2Xd>(params.probes.data(), 2, 2);
  mp.hyperviscosity = params.hyperviscosity;
  mp.wall_smoothing = params.wall_pressure_smoothing;
  mp.speed_bound = 1.5 * d.speed;  // the wake's peak speed stays below (measured on DFG 2D-2)
  mp.frames = params.write_vtk ? params.frames : 0;
  return mp;
}

// summary.json's parameters and metrics: the shedding figures of the force coefficients (of the
// forces without a reference speed) over t >= measure_from, the march's record and the last
// step's measures; printed as well.
GeometryFlowResult unsteady_summary(RunRecord& record, const GeometryFlowParams& params,
                                    const FlowDomain& d, const Json& physical,
                                    const FlowMarchRecord& r, const FlowMeasures& m,
                                    const NewtonReport& steady,
                                    const std::optional<Checkpoint>& restart) {
  // The shedding figures of the coefficients (of the forces without a reference speed).
  const double scale = params.reference_speed > 0.0 ? coefficient_scale(params) : 1.0;
  std::vector<double> cd(r.drag), cl(r.lift);
  for (double& c : cd) c *= scale;
  for (double& c : cl) c *= scale;
  const double from = params.measure_from > 0.0 ? params.measure_from : 0.5 * params.t_end;
  const SheddingFigures sf =
      shedding_figures(r.t, cd, cl, from, params.reference_speed, params.reference_length);
  GeometryFlowResult out = flow_result(d, m);
  out.converged = true;
  Json& s = record.summary();
  s["parameters"] = flow_parameters(params);
  for (const auto& [key, value] : physical.items()) s["parameters"][key] = value;
  s["parameters"]["dt_taken"] = r.dt;
  s["parameters"]["measure_from"] = from;
  Json& metrics = s["metrics"];
  auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  metrics = cycle_json(0, out.nodes, steady, m);
  metrics["c_d_max"] = number(sf.drag_max);
  metrics["c_l_max"] = number(sf.lift_max);
  metrics["c_l_min"] = number(sf.lift_min);
  metrics["c_d_mean"] = number(sf.drag_mean);
  metrics["st"] =
      sf.periods >= 2 && params.reference_speed > 0.0 ? number(sf.strouhal) : Json(nullptr);
  metrics["lift_periods"] = sf.periods;
  metrics["lift_period"] = sf.periods >= 2 ? number(sf.period) : Json(nullptr);
  metrics["amplitude_drift"] = number(sf.amplitude_drift);
  metrics["settled"] = sf.settled;
  metrics["steps"] = r.steps;
  metrics["dt"] = r.dt;
  metrics["explicit_limit"] = r.limit;
  metrics["max_divergence"] = r.max_divergence;
  metrics["timings"] = {{"predictor", r.timings.predictor}, {"projection", r.timings.projection}};
  metrics["walls"] = d.walls.size();
  metrics["outflow"] = d.outflow.size();
  s["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  std::printf("flow: %ld nodes, %ld steps of %.4g to t = %.4g\n", long(out.nodes), r.steps, r.dt,
              params.t_end);
  std::printf("over t >= %.4g: %s max %.5g %s max %.5g", from,
              params.reference_speed > 0.0 ? "c_D" : "drag", sf.drag_max,
              params.reference_speed > 0.0 ? "c_L" : "lift", sf.lift_max);
  if (sf.periods >= 2)
    std::printf(" St %.5f (%d lift periods, amplitude drift %.2g: %s)\n", sf.strouhal, sf.periods,
                sf.amplitude_drift, sf.settled ? "settled" : "not settled");
  else
    std::printf(" (the lift has %s)\n", sf.periods == 1 ? "one period" : "no periods");
  std::fflush(stdout);
  return out;
}

}  // namespace

// The unsteady run: the steady state on the generated nodes (Newton, as a steady run's cycle 0),
// disturbed in the wake (or a restart's state), marched to t_end, forces.csv and the summary.
GeometryFlowResult unsteady_flow_steps(CaseRun& run, const GeometryFlowParams& params) {
  refuse_unused(run.group().size > 1, "--t-end", params.t_end,
                "the unsteady flow marches on one process (yet), not on " +
                    std::to_string(run.group().size) +
                    "; the steady flow (no --t-end) runs "
                    "distributed");
  RunRecord& record = run.record();
  FillParams fill;
  FlowDomain d = generated_flow_domain(params, fill);
  record.lap("setup");
  auto engine = make_engine(params.method, 2);
  const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  const Operators ops = build_operators(d.nodes, *engine, wanted);
  record.lap("operator_build");
  const int part =
      params.force_part.empty() ? -1 : d.geometry.domain->part_index(params.force_part);
  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "flow");
  const Json physical = march_parameters(params, *engine);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * d.nodes.size());
  FlowMarchRecord r;
  NewtonReport steady;  // the start's Newton solve (a restart's: its step count)
  if (restart) {
    restore_march(*restart, physical, d, x, r, steady);
    print_restart("flow", params.checkpoint, *restart, long(d.nodes.size()));
  } else {
    const FlowRows rows = flow_rows(run.group(), d, *engine, ops);
    steady = solve_flow(record, run.group(), params, d, rows, x, true).steps.steps.back().report;
    if (part >= 0 && params.reference_length > 0.0)
      disturb_wake(d, part, params.reference_length, params.disturbance, x);
  }
  record.lap("steady_start");
  const FlowMarchParams mp = march_params(params, d, part, restart);
  std::optional<VtkSeriesWriter> vtk;
  if (params.write_vtk) {
    vtk.emplace(params.out, "flow", params.vtk_cells, restart_time(restart));
    const std::shared_ptr<const Domain> domain = d.geometry.domain;
    vtk->set_domain([domain](const Eigen::Vector3d& p) { return domain->contains(p); });
  }
  auto save_checkpoint = [&](double t, long step, const Eigen::VectorXd& state,
                             const FlowMarchRecord& now) {
    Checkpoint cp("flow", t, step, physical);
    cp.history = {{"t", now.t},
                  {"drag", now.drag},
                  {"lift", now.lift},
                  {"delta_p", now.delta_p},
                  {"steady_newton_iterations", steady.iterations}};
    cp.arrays["state"] = state;
    write_checkpoint(params.out, cp);
  };
  // An IMEX march writes no checkpoints (not even at an interruption): it would not restart bit
  // for bit (GeometryFlowParams::validate refuses them).
  const CheckpointWriter checkpoints =
      is_imex(mp.scheme) ? CheckpointWriter{} : CheckpointWriter(save_checkpoint);
  record.run([&] {
    try {
      march_flow(
          d, ops, mp, x,
          [&](double t, const Eigen::VectorXd& state) {
            if (vtk) write_flow_frame(*vtk, t, d, flow_fields(d, ops, state));
          },
          checkpoints, r);
    } catch (const RunError&) {
      write_forces(params, r);  // the steps before a divergence or an interruption
      throw;
    }
    return 0;
  });
  record.lap("march");
  write_forces(params, r);
  const FlowFields f = flow_fields(d, ops, x);
  const FlowMeasures m = measure_flow(params, d, ops, f);
  return unsteady_summary(record, params, d, physical, r, m, steady, restart);
}

}  // namespace meshfree
