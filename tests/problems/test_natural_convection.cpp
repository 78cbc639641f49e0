// Natural convection at Ra = 1e4, Pr = 0.71 on a coarse uniform grid against de Vahl Davis
// (1983) (tests/data/devahldavis1983.csv, copied from the shared reference folder). Measured
// with the default GSPH-W3: 33^2 u_max -1.56%, v_max -0.92%, Nu 2.269 (+1.2%); 65^2 -0.39%,
// -0.22%; 129^2 -0.08%, -0.02% (second order). Energy balance: at steady state the mean
// Nusselt numbers on the hot and cold walls agree.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "problems/cases/natural_convection.hpp"
#include "problems/common/reference_table.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

NatconvResult natconv(int n, Grading grading, const std::string& method = "gsph") {
  NatconvParams p;
  p.method.method = method;
  p.ra = 1e4;
  p.n = n;
  p.grading = grading;
  p.write_vtk = false;
  p.reference_dir = MESHFREE_TEST_DATA;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) /
          ("natconv_" + method + grading_name(grading) + std::to_string(n));
  fs::remove_all(p.out);
  return run_natconv(p);
}

}  // namespace

TEST_CASE("natural convection Ra = 1e4 within 2 percent of de Vahl Davis", "[problems][natconv]") {
  const ReferenceRows dvd =
      read_reference_rows(fs::path(MESHFREE_TEST_DATA) / "devahldavis1983.csv");
  std::size_t row = dvd.rows.size();
  for (std::size_t r = 0; r < dvd.rows.size(); ++r)
    if (std::stod(dvd.rows[r][dvd.column("Ra")]) == 1e4) row = r;
  REQUIRE(row < dvd.rows.size());
  const double u_ref = dvd.number(row, "u_max"), v_ref = dvd.number(row, "v_max"),
               nu_ref = dvd.number(row, "Nu_avg");

  const NatconvResult coarse = natconv(17, Grading::Uniform), r = natconv(33, Grading::Uniform);
  REQUIRE(r.steady);
  INFO("33^2: u_max " << r.u_max << " at " << r.y_umax << ", v_max " << r.v_max << " at "
                      << r.x_vmax << ", Nu " << r.nu_hot << " / " << r.nu_cold
                      << "; 17^2: " << coarse.u_max << ", " << coarse.v_max);
  CHECK(r.u_max == Approx(u_ref).epsilon(0.02));
  CHECK(r.v_max == Approx(v_ref).epsilon(0.02));
  CHECK(r.nu_hot == Approx(nu_ref).epsilon(0.02));
  CHECK(r.y_umax == Approx(dvd.number(row, "y_umax")).margin(0.01));
  CHECK(r.x_vmax == Approx(dvd.number(row, "x_vmax")).margin(0.01));
  CHECK(r.nu_cold == Approx(r.nu_hot).epsilon(0.005));
  CHECK(r.summary["metrics"]["max_divergence"].get<double>() < 1e-8);
  // Converges: the coarse grid is further off.
  CHECK(std::abs(r.u_max - u_ref) < std::abs(coarse.u_max - u_ref));
  CHECK(std::abs(r.v_max - v_ref) < std::abs(coarse.v_max - v_ref));
}

// GSPH is unstable on the eq-12 graded nodes beyond the coarsest sizes (SPEC §5: no stable kappa
// on non-uniform nodes), so the graded case runs RBF-FD. Measured at 33^2: u_max -1.30%,
// v_max -0.98%, Nu 2.244.
TEST_CASE("natural convection on the eq-12 graded grid with RBF-FD", "[problems][natconv]") {
  const NatconvResult r = natconv(33, Grading::Chebyshev, "rbf-fd");
  REQUIRE(r.steady);
  INFO("u_max " << r.u_max << ", v_max " << r.v_max << ", Nu " << r.nu_hot);
  // de Vahl Davis (1983), Ra = 1e4: u_max 16.178, v_max 19.617, Nu 2.243.
  CHECK(r.u_max == Approx(16.178).epsilon(0.02));
  CHECK(r.v_max == Approx(19.617).epsilon(0.02));
  CHECK(r.nu_hot == Approx(2.243).epsilon(0.02));
  CHECK(r.nu_cold == Approx(r.nu_hot).epsilon(0.005));
}
