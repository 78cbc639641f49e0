// The --grading option of the cases on tensor grids (natconv, cavity): uniform or the
// Chebyshev-like layout of paper eq 12 (adapt/graded_layouts.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "adapt/graded_layouts.hpp"

namespace meshfree::cli {

inline void add_grading_option(CLI::App& sub, Grading& grading) {
  const std::map<std::string, Grading> names{{"uniform", Grading::Uniform},
                                             {"chebyshev", Grading::Chebyshev}};
  sub.add_option("--grading", grading,
                 "Node layout: uniform | chebyshev (paper eq 12, finer at the walls)")
      ->transform(CLI::CheckedTransformer(names))
      ->default_str(grading_name(grading));
}

}  // namespace meshfree::cli
