// Command-line options of the explicit time loop shared by the time-dependent cases.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/time_loop.hpp"

namespace meshfree::cli {

struct TimeOptions {
  std::string scheme = "rk3";
  void add_to(CLI::App& app, TimeLoopParams& p);
  void resolve(TimeLoopParams& p) const;  // InputError on a bad scheme name
};

}  // namespace meshfree::cli
