// Command-line options of the explicit time loop shared by the time-dependent cases.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/time/time_loop.hpp"

namespace meshfree::cli {

struct TimeOptions {
  std::string scheme = "rk3";
  std::string times;  // --times as given
  CLI::Option* times_option = nullptr;
  void add_to(CLI::App& app, TimeLoopParams& p);
  void resolve(TimeLoopParams& p) const;  // InputError on a bad scheme name
};

// "0.01,0.05" from {0.01, 0.05}, and back; parse_times throws InputError naming --times on an
// empty or non-decimal entry.
std::string join_times(const std::vector<double>& times);
std::vector<double> parse_times(const std::string& text);

}  // namespace meshfree::cli
