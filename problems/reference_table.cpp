#include "problems/reference_table.hpp"

#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace meshfree {

CenterlineTable read_centerline_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read reference table " + path.string() + " (see --reference-dir)");
  CenterlineTable t;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (t.source.empty()) t.source = line.substr(line.find_first_not_of("# "));
      continue;
    }
    if (!header) {
      header = true;  // y,u,x,v
      continue;
    }
    std::stringstream ss(line);
    std::string cell;
    double vals[4];
    for (double& val : vals) {
      if (!std::getline(ss, cell, ',')) throw RunError("malformed reference row in " + path.string() + ": " + line);
      val = std::stod(cell);
    }
    t.y.push_back(vals[0]);
    t.u.push_back(vals[1]);
    t.x.push_back(vals[2]);
    t.v.push_back(vals[3]);
  }
  if (t.y.empty()) throw RunError("reference table " + path.string() + " has no rows");
  return t;
}

ReferenceRows read_reference_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read reference table " + path.string() + " (see --reference-dir)");
  ReferenceRows t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (t.source.empty()) t.source = line.substr(line.find_first_not_of("# "));
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (t.header.empty()) {
      t.header = cells;
    } else {
      if (cells.size() != t.header.size()) throw RunError("malformed reference row in " + path.string() + ": " + line);
      t.rows.push_back(cells);
    }
  }
  if (t.rows.empty()) throw RunError("reference table " + path.string() + " has no rows");
  return t;
}

std::size_t ReferenceRows::column(const std::string& name) const {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  throw RunError("reference table (" + source + ") has no column " + name);
}

double ReferenceRows::number(std::size_t row, const std::string& name) const {
  return std::stod(rows.at(row).at(column(name)));
}

std::filesystem::path reference_directory() { return MESHFREE_REFERENCE_DIR; }

}  // namespace meshfree
