// add_case: registers one subcommand of a case with the options every case shares (the method
// and its parameters, the time loop for time-dependent cases, --threads, --out) plus its own,
// and returns the runner that resolves and validates them, then calls the case's run function.
#pragma once

#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/method_options.hpp"
#include "app/time_options.hpp"

namespace meshfree::cli {

// Params must have members out, method (MethodParams) when Method is true and time when Time is.
template <class Params, bool Time, bool Method = true, class AddOwn, class Run>
Runner add_case(CLI::App& app, const std::string& name, const std::string& description,
                AddOwn add_own, Run run) {
  auto* sub = app.add_subcommand(name, description);
  struct State {
    Params params;
    MethodOptions method;
    TimeOptions time;
    CommonOptions common;
  };
  auto st = std::make_shared<State>();
  add_own(*sub, st->params);
  if constexpr (Method) {
    st->method.init_from(st->params.method);
    st->method.add_to(*sub, true);
  }
  if constexpr (Time) st->time.add_to(*sub, st->params.time);
  if constexpr (requires { st->params.checkpoint; })
    add_checkpoint_options(*sub, st->params.checkpoint);
  add_common_options(*sub, st->params.out, st->common);
  Runner runner;
  runner.prepare = [sub, st]() {
    if (!sub->parsed()) return;
    resolve_common_options(*sub, st->common, st->params);
    if constexpr (Method) st->params.method = st->method.resolve();
    if constexpr (Time) st->time.resolve(st->params.time);
    st->params.validate();
  };
  runner.run = [sub, st, run]() {
    if (sub->parsed()) run(st->params);
  };
  return runner;
}

}  // namespace meshfree::cli
