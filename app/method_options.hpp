// Command-line options shared by every subcommand: the method and its parameters (SPEC §2-4),
// the thread count and the output directory.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>

#include "core/engine_registry.hpp"

namespace meshfree::cli {

// Method-parameter options; with_method adds --method, --kernel and --rbf-support too (the
// derivative study fixes those through its method labels instead).
struct MethodOptions {
  MethodParams params;
  std::string kernel = "W4", form = "joint", grad_h = "auto", shape = "axes";
  // Starts from a case's own defaults (e.g. rbf-fd for the cavity).
  void init_from(const MethodParams& defaults);
  void add_to(CLI::App& app, bool with_method);
  MethodParams resolve() const;  // InputError on bad names or ranges
};

void add_common_options(CLI::App& app, std::filesystem::path& out, int& threads);
void apply_threads(int threads);  // InputError unless threads >= 0 (0: OpenMP's default)

}  // namespace meshfree::cli
