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

static Burgers3dResult run_burgers3d_steps(CaseRun& run, const Burgers3dParams& params) {
  const ProcessGroup& group = run.group();
  RunRecord& record = run.record();
  Burgers3dResult result;
  const double nu = params.nu;

  // 1. Nodes: every face node is Dirichlet with the exact solution (values set per stage).
  // This process's rows: the owned block of the split (all nodes on one process); row i of
  // the fields is node i of `row_nodes` (the local node set, whose first nodes are the owned ones).
  // Split, each process generates its box of the grid and its halo (core/parallel/grid_block), and
  // no process holds the whole grid, unless a -mat_partitioning_type asks for the stencil graph's
  // split (core/parallel/graph_partition), or a stencil's tie makes the boxes' stencils uncertain:
  // these need the whole grid on every process.
  const std::vector<double> axis = uniform_axis(0.0, 1.0, params.n);
  auto engine = make_engine(params.method, 3);
  const WeightEngine* engines[] = {engine.get()};
  std::optional<DistributedBlock> generated;
  if (group.size > 1 && !graph_partitioner_requested())
    generated = make_grid_block(group, {axis, axis, axis}, engines);
  std::optional<NodeSet> whole;
  if (!generated) whole.emplace(uniform_grid(3, params.n));
  const DistributedBlock block =
      generated ? std::move(*generated) : make_distributed_block(group, *whole, engines);
  const NodeSet& row_nodes = block.split ? block.local : *whole;
  const Index n = block.owned_count();
  std::vector<Index> boundary;
  for (Index i = 0; i < n; ++i)
    if (row_nodes.tag(i).kind == BoundaryKind::Dirichlet) boundary.push_back(i);
  auto exact_at = [&](Index i, double t) {
    return Burgers3dExact::velocity(row_nodes.coord(i, 0), row_nodes.coord(i, 1),
                                    row_nodes.coord(i, 2), t, nu);
  };
  record.lap("setup");

  // 2. Operators, restricted to the interior rows, and the explicit step.
  // The four operators share the stencil pattern, so one pass over it gives grad and lap of all
  // three components (the loop is memory-bound: this reads the indices once instead of four
  // times). Only the bundle outlives this block (and, for IMEX, nu lap, the implicit part).
  const bool imex = is_imex(params.time.scheme);
  double rho_lap = 0.0, rho_grad = 0.0;
  SparseMatrix nu_lap;
  const OperatorBundle bundle = [&] {
    const Op ops[] = {Op::Dx, Op::Dy, Op::Dz, Op::Laplacian};
    const std::vector<SparseMatrix> D = owned_row_operators(block, row_nodes, *engine, ops);
    const SparseMatrix dx = without_rows(D[0], boundary);
    const SparseMatrix dy = without_rows(D[1], boundary);
    const SparseMatrix dz = without_rows(D[2], boundary);
    const SparseMatrix lap = without_rows(D[3], boundary);
    rho_lap = distributed_spectral_radius(group, block, lap);
    rho_grad = distributed_spectral_radius(group, block, dx) +
               distributed_spectral_radius(group, block, dy) +
               distributed_spectral_radius(group, block, dz);
    if (imex) nu_lap = nu * lap;
    return OperatorBundle({&dx, &dy, &dz, &lap});
  }();
  const StabilityRadii radii{nu * rho_lap, 1.0 * rho_grad};  // |v| <= 1 for this solution
  const double dt = params.time.dt > 0.0
                        ? params.time.dt
                        : stable_time_step(params.time.scheme, radii, params.time.safety);
  record.lap("operator_build");

  // 3. State (owned rows x 3: u, v, w) and the semi-discrete right-hand side (IMEX: without
  // the diffusion, which is the implicit part with the faces' Dirichlet rows). The products
  // read the owned values and the halo's, which `ghosted` fetches from their processes.
  Fields V(n, 3);
  GhostedFields ghosted(group, block, 3);
  for (Index i = 0; i < n; ++i) V.row(i).setConstant(exact_at(i, 0.0));
  // IMEX leaves the Laplacian out of the explicit pass (one value array fewer to read).
  auto advect_diffuse = [&](const Fields& u, Fields& dudt, auto with_diffusion) {
    constexpr bool diffuse = decltype(with_diffusion)::value;
    const int* outer = bundle.outer();
    const int* inner = bundle.inner();
    const double *wx = bundle.values(0), *wy = bundle.values(1), *wz = bundle.values(2),
                 *wl = bundle.values(3);
    ghosted.assign(u);
    const double* ud = ghosted.data();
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
  auto rhs = [&](double, const Fields& u, Fields& dudt) {
    if (imex)
      advect_diffuse(u, dudt, std::false_type{});
    else
      advect_diffuse(u, dudt, std::true_type{});
  };
  auto constrain = [&](double t, Fields& u) {
    for (Index i : boundary) u.row(i).setConstant(exact_at(i, t));
  };
  std::unique_ptr<TimeStepper> integrator;
  if (imex) {
    ImplicitPart part;
    part.linear = std::move(nu_lap);
    part.constraint = identity_matrix(n, block.column_count());
    part.group = &group;
    part.block = &block;
    part.boundary_data = [&](double t, Fields& b) {
      for (Index i : boundary) b.row(i).setConstant(exact_at(i, t));
    };
    integrator = std::make_unique<ImexIntegrator>(params.time.scheme, n, 3, rhs, std::move(part),
                                                  constrain, imex_solver_params());
  } else {
    integrator = std::make_unique<ExplicitIntegrator>(params.time.scheme, n, 3, rhs, constrain);
  }

  // 4. Outputs: L1 errors at every sample time, fields and diagonal profiles at output times.
  // The reduced values (L1 sums, the diagonal's velocities) are on every process; the first
  // one writes the files.
  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "burgers3d");
  // One VTK piece per process (its owned nodes, their own Delaunay cells) and a .pvtu a frame.
  std::optional<VtkSeriesWriter> vtk;
  std::optional<NodeSet> piece;
  if (block.split) piece.emplace(owned_node_set(block, row_nodes));
  if (group.is_root() || block.split)
    vtk.emplace(params.out, "burgers3d", params.vtk_cells,
                restart ? std::optional<double>(restart->time) : std::nullopt, &group);
  if (vtk && block.split)
    vtk->close_seams(block, {params.n, params.n, params.n});  // block.owned: flat grid indices
  // The diagonal x = y = z is grid node (k, k, k), node-set index k (1 + n + n^2); the ones
  // this process owns, as (k, owned row).
  const Index diagonal_stride = 1 + params.n + static_cast<Index>(params.n) * params.n;
  std::vector<std::pair<std::size_t, Index>> own_diagonal;
  for (Index r = 0; r < n; ++r)
    if (block.owned[r] % diagonal_stride == 0)
      own_diagonal.emplace_back(static_cast<std::size_t>(block.owned[r] / diagonal_stride), r);
  const std::size_t diagonal_size = axis.size();
  std::vector<double> diagonal_values(3 * diagonal_size);
  CsvTable l1_csv(
      {"t", "l1_u", "l1_v", "l1_w"},
      {"meshfree burgers3d: L1 error = mean |v_c - v_exact| over all nodes (SPEC 6.3)"});
  CsvTable diag_csv({"t", "s", "u", "v", "w", "u_exact"},
                    {"meshfree burgers3d: velocity along the diagonal x = y = z = s"});
  Eigen::VectorXd exact(n);
  Json l1_json = Json::array();
  auto sample = [&](double t, bool output, long) {
    for (Index i = 0; i < n; ++i) exact[i] = exact_at(i, t);
    Burgers3dL1 e{t, 0, 0, 0};
    for (Index i = 0; i < n; ++i) {
      e.u += std::abs(V(i, 0) - exact[i]);
      e.v += std::abs(V(i, 1) - exact[i]);
      e.w += std::abs(V(i, 2) - exact[i]);
    }
    const double total = static_cast<double>(block.global_count);
    e.u = group.sum(e.u) / total;
    e.v = group.sum(e.v) / total;
    e.w = group.sum(e.w) / total;
    result.l1.push_back(e);
    l1_csv.add_row({t, e.u, e.v, e.w});
    if (!output) return;
    result.l1_out.push_back(e);
    l1_json.push_back({{"t", t}, {"l1_u", e.u}, {"l1_v", e.v}, {"l1_w", e.w}});
    std::fill(diagonal_values.begin(), diagonal_values.end(), 0.0);
    for (const auto& [k, r] : own_diagonal)
      for (int c = 0; c < 3; ++c) diagonal_values[3 * k + c] = V(r, c);
    group.sum_in_place(diagonal_values);
    for (std::size_t k = 0; k < diagonal_size; ++k) {
      const double x = axis[k], ex = Burgers3dExact::velocity(x, x, x, t, nu);
      diag_csv.add_row({t, x, diagonal_values[3 * k], diagonal_values[3 * k + 1],
                        diagonal_values[3 * k + 2], ex});
    }
    if (params.write_vtk) {
      PointFields f;
      Eigen::MatrixXd vel = V.transpose(), vel_exact(3, n);
      for (Index i = 0; i < n; ++i) vel_exact.col(i).setConstant(exact[i]);
      f.vectors = {{"velocity", vel}, {"velocity_exact", vel_exact}};
      f.scalars = {{"u", V.col(0)}, {"u_exact", exact}};
      vtk->write(t, piece ? *piece : row_nodes, f);
    }
    group.on_root([&] {  // a failed write stops every process
      l1_csv.write(params.out / "l1_error.csv");
      diag_csv.write(params.out / "diagonal_profiles.csv");
      std::printf("burgers3d: t = %-6.4g L1 error u %.3e v %.3e w %.3e\n", t, e.u, e.v, e.w);
      std::fflush(stdout);
    });
  };

  // Sampling stops must not shorten the step: sample no more often than once per step.
  TimeLoopParams time = params.time;
  time.physical = {0.0, 1.0,
                   "maximum principle: u, v and w stay between the extremes 0 and 1 of the front"};
  const double interval = std::max(params.sample_interval, dt);
  for (double t = interval; t < time.output_times.back(); t += interval)
    time.sample_times.push_back(t);
  Json& s = record.summary();
  s["parameters"] = {{"n", params.n},
                     {"nodes", block.global_count},
                     {"nu", nu},
                     {"method", method_json(params.method, *engine)},
                     {"time", time_json(params.time, dt)},
                     {"sample_interval", interval},
                     {"out", params.out.string()}};
  s["metrics"]["spectral_radius"] = {{"laplacian", rho_lap}, {"gradient_sum", rho_grad}};
  s["processes"] = {{"count", group.size},
                    {"owned_nodes", block.owned_counts},
                    {"halo_nodes", block.ghost_counts},
                    {"partitioner", block.partitioner}};

  // 5. Checkpoints: the velocity, the time and step, and the records so far.
  long steps_before = 0;
  auto save_checkpoint = [&](double t, long steps) {
    Checkpoint cp("burgers3d", t, steps_before + steps, s["parameters"]);
    cp.history = {
        {"l1_csv", l1_csv.rows_json()}, {"diagonal", diag_csv.rows_json()}, {"l1", l1_json}};
    cp.node_fields["V"] = V;  // the owned rows: every process writes its own
    write_checkpoint(group, block, params.out, cp);
  };
  if (restart) {
    require_same_parameters(*restart, s["parameters"]);
    V = read_node_field(group, block, *restart, "V");
    l1_csv.set_rows_json(restart->history.at("l1_csv"));
    diag_csv.set_rows_json(restart->history.at("diagonal"));
    l1_json = restart->history.at("l1");
    steps_before = restart->step;
    resume_time_loop(time, restart->time);
    print_restart("burgers3d", params.checkpoint, *restart, block.global_count);
  } else {
    sample(0.0, true, 0);
  }
  const std::vector<double> samples = time.sample_times;
  const std::vector<double> saves =
      checkpoint_times(params.checkpoint.interval, time.start_time, time.output_times.back());
  time.sample_times.insert(time.sample_times.end(), saves.begin(), saves.end());
  time.on_interrupt = [&](double t, long steps) {
    sample(t, true, steps);
    save_checkpoint(t, steps);
  };
  time.agree = step_agreement(group);
  s["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  const TimeLoopStats stats = record.run([&] {
    if (time.output_times.empty()) return TimeLoopStats{};
    return run_time_loop(time, dt, *integrator, V, row_nodes, {"u", "v", "w"},
                         [&](double t, bool output, long steps) {
                           if (output || holds_time(samples, t)) sample(t, output, steps);
                           if (holds_time(saves, t)) save_checkpoint(t, steps);
                         });
  });
  s["metrics"]["l1_error"] = l1_json;
  s["metrics"]["steps"] = steps_before + stats.steps;
  record_largest_step(s["parameters"]["time"], params.time, stats.largest_step);
  s["metrics"]["stepper"] = stepper_json(*integrator);
  if (group.size > 1) s["processes"]["peak_memory_mb"] = process_peaks_mb(group);
  s["metrics"]["node_steps_per_second"] = static_cast<double>(stats.steps) *
                                          static_cast<double>(block.global_count) /
                                          std::max(1e-9, s["timings"]["solve"].get<double>());
  return result;
}

Burgers3dResult run_burgers3d(const Burgers3dParams& params) {
  return run_case("burgers3d", params,
                  [&](CaseRun& run) { return run_burgers3d_steps(run, params); });
}

}  // namespace meshfree
