#include "problems/common/adaptive_march.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/interrupt.hpp"
#include "core/common/progress_display.hpp"
#include "problems/common/adaptive_schedule.hpp"

namespace meshfree {

void AdaptiveClock::save(Json& history, double segment_dt, bool stop_pending) const {
  history["t_adapt"] = t_adapt;
  history["passes"] = passes;
  history["largest_step"] = largest_step;
  history["segment_dt"] = segment_dt;
  history["stop_pending"] = stop_pending;
}

void AdaptiveClock::restore(const Checkpoint& checkpoint) {
  const Json& h = checkpoint.history;
  t_adapt = h.at("t_adapt").get<double>();
  passes = h.at("passes").get<int>();
  largest_step = h.at("largest_step").get<double>();
  resume_dt = h.at("segment_dt").get<double>();
  resume_pending = h.at("stop_pending").get<bool>();
  steps = checkpoint.step;
  t = checkpoint.time;
}

namespace {

void march_segments(const FrontMarch& march, const FrontSteps& steps, AdaptiveClock& clock,
                    CheckpointSchedule& saves) {
  const std::vector<double>& outputs = march.time.output_times;
  const std::vector<double> stops = adaptive_stops(outputs, march.adapt_interval, march.adaptive);
  ProgressDisplay progress(march.case_name, 0.0, outputs.back());
  for (double stop : stops) {
    const bool pending = clock.resume_pending && std::abs(stop - clock.t) < 1e-12;
    if (stop - clock.t < 1e-12 && !pending) continue;
    clock.resume_pending = false;
    // A checkpoint's step belongs to the segment a signal cut: it resumes that segment only.
    // After a pending stop the next segment chooses its step afresh, as the uninterrupted run
    // did there.
    if (pending) clock.resume_dt = 0.0;
    if (!pending) {
      progress.update(clock.t, clock.steps);
      const double dt = clock.resume_dt > 0.0 ? clock.resume_dt
                        : march.time.dt > 0.0 ? march.time.dt
                                              : steps.stable_step();
      clock.resume_dt = 0.0;
      TimeLoopParams segment = march.time;
      segment.physical = march.physical;
      segment.start_time = clock.t;
      segment.output_times = {stop};
      segment.sample_times.clear();
      segment.progress = false;
      segment.on_interrupt = [&](double at, long segment_steps) {
        // On the step that reached the stop, the stop's own work (adaptation, output) is left
        // to the restart, which does it before stepping on.
        const bool at_stop = std::abs(at - stop) < 1e-12;
        if (march.write_vtk && !(at_stop && is_output_time(outputs, stop))) steps.write_frame(at);
        steps.save_checkpoint(at, clock.steps + segment_steps, dt, at_stop);
      };
      const TimeLoopStats stats = steps.march_segment(segment, dt);
      clock.steps += stats.steps;
      clock.largest_step = std::max(clock.largest_step, stats.largest_step);
    }
    clock.t = stop;
    if (march.adaptive && stop >= clock.t_adapt + march.adapt_interval - 1e-12) {
      const AdaptiveClock before = clock;
      clock.t_adapt = stop;
      ++clock.passes;
      try {
        steps.adapt(stop);
      } catch (const Interrupted&) {
        // The pass left the nodes and the state as they were: the checkpoint holds them at
        // the stop, and the restart makes the stop's pass and output before stepping on.
        clock.t_adapt = before.t_adapt;
        clock.passes = before.passes;
        if (march.write_vtk && !is_output_time(outputs, stop)) steps.write_frame(stop);
        steps.save_checkpoint(stop, clock.steps, 0.0, true);
        throw;
      }
    }
    if (is_output_time(outputs, stop)) {
      progress.clear();
      steps.write_output(stop);
    }
    if (saves.due(stop)) steps.save_checkpoint(stop, clock.steps, 0.0, false);
  }
}

}  // namespace

void march_front(RunRecord& record, const FrontMarch& march, const FrontSteps& steps,
                 AdaptiveClock& clock, CheckpointSchedule& saves) {
  record.run([&] {
    march_segments(march, steps, clock, saves);
    return 0;
  });
}

}  // namespace meshfree
