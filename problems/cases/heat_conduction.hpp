// 2D heat conduction with mixed boundaries (paper eq 6, Figure 2; SPEC §6.2): T_t = lap T on
// the unit square, T(x,y,0) = -1, T = 1 on x = 0, x = 1 and y = 0, dT/dy = 0 on y = 1, with the
// conditions inserted directly (Dirichlet values; Neumann values from the normal-gradient rows).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "adapt/node_layouts.hpp"
#include "core/time/time_loop.hpp"
#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/run_output.hpp"

namespace meshfree {

struct HeatParams : RunOutput {
  int n = 41;
  NodeLayout layout =
      NodeLayout::Grid;  // scattered: the spacing-function layout as dense as the grid
  Grading grading = Grading::Uniform;
  MethodParams method;
  TimeLoopParams time;          // output times default to 0.01, 0.05, 0.08
  CheckpointParams checkpoint;  // --checkpoint-interval, --restart
  HeatParams() : RunOutput("runs/heat") { time.output_times = {0.01, 0.05, 0.08}; }
  void validate() const;
};

// The series solution of SPEC §6.2, separable as 1 - (32/pi^2) X(x,t) Y(y,t), each factor
// summed until its terms fall below 1e-17 (full double accuracy for t > 0).
struct HeatExact {
  static double temperature(double x, double y, double t);
};

struct HeatErrors {
  double t, max_all, rms_all, max_interior, rms_interior;
};

struct HeatResult {
  std::vector<HeatErrors> errors;
  Json summary;
};

HeatResult run_heat(const HeatParams& params);

}  // namespace meshfree
