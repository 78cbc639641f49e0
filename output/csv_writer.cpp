#include "output/csv_writer.hpp"

#include <cstdio>
#include <sstream>
#include <variant>

#include "core/common/errors.hpp"
#include "output/atomic_file.hpp"

namespace meshfree {

CsvTable::CsvTable(std::vector<std::string> header, std::vector<std::string> comments)
    : header_(std::move(header)), comments_(std::move(comments)) {}

void CsvTable::add_row(std::vector<Cell> row) {
  if (row.size() != header_.size()) throw RunError("CsvTable: row width differs from the header");
  rows_.push_back(std::move(row));
}

nlohmann::ordered_json CsvTable::rows_json() const {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : rows_) {
    nlohmann::ordered_json r = nlohmann::ordered_json::array();
    for (const Cell& c : row) std::visit([&r](const auto& v) { r.push_back(v); }, c);
    rows.push_back(std::move(r));
  }
  return rows;
}

void CsvTable::set_rows_json(const nlohmann::ordered_json& rows) {
  rows_.clear();
  for (const auto& r : rows) {
    std::vector<Cell> row;
    for (const auto& c : r) {
      if (c.is_string())
        row.emplace_back(c.get<std::string>());
      else if (c.is_number_integer())
        row.emplace_back(c.get<long long>());
      else
        row.emplace_back(c.get<double>());
    }
    add_row(std::move(row));
  }
}

std::string CsvTable::str() const {
  std::ostringstream out;
  for (const auto& c : comments_) out << "# " << c << '\n';
  for (std::size_t k = 0; k < header_.size(); ++k) out << (k ? "," : "") << header_[k];
  out << '\n';
  char buf[64];
  for (const auto& row : rows_) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      if (k) out << ',';
      if (const double* d = std::get_if<double>(&row[k])) {
        std::snprintf(buf, sizeof buf, "%.12g", *d);
        out << buf;
      } else if (const long long* n = std::get_if<long long>(&row[k])) {
        out << *n;
      } else {
        out << std::get<std::string>(row[k]);
      }
    }
    out << '\n';
  }
  return out.str();
}

void CsvTable::write(const std::filesystem::path& path) const {
  write_text_atomically(path, str());
}

}  // namespace meshfree
