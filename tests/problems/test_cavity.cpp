// Lid-driven cavity at Re = 100 on coarse grids against Ghia et al. (1982), Table I-II
// (tests/data/ghia1982_re100.csv, copied from the shared reference folder): RBF-FD with the
// direct D.P.G projection reaches a steady, divergence-free state whose centreline deviation
// from Ghia's falls with n (measured 0.088/0.090 at 17^2, 0.041/0.034 at 33^2, 0.020/0.014 at
// 65^2); the default GSPH-W3 is within 0.01 of Ghia already at 33^2 (measured 0.0046/0.0061).
#include <catch2/catch.hpp>
#include <filesystem>

#include "problems/cavity.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

CavityResult cavity100(int n, const std::string& method) {
  CavityParams p;
  p.re = 100.0;
  p.method.method = method;
  p.n = n;
  p.write_vtk = false;
  p.reference_dir = MESHFREE_TEST_DATA;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / ("cavity100_" + method + std::to_string(n));
  fs::remove_all(p.out);
  return run_cavity(p);
}

}  // namespace

TEST_CASE("cavity Re = 100 approaches Ghia's centrelines", "[problems][cavity]") {
  const CavityResult coarse = cavity100(17, "rbf-fd"), fine = cavity100(33, "rbf-fd");
  REQUIRE(coarse.steady);
  REQUIRE(fine.steady);
  REQUIRE(fine.deviations.size() == 1);
  CHECK(fine.summary["metrics"]["max_divergence"].get<double>() < 1e-8);
  INFO("deviation u " << coarse.deviations[0].max_u << " -> " << fine.deviations[0].max_u << ", v "
                      << coarse.deviations[0].max_v << " -> " << fine.deviations[0].max_v);
  CHECK(fine.deviations[0].max_u < 0.06);
  CHECK(fine.deviations[0].max_v < 0.05);
  CHECK(fine.deviations[0].max_u < coarse.deviations[0].max_u);
  CHECK(fine.deviations[0].max_v < coarse.deviations[0].max_v);
  // Primary-vortex centreline minimum: Ghia -0.2109 at y = 0.4531.
  CHECK(fine.u_min < -0.15);
  CHECK(fine.y_u_min == Approx(0.45).margin(0.03));
}

TEST_CASE("cavity Re = 100 with GSPH-W3 within 0.01 of Ghia at 33^2", "[problems][cavity]") {
  const CavityResult r = cavity100(33, "gsph");
  REQUIRE(r.steady);
  CHECK(r.deviations[0].max_u < 0.01);
  CHECK(r.deviations[0].max_v < 0.01);
  // Ghia: u_min -0.21090 at y = 0.4531; v_max 0.17527 at x = 0.2344; v_min -0.24533 at 0.8047.
  CHECK(r.u_min == Approx(-0.2109).margin(0.01));
  CHECK(r.v_max == Approx(0.1753).margin(0.01));
  CHECK(r.v_min == Approx(-0.2453).margin(0.01));
  CHECK(r.x_v_min == Approx(0.8047).margin(0.02));
}
