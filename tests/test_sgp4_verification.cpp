// SGP4/SDP4 against Vallado's verification set (tests/data/SGP4-VER.TLE and its expected output
// tests/data/tcppver.out, PROVENANCE.md): every case at every listed time, and the cases that
// stop early stop with the published error code.

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "support/catch.hpp"

namespace {

// The verification file's own tolerance: tcppver.out prints 8 decimals of km and 9 of km/s, and
// python-sgp4 (the reference port) holds itself to 2e-7 km and 2e-7 km/s against it.
constexpr double position_tolerance_km = 2e-7;
constexpr double velocity_tolerance_km_s = 2e-7;

struct tle_case {
  std::string line1, line2;
  double start_min = 0, stop_min = 0, step_min = 0;
};

struct expected_line {
  double t_min;
  double r_km[3];
  double v_km_s[3];
};

struct expected_record {
  unsigned catalog = 0;
  std::vector<expected_line> lines;
};

std::vector<tle_case> read_tle_cases() {
  std::ifstream in(std::string(DIPOLE_TEST_DATA_DIR) + "/SGP4-VER.TLE");
  REQUIRE(in.good());
  std::vector<tle_case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("1 ", 0) != 0) continue;
    tle_case c;
    c.line1 = line.substr(0, 69);
    REQUIRE(std::getline(in, line));
    // Columns 70 on of line 2 give the start, stop and step of the listed times [min].
    c.line2 = line.substr(0, 69);
    std::istringstream times(line.substr(69));
    times >> c.start_min >> c.stop_min >> c.step_min;
    REQUIRE(!times.fail());
    cases.push_back(c);
  }
  return cases;
}

std::vector<expected_record> read_expected() {
  std::ifstream in(std::string(DIPOLE_TEST_DATA_DIR) + "/tcppver.out");
  REQUIRE(in.good());
  std::vector<expected_record> records;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("xx") != std::string::npos) {
      expected_record r;
      r.catalog = static_cast<unsigned>(std::stoul(line));
      records.push_back(r);
      continue;
    }
    REQUIRE(!records.empty());
    std::istringstream fields(line);
    expected_line e{};
    fields >> e.t_min >> e.r_km[0] >> e.r_km[1] >> e.r_km[2] >> e.v_km_s[0] >> e.v_km_s[1] >>
        e.v_km_s[2];
    REQUIRE(!fields.fail());
    records.back().lines.push_back(e);
  }
  return records;
}

// The times the verification driver visits: 0, then start..stop by step (0 not repeated),
// then stop itself if the steps miss it (as python-sgp4's tests document the driver).
std::vector<double> schedule(const tle_case& c) {
  std::vector<double> times{0.0};
  double t = c.start_min;
  while (t <= c.stop_min) {
    if (!(t == 0.0 && c.start_min == 0.0)) times.push_back(t);
    t += c.step_min;
  }
  if (t - c.stop_min < c.step_min - 1e-6) times.push_back(c.stop_min);
  return times;
}

// Cases that stop early, with the code the reference port (python-sgp4 2.15, pure Python, run
// outside this project) reports there; tcppver.out ends their listing before that time.
// Keyed by catalogue number and start time (20413 appears twice).
const std::map<std::pair<unsigned, double>, int>& expected_failures() {
  static const std::map<std::pair<unsigned, double>, int> m{
      {{22312, 54.2028672}, 1},  // mean eccentricity < -0.001 (heavy drag)
      {{28350, 0.0}, 1},         // mean eccentricity < -0.001
      {{28872, 0.0}, 6},         // decayed (sub-orbital, perigee -51 km)
      {{29141, 0.0}, 6},         // decayed
      {{33333, 0.0}, 4},         // semi-latus rectum < 0
      {{33334, 0.0}, 3},         // perturbed eccentricity out of [0, 1] at the epoch
      {{20413, 1844000.0}, 6},   // decayed, 3.5 years on
  };
  return m;
}

// TLEs of the set edited by hand to provoke errors, whose checksums were not updated.
bool checksum_known_bad(unsigned catalog) {
  return catalog == 33333 || catalog == 33334 || catalog == 33335;
}

}  // namespace

TEST_CASE("SGP4 reproduces Vallado's verification set (WGS-72, improved mode)") {
  const std::vector<tle_case> cases = read_tle_cases();
  const std::vector<expected_record> records = read_expected();
  REQUIRE(cases.size() == 33);
  REQUIRE(records.size() == cases.size());

  double worst_r_km = 0, worst_v_km_s = 0;
  unsigned worst_r_catalog = 0, worst_v_catalog = 0;
  double worst_r_t = 0, worst_v_t = 0;
  std::size_t compared = 0, deep = 0;
  const expected_line* previous_line = nullptr;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const tle_case& c = cases[i];
    const expected_record& rec = records[i];
    INFO("catalogue " << rec.catalog);

    dipole::tle elements;
    dipole::tle_parse_options strict;
    const dipole::tle_error strict_error = dipole::parse_tle(c.line1, c.line2, elements, strict);
    if (checksum_known_bad(rec.catalog)) {
      CHECK(strict_error.problem == dipole::tle_problem::checksum);
      dipole::tle_parse_options lax;
      lax.verify_checksum = false;
      REQUIRE(dipole::parse_tle(c.line1, c.line2, elements, lax).ok());
    } else {
      REQUIRE(strict_error.ok());
    }
    REQUIRE(elements.catalog_number == rec.catalog);

    const dipole::sgp4 sat(elements);
    if (sat.deep_space()) ++deep;
    const std::vector<double> times = schedule(c);
    const auto failure = expected_failures().find({rec.catalog, c.start_min});

    // A case that fails at the epoch is listed as a copy of the previous case's last line.
    if (failure != expected_failures().end() && rec.lines.size() == 1 && previous_line &&
        rec.lines[0].r_km[0] == previous_line->r_km[0]) {
      const dipole::sgp4_result r = sat.propagate_minutes(0.0);
      CHECK(static_cast<int>(r.error.problem) == failure->second);
      continue;
    }

    REQUIRE(rec.lines.size() <= times.size());
    for (std::size_t k = 0; k < rec.lines.size(); ++k) {
      const expected_line& e = rec.lines[k];
      INFO("t = " << e.t_min << " min");
      REQUIRE(std::fabs(e.t_min - times[k]) < 1e-7);  // the file lists the schedule's times
      const dipole::sgp4_result r = sat.propagate_minutes(times[k]);
      REQUIRE(r.ok());
      for (int j = 0; j < 3; ++j) {
        const double dr = std::fabs(r.value.position_m[j] / 1000.0 - e.r_km[j]);
        const double dv = std::fabs(r.value.velocity_m_s[j] / 1000.0 - e.v_km_s[j]);
        if (dr > worst_r_km) {
          worst_r_km = dr;
          worst_r_catalog = rec.catalog;
          worst_r_t = e.t_min;
        }
        if (dv > worst_v_km_s) {
          worst_v_km_s = dv;
          worst_v_catalog = rec.catalog;
          worst_v_t = e.t_min;
        }
        CHECK(dr < position_tolerance_km);
        CHECK(dv < velocity_tolerance_km_s);
      }
      ++compared;
    }
    previous_line = &rec.lines.back();

    if (rec.lines.size() < times.size()) {
      // The listing stops early: the next scheduled time fails with the published code.
      REQUIRE(failure != expected_failures().end());
      const dipole::sgp4_result r = sat.propagate_minutes(times[rec.lines.size()]);
      CHECK(static_cast<int>(r.error.problem) == failure->second);
    } else {
      CHECK(failure == expected_failures().end());
    }
  }
  CHECK(compared == 666);  // every data line of the file but 33334's placeholder
  CHECK(deep > 10);
  WARN("worst |dr| = " << worst_r_km << " km (" << worst_r_catalog << " at " << worst_r_t
                       << " min), worst |dv| = " << worst_v_km_s << " km/s (" << worst_v_catalog
                       << " at " << worst_v_t << " min) over " << compared << " states");
}
