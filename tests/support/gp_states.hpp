#pragma once
// The GP readers' tests' oracle: python-sgp4's states of the four made-up sets of
// tests/data/gp_omm_states.csv (tests/data/gen_gp_omm.py), and the comparison of the sets a
// reader returns against them.

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/io/gp_fields.hpp"
#include "dipole/sgp4.hpp"
#include "support/catch.hpp"

namespace dipole::test {

/// The bytes of tests/data/NAME.
inline std::string data(const std::string& name) {
  std::ifstream in(std::string(DIPOLE_TEST_DATA_DIR) + "/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct reference_state {
  double t_min;
  double r[3], v[3];
};

/// python-sgp4's states by catalogue number, and the TLE lines of the LEO.
inline std::map<std::uint32_t, std::vector<reference_state>> reference(
    std::vector<std::string>& tle) {
  std::istringstream in(data("gp_omm_states.csv"));
  std::map<std::uint32_t, std::vector<reference_state>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      tle.push_back(line.substr(2));
      continue;
    }
    if (line.rfind("norad", 0) == 0) continue;
    std::istringstream row(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    REQUIRE(v.size() == 8);
    out[std::uint32_t(v[0])].push_back({v[1], {v[2], v[3], v[4]}, {v[5], v[6], v[7]}});
  }
  return out;
}

/// The worst position [km] and velocity [km/s] differences of the sets' states from python-sgp4.
inline void compare(const std::vector<dipole::io::gp_record>& sets) {
  std::vector<std::string> tle;
  const auto ref = reference(tle);
  REQUIRE(sets.size() == 4);
  REQUIRE(ref.size() == 4);
  for (const auto& rec : sets) {
    const dipole::gp_elements& g = rec.elements;
    INFO("NORAD_CAT_ID " << g.catalog_number);
    REQUIRE(ref.count(g.catalog_number) == 1);
    const auto e = dipole::sgp4_elements_of(g);
    REQUIRE(e.error.ok());
    const dipole::sgp4 sat(e.value);
    double worst_r = 0, worst_v = 0;
    for (const reference_state& s : ref.at(g.catalog_number)) {
      const dipole::sgp4_result r = sat.propagate_s(s.t_min * 60.0);
      REQUIRE(r.error.ok());
      for (int i = 0; i < 3; ++i) {
        worst_r = std::fmax(worst_r, std::fabs(r.value.position_m[i] / 1000.0 - s.r[i]));
        worst_v = std::fmax(worst_v, std::fabs(r.value.velocity_m_s[i] / 1000.0 - s.v[i]));
      }
    }
    // The same algorithm in doubles; python-sgp4's epoch (datetime seconds / 86400) and its
    // unit conversions round differently from ours by a few ulp, far below 1 mm and 1 nm/s.
    CHECK(worst_r < 1e-6);
    CHECK(worst_v < 1e-9);
  }
}

}  // namespace dipole::test
