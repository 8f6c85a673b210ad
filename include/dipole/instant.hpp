#pragma once
// An exact instant: whole TAI seconds since 1972-01-01T00:00:00 TAI and picoseconds, integers,
// so that one instant given in UTC, TAI, TT or GPS gives the same numbers. The readers, the
// tools and the Python module hold every time as one of these; docs/time-and-frames.md defines
// the scales.
//
// Here: the scales' exact offsets, the UTC day and second of an instant (leap seconds from a
// leap_second_table, dipole/time.hpp), its UTC Julian date, Unix time (numpy's datetime64,
// which has no leap seconds), and ISO 8601 / CCSDS text: "YYYY-MM-DDThh:mm:ss[.fraction][Z]"
// and the day-of-year form "YYYY-DDDThh:mm:ss[.fraction]" with a fraction of any length
// (digits below a picosecond are dropped). No allocation, no exceptions: errors are values
// (instant_problem); the io layer words them.

#include <cmath>
#include <cstdint>
#include <string_view>

#include "dipole/time.hpp"

namespace dipole {

/// MJD of 1972-01-01, the origin of tai_instant (and the first day of the leap-second tables).
inline constexpr long tai_origin_mjd = 41317;
/// Picoseconds per second.
inline constexpr std::int64_t ps_per_s = 1'000'000'000'000;

/// An instant: TAI seconds since 1972-01-01T00:00:00 TAI, whole seconds and picoseconds.
struct tai_instant {
  std::int64_t s = 0;
  std::int64_t ps = 0;  ///< in [0, ps_per_s)
};

/// Seconds from a to b (b - a), rounded once.
constexpr double seconds_between(const tai_instant& a, const tai_instant& b) noexcept {
  return double(b.s - a.s) + double(b.ps - a.ps) * 1e-12;
}

/// An instant as whole TAI seconds plus a fraction of a second in [0, 1): what a time offset
/// from an instant gives (the fraction then carries the offset's rounding).
struct tai_seconds {
  std::int64_t s = 0;
  double fraction = 0;
};

/// The instant t seconds after `origin`.
inline tai_seconds offset_by(const tai_instant& origin, double t) noexcept {
  const double total = double(origin.ps) * 1e-12 + t;
  const double whole = std::floor(total);
  return {origin.s + std::int64_t(whole), total - whole};
}

/// An instant as whole seconds plus a fraction.
constexpr tai_seconds split(const tai_instant& e) noexcept { return {e.s, double(e.ps) * 1e-12}; }

/// The time scales an instant can be read in.
enum class time_scale : unsigned char { utc, tai, tt, gps };

/// TT - TAI = 32.184 s exactly (IAU 1991 Resolution A4), as whole seconds and picoseconds.
inline constexpr tai_instant tt_minus_tai_exact{32, 184'000'000'000};
static_assert(double(tt_minus_tai_exact.s) + double(tt_minus_tai_exact.ps) / double(ps_per_s) ==
                  tt_minus_tai_s,
              "the exact TT - TAI is time.hpp's tt_minus_tai_s");
/// TAI - GPS = 19 s exactly (GPS time was UTC at its 1980-01-06 origin, when TAI - UTC = 19 s).
inline constexpr std::int64_t tai_minus_gps_s = 19;

/// TAI seconds since the origin at 00:00 UTC of the UTC day mjd (mjd >= tai_origin_mjd).
constexpr std::int64_t tai_at_utc_midnight(
    long mjd, const leap_second_table& table = default_leap_seconds()) noexcept {
  return std::int64_t(mjd - tai_origin_mjd) * 86400 + tai_minus_utc_on(mjd, table);
}

/// A UTC instant: the day, the whole seconds into it, the fraction [s].
struct utc_split {
  long mjd;
  std::int64_t second_of_day;  ///< 0 .. 86399, or 86400 in a leap second
  double fraction;
};

/// The UTC day and second of the instant S + fraction [TAI s since the origin]; S from
/// 1972-01-01T00:00:00 UTC on (S >= 10), where UTC starts.
constexpr utc_split utc_from_tai(std::int64_t S, double fraction,
                                 const leap_second_table& table = default_leap_seconds()) noexcept {
  long mjd = tai_origin_mjd + long(S / 86400);
  while (mjd > tai_origin_mjd && tai_at_utc_midnight(mjd, table) > S) --mjd;
  while (tai_at_utc_midnight(mjd + 1, table) <= S) ++mjd;
  return {mjd, S - tai_at_utc_midnight(mjd, table), fraction};
}

/// A UTC instant exactly as the UTC calendar names it: the day (MJD) and the picoseconds into
/// it (below 86400 s, or 86401 s on a day that ends with a leap second). It needs no leap-second
/// table, so it also holds the element sets' epochs before 1972 (TLE years from 1957), and it
/// gives the time in UTC days that SGP4 counts (utc_day_seconds_between).
struct utc_day_time {
  long mjd = 0;
  std::int64_t ps_of_day = 0;  ///< picoseconds since 00:00 UTC of the day
};

/// The UTC day and time of the instant t (t from 1972-01-01T00:00:00 UTC on, as utc_from_tai).
constexpr utc_day_time utc_day_time_of(
    const tai_instant& t, const leap_second_table& table = default_leap_seconds()) noexcept {
  const utc_split u = utc_from_tai(t.s, 0.0, table);
  return {u.mjd, u.second_of_day * ps_per_s + t.ps};
}

/// The instant of a UTC day and time (mjd >= tai_origin_mjd).
constexpr tai_instant instant_of(const utc_day_time& u,
                                 const leap_second_table& table = default_leap_seconds()) noexcept {
  return {tai_at_utc_midnight(u.mjd, table) + u.ps_of_day / ps_per_s, u.ps_of_day % ps_per_s};
}

/// Seconds from a to b (b - a) counting every UTC day as 86400 s, rounded once: a leap second
/// between them adds nothing, and a time inside one (23:59:60.x) counts as the next day's
/// 00:00:00.x. This is how SGP4's time since epoch is counted (Vallado et al. 2006, "Revisiting
/// Spacetrack Report #3", AIAA 2006-6753: tsince from Julian dates of 86400-s UTC days), and
/// how the element sets are fitted.
constexpr double utc_day_seconds_between(const utc_day_time& a, const utc_day_time& b) noexcept {
  const std::int64_t ps = b.ps_of_day - a.ps_of_day;
  const std::int64_t whole = std::int64_t(b.mjd - a.mjd) * 86400 + ps / ps_per_s;
  return double(whole) + double(ps % ps_per_s) * 1e-12;
}

/// The same to a split UTC instant b (its fraction a double: dipole-track's grid times).
constexpr double utc_day_seconds_between(const utc_day_time& a, const utc_split& b) noexcept {
  const std::int64_t whole =
      std::int64_t(b.mjd - a.mjd) * 86400 + b.second_of_day - a.ps_of_day / ps_per_s;
  return double(whole) + (b.fraction - double(a.ps_of_day % ps_per_s) * 1e-12);
}

/// The UTC (quasi-)Julian date of a split UTC instant (dipole/time.hpp's convention: a day with
/// a leap second has 86401 SI seconds).
inline julian_date utc_julian_date(
    const utc_split& u, const leap_second_table& table = default_leap_seconds()) noexcept {
  const double day_length = utc_day_length_s(u.mjd, table);
  return {2400000.5 + double(u.mjd), (double(u.second_of_day) + u.fraction) / day_length};
}

/// The civil UTC date and whole time of a UTC day and second (second 60 in a leap second).
struct utc_fields {
  int year, month, day, hour, minute, second;
};
constexpr utc_fields civil_of(const utc_split& u) noexcept {
  const calendar_date d = date_from_mjd(u.mjd);
  const std::int64_t sec = u.second_of_day;
  if (sec >= 86400) return {d.year, d.month, d.day, 23, 59, 60};  // the leap second
  return {d.year, d.month, d.day, int(sec / 3600), int((sec % 3600) / 60), int(sec % 60)};
}

/// MJD of 1970-01-01, the origin of Unix time.
inline constexpr long unix_origin_mjd = 40587;

/// Microseconds since 1970-01-01T00:00:00 UTC without leap seconds (numpy's datetime64[us]) of
/// the instant S + fraction, the fraction rounded to the microsecond. A time inside a leap
/// second, which datetime64 cannot name, is held at the last microsecond before the next
/// midnight, so that times never decrease.
inline std::int64_t unix_us_of(std::int64_t S, double fraction,
                               const leap_second_table& table = default_leap_seconds()) noexcept {
  std::int64_t us = std::llround(fraction * 1e6);
  if (us >= 1000000) us -= 1000000, ++S;
  const utc_split u = utc_from_tai(S, 0.0, table);
  const std::int64_t midnight_us = std::int64_t(u.mjd - unix_origin_mjd) * 86400 * 1000000;
  if (u.second_of_day >= 86400) return midnight_us + std::int64_t(86400) * 1000000 - 1;
  return midnight_us + u.second_of_day * 1000000 + us;
}

/// The instant of a Unix time in ns (numpy's datetime64[ns]: UTC without leap seconds), or
/// false for a time before 1972-01-01, where UTC is not supported.
constexpr bool instant_of_unix_ns(
    std::int64_t ns, tai_instant& out,
    const leap_second_table& table = default_leap_seconds()) noexcept {
  constexpr std::int64_t ns_per_day = 86'400'000'000'000, ns_per_s = 1'000'000'000;
  std::int64_t day = ns / ns_per_day, in_day = ns % ns_per_day;
  if (in_day < 0) in_day += ns_per_day, --day;
  const long mjd = unix_origin_mjd + long(day);
  if (mjd < tai_origin_mjd) return false;
  out.s = tai_at_utc_midnight(mjd, table) + in_day / ns_per_s;
  out.ps = (in_day % ns_per_s) * 1000;
  return true;
}

/// The UTC Julian date of a Unix time in ns, through the civil time (utc_to_julian_date), as
/// SGP4's callers take it.
inline time_result<julian_date> utc_julian_date_of_unix_ns(
    std::int64_t ns, const leap_second_table& table = default_leap_seconds()) noexcept {
  constexpr std::int64_t ns_per_day = 86'400'000'000'000;
  constexpr std::int64_t ns_per_minute = 60'000'000'000;
  std::int64_t day = ns / ns_per_day, in_day = ns % ns_per_day;
  if (in_day < 0) in_day += ns_per_day, --day;
  const calendar_date d = date_from_mjd(unix_origin_mjd + long(day));
  utc_civil c;
  c.year = d.year, c.month = d.month, c.day = d.day;
  const std::int64_t minutes = in_day / ns_per_minute;
  c.hour = int(minutes / 60), c.minute = int(minutes % 60);
  c.second = double(in_day % ns_per_minute) / 1e9;
  return utc_to_julian_date(c, table);
}

// ---- Text ------------------------------------------------------------------------------------

/// What a time text may look like.
struct instant_syntax {
  bool require_z = false;  ///< a final 'Z' is required (ISO 8601 UTC); else it is optional
  bool allow_doy = false;  ///< the day-of-year form YYYY-DDD is accepted (CCSDS)
};

/// Why a time text was refused.
enum class instant_problem : unsigned char {
  none,
  no_z,               ///< does not end with Z (instant_syntax::require_z)
  malformed,          ///< not of the form
  day_of_year_range,  ///< a day of year outside 1 .. days in the year
  month_range,        ///< a month outside 1-12
  before_1972,        ///< earlier UTC is not supported
  day_range,          ///< a day outside its month
  hour_minute_range,  ///< an hour above 23 or a minute above 59
  not_a_leap_second,  ///< second 60 where the UTC day ends without a leap second
  civil,              ///< another refusal of the civil UTC time (civil_error says which)
  second_60_not_utc,  ///< second 60 in TAI, TT or GPS, which have no leap seconds
  before_utc_start,   ///< a TAI, TT or GPS time before 1972-01-01T00:00:00 UTC (00:00:10 TAI)
};

/// What an instant_problem means, as a sentence fragment.
constexpr const char* to_string(instant_problem p) noexcept {
  switch (p) {
    case instant_problem::none: return "ok";
    case instant_problem::no_z: return "does not end with Z";
    case instant_problem::malformed: return "is malformed";
    case instant_problem::day_of_year_range: return "has a day of year out of range";
    case instant_problem::month_range: return "has a month out of range (1-12)";
    case instant_problem::before_1972: return "is before 1972 (earlier UTC is not supported)";
    case instant_problem::day_range: return "has a day out of range for its month";
    case instant_problem::hour_minute_range: return "has an hour or minute out of range";
    case instant_problem::not_a_leap_second: return "is not a leap second";
    case instant_problem::civil: return "is not a valid UTC time";
    case instant_problem::second_60_not_utc:
      return "has second 60, which exists only in UTC (TAI, TT and GPS have no leap seconds)";
    case instant_problem::before_utc_start:
      return "is before 1972-01-01T00:00:00 UTC (earlier UTC is not supported)";
  }
  return "unknown";
}

/// The error value of parse_instant: ok(), or the problem (and time.hpp's error for civil).
struct instant_error {
  instant_problem problem = instant_problem::none;
  time_error civil_error{};
  constexpr bool ok() const noexcept { return problem == instant_problem::none; }
};

/// The instant written `text` in scale ts: "YYYY-MM-DDThh:mm:ss[.fraction][Z]", or with
/// syntax.allow_doy also "YYYY-DDDThh:mm:ss[.fraction][Z]". Second 60 only in UTC and only
/// where the day ends with a leap second of `table`.
inline instant_error parse_instant(
    std::string_view text, time_scale ts, instant_syntax syntax, tai_instant& out,
    const leap_second_table& table = default_leap_seconds()) noexcept {
  instant_error err;
  auto fail = [&err](instant_problem p) {
    err.problem = p;
    return err;
  };
  std::string_view t = text;
  const bool has_z = !t.empty() && t.back() == 'Z';
  if (has_z) t.remove_suffix(1);
  if (syntax.require_z && !has_z) return fail(instant_problem::no_z);
  auto digits = [&t](std::size_t pos, std::size_t n, int& v) {
    if (pos + n > t.size()) return false;
    v = 0;
    for (std::size_t k = pos; k < pos + n; ++k) {
      if (t[k] < '0' || t[k] > '9') return false;
      v = v * 10 + (t[k] - '0');
    }
    return true;
  };
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  std::size_t p = 0;
  if (!digits(0, 4, year) || t.size() < 5 || t[4] != '-') return fail(instant_problem::malformed);
  if (t.size() > 8 && t[8] == 'T' && syntax.allow_doy) {  // YYYY-DDD
    int d = 0;
    if (!digits(5, 3, d)) return fail(instant_problem::malformed);
    if (d < 1 || d > days_in_year(year)) return fail(instant_problem::day_of_year_range);
    const calendar_date c = date_from_mjd(mjd_from_date(year, 1, 1) + d - 1);
    month = c.month;
    day = c.day;
    p = 9;
  } else {
    if (!digits(5, 2, month) || t.size() < 11 || t[7] != '-' || !digits(8, 2, day) || t[10] != 'T')
      return fail(instant_problem::malformed);
    p = 11;
  }
  if (!digits(p, 2, hour) || t.size() < p + 8 || t[p + 2] != ':' || !digits(p + 3, 2, minute) ||
      t[p + 5] != ':' || !digits(p + 6, 2, second))
    return fail(instant_problem::malformed);
  p += 8;
  std::int64_t ps = 0;
  if (p < t.size()) {
    if (t[p] != '.' || p + 1 >= t.size()) return fail(instant_problem::malformed);
    std::int64_t scale = ps_per_s / 10;  // the first digit's picoseconds
    for (std::size_t k = p + 1; k < t.size(); ++k) {
      if (t[k] < '0' || t[k] > '9') return fail(instant_problem::malformed);
      ps += (t[k] - '0') * scale;
      scale /= 10;
    }
  }
  if (month < 1 || month > 12) return fail(instant_problem::month_range);
  if (year < 1972) return fail(instant_problem::before_1972);
  if (day < 1 || day > days_in_month(year, month)) return fail(instant_problem::day_range);
  if (hour > 23 || minute > 59) return fail(instant_problem::hour_minute_range);
  const long mjd = mjd_from_date(year, month, day);
  if (ts == time_scale::utc) {
    const utc_civil civil{year, month, day, hour, minute, double(second)};
    const time_error e = validate(civil, table);
    if (!e.ok()) {
      err.civil_error = e;
      return fail(e.problem == time_problem::not_a_leap_second ? instant_problem::not_a_leap_second
                                                               : instant_problem::civil);
    }
    out.s = tai_at_utc_midnight(mjd, table) + hour * 3600 + minute * 60 + second;
    out.ps = ps;
    return err;
  }
  if (second > 59) return fail(instant_problem::second_60_not_utc);
  std::int64_t s = std::int64_t(mjd - tai_origin_mjd) * 86400 + hour * 3600 + minute * 60 + second;
  if (ts == time_scale::tt) {  // TAI = TT - (TT - TAI)
    s -= tt_minus_tai_exact.s;
    ps -= tt_minus_tai_exact.ps;
    if (ps < 0) ps += ps_per_s, --s;
  } else if (ts == time_scale::gps) {  // TAI = GPS + 19 s
    s += tai_minus_gps_s;
  }
  // UTC starts at 1972-01-01T00:00:00 UTC = 00:00:10 TAI: earlier instants have no UTC here.
  if (s < tai_at_utc_midnight(tai_origin_mjd, table))
    return fail(instant_problem::before_utc_start);
  out.s = s;
  out.ps = ps;
  return err;
}

}  // namespace dipole
