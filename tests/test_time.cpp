// Time scales without an oracle: the decimal year against hand-worked values (leap and common
// years, year boundaries, 29 February, a leap-second day), the leap second itself, the bad
// inputs and their error values, a user-supplied leap-second table, and the three time scales of
// one trajectory sample from one split of its date.
#include <cmath>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "dipole/time.hpp"
#include "dipole/trajectory_field.hpp"
#include "support/catch.hpp"

using dipole::julian_date;
using dipole::time_field;
using dipole::time_problem;
using dipole::utc_civil;

namespace {

double decimal_year_of(const utc_civil& t) {
  const auto y = dipole::decimal_year(t);
  REQUIRE(y.ok());
  return y.value;
}

// Seconds between two two-part dates, differencing the parts first (exact for jd1 on a day).
double seconds_between(const julian_date& a, const julian_date& b) {
  return ((a.jd1 - b.jd1) + (a.jd2 - b.jd2)) * 86400.0;
}

}  // namespace

TEST_CASE("decimal year: hand-worked values at year boundaries, leap days and leap seconds",
          "[time]") {
  // A decimal year is one division of a day count by 365 or 366 (half an ulp of a fraction < 1)
  // plus the year (half an ulp of the year: 1.1e-13 for 1024..2047, 2.3e-13 for 2048..4095):
  // within 1 ulp of the exact value; the expected value rounds as much again: 2 ulp of the
  // expected value (4.5e-13 near 2024, 9.1e-13 for 2100).
  const auto tol = [](double year) { return 2.0 * (std::nextafter(year, 1e300) - year); };
  struct hand_worked {
    utc_civil t;
    double expected;
  };
  const hand_worked cases[] = {
      // Year starts: exactly the integer year.
      {{2024, 1, 1, 0, 0, 0.0}, 2024.0},
      {{2023, 1, 1, 0, 0, 0.0}, 2023.0},
      {{2017, 1, 1, 0, 0, 0.0}, 2017.0},
      // Noon of the last day: 364.5 / 365 in a common year, 365.5 / 366 in a leap year.
      {{2023, 12, 31, 12, 0, 0.0}, 2023.0 + 364.5 / 365.0},
      {{2024, 12, 31, 12, 0, 0.0}, 2024.0 + 365.5 / 366.0},
      // 29 February 2024: 31 + 28 = 59 days have passed, of 366.
      {{2024, 2, 29, 0, 0, 0.0}, 2024.0 + 59.0 / 366.0},
      {{2024, 2, 29, 18, 0, 0.0}, 2024.0 + 59.75 / 366.0},
      // 1 March: day 60 of 366 in 2024, day 59 of 365 in 2023 (the classic leap-day bug would
      // put both at 59 / 365).
      {{2024, 3, 1, 0, 0, 0.0}, 2024.0 + 60.0 / 366.0},
      {{2023, 3, 1, 0, 0, 0.0}, 2023.0 + 59.0 / 365.0},
      // Centuries: 2000 is a leap year (divisible by 400), 2100 is not.
      {{2000, 3, 1, 0, 0, 0.0}, 2000.0 + 60.0 / 366.0},
      {{2100, 3, 1, 0, 0, 0.0}, 2100.0 + 59.0 / 365.0},
      // 2025.0, where IGRF-14 changes from interpolation to its secular variation.
      {{2025, 1, 1, 0, 0, 0.0}, 2025.0},
      {{2024, 12, 31, 23, 59, 59.0}, 2024.0 + (365.0 + 86399.0 / 86400.0) / 366.0},
      // The leap second at the end of 2016 (a leap year): that day has 86401 s, so 23:59:60.5
      // is 86400.5 / 86401 of it and stays inside 2016.
      {{2016, 12, 31, 23, 59, 60.5}, 2016.0 + (365.0 + 86400.5 / 86401.0) / 366.0},
      {{2016, 12, 31, 12, 0, 0.0}, 2016.0 + (365.0 + 43200.0 / 86401.0) / 366.0},
  };
  for (const hand_worked& c : cases) {
    INFO(c.t.year << "-" << c.t.month << "-" << c.t.day << " " << c.t.hour << ":" << c.t.minute
                  << ":" << c.t.second);
    CHECK(std::fabs(decimal_year_of(c.t) - c.expected) <= tol(c.expected));
  }
  // Monotone across the leap second and the year boundary.
  CHECK(decimal_year_of({2016, 12, 31, 23, 59, 59.5}) <
        decimal_year_of({2016, 12, 31, 23, 59, 60.0}));
  CHECK(decimal_year_of({2016, 12, 31, 23, 59, 60.999}) < 2017.0);
}

TEST_CASE("the leap second of 2016-12-31: TAI runs on by exactly one second", "[time]") {
  const auto jd_at = [](const utc_civil& t) {
    const auto r = dipole::utc_to_julian_date(t);
    REQUIRE(r.ok());
    return r.value;
  };
  const auto tai_at = [&](const utc_civil& t) {
    const auto r = dipole::utc_to_tai(jd_at(t));
    REQUIRE(r.ok());
    return r.value;
  };
  const julian_date before = tai_at({2016, 12, 31, 23, 59, 59.0});
  const julian_date leap = tai_at({2016, 12, 31, 23, 59, 60.0});
  const julian_date after = tai_at({2017, 1, 1, 0, 0, 0.0});
  // Each step is one SI second; two-part arithmetic keeps it to ~1e-11 s (10 ulp of the day).
  const double tol_s = 1e-10;
  CHECK(std::fabs(seconds_between(leap, before) - 1.0) <= tol_s);
  CHECK(std::fabs(seconds_between(after, leap) - 1.0) <= tol_s);
  // TAI - UTC: 36 s during 2016-12-31, 37 s from 2017-01-01 (IERS Bulletin C 52).
  CHECK(dipole::tai_minus_utc_on(dipole::mjd_from_date(2016, 12, 31),
                                 dipole::default_leap_seconds()) == 36);
  CHECK(dipole::tai_minus_utc_on(dipole::mjd_from_date(2017, 1, 1),
                                 dipole::default_leap_seconds()) == 37);
  CHECK(dipole::utc_day_length_s(dipole::mjd_from_date(2016, 12, 31),
                                 dipole::default_leap_seconds()) == 86401.0);
  CHECK(dipole::utc_day_length_s(dipole::mjd_from_date(2016, 12, 30),
                                 dipole::default_leap_seconds()) == 86400.0);
  // 2017-01-01 00:00:00 UTC is 00:00:37 TAI (and 00:01:09.184 TT).
  const julian_date midnight = jd_at({2017, 1, 1, 0, 0, 0.0});
  CHECK(std::fabs(seconds_between(after, midnight) - 37.0) <= tol_s);
  CHECK(std::fabs(seconds_between(dipole::tai_to_tt(after), midnight) - 69.184) <= tol_s);

  // Back from TAI: the leap second reads 23:59:60.
  const auto utc = dipole::tai_to_utc(leap);
  REQUIRE(utc.ok());
  const auto civil = dipole::julian_date_to_utc(utc.value);
  REQUIRE(civil.ok());
  CHECK(civil.value.year == 2016);
  CHECK(civil.value.month == 12);
  CHECK(civil.value.day == 31);
  CHECK(civil.value.hour == 23);
  CHECK(civil.value.minute == 59);
  // The second comes back through one product and one division by 86401: a few ulp of 86401 s.
  CHECK(std::fabs(civil.value.second - 60.0) <= 1e-10);
}

TEST_CASE("civil -> Julian date -> civil round trip, and MJD", "[time]") {
  const utc_civil t{2024, 2, 29, 13, 45, 12.345678};
  const auto jd = dipole::utc_to_julian_date(t);
  REQUIRE(jd.ok());
  // MJD 60369 is 2024-02-29 (MJD 51544 = 2000-01-01, plus 8825 days: 24 years incl. 6 leap
  // days = 8766, plus 31 + 28 days of 2024).
  CHECK(jd.value.jd1 == 2400000.5 + 60369.0);
  CHECK(std::fabs(jd.value.jd2 - (13.0 * 3600.0 + 45.0 * 60.0 + 12.345678) / 86400.0) <= 1e-16);
  const auto back = dipole::julian_date_to_utc(jd.value);
  REQUIRE(back.ok());
  CHECK(back.value.year == 2024);
  CHECK(back.value.month == 2);
  CHECK(back.value.day == 29);
  CHECK(back.value.hour == 13);
  CHECK(back.value.minute == 45);
  // One product by 86400 of a fraction with ulp 1.1e-16: ~1e-11 s.
  CHECK(std::fabs(back.value.second - 12.345678) <= 1e-10);
  // The same instant split differently (all of it in jd1 but half a day) gives the same date.
  const auto other = dipole::julian_date_to_utc({jd.value.jd1 + jd.value.jd2 - 0.5, 0.5});
  REQUIRE(other.ok());
  CHECK(other.value.day == 29);
  CHECK(other.value.hour == 13);
}

TEST_CASE("bad times give error values naming the field", "[time][errors]") {
  const auto error_of = [](const utc_civil& t) { return dipole::utc_to_julian_date(t).error; };
  struct bad {
    utc_civil t;
    time_field field;
    time_problem problem;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bad cases[] = {
      {{2024, 13, 1, 0, 0, 0.0}, time_field::month, time_problem::out_of_range},
      {{2024, 0, 1, 0, 0, 0.0}, time_field::month, time_problem::out_of_range},
      {{2023, 2, 29, 0, 0, 0.0}, time_field::day, time_problem::out_of_range},
      {{2024, 4, 31, 0, 0, 0.0}, time_field::day, time_problem::out_of_range},
      {{2024, 1, 1, 24, 0, 0.0}, time_field::hour, time_problem::out_of_range},
      {{2024, 1, 1, 0, 60, 0.0}, time_field::minute, time_problem::out_of_range},
      {{2024, 1, 1, 0, 0, -0.5}, time_field::second, time_problem::out_of_range},
      {{2024, 1, 1, 0, 0, nan}, time_field::second, time_problem::not_finite},
      // 23:59:60 where no leap second was, and in a minute other than the last.
      {{2016, 12, 30, 23, 59, 60.0}, time_field::second, time_problem::not_a_leap_second},
      {{2024, 12, 31, 23, 59, 60.0}, time_field::second, time_problem::not_a_leap_second},
      {{2016, 12, 31, 23, 58, 60.0}, time_field::second, time_problem::not_a_leap_second},
      {{2016, 12, 31, 23, 59, 61.0}, time_field::second, time_problem::out_of_range},
      // Before UTC had whole-second steps.
      {{1971, 12, 31, 23, 59, 59.0}, time_field::year, time_problem::before_1972},
      {{1900, 1, 1, 0, 0, 0.0}, time_field::year, time_problem::before_1972},
  };
  for (const bad& c : cases) {
    INFO(c.t.year << "-" << c.t.month << "-" << c.t.day << " " << c.t.hour << ":" << c.t.minute
                  << ":" << c.t.second);
    const dipole::time_error e = error_of(c.t);
    CHECK_FALSE(e.ok());
    CHECK(e.field == c.field);
    CHECK(e.problem == c.problem);
  }
  // The leap seconds that were are accepted, on 30 June and 31 December.
  CHECK(error_of({2016, 12, 31, 23, 59, 60.999}).ok());
  CHECK(error_of({2015, 6, 30, 23, 59, 60.0}).ok());
  CHECK(error_of({1972, 6, 30, 23, 59, 60.0}).ok());
  CHECK(error_of({1972, 1, 1, 0, 0, 0.0}).ok());
  // The decimal year refuses the same inputs.
  CHECK(dipole::decimal_year(utc_civil{2024, 13, 1, 0, 0, 0.0}).error.field == time_field::month);

  // Julian dates: NaN and pre-1972.
  CHECK(dipole::utc_to_tai({nan, 0.0}).error.problem == time_problem::not_finite);
  CHECK(dipole::utc_to_tai({2400000.5, 41316.0}).error.problem == time_problem::before_1972);
  CHECK(dipole::utc_to_tai({2400000.5, 41317.0}).ok());  // MJD 41317 = 1972-01-01
  CHECK(dipole::tai_to_utc({2400000.5, 41000.0}).error.problem == time_problem::before_1972);
  // 1972-01-01 00:00:05 TAI is still 1971 in UTC; 00:00:10 TAI is UTC's first second.
  CHECK(dipole::tai_to_utc({2400000.5 + 41317.0, 5.0 / 86400.0}).error.problem ==
        time_problem::before_1972);
  const auto first_utc = dipole::tai_to_utc({2400000.5 + 41317.0, 10.0 / 86400.0});
  REQUIRE(first_utc.ok());
  CHECK(first_utc.value.jd1 == 2400000.5 + 41317.0);
  CHECK(std::fabs(first_utc.value.jd2) <= 1e-16);  // one rounding of 10 s / 86400
  // TAI dates split with a second part beyond one day give the same UTC as the normal split.
  const auto split_late = dipole::tai_to_utc({2400000.5 + 60000.0, 1.5});
  const auto split_normal = dipole::tai_to_utc({2400000.5 + 60001.0, 0.5});
  REQUIRE(split_late.ok());
  REQUIRE(split_normal.ok());
  CHECK(split_late.value.jd1 == split_normal.value.jd1);
  CHECK(split_late.value.jd2 == split_normal.value.jd2);
  // 12:00:00 TAI is 11:59:23 UTC on 2023-02-26 (TAI - UTC = 37 s).
  CHECK(std::fabs(split_normal.value.jd2 * 86400.0 - (43200.0 - 37.0)) <= 1e-10);

  // dUT1: |dUT1| < 0.9 s and finite.
  const julian_date utc{2400000.5 + 60000.0, 0.25};
  CHECK(dipole::utc_to_ut1(utc, 0.9).error.problem == time_problem::dut1_too_large);
  CHECK(dipole::utc_to_ut1(utc, -0.9).error.problem == time_problem::dut1_too_large);
  CHECK(dipole::utc_to_ut1(utc, nan).error.problem == time_problem::not_finite);
  CHECK(dipole::utc_to_ut1(utc, 0.9).error.field == time_field::dut1);
  const auto ut1 = dipole::utc_to_ut1(utc, 0.8999);
  REQUIRE(ut1.ok());
  // One division by 86400: ulp of the day fraction (5.6e-17 day = 5e-12 s).
  CHECK(std::fabs(seconds_between(ut1.value, utc) - 0.8999) <= 1e-10);
  // The names and sentences exist for every value used.
  CHECK(std::string(dipole::to_string(time_field::dut1)) == "dut1");
  CHECK(std::string(dipole::to_string(time_problem::dut1_too_large)).find("0.9") !=
        std::string::npos);
}

TEST_CASE("a user-supplied leap-second table with a future leap second", "[time][table]") {
  // The built-in entries, then a hypothetical leap second at the end of 2030-06-30.
  static constexpr dipole::leap_second_entry entries[] = {
      {1972, 1, 10}, {1972, 7, 11}, {1973, 1, 12}, {1974, 1, 13}, {1975, 1, 14}, {1976, 1, 15},
      {1977, 1, 16}, {1978, 1, 17}, {1979, 1, 18}, {1980, 1, 19}, {1981, 7, 20}, {1982, 7, 21},
      {1983, 7, 22}, {1985, 7, 23}, {1988, 1, 24}, {1990, 1, 25}, {1991, 1, 26}, {1992, 7, 27},
      {1993, 7, 28}, {1994, 7, 29}, {1996, 1, 30}, {1997, 7, 31}, {1999, 1, 32}, {2006, 1, 33},
      {2009, 1, 34}, {2012, 7, 35}, {2015, 7, 36}, {2017, 1, 37}, {2030, 7, 38}};
  constexpr dipole::leap_second_table table{entries, std::size(entries)};
  CHECK(dipole::validate(table).ok());
  const utc_civil leap{2030, 6, 30, 23, 59, 60.25};
  CHECK_FALSE(dipole::utc_to_julian_date(leap).ok());  // not a leap second in the built-in table
  const auto jd = dipole::utc_to_julian_date(leap, table);
  REQUIRE(jd.ok());
  const auto tai = dipole::utc_to_tai(jd.value, table);
  REQUIRE(tai.ok());
  const auto next = dipole::utc_to_tai(
      dipole::utc_to_julian_date(utc_civil{2030, 7, 1, 0, 0, 0.0}, table).value, table);
  REQUIRE(next.ok());
  // 23:59:60.25 is 0.75 s before the next midnight, where TAI - UTC becomes 38 s.
  CHECK(std::fabs(seconds_between(next.value, tai.value) - 0.75) <= 1e-10);

  // Bad tables are refused with their reason.
  static constexpr dipole::leap_second_entry late_start[] = {{1973, 1, 12}};
  CHECK(dipole::validate(dipole::leap_second_table{late_start, 1}).problem ==
        time_problem::table_bad_start);
  static constexpr dipole::leap_second_entry unordered[] = {
      {1972, 1, 10}, {1972, 7, 11}, {1972, 3, 12}};
  CHECK(dipole::validate(dipole::leap_second_table{unordered, 3}).problem ==
        time_problem::table_not_ordered);
  static constexpr dipole::leap_second_entry jump[] = {{1972, 1, 10}, {1972, 7, 12}};
  CHECK(dipole::validate(dipole::leap_second_table{jump, 2}).problem ==
        time_problem::table_bad_step);
  CHECK(dipole::validate(dipole::leap_second_table{nullptr, 0}).problem ==
        time_problem::table_not_ordered);
  CHECK(dipole::validate(dipole::default_leap_seconds()).ok());
}

TEST_CASE("calendar: day counts and the MJD epoch", "[time]") {
  CHECK(dipole::mjd_from_date(1858, 11, 17) == 0);  // the MJD epoch
  CHECK(dipole::mjd_from_date(2000, 1, 1) == 51544);
  CHECK(dipole::mjd_from_date(1972, 1, 1) == 41317);
  CHECK(dipole::days_in_month(2024, 2) == 29);
  CHECK(dipole::days_in_month(2023, 2) == 28);
  CHECK(dipole::days_in_month(1900, 2) == 28);
  CHECK(dipole::days_in_month(2000, 2) == 29);
  CHECK(dipole::days_in_year(2024) == 366);
  CHECK(dipole::days_in_year(2100) == 365);
  // date_from_mjd inverts mjd_from_date over 1972-2100, day by day.
  long mismatches = 0;
  for (long mjd = 41317; mjd < 88069; ++mjd) {
    const dipole::calendar_date d = dipole::date_from_mjd(mjd);
    if (dipole::mjd_from_date(d.year, d.month, d.day) != mjd || d.day < 1 ||
        d.day > dipole::days_in_month(d.year, d.month))
      ++mismatches;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("an empty or null leap-second table is an error at every entry point", "[time]") {
  static constexpr dipole::leap_second_entry one[] = {{1972, 1, 10}};
  const dipole::leap_second_table empty{one, 0}, null{nullptr, 5};
  const utc_civil t{2024, 3, 1, 12, 0, 0.0};
  const julian_date jd{2460370.5, 0.5};
  for (const dipole::leap_second_table& table : {empty, null}) {
    INFO("size " << table.size);
    const auto is_table_error = [](const dipole::time_error& e) {
      return e.field == time_field::leap_second_table &&
             e.problem == time_problem::table_not_ordered;
    };
    CHECK(is_table_error(dipole::validate(table)));
    CHECK(is_table_error(dipole::validate(t, table)));
    CHECK(is_table_error(dipole::utc_to_julian_date(t, table).error));
    CHECK(is_table_error(dipole::julian_date_to_utc(jd, table).error));
    CHECK(is_table_error(dipole::utc_to_tai(jd, table).error));
    CHECK(is_table_error(dipole::tai_to_utc(jd, table).error));
    CHECK(is_table_error(dipole::utc_to_tt(jd, table).error));
    CHECK(is_table_error(dipole::utc_to_ut1(jd, 0.1, table).error));
    CHECK(is_table_error(dipole::decimal_year(jd, table).error));
    CHECK(is_table_error(dipole::decimal_year(t, table).error));
    CHECK(dipole::validate(t, table).value == static_cast<double>(table.size));
  }
  // A one-entry table is usable: TAI - UTC = 10 s from 1972 on.
  const dipole::leap_second_table single{one, 1};
  const auto tai = dipole::utc_to_tai(jd, single);
  REQUIRE(tai.ok());
  // jd2 = (43200 + 10) / 86400, one division: half an ulp of 0.5.
  CHECK(std::abs(tai.value.jd2 - 43210.0 / 86400.0) <=
        0.5 * std::numeric_limits<double>::epsilon());
}

TEST_CASE("instant_from_utc is utc_to_tt, utc_to_ut1 and decimal_year of the date", "[time]") {
  // One split of the date serves the three (dipole/trajectory_field.hpp): the same numbers bit
  // for bit and the same first error, on days with and without a leap second.
  const auto same = [](const julian_date& a, const julian_date& b) {
    return a.jd1 == b.jd1 && a.jd2 == b.jd2;
  };
  std::vector<julian_date> dates;
  for (const utc_civil& t :
       {utc_civil{1972, 1, 1, 0, 0, 0.0}, utc_civil{2008, 9, 20, 12, 25, 40.1},
        utc_civil{2016, 12, 31, 23, 59, 60.5}, utc_civil{2024, 2, 29, 23, 59, 59.9},
        utc_civil{2024, 12, 31, 23, 59, 59.999}}) {
    const auto jd = dipole::utc_to_julian_date(t);
    REQUIRE(jd.ok());
    dates.push_back(jd.value);
  }
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> day(0.0, 25000.0), fraction(-2.0, 2.0);
  for (int k = 0; k < 2000; ++k) dates.push_back({2441317.5 + std::floor(day(rng)), fraction(rng)});
  for (const julian_date& utc : dates) {
    for (const double dut1 : {0.0, -0.3, 0.8999}) {
      INFO("jd " << utc.jd1 << " + " << utc.jd2 << ", dUT1 " << dut1);
      // Dates to 2040: past the built-in table's expiry, allowed here (utc_to_tt has no expiry).
      dipole::earth_orientation_inputs eo{dut1, {}};
      eo.allow_past_leap_second_expiry = true;
      const dipole::sample_instant s = dipole::instant_from_utc(utc, eo);
      const auto tt = dipole::utc_to_tt(utc);
      const auto ut1 = dipole::utc_to_ut1(utc, dut1);
      const auto year = dipole::decimal_year(utc);
      REQUIRE(s.ok() == (tt.ok() && ut1.ok() && year.ok()));
      if (!s.ok()) continue;  // a draw before 1972
      CHECK(same(s.tt, tt.value));
      CHECK(same(s.ut1, ut1.value));
      CHECK(s.decimal_year == year.value);
    }
  }
  // The first error: the date's (utc_to_tt's) before dUT1's, then dUT1's.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const julian_date bad_date{nan, 0.0}, early{2441317.5 - 1.0, 0.0}, good = dates[1];
  CHECK(dipole::instant_from_utc(bad_date, {2.0, {}}).error.problem ==
        dipole::utc_to_tt(bad_date).error.problem);
  CHECK(dipole::instant_from_utc(early, {2.0, {}}).error.problem == time_problem::before_1972);
  const dipole::time_error dut1_error = dipole::instant_from_utc(good, {2.0, {}}).error;
  CHECK(dut1_error.field == time_field::dut1);
  CHECK(dut1_error.problem == dipole::utc_to_ut1(good, 2.0).error.problem);
}

TEST_CASE("second 60 exists only at 23:59 of a UTC day that ends with a leap second",
          "[time][leap]") {
  // 2016-12-31 ended with a leap second: 23:59:60 is its only second 60. Minute 59 of every
  // other hour has no second 60, whatever the day.
  CHECK(dipole::utc_to_julian_date(utc_civil{2016, 12, 31, 23, 59, 60.0}).ok());
  for (int hour = 0; hour <= 22; ++hour) {
    INFO("2016-12-31 " << hour << ":59:60");
    const dipole::time_error e =
        dipole::utc_to_julian_date(utc_civil{2016, 12, 31, hour, 59, 60.0}).error;
    CHECK(e.field == time_field::second);
    CHECK(e.problem == time_problem::not_a_leap_second);
  }
  for (int minute : {0, 1, 30, 57, 58}) {
    INFO("2016-12-31 23:" << minute << ":60.5");
    CHECK(dipole::utc_to_julian_date(utc_civil{2016, 12, 31, 23, minute, 60.5}).error.problem ==
          time_problem::not_a_leap_second);
  }
  CHECK(dipole::utc_to_julian_date(utc_civil{2015, 6, 30, 22, 59, 60.0}).error.problem ==
        time_problem::not_a_leap_second);
  CHECK(dipole::utc_to_julian_date(utc_civil{2015, 6, 30, 0, 59, 60.0}).error.problem ==
        time_problem::not_a_leap_second);
}

TEST_CASE("a negative leap second: 23:59:58 is the last second of its day", "[time][leap]") {
  // The built-in entries, then a hypothetical negative leap second at the end of 2030-06-30
  // (TAI - UTC from 37 s to 36 s): that day has 86399 SI seconds.
  static constexpr dipole::leap_second_entry entries[] = {
      {1972, 1, 10}, {1972, 7, 11}, {1973, 1, 12}, {1974, 1, 13}, {1975, 1, 14}, {1976, 1, 15},
      {1977, 1, 16}, {1978, 1, 17}, {1979, 1, 18}, {1980, 1, 19}, {1981, 7, 20}, {1982, 7, 21},
      {1983, 7, 22}, {1985, 7, 23}, {1988, 1, 24}, {1990, 1, 25}, {1991, 1, 26}, {1992, 7, 27},
      {1993, 7, 28}, {1994, 7, 29}, {1996, 1, 30}, {1997, 7, 31}, {1999, 1, 32}, {2006, 1, 33},
      {2009, 1, 34}, {2012, 7, 35}, {2015, 7, 36}, {2017, 1, 37}, {2030, 7, 36}};
  constexpr dipole::leap_second_table table{entries, std::size(entries)};
  CHECK(dipole::validate(table).ok());
  const long day = dipole::mjd_from_date(2030, 6, 30);
  CHECK(dipole::utc_day_length_s(day, table) == 86399.0);
  CHECK(dipole::utc_day_length_s(day - 1, table) == 86400.0);

  // 23:59:58.x exists; 23:59:59 and 23:59:60 do not.
  const utc_civil last{2030, 6, 30, 23, 59, 58.75};
  REQUIRE(dipole::utc_to_julian_date(last, table).ok());
  for (double s : {59.0, 59.5, 60.0}) {
    INFO("23:59:" << s);
    const dipole::time_error e =
        dipole::utc_to_julian_date(utc_civil{2030, 6, 30, 23, 59, s}, table).error;
    CHECK_FALSE(e.ok());
    CHECK(e.field == time_field::second);
  }
  // Other minutes of that day keep their 60 seconds.
  CHECK(dipole::utc_to_julian_date(utc_civil{2030, 6, 30, 23, 58, 59.5}, table).ok());
  CHECK(dipole::utc_to_julian_date(utc_civil{2030, 6, 30, 22, 59, 59.5}, table).ok());

  // TAI runs on: 23:59:58.75 is 0.25 s before the next midnight, where TAI - UTC is 36 s.
  const auto jd_last = dipole::utc_to_julian_date(last, table);
  const auto jd_next = dipole::utc_to_julian_date(utc_civil{2030, 7, 1, 0, 0, 0.0}, table);
  REQUIRE(jd_next.ok());
  const auto tai_last = dipole::utc_to_tai(jd_last.value, table);
  const auto tai_next = dipole::utc_to_tai(jd_next.value, table);
  REQUIRE(tai_last.ok());
  REQUIRE(tai_next.ok());
  // Differences of two-part dates near 2.5e6 days: a few ulps of a day fraction, < 1e-10 s.
  CHECK(std::fabs(seconds_between(tai_next.value, tai_last.value) - 0.25) <= 1e-10);
  // Noon on 1 July: TAI - UTC = 36 s.
  const auto jd_noon = dipole::utc_to_julian_date(utc_civil{2030, 7, 1, 12, 0, 0.0}, table);
  const auto tai_noon = dipole::utc_to_tai(jd_noon.value, table);
  REQUIRE(tai_noon.ok());
  CHECK(std::fabs(seconds_between(tai_noon.value, jd_noon.value) - 36.0) <= 1e-10);
  // Back to civil time: the same second of the short day, and TAI back to UTC.
  const auto civil = dipole::julian_date_to_utc(jd_last.value, table);
  REQUIRE(civil.ok());
  CHECK(civil.value.hour == 23);
  CHECK(civil.value.minute == 59);
  CHECK(std::fabs(civil.value.second - 58.75) <= 1e-9);  // a day fraction's ulp times 86399 s
  const auto utc_back = dipole::tai_to_utc(tai_last.value, table);
  REQUIRE(utc_back.ok());
  CHECK(std::fabs(seconds_between(utc_back.value, jd_last.value)) <= 1e-10);
  // The decimal year of the short day's last instant is still inside 2030's 181st day.
  const auto year = dipole::decimal_year(last, table);
  REQUIRE(year.ok());
  CHECK(year.value < 2030.0 + 181.0 / 365.0);
  CHECK(year.value > 2030.0 + 180.9999 / 365.0);
}
