#include "problems/cases/geometry_flow.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "adapt/domain_nodes.hpp"
#include "adapt/solution_transfer.hpp"
#include "core/common/errors.hpp"
#include "output/csv_writer.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/cases/flow_steps.hpp"
#include "problems/cases/geometry_flow_unsteady.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/flow_domain.hpp"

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
// run keeps the cycles before it), an entry of the summary's cycles and the progress lines. The
// files are the first process's (every process holds the whole state).
struct CycleOutput {
  const ProcessGroup& group;
  std::optional<VtkSeriesWriter> vtk;
  CsvTable table = cycles_table();
  Json rows = Json::array();

  CycleOutput(const ProcessGroup& g, const GeometryFlowParams& params, const FlowDomain& d)
      : group(g) {
    if (!params.write_vtk || !group.is_root()) return;
    vtk.emplace(params.out, "flow", params.vtk_cells);
    const std::shared_ptr<const Domain> domain = d.geometry.domain;
    vtk->set_domain([domain](const Eigen::Vector3d& x) { return domain->contains(x); });
  }
  void write(const GeometryFlowParams& params, int cycle, const FlowDomain& d, const FlowFields& f,
             const NewtonReport& report, const FlowMeasures& m) {
    table.add_row({double(cycle), double(d.nodes.size()), double(report.iterations), m.drag, m.lift,
                   m.drag_coefficient, m.lift_coefficient, m.pressure_difference,
                   m.recirculation_length});
    group.on_root([&] {
      if (vtk) write_flow_frame(*vtk, double(cycle), d, f);
      table.write(params.out / "cycles.csv");
    });
    rows.push_back(cycle_json(cycle, d.nodes.size(), report, m));
    print_cycle(params, cycle, d.nodes.size(), report, m);
  }
};

// summary.json's parameters and metrics (the last solve's, with every cycle's), and the result.
GeometryFlowResult flow_summary(RunRecord& record, const GeometryFlowParams& params,
                                const FlowDomain& d, const FlowSolve& solve, const FlowMeasures& m,
                                const Json& cycle_rows, int newton_iterations) {
  const NewtonReport& report = solve.steps.steps.back().report;
  GeometryFlowResult r = flow_result(d, m);
  r.converged = report.converged;
  r.newton_iterations = newton_iterations;
  Json& s = record.summary();
  s["parameters"] = flow_parameters(params);
  s["parameters"]["adapt_cycles"] = params.adapt_cycles;
  s["parameters"]["refine_fraction"] = params.refine_fraction;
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
  CycleOutput output(run.group(), params, d);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * d.nodes.size());
  FlowMeasures m;
  FlowSolve solve;
  int newton_iterations = 0;
  for (int cycle = 0;; ++cycle) {
    const Operators ops = build_operators(d.nodes, *engine, wanted);
    const FlowRows rows = flow_rows(run.group(), d, *engine, ops);
    record.summary()["processes"] = processes_json(run.group(), rows.block);
    record.lap("operator_build");
    solve = solve_flow(record, run.group(), params, d, rows, x, cycle == 0);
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
  refuse_unused(pressure_stabilisation == 0.0 && t_end == 0.0 &&
                    wall_pressure_smoothing != GeometryFlowParams{}.wall_pressure_smoothing,
                "--wall-pressure-smoothing", wall_pressure_smoothing,
                "applies only with --pressure-stabilisation > 0 or --t-end > 0");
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
    if (ts == TimeScheme::Euler)
      throw InputError("invalid parameter --scheme = " + scheme +
                       ": the flow marches with rk3, rk4, imex-ars232, imex-ars343 or "
                       "imex-ars443 (euler's region misses the advection's imaginary axis)");
    if (is_imex(ts) && (checkpoint.interval > 0.0 || !checkpoint.restart.empty()))
      throw InputError(
          (checkpoint.interval > 0.0
               ? "--checkpoint-interval = " + (std::ostringstream() << checkpoint.interval).str()
               : "--restart = " + checkpoint.restart.string()) +
          " with --scheme = " + scheme +
          ": the flow's checkpoints restart bit for bit with --scheme rk3 or rk4 only (an IMEX "
          "stage's iterative solve starts from the last steps' stages, which a checkpoint does "
          "not hold)");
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
