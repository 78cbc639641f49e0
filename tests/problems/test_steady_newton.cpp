// Newton on the steady equations (--solver newton, core/flow/steady_flow_system + PETSc SNES) finds
// the steady state the explicit march converges to: the cavity at Re 100 on 33^2 (GSPH-W3,
// RBF-FD) and natural convection at Ra 1e4 on 17^2, centrelines within 1e-7 of a march to
// max|dv/dt| < 1e-11; in a bounded number of Newton steps, the last ones quadratic. A solve
// that cannot converge fails with a RunError naming the solver stage, and its summary says so.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/common/errors.hpp"
#include "output/json_summary.hpp"
#include "problems/cases/cavity.hpp"
#include "problems/cases/natural_convection.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double m = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

// The residual history of the last solve: bounded steps, ending below tol, and each of the
// last two steps quadratic (r_{k+1} <= 100 r_k^2; measured constants 1-40) or at the
// rounding floor.
void check_quadratic_tail(const Json& summary, double tol, std::size_t max_steps) {
  const Json& levels = summary["metrics"]["newton"]["levels"];
  const Json& solves = levels.back()["solves"];
  const std::vector<double> r = solves.back()["residuals"].get<std::vector<double>>();
  INFO("residuals: " << solves.back()["residuals"].dump());
  REQUIRE(r.size() >= 3);
  CHECK(r.size() <= max_steps + 1);
  CHECK(r.back() < tol);
  for (std::size_t k = r.size() - 3; k + 1 < r.size(); ++k)
    CHECK(r[k + 1] <= std::max(100.0 * r[k] * r[k], 1e-12));
}

}  // namespace

TEST_CASE("steady Newton: the cavity's Newton solution is the marched steady state",
          "[problems][newton]") {
  for (const std::string method : {"gsph", "rbf-fd"}) {
    CavityResult r[2];
    for (int k = 0; k < 2; ++k) {
      CavityParams p;
      p.re = 100.0;
      p.n = 33;
      p.method.method = method;
      p.solver = k == 0 ? SteadySolver::Newton : SteadySolver::March;
      if (k == 1) p.steady_tol = 1e-11;  // the march's (Newton refuses it)
      p.write_vtk = false;
      p.reference_dir = MESHFREE_TEST_DATA;
      p.out = fs::path(MESHFREE_TEST_SCRATCH) /
              ("steady_newton_cavity_" + method + (k == 0 ? "_newton" : "_march"));
      fs::remove_all(p.out);
      r[k] = run_cavity(p);
      REQUIRE(r[k].steady);
    }
    INFO(method);
    CHECK(max_difference(r[0].u_centerline, r[1].u_centerline) < 1e-7);
    CHECK(max_difference(r[0].v_centerline, r[1].v_centerline) < 1e-7);
    CHECK(r[0].deviations[0].max_u <
          0.005);  // Ghia, as the march: 0.0028 (GSPH-W3), 0.0039 (RBF-FD)
    CHECK(r[0].steps <= 12);
    check_quadratic_tail(r[0].summary, 1e-9, 12);
  }
}

TEST_CASE("steady Newton: natural convection's Newton solution is the marched steady state",
          "[problems][newton]") {
  for (const std::string method : {"gsph", "rbf-fd"}) {
    NatconvResult r[2];
    for (int k = 0; k < 2; ++k) {
      NatconvParams p;
      p.ra = 1e4;
      p.n = 17;
      p.method.method = method;
      p.solver = k == 0 ? SteadySolver::Newton : SteadySolver::March;
      if (k == 1) {  // the march's (Newton refuses them)
        p.steady_tol = 1e-10;
        p.max_time = 50.0;
      }
      p.write_vtk = false;
      p.reference_dir = MESHFREE_TEST_DATA;
      p.out = fs::path(MESHFREE_TEST_SCRATCH) /
              ("steady_newton_natconv_" + method + (k == 0 ? "_newton" : "_march"));
      fs::remove_all(p.out);
      r[k] = run_natconv(p);
      REQUIRE(r[k].steady);
    }
    INFO(method);
    const double scale = r[1].v_max;  // velocities in alpha / L, v_max about 20
    CHECK(max_difference(r[0].u_centerline, r[1].u_centerline) < 1e-7 * scale);
    CHECK(max_difference(r[0].v_centerline, r[1].v_centerline) < 1e-7 * scale);
    CHECK(std::abs(r[0].nu_hot - r[1].nu_hot) < 1e-7);
    // From the conducting fluid at rest: about ten damped steps (line search), then quadratic.
    CHECK(r[0].steps <= 30);
    check_quadratic_tail(r[0].summary, 1e-9, 30);
  }
}

TEST_CASE("steady Newton: a solve that cannot converge fails naming its stage",
          "[problems][newton][quick]") {
  CavityParams p;
  p.re = 1000.0;
  p.n = 17;
  p.newton_coarsest = 0;
  p.continuation_start = 1000.0;  // from rest straight at Re 1000, one Newton step allowed
  p.newton.max_iterations = 1;
  p.newton.max_solves = 3;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / "steady_newton_fails";
  fs::remove_all(p.out);
  REQUIRE_THROWS_WITH(run_cavity(p),
                      Catch::Contains("cavity newton 17^2: Newton did not reach the target 1000"));
  std::ifstream in(p.out / "summary.json");
  REQUIRE(in.good());
  const Json s = Json::parse(in);
  CHECK(s["status"] == "failed");
  CHECK(!fs::exists(p.out / "cavity.pvd"));  // no frame of a state that is not a solution
  CHECK(!fs::exists(p.out / "centerline_u.csv"));
}
