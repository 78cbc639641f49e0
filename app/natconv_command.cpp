// meshfree natconv: paper Table 1. Sample runs:
//   meshfree natconv --ra 1e4                              (GSPH-W3, 65 x 65 uniform nodes, Newton)
//   meshfree natconv --ra 1e5 --solver march               (the same marched in time)
//   meshfree natconv --ra 1e6 --n 129 --grading chebyshev --method rbf-fd
#include "app/case_command.hpp"
#include "app/flow_options.hpp"
#include "app/grading_option.hpp"
#include "app/newton_options.hpp"
#include "problems/cases/natural_convection.hpp"

namespace meshfree::cli {

Runner add_natconv(CLI::App& app) {
  return add_case<NatconvParams, false>(
      app, "natconv",
      "Natural convection in a differentially heated square cavity (paper Table 1), Boussinesq, "
      "Pr 0.71, at steady state (Newton on the steady equations by default, or marched). Writes "
      "natconv.pvd (u, v, T, p), centerline_u.csv, "
      "centerline_v.csv, nusselt.csv, table1.csv (ours beside de Vahl Davis and the paper) and "
      "summary.json. Runs on P processes under mpirun -np P (Newton as one distributed system, "
      "or the march; the VTK frames are then one piece per process with a .pvtu each).",
      [](CLI::App& sub, NatconvParams& p) {
        sub.add_option("--ra", p.ra, "Rayleigh number (paper: 1e4, 1e5, 1e6)")
            ->capture_default_str();
        sub.add_option("--pr", p.pr, "Prandtl number")->capture_default_str();
        sub.add_option("--n", p.n, "Nodes per side (odd)")->capture_default_str();
        add_grading_option(sub, p.grading);
        add_flow_options(
            sub, p.flow, p.safety, p.steady_tol,
            "Steady when the relative change of v and of T per unit time is below this", "direct",
            "direct (sparse LU of D.P.G) | iterate (the paper's)");
        add_newton_options(sub, p.solver, p.newton, p.newton_coarsest, p.continuation_start, "Ra");
        add_step_limit_option(
            sub, p.step_limit, "speed-bound",
            "one speed bound in both directions, 0.3 sqrt(Ra), raised when the flow exceeds it");
        sub.add_option("--max-time", p.max_time, "Stop after this time (units of L^2/alpha)")
            ->capture_default_str();
        sub.add_option("--vtk-interval", p.vtk_interval,
                       "Time between VTK frames (units of L^2/alpha)")
            ->capture_default_str();
        sub.add_option("--reference-dir", p.reference_dir,
                       "Directory of the reference tables (default: the project's)");
        sub.add_flag("!--no-vtk", p.write_vtk, "Do not write the VTK series");
      },
      [](const NatconvParams& p) { run_natconv(p); });
}

}  // namespace meshfree::cli
