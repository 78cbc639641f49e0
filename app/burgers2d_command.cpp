// meshfree burgers2d-adaptive: the 2D analogue of paper Figure 8 (issue 5). Sample runs:
//   meshfree burgers2d-adaptive                       (RBF-FD, 33^2 lattice, 3 levels, threshold 5, nu 0.005)
//   meshfree burgers2d-adaptive --max-levels 2 --out runs/b2d-l2
//   meshfree burgers2d-adaptive --uniform --n0 257   (the uniform comparison run)
#include "app/case_command.hpp"
#include "problems/burgers2d_adaptive.hpp"

namespace meshfree::cli {

Runner add_burgers2d_adaptive(CLI::App& app) {
  return add_case<Burgers2dParams, true>(
      app, "burgers2d-adaptive",
      "Adaptive 2D Burgers on the unit square with the exact front u = v = 1/(1 + exp((x + y - t)/(2 nu))) "
      "as initial and boundary data: nodes inserted and removed through a CGAL Delaunay triangulation where "
      "max |d2u| crosses the threshold. Writes burgers2d-adaptive.pvd (u, v, u_exact, level, dx), errors.csv, "
      "node_count.csv and summary.json.",
      [](CLI::App& sub, Burgers2dParams& p) {
        sub.add_option("--nu", p.nu, "Viscosity")->capture_default_str();
        sub.add_option("--n0", p.n0, "Initial lattice n0 x n0")->capture_default_str();
        sub.add_option("--threshold", p.adapt.threshold, "Refine where max |d2u| exceeds this")
            ->capture_default_str();
        sub.add_option("--coarsen-fraction", p.adapt.coarsen_fraction,
                       "Coarsen where max |d2u| < threshold * this (hysteresis)")
            ->capture_default_str();
        sub.add_option("--max-levels", p.adapt.max_levels, "Halvings of the initial spacing at most")
            ->capture_default_str();
        sub.add_option("--adapt-interval", p.adapt_interval, "Time between adaptation passes")
            ->capture_default_str();
        sub.add_flag("!--uniform", p.adaptive, "No adaptation: the uniform n0 x n0 lattice (comparison run)");
        sub.add_flag("!--full-rebuild", p.incremental_rebuild,
                     "Recompute every operator row after a change (default: copy the rows whose stencils did not change)");
        sub.add_flag("!--no-vtk", p.write_vtk, "Do not write the VTK series");
      },
      [](const Burgers2dParams& p) { run_burgers2d_adaptive(p); });
}

}  // namespace meshfree::cli
