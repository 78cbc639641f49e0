// IMEX time stepping in the cases (core/time/imex_integrator): heat, 3D Burgers and the Poiseuille
// start-up flow against their exact solutions, each at a step at least 10 times the explicit
// run's, with an error within 10 % of the explicit run's (diffusion implicit, so the step is no
// longer set by nu lap).
#include <catch2/catch.hpp>
#include <filesystem>

#include "problems/cases/burgers3d.hpp"
#include "problems/cases/heat_conduction.hpp"
#include "problems/cases/poiseuille.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {
double summary_dt(const Json& s) { return s["parameters"]["time"]["dt"].get<double>(); }
}  // namespace

TEST_CASE("IMEX heat: the explicit run's error at 20 times its step",
          "[problems][heat][imex][quick]") {
  auto run = [](TimeScheme scheme, double dt) {
    HeatParams p;
    p.n = 21;
    p.method.method = "rbf-fd";
    p.time.scheme = scheme;
    p.time.dt = dt;
    p.write_vtk = false;
    p.out = fs::path(MESHFREE_TEST_SCRATCH) / ("heat_imex_" + time_scheme_name(scheme));
    fs::remove_all(p.out);
    return run_heat(p);
  };
  const HeatResult ex = run(TimeScheme::SspRk3, 0.0);
  const double dt = 20.0 * summary_dt(ex.summary);
  const HeatResult im = run(TimeScheme::ImexArs443, dt);
  REQUIRE(ex.errors.size() == im.errors.size());
  for (std::size_t k = 1; k < ex.errors.size(); ++k) {
    INFO("t = " << ex.errors[k].t << ": explicit " << ex.errors[k].max_all << ", IMEX "
                << im.errors[k].max_all << " at dt " << dt);
    CHECK(std::abs(im.errors[k].max_all - ex.errors[k].max_all) < 0.1 * ex.errors[k].max_all);
    CHECK(std::abs(im.errors[k].rms_all - ex.errors[k].rms_all) < 0.1 * ex.errors[k].rms_all);
  }
  CHECK(im.summary["metrics"]["steps"].get<long>() * 15 <
        ex.summary["metrics"]["steps"].get<long>());
  CHECK(im.summary["metrics"]["stepper"]["linear_solves"].get<long>() > 0);
}

TEST_CASE("IMEX 3D Burgers: the explicit run's L1 error at 10 times its step",
          "[problems][burgers3d][imex]") {
  auto run = [](TimeScheme scheme, double dt) {
    Burgers3dParams p;
    p.n = 13;
    p.nu = 0.25;
    p.method.method = "rbf-fd";
    p.time.scheme = scheme;
    p.time.dt = dt;
    p.time.output_times = {0.25, 0.5};
    p.write_vtk = false;
    p.out = fs::path(MESHFREE_TEST_SCRATCH) / ("burgers3d_imex_" + time_scheme_name(scheme));
    fs::remove_all(p.out);
    return run_burgers3d(p);
  };
  // The default IMEX step here (the advective limit) is 15 times the explicit one; its time
  // error then adds 11 % to the L1 error at n = 13 (measured), so the test takes 10 times.
  const Burgers3dResult ex = run(TimeScheme::SspRk3, 0.0),
                        im = run(TimeScheme::ImexArs443, 10.0 * summary_dt(ex.summary));
  const double ratio = summary_dt(im.summary) / summary_dt(ex.summary);
  INFO("step ratio " << ratio << "; L1 explicit " << ex.l1_out.back().u << ", IMEX "
                     << im.l1_out.back().u);
  CHECK(ratio >= 10.0);
  REQUIRE(ex.l1_out.size() == im.l1_out.size());
  for (std::size_t k = 1; k < ex.l1_out.size(); ++k)
    CHECK(std::abs(im.l1_out[k].u - ex.l1_out[k].u) < 0.1 * ex.l1_out[k].u);
  CHECK(im.summary["metrics"]["stepper"]["stage_solver"].get<std::string>().rfind(
            "gmres+ilu (on the matrix sparsified", 0) == 0);
}

TEST_CASE("IMEX Poiseuille start-up flow: within the explicit run's error at 10 times its step",
          "[problems][poiseuille][imex][quick]") {
  auto run = [](TimeScheme scheme, double dt) {
    PoiseuilleParams p;
    p.n = 15;
    p.flow.scheme = scheme;
    p.dt = dt;
    p.write_vtk = false;
    p.out = fs::path(MESHFREE_TEST_SCRATCH) / ("poiseuille_imex_" + time_scheme_name(scheme));
    fs::remove_all(p.out);
    return run_poiseuille(p);
  };
  const PoiseuilleResult ex = run(TimeScheme::SspRk3, 0.0);
  const double dt_explicit = ex.summary["parameters"]["dt"].get<double>();
  const PoiseuilleResult im = run(TimeScheme::ImexArs443, 10.0 * dt_explicit);
  const double ratio = im.summary["parameters"]["dt"].get<double>() / dt_explicit;
  INFO("step ratio " << ratio << "; max relative error explicit " << ex.max_relative_error
                     << ", IMEX " << im.max_relative_error);
  CHECK(ratio >= 10.0);
  CHECK(im.max_relative_error < 1.1 * ex.max_relative_error + 1e-12);
  // The steady parabola, exact for GSPH: what is left is the stage solves' tolerance (rtol 1e-8;
  // measured 9e-9, against 2e-13 for the explicit run).
  CHECK(im.final_relative_error < 1e-7);
}
