// The frame every case driver runs in: its process group, its summary.json (RunRecord), its
// validated parameters and the lock of its output folder, and at the end the run's true status.
// run_case(name, params, steps) is the one prologue and epilogue of the drivers: the steps get a
// CaseRun; when they return, the summary says "ok" (and is the result's, if it keeps one); when
// anything they call throws, it says "failed" (or "interrupted") with the message before the error
// goes on. Invariant: a summary that was begun never stays "running" after the run has ended.
#pragma once

#include <petscsys.h>

#include <optional>
#include <string>

#include "core/parallel/distributed_block.hpp"
#include "output/output_lock.hpp"
#include "problems/common/run_record.hpp"

namespace meshfree {

class CaseRun {
 public:
  template <class Params>
  CaseRun(const std::string& case_name, const Params& params)
      : group_(PETSC_COMM_WORLD), record_(case_name, params.out, group_.is_root()) {
    params.validate();
    if (group_.is_root()) lock_.emplace(params.out);  // one run per folder (the first process's)
    record_.begin(params.run_config);
  }
  const ProcessGroup& group() const { return group_; }
  RunRecord& record() { return record_; }

 private:
  ProcessGroup group_;
  RunRecord record_;
  std::optional<OutputLock> lock_;
};

template <class Params, class Steps>
auto run_case(const std::string& case_name, const Params& params, Steps&& steps) {
  CaseRun run(case_name, params);
  try {
    auto result = steps(run);
    run.record().finish();
    if constexpr (requires { result.summary; }) result.summary = run.record().summary();
    return result;
  } catch (const std::exception& e) {
    run.record().end_with(e);
    throw;
  }
}

}  // namespace meshfree
