// meshfree nodes: nodes for a domain described in a geometry file, and their quality. Sample:
//   meshfree nodes --geometry examples/geometry/dfg2d.toml --out runs/nodes-dfg2d
#include "app/case_command.hpp"
#include "problems/cases/node_generation.hpp"

namespace meshfree::cli {

Runner add_nodes(CLI::App& app) {
  return add_case<NodesParams, false, false>(
      app, "nodes",
      "Nodes for a domain described in a geometry file (TOML: shapes combined by union and "
      "difference, every boundary part named, a spacing that may be refined near parts): "
      "boundary nodes with exact normals, the interior by an advancing-front Poisson-disk fill. "
      "Prints and writes to summary.json the quality (separation / h, largest empty ball / h, "
      "the share of RBF-FD and GSPH stencils accepted without widening); writes nodes.pvd "
      "(part, normal, boundary_kind, dx; the Delaunay cells inside the domain).",
      [](CLI::App& sub, NodesParams& p) {
        sub.add_option("--geometry", p.geometry, "The geometry file (TOML)")->required();
        sub.add_option("--seed", p.seed, "Seed of the fill's random rotations")
            ->capture_default_str();
        sub.add_option("--candidates", p.candidates,
                       "Candidates each node offers (0: the fill's default, 15 in 2D, 40 in 3D)")
            ->capture_default_str();
        sub.add_option("--max-nodes", p.max_nodes, "The most nodes the fill may place")
            ->capture_default_str();
        sub.add_flag("!--no-vtk", p.write_vtk, "Do not write nodes.pvd");
        sub.add_flag("!--no-stencils", p.stencils,
                     "Do not measure the RBF-FD and GSPH stencils (for the largest node sets)");
      },
      [](const NodesParams& p) { run_nodes(p); });
}

}  // namespace meshfree::cli
