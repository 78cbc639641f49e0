// Natural convection in a differentially heated square cavity (paper Table 1, SPEC §5 and
// §6.6): Boussinesq flow, non-dimensional with L and alpha/L,
//   dv/dt + v.grad v = -grad p + Pr lap v + Ra Pr (T - 1/2) y,   dT/dt + v.grad T = lap T,
// T = 1 on x = 0, T = 0 on x = 1, dT/dy = 0 on y = 0, 1, no slip; solved for the steady state
// (Newton, or the explicit march). Reports u_max on x = 0.5 and v_max on y = 0.5 (interpolated on
// the lines, with their positions) and the mean Nusselt number on the hot wall, beside de Vahl
// Davis (1983) and the paper's Table 1.
#pragma once

#include <filesystem>
#include <string>

#include "adapt/graded_layouts.hpp"
#include "core/flow/incompressible_flow.hpp"
#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/run_output.hpp"
#include "problems/common/steady_solver.hpp"

namespace meshfree {

struct NatconvParams : RunOutput {
  double ra = 1e4;
  double pr = 0.71;
  int n = 65;
  Grading grading = Grading::Uniform;
  double steady_tol =
      1e-4;  // steady when the relative change of (u, v) and of T per unit time is below
  double max_time = 10.0;  // in diffusive units L^2 / alpha
  double safety = 0.8;
  // Local: dt re-chosen every step from each node's velocity (IncompressibleFlow::local_radii);
  // Bound ("speed-bound"): one speed bound, 0.3 sqrt(Ra) raised whenever the flow exceeds it;
  // Auto (default): Local on uniform nodes, Bound on graded ones.
  StepLimit step_limit = StepLimit::Auto;
  double vtk_interval = 0.1;
  // Newton on the steady equations by default (grid-sequenced from newton_coarsest nodes per
  // side, Ra continuation from continuation_start on the coarsest level); March: the explicit
  // march to steady_tol.
  SteadySolver solver = SteadySolver::Newton;
  NewtonParams newton;
  int newton_coarsest = 33;
  double continuation_start = 1e4;
  MethodParams method;
  FlowParams flow;                      // nu is set to Pr
  std::filesystem::path reference_dir;  // empty: the project's problems/reference
  CheckpointParams checkpoint;          // --checkpoint-interval, --restart (--solver march)
  // GSPH-W3 by default, as for the lid-driven cavity (stable next to the corners).
  NatconvParams() : RunOutput("runs/natconv") { method.gsph.kernel = KernelType::W3; }
  void validate() const;
};

struct NatconvResult {
  bool steady = false;
  double time = 0.0;
  long steps = 0;
  double u_max = 0.0, y_umax = 0.0, v_max = 0.0, x_vmax = 0.0;
  double nu_hot = 0.0, nu_cold = 0.0, nu_mid = 0.0;  // mean Nusselt numbers: x = 0, x = 1, x = 0.5
  std::vector<double> u_centerline, v_centerline;    // at the centrelines' nodes
  Json summary;
};

NatconvResult run_natconv(const NatconvParams& params);

}  // namespace meshfree
