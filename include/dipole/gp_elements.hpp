#pragma once
// A general-perturbations (GP) element set: the mean elements of one object at one epoch, as
// NORAD/USSPACECOM publish them, independent of the text that carried them. The TLE is one
// encoding (dipole/tle.hpp, parse_tle); the CCSDS Orbit Mean-Elements Message (OMM, CCSDS
// 502.0-B-3) in KVN or XML and CelesTrak's JSON and CSV are others, whose field names the
// members cite. SGP4 starts from one (dipole/sgp4.hpp, sgp4_elements_of).
//
// SI inside: angles in radians, rates per second; B* keeps SGP4's unit, per Earth radius (the
// gravity model's radius, which the theory divides by). The epoch is exact: the UTC day and
// picoseconds into it, as OMM's EPOCH (UTC, microseconds) writes it; no two-digit year.
// No allocation, no exceptions, no iostream: names live in fixed arrays, errors are values.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string_view>

#include "dipole/instant.hpp"
#include "dipole/time.hpp"

namespace dipole {

/// The most characters an OBJECT_NAME may hold here (a TLE's name line holds 24).
inline constexpr std::size_t gp_name_capacity = 64;
/// The largest catalogue number: nine digits (CelesTrak's numbers from 100000 on, 2026).
inline constexpr std::uint32_t gp_max_catalog_number = 999'999'999;

/// The mean-element theory the elements belong to (OMM MEAN_ELEMENT_THEORY).
enum class mean_element_theory : unsigned char {
  sgp4,     ///< "SGP4" (CelesTrak, Space-Track) or "SGP/SGP4" (CCSDS 502.0-B-3's example)
  sgp4_xp,  ///< "SGP4-XP": not public, so not propagated here
  other     ///< any other (DSST, USM, ...): not SGP4's mean elements
};

/// The theory a MEAN_ELEMENT_THEORY text names (exact, upper case, as CCSDS writes it).
constexpr mean_element_theory mean_element_theory_of(std::string_view text) noexcept {
  if (text == "SGP4" || text == "SGP/SGP4") return mean_element_theory::sgp4;
  if (text == "SGP4-XP") return mean_element_theory::sgp4_xp;
  return mean_element_theory::other;
}

/// One GP element set. The OMM keywords (CCSDS 502.0-B-3, OMM metadata and data) in brackets.
struct gp_elements {
  char object_name[gp_name_capacity + 1] = {};  ///< [OBJECT_NAME], NUL-terminated, may be empty
  /// [OBJECT_ID] COSPAR international designator "YYYY-NNNP{PP}" (a TLE's "YYNNNP{PP}" is
  /// rewritten so, by the TLE's year rule); text of another shape is kept as written.
  char international_designator[12] = {};
  std::uint32_t catalog_number = 0;   ///< [NORAD_CAT_ID] 0 .. 999999999
  char classification = 'U';          ///< [CLASSIFICATION_TYPE] 'U', 'C', 'S' (a TLE's blank kept)
  utc_day_time epoch{};               ///< [EPOCH] exact, UTC
  double mean_motion_rad_s = 0;       ///< [MEAN_MOTION] Kozai mean motion [rad/s]
  double eccentricity = 0;            ///< [ECCENTRICITY] [1]
  double inclination_rad = 0;         ///< [INCLINATION] [rad]
  double raan_rad = 0;                ///< [RA_OF_ASC_NODE] [rad]
  double arg_perigee_rad = 0;         ///< [ARG_OF_PERICENTER] [rad]
  double mean_anomaly_rad = 0;        ///< [MEAN_ANOMALY] [rad]
  double bstar_per_earth_radius = 0;  ///< [BSTAR] SGP4 drag term [1 / Earth radius]
  /// dn/dt [rad/s^2]; OMM's MEAN_MOTION_DOT (and the TLE's columns 34-43) hold half of it
  double mean_motion_dot_rad_s2 = 0;
  /// d2n/dt2 [rad/s^3]; OMM's MEAN_MOTION_DDOT (and the TLE's columns 45-52) hold a sixth of it
  double mean_motion_ddot_rad_s3 = 0;
  std::uint32_t element_set_number = 0;  ///< [ELEMENT_SET_NO]
  std::uint32_t revolution_number = 0;   ///< [REV_AT_EPOCH] revolutions at epoch
  int ephemeris_type = 0;                ///< [EPHEMERIS_TYPE] 0 (TLE) or 2 SGP4; 4 is SGP4-XP
  mean_element_theory theory = mean_element_theory::sgp4;  ///< [MEAN_ELEMENT_THEORY]

  /// The epoch as days since 1950 January 0.0 UTC (JD 2433281.5), SGP4's epoch argument, rounded
  /// as the reference implementations round it: the Julian date (0 h of the day plus the day's
  /// fraction, one rounding) less 2433281.5. For a TLE's epoch this is the double tle.hpp gives
  /// (the fraction of eight decimals is the same correctly rounded quotient either way).
  constexpr double epoch_days_since_1950() const noexcept {
    const double jd_day = 2400000.5 + double(epoch.mjd);
    const double fraction = double(epoch.ps_of_day) / (86400.0 * 1e12);
    return (jd_day + fraction) - 2433281.5;
  }
};

/// Seconds from the element set's epoch to the instant t in UTC days of 86400 s (negative
/// before the epoch), SGP4's time argument: a leap second between the epoch and t adds nothing
/// (Vallado et al. 2006, AIAA 2006-6753; python-sgp4's sgp4(jd, fr); the 18 SDS Astrodynamics
/// Standards' ds50UTC), as the element sets are fitted. t from 1972-01-01 on.
constexpr double seconds_since_epoch(
    const gp_elements& g, const tai_instant& t,
    const leap_second_table& table = default_leap_seconds()) noexcept {
  return utc_day_seconds_between(g.epoch, utc_day_time_of(t, table));
}

/// The same to a split UTC instant (utc_from_tai of a grid time).
constexpr double seconds_since_epoch(const gp_elements& g, const utc_split& utc) noexcept {
  return utc_day_seconds_between(g.epoch, utc);
}

/// The same from a Unix time in ns (numpy's datetime64[ns]): POSIX time counts UTC days of
/// 86400 s as well, so this is exact without a leap-second table (a leap second has no Unix
/// time of its own).
constexpr double seconds_since_epoch_of_unix_ns(const gp_elements& g, std::int64_t ns) noexcept {
  constexpr std::int64_t ns_per_day = 86'400'000'000'000;
  std::int64_t day = ns / ns_per_day, in_day = ns % ns_per_day;
  if (in_day < 0) in_day += ns_per_day, --day;
  return utc_day_seconds_between(g.epoch, utc_day_time{unix_origin_mjd + long(day), in_day * 1000});
}

/// What is wrong with an element set or its message's metadata, if anything.
enum class gp_problem : unsigned char {
  none,
  catalog_number_range,  ///< NORAD_CAT_ID above 999999999
  ephemeris_type_xp,     ///< EPHEMERIS_TYPE 4: SGP4-XP
  ephemeris_type_range,  ///< EPHEMERIS_TYPE outside 0..9
  theory_sgp4_xp,        ///< MEAN_ELEMENT_THEORY SGP4-XP
  theory_not_sgp4,       ///< MEAN_ELEMENT_THEORY neither SGP4 nor SGP4-XP
  ref_frame_not_teme,    ///< REF_FRAME other than TEME
  time_system_not_utc,   ///< TIME_SYSTEM other than UTC
  center_not_earth       ///< CENTER_NAME other than EARTH
};

/// A short description of each problem, naming the field and what is allowed.
constexpr const char* to_string(gp_problem p) noexcept {
  switch (p) {
    case gp_problem::none: return "no error";
    case gp_problem::catalog_number_range:
      return "NORAD_CAT_ID above 999999999; allowed: up to nine digits";
    case gp_problem::ephemeris_type_xp:
      return "EPHEMERIS_TYPE 4 is SGP4-XP, whose theory is not public; allowed: SGP4 sets (0, 2)";
    case gp_problem::ephemeris_type_range: return "EPHEMERIS_TYPE outside 0-9";
    case gp_problem::theory_sgp4_xp:
      return "MEAN_ELEMENT_THEORY SGP4-XP is not public; allowed: SGP4";
    case gp_problem::theory_not_sgp4:
      return "MEAN_ELEMENT_THEORY is not SGP4 (only SGP4 mean elements propagate with SGP4)";
    case gp_problem::ref_frame_not_teme:
      return "REF_FRAME is not TEME (SGP4 elements are TEME); allowed: TEME";
    case gp_problem::time_system_not_utc:
      return "TIME_SYSTEM is not UTC (SGP4 counts UTC days); allowed: UTC";
    case gp_problem::center_not_earth: return "CENTER_NAME is not EARTH; allowed: EARTH";
  }
  return "unknown";
}

/// The result of a check: ok(), or the problem and the offending value as text ("4", "DSST",
/// "1000000000"), cut to 24 characters, for the reader's message.
struct gp_error {
  gp_problem problem = gp_problem::none;
  char found[25] = {};

  constexpr bool ok() const noexcept { return problem == gp_problem::none; }
};

/// The error in one line, e.g. "REF_FRAME is not TEME (SGP4 elements are TEME); allowed: TEME
/// (found: GCRF)"; the value is left out where to_string already names it (SGP4-XP).
struct gp_message {
  char text[160];
};
inline gp_message message(const gp_error& e) noexcept {
  gp_message m{};
  const bool named =
      e.problem == gp_problem::ephemeris_type_xp || e.problem == gp_problem::theory_sgp4_xp;
  if (named || e.found[0] == '\0') {
    std::snprintf(m.text, sizeof m.text, "%s", to_string(e.problem));
  } else {
    std::snprintf(m.text, sizeof m.text, "%s (found: %s)", to_string(e.problem), e.found);
  }
  return m;
}

namespace detail::gp {

constexpr gp_error error_with(gp_problem p, std::string_view text) noexcept {
  gp_error e;
  e.problem = p;
  std::size_t n = 0;
  for (; n < text.size() && n < sizeof e.found - 1; ++n) e.found[n] = text[n];
  e.found[n] = '\0';
  return e;
}

constexpr gp_error error_with(gp_problem p, std::int64_t v) noexcept {
  char digits[24] = {};
  std::size_t n = sizeof digits;
  const bool negative = v < 0;
  std::uint64_t u = negative ? std::uint64_t(0) - std::uint64_t(v) : std::uint64_t(v);
  do {
    digits[--n] = char('0' + u % 10);
    u /= 10;
  } while (u != 0);
  if (negative) digits[--n] = '-';
  return error_with(p, std::string_view(digits + n, sizeof digits - n));
}

}  // namespace detail::gp

/// The element set's own refusals: a catalogue number above nine digits, an SGP4-XP set
/// (EPHEMERIS_TYPE 4, or MEAN_ELEMENT_THEORY SGP4-XP), another theory, an ephemeris type that
/// is no digit. Ephemeris types other than 4 are SGP4's (0 in distributed TLEs, 2 in OMMs).
constexpr gp_error check(const gp_elements& g) noexcept {
  if (g.catalog_number > gp_max_catalog_number)
    return detail::gp::error_with(gp_problem::catalog_number_range, g.catalog_number);
  if (g.ephemeris_type == 4)
    return detail::gp::error_with(gp_problem::ephemeris_type_xp, g.ephemeris_type);
  if (g.ephemeris_type < 0 || g.ephemeris_type > 9)
    return detail::gp::error_with(gp_problem::ephemeris_type_range, g.ephemeris_type);
  if (g.theory == mean_element_theory::sgp4_xp)
    return detail::gp::error_with(gp_problem::theory_sgp4_xp, "SGP4-XP");
  if (g.theory == mean_element_theory::other)
    return detail::gp::error_with(gp_problem::theory_not_sgp4, "");
  return {};
}

/// The metadata of an OMM (CCSDS 502.0-B-3) in its order, as text; the defaults
/// are the only values SGP4's elements can carry.
struct gp_metadata {
  std::string_view center_name = "EARTH";         ///< CENTER_NAME
  std::string_view ref_frame = "TEME";            ///< REF_FRAME
  std::string_view time_system = "UTC";           ///< TIME_SYSTEM
  std::string_view mean_element_theory = "SGP4";  ///< MEAN_ELEMENT_THEORY
};

/// The readers' check of an OMM's metadata: the first value SGP4 cannot take, named, or ok().
constexpr gp_error check(const gp_metadata& m) noexcept {
  using detail::gp::error_with;
  if (m.center_name != "EARTH") return error_with(gp_problem::center_not_earth, m.center_name);
  if (m.ref_frame != "TEME") return error_with(gp_problem::ref_frame_not_teme, m.ref_frame);
  if (m.time_system != "UTC") return error_with(gp_problem::time_system_not_utc, m.time_system);
  switch (mean_element_theory_of(m.mean_element_theory)) {
    case mean_element_theory::sgp4: return {};
    case mean_element_theory::sgp4_xp:
      return error_with(gp_problem::theory_sgp4_xp, m.mean_element_theory);
    case mean_element_theory::other: break;
  }
  return error_with(gp_problem::theory_not_sgp4, m.mean_element_theory);
}

}  // namespace dipole
