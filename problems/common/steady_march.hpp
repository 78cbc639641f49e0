// The explicit march to a steady state of the flow cases (cavity and natconv with --solver
// march): step after step until the steady-state residual (the case's rate of change) falls
// below the tolerance or the time runs out, with the progress line, a report line, VTK frames
// and checkpoints at their intervals, and on SIGINT/SIGTERM a final frame and checkpoint before
// the run stops. The case gives what differs as SteadyMarchSteps; the clock is a
// SteadyMarchClock that its checkpoints carry, so a restart continues the march exactly.
// Times: the flow's own (clock.t) and the case's unit (time_unit of them, e.g. L/U), in which
// the intervals, frames and max_time are given.
#pragma once

#include <functional>
#include <string>

#include "core/common/progress_display.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"
#include "problems/common/run_record.hpp"

namespace meshfree {

struct SteadyMarchClock {
  SteadyMarchClock() = default;
  // A march's start: its first step dt, its first frame and checkpoint one interval away.
  SteadyMarchClock(double first_dt, double vtk_interval, double checkpoint_interval)
      : dt(first_dt),
        dt_min(first_dt),
        dt_max(first_dt),
        next_vtk(vtk_interval),
        next_save(checkpoint_interval) {}

  double t = 0.0;     // the flow's time
  double rate = 0.0;  // the last step's steady-state residual
  double dt = 0.0, dt_min = 0.0, dt_max = 0.0;
  double next_vtk = 0.0, next_save = 0.0;  // in the case's unit
  double next_report = 0.0;                // in the flow's time
  int pressure_iterations = 0;
  long steps = 0;

  // The clock's entries of a checkpoint's history, and the clock of a restart from them.
  void save(Json& history) const;
  void restore(const Checkpoint& checkpoint);
};

struct SteadyMarchSteps {
  // One step of clock.dt from clock.t (the clock's time and count advance after it); adds the
  // step's pressure iterations to the clock.
  std::function<void(SteadyMarchClock&)> step;
  // The fields' checks after a step (throw on a divergence).
  std::function<void(const SteadyMarchClock&)> check;
  // The step's residual (clock.rate) and the next step (clock.dt, dt_min, dt_max).
  std::function<void(SteadyMarchClock&)> measure;
  std::function<void(const SteadyMarchClock&)> report;  // the report line on stdout
  std::function<void(double t)> write_vtk;              // a frame at the flow's time t
  // Optional: after a step that did not reach the steady state (the cavity's extrapolation);
  // clears the progress line before it prints.
  std::function<void(SteadyMarchClock&, ProgressDisplay&)> after_step;
  std::function<void()> save_checkpoint;
};

struct SteadyMarch {
  std::string case_name;
  double time_unit = 1.0;                   // flow time per case unit
  double max_time = 0.0, steady_tol = 0.0;  // in the case's unit; the residual's tolerance
  double vtk_interval = 0.0, report_interval = 0.0, checkpoint_interval = 0.0;  // case unit
  std::function<int(int)> agree;  // the processes' agreement on every step (step_agreement)
};

// Marches from the clock as the record's solve phase; true when the steady state was reached.
bool march_to_steady_state(RunRecord& record, const SteadyMarch& march,
                           const SteadyMarchSteps& steps, SteadyMarchClock& clock);

}  // namespace meshfree
