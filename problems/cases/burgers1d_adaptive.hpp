// Adaptive 1D Burgers (paper Figure 8; SPEC §6.7), the project's main demo:
// u_t + u u_x = nu u_xx on [-1, 1], u(x, 0) = -sin(pi x), u(+-1, t) = 0, nu = 0.01/pi. The local
// spacing is halved where |u_xx| exceeds the threshold and restored where the solution is smooth
// again; after every change the operators are rebuilt and the solution moves to the new nodes by
// local RBF interpolation. Exact solution: Hopf-Cole, evaluated with log-sum-exp quadrature.
#pragma once

#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "adapt/dyadic_line.hpp"
#include "core/time/time_loop.hpp"
#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"
#include "output/vtk_series_writer.hpp"
#include "problems/common/run_output.hpp"

namespace meshfree {

struct Burgers1dParams : RunOutput {
  double nu = 0.01 / std::numbers::pi;
  int n0 = 65;                                  // initial (uniform) nodes
  AdaptParams adapt;                            // threshold 20, max 6 levels
  double adapt_interval = 0.002;                // time between adaptation passes
  std::string indicator = "second-derivative";  // the paper's |u_xx|; or scaled-second-derivative
  bool adaptive = true;  // false: the uniform n0 grid throughout (the comparison run)
  MethodParams method;
  TimeLoopParams time;          // output times default to 0.5/pi, 1/pi, ..., 3/pi
  CheckpointParams checkpoint;  // --checkpoint-interval, --restart
  Burgers1dParams();
  void validate() const;
};

// Hopf-Cole solution u = -int sin(pi(x-e)) f(x-e) G(e) de / int f(x-e) G(e) de with
// f(y) = exp(-cos(pi y)/(2 pi nu)), G(e) = exp(-e^2/(4 nu t)): both integrals share the factor
// exp(max exponent) (log-sum-exp) and use the trapezoidal rule on a grid finer than the
// integrand's width, which for this smooth, rapidly decaying integrand is spectrally accurate.
struct Burgers1dExact {
  static double velocity(double x, double t, double nu);
};

struct Burgers1dSnapshot {
  double t, max_error, max_abs_u;
  Index nodes;
};

struct Burgers1dResult {
  std::vector<Burgers1dSnapshot> snapshots;  // at the output times
  Index max_nodes = 0;
  Json summary;
};

Burgers1dResult run_burgers1d_adaptive(const Burgers1dParams& params);

}  // namespace meshfree
