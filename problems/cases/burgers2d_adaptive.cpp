#include "problems/cases/burgers2d_adaptive.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "adapt/delaunay_nodes.hpp"
#include "adapt/refinement_indicator.hpp"
#include "adapt/solution_transfer.hpp"
#include "core/common/errors.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/common/progress_display.hpp"
#include "core/time/imex_integrator.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/output_lock.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/cases/burgers3d.hpp"
#include "problems/common/adaptive_march.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/run_record.hpp"

namespace meshfree {

double Burgers2dExact::velocity(double x, double y, double t, double nu) {
  const double z = (x + y - t) / (2.0 * nu);
  return z > 0.0 ? std::exp(-z) / (1.0 + std::exp(-z)) : 1.0 / (1.0 + std::exp(z));
}

Burgers2dParams::Burgers2dParams() : RunOutput("runs/burgers2d-adaptive") {
  method.method = "rbf-fd";
  // GSPH-W3 by default, as for the cavity and natconv. W4 and W5 run the default front too at
  // their 2D defaults (max error 1.63e-2 at W4's 1.08, 1.73e-2, W3 1.62e-2); W4 at its former
  // kappa 1.25 left [0, 1] at t = 0.19 beside the inflow corner (docs/methods.md).
  method.gsph.kernel = KernelType::W3;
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

Burgers3dAdaptiveParams::Burgers3dAdaptiveParams() {
  dim = 3;
  // nu 0.01: a front about eight spacings of the 41^3 grid wide along the diagonal, which the
  // uniform 3D case resolves only at 41^3 and above.
  nu = 0.01;
  n0 = 17;
  adapt.max_levels = 2;
  time.output_times = {0.2, 0.4};
  out = "runs/burgers3d-adaptive";
}

void Burgers2dParams::validate() const {
  require_param(dim == 2 || dim == 3, "dimension", dim, "2 or 3");
  require_param(nu > 0.0 && nu <= 10.0, "--nu", nu, "in (0, 10]");
  if (dim == 2) {
    require_param(n0 >= 5 && n0 <= 2049, "--n0", n0, "an integer in [5, 2049]");
    require_param(adapt.max_levels <= 8, "--max-levels", adapt.max_levels,
                  "an integer in [0, 8] in 2D");
  } else {
    require_param(n0 >= 5 && n0 <= 129, "--n0", n0, "an integer in [5, 129] in 3D");
    require_param(adapt.max_levels <= 4, "--max-levels", adapt.max_levels,
                  "an integer in [0, 4] in 3D");
  }
  require_param(adapt_interval > 0.0, "--adapt-interval", adapt_interval, "> 0");
  adapt.validate();
  method.validate();
  make_refinement_indicator(indicator, 1.0);  // throws InputError naming --indicator
  require_memory_fits(std::pow(double(n0), dim), dim, MemoryModel::Explicit,
                      method.method == "rbf-fd", "--n0", std::to_string(n0));
  if (method.method == "sph")
    throw InputError(
        std::string("invalid parameter --method = sph: ") + (dim == 2 ? "burgers2d" : "burgers3d") +
        "-adaptive's indicator needs the second derivatives, which standard SPH does not provide; "
        "use gsph, rbf or rbf-fd");
  time.validate();
}

namespace {

// The exact front in Dim dimensions: every component f((sum of the coordinates - Dim/2 t)/(2 nu)).
template <int Dim>
double front_velocity(const NodeSet& nodes, Index i, double t, double nu) {
  if constexpr (Dim == 2)
    return Burgers2dExact::velocity(nodes.coord(i, 0), nodes.coord(i, 1), t, nu);
  else
    return Burgers3dExact::velocity(nodes.coord(i, 0), nodes.coord(i, 1), nodes.coord(i, 2), t, nu);
}

// Where an adaptation pass spends its time (summary.json metrics.adaptation.phase_seconds).
struct PhaseSeconds {
  double marking = 0.0;      // indicator, desired and graded levels, CGAL removal and insertion
  double node_set = 0.0;     // node positions, dual volumes and spacings from the triangulation
  double stencils = 0.0;     // KD-tree and stencils
  double weights = 0.0;      // rows copied, translated or computed, and assembly
  double step_bounds = 0.0;  // boundary rows and spectral-radius estimates
  double transfer = 0.0;     // the solution moved to the new nodes
  int passes = 0;            // adaptation passes timed here
  long changed_nodes = 0;    // nodes inserted and removed by these passes
  Json json() const {
    return {{"marking", marking}, {"node_set", node_set},          {"stencils", stencils},
            {"weights", weights}, {"step_bounds", step_bounds},    {"transfer", transfer},
            {"passes", passes},   {"changed_nodes", changed_nodes}};
  }
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Everything that depends on the node set, rebuilt together after each change.
template <int Dim>
struct Discretisation {
  NodeSet nodes;
  Stencils stencils;
  Operators ops;
  std::array<SparseMatrix, Dim> grad;  // boundary rows zeroed
  SparseMatrix lap;
  std::vector<Index> boundary;
  double rho_grad = 0.0, rho_lap = 0.0;
  std::unique_ptr<WeightEngine> engine;  // kept for the next rebuild (GSPH's h and grad h)

  // previous: the discretisation before the change, whose unchanged rows are copied (or null).
  Discretisation(const DelaunayNodes<Dim>& mesh, const MethodParams& method,
                 const Discretisation* previous, ReuseStats& reuse, PhaseSeconds& phases)
      : nodes(timed(phases.node_set, [&] { return mesh.node_set(); })) {
    engine = make_engine(method, Dim);
    std::vector<Op> want;
    for (int a = 0; a < Dim; ++a) want.push_back(first_derivative(a));
    for (int a = 0; a < Dim; ++a)
      for (int b = a; b < Dim; ++b) want.push_back(second_derivative(a, b));
    want.push_back(Op::Laplacian);
    PreviousBuild prev;
    if (previous)
      prev = {
          &previous->nodes, &previous->stencils, &previous->ops, {}, previous->engine.get(), {}};
    BuildTimings build;
    ops = build_operators(nodes, *engine, want, &build, &stencils, previous ? &prev : nullptr,
                          &reuse);
    phases.stencils += build.search;
    phases.weights += build.weights;
    const auto start = std::chrono::steady_clock::now();
    boundary = nodes.nodes_of_kind(BoundaryKind::Dirichlet);
    for (int a = 0; a < Dim; ++a) {
      grad[a] = without_rows(ops[first_derivative(a)], boundary);
      rho_grad += spectral_radius_estimate(grad[a]);
    }
    lap = without_rows(ops[Op::Laplacian], boundary);
    rho_lap = spectral_radius_estimate(lap);
    phases.step_bounds += seconds_since(start);
  }

 private:
  template <class F>
  static auto timed(double& sum, F&& f) {
    const auto start = std::chrono::steady_clock::now();
    auto out = f();
    sum += seconds_since(start);
    return out;
  }
};

template <int Dim>
std::unique_ptr<Discretisation<Dim>> rebuild(const DelaunayNodes<Dim>& mesh,
                                             const MethodParams& method, double t,
                                             const Discretisation<Dim>* previous, ReuseStats& total,
                                             PhaseSeconds& phases) {
  try {
    ReuseStats reuse;
    auto d = std::make_unique<Discretisation<Dim>>(mesh, method, previous, reuse, phases);
    total.copied += reuse.copied;
    total.computed += reuse.computed;
    total.stencils_kept += reuse.stencils_kept;
    return d;
  } catch (const InputError& e) {
    throw RunError("building the operators at t = " + std::to_string(t) + " (" +
                   std::to_string(mesh.size()) + " nodes) failed: " + e.what());
  }
}

template <int Dim>
std::string front_case_name() {
  return Dim == 2 ? "burgers2d-adaptive" : "burgers3d-adaptive";
}

template <int Dim>
Burgers2dResult run_front_steps(CaseRun& run, const Burgers2dParams& params) {
  const std::string name = front_case_name<Dim>();
  RunRecord& record = run.record();
  Burgers2dResult result;
  const double nu = params.nu;
  const int levels = params.adaptive ? params.adapt.max_levels : 0;
  const auto indicator_ptr =
      make_refinement_indicator(params.indicator, 1.0 / (params.n0 - 1));  // the lattice step
  const RefinementIndicator& indicator = *indicator_ptr;
  AdaptParams adapt = params.adapt;
  adapt.direct_levels = params.indicator == "scaled-second-derivative";
  auto exact_fields = [&](const NodeSet& nodes, double t) {
    Fields v(nodes.size(), Dim);
    for (Index i = 0; i < nodes.size(); ++i)
      v.row(i).setConstant(front_velocity<Dim>(nodes, i, t, nu));
    return v;
  };

  // 1. The lattice, refined to the initial front: adaptation passes on the exact initial data
  //    until the node set stops changing (at most one level per pass).
  DelaunayNodes<Dim> mesh(params.n0, 0.0, 1.0, levels);
  ReuseStats rows;
  PhaseSeconds setup_phases, phases;  // the setup's, and the march's adaptation passes'
  auto disc = rebuild<Dim>(mesh, params.method, 0.0, nullptr, rows, setup_phases);
  int passes = 0;
  for (int pass = 0; params.adaptive && pass <= levels; ++pass) {
    const Fields v0 = exact_fields(disc->nodes, 0.0);
    const typename DelaunayNodes<Dim>::Change c =
        mesh.adapt(indicator.evaluate(disc->nodes, disc->ops, v0.col(0)), adapt);
    if (c.inserted + c.removed == 0) break;
    result.inserted += c.inserted;
    result.removed += c.removed;
    setup_phases.changed_nodes += c.inserted + c.removed;
    ++setup_phases.passes;
    ++passes;
    disc = rebuild<Dim>(mesh, params.method, 0.0, params.incremental_rebuild ? disc.get() : nullptr,
                        rows, setup_phases);
  }
  Fields V = exact_fields(disc->nodes, 0.0);
  record.lap("setup");

  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, name);
  VtkSeriesWriter vtk(params.out, name, params.vtk_cells,
                      restart ? std::optional<double>(restart->time) : std::nullopt);
  CsvTable err_csv(
      {"t", "nodes", "max_error", "l1_error", "l1_area_error"},
      {"meshfree " + name + ": error over every component and all nodes at the output times"});
  CsvTable count_csv({"t", "nodes", "min_dx"},
                     {"meshfree " + name + ": node count at every adaptation pass"});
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
    vel.topRows(Dim) = V.transpose();
    vel_exact.topRows(Dim) = exact.transpose();
    f.scalars = {{"u", V.col(0)}, {"v", V.col(1)}, {"u_exact", exact.col(0)}};
    if constexpr (Dim == 3) f.scalars.push_back({"w", V.col(2)});
    f.vectors = {{"velocity", vel}, {"velocity_exact", vel_exact}};
    f.integers = {{"level", level}};
    vtk.write(t, nodes, f);
  };
  auto write_output = [&](double t) {
    const NodeSet& nodes = disc->nodes;
    const Fields exact = exact_fields(nodes, t);
    const double err = (V - exact).cwiseAbs().maxCoeff();
    const double l1 = (V - exact).cwiseAbs().sum() / (double(Dim) * nodes.size());
    const double l1_area =
        nodes.volumes().dot((V - exact).cwiseAbs().rowwise().sum()) / (Dim * nodes.volumes().sum());
    result.snapshots.push_back({t, err, l1, l1_area, nodes.size()});
    if (t > 0.0) result.max_error = std::max(result.max_error, err);
    error_json.push_back({{"t", t},
                          {"max_error", err},
                          {"l1_error", l1},
                          {"l1_area_error", l1_area},
                          {"nodes", nodes.size()}});
    err_csv.add_row({t, static_cast<double>(nodes.size()), err, l1, l1_area});
    err_csv.write(params.out / "errors.csv");
    if (params.write_vtk) write_frame(t);
    std::printf("%s: t = %.4f  nodes %6d  max error %.3e  L1 %.3e  L1(%s) %.3e\n", name.c_str(), t,
                nodes.size(), err, l1, Dim == 2 ? "area" : "volume", l1_area);
    std::fflush(stdout);
  };
  auto record_nodes = [&](double t) {
    count_csv.add_row({t, static_cast<double>(disc->nodes.size()), disc->nodes.min_spacing()});
    count_csv.write(params.out / "node_count.csv");  // kept current, so a failed run still has it
    result.max_nodes = std::max(result.max_nodes, disc->nodes.size());
  };

  Json& s = record.summary();
  s["parameters"] =
      front_parameters_json(params, Dim, levels, mesh.finest_spacing(), indicator.name());
  s["parameters"]["insertion"] = std::string("CGAL Delaunay_triangulation_") +
                                 (Dim == 2 ? "2" : "3") + ", midpoints of edges, graded 2:1";

  AdaptiveClock clock;
  clock.passes = passes;  // the set-up's passes count too
  double adapt_seconds = 0.0;
  // 2. Checkpoints: the lattice points (the triangulation is a function of them), V, the
  // clocks and the records; when interrupted inside a segment, that segment's step too.
  auto save_checkpoint = [&](double at, long step_count, double segment_dt, bool stop_pending) {
    Checkpoint cp(name, at, step_count, s["parameters"]);
    cp.history = {{"errors_csv", err_csv.rows_json()},
                  {"node_count_csv", count_csv.rows_json()},
                  {"errors", error_json},
                  {"inserted", result.inserted},
                  {"removed", result.removed},
                  {"max_nodes", result.max_nodes},
                  {"max_error", result.max_error}};
    clock.save(cp.history, segment_dt, stop_pending);
    cp.arrays["V"] = V;
    cp.arrays["lattice"] = mesh.lattice_points();
    write_checkpoint(params.out, cp);
  };
  if (restart) {
    require_same_parameters(*restart, s["parameters"]);
    const Json& h = restart->history;
    mesh.restore(restart->arrays.at("lattice"));
    disc = rebuild<Dim>(mesh, params.method, restart->time, nullptr, rows, setup_phases);
    V = restart->arrays.at("V");
    if (V.rows() != disc->nodes.size())
      throw InputError("invalid parameter --restart: V and the nodes differ in size");
    err_csv.set_rows_json(h.at("errors_csv"));
    count_csv.set_rows_json(h.at("node_count_csv"));
    error_json = h.at("errors");
    result.inserted = h.at("inserted").get<int>();
    result.removed = h.at("removed").get<int>();
    result.max_nodes = h.at("max_nodes").get<Index>();
    result.max_error = h.at("max_error").get<double>();
    clock.restore(*restart);
    print_restart(name, params.checkpoint, *restart, disc->nodes.size());
  } else {
    record_nodes(0.0);
    write_output(0.0);
  }
  CheckpointSchedule saves(params.checkpoint.interval, clock.t, params.time.output_times.back());
  s["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  // The integrator of the current nodes (rebuilt after each change): explicit, or IMEX with
  // nu lap implicit and the Dirichlet boundary (exact values) in its system.
  std::array<Fields, Dim> vg;
  Fields lv;
  std::unique_ptr<TimeStepper> stepper;
  StepperTally tally;
  auto make_stepper = [&] {
    const NodeSet& nodes = disc->nodes;
    const Index n = nodes.size();
    for (Fields& g : vg) g.resize(n, Dim);
    lv.resize(n, Dim);
    auto exact_boundary = [&nodes, &disc, nu](double ts, Fields& w) {
      for (Index i : disc->boundary) w.row(i).setConstant(front_velocity<Dim>(nodes, i, ts, nu));
    };
    const bool imex = is_imex(params.time.scheme);
    const double nu_explicit = imex ? 0.0 : nu;
    auto rhs = [&, nu_explicit](double, const Fields& w, Fields& dwdt) {
      for (int a = 0; a < Dim; ++a) apply(disc->grad[a], w, vg[a]);
      if (nu_explicit != 0.0) apply(disc->lap, w, lv);
      for (int c = 0; c < Dim; ++c) {
        dwdt.col(c) = -w.col(0).cwiseProduct(vg[0].col(c));
        for (int a = 1; a < Dim; ++a) dwdt.col(c) -= w.col(a).cwiseProduct(vg[a].col(c));
        if (nu_explicit != 0.0) dwdt.col(c) += nu_explicit * lv.col(c);
      }
    };
    if (imex) {
      ImplicitPart part;
      part.linear = nu * disc->lap;
      part.constraint = identity_matrix(n);
      part.boundary_data = exact_boundary;
      stepper = std::make_unique<ImexIntegrator>(params.time.scheme, n, Dim, rhs, std::move(part),
                                                 exact_boundary, imex_solver_params());
    } else {
      stepper =
          std::make_unique<ExplicitIntegrator>(params.time.scheme, n, Dim, rhs, exact_boundary);
    }
  };
  // 3. March segment by segment to the output and adaptation times
  // (problems/common/adaptive_march).
  FrontSteps front;
  front.stable_step = [&] {
    const double vmax = std::max(1e-12, V.cwiseAbs().maxCoeff());
    return stable_time_step(params.time.scheme, {nu * disc->rho_lap, vmax * disc->rho_grad},
                            params.time.safety);
  };
  const std::vector<std::string> names =
      Dim == 2 ? std::vector<std::string>{"u", "v"} : std::vector<std::string>{"u", "v", "w"};
  front.march_segment = [&](const TimeLoopParams& segment, double dt) {
    if (!stepper) make_stepper();
    return run_time_loop(segment, dt, *stepper, V, disc->nodes, names, [](double, bool, long) {});
  };
  front.write_frame = write_frame;
  front.adapt = [&](double stop) {
    const NodeSet& nodes = disc->nodes;
    ++phases.passes;
    const auto start = std::chrono::steady_clock::now();
    const typename DelaunayNodes<Dim>::Change c =
        mesh.adapt(indicator.evaluate(nodes, disc->ops, V.col(0)), adapt);
    phases.marking += seconds_since(start);
    if (c.inserted + c.removed > 0) {
      result.inserted += c.inserted;
      result.removed += c.removed;
      phases.changed_nodes += c.inserted + c.removed;
      std::unique_ptr<Discretisation<Dim>> next =
          rebuild<Dim>(mesh, params.method, stop, params.incremental_rebuild ? disc.get() : nullptr,
                       rows, phases);
      const auto moving = std::chrono::steady_clock::now();
      const Fields moved =
          transfer_matrix(nodes, next->nodes) * V;  // one interpolation for every component
      phases.transfer += seconds_since(moving);
      disc = std::move(next);
      tally.retire(stepper);  // its operators were those of the old nodes
      V = moved;
    }
    adapt_seconds += seconds_since(start);
    record_nodes(stop);
  };
  front.write_output = write_output;
  front.save_checkpoint = save_checkpoint;
  march_front(
      record,
      front_march(name, params,
                  {0.0, 1.0,
                   "maximum principle: the velocity components stay between the extremes 0 and "
                   "1 of the front"}),
      front, clock, saves);
  s["metrics"]["errors"] = error_json;
  s["metrics"]["max_error"] = result.max_error;
  result.rows_copied = rows.copied;
  result.rows_computed = rows.computed;
  s["metrics"]["max_nodes"] = result.max_nodes;
  s["metrics"]["steps"] = clock.steps;
  record_largest_step(s["parameters"]["time"], params.time, clock.largest_step);
  tally.retire(stepper);
  s["metrics"]["stepper"] = tally.json();
  // seconds: marking, CGAL insertion/removal, operators and transfer, inside the solve time.
  s["metrics"]["adaptation"] = {{"passes", clock.passes},
                                {"inserted", result.inserted},
                                {"removed", result.removed},
                                {"seconds", adapt_seconds},
                                {"incremental_rebuild", params.incremental_rebuild},
                                {"rows_copied", rows.copied},
                                {"rows_computed", rows.computed},
                                {"stencil_rows_kept", rows.stencils_kept},
                                {"phase_seconds", phases.json()},
                                {"setup_phase_seconds", setup_phases.json()}};
  return result;
}

template <int Dim>
Burgers2dResult run_front(const Burgers2dParams& params) {
  return run_case(front_case_name<Dim>(), params,
                  [&](CaseRun& run) { return run_front_steps<Dim>(run, params); });
}

}  // namespace

Burgers2dResult run_burgers2d_adaptive(const Burgers2dParams& params) {
  if (params.dim != 2)
    throw InputError("run_burgers2d_adaptive: the parameters are for dimension " +
                     std::to_string(params.dim));
  return run_front<2>(params);
}

Burgers2dResult run_burgers3d_adaptive(const Burgers2dParams& params) {
  if (params.dim != 3)
    throw InputError("run_burgers3d_adaptive: the parameters are for dimension " +
                     std::to_string(params.dim));
  return run_front<3>(params);
}

}  // namespace meshfree
