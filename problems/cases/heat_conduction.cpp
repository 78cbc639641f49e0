#include "problems/cases/heat_conduction.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>

#include "core/boundary/boundary_conditions.hpp"
#include "core/common/errors.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/parallel/distributed_boundary.hpp"
#include "core/parallel/ghosted_fields.hpp"
#include "core/time/imex_integrator.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/output_lock.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/distributed_profile.hpp"
#include "problems/common/error_norms.hpp"
#include "problems/common/line_profile.hpp"
#include "problems/common/march_agreement.hpp"
#include "problems/common/run_record.hpp"

namespace meshfree {

namespace {

constexpr double pi = std::numbers::pi;

// sum over odd m of sin(m pi x) exp(-pi^2 m^2 t) / m
double series_x(double x, double t) {
  double s = 0.0;
  for (int m = 1;; m += 2) {
    const double decay = std::exp(-pi * pi * m * m * t) / m;
    if (decay < 1e-17) break;
    s += std::sin(m * pi * x) * decay;
  }
  return s;
}

// sum over n >= 0 of sin((2n+1) pi y / 2) exp(-pi^2 (2n+1)^2 t / 4) / (2n+1)
double series_y(double y, double t) {
  double s = 0.0;
  for (int k = 1;; k += 2) {
    const double decay = std::exp(-pi * pi * k * k * t / 4.0) / k;
    if (decay < 1e-17) break;
    s += std::sin(k * pi * y / 2.0) * decay;
  }
  return s;
}

// SPEC §6.2 boundary tags: Dirichlet T = 1 on x = 0, x = 1, y = 0 (corners included), Neumann
// dT/dy = 0 with outward normal +y on the rest of y = 1.
void tag_heat_boundaries(NodeSet& nodes) {
  for (Index i = 0; i < nodes.size(); ++i) {
    if (!nodes.is_boundary(i)) continue;
    BoundaryTag t = nodes.tag(i);
    if (t.on_side(0, false) || t.on_side(0, true) || t.on_side(1, false)) {
      t.kind = BoundaryKind::Dirichlet;
      t.value = 1.0;
    } else {
      t.kind = BoundaryKind::Neumann;
      t.value = 0.0;
      t.normal = Eigen::Vector3d(0.0, 1.0, 0.0);
    }
    nodes.set_tag(i, t);
  }
}

}  // namespace

double HeatExact::temperature(double x, double y, double t) {
  if (t <= 0.0) return (x <= 0.0 || x >= 1.0 || y <= 0.0) ? 1.0 : -1.0;
  return 1.0 - 32.0 / (pi * pi) * series_x(x, t) * series_y(y, t);
}

void HeatParams::validate() const {
  require_param(n >= 5 && n <= 1001, "--n", n, "an integer in [5, 1001]");
  method.validate();
  time.validate();
  require_memory_fits(double(n) * n, 2, MemoryModel::Explicit, method.method == "rbf-fd", "--n",
                      std::to_string(n));
}

static HeatResult run_heat_steps(CaseRun& run, const HeatParams& params) {
  const ProcessGroup& group = run.group();
  RunRecord& record = run.record();
  HeatResult result;

  // 1. Nodes and boundary conditions; this process's rows (core/parallel/distributed_block): the
  // owned block of the split, the first rows of `row_nodes` (all nodes on one process). The halo
  // covers the Laplacian's stencils and the Neumann rows' gradient stencils.
  NodeSet nodes = layout_nodes(params.layout, params.grading, params.n);
  tag_heat_boundaries(nodes);
  auto engine = make_engine(params.method, 2);
  const MethodParams neumann_method = neumann_row_method(params.method);
  auto neumann_engine = make_engine(neumann_method, 2);
  const WeightEngine* engines[] = {engine.get(), neumann_engine.get()};
  const DistributedBlock block = make_distributed_block(group, nodes, engines);
  const NodeSet& row_nodes = block.split ? block.local : nodes;
  const Index n = block.owned_count();
  record.lap("setup");

  // 2. Operators: the Laplacian for the interior, the gradient for the Neumann rows (on
  // scattered nodes decoupled from each other, core/boundary/boundary_conditions).
  const Op lap_op[] = {Op::Laplacian};
  const Op grad_ops[] = {Op::Dx, Op::Dy};
  const std::vector<SparseMatrix> D = owned_row_operators(block, nodes, *engine, lap_op);
  const std::vector<SparseMatrix> G = owned_row_operators(
      block, nodes, *neumann_engine, grad_ops, 1,
      params.layout == NodeLayout::Scattered ? StencilFilter(decouple_neumann_members)
                                             : StencilFilter());
  DistributedBoundaryInsertion bc(group, block, row_nodes, G);
  std::vector<Index> boundary = bc.dirichlet();
  boundary.insert(boundary.end(), bc.neumann().begin(), bc.neumann().end());
  const SparseMatrix lap = without_rows(D[0], boundary);
  // The step limit of the operator the loop really applies: the Laplacian after the boundary
  // values are eliminated (homogeneous data), whose spectrum the Neumann rows change.
  GhostedFields ghosted(group, block, 1);
  Fields work(n, 1);
  const StabilityRadii radii{distributed_spectral_radius(group, block,
                                                         [&](const Fields& x, Fields& y) {
                                                           work = x;
                                                           bc.apply(work, true);
                                                           ghosted.assign(work);
                                                           apply_interleaved(lap, ghosted.data(),
                                                                             y.data(), 1);
                                                         }),
                             0.0};
  const double dt = params.time.dt > 0.0
                        ? params.time.dt
                        : stable_time_step(params.time.scheme, radii, params.time.safety);
  record.lap("operator_build");

  // 3. Initial state with the boundary values inserted, and the integrator: explicit (the
  // Laplacian on the right-hand side; its product reads the halo, which `ghosted` fetches) or
  // IMEX (the Laplacian implicit, the Dirichlet and Neumann rows part of each stage's system,
  // their data the tag values; on several processes one distributed system).
  Fields T = Fields::Constant(n, 1, -1.0);
  bc.apply(T);
  auto constrain = [&](double, Fields& u) { bc.apply(u); };
  std::unique_ptr<TimeStepper> integrator;
  if (is_imex(params.time.scheme)) {
    ImplicitPart part;
    part.linear = lap;
    part.constraint = with_boundary_rows(identity_matrix(n, block.column_count()), row_nodes, G);
    part.boundary_data = [&row_nodes, &boundary](double, Fields& b) {
      for (Index i : boundary) b(i, 0) = row_nodes.tag(i).value;
    };
    part.group = &group;
    part.block = &block;
    integrator = std::make_unique<ImexIntegrator>(params.time.scheme, n, 1, nullptr,
                                                  std::move(part), constrain, imex_solver_params());
  } else {
    integrator = std::make_unique<ExplicitIntegrator>(
        params.time.scheme, n, 1,
        [&](double, const Fields& u, Fields& dudt) {
          ghosted.assign(u);
          apply_interleaved(lap, ghosted.data(), dudt.data(), 1);
        },
        constrain);
  }

  // 4. Outputs at each output time; a restart goes on with the series it continues. Norms and
  // profiles are reduced over the processes; the first one writes the CSVs, and every one its
  // VTK piece (its owned nodes) when the run is split.
  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "heat");
  std::optional<VtkSeriesWriter> vtk;
  std::optional<NodeSet> piece;
  if (block.split) piece.emplace(owned_node_set(block, nodes));
  if (group.is_root() || block.split)
    vtk.emplace(params.out, "heat", params.vtk_cells,
                restart ? std::optional<double>(restart->time) : std::nullopt, &group);
  if (vtk) vtk->close_seams(block, nodes);
  auto line = [&](int axis) {
    return DistributedProfile(params.layout == NodeLayout::Grid
                                  ? grid_line_profile(nodes, axis, 0.5)
                                  : scattered_line_profile(nodes, axis, 0.5, params.n),
                              group, block);
  };
  const DistributedProfile along_y = line(0);  // x = 0.5
  const DistributedProfile along_x = line(1);  // y = 0.5
  CsvTable profiles(
      {"t", "line", "s", "T", "T_exact"},
      {"meshfree heat: temperature profiles along x = 0.5 (s = y) and y = 0.5 (s = x)"});
  CsvTable errors_csv({"t", "max_all", "rms_all", "max_interior", "rms_interior"},
                      {"meshfree heat: error against the series solution (SPEC 6.2)"});
  Eigen::VectorXd exact(n);
  Json errors_json = Json::array();
  auto write_frame = [&](double t) {
    for (Index i = 0; i < n; ++i)
      exact[i] = HeatExact::temperature(row_nodes.coord(i, 0), row_nodes.coord(i, 1), t);
    const ErrorNorms e = error_norms(group, row_nodes, T.col(0), exact);
    // The solution spans [-1, 1]: an error above half of that is no result, even when every
    // value stays inside the range (e.g. a support radius as wide as the square).
    if (t > 0.0 && e.max_all > 1.0)
      throw RunError(
          "heat: the max error against the series solution at t = " + std::to_string(t) + " is " +
          std::to_string(e.max_all) +
          ", more than half the solution's range [-1, 1]: the operators do not resolve this case "
          "(check --kappa, --n, --dt)");
    result.errors.push_back({t, e.max_all, e.rms_all, e.max_interior, e.rms_interior});
    errors_csv.add_row({t, e.max_all, e.rms_all, e.max_interior, e.rms_interior});
    errors_json.push_back({{"t", t},
                           {"max_all", e.max_all},
                           {"rms_all", e.rms_all},
                           {"max_interior", e.max_interior},
                           {"rms_interior", e.rms_interior}});
    for (const auto* line : {&along_y, &along_x}) {
      const std::vector<double> num = line->sample(T.col(0)), ex = line->sample(exact);
      const std::string name = line->line().axis == 0 ? "x=0.5" : "y=0.5";
      for (std::size_t k = 0; k < num.size(); ++k)
        profiles.add_row({t, name, line->line().s[k], num[k], ex[k]});
    }
    if (params.write_vtk) {
      PointFields f;
      f.scalars = {{"T", T.col(0)}, {"T_exact", exact}, {"T_error", T.col(0) - exact}};
      vtk->write(t, piece ? *piece : nodes, f);
    }
    group.on_root([&] {  // a failed write stops every process
      profiles.write(params.out / "profiles.csv");
      errors_csv.write(params.out / "errors.csv");
      std::printf("heat: t = %-8.4g max error %.3e  rms %.3e\n", t, e.max_all, e.rms_all);
      std::fflush(stdout);
    });
  };

  Json& s = record.summary();
  s["parameters"] = {{"n", params.n},
                     {"layout", node_layout_name(params.layout)},
                     {"grading", grading_name(params.grading)},
                     {"nodes", block.global_count},
                     {"method", method_json(params.method, *engine)},
                     {"neumann_rows", method_json(neumann_method, *neumann_engine)},
                     {"time", time_json(params.time, dt)},
                     {"diffusivity", 1.0},
                     {"initial_T", -1.0},
                     {"boundary", "T = 1 on x = 0, x = 1, y = 0; dT/dy = 0 on y = 1"},
                     {"out", params.out.string()}};
  s["metrics"]["laplacian_spectral_radius"] = radii.diffusion;
  s["processes"] = {{"count", group.size},
                    {"owned_nodes", block.owned_counts},
                    {"halo_nodes", block.ghost_counts},
                    {"partitioner", block.partitioner}};

  // 5. Checkpoints: the temperature, the time and step, and the records so far.
  long steps_before = 0;  // steps of the run a restart continues
  auto save_checkpoint = [&](double t, long steps) {
    Checkpoint cp("heat", t, steps_before + steps, s["parameters"]);
    cp.history = {{"errors_csv", errors_csv.rows_json()},
                  {"profiles", profiles.rows_json()},
                  {"errors", errors_json}};
    cp.node_fields["T"] = T;  // the owned rows: every process writes its own
    write_checkpoint(group, block, params.out, cp);
  };
  TimeLoopParams time = params.time;
  time.physical = {
      -1.0, 1.0,
      "maximum principle: T stays between its initial value -1 and its boundary value 1"};
  if (restart) {
    require_same_parameters(*restart, s["parameters"]);
    T = read_node_field(group, block, *restart, "T");
    errors_csv.set_rows_json(restart->history.at("errors_csv"));
    profiles.set_rows_json(restart->history.at("profiles"));
    errors_json = restart->history.at("errors");
    for (const auto& e : errors_json)
      result.errors.push_back({e["t"].get<double>(), e["max_all"].get<double>(),
                               e["rms_all"].get<double>(), e["max_interior"].get<double>(),
                               e["rms_interior"].get<double>()});
    steps_before = restart->step;
    resume_time_loop(time, restart->time);
    print_restart("heat", params.checkpoint, *restart, nodes.size());
  } else {
    write_frame(0.0);
  }
  const std::vector<double> saves =
      checkpoint_times(params.checkpoint.interval, time.start_time, time.output_times.back());
  time.sample_times.insert(time.sample_times.end(), saves.begin(), saves.end());
  time.on_interrupt = [&](double t, long steps) {
    write_frame(t);
    save_checkpoint(t, steps);
  };
  time.agree = step_agreement(group);
  s["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  const TimeLoopStats stats = record.run([&] {
    if (time.output_times.empty()) return TimeLoopStats{};  // the checkpoint was the run's end
    return run_time_loop(time, dt, *integrator, T, row_nodes, {"T"},
                         [&](double t, bool output, long steps) {
                           if (output) write_frame(t);
                           if (holds_time(saves, t)) save_checkpoint(t, steps);
                         });
  });
  s["metrics"]["errors"] = errors_json;
  s["metrics"]["steps"] = steps_before + stats.steps;
  record_largest_step(s["parameters"]["time"], params.time, stats.largest_step);
  s["metrics"]["rhs_evaluations"] = integrator->evaluations();
  s["metrics"]["stepper"] = stepper_json(*integrator);
  if (group.size > 1) s["processes"]["peak_memory_mb"] = process_peaks_mb(group);
  return result;
}

HeatResult run_heat(const HeatParams& params) {
  return run_case("heat", params, [&](CaseRun& run) { return run_heat_steps(run, params); });
}

}  // namespace meshfree
