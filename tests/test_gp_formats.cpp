// GP element sets read from CCSDS OMM XML (dipole/io/omm_xml.hpp) and from CelesTrak's and
// Space-Track's JSON (dipole/io/gp_json.hpp), through read_gp_text's detection: the four made-up
// sets of tests/data/gen_gp_omm.py (LEO, MEO, Molniya, GEO; catalogue numbers of five, six and
// nine digits) against python-sgp4's states, the same sets as KVN, XML, JSON and TLE alike, and
// every malformed input refused with one line naming the file, line, object and field.

#include <cstddef>
#include <string>
#include <vector>

#include "dipole/io/gp_reader.hpp"
#include "dipole/sgp4.hpp"
#include "support/catch.hpp"
#include "support/gp_states.hpp"
#include "support/text_file.hpp"

namespace {

using dipole::io::gp_record;
using dipole::test::data;

std::vector<gp_record> read_ok(const std::string& text) {
  std::vector<gp_record> sets;
  std::string why;
  const bool ok = dipole::io::read_gp_text(text, "in", sets, why);
  INFO(why);
  REQUIRE(ok);
  return sets;
}

std::string gp_text_error(const std::string& text) {
  std::vector<gp_record> sets;
  std::string why;
  const bool ok = dipole::io::read_gp_text(text, "in", sets, why);
  CHECK_FALSE(ok);
  CHECK_FALSE(why.empty());
  CHECK(why.find('\n') == std::string::npos);
  return why;
}

using dipole::test::replaced;

// gp_omm.xml's <ndm> with only its first <omm> (the LEO), lines as in the file.
std::string first_xml() {
  const std::string all = data("gp_omm.xml");
  const std::size_t end = all.find("</omm>\n") + 7;
  return all.substr(0, end) + "</ndm>\n";
}

// The first record (the LEO) of a JSON array file, as an array of one.
std::string first_json(const std::string& name) {
  const std::string all = data(name);
  return all.substr(0, all.find('}') + 1) + "]\n";
}

// The XML without the line holding the element <name>.
std::string without_element(const std::string& xml, const std::string& name) {
  std::size_t at = xml.find("<" + name + ">");
  if (at == std::string::npos) at = xml.find("<" + name + " ");
  REQUIRE(at != std::string::npos);
  const std::size_t from = xml.rfind('\n', at) + 1, to = xml.find('\n', at) + 1;
  return std::string(xml).erase(from, to - from);
}

// The JSON record without the key `name` and its value (and the comma beside them).
std::string without_key(const std::string& json, const std::string& name) {
  const std::size_t at = json.find("\"" + name + "\":");
  REQUIRE(at != std::string::npos);
  std::size_t end = at + name.size() + 3;
  if (json[end] == '"') end = json.find('"', end + 1) + 1;
  while (json[end] != ',' && json[end] != '}') ++end;
  std::string out = json;
  if (json[end] == ',') return out.erase(at, end + 1 - at);
  return out.erase(at - 1, end - at + 1);
}

// Every field of two element sets equal, bit for bit.
void check_same(const dipole::gp_elements& a, const dipole::gp_elements& b) {
  CHECK(a.catalog_number == b.catalog_number);
  CHECK(std::string(a.object_name) == b.object_name);
  CHECK(std::string(a.international_designator) == b.international_designator);
  CHECK(a.epoch.mjd == b.epoch.mjd);
  CHECK(a.epoch.ps_of_day == b.epoch.ps_of_day);
  CHECK(a.mean_motion_rad_s == b.mean_motion_rad_s);
  CHECK(a.eccentricity == b.eccentricity);
  CHECK(a.inclination_rad == b.inclination_rad);
  CHECK(a.raan_rad == b.raan_rad);
  CHECK(a.arg_perigee_rad == b.arg_perigee_rad);
  CHECK(a.mean_anomaly_rad == b.mean_anomaly_rad);
  CHECK(a.bstar_per_earth_radius == b.bstar_per_earth_radius);
  CHECK(a.mean_motion_dot_rad_s2 == b.mean_motion_dot_rad_s2);
  CHECK(a.mean_motion_ddot_rad_s3 == b.mean_motion_ddot_rad_s3);
  CHECK(a.element_set_number == b.element_set_number);
  CHECK(a.revolution_number == b.revolution_number);
  CHECK(a.classification == b.classification);
  CHECK(a.ephemeris_type == b.ephemeris_type);
}

struct bad_case {
  std::string from, to, expected;
};

void check_refusals(const std::string& good, const std::vector<bad_case>& cases) {
  for (const bad_case& c : cases) {
    INFO(c.to);
    const std::string why = gp_text_error(replaced(good, c.from, c.to));
    INFO(why);
    CHECK(why.find(c.expected) != std::string::npos);
  }
}

const char* const mandatory[] = {
    "OBJECT_NAME",     "OBJECT_ID",    "EPOCH",          "MEAN_MOTION",
    "ECCENTRICITY",    "INCLINATION",  "RA_OF_ASC_NODE", "ARG_OF_PERICENTER",
    "MEAN_ANOMALY",    "NORAD_CAT_ID", "BSTAR",          "MEAN_MOTION_DOT",
    "MEAN_MOTION_DDOT"};

}  // namespace

TEST_CASE("OMM XML: states of LEO, MEO, Molniya and GEO against python-sgp4") {
  const auto sets = read_ok(data("gp_omm.xml"));
  dipole::test::compare(sets);
  CHECK(sets[0].line == 3);  // each set at its <omm>
  CHECK(sets[3].line == 127);
  CHECK(std::string(sets[2].elements.object_name) == "DIPOLE TEST MOLNIYA");
}

TEST_CASE("JSON: CelesTrak's and Space-Track's states against python-sgp4") {
  const auto celestrak = read_ok(data("gp_omm_celestrak.json"));
  dipole::test::compare(celestrak);
  CHECK(celestrak[2].line == 3);  // one record per line
  const auto spacetrack = read_ok(data("gp_omm_spacetrack.json"));
  dipole::test::compare(spacetrack);
  CHECK(spacetrack[1].elements.catalog_number == 100042u);
}

TEST_CASE("KVN, XML, both JSONs and a TLE give the same element sets bit for bit") {
  const auto kvn = read_ok(data("gp_omm.kvn"));
  for (const char* name : {"gp_omm.xml", "gp_omm_celestrak.json", "gp_omm_spacetrack.json"}) {
    INFO(name);
    const auto other = read_ok(data(name));
    REQUIRE(other.size() == kvn.size());
    for (std::size_t k = 0; k < kvn.size(); ++k) check_same(kvn[k].elements, other[k].elements);
  }
  // The LEO as its TLE (gp_omm_states.csv's first lines): the OMM writes the TLE's digits, so
  // the same doubles, hence the same states.
  std::vector<std::string> tle;
  dipole::test::reference(tle);
  REQUIRE(tle.size() == 2);
  const auto from_tle = read_ok(tle[0] + "\n" + tle[1] + "\n");
  for (const std::string& text :
       {first_xml(), first_json("gp_omm_celestrak.json"), first_json("gp_omm_spacetrack.json")}) {
    const auto from_omm = read_ok(text);
    REQUIRE(from_omm.size() == 1);
    const dipole::gp_elements &t = from_tle[0].elements, &o = from_omm[0].elements;
    CHECK(t.mean_motion_rad_s == o.mean_motion_rad_s);
    CHECK(t.bstar_per_earth_radius == o.bstar_per_earth_radius);
    CHECK(t.epoch.ps_of_day == o.epoch.ps_of_day);
    const dipole::sgp4 a(dipole::sgp4_elements_of(t).value), b(dipole::sgp4_elements_of(o).value);
    for (double m = -1440; m <= 1440; m += 240) {
      const auto ra = a.propagate_s(m * 60), rb = b.propagate_s(m * 60);
      REQUIRE(ra.error.ok());
      // Identical inputs: identical doubles.
      CHECK((ra.value.position_m - rb.value.position_m).norm() == 0.0);
      CHECK((ra.value.velocity_m_s - rb.value.velocity_m_s).norm() == 0.0);
    }
  }
}

TEST_CASE("OMM XML: a root <omm>, one JSON object, a byte-order mark") {
  const std::string ndm = first_xml();
  const std::string omm = ndm.substr(ndm.find("<omm"), ndm.find("</ndm>") - ndm.find("<omm"));
  const auto a = read_ok("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + omm);
  REQUIRE(a.size() == 1);
  CHECK(a[0].line == 2);
  check_same(a[0].elements, read_ok(ndm)[0].elements);
  const std::string array = first_json("gp_omm_celestrak.json");
  const auto b = read_ok(array.substr(1, array.rfind(']') - 1));
  REQUIRE(b.size() == 1);
  check_same(a[0].elements, b[0].elements);
  CHECK(read_ok("\xEF\xBB\xBF" + array).size() == 1);
  CHECK(read_ok("\xEF\xBB\xBF" + ndm).size() == 1);
}

TEST_CASE("OMM XML: each mandatory field and block missing is named") {
  const std::string t = first_xml();
  std::vector<std::string> names(std::begin(mandatory), std::end(mandatory));
  names.insert(names.end(), {"CENTER_NAME", "REF_FRAME", "TIME_SYSTEM", "MEAN_ELEMENT_THEORY"});
  for (const std::string& f : names) {
    INFO(f);
    const std::string why = gp_text_error(without_element(t, f));
    CHECK(why.find(f + " is missing") != std::string::npos);
    CHECK(why.rfind("in line 3: object ", 0) == 0);
  }
  for (const char* f : {"CREATION_DATE", "ORIGINATOR"}) {
    INFO(f);
    CHECK(gp_text_error(without_element(t, f)) ==
          "in line 4: object (unnamed) (omm 1): <header> has no <" + std::string(f) +
              ">; allowed: the OMM schema's (CCSDS 505.0-B-2)");
  }
  CHECK(gp_text_error(replaced(replaced(t, "<meanElements>", ""), "</meanElements>", ""))
            .find("<data> has no <meanElements>") != std::string::npos);
  const std::size_t from = t.find("<tleParameters>"), to = t.find("</tleParameters>") + 16;
  CHECK(gp_text_error(std::string(t).erase(from, to - from)).find("EPHEMERIS_TYPE") ==
        std::string::npos);  // optional, the standard's default
  CHECK(gp_text_error(std::string(t).erase(from, to - from)).find("NORAD_CAT_ID is missing") !=
        std::string::npos);
}

TEST_CASE("OMM XML: out of range, text for a number, SGP4-XP, frames, theories, structure") {
  check_refusals(
      first_xml(),
      {
          {"<ECCENTRICITY>0.0005000<", "<ECCENTRICITY>1.0<",
           "in line 23: object 69991 (omm 1): ECCENTRICITY 1.0 is out of range; allowed: 0 <= e "
           "< 1"},
          {">51.6000<", ">180.5<", "INCLINATION 180.5 is out of range; allowed: 0 to 180 deg"},
          {">270.0000<", ">360<", "MEAN_ANOMALY 360 is out of range; allowed: 0 <= deg < 360"},
          {">15.50000000<", ">0<", "MEAN_MOTION 0 is out of range; allowed: above 0 rev/day"},
          {">69991<", ">1000000000<",
           "NORAD_CAT_ID 1000000000 is out of range; allowed: 0 to 999999999"},
          {">69991<", ">69991.0<", "NORAD_CAT_ID '69991.0' is not an integer; allowed: digits"},
          {">0.00005<", ">fifty<", "BSTAR 'fifty' is not a number; allowed: a decimal number"},
          {"<EPHEMERIS_TYPE>0<", "<EPHEMERIS_TYPE>4<",
           "in line 30: object 69991 (omm 1): EPHEMERIS_TYPE 4 is SGP4-XP, whose theory is not "
           "public"},
          {">TEME<", ">GCRF<", "in line 15: object 69991 (omm 1): REF_FRAME is not TEME"},
          // A value across lines (found by fuzz_omm_xml): the message stays one line.
          {">TEME<", ">TE\nME<",
           "REF_FRAME is not TEME (SGP4 elements are TEME); allowed: TEME "
           "(found: TE\\x0aME)"},
          {">SGP4<", ">SGP4-XP<", "MEAN_ELEMENT_THEORY SGP4-XP is not public"},
          {">SGP4<", ">DSST<", "(found: DSST)"},
          {">UTC<", ">TAI<", "TIME_SYSTEM is not UTC"},
          {">EARTH<", ">MOON<", "CENTER_NAME is not EARTH"},
          {"<CLASSIFICATION_TYPE>U<", "<CLASSIFICATION_TYPE>X<",
           "CLASSIFICATION_TYPE 'X' is not a class"},
          {">2026-01-15T12:00:00.000000<", ">2026-13-15T12:00:00<",
           "EPOCH '2026-13-15T12:00:00' has a month out of range (1-12)"},
          {"units=\"rev/day\"", "units=\"rad/s\"",
           "in line 22: object 69991 (omm 1): MEAN_MOTION has the unit [rad/s]; allowed: "
           "[rev/day]"},
          {"<ECCENTRICITY>", "<ECCENTRICITY units=\"deg\">", "ECCENTRICITY has a unit [deg]"},
          {"version=\"2.0\"", "version=\"1.0\"",
           "in line 3: object (unnamed) (omm 1): <omm version=\"1.0\"> is not read; allowed: "
           "2.0, 3.0"},
          {"<MEAN_MOTION units=\"rev/day\">15.50000000</MEAN_MOTION>",
           "<SEMI_MAJOR_AXIS>6778</SEMI_MAJOR_AXIS>",
           "in line 22: object 'DIPOLE TEST LEO' (omm 1): the element <SEMI_MAJOR_AXIS> is not "
           "read "
           "in "
           "<meanElements>; allowed: CCSDS 505.0-B-2's OMM elements (with SGP4: MEAN_MOTION)"},
          {"<BSTAR>0.00005</BSTAR>", "<BSTAR>0.00005</BSTAR><BSTAR>0.00006</BSTAR>",
           "BSTAR given twice (lines 35 and 35); allowed: once per message"},
          {"<BSTAR>0.00005</BSTAR>", "<BSTAR>0.<b/>00005</BSTAR>",
           "BSTAR holds the element <b>; allowed: text only"},
          {"<EPOCH>", "<NORAD_CAT_ID>1</NORAD_CAT_ID><EPOCH>",
           "the element <NORAD_CAT_ID> is not read in <meanElements>"},
          {"<segment>", "<segment>x", "text 'x' inside <segment>; allowed: elements only"},
          {"</body>", "<segment/></body>", "<segment> twice in <body>; allowed: one"},

          {"</ndm>", "</cdm>", "in line 43 (byte "},
          {"</omm>\n", "</omm>\n<opm/>\n",
           "in line 43: the message <opm> is not read; allowed: <omm>"},
          {"</ndm>\n", "</ndm>\n<ndm/>\n", "in line 44: a second root element"},
          {"<OBJECT_ID>2026-001A</OBJECT_ID>", "<OBJECT_ID>2026-001A</OBJECT_ID_>",
           "in line 13 (byte "},
      });
  CHECK(gp_text_error(replaced(replaced(first_xml(), "<ndm ", "<cdm "), "</ndm>", "</cdm>")) ==
        "in line 2: the root <cdm> is not read; allowed: <omm>, <ndm>");
  CHECK(gp_text_error(replaced(first_xml(), "</ndm>", "</cdm>")) ==
        "in line 43 (byte 1740): malformed XML: Start-end tags mismatch; allowed: a well-formed "
        "OMM XML");
}

TEST_CASE("XML and JSON: a NUL byte refused, even after the end (found by fuzz_gp)") {
  // Both parsers would stop at it and take the text before it alone.
  const std::string xml = first_xml(), json = first_json("gp_omm_celestrak.json");
  CHECK(gp_text_error(xml + std::string(1, '\0') + xml) ==
        "in line 44 (byte " + std::to_string(xml.size()) +
            "): a NUL byte; allowed: XML text (XML 1.0 excludes U+0000)");
  CHECK(gp_text_error(json + std::string(1, '\0') + "[") ==
        "in line 2 (byte " + std::to_string(json.size()) +
            "): a NUL byte; allowed: JSON text (RFC 8259 has none)");
  CHECK(gp_text_error(replaced(json, "DIPOLE TEST", std::string("DIPOLE\0TEST", 11)))
            .find("in line 1 (byte 23): a NUL byte") == 0);
}

TEST_CASE("OMM XML: truncated anywhere, refused") {
  const std::string t = first_xml();
  // Every cut before the root's end tag closes leaves a document that is not well formed, or
  // (inside a field's text) a set that differs; cuts 7 bytes apart reach every element.
  for (std::size_t n = 0; n + 8 < t.size(); n += 7) {
    INFO(n);
    gp_text_error(t.substr(0, n));
  }
}

TEST_CASE("JSON: each mandatory field missing is named, in both forms") {
  for (const char* name : {"gp_omm_celestrak.json", "gp_omm_spacetrack.json"}) {
    const std::string t = first_json(name);
    for (const char* f : mandatory) {
      INFO(name << " " << f);
      const std::string why = gp_text_error(without_key(t, f));
      CHECK(why.find(std::string(f) + " is missing") != std::string::npos);
      CHECK(why.rfind("in line 1: object ", 0) == 0);
      CHECK(why.find("(array element 1)") != std::string::npos);
    }
  }
  // Optional: CelesTrak's JSON has no metadata (SGP4, TEME, UTC, EARTH), EPHEMERIS_TYPE...
  const std::string t = first_json("gp_omm_celestrak.json");
  const auto g = read_ok(without_key(
      without_key(without_key(t, "EPHEMERIS_TYPE"), "ELEMENT_SET_NO"), "CLASSIFICATION_TYPE"))[0]
                     .elements;
  CHECK(g.ephemeris_type == 0);
  CHECK(g.element_set_number == 0u);
  CHECK(g.classification == 'U');
}

TEST_CASE("JSON: out of range, mixed number forms, text as number, XP, frames refused") {
  const std::string celestrak = first_json("gp_omm_celestrak.json");
  check_refusals(
      celestrak,
      {
          {"\"ECCENTRICITY\":0.0005000", "\"ECCENTRICITY\":1.5",
           "in line 1: object 69991 (array element 1): ECCENTRICITY 1.5 is out of range; allowed: "
           "0 <= e < 1"},
          {"\"INCLINATION\":51.6000", "\"INCLINATION\":-1",
           "INCLINATION -1 is out of range; allowed: 0 to 180 deg"},
          {"\"NORAD_CAT_ID\":69991", "\"NORAD_CAT_ID\":1e3",
           "NORAD_CAT_ID '1e3' is not an integer; allowed: digits"},
          {"\"NORAD_CAT_ID\":69991", "\"NORAD_CAT_ID\":-5",
           "NORAD_CAT_ID -5 is out of range; allowed: 0 to 999999999"},
          {"\"EPHEMERIS_TYPE\":0", "\"EPHEMERIS_TYPE\":4", "EPHEMERIS_TYPE 4 is SGP4-XP"},
          // A number as text in CelesTrak's typed record: the record's form is set by its first
          // numeric field, MEAN_MOTION.
          {"\"BSTAR\":0.00005", "\"BSTAR\":\"0.00005\"",
           "in line 1: object 69991 (array element 1): BSTAR is a string where MEAN_MOTION "
           "is a number; allowed: every number as a JSON number (CelesTrak) or every one as a "
           "string (Space-Track), not mixed"},
          // Text as a number: OBJECT_ID and OBJECT_NAME are strings in both forms.
          {"\"OBJECT_ID\":\"2026-001A\"", "\"OBJECT_ID\":2026",
           "OBJECT_ID is a number (2026); allowed: a string"},
          {"\"OBJECT_NAME\":\"DIPOLE TEST LEO\"", "\"OBJECT_NAME\":true",
           "OBJECT_NAME is a boolean; allowed: a string"},
          {"\"EPOCH\":\"2026-01-15T12:00:00.000000\"", "\"EPOCH\":20260115",
           "EPOCH is a number (20260115); allowed: a string"},

          {"\"MEAN_MOTION\":15.50000000", "\"MEAN_MOTION\":015.5",
           "malformed JSON: syntax error while parsing object"},
          {"\"BSTAR\":0.00005", "\"BSTAR\":[0.00005]",
           "BSTAR is an array; allowed: a string, a number or null"},
          {"\"BSTAR\":0.00005", "\"BSTAR\":false",
           "BSTAR is a boolean; allowed: a number (CelesTrak) or a string of one (Space-Track)"},
          {"\"BSTAR\":0.00005", "\"BSTAR\":null", "BSTAR is missing"},
          {"\"BSTAR\":0.00005", "\"BSTAR\":0.00005,\"BSTAR\":0.00006",
           "BSTAR is given twice; allowed: once"},
          {"\"BSTAR\":0.00005", "\"BSTAR\":0.00005,\"X\":1,\"X\":2",
           "the key X is given twice; allowed: once"},
          {"\"BSTAR\":0.00005", "\"BSTAR\":0.00005,\"X\":{}",
           "the key X is an object; allowed: a string, a number or null"},
          {"\"BSTAR\":0.00005", "\"BSTAR\":0.00005,\"X\":1x", "malformed JSON"},
          {"[{", "[1,{",
           "in line 1: array element 1 is a number, not an object; allowed: an array of GP "
           "objects"},
          {"[{", "[[{", "array element 1 is an array, not an object"},
          {"]\n", "],[]\n", "in line 1 (byte "},
          {"\"OBJECT_NAME\":\"DIPOLE", "\"OBJECT_NAME\":\"DIPOLE\\q", "malformed JSON"},
      });
  // The parser's message, at the byte it stopped on: the second '.' of 15.5.0, the second ].
  const std::string two_points = replaced(celestrak, ":15.50000000", ":15.5.0");
  CHECK(gp_text_error(two_points) ==
        "in line 1 (byte " + std::to_string(two_points.find("15.5.0") + 4) +
            "): malformed JSON: syntax error while parsing object - invalid literal; last read: "
            "'15.5.'; expected '}'; allowed: an array of GP objects or one");
  CHECK(gp_text_error(celestrak + "]") ==
        "in line 2 (byte " + std::to_string(celestrak.size()) +
            "): malformed JSON: syntax error while parsing value - "
            "unexpected ']'; expected end of input; allowed: an "
            "array of GP objects or one");
  // Not told as JSON by read_gp_text (it opens with neither [ nor {), but read_gp_json alone:
  std::vector<gp_record> sets;
  std::string why;
  CHECK_FALSE(dipole::io::read_gp_json("\"x\"", "in", sets, why));
  CHECK(why ==
        "in line 1: the JSON text is a string; allowed: an array of GP objects or one object");
  const std::string spacetrack = first_json("gp_omm_spacetrack.json");
  check_refusals(
      spacetrack,
      {
          {"\"ECCENTRICITY\":\"0.0005000\"", "\"ECCENTRICITY\":\"1.0\"",
           "ECCENTRICITY 1.0 is out of range; allowed: 0 <= e < 1"},
          {"\"BSTAR\":\"0.00005\"", "\"BSTAR\":\"fifty\"",
           "BSTAR 'fifty' is not a number; allowed: a decimal number"},
          // A JSON number in Space-Track's stringly record, after its first numeric string.
          {"\"BSTAR\":\"0.00005\"", "\"BSTAR\":0.00005",
           "BSTAR is a number where MEAN_MOTION is a string; allowed: every number as a JSON "
           "number (CelesTrak) or every one as a string (Space-Track), not mixed"},
          {"\"OBJECT_ID\":\"2026-001A\"", "\"OBJECT_ID\":2026001",
           "OBJECT_ID is a number (2026001); allowed: a string"},
          {"\"EPHEMERIS_TYPE\":\"0\"", "\"EPHEMERIS_TYPE\":\"4\"", "EPHEMERIS_TYPE 4 is SGP4-XP"},
          {"\"REF_FRAME\":\"TEME\"", "\"REF_FRAME\":\"GCRF\"", "REF_FRAME is not TEME"},
          {"\"REF_FRAME\":\"TEME\"", "\"REF_FRAME\":\"TE\\r\\nME\"", "(found: TE\\x0d\\x0aME)"},
          {"\"MEAN_ELEMENT_THEORY\":\"SGP4\"", "\"MEAN_ELEMENT_THEORY\":\"SGP4-XP\"",
           "MEAN_ELEMENT_THEORY SGP4-XP is not public"},
          {"\"TIME_SYSTEM\":\"UTC\"", "\"TIME_SYSTEM\":\"TT\"", "TIME_SYSTEM is not UTC"},
          {"\"CENTER_NAME\":\"EARTH\"", "\"CENTER_NAME\":\"MARS\"", "CENTER_NAME is not EARTH"},
          {"\"GP_ID\":", "\"GP_ID\":\"1\",\"GP_ID\":", "the key GP_ID is given twice"},
      });
}

TEST_CASE("JSON: truncated anywhere, refused") {
  for (const char* name : {"gp_omm_celestrak.json", "gp_omm_spacetrack.json"}) {
    const std::string t = first_json(name);
    // Every cut before the closing bracket leaves an unclosed array; 5 bytes apart reach every
    // value's text.
    for (std::size_t n = 0; n + 2 < t.size(); n += 5) {
      INFO(name << " " << n);
      gp_text_error(t.substr(0, n));
    }
  }
}

TEST_CASE("XML and JSON: a duplicate catalogue number in one file is refused") {
  const std::string xml = first_xml();
  const std::size_t from = xml.find("<omm"), to = xml.find("</ndm>");
  std::string twice = xml;
  twice.insert(to, xml.substr(from, to - from));
  CHECK(gp_text_error(twice) ==
        "in line 43: object 69991: NORAD_CAT_ID 69991 also at line 3; allowed: one set per "
        "catalogue number");
  const std::string json = first_json("gp_omm_spacetrack.json");
  const std::string record = json.substr(1, json.rfind(']') - 1);
  CHECK(gp_text_error("[" + record + ",\n" + record + "]")
            .find("NORAD_CAT_ID 69991 also at line 1") != std::string::npos);
}

TEST_CASE("30 000 XML messages and JSON records read, each set in its place") {
  // A whole catalogue's size, the same set renumbered (how fast: bench/gp_json_read, not a test).
  const std::string xml = first_xml();
  const std::size_t from = xml.find("<omm"), to = xml.find("</ndm>");
  // The message without its indentation (as CelesTrak writes it), to keep the text small.
  std::string omm;
  for (std::size_t k = from; k < to; ++k)
    if (xml[k] != '\n' && !(xml[k] == ' ' && (omm.empty() || omm.back() == '>'))) omm += xml[k];
  omm += '\n';
  const std::string json = first_json("gp_omm_celestrak.json");
  const std::string record = json.substr(1, json.rfind(']') - 1);
  std::string xml_all = xml.substr(0, from), json_all = "[";
  xml_all.reserve(omm.size() * 30000);
  json_all.reserve(record.size() * 30000);
  for (int k = 0; k < 30000; ++k) {
    const std::string n = std::to_string(100000 + k);
    xml_all += replaced(omm, ">69991<", ">" + n + "<");
    json_all += (k ? ",\n" : "") + replaced(record, ":69991", ":" + n);
  }
  xml_all += "</ndm>\n";
  json_all += "]\n";
  for (const std::string* text : {&xml_all, &json_all}) {
    const auto sets = read_ok(*text);
    REQUIRE(sets.size() == 30000);
    CHECK(sets.front().elements.catalog_number == 100000u);
    CHECK(sets[12345].elements.catalog_number == 112345u);
    CHECK(sets.back().elements.catalog_number == 129999u);
  }
}
