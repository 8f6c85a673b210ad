// GP element sets read from OMM KVN (CCSDS 502.0-B-3) and CelesTrak's CSV (dipole/io/gp_reader.hpp;
// XML and JSON: test_gp_formats.cpp):
// SGP4 states of four made-up sets (LEO, MEO, Molniya, GEO; catalogue numbers of five, six and
// nine digits) against python-sgp4 (tests/data/gen_gp_omm.py), the same set as a TLE and as an
// OMM alike, and every malformed input refused with its named error.

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/io/gp_reader.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "support/catch.hpp"
#include "support/gp_states.hpp"
#include "support/text_file.hpp"
#include "support/tle_lines.hpp"

namespace {

using dipole::test::compare;
using dipole::test::data;
using dipole::test::reference;

std::vector<dipole::io::gp_record> read_ok(const std::string& text, const std::string& name) {
  std::vector<dipole::io::gp_record> sets;
  std::string why;
  const bool ok = dipole::io::read_gp_text(text, name, sets, why);
  INFO(why);
  REQUIRE(ok);
  return sets;
}

std::string read_error(const std::string& text) {
  std::vector<dipole::io::gp_record> sets;
  std::string why;
  const bool ok = dipole::io::read_gp_text(text, "in.omm", sets, why);
  CHECK_FALSE(ok);
  CHECK(why.find('\n') == std::string::npos);
  return why;
}

using dipole::test::replaced;

// The first message of gp_omm.kvn (the LEO), alone.
std::string first_kvn() {
  const std::string all = data("gp_omm.kvn");
  return all.substr(0, all.find("CCSDS_OMM_VERS", 1));
}

// The header and the LEO's row of gp_omm.csv.
std::string first_csv() {
  const std::string all = data("gp_omm.csv");
  const std::size_t row1 = all.find('\n') + 1;
  return all.substr(0, all.find('\n', row1) + 1);
}

}  // namespace

TEST_CASE("OMM KVN: states of LEO, MEO, Molniya and GEO against python-sgp4") {
  const auto sets = read_ok(data("gp_omm.kvn"), "gp_omm.kvn");
  compare(sets);
  // The fields in SI, and the messages' first lines.
  const dipole::gp_elements& molniya = sets[2].elements;
  CHECK(molniya.catalog_number == 987654321u);
  CHECK(std::string(molniya.object_name) == "DIPOLE TEST MOLNIYA");
  CHECK(std::string(molniya.international_designator) == "2026-200B");
  CHECK(molniya.epoch.ps_of_day == (18 * 3600 * std::int64_t(1000000) + 500000) * 1000000);
  CHECK(sets[0].line == 1);
}

TEST_CASE("CelesTrak CSV: states against python-sgp4, columns in any order, extra ignored") {
  const auto sets = read_ok(data("gp_omm.csv"), "gp_omm.csv");
  compare(sets);
  CHECK(sets[1].elements.catalog_number == 100042u);
  CHECK(sets[1].line == 3);
}

TEST_CASE("KVN and CSV give the same element sets bit for bit") {
  const auto kvn = read_ok(data("gp_omm.kvn"), "k");
  const auto csv = read_ok(data("gp_omm.csv"), "c");
  REQUIRE(kvn.size() == csv.size());
  for (std::size_t k = 0; k < kvn.size(); ++k) {
    const dipole::gp_elements &a = kvn[k].elements, &b = csv[k].elements;
    CHECK(a.catalog_number == b.catalog_number);
    CHECK(a.epoch.mjd == b.epoch.mjd);
    CHECK(a.epoch.ps_of_day == b.epoch.ps_of_day);
    CHECK(a.mean_motion_rad_s == b.mean_motion_rad_s);
    CHECK(a.mean_motion_dot_rad_s2 == b.mean_motion_dot_rad_s2);
    CHECK(a.mean_motion_ddot_rad_s3 == b.mean_motion_ddot_rad_s3);
    CHECK(a.mean_anomaly_rad == b.mean_anomaly_rad);
  }
}

TEST_CASE("the same set as a TLE and as an OMM gives the same states") {
  std::vector<std::string> tle;
  reference(tle);
  REQUIRE(tle.size() == 2);
  const auto from_tle = read_ok(tle[0] + "\n" + tle[1] + "\n", "leo.tle");
  const auto from_omm = read_ok(first_kvn(), "leo.omm");
  REQUIRE(from_tle.size() == 1);
  REQUIRE(from_omm.size() == 1);
  const dipole::gp_elements &t = from_tle[0].elements, &o = from_omm[0].elements;
  // The OMM writes the TLE's digits, so the conversions (the same expressions) agree exactly.
  CHECK(t.mean_motion_rad_s == o.mean_motion_rad_s);
  CHECK(t.mean_motion_dot_rad_s2 == o.mean_motion_dot_rad_s2);
  CHECK(t.bstar_per_earth_radius == o.bstar_per_earth_radius);
  CHECK(t.epoch.mjd == o.epoch.mjd);
  CHECK(t.epoch.ps_of_day == o.epoch.ps_of_day);
  const dipole::sgp4 a(dipole::sgp4_elements_of(t).value), b(dipole::sgp4_elements_of(o).value);
  for (double m = -1440; m <= 1440; m += 60) {
    const auto ra = a.propagate_s(m * 60), rb = b.propagate_s(m * 60);
    REQUIRE(ra.error.ok());
    // Identical inputs: identical doubles.
    CHECK((ra.value.position_m - rb.value.position_m).norm() == 0.0);
    CHECK((ra.value.velocity_m_s - rb.value.velocity_m_s).norm() == 0.0);
  }
}

TEST_CASE("OMM KVN: units optional, case-insensitive, a wrong one refused") {
  const std::string plain = first_kvn();
  const auto a = read_ok(plain, "a")[0].elements;
  const auto b = read_ok(replaced(plain, "[rev/day]", "[REV/DAY]"), "b")[0].elements;
  CHECK(a.mean_motion_rad_s == b.mean_motion_rad_s);
  const auto c = read_ok(replaced(plain, " [rev/day]", ""), "c")[0].elements;
  CHECK(a.mean_motion_rad_s == c.mean_motion_rad_s);
  CHECK(read_error(replaced(plain, "[rev/day]", "[rad/s]")) ==
        "in.omm line 15: object 69991: MEAN_MOTION has the unit [rad/s]; allowed: [rev/day]");
  CHECK(read_error(replaced(plain, "ECCENTRICITY = 0.0005000", "ECCENTRICITY = 0.0005 [deg]"))
            .find("ECCENTRICITY has a unit [deg]; allowed: none") != std::string::npos);
}

TEST_CASE("OMM KVN: optional fields take the standard's defaults") {
  std::string t = first_kvn();
  t = replaced(t, "EPHEMERIS_TYPE = 0\n", "");
  t = replaced(t, "CLASSIFICATION_TYPE = U\n", "");
  t = replaced(t, "ELEMENT_SET_NO = 999\n", "");
  t = replaced(t, "REV_AT_EPOCH = 1000\n", "");
  const auto g = read_ok(t, "d")[0].elements;
  CHECK(g.ephemeris_type == 0);
  CHECK(g.classification == 'U');
  CHECK(g.element_set_number == 0u);
  CHECK(g.revolution_number == 0u);
}

TEST_CASE("OMM KVN: each mandatory field missing is named") {
  const std::string t = first_kvn();
  for (const char* f :
       {"OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "TIME_SYSTEM",
        "MEAN_ELEMENT_THEORY", "EPOCH", "MEAN_MOTION", "ECCENTRICITY", "INCLINATION",
        "RA_OF_ASC_NODE", "ARG_OF_PERICENTER", "MEAN_ANOMALY", "NORAD_CAT_ID", "BSTAR",
        "MEAN_MOTION_DOT", "MEAN_MOTION_DDOT", "CREATION_DATE", "ORIGINATOR"}) {
    INFO(f);
    const std::size_t at = t.find(std::string("\n") + f + " =");
    REQUIRE(at != std::string::npos);
    std::string cut = t;
    cut.erase(at + 1, t.find('\n', at + 1) - at);
    const std::string why = read_error(cut);
    CHECK(why.find(std::string(f) + " is missing") != std::string::npos);
    CHECK(why.rfind("in.omm line 1: object ", 0) == 0);
  }
}

TEST_CASE("OMM KVN: out of range, text for a number, SGP4-XP, frames and theories refused") {
  const std::string t = first_kvn();
  struct bad_case {
    std::string from, to, expected;
  };
  const std::vector<bad_case> cases = {
      {"ECCENTRICITY = 0.0005000", "ECCENTRICITY = 1.0",
       "in.omm line 16: object 69991: ECCENTRICITY 1.0 is out of range; allowed: 0 <= e < 1"},
      {"INCLINATION = 51.6000", "INCLINATION = 180.5",
       "INCLINATION 180.5 is out of range; allowed: 0 to 180 deg"},
      {"MEAN_ANOMALY = 270.0000", "MEAN_ANOMALY = 360.0",
       "MEAN_ANOMALY 360.0 is out of range; allowed: 0 <= deg < 360"},
      {"MEAN_MOTION = 15.50000000", "MEAN_MOTION = 0",
       "MEAN_MOTION 0 is out of range; allowed: above 0 rev/day"},
      {"NORAD_CAT_ID = 69991", "NORAD_CAT_ID = 1000000000",
       "NORAD_CAT_ID 1000000000 is out of range; allowed: 0 to 999999999"},
      {"NORAD_CAT_ID = 69991", "NORAD_CAT_ID = 69991.0",
       "NORAD_CAT_ID '69991.0' is not an integer; allowed: digits"},
      {"BSTAR = 0.00005", "BSTAR = fifty",
       "object 69991: BSTAR 'fifty' is not a number; allowed: a decimal number"},
      {"MEAN_MOTION_DOT = 0.00001", "MEAN_MOTION_DOT = nan",
       "MEAN_MOTION_DOT 'nan' is not a number"},
      {"EPOCH = 2026-01-15T12:00:00.000000", "EPOCH = 2026-13-15T12:00:00",
       "EPOCH '2026-13-15T12:00:00' has a month out of range (1-12)"},
      {"EPHEMERIS_TYPE = 0", "EPHEMERIS_TYPE = 4",
       "in.omm line 21: object 69991: EPHEMERIS_TYPE 4 is SGP4-XP, whose theory is not public"},
      {"REF_FRAME = TEME", "REF_FRAME = GCRF",
       "in.omm line 9: object 69991: REF_FRAME is not TEME (SGP4 elements are TEME); allowed: "
       "TEME (found: GCRF)"},
      {"MEAN_ELEMENT_THEORY = SGP4", "MEAN_ELEMENT_THEORY = SGP4-XP",
       "MEAN_ELEMENT_THEORY SGP4-XP is not public"},
      {"MEAN_ELEMENT_THEORY = SGP4", "MEAN_ELEMENT_THEORY = DSST", "(found: DSST)"},
      {"TIME_SYSTEM = UTC", "TIME_SYSTEM = TAI", "TIME_SYSTEM is not UTC"},
      {"CENTER_NAME = EARTH", "CENTER_NAME = MOON", "CENTER_NAME is not EARTH"},
      {"CLASSIFICATION_TYPE = U", "CLASSIFICATION_TYPE = X",
       "CLASSIFICATION_TYPE 'X' is not a class"},
      {"CCSDS_OMM_VERS = 2.0", "CCSDS_OMM_VERS = 1.0",
       "in.omm line 1: CCSDS_OMM_VERS '1.0' is not read; allowed: 2.0, 3.0"},
      {"MEAN_MOTION = 15.50000000 [rev/day]", "SEMI_MAJOR_AXIS = 6778 [km]",
       "the keyword SEMI_MAJOR_AXIS is not an OMM's"},
      {"BSTAR = 0.00005", "BSTAR = 0.00005\nBSTAR = 0.00006",
       "BSTAR given twice (lines 26 and 27); allowed: once per message"},
      {"ORIGINATOR = DIPOLE", "ORIGINATOR DIPOLE",
       "in.omm line 4: 'ORIGINATOR DIPOLE' is not KEYWORD = value"},
  };
  for (const bad_case& c : cases) {
    INFO(c.to);
    const std::string why = read_error(replaced(t, c.from, c.to));
    INFO(why);
    CHECK(why.find(c.expected) != std::string::npos);
  }
}

TEST_CASE("OMM KVN: COMMENT, USER_DEFINED, covariance and spacecraft blocks skipped") {
  // gp_omm.kvn carries all of them (gen_gp_omm.py); an unknown keyword is not skipped.
  const std::string t = data("gp_omm.kvn");
  CHECK(t.find("USER_DEFINED_SOURCE") != std::string::npos);
  CHECK(t.find("CZ_DOT_Z_DOT") != std::string::npos);
  CHECK(t.find("DRAG_COEFF") != std::string::npos);
  CHECK(read_ok(t, "x").size() == 4);
  CHECK(read_error(replaced(t, "USER_DEFINED_SOURCE", "USERDEFINED_SOURCE"))
            .find("the keyword USERDEFINED_SOURCE is not an OMM's") != std::string::npos);
}

TEST_CASE("a duplicate catalogue number in one file is refused") {
  const std::string one = first_kvn();
  CHECK(read_error(one + one) ==
        "in.omm line 30: object 69991: NORAD_CAT_ID 69991 also at line 1; allowed: one set per "
        "catalogue number");
  const std::string csv = first_csv();
  CHECK(
      read_error(csv + csv.substr(csv.find('\n') + 1)).find("NORAD_CAT_ID 69991 also at line 2") !=
      std::string::npos);
}

TEST_CASE("CelesTrak CSV: malformed input named") {
  const std::string t = first_csv();
  CHECK(read_error(replaced(t, "NORAD_CAT_ID,", "NORAD_ID,")) ==
        "in.omm line 1: the header has no column NORAD_CAT_ID; allowed: CelesTrak's header "
        "(OBJECT_NAME,OBJECT_ID,EPOCH,MEAN_MOTION,...)");
  CHECK(
      read_error(replaced(t, ",0.0005000,", ",abc,")) ==
      "in.omm line 2: object 69991: ECCENTRICITY 'abc' is not a number; allowed: a decimal number");
  CHECK(read_error(replaced(t, ",0.0005000,", ",,")).find("ECCENTRICITY is missing") !=
        std::string::npos);
  CHECK(read_error(replaced(t, ",0.0005000,", ",0.1,0.2,")).find("19 cells; allowed: 18") !=
        std::string::npos);
  CHECK(read_error(replaced(t, ",0,U,", ",4,U,")).find("EPHEMERIS_TYPE 4 is SGP4-XP") !=
        std::string::npos);
  // Quoted cells, RFC 4180.
  const auto q = read_ok(replaced(t, "DIPOLE TEST LEO", "\"LEO, \"\"A\"\"\""), "q");
  CHECK(std::string(q[0].elements.object_name) == "LEO, \"A\"");
  // A metadata column, when present, is checked.
  const std::string with_frame =
      replaced(replaced(t, "DECAY_DATE", "DECAY_DATE,REF_FRAME"), ",0,\n", ",0,,GCRF\n");
  CHECK(read_error(with_frame).find("REF_FRAME is not TEME") != std::string::npos);
}

TEST_CASE("the format is told from the content, JSON and XML too") {
  dipole::io::gp_format f{};
  std::string why;
  CHECK(dipole::io::detect_gp_format(first_kvn(), "x", f, why));
  CHECK(f == dipole::io::gp_format::omm_kvn);
  CHECK(dipole::io::detect_gp_format(first_csv(), "x", f, why));
  CHECK(f == dipole::io::gp_format::celestrak_csv);
  CHECK(dipole::io::detect_gp_format("ISS\n1 25544U ...", "x", f, why));
  CHECK(f == dipole::io::gp_format::tle);
  CHECK(dipole::io::detect_gp_format("\n [{\"OBJECT_NAME\": 1}]", "x", f, why));
  CHECK(f == dipole::io::gp_format::gp_json);
  CHECK(dipole::io::detect_gp_format("{}", "x", f, why));
  CHECK(f == dipole::io::gp_format::gp_json);
  CHECK(dipole::io::detect_gp_format("<?xml version=\"1.0\"?>", "x", f, why));
  CHECK(f == dipole::io::gp_format::omm_xml);
  CHECK(dipole::io::detect_gp_format("\xEF\xBB\xBF<ndm>", "x", f, why));
  CHECK(f == dipole::io::gp_format::omm_xml);
  CHECK_FALSE(dipole::io::detect_gp_format(" \n\n", "x", f, why));
  CHECK(why == "x: no element set; allowed: OMM KVN or XML, JSON, CelesTrak CSV, or TLEs");
}

TEST_CASE("select_gp: by catalogue number, name, designator, or the only set") {
  const auto sets = read_ok(data("gp_omm.kvn"), "f");
  using dipole::io::gp_selector;
  std::string why;
  gp_selector s;
  CHECK(dipole::io::select_gp(sets, s, "f", why) == -1);
  CHECK(why ==
        "f: 4 element sets; allowed: one, or choose with --norad ID, --name TEXT or "
        "--object-id YYYY-NNNP");
  s.kind = gp_selector::norad, s.number = 987654321;
  CHECK(dipole::io::select_gp(sets, s, "f", why) == 2);
  s.kind = gp_selector::name, s.text = "DIPOLE TEST GEO";
  CHECK(dipole::io::select_gp(sets, s, "f", why) == 3);
  s.kind = gp_selector::object_id, s.text = "2026-123A";
  CHECK(dipole::io::select_gp(sets, s, "f", why) == 1);
  s.text = "2026-999Z";
  CHECK(dipole::io::select_gp(sets, s, "f", why) == -1);
  CHECK(why ==
        "f: no element set with OBJECT_ID '2026-999Z' among its 4; allowed: one the file "
        "holds");
  const std::vector<dipole::io::gp_record> one(sets.begin(), sets.begin() + 1);
  CHECK(dipole::io::select_gp(one, gp_selector{}, "f", why) == 0);
}

TEST_CASE("30 000 KVN messages and CSV rows read, each set in its place") {
  // A whole catalogue's size, the same set renumbered (how fast: bench, not a test).
  const std::string one = first_kvn();
  const std::string csv = first_csv();
  const std::string header = csv.substr(0, csv.find('\n') + 1);
  const std::string row = csv.substr(header.size());
  std::string kvn_all, csv_all = header;
  kvn_all.reserve(one.size() * 30000);
  for (int k = 0; k < 30000; ++k) {
    const std::string n = std::to_string(100000 + k);
    kvn_all += replaced(one, "NORAD_CAT_ID = 69991", "NORAD_CAT_ID = " + n);
    csv_all += n + row.substr(row.find(','));
  }
  for (const std::string* text : {&kvn_all, &csv_all}) {
    const auto sets = read_ok(*text, "big");
    REQUIRE(sets.size() == 30000);
    CHECK(sets.front().elements.catalog_number == 100000u);
    CHECK(sets[12345].elements.catalog_number == 112345u);
    CHECK(sets.back().elements.catalog_number == 129999u);
  }
}

TEST_CASE("TLE text: angles out of OMM's ranges refused as in OMM") {
  std::vector<std::string> tle;
  reference(tle);
  REQUIRE(tle.size() == 2);
  // Inclination 181 deg (columns 9-16) with the checksum made right again.
  const std::string l2 = dipole::test::edited(tle[1], 9, "181.0000");
  CHECK(read_error("LEO\n" + tle[0] + "\n" + l2 + "\n") ==
        "in.omm line 3: object 69991: out of range, INCLINATION: allowed: 0 to 180 deg");
}

TEST_CASE("CelesTrak CSV: many quoted columns keep their names") {
  // More quoted cells than any first guess: each cell's text must stay where it was read.
  std::string t = first_csv();
  const std::size_t eol = t.find('\n');
  std::string extra_header, extra_row;
  for (int k = 0; k < 100; ++k) {
    extra_header += ",\"EXTRA_" + std::to_string(k) + "\"";
    extra_row += ",\"x\"\"" + std::to_string(k) + "\"";
  }
  t.insert(t.size() - 1, extra_row);
  t.insert(eol, extra_header);
  const std::string quoted = replaced(t, "NORAD_CAT_ID,", "\"NORAD_CAT_ID\",");
  const auto sets = read_ok(quoted, "q");
  REQUIRE(sets.size() == 1);
  CHECK(sets[0].elements.catalog_number == 69991u);
}
