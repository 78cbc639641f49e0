// meshfree flow: steady (or with --t-end unsteady) Navier–Stokes on a domain described in a
// geometry file. Samples:
//   meshfree flow --geometry examples/geometry/channel_flow.toml --nu 0.1 --force-part floor
//   meshfree flow --geometry examples/geometry/dfg2d_re20.toml --force-part cylinder
//       --reference-speed 0.2 --reference-length 0.1 --probes 0.15,0.2,0.25,0.2 --rbf-fd-degree 2
//   meshfree flow --geometry examples/geometry/dfg2d_re100.toml --force-part cylinder
//       --reference-speed 1 --reference-length 0.1 --t-end 8 --measure-from 5
#include "app/case_command.hpp"
#include "problems/cases/geometry_flow.hpp"

namespace meshfree::cli {

Runner add_flow(CLI::App& app) {
  return add_case<GeometryFlowParams, false>(
      app, "flow",
      "Incompressible Navier-Stokes on a domain described in a geometry file whose "
      "[boundary] table names each part a wall, an inflow or a do-nothing outflow; Newton from "
      "rest on Poisson-disk nodes. Prints and writes to summary.json the drag and lift on "
      "--force-part (coefficients with --reference-speed and --reference-length) and the "
      "pressure at --probes; with --adapt-cycles, solve -> estimate -> refine cycles; writes "
      "cycles.csv (a row per solve) and flow.pvd (velocity, p, vorticity, part; a frame per "
      "solve). With --t-end, the unsteady flow from the steady state (the projection march; "
      "forces.csv, the shedding figures c_d_max, c_l_max, st). Experimental: exact on plane "
      "Poiseuille flow; on the DFG cylinder c_D +0.04 % and +0.26 % on 17,000 nodes (two seeds), "
      "the lift not yet; the unsteady march stable on coarse nodes only (docs/geometry.md).",
      [](CLI::App& sub, GeometryFlowParams& p) {
        sub.add_option("--geometry", p.geometry, "The geometry file (TOML) with [boundary]")
            ->required();
        sub.add_option("--nu", p.nu, "Kinematic viscosity (unit density)")->capture_default_str();
        sub.add_option("--force-part", p.force_part, "The part whose drag and lift are reported");
        sub.add_option("--reference-speed", p.reference_speed,
                       "U of the coefficients 2 F / (U^2 L)")
            ->capture_default_str();
        sub.add_option("--reference-length", p.reference_length,
                       "L of the coefficients 2 F / (U^2 L)")
            ->capture_default_str();
        sub.add_option("--probes", p.probes,
                       "x,y pairs: the pressure there (and the first minus the second)")
            ->delimiter(',');
        // The two smoothing terms of SteadyFlowSystem (docs/geometry.md, "Pressure smoothing").
        const std::string smoothing = " (docs/geometry.md, Pressure smoothing)";
        sub.add_option("--pressure-stabilisation", p.pressure_stabilisation,
                       "alpha of the continuity rows' pressure smoothing; 0: off" + smoothing)
            ->capture_default_str();
        sub.add_option("--wall-pressure-smoothing", p.wall_pressure_smoothing,
                       "beta of the wall pressure rows' smoothing (with --t-end also the "
                       "projection's wall rows)" +
                           smoothing)
            ->capture_default_str();
        sub.add_option("--wake-axis", p.wake_axis,
                       "x0,y0,x1,y1: the recirculation length from (x0, y0) along the segment")
            ->delimiter(',');
        sub.add_option("--seed", p.seed, "Seed of the node fill")->capture_default_str();
        sub.add_option("--adapt-cycles", p.adapt_cycles,
                       "Refinement cycles after the first solve: each refines the nodes of the "
                       "largest vorticity indicator h |grad omega| and solves again from the "
                       "transferred state")
            ->capture_default_str();
        sub.add_option("--refine-fraction", p.refine_fraction,
                       "The share of nodes refined per cycle, with --adapt-cycles")
            ->capture_default_str();
        sub.add_option("--t-end", p.t_end,
                       "Unsteady: march from the steady state, disturbed in the wake, to this "
                       "time (the projection scheme of the cavity; forces.csv); 0: steady")
            ->capture_default_str();
        sub.add_option("--dt", p.dt,
                       "The time step, with --t-end; 0: --safety times the explicit limit")
            ->capture_default_str();
        sub.add_option("--safety", p.safety, "The share of the explicit limit, with --t-end")
            ->capture_default_str();
        sub.add_option(
               "--scheme", p.scheme,
               "The predictor, with --t-end: rk3 | rk4 | imex-ars232 | imex-ars343 | imex-ars443 "
               "(IMEX: nu L and the hyperviscosity implicit)")
            ->capture_default_str();
        sub.add_option("--measure-from", p.measure_from,
                       "The shedding figures (c_d_max, c_l_max, st) over t >= this; 0: --t-end / 2")
            ->capture_default_str();
        sub.add_option("--disturbance", p.disturbance,
                       "The wake's initial disturbance of v, a share of the inflow's peak speed")
            ->capture_default_str();
        sub.add_option("--hyperviscosity", p.hyperviscosity,
                       "c of the march's damping - c U h^3 L L v (Fornberg & Flyer); 0: off")
            ->capture_default_str();
        sub.add_option("--frames", p.frames, "VTK frames of the unsteady march")
            ->capture_default_str();
        sub.add_option("--max-nodes", p.max_nodes, "The most nodes the fill may place")
            ->capture_default_str();
        sub.add_option("--newton-tol", p.newton.tol,
                       "Converged when max |residual| / scale is below this")
            ->capture_default_str();
        sub.add_option("--newton-max-iterations", p.newton.max_iterations, "Newton steps allowed")
            ->capture_default_str();
        sub.add_flag("!--no-vtk", p.write_vtk, "Do not write flow.pvd");
      },
      [](const GeometryFlowParams& p) { run_geometry_flow(p); });
}

}  // namespace meshfree::cli
