// Heat conduction (SPEC §6.2) end to end at n = 21 and 41 against the series solution, for
// GSPH, the paper's MQ-RBF and RBF-FD; and the series solution itself against the PDE and its
// boundary conditions.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "problems/cases/heat_conduction.hpp"
#include "problems/common/error_norms.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

TEST_CASE("heat series solution satisfies the PDE and the boundary conditions",
          "[problems][heat][quick]") {
  const double t = 0.03, e = 1e-4;
  for (double x : {0.13, 0.5, 0.77})
    for (double y : {0.21, 0.5, 0.9}) {
      const double T = HeatExact::temperature(x, y, t);
      const double Tt =
          (HeatExact::temperature(x, y, t + e) - HeatExact::temperature(x, y, t - e)) / (2 * e);
      const double lap =
          (HeatExact::temperature(x + e, y, t) + HeatExact::temperature(x - e, y, t) +
           HeatExact::temperature(x, y + e, t) + HeatExact::temperature(x, y - e, t) - 4 * T) /
          (e * e);
      CHECK(Tt == Approx(lap).epsilon(1e-4));
    }
  for (double s : {0.1, 0.4, 0.8}) {
    CHECK(HeatExact::temperature(0.0, s, t) == Approx(1.0).margin(1e-14));
    CHECK(HeatExact::temperature(1.0, s, t) == Approx(1.0).margin(1e-12));
    CHECK(HeatExact::temperature(s, 0.0, t) == Approx(1.0).margin(1e-14));
    const double dTdy =
        (HeatExact::temperature(s, 1.0 + e, t) - HeatExact::temperature(s, 1.0 - e, t)) / (2 * e);
    CHECK(std::abs(dTdy) < 1e-8);
  }
  // The series at t -> 0+ reproduces the initial state (-1) inside.
  CHECK(HeatExact::temperature(0.5, 0.5, 1e-5) == Approx(-1.0).margin(1e-9));
}

TEST_CASE("heat conduction errors at t = 0.08 fall with n", "[problems][heat]") {
  struct Case {
    const char* method;
    double bound41;  // max error allowed at n = 41, t = 0.08
  };
  // Bounds: GSPH and RBF-FD are second order in space (exact Laplacian for quadratics) and the
  // error at n = 41 measured 7.7e-4 and 9.7e-4; the paper's MQ-RBF Laplacian saturates at an
  // O(0.3) error (SPEC §4), which leaves 5.6e-2 at n = 21 and 6.1e-2 at n = 41.
  const Case cases[] = {{"gsph", 1.5e-3}, {"rbf-fd", 2e-3}, {"rbf", 0.1}};
  for (const auto& c : cases) {
    std::vector<double> h, err;
    for (int n : {21, 41}) {
      HeatParams p;
      p.n = n;
      p.method.method = c.method;
      p.time.output_times = {0.08};
      p.write_vtk = n == 21;
      p.out =
          fs::path(MESHFREE_TEST_SCRATCH) / ("heat_" + std::string(c.method) + std::to_string(n));
      fs::remove_all(p.out);
      const HeatResult r = run_heat(p);
      REQUIRE(r.errors.size() == 2);  // t = 0 and t = 0.08
      REQUIRE(r.errors.back().t == 0.08);
      h.push_back(1.0 / (n - 1));
      err.push_back(r.errors.back().max_all);
      CHECK(fs::exists(p.out / "profiles.csv"));
      CHECK(fs::exists(p.out / "summary.json"));
    }
    INFO(c.method << " errors " << err[0] << " " << err[1] << " order " << observed_order(h, err));
    CHECK(err[1] < c.bound41);
    if (std::string(c.method) != "rbf") CHECK(observed_order(h, err) > 1.8);
  }
}

TEST_CASE("heat conduction with GSPH's quartic Laplacian converges at order 3",
          "[problems][heat][gsph-quartic][quick]") {
  // (--gsph-laplacian quartic): fourth order at the interior's symmetric stencils, the
  // positive row beside the walls. Measured, W3, max error at t = 0.08 for n = 21, 41, 81:
  // quartic 8.5e-4, 1.08e-4, 1.35e-5 (order 3.0); the default (Taylor) 1.96e-3, 4.9e-4, 1.24e-4
  // (order 2.0); RBF-FD 3.9e-3, 9.7e-4, 2.4e-4.
  std::vector<double> h, quartic, taylor;
  for (int n : {21, 41}) {
    for (GsphLaplacian lap : {GsphLaplacian::Quartic, GsphLaplacian::Auto}) {
      HeatParams p;
      p.n = n;
      p.method.method = "gsph";
      p.method.gsph.kernel = KernelType::W3;
      p.method.gsph.laplacian = lap;
      p.time.output_times = {0.08};
      p.write_vtk = false;
      p.out = fs::path(MESHFREE_TEST_SCRATCH) /
              ("heat_gsph_" + gsph_laplacian_name(lap) + std::to_string(n));
      fs::remove_all(p.out);
      const HeatResult r = run_heat(p);
      REQUIRE(r.errors.back().t == 0.08);
      (lap == GsphLaplacian::Quartic ? quartic : taylor).push_back(r.errors.back().max_all);
    }
    h.push_back(1.0 / (n - 1));
  }
  INFO("quartic " << quartic[0] << " " << quartic[1] << " (order " << observed_order(h, quartic)
                  << "); taylor " << taylor[0] << " " << taylor[1]);
  CHECK(observed_order(h, quartic) > 2.7);
  CHECK(quartic[1] < 0.3 * taylor[1]);
}

namespace {

// heat on the scattered spacing-function layout at the n x n grid's density, to t = 0.08.
HeatResult scattered_heat(int n, const MethodParams& method, const std::string& name) {
  HeatParams p;
  p.n = n;
  p.layout = NodeLayout::Scattered;
  p.method = method;
  p.time.output_times = {0.08};
  p.write_vtk = false;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / ("heat_scattered_" + name + std::to_string(n));
  fs::remove_all(p.out);
  HeatResult r = run_heat(p);
  REQUIRE(r.errors.back().t == 0.08);
  CHECK(fs::exists(p.out / "profiles.csv"));
  return r;
}

}  // namespace

TEST_CASE("heat conduction on scattered spacing-function nodes with RBF-FD",
          "[problems][heat][quick]") {
  // Measured at n = 41 density, t = 0.08: scattered 1524 nodes 5.8e-4 (the 41^2 grid: 9.7e-4);
  // with the eq-12 density 1709 nodes 3.8e-4. At n = 21 density: asserted below.
  MethodParams m;
  m.method = "rbf-fd";
  std::vector<double> err;
  for (int n : {21, 41}) {
    const HeatResult r = scattered_heat(n, m, "rbf-fd");
    CHECK(r.summary["parameters"]["layout"].get<std::string>() == "scattered");
    err.push_back(r.errors.back().max_all);
  }
  INFO("max error " << err[0] << " -> " << err[1]);
  CHECK(err[1] < 1e-3);
  CHECK(err[0] / err[1] > 2.0);  // measured 2.65 (the corners' initial jump holds it below 4)
}

TEST_CASE("heat conduction on scattered nodes with GSPH (the positive Laplacian)",
          "[problems][heat][gsph-scattered]") {
  // Measured at t = 0.08, max error at n = 21 / 31 / 41 density: W3 2.04e-3 / 5.50e-4 / 3.24e-4,
  // W4 (kappa 1.08) 1.78e-3 / 6.64e-4 / 2.97e-4, W5 (kappa 0.9) 1.39e-3 / 5.99e-4 / 3.38e-4;
  // RBF-FD 1.54e-3 / - / 5.81e-4. (W4 at kappa 1.16 had 1.50e-3 at n = 31, at one Neumann node,
  // (0.9, 1); at 1.25 7.8e-4 / 4.7e-4 at n = 31 / 41, where the 2D front failed.)
  // With the paper's Taylor Laplacian the operator had eigenvalues in the right half plane and
  // the run stopped; with the kernel-derivative test functions at the boundary nodes W4 stopped
  // at step 1 at n = 31 (a Neumann row with a negative self weight) and had 4.15e-3 / 1.60e-3.
  for (const char* kernel : {"W3", "W4", "W5"}) {
    MethodParams m;
    m.gsph.kernel = Kernel::from_name(kernel).type();
    std::vector<double> err;
    for (int n : {21, 31, 41})
      err.push_back(scattered_heat(n, m, std::string("gsph-") + kernel).errors.back().max_all);
    INFO(kernel << ": max error " << err[0] << " -> " << err[1] << " -> " << err[2]);
    CHECK(err[2] < 6e-4);
    CHECK(err[1] < 1e-3);
    CHECK(err[0] / err[2] > 3.0);
  }
}
