#include "problems/cases/burgers3d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <type_traits>

#include "core/common/errors.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/parallel/ghosted_fields.hpp"
#include "core/parallel/grid_block.hpp"
#include "core/time/imex_integrator.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/output_lock.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/line_profile.hpp"
#include "problems/common/march_agreement.hpp"
#include "problems/common/run_record.hpp"

namespace meshfree {

double Burgers3dExact::velocity(double x, double y, double z, double t, double nu) {
  const double arg = (x + y + z - 1.5 * t) / (2.0 * nu);
  return arg > 700.0 ? 0.0 : 1.0 / (1.0 + std::exp(arg));
}

void Burgers3dParams::validate() const {
  require_param(n >= 5 && n <= 201, "--n", n, "an integer in [5, 201]");
  require_param(nu > 0.0 && nu <= 10.0, "--nu", nu, "in (0, 10]");
  require_param(sample_interval > 0.0, "--sample-interval", sample_interval, "> 0");
  method.validate();
  time.validate();
  require_memory_fits(double(n) * n * n, 3, MemoryModel::Explicit, method.method == "rbf-fd", "--n",
                      std::to_string(n));
}

namespace {

// Step 1: the nodes, every face node Dirichlet with the exact solution (values set per stage),
// and this process's rows: the owned block of the split (all nodes on one process); row i of
// the fields is node i of rows() (the local node set, whose first nodes are the owned ones).
// Split, each process generates its box of the grid and its halo (core/parallel/grid_block), and
// no process holds the whole grid, unless a -mat_partitioning_type asks for the stencil graph's
// split (core/parallel/graph_partition), or a stencil's tie makes the boxes' stencils uncertain:
// these need the whole grid on every process.
struct Burgers3dNodes {
  Burgers3dNodes(const ProcessGroup& group, const Burgers3dParams& params)
      : axis(uniform_axis(0.0, 1.0, params.n)), engine(make_engine(params.method, 3)) {
    const WeightEngine* engines[] = {engine.get()};
    std::optional<DistributedBlock> generated;
    if (group.size > 1 && !graph_partitioner_requested())
      generated = make_grid_block(group, {axis, axis, axis}, engines);
    if (!generated) whole.emplace(uniform_grid(3, params.n));
    block = generated ? std::move(*generated) : make_distributed_block(group, *whole, engines);
    for (Index i = 0; i < owned(); ++i)
      if (rows().tag(i).kind == BoundaryKind::Dirichlet) boundary.push_back(i);
  }
  std::vector<double> axis;
  std::unique_ptr<WeightEngine> engine;
  std::optional<NodeSet> whole;
  DistributedBlock block;
  std::vector<Index> boundary;  // the face rows

  const NodeSet& rows() const { return block.split ? block.local : *whole; }
  Index owned() const { return block.owned_count(); }
  double exact_at(Index i, double t, double nu) const {
    return Burgers3dExact::velocity(rows().coord(i, 0), rows().coord(i, 1), rows().coord(i, 2), t,
                                    nu);
  }
};

// Step 2: the operators, restricted to the interior rows, and their spectral radii. The four
// operators share the stencil pattern, so one pass over it gives grad and lap of all three
// components (the loop is memory-bound: this reads the indices once instead of four times).
// IMEX keeps nu lap as its implicit part.
struct Burgers3dOperators {
  std::unique_ptr<OperatorBundle> bundle;
  double rho_lap = 0.0, rho_grad = 0.0;
  SparseMatrix nu_lap;
  std::unique_ptr<GhostedFields> ghosted;  // the halo of the three components
};

Burgers3dOperators build_burgers3d_operators(const ProcessGroup& group, const Burgers3dNodes& mesh,
                                             const Burgers3dParams& params) {
  Burgers3dOperators out;
  const Op ops[] = {Op::Dx, Op::Dy, Op::Dz, Op::Laplacian};
  const std::vector<SparseMatrix> D =
      owned_row_operators(mesh.block, mesh.rows(), *mesh.engine, ops);
  const SparseMatrix dx = without_rows(D[0], mesh.boundary);
  const SparseMatrix dy = without_rows(D[1], mesh.boundary);
  const SparseMatrix dz = without_rows(D[2], mesh.boundary);
  const SparseMatrix lap = without_rows(D[3], mesh.boundary);
  out.rho_lap = distributed_spectral_radius(group, mesh.block, lap);
  out.rho_grad = distributed_spectral_radius(group, mesh.block, dx) +
                 distributed_spectral_radius(group, mesh.block, dy) +
                 distributed_spectral_radius(group, mesh.block, dz);
  if (is_imex(params.time.scheme)) out.nu_lap = params.nu * lap;
  out.bundle =
      std::make_unique<OperatorBundle>(std::vector<const SparseMatrix*>{&dx, &dy, &dz, &lap});
  out.ghosted = std::make_unique<GhostedFields>(group, mesh.block, 3);
  return out;
}

// Step 3: the semi-discrete right-hand side -(v.grad) v + nu lap v, fused over the bundle (IMEX:
// without the diffusion, which is the implicit part with the faces' Dirichlet rows), and the
// integrator. The products read the owned values and the halo's, which `ghosted` fetches.
std::unique_ptr<TimeStepper> make_burgers3d_integrator(const ProcessGroup& group,
                                                       const Burgers3dNodes& mesh,
                                                       Burgers3dOperators& ops,
                                                       const Burgers3dParams& params) {
  const Index n = mesh.owned();
  const double nu = params.nu;
  const bool imex = is_imex(params.time.scheme);
  auto advect_diffuse = [&ops, n, nu](const Fields& u, Fields& dudt, auto with_diffusion) {
    constexpr bool diffuse = decltype(with_diffusion)::value;
    const OperatorBundle& bundle = *ops.bundle;
    const int* outer = bundle.outer();
    const int* inner = bundle.inner();
    const double *wx = bundle.values(0), *wy = bundle.values(1), *wz = bundle.values(2),
                 *wl = bundle.values(3);
    ops.ghosted->assign(u);
    const double* ud = ops.ghosted->data();
    double* out = dudt.data();
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
    for (Index i = 0; i < n; ++i) {
      double gx[3] = {0, 0, 0}, gy[3] = {0, 0, 0}, gz[3] = {0, 0, 0}, lv[3] = {0, 0, 0};
      for (int k = outer[i]; k < outer[i + 1]; ++k) {
        const double* uj = ud + 3 * static_cast<std::size_t>(inner[k]);
        for (int c = 0; c < 3; ++c) {
          gx[c] += wx[k] * uj[c];
          gy[c] += wy[k] * uj[c];
          gz[c] += wz[k] * uj[c];
          if constexpr (diffuse) lv[c] += wl[k] * uj[c];
        }
      }
      const double* ui = ud + 3 * static_cast<std::size_t>(i);
      for (int c = 0; c < 3; ++c)
        out[3 * static_cast<std::size_t>(i) + c] =
            nu * lv[c] - (ui[0] * gx[c] + ui[1] * gy[c] + ui[2] * gz[c]);
    }
  };
  auto rhs = [advect_diffuse, imex](double, const Fields& u, Fields& dudt) {
    if (imex)
      advect_diffuse(u, dudt, std::false_type{});
    else
      advect_diffuse(u, dudt, std::true_type{});
  };
  auto faces = [&mesh, nu](double t, Fields& u) {
    for (Index i : mesh.boundary) u.row(i).setConstant(mesh.exact_at(i, t, nu));
  };
  if (!imex) return std::make_unique<ExplicitIntegrator>(params.time.scheme, n, 3, rhs, faces);
  ImplicitPart part;
  part.linear = std::move(ops.nu_lap);
  part.constraint = identity_matrix(n, mesh.block.column_count());
  part.group = &group;
  part.block = &mesh.block;
  part.boundary_data = faces;
  return std::make_unique<ImexIntegrator>(params.time.scheme, n, 3, rhs, std::move(part), faces,
                                          imex_solver_params());
}

// Step 4: the outputs: the L1 errors at every sample time, the fields and the diagonal profile at
// the output times. The reduced values (L1 sums, the diagonal's velocities) are on every
// process; the first one writes the files, every one its VTK piece (its owned nodes, their own
// Delaunay cells) with a .pvtu a frame. A restart goes on with the records it continues.
class Burgers3dOutput {
 public:
  Burgers3dOutput(const ProcessGroup& group, const Burgers3dNodes& mesh,
                  const Burgers3dParams& params, const std::optional<Checkpoint>& restart)
      : group_(group),
        mesh_(mesh),
        params_(params),
        l1_csv_({"t", "l1_u", "l1_v", "l1_w"},
                {"meshfree burgers3d: L1 error = mean |v_c - v_exact| over all nodes (SPEC 6.3)"}),
        diag_csv_({"t", "s", "u", "v", "w", "u_exact"},
                  {"meshfree burgers3d: velocity along the diagonal x = y = z = s"}),
        diagonal_values_(3 * mesh.axis.size()),
        exact_(mesh.owned()) {
    const DistributedBlock& block = mesh.block;
    if (block.split) piece_.emplace(owned_node_set(block, mesh.rows()));
    if (group.is_root() || block.split)
      vtk_.emplace(params.out, "burgers3d", params.vtk_cells, restart_time(restart), &group);
    if (vtk_ && block.split)
      vtk_->close_seams(block, {params.n, params.n, params.n});  // block.owned: flat grid indices
    // The diagonal x = y = z is grid node (k, k, k), node-set index k (1 + n + n^2); the ones
    // this process owns, as (k, owned row).
    const Index diagonal_stride = 1 + params.n + static_cast<Index>(params.n) * params.n;
    for (Index r = 0; r < mesh.owned(); ++r)
      if (block.owned[r] % diagonal_stride == 0)
        own_diagonal_.emplace_back(static_cast<std::size_t>(block.owned[r] / diagonal_stride), r);
  }

  void sample(double t, bool output, const Fields& V, Burgers3dResult& result) {
    const Index n = mesh_.owned();
    const double nu = params_.nu;
    for (Index i = 0; i < n; ++i) exact_[i] = mesh_.exact_at(i, t, nu);
    Burgers3dL1 e{t, 0, 0, 0};
    for (Index i = 0; i < n; ++i) {
      e.u += std::abs(V(i, 0) - exact_[i]);
      e.v += std::abs(V(i, 1) - exact_[i]);
      e.w += std::abs(V(i, 2) - exact_[i]);
    }
    const double total = static_cast<double>(mesh_.block.global_count);
    e.u = group_.sum(e.u) / total;
    e.v = group_.sum(e.v) / total;
    e.w = group_.sum(e.w) / total;
    result.l1.push_back(e);
    l1_csv_.add_row({t, e.u, e.v, e.w});
    if (!output) return;
    result.l1_out.push_back(e);
    l1_json_.push_back({{"t", t}, {"l1_u", e.u}, {"l1_v", e.v}, {"l1_w", e.w}});
    std::fill(diagonal_values_.begin(), diagonal_values_.end(), 0.0);
    for (const auto& [k, r] : own_diagonal_)
      for (int c = 0; c < 3; ++c) diagonal_values_[3 * k + c] = V(r, c);
    group_.sum_in_place(diagonal_values_);
    for (std::size_t k = 0; k < mesh_.axis.size(); ++k) {
      const double x = mesh_.axis[k], ex = Burgers3dExact::velocity(x, x, x, t, nu);
      diag_csv_.add_row({t, x, diagonal_values_[3 * k], diagonal_values_[3 * k + 1],
                         diagonal_values_[3 * k + 2], ex});
    }
    if (params_.write_vtk) {
      PointFields f;
      Eigen::MatrixXd vel = V.transpose(), vel_exact(3, n);
      for (Index i = 0; i < n; ++i) vel_exact.col(i).setConstant(exact_[i]);
      f.vectors = {{"velocity", vel}, {"velocity_exact", vel_exact}};
      f.scalars = {{"u", V.col(0)}, {"u_exact", exact_}};
      vtk_->write(t, piece_ ? *piece_ : mesh_.rows(), f);
    }
    group_.on_root([&] {  // a failed write stops every process
      l1_csv_.write(params_.out / "l1_error.csv");
      diag_csv_.write(params_.out / "diagonal_profiles.csv");
      std::printf("burgers3d: t = %-6.4g L1 error u %.3e v %.3e w %.3e\n", t, e.u, e.v, e.w);
      std::fflush(stdout);
    });
  }

  Json history() const {
    return {{"l1_csv", l1_csv_.rows_json()}, {"diagonal", diag_csv_.rows_json()}, {"l1", l1_json_}};
  }
  void restore(const Json& history) {
    l1_csv_.set_rows_json(history.at("l1_csv"));
    diag_csv_.set_rows_json(history.at("diagonal"));
    l1_json_ = history.at("l1");
  }
  const Json& l1_json() const { return l1_json_; }

 private:
  const ProcessGroup& group_;
  const Burgers3dNodes& mesh_;
  const Burgers3dParams& params_;
  std::optional<VtkSeriesWriter> vtk_;
  std::optional<NodeSet> piece_;
  std::vector<std::pair<std::size_t, Index>> own_diagonal_;
  CsvTable l1_csv_, diag_csv_;
  std::vector<double> diagonal_values_;
  Eigen::VectorXd exact_;
  Json l1_json_ = Json::array();
};

}  // namespace

// The run: nodes, operators and the explicit step, state and integrator, outputs, then the
// march with its samples, checkpoints (the velocity, the time and step, the records so far)
// and restart.
static Burgers3dResult run_burgers3d_steps(CaseRun& run, const Burgers3dParams& params) {
  const ProcessGroup& group = run.group();
  RunRecord& record = run.record();

  const Burgers3dNodes mesh(group, params);
  record.lap("setup");
  Burgers3dOperators ops = build_burgers3d_operators(group, mesh, params);
  const StabilityRadii radii{params.nu * ops.rho_lap, 1.0 * ops.rho_grad};  // |v| <= 1 here
  const double dt = chosen_time_step(params.time, radii);
  record.lap("operator_build");

  Fields V(mesh.owned(), 3);  // owned rows x (u, v, w)
  for (Index i = 0; i < mesh.owned(); ++i) V.row(i).setConstant(mesh.exact_at(i, 0.0, params.nu));
  const std::unique_ptr<TimeStepper> integrator =
      make_burgers3d_integrator(group, mesh, ops, params);
  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "burgers3d");
  Burgers3dOutput output(group, mesh, params, restart);
  Burgers3dResult result;

  // Sampling stops must not shorten the step: sample no more often than once per step.
  TimeLoopParams time = params.time;
  time.physical = {0.0, 1.0,
                   "maximum principle: u, v and w stay between the extremes 0 and 1 of the front"};
  const double interval = std::max(params.sample_interval, dt);
  for (double t = interval; t < time.output_times.back(); t += interval)
    time.sample_times.push_back(t);
  Json& s = record.summary();
  s["parameters"] = {{"n", params.n},
                     {"nodes", mesh.block.global_count},
                     {"nu", params.nu},
                     {"method", method_json(params.method, *mesh.engine)},
                     {"time", time_json(params.time, dt)},
                     {"sample_interval", interval},
                     {"out", params.out.string()}};
  s["metrics"]["spectral_radius"] = {{"laplacian", ops.rho_lap}, {"gradient_sum", ops.rho_grad}};
  s["processes"] = {{"count", group.size},
                    {"owned_nodes", mesh.block.owned_counts},
                    {"halo_nodes", mesh.block.ghost_counts},
                    {"partitioner", mesh.block.partitioner}};

  long steps_before = 0;
  auto save_checkpoint = [&](double t, long steps) {
    Checkpoint cp("burgers3d", t, steps_before + steps, s["parameters"]);
    cp.history = output.history();
    cp.node_fields["V"] = V;  // the owned rows: every process writes its own
    write_checkpoint(group, mesh.block, params.out, cp);
  };
  if (restart) {
    require_same_parameters(*restart, s["parameters"]);
    V = read_node_field(group, mesh.block, *restart, "V");
    output.restore(restart->history);
    steps_before = restart->step;
    resume_time_loop(time, restart->time);
    print_restart("burgers3d", params.checkpoint, *restart, mesh.block.global_count);
  } else {
    output.sample(0.0, true, V, result);
  }
  const std::vector<double> samples = time.sample_times;
  const std::vector<double> saves =
      checkpoint_times(params.checkpoint.interval, time.start_time, time.output_times.back());
  time.sample_times.insert(time.sample_times.end(), saves.begin(), saves.end());
  // The final sample's rows go into the checkpoint only when t is one of the run's own sample
  // or output times (the restart goes on after t): a restart's tables are the uninterrupted run's.
  time.on_interrupt = [&](double t, long steps) {
    const bool is_output = holds_time(time.output_times, t);
    if (!is_output && holds_time(samples, t)) output.sample(t, false, V, result);  // its L1 row
    if (is_output) output.sample(t, true, V, result);
    save_checkpoint(t, steps);
    if (!is_output) output.sample(t, true, V, result);  // the final frame, not in the checkpoint
  };
  time.agree = step_agreement(group);
  s["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  const TimeLoopStats stats = record.run([&] {
    if (time.output_times.empty()) return TimeLoopStats{};
    return run_time_loop(time, dt, *integrator, V, mesh.rows(), {"u", "v", "w"},
                         [&](double t, bool is_output, long steps) {
                           if (is_output || holds_time(samples, t))
                             output.sample(t, is_output, V, result);
                           if (holds_time(saves, t)) save_checkpoint(t, steps);
                         });
  });
  s["metrics"]["l1_error"] = output.l1_json();
  s["metrics"]["steps"] = steps_before + stats.steps;
  record_largest_step(s["parameters"]["time"], params.time, stats.largest_step);
  s["metrics"]["stepper"] = stepper_json(*integrator);
  if (group.size > 1) s["processes"]["peak_memory_mb"] = process_peaks_mb(group);
  s["metrics"]["node_steps_per_second"] = static_cast<double>(stats.steps) *
                                          static_cast<double>(mesh.block.global_count) /
                                          std::max(1e-9, s["timings"]["solve"].get<double>());
  return result;
}

Burgers3dResult run_burgers3d(const Burgers3dParams& params) {
  return run_case("burgers3d", params,
                  [&](CaseRun& run) { return run_burgers3d_steps(run, params); });
}

}  // namespace meshfree
