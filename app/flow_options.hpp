// Command-line options of the incompressible-flow cases (poiseuille, cavity, natconv): the
// pressure coupling, the paper's iteration parameters, the time integrator, dt safety and
// steady tol, and the step limit's velocity (local or a bound).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "core/common/errors.hpp"
#include "core/flow/incompressible_flow.hpp"

namespace meshfree::cli {

inline void add_flow_options(CLI::App& sub, FlowParams& flow, double& safety, double& steady_tol,
                             const std::string& steady_help, const std::string& pressure_default,
                             const std::string& pressure_help) {
  auto pressure = std::make_shared<std::string>(pressure_default);
  auto scheme = std::make_shared<std::string>(time_scheme_name(flow.scheme));
  auto wall_pressure = std::make_shared<std::string>(
      flow.wall_pressure == WallPressure::Momentum ? "momentum" : "zero");
  sub.add_option("--pressure", *pressure, pressure_help)->capture_default_str();
  sub.add_option("--wall-pressure", *wall_pressure,
                 "Pressure condition at walls: momentum (n.grad p from the normal momentum "
                 "equation) | zero (n.grad p = 0)")
      ->capture_default_str();
  sub.add_option("--gamma", flow.gamma, "iterate: gamma; 0 = min(dx^2/(4dt), 1/(dt rho(D.G)))")
      ->capture_default_str();
  sub.add_option("--div-tol", flow.div_tol, "iterate: stop at max|div v| below this")
      ->capture_default_str();
  sub.add_option("--max-iterations", flow.max_iterations,
                 "iterate: sweeps allowed per step before the run stops as failed")
      ->capture_default_str();
  sub.add_option("--scheme", *scheme,
                 "Time integrator: euler | rk3 | rk4 | imex-ars232 | imex-ars343 | imex-ars443 "
                 "(IMEX: viscous term "
                 "implicit; not with natconv's temperature)")
      ->capture_default_str();
  sub.add_option("--safety", safety, "Fraction of the stability limit used for dt")
      ->capture_default_str();
  sub.add_option("--steady-tol", steady_tol, steady_help)->capture_default_str();
  sub.callback([pressure, scheme, wall_pressure, &flow]() {
    if (*wall_pressure == "momentum")
      flow.wall_pressure = WallPressure::Momentum;
    else if (*wall_pressure == "zero")
      flow.wall_pressure = WallPressure::Zero;
    else
      throw InputError("invalid parameter --wall-pressure = " + *wall_pressure +
                       ": must be momentum or zero");
    if (*pressure == "direct")
      flow.pressure = PressureMode::Direct;
    else if (*pressure == "iterate")
      flow.pressure = PressureMode::Iterate;
    else
      throw InputError("invalid parameter --pressure = " + *pressure +
                       ": must be direct or iterate");
    flow.scheme = time_scheme_from_name(*scheme);
  });
}

// --step-limit: auto | local (dt re-chosen every step from each node's velocity, the
// directional CFL radius max |u| rho(Dx) + |v| rho(Dy)) | the case's speed bound.
inline void add_step_limit_option(CLI::App& sub, StepLimit& limit, const std::string& bound_name,
                                  const std::string& bound_help) {
  auto name = std::make_shared<std::string>(step_limit_name(limit, bound_name));
  sub.add_option("--step-limit", *name,
                 "auto (local on uniform nodes, " + bound_name +
                     " on graded ones) | local (dt re-chosen each step "
                     "from each node's velocity) | " +
                     bound_name + " (" + bound_help + ")")
      ->capture_default_str()
      ->each([&limit, name, bound_name](const std::string& v) {
        limit = step_limit_from_name(v, bound_name);
      });
}

}  // namespace meshfree::cli
