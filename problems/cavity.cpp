#include "problems/cavity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "core/progress_display.hpp"
#include "core/time_loop.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/corner_stokes_flow.hpp"
#include "problems/line_profile.hpp"
#include "problems/reference_table.hpp"
#include "problems/run_record.hpp"

namespace meshfree {

void CavityParams::validate() const {
  require_param(re > 0.0 && re <= 20000.0, "--re", re, "in (0, 20000]");
  require_param(n >= 9 && n <= 1025, "--n", n, "an integer in [9, 1025]");
  require_param(grading == Grading::Uniform || n % 2 == 1, "--n", n, "odd with --grading chebyshev (x = 0.5 must be a node line)");
  require_param(lid_velocity != 0.0 && std::isfinite(lid_velocity), "--lid-velocity", lid_velocity, "non-zero");
  require_param(steady_tol > 0.0, "--steady-tol", steady_tol, "> 0");
  require_param(max_time > 0.0, "--max-time", max_time, "> 0");
  require_param(safety > 0.0 && safety <= 1.0, "--safety", safety, "in (0, 1]");
  require_param(vtk_interval > 0.0, "--vtk-interval", vtk_interval, "> 0");
  method.validate();
  flow.validate();
  extrapolation.validate();
}


CavityResult run_cavity(const CavityParams& params) {
  RunRecord record("cavity", params.out);
  params.validate();
  ensure_output_directory(params.out);
  CavityResult result;
  const double U = params.lid_velocity, speed = std::abs(U), nu = speed / params.re;

  // 1. Nodes: every boundary node is a wall; the lid (y = 1, corners excluded) moves with U.
  const NodeSet nodes = graded_grid(params.grading, 2, params.n);
  const std::vector<Index> walls = nodes.nodes_of_kind(BoundaryKind::Dirichlet);
  auto physical_wall_velocity = [&](Index i) {
    const BoundaryTag& t = nodes.tag(i);
    const bool lid = t.on_side(1, true) && !t.on_side(0, false) && !t.on_side(0, true);
    return Eigen::Vector2d(lid ? U : 0.0, 0.0);
  };
  // The lid-corner singularities (Stokes flow in a right-angled corner with the lid sliding)
  // and the background field V they make; the solver then carries w = v - V, whose wall values
  // are the physical ones minus V (at a corner node its own part is taken as the physical
  // value, so that w is continuous there).
  const CornerStokesFlow corners[2] = {CornerStokesFlow({0.0, 1.0}, {1.0, 0.0}, {0.0, -1.0}, U),
                                       CornerStokesFlow({1.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}, -U)};
  const Eigen::Vector2d apex[2] = {{0.0, 1.0}, {1.0, 1.0}};
  auto background_velocity = [&](Index i) {
    const Eigen::Vector2d x(nodes.coord(i, 0), nodes.coord(i, 1));
    Eigen::Vector2d v = Eigen::Vector2d::Zero();
    for (int c = 0; c < 2; ++c) v += (x - apex[c]).norm() < 1e-12 ? physical_wall_velocity(i) : corners[c].velocity(x);
    return v;
  };
  BackgroundFlow background;
  if (params.subtract_corner_singularity) {
    background.velocity.resize(nodes.size(), 2);
    background.gradient.resize(nodes.size(), 4);
    for (Index i = 0; i < nodes.size(); ++i) {
      const Eigen::Vector2d x(nodes.coord(i, 0), nodes.coord(i, 1));
      const Eigen::Vector2d u = background_velocity(i);
      background.velocity(i, 0) = u[0];
      background.velocity(i, 1) = u[1];
      const Eigen::Matrix2d g = corners[0].gradient(x) + corners[1].gradient(x);
      background.gradient.row(i) << g(0, 0), g(0, 1), g(1, 0), g(1, 1);
    }
    // The gradient is infinite at the apexes (wall nodes, never used there).
    background.gradient = background.gradient.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; });
  }
  auto wall_velocity = [&](Index i) -> Eigen::Vector2d {
    if (!params.subtract_corner_singularity) return physical_wall_velocity(i);
    return physical_wall_velocity(i) - background_velocity(i);
  };
  // The physical velocity and pressure from the solver's state.
  auto total_velocity = [&](const Fields& w) {
    Fields v = w;
    if (!params.subtract_corner_singularity) return v;
    v += background.velocity;
    for (Index i : walls) {
      const Eigen::Vector2d u = physical_wall_velocity(i);
      v(i, 0) = u[0];
      v(i, 1) = u[1];
    }
    return v;
  };
  auto total_pressure = [&](const Eigen::VectorXd& p) {
    Eigen::VectorXd out = p;
    if (!params.subtract_corner_singularity) return out;
    for (Index i = 0; i < nodes.size(); ++i) {
      const Eigen::Vector2d x(nodes.coord(i, 0), nodes.coord(i, 1));
      const double ps = corners[0].pressure(x, nu) + corners[1].pressure(x, nu);
      if (std::isfinite(ps)) out[i] += ps;
    }
    return out;
  };
  const std::filesystem::path ref_dir = params.reference_dir.empty() ? reference_directory() : params.reference_dir;
  std::vector<CenterlineTable> refs;
  if (std::abs(params.re - 100.0) < 1e-9) refs.push_back(read_centerline_table(ref_dir / "ghia1982_re100.csv"));
  if (std::abs(params.re - 1000.0) < 1e-9) {
    refs.push_back(read_centerline_table(ref_dir / "ghia1982_re1000.csv"));
    refs.push_back(read_centerline_table(ref_dir / "erturk2005_re1000.csv"));
  }
  record.lap("setup");

  // 2. Operators, the flow solver (pressure matrix factorised once) and the step.
  // GSPH-W4's default kappa 1.25 keeps the Laplacian stable but not the cavity: measured at
  // Re 100, 33^2, kappa 1.1, 1.25, 1.3 and 1.4 all diverged within 0.1-2 time units at a node
  // beside a bottom corner, whatever dt; kappa 1.05 (the other stable window of SPEC §3's
  // spectrum scan) runs. So the cavity's W4 default is 1.05.
  MethodParams method = params.method;
  if (method.method == "gsph" && method.gsph.kernel == KernelType::W4 && method.gsph.kappa == 0.0) method.gsph.kappa = 1.05;
  auto engine = make_engine(method, 2);
  const Op ops_wanted[] = {Op::Dx, Op::Dy, Op::Laplacian};
  const Operators D = build_operators(nodes, *engine, ops_wanted);
  FlowParams fp = params.flow;
  fp.nu = nu;
  IncompressibleFlow flow(nodes, D, walls, wall_velocity, fp, nullptr,
                          params.subtract_corner_singularity ? &background : nullptr);
  const double lid_dt = flow.stable_dt(params.safety, speed);
  const bool local_dt = is_local_step_limit(params.step_limit, params.grading == Grading::Uniform);
  double dt = local_dt ? flow.local_stable_dt(params.safety) : lid_dt;
  double dt_min = dt, dt_max = dt;
  record.lap("operator_build");

  // 3. March to steady state.
  const LineProfile vertical = grid_line_profile(nodes, 0, 0.5);    // x = 0.5: u(y)
  const LineProfile horizontal = grid_line_profile(nodes, 1, 0.5);  // y = 0.5: v(x)
  VtkSeriesWriter vtk(params.out, "cavity");
  auto write_vtk = [&](double t) {
    if (!params.write_vtk) return;
    const Fields v = total_velocity(flow.velocity());
    PointFields f;
    // Vorticity of the regular part from the operators plus the singular part's exact one.
    Eigen::VectorXd vort = D[Op::Dx] * flow.velocity().col(1) - D[Op::Dy] * flow.velocity().col(0);
    if (params.subtract_corner_singularity) vort += background.gradient.col(2) - background.gradient.col(1);
    f.scalars = {{"u", v.col(0)}, {"v", v.col(1)}, {"p", total_pressure(flow.pressure())}, {"vorticity", vort}};
    Eigen::MatrixXd vel = v.transpose();
    f.vectors = {{"velocity", vel}};
    vtk.write(t, nodes, f);
  };
  double t = 0.0, rate = 0.0, next_vtk = params.vtk_interval, next_report = 0.0;
  const double time_unit = 1.0 / speed;  // L / U
  Fields previous = flow.velocity();
  int pressure_iterations = 0;
  // Steady-state extrapolation works on the whole state: velocity (w) and pressure.
  const Index nv = flow.velocity().size(), np = flow.pressure().size();
  SteadyStateExtrapolation extrapolation(params.extrapolation);
  Eigen::VectorXd state(nv + np);
  write_vtk(0.0);
  record.run([&] {
    ProgressDisplay progress("cavity", 0.0, params.max_time, params.steady_tol);
    while (t < params.max_time * time_unit) {
      previous = flow.velocity();
      pressure_iterations += flow.step(t, dt);
      t += dt;
      ++result.steps;
      check_fields(flow.velocity(), nodes, {"u", "v"}, result.steps, t, 1e3 * speed);
      rate = (flow.velocity() - previous).cwiseAbs().maxCoeff() / (dt * speed * speed);
      if (local_dt) {
        dt = flow.local_stable_dt(params.safety);
        dt_min = std::min(dt_min, dt);
        dt_max = std::max(dt_max, dt);
      }
      progress.update(t / time_unit, result.steps, rate);
      if (t >= next_report) {
        progress.clear();
        std::printf("cavity: t = %7.2f  step %7ld  max|dv/dt| %.3e  max|div v| %.2e\n", t / time_unit,
                    result.steps, rate, flow.max_divergence());
        std::fflush(stdout);
        next_report += 5.0 * time_unit;
      }
      if (t >= next_vtk * time_unit) {
        write_vtk(t);
        next_vtk += params.vtk_interval;
      }
      if (rate < params.steady_tol) {
        result.steady = true;
        break;
      }
      if (extrapolation.due(t / time_unit)) {
        state.head(nv) = Eigen::Map<const Eigen::VectorXd>(flow.velocity().data(), nv);
        state.tail(np) = flow.pressure();
        const auto action = extrapolation.offer(t / time_unit, state, rate);
        if (action != SteadyStateExtrapolation::Action::None) {
          Eigen::Map<Eigen::VectorXd>(flow.velocity().data(), nv) = state.head(nv);
          flow.pressure() = state.tail(np);
          if (local_dt) dt = flow.local_stable_dt(params.safety);  // the step for the new state
          progress.clear();
          if (action == SteadyStateExtrapolation::Action::Jumped)
            std::printf("cavity: t = %7.2f  extrapolated towards the steady state (RRE over %d snapshots, residual %.3f)\n",
                        t / time_unit, params.extrapolation.window + 1, extrapolation.last_residual());
          else
            std::printf("cavity: t = %7.2f  the last extrapolation raised max|dv/dt|: undone, extrapolation off\n",
                        t / time_unit);
          std::fflush(stdout);
        }
      }
    }
    return 0;
  });
  result.time = t / time_unit;
  write_vtk(t);

  // 4. Centrelines in the +x convention (mirror x for a lid moving in -x), deviations, extrema.
  const double sign = U > 0 ? 1.0 : -1.0;
  const Fields final_velocity = total_velocity(flow.velocity());
  std::vector<double> uy = vertical.sample(final_velocity.col(0)), vx = horizontal.sample(final_velocity.col(1));
  std::vector<double> xs = horizontal.s;
  for (double& val : uy) val *= sign / speed;
  for (double& val : vx) val /= speed;
  if (U < 0) {
    std::reverse(vx.begin(), vx.end());
    for (double& x : xs) x = 1.0 - x;
    std::reverse(xs.begin(), xs.end());
  }
  CsvTable cu({"y", "u"}, {"meshfree cavity: u/U on x = 0.5 (lid moving in +x convention)"});
  for (std::size_t k = 0; k < uy.size(); ++k) cu.add_row({vertical.s[k], uy[k]});
  CsvTable cv({"x", "v"}, {"meshfree cavity: v/U on y = 0.5 (lid moving in +x convention)"});
  for (std::size_t k = 0; k < vx.size(); ++k) cv.add_row({xs[k], vx[k]});
  cu.write(params.out / "centerline_u.csv");
  cv.write(params.out / "centerline_v.csv");
  Json dev = Json::array();
  for (const auto& ref : refs) {
    const std::vector<double> ui = interpolate_profile(vertical.s, uy, ref.y);
    const std::vector<double> vi = interpolate_profile(xs, vx, ref.x);
    ProfileDeviation d{ref.source, 0.0, 0.0};
    for (std::size_t k = 0; k < ui.size(); ++k) d.max_u = std::max(d.max_u, std::abs(ui[k] - ref.u[k]));
    for (std::size_t k = 0; k < vi.size(); ++k) d.max_v = std::max(d.max_v, std::abs(vi[k] - ref.v[k]));
    result.deviations.push_back(d);
    dev.push_back({{"source", d.source}, {"max_abs_u", d.max_u}, {"max_abs_v", d.max_v}, {"points", ref.y.size()}});
  }
  const ProfileExtremum umin = profile_extremum(vertical.s, uy, false), vmax = profile_extremum(xs, vx, true),
                        vmin = profile_extremum(xs, vx, false);
  result.y_u_min = umin.s;
  result.u_min = umin.value;
  result.x_v_max = vmax.s;
  result.v_max = vmax.value;
  result.x_v_min = vmin.s;
  result.v_min = vmin.value;

  Json& s = record.summary();
  s["parameters"] = {{"re", params.re}, {"n", params.n}, {"grading", grading_name(params.grading)}, {"nodes", nodes.size()}, {"lid_velocity", U},
                     {"nu", nu}, {"step_limit", local_dt ? "local" : "lid"},
                     {"dt", dt}, {"dt_min", dt_min}, {"dt_max", dt_max}, {"dt_lid", lid_dt}, {"steady_tol", params.steady_tol}, {"max_time", params.max_time},
                     {"extrapolation_interval", params.extrapolation.interval},
                     {"extrapolation_window", params.extrapolation.window},
                     {"step_limit_radii", {{"diffusion", flow.step_radii(speed).diffusion},
                                           {"advection", flow.local_radii().advection},
                                           {"advection_lid", flow.step_radii(speed).advection}}},
                     {"scheme", time_scheme_name(fp.scheme)},
                     {"pressure", fp.pressure == PressureMode::Direct ? "direct" : "iterate"},
                     {"wall_pressure", fp.wall_pressure == WallPressure::Momentum ? "momentum" : "zero"},
                     {"corner_singularity", params.subtract_corner_singularity ? "subtract" : "none"},
                     {"method", method_json(method, *engine)}, {"out", params.out.string()}};
  s["metrics"] = {{"steady", result.steady}, {"time", result.time}, {"steps", result.steps},
                  {"final_rate", rate}, {"max_divergence", flow.max_divergence()},
                  {"pressure_iterations", pressure_iterations},
                  {"extrapolations", extrapolation.jumps()}, {"deviation", dev},
                  {"predictor_seconds", flow.timings().predictor}, {"projection_seconds", flow.timings().projection},
                  {"u_min", result.u_min}, {"y_u_min", result.y_u_min},
                  {"v_max", result.v_max}, {"x_v_max", result.x_v_max},
                  {"v_min", result.v_min}, {"x_v_min", result.x_v_min}};
  for (const auto& d : result.deviations)
    std::printf("cavity: deviation from %s: max |u| %.4f, max |v| %.4f\n", d.source.c_str(), d.max_u, d.max_v);
  if (!result.steady) {
    record.summary()["status_note"] = "max_time reached before steady state";
  }
  record.finish();
  result.summary = s;
  return result;
}

}  // namespace meshfree
