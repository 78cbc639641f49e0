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

namespace {

// Step 1: the nodes with the boundary tags of SPEC §6.2, the engines of the Laplacian and of the
// Neumann rows, and this process's block of them (the halo covers both engines' stencils).
struct HeatNodes {
  HeatNodes(const ProcessGroup& group, const HeatParams& params)
      : nodes(tagged_nodes(params)),
        neumann_method(neumann_row_method(params.method)),
        engine(make_engine(params.method, 2)),
        neumann_engine(make_engine(neumann_method, 2)),
        block(make_block(group)) {}
  NodeSet nodes;
  MethodParams neumann_method;
  std::unique_ptr<WeightEngine> engine, neumann_engine;
  DistributedBlock block;
  // This process's rows: the owned block of the split, the first rows of the local set (all
  // nodes on one process).
  const NodeSet& rows() const { return block.split ? block.local : nodes; }
  Index owned() const { return block.owned_count(); }

 private:
  static NodeSet tagged_nodes(const HeatParams& params) {
    NodeSet n = layout_nodes(params.layout, params.grading, params.n);
    tag_heat_boundaries(n);
    return n;
  }
  DistributedBlock make_block(const ProcessGroup& group) const {
    const WeightEngine* engines[] = {engine.get(), neumann_engine.get()};
    return make_distributed_block(group, nodes, engines);
  }
};

// Step 2: the operators the march applies: the Laplacian without the boundary rows, the
// gradient of the Neumann rows (on scattered nodes decoupled from each other,
// core/boundary/boundary_conditions) with the insertion they define, and the spectral radius
// of the Laplacian with the boundary values eliminated (homogeneous data) that sets the step.
struct HeatOperators {
  std::vector<SparseMatrix> grad;
  std::unique_ptr<BoundaryInsertion> bc;
  std::vector<Index> boundary;  // the Dirichlet rows, then the Neumann rows
  SparseMatrix lap;
  std::unique_ptr<GhostedFields> ghosted;  // the halo the products read
  double radius = 0.0;
};

HeatOperators build_heat_operators(const ProcessGroup& group, const HeatNodes& mesh,
                                   const HeatParams& params) {
  HeatOperators ops;
  const Op lap_op[] = {Op::Laplacian};
  const Op grad_ops[] = {Op::Dx, Op::Dy};
  const std::vector<SparseMatrix> d =
      owned_row_operators(mesh.block, mesh.nodes, *mesh.engine, lap_op);
  ops.grad = owned_row_operators(mesh.block, mesh.nodes, *mesh.neumann_engine, grad_ops, 1,
                                 params.layout == NodeLayout::Scattered
                                     ? StencilFilter(decouple_neumann_members)
                                     : StencilFilter());
  ops.bc =
      std::make_unique<BoundaryInsertion>(mesh.rows(), ops.grad, block_exchange(group, mesh.block));
  ops.boundary = ops.bc->dirichlet();
  ops.boundary.insert(ops.boundary.end(), ops.bc->neumann().begin(), ops.bc->neumann().end());
  ops.lap = without_rows(d[0], ops.boundary);
  ops.ghosted = std::make_unique<GhostedFields>(group, mesh.block, 1);
  Fields work(mesh.owned(), 1);
  ops.radius = distributed_spectral_radius(group, mesh.block, [&](const Fields& x, Fields& y) {
    work = x;
    ops.bc->apply_homogeneous(work.col(0));
    ops.ghosted->assign(work);
    apply_interleaved(ops.lap, ops.ghosted->data(), y.data(), 1);
  });
  return ops;
}

// Step 3: the integrator: explicit (the Laplacian on the right-hand side, its product reading
// the halo) or IMEX (the Laplacian implicit, the Dirichlet and Neumann rows part of each stage's
// system with the tag values as their data; on several processes one distributed system).
std::unique_ptr<TimeStepper> make_heat_integrator(const ProcessGroup& group, const HeatNodes& mesh,
                                                  HeatOperators& ops, const HeatParams& params) {
  const Index n = mesh.owned();
  auto constrain = [&ops](double, Fields& u) { ops.bc->apply(u.col(0)); };
  if (is_imex(params.time.scheme)) {
    ImplicitPart part;
    part.linear = ops.lap;
    part.constraint =
        with_boundary_rows(identity_matrix(n, mesh.block.column_count()), mesh.rows(), ops.grad);
    part.boundary_data = [&mesh, &ops](double, Fields& b) {
      for (Index i : ops.boundary) b(i, 0) = mesh.rows().tag(i).value;
    };
    part.group = &group;
    part.block = &mesh.block;
    return std::make_unique<ImexIntegrator>(params.time.scheme, n, 1, nullptr, std::move(part),
                                            constrain, imex_solver_params());
  }
  return std::make_unique<ExplicitIntegrator>(
      params.time.scheme, n, 1,
      [&ops](double, const Fields& u, Fields& dudt) {
        ops.ghosted->assign(u);
        apply_interleaved(ops.lap, ops.ghosted->data(), dudt.data(), 1);
      },
      constrain);
}

// Step 4: the outputs at each output time: the error against the series solution (reduced
// over the processes), the profiles along x = 0.5 and y = 0.5, the CSVs (the first process
// writes them) and the VTK frame (every process its piece when the run is split). A restart
// goes on with the series and the records it continues.
class HeatOutput {
 public:
  HeatOutput(const ProcessGroup& group, const HeatNodes& mesh, const HeatParams& params,
             const std::optional<Checkpoint>& restart)
      : group_(group),
        mesh_(mesh),
        params_(params),
        along_y_(line(0)),  // x = 0.5
        along_x_(line(1)),  // y = 0.5
        profiles_({"t", "line", "s", "T", "T_exact"},
                  {"meshfree heat: temperature profiles along x = 0.5 (s = y) and y = 0.5 (s = "
                   "x)"}),
        errors_csv_({"t", "max_all", "rms_all", "max_interior", "rms_interior"},
                    {"meshfree heat: error against the series solution (SPEC 6.2)"}),
        exact_(mesh.owned()) {
    if (mesh.block.split) piece_.emplace(owned_node_set(mesh.block, mesh.nodes));
    if (group.is_root() || mesh.block.split)
      vtk_.emplace(params.out, "heat", params.vtk_cells, restart_time(restart), &group);
    if (vtk_) vtk_->close_seams(mesh.block, mesh.nodes);
  }

  void write_frame(double t, const Fields& T, HeatResult& result) {
    const NodeSet& rows = mesh_.rows();
    for (Index i = 0; i < mesh_.owned(); ++i)
      exact_[i] = HeatExact::temperature(rows.coord(i, 0), rows.coord(i, 1), t);
    const ErrorNorms e = error_norms(group_, rows, T.col(0), exact_);
    // The solution spans [-1, 1]: an error above half of that is no result, even when every
    // value stays inside the range (e.g. a support radius as wide as the square).
    if (t > 0.0 && e.max_all > 1.0)
      throw RunError(
          "heat: the max error against the series solution at t = " + std::to_string(t) + " is " +
          std::to_string(e.max_all) +
          ", more than half the solution's range [-1, 1]: the operators do not resolve this case "
          "(check --kappa, --n, --dt)");
    result.errors.push_back({t, e.max_all, e.rms_all, e.max_interior, e.rms_interior});
    errors_csv_.add_row({t, e.max_all, e.rms_all, e.max_interior, e.rms_interior});
    errors_json_.push_back({{"t", t},
                            {"max_all", e.max_all},
                            {"rms_all", e.rms_all},
                            {"max_interior", e.max_interior},
                            {"rms_interior", e.rms_interior}});
    for (const auto* line : {&along_y_, &along_x_}) {
      const std::vector<double> num = line->sample(T.col(0)), ex = line->sample(exact_);
      const std::string name = line->line().axis == 0 ? "x=0.5" : "y=0.5";
      for (std::size_t k = 0; k < num.size(); ++k)
        profiles_.add_row({t, name, line->line().s[k], num[k], ex[k]});
    }
    if (params_.write_vtk) {
      PointFields f;
      f.scalars = {{"T", T.col(0)}, {"T_exact", exact_}, {"T_error", T.col(0) - exact_}};
      vtk_->write(t, piece_ ? *piece_ : mesh_.nodes, f);
    }
    group_.on_root([&] {  // a failed write stops every process
      profiles_.write(params_.out / "profiles.csv");
      errors_csv_.write(params_.out / "errors.csv");
      std::printf("heat: t = %-8.4g max error %.3e  rms %.3e\n", t, e.max_all, e.rms_all);
      std::fflush(stdout);
    });
  }

  // The records a checkpoint carries, and those of a restart (with the result's errors).
  Json history() const {
    return {{"errors_csv", errors_csv_.rows_json()},
            {"profiles", profiles_.rows_json()},
            {"errors", errors_json_}};
  }
  void restore(const Json& history, HeatResult& result) {
    errors_csv_.set_rows_json(history.at("errors_csv"));
    profiles_.set_rows_json(history.at("profiles"));
    errors_json_ = history.at("errors");
    for (const auto& e : errors_json_)
      result.errors.push_back({e["t"].get<double>(), e["max_all"].get<double>(),
                               e["rms_all"].get<double>(), e["max_interior"].get<double>(),
                               e["rms_interior"].get<double>()});
  }
  const Json& errors_json() const { return errors_json_; }

 private:
  DistributedProfile line(int axis) const {
    return DistributedProfile(params_.layout == NodeLayout::Grid
                                  ? grid_line_profile(mesh_.nodes, axis, 0.5)
                                  : scattered_line_profile(mesh_.nodes, axis, 0.5, params_.n),
                              group_, mesh_.block);
  }
  const ProcessGroup& group_;
  const HeatNodes& mesh_;
  const HeatParams& params_;
  const DistributedProfile along_y_, along_x_;
  CsvTable profiles_, errors_csv_;
  Json errors_json_ = Json::array();
  Eigen::VectorXd exact_;
  std::optional<VtkSeriesWriter> vtk_;
  std::optional<NodeSet> piece_;
};

Json heat_parameters_json(const HeatParams& params, const HeatNodes& mesh, double dt) {
  return {{"n", params.n},
          {"layout", node_layout_name(params.layout)},
          {"grading", grading_name(params.grading)},
          {"nodes", mesh.block.global_count},
          {"method", method_json(params.method, *mesh.engine)},
          {"neumann_rows", method_json(mesh.neumann_method, *mesh.neumann_engine)},
          {"time", time_json(params.time, dt)},
          {"diffusivity", 1.0},
          {"initial_T", -1.0},
          {"boundary", "T = 1 on x = 0, x = 1, y = 0; dT/dy = 0 on y = 1"},
          {"out", params.out.string()}};
}

}  // namespace

// The run: nodes, operators, initial state and integrator, outputs, then the march with its
// checkpoints (the temperature, the time and step, the records so far) and restart.
static HeatResult run_heat_steps(CaseRun& run, const HeatParams& params) {
  const ProcessGroup& group = run.group();
  RunRecord& record = run.record();

  const HeatNodes mesh(group, params);
  record.lap("setup");
  HeatOperators ops = build_heat_operators(group, mesh, params);
  const StabilityRadii radii{ops.radius, 0.0};
  const double dt = chosen_time_step(params.time, radii);
  record.lap("operator_build");

  Fields T = Fields::Constant(mesh.owned(), 1, -1.0);
  ops.bc->apply(T.col(0));
  const std::unique_ptr<TimeStepper> integrator = make_heat_integrator(group, mesh, ops, params);
  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "heat");
  HeatOutput output(group, mesh, params, restart);
  HeatResult result;

  Json& s = record.summary();
  s["parameters"] = heat_parameters_json(params, mesh, dt);
  s["metrics"]["laplacian_spectral_radius"] = radii.diffusion;
  s["processes"] = {{"count", group.size},
                    {"owned_nodes", mesh.block.owned_counts},
                    {"halo_nodes", mesh.block.ghost_counts},
                    {"partitioner", mesh.block.partitioner}};

  long steps_before = 0;  // steps of the run a restart continues
  auto save_checkpoint = [&](double t, long steps) {
    Checkpoint cp("heat", t, steps_before + steps, s["parameters"]);
    cp.history = output.history();
    cp.node_fields["T"] = T;  // the owned rows: every process writes its own
    write_checkpoint(group, mesh.block, params.out, cp);
  };
  TimeLoopParams time = params.time;
  time.physical = {
      -1.0, 1.0,
      "maximum principle: T stays between its initial value -1 and its boundary value 1"};
  if (restart) {
    require_same_parameters(*restart, s["parameters"]);
    T = read_node_field(group, mesh.block, *restart, "T");
    output.restore(restart->history, result);
    steps_before = restart->step;
    resume_time_loop(time, restart->time);
    print_restart("heat", params.checkpoint, *restart, mesh.nodes.size());
  } else {
    output.write_frame(0.0, T, result);
  }
  const std::vector<double> saves =
      checkpoint_times(params.checkpoint.interval, time.start_time, time.output_times.back());
  time.sample_times.insert(time.sample_times.end(), saves.begin(), saves.end());
  // The final frame's table rows go into the checkpoint only when t is an output time of the run
  // (the restart goes on after t): a restart's tables are the uninterrupted run's.
  time.on_interrupt = [&](double t, long steps) {
    const bool scheduled = holds_time(time.output_times, t);
    if (!scheduled) save_checkpoint(t, steps);
    output.write_frame(t, T, result);
    if (scheduled) save_checkpoint(t, steps);
  };
  time.agree = step_agreement(group);
  s["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  const TimeLoopStats stats = record.run([&] {
    if (time.output_times.empty()) return TimeLoopStats{};  // the checkpoint was the run's end
    return run_time_loop(time, dt, *integrator, T, mesh.rows(), {"T"},
                         [&](double t, bool is_output, long steps) {
                           if (is_output) output.write_frame(t, T, result);
                           if (holds_time(saves, t)) save_checkpoint(t, steps);
                         });
  });
  s["metrics"]["errors"] = output.errors_json();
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
