#pragma once
// Reads the reference CSV files in tests/data (header line, then comma-separated rows).

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef DIPOLE_TEST_DATA_DIR
#error "DIPOLE_TEST_DATA_DIR must name tests/data"
#endif

namespace dipole::test {

/// One row: the text of every column, by header name.
struct csv_row {
  std::map<std::string, std::string> cells;
  const std::string& text(const std::string& column) const {
    const auto it = cells.find(column);
    if (it == cells.end()) throw std::runtime_error("no column " + column);
    return it->second;
  }
  /// The column as a double, parsed with strtod (correctly rounded on glibc).
  double number(const std::string& column) const {
    const std::string& s = text(column);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0') throw std::runtime_error("not a number: " + s);
    return v;
  }
};

/// The cells of one line; a trailing '\r' (a file with CRLF line ends) is not part of the last.
inline std::vector<std::string> split_csv_line(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

/// Every row of tests/data/<name>. Throws if the file is missing or a row is ragged.
inline std::vector<csv_row> read_reference_csv(const std::string& name) {
  const std::string path = std::string(DIPOLE_TEST_DATA_DIR) + "/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_line(line);
  std::vector<csv_row> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_csv_line(line);
    if (cells.size() != header.size()) throw std::runtime_error("ragged row in " + path);
    csv_row row;
    for (std::size_t k = 0; k < cells.size(); ++k) row.cells[header[k]] = cells[k];
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace dipole::test
