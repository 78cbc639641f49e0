// meshfree flow: steady incompressible Navier–Stokes (SPEC §5, the steady system of
// core/flow/steady_flow_system) on a domain a user describes in a geometry file, with its
// conditions attached by part name ([boundary]: wall, inflow, outflow), solved by Newton
// (PETSc SNES) from rest on Poisson-disk nodes (core/nodes/poisson_fill), with a continuation
// in nu from U L (Reynolds number one) and full steps; the pressure smoothing of
// SteadyFlowSystem is on by default. Reports the force on a named part from the traction
// (problems/common/flow_domain) as drag and lift (and coefficients 2 F / (U^2 L) when a
// reference speed and length are given), the pressure at probe points (RBF interpolation) and
// the recirculation length. With --adapt-cycles K it then runs K cycles of solve -> estimate ->
// refine (a vorticity indicator, adapt/domain_nodes' insertion along the boundary, operators
// rebuilt, Newton from the transferred state). Writes flow.pvd (a frame per solve: u, p,
// vorticity, part; the cells inside the domain), cycles.csv and summary.json. With --t-end T
// the steady state, disturbed in the wake, is marched to T (problems/common/flow_march: the
// projection scheme with a pressure outflow and hyperviscosity), forces.csv a row per step and
// the shedding figures c_d_max, c_l_max, st (problems/common/shedding). Experimental:
// exact on plane Poiseuille flow (examples/geometry/channel_flow.toml); on the DFG benchmark
// 2D-1 (Schäfer & Turek 1996, examples/geometry/dfg2d_re20.toml) c_D +0.04 % and +0.26 % on
// 17,000 generated nodes (two seeds; docs/geometry.md); the unsteady march stable on the coarse
// DFG 2D-2 nodes only (docs/geometry.md, The unsteady flow).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/solvers/newton_solver.hpp"
#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"
#include "problems/common/geometry_option.hpp"
#include "problems/common/run_output.hpp"

namespace meshfree {

// --geometry required, every part of it a wall, an inflow or an outflow.
struct GeometryFlowParams : RunOutput, GeometryOption {
  double nu = 1e-3;        // kinematic viscosity (unit density)
  std::string force_part;  // --force-part: drag and lift on this part ("": none)
  double reference_speed = 0.0, reference_length = 0.0;  // c_D, c_L = 2 F / (U^2 L) when > 0
  std::vector<double> probes;  // x0, y0, x1, y1, ...: p there, and p(first) - p(second)
  // --wake-axis x0, y0, x1, y1: the recirculation length, from (x0, y0) along the segment to
  // where the velocity along it turns from backward to forward (RBF interpolation at 1,000 points)
  std::vector<double> wake_axis;
  // alpha and beta of SteadyFlowSystem's pressure smoothing (interior and wall rows)
  double pressure_stabilisation = 0.2, wall_pressure_smoothing = 1.0;
  std::uint64_t seed = 1;
  long max_nodes = 2000000;  // the generated nodes and every refinement's
  // --adapt-cycles: refinements after the first solve, each followed by a solve (0: none)
  int adapt_cycles = 0;
  double refine_fraction = 0.2;  // the share of nodes refined per cycle
  // Unsteady with t_end > 0: from the steady state (disturbed in the wake behind the force part
  // by `disturbance` of the speed) the projection march to t_end (problems/common/flow_march),
  // forces.csv at every step, the shedding figures over t >= measure_from (0: t_end / 2).
  double t_end = 0.0, dt = 0.0, safety = 0.8, measure_from = 0.0, disturbance = 0.05;
  std::string scheme =
      "imex-ars343";  // measured faster than rk3 at equal accuracy (docs/geometry.md)
  double hyperviscosity = 1.0 / 16.0;  // IncompressibleFlow's c of - c U h^3 L L v
  int frames = 20;                     // VTK frames of the march
  CheckpointParams checkpoint;         // the unsteady march's --checkpoint-interval and --restart
  MethodParams method;
  NewtonParams newton;
  GeometryFlowParams() : RunOutput("runs/flow") {
    method.method = "rbf-fd";
    newton.full_steps = true;  // measured: backtracking stalls at lambda 0.1 on the DFG channel
  }
  void validate() const;
};

struct GeometryFlowResult {
  Index nodes = 0;
  bool converged = false;
  int newton_iterations = 0;
  double drag = 0.0, lift = 0.0, drag_coefficient = 0.0, lift_coefficient = 0.0;
  std::vector<double> probe_pressure;
  double recirculation_length = -1.0;  // with a wake axis: >= 0 (0: no backward flow)
  Json summary;
};

GeometryFlowResult run_geometry_flow(const GeometryFlowParams& params);

}  // namespace meshfree
