// TLE parsing: every field of known element sets, decoded by hand from the columns, and each kind
// of malformed line giving its own error with line and column.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>

#include "dipole/tle.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/tle_lines.hpp"

namespace {

using dipole::test::numbers::deg;
using dipole::test::numbers::pi;
constexpr double rev_per_day = 2.0 * pi / 86400.0;  // rad/s

using dipole::test::iss1;
using dipole::test::iss2;
using dipole::test::iss_name;

// Vanguard 1, the first set of Vallado's verification file.
const std::string vanguard1 =
    "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
const std::string vanguard2 =
    "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";

using dipole::test::edited;
// Relative tolerance for a field computed as decimal literal times a conversion factor: the
// parser's value is the correctly rounded literal, then one or two multiplications (2 ulp each).
constexpr double rel = 4e-16;

}  // namespace

TEST_CASE("ISS three-line set: every field") {
  dipole::tle t;
  const dipole::tle_error e = dipole::parse_tle(iss_name, iss1, iss2, t);
  REQUIRE(e.ok());
  CHECK(std::string(t.name) == "ISS (ZARYA)");
  CHECK(t.catalog_number == 25544u);
  CHECK(t.classification == 'U');
  CHECK(std::string(t.international_designator) == "98067A");
  CHECK(t.epoch_year == 2008);
  CHECK(t.epoch_day_of_year == 264.51782528);
  CHECK(t.epoch_day_fraction == 0.51782528);
  CHECK(t.epoch_jd_day == 2454729.5);  // 2008-09-20 0h UTC (day 264 of a leap year)
  // ndot/2 = -0.00002182 rev/day^2, so ndot = -0.00004364 rev/day^2.
  CHECK_THAT(t.mean_motion_dot_rad_s2,
             Catch::Matchers::WithinRel(-0.00004364 * 2.0 * pi / (86400.0 * 86400.0), rel));
  CHECK(t.mean_motion_ddot_rad_s3 == 0.0);
  CHECK(t.bstar_per_earth_radius == -0.11606e-4);
  CHECK(t.ephemeris_type == 0);
  CHECK(t.element_set_number == 292);
  CHECK_THAT(t.inclination_rad, Catch::Matchers::WithinRel(51.6416 * deg, rel));
  CHECK_THAT(t.raan_rad, Catch::Matchers::WithinRel(247.4627 * deg, rel));
  CHECK(t.eccentricity == 0.0006703);
  CHECK_THAT(t.arg_perigee_rad, Catch::Matchers::WithinRel(130.5360 * deg, rel));
  CHECK_THAT(t.mean_anomaly_rad, Catch::Matchers::WithinRel(325.0288 * deg, rel));
  CHECK_THAT(t.mean_motion_rad_s, Catch::Matchers::WithinRel(15.72125391 * rev_per_day, rel));
  CHECK(t.revolution_number == 56353u);
  // JD 2454729.5 + 0.51782528 - 2433281.5; the JD sum rounds once at ulp(2.4e6) = 4.7e-10 day.
  CHECK_THAT(t.epoch_days_since_1950(), Catch::Matchers::WithinAbs(21448.51782528, 4.7e-10));
}

TEST_CASE("Vanguard 1 two-line set: every field, two-digit year 00 -> 2000") {
  dipole::tle t;
  REQUIRE(dipole::parse_tle(vanguard1, vanguard2, t).ok());
  CHECK(t.name[0] == '\0');
  CHECK(t.catalog_number == 5u);
  CHECK(t.classification == 'U');
  CHECK(std::string(t.international_designator) == "58002B");
  CHECK(t.epoch_year == 2000);
  CHECK(t.epoch_day_of_year == 179.78495062);
  CHECK(t.epoch_jd_day == 2451722.5);  // 2000-06-27 0h UTC
  CHECK_THAT(t.mean_motion_dot_rad_s2,
             Catch::Matchers::WithinRel(0.00000046 * 2.0 * pi / (86400.0 * 86400.0), rel));
  CHECK(t.bstar_per_earth_radius == 0.28098e-4);
  CHECK(t.element_set_number == 475);
  CHECK_THAT(t.inclination_rad, Catch::Matchers::WithinRel(34.2682 * deg, rel));
  CHECK_THAT(t.raan_rad, Catch::Matchers::WithinRel(348.7242 * deg, rel));
  CHECK(t.eccentricity == 0.1859667);
  CHECK_THAT(t.arg_perigee_rad, Catch::Matchers::WithinRel(331.7664 * deg, rel));
  CHECK_THAT(t.mean_anomaly_rad, Catch::Matchers::WithinRel(19.3264 * deg, rel));
  CHECK_THAT(t.mean_motion_rad_s, Catch::Matchers::WithinRel(10.82419157 * rev_per_day, rel));
  CHECK(t.revolution_number == 41366u);
}

TEST_CASE("Implied-exponent fields: nddot and BSTAR with their signs and exponents") {
  // SL-6 R/B(2) from the verification set: nddot/6 = -0.30915e-6 rev/day^3, B* = 0.18784e-3.
  const std::string l1 = "1 16925U 86065D   06151.67415771  .02550794 -30915-6  18784-3 0  4486";
  const std::string l2 = "2 16925  62.0906 295.0239 5596327 245.1593  47.9690  4.88511875148616";
  dipole::tle t;
  REQUIRE(dipole::parse_tle(l1, l2, t).ok());
  CHECK_THAT(t.mean_motion_ddot_rad_s3,
             Catch::Matchers::WithinRel(
                 6.0 * -0.30915e-6 * 2.0 * pi / (86400.0 * 86400.0 * 86400.0), rel));
  CHECK(t.bstar_per_earth_radius == 0.18784e-3);
  CHECK(t.epoch_year == 2006);
  // A positive exponent and a blank ephemeris type, as older sets write them.
  const std::string l1b = edited(edited(l1, 54, " 12345+1"), 63, ' ');
  REQUIRE(dipole::parse_tle(l1b, l2, t).ok());
  CHECK(t.bstar_per_earth_radius == 1.2345);
  CHECK(t.ephemeris_type == 0);
}

TEST_CASE("Two-digit years: 57..99 are 19xx, 00..56 are 20xx") {
  const struct {
    const char* yy;
    int year;
    double jd_jan1;  // JD of 1 January 0h UTC of that year
  } cases[] = {{"57", 1957, 2435839.5},
               {"99", 1999, 2451179.5},
               {"00", 2000, 2451544.5},
               {"56", 2056, 2471998.5}};
  for (const auto& c : cases) {
    INFO(c.yy);
    const std::string l1 = edited(vanguard1, 19, c.yy);
    dipole::tle t;
    REQUIRE(dipole::parse_tle(l1, vanguard2, t).ok());
    CHECK(t.epoch_year == c.year);
    CHECK(t.epoch_jd_day == c.jd_jan1 + 178.0);  // day 179
  }
}

TEST_CASE("Alpha-5 catalogue numbers") {
  const struct {
    const char* field;
    std::uint32_t number;
  } cases[] = {{"A0000", 100000u}, {"H9999", 179999u}, {"J0001", 180001u},
               {"N1234", 221234u}, {"P0000", 230000u}, {"Z9999", 339999u}};
  for (const auto& c : cases) {
    INFO(c.field);
    dipole::tle t;
    REQUIRE(
        dipole::parse_tle(edited(vanguard1, 3, c.field), edited(vanguard2, 3, c.field), t).ok());
    CHECK(t.catalog_number == c.number);
  }
  for (const char* bad : {"I0000", "O0000", "a0000"}) {
    INFO(bad);
    dipole::tle t;
    const dipole::tle_error e =
        dipole::parse_tle(edited(vanguard1, 3, bad), edited(vanguard2, 3, bad), t);
    CHECK(e.problem == dipole::tle_problem::bad_alpha5);
    CHECK(e.line == 1);
    CHECK(e.column == 3);
  }
}

TEST_CASE("Each kind of malformed line gives its own error, line and column") {
  using P = dipole::tle_problem;
  const struct {
    const char* what;
    std::string line1, line2;
    P problem;
    int line, column;
  } cases[] = {
      {"line 1 short", iss1.substr(0, 68), iss2, P::line_length, 1, 0},
      {"line 2 long", iss1, iss2 + " ", P::line_length, 2, 0},
      {"line 1 checksum", iss1.substr(0, 68) + "0", iss2, P::checksum, 1, 69},
      {"line 2 checksum", iss1, iss2.substr(0, 68) + "1", P::checksum, 2, 69},
      {"line 2 checksum not a digit", iss1, iss2.substr(0, 68) + "x", P::checksum, 2, 69},
      {"lines swapped", iss2, iss1, P::line_number, 1, 1},
      {"line 2 numbered 3", iss1, edited(iss2, 1, '3'), P::line_number, 2, 1},
      {"catalogue numbers differ", iss1, edited(iss2, 7, '5'), P::catalog_mismatch, 2, 3},
      {"blank required after the line number", edited(iss1, 2, '0'), iss2, P::expected_space, 1, 2},
      {"blank required before the eccentricity", iss1, edited(iss2, 26, '0'), P::expected_space, 2,
       26},
      {"letter in the inclination", iss1, edited(iss2, 11, 'O'), P::letter_in_number, 2, 11},
      {"letter in the mean motion", iss1, edited(iss2, 60, 'l'), P::letter_in_number, 2, 60},
      {"letter in the catalogue digits", edited(iss1, 6, 'S'), iss2, P::letter_in_number, 1, 6},
      {"punctuation in the eccentricity", iss1, edited(iss2, 30, '#'), P::expected_digit, 2, 30},
      {"blank inside the eccentricity", iss1, edited(iss2, 30, ' '), P::expected_digit, 2, 30},
      {"second point in the day", edited(iss1, 28, '.'), iss2, P::expected_digit, 1, 28},
      {"no point in the epoch day", edited(iss1, 24, '5'), iss2, P::expected_point, 1, 24},
      {"letter in the year", edited(iss1, 20, 'B'), iss2, P::letter_in_number, 1, 20},
      {"bad B* sign", edited(iss1, 54, '*'), iss2, P::expected_sign, 1, 54},
      {"bad B* exponent sign", edited(iss1, 60, '5'), iss2, P::expected_sign, 1, 60},
      {"letter as B* exponent", edited(iss1, 61, 'E'), iss2, P::letter_in_number, 1, 61},
      {"classification", edited(iss1, 8, 'X'), iss2, P::bad_classification, 1, 8},
      {"ephemeris type", edited(iss1, 63, '?'), iss2, P::expected_digit, 1, 63},
      {"blank catalogue number", edited(iss1, 3, "     "), edited(iss2, 3, "     "),
       P::expected_digit, 1, 7},
      {"epoch day 000", edited(iss1, 21, "000"), iss2, P::epoch_day_range, 1, 21},
      {"epoch day 366 of a common year (2023)", edited(iss1, 19, "23366"), iss2, P::epoch_day_range,
       1, 21},
      {"epoch day 367 of a leap year (2008)", edited(iss1, 21, "367"), iss2, P::epoch_day_range, 1,
       21},
      {"epoch day 999", edited(iss1, 21, "999"), iss2, P::epoch_day_range, 1, 21},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    dipole::tle t;
    const dipole::tle_error e = dipole::parse_tle(c.line1, c.line2, t);
    CHECK(!e.ok());
    CHECK(e.problem == c.problem);
    CHECK(e.line == c.line);
    CHECK(e.column == c.column);
    CHECK(std::strlen(dipole::to_string(e.problem)) > 0);
  }
}

TEST_CASE("Checksums can be ignored for hand-edited sets, and only then") {
  const std::string bad1 = iss1.substr(0, 68) + "0";
  dipole::tle t;
  CHECK(dipole::parse_tle(bad1, iss2, t).problem == dipole::tle_problem::checksum);
  dipole::tle_parse_options lax;
  lax.verify_checksum = false;
  CHECK(dipole::parse_tle(bad1, iss2, t, lax).ok());
  CHECK(t.catalog_number == 25544u);
}

TEST_CASE("Name lines and blocks of text") {
  dipole::tle t;
  // A "0 " prefix (as in 3LE files) and trailing blanks are dropped; CRLF endings are accepted.
  const std::string text = "\n0 ISS (ZARYA)     \r\n" + iss1 + "\r\n" + iss2 + "\r\n";
  REQUIRE(dipole::parse_tle_text(text, t).ok());
  CHECK(std::string(t.name) == "ISS (ZARYA)");
  CHECK(t.catalog_number == 25544u);
  // Two lines alone: no name.
  REQUIRE(dipole::parse_tle_text(iss1 + "\n" + iss2, t).ok());
  CHECK(t.name[0] == '\0');
  // 24 characters is the limit of the name field.
  const std::string name24(24, 'N');
  REQUIRE(dipole::parse_tle(name24, iss1, iss2, t).ok());
  CHECK(std::string(t.name) == name24);
  const dipole::tle_error long_name = dipole::parse_tle(name24 + "X", iss1, iss2, t);
  CHECK(long_name.problem == dipole::tle_problem::name_too_long);
  CHECK(long_name.line == 0);
  CHECK(long_name.column == 25);
  // Missing lines.
  CHECK(dipole::parse_tle_text(iss1, t).problem == dipole::tle_problem::missing_line);
  CHECK(dipole::parse_tle_text("ISS\n" + iss1, t).problem == dipole::tle_problem::missing_line);
  // An error in a three-line block names the data line.
  const dipole::tle_error e =
      dipole::parse_tle_text("ISS\n" + iss1 + "\n" + edited(iss2, 11, 'O') + "\n", t);
  CHECK(e.problem == dipole::tle_problem::letter_in_number);
  CHECK(e.line == 2);
}

TEST_CASE("The parsed set is a plain struct") {
  // The struct is trivially copyable: no std::string inside, a fixed array for the name.
  STATIC_REQUIRE(std::is_trivially_copyable_v<dipole::tle>);
  STATIC_REQUIRE(sizeof(dipole::tle{}.name) == 25);
}

TEST_CASE("The last day of the year parses, and the epoch as a UTC Julian date") {
  dipole::tle t;
  // 2008 is a leap year: day 366.5 is 31 December 12h, JD 2454832.0.
  REQUIRE(dipole::parse_tle(edited(iss1, 21, "366.50000000"), iss2, t).ok());
  CHECK(t.epoch_utc().jd1 == 2454831.5);  // 0h of 2008-12-31 (exact: a half-integer)
  CHECK(t.epoch_utc().jd2 == 0.5);        // columns 25-32 ".50000000", exact in binary
  // 2023 is not: day 365 is its last, 0h of 2023-12-31 = JD 2460309.5.
  REQUIRE(dipole::parse_tle(edited(iss1, 19, "23365.25000000"), iss2, t).ok());
  CHECK(t.epoch_utc().jd1 == 2460309.5);
  // One day and 90 s after that epoch, counted in SI seconds (both parts exact in binary).
  const dipole::julian_date later{2460310.5, 0.25 + 90.0 / 86400.0};
  // Tolerance: the rounding of 90/86400 in jd2 (ulp 5.6e-17 day) times 86400 s is 4.8e-12 s.
  CHECK(std::fabs(dipole::seconds_since_epoch(t, later) - 86490.0) <= 1e-11);
}

TEST_CASE("Catalogue numbers: Alpha-5 written and read back, and its letters without I and O") {
  char five[6];
  std::uint32_t back = 0;
  std::size_t wrong = 0;
  for (std::uint32_t n = 0; n <= 339999; ++n) {
    if (!dipole::encode_catalog_number(n, five) ||
        !dipole::decode_catalog_number(five, back).ok() || back != n)
      ++wrong;
  }
  CHECK(wrong == 0);
  // Published Alpha-5 examples (Space-Track's Alpha-5 note): A = 10, J = 18 (I skipped),
  // P = 23 (O skipped), Z = 33.
  const std::pair<std::uint32_t, const char*> known[] = {
      {25544, "25544"}, {100000, "A0000"}, {180000, "J0000"}, {230000, "P0000"}, {339999, "Z9999"}};
  for (const auto& [n, text] : known) {
    REQUIRE(dipole::encode_catalog_number(n, five));
    CHECK(std::string(five) == text);
  }
  CHECK_FALSE(dipole::encode_catalog_number(340000, five));
  CHECK(dipole::decode_catalog_number("I0000", back).problem == dipole::tle_problem::bad_alpha5);
  CHECK(dipole::decode_catalog_number("O1234", back).problem == dipole::tle_problem::bad_alpha5);
  CHECK_FALSE(dipole::decode_catalog_number("1234", back).ok());
}

TEST_CASE("A TLE's epoch as an exact instant equals the same time read as text") {
  // ISS (ZARYA), epoch 08264.51782528: day 264 of 2008 = 2008-09-20, and 0.51782528 day =
  // 44740.104192 s exactly (8 decimals of a day are multiples of 864 us) = 12:25:40.104192.
  dipole::tle t;
  REQUIRE(dipole::parse_tle("1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
                            "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537",
                            t)
              .ok());
  dipole::tai_instant want;
  REQUIRE(dipole::parse_instant("2008-09-20T12:25:40.104192Z", dipole::time_scale::utc,
                                {true, false}, want)
              .ok());
  const dipole::tai_instant got = dipole::tle_epoch_instant(t);
  CHECK(got.s == want.s);
  CHECK(got.ps == want.ps);
}
