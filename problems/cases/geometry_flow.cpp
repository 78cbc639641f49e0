#include "problems/cases/geometry_flow.hpp"

#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "adapt/domain_nodes.hpp"
#include "adapt/solution_transfer.hpp"
#include "core/common/errors.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/flow/steady_flow_system.hpp"
#include "core/nodes/poisson_fill.hpp"
#include "core/operators/rbf_interpolation.hpp"
#include "core/solvers/newton_continuation.hpp"
#include "output/checkpoint.hpp"
#include "output/csv_writer.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/flow_domain.hpp"
#include "problems/common/flow_march.hpp"
#include "problems/common/shedding.hpp"

namespace meshfree {

namespace {

// InputError unless the geometry is one the flow takes: 2D, a flow condition on every part, the
// force part one of its parts.
void check_flow_geometry(const Geometry& g, const GeometryFlowParams& params) {
  const std::string where = "geometry " + params.geometry.string();
  if (g.domain->dim() != 2) throw InputError(where + ": the flow case takes 2D domains (yet)");
  if (g.conditions.empty())
    throw InputError(where +
                     ": the flow needs a [boundary] table (wall, inflow, outflow per part)");
  for (std::size_t k = 0; k < g.conditions.size(); ++k)
    if (!g.conditions[k].is_flow())
      throw InputError(where + ", [boundary], " + g.domain->part_names()[k] +
                       ": type = " + condition_type_name(g.conditions[k].type) +
                       ": the flow takes wall, inflow or outflow");
  if (!params.force_part.empty() && g.domain->part_index(params.force_part) < 0)
    throw InputError("--force-part = " + params.force_part +
                     ": no part of the domain has that name");
}

// The generated nodes with their conditions; their count bounded by --max-nodes and by the
// nodes whose Newton solve (the sparse LU of the coupled Jacobian) fits in memory (`bound`).
FlowDomain generated_flow_domain(const GeometryFlowParams& params, FillParams& fill) {
  FlowDomain d;
  d.geometry = params.read();
  fill.seed = params.seed;
  const double fitting = max_nodes_fitting(2, MemoryModel::SteadyNewton, true);
  bound_fill(fill, params.max_nodes,
             memory_share * machine_memory_bytes() / std::max(fitting, 1.0));
  d.nodes = fill_domain(*d.geometry.domain, d.geometry.spacing(), fill);
  apply_flow_conditions(d);
  return d;
}

// The velocity (u, v) and pressure of a solve, with the velocity's first derivatives.
struct FlowFields {
  Eigen::VectorXd u, v, p, ux, uy, vx, vy;
  Eigen::VectorXd vorticity() const { return vx - uy; }
};

// What one solve measured (NaN where not asked for).
struct FlowMeasures {
  double drag = NAN, lift = NAN, drag_coefficient = NAN, lift_coefficient = NAN;
  std::vector<double> probe_pressure;
  double pressure_difference = NAN, recirculation_length = NAN;
};

struct FlowSolve {
  ContinuationResult steps;
  double nu0 = 0.0;  // the continuation's first viscosity
};

// Newton on d's nodes from x (the unknowns u, v, p, node-major per field). From rest (first)
// a continuation in the viscosity from nu0 = U L (a Reynolds number of one) down to nu, each
// solve from the last: the parameter is nu0 / nu_current, from 1 to nu0 / nu; from a state
// transferred onto refined nodes one solve at nu, and from rest again if that one fails.
FlowSolve solve_flow(RunRecord& record, const GeometryFlowParams& params, const FlowDomain& d,
                     const Operators& ops, Eigen::VectorXd& x, bool first) {
  FlowParams fp;
  fp.nu = params.nu;
  SteadyFlowSystem system(
      d.nodes, ops, d.walls, [&d](Index i) { return d.wall_velocity[static_cast<std::size_t>(i)]; },
      fp, nullptr, nullptr, {}, d.outflow);
  const Eigen::Vector3d extent = d.geometry.domain->hi() - d.geometry.domain->lo();
  const double speed = d.speed > 0.0 ? d.speed : 1.0, length = extent.head(2).minCoeff();
  system.set_residual_scales(speed, speed * speed / length, 1.0);
  if (params.pressure_stabilisation > 0.0)
    system.set_pressure_stabilisation(params.pressure_stabilisation, speed,
                                      params.wall_pressure_smoothing);
  NewtonSolver newton(PETSC_COMM_SELF, system, params.newton);
  FlowSolve s;
  s.nu0 = std::max(params.nu, speed * length);
  const double target = s.nu0 / params.nu, start = first ? 1.0 : target;
  s.steps = record.run([&] {
    return solve_with_continuation(
        newton, x, [&](double q) { system.set_viscosity(s.nu0 / q); }, start, target, 4.0,
        params.newton.max_solves, "flow");
  });
  if (!first && !s.steps.at_target()) {
    std::printf("flow: Newton from the transferred state did not converge (%s); again from rest\n",
                s.steps.steps.empty() ? "no solve" : s.steps.steps.back().report.reason.c_str());
    x.setZero();
    return solve_flow(record, params, d, ops, x, true);
  }
  if (!s.steps.at_target()) throw RunError(continuation_failure("flow", target, s.steps));
  return s;
}

FlowFields flow_fields(const FlowDomain& d, const Operators& ops, const Eigen::VectorXd& x) {
  const Index n = d.nodes.size();
  FlowFields f;
  f.u = x.segment(0, n);
  f.v = x.segment(n, n);
  f.p = x.segment(2 * n, n);
  const SparseMatrix &dx = ops.get(Op::Dx), &dy = ops.get(Op::Dy);
  f.ux = dx * f.u;
  f.uy = dy * f.u;
  f.vx = dx * f.v;
  f.vy = dy * f.v;
  return f;
}

FlowMeasures measure_flow(const GeometryFlowParams& params, const FlowDomain& d,
                          const Operators& ops, const FlowFields& f) {
  FlowMeasures m;
  if (!params.force_part.empty()) {
    const int part = d.geometry.domain->part_index(params.force_part);
    const Eigen::Vector2d force = PartTraction(d, part, ops).force(f.u, f.v, f.p, params.nu);
    m.drag = force.x();
    m.lift = force.y();
    if (params.reference_speed > 0.0) {
      const double scale =
          2.0 / (params.reference_speed * params.reference_speed * params.reference_length);
      m.drag_coefficient = scale * m.drag;
      m.lift_coefficient = scale * m.lift;
    }
  }
  if (!params.probes.empty()) {
    const Eigen::Map<const Eigen::MatrixXd> points(params.probes.data(), 2,
                                                   Index(params.probes.size() / 2));
    const Eigen::VectorXd at = rbf_interpolation_matrix(d.nodes, points, 3) * f.p;
    m.probe_pressure.assign(at.data(), at.data() + at.size());
    if (m.probe_pressure.size() >= 2)
      m.pressure_difference = m.probe_pressure[0] - m.probe_pressure[1];
  }
  if (!params.wake_axis.empty())
    m.recirculation_length = recirculation_length(d.nodes, f.u, f.v, params.wake_axis);
  return m;
}

// A frame of flow.pvd at `time` (the cycle of a steady run, t of an unsteady one).
void write_flow_frame(VtkSeriesWriter& vtk, double time, const FlowDomain& d, const FlowFields& f) {
  PointFields fields;
  Eigen::MatrixXd velocity(2, d.nodes.size());
  velocity.row(0) = f.u.transpose();
  velocity.row(1) = f.v.transpose();
  Eigen::VectorXi part(d.nodes.size());
  for (Index i = 0; i < d.nodes.size(); ++i) part[i] = d.nodes.tag(i).part;
  fields.vectors.emplace_back("velocity", velocity);
  fields.scalars.emplace_back("p", f.p);
  fields.scalars.emplace_back("vorticity", f.vorticity());
  fields.integers.emplace_back("part", part);
  vtk.write(time, d.nodes, fields);
}

// The refinement indicator: eta_i = h_i |grad omega|_i, the change of the vorticity (the
// velocity's gradient) across a node's spacing, the size of the error of the wall shear that
// the traction integrates: large in the boundary layers and the wake's shear layers. (Measured
// on the DFG channel against h^2 |grad omega|, h^3 |grad omega|, h |omega| and h^2 |L w|: the
// closest c_D and c_L per node; docs/geometry.md.)
Eigen::VectorXd vorticity_indicator(const FlowDomain& d, const Operators& ops,
                                    const FlowFields& f) {
  const Eigen::VectorXd w = f.vorticity();
  const Eigen::VectorXd wx = ops.get(Op::Dx) * w, wy = ops.get(Op::Dy) * w;
  Eigen::VectorXd eta(d.nodes.size());
  for (Index i = 0; i < d.nodes.size(); ++i) eta[i] = d.nodes.spacing(i) * std::hypot(wx[i], wy[i]);
  return eta;
}

// The indicator's value above which the refine_fraction of the nodes lies.
double refine_threshold(const Eigen::VectorXd& eta, double refine_fraction) {
  std::vector<double> sorted(eta.data(), eta.data() + eta.size());
  const std::size_t k =
      static_cast<std::size_t>(std::floor((1.0 - refine_fraction) * double(sorted.size() - 1)));
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(k), sorted.end());
  return sorted[k];
}

// The solve's state moved onto refined nodes (adapt/solution_transfer: the nodes that stay keep
// their values, new ones are interpolated), the walls' velocities as prescribed.
Eigen::VectorXd transfer_state(const FlowDomain& from, const FlowFields& f, const FlowDomain& to) {
  const SparseMatrix t = transfer_matrix(from.nodes, to.nodes);
  const Index n = to.nodes.size();
  Eigen::VectorXd x(3 * n);
  x.segment(0, n) = t * f.u;
  x.segment(n, n) = t * f.v;
  x.segment(2 * n, n) = t * f.p;
  for (Index i : to.walls) {
    x[i] = to.wall_velocity[static_cast<std::size_t>(i)].x();
    x[n + i] = to.wall_velocity[static_cast<std::size_t>(i)].y();
  }
  return x;
}

std::vector<double> viscosities(const FlowSolve& s) {
  std::vector<double> out;
  for (const ContinuationStep& step : s.steps.steps) out.push_back(s.nu0 / step.parameter);
  return out;
}

CsvTable cycles_table() {
  return CsvTable(
      {"cycle", "nodes", "newton_iterations", "drag", "lift", "c_d", "c_l", "delta_p", "l_a"},
      {"meshfree flow: one row per solve (cycle 0 on the generated nodes, then one "
       "per refinement); nan where not measured"});
}

Json cycle_json(int cycle, Index nodes, const NewtonReport& report, const FlowMeasures& m) {
  auto number = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
  return {{"cycle", cycle},
          {"nodes", nodes},
          {"newton_iterations", report.iterations},
          {"drag", number(m.drag)},
          {"lift", number(m.lift)},
          {"c_d", number(m.drag_coefficient)},
          {"c_l", number(m.lift_coefficient)},
          {"delta_p", number(m.pressure_difference)},
          {"l_a", number(m.recirculation_length)}};
}

void print_cycle(const GeometryFlowParams& params, int cycle, Index nodes,
                 const NewtonReport& report, const FlowMeasures& m) {
  std::printf("flow: cycle %d, %ld nodes, Newton %s in %d steps\n", cycle, static_cast<long>(nodes),
              report.converged ? "converged" : "did not converge", report.iterations);
  if (!params.force_part.empty() && std::isfinite(m.drag_coefficient))
    std::printf("force on %s: drag %.8g lift %.8g; c_D %.6f c_L %.6f\n", params.force_part.c_str(),
                m.drag, m.lift, m.drag_coefficient, m.lift_coefficient);
  else if (!params.force_part.empty())
    std::printf("force on %s: drag %.8g lift %.8g\n", params.force_part.c_str(), m.drag, m.lift);
  if (m.probe_pressure.size() >= 2)
    std::printf("pressure difference between the first two probes %.6f\n", m.pressure_difference);
  if (std::isfinite(m.recirculation_length))
    std::printf("recirculation length %.6f\n", m.recirculation_length);
  std::fflush(stdout);
}

// The refined nodes of the next cycle, with their conditions: the refine_fraction of the nodes
// with the largest vorticity indicator ask for a finer level. RunError beyond fill's bound.
FlowDomain refine_flow_domain(DomainNodes& refinement, const FlowDomain& d, const Operators& ops,
                              const FlowFields& f, const GeometryFlowParams& params,
                              const FillParams& fill, int next_cycle) {
  const Eigen::VectorXd eta = vorticity_indicator(d, ops, f);
  refinement.adapt(eta, refine_threshold(eta, params.refine_fraction), -INFINITY);
  FlowDomain refined;
  refined.geometry = d.geometry;
  refined.nodes = refinement.node_set();
  if (refined.nodes.size() > fill.max_nodes)
    throw RunError("refinement cycle " + std::to_string(next_cycle) + " would have " +
                   std::to_string(refined.nodes.size()) + " nodes, more than " + fill.bound + " (" +
                   std::to_string(fill.max_nodes) + ")");
  apply_flow_conditions(refined);
  return refined;
}

// What each solve leaves: a frame of flow.pvd, a row of cycles.csv (rewritten, so that a failed
// run keeps the cycles before it), an entry of the summary's cycles and the progress lines.
struct CycleOutput {
  std::optional<VtkSeriesWriter> vtk;
  CsvTable table = cycles_table();
  Json rows = Json::array();

  CycleOutput(const GeometryFlowParams& params, const FlowDomain& d) {
    if (!params.write_vtk) return;
    vtk.emplace(params.out, "flow", params.vtk_cells);
    const std::shared_ptr<const Domain> domain = d.geometry.domain;
    vtk->set_domain([domain](const Eigen::Vector3d& x) { return domain->contains(x); });
  }
  void write(const GeometryFlowParams& params, int cycle, const FlowDomain& d, const FlowFields& f,
             const NewtonReport& report, const FlowMeasures& m) {
    if (vtk) write_flow_frame(*vtk, double(cycle), d, f);
    table.add_row({double(cycle), double(d.nodes.size()), double(report.iterations), m.drag, m.lift,
                   m.drag_coefficient, m.lift_coefficient, m.pressure_difference,
                   m.recirculation_length});
    table.write(params.out / "cycles.csv");
    rows.push_back(cycle_json(cycle, d.nodes.size(), report, m));
    print_cycle(params, cycle, d.nodes.size(), report, m);
  }
};

// summary.json's parameters and metrics (the last solve's, with every cycle's), and the result.
GeometryFlowResult flow_summary(RunRecord& record, const GeometryFlowParams& params,
                                const FlowDomain& d, const FlowSolve& solve, const FlowMeasures& m,
                                const Json& cycle_rows, int newton_iterations) {
  const NewtonReport& report = solve.steps.steps.back().report;
  GeometryFlowResult r;
  r.nodes = d.nodes.size();
  r.converged = report.converged;
  r.newton_iterations = newton_iterations;
  r.drag = m.drag;
  r.lift = m.lift;
  r.drag_coefficient = m.drag_coefficient;
  r.lift_coefficient = m.lift_coefficient;
  r.probe_pressure = m.probe_pressure;
  if (std::isfinite(m.recirculation_length)) r.recirculation_length = m.recirculation_length;
  Json& s = record.summary();
  s["parameters"] = {{"geometry", params.geometry.string()},
                     {"nu", params.nu},
                     {"method", params.method.method},
                     {"force_part", params.force_part},
                     {"reference_speed", params.reference_speed},
                     {"reference_length", params.reference_length},
                     {"seed", params.seed},
                     {"adapt_cycles", params.adapt_cycles},
                     {"refine_fraction", params.refine_fraction},
                     {"out", params.out.string()}};
  Json& metrics = s["metrics"];
  metrics = cycle_json(params.adapt_cycles, r.nodes, report, m);
  metrics["walls"] = d.walls.size();
  metrics["outflow"] = d.outflow.size();
  metrics["newton"] = {{"converged", report.converged},
                       {"reason", report.reason},
                       {"iterations", report.iterations},
                       {"residuals", report.residuals},
                       {"continuation_viscosities", viscosities(solve)}};
  metrics["probe_pressure"] = m.probe_pressure;
  metrics["cycles"] = cycle_rows;
  if (!report.converged)
    throw RunError("Newton did not converge (" + report.reason + ", " +
                   std::to_string(report.iterations) + " steps)");
  return r;
}

// The solve -> estimate -> refine loop (deal.II's step-6 on the flow): cycle 0 solves on the
// generated nodes; each further cycle refines (refine_flow_domain), rebuilds the operators and
// solves again from the transferred state.
GeometryFlowResult geometry_flow_steps(CaseRun& run, const GeometryFlowParams& params) {
  RunRecord& record = run.record();
  FillParams fill;
  FlowDomain d = generated_flow_domain(params, fill);
  DomainNodes refinement(d.geometry.domain, d.nodes, params.adapt_cycles);
  record.lap("setup");
  auto engine = make_engine(params.method, 2);
  const Op wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  CycleOutput output(params, d);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * d.nodes.size());
  FlowMeasures m;
  FlowSolve solve;
  int newton_iterations = 0;
  for (int cycle = 0;; ++cycle) {
    const Operators ops = build_operators(d.nodes, *engine, wanted);
    record.lap("operator_build");
    solve = solve_flow(record, params, d, ops, x, cycle == 0);
    const NewtonReport& report = solve.steps.steps.back().report;
    newton_iterations += report.iterations;
    const FlowFields f = flow_fields(d, ops, x);
    m = measure_flow(params, d, ops, f);
    output.write(params, cycle, d, f, report, m);
    record.lap("output");
    if (cycle == params.adapt_cycles) break;
    FlowDomain refined = refine_flow_domain(refinement, d, ops, f, params, fill, cycle + 1);
    x = transfer_state(d, f, refined);
    d = std::move(refined);
    record.lap("refinement");
  }
  return flow_summary(record, params, d, solve, m, output.rows, newton_iterations);
}

// forces.csv: the march's record, a row per step.
void write_forces(const GeometryFlowParams& params, const FlowMarchRecord& r) {
  CsvTable csv({"t", "drag", "lift", "c_d", "c_l", "delta_p"},
               {"meshfree flow: the force on --force-part and the probes' pressure difference "
                "after every step; nan where not measured"});
  const double scale =
      params.reference_speed > 0.0
          ? 2.0 / (params.reference_speed * params.reference_speed * params.reference_length)
          : NAN;
  for (std::size_t k = 0; k < r.t.size(); ++k)
    csv.add_row({r.t[k], r.drag[k], r.lift[k], scale * r.drag[k], scale * r.lift[k], r.delta_p[k]});
  csv.write(params.out / "forces.csv");
}

// What the unsteady march computes with: a restart must give the same (its length included:
// the steps are t_end / ceil(t_end / dt)).
Json march_parameters(const GeometryFlowParams& params) {
  return {{"geometry", params.geometry.string()},
          {"nu", params.nu},
          {"method", params.method.method},
          {"seed", params.seed},
          {"force_part", params.force_part},
          {"probes", params.probes},
          {"t_end", params.t_end},
          {"dt", params.dt},
          {"safety", params.safety},
          {"scheme", params.scheme},
          {"disturbance", params.disturbance},
          {"hyperviscosity", params.hyperviscosity},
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

// The unsteady run: the steady state on the generated nodes (Newton, as a steady run's cycle 0),
// disturbed in the wake, marched to t_end; summary.json's metrics: the shedding figures of the
// force coefficients over t >= measure_from (c_d_max, c_l_max, st) and the last step's figures.
GeometryFlowResult unsteady_flow_steps(CaseRun& run, const GeometryFlowParams& params) {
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
  const Json physical = march_parameters(params);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * d.nodes.size());
  FlowMarchRecord r;
  NewtonReport steady;  // the start's Newton solve (a restart's: its step count)
  if (restart) {
    restore_march(*restart, physical, d, x, r, steady);
    print_restart("flow", params.checkpoint, *restart, long(d.nodes.size()));
  } else {
    steady = solve_flow(record, params, d, ops, x, true).steps.steps.back().report;
    if (part >= 0 && params.reference_length > 0.0)
      disturb_wake(d, part, params.reference_length, params.disturbance, x);
  }
  record.lap("steady_start");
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
  mp.speed_bound = 1.5 * d.speed;  // the wake's peak speed stays below (measured on DFG 2D-2)
  mp.frames = params.write_vtk ? params.frames : 0;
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
  record.run([&] {
    try {
      march_flow(
          d, ops, mp, x,
          [&](double t, const Eigen::VectorXd& state) {
            if (vtk) write_flow_frame(*vtk, t, d, flow_fields(d, ops, state));
          },
          save_checkpoint, r);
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
  const double scale =
      params.reference_speed > 0.0
          ? 2.0 / (params.reference_speed * params.reference_speed * params.reference_length)
          : 1.0;
  std::vector<double> cd(r.drag), cl(r.lift);
  for (double& c : cd) c *= scale;
  for (double& c : cl) c *= scale;
  const double from = params.measure_from > 0.0 ? params.measure_from : 0.5 * params.t_end;
  const SheddingFigures sf =
      shedding_figures(r.t, cd, cl, from, params.reference_speed, params.reference_length);
  GeometryFlowResult out;
  out.nodes = d.nodes.size();
  out.converged = true;
  out.drag = m.drag;
  out.lift = m.lift;
  out.drag_coefficient = m.drag_coefficient;
  out.lift_coefficient = m.lift_coefficient;
  out.probe_pressure = m.probe_pressure;
  Json& s = record.summary();
  s["parameters"] = {{"geometry", params.geometry.string()},
                     {"nu", params.nu},
                     {"method", params.method.method},
                     {"force_part", params.force_part},
                     {"reference_speed", params.reference_speed},
                     {"reference_length", params.reference_length},
                     {"seed", params.seed},
                     {"t_end", params.t_end},
                     {"dt", r.dt},
                     {"scheme", params.scheme},
                     {"disturbance", params.disturbance},
                     {"hyperviscosity", params.hyperviscosity},
                     {"measure_from", from},
                     {"out", params.out.string()}};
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
  const char* what =
      params.reference_speed > 0.0 ? "c_D max %.5f c_L max %.5f" : "drag max %.5g lift max %.5g";
  std::printf("over t >= %.4g: ", from);
  std::printf(what, sf.drag_max, sf.lift_max);
  if (sf.periods >= 2)
    std::printf(" St %.5f (%d lift periods, amplitude drift %.2g: %s)\n", sf.strouhal, sf.periods,
                sf.amplitude_drift, sf.settled ? "settled" : "not settled");
  else
    std::printf(" (the lift has %s)\n", sf.periods == 1 ? "one period" : "no periods");
  std::fflush(stdout);
  return out;
}

}  // namespace

void GeometryFlowParams::validate() const {
  if (geometry.empty())
    throw InputError("--geometry is required: the geometry file (TOML) with a [boundary] table");
  require_param(nu > 0.0 && std::isfinite(nu), "--nu", nu, "> 0");
  require_param(reference_speed >= 0.0, "--reference-speed", reference_speed, ">= 0");
  require_param(reference_length >= 0.0, "--reference-length", reference_length, ">= 0");
  require_param(pressure_stabilisation >= 0.0 && std::isfinite(pressure_stabilisation),
                "--pressure-stabilisation", pressure_stabilisation, ">= 0");
  require_param(wall_pressure_smoothing >= 0.0 && std::isfinite(wall_pressure_smoothing),
                "--wall-pressure-smoothing", wall_pressure_smoothing, ">= 0");
  refuse_unused(pressure_stabilisation == 0.0 &&
                    wall_pressure_smoothing != GeometryFlowParams{}.wall_pressure_smoothing,
                "--wall-pressure-smoothing", wall_pressure_smoothing,
                "applies only with --pressure-stabilisation > 0");
  if ((reference_speed > 0.0) != (reference_length > 0.0))
    throw InputError(
        "--reference-speed and --reference-length go together (the coefficients "
        "2 F / (U^2 L) need both)");
  if (!wake_axis.empty()) {
    if (wake_axis.size() != 4)
      throw InputError("--wake-axis takes x0,y0,x1,y1 (4 numbers), not " +
                       std::to_string(wake_axis.size()));
    for (double c : wake_axis) require_param(std::isfinite(c), "--wake-axis", c, "finite");
    if (wake_axis[0] == wake_axis[2] && wake_axis[1] == wake_axis[3])
      throw InputError("--wake-axis: its two ends are the same point");
  }
  if (probes.size() % 2 != 0)
    throw InputError("--probes takes x, y pairs, not " + std::to_string(probes.size()) +
                     " numbers");
  require_param(max_nodes >= 1 && max_nodes <= 20000000, "--max-nodes", double(max_nodes),
                "in [1, 2e7]");
  require_param(adapt_cycles >= 0 && adapt_cycles <= 12, "--adapt-cycles", adapt_cycles,
                "in [0, 12]");
  require_param(refine_fraction > 0.0 && refine_fraction < 1.0, "--refine-fraction",
                refine_fraction, "in (0, 1)");
  refuse_unused(adapt_cycles == 0 && refine_fraction != GeometryFlowParams{}.refine_fraction,
                "--refine-fraction", refine_fraction, "applies only with --adapt-cycles > 0");
  require_param(t_end >= 0.0 && t_end <= 1e6, "--t-end", t_end, "in [0, 1e6] (0: steady)");
  const GeometryFlowParams defaults;
  if (t_end > 0.0) {
    require_param(dt >= 0.0 && dt <= t_end, "--dt", dt, "in [0, --t-end] (0: from the limit)");
    require_param(dt == 0.0 || t_end / dt <= 1e7, "--dt", dt,
                  ">= --t-end / 1e7 (ten million steps)");
    require_param(safety > 0.0 && safety <= 1.0, "--safety", safety, "in (0, 1]");
    require_param(measure_from >= 0.0 && measure_from < t_end, "--measure-from", measure_from,
                  "in [0, --t-end) (0: --t-end / 2)");
    require_param(std::isfinite(disturbance) && std::abs(disturbance) <= 1.0, "--disturbance",
                  disturbance, "in [-1, 1]");
    require_param(frames >= 0 && frames <= 10000, "--frames", frames, "in [0, 10000]");
    require_param(hyperviscosity >= 0.0 && hyperviscosity <= 1.0, "--hyperviscosity",
                  hyperviscosity, "in [0, 1]");
    const TimeScheme ts = time_scheme_from_name(scheme);
    if (is_imex(ts) || ts == TimeScheme::Euler)
      throw InputError("invalid parameter --scheme = " + scheme +
                       ": the flow marches with rk3 or rk4 (measured on the DFG channel: "
                       "imex-ars232 diverged within 25 steps at the explicit limit, euler's "
                       "region misses the advection's imaginary axis)");
    if (adapt_cycles > 0)
      throw InputError("--adapt-cycles = " + std::to_string(adapt_cycles) +
                       ": the unsteady run (--t-end > 0) does not refine yet");
  } else {
    const std::string applies = "applies only with --t-end > 0";
    refuse_unused(dt != defaults.dt, "--dt", dt, applies);
    refuse_unused(safety != defaults.safety, "--safety", safety, applies);
    refuse_unused(measure_from != defaults.measure_from, "--measure-from", measure_from, applies);
    refuse_unused(disturbance != defaults.disturbance, "--disturbance", disturbance, applies);
    refuse_unused(frames != defaults.frames, "--frames", frames, applies);
    refuse_unused(hyperviscosity != defaults.hyperviscosity, "--hyperviscosity", hyperviscosity,
                  applies);
    refuse_unused(checkpoint.interval != 0.0, "--checkpoint-interval", checkpoint.interval,
                  applies);
    if (!checkpoint.restart.empty())
      throw InputError("--restart = " + checkpoint.restart.string() +
                       ": applies only with --t-end > 0 (a steady run has no checkpoints)");
    if (scheme != defaults.scheme)
      throw InputError("--scheme = " + scheme + ": applies only with --t-end > 0");
  }
  checkpoint.validate();
  method.validate();
  newton.validate();
  check_flow_geometry(read(), *this);  // before MPI starts: bad input costs none
}

GeometryFlowResult run_geometry_flow(const GeometryFlowParams& params) {
  return run_case("flow", params, [&](CaseRun& run) {
    return params.t_end > 0.0 ? unsteady_flow_steps(run, params) : geometry_flow_steps(run, params);
  });
}

}  // namespace meshfree
