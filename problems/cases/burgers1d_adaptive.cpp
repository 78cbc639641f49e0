#include "problems/cases/burgers1d_adaptive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "adapt/refinement_indicator.hpp"
#include "adapt/solution_transfer.hpp"
#include "core/common/errors.hpp"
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

static Burgers1dResult run_burgers1d_adaptive_steps(CaseRun& run, const Burgers1dParams& params) {
  RunRecord& record = run.record();
  Burgers1dResult result;
  const double nu = params.nu;

  // 1. Initial uniform nodes on the dyadic line, u = -sin(pi x).
  DyadicLine line(-1.0, 1.0, params.n0, params.adaptive ? params.adapt.max_levels : 0);
  auto disc = std::make_unique<Discretisation>(line, params.method);
  Fields u(disc->nodes->size(), 1);
  for (Index i = 0; i < disc->nodes->size(); ++i)
    u(i, 0) = -std::sin(pi * disc->nodes->coord(i, 0));
  const auto indicator_ptr = make_refinement_indicator(params.indicator, line.initial_spacing());
  const RefinementIndicator& indicator = *indicator_ptr;
  record.lap("setup");

  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "burgers1d-adaptive");
  VtkSeriesWriter vtk(params.out, "burgers1d-adaptive", params.vtk_cells,
                      restart ? std::optional<double>(restart->time) : std::nullopt);
  CsvTable nodes_csv({"t", "x"},
                     {"meshfree burgers1d-adaptive: node positions at every adaptation pass"});
  CsvTable snap_csv({"t", "x", "u", "u_exact"},
                    {"meshfree burgers1d-adaptive: solution at the output times"});
  Json error_json = Json::array(), count_json = Json::array(), slope_json = Json::array();
  AdaptiveClock clock;
  int inserted = 0, removed = 0;

  auto record_nodes = [&](double t) {
    const NodeSet& nodes = *disc->nodes;
    for (Index i = 0; i < nodes.size(); ++i) nodes_csv.add_row({t, nodes.coord(i, 0)});
    count_json.push_back({t, nodes.size()});
    if (disc->origin >= 0) {
      const Eigen::VectorXd ux = disc->ops[Op::Dx] * u.col(0);
      slope_json.push_back({t, ux[disc->origin]});
    }
    result.max_nodes = std::max(result.max_nodes, nodes.size());
  };
  auto write_output = [&](double t) {
    const NodeSet& nodes = *disc->nodes;
    Eigen::VectorXd exact(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i)
      exact[i] = Burgers1dExact::velocity(nodes.coord(i, 0), t, nu);
    const double err = (u.col(0) - exact).cwiseAbs().maxCoeff();
    const double umax = exact.cwiseAbs().maxCoeff();
    result.snapshots.push_back({t, err, umax, nodes.size()});
    error_json.push_back({{"t", t},
                          {"max_error", err},
                          {"max_abs_u", umax},
                          {"relative", err / umax},
                          {"nodes", nodes.size()}});
    for (Index i = 0; i < nodes.size(); ++i)
      snap_csv.add_row({t, nodes.coord(i, 0), u(i, 0), exact[i]});
    if (params.write_vtk) {
      PointFields f;
      f.scalars = {{"u", u.col(0)}, {"u_exact", exact}};  // dx is written for every frame
      vtk.write(t, nodes, f);
    }
    nodes_csv.write(params.out / "nodes.csv");
    snap_csv.write(params.out / "snapshots.csv");
    std::printf("burgers1d-adaptive: t = %.4f  nodes %4d  max error %.3e (%.2f%% of max|u|)\n", t,
                nodes.size(), err, 100.0 * err / umax);
    std::fflush(stdout);
  };

  Json& s = record.summary();
  s["parameters"] = front_parameters_json(params, 1, params.adapt.max_levels, line.finest_spacing(),
                                          indicator.name());

  // 2. Checkpoints: the node lattice and u, the time, the adaptation clock and the records; when
  // interrupted inside a segment, that segment's step too (the restart finishes it with it).
  auto save_checkpoint = [&](double at, long step_count, double segment_dt, bool stop_pending) {
    Checkpoint cp("burgers1d-adaptive", at, step_count, s["parameters"]);
    cp.history = {{"nodes_csv", nodes_csv.rows_json()},
                  {"snapshots_csv", snap_csv.rows_json()},
                  {"errors", error_json},
                  {"node_count", count_json},
                  {"ux_at_origin", slope_json},
                  {"inserted", inserted},
                  {"removed", removed},
                  {"max_nodes", result.max_nodes}};
    clock.save(cp.history, segment_dt, stop_pending);
    const std::vector<long long>& k = line.lattice();
    Eigen::MatrixXd lattice(static_cast<Eigen::Index>(k.size()), 1);
    for (std::size_t i = 0; i < k.size(); ++i)
      lattice(static_cast<Eigen::Index>(i), 0) = static_cast<double>(k[i]);
    cp.arrays["lattice"] = lattice;
    cp.arrays["u"] = u;
    write_checkpoint(params.out, cp);
  };
  if (restart) {
    require_same_parameters(*restart, s["parameters"]);
    const Eigen::MatrixXd& lattice = restart->arrays.at("lattice");
    std::vector<long long> k(static_cast<std::size_t>(lattice.rows()));
    for (std::size_t i = 0; i < k.size(); ++i)
      k[i] = std::llround(lattice(static_cast<Eigen::Index>(i), 0));
    line.set_lattice(std::move(k));
    disc = std::make_unique<Discretisation>(line, params.method);
    u = restart->arrays.at("u");
    if (u.rows() != disc->nodes->size())
      throw InputError("invalid parameter --restart: u and the nodes differ in size");
    const Json& h = restart->history;
    nodes_csv.set_rows_json(h.at("nodes_csv"));
    snap_csv.set_rows_json(h.at("snapshots_csv"));
    error_json = h.at("errors");
    count_json = h.at("node_count");
    slope_json = h.at("ux_at_origin");
    inserted = h.at("inserted").get<int>();
    removed = h.at("removed").get<int>();
    result.max_nodes = h.at("max_nodes").get<Index>();
    clock.restore(*restart);
    print_restart("burgers1d-adaptive", params.checkpoint, *restart, disc->nodes->size());
  } else {
    record_nodes(0.0);
    write_output(0.0);
  }
  CheckpointSchedule saves(params.checkpoint.interval, clock.t, params.time.output_times.back());
  s["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  // The integrator of the current nodes (rebuilt after each change): explicit, or IMEX with
  // nu u_xx implicit and the two Dirichlet ends in its system.
  Fields ux, uxx;
  std::unique_ptr<TimeStepper> stepper;
  StepperTally tally;
  auto make_stepper = [&] {
    const Index n = disc->nodes->size();
    ux.resize(n, 1);
    uxx.resize(n, 1);
    auto ends = [n](double, Fields& v) {
      v(0, 0) = 0.0;
      v(n - 1, 0) = 0.0;
    };
    if (is_imex(params.time.scheme)) {
      ImplicitPart part;
      part.linear = nu * disc->dxx;
      part.constraint = identity_matrix(n);
      part.boundary_data = ends;
      stepper = std::make_unique<ImexIntegrator>(
          params.time.scheme, n, 1,
          [&](double, const Fields& v, Fields& dvdt) {
            apply(disc->dx, v, ux);
            dvdt = -v.cwiseProduct(ux);
          },
          std::move(part), ends, imex_solver_params());
    } else {
      stepper = std::make_unique<ExplicitIntegrator>(
          params.time.scheme, n, 1,
          [&](double, const Fields& v, Fields& dvdt) {
            apply(disc->dx, v, ux);
            apply(disc->dxx, v, uxx);
            dvdt = nu * uxx - v.cwiseProduct(ux);
          },
          ends);
    }
  };
  // 3. March segment by segment to the output and adaptation times
  // (problems/common/adaptive_march).
  FrontSteps front;
  front.stable_step = [&] {
    const double umax = std::max(1e-12, u.cwiseAbs().maxCoeff());
    return stable_time_step(params.time.scheme, {nu * disc->rho_dxx, umax * disc->rho_dx},
                            params.time.safety);
  };
  front.march_segment = [&](const TimeLoopParams& segment, double dt) {
    if (!stepper) make_stepper();
    return run_time_loop(segment, dt, *stepper, u, *disc->nodes, {"u"}, [](double, bool, long) {});
  };
  front.write_frame = [&](double at) {
    const NodeSet& here = *disc->nodes;
    Eigen::VectorXd exact(here.size());
    for (Index i = 0; i < here.size(); ++i)
      exact[i] = Burgers1dExact::velocity(here.coord(i, 0), at, nu);
    PointFields f;
    f.scalars = {{"u", u.col(0)}, {"u_exact", exact}};
    vtk.write(at, here, f);
  };
  front.adapt = [&](double stop) {
    const NodeSet& nodes = *disc->nodes;
    const Eigen::VectorXd ind = indicator.evaluate(nodes, disc->ops, u.col(0));
    const DyadicLine::Change c = line.adapt(ind, params.adapt);
    if (c.inserted + c.removed > 0) {
      inserted += c.inserted;
      removed += c.removed;
      std::unique_ptr<Discretisation> next;
      try {
        next = std::make_unique<Discretisation>(line, params.method);
      } catch (const InputError& e) {
        throw RunError("rebuilding the operators after adaptation at t = " + std::to_string(stop) +
                       " (" + std::to_string(line.size()) + " nodes) failed: " + e.what());
      }
      const Eigen::VectorXd moved = transfer_field(nodes, u.col(0), *next->nodes);
      disc = std::move(next);
      tally.retire(stepper);  // its operators were those of the old nodes
      u = moved;
    }
    record_nodes(stop);
  };
  front.write_output = write_output;
  front.save_checkpoint = save_checkpoint;
  march_front(
      record,
      front_march(
          "burgers1d-adaptive", params,
          {-1.0, 1.0, "maximum principle: |u| stays below max |u(x, 0)| = 1, the ends being 0"}),
      front, clock, saves);
  s["metrics"]["errors"] = error_json;
  s["metrics"]["node_count"] = count_json;
  s["metrics"]["ux_at_origin"] = slope_json;
  s["metrics"]["max_nodes"] = result.max_nodes;
  s["metrics"]["steps"] = clock.steps;
  record_largest_step(s["parameters"]["time"], params.time, clock.largest_step);
  tally.retire(stepper);
  s["metrics"]["stepper"] = tally.json();
  s["metrics"]["adaptation"] = {
      {"passes", clock.passes}, {"inserted", inserted}, {"removed", removed}};
  return result;
}

Burgers1dResult run_burgers1d_adaptive(const Burgers1dParams& params) {
  return run_case("burgers1d-adaptive", params,
                  [&](CaseRun& run) { return run_burgers1d_adaptive_steps(run, params); });
}

}  // namespace meshfree
