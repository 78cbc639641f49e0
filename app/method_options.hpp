// Command-line options shared by every subcommand: the method and its parameters (SPEC §2-4),
// the thread count and the output directory.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>

#include "core/weights/engine_registry.hpp"
#include "output/checkpoint.hpp"
#include "output/vtk_series_writer.hpp"

namespace meshfree::cli {

// Method-parameter options; with_method adds --method, --kernel and --rbf-support too (the
// derivative study fixes those through its method labels instead).
struct MethodOptions {
  MethodParams params;
  std::string kernel = "W4", form = "joint", grad_h = "auto", shape = "axes", laplacian = "auto";
  // Starts from a case's own defaults (e.g. rbf-fd for the cavity).
  void init_from(const MethodParams& defaults);
  void add_to(CLI::App& app, bool with_method);
  // InputError on bad names or ranges, and (with --method) on an option of another method set
  // away from its default: --kernel under --method rbf-fd is refused, not dropped.
  MethodParams resolve() const;

 private:
  MethodParams defaults_;
  bool with_method_ = false;
};

// --out, --threads and --vtk-cells (vtk_cells_from_name turns the name into VtkCells).
struct CommonOptions {
  int threads = 0;
  std::string vtk_cells = "delaunay";
};
void add_common_options(CLI::App& app, std::filesystem::path& out, CommonOptions& common);
// Applies --threads and sets the parameters' VTK cells and effective options (run.toml) from a
// parsed subcommand: the part of resolving every case shares.
template <class Params>
void resolve_common_options(const CLI::App& sub, const CommonOptions& common, Params& params);

// --config FILE on the main app (CLI11's TOML reader: a [heat] section with `n = 33`,
// `method = "rbf-fd"`), and the effective options of a parsed subcommand in that form, headed by
// the command that repeats the run.
void add_config_option(CLI::App& app);
std::string effective_config(const CLI::App& sub);
// InputError naming --config when its file has a [section] other than the case being run (the
// file of another case would otherwise set that case's options, unused, and run with defaults).
void require_config_sections(const CLI::App& app);
void apply_threads(int threads);

template <class Params>
void resolve_common_options(const CLI::App& sub, const CommonOptions& common, Params& params) {
  apply_threads(common.threads);
  params.vtk_cells = vtk_cells_from_name(common.vtk_cells);
  params.run_config = effective_config(sub);
}

// --checkpoint-interval and --restart (time-dependent cases).
void add_checkpoint_options(
    CLI::App& app, CheckpointParams& p);  // InputError unless threads >= 0 (0: OpenMP's default)

}  // namespace meshfree::cli
