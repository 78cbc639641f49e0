// 3D viscous Burgers equation (paper eq 7, Figures 3-4; SPEC §6.3): v_t + (v.grad) v = nu lap v
// on the unit cube with the exact solution u = v = w = 1/(1 + exp((x + y + z - 1.5 t)/(2 nu)))
// as initial and Dirichlet data on all six faces.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/time/time_loop.hpp"
#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/run_output.hpp"

namespace meshfree {

struct Burgers3dParams : RunOutput {
  int n = 41;
  double nu = 0.05;
  double sample_interval = 0.01;  // time between rows of l1_error.csv (at least one step)
  MethodParams method;
  TimeLoopParams time;          // output times default to 0.5, 1.0, 1.5
  CheckpointParams checkpoint;  // --checkpoint-interval, --restart
  Burgers3dParams() : RunOutput("runs/burgers3d") { time.output_times = {0.5, 1.0, 1.5}; }
  void validate() const;
};

struct Burgers3dExact {
  static double velocity(double x, double y, double z, double t, double nu);  // each component
};

struct Burgers3dL1 {
  double t, u, v, w;
};

struct Burgers3dResult {
  std::vector<Burgers3dL1> l1;      // every sample and output time
  std::vector<Burgers3dL1> l1_out;  // at the output times
  Json summary;
};

Burgers3dResult run_burgers3d(const Burgers3dParams& params);

}  // namespace meshfree
