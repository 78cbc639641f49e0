// meshfree heat: paper eq 6 and Figure 2. Sample runs:
//   meshfree heat                                   (GSPH-W4, n = 41, t = 0.01, 0.05, 0.08)
//   meshfree heat --method rbf --n 21 --times 0.08 --out runs/heat-rbf21
#include <memory>

#include "app/commands.hpp"
#include "app/method_options.hpp"
#include "app/time_options.hpp"
#include "problems/heat_conduction.hpp"

namespace meshfree::cli {

Runner add_heat(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "heat",
      "2D heat conduction, T = 1 on three sides, dT/dy = 0 on y = 1, T0 = -1 (paper Figure 2). "
      "Writes heat.pvd (T, T_exact, T_error), profiles.csv (x = 0.5 and y = 0.5), errors.csv "
      "and summary.json.");
  struct State {
    HeatParams params;
    MethodOptions method;
    TimeOptions time;
    int threads = 0;
  };
  auto st = std::make_shared<State>();
  sub->add_option("--n", st->params.n, "Nodes per side")->capture_default_str();
  sub->add_flag("!--no-vtk", st->params.write_vtk, "Do not write the VTK series");
  st->method.add_to(*sub, true);
  st->time.add_to(*sub, st->params.time);
  add_common_options(*sub, st->params.out, st->threads);
  return [sub, st]() {
    if (!sub->parsed()) return;
    apply_threads(st->threads);
    st->params.method = st->method.resolve();
    st->time.resolve(st->params.time);
    run_heat(st->params);
  };
}

}  // namespace meshfree::cli
