// meshfree burgers3d: paper eq 7 and Figures 3-4. Sample runs:
//   meshfree burgers3d                               (GSPH-W4, 41^3 nodes, nu = 0.05)
//   meshfree burgers3d --method rbf --nu 0.25 --n 21 --out runs/b3d-rbf
#include "app/case_command.hpp"
#include "problems/cases/burgers3d.hpp"

namespace meshfree::cli {

Runner add_burgers3d(CLI::App& app) {
  return add_case<Burgers3dParams, true>(
      app, "burgers3d",
      "3D Burgers equation on the unit cube against its exact travelling-front solution (paper "
      "Figures 3-4). Writes burgers3d.pvd (velocity, velocity_exact), l1_error.csv, "
      "diagonal_profiles.csv and summary.json. Runs on P processes under mpirun -np P (every "
      "scheme and checkpoints; each process generates only its own box of the grid, unless a "
      "-mat_partitioning_type option asks to split the whole grid's stencil graph; the VTK "
      "frames are then one piece per process with a burgers3d_NNNN.pvtu each).",
      [](CLI::App& sub, Burgers3dParams& p) {
        sub.add_option("--n", p.n, "Nodes per side")->capture_default_str();
        sub.add_option("--nu", p.nu, "Viscosity (paper: 0.25 and 0.05)")->capture_default_str();
        sub.add_option("--sample-interval", p.sample_interval,
                       "Time between rows of l1_error.csv (at least one step)")
            ->capture_default_str();
        sub.add_flag("!--no-vtk", p.write_vtk, "Do not write the VTK series");
      },
      [](const Burgers3dParams& p) { run_burgers3d(p); });
}

}  // namespace meshfree::cli
