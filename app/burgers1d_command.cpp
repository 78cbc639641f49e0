// meshfree burgers1d-adaptive: paper Figure 8, the main demo. Sample runs:
//   meshfree burgers1d-adaptive                        (RBF-FD, 65 initial nodes, threshold 20)
//   meshfree burgers1d-adaptive --method rbf --max-levels 5 --out runs/b1d-mq
//   meshfree burgers1d-adaptive --uniform --n0 1025   (the uniform comparison run)
#include "app/case_command.hpp"
#include "app/decimal_numbers.hpp"
#include "problems/cases/burgers1d_adaptive.hpp"

namespace meshfree::cli {

Runner add_burgers1d_adaptive(CLI::App& app) {
  return add_case<Burgers1dParams, true>(
      app, "burgers1d-adaptive",
      "Adaptive 1D Burgers, u(x,0) = -sin(pi x) on [-1,1], nu = 0.01/pi (paper Figure 8): the "
      "spacing halves where |u_xx| > threshold. Writes burgers1d-adaptive.pvd (u, u_exact, dx), "
      "nodes.csv, snapshots.csv and summary.json.",
      [](CLI::App& sub, Burgers1dParams& p) {
        sub.add_option("--nu", p.nu, "Viscosity (SPEC: 0.01/pi)")->default_str(exact_number(p.nu));
        sub.add_option("--n0", p.n0, "Initial uniform nodes")->capture_default_str();
        sub.add_option("--threshold", p.adapt.threshold, "Refine where the indicator exceeds this")
            ->capture_default_str();
        sub.add_option("--indicator", p.indicator,
                       "Refinement indicator: second-derivative (the paper's |u_xx|) | "
                       "scaled-second-derivative "
                       "(|u_xx| (dx/dx0)^2: each further halving needs four times the curvature)")
            ->capture_default_str();
        sub.add_option("--coarsen-fraction", p.adapt.coarsen_fraction,
                       "Coarsen where the indicator < threshold * this (hysteresis)")
            ->capture_default_str();
        sub.add_option("--max-levels", p.adapt.max_levels,
                       "Halvings of the initial spacing at most")
            ->capture_default_str();
        sub.add_option("--adapt-interval", p.adapt_interval, "Time between adaptation passes")
            ->capture_default_str();
        sub.add_flag("!--uniform", p.adaptive,
                     "No adaptation: the uniform n0 grid (comparison run)");
        sub.add_flag("!--no-vtk", p.write_vtk, "Do not write the VTK series");
      },
      [](const Burgers1dParams& p) { run_burgers1d_adaptive(p); });
}

}  // namespace meshfree::cli
