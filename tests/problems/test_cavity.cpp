// Lid-driven cavity at Re = 100 on coarse grids against Ghia et al. (1982), Table I-II
// (tests/data/ghia1982_re100.csv, copied from the shared reference folder): RBF-FD with the
// direct D.P.G projection reaches a steady, divergence-free state whose centreline deviation
// from Ghia's falls with n (measured 0.041 in u, 0.034 in v at 33^2).
#include <catch2/catch.hpp>
#include <filesystem>

#include "problems/cavity.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

CavityResult cavity100(int n) {
  CavityParams p;
  p.re = 100.0;
  p.n = n;
  p.write_vtk = false;
  p.reference_dir = MESHFREE_TEST_DATA;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / ("cavity100_" + std::to_string(n));
  fs::remove_all(p.out);
  return run_cavity(p);
}

}  // namespace

TEST_CASE("cavity Re = 100 approaches Ghia's centrelines", "[problems][cavity]") {
  const CavityResult coarse = cavity100(17), fine = cavity100(33);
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
