// Lid-driven cavity at Re = 100 on coarse grids against Ghia et al. (1982), Table I-II
// (tests/data/ghia1982_re100.csv, copied from the shared reference folder): RBF-FD with the
// direct D.P.G projection and the lid corners' Stokes singularity subtracted reaches a steady,
// divergence-free state whose centreline deviation from Ghia's falls with n (measured
// 0.013/0.011 at 17^2, 0.0039/0.0082 at 33^2); without the subtraction the corners hold it to
// first order (0.088/0.089 at 17^2, 0.041/0.034 at 33^2, 0.020/0.014 at 65^2). GSPH-W3 is
// within 0.01 of Ghia at 33^2 (measured 0.0028/0.0067).
#include <catch2/catch.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "problems/cases/cavity.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {

CavityResult cavity100(int n, const std::string& method, bool subtract = true,
                       KernelType kernel = KernelType::W3, Grading grading = Grading::Uniform,
                       SteadySolver solver = SteadySolver::Newton) {
  CavityParams p;
  p.solver = solver;
  p.subtract_corner_singularity = subtract;
  p.method.gsph.kernel = kernel;
  p.grading = grading;
  p.re = 100.0;
  p.method.method = method;
  p.n = n;
  p.write_vtk = false;
  p.reference_dir = MESHFREE_TEST_DATA;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) /
          ("cavity100_" + method + std::to_string(n) + (subtract ? "" : "_plain") +
           Kernel(kernel).name() + grading_name(grading) +
           (solver == SteadySolver::March ? "_march" : ""));
  fs::remove_all(p.out);
  return run_cavity(p);
}

}  // namespace

TEST_CASE("cavity Re = 100 approaches Ghia's centrelines", "[problems][cavity][quick]") {
  const CavityResult coarse = cavity100(17, "rbf-fd"), fine = cavity100(33, "rbf-fd");
  REQUIRE(coarse.steady);
  REQUIRE(fine.steady);
  REQUIRE(fine.deviations.size() == 1);
  CHECK(fine.summary["metrics"]["max_divergence"].get<double>() < 1e-8);
  INFO("deviation u " << coarse.deviations[0].max_u << " -> " << fine.deviations[0].max_u << ", v "
                      << coarse.deviations[0].max_v << " -> " << fine.deviations[0].max_v);
  CHECK(fine.deviations[0].max_u < 0.006);
  CHECK(fine.deviations[0].max_v < 0.012);
  CHECK(fine.deviations[0].max_u < coarse.deviations[0].max_u);
  CHECK(fine.deviations[0].max_v < coarse.deviations[0].max_v);
  // Primary-vortex centreline minimum: Ghia -0.2109 at y = 0.4531.
  CHECK(fine.u_min == Approx(-0.2109).margin(0.005));
  CHECK(fine.y_u_min == Approx(0.4531).margin(0.02));
}

TEST_CASE("cavity: subtracting the corner singularity removes the first-order corner error",
          "[problems][cavity][quick]") {
  const CavityResult plain = cavity100(17, "rbf-fd", false),
                     subtracted = cavity100(17, "rbf-fd", true);
  REQUIRE(plain.steady);
  REQUIRE(subtracted.steady);
  INFO("plain " << plain.deviations[0].max_u << "/" << plain.deviations[0].max_v << ", subtracted "
                << subtracted.deviations[0].max_u << "/" << subtracted.deviations[0].max_v);
  CHECK(subtracted.deviations[0].max_u < 0.25 * plain.deviations[0].max_u);
  CHECK(subtracted.deviations[0].max_v < 0.25 * plain.deviations[0].max_v);
  CHECK(subtracted.deviations[0].max_u < 0.02);
  // The written profile is the physical velocity: the lid value at y = 1, rest at y = 0.
  CHECK(subtracted.summary["metrics"]["max_divergence"].get<double>() < 1e-8);
}

TEST_CASE("cavity Re = 100 with GSPH-W3 within 0.01 of Ghia at 33^2", "[problems][cavity][quick]") {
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

TEST_CASE("cavity Re = 100 with GSPH-W4 at its default kappa within 0.01 of Ghia at 33^2",
          "[problems][cavity][quick]") {
  // The driver overrides no kappa: W4 runs at its 2D default 1.08 (at 1.25 it diverged).
  const CavityResult r = cavity100(33, "gsph", true, KernelType::W4);
  REQUIRE(r.steady);
  CHECK(r.summary["parameters"]["method"]["kappa"].get<double>() ==
        Approx(default_kappa(KernelType::W4, 2)));
  CHECK(r.deviations[0].max_u < 0.01);  // measured 0.0049 / 0.0079
  CHECK(r.deviations[0].max_v < 0.01);
}

TEST_CASE("graded cavity: GSPH-W4 and W5 march the Chebyshev grid at their default kappa",
          "[problems][cavity]") {
  // W4 at its former 2D default 1.16 diverged here at step 6 beside the (0, 0) corner, at any dt:
  // its pressure matrix was near-singular (tests/core/operators/test_stability.cpp). Measured
  // at 1.08: 0.0044 / 0.0080 from Ghia; W5 (0.9) 0.0034 / 0.0073.
  for (KernelType k : {KernelType::W4, KernelType::W5}) {
    INFO(Kernel(k).name());
    const CavityResult r = cavity100(33, "gsph", true, k, Grading::Chebyshev, SteadySolver::March);
    REQUIRE(r.steady);
    CHECK(r.summary["parameters"]["method"]["kappa"].get<double>() == Approx(default_kappa(k, 2)));
    CHECK(r.deviations[0].max_u < 0.01);
    CHECK(r.deviations[0].max_v < 0.01);
  }
}

TEST_CASE("graded cavity: RBF-FD on the Chebyshev grid settles near Ghia's Re = 100 centrelines",
          "[problems][cavity]") {
  // Measured 0.0053 / 0.0125 at 33^2 (uniform 33^2: 0.0039 / 0.0082).
  const CavityResult r = cavity100(33, "rbf-fd", true, KernelType::W3, Grading::Chebyshev);
  REQUIRE(r.steady);
  CHECK(r.deviations[0].max_u < 0.01);
  CHECK(r.deviations[0].max_v < 0.02);
  CHECK(r.u_min == Approx(-0.2109).margin(0.01));
}

TEST_CASE("graded cavity: GSPH-W3 runs on the Chebyshev grid with the axis-stretched kernel",
          "[problems][cavity]") {
  // Measured at 33^2, Re 100: 0.0038 / 0.0073 from Ghia (uniform 33^2: 0.0028 / 0.0067). With the
  // isotropic kernel the same run diverges beside the (0, 0) corner in under 100 steps (its
  // Laplacian has eigenvalues with positive real part there,
  // tests/core/operators/test_stability.cpp).
  const CavityResult r = cavity100(33, "gsph", true, KernelType::W3, Grading::Chebyshev);
  REQUIRE(r.steady);
  CHECK(r.summary["parameters"]["method"]["kernel_shape"].get<std::string>() == "axes");
  CHECK(r.deviations[0].max_u < 0.01);
  CHECK(r.deviations[0].max_v < 0.01);
  CHECK(r.u_min == Approx(-0.2109).margin(0.01));
  CHECK(r.v_min == Approx(-0.2453).margin(0.01));
  CavityParams p;
  p.re = 100.0;
  p.n = 33;
  p.grading = Grading::Chebyshev;
  p.method.method = "gsph";
  p.method.gsph.kernel = KernelType::W3;
  p.method.gsph.shape = KernelShape::Isotropic;
  p.solver =
      SteadySolver::March;  // the explicit march's instability (Newton finds the steady state)
  p.write_vtk = false;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / "cavity100_gsph_isotropic_graded";
  fs::remove_all(p.out);
  CHECK_THROWS_AS(run_cavity(p), RunError);
}

namespace {

std::vector<double> profile_column(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<double> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || !(std::isdigit(line[0]) || line[0] == '-')) continue;
    out.push_back(std::stod(line.substr(line.find(',') + 1)));
  }
  return out;
}

// A steady RBF-FD cavity marched into the scratch folder `name`, with `tweak` applied to the
// parameters.
CavityResult steady_rbf_fd_cavity(double re, int n, const std::string& name,
                                  const std::function<void(CavityParams&)>& tweak) {
  CavityParams p;
  p.solver = SteadySolver::March;
  p.re = re;
  p.n = n;
  p.method.method = "rbf-fd";
  p.write_vtk = false;
  p.out = fs::path(MESHFREE_TEST_SCRATCH) / name;
  tweak(p);
  fs::remove_all(p.out);
  CavityResult r = run_cavity(p);
  REQUIRE(r.steady);
  return r;
}

}  // namespace

TEST_CASE("cavity: the paper's iteration and the direct solve reach the same steady state",
          "[problems][cavity]") {
  // RBF-FD on 11^2 at Re = 100 (measured: both steady after 579 steps, centrelines 4e-8 apart;
  // 17^2: 3e-7). GSPH's iteration stalls instead (max|div v| ~4e-5 beside the pinned corner at
  // 17^2).
  CavityResult r[2];
  for (int k = 0; k < 2; ++k)
    r[k] = steady_rbf_fd_cavity(
        100.0, 11, k == 0 ? "cavity_direct" : "cavity_iterate", [k](CavityParams& p) {
          p.flow.pressure = k == 0 ? PressureMode::Direct : PressureMode::Iterate;
          p.reference_dir = MESHFREE_TEST_DATA;
        });
  CHECK(r[1].summary["metrics"]["pressure_iterations"].get<long>() > 1000);
  CHECK(r[1].summary["metrics"]["max_divergence"].get<double>() < 1e-8);
  for (const char* f : {"centerline_u.csv", "centerline_v.csv"}) {
    const std::vector<double> a = profile_column(fs::path(MESHFREE_TEST_SCRATCH) / "cavity_direct" /
                                                 f),
                              b = profile_column(fs::path(MESHFREE_TEST_SCRATCH) /
                                                 "cavity_iterate" / f);
    REQUIRE(a.size() == 11);
    REQUIRE(b.size() == a.size());
    double diff = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      diff = std::max(diff, std::abs(a[i] - b[i]));
      scale = std::max(scale, std::abs(a[i]));
    }
    INFO(f << ": max difference " << diff);
    CHECK(diff < 1e-6);
    CHECK(scale > 0.1);  // a real flow, not two zero profiles
  }
}

TEST_CASE("cavity: steady-state extrapolation reaches the same steady state in fewer steps",
          "[problems][cavity]") {
  // RBF-FD at Re = 400 on 17^2 (measured: 2255 steps plain, 1341 with one RRE jump at t = 24;
  // centreline extrema 2e-5 apart, within what the steady tolerance 1e-5 leaves undecided).
  // (Re = 1000 diverges on 17^2.)
  CavityResult r[2];
  for (int k = 0; k < 2; ++k)
    r[k] = steady_rbf_fd_cavity(
        400.0, 17, k == 0 ? "cavity400_plain" : "cavity400_extrapolated",
        [k](CavityParams& p) { p.extrapolation.interval = k == 0 ? 0.0 : 3.0; });
  CHECK(r[0].summary["metrics"]["extrapolations"].get<int>() == 0);
  CHECK(r[1].summary["metrics"]["extrapolations"].get<int>() >= 1);
  CHECK(r[1].steps < 0.7 * r[0].steps);
  CHECK(std::abs(r[1].u_min - r[0].u_min) < 2e-4);
  CHECK(std::abs(r[1].v_max - r[0].v_max) < 2e-4);
  CHECK(std::abs(r[1].v_min - r[0].v_min) < 2e-4);
}

TEST_CASE("cavity: the local step limit reaches the lid-speed limit's steady state in fewer steps",
          "[problems][cavity]") {
  // RBF-FD at Re = 400 on 17^2 without extrapolation (measured: 2255 steps with one dt from the
  // lid speed, 994 with dt re-chosen each step, 0.0201 -> 0.025-0.047; extrema 1e-7 apart).
  CavityResult r[2];
  for (int k = 0; k < 2; ++k)
    r[k] = steady_rbf_fd_cavity(400.0, 17, k == 0 ? "cavity400_lid_dt" : "cavity400_local_dt",
                                [k](CavityParams& p) {
                                  p.extrapolation.interval = 0.0;
                                  p.step_limit = k == 1 ? StepLimit::Local : StepLimit::Bound;
                                });
  const auto& par = r[1].summary["parameters"];
  CHECK(par["dt_min"].get<double>() >= r[0].summary["parameters"]["dt"].get<double>());
  CHECK(par["dt_max"].get<double>() > 1.3 * par["dt_min"].get<double>());
  CHECK(r[1].steps < 0.8 * r[0].steps);
  CHECK(std::abs(r[1].u_min - r[0].u_min) < 2e-4);
  CHECK(std::abs(r[1].v_max - r[0].v_max) < 2e-4);
  CHECK(std::abs(r[1].v_min - r[0].v_min) < 2e-4);
}

TEST_CASE("the cavity march writes each frame once", "[problems][cavity][quick]") {
  CavityParams p;
  p.re = 100;
  p.n = 17;
  p.solver = SteadySolver::March;
  p.max_time = 2.0;
  p.vtk_interval = 1.0;
  p.out = std::filesystem::path(MESHFREE_TEST_SCRATCH) / "cavity_frames";
  std::filesystem::remove_all(p.out);
  run_cavity(p);
  std::ifstream pvd(p.out / "cavity.pvd");
  std::stringstream text;
  text << pvd.rdbuf();
  const std::string s = text.str();
  std::vector<std::string> times;
  for (std::size_t at = s.find("timestep=\""); at != std::string::npos;
       at = s.find("timestep=\"", at + 1))
    times.push_back(s.substr(at + 10, s.find('"', at + 10) - at - 10));
  INFO(s);
  REQUIRE(times.size() >= 3);  // t = 0, the frame after t = 1, the end
  for (std::size_t k = 1; k < times.size(); ++k)
    CHECK(std::stod(times[k]) > std::stod(times[k - 1]));
}
