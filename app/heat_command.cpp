// meshfree heat: paper eq 6 and Figure 2. Sample runs:
//   meshfree heat                                   (GSPH-W4, n = 41, t = 0.01, 0.05, 0.08)
//   meshfree heat --method rbf --n 21 --times 0.08 --out runs/heat-rbf21
#include "app/case_command.hpp"
#include "problems/heat_conduction.hpp"

namespace meshfree::cli {

Runner add_heat(CLI::App& app) {
  return add_case<HeatParams, true>(
      app, "heat",
      "2D heat conduction, T = 1 on three sides, dT/dy = 0 on y = 1, T0 = -1 (paper Figure 2). "
      "Writes heat.pvd (T, T_exact, T_error), profiles.csv (x = 0.5 and y = 0.5), errors.csv "
      "and summary.json.",
      [](CLI::App& sub, HeatParams& p) {
        sub.add_option("--n", p.n, "Nodes per side")->capture_default_str();
        sub.add_flag("!--no-vtk", p.write_vtk, "Do not write the VTK series");
      },
      [](const HeatParams& p) { run_heat(p); });
}

}  // namespace meshfree::cli
