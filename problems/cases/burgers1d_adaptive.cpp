#include "problems/cases/burgers1d_adaptive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "adapt/refinement_indicator.hpp"
#include "adapt/solution_transfer.hpp"
#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/common/progress_display.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/time/imex_integrator.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/output_lock.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/adaptive_march.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/run_record.hpp"

namespace meshfree {

namespace {
constexpr double pi = std::numbers::pi;
}

double Burgers1dExact::velocity(double x, double t, double nu) {
  if (t <= 0.0) return -std::sin(pi * x);
  // Exponent of f(x - e) G(e); the f factor spans exp(+-1/(2 pi nu)), so G must decay past that.
  auto exponent = [&](double e) {
    return -std::cos(pi * (x - e)) / (2.0 * pi * nu) - e * e / (4.0 * nu * t);
  };
  const double reach = std::sqrt(4.0 * nu * t * (1.0 / (pi * nu) + 50.0));
  const double width = std::min(std::sqrt(2.0 * nu * t), std::sqrt(2.0 * nu / pi));
  const int n = static_cast<int>(std::ceil(2.0 * reach / (width / 16.0)));
  const double h = 2.0 * reach / n;
  double emax = -1e300;
  for (int k = 0; k <= n; ++k) emax = std::max(emax, exponent(-reach + k * h));
  double num = 0.0, den = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double e = -reach + k * h;
    const double w = std::exp(exponent(e) - emax) * (k == 0 || k == n ? 0.5 : 1.0);
    num += std::sin(pi * (x - e)) * w;
    den += w;
  }
  return -num / den;
}

Burgers1dParams::Burgers1dParams() : RunOutput("runs/burgers1d-adaptive") {
  method.method = "rbf-fd";
  for (int k = 1; k <= 6; ++k) time.output_times.push_back(0.5 * k / pi);
}

void Burgers1dParams::validate() const {
  require_param(nu > 0.0 && nu <= 10.0, "--nu", nu, "in (0, 10]");
  require_param(n0 >= 5 && n0 <= 100001, "--n0", n0, "an integer in [5, 100001]");
  require_param(adapt_interval > 0.0, "--adapt-interval", adapt_interval, "> 0");
  make_refinement_indicator(indicator, 1.0);  // throws InputError naming --indicator
  adapt.validate();
  method.validate();
  time.validate();
}

namespace {

// Everything that depends on the node set, rebuilt together after each change.
struct Discretisation {
  std::unique_ptr<NodeSet> nodes;
  Operators ops;
  SparseMatrix dx, dxx;  // boundary rows zeroed
  double rho_dx = 0.0, rho_dxx = 0.0;
  Index origin = -1;  // the node at x = 0, if any

  Discretisation(const DyadicLine& line, const MethodParams& method)
      : nodes(std::make_unique<NodeSet>(line_node_set(line))) {
    auto engine = make_engine(method, 1);
    // The Laplacian is u_xx in 1D, and standard SPH (the grad-h baseline) provides only it.
    const Op want[] = {Op::Dx, Op::Laplacian};
    ops = build_operators(*nodes, *engine, want);
    const std::vector<Index> ends = {0, nodes->size() - 1};
    dx = without_rows(ops[Op::Dx], ends);
    dxx = without_rows(ops[Op::Laplacian], ends);
    rho_dx = spectral_radius_estimate(dx);
    rho_dxx = spectral_radius_estimate(dxx);
    for (Index i = 0; i < nodes->size(); ++i)
      if (std::abs(nodes->coord(i, 0)) < 1e-12) origin = i;
  }
};

}  // namespace

namespace {

// The adaptive 1D run as a problem class: its state (the dyadic line, the discretisation of its
// current nodes, u, the records) and the steps of the march (problems/common/adaptive_march)
// as member functions.
class Burgers1dRun {
 public:
  Burgers1dRun(RunRecord& record, const Burgers1dParams& params)
      : record_(record),
        params_(params),
        nu_(params.nu),
        line_(-1.0, 1.0, params.n0, params.adaptive ? params.adapt.max_levels : 0),
        disc_(std::make_unique<Discretisation>(line_, params.method)),
        u_(disc_->nodes->size(), 1),
        indicator_(make_refinement_indicator(params.indicator, line_.initial_spacing())) {
    // The initial uniform nodes on the dyadic line, u = -sin(pi x).
    for (Index i = 0; i < disc_->nodes->size(); ++i)
      u_(i, 0) = -std::sin(pi * disc_->nodes->coord(i, 0));
  }

  // The output series and tables, and summary.json's parameters; a restart continues them.
  void setup_output() {
    restart_ = read_restart(params_.checkpoint, "burgers1d-adaptive");
    vtk_.emplace(params_.out, "burgers1d-adaptive", params_.vtk_cells,
                 restart_ ? std::optional<double>(restart_->time) : std::nullopt);
    record_.summary()["parameters"] = front_parameters_json(
        params_, 1, params_.adapt.max_levels, line_.finest_spacing(), indicator_->name());
  }

  // The state at the start: the checkpoint's, or a fresh start.
  void start_or_restart() {
    const Checkpoint* restart = front_restart(restart_, record_.summary()["parameters"]);
    if (!restart) return start_fresh();
    const Checkpoint& cp = *restart;
    const Eigen::MatrixXd& lattice = cp.arrays.at("lattice");
    std::vector<long long> k(static_cast<std::size_t>(lattice.rows()));
    for (std::size_t i = 0; i < k.size(); ++i)
      k[i] = std::llround(lattice(static_cast<Eigen::Index>(i), 0));
    line_.set_lattice(std::move(k));
    disc_ = std::make_unique<Discretisation>(line_, params_.method);
    u_ = cp.arrays.at("u");
    if (u_.rows() != disc_->nodes->size())
      throw InputError("invalid parameter --restart: u and the nodes differ in size");
    const Json& h = cp.history;
    nodes_csv_.set_rows_json(h.at("nodes_csv"));
    snap_csv_.set_rows_json(h.at("snapshots_csv"));
    error_json_ = h.at("errors");
    count_json_ = h.at("node_count");
    slope_json_ = h.at("ux_at_origin");
    inserted_ = h.at("inserted").get<int>();
    removed_ = h.at("removed").get<int>();
    result_.max_nodes = h.at("max_nodes").get<Index>();
    clock_.restore(cp);
    print_restart("burgers1d-adaptive", params_.checkpoint, cp, disc_->nodes->size());
  }

  // Segment by segment to the output and adaptation times.
  void march() {
    record_.summary()["checkpoint"] = checkpoint_json(params_.checkpoint, restart_);
    CheckpointSchedule saves(params_.checkpoint.interval, clock_.t,
                             params_.time.output_times.back());
    const FrontSteps front = front_steps_of(*this);
    march_front(
        record_,
        front_march(
            "burgers1d-adaptive", params_,
            {-1.0, 1.0, "maximum principle: |u| stays below max |u(x, 0)| = 1, the ends being 0"}),
        front, clock_, saves);
  }

  // A fresh start: the initial nodes recorded and written.
  void start_fresh() {
    record_nodes(0.0);
    write_output(0.0);
  }

  Burgers1dResult finish() {
    Json& s = record_.summary();
    s["metrics"]["errors"] = error_json_;
    s["metrics"]["node_count"] = count_json_;
    s["metrics"]["ux_at_origin"] = slope_json_;
    s["metrics"]["max_nodes"] = result_.max_nodes;
    s["metrics"]["steps"] = clock_.steps;
    record_largest_step(s["parameters"]["time"], params_.time, clock_.largest_step);
    tally_.retire(stepper_);
    s["metrics"]["stepper"] = tally_.json();
    s["metrics"]["adaptation"] = {
        {"passes", clock_.passes}, {"inserted", inserted_}, {"removed", removed_}};
    return result_;
  }

  // The march's steps (front_steps_of).
  Eigen::VectorXd exact_at(double t) const {
    const NodeSet& nodes = *disc_->nodes;
    Eigen::VectorXd exact(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i)
      exact[i] = Burgers1dExact::velocity(nodes.coord(i, 0), t, nu_);
    return exact;
  }

  double stable_step() const {
    const double umax = std::max(1e-12, u_.cwiseAbs().maxCoeff());
    return stable_time_step(params_.time.scheme, {nu_ * disc_->rho_dxx, umax * disc_->rho_dx},
                            params_.time.safety);
  }

  void write_frame(double t) { write_frame(t, exact_at(t)); }

  // The integrator of the current nodes (rebuilt after each change): explicit, or IMEX with
  // nu u_xx implicit and the two Dirichlet ends in its system.
  void make_stepper() {
    const Index n = disc_->nodes->size();
    ux_.resize(n, 1);
    uxx_.resize(n, 1);
    auto ends = [n](double, Fields& v) {
      v(0, 0) = 0.0;
      v(n - 1, 0) = 0.0;
    };
    if (is_imex(params_.time.scheme)) {
      ImplicitPart part;
      part.linear = nu_ * disc_->dxx;
      part.constraint = identity_matrix(n);
      part.boundary_data = ends;
      stepper_ = std::make_unique<ImexIntegrator>(
          params_.time.scheme, n, 1,
          [this](double, const Fields& v, Fields& dvdt) {
            apply(disc_->dx, v, ux_);
            dvdt = -v.cwiseProduct(ux_);
          },
          std::move(part), ends, imex_solver_params());
    } else {
      stepper_ = std::make_unique<ExplicitIntegrator>(
          params_.time.scheme, n, 1,
          [this](double, const Fields& v, Fields& dvdt) {
            apply(disc_->dx, v, ux_);
            apply(disc_->dxx, v, uxx_);
            dvdt = nu_ * uxx_ - v.cwiseProduct(ux_);
          },
          ends);
    }
  }

  TimeLoopStats march_segment(const TimeLoopParams& segment, double dt) {
    if (!stepper_) make_stepper();
    return run_time_loop(segment, dt, *stepper_, u_, *disc_->nodes, {"u"},
                         [](double, bool, long) {});
  }

  // One adaptation pass: the indicator marks, the line inserts and removes, the operators of
  // the new nodes are built and u is interpolated onto them.
  // A signal during the pass undoes it (the line restored, nothing else changed yet), so that
  // the checkpoint the march then writes holds the state before it.
  void adapt(double stop) {
    const DyadicLine before = line_;
    try {
      adapt_pass(stop);
    } catch (const Interrupted&) {
      line_ = before;
      throw;
    }
  }

  void adapt_pass(double stop) {
    const NodeSet& nodes = *disc_->nodes;
    const Eigen::VectorXd ind = indicator_->evaluate(nodes, disc_->ops, u_.col(0));
    const DyadicLine::Change c = line_.adapt(ind, params_.adapt);
    if (c.inserted + c.removed > 0) {
      std::unique_ptr<Discretisation> next;
      try {
        next = std::make_unique<Discretisation>(line_, params_.method);
      } catch (const InputError& e) {
        throw RunError("rebuilding the operators after adaptation at t = " + std::to_string(stop) +
                       " (" + std::to_string(line_.size()) + " nodes) failed: " + e.what());
      }
      const Eigen::VectorXd moved = transfer_field(nodes, u_.col(0), *next->nodes);
      inserted_ += c.inserted;
      removed_ += c.removed;
      disc_ = std::move(next);
      tally_.retire(stepper_);  // its operators were those of the old nodes
      u_ = moved;
    }
    record_nodes(stop);
  }

  void record_nodes(double t) {
    const NodeSet& nodes = *disc_->nodes;
    for (Index i = 0; i < nodes.size(); ++i) nodes_csv_.add_row({t, nodes.coord(i, 0)});
    count_json_.push_back({t, nodes.size()});
    if (disc_->origin >= 0) {
      const Eigen::VectorXd ux = disc_->ops[Op::Dx] * u_.col(0);
      slope_json_.push_back({t, ux[disc_->origin]});
    }
    result_.max_nodes = std::max(result_.max_nodes, nodes.size());
  }

  void write_frame(double t, const Eigen::VectorXd& exact) {
    PointFields f;
    f.scalars = {{"u", u_.col(0)}, {"u_exact", exact}};  // dx is written for every frame
    vtk_->write(t, *disc_->nodes, f);
  }

  void write_output(double t) {
    const NodeSet& nodes = *disc_->nodes;
    const Eigen::VectorXd exact = exact_at(t);
    const double err = (u_.col(0) - exact).cwiseAbs().maxCoeff();
    const double umax = exact.cwiseAbs().maxCoeff();
    result_.snapshots.push_back({t, err, umax, nodes.size()});
    error_json_.push_back({{"t", t},
                           {"max_error", err},
                           {"max_abs_u", umax},
                           {"relative", err / umax},
                           {"nodes", nodes.size()}});
    for (Index i = 0; i < nodes.size(); ++i)
      snap_csv_.add_row({t, nodes.coord(i, 0), u_(i, 0), exact[i]});
    if (params_.write_vtk) write_frame(t, exact);
    nodes_csv_.write(params_.out / "nodes.csv");
    snap_csv_.write(params_.out / "snapshots.csv");
    std::printf("burgers1d-adaptive: t = %.4f  nodes %4d  max error %.3e (%.2f%% of max|u|)\n", t,
                nodes.size(), err, 100.0 * err / umax);
    std::fflush(stdout);
  }

  // A checkpoint: the node lattice and u, the adaptation clock and the records; when
  // interrupted inside a segment, that segment's step too (the restart finishes it with it).
  void save_checkpoint(double t, long steps, double segment_dt, bool stop_pending) {
    Checkpoint cp("burgers1d-adaptive", t, steps, record_.summary()["parameters"]);
    cp.history = {{"nodes_csv", nodes_csv_.rows_json()},
                  {"snapshots_csv", snap_csv_.rows_json()},
                  {"errors", error_json_},
                  {"node_count", count_json_},
                  {"ux_at_origin", slope_json_},
                  {"inserted", inserted_},
                  {"removed", removed_},
                  {"max_nodes", result_.max_nodes}};
    clock_.save(cp.history, segment_dt, stop_pending);
    const std::vector<long long>& k = line_.lattice();
    Eigen::MatrixXd lattice(static_cast<Eigen::Index>(k.size()), 1);
    for (std::size_t i = 0; i < k.size(); ++i)
      lattice(static_cast<Eigen::Index>(i), 0) = static_cast<double>(k[i]);
    cp.arrays["lattice"] = lattice;
    cp.arrays["u"] = u_;
    write_checkpoint(params_.out, cp);
  }

 private:
  RunRecord& record_;
  const Burgers1dParams& params_;
  const double nu_;
  DyadicLine line_;
  std::unique_ptr<Discretisation> disc_;
  Fields u_;
  std::unique_ptr<RefinementIndicator> indicator_;
  std::optional<Checkpoint> restart_;
  std::optional<VtkSeriesWriter> vtk_;
  CsvTable nodes_csv_{{"t", "x"},
                      {"meshfree burgers1d-adaptive: node positions at every adaptation pass"}};
  CsvTable snap_csv_{{"t", "x", "u", "u_exact"},
                     {"meshfree burgers1d-adaptive: solution at the output times"}};
  Json error_json_ = Json::array(), count_json_ = Json::array(), slope_json_ = Json::array();
  AdaptiveClock clock_;
  int inserted_ = 0, removed_ = 0;
  Fields ux_, uxx_;
  std::unique_ptr<TimeStepper> stepper_;
  StepperTally tally_;
  Burgers1dResult result_;
};

}  // namespace

static Burgers1dResult run_burgers1d_adaptive_steps(CaseRun& run, const Burgers1dParams& params) {
  Burgers1dRun front(run.record(), params);
  run.record().lap("setup");
  front.setup_output();
  front.start_or_restart();
  front.march();
  return front.finish();
}

Burgers1dResult run_burgers1d_adaptive(const Burgers1dParams& params) {
  return run_case("burgers1d-adaptive", params,
                  [&](CaseRun& run) { return run_burgers1d_adaptive_steps(run, params); });
}

}  // namespace meshfree
