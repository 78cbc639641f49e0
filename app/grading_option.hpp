// The --grading option of the cases on tensor grids (natconv, cavity): uniform or the
// Chebyshev-like layout of paper eq 12 (adapt/graded_layouts.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "adapt/graded_layouts.hpp"
#include "app/choice_option.hpp"

namespace meshfree::cli {

inline void add_grading_option(CLI::App& sub, Grading& grading) {
  const std::map<std::string, Grading> names{{"uniform", Grading::Uniform},
                                             {"chebyshev", Grading::Chebyshev}};
  add_choice_option(sub, "--grading", grading, names,
                    "Node layout: uniform | chebyshev (paper eq 12, finer at the walls)");
}

}  // namespace meshfree::cli
