// Poiseuille start-up flow (SPEC §6.4) on a coarse channel against the series solution: GSPH
// with the paper's pressure iteration within 1% of u_max at every step, steady state reached
// and held to twice its time (GSPH is exact for the quadratic steady profile).
#include <catch2/catch.hpp>
#include <filesystem>

#include "problems/cases/poiseuille.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

TEST_CASE("Poiseuille flow follows the series solution", "[problems][poiseuille][quick]") {
  // The series itself: zero at t = 0 and at the walls, the parabola at late times.
  const double nu = 1e-6, f = 1e-4, L = 1e-3;
  CHECK(PoiseuilleExact::velocity(0.4e-3, 0.0, nu, f, L) == 0.0);
  CHECK(std::abs(PoiseuilleExact::velocity(0.0, 0.3, nu, f, L)) < 1e-15);
  CHECK(PoiseuilleExact::velocity(0.5e-3, 10.0, nu, f, L) ==
        Approx(f * L * L / (8 * nu)).epsilon(1e-12));
  PoiseuilleParams p;
  p.n = 15;
  p.flow.pressure = PressureMode::Iterate;
  p.write_vtk = false;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / "poiseuille";
  fs::remove_all(p.out);
  const PoiseuilleResult r = run_poiseuille(p);
  CHECK(r.steady_time > 0.5 * L * L / p.nu());
  CHECK(r.end_time == Approx(2.0 * r.steady_time));
  CHECK(r.max_relative_error < 0.01);    // measured 5.6e-4 at n = 51
  CHECK(r.final_relative_error < 1e-8);  // quadratic steady profile: GSPH is exact
  CHECK(fs::exists(p.out / "profiles.csv"));
}
