// Explicit time integration (SPEC §5): convergence orders 1, 3 and 4 on a linear system with a
// known solution (with the constraint hook active), the step-size rule from spectral radii, and
// the divergence check naming step, time, node and field.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "core/nodes/node_generators.hpp"
#include "core/time/time_loop.hpp"
#include "problems/common/error_norms.hpp"

using namespace meshfree;

namespace {

// u' = A u for the rotation-decay A = [[-1, -2], [2, -1]] (eigenvalues -1 +- 2i), with a third
// component pinned by the constraint to its exact value cos(t).
double integration_error(TimeScheme scheme, double dt) {
  Fields u(3, 1);
  u << 1.0, 0.0, 1.0;
  ExplicitIntegrator integ(
      scheme, 3, 1,
      [](double, const Fields& x, Fields& y) {
        y(0, 0) = -x(0, 0) - 2.0 * x(1, 0);
        y(1, 0) = 2.0 * x(0, 0) - x(1, 0);
        y(2, 0) = 1e3;  // overwritten by the constraint at every stage
      },
      [](double t, Fields& x) { x(2, 0) = std::cos(t); });
  const double T = 1.0;
  const int steps = static_cast<int>(std::lround(T / dt));
  for (int k = 0; k < steps; ++k) integ.step(k * dt, dt, u);
  const double e = std::exp(-T);
  return std::max({std::abs(u(0, 0) - e * std::cos(2 * T)), std::abs(u(1, 0) - e * std::sin(2 * T)),
                   std::abs(u(2, 0) - std::cos(T))});
}

}  // namespace

TEST_CASE("time integrators converge at their orders", "[core][time][quick]") {
  const std::pair<TimeScheme, double> cases[] = {
      {TimeScheme::Euler, 1.0}, {TimeScheme::SspRk3, 3.0}, {TimeScheme::Rk4, 4.0}};
  for (const auto& [scheme, order] : cases) {
    std::vector<double> h, e;
    for (double dt : {0.02, 0.01, 0.005}) {
      h.push_back(dt);
      e.push_back(integration_error(scheme, dt));
    }
    INFO(time_scheme_name(scheme));
    CHECK(observed_order(h, e) == Approx(order).margin(0.15));
  }
}

TEST_CASE("stable time step from spectral radii", "[core][time][quick]") {
  // Pure diffusion: dt = safety * real-axis limit / radius.
  CHECK(stable_time_step(TimeScheme::Rk4, {100.0, 0.0}, 1.0) == Approx(2.7853 / 100.0));
  CHECK(stable_time_step(TimeScheme::Euler, {100.0, 0.0}, 0.5) == Approx(0.01));
  // Pure advection: the imaginary-axis limit; forward Euler has none and is refused.
  CHECK(stable_time_step(TimeScheme::SspRk3, {0.0, 10.0}, 1.0) == Approx(std::sqrt(3.0) / 10.0));
  CHECK_THROWS_WITH(stable_time_step(TimeScheme::Euler, {1.0, 10.0}, 1.0),
                    Catch::Contains("--scheme = euler"));
  // The ellipse rule is below both single limits.
  const double both = stable_time_step(TimeScheme::Rk4, {100.0, 10.0}, 1.0);
  CHECK(both < 2.7853 / 100.0);
  CHECK(both < 2.8284 / 10.0);
}

TEST_CASE("stable time step: a mixed spectrum's extreme point stays in the stability region",
          "[core][time][quick]") {
  // The corner -dt d + i dt a of the spectrum's box, for diffusion/advection ratios from
  // advection- to diffusion-dominated, must satisfy |R(z)| <= 1 with R the scheme's
  // amplification polynomial (RK4's plain ellipse reached |R| = 1.29 between the axes).
  auto amplification = [](TimeScheme s, std::complex<double> z) {
    std::complex<double> r = 1.0 + z + z * z / 2.0 + z * z * z / 6.0;
    if (s == TimeScheme::Rk4) r += z * z * z * z / 24.0;
    return std::abs(r);
  };
  for (TimeScheme s : {TimeScheme::SspRk3, TimeScheme::Rk4}) {
    double worst = 0.0;
    for (int k = -40; k <= 40; ++k) {
      const StabilityRadii r{1.0, std::pow(10.0, k / 20.0)};
      const double dt = stable_time_step(s, r, 1.0);
      worst = std::max(worst, amplification(s, {-dt * r.diffusion, dt * r.advection}));
    }
    INFO(time_scheme_name(s) << ": max |R| " << worst);
    CHECK(worst <= 1.0 + 1e-6);
    CHECK(worst > 0.9);  // and not needlessly small
  }
}

TEST_CASE("a diverging state is reported with step, time, node and field", "[core][time][quick]") {
  const NodeSet nodes = uniform_grid(2, 3);
  Fields u = Fields::Zero(nodes.size(), 2);
  CHECK_NOTHROW(check_fields(u, nodes, {"u", "v"}, 7, 0.5, 1e6));
  u(4, 1) = std::nan("");
  CHECK_THROWS_WITH(check_fields(u, nodes, {"u", "v"}, 7, 0.5, 1e6),
                    Catch::Contains("step 7") && Catch::Contains("t = 0.5") &&
                        Catch::Contains("field v at node 4 (x = 0.5 0.5)") &&
                        Catch::Contains("nan"));
  u(4, 1) = 0.0;
  u(2, 0) = -2e6;
  CHECK_THROWS_WITH(check_fields(u, nodes, {"u", "v"}, 1, 0.1, 1e6),
                    Catch::Contains("field u at node 2"));
}
