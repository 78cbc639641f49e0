// meshfree cavity: paper Figures 6-7. Sample runs:
//   meshfree cavity --re 1000 --n 129                    (GSPH-W3, Newton)
//   meshfree cavity --re 1000 --n 129 --solver march     (GSPH-W3, marched, direct pressure solve)
//   meshfree cavity --re 1000 --n 129 --grading chebyshev --method rbf --rbf-support 4   (paper
//   Figure 9) meshfree cavity --re 1000 --n 129 --grading chebyshev              (the same with
//   GSPH-W3) meshfree cavity --re 100 --n 33 --method rbf-fd --out runs/cavity100 mpirun -np 2
//   meshfree cavity --re 1000 --n 129 --threads 1   (Newton on 2 processes)
#include "app/case_command.hpp"
#include "app/choice_option.hpp"
#include "app/flow_options.hpp"
#include "app/grading_option.hpp"
#include "app/newton_options.hpp"
#include "problems/cases/cavity.hpp"

namespace meshfree::cli {

Runner add_cavity(CLI::App& app) {
  return add_case<CavityParams, false>(
      app, "cavity",
      "Lid-driven cavity at steady state (paper Figures 6-7), by Newton on the steady equations "
      "(default) or by marching in time. Writes cavity.pvd (u, v, p, "
      "vorticity), centerline_u.csv, centerline_v.csv and summary.json with the deviation from "
      "Ghia et al. (Re 100, 1000) and Erturk et al. (Re 1000). The lid corners' Stokes singularity "
      "is subtracted by default and the MQ-RBF support defaults to 2 dx. Runs on P processes under "
      "mpirun -np P: "
      "Newton as one distributed system, or the march (checkpoints "
      "restart on any process count); the VTK frames are then one piece per process with a "
      ".pvtu each.",
      [](CLI::App& sub, CavityParams& p) {
        sub.add_option("--re", p.re, "Reynolds number U L / nu")->capture_default_str();
        sub.add_option("--n", p.n, "Nodes per side")->capture_default_str();
        add_grading_option(sub, p.grading);
        sub.add_option("--lid-velocity", p.lid_velocity,
                       "Lid speed U (+1: the tables' +x; the paper's lid is -1)")
            ->capture_default_str();
        add_flow_options(sub, p.flow, p.safety, p.steady_tol,
                         "Steady when max|dv/dt| L/U^2 is below this", "direct",
                         "direct (sparse LU of D.P.G) | iterate (the paper's)");
        add_choice_option(
            sub, "--corner-singularity", p.subtract_corner_singularity,
            std::map<std::string, bool>{{"subtract", true}, {"none", false}},
            "subtract (the lid corners' Stokes solution, Botella & Peyret 1998) | none");
        add_newton_options(sub, p.solver, p.newton, p.newton_coarsest, p.continuation_start, "Re");
        add_step_limit_option(sub, p.step_limit, "lid",
                              "one dt, the lid speed in both directions at every node");
        sub.add_option("--max-time", p.max_time, "Stop after this time (units of L/U)")
            ->capture_default_str();
        sub.add_option("--extrapolation-interval", p.extrapolation.interval,
                       "Steady-state extrapolation (RRE) from snapshots this far apart (units of "
                       "L/U); 0 = off")
            ->capture_default_str();
        sub.add_option(
               "--extrapolation-window", p.extrapolation.window,
               "Snapshot differences combined per extrapolation (removes window - 1 slow modes)")
            ->capture_default_str();
        sub.add_option("--vtk-interval", p.vtk_interval, "Time between VTK frames (units of L/U)")
            ->capture_default_str();
        sub.add_option("--reference-dir", p.reference_dir,
                       "Directory of the reference tables (default: the project's)");
        sub.add_flag("!--no-vtk", p.write_vtk, "Do not write the VTK series");
      },
      [](const CavityParams& p) { run_cavity(p); });
}

}  // namespace meshfree::cli
