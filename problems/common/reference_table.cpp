#include "problems/common/reference_table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/common/errors.hpp"

namespace meshfree {

namespace {

// One decimal number filling the whole cell; anything else is a bad table (the user's
// --reference-dir), named with its file, line and cell.
double table_number(const std::string& cell, const std::filesystem::path& path, long line_no) {
  const std::size_t first = cell.find_first_not_of(" \t\r");
  const std::size_t last = cell.find_last_not_of(" \t\r");
  const std::string text = first == std::string::npos ? "" : cell.substr(first, last - first + 1);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) ||
      text.find_first_of("xXpP") != std::string::npos)
    throw InputError("reference table " + path.string() + " line " + std::to_string(line_no) +
                     ": '" + text + "' is not a finite decimal number (see --reference-dir)");
  return v;
}

}  // namespace

CenterlineTable read_centerline_table(const std::filesystem::path& path) {
  const ReferenceRows table = read_reference_rows(path);
  if (table.header.size() < 4)
    throw InputError("reference table " + path.string() +
                     ": fewer than 4 columns (y,u,x,v) (see --reference-dir)");
  CenterlineTable t;
  t.source = table.source;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& cells = table.rows[r];
    t.y.push_back(table_number(cells[0], path, table.lines[r]));
    t.u.push_back(table_number(cells[1], path, table.lines[r]));
    t.x.push_back(table_number(cells[2], path, table.lines[r]));
    t.v.push_back(table_number(cells[3], path, table.lines[r]));
  }
  return t;
}

ReferenceRows read_reference_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot read reference table " + path.string() + " (see --reference-dir)");
  ReferenceRows t;
  t.path = path;
  std::string line;
  long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.size() > 100000 || line_no > 10'000'000)
      throw InputError(
          "reference table " + path.string() + " line " + std::to_string(line_no) +
          ": not a reference table (line too long or too many lines; see --reference-dir)");
    if (line.empty()) continue;
    if (line[0] == '#') {
      const std::size_t text = line.find_first_not_of("# ");
      if (t.source.empty() && text != std::string::npos) t.source = line.substr(text);
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (t.header.empty()) {
      t.header = cells;
    } else {
      if (cells.size() != t.header.size())
        throw InputError("reference table " + path.string() + " line " + std::to_string(line_no) +
                         ": " + std::to_string(cells.size()) + " columns where the header has " +
                         std::to_string(t.header.size()) + " (see --reference-dir)");
      t.rows.push_back(cells);
      t.lines.push_back(line_no);
    }
  }
  if (t.rows.empty())
    throw InputError("reference table " + path.string() + " has no rows (see --reference-dir)");
  return t;
}

std::size_t ReferenceRows::column(const std::string& name) const {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  throw InputError("reference table " + path.string() + " has no column " + name +
                   " (see --reference-dir)");
}

double ReferenceRows::number(std::size_t row, const std::string& name) const {
  return table_number(rows.at(row).at(column(name)), path, lines.at(row));
}

std::filesystem::path reference_directory() { return MESHFREE_REFERENCE_DIR; }

}  // namespace meshfree
