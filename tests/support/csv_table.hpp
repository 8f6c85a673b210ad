#pragma once
// A CSV the apps wrote, read back by column name: the header's names, then every row's cells.

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "support/catch.hpp"

namespace dipole::test {

/// The cells of one CSV line; a trailing ',' gives a last, empty cell (reference_csv.hpp's
/// split_csv_line drops it and a trailing '\r').
inline std::vector<std::string> csv_line_cells(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string x;
  while (std::getline(ss, x, ',')) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

struct table {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  /// The index of the column `name` (a failed REQUIRE if there is none).
  std::size_t col(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    REQUIRE(it != names.end());
    return std::size_t(it - names.begin());
  }
  /// The number in row `row` of the column `name`.
  double at(std::size_t row, const std::string& name) const {
    return std::strtod(rows[row][col(name)].c_str(), nullptr);
  }
};

/// A header line, then rows.
inline table parse_csv(const std::string& text) {
  table t;
  std::istringstream in(text);
  std::string line;
  if (std::getline(in, line)) t.names = csv_line_cells(line);
  while (std::getline(in, line)) t.rows.push_back(csv_line_cells(line));
  return t;
}

}  // namespace dipole::test
