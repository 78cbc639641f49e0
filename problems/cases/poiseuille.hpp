// 2D Poiseuille start-up flow (paper Figure 5, SPEC §6.4): walls at y = 0 and y = L, periodic
// in x, fluid at rest, body force F along x; Morris et al. (1997) units L = 1e-3 m,
// F = 1e-4 m/s^2, rho = 1e3 kg/m^3, and nu = sqrt(F L^3 / (8 Re)) so that Re = u_max L / nu
// with u_max = F L^2 / (8 nu) (Re = 0.0125 gives nu = 1e-6 m^2/s). Runs to twice the time at
// which the steady state is reached.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/flow/incompressible_flow.hpp"
#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/run_output.hpp"

namespace meshfree {

struct PoiseuilleParams : RunOutput {
  double re = 0.0125;
  int n = 51;  // nodes across the channel (walls included); max(n, 12) periodic columns
  double length = 1e-3, force = 1e-4, rho = 1e3;
  double steady_tol = 1e-5;  // steady when max|du/dt| L^2 / (nu u_max) < steady_tol
  double safety = 0.8;
  double dt = 0.0;  // 0: from the stability limit (IMEX: the advective one) and safety
  int outputs = 8;  // profile/VTK outputs, spread over the run
  MethodParams method;
  FlowParams flow;              // nu and F are set from re, length, force
  CheckpointParams checkpoint;  // --checkpoint-interval, --restart
  // The paper's iteration by default: the direct D.P.G solve is near-singular on the periodic
  // channel (tests/core/flow/test_pressure_projection.cpp).
  PoiseuilleParams() : RunOutput("runs/poiseuille") { flow.pressure = PressureMode::Iterate; }
  void validate() const;
  double nu() const;
  double u_max() const;
};

struct PoiseuilleExact {
  static double velocity(double y, double t, double nu, double force, double length);
};

struct PoiseuilleResult {
  double steady_time = 0.0, end_time = 0.0;
  double max_relative_error = 0.0;  // over every checked step of the whole run
  double final_relative_error = 0.0;
  long steps = 0;
  Json summary;
};

PoiseuilleResult run_poiseuille(const PoiseuilleParams& params);

}  // namespace meshfree
