#pragma once
// Sidereal time: the Earth rotation angle (IAU 2000) and Greenwich mean sidereal time (IAU 1982)
// at a two-part UT1 Julian date. One implementation for the whole library: the GCRF/TEME -> ITRF
// rotations of dipole/earth_orientation.hpp and SGP4's deep-space resonance phase
// (dipole/sgp4.hpp) both use these. docs/time-and-frames.md defines the angles.

#include <cmath>

#include "dipole/constants.hpp"
#include "dipole/time.hpp"

namespace dipole {

namespace detail {

/// a reduced to [0, 2 pi).
inline double wrap_two_pi(double a) noexcept {
  constexpr double turn = static_cast<double>(constants::two_pi);
  a = std::fmod(a, turn);
  return a < 0.0 ? a + turn : a;
}

}  // namespace detail

/// The Earth rotation angle [rad, 0..2 pi) at UT1 (IAU 2000 Resolution B1.8; IERS Conventions
/// (2010) eq. 5.15): ERA = 2 pi (0.7790572732640 + 1.00273781191135448 Tu), Tu = JD(UT1) -
/// 2451545.0. The whole days of Tu drop out of the fraction, so the day fractions of the two
/// parts are taken first (precision ~1e-16 of a turn instead of ~1e-12).
inline double earth_rotation_angle(const julian_date& ut1) noexcept {
  constexpr double turn = static_cast<double>(constants::two_pi);
  const double tu = (ut1.jd1 - jd_j2000) + ut1.jd2;
  const double turns = 0.7790572732640 + 0.00273781191135448 * tu + std::fmod(ut1.jd1, 1.0) +
                       std::fmod(ut1.jd2, 1.0);
  return detail::wrap_two_pi(turn * turns);
}

/// Greenwich mean sidereal time, IAU 1982 [rad, 0..2 pi) at UT1: the angle of the TEME frame
/// (Aoki et al. 1982, Astron. Astrophys. 105, 359; IERS Conventions (1996) ch. 5):
///   GMST = 24110.54841 s + 8640184.812866 s T + 0.093104 s T^2 - 6.2e-6 s T^3 + UT1 of day,
/// T = Julian centuries of UT1 since J2000.0, taken at the instant (the T terms then carry the
/// ratio of sidereal to solar time).
inline double gmst82(const julian_date& ut1) noexcept {
  constexpr double turn = static_cast<double>(constants::two_pi);
  const double t = julian_centuries_since_j2000(ut1);
  // UT1 seconds since 0 h: the Julian day starts at noon, hence the 43200 s.
  const double day_seconds =
      seconds_per_day * (std::fmod(ut1.jd1, 1.0) + std::fmod(ut1.jd2, 1.0)) - 43200.0;
  const double seconds =
      24110.54841 + ((8640184.812866 + (0.093104 - 6.2e-6 * t) * t) * t) + day_seconds;
  return detail::wrap_two_pi(seconds * (turn / seconds_per_day));
}

/// The rate of GMST82 [rad/s of UT1]: d/dt of the expression above (its T terms give the
/// precession in right ascension on top of the rotation).
inline double gmst82_rate_rad_s(const julian_date& ut1) noexcept {
  constexpr double turn = static_cast<double>(constants::two_pi);
  const double t = julian_centuries_since_j2000(ut1);
  const double seconds_per_century = seconds_per_day * days_per_julian_century;
  const double d_seconds =
      1.0 + (8640184.812866 + (2.0 * 0.093104 - 3.0 * 6.2e-6 * t) * t) / seconds_per_century;
  return d_seconds * (turn / seconds_per_day);
}

}  // namespace dipole
