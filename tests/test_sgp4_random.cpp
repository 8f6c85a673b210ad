// SGP4/SDP4 against the reference port python-sgp4 on random element sets of every orbit class,
// four configurations (WGS-72 improved and afspc, WGS-84, WGS-72 "old"), -1440..+1440 min.
// The expected states were computed outside this project by tests/data/gen_sgp4_cases.py
// (tests/data/PROVENANCE.md).

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "support/catch.hpp"
#include "support/reference_csv.hpp"
#include "support/sgp4_random_cases.hpp"

namespace {

// A regression bound, not a derived one: the same formulas in double evaluated in another order
// (python-sgp4 on the same glibc libm) differ by rounding that the Kepler iteration and the deep-
// space resonance integration amplify by factors no closed form bounds. Measured worst 3.2e-10 km
// and 1.8e-13 km/s (x86-64); the bound is that times 30 (room for a libm whose sin/cos differ by
// an ulp), still 100x below the 1e-6 km, so a wrong term or coefficient (>= 1e-6
// relative, i.e. >= 7e-3 km) fails it while rounding does not.
constexpr double python_sgp4_position_tolerance_km = 1e-8;
constexpr double python_sgp4_velocity_tolerance_km_s = 1e-11;

}  // namespace

TEST_CASE("SGP4 matches python-sgp4 on random LEO, MEO, HEO, Molniya and GEO element sets") {
  const auto rows = dipole::test::read_reference_csv("sgp4_random_cases.csv");
  REQUIRE(rows.size() == 2080);
  std::map<std::string, double> worst_r_km, worst_v_km_s;
  std::size_t deep = 0, lyddane = 0;
  for (const auto& row : rows) {
    INFO(row.text("case") << " " << row.text("gravity") << " " << row.text("mode")
                          << " t = " << row.text("t_min"));
    dipole::tle elements;
    REQUIRE(dipole::parse_tle(row.text("line1"), row.text("line2"), elements).ok());
    const dipole::sgp4 sat(elements, dipole::test::sgp4_options_of(row));
    const dipole::sgp4_result r = sat.propagate_minutes(row.number("t_min"));
    REQUIRE(static_cast<int>(r.error.problem) == static_cast<int>(row.number("error")));
    if (!r.ok()) continue;
    if (sat.deep_space()) ++deep;
    if (sat.deep_space() && elements.inclination_rad < 0.2) ++lyddane;
    const std::string cls = row.text("class");
    const char* axes[3] = {"x", "y", "z"};
    for (int j = 0; j < 3; ++j) {
      const double dr =
          std::fabs(r.value.position_m[j] / 1000.0 - row.number(std::string(axes[j]) + "_km"));
      const double dv = std::fabs(r.value.velocity_m_s[j] / 1000.0 -
                                  row.number(std::string("v") + axes[j] + "_km_s"));
      CHECK(dr < python_sgp4_position_tolerance_km);
      CHECK(dv < python_sgp4_velocity_tolerance_km_s);
      worst_r_km[cls] = std::max(worst_r_km[cls], dr);
      worst_v_km_s[cls] = std::max(worst_v_km_s[cls], dv);
    }
  }
  CHECK(deep > 600);   // the deep-space classes are exercised ...
  CHECK(lyddane > 0);  // ... including the low-inclination (Lyddane) branch
  for (const auto& [cls, dr] : worst_r_km) {
    WARN(cls << ": worst |dr| = " << dr << " km, |dv| = " << worst_v_km_s[cls] << " km/s");
  }
}
