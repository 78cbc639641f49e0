// Lid-driven cavity (paper Figures 6-7, SPEC §6.5): unit square, lid at y = 1 moving with
// --lid-velocity (+1: the published tables' +x convention; the paper's lid moves in -x and is
// compared after mirroring), no slip elsewhere, Re = |U| L / nu, solved for its steady state
// (Newton, or the explicit march). Centreline profiles are interpolated on the lines and compared
// with Ghia et al. (1982) and, at Re = 1000, Erturk et al. (2005) at their points.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "adapt/graded_layouts.hpp"
#include "core/flow/incompressible_flow.hpp"
#include "core/time/steady_state_extrapolation.hpp"
#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/run_output.hpp"
#include "problems/common/steady_solver.hpp"

namespace meshfree {

// A cavity flow is nowhere faster than its lid: a run whose max |v| exceeds this multiple of the
// lid speed fails (exit 3) however well its solver converged.
constexpr double kCavitySpeedBound = 1.5;

struct CavityParams : RunOutput {
  double re = 1000.0;
  int n = 129;
  Grading grading = Grading::Uniform;  // chebyshev: paper eq 12 (Figure 9)
  double lid_velocity = 1.0;
  double steady_tol = 1e-5;  // steady when max|dv/dt| L / U^2 falls below
  double max_time = 300.0;   // in units of L / U
  // Steady-state extrapolation (RRE) from snapshots 3 L / U apart (0: off): it removes the slow
  // modes of the approach and about halves the steps to the steady state (docs/solvers.md).
  ExtrapolationParams extrapolation = [] {
    ExtrapolationParams e;
    e.interval = 3.0;
    return e;
  }();
  double safety = 0.8;
  // The step limit (core/flow/incompressible_flow.hpp): Local re-chooses dt every step from the
  // current velocity; Bound ("lid") keeps one dt with the lid speed in both directions at every
  // node; Auto, the default, is Local on uniform nodes and Bound on graded ones (where the local
  // step oscillates at the stability edge; docs/solvers.md has the step counts).
  StepLimit step_limit = StepLimit::Auto;
  double vtk_interval = 25.0;  // time between VTK frames (L / U units)
  // Subtract the Stokes corner solution at both lid corners (Botella & Peyret 1998) and solve
  // for the smoother remainder; without it the velocity jump at the corners limits the
  // centreline error to first order in dx.
  bool subtract_corner_singularity = true;
  // Newton on the steady equations by default (grid-sequenced from newton_coarsest^2 nodes per
  // side, Re continuation from continuation_start on the coarsest level); March: the explicit
  // march to max|dv/dt| < steady_tol.
  SteadySolver solver = SteadySolver::Newton;
  NewtonParams newton;
  int newton_coarsest = 33;
  double continuation_start = 100.0;
  MethodParams method;
  FlowParams flow;
  std::filesystem::path reference_dir;  // empty: the project's problems/reference
  CheckpointParams checkpoint;          // --checkpoint-interval, --restart
  // GSPH-W3 by default. Measured at Re = 100 on 33^2 with the direct D.P.G projection, first:
  // GSPH-W3 (kappa 1.1) 0.0046/0.0061 from Ghia's u/v, GSPH-W5 (kappa 1.0) 0.025/0.037, RBF-FD
  // 0.041/0.034; GSPH-W4 at kappa 1.25 and the paper's MQ-RBF blew up within a few steps next to
  // a corner, even at Re = 1. With the 2D kappa defaults chosen from the advection spectrum too
  // and the pressure coupling (core/weights/gsph_weights.hpp), by Newton: W4 (1.08) 0.0049/0.0079,
  // W5 (0.9) 0.0030/0.0068. No kappa is overridden here. The paper's MQ-RBF runs with a 2 dx
  // support (its other choice): with 3 dx it diverged at a node beside the (0, 0) corner within 0.3
  // time units (Re 100, 33^2).
  CavityParams() : RunOutput("runs/cavity") {
    method.gsph.kernel = KernelType::W3;
    method.mq.support_factor = 2.0;
  }
  void validate() const;
};

struct ProfileDeviation {
  std::string source;
  double max_u = 0.0, max_v = 0.0;
};

struct CavityResult {
  bool steady = false;
  double time = 0.0;
  long steps = 0;
  std::vector<ProfileDeviation> deviations;
  double u_min = 0.0, y_u_min = 0.0, v_max = 0.0, x_v_max = 0.0, v_min = 0.0, x_v_min = 0.0;
  std::vector<double> u_centerline, v_centerline;  // at the centrelines' nodes, +x convention
  Json summary;
};

CavityResult run_cavity(const CavityParams& params);

}  // namespace meshfree
