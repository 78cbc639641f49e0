// Adaptive 1D Burgers (SPEC §6.7): the Hopf-Cole solution against the classical benchmark
// steepest slope du/dx(0, t) = -152.00516 at t = 1.6037/pi (Basdevant et al. 1986,
// nu = 0.01/pi) and the PDE; the
// demo end to end, below 1% of max|u| at every output time, with the nodes following the front.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "problems/cases/burgers1d_adaptive.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

TEST_CASE("Hopf-Cole solution reproduces the published slope and the PDE",
          "[problems][burgers1d][quick]") {
  const double pi = std::numbers::pi, nu = 0.01 / pi, t = 1.6037 / pi, e = 1e-6;
  const double slope =
      (Burgers1dExact::velocity(e, t, nu) - Burgers1dExact::velocity(-e, t, nu)) / (2 * e);
  CHECK(slope == Approx(-152.00516).margin(2e-3));
  CHECK(Burgers1dExact::velocity(0.3, 1e-9, nu) == Approx(-std::sin(0.3 * pi)).margin(1e-6));
  CHECK(Burgers1dExact::velocity(-0.4, 0.5, nu) ==
        Approx(-Burgers1dExact::velocity(0.4, 0.5, nu)).margin(1e-13));
  const double x = 0.5, s = 0.2, h = 1e-4;
  auto u = [&](double a, double b) { return Burgers1dExact::velocity(a, b, nu); };
  const double ut = (u(x, s + h) - u(x, s - h)) / (2 * h);
  const double ux = (u(x + h, s) - u(x - h, s)) / (2 * h);
  const double uxx = (u(x + h, s) - 2 * u(x, s) + u(x - h, s)) / (h * h);
  CHECK(ut + u(x, s) * ux == Approx(nu * uxx).margin(1e-5));
}

TEST_CASE("adaptive Burgers demo stays within 1% of max|u|", "[problems][burgers1d]") {
  Burgers1dParams p;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / "burgers1d";
  fs::remove_all(p.out);
  const Burgers1dResult r = run_burgers1d_adaptive(p);
  REQUIRE(r.snapshots.size() == 7);  // t = 0 and six output times up to 3/pi
  for (const auto& s : r.snapshots) {
    INFO("t = " << s.t << " error " << s.max_error << " nodes " << s.nodes);
    CHECK(s.max_error < 0.01 * s.max_abs_u);  // measured at most 0.51%
  }
  // Refined while the front forms, coarsened once it is only a thin shock at x = 0.
  CHECK(r.max_nodes > 2 * r.snapshots.back().nodes);
  CHECK(r.max_nodes < 1200);  // measured 889; the uniform grid needs ~2561 for this error
  for (const char* f : {"nodes.csv", "snapshots.csv", "summary.json", "burgers1d-adaptive.pvd"})
    CHECK(fs::exists(p.out / f));
}

TEST_CASE(
    "scaled second-derivative indicator: under 1% with less than a quarter of a uniform grid's "
    "nodes",
    "[problems][burgers1d]") {
  // The paper's rule (|u_xx| > 20) refines to the finest level wherever the curvature exceeds 20,
  // far out on the shock's flanks: 889 nodes for 0.084 %, while a uniform grid needs about 3000
  // for that error (3073 nodes: 0.065 %, 2817: 0.21 %). With |u_xx| (dx/dx0)^2 > 5: measured
  // 0.87 % with 187 nodes; a uniform grid with four times as many has a far larger error.
  Burgers1dParams p;
  p.indicator = "scaled-second-derivative";
  p.adapt.threshold = 5.0;
  p.write_vtk = false;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / "burgers1d_scaled";
  fs::remove_all(p.out);
  const Burgers1dResult adaptive = run_burgers1d_adaptive(p);
  CHECK(adaptive.summary["parameters"]["indicator"].get<std::string>() ==
        "scaled-second-derivative");
  double worst = 0.0;
  for (const auto& s : adaptive.snapshots)
    worst = std::max(worst, s.max_error / std::max(s.max_abs_u, 1e-300));
  CHECK(worst < 0.01);
  CHECK(adaptive.max_nodes < 300);
  Burgers1dParams u;
  u.adaptive = false;
  u.n0 =
      4 * static_cast<int>(adaptive.max_nodes) + 1;  // odd: a node at x = 0, where the shock sits
  u.write_vtk = false;
  u.out = fs::path(MESHFREE_TEST_SCRATCH) / "burgers1d_uniform4x";
  fs::remove_all(u.out);
  const Burgers1dResult uniform = run_burgers1d_adaptive(u);
  double worst_uniform = 0.0;
  for (const auto& s : uniform.snapshots)
    worst_uniform = std::max(worst_uniform, s.max_error / std::max(s.max_abs_u, 1e-300));
  INFO("adaptive " << worst << " with " << adaptive.max_nodes << " nodes, uniform " << worst_uniform
                   << " with " << u.n0);
  CHECK(worst_uniform > worst);
}
