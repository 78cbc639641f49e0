// meshfree heat: paper eq 6 and Figure 2. Sample runs:
//   meshfree heat                                   (GSPH-W4, n = 41, t = 0.01, 0.05, 0.08)
//   meshfree heat --method rbf --n 21 --times 0.08 --out runs/heat-rbf21
//   meshfree heat --method rbf-fd --layout scattered --grading chebyshev   (spacing-function nodes)
#include <map>

#include "app/case_command.hpp"
#include "app/choice_option.hpp"
#include "app/grading_option.hpp"
#include "problems/cases/heat_conduction.hpp"

namespace meshfree::cli {

Runner add_heat(CLI::App& app) {
  return add_case<HeatParams, true>(
      app, "heat",
      "2D heat conduction, T = 1 on three sides, dT/dy = 0 on y = 1, T0 = -1 (paper Figure 2). "
      "Writes heat.pvd (T, T_exact, T_error), profiles.csv (x = 0.5 and y = 0.5), errors.csv "
      "and summary.json. Runs on P processes under mpirun -np P (every scheme and checkpoints; "
      "the VTK frames are then one piece per process with a heat_NNNN.pvtu each).",
      [](CLI::App& sub, HeatParams& p) {
        sub.add_option("--n", p.n, "Nodes per side (scattered: as dense as the n x n grid)")
            ->capture_default_str();
        const std::map<std::string, NodeLayout> layouts{{"grid", NodeLayout::Grid},
                                                        {"scattered", NodeLayout::Scattered}};
        add_choice_option(sub, "--layout", p.layout, layouts,
                          "Nodes: grid (tensor grid) | scattered (spacing-function layout with "
                          "the grid's local spacing, profiles by RBF interpolation)");
        add_grading_option(sub, p.grading);
        sub.add_flag("!--no-vtk", p.write_vtk, "Do not write the VTK series");
      },
      [](const HeatParams& p) { run_heat(p); });
}

}  // namespace meshfree::cli
