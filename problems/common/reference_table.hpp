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

// A published table as named columns of text cells (the first comment line is its source), for
// tables keyed by several columns such as de Vahl Davis (1983) and the paper's Table 1.
// A table that is not one (a cell that is no decimal number, a ragged row, a missing column)
// is the user's --reference-dir at fault: InputError naming the file and line.
struct ReferenceRows {
  std::filesystem::path path;
  std::string source;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<long> lines;  // the file's line number of each row
  // Column index by name; InputError naming the file when absent.
  std::size_t column(const std::string& name) const;
  double number(std::size_t row, const std::string& name) const;
};

ReferenceRows read_reference_rows(const std::filesystem::path& path);

// The directory of the reference tables shipped with the project.
std::filesystem::path reference_directory();

}  // namespace meshfree
