// CsvTable: a table with a header line, written atomically. Numbers keep 12 significant
// digits; text cells are written as they are (no commas allowed in them).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

namespace meshfree {

class CsvTable {
 public:
  using Cell = std::variant<double, long long, std::string>;
  explicit CsvTable(std::vector<std::string> header, std::vector<std::string> comments = {});

  void add_row(std::vector<Cell> row);  // throws if the width differs from the header
  std::size_t rows() const { return rows_.size(); }
  std::string str() const;
  void write(const std::filesystem::path& path) const;
  // The rows, exactly (for checkpoints): each row an array of numbers and strings.
  nlohmann::ordered_json rows_json() const;
  void set_rows_json(const nlohmann::ordered_json& rows);  // RunError on a row of the wrong width

 private:
  std::vector<std::string> header_, comments_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace meshfree
