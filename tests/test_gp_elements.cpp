// GP element sets (dipole/gp_elements.hpp): a TLE's fields carried over, SGP4 started from the
// element set as from the TLE, each refusal named, and SGP4's time since epoch in UTC days
// across the leap second of 2005-12-31 against python-sgp4 (tests/data/gp_leap_second_states.csv,
// tests/data/gen_gp_leap_second.py).

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/gp_elements.hpp"
#include "dipole/instant.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "support/catch.hpp"
#include "support/tle_lines.hpp"

namespace {

using dipole::test::iss1;
using dipole::test::iss2;
using dipole::test::iss_name;

using dipole::test::edited;

// Every field equal (memcmp would compare the padding too).
bool same_fields(const dipole::gp_elements& a, const dipole::gp_elements& b) {
  return std::strcmp(a.object_name, b.object_name) == 0 &&
         std::strcmp(a.international_designator, b.international_designator) == 0 &&
         a.catalog_number == b.catalog_number && a.classification == b.classification &&
         a.epoch.mjd == b.epoch.mjd && a.epoch.ps_of_day == b.epoch.ps_of_day &&
         a.mean_motion_rad_s == b.mean_motion_rad_s && a.eccentricity == b.eccentricity &&
         a.inclination_rad == b.inclination_rad && a.raan_rad == b.raan_rad &&
         a.arg_perigee_rad == b.arg_perigee_rad && a.mean_anomaly_rad == b.mean_anomaly_rad &&
         a.bstar_per_earth_radius == b.bstar_per_earth_radius &&
         a.mean_motion_dot_rad_s2 == b.mean_motion_dot_rad_s2 &&
         a.mean_motion_ddot_rad_s3 == b.mean_motion_ddot_rad_s3 &&
         a.element_set_number == b.element_set_number &&
         a.revolution_number == b.revolution_number && a.ephemeris_type == b.ephemeris_type &&
         a.theory == b.theory;
}

dipole::gp_elements iss_gp() {
  dipole::gp_elements g;
  REQUIRE(dipole::parse_tle(iss_name, iss1, iss2, g).ok());
  return g;
}

struct ver_case {
  std::string line1, line2;
};

// Every set of Vallado's verification file (columns 1-69; three carry hand-edited checksums).
std::vector<ver_case> verification_sets() {
  std::ifstream in(std::string(DIPOLE_TEST_DATA_DIR) + "/SGP4-VER.TLE");
  REQUIRE(in.good());
  std::vector<ver_case> out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("1 ", 0) != 0) continue;
    ver_case c{line.substr(0, 69), {}};
    REQUIRE(std::getline(in, line));
    c.line2 = line.substr(0, 69);
    out.push_back(c);
  }
  return out;
}

struct leap_row {
  std::string utc;
  double tsince_min;
  double state[6];  // km, km/s
};

struct leap_file {
  std::string line1, line2;
  std::vector<leap_row> rows;
};

leap_file read_leap_file() {
  std::ifstream in(std::string(DIPOLE_TEST_DATA_DIR) + "/gp_leap_second_states.csv");
  REQUIRE(in.good());
  leap_file f;
  std::string line;
  REQUIRE(std::getline(in, line));
  f.line1 = line.substr(2);
  REQUIRE(std::getline(in, line));
  f.line2 = line.substr(2);
  REQUIRE(std::getline(in, line));  // header
  while (std::getline(in, line)) {
    std::istringstream s(line);
    leap_row r{};
    std::string cell;
    REQUIRE(std::getline(s, r.utc, ','));
    REQUIRE(std::getline(s, cell, ','));
    r.tsince_min = std::stod(cell);
    REQUIRE(std::getline(s, cell, ','));
    REQUIRE(cell == "0");
    for (double& v : r.state) {
      REQUIRE(std::getline(s, cell, ','));
      v = std::stod(cell);
    }
    f.rows.push_back(r);
  }
  REQUIRE(f.rows.size() == 10);
  return f;
}

dipole::tai_instant utc_instant(const std::string& text) {
  dipole::tai_instant t;
  REQUIRE(dipole::parse_instant(text, dipole::time_scale::utc, {true, false}, t).ok());
  return t;
}

}  // namespace

TEST_CASE("A GP element set from a TLE holds the TLE's fields") {
  dipole::tle t;
  REQUIRE(dipole::parse_tle(iss_name, iss1, iss2, t).ok());
  const dipole::gp_elements g = iss_gp();
  CHECK(std::string(g.object_name) == "ISS (ZARYA)");
  CHECK(std::string(g.international_designator) == "1998-067A");  // TLE "98067A", year 98
  CHECK(g.catalog_number == 25544u);
  CHECK(g.classification == 'U');
  // 2008 day 264 = 2008-09-20 (MJD 54729), .51782528 day = 51782528 x 864 us exactly.
  CHECK(g.epoch.mjd == 54729);
  CHECK(g.epoch.ps_of_day == std::int64_t(51782528) * 864'000'000);
  // Every number is the TLE's own double: the same conversion, no second rounding.
  CHECK(g.mean_motion_rad_s == t.mean_motion_rad_s);
  CHECK(g.eccentricity == t.eccentricity);
  CHECK(g.inclination_rad == t.inclination_rad);
  CHECK(g.raan_rad == t.raan_rad);
  CHECK(g.arg_perigee_rad == t.arg_perigee_rad);
  CHECK(g.mean_anomaly_rad == t.mean_anomaly_rad);
  CHECK(g.bstar_per_earth_radius == t.bstar_per_earth_radius);
  CHECK(g.mean_motion_dot_rad_s2 == t.mean_motion_dot_rad_s2);
  CHECK(g.mean_motion_ddot_rad_s3 == t.mean_motion_ddot_rad_s3);
  CHECK(g.element_set_number == 292u);
  CHECK(g.revolution_number == 56353u);
  CHECK(g.ephemeris_type == 0);
  CHECK(g.theory == dipole::mean_element_theory::sgp4);
  CHECK(g.epoch_days_since_1950() == t.epoch_days_since_1950());
  // The exact epoch is the instant tle.hpp gives, and the text's.
  const dipole::tai_instant at = dipole::instant_of(g.epoch);
  const dipole::tai_instant text = utc_instant("2008-09-20T12:25:40.104192Z");
  CHECK(at.s == text.s);
  CHECK(at.ps == text.ps);
  CHECK(at.s == dipole::tle_epoch_instant(t).s);
  CHECK(at.ps == dipole::tle_epoch_instant(t).ps);

  // Two-line form and a block of text give the same set (without the name).
  dipole::gp_elements two, block;
  REQUIRE(dipole::parse_tle(iss1, iss2, two).ok());
  REQUIRE(dipole::parse_tle_text(iss1 + "\n" + iss2 + "\n", block).ok());
  CHECK(two.object_name[0] == '\0');
  CHECK(same_fields(two, block));
  dipole::gp_elements named = two;
  std::memcpy(named.object_name, "ISS (ZARYA)", 12);
  CHECK(same_fields(named, g));
  CHECK(same_fields(dipole::to_gp_elements(t), g));
  // A parse error is the TLE's, line and column.
  const dipole::tle_error e = dipole::parse_tle(iss1, iss2.substr(0, 60), two);
  CHECK(e.problem == dipole::tle_problem::line_length);
  CHECK(e.line == 2);
}

TEST_CASE("The designator in COSPAR form: the TLE's year rule, other text kept") {
  auto designator = [](const std::string& cols) {
    dipole::gp_elements g;
    REQUIRE(dipole::parse_tle(edited(iss1, 10, cols), iss2, g).ok());
    return std::string(g.international_designator);
  };
  CHECK(designator("58002B  ") == "1958-002B");    // 57..99 -> 19xx
  CHECK(designator("56123ABC") == "2056-123ABC");  // 00..56 -> 20xx, three piece letters
  CHECK(designator("        ") == "");             // blank: none
  CHECK(designator("5800B   ") == "5800B");        // not YYNNNP: as written
}

TEST_CASE("SGP4 from the GP element set gives the states of SGP4 from the TLE, bit for bit") {
  dipole::tle_parse_options lax;
  lax.verify_checksum = false;  // 33333..33335 were edited by hand
  int sets = 0;
  for (const ver_case& c : verification_sets()) {
    dipole::tle t;
    dipole::gp_elements g;
    REQUIRE(dipole::parse_tle(c.line1, c.line2, t, lax).ok());
    REQUIRE(dipole::parse_tle(c.line1, c.line2, g, lax).ok());
    const auto from_gp = dipole::sgp4_elements_of(g);
    REQUIRE(from_gp.ok());
    const dipole::sgp4_elements from_tle = dipole::sgp4_elements::from(t);
    CHECK(from_gp.value.epoch_days_since_1950 == from_tle.epoch_days_since_1950);
    CHECK(from_gp.value.mean_motion_rad_s == from_tle.mean_motion_rad_s);
    const dipole::sgp4 a(from_gp.value), b(t);
    for (double minutes = -1440.0; minutes <= 1440.0; minutes += 360.0) {
      const dipole::sgp4_result ra = a.propagate_minutes(minutes),
                                rb = b.propagate_minutes(minutes);
      CHECK(ra.error.problem == rb.error.problem);
      CHECK((ra.value.position_m == rb.value.position_m));
      CHECK((ra.value.velocity_m_s == rb.value.velocity_m_s));
    }
    ++sets;
  }
  CHECK(sets == 33);
}

TEST_CASE("Each refusal names its field: SGP4-XP, theory, catalogue number") {
  using P = dipole::gp_problem;
  SECTION("ephemeris type 4 (SGP4-XP) from the TLE's column 63") {
    dipole::gp_elements g;
    REQUIRE(dipole::parse_tle(edited(iss1, 63, "4"), iss2, g).ok());  // parsing keeps it
    CHECK(g.ephemeris_type == 4);
    const auto r = dipole::sgp4_elements_of(g);
    CHECK(r.error.problem == P::ephemeris_type_xp);
    CHECK(std::string(r.error.found) == "4");
    CHECK(std::string(dipole::to_string(r.error.problem)).find("SGP4-XP") != std::string::npos);
    CHECK(std::string(dipole::to_string(r.error.problem)).find("EPHEMERIS_TYPE") !=
          std::string::npos);
    g.ephemeris_type = 2;  // OMM's SGP4
    CHECK(dipole::sgp4_elements_of(g).ok());
    g.ephemeris_type = 10;
    CHECK(dipole::check(g).problem == P::ephemeris_type_range);
    CHECK(std::string(dipole::check(g).found) == "10");
    g.ephemeris_type = -1;
    CHECK(std::string(dipole::check(g).found) == "-1");
  }
  SECTION("a theory other than SGP4") {
    dipole::gp_elements g = iss_gp();
    g.theory = dipole::mean_element_theory::sgp4_xp;
    CHECK(dipole::sgp4_elements_of(g).error.problem == P::theory_sgp4_xp);
    CHECK(std::string(dipole::sgp4_elements_of(g).error.found) == "SGP4-XP");
    g.theory = dipole::mean_element_theory::other;
    CHECK(dipole::sgp4_elements_of(g).error.problem == P::theory_not_sgp4);
    CHECK(std::string(dipole::to_string(P::theory_not_sgp4)).find("MEAN_ELEMENT_THEORY") !=
          std::string::npos);
    CHECK(dipole::mean_element_theory_of("SGP4") == dipole::mean_element_theory::sgp4);
    CHECK(dipole::mean_element_theory_of("SGP/SGP4") == dipole::mean_element_theory::sgp4);
    CHECK(dipole::mean_element_theory_of("SGP4-XP") == dipole::mean_element_theory::sgp4_xp);
    CHECK(dipole::mean_element_theory_of("DSST") == dipole::mean_element_theory::other);
    CHECK(dipole::mean_element_theory_of("sgp4") == dipole::mean_element_theory::other);
  }
  SECTION("a catalogue number above nine digits") {
    dipole::gp_elements g = iss_gp();
    g.catalog_number = 999'999'999;
    CHECK(dipole::sgp4_elements_of(g).ok());
    g.catalog_number = 1'000'000'000;
    const auto r = dipole::sgp4_elements_of(g);
    CHECK(r.error.problem == P::catalog_number_range);
    CHECK(std::string(r.error.found) == "1000000000");
    CHECK(std::string(dipole::message(r.error).text) ==
          "NORAD_CAT_ID above 999999999; allowed: up to nine digits (found: 1000000000)");
    CHECK(std::string(dipole::to_string(r.error.problem)).find("NORAD_CAT_ID") !=
          std::string::npos);
  }
}

TEST_CASE("OMM metadata other than EARTH, TEME, UTC and SGP4 is refused by name") {
  using P = dipole::gp_problem;
  dipole::gp_metadata m;  // the defaults are what SGP4 takes
  CHECK(dipole::check(m).ok());
  m.mean_element_theory = "SGP/SGP4";
  CHECK(dipole::check(m).ok());

  auto refused = [](const dipole::gp_metadata& bad, P problem, const char* found,
                    const char* keyword) {
    const dipole::gp_error e = dipole::check(bad);
    CHECK(e.problem == problem);
    CHECK(std::string(e.found) == found);
    CHECK(std::string(dipole::to_string(e.problem)).find(keyword) != std::string::npos);
  };
  dipole::gp_metadata frame;
  frame.ref_frame = "GCRF";
  refused(frame, P::ref_frame_not_teme, "GCRF", "REF_FRAME");
  dipole::gp_metadata time;
  time.time_system = "TAI";
  refused(time, P::time_system_not_utc, "TAI", "TIME_SYSTEM");
  dipole::gp_metadata center;
  center.center_name = "MOON";
  refused(center, P::center_not_earth, "MOON", "CENTER_NAME");
  dipole::gp_metadata dsst;
  dsst.mean_element_theory = "DSST";
  refused(dsst, P::theory_not_sgp4, "DSST", "MEAN_ELEMENT_THEORY");
  dipole::gp_metadata xp;
  xp.mean_element_theory = "SGP4-XP";
  refused(xp, P::theory_sgp4_xp, "SGP4-XP", "SGP4-XP");
  // The one-line message names the value, unless to_string already does.
  CHECK(std::string(dipole::message(dipole::check(frame)).text) ==
        "REF_FRAME is not TEME (SGP4 elements are TEME); allowed: TEME (found: GCRF)");
  CHECK(std::string(dipole::message(dipole::check(dsst)).text) ==
        std::string(dipole::to_string(P::theory_not_sgp4)) + " (found: DSST)");
  CHECK(std::string(dipole::message(dipole::check(xp)).text) ==
        dipole::to_string(P::theory_sgp4_xp));
  // A long value is cut to 24 characters, not overrun.
  dipole::gp_metadata long_frame;
  long_frame.ref_frame = "A_REFERENCE_FRAME_NAME_OF_40_CHARACTERS__";
  CHECK(std::string(dipole::check(long_frame).found) == "A_REFERENCE_FRAME_NAME_O");
}

TEST_CASE("Across the 2005-12-31 leap second SGP4 counts UTC days: python-sgp4's states") {
  const leap_file f = read_leap_file();
  dipole::gp_elements g;
  REQUIRE(dipole::parse_tle(f.line1, f.line2, g).ok());
  REQUIRE(g.epoch.mjd == 53735);  // 2005-12-31
  REQUIRE(g.epoch.ps_of_day == 43200 * dipole::ps_per_s);
  const auto start = dipole::sgp4_elements_of(g);
  REQUIRE(start.ok());
  const dipole::sgp4 sat(start.value);
  double worst_km = 0, worst_km_s = 0;
  for (const leap_row& row : f.rows) {
    CAPTURE(row.utc);
    const dipole::tai_instant at = utc_instant(row.utc);
    const double t_s = dipole::seconds_since_epoch(g, at);
    // python-sgp4's tsince is (jd - jdsatepoch + fr - jdsatepochF) * 1440: one rounding of the
    // day fraction (1.1e-16 day = 1e-11 s) away from the exact count.
    CHECK(std::fabs(t_s / 60.0 - row.tsince_min) <= 1e-12);
    const dipole::sgp4_result r = sat.propagate_s(t_s);
    REQUIRE(r.ok());
    for (int i = 0; i < 3; ++i) {
      worst_km = std::fmax(worst_km, std::fabs(r.value.position_m[i] / 1000.0 - row.state[i]));
      worst_km_s =
          std::fmax(worst_km_s, std::fabs(r.value.velocity_m_s[i] / 1000.0 - row.state[3 + i]));
    }
  }
  // The bounds of test_sgp4_random against python-sgp4 (measured worst there 3.2e-10 km,
  // 1.8e-13 km/s): rounding only. A second of SI time in the argument moves this LEO by 7.7 km.
  CHECK(worst_km <= 1e-8);
  CHECK(worst_km_s <= 1e-11);
}

TEST_CASE("The time since epoch across a leap second is the SI-second count less exactly 1 s") {
  const leap_file f = read_leap_file();
  dipole::gp_elements g;
  REQUIRE(dipole::parse_tle(f.line1, f.line2, g).ok());
  const dipole::tai_instant epoch = dipole::instant_of(g.epoch);
  struct sample {
    const char* utc;
    double si_minus_utc_days_s;
  };
  const sample samples[] = {
      {"2005-12-31T18:00:00Z", 0.0}, {"2005-12-31T23:59:59Z", 0.0},
      {"2006-01-01T00:00:00Z", 1.0}, {"2006-01-01T00:00:00.25Z", 1.0},
      {"2006-01-02T12:00:00Z", 1.0}, {"2017-01-01T00:00:00Z", 5.0}};  // with those of 2008-2016
  for (const sample& s : samples) {
    CAPTURE(s.utc);
    const dipole::tai_instant at = utc_instant(s.utc);
    const double utc_days = dipole::seconds_since_epoch(g, at);
    // Whole seconds and quarter seconds: both counts and their difference are exact doubles.
    CHECK(dipole::seconds_between(epoch, at) - utc_days == s.si_minus_utc_days_s);
    // The split form (dipole-track's grid times) counts the same.
    const dipole::tai_seconds split = dipole::split(at);
    CHECK(dipole::seconds_since_epoch(g, dipole::utc_from_tai(split.s, split.fraction)) ==
          utc_days);
  }
  // Unix time (numpy's datetime64) counts UTC days as well: 2006-01-01 is 1136073600 s.
  const double from_unix =
      dipole::seconds_since_epoch_of_unix_ns(g, std::int64_t(1136073600) * 1'000'000'000);
  CHECK(from_unix == 43200.0);
  CHECK(dipole::seconds_since_epoch(g, utc_instant("2006-01-01T00:00:00Z")) == 43200.0);
  // Inside the leap second: second of day 86400.5, as python-sgp4's jday counts it.
  CHECK(dipole::seconds_since_epoch(g, utc_instant("2005-12-31T23:59:60.5Z")) == 43200.5);
  // Before the epoch the count is negative, and the day and time round-trip through the instant.
  CHECK(dipole::seconds_since_epoch(g, utc_instant("2005-12-31T11:59:59.5Z")) == -0.5);
  const dipole::utc_day_time back = dipole::utc_day_time_of(utc_instant("2005-12-31T23:59:60.5Z"));
  CHECK(back.mjd == 53735);
  CHECK(back.ps_of_day == 86400 * dipole::ps_per_s + 500'000'000'000);
}
