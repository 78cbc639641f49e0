// The output options every case's parameters share (their base): the run's folder, the VTK
// cells, the effective options (written as run.toml, so that --config repeats the run) and
// whether the VTK series is written.
#pragma once

#include <filesystem>
#include <string>
#include <utility>

#include "output/vtk_series_writer.hpp"

namespace meshfree {

struct RunOutput {
  explicit RunOutput(std::filesystem::path folder) : out(std::move(folder)) {}
  std::filesystem::path out;                // --out
  VtkCells vtk_cells = VtkCells::Delaunay;  // --vtk-cells
  std::string run_config;                   // the effective options as TOML, <out>/run.toml
  bool write_vtk = true;                    // false: --no-vtk
};

}  // namespace meshfree
