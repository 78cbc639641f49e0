#include "problems/burgers2d_adaptive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <chrono>
#include <memory>

#include "adapt/delaunay_nodes.hpp"
#include "adapt/refinement_indicator.hpp"
#include "adapt/solution_transfer.hpp"
#include "core/errors.hpp"
#include "core/memory_estimate.hpp"
#include "core/imex_integrator.hpp"
#include "core/progress_display.hpp"
#include "output/atomic_file.hpp"
#include "output/output_lock.hpp"
#include "output/csv_writer.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/adaptive_schedule.hpp"
#include "problems/run_record.hpp"

namespace meshfree {

double Burgers2dExact::velocity(double x, double y, double t, double nu) {
  const double z = (x + y - t) / (2.0 * nu);
  return z > 0.0 ? std::exp(-z) / (1.0 + std::exp(-z)) : 1.0 / (1.0 + std::exp(z));
}

Burgers2dParams::Burgers2dParams() {
  method.method = "rbf-fd";
  // Measured at nu = 0.005 (t = 0.5): threshold 20 leaves the front's tails on the h0 lattice
  // (max error 4.8e-3 with 6276 nodes), threshold 5 resolves them (1.4e-3 with 7210 nodes).
  adapt.threshold = 5.0;
  // Coarsen only below threshold / 20: with / 4 nodes ahead of the front flapped between passes
  // and each re-insertion interpolated again; the max error grew from 1.1e-3 (t = 0.25) to
  // 3.2e-3 (t = 1); with / 20 it stays at 1.1-1.2e-3 to t = 1 (and the run is 20% faster).
  adapt.coarsen_fraction = 0.05;
  adapt.max_levels = 3;
  // 25 nearest nodes at least: with 20 a boundary node beside a finer strip along the wall had
  // a stencil of three columns whose cubic system was singular (rcond 1e-20).
  method.rbf_fd.min_size_factor = 2.5;
  for (int k = 1; k <= 6; ++k) time.output_times.push_back(0.25 * k);
}

void Burgers2dParams::validate() const {
  require_param(nu > 0.0 && nu <= 10.0, "--nu", nu, "in (0, 10]");
  require_param(n0 >= 5 && n0 <= 2049, "--n0", n0, "an integer in [5, 2049]");
  require_param(adapt_interval > 0.0, "--adapt-interval", adapt_interval, "> 0");
  require_param(adapt.max_levels <= 8, "--max-levels", adapt.max_levels, "an integer in [0, 8] in 2D");
  adapt.validate();
  method.validate();
  require_memory_fits(double(n0) * n0, 2, MemoryModel::Explicit, method.method == "rbf-fd", "--n0", std::to_string(n0));
  if (method.method == "sph")
    throw InputError("invalid parameter --method = sph: burgers2d-adaptive's indicator needs the second "
                     "derivatives (dxx, dyy, dxy), which standard SPH does not provide; use gsph, rbf or rbf-fd");
  time.validate();
}

namespace {

// Everything that depends on the node set, rebuilt together after each change.
struct Discretisation {
  NodeSet nodes;
  Stencils stencils;
  Operators ops;
  SparseMatrix dx, dy, lap;  // boundary rows zeroed
  std::vector<Index> boundary;
  double rho_grad = 0.0, rho_lap = 0.0;

  // previous: the discretisation before the change, whose unchanged rows are copied (or null).
  Discretisation(const DelaunayNodes2d& mesh, const MethodParams& method, const Discretisation* previous,
                 ReuseStats& reuse)
      : nodes(mesh.node_set()) {
    auto engine = make_engine(method, 2);
    const Op want[] = {Op::Dx, Op::Dy, Op::Dxx, Op::Dyy, Op::Dxy, Op::Laplacian};
    PreviousBuild prev;
    if (previous) prev = {&previous->nodes, &previous->stencils, &previous->ops};
    ops = build_operators(nodes, *engine, want, nullptr, &stencils, previous ? &prev : nullptr, &reuse);
    boundary = nodes.nodes_of_kind(BoundaryKind::Dirichlet);
    dx = without_rows(ops[Op::Dx], boundary);
    dy = without_rows(ops[Op::Dy], boundary);
    lap = without_rows(ops[Op::Laplacian], boundary);
    rho_grad = spectral_radius_estimate(dx) + spectral_radius_estimate(dy);
    rho_lap = spectral_radius_estimate(lap);
  }
};

std::unique_ptr<Discretisation> rebuild(const DelaunayNodes2d& mesh, const MethodParams& method, double t,
                                        const Discretisation* previous, ReuseStats& total) {
  try {
    ReuseStats reuse;
    auto d = std::make_unique<Discretisation>(mesh, method, previous, reuse);
    total.copied += reuse.copied;
    total.computed += reuse.computed;
    return d;
  } catch (const InputError& e) {
    throw RunError("building the operators at t = " + std::to_string(t) + " (" + std::to_string(mesh.size()) +
                   " nodes) failed: " + e.what());
  }
}

}  // namespace

Burgers2dResult run_burgers2d_adaptive(const Burgers2dParams& params) {
  RunRecord record("burgers2d-adaptive", params.out);
  params.validate();
  const OutputLock lock(params.out);  // one run per folder, for the whole run
  record.begin(params.run_config);
  Burgers2dResult result;
  const double nu = params.nu;
  const int levels = params.adaptive ? params.adapt.max_levels : 0;
  const SecondDerivativeIndicator indicator;
  auto exact_fields = [&](const NodeSet& nodes, double t) {
    Fields v(nodes.size(), 2);
    for (Index i = 0; i < nodes.size(); ++i)
      v.row(i).setConstant(Burgers2dExact::velocity(nodes.coord(i, 0), nodes.coord(i, 1), t, nu));
    return v;
  };

  // 1. The lattice, refined to the initial front: adaptation passes on the exact initial data
  //    until the node set stops changing (at most one level per pass).
  DelaunayNodes2d mesh(params.n0, 0.0, 1.0, levels);
  ReuseStats rows;
  auto disc = rebuild(mesh, params.method, 0.0, nullptr, rows);
  int passes = 0;
  for (int pass = 0; params.adaptive && pass <= levels; ++pass) {
    const Fields v0 = exact_fields(disc->nodes, 0.0);
    const DelaunayNodes2d::Change c = mesh.adapt(indicator.evaluate(disc->nodes, disc->ops, v0.col(0)), params.adapt);
    if (c.inserted + c.removed == 0) break;
    result.inserted += c.inserted;
    result.removed += c.removed;
    ++passes;
    disc = rebuild(mesh, params.method, 0.0, params.incremental_rebuild ? disc.get() : nullptr, rows);
  }
  Fields V = exact_fields(disc->nodes, 0.0);
  record.lap("setup");

  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "burgers2d-adaptive");
  VtkSeriesWriter vtk(params.out, "burgers2d-adaptive", params.vtk_cells,
                      restart ? std::optional<double>(restart->time) : std::nullopt);
  CsvTable err_csv({"t", "nodes", "max_error", "l1_error", "l1_area_error"},
                   {"meshfree burgers2d-adaptive: error over both components and all nodes at the output times"});
  CsvTable count_csv({"t", "nodes", "min_dx"}, {"meshfree burgers2d-adaptive: node count at every adaptation pass"});
  Json error_json = Json::array();
  auto write_frame = [&](double t) {
    const NodeSet& nodes = disc->nodes;
    const Fields exact = exact_fields(nodes, t);
    PointFields f;
    const std::vector<int> lv = mesh.levels();
    Eigen::VectorXi level(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) level[i] = lv[static_cast<std::size_t>(i)];
    Eigen::MatrixXd vel(3, nodes.size()), vel_exact(3, nodes.size());
    vel.setZero();
    vel_exact.setZero();
    vel.topRows(2) = V.transpose();
    vel_exact.topRows(2) = exact.transpose();
    f.scalars = {{"u", V.col(0)}, {"v", V.col(1)}, {"u_exact", exact.col(0)}};
    f.vectors = {{"velocity", vel}, {"velocity_exact", vel_exact}};
    f.integers = {{"level", level}};
    vtk.write(t, nodes, f);
  };
  auto write_output = [&](double t) {
    const NodeSet& nodes = disc->nodes;
    const Fields exact = exact_fields(nodes, t);
    const double err = (V - exact).cwiseAbs().maxCoeff();
    const double l1 = (V - exact).cwiseAbs().sum() / (2.0 * nodes.size());
    const double l1_area = nodes.volumes().dot((V - exact).cwiseAbs().rowwise().sum()) / (2.0 * nodes.volumes().sum());
    result.snapshots.push_back({t, err, l1, l1_area, nodes.size()});
    if (t > 0.0) result.max_error = std::max(result.max_error, err);
    error_json.push_back({{"t", t}, {"max_error", err}, {"l1_error", l1}, {"l1_area_error", l1_area},
                          {"nodes", nodes.size()}});
    err_csv.add_row({t, static_cast<double>(nodes.size()), err, l1, l1_area});
    err_csv.write(params.out / "errors.csv");
    if (params.write_vtk) write_frame(t);
    std::printf("burgers2d-adaptive: t = %.4f  nodes %6d  max error %.3e  L1 %.3e  L1(area) %.3e\n", t, nodes.size(),
                err, l1, l1_area);
    std::fflush(stdout);
  };
  auto record_nodes = [&](double t) {
    count_csv.add_row({t, static_cast<double>(disc->nodes.size()), disc->nodes.min_spacing()});
    count_csv.write(params.out / "node_count.csv");  // kept current, so a failed run still has it
    result.max_nodes = std::max(result.max_nodes, disc->nodes.size());
  };

  Json& s = record.summary();
  s["parameters"] = {{"nu", nu},
                     {"n0", params.n0},
                     {"adaptive", params.adaptive},
                     {"threshold", params.adapt.threshold},
                     {"coarsen_fraction", params.adapt.coarsen_fraction},
                     {"max_levels", levels},
                     {"finest_spacing", mesh.finest_spacing()},
                     {"adapt_interval", params.adapt_interval},
                     {"indicator", indicator.name()},
                     {"insertion", "CGAL Delaunay_triangulation_2, midpoints of edges, graded 2:1"},
                     {"method", method_json(params.method, *make_engine(params.method, 2))},
                     {"time", time_json(params.time, params.time.dt)},
                     {"out", params.out.string()}};

  // 2. March segment by segment: each ends at an output or adaptation time.
  const std::vector<double> stops = adaptive_stops(params.time.output_times, params.adapt_interval, params.adaptive);
  long steps = 0;
  double largest_step = 0.0;
  double t = 0.0, t_adapt = 0.0, adapt_seconds = 0.0;
  // 3. Checkpoints: the lattice points (the triangulation is a function of them), V, the
  // clocks and the records; when interrupted inside a segment, that segment's step too.
  double resume_dt = 0.0;
  // Interrupted on the step that reached a stop: that stop's adaptation and output are still to do.
  bool resume_pending = false;
  auto save_checkpoint = [&](double at, long step_count, double segment_dt, bool stop_pending) {
    Checkpoint cp("burgers2d-adaptive", at, step_count, s["parameters"]);
    cp.history = {{"errors_csv", err_csv.rows_json()},
                  {"node_count_csv", count_csv.rows_json()},
                  {"errors", error_json},
                  {"t_adapt", t_adapt},
                  {"passes", passes},
                  {"inserted", result.inserted},
                  {"removed", result.removed},
                  {"max_nodes", result.max_nodes},
                  {"max_error", result.max_error},
                  {"largest_step", largest_step},
                  {"segment_dt", segment_dt}, {"stop_pending", stop_pending}};
    cp.arrays["V"] = V;
    cp.arrays["lattice"] = mesh.lattice_points();
    write_checkpoint(params.out, cp);
  };
  if (restart) {
    require_same_parameters(*restart, s["parameters"]);
    const Json& h = restart->history;
    mesh.restore(restart->arrays.at("lattice"));
    disc = rebuild(mesh, params.method, restart->time, nullptr, rows);
    V = restart->arrays.at("V");
    if (V.rows() != disc->nodes.size()) throw InputError("invalid parameter --restart: V and the nodes differ in size");
    err_csv.set_rows_json(h.at("errors_csv"));
    count_csv.set_rows_json(h.at("node_count_csv"));
    error_json = h.at("errors");
    t_adapt = h.at("t_adapt").get<double>();
    passes = h.at("passes").get<int>();
    result.inserted = h.at("inserted").get<int>();
    result.removed = h.at("removed").get<int>();
    result.max_nodes = h.at("max_nodes").get<Index>();
    result.max_error = h.at("max_error").get<double>();
    largest_step = h.at("largest_step").get<double>();
    resume_dt = h.at("segment_dt").get<double>();
    resume_pending = h.at("stop_pending").get<bool>();
    steps = restart->step;
    t = restart->time;
    print_restart("burgers2d-adaptive", params.checkpoint, *restart, disc->nodes.size());
  } else {
    record_nodes(0.0);
    write_output(0.0);
  }
  CheckpointSchedule saves(params.checkpoint.interval, t, params.time.output_times.back());
  s["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  // The integrator of the current nodes (rebuilt after each change): explicit, or IMEX with
  // nu lap implicit and the Dirichlet boundary (exact values) in its system.
  Fields vx, vy, lv;
  std::unique_ptr<TimeStepper> stepper;
  StepperTally tally;
  auto make_stepper = [&] {
    const NodeSet& nodes = disc->nodes;
    const Index n = nodes.size();
    vx.resize(n, 2);
    vy.resize(n, 2);
    lv.resize(n, 2);
    auto exact_boundary = [&nodes, &disc, nu](double ts, Fields& w) {
      for (Index i : disc->boundary)
        w.row(i).setConstant(Burgers2dExact::velocity(nodes.coord(i, 0), nodes.coord(i, 1), ts, nu));
    };
    const bool imex = is_imex(params.time.scheme);
    const double nu_explicit = imex ? 0.0 : nu;
    auto rhs = [&, nu_explicit](double, const Fields& w, Fields& dwdt) {
      apply(disc->dx, w, vx);
      apply(disc->dy, w, vy);
      if (nu_explicit != 0.0) apply(disc->lap, w, lv);
      for (int c = 0; c < 2; ++c) {
        dwdt.col(c) = -w.col(0).cwiseProduct(vx.col(c)) - w.col(1).cwiseProduct(vy.col(c));
        if (nu_explicit != 0.0) dwdt.col(c) += nu_explicit * lv.col(c);
      }
    };
    if (imex) {
      ImplicitPart part;
      part.linear = nu * disc->lap;
      part.constraint = identity_matrix(n);
      part.boundary_data = exact_boundary;
      stepper = std::make_unique<ImexIntegrator>(params.time.scheme, n, 2, rhs, std::move(part), exact_boundary,
                                                 imex_solver_params());
    } else {
      stepper = std::make_unique<ExplicitIntegrator>(params.time.scheme, n, 2, rhs, exact_boundary);
    }
  };
  record.run([&] {
    ProgressDisplay progress("burgers2d-adaptive", 0.0, params.time.output_times.back());
    for (double stop : stops) {
      const bool pending = resume_pending && std::abs(stop - t) < 1e-12;
      if (stop - t < 1e-12 && !pending) continue;
      resume_pending = false;
      const NodeSet& nodes = disc->nodes;
      if (!pending) {
        progress.update(t, steps);
        const double vmax = std::max(1e-12, V.cwiseAbs().maxCoeff());
        const double dt = resume_dt > 0.0 ? resume_dt
                          : params.time.dt > 0.0
                              ? params.time.dt
                              : stable_time_step(params.time.scheme, {nu * disc->rho_lap, vmax * disc->rho_grad},
                                                 params.time.safety);
        resume_dt = 0.0;
        if (!stepper) make_stepper();
        TimeLoopParams seg = params.time;
        seg.physical = {0.0, 1.0, "maximum principle: u and v stay between the extremes 0 and 1 of the front"};
        seg.start_time = t;
        seg.output_times = {stop};
        seg.sample_times.clear();
        seg.progress = false;
        seg.on_interrupt = [&](double at, long seg_steps) {
          // On the step that reached the stop, the stop's own work (adaptation, output) is left to
          // the restart, which does it before stepping on.
          const bool at_stop = std::abs(at - stop) < 1e-12;
          if (params.write_vtk && !(at_stop && is_output_time(params.time.output_times, stop))) write_frame(at);
          save_checkpoint(at, steps + seg_steps, dt, at_stop);
        };
        const TimeLoopStats seg_stats = run_time_loop(seg, dt, *stepper, V, nodes, {"u", "v"}, [](double, bool, long) {});
        steps += seg_stats.steps;
        largest_step = std::max(largest_step, seg_stats.largest_step);
      }
      t = stop;
      const bool output = is_output_time(params.time.output_times, stop);
      if (params.adaptive && stop >= t_adapt + params.adapt_interval - 1e-12) {
        t_adapt = stop;
        ++passes;
        const auto start = std::chrono::steady_clock::now();
        const DelaunayNodes2d::Change c = mesh.adapt(indicator.evaluate(nodes, disc->ops, V.col(0)), params.adapt);
        if (c.inserted + c.removed > 0) {
          result.inserted += c.inserted;
          result.removed += c.removed;
          std::unique_ptr<Discretisation> next =
              rebuild(mesh, params.method, stop, params.incremental_rebuild ? disc.get() : nullptr, rows);
          Fields moved(next->nodes.size(), 2);
          for (int k = 0; k < 2; ++k) moved.col(k) = transfer_field(nodes, V.col(k), next->nodes);
          disc = std::move(next);
          tally.retire(stepper);  // its operators were those of the old nodes
          V = moved;
        }
        adapt_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        record_nodes(stop);
      }
      if (output) {
        progress.clear();
        write_output(stop);
      }
      if (saves.due(stop)) save_checkpoint(stop, steps, 0.0, false);
    }
    return 0;
  });
  s["metrics"]["errors"] = error_json;
  s["metrics"]["max_error"] = result.max_error;
  result.rows_copied = rows.copied;
  result.rows_computed = rows.computed;
  s["metrics"]["max_nodes"] = result.max_nodes;
  s["metrics"]["steps"] = steps;
  record_largest_step(s["parameters"]["time"], params.time, largest_step);
  tally.retire(stepper);
  s["metrics"]["stepper"] = tally.json();
  // seconds: marking, CGAL insertion/removal, operators and transfer, inside the solve time.
  s["metrics"]["adaptation"] = {{"passes", passes},
                                {"inserted", result.inserted},
                                {"removed", result.removed},
                                {"seconds", adapt_seconds},
                                {"incremental_rebuild", params.incremental_rebuild},
                                {"rows_copied", rows.copied},
                                {"rows_computed", rows.computed}};
  record.finish();
  result.summary = s;
  return result;
}

}  // namespace meshfree
