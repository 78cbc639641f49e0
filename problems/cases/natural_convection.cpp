#include "problems/cases/natural_convection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/boundary/boundary_conditions.hpp"
#include "core/common/errors.hpp"
#include "core/common/interrupt.hpp"
#include "core/common/progress_display.hpp"
#include "core/time/time_loop.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/output_lock.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/cases/natconv_domain.hpp"
#include "problems/common/case_run.hpp"
#include "problems/common/distributed_profile.hpp"
#include "problems/common/line_profile.hpp"
#include "problems/common/march_agreement.hpp"
#include "problems/common/reference_table.hpp"
#include "problems/common/run_record.hpp"
#include "problems/common/steady_march.hpp"

namespace meshfree {

void NatconvParams::validate() const {
  require_param(ra >= 1e2 && ra <= 1e8, "--ra", ra, "in [1e2, 1e8]");
  require_param(pr > 0.0 && std::isfinite(pr), "--pr", pr, "> 0");
  require_param(n >= 9 && n <= 1025 && n % 2 == 1, "--n", n,
                "an odd integer in [9, 1025] (x = 0.5 must be a node line)");
  validate_steady_options(steady_tol, max_time, safety, vtk_interval, newton_coarsest,
                          continuation_start);
  refuse_unused_solver_options(*this, "speed-bound");
  method.validate();
  flow.validate();
  newton.validate();
  validate_steady_run(solver, checkpoint, method, n);
}

namespace {

// Trapezoidal mean over [0, 1] of samples f(s_k).
double line_mean(const std::vector<double>& s, const std::vector<double>& f) {
  double sum = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) sum += 0.5 * (f[k] + f[k - 1]) * (s[k] - s[k - 1]);
  return sum / (s.back() - s.front());
}

struct PublishedRow {
  std::string source;
  double u_max = NAN, y_umax = NAN, v_max = NAN, x_vmax = NAN, nu = NAN;
};

// The rows of de Vahl Davis (1983) and of the paper's Table 1 at this Ra (none off the table).
std::vector<PublishedRow> published_rows(const std::filesystem::path& dir, double ra) {
  std::vector<PublishedRow> out;
  auto same_ra = [&](const std::string& cell) {
    return std::abs(std::stod(cell) - ra) <= 1e-9 * ra;
  };
  const ReferenceRows dvd = read_reference_rows(dir / "devahldavis1983.csv");
  for (std::size_t r = 0; r < dvd.rows.size(); ++r)
    if (same_ra(dvd.rows[r][dvd.column("Ra")]))
      out.push_back({"devahldavis1983", dvd.number(r, "u_max"), dvd.number(r, "y_umax"),
                     dvd.number(r, "v_max"), dvd.number(r, "x_vmax"), dvd.number(r, "Nu_avg")});
  const ReferenceRows paper = read_reference_rows(dir / "paper_table1.csv");
  for (std::size_t r = 0; r < paper.rows.size(); ++r) {
    const std::string src = paper.rows[r][paper.column("source")];
    if (same_ra(paper.rows[r][paper.column("Ra")]) && src != "devahldavis1983")
      out.push_back({src == "leal1999" ? src : "paper_" + src, paper.number(r, "u_max"),
                     paper.number(r, "y_umax"), paper.number(r, "v_max"), paper.number(r, "x_vmax"),
                     NAN});
  }
  return out;
}

Json number_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// The solver's state: columns u, v, T, and p / rho.
struct NatconvState {
  Fields v;
  Eigen::VectorXd p;
};

PointFields natconv_frame(const Fields& v, const Eigen::VectorXd& p) {
  PointFields f;
  f.scalars = {{"u", v.col(0)}, {"v", v.col(1)}, {"T", v.col(2)}, {"p", p}};
  f.vectors = {{"velocity", Eigen::MatrixXd(v.leftCols(2).transpose())}};
  return f;
}

// Newton on the steady Boussinesq equations, grid-sequenced with Ra continuation on the
// coarsest level from the conducting fluid at rest. On several processes every level is split
// over them (one distributed system).
SolveOutcome solve_newton(const NatconvParams& params, const ProcessGroup& group,
                          std::unique_ptr<NatconvDomain>& domain, NatconvState& state,
                          RunRecord& record) {
  // Residual scales: the buoyant velocity V = 0.2 sqrt(Ra) (de Vahl Davis's v_max) in alpha/L.
  const double v_scale = std::max(1.0, 0.2 * std::sqrt(params.ra));
  const GridSequenceParams seq = grid_sequence("natconv", params, params.ra, 4.0, group);
  SteadyLevel<NatconvDomain> level;
  const SolveOutcome out = solve_grid_sequence<NatconvDomain>(
      seq, level, record, [&](int n) { return std::make_unique<NatconvDomain>(params, n, group); },
      [&](NatconvDomain& d) {
        FlowParams fp = params.flow;
        fp.nu = params.pr;
        const ActiveScalar temperature = d.temperature(params.ra, params.pr);
        auto system = std::make_unique<SteadyFlowSystem>(
            d.row_nodes(), d.operators(), d.walls(), [](Index) { return Eigen::Vector2d::Zero(); },
            fp, &temperature, nullptr, d.partition());
        system->set_residual_scales(v_scale, v_scale * v_scale, v_scale);
        return system;
      },
      [](NatconvDomain& d, const SteadyFlowSystem& system) {
        Fields v = Fields::Zero(d.rows(), 3);  // at rest, T = 1/2 inside
        Fields t = Fields::Constant(d.rows(), 1, 0.5);
        d.insert_temperature(t);
        v.col(2) = t.col(0);
        return system.pack(v, Eigen::VectorXd::Zero(d.rows()));
      },
      [&](SteadyFlowSystem& system, double ra) {
        system.set_buoyancy(Eigen::Vector2d(0.0, ra * params.pr));
      });
  take_finest_level(level, domain, state.v, state.p);
  return out;
}

// The parameters a restart of the march must keep (it is refused when one changed).
Json natconv_march_physical(const NatconvParams& params, const NatconvDomain& domain,
                            const FlowParams& fp, bool local_dt) {
  return {{"ra", params.ra},
          {"pr", params.pr},
          {"n", params.n},
          {"grading", grading_name(params.grading)},
          {"method", method_json(params.method, domain.engine())},
          {"scheme", time_scheme_name(fp.scheme)},
          {"pressure", fp.pressure == PressureMode::Direct ? "direct" : "iterate"},
          {"safety", params.safety},
          {"step_limit", local_dt ? "local" : "speed-bound"}};
}

// The march's residual: the larger relative change of the velocity and of T per unit time;
// vmax is the state's max |u|, |v|, over every process.
double march_rate(const ProcessGroup& group, const Fields& state, const Fields& previous, double dt,
                  double& vmax) {
  double dv = 0.0, dT = 0.0;
  vmax = 0.0;
  for (Index i = 0; i < state.rows(); ++i) {
    dv = std::max(
        {dv, std::abs(state(i, 0) - previous(i, 0)), std::abs(state(i, 1) - previous(i, 1))});
    dT = std::max(dT, std::abs(state(i, 2) - previous(i, 2)));
    vmax = std::max({vmax, std::abs(state(i, 0)), std::abs(state(i, 1))});
  }
  if (group.size > 1) {
    dv = group.max(dv);
    dT = group.max(dT);
    vmax = group.max(vmax);
  }
  return std::max(dv / std::max(vmax, 1.0), dT) / dt;
}

// The march's settings in the summary's parameters.
Json march_settings_json(const NatconvParams& params) {
  return {{"steady_tol", params.steady_tol},
          {"max_time", params.max_time},
          {"scheme", time_scheme_name(params.flow.scheme)},
          {"pressure", params.flow.pressure == PressureMode::Direct ? "direct" : "iterate"}};
}

// The initial temperature: 1/2 inside, the walls' values on them.
Eigen::VectorXd initial_temperature(NatconvDomain& domain, Index rows) {
  Fields t = Fields::Constant(rows, 1, 0.5);
  domain.insert_temperature(t);
  return t.col(0);
}

// A restart of the march: its parameters checked, the state, pressure and clocks read.
void restore_march(const NatconvParams& params, const Json& physical, const ProcessGroup& group,
                   const DistributedBlock& block, const Checkpoint& restart,
                   IncompressibleFlow& flow, SteadyMarchClock& clock, double& v_scale) {
  require_same_parameters(restart, physical);
  flow.velocity() = read_node_field(group, block, restart, "state");
  flow.pressure() = read_node_field(group, block, restart, "p").col(0);
  clock.restore(restart);
  v_scale = restart.history.at("v_scale").get<double>();
  print_restart("natconv", params.checkpoint, restart, block.global_count);
}

// The explicit march of IncompressibleFlow with the temperature, to steady state. On several
// processes every step's rate, checks and signals are agreed over them, so all stop together.
SolveOutcome march_to_steady(const NatconvParams& params, NatconvDomain& domain,
                             NatconvState& out_state, RunRecord& record, VtkSeriesWriter& vtk,
                             const std::optional<Checkpoint>& restart) {
  const ProcessGroup& group = domain.group();
  const DistributedBlock& block = domain.block();
  const NodeSet& nodes = domain.row_nodes();
  const NodeSet piece = domain.piece();
  vtk.close_seams(domain.block(), domain.nodes());
  ActiveScalar temperature = domain.temperature(params.ra, params.pr);
  FlowParams fp = params.flow;
  fp.nu = params.pr;
  IncompressibleFlow flow(
      nodes, domain.operators(), domain.walls(), [](Index) { return Eigen::Vector2d::Zero(); }, fp,
      &temperature, nullptr, domain.partition());
  Fields& state = flow.velocity();
  state.col(2) = initial_temperature(domain, state.rows());
  // The velocity scale for the advective limit: de Vahl Davis's v_max is 0.2-0.22 sqrt(Ra) Pr-free
  // for Ra 1e4-1e6; the step is re-chosen whenever the flow gets faster than assumed.
  double v_scale = 0.3 * std::sqrt(params.ra);
  const double bound = 100.0 * v_scale;  // |u|, |v| or |T| beyond this: diverged
  const bool local_dt = is_local_step_limit(params.step_limit, params.grading == Grading::Uniform);
  SteadyMarchClock clock(
      local_dt ? flow.local_stable_dt(params.safety) : flow.stable_dt(params.safety, v_scale),
      params.vtk_interval, params.checkpoint.interval);
  record.lap("operator_build");
  // The closing frame is not written again when the loop's last one was at t.
  double last_vtk = -1.0;
  auto write_vtk = [&](double t) {
    if (!params.write_vtk || t == last_vtk) return;
    vtk.write(t, piece, natconv_frame(state, flow.pressure()));
    last_vtk = t;
  };
  Fields previous = state;

  // Checkpoints at the end of a step: u, v, T, p and the clocks (the step follows from them).
  const Json physical = natconv_march_physical(params, domain, fp, local_dt);
  auto save_checkpoint = [&] {
    Checkpoint cp("natconv", clock.t, clock.steps, physical);
    clock.save(cp.history);
    cp.history["v_scale"] = v_scale;
    cp.node_fields["state"] = state;  // the owned rows: every process writes its own
    cp.node_fields["p"] = Fields(flow.pressure());
    write_checkpoint(group, block, params.out, cp);
  };
  if (restart) {
    restore_march(params, physical, group, block, *restart, flow, clock, v_scale);
    last_vtk = clock.t;
  } else {
    write_vtk(0.0);
  }
  SteadyMarchSteps steps;
  steps.step = [&](SteadyMarchClock& c) {
    previous = state;
    c.pressure_iterations += flow.step(c.t, c.dt);
  };
  steps.check = [&](const SteadyMarchClock& c) {
    check_fields(state, nodes, {"u", "v", "T"}, c.steps, c.t, bound, "reduce --safety");
  };
  double vmax = 0.0;  // the last step's max |v|, for its report
  steps.measure = [&](SteadyMarchClock& c) {
    c.rate = march_rate(group, state, previous, c.dt, vmax);
    if (local_dt) {
      c.dt = flow.local_stable_dt(params.safety);
    } else if (vmax > v_scale) {
      v_scale = 1.25 * vmax;
      c.dt = flow.stable_dt(params.safety, v_scale);
    }
    c.dt_min = std::min(c.dt_min, c.dt);
    c.dt_max = std::max(c.dt_max, c.dt);
  };
  steps.report = [&](const SteadyMarchClock& c) {
    std::printf("natconv: t = %8.4f  step %7ld  max|v| %8.3f  rate %.3e  max|div v| %.2e\n", c.t,
                c.steps, vmax, c.rate, flow.max_divergence());
    std::fflush(stdout);
  };
  steps.write_vtk = write_vtk;
  steps.save_checkpoint = save_checkpoint;
  const SteadyMarch march{"natconv",
                          1.0,
                          params.max_time,
                          params.steady_tol,
                          params.vtk_interval,
                          0.05,
                          params.checkpoint.interval,
                          step_agreement(group)};
  SolveOutcome out = march_outcome(march_to_steady_state(record, march, steps, clock), clock, 1.0);
  write_vtk(clock.t);
  out_state.v = state;
  out_state.p = flow.pressure();
  out.parameters = {{"solver", "march"},
                    {"step_limit", local_dt ? "local" : "speed-bound"},
                    {"dt_final", clock.dt},
                    {"dt_min", clock.dt_min},
                    {"dt_max", clock.dt_max}};
  out.parameters.update(march_settings_json(params));
  out.metrics = {{"pressure_iterations", clock.pressure_iterations},
                 {"predictor_seconds", flow.timings().predictor},
                 {"projection_seconds", flow.timings().projection}};
  return out;
}

}  // namespace

namespace {

// Steps 1-3: nodes, operators and the solve: Newton (grid-sequenced: the domain ends as the
// finest level's, its solution the first frame) or the march to the steady state.
SolveOutcome solve_natconv(const NatconvParams& params, const ProcessGroup& group,
                           RunRecord& record, const std::optional<Checkpoint>& restart,
                           VtkSeriesWriter& vtk, std::unique_ptr<NatconvDomain>& domain,
                           NatconvState& solved) {
  if (params.solver != SteadySolver::Newton) {
    domain = std::make_unique<NatconvDomain>(params, params.n, group);
    return march_to_steady(params, *domain, solved, record, vtk, restart);
  }
  const SolveOutcome outcome =
      record.run([&] { return solve_newton(params, group, domain, solved, record); });
  if (params.write_vtk) {
    vtk.close_seams(domain->block(), domain->nodes());
    vtk.write(0.0, domain->piece(), natconv_frame(solved.v, solved.p));
  }
  return outcome;
}

// The profiles step 4 reads: u on x = 0.5, v on y = 0.5, the local Nusselt numbers -dT/dx on
// the hot and cold walls (each with its line's positions s), and the flux u T - dT/dx on
// x = 0.5.
struct NatconvProfiles {
  std::vector<double> ys, uy, xs, vx, hs, nu_hot, cs, nu_cold, nu_mid;
};

// Step 4: the centreline extrema (interpolated on the lines) and the Nusselt numbers.
NatconvProfiles measure_natconv(const ProcessGroup& group, const NatconvDomain& domain,
                                const Fields& state, NatconvResult& result) {
  auto line = [&](int axis, double at) {
    return DistributedProfile(grid_line_profile(domain.nodes(), axis, at), group, domain.block());
  };
  const DistributedProfile vertical = line(0, 0.5);    // x = 0.5: u(y)
  const DistributedProfile horizontal = line(1, 0.5);  // y = 0.5: v(x)
  const DistributedProfile hot = line(0, 0.0), cold = line(0, 1.0);
  NatconvProfiles p;
  p.ys = vertical.line().s;
  p.xs = horizontal.line().s;
  p.hs = hot.line().s;
  p.cs = cold.line().s;
  p.uy = vertical.sample(state.col(0));
  p.vx = horizontal.sample(state.col(1));
  const ProfileExtremum umax = profile_extremum(p.ys, p.uy, true),
                        vmax = profile_extremum(p.xs, p.vx, true);
  result.u_centerline = p.uy;
  result.v_centerline = p.vx;
  result.u_max = umax.value;
  result.y_umax = umax.s;
  result.v_max = vmax.value;
  result.x_vmax = vmax.s;
  const Eigen::VectorXd dTdx = domain.apply(Op::Dx, state.col(2));
  const Eigen::VectorXd flux =
      (state.col(0).array() * state.col(2).array()).matrix() - dTdx;  // u T - dT/dx
  p.nu_hot = hot.sample(-dTdx);
  p.nu_cold = cold.sample(-dTdx);
  p.nu_mid = vertical.sample(flux);
  result.nu_hot = line_mean(p.hs, p.nu_hot);
  result.nu_cold = line_mean(p.cs, p.nu_cold);
  result.nu_mid = line_mean(p.ys, p.nu_mid);
  return p;
}

// Step 5: the centrelines, the Nusselt numbers and Table 1 beside the published rows as CSV
// (the first process writes them), and the deviations from the published rows.
Json write_natconv_tables(const NatconvParams& params, const ProcessGroup& group,
                          const NatconvProfiles& p, const NatconvResult& result,
                          const std::vector<PublishedRow>& published, const std::string& label) {
  CsvTable cu({"y", "u"}, {"meshfree natconv: u on x = 0.5 (velocity unit alpha/L)"});
  for (std::size_t k = 0; k < p.uy.size(); ++k) cu.add_row({p.ys[k], p.uy[k]});
  CsvTable cv({"x", "v"}, {"meshfree natconv: v on y = 0.5 (velocity unit alpha/L)"});
  for (std::size_t k = 0; k < p.vx.size(); ++k) cv.add_row({p.xs[k], p.vx[k]});
  CsvTable cn({"y", "Nu_hot", "Nu_cold"},
              {"meshfree natconv: local Nusselt number -dT/dx on x = 0 and x = 1"});
  for (std::size_t k = 0; k < p.hs.size(); ++k) cn.add_row({p.hs[k], p.nu_hot[k], p.nu_cold[k]});
  CsvTable table({"Ra", "source", "u_max", "y_umax", "v_max", "x_vmax", "Nu_avg"},
                 {"meshfree natconv: our result beside de Vahl Davis (1983) and the paper's Table "
                  "1 (NaN: not published)"});
  table.add_row({params.ra, std::string("meshfree_") + label, result.u_max, result.y_umax,
                 result.v_max, result.x_vmax, result.nu_hot});
  Json pub = Json::array();
  for (const auto& row : published) {
    table.add_row({params.ra, row.source, row.u_max, row.y_umax, row.v_max, row.x_vmax, row.nu});
    Json r = {{"source", row.source},
              {"u_max", row.u_max},
              {"y_umax", row.y_umax},
              {"v_max", row.v_max},
              {"x_vmax", row.x_vmax},
              {"nu_avg", number_or_null(row.nu)},
              {"rel_dev_u_max", (result.u_max - row.u_max) / row.u_max},
              {"rel_dev_v_max", (result.v_max - row.v_max) / row.v_max}};
    if (std::isfinite(row.nu)) r["rel_dev_nu_avg"] = (result.nu_hot - row.nu) / row.nu;
    pub.push_back(r);
  }
  group.on_root([&] {  // a failed write stops every process
    cu.write(params.out / "centerline_u.csv");
    cv.write(params.out / "centerline_v.csv");
    cn.write(params.out / "nusselt.csv");
    table.write(params.out / "table1.csv");
  });
  return pub;
}

void print_natconv_result(const NatconvParams& params, const NatconvResult& result,
                          const std::vector<PublishedRow>& published) {
  std::printf(
      "natconv: Ra %.0e  u_max %.3f at y %.4f  v_max %.3f at x %.4f  Nu hot %.3f cold %.3f mid "
      "%.3f\n",
      params.ra, result.u_max, result.y_umax, result.v_max, result.x_vmax, result.nu_hot,
      result.nu_cold, result.nu_mid);
  for (const auto& row : published)
    std::printf("natconv:   %-16s u_max %.3f (%+.2f%%)  v_max %.3f (%+.2f%%)\n", row.source.c_str(),
                row.u_max, 100.0 * (result.u_max - row.u_max) / row.u_max, row.v_max,
                100.0 * (result.v_max - row.v_max) / row.v_max);
}

}  // namespace

// The run: the published rows, the solve, the measurements, the tables, the summary.
static NatconvResult run_natconv_steps(CaseRun& run, const NatconvParams& params) {
  const ProcessGroup& group = run.group();
  RunRecord& record = run.record();
  NatconvResult result;
  const std::filesystem::path ref_dir =
      params.reference_dir.empty() ? reference_directory() : params.reference_dir;
  const std::vector<PublishedRow> published = published_rows(ref_dir, params.ra);
  record.lap("setup");

  std::unique_ptr<NatconvDomain> domain;
  NatconvState solved;
  const std::optional<Checkpoint> restart = read_restart(params.checkpoint, "natconv");
  VtkSeriesWriter vtk(params.out, "natconv", params.vtk_cells, restart_time(restart), &group);
  const SolveOutcome outcome = solve_natconv(params, group, record, restart, vtk, domain, solved);
  record.summary()["checkpoint"] = checkpoint_json(params.checkpoint, restart);
  result.steady = outcome.steady;
  result.time = outcome.time;
  result.steps = outcome.steps;

  const NatconvProfiles profiles = measure_natconv(group, *domain, solved.v, result);
  const Json method = method_json(params.method, domain->engine());
  const std::string label = method.contains("kernel")
                                ? params.method.method + "-" + method["kernel"].get<std::string>()
                                : params.method.method;
  const Json pub = write_natconv_tables(params, group, profiles, result, published, label);

  Json& s = record.summary();
  record_steady_outcome(s, outcome,
                        {{"ra", params.ra},
                         {"pr", params.pr},
                         {"n", params.n},
                         {"nodes", domain->nodes().size()},
                         {"grading", grading_name(params.grading)},
                         {"method", method},
                         {"out", params.out.string()}},
                        {{"max_divergence", domain->max_divergence(solved.v)},
                         {"u_max", result.u_max},
                         {"y_umax", result.y_umax},
                         {"v_max", result.v_max},
                         {"x_vmax", result.x_vmax},
                         {"nu_avg_hot", result.nu_hot},
                         {"nu_avg_cold", result.nu_cold},
                         {"nu_avg_mid", result.nu_mid},
                         {"published", pub}});
  s["processes"] = processes_json(group, domain->block());
  if (group.is_root()) print_natconv_result(params, result, published);
  return result;
}

NatconvResult run_natconv(const NatconvParams& params) {
  return run_case("natconv", params, [&](CaseRun& run) { return run_natconv_steps(run, params); });
}

}  // namespace meshfree
