// 3D Burgers (SPEC §6.3) end to end at small sizes against the exact travelling front. GSPH and
// RBF-FD converge; the paper's MQ-RBF (q = 1.03, c = dx) does not: its L1 error grows slowly
// with n (measured at t = 0.5, nu = 0.25: 4.4e-4, 5.5e-4, 6.2e-4 at n = 9, 13, 17), the
// saturation SPEC §4 records for its Laplacian, so for it only a bound is asserted.
#include <catch2/catch.hpp>
#include <filesystem>

#include "problems/cases/burgers3d.hpp"
#include "problems/common/error_norms.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

double l1_at_end(const std::string& method, int n, double nu, double t_end) {
  Burgers3dParams p;
  p.n = n;
  p.nu = nu;
  p.method.method = method;
  p.time.output_times = {t_end};
  p.write_vtk = false;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / ("burgers3d_" + method + std::to_string(n));
  fs::remove_all(p.out);
  const Burgers3dResult r = run_burgers3d(p);
  REQUIRE(r.l1_out.size() == 2);
  // The three components see the same data and operators: equal errors (to rounding).
  CHECK(r.l1_out.back().v == Approx(r.l1_out.back().u).epsilon(1e-6));
  CHECK(r.l1_out.back().w == Approx(r.l1_out.back().u).epsilon(1e-6));
  CHECK(fs::exists(p.out / "l1_error.csv"));
  CHECK(fs::exists(p.out / "diagonal_profiles.csv"));
  CHECK(r.l1.size() > 10);  // sampled every 0.01
  return r.l1_out.back().u;
}

}  // namespace

TEST_CASE("exact Burgers front solves the equation", "[problems][burgers3d][quick]") {
  const double nu = 0.05, e = 1e-4, x = 0.3, y = 0.4, z = 0.5, t = 0.6;
  auto u = [&](double a, double b, double c, double s) {
    return Burgers3dExact::velocity(a, b, c, s, nu);
  };
  const double U = u(x, y, z, t);
  const double ut = (u(x, y, z, t + e) - u(x, y, z, t - e)) / (2 * e);
  const double ux = (u(x + e, y, z, t) - u(x - e, y, z, t)) / (2 * e);
  const double uxx = (u(x + e, y, z, t) - 2 * U + u(x - e, y, z, t)) / (e * e);
  // u = v = w and the front depends on x + y + z: u_t + 3 u u_x = 3 nu u_xx.
  CHECK(ut + 3 * U * ux == Approx(3 * nu * uxx).epsilon(1e-5));
}

TEST_CASE("Burgers 3D: GSPH and RBF-FD converge, MQ-RBF stays bounded", "[problems][burgers3d]") {
  const double nu = 0.25, t = 0.5;
  const double g9 = l1_at_end("gsph", 9, nu, t), g13 = l1_at_end("gsph", 13, nu, t);
  const double f9 = l1_at_end("rbf-fd", 9, nu, t), f13 = l1_at_end("rbf-fd", 13, nu, t);
  const double m9 = l1_at_end("rbf", 9, nu, t), m13 = l1_at_end("rbf", 13, nu, t);
  const std::vector<double> h = {1.0 / 8, 1.0 / 12};
  INFO("gsph " << g9 << " " << g13 << "; rbf-fd " << f9 << " " << f13 << "; rbf " << m9 << " "
               << m13);
  // Measured: gsph 2.9e-4 -> 1.5e-4, rbf-fd 2.3e-5 -> 4.7e-6, rbf 4.4e-4 -> 5.5e-4.
  CHECK(g13 < 2e-4);
  CHECK(observed_order(h, {g9, g13}) > 1.4);
  CHECK(f13 < 1e-5);
  CHECK(observed_order(h, {f9, f13}) > 3.0);
  CHECK(m13 < 1e-3);
}

TEST_CASE("Burgers 3D at nu = 0.05: GSPH error falls with n", "[problems][burgers3d]") {
  const double e11 = l1_at_end("gsph", 11, 0.05, 0.5), e21 = l1_at_end("gsph", 21, 0.05, 0.5);
  INFO(e11 << " " << e21);
  CHECK(e21 < 2e-3);  // measured 1.24e-3 (4.16e-3 at n = 11)
  CHECK(e21 < 0.5 * e11);
}
