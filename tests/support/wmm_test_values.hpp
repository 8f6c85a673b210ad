#pragma once
// Reads NOAA's WMM test-value files (tests/data/wmm2025_testvalues_visible.txt): '#' comment
// lines, then rows of 18 whitespace-separated numbers (see tests/data/PROVENANCE.md).

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef DIPOLE_TEST_DATA_DIR
#error "DIPOLE_TEST_DATA_DIR must name tests/data"
#endif

namespace dipole::test {

/// One row, in the file's units: years, km, degrees, nT, deg/yr and nT/yr.
struct wmm_test_value {
  double year, height_km, lat_deg, lon_deg;
  double D_deg, I_deg, H_nT, X_nT, Y_nT, Z_nT, F_nT;
  double dD_deg_yr, dI_deg_yr, dH_nT_yr, dX_nT_yr, dY_nT_yr, dZ_nT_yr, dF_nT_yr;
  std::string line;  ///< the row as written, for failure messages
};

/// Every row of the file: blank and '#' lines skipped, CRLF accepted, any run of blanks or tabs
/// between numbers; a row without exactly 18 numbers throws (a format this reader does not know).
inline std::vector<wmm_test_value> read_wmm_test_values(const std::string& file) {
  std::ifstream in(std::string(DIPOLE_TEST_DATA_DIR) + "/" + file);
  if (!in) throw std::runtime_error("cannot open " + file);
  std::vector<wmm_test_value> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> v;
    std::string token;
    while (fields >> token) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0') throw std::runtime_error("not a number: " + line);
      v.push_back(x);
    }
    if (v.size() != 18) throw std::runtime_error("not 18 numbers: " + line);
    rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], v[12],
                    v[13], v[14], v[15], v[16], v[17], line});
  }
  return rows;
}

}  // namespace dipole::test
