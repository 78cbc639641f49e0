#include "problems/cases/poiseuille.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

static PoiseuilleResult run_poiseuille_steps(CaseRun& run, const PoiseuilleParams& params) {
  const ProcessGroup& group = run.group();
  RunRecord& record = run.record();
  PoiseuilleResult result;
  const double L = params.length, nu = params.nu(), umax = params.u_max(), tau = L * L / nu;

  // 1. Nodes: n rows from wall to wall and columns L/n apart on a period of at least 12 columns
  // (the flow does not depend on x; the image columns of a stencil must not reach half the
  // period, which the widest default stencils, 4.5 dx, do below 10). Only the walls are boundary
  // nodes; x is periodic.
  const int columns = std::max(params.n, 12);
  const double period = L * columns / params.n;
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
  record.lap("setup");

  // 2. Periodic operators and the flow solver.
  auto engine = make_engine(params.method, 2);
  // This process's rows (core/parallel/periodic_operators: on several processes its owned block,
  // the halo of the folded rows), the first rows of row_nodes; the walls among them.
  const Op ops_wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  const PeriodicRows rows_built =
      distributed_periodic_operators(group, nodes, *engine, ops_wanted, {0, 0.0, period});
  const DistributedBlock& block = rows_built.block;
  const NodeSet& row_nodes = block.split ? block.local : nodes;
  const Index n_rows = block.owned_count();
  Operators::Matrices mats;
  for (std::size_t k = 0; k < rows_built.ops.size(); ++k)
    mats[op_index(ops_wanted[k])] = std::make_shared<const SparseMatrix>(rows_built.ops[k]);
  const Operators D(row_nodes, mats);
  std::vector<Index> walls;
  for (Index i = 0; i < n_rows; ++i)
    if (row_nodes.tag(i).kind == BoundaryKind::Dirichlet) walls.push_back(i);
  FlowParams fp = params.flow;
  fp.nu = nu;
  fp.body_force = Eigen::Vector2d(params.force, 0.0);
  const FlowPartition partition = block.split ? FlowPartition{&group, &block} : FlowPartition{};
  IncompressibleFlow flow(
      row_nodes, D, walls, [](Index) { return Eigen::Vector2d::Zero(); }, fp, nullptr, nullptr,
      partition);
  const double dt = params.dt > 0.0 ? params.dt : flow.stable_dt(params.safety, umax);
  record.lap("operator_build");

  // 3. March to steady state, then as long again; check against the series every step.
  std::vector<Index> column;  // the nodes at x = 0, by y
  for (Index i = 0; i < nodes.size(); ++i)
    if (nodes.coord(i, 0) == 0.0) column.push_back(i);
  // The owned rows of the column (row, position in the column), whose values the profile sums.
  std::vector<std::pair<Index, std::size_t>> column_rows;
  for (Index k = 0; k < n_rows; ++k) {
    const Index g = block.owned[k];
    if (nodes.coord(g, 0) == 0.0)
      column_rows.emplace_back(k, static_cast<std::size_t>(g / columns));
  }
  std::vector<double> column_u(column.size());
  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "poiseuille");
  VtkSeriesWriter vtk(params.out, "poiseuille", params.vtk_cells,
                      restart ? std::optional<double>(restart->time) : std::nullopt, &group);
  const NodeSet piece = block.split ? owned_node_set(block, nodes) : NodeSet(1);
  vtk.close_seams(block, nodes);
  CsvTable profiles(
      {"t", "y", "u", "u_exact"},
      {"meshfree poiseuille: u(y) at x = 0 with the series solution (SPEC 6.4), SI units"});
  Eigen::VectorXd exact(n_rows);
  // Exact values by grid row (node g is in row g / columns): the nodes of a row share y.
  std::vector<double> row_exact(column.size());
  auto relative_error = [&](double t) {
    for (std::size_t r = 0; r < column.size(); ++r)
      row_exact[r] = PoiseuilleExact::velocity(nodes.coord(column[r], 1), t, nu, params.force, L);
    double e = 0.0;
    for (Index k = 0; k < n_rows; ++k) {
      const double ue = row_exact[static_cast<std::size_t>(block.owned[k] / columns)];
      exact[k] = ue;
      e = std::max(e, std::abs(flow.velocity()(k, 0) - ue));
      e = std::max(e, std::abs(flow.velocity()(k, 1)));
    }
    return (group.size > 1 ? group.max(e) : e) / umax;
  };
  Json outputs_json = Json::array();
  auto write_output = [&](double t) {
    const double err = relative_error(t);
    std::fill(column_u.begin(), column_u.end(), 0.0);
    for (const auto& [k, r] : column_rows) column_u[r] = flow.velocity()(k, 0);
    group.sum_in_place(column_u);
    for (std::size_t r = 0; r < column.size(); ++r)
      profiles.add_row({t, nodes.coord(column[r], 1), column_u[r], row_exact[r]});
    outputs_json.push_back({{"t", t}, {"t_over_tau", t / tau}, {"max_relative_error", err}});
    if (params.write_vtk) {
      PointFields f;
      f.scalars = {
          {"u", flow.velocity().col(0)}, {"u_exact", exact}, {"p", params.rho * flow.pressure()}};
      Eigen::MatrixXd vel = flow.velocity().transpose();
      f.vectors = {{"velocity", vel}};
      vtk.write(t, block.split ? piece : nodes, f);
    }
    group.on_root([&] {  // a failed write stops every process
      profiles.write(params.out / "profiles.csv");
      std::printf("poiseuille: t = %.4g s (%.3f L^2/nu)  max |u - u_exact| / u_max = %.3e\n", t,
                  t / tau, err);
      std::fflush(stdout);
    });
  };
  Json& s = record.summary();
  s["parameters"] = {{"re", params.re},
                     {"n", params.n},
                     {"columns", columns},
                     {"nodes", nodes.size()},
                     {"L", L},
                     {"nu", nu},
                     {"F", params.force},
                     {"rho", params.rho},
                     {"u_max", umax},
                     {"viscous_time", tau},
                     {"dt", dt},
                     {"steady_tol", params.steady_tol},
                     {"outputs_per_tau", params.outputs},
                     {"scheme", time_scheme_name(fp.scheme)},
                     {"pressure", fp.pressure == PressureMode::Direct ? "direct" : "iterate"},
                     {"method", method_json(params.method, *engine)},
                     {"out", params.out.string()}};
  // Outputs every tau/outputs until the end is known, then at the end.
  const double spacing = tau / params.outputs;
  double next_output = spacing, end_time = 20.0 * tau, t = 0.0;
  Fields previous = flow.velocity();
  // Checkpoints at the end of a step: u, p, the clocks and the records.
  double next_save = params.checkpoint.interval * tau;  // --checkpoint-interval in L^2/nu
  auto save_checkpoint = [&] {
    Checkpoint cp("poiseuille", t, result.steps, s["parameters"]);
    cp.history = {{"next_output", next_output},
                  {"end_time", end_time},
                  {"next_save", next_save},
                  {"steady_time", result.steady_time},
                  {"max_relative_error", result.max_relative_error},
                  {"profiles", profiles.rows_json()},
                  {"outputs", outputs_json}};
    cp.node_fields["v"] = flow.velocity();  // the owned rows: every process writes its own
    cp.node_fields["p"] = Fields(flow.pressure());
    write_checkpoint(group, block, params.out, cp);
  };
  if (restart) {
    require_same_parameters(*restart, s["parameters"]);
    const Json& h = restart->history;
    flow.velocity() = read_node_field(group, block, *restart, "v");
    flow.pressure() = read_node_field(group, block, *restart, "p").col(0);
    t = restart->time;
    result.steps = restart->step;
    next_output = h.at("next_output").get<double>();
    end_time = h.at("end_time").get<double>();
    next_save = h.at("next_save").get<double>();
    result.steady_time = h.at("steady_time").get<double>();
    result.max_relative_error = h.at("max_relative_error").get<double>();
    profiles.set_rows_json(h.at("profiles"));
    outputs_json = h.at("outputs");
    print_restart("poiseuille", params.checkpoint, *restart, nodes.size());
  } else {
    write_output(0.0);
  }
  s["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  const std::function<int(int)> agree = step_agreement(group);
  record.run([&] {
    while (t < end_time - 1e-12 * tau) {
      const double target = std::min(next_output, end_time);
      const double h = std::min(dt, target - t);
      previous = flow.velocity();
      flow.step(t, h);
      t = (h == target - t) ? target : t + h;
      ++result.steps;
      const bool interrupted = checked_step(
          [&] {
            check_fields(flow.velocity(), row_nodes, {"u", "v"}, result.steps, t, 1e3 * umax);
          },
          agree, result.steps, t);
      result.max_relative_error = std::max(result.max_relative_error, relative_error(t));
      double rate = (flow.velocity() - previous).cwiseAbs().maxCoeff() / h * tau / umax;
      if (group.size > 1) rate = group.max(rate);
      if (result.steady_time == 0.0 && rate < params.steady_tol) {
        result.steady_time = t;
        end_time = 2.0 * t;
      }
      if (t >= target - 1e-12 * tau) {
        write_output(t);
        next_output += spacing;
      }
      if (params.checkpoint.interval > 0.0 && t >= next_save) {
        save_checkpoint();
        while (next_save <= t) next_save += params.checkpoint.interval * tau;
      }
      if (interrupted) {
        if (t < target - 1e-12 * tau) write_output(t);
        save_checkpoint();
        throw_interrupted("the poiseuille march", result.steps, t);
      }
    }
    if (result.steady_time == 0.0)
      throw RunError(
          "poiseuille: no steady state within 20 L^2/nu (max relative change rate still above "
          "--steady-tol)");
    return 0;
  });
  result.end_time = t;
  result.final_relative_error = relative_error(t);
  s["metrics"] = {{"steady_time", result.steady_time},
                  {"end_time", result.end_time},
                  {"steps", result.steps},
                  {"max_relative_error_over_run", result.max_relative_error},
                  {"final_relative_error", result.final_relative_error},
                  {"max_divergence", flow.max_divergence()},
                  {"outputs", outputs_json}};
  s["processes"] = processes_json(group, block);
  return result;
}

PoiseuilleResult run_poiseuille(const PoiseuilleParams& params) {
  return run_case("poiseuille", params,
                  [&](CaseRun& run) { return run_poiseuille_steps(run, params); });
}

}  // namespace meshfree
