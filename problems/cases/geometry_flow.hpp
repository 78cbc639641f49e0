// meshfree flow: steady incompressible Navier–Stokes (SPEC §5, the steady system of
// core/flow/steady_flow_system) on a domain a user describes in a geometry file, with its
// conditions attached by part name ([boundary]: wall, inflow, outflow), solved by Newton
// (PETSc SNES) from rest on Poisson-disk nodes (core/nodes/poisson_fill). Reports the force on
// a named part from the traction — pressure and viscous stress integrated with the exact
// normals, F = sum_i ds_i sigma_i . n_i (n out of the body, sigma = -p I + nu (grad w +
// grad w^T), unit density) — as drag and lift (and coefficients 2 F / (U^2 L) when a reference
// speed and length are given), and the pressure at probe points (RBF interpolation). Writes
// flow.pvd (u, p, vorticity, part; the cells inside the domain) and summary.json. Newton runs
// a continuation in nu from U L (Reynolds number one) with full steps; the pressure smoothing
// of SteadyFlowSystem is on by default. Experimental: exact on plane Poiseuille flow
// (examples/geometry/channel_flow.toml); on the DFG benchmark 2D-1 (Schäfer & Turek 1996,
// examples/geometry/dfg2d_re20.toml) the drag converges with the nodes, the lift not yet
// (docs/geometry.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/solvers/newton_solver.hpp"
#include "core/weights/engine_registry.hpp"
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
  long max_nodes = 2000000;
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
