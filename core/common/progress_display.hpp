// ProgressDisplay: the one-line status of a long run — time, step, residual and ETA — redrawn
// on stderr at most twice a second when stderr is a terminal, silent otherwise (log files, CI,
// the validation runner). The ETA comes from the simulated time left at the current pace, or for
// a run to steady state from the decay rate of the residual toward its tolerance (whichever is
// sooner: the run also stops at its end time). Invariant: nothing is printed unless stderr is a
// TTY.
#pragma once

#include <chrono>
#include <string>

namespace meshfree {

// Seconds left: the simulated time left at the pace so far (wall seconds for t_start..t), or for a
// run to steady state, if sooner, the time for the residual to decay from `residual` to `tol` at
// the rate it fell from `previous_residual` over `interval` wall seconds. Negative: unknown.
double progress_eta(double wall, double t_start, double t, double t_end, double residual = -1.0,
                    double previous_residual = -1.0, double interval = 0.0, double tol = 0.0);

class ProgressDisplay {
 public:
  // t_end: the last simulated time; steady_tol > 0: the residual at which the run ends.
  ProgressDisplay(std::string label, double t_start, double t_end, double steady_tol = 0.0);
  ~ProgressDisplay();  // clears the line
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  // Cheap when nothing is drawn (a clock read); residual < 0: none.
  void update(double t, long step, double residual = -1.0);
  // Erases the line (before the caller prints a line of its own; the next update redraws it).
  void clear();

 private:
  using clock = std::chrono::steady_clock;
  std::string label_;
  double t_start_, t_end_, tol_;
  bool active_;
  clock::time_point start_, last_draw_;
  double last_residual_ = -1.0, last_wall_ = 0.0;
};

}  // namespace meshfree
