#pragma once
// An independent reader of data/igrf14coeffs.txt for tests: the generated header is checked
// against the release table itself, and expected coefficients come from the table's text,
// not from the code under test.

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#ifndef DIPOLE_IGRF_TABLE
#error "DIPOLE_IGRF_TABLE must name data/igrf14coeffs.txt"
#endif

namespace dipole::test {

/// One row of the table: 'g' or 'h', n, m, the 26 epoch values [nT] and the SV [nT/yr].
struct igrf_table_row {
  char kind;
  int n, m;
  std::vector<long double> values_nT;  // 1900.0, 1905.0, ..., 2025.0
  long double sv_nT_per_year;
};

/// Every data row of data/igrf14coeffs.txt, keyed by (kind, n, m). Throws on a malformed row.
inline std::map<std::tuple<char, int, int>, igrf_table_row> read_igrf_table() {
  std::ifstream in(DIPOLE_IGRF_TABLE);
  if (!in) throw std::runtime_error("cannot open " DIPOLE_IGRF_TABLE);
  std::map<std::tuple<char, int, int>, igrf_table_row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || (line[0] != 'g' && line[0] != 'h') || line.rfind("g/h", 0) == 0) continue;
    std::istringstream ss(line);
    std::string kind, token;
    igrf_table_row row{};
    ss >> kind >> row.n >> row.m;
    row.kind = kind.at(0);
    std::vector<long double> all;
    while (ss >> token) all.push_back(std::strtold(token.c_str(), nullptr));
    if (all.size() != 27) throw std::runtime_error("bad row: " + line);
    row.sv_nT_per_year = all.back();
    all.pop_back();
    row.values_nT = all;
    rows[{row.kind, row.n, row.m}] = row;
  }
  if (rows.size() != 195) throw std::runtime_error("expected 195 rows");
  return rows;
}

}  // namespace dipole::test
