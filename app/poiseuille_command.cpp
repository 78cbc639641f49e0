// meshfree poiseuille: paper Figure 5. Sample runs:
//   meshfree poiseuille --re 0.0125                     (GSPH-W4, 51 x 51 nodes)
//   meshfree poiseuille --re 100 --method rbf --pressure iterate
#include "app/case_command.hpp"
#include "app/flow_options.hpp"
#include "problems/cases/poiseuille.hpp"

namespace meshfree::cli {

Runner add_poiseuille(CLI::App& app) {
  // Default: the paper's iteration. The direct D.P.G solve is near-singular on the periodic
  // channel (x-checkerboard pressure modes; re-projecting a projected field gave |phi| = 5 at
  // 21^2 with GSPH instead of ~0) and its run diverges; on walled domains it is exact.
  return add_case<PoiseuilleParams, false>(
      app, "poiseuille",
      "2D Poiseuille start-up flow between walls, periodic in x (paper Figure 5), to twice the "
      "steady-state time. Writes poiseuille.pvd (u, u_exact, p), profiles.csv and summary.json. "
      "Runs on P processes under mpirun -np P (checkpoints restart on any process count; the VTK "
      "frames are then one piece per process with a .pvtu each).",
      [](CLI::App& sub, PoiseuilleParams& p) {
        sub.add_option("--re", p.re, "Reynolds number u_max L / nu (paper: 0.0125, 5, 10, 100)")
            ->capture_default_str();
        sub.add_option("--n", p.n,
                       "Nodes across the channel, walls included (the periodic columns: as many, "
                       "at least 12)")
            ->capture_default_str();
        add_flow_options(sub, p.flow, p.safety, p.steady_tol,
                         "Steady when max|du/dt| L^2/(nu u_max) is below this", "iterate",
                         "iterate (the paper's, default here) | direct (sparse LU of D.P.G; "
                         "near-singular on this periodic channel)");
        sub.add_option("--dt", p.dt,
                       "Time step; 0 = from the stability limit and --safety (IMEX: the advective "
                       "limit, which "
                       "this flow hardly has: the output spacing then bounds the step)")
            ->capture_default_str();
        sub.add_option("--outputs", p.outputs, "Outputs per viscous time L^2/nu")
            ->capture_default_str();
        sub.add_flag("!--no-vtk", p.write_vtk, "Do not write the VTK series");
      },
      [](const PoiseuilleParams& p) { run_poiseuille(p); });
}

}  // namespace meshfree::cli
