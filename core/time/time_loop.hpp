// The explicit time loop shared by every time-dependent case: a step size from the operators'
// own stability limits (SPEC §5), stops exactly at the output and sampling times, and a check
// of every field after every step that ends a diverging run with the step, time, node and
// field. Invariant: the loop allocates nothing per step.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/nodes/node_set.hpp"
#include "core/time/time_integrator.hpp"

namespace meshfree {

struct TimeLoopParams {
  TimeScheme scheme = TimeScheme::SspRk3;
  double dt = 0.0;      // 0: from the stability limits
  double safety = 0.8;  // fraction of the stability limit used when dt = 0
  double bound = 1e6;   // |value| beyond this counts as divergence
  double start_time = 0.0;
  std::vector<double> output_times;  // increasing, > start_time
  std::vector<double> sample_times;  // extra stops for time histories (no field output)
  long max_steps = 50'000'000;
  // Called when SIGINT/SIGTERM stops the loop, after the step that was under way, with the
  // time and the loop's step count: the driver writes its final frame and checkpoint there.
  std::function<void(double t, long steps)> on_interrupt;
  // A distributed run: called once a step on every process with this process's status (0 on
  // course, 1 its fields failed a check, 2 a signal arrived), returns the largest over the
  // processes, so that all of them stop at the same step; empty: one process.
  std::function<int(int status)> agree;
  bool progress = true;  // the terminal status line (core/common/progress_display.hpp); drivers
                         // that march in segments draw their own
  // The range the exact solution cannot leave (a maximum principle: heat and Burgers stay
  // between the extremes of their initial and boundary data). A value beyond it by more than a
  // quarter of its width stops the run as failed, naming the principle; unset (lo > hi): only
  // bound applies.
  struct Range {
    double lo = 1.0, hi = -1.0;
    std::string reason;
  } physical;
  void validate() const;
};

// A restart at time t: the loop starts there and keeps only the output and sample times after
// it (output_times may become empty: the run had reached its end).
void resume_time_loop(TimeLoopParams& params, double t);

// True when times holds t (to 1e-12 relative).
bool holds_time(const std::vector<double>& times, double t);

// Spectral radii that set the explicit step: diffusion = largest |lambda| of the diffusion
// operator (e.g. nu * Laplacian), advection = |v|max times that of the first derivatives.
struct StabilityRadii {
  double diffusion = 0.0;
  double advection = 0.0;
};

// The largest stable dt for the scheme with the given radii, times safety. IMEX schemes: the
// advection radius against their explicit part's imaginary-axis limit (diffusion is implicit;
// InputError when there is no advection), rounded down to a power of 2^(1/4). Explicit schemes: the
// spectrum lies in the box [-diffusion, 0] x [-advection, advection] (times dt), and dt is the
// largest for which the box fits inside the ellipse through the real- and imaginary-axis limits,
// shrunk to fit inside the stability region (SSP-RK3's ellipse does; RK4's pokes out between the
// axes and is shrunk by 0.9289: measured on |R(z)| <= 1 along it).
double stable_time_step(TimeScheme scheme, const StabilityRadii& radii, double safety);
// The step of a run: params.dt when given, else stable_time_step with params.safety.
inline double chosen_time_step(const TimeLoopParams& params, const StabilityRadii& radii) {
  return params.dt > 0.0 ? params.dt : stable_time_step(params.scheme, radii, params.safety);
}

struct TimeLoopStats {
  long steps = 0;
  double dt = 0.0;
  double largest_step = 0.0;  // below dt when every stop came sooner than dt (a short interval)
  double t_end = 0.0;
};

// Checks every value of u; throws RunError naming the step, time, node (with position), field
// and value when one is NaN/Inf or beyond bound.
// hint: what the user can change (cases without --dt pass their own).
void check_fields(const Fields& u, const NodeSet& nodes, const std::vector<std::string>& names,
                  long step, double t, double bound,
                  const char* hint = "reduce --dt (or --safety)");

// Throws RunError naming the step, time, node, field, value and the principle when a value of u
// lies outside range widened by a quarter of its width on each side. No-op for an unset range.
void check_physical_range(const Fields& u, const NodeSet& nodes,
                          const std::vector<std::string>& names, long step, double t,
                          const TimeLoopParams::Range& range);

// One step's checks in a march: check() throws RunError for bad fields; with agree (a
// distributed run, as TimeLoopParams::agree) every process learns the worst status, so that
// all stop at the same step: this process's failure is rethrown, another's becomes a RunError
// naming the step and time. Returns true when a signal arrived (on any process).
bool checked_step(const std::function<void()>& check, const std::function<int(int)>& agree,
                  long step, double t);

// Advances u from start_time to the last output time with step dt (shortened to land on every
// output and sample time; IMEX schemes take equal steps between stops). on_stop(t, is_output,
// steps) runs at each such time, steps counting this call's steps.
TimeLoopStats run_time_loop(
    const TimeLoopParams& params, double dt, TimeStepper& integrator, Fields& u,
    const NodeSet& nodes, const std::vector<std::string>& names,
    const std::function<void(double t, bool is_output, long steps)>& on_stop);

}  // namespace meshfree
