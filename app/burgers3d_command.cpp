// meshfree burgers3d: paper eq 7 and Figures 3-4. Sample runs:
//   meshfree burgers3d                               (GSPH-W4, 41^3 nodes, nu = 0.05)
//   meshfree burgers3d --method rbf --nu 0.25 --n 21 --out runs/b3d-rbf
#include <memory>

#include "app/commands.hpp"
#include "app/method_options.hpp"
#include "app/time_options.hpp"
#include "problems/burgers3d.hpp"

namespace meshfree::cli {

Runner add_burgers3d(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "burgers3d",
      "3D Burgers equation on the unit cube against its exact travelling-front solution (paper "
      "Figures 3-4). Writes burgers3d.pvd (velocity, velocity_exact), l1_error.csv, "
      "diagonal_profiles.csv and summary.json.");
  struct State {
    Burgers3dParams params;
    MethodOptions method;
    TimeOptions time;
    int threads = 0;
  };
  auto st = std::make_shared<State>();
  sub->add_option("--n", st->params.n, "Nodes per side")->capture_default_str();
  sub->add_option("--nu", st->params.nu, "Viscosity (paper: 0.25 and 0.05)")->capture_default_str();
  sub->add_option("--sample-interval", st->params.sample_interval,
                  "Time between rows of l1_error.csv")
      ->capture_default_str();
  sub->add_flag("!--no-vtk", st->params.write_vtk, "Do not write the VTK series");
  st->method.add_to(*sub, true);
  st->time.add_to(*sub, st->params.time);
  add_common_options(*sub, st->params.out, st->threads);
  return [sub, st]() {
    if (!sub->parsed()) return;
    apply_threads(st->threads);
    st->params.method = st->method.resolve();
    st->time.resolve(st->params.time);
    run_burgers3d(st->params);
  };
}

}  // namespace meshfree::cli
