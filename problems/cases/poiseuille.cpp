#include "problems/cases/poiseuille.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>

#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/common/memory_estimate.hpp"
#include "core/nodes/node_generators.hpp"
#include "core/parallel/periodic_operators.hpp"
#include "core/time/time_loop.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/output_lock.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/march_agreement.hpp"
#include "problems/common/run_record.hpp"

namespace meshfree {

namespace {
constexpr double pi = std::numbers::pi;
}

double PoiseuilleParams::nu() const {
  return std::sqrt(force * length * length * length / (8.0 * re));
}
double PoiseuilleParams::u_max() const { return force * length * length / (8.0 * nu()); }

void PoiseuilleParams::validate() const {
  require_param(re > 0.0 && re <= 1000.0, "--re", re, "in (0, 1000]");
  require_param(n >= 7 && n <= 401, "--n", n, "an integer in [7, 401]");
  require_param(steady_tol > 0.0 && steady_tol < 1.0, "--steady-tol", steady_tol, "in (0, 1)");
  require_param(safety > 0.0 && safety <= 1.0, "--safety", safety, "in (0, 1]");
  require_param(dt >= 0.0 && std::isfinite(dt), "--dt", dt, ">= 0 (0 = from the stability limit)");
  require_param(outputs >= 1 && outputs <= 1000, "--outputs", outputs, "in [1, 1000]");
  checkpoint.validate();
  require_memory_fits(double(n) * std::max(n, 12), 2, MemoryModel::Projection,
                      method.method == "rbf-fd", "--n", std::to_string(n));
  method.validate();
  flow.validate();
}

double PoiseuilleExact::velocity(double y, double t, double nu, double f, double l) {
  if (t <= 0.0) return 0.0;
  double u = f / (2.0 * nu) * y * (l - y);
  for (int k = 1; k < 2000001; k += 2) {
    const double decay = std::exp(-k * k * pi * pi * nu * t / (l * l));
    const double amp = 4.0 * f * l * l / (nu * pi * pi * pi * k * k * k) * decay;
    if (amp < 1e-17 * f * l * l / nu) break;
    u -= amp * std::sin(k * pi * y / l);
  }
  return u;
}

namespace {

// Step 1: n rows from wall to wall and columns L/n apart on a period of at least 12 columns (the
// flow does not depend on x; the image columns of a stencil must not reach half the period,
// which the widest default stencils, 4.5 dx, do below 10). Only the walls are boundary nodes; x
// is periodic.
struct Channel {
  explicit Channel(const PoiseuilleParams& params)
      : columns(std::max(params.n, 12)),
        period(params.length * columns / params.n),
        nodes(channel_nodes(params, columns)) {}
  int columns;
  double period;
  NodeSet nodes;

 private:
  static NodeSet channel_nodes(const PoiseuilleParams& params, int columns) {
    const double L = params.length;
    std::vector<double> xs(static_cast<std::size_t>(columns));
    for (int k = 0; k < columns; ++k) xs[static_cast<std::size_t>(k)] = L * k / params.n;
    NodeSet nodes = tensor_grid({xs, uniform_axis(0.0, L, params.n)});
    for (Index i = 0; i < nodes.size(); ++i) {
      BoundaryTag t = nodes.tag(i);
      const bool low = t.on_side(1, false), high = t.on_side(1, true);
      t.sides &= 0b1100;
      if (low || high) {
        t.kind = BoundaryKind::Dirichlet;
        t.value = 0.0;
        t.normal = Eigen::Vector3d(0.0, high ? 1.0 : -1.0, 0.0);
      } else {
        t = BoundaryTag{};
      }
      nodes.set_tag(i, t);
    }
    return nodes;
  }
};

// Step 2: the periodic operators of this process's rows (core/parallel/periodic_operators: on
// several processes its owned block, the halo of the folded rows), the first rows of rows(),
// and the walls among them.
struct ChannelRows {
  ChannelRows(const ProcessGroup& group, const Channel& channel, WeightEngine& engine)
      : built(distributed_periodic_operators(group, channel.nodes, engine, kOps,
                                             {0, 0.0, channel.period})),
        channel_(channel) {
    Operators::Matrices mats;
    for (std::size_t k = 0; k < built.ops.size(); ++k)
      mats[op_index(kOps[k])] = std::make_shared<const SparseMatrix>(built.ops[k]);
    ops.emplace(rows(), mats);
    for (Index i = 0; i < owned(); ++i)
      if (rows().tag(i).kind == BoundaryKind::Dirichlet) walls.push_back(i);
  }
  static constexpr Op kOps[] = {Op::Dx, Op::Dy, Op::Laplacian};
  PeriodicRows built;
  std::optional<Operators> ops;
  std::vector<Index> walls;

  const DistributedBlock& block() const { return built.block; }
  const NodeSet& rows() const { return built.block.split ? built.block.local : channel_.nodes; }
  Index owned() const { return built.block.owned_count(); }
  FlowPartition partition(const ProcessGroup& group) const {
    return built.block.split ? FlowPartition{&group, &built.block} : FlowPartition{};
  }

 private:
  const Channel& channel_;
};

// Step 4: the outputs: the largest deviation from the series solution (over the processes,
// relative to u_max), the profile u(y) at x = 0 (summed over the processes that own its nodes),
// the VTK frames. A restart goes on with the records it continues.
class ChannelOutput {
 public:
  ChannelOutput(const ProcessGroup& group, const Channel& channel, const ChannelRows& rows,
                const PoiseuilleParams& params, const std::optional<Checkpoint>& restart)
      : group_(group),
        channel_(channel),
        rows_(rows),
        params_(params),
        vtk_(params.out, "poiseuille", params.vtk_cells, restart_time(restart), &group),
        piece_(rows.block().split ? owned_node_set(rows.block(), channel.nodes) : NodeSet(1)),
        profiles_(
            {"t", "y", "u", "u_exact"},
            {"meshfree poiseuille: u(y) at x = 0 with the series solution (SPEC 6.4), SI units"}),
        exact_(rows.owned()) {
    const NodeSet& nodes = channel.nodes;
    for (Index i = 0; i < nodes.size(); ++i)
      if (nodes.coord(i, 0) == 0.0) column_.push_back(i);
    for (Index k = 0; k < rows.owned(); ++k) {
      const Index g = rows.block().owned[k];
      if (nodes.coord(g, 0) == 0.0)
        column_rows_.emplace_back(k, static_cast<std::size_t>(g / channel.columns));
    }
    column_u_.resize(column_.size());
    row_exact_.resize(column_.size());
    vtk_.close_seams(rows.block(), nodes);
  }

  // max |v - v_exact| / u_max over every node at time t (collective).
  double relative_error(double t, const IncompressibleFlow& flow) {
    const NodeSet& nodes = channel_.nodes;
    const double nu = params_.nu();
    for (std::size_t r = 0; r < column_.size(); ++r)
      row_exact_[r] = PoiseuilleExact::velocity(nodes.coord(column_[r], 1), t, nu, params_.force,
                                                params_.length);
    double e = 0.0;
    for (Index k = 0; k < rows_.owned(); ++k) {
      // Exact values by grid row (node g is in row g / columns): the nodes of a row share y.
      const double ue =
          row_exact_[static_cast<std::size_t>(rows_.block().owned[k] / channel_.columns)];
      exact_[k] = ue;
      e = std::max(e, std::abs(flow.velocity()(k, 0) - ue));
      e = std::max(e, std::abs(flow.velocity()(k, 1)));
    }
    return (group_.size > 1 ? group_.max(e) : e) / params_.u_max();
  }

  void write(double t, const IncompressibleFlow& flow) {
    const double err = relative_error(t, flow);
    const double tau = params_.length * params_.length / params_.nu();
    std::fill(column_u_.begin(), column_u_.end(), 0.0);
    for (const auto& [k, r] : column_rows_) column_u_[r] = flow.velocity()(k, 0);
    group_.sum_in_place(column_u_);
    for (std::size_t r = 0; r < column_.size(); ++r)
      profiles_.add_row({t, channel_.nodes.coord(column_[r], 1), column_u_[r], row_exact_[r]});
    outputs_json_.push_back({{"t", t}, {"t_over_tau", t / tau}, {"max_relative_error", err}});
    if (params_.write_vtk) {
      PointFields f;
      f.scalars = {
          {"u", flow.velocity().col(0)}, {"u_exact", exact_}, {"p", params_.rho * flow.pressure()}};
      Eigen::MatrixXd vel = flow.velocity().transpose();
      f.vectors = {{"velocity", vel}};
      vtk_.write(t, rows_.block().split ? piece_ : channel_.nodes, f);
    }
    group_.on_root([&] {  // a failed write stops every process
      profiles_.write(params_.out / "profiles.csv");
      std::printf("poiseuille: t = %.4g s (%.3f L^2/nu)  max |u - u_exact| / u_max = %.3e\n", t,
                  t / tau, err);
      std::fflush(stdout);
    });
  }

  void save(Json& history) const {
    history["profiles"] = profiles_.rows_json();
    history["outputs"] = outputs_json_;
  }
  void restore(const Json& history) {
    profiles_.set_rows_json(history.at("profiles"));
    outputs_json_ = history.at("outputs");
  }
  const Json& outputs_json() const { return outputs_json_; }

 private:
  const ProcessGroup& group_;
  const Channel& channel_;
  const ChannelRows& rows_;
  const PoiseuilleParams& params_;
  VtkSeriesWriter vtk_;
  NodeSet piece_;
  CsvTable profiles_;
  Json outputs_json_ = Json::array();
  std::vector<Index> column_;  // the nodes at x = 0, by y
  // The owned rows of the column (row, position in the column), whose values the profile sums.
  std::vector<std::pair<Index, std::size_t>> column_rows_;
  std::vector<double> column_u_, row_exact_;
  Eigen::VectorXd exact_;
};

Json poiseuille_parameters_json(const PoiseuilleParams& params, const Channel& channel,
                                const FlowParams& fp, const WeightEngine& engine, double dt) {
  const double nu = params.nu();
  return {{"re", params.re},
          {"n", params.n},
          {"columns", channel.columns},
          {"nodes", channel.nodes.size()},
          {"L", params.length},
          {"nu", nu},
          {"F", params.force},
          {"rho", params.rho},
          {"u_max", params.u_max()},
          {"viscous_time", params.length * params.length / nu},
          {"dt", dt},
          {"steady_tol", params.steady_tol},
          {"outputs_per_tau", params.outputs},
          {"scheme", time_scheme_name(fp.scheme)},
          {"pressure", fp.pressure == PressureMode::Direct ? "direct" : "iterate"},
          {"method", method_json(params.method, engine)},
          {"out", params.out.string()}};
}

// The march's clocks and records, which a checkpoint keeps (t and steps in its header).
struct MarchClock {
  double t = 0.0, next_output = 0.0, end_time = 0.0, next_save = 0.0;
  double steady_time = 0.0, max_relative_error = 0.0;
  long steps = 0;

  void save(Json& history) const {
    history.update({{"next_output", next_output},
                    {"end_time", end_time},
                    {"next_save", next_save},
                    {"steady_time", steady_time},
                    {"max_relative_error", max_relative_error}});
  }
  void restore(const Checkpoint& cp) {
    const Json& h = cp.history;
    t = cp.time;
    steps = cp.step;
    next_output = h.at("next_output").get<double>();
    end_time = h.at("end_time").get<double>();
    next_save = h.at("next_save").get<double>();
    steady_time = h.at("steady_time").get<double>();
    max_relative_error = h.at("max_relative_error").get<double>();
  }
};

// The march to the steady state and as long again, checked against the series every step,
// with an output every tau/outputs and a checkpoint every --checkpoint-interval.
void march_channel(const PoiseuilleParams& params, const ProcessGroup& group,
                   const ChannelRows& rows, double dt, IncompressibleFlow& flow,
                   ChannelOutput& output, MarchClock& c,
                   const std::function<void()>& save_checkpoint) {
  const double tau = params.length * params.length / params.nu(), umax = params.u_max();
  const double spacing = tau / params.outputs;
  const std::function<int(int)> agree = step_agreement(group);
  Fields previous = flow.velocity();
  while (c.t < c.end_time - 1e-12 * tau) {
    const double target = std::min(c.next_output, c.end_time);
    const double h = std::min(dt, target - c.t);
    previous = flow.velocity();
    flow.step(c.t, h);
    c.t = (h == target - c.t) ? target : c.t + h;
    ++c.steps;
    const bool interrupted = checked_step(
        [&] {
          check_fields(flow.velocity(), rows.rows(), {"u", "v"}, c.steps, c.t, 1e3 * umax);
        },
        agree, c.steps, c.t);
    c.max_relative_error = std::max(c.max_relative_error, output.relative_error(c.t, flow));
    double rate = (flow.velocity() - previous).cwiseAbs().maxCoeff() / h * tau / umax;
    if (group.size > 1) rate = group.max(rate);
    if (c.steady_time == 0.0 && rate < params.steady_tol) {
      c.steady_time = c.t;
      c.end_time = 2.0 * c.t;
    }
    if (c.t >= target - 1e-12 * tau) {
      output.write(c.t, flow);
      c.next_output += spacing;
    }
    if (params.checkpoint.interval > 0.0 && c.t >= c.next_save) {
      save_checkpoint();
      while (c.next_save <= c.t) c.next_save += params.checkpoint.interval * tau;
    }
    if (interrupted) {  // the checkpoint before the final frame's rows (a restart's tables)
      save_checkpoint();
      if (c.t < target - 1e-12 * tau) output.write(c.t, flow);
      throw_interrupted("the poiseuille march", c.steps, c.t);
    }
  }
  if (c.steady_time == 0.0)
    throw RunError(
        "poiseuille: no steady state within 20 L^2/nu (max relative change rate still above "
        "--steady-tol)");
}

}  // namespace

// The run: the channel's nodes, the periodic operators and the flow solver, the outputs, then
// the march to the steady state and as long again (checked against the series every step),
// with its checkpoints (u, p, the clocks and the records) and restart.
static PoiseuilleResult run_poiseuille_steps(CaseRun& run, const PoiseuilleParams& params) {
  const ProcessGroup& group = run.group();
  RunRecord& record = run.record();
  PoiseuilleResult result;
  const double L = params.length, nu = params.nu(), umax = params.u_max(), tau = L * L / nu;

  const Channel channel(params);
  record.lap("setup");
  auto engine = make_engine(params.method, 2);
  const ChannelRows rows(group, channel, *engine);
  FlowParams fp = params.flow;
  fp.nu = nu;
  fp.body_force = Eigen::Vector2d(params.force, 0.0);
  IncompressibleFlow flow(
      rows.rows(), *rows.ops, rows.walls, [](Index) { return Eigen::Vector2d::Zero(); }, fp,
      nullptr, nullptr, rows.partition(group));
  const double dt = params.dt > 0.0 ? params.dt : flow.stable_dt(params.safety, umax);
  record.lap("operator_build");

  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "poiseuille");
  ChannelOutput output(group, channel, rows, params, restart);
  Json& s = record.summary();
  s["parameters"] = poiseuille_parameters_json(params, channel, fp, *engine, dt);
  // Outputs every tau/outputs until the end is known, then at the end.
  MarchClock clock;
  clock.next_output = tau / params.outputs;
  clock.end_time = 20.0 * tau;
  clock.next_save = params.checkpoint.interval * tau;  // --checkpoint-interval in L^2/nu
  auto save_checkpoint = [&] {
    Checkpoint cp("poiseuille", clock.t, clock.steps, s["parameters"]);
    clock.save(cp.history);
    output.save(cp.history);
    cp.node_fields["v"] = flow.velocity();  // the owned rows: every process writes its own
    cp.node_fields["p"] = Fields(flow.pressure());
    write_checkpoint(group, rows.block(), params.out, cp);
  };
  if (restart) {
    require_same_parameters(*restart, s["parameters"]);
    flow.velocity() = read_node_field(group, rows.block(), *restart, "v");
    flow.pressure() = read_node_field(group, rows.block(), *restart, "p").col(0);
    clock.restore(*restart);
    output.restore(restart->history);
    print_restart("poiseuille", params.checkpoint, *restart, channel.nodes.size());
  } else {
    output.write(0.0, flow);
  }
  s["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  record.run([&] {
    march_channel(params, group, rows, dt, flow, output, clock, save_checkpoint);
    return 0;
  });
  const double t = clock.t;
  result.steps = clock.steps;
  result.steady_time = clock.steady_time;
  result.max_relative_error = clock.max_relative_error;
  result.end_time = t;
  result.final_relative_error = output.relative_error(t, flow);
  s["metrics"] = {{"steady_time", result.steady_time},
                  {"end_time", result.end_time},
                  {"steps", result.steps},
                  {"max_relative_error_over_run", result.max_relative_error},
                  {"final_relative_error", result.final_relative_error},
                  {"max_divergence", flow.max_divergence()},
                  {"outputs", output.outputs_json()}};
  s["processes"] = processes_json(group, rows.block());
  return result;
}

PoiseuilleResult run_poiseuille(const PoiseuilleParams& params) {
  return run_case("poiseuille", params,
                  [&](CaseRun& run) { return run_poiseuille_steps(run, params); });
}

}  // namespace meshfree
