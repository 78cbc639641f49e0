// The march of the adaptive front cases (SPEC §6.7; burgers1d-adaptive, burgers2d-adaptive,
// burgers3d-adaptive): segment by segment from one stop to the next (adaptive_stops: the output
// times and every adaptation interval), the time loop inside a segment, then at its stop an
// adaptation pass when one is due, the output when it is an output time, and a checkpoint when
// one is due. A case gives what differs as a FrontSteps; the clock and counters are an
// AdaptiveClock that its checkpoints carry. Invariant: a run interrupted and restarted from its
// checkpoint takes the steps the uninterrupted run takes (a segment cut by a signal resumes with
// its own step; a stop whose work the signal pre-empted does that work first).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/time/time_loop.hpp"
#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"
#include "problems/common/run_record.hpp"

namespace meshfree {

// The march's state: its time, its adaptation clock and the counts summary.json reports.
struct AdaptiveClock {
  double t = 0.0;
  double t_adapt = 0.0;  // the time of the last adaptation pass
  long steps = 0;
  double largest_step = 0.0;
  int passes = 0;               // adaptation passes (the case may count its set-up passes too)
  double resume_dt = 0.0;       // the step of a segment a signal cut (0: choose it afresh)
  bool resume_pending = false;  // a signal came on the step that reached a stop

  // The clock's entries of a checkpoint's history: interrupted inside a segment, with that
  // segment's step; on the step that reached a stop, with the stop's work still to do.
  void save(Json& history, double segment_dt, bool stop_pending) const;
  // The clock of a restart: the history's entries and the checkpoint's time and step.
  void restore(const Checkpoint& checkpoint);
};

// What a front case does at each point of the march, on its current nodes and fields.
struct FrontSteps {
  // The explicit step limit (the safety factor applied) of the current operators and fields.
  std::function<double()> stable_step;
  // Marches one segment with run_time_loop from the current fields (making the current nodes'
  // integrator first if an adaptation replaced it) and returns its statistics.
  std::function<TimeLoopStats(const TimeLoopParams& segment, double dt)> march_segment;
  // The final frame of a run a signal stopped at time t.
  std::function<void(double t)> write_frame;
  // One adaptation pass at the stop (indicator, marking, new nodes, operators, transfer).
  std::function<void(double stop)> adapt;
  std::function<void(double stop)> write_output;
  // A checkpoint at time t after `steps` steps (segment_dt, stop_pending: AdaptiveClock::save).
  std::function<void(double t, long steps, double segment_dt, bool stop_pending)> save_checkpoint;
};

// The checkpoint a front case continues from, its parameters checked against the run's
// (InputError naming a changed one); null for a fresh start.
inline const Checkpoint* front_restart(const std::optional<Checkpoint>& restart,
                                       const Json& parameters) {
  if (!restart) return nullptr;
  require_same_parameters(*restart, parameters);
  return &*restart;
}

// The FrontSteps of a case object whose member functions are the steps: stable_step(),
// march_segment(segment, dt), write_frame(t), adapt(stop), write_output(t) and
// save_checkpoint(t, steps, segment_dt, stop_pending).
template <class Case>
FrontSteps front_steps_of(Case& c) {
  FrontSteps steps;
  steps.stable_step = [&c] { return c.stable_step(); };
  steps.march_segment = [&c](const TimeLoopParams& segment, double dt) {
    return c.march_segment(segment, dt);
  };
  steps.write_frame = [&c](double t) { c.write_frame(t); };
  steps.adapt = [&c](double stop) { c.adapt(stop); };
  steps.write_output = [&c](double t) { c.write_output(t); };
  steps.save_checkpoint = [&c](double t, long n, double segment_dt, bool stop_pending) {
    c.save_checkpoint(t, n, segment_dt, stop_pending);
  };
  return steps;
}

struct FrontMarch {
  std::string case_name;           // for the progress line
  TimeLoopParams time;             // the run's: scheme, dt (0: stable_step), output times, bounds
  TimeLoopParams::Range physical;  // the maximum principle the fields obey
  bool adaptive = true;
  double adapt_interval = 0.0;
  bool write_vtk = true;
};

// A case's march from its parameters (time, adaptive, adapt_interval, write_vtk).
template <class Params>
FrontMarch front_march(std::string case_name, const Params& params,
                       TimeLoopParams::Range physical) {
  return {std::move(case_name), params.time,           std::move(physical),
          params.adaptive,      params.adapt_interval, params.write_vtk};
}

// summary.json's parameters of a front case (nu, n0, adaptivity, method, time, out); the case
// adds its own entries.
template <class Params>
Json front_parameters_json(const Params& params, int dim, int max_levels, double finest_spacing,
                           const std::string& indicator) {
  return {{"nu", params.nu},
          {"n0", params.n0},
          {"adaptive", params.adaptive},
          {"threshold", params.adapt.threshold},
          {"coarsen_fraction", params.adapt.coarsen_fraction},
          {"max_levels", max_levels},
          {"finest_spacing", finest_spacing},
          {"adapt_interval", params.adapt_interval},
          {"indicator", indicator},
          {"method", method_json(params.method, *make_engine(params.method, dim))},
          {"time", time_json(params.time, params.time.dt)},
          {"out", params.out.string()}};
}

// Marches from clock.t to the last output time, as the record's solve phase (timed, a failure
// recorded). saves: the run's checkpoint times.
void march_front(RunRecord& record, const FrontMarch& march, const FrontSteps& steps,
                 AdaptiveClock& clock, CheckpointSchedule& saves);

}  // namespace meshfree
