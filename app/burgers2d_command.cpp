// meshfree burgers2d-adaptive: the 2D analogue of paper Figure 8. Sample runs:
//   meshfree burgers2d-adaptive                       (RBF-FD, 33^2 lattice, 3 levels, threshold 5,
//   nu 0.005) meshfree burgers2d-adaptive --max-levels 2 --out runs/b2d-l2 meshfree
//   burgers2d-adaptive --uniform --n0 257   (the uniform comparison run) meshfree
//   burgers3d-adaptive --method gsph --kernel W3   (the 3D front)
#include "app/case_command.hpp"
#include "problems/cases/burgers2d_adaptive.hpp"

namespace meshfree::cli {

namespace {

// The options the 2D and 3D fronts share.
void add_front_options(CLI::App& sub, Burgers2dParams& p, const char* lattice) {
  sub.add_option("--nu", p.nu, "Viscosity")->capture_default_str();
  sub.add_option("--n0", p.n0, std::string("Initial lattice ") + lattice)->capture_default_str();
  sub.add_option("--threshold", p.adapt.threshold, "Refine where the indicator exceeds this")
      ->capture_default_str();
  sub.add_option(
         "--indicator", p.indicator,
         "Refinement indicator: second-derivative (the paper's max |d2u|, levels +-1 per pass) | "
         "scaled-second-derivative (max |d2u| (dx/dx0)^2, the level it asks for directly: log4 of "
         "value/threshold)")
      ->capture_default_str();
  sub.add_option("--coarsen-fraction", p.adapt.coarsen_fraction,
                 "Coarsen where max |d2u| < threshold * this (hysteresis)")
      ->capture_default_str();
  sub.add_option("--max-levels", p.adapt.max_levels, "Halvings of the initial spacing at most")
      ->capture_default_str();
  sub.add_option("--adapt-interval", p.adapt_interval, "Time between adaptation passes")
      ->capture_default_str();
  sub.add_flag("!--uniform", p.adaptive,
               std::string("No adaptation: the uniform ") + lattice + " lattice (comparison run)");
  sub.add_flag("!--full-rebuild", p.incremental_rebuild,
               "Search every stencil and recompute every operator row after a change (default: "
               "keep the stencils and rows nothing near them changed; the same numbers)");
  sub.add_flag("!--no-vtk", p.write_vtk, "Do not write the VTK series");
}

}  // namespace

Runner add_burgers2d_adaptive(CLI::App& app) {
  return add_case<Burgers2dParams, true>(
      app, "burgers2d-adaptive",
      "Adaptive 2D Burgers on the unit square with the exact front u = v = 1/(1 + exp((x + y - "
      "t)/(2 nu))) "
      "as initial and boundary data: nodes inserted and removed through a CGAL Delaunay "
      "triangulation where "
      "max |d2u| crosses the threshold. Writes burgers2d-adaptive.pvd (u, v, u_exact, level, dx), "
      "errors.csv, "
      "node_count.csv and summary.json.",
      [](CLI::App& sub, Burgers2dParams& p) { add_front_options(sub, p, "n0 x n0"); },
      [](const Burgers2dParams& p) { run_burgers2d_adaptive(p); });
}

Runner add_burgers3d_adaptive(CLI::App& app) {
  return add_case<Burgers3dAdaptiveParams, true>(
      app, "burgers3d-adaptive",
      "Adaptive 3D Burgers on the unit cube with the exact front u = v = w = 1/(1 + exp((x + y + z "
      "- 1.5 t)/(2 nu))) "
      "(SPEC 6.3) as initial and boundary data: nodes inserted and removed through a CGAL 3D "
      "Delaunay "
      "triangulation where max |d2u| crosses the threshold, stencils (and GSPH's grad h) rebuilt "
      "after each "
      "change. Writes burgers3d-adaptive.pvd (u, v, w, u_exact, level, dx), errors.csv, "
      "node_count.csv and "
      "summary.json.",
      [](CLI::App& sub, Burgers3dAdaptiveParams& p) { add_front_options(sub, p, "n0 x n0 x n0"); },
      [](const Burgers3dAdaptiveParams& p) { run_burgers3d_adaptive(p); });
}

}  // namespace meshfree::cli
