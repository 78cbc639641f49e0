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
#include "core/common/interrupt.hpp"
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
  require_memory_fits(std::pow(double(n0), dim), dim, MemoryModel::Adaptive,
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

// The adaptive 2D/3D front as a problem class: its state (the CGAL node set, the
// discretisation of its current nodes, V, the records and timings) and the steps of the march
// (problems/common/adaptive_march) as member functions.
template <int Dim>
class FrontRun {
 public:
  FrontRun(RunRecord& record, const Burgers2dParams& params)
      : record_(record),
        params_(params),
        name_(front_case_name<Dim>()),
        nu_(params.nu),
        levels_(params.adaptive ? params.adapt.max_levels : 0),
        indicator_(make_refinement_indicator(params.indicator, 1.0 / (params.n0 - 1))),
        adapt_(params.adapt),
        mesh_(params.n0, 0.0, 1.0, levels_),
        err_csv_({"t", "nodes", "max_error", "l1_error", "l1_area_error"},
                 {"meshfree " + name_ +
                  ": error over every component and all nodes at the output times"}),
        count_csv_({"t", "nodes", "min_dx"},
                   {"meshfree " + name_ + ": node count at every adaptation pass"}) {
    adapt_.direct_levels = params.indicator == "scaled-second-derivative";
    // Refinement stops (exit 3) before the node set outgrows the machine's memory.
    adapt_.max_nodes = static_cast<long>(
        max_nodes_fitting(Dim, MemoryModel::Adaptive, params.method.method == "rbf-fd"));
    char reason[160];
    std::snprintf(reason, sizeof reason,
                  "the nodes whose estimated memory fits in %.0f%% of the %.1f GB this run may use",
                  100.0 * memory_share, machine_memory_bytes() / 1e9);
    adapt_.max_nodes_reason = reason;
  }

  // The lattice refined to the initial front: adaptation passes on the exact initial data until
  // the node set stops changing (at most one level per pass).
  void refine_initial_nodes() {
    try {
      refine_initial_lattice();
    } catch (const Interrupted& e) {
      throw Interrupted(std::string(e.what()) +
                            " (in the initial refinement, before the first step: no checkpoint, "
                            "a restart is a new run)",
                        e.signal());
    }
  }

  void refine_initial_lattice() {
    disc_ = rebuild<Dim>(mesh_, params_.method, 0.0, nullptr, rows_, setup_phases_);
    for (int pass = 0; params_.adaptive && pass <= levels_; ++pass) {
      const Fields v0 = exact_fields(disc_->nodes, 0.0);
      const typename DelaunayNodes<Dim>::Change c =
          mesh_.adapt(indicator_->evaluate(disc_->nodes, disc_->ops, v0.col(0)), adapt_);
      if (c.inserted + c.removed == 0) break;
      result_.inserted += c.inserted;
      result_.removed += c.removed;
      setup_phases_.changed_nodes += c.inserted + c.removed;
      ++setup_phases_.passes;
      ++clock_.passes;  // the set-up's passes count too
      disc_ =
          rebuild<Dim>(mesh_, params_.method, 0.0,
                       params_.incremental_rebuild ? disc_.get() : nullptr, rows_, setup_phases_);
    }
    V_ = exact_fields(disc_->nodes, 0.0);
  }

  // The output series and tables, and summary.json's parameters; a restart continues them.
  void setup_output() {
    restart_ = read_restart(params_.checkpoint, name_);
    vtk_.emplace(params_.out, name_, params_.vtk_cells,
                 restart_ ? std::optional<double>(restart_->time) : std::nullopt);
    Json& parameters = record_.summary()["parameters"];
    parameters =
        front_parameters_json(params_, Dim, levels_, mesh_.finest_spacing(), indicator_->name());
    parameters["insertion"] = std::string("CGAL Delaunay_triangulation_") + (Dim == 2 ? "2" : "3") +
                              ", midpoints of edges, graded 2:1";
  }

  // The state at the start: the checkpoint's, or a fresh start.
  void start_or_restart() {
    const Checkpoint* restart = front_restart(restart_, record_.summary()["parameters"]);
    if (!restart) return start_fresh();
    const Checkpoint& cp = *restart;
    const Json& h = cp.history;
    mesh_.restore(cp.arrays.at("lattice"));
    disc_ = rebuild<Dim>(mesh_, params_.method, cp.time, nullptr, rows_, setup_phases_);
    V_ = cp.arrays.at("V");
    if (V_.rows() != disc_->nodes.size())
      throw InputError("invalid parameter --restart: V and the nodes differ in size");
    err_csv_.set_rows_json(h.at("errors_csv"));
    count_csv_.set_rows_json(h.at("node_count_csv"));
    error_json_ = h.at("errors");
    result_.inserted = h.at("inserted").get<int>();
    result_.removed = h.at("removed").get<int>();
    result_.max_nodes = h.at("max_nodes").get<Index>();
    result_.max_error = h.at("max_error").get<double>();
    clock_.restore(cp);
    print_restart(name_, params_.checkpoint, cp, disc_->nodes.size());
  }

  // Segment by segment to the output and adaptation times.
  void march() {
    record_.summary()["checkpoint"] = checkpoint_json(params_.checkpoint, restart_);
    CheckpointSchedule saves(params_.checkpoint.interval, clock_.t,
                             params_.time.output_times.back());
    const FrontSteps front = front_steps_of(*this);
    march_front(record_,
                front_march(name_, params_,
                            {0.0, 1.0,
                             "maximum principle: the velocity components stay between the "
                             "extremes 0 and 1 of the front"}),
                front, clock_, saves);
  }

  // A fresh start: the refined initial nodes recorded and written.
  void start_fresh() {
    record_nodes(0.0);
    write_output(0.0);
  }

  Burgers2dResult finish() {
    Json& s = record_.summary();
    s["metrics"]["errors"] = error_json_;
    s["metrics"]["max_error"] = result_.max_error;
    result_.rows_copied = rows_.copied;
    result_.rows_computed = rows_.computed;
    s["metrics"]["max_nodes"] = result_.max_nodes;
    s["metrics"]["steps"] = clock_.steps;
    record_largest_step(s["parameters"]["time"], params_.time, clock_.largest_step);
    tally_.retire(stepper_);
    s["metrics"]["stepper"] = tally_.json();
    // seconds: marking, CGAL insertion/removal, operators and transfer, inside the solve time.
    s["metrics"]["adaptation"] = {{"passes", clock_.passes},
                                  {"inserted", result_.inserted},
                                  {"removed", result_.removed},
                                  {"seconds", adapt_seconds_},
                                  {"incremental_rebuild", params_.incremental_rebuild},
                                  {"rows_copied", rows_.copied},
                                  {"rows_computed", rows_.computed},
                                  {"stencil_rows_kept", rows_.stencils_kept},
                                  {"phase_seconds", phases_.json()},
                                  {"setup_phase_seconds", setup_phases_.json()}};
    return result_;
  }

  // The march's steps (front_steps_of).
  double stable_step() const {
    const double vmax = std::max(1e-12, V_.cwiseAbs().maxCoeff());
    return stable_time_step(params_.time.scheme, {nu_ * disc_->rho_lap, vmax * disc_->rho_grad},
                            params_.time.safety);
  }

  Fields exact_fields(const NodeSet& nodes, double t) const {
    Fields v(nodes.size(), Dim);
    for (Index i = 0; i < nodes.size(); ++i)
      v.row(i).setConstant(front_velocity<Dim>(nodes, i, t, nu_));
    return v;
  }

  // The integrator of the current nodes (rebuilt after each change): explicit, or IMEX with
  // nu lap implicit and the Dirichlet boundary (exact values) in its system.
  void make_stepper() {
    const NodeSet& nodes = disc_->nodes;
    const Index n = nodes.size();
    for (Fields& g : vg_) g.resize(n, Dim);
    lv_.resize(n, Dim);
    const double nu = nu_;
    auto exact_boundary = [&nodes, this, nu](double ts, Fields& w) {
      for (Index i : disc_->boundary) w.row(i).setConstant(front_velocity<Dim>(nodes, i, ts, nu));
    };
    const bool imex = is_imex(params_.time.scheme);
    const double nu_explicit = imex ? 0.0 : nu;
    auto rhs = [this, nu_explicit](double, const Fields& w, Fields& dwdt) {
      for (int a = 0; a < Dim; ++a) apply(disc_->grad[a], w, vg_[a]);
      if (nu_explicit != 0.0) apply(disc_->lap, w, lv_);
      for (int c = 0; c < Dim; ++c) {
        dwdt.col(c) = -w.col(0).cwiseProduct(vg_[0].col(c));
        for (int a = 1; a < Dim; ++a) dwdt.col(c) -= w.col(a).cwiseProduct(vg_[a].col(c));
        if (nu_explicit != 0.0) dwdt.col(c) += nu_explicit * lv_.col(c);
      }
    };
    if (imex) {
      ImplicitPart part;
      part.linear = nu * disc_->lap;
      part.constraint = identity_matrix(n);
      part.boundary_data = exact_boundary;
      stepper_ = std::make_unique<ImexIntegrator>(params_.time.scheme, n, Dim, rhs, std::move(part),
                                                  exact_boundary, imex_solver_params());
    } else {
      stepper_ =
          std::make_unique<ExplicitIntegrator>(params_.time.scheme, n, Dim, rhs, exact_boundary);
    }
  }

  TimeLoopStats march_segment(const TimeLoopParams& segment, double dt) {
    if (!stepper_) make_stepper();
    return run_time_loop(segment, dt, *stepper_, V_, disc_->nodes, names_,
                         [](double, bool, long) {});
  }

  // One adaptation pass: marking, CGAL insertion and removal, the operators of the new nodes
  // (rows kept where nothing changed) and V interpolated onto them, each phase timed. A signal
  // during the pass undoes it (the node set's points restored, nothing else changed yet), so
  // that the checkpoint the march then writes holds the state before it.
  void adapt(double stop) {
    const Eigen::MatrixXd before = mesh_.lattice_points();
    try {
      adapt_pass(stop);
    } catch (const Interrupted&) {
      mesh_.restore(before);
      throw;
    }
  }

  void adapt_pass(double stop) {
    const NodeSet& nodes = disc_->nodes;
    const auto start = std::chrono::steady_clock::now();
    const typename DelaunayNodes<Dim>::Change c =
        mesh_.adapt(indicator_->evaluate(nodes, disc_->ops, V_.col(0)), adapt_);
    const double marking = seconds_since(start);
    if (c.inserted + c.removed > 0) {
      std::unique_ptr<Discretisation<Dim>> next =
          rebuild<Dim>(mesh_, params_.method, stop,
                       params_.incremental_rebuild ? disc_.get() : nullptr, rows_, phases_);
      const auto moving = std::chrono::steady_clock::now();
      const Fields moved =
          transfer_matrix(nodes, next->nodes) * V_;  // one interpolation for every component
      phases_.transfer += seconds_since(moving);
      result_.inserted += c.inserted;
      result_.removed += c.removed;
      phases_.changed_nodes += c.inserted + c.removed;
      disc_ = std::move(next);
      tally_.retire(stepper_);  // its operators were those of the old nodes
      V_ = moved;
    }
    ++phases_.passes;
    phases_.marking += marking;
    adapt_seconds_ += seconds_since(start);
    record_nodes(stop);
  }

  void write_frame(double t) {
    const NodeSet& nodes = disc_->nodes;
    const Fields exact = exact_fields(nodes, t);
    PointFields f;
    const std::vector<int> lv = mesh_.levels();
    Eigen::VectorXi level(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) level[i] = lv[static_cast<std::size_t>(i)];
    Eigen::MatrixXd vel(3, nodes.size()), vel_exact(3, nodes.size());
    vel.setZero();
    vel_exact.setZero();
    vel.topRows(Dim) = V_.transpose();
    vel_exact.topRows(Dim) = exact.transpose();
    f.scalars = {{"u", V_.col(0)}, {"v", V_.col(1)}, {"u_exact", exact.col(0)}};
    if constexpr (Dim == 3) f.scalars.push_back({"w", V_.col(2)});
    f.vectors = {{"velocity", vel}, {"velocity_exact", vel_exact}};
    f.integers = {{"level", level}};
    vtk_->write(t, nodes, f);
  }

  void write_output(double t) {
    const NodeSet& nodes = disc_->nodes;
    const Fields exact = exact_fields(nodes, t);
    const double err = (V_ - exact).cwiseAbs().maxCoeff();
    const double l1 = (V_ - exact).cwiseAbs().sum() / (double(Dim) * nodes.size());
    const double l1_area = nodes.volumes().dot((V_ - exact).cwiseAbs().rowwise().sum()) /
                           (Dim * nodes.volumes().sum());
    result_.snapshots.push_back({t, err, l1, l1_area, nodes.size()});
    if (t > 0.0) result_.max_error = std::max(result_.max_error, err);
    error_json_.push_back({{"t", t},
                           {"max_error", err},
                           {"l1_error", l1},
                           {"l1_area_error", l1_area},
                           {"nodes", nodes.size()}});
    err_csv_.add_row({t, static_cast<double>(nodes.size()), err, l1, l1_area});
    err_csv_.write(params_.out / "errors.csv");
    if (params_.write_vtk) write_frame(t);
    std::printf("%s: t = %.4f  nodes %6d  max error %.3e  L1 %.3e  L1(%s) %.3e\n", name_.c_str(), t,
                nodes.size(), err, l1, Dim == 2 ? "area" : "volume", l1_area);
    std::fflush(stdout);
  }

  void record_nodes(double t) {
    count_csv_.add_row({t, static_cast<double>(disc_->nodes.size()), disc_->nodes.min_spacing()});
    count_csv_.write(params_.out / "node_count.csv");  // kept current: a failed run still has it
    result_.max_nodes = std::max(result_.max_nodes, disc_->nodes.size());
  }

  // A checkpoint: the lattice points (the triangulation is a function of them), V, the clocks
  // and the records; when interrupted inside a segment, that segment's step too.
  void save_checkpoint(double t, long steps, double segment_dt, bool stop_pending) {
    Checkpoint cp(name_, t, steps, record_.summary()["parameters"]);
    cp.history = {{"errors_csv", err_csv_.rows_json()},
                  {"node_count_csv", count_csv_.rows_json()},
                  {"errors", error_json_},
                  {"inserted", result_.inserted},
                  {"removed", result_.removed},
                  {"max_nodes", result_.max_nodes},
                  {"max_error", result_.max_error}};
    clock_.save(cp.history, segment_dt, stop_pending);
    cp.arrays["V"] = V_;
    cp.arrays["lattice"] = mesh_.lattice_points();
    write_checkpoint(params_.out, cp);
  }

 private:
  RunRecord& record_;
  const Burgers2dParams& params_;
  const std::string name_;
  const std::vector<std::string> names_ =
      Dim == 2 ? std::vector<std::string>{"u", "v"} : std::vector<std::string>{"u", "v", "w"};
  const double nu_;
  const int levels_;
  std::unique_ptr<RefinementIndicator> indicator_;
  AdaptParams adapt_;
  DelaunayNodes<Dim> mesh_;
  ReuseStats rows_;
  PhaseSeconds setup_phases_, phases_;  // the setup's, and the march's adaptation passes'
  std::unique_ptr<Discretisation<Dim>> disc_;
  Fields V_;
  std::optional<Checkpoint> restart_;
  std::optional<VtkSeriesWriter> vtk_;
  CsvTable err_csv_, count_csv_;
  Json error_json_ = Json::array();
  AdaptiveClock clock_;
  double adapt_seconds_ = 0.0;
  std::array<Fields, Dim> vg_;
  Fields lv_;
  std::unique_ptr<TimeStepper> stepper_;
  StepperTally tally_;
  Burgers2dResult result_;
};

template <int Dim>
Burgers2dResult run_front_steps(CaseRun& run, const Burgers2dParams& params) {
  FrontRun<Dim> front(run.record(), params);
  front.refine_initial_nodes();
  run.record().lap("setup");
  front.setup_output();
  front.start_or_restart();
  front.march();
  return front.finish();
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
