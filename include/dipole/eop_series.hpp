#pragma once
// An Earth-orientation series: the IERS's tabulated UT1 - UTC, polar motion (x_p, y_p) and,
// where given, the celestial-pole offsets dX, dY and the excess length of day, each at 0 h UTC
// of its day (daily in the IERS files; any spacing here), and their values at any instant.
//
// Interpolation is linear between the two entries around the instant, in the instant's
// fraction of the way between their midnights (counted in SI seconds, so a leap-second day has
// 86401 of them, as the UTC quasi-Julian date of dipole/time.hpp divides it). This is what
// astropy does (astropy.utils.iers.IERS._interpolate, which follows TEMPO), so the two agree to
// rounding. UT1 - UTC jumps by about +1 s at every leap second; the jump happens between the
// entry of the day that ends with the leap second and the next, so the step of TAI - UTC
// between the two entries is taken out of their difference before interpolating (what is
// interpolated is UT1 - TAI, which has no step), and put back for the instant's own UTC day:
//   UT1 - UTC (t) = u0 + f (u1 - u0 - (A1 - A0)) + (A(t) - A0),   f = (t - t0) / (t1 - t0),
// u the tabulated UT1 - UTC, A = TAI - UTC. So UT1 runs on through 23:59:60 without a jump.
// The IERS recommends 4-point Lagrange interpolation and the ocean-tide terms of UT1 and polar
// motion (IERS Conventions (2010) section 8.2 and IERS Gazette 13): diurnal and semidiurnal
// terms up to ~0.1 ms in UT1 and ~0.5 mas in the pole (~5 cm and ~1.5 cm along a low orbit),
// which neither this series nor astropy model.
//
// The series is a view over entries the caller owns (a pointer and a count, as
// leap_second_table is): they must outlive it and not change. No allocation, no exceptions:
// a time outside the series is an error value that names its span. validate(series) checks
// a series once (the readers of dipole/io run it); the per-instant call only checks the time.

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>

#include "dipole/earth_orientation.hpp"
#include "dipole/instant.hpp"
#include "dipole/result.hpp"
#include "dipole/time.hpp"

namespace dipole {

/// One tabulated day: the values at 0 h UTC of the UTC day mjd. dX, dY and LOD are NaN where
/// the file gives none.
struct eop_entry {
  long mjd = 0;         ///< the UTC day (Modified Julian Date of its 0 h UTC)
  double dut1_s = 0.0;  ///< UT1 - UTC [s]
  double xp_rad = 0.0;  ///< polar motion x_p [rad]
  double yp_rad = 0.0;  ///< polar motion y_p [rad]
  double dx_rad = std::numeric_limits<double>::quiet_NaN();  ///< CIP offset dX [rad]
  double dy_rad = std::numeric_limits<double>::quiet_NaN();  ///< CIP offset dY [rad]
  double lod_s = std::numeric_limits<double>::quiet_NaN();   ///< excess length of day [s]
  bool predicted = false;  ///< UT1 - UTC or polar motion is a prediction (IERS flag P)
};

/// A series: a view of entries in increasing day order (no ownership, no copy).
struct eop_series {
  const eop_entry* entries = nullptr;
  std::size_t size = 0;
};

/// The values at one instant.
struct eop_values {
  double dut1_s = 0.0;   ///< UT1 - UTC [s]
  polar_motion pm{};     ///< x_p, y_p [rad]
  cip_offsets dxy{};     ///< dX, dY [rad]; zero where the series has none (has_dxy false)
  bool has_dxy = false;  ///< both entries around the instant give dX and dY
  double lod_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN where not given
  bool predicted = false;                                   ///< an entry used is a prediction
};

/// Why a series or an instant was refused.
enum class eop_problem : unsigned char {
  none,
  empty,           ///< the series has no entries (or a null pointer)
  not_ordered,     ///< the days do not increase strictly (at entry index)
  not_finite,      ///< UT1 - UTC or polar motion is NaN or infinite (at entry index)
  dut1_too_large,  ///< |UT1 - UTC| >= 0.9 s (at entry index)
  before_1972,     ///< a day before 1972-01-01, where UTC starts (at entry index)
  bad_time,        ///< the instant is refused (a UTC date error: see time)
  outside,         ///< the instant is outside the series' span (mjd; first_mjd, last_mjd)
};

/// What is allowed, as a sentence fragment.
constexpr const char* to_string(eop_problem p) noexcept {
  switch (p) {
    case eop_problem::none: return "ok";
    case eop_problem::empty: return "must have at least one entry";
    case eop_problem::not_ordered: return "must list its days in increasing order";
    case eop_problem::not_finite: return "must have finite UT1 - UTC and polar motion";
    case eop_problem::dut1_too_large: return "must satisfy |UT1 - UTC| < 0.9 s";
    case eop_problem::before_1972: return "must start on or after 1972-01-01 (MJD 41317)";
    case eop_problem::bad_time: return "the time is refused";
    case eop_problem::outside: return "is outside the Earth-orientation series";
  }
  return "unknown";
}

/// The error value: the problem, the entry index (for a series), the instant's MJD and the
/// series' span (for outside), the time error behind bad_time.
struct eop_error {
  eop_problem problem = eop_problem::none;
  std::size_t index = 0;
  double mjd = 0.0;  ///< the refused instant (UTC MJD)
  long first_mjd = 0, last_mjd = 0;
  time_error time{};

  constexpr bool ok() const noexcept { return problem == eop_problem::none; }
};

/// A one-line message for an error, e.g. "the time MJD 61900.5 is outside the
/// Earth-orientation series, MJD 48622 to 61799 (1992-01-01 to 2028-01-29)".
struct eop_message {
  char text[160];
};
inline eop_message message(const eop_error& e) noexcept {
  eop_message m{};
  if (e.problem == eop_problem::outside) {
    const calendar_date a = date_from_mjd(e.first_mjd), b = date_from_mjd(e.last_mjd);
    std::snprintf(m.text, sizeof m.text,
                  "the time MJD %.9g is outside the Earth-orientation series, MJD %ld to %ld "
                  "(%04d-%02d-%02d to %04d-%02d-%02d)",
                  e.mjd, e.first_mjd, e.last_mjd, a.year, a.month, a.day, b.year, b.month, b.day);
  } else if (e.problem == eop_problem::bad_time) {
    std::snprintf(m.text, sizeof m.text, "the time: %s %s", to_string(e.time.field),
                  to_string(e.time.problem));
  } else {
    std::snprintf(m.text, sizeof m.text, "the Earth-orientation series %s: entry %zu",
                  to_string(e.problem), e.index);
  }
  return m;
}

template <class T>
using eop_result = result<T, eop_error>;

/// Checks a series: not empty, days from 1972 on in strictly increasing order, UT1 - UTC and
/// polar motion finite, |UT1 - UTC| < 0.9 s. O(size), once per series.
constexpr eop_error validate(const eop_series& series) noexcept {
  if (series.entries == nullptr || series.size == 0) return {eop_problem::empty, 0, 0.0, 0, 0, {}};
  for (std::size_t k = 0; k < series.size; ++k) {
    const eop_entry& e = series.entries[k];
    if (e.mjd < tai_origin_mjd) return {eop_problem::before_1972, k, double(e.mjd), 0, 0, {}};
    if (k > 0 && !(e.mjd > series.entries[k - 1].mjd))
      return {eop_problem::not_ordered, k, double(e.mjd), 0, 0, {}};
    // NaN or infinite (x - x is NaN for both)
    if (!(e.dut1_s - e.dut1_s == 0.0) || !(e.xp_rad - e.xp_rad == 0.0) ||
        !(e.yp_rad - e.yp_rad == 0.0))
      return {eop_problem::not_finite, k, double(e.mjd), 0, 0, {}};
    if (!(e.dut1_s < max_abs_dut1_s && e.dut1_s > -max_abs_dut1_s))
      return {eop_problem::dut1_too_large, k, double(e.mjd), 0, 0, {}};
  }
  return {};
}

namespace detail {

/// The values at seconds_of_day [SI s since 0 h UTC, up to the day's length] into the UTC day
/// mjd. The series must have passed validate().
inline eop_result<eop_values> eop_at(const eop_series& series, long mjd, double seconds_of_day,
                                     const leap_second_table& table) noexcept {
  eop_result<eop_values> out;
  if (series.entries == nullptr || series.size == 0) {
    out.error.problem = eop_problem::empty;
    return out;
  }
  const eop_entry* e = series.entries;
  const std::size_t n = series.size;
  const long first = e[0].mjd, last = e[n - 1].mjd;
  const bool at_last = mjd == last && seconds_of_day == 0.0;
  if (mjd < first || (mjd >= last && !at_last) || !(seconds_of_day >= 0.0)) {
    out.error = {
        eop_problem::outside, 0, double(mjd) + seconds_of_day / seconds_per_day, first, last, {}};
    return out;
  }
  if (at_last) {  // the last entry's own midnight: its values as they are
    const eop_entry& a = e[n - 1];
    out.value.dut1_s = a.dut1_s;
    out.value.pm = {a.xp_rad, a.yp_rad};
    out.value.has_dxy = std::isfinite(a.dx_rad) && std::isfinite(a.dy_rad);
    if (out.value.has_dxy) out.value.dxy = {a.dx_rad, a.dy_rad};
    out.value.lod_s = a.lod_s;
    out.value.predicted = a.predicted;
    return out;
  }
  // lo: the last entry with e[lo].mjd <= mjd (binary search; e[0].mjd <= mjd < e[n-1].mjd).
  std::size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (e[mid].mjd <= mjd)
      lo = mid;
    else
      hi = mid;
  }
  const eop_entry& a = e[lo];
  const eop_entry& b = e[lo + 1];
  // TAI seconds of the two midnights and of the instant, from a's midnight (exact integers).
  const std::int64_t t0 = tai_at_utc_midnight(a.mjd, table);
  const double span = double(tai_at_utc_midnight(b.mjd, table) - t0);
  const double since = double(tai_at_utc_midnight(mjd, table) - t0) + seconds_of_day;
  const double f = since / span;
  auto lerp = [f](double u, double v) { return u + f * (v - u); };
  const int a0 = tai_minus_utc_on(a.mjd, table);
  const double step = double(tai_minus_utc_on(b.mjd, table) - a0);
  out.value.dut1_s =
      a.dut1_s + f * ((b.dut1_s - a.dut1_s) - step) + double(tai_minus_utc_on(mjd, table) - a0);
  out.value.pm = {lerp(a.xp_rad, b.xp_rad), lerp(a.yp_rad, b.yp_rad)};
  out.value.has_dxy = std::isfinite(a.dx_rad) && std::isfinite(a.dy_rad) &&
                      std::isfinite(b.dx_rad) && std::isfinite(b.dy_rad);
  if (out.value.has_dxy) out.value.dxy = {lerp(a.dx_rad, b.dx_rad), lerp(a.dy_rad, b.dy_rad)};
  out.value.lod_s = lerp(a.lod_s, b.lod_s);
  out.value.predicted = a.predicted || b.predicted;
  return out;
}

}  // namespace detail

/// The values at a UTC Julian date (dipole/time.hpp's quasi-Julian-date convention).
inline eop_result<eop_values> eop_values_at(
    const eop_series& series, const julian_date& utc,
    const leap_second_table& table = default_leap_seconds()) noexcept {
  const time_result<detail::utc_day_seconds> s = detail::split_utc(utc, table);
  if (!s.ok()) {
    eop_result<eop_values> out;
    out.error.problem = eop_problem::bad_time;
    out.error.time = s.error;
    return out;
  }
  return detail::eop_at(series, s.value.mjd, s.value.seconds, table);
}

/// The values at an instant (from 1972-01-01T00:00:00 UTC on, as utc_from_tai).
inline eop_result<eop_values> eop_values_at(
    const eop_series& series, const tai_instant& t,
    const leap_second_table& table = default_leap_seconds()) noexcept {
  const utc_split u = utc_from_tai(t.s, 0.0, table);
  return detail::eop_at(series, u.mjd, double(u.second_of_day) + double(t.ps) * 1e-12, table);
}

/// The Earth's orientation at a UTC Julian date with the series' values there: UT1 - UTC,
/// polar motion and, where the series has them, dX and dY (earth_orientation_at's, from the
/// series). Errors: the series' (outside, bad_time); then the frame is NaN as
/// earth_orientation_at makes it.
template <class S = double>
result<earth_orientation_instant<S>, eop_error> earth_orientation_at(
    const julian_date& utc, const eop_series& series,
    const leap_second_table& table = default_leap_seconds()) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  result<earth_orientation_instant<S>, eop_error> out;
  const eop_result<eop_values> v = eop_values_at(series, utc, table);
  if (!v.ok()) {
    out.value =
        earth_orientation_at<S>(julian_date{std::numeric_limits<double>::quiet_NaN(), 0.0}).value;
    out.error = v.error;
    return out;
  }
  const time_result<earth_orientation_instant<S>> eo =
      earth_orientation_at<S>(utc, v.value.dut1_s, v.value.pm, table, v.value.dxy);
  out.value = eo.value;
  if (!eo.ok()) out.error.problem = eop_problem::bad_time, out.error.time = eo.error;
  return out;
}

}  // namespace dipole
