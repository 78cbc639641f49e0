#include "problems/common/steady_march.hpp"

#include "core/time/time_loop.hpp"
#include "problems/common/march_agreement.hpp"

namespace meshfree {

void SteadyMarchClock::save(Json& history) const {
  history["t"] = t;
  history["rate"] = rate;
  history["dt"] = dt;
  history["dt_min"] = dt_min;
  history["dt_max"] = dt_max;
  history["next_vtk"] = next_vtk;
  history["next_save"] = next_save;
  history["next_report"] = next_report;
  history["pressure_iterations"] = pressure_iterations;
}

void SteadyMarchClock::restore(const Checkpoint& checkpoint) {
  const Json& h = checkpoint.history;
  t = h.at("t").get<double>();
  rate = h.at("rate").get<double>();
  dt = h.at("dt").get<double>();
  dt_min = h.at("dt_min").get<double>();
  dt_max = h.at("dt_max").get<double>();
  next_vtk = h.at("next_vtk").get<double>();
  next_save = h.at("next_save").get<double>();
  next_report = h.at("next_report").get<double>();
  pressure_iterations = h.at("pressure_iterations").get<int>();
  steps = checkpoint.step;
}

bool march_to_steady_state(RunRecord& record, const SteadyMarch& march,
                           const SteadyMarchSteps& steps, SteadyMarchClock& clock) {
  const double unit = march.time_unit;
  bool steady = false;
  record.run([&] {
    ProgressDisplay progress(march.case_name, 0.0, march.max_time, march.steady_tol);
    while (clock.t < march.max_time * unit) {
      steps.step(clock);
      clock.t += clock.dt;
      ++clock.steps;
      const bool interrupted =
          checked_step([&] { steps.check(clock); }, march.agree, clock.steps, clock.t);
      steps.measure(clock);
      progress.update(clock.t / unit, clock.steps, clock.rate);
      if (clock.t >= clock.next_report) {
        progress.clear();
        steps.report(clock);
        clock.next_report += march.report_interval * unit;
      }
      if (clock.t >= clock.next_vtk * unit) {
        steps.write_vtk(clock.t);
        clock.next_vtk += march.vtk_interval;
      }
      if (clock.rate < march.steady_tol) {
        steady = true;
        break;
      }
      if (steps.after_step) steps.after_step(clock, progress);
      if (march.checkpoint_interval > 0.0 && clock.t >= clock.next_save * unit) {
        steps.save_checkpoint();
        while (clock.next_save * unit <= clock.t) clock.next_save += march.checkpoint_interval;
      }
      if (interrupted) {
        steps.write_vtk(clock.t);
        steps.save_checkpoint();
        throw_interrupted(("the " + march.case_name + " march").c_str(), clock.steps,
                          clock.t / unit);
      }
    }
    return 0;
  });
  return steady;
}

}  // namespace meshfree
