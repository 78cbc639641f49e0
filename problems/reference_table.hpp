// Published cavity centreline tables (Ghia et al. 1982, Erturk et al. 2005), read from the CSV
// copies in problems/reference/: (y, u) on x = 0.5 and (x, v) on y = 0.5, lid moving in +x.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace meshfree {

struct CenterlineTable {
  std::string source;  // the first comment line
  std::vector<double> y, u, x, v;
};

CenterlineTable read_centerline_table(const std::filesystem::path& path);

// The directory of the reference tables shipped with the project.
std::filesystem::path reference_directory();

}  // namespace meshfree
