#pragma once
// Time scales: civil UTC <-> two-part Julian dates, TAI and TT through a leap-second table, UT1
// from UTC and a user's dUT1, and the decimal year the field models take. docs/time-and-frames.md
// defines the scales and the conventions used here.
//
// Julian dates are two-part (jd1 + jd2 days, both double): one double near 2.45e6 days resolves
// only ~40 us, two parts keep sub-microsecond precision. Dates produced here have jd1 = the
// Julian date of 0 h of the day (2400000.5 + MJD, exact in double) and jd2 = the day fraction.
//
// UTC Julian dates follow the usual quasi-Julian-date convention for UTC (the one SOFA/ERFA
// use): on a day with a leap second the day has 86401 SI seconds and jd2 = seconds / 86401, so
// that 23:59:60.5 stays inside its own day and every UTC second has one Julian date.
//
// Range: UTC from 1972-01-01 on (before that UTC had "rubber" seconds and fractional offsets,
// which this library does not model: an error value). After the table's last entry the last
// TAI-UTC value is used unchanged; when the IERS announces a new leap second (IERS Bulletin C),
// supply a newer table:
//
//   static constexpr dipole::leap_second_entry my_entries[] = {
//       {1972, 1, 10}, ... , {2017, 1, 37}, {2029, 7, 38}};   // all past entries, then the new
//   constexpr dipole::leap_second_table my_table{my_entries, std::size(my_entries)};
//   auto tai = dipole::utc_to_tai(utc, my_table);             // every function takes the table
//
// validate(table) checks such a table (starts 1972-01-01, months increase, steps of +-1 s).

#include <cmath>
#include <cstddef>
#include <limits>

#include "dipole/result.hpp"

namespace dipole {

/// A two-part Julian date: the instant jd1 + jd2 days. Split it any way; functions here return
/// jd1 = 0 h of the day (2400000.5 + MJD) and jd2 = the fraction of that day.
struct julian_date {
  double jd1 = 0.0;
  double jd2 = 0.0;

  /// The Modified Julian Date (JD - 2400000.5), one double (resolution ~1e-11 day ~ 1 us).
  constexpr double mjd() const noexcept { return (jd1 - 2400000.5) + jd2; }
};

/// JD of the epoch J2000.0 (2000-01-01 12:00 TT) and days per Julian century.
inline constexpr double jd_j2000 = 2451545.0;
inline constexpr double days_per_julian_century = 36525.0;
/// Seconds per day of 86400 SI seconds.
inline constexpr double seconds_per_day = 86400.0;
/// TT - TAI [s] (IAU 1991 Resolution A4, recommendation IV: TT = TAI + 32.184 s).
inline constexpr double tt_minus_tai_s = 32.184;
/// |dUT1| must stay below this [s]: the IERS keeps |UT1 - UTC| < 0.9 s by leap seconds.
inline constexpr double max_abs_dut1_s = 0.9;

/// A civil UTC date and time (Gregorian calendar). second is in [0, 60), or in [60, 61) in the
/// last minute of a day that ends with a leap second.
struct utc_civil {
  int year = 2000;
  int month = 1;
  int day = 1;
  int hour = 0;
  int minute = 0;
  double second = 0.0;
};

/// One TAI-UTC step: from year-month-01 00:00 UTC on, TAI - UTC = tai_minus_utc_s seconds.
struct leap_second_entry {
  int year;
  int month;
  int tai_minus_utc_s;
};

/// A leap-second table: a view of entries in increasing date order (no ownership, no copy),
/// and the UTC day from which the bulletin it was made from no longer vouches for it (IERS
/// Leap_Second.dat "File expires on", the IETF leap-seconds.list #@ line): a leap second
/// announced after that is not in it. 0: no expiry stated.
struct leap_second_table {
  const leap_second_entry* entries;
  std::size_t size;
  long expires_mjd = 0;
};

/// TAI - UTC since 1972, from IERS Bulletin C (IERS Earth Orientation Centre, Paris
/// Observatory): the history table of TAI-UTC and Bulletin C 52 (July 2016), which announced the
/// last leap second so far, at the end of 2016-12-31. data/PROVENANCE.md has the details.
inline constexpr leap_second_entry iers_leap_seconds_2017[] = {
    {1972, 1, 10}, {1972, 7, 11}, {1973, 1, 12}, {1974, 1, 13}, {1975, 1, 14}, {1976, 1, 15},
    {1977, 1, 16}, {1978, 1, 17}, {1979, 1, 18}, {1980, 1, 19}, {1981, 7, 20}, {1982, 7, 21},
    {1983, 7, 22}, {1985, 7, 23}, {1988, 1, 24}, {1990, 1, 25}, {1991, 1, 26}, {1992, 7, 27},
    {1993, 7, 28}, {1994, 7, 29}, {1996, 1, 30}, {1997, 7, 31}, {1999, 1, 32}, {2006, 1, 33},
    {2009, 1, 34}, {2012, 7, 35}, {2015, 7, 36}, {2017, 1, 37}};

/// The built-in table's expiry: 2027-06-28 (MJD 61584), that of IERS Bulletin C 72 (July 2026,
/// no leap second at the end of 2026-12-31), as IERS Leap_Second.dat states it
/// (tests/data/Leap_Second.dat; data/PROVENANCE.md).
inline constexpr long iers_leap_seconds_expires_mjd = 61584;

/// The built-in table (the last announced leap second: 2016-12-31 23:59:60).
constexpr leap_second_table default_leap_seconds() noexcept {
  return {iers_leap_seconds_2017, sizeof(iers_leap_seconds_2017) / sizeof(leap_second_entry),
          iers_leap_seconds_expires_mjd};
}

/// Whether the UTC day mjd is on or after the table's expiry (never, for a table without one):
/// a time there may have a leap second the table does not know.
constexpr bool past_expiry(long mjd, const leap_second_table& table) noexcept {
  return table.expires_mjd > 0 && mjd >= table.expires_mjd;
}

/// Which input was rejected.
enum class time_field : unsigned char {
  none,
  year,
  month,
  day,
  hour,
  minute,
  second,
  julian_date,
  dut1,
  leap_second_table
};

/// Why it was rejected.
enum class time_problem : unsigned char {
  none,
  not_finite,         ///< NaN or infinite
  before_1972,        ///< UTC before 1972-01-01 (or before the table's first entry)
  out_of_range,       ///< outside its calendar range (month 1-12, day of that month, ...)
  not_a_leap_second,  ///< second >= 60 on a day that does not end with a leap second there
  dut1_too_large,     ///< |dUT1| >= 0.9 s
  table_not_ordered,  ///< leap-second entries not in increasing date order, or empty
  table_bad_step,     ///< consecutive TAI-UTC values differ by other than +-1 s
  table_bad_start,    ///< the table does not start at 1972-01-01 with TAI-UTC = 10 s
  past_table_expiry   ///< a UTC day on or after the table's expiry (value: the expiry's MJD)
};

/// The error value: ok(), or the field, the reason and the offending value.
struct time_error {
  time_field field = time_field::none;
  time_problem problem = time_problem::none;
  double value = 0.0;

  constexpr bool ok() const noexcept { return problem == time_problem::none; }
};

/// A value or the reason there is none (value is meaningless unless ok()).
template <class T>
using time_result = result<T, time_error>;

/// The name of a field, e.g. "month".
constexpr const char* to_string(time_field f) noexcept {
  switch (f) {
    case time_field::none: return "none";
    case time_field::year: return "year";
    case time_field::month: return "month";
    case time_field::day: return "day";
    case time_field::hour: return "hour";
    case time_field::minute: return "minute";
    case time_field::second: return "second";
    case time_field::julian_date: return "julian_date";
    case time_field::dut1: return "dut1";
    case time_field::leap_second_table: return "leap_second_table";
  }
  return "unknown";
}

/// What is allowed, as a sentence fragment.
constexpr const char* to_string(time_problem p) noexcept {
  switch (p) {
    case time_problem::none: return "ok";
    case time_problem::not_finite: return "must be finite";
    case time_problem::before_1972:
      return "must be on or after 1972-01-01 UTC (earlier UTC is not supported)";
    case time_problem::out_of_range:
      return "is outside its calendar range (month 1-12, day 1-28..31, hour 0-23, minute 0-59, "
             "second 0 to below 60, year up to 9999)";
    case time_problem::not_a_leap_second:
      return "may reach 60 only in the last minute of a day that ends with a leap second";
    case time_problem::dut1_too_large: return "must satisfy |dUT1| < 0.9 s";
    case time_problem::table_not_ordered:
      return "must list entries in increasing date order (and not be empty)";
    case time_problem::table_bad_step: return "must change TAI-UTC by +-1 s per entry";
    case time_problem::table_bad_start: return "must start with 1972-01 and TAI-UTC = 10 s";
    case time_problem::past_table_expiry:
      return "must be before the leap-second table's expiry (a leap second announced since is "
             "not in it)";
  }
  return "unknown";
}

// --- Calendar ----------------------------------------------------------------------------------

/// Gregorian leap year.
constexpr bool is_leap_year(int year) noexcept {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

/// Days in a month of a year (0 for a month outside 1-12).
constexpr int days_in_month(int year, int month) noexcept {
  constexpr int days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month < 1 || month > 12) return 0;
  return month == 2 && is_leap_year(year) ? 29 : days[month - 1];
}

/// Days in a year: 365 or 366.
constexpr int days_in_year(int year) noexcept { return is_leap_year(year) ? 366 : 365; }

/// The MJD of 0 h of a Gregorian date (year >= 1, valid month and day). Fliegel & Van Flandern,
/// Communications of the ACM 11 (1968) 657, the JD of noon, minus 2400001 for the MJD.
constexpr long mjd_from_date(int year, int month, int day) noexcept {
  const long y = year, m = month, d = day;
  const long a = (m - 14) / 12;  // -1 for January and February, else 0
  const long jdn = (1461 * (y + 4800 + a)) / 4 + (367 * (m - 2 - 12 * a)) / 12 -
                   (3 * ((y + 4900 + a) / 100)) / 4 + d - 32075;
  return jdn - 2400001;
}

/// A Gregorian date from an MJD day number (the inverse of mjd_from_date; same reference).
struct calendar_date {
  int year;
  int month;
  int day;
};
constexpr calendar_date date_from_mjd(long mjd) noexcept {
  long l = mjd + 2400001 + 68569;
  const long n = (4 * l) / 146097;
  l -= (146097 * n + 3) / 4;
  const long i = (4000 * (l + 1)) / 1461001;
  l = l - (1461 * i) / 4 + 31;
  const long j = (80 * l) / 2447;
  const long d = l - (2447 * j) / 80;
  l = j / 11;
  const long m = j + 2 - 12 * l;
  const long y = 100 * (n - 49) + i + l;
  return {static_cast<int>(y), static_cast<int>(m), static_cast<int>(d)};
}

// --- The leap-second table ---------------------------------------------------------------------

/// Checks a user's table: not empty, first entry 1972-01 with 10 s, months 1-12 in increasing
/// order, each step +1 s or -1 s.
constexpr time_error validate(const leap_second_table& table) noexcept {
  if (table.entries == nullptr || table.size == 0)
    return {time_field::leap_second_table, time_problem::table_not_ordered, 0.0};
  const leap_second_entry& first = table.entries[0];
  if (first.year != 1972 || first.month != 1 || first.tai_minus_utc_s != 10)
    return {time_field::leap_second_table, time_problem::table_bad_start, 0.0};
  for (std::size_t k = 1; k < table.size; ++k) {
    const leap_second_entry& a = table.entries[k - 1];
    const leap_second_entry& b = table.entries[k];
    if (b.month < 1 || b.month > 12 || b.year * 12 + b.month <= a.year * 12 + a.month)
      return {time_field::leap_second_table, time_problem::table_not_ordered,
              static_cast<double>(k)};
    const int step = b.tai_minus_utc_s - a.tai_minus_utc_s;
    if (step != 1 && step != -1)
      return {time_field::leap_second_table, time_problem::table_bad_step, static_cast<double>(k)};
  }
  return {};
}

namespace detail {
/// The check every entry point makes before it reads table.entries[0]: a table with no entries
/// (or a null pointer) is an error value, not undefined behaviour. (The full check of a user's
/// table is validate(table), O(size), for the caller to run once.)
constexpr time_error check_table_usable(const leap_second_table& table) noexcept {
  if (table.entries == nullptr || table.size == 0)
    return {time_field::leap_second_table, time_problem::table_not_ordered,
            static_cast<double>(table.size)};
  return {};
}
}  // namespace detail

/// MJD of the table's first day (an empty table: the largest long, every date before it).
constexpr long first_table_mjd(const leap_second_table& table) noexcept {
  if (table.entries == nullptr || table.size == 0) return std::numeric_limits<long>::max();
  return mjd_from_date(table.entries[0].year, table.entries[0].month, 1);
}

/// TAI - UTC [s] during the UTC day mjd (which must be on or after the table's first day; the
/// empty table gives 0).
constexpr int tai_minus_utc_on(long mjd, const leap_second_table& table) noexcept {
  if (table.entries == nullptr || table.size == 0) return 0;
  for (std::size_t k = table.size; k-- > 0;) {
    const leap_second_entry& e = table.entries[k];
    if (mjd >= mjd_from_date(e.year, e.month, 1)) return e.tai_minus_utc_s;
  }
  return table.entries[0].tai_minus_utc_s;
}

/// Length of the UTC day mjd in SI seconds: 86400, or 86401 (86399) when a positive (negative)
/// leap second ends it.
constexpr double utc_day_length_s(long mjd, const leap_second_table& table) noexcept {
  return seconds_per_day +
         static_cast<double>(tai_minus_utc_on(mjd + 1, table) - tai_minus_utc_on(mjd, table));
}

// --- Civil UTC <-> Julian date -----------------------------------------------------------------

/// Checks a civil UTC time: finite second, the calendar ranges, 1972 on, and second >= 60 only
/// in the last minute of a day that ends with a leap second.
inline time_error validate(const utc_civil& t,
                           const leap_second_table& table = default_leap_seconds()) noexcept {
  if (const time_error e = detail::check_table_usable(table); !e.ok()) return e;
  if (!std::isfinite(t.second)) return {time_field::second, time_problem::not_finite, t.second};
  if (t.year > 9999)
    return {time_field::year, time_problem::out_of_range, static_cast<double>(t.year)};
  if (t.month < 1 || t.month > 12)
    return {time_field::month, time_problem::out_of_range, static_cast<double>(t.month)};
  if (t.year < table.entries[0].year ||
      (t.year == table.entries[0].year && t.month < table.entries[0].month))
    return {time_field::year, time_problem::before_1972, static_cast<double>(t.year)};
  if (t.day < 1 || t.day > days_in_month(t.year, t.month))
    return {time_field::day, time_problem::out_of_range, static_cast<double>(t.day)};
  if (t.hour < 0 || t.hour > 23)
    return {time_field::hour, time_problem::out_of_range, static_cast<double>(t.hour)};
  if (t.minute < 0 || t.minute > 59)
    return {time_field::minute, time_problem::out_of_range, static_cast<double>(t.minute)};
  if (!(t.second >= 0.0)) return {time_field::second, time_problem::out_of_range, t.second};
  const double last_minute_s =
      60.0 + (utc_day_length_s(mjd_from_date(t.year, t.month, t.day), table) - seconds_per_day);
  const bool last_minute = t.hour == 23 && t.minute == 59;
  if (!(t.second < (last_minute ? last_minute_s : 60.0))) {
    const bool leap_like = t.second < 61.0 && t.second >= 60.0;
    return {time_field::second,
            leap_like ? time_problem::not_a_leap_second : time_problem::out_of_range, t.second};
  }
  return {};
}

/// A civil UTC time as a UTC (quasi-)Julian date: jd1 = 0 h of the day, jd2 = seconds of day /
/// length of the day (86401 s on a leap-second day).
inline time_result<julian_date> utc_to_julian_date(
    const utc_civil& t, const leap_second_table& table = default_leap_seconds()) noexcept {
  const time_error e = validate(t, table);
  if (!e.ok()) return {{}, e};
  const long mjd = mjd_from_date(t.year, t.month, t.day);
  const double seconds = 3600.0 * t.hour + 60.0 * t.minute + t.second;
  return {{2400000.5 + static_cast<double>(mjd), seconds / utc_day_length_s(mjd, table)}, {}};
}

namespace detail {
/// A UTC Julian date as (MJD day, seconds into that day), checked. Renormalised so that the
/// seconds lie in [0, day length).
struct utc_day_seconds {
  long mjd;
  double seconds;
  int tai_minus_utc_s;  ///< tai_minus_utc_on(mjd), read once for the day
  double day_length_s;  ///< utc_day_length_s(mjd)
};
inline time_result<utc_day_seconds> split_utc(const julian_date& utc,
                                              const leap_second_table& table) noexcept {
  if (const time_error e = check_table_usable(table); !e.ok()) return {{}, e};
  if (!std::isfinite(utc.jd1) || !std::isfinite(utc.jd2))
    return {{}, {time_field::julian_date, time_problem::not_finite, utc.jd1 + utc.jd2}};
  const double a = utc.jd1 - 2400000.5;
  // Day numbers beyond year 9999 (MJD 2973483) are refused before they reach a long.
  if (!(std::fabs(a) < 3.0e6 && std::fabs(utc.jd2) < 3.0e6))
    return {{}, {time_field::julian_date, time_problem::out_of_range, utc.jd1 + utc.jd2}};
  const double whole_a = std::floor(a);
  const double whole_b = std::floor(utc.jd2);
  double fraction = (a - whole_a) + (utc.jd2 - whole_b);  // in [0, 2)
  long mjd = static_cast<long>(whole_a) + static_cast<long>(whole_b);
  if (fraction >= 1.0) {
    fraction -= 1.0;
    ++mjd;
  }
  if (mjd < first_table_mjd(table))
    return {{}, {time_field::julian_date, time_problem::before_1972, utc.jd1 + utc.jd2}};
  // utc_day_length_s(mjd) with the day's TAI - UTC kept for the callers.
  const int offset = tai_minus_utc_on(mjd, table);
  const double length =
      seconds_per_day + static_cast<double>(tai_minus_utc_on(mjd + 1, table) - offset);
  return {{mjd, fraction * length, offset, length}, {}};
}

/// TAI (as utc_to_tai returns it), UT1 (utc_to_ut1, dUT1 checked by the caller) and the decimal
/// year (decimal_year) of a split UTC instant: an instant that needs all three splits it once.
inline julian_date tai_from_split(const utc_day_seconds& s) noexcept {
  const double offset = static_cast<double>(s.tai_minus_utc_s);
  return {2400000.5 + static_cast<double>(s.mjd), (s.seconds + offset) / seconds_per_day};
}
inline julian_date ut1_from_split(const utc_day_seconds& s, double dut1_s) noexcept {
  return {2400000.5 + static_cast<double>(s.mjd), (s.seconds + dut1_s) / seconds_per_day};
}
inline double decimal_year_from_split(const utc_day_seconds& s) noexcept {
  const calendar_date d = date_from_mjd(s.mjd);
  const double day_of_year = static_cast<double>(s.mjd - mjd_from_date(d.year, 1, 1));
  const double day_fraction = s.seconds / s.day_length_s;
  return static_cast<double>(d.year) +
         (day_of_year + day_fraction) / static_cast<double>(days_in_year(d.year));
}
}  // namespace detail

/// A UTC Julian date back to civil time (second to double precision, not rounded).
inline time_result<utc_civil> julian_date_to_utc(
    const julian_date& utc, const leap_second_table& table = default_leap_seconds()) noexcept {
  const time_result<detail::utc_day_seconds> s = detail::split_utc(utc, table);
  if (!s.ok()) return {{}, s.error};
  const calendar_date d = date_from_mjd(s.value.mjd);
  // Whole hours and minutes, capped at 23:59 so that a leap second reads 23:59:60.x.
  int hour = static_cast<int>(s.value.seconds / 3600.0);
  if (hour > 23) hour = 23;
  double rest = s.value.seconds - 3600.0 * hour;
  int minute = static_cast<int>(rest / 60.0);
  if (minute > 59) minute = 59;
  rest -= 60.0 * minute;
  return {{d.year, d.month, d.day, hour, minute, rest}, {}};
}

// --- UTC, TAI, TT, UT1 -------------------------------------------------------------------------

/// TAI from UTC: TAI = UTC + (TAI - UTC) of the UTC day. Returned as jd1 = 0 h UTC of the day,
/// jd2 = (seconds of the UTC day + TAI-UTC) / 86400.
inline time_result<julian_date> utc_to_tai(
    const julian_date& utc, const leap_second_table& table = default_leap_seconds()) noexcept {
  const time_result<detail::utc_day_seconds> s = detail::split_utc(utc, table);
  if (!s.ok()) return {{}, s.error};
  return {detail::tai_from_split(s.value), {}};
}

/// UTC from TAI (the inverse of utc_to_tai): the UTC day whose span holds the instant.
inline time_result<julian_date> tai_to_utc(
    const julian_date& tai, const leap_second_table& table = default_leap_seconds()) noexcept {
  if (const time_error e = detail::check_table_usable(table); !e.ok()) return {{}, e};
  if (!std::isfinite(tai.jd1) || !std::isfinite(tai.jd2))
    return {{}, {time_field::julian_date, time_problem::not_finite, tai.jd1 + tai.jd2}};
  const double a = tai.jd1 - 2400000.5;
  if (!(std::fabs(a) < 3.0e6 && std::fabs(tai.jd2) < 3.0e6))
    return {{}, {time_field::julian_date, time_problem::out_of_range, tai.jd1 + tai.jd2}};
  const double whole_a = std::floor(a);
  const double whole_b = std::floor(tai.jd2);
  long tai_day = static_cast<long>(whole_a) + static_cast<long>(whole_b);
  double tai_fraction = (a - whole_a) + (tai.jd2 - whole_b);  // in [0, 2)
  if (tai_fraction >= 1.0) {
    tai_fraction -= 1.0;
    ++tai_day;
  }
  // TAI runs ahead of UTC by 10 to 37 s: the UTC day is the TAI day if TAI is at least TAI-UTC
  // past its midnight, else the day before (and then the seconds fall short of that day's
  // length by construction).
  const double same_day_s =
      tai_day < first_table_mjd(table)
          ? -1.0
          : tai_fraction * seconds_per_day - static_cast<double>(tai_minus_utc_on(tai_day, table));
  const long mjd = same_day_s >= 0.0 ? tai_day : tai_day - 1;
  if (mjd < first_table_mjd(table))
    return {{}, {time_field::julian_date, time_problem::before_1972, tai.jd1 + tai.jd2}};
  const double seconds = same_day_s >= 0.0 ? same_day_s
                                           : (1.0 + tai_fraction) * seconds_per_day -
                                                 static_cast<double>(tai_minus_utc_on(mjd, table));
  return {{2400000.5 + static_cast<double>(mjd), seconds / utc_day_length_s(mjd, table)}, {}};
}

/// TT from TAI: TT = TAI + 32.184 s.
constexpr julian_date tai_to_tt(const julian_date& tai) noexcept {
  return {tai.jd1, tai.jd2 + tt_minus_tai_s / seconds_per_day};
}
/// TAI from TT.
constexpr julian_date tt_to_tai(const julian_date& tt) noexcept {
  return {tt.jd1, tt.jd2 - tt_minus_tai_s / seconds_per_day};
}

/// TT from UTC.
inline time_result<julian_date> utc_to_tt(
    const julian_date& utc, const leap_second_table& table = default_leap_seconds()) noexcept {
  const time_result<julian_date> tai = utc_to_tai(utc, table);
  if (!tai.ok()) return tai;
  return {tai_to_tt(tai.value), {}};
}

/// Checks dUT1 = UT1 - UTC [s]: finite and |dUT1| < 0.9 s.
constexpr time_error validate_dut1(double dut1_s) noexcept {
  if (!(dut1_s == dut1_s) || dut1_s - dut1_s != 0.0)  // NaN or infinite
    return {time_field::dut1, time_problem::not_finite, dut1_s};
  if (!(dut1_s < max_abs_dut1_s && dut1_s > -max_abs_dut1_s))
    return {time_field::dut1, time_problem::dut1_too_large, dut1_s};
  return {};
}

/// UT1 from UTC and dUT1 = UT1 - UTC [s] (from IERS Bulletin A or B; 0 if unknown, an error of
/// up to 0.9 s, i.e. ~0.4 km along the equator). UT1 = TAI - (TAI - UTC of the day) + dUT1, so
/// that during a leap second UT1 runs on into the next day as TAI does. Returned as jd1 = 0 h
/// UTC of the day, jd2 = (seconds of the UTC day + dUT1) / 86400.
inline time_result<julian_date> utc_to_ut1(
    const julian_date& utc, double dut1_s = 0.0,
    const leap_second_table& table = default_leap_seconds()) noexcept {
  const time_error e = validate_dut1(dut1_s);
  if (!e.ok()) return {{}, e};
  const time_result<detail::utc_day_seconds> s = detail::split_utc(utc, table);
  if (!s.ok()) return {{}, s.error};
  return {detail::ut1_from_split(s.value, dut1_s), {}};
}

// --- Decimal year ------------------------------------------------------------------------------

/// The decimal year of a UTC Julian date: year + (days since 1 January 00:00 UTC) / (days in
/// that year: 365 or 366), a day counted as one whatever its length (a leap-second day's
/// seconds are scaled by 86401, so 23:59:60.9 still belongs to its year). This is the time
/// argument of IGRF and WMM: 2024-03-01 00:00 is 2024 + 60/366, not 2024 + 60/365.
inline time_result<double> decimal_year(
    const julian_date& utc, const leap_second_table& table = default_leap_seconds()) noexcept {
  const time_result<detail::utc_day_seconds> s = detail::split_utc(utc, table);
  if (!s.ok()) return {{}, s.error};
  return {detail::decimal_year_from_split(s.value), {}};
}

/// The decimal year of a civil UTC time (see the Julian-date overload).
inline time_result<double> decimal_year(
    const utc_civil& t, const leap_second_table& table = default_leap_seconds()) noexcept {
  const time_result<julian_date> jd = utc_to_julian_date(t, table);
  if (!jd.ok()) return {{}, jd.error};
  return decimal_year(jd.value, table);
}

/// Julian centuries of TT since J2000.0, the time argument of the precession-nutation series.
constexpr double julian_centuries_since_j2000(const julian_date& jd) noexcept {
  return ((jd.jd1 - jd_j2000) + jd.jd2) / days_per_julian_century;
}

}  // namespace dipole
