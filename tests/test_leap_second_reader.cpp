// The leap-second readers (io/include/dipole/io/leap_second_reader.hpp) and SHA-1 (sha1.hpp):
// SHA-1 against the FIPS 180 examples; IERS Leap_Second.dat (astropy-iers-data) against the
// built-in table and its expiry; NIST's leap-seconds.list (2016, its #h verified) and a
// fictitious one with a leap second at the end of 2027-06-30 (its #h by Python's hashlib),
// which the core then uses; and the refusals, each naming the file, line and column.
#include <cmath>
#include <string>

#include "dipole/instant.hpp"
#include "dipole/io/leap_second_reader.hpp"
#include "dipole/io/sha1.hpp"
#include "dipole/time.hpp"
#include "dipole/trajectory_field.hpp"
#include "support/catch.hpp"
#include "support/text_file.hpp"

namespace {

const std::string test_data_dir = DIPOLE_TEST_DATA_DIR;

dipole::io::leap_second_file read_leap_file(const std::string& name) {
  dipole::io::leap_second_file f;
  std::string why;
  const bool ok = dipole::io::read_leap_seconds_file(test_data_dir + "/" + name, f, why);
  INFO(why);
  REQUIRE(ok);
  return f;
}

std::string leap_refusal(const std::string& text, const std::string& name) {
  dipole::io::leap_second_file f;
  std::string why;
  CHECK_FALSE(dipole::io::read_leap_seconds_text(text, name, f, why));
  CHECK(why.find('\n') == std::string::npos);
  return why;
}

}  // namespace

TEST_CASE("sha1: the FIPS 180 examples", "[leap_seconds]") {
  using words = std::array<std::uint32_t, 5>;
  CHECK(dipole::io::sha1("abc") ==
        words{0xa9993e36u, 0x4706816au, 0xba3e2571u, 0x7850c26cu, 0x9cd0d89du});
  CHECK(dipole::io::sha1("") ==
        words{0xda39a3eeu, 0x5e6b4b0du, 0x3255bfefu, 0x95601890u, 0xafd80709u});
  // 56 bytes: the padding spills into a second block.
  CHECK(dipole::io::sha1("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        words{0x84983e44u, 0x1c3bd26eu, 0xbaae4aa1u, 0xf95129e5u, 0xe54670f1u});
  CHECK(dipole::io::sha1(std::string(1000000, 'a')) ==
        words{0x34aa973cu, 0xd4c4daa4u, 0xf61eeb2bu, 0xdbad2731u, 0x6534016fu});
}

TEST_CASE("leap seconds: IERS Leap_Second.dat is the built-in table, with its expiry",
          "[leap_seconds]") {
  const dipole::io::leap_second_file f = read_leap_file("Leap_Second.dat");
  CHECK(f.format == dipole::io::leap_second_format::iers_dat);
  const dipole::leap_second_table built_in = dipole::default_leap_seconds();
  REQUIRE(f.entries.size() == built_in.size);
  for (std::size_t k = 0; k < built_in.size; ++k) {
    CHECK(f.entries[k].year == built_in.entries[k].year);
    CHECK(f.entries[k].month == built_in.entries[k].month);
    CHECK(f.entries[k].tai_minus_utc_s == built_in.entries[k].tai_minus_utc_s);
  }
  // "File expires on 28 June 2027": MJD 61584 (2027-06-28 = 2000-01-01 (MJD 51544) + 10040 d).
  CHECK(f.expires_mjd == 61584);
  CHECK(built_in.expires_mjd == f.expires_mjd);
  CHECK_FALSE(dipole::past_expiry(61583, built_in));
  CHECK(dipole::past_expiry(61584, built_in));
  CHECK_FALSE(dipole::past_expiry(99999, dipole::leap_second_table{built_in.entries, 28}));
}

TEST_CASE("leap seconds: NIST's leap-seconds.list of 2016, its SHA-1 verified", "[leap_seconds]") {
  const dipole::io::leap_second_file f = read_leap_file("leap-seconds_2016.list");
  CHECK(f.format == dipole::io::leap_second_format::ietf_list);
  CHECK(f.hash_checked);
  REQUIRE(f.entries.size() == 27);  // to 2015-07-01: it expired 2016-12-28, before the 37th
  for (std::size_t k = 0; k < 27; ++k)
    CHECK(f.entries[k].tai_minus_utc_s == dipole::iers_leap_seconds_2017[k].tai_minus_utc_s);
  CHECK(f.entries[26].year == 2015);
  CHECK(f.entries[26].month == 7);
  CHECK(f.expires_mjd == dipole::mjd_from_date(2016, 12, 28));
  // The update time moved a day (the table still valid): the hash no longer matches, and the
  // message names the #h line (39).
  std::string text = dipole::test::slurp(test_data_dir + "/leap-seconds_2016.list");
  const std::size_t at = text.find("#$\t 3629404800");
  REQUIRE(at != std::string::npos);
  text.replace(at, 14, "#$\t 3629491200");
  CHECK(leap_refusal(text, "leap-seconds.list")
            .find("leap-seconds.list line 39 column 1: the #h SHA-1 "
                  "does not match") == 0);
  // Without its #h line: read, not checked.
  std::string no_hash = dipole::test::slurp(test_data_dir + "/leap-seconds_2016.list");
  no_hash.erase(no_hash.find("#h"));
  dipole::io::leap_second_file g;
  std::string why;
  REQUIRE(dipole::io::read_leap_seconds_text(no_hash, "x.list", g, why));
  CHECK_FALSE(g.hash_checked);
}

TEST_CASE("leap seconds: a fictitious leap second at the end of 2027-06-30, from a file",
          "[leap_seconds]") {
  const dipole::io::leap_second_file f = read_leap_file("leap-seconds_fictitious_2027.list");
  CHECK(f.hash_checked);  // the #h line Python's hashlib wrote
  REQUIRE(f.entries.size() == 29);
  CHECK(f.entries.back().year == 2027);
  CHECK(f.entries.back().month == 7);
  CHECK(f.entries.back().tai_minus_utc_s == 38);
  CHECK(f.expires_mjd == dipole::mjd_from_date(2028, 6, 28));
  const dipole::leap_second_table table = f.table();
  const long day = dipole::mjd_from_date(2027, 6, 30);
  CHECK(dipole::utc_day_length_s(day, table) == 86401.0);
  CHECK(dipole::utc_day_length_s(day, dipole::default_leap_seconds()) == 86400.0);
  dipole::tai_instant leap, next;
  REQUIRE(dipole::parse_instant("2027-06-30T23:59:60.5Z", dipole::time_scale::utc, {}, leap, table)
              .ok());
  REQUIRE(
      dipole::parse_instant("2027-07-01T00:00:00Z", dipole::time_scale::utc, {}, next, table).ok());
  CHECK(dipole::seconds_between(leap, next) == 0.5);
  CHECK(
      dipole::parse_instant("2027-06-30T23:59:60.5Z", dipole::time_scale::utc, {}, leap).problem ==
      dipole::instant_problem::not_a_leap_second);
  // The built-in table does not know it, and says so from 2027-06-28 on.
  CHECK(dipole::past_expiry(day, dipole::default_leap_seconds()));
  CHECK_FALSE(dipole::past_expiry(day, table));
}

TEST_CASE("leap seconds: a loaded table reaches instant_from_tai and instant_from_utc",
          "[leap_seconds]") {
  const dipole::io::leap_second_file f = read_leap_file("leap-seconds_fictitious_2027.list");
  dipole::earth_orientation_inputs eo;
  eo.leap_seconds = f.table();
  // 2027-06-30T23:59:60.5 UTC in the fictitious table: MJD 61586, second 86400.5 of a day of
  // 86401 s, TAI - UTC 37 s then. By hand: TAI = 1972-01-01 + (61586 - 41317) days + 86400.5 +
  // 37 s; TT = TAI + 32.184 s; the decimal year 2027 + (180 + 86400.5 / 86401) / 365
  // (2027-06-30 is day 181, 180 whole days after 1 January).
  const long mjd = dipole::mjd_from_date(2027, 6, 30);
  REQUIRE(mjd == 61586);
  const dipole::tai_instant t{std::int64_t(61586 - 41317) * 86400 + 86400 + 37,
                              dipole::ps_per_s / 2};
  const dipole::sample_instant a = dipole::instant_from_tai(t, eo);
  REQUIRE(a.ok());
  CHECK(a.decimal_year == 2027.0 + (180.0 + 86400.5 / 86401.0) / 365.0);
  // TT as a two-part date from 0 h UTC of the day: (86400.5 + 37 + 32.184) / 86400 days on.
  CHECK(a.tt.jd1 == 2400000.5 + 61586.0);
  // jd2 near 1: the day-length division and product, the TAI sum and the TT addition, one
  // rounding each (4 ulps of 1.0, 2.2e-16 each).
  CHECK(std::fabs(a.tt.jd2 - (86400.5 + 37.0 + 32.184) / 86400.0) <= 4.0 * 2.3e-16);
  // The same instant as its UTC Julian date in that table.
  const dipole::sample_instant b =
      dipole::instant_from_utc({2400000.5 + 61586.0, 86400.5 / 86401.0}, eo);
  REQUIRE(b.ok());
  CHECK(b.decimal_year == a.decimal_year);
  // The built-in table has no such second: the same TAI instant is 2027-07-01T00:00:00.5 UTC
  // (TAI - UTC 37 s, no leap second), i.e. day 182 + 0.5 s, and it is past that table's expiry.
  dipole::earth_orientation_inputs built_in;
  const dipole::sample_instant c = dipole::instant_from_tai(t, built_in);
  CHECK(c.error.problem == dipole::time_problem::past_table_expiry);
  CHECK(c.error.value == 61584.0);  // 2027-06-28, the built-in table's expiry
  built_in.allow_past_leap_second_expiry = true;
  const dipole::sample_instant d = dipole::instant_from_tai(t, built_in);
  REQUIRE(d.ok());
  CHECK(d.decimal_year == 2027.0 + (181.0 + 0.5 / 86400.0) / 365.0);
  // The loaded table's own expiry, 2028-06-28 (MJD 61950): the day before is fine, that day is
  // an error value, unless allowed.
  const dipole::julian_date before{2400000.5 + 61949.0, 0.5}, on{2400000.5 + 61950.0, 0.0};
  CHECK(dipole::instant_from_utc(before, eo).ok());
  CHECK(dipole::instant_from_utc(on, eo).error.problem == dipole::time_problem::past_table_expiry);
  CHECK(dipole::instant_from_utc(on, eo).error.value == 61950.0);
  eo.allow_past_leap_second_expiry = true;
  CHECK(dipole::instant_from_utc(on, eo).ok());
}

TEST_CASE("leap seconds: malformed lines name the file, line and column", "[leap_seconds]") {
  const std::string dat = dipole::test::slurp(test_data_dir + "/Leap_Second.dat");
  const std::string name = "Leap_Second.dat";
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = dat;
    const std::size_t at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    return t;
  };
  // Line 14 is the first data line, "    41317.0    1  1 1972       10".
  CHECK(leap_refusal(with("41317.0    1  1 1972", "41317.0    2  1 1972"), name)
            .find(name + " line 14 column 16: the date 2 1 1972") == 0);
  // A first of a month, but not the MJD's.
  CHECK(leap_refusal(with("41317.0    1  1 1972", "41317.0    1  7 1972"), name)
            .find(name + " line 14 column 16: the date 1 7 1972") == 0);
  CHECK(leap_refusal(with("41317.0", "41317.5"), name)
            .find(name + " line 14 column 5: MJD '41317.5'") == 0);
  CHECK(leap_refusal(with("1972       10", "1972       1x"), name)
            .find("line 14 column 32: TAI-UTC") != std::string::npos);
  CHECK(leap_refusal(with("28 June 2027", "28 Juni 2027"), name)
            .find("line 7 column 20: the expiry") != std::string::npos);
  CHECK(leap_refusal(with("#  File expires on 28 June 2027", "#"), name).find("no expiry") !=
        std::string::npos);
  // A step of 2 s: the core's validate refuses the table.
  CHECK(leap_refusal(with("1  1 1973       12", "1  1 1973       13"), name)
            .find("+-1 s per entry") != std::string::npos);
  CHECK(leap_refusal(with("    41317.0    1  1 1972       10", "    41317.0    1  1 1972"), name)
            .find("line 14 column 5: 4 fields") != std::string::npos);
  const std::string list = dipole::test::slurp(test_data_dir + "/leap-seconds_2016.list");
  std::string t = list;
  t.replace(t.find("2287785600"), 10, "2287785601");
  CHECK(leap_refusal(t, "l.list").find("l.list line 12 column 1: the time '2287785601'") == 0);
  t = list;
  t.replace(t.find("2287785600"), 10, "2290377600");  // 1972-07-31: a midnight, not a month's first
  CHECK(leap_refusal(t, "l.list").find("line 12 column 1: the time 2290377600 (MJD 41529)") !=
        std::string::npos);
  t = list;
  t.replace(t.find("#@\t3691872000"), 13, "#@\t36918720x0");
  CHECK(leap_refusal(t, "l.list").find("line 9 column 4: the expiry '36918720x0'") !=
        std::string::npos);
  t = list;
  t.replace(t.find("cdd22f1"), 7, "cdd22g1");
  CHECK(leap_refusal(t, "l.list").find("the hash word 'cdd22g1'") != std::string::npos);
  CHECK(leap_refusal("", "empty").find("empty: no TAI-UTC line") == 0);
}
