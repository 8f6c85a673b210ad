// The exact instant (include/dipole/instant.hpp): text in every scale and form to TAI seconds
// and picoseconds, against values worked out by hand from the published scale offsets (TAI - UTC
// from IERS Bulletin C, TT - TAI = 32.184 s, TAI - GPS = 19 s), never from the code under test.
// At the end: the one result pattern of docs/style.md, checked at compile time.
#include <cstdint>
#include <string>
#include <type_traits>

#include "dipole/attitude.hpp"
#include "dipole/epoch_dipole.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/instant.hpp"
#include "dipole/magnetometer.hpp"
#include "dipole/orbit_field.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_interpolation.hpp"
#include "support/catch.hpp"

namespace {

using dipole::instant_problem;
using dipole::tai_instant;
using dipole::time_scale;

constexpr std::int64_t day_s = 86400;

/// Days from 1972-01-01 to y-m-d (proleptic Gregorian), counted here without the library.
std::int64_t days_since_1972(int y, int m, int d) {
  static const int month_days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  auto leap = [](int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; };
  std::int64_t n = 0;
  for (int year = 1972; year < y; ++year) n += leap(year) ? 366 : 365;
  for (int month = 1; month < m; ++month) n += month_days[month - 1] + (month == 2 && leap(y));
  return n + d - 1;
}

tai_instant parsed(const std::string& text, time_scale ts = time_scale::utc,
                   dipole::instant_syntax syntax = {true, false}) {
  tai_instant at;
  const dipole::instant_error e = dipole::parse_instant(text, ts, syntax, at);
  INFO(text);
  REQUIRE(e.ok());
  return at;
}

instant_problem refusal(const std::string& text, time_scale ts = time_scale::utc,
                        dipole::instant_syntax syntax = {true, false}) {
  tai_instant at;
  return dipole::parse_instant(text, ts, syntax, at).problem;
}

}  // namespace

TEST_CASE("UTC text gives TAI seconds with the leap seconds of Bulletin C") {
  // 1972-01-01: TAI - UTC = 10 s; 2017-01-01 on: 37 s.
  CHECK(parsed("1972-01-01T00:00:00Z").s == 10);
  const tai_instant a = parsed("2017-01-01T00:00:00Z");
  CHECK(a.s == days_since_1972(2017, 1, 1) * day_s + 37);
  CHECK(a.ps == 0);
  // The leap second at the end of 2016 is its own second, one before 2017's midnight.
  const tai_instant leap = parsed("2016-12-31T23:59:60.5Z");
  CHECK(leap.s == a.s - 1);
  CHECK(leap.ps == 500'000'000'000);
  CHECK(parsed("2016-12-31T23:59:59Z").s == a.s - 2);
  // The same second in the day-of-year form.
  CHECK(parsed("2016-366T23:59:60.5Z", time_scale::utc, {true, true}).s == leap.s);
}

TEST_CASE("TT and GPS text name the same instants as UTC text") {
  // J2000.0 = 2000-01-01T12:00:00 TT = 11:58:55.816 UTC (TAI - UTC = 32 s in 2000).
  const tai_instant tt = parsed("2000-01-01T12:00:00", time_scale::tt, {false, false});
  const tai_instant utc = parsed("2000-01-01T11:58:55.816Z");
  CHECK(tt.s == utc.s);
  CHECK(tt.ps == utc.ps);
  CHECK(tt.ps == 816'000'000'000);
  // GPS time's origin, 1980-01-06T00:00:00 GPS, was 1980-01-06T00:00:00 UTC (TAI - UTC = 19 s).
  const tai_instant gps = parsed("1980-01-06T00:00:00", time_scale::gps, {false, false});
  CHECK(gps.s == parsed("1980-01-06T00:00:00Z").s);
  CHECK(gps.s == days_since_1972(1980, 1, 6) * day_s + 19);
  // TAI is read as it is.
  CHECK(parsed("1972-01-01T00:00:10", time_scale::tai, {false, false}).s == 10);
}

TEST_CASE("A fraction of any length is exact to the picosecond, and digits below are dropped") {
  CHECK(parsed("2020-02-29T00:00:00.000000000001Z").ps == 1);
  CHECK(parsed("2020-02-29T00:00:00.1234567890129Z").ps == 123'456'789'012);
  CHECK(parsed("2020-02-29T00:00:00.5Z").ps == 500'000'000'000);
}

TEST_CASE("Each refused text has its own problem") {
  CHECK(refusal("2020-01-01T00:00:00") == instant_problem::no_z);
  CHECK(refusal("2020-01-01 00:00:00Z") == instant_problem::malformed);
  CHECK(refusal("2020-01-01T00:00:00.Z") == instant_problem::malformed);
  CHECK(refusal("2020-01-01T00:00:00.5xZ") == instant_problem::malformed);
  CHECK(refusal("2019-366T00:00:00Z", time_scale::utc, {true, true}) ==
        instant_problem::day_of_year_range);
  CHECK(refusal("2019-000T00:00:00Z", time_scale::utc, {true, true}) ==
        instant_problem::day_of_year_range);
  CHECK(refusal("2019-001T00:00:00Z") == instant_problem::malformed);  // no day of year here
  CHECK(refusal("2020-13-01T00:00:00Z") == instant_problem::month_range);
  CHECK(refusal("1971-12-31T23:59:59Z") == instant_problem::before_1972);
  CHECK(refusal("2019-02-29T00:00:00Z") == instant_problem::day_range);
  CHECK(refusal("2020-01-01T24:00:00Z") == instant_problem::hour_minute_range);
  CHECK(refusal("2020-01-01T23:60:00Z") == instant_problem::hour_minute_range);
  // Second 60 only at 23:59 of a day that ends with a leap second.
  CHECK(refusal("2016-12-30T23:59:60Z") == instant_problem::not_a_leap_second);
  CHECK(refusal("2016-12-31T22:59:60Z") != instant_problem::none);
  CHECK(refusal("2016-12-31T23:58:60Z") != instant_problem::none);
  CHECK(refusal("2016-12-31T23:59:60", time_scale::tai, {false, false}) ==
        instant_problem::second_60_not_utc);
  // UTC starts at 1972-01-01T00:00:00 UTC = 00:00:10 TAI = 00:00:42.184 TT: earlier TAI and TT
  // texts of 1972 have no UTC; the first UTC second is taken in every scale.
  CHECK(refusal("1972-01-01T00:00:09.999", time_scale::tai, {false, false}) ==
        instant_problem::before_utc_start);
  CHECK(refusal("1972-01-01T00:00:00", time_scale::tt, {false, false}) ==
        instant_problem::before_utc_start);
  CHECK(parsed("1972-01-01T00:00:42.184", time_scale::tt, {false, false}).s == 10);
}

TEST_CASE("An instant's UTC day, second and civil fields, across the leap second") {
  const tai_instant leap = parsed("2016-12-31T23:59:60.25Z");
  const dipole::utc_split u = dipole::utc_from_tai(leap.s, 0.25);
  CHECK(u.mjd == 57753);  // 2016-12-31
  CHECK(u.second_of_day == 86400);
  const dipole::utc_fields c = dipole::civil_of(u);
  CHECK((c.year == 2016 && c.month == 12 && c.day == 31));
  CHECK((c.hour == 23 && c.minute == 59 && c.second == 60));
  const dipole::utc_fields next = dipole::civil_of(dipole::utc_from_tai(leap.s + 1, 0.0));
  CHECK((next.year == 2017 && next.month == 1 && next.day == 1 && next.second == 0));
  // The day has 86401 SI seconds: the Julian date's fraction is (86400 + 0.25) / 86401.
  const dipole::julian_date jd = dipole::utc_julian_date(u);
  CHECK(jd.jd1 == 2400000.5 + 57753);
  CHECK(jd.jd2 == 86400.25 / 86401.0);
}

TEST_CASE("Unix times (no leap seconds) and instants") {
  tai_instant at;
  CHECK_FALSE(dipole::instant_of_unix_ns(0, at));  // 1970: before UTC's supported span
  // 1972-01-01T00:00:00 UTC is 730 days after 1970-01-01; TAI - UTC was 10 s.
  REQUIRE(dipole::instant_of_unix_ns(std::int64_t(730) * day_s * 1'000'000'000 + 7, at));
  CHECK(at.s == 10);
  CHECK(at.ps == 7000);
  // 2017-01-01T00:00:00 UTC in Unix seconds: the same instant as its text.
  const std::int64_t unix_2017 = (days_since_1972(2017, 1, 1) + 730) * day_s;
  REQUIRE(dipole::instant_of_unix_ns(unix_2017 * 1'000'000'000, at));
  CHECK(at.s == parsed("2017-01-01T00:00:00Z").s);
  CHECK(dipole::unix_us_of(at.s, 0.0) == unix_2017 * 1'000'000);
  // Inside the leap second, datetime64 is held at the last microsecond of 2016-12-31.
  CHECK(dipole::unix_us_of(at.s - 1, 0.5) == unix_2017 * 1'000'000 - 1);
  // A fraction rounds to the microsecond, and a round-up carries into the next second.
  CHECK(dipole::unix_us_of(at.s, 0.9999996) == unix_2017 * 1'000'000 + 1'000'000);
}

TEST_CASE("A Unix time's UTC Julian date, through the civil time") {
  // 2016-12-31T23:59:59.5 UTC: MJD 57753, a day of 86401 SI seconds (it ends with a leap second),
  // so the fraction is 86399.5 / 86401; Unix has no leap seconds: 17166 days after 1970-01-01.
  const std::int64_t ns = (std::int64_t(17166) * day_s + 86399) * 1'000'000'000 + 500'000'000;
  const auto jd = dipole::utc_julian_date_of_unix_ns(ns);
  REQUIRE(jd.ok());
  CHECK(jd.value.jd1 == 2400000.5 + 57753);
  CHECK(jd.value.jd2 == 86399.5 / 86401.0);
  CHECK_FALSE(dipole::utc_julian_date_of_unix_ns(0).ok());  // 1970: before UTC's span here
}

TEST_CASE("offset_by and seconds_between") {
  const tai_instant origin{1000, 750'000'000'000};
  const dipole::tai_seconds t = dipole::offset_by(origin, 0.5);
  CHECK(t.s == 1001);
  CHECK(t.fraction == 0.25);
  CHECK(dipole::seconds_between(origin, tai_instant{1002, 250'000'000'000}) == 1.5);
  CHECK(dipole::offset_by(origin, -0.75).s == 1000);
  CHECK(dipole::offset_by(origin, -0.75).fraction == 0.0);
}

// docs/style.md, "Results and errors": nothing converts to bool, so `if (r)` cannot compile and
// cannot be read two ways; every result has its value under one name.
namespace {
template <class... T>
constexpr bool none_converts_to_bool = (!std::is_constructible_v<bool, T> && ...);
static_assert(none_converts_to_bool<
              dipole::time_error, dipole::tle_error, dipole::sgp4_error, dipole::instant_error,
              dipole::interpolation_error, dipole::trajectory_field_error, dipole::param_error,
              dipole::igrf_status, dipole::attitude_error, dipole::magnetometer_error,
              dipole::sgp4_result, dipole::time_result<dipole::julian_date>,
              dipole::igrf_model_result<double>, dipole::epoch_dipole_result<double>,
              dipole::orbit_field_model_result<double>, dipole::attitude_result<double>,
              dipole::magnetometer_build<double>>);
static_assert(std::is_same_v<decltype(dipole::sgp4_result::value), dipole::teme_state>);
static_assert(
    std::is_same_v<decltype(dipole::epoch_dipole_result<double>::error), dipole::igrf_status>);
}  // namespace

TEST_CASE("Every result reads the same way: value, error, ok(), status()") {
  const dipole::epoch_dipole_result<double> good = dipole::make_epoch_dipole<double>(2020.0);
  const dipole::epoch_dipole_result<double> bad = dipole::make_epoch_dipole<double>(1850.0);
  CHECK(good.ok());
  CHECK(good.value.moment_Wbm > 0);
  CHECK_FALSE(bad.ok());
  CHECK(bad.status().problem == dipole::igrf_problem::year_out_of_range);
}
