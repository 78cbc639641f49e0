// RunRecord: the summary.json of one run (output contract) — case, parameters,
// metrics, timings (setup, operator_build, solve, total) and status. A run that fails inside
// run() still writes its summary (status "failed" with the message) before the error goes on,
// so the output written so far stays valid and says how the run ended.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/parallel/distributed_block.hpp"
#include "core/time/time_loop.hpp"
#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/json_summary.hpp"

namespace meshfree {

class RunRecord {
 public:
  // writes: false on all but the first process of a distributed run (the record is kept, the
  // files are the first process's).
  RunRecord(std::string case_name, std::filesystem::path out, bool writes = true);

  Json& summary() { return summary_; }
  // Adds the time since the previous lap (or the start) to timings[name].
  void lap(const std::string& name);

  // Runs the solve phase, timed as "solve"; on a RunError writes the summary with status
  // "failed" ("interrupted" for a signal) and rethrows.
  template <class F>
  auto run(F&& solve) -> decltype(solve()) {
    try {
      auto r = solve();
      lap("solve");
      return r;
    } catch (const RunError& e) {
      lap("solve");
      fail(e);
      throw;
    } catch (const std::exception& e) {  // any other failure is a failed run too
      lap("solve");
      fail(RunError(e.what()));
      throw;
    }
  }
  // Writes summary.json with status "running" (once the folder exists) and, when given, the
  // effective options as run.toml (meshfree <case> --config <out>/run.toml repeats the run) and
  // as the summary's "options" (every option's value as a string).
  void begin(const std::string& run_config = {});
  void finish();  // status "ok", total time, writes summary.json
  // The run ended with this error: status "failed" ("interrupted" for a signal) and the message,
  // unless a failure was recorded already (the solve phase's, by run()).
  void end_with(const std::exception& error);

 private:
  void fail(const RunError& error);  // status "interrupted" for an Interrupted, else "failed"
  void write();
  using clock = std::chrono::steady_clock;
  std::filesystem::path out_;
  bool writes_ = true;
  Json summary_;
  clock::time_point start_, last_;
};

// This process's peak resident memory so far, in MB (0 if the system cannot say).
double peak_memory_mb();
// Every process's peak_memory_mb(), in process order, on every process (collective).
std::vector<double> process_peaks_mb(const ProcessGroup& group);
// summary.json's "processes" of a run at its end: count, every process's owned and halo nodes
// and, on more than one process, their peak memory (collective).
Json processes_json(const ProcessGroup& group, const DistributedBlock& block);

// The effective parameters of a method as the engine uses them.
Json method_json(const MethodParams& p, const WeightEngine& engine);
Json time_json(const TimeLoopParams& p, double dt);
// Says on stdout which checkpoint a run continues from (case, file, time, step, node count).
void print_restart(const std::string& case_name, const CheckpointParams& p, const Checkpoint& cp,
                   long nodes);
// summary.json's "checkpoint": the interval, and the checkpoint a restart continued from.
Json checkpoint_json(const CheckpointParams& p, const std::optional<Checkpoint>& restart);
// The time a restart continues from (where its frame series resumes); none without a restart.
std::optional<double> restart_time(const std::optional<Checkpoint>& restart);
// Records the longest step taken beside the step given (time["largest_step"]) and says on
// stderr when a given --dt was never taken because the stops came sooner.
void record_largest_step(Json& time, const TimeLoopParams& p, double largest_step);
// The time stepper's work: right-hand-side evaluations and, for IMEX, the stage solver, the
// matrices built (one per step size) and the linear solves and iterations.
Json stepper_json(const TimeStepper& stepper);
// The work of the steppers a run made and dropped (the adaptive cases make one per node set):
// retire() adds a stepper's counts and resets it.
struct StepperTally {
  long rhs_evaluations = 0, stage_solves = 0;
  void retire(std::unique_ptr<TimeStepper>& stepper);
  Json json() const {
    return {{"rhs_evaluations", rhs_evaluations}, {"stage_solves", stage_solves}};
  }
};

}  // namespace meshfree
