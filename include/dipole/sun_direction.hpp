#pragma once
// The Sun seen from the Earth's centre: its apparent direction and distance in the GCRF, from
// the low-accuracy solar theory of J. Meeus, "Astronomical Algorithms", 2nd ed. (1998), chapter 25
// ("Solar Coordinates", eqs. 25.1-25.8, the Sun's geometric orbit with the equation of the centre
// to sin 3M, the aberration and the nutation in longitude in their one-term forms), stated there
// to 0.01 deg. The Astronomical Almanac's shorter formulas (section C, "Low precision formulas
// for the Sun") reach 0.015 deg against ERFA over 1950-2050, outside their stated 0.01 deg; this
// theory stays at 0.0097 deg (tests/test_sun_erfa.cpp holds it to ERFA's Earth ephemeris eraEpv00
// with ERFA's aberration eraAb). Apparent: aberration included and the true equator and equinox
// of date, so the GCRF direction is NPB^T of the true-of-date one (earth_orientation.hpp's
// gcrf_to_true_of_date).
//
// Angles are formed in double whatever S (the mean longitude reaches 3.6e4 deg over 1950-2050: a
// float would lose 2e-3 deg in the argument alone); the result is rounded once to S.

#include <cmath>
#include <cstdint>

#include "dipole/earth_orientation.hpp"
#include "dipole/instant.hpp"
#include "dipole/scalar.hpp"
#include "dipole/time.hpp"

namespace dipole {

/// The astronomical unit [m] (IAU 2012 Resolution B2, exact).
inline constexpr double astronomical_unit_m = 149597870700.0;

/// The TT Julian date of an exact instant: TT = TAI + 32.184 s; jd1 = 0 h TAI of the day
/// (2400000.5 + MJD), jd2 = the day's TAI seconds plus 32.184 s, over 86400 (may exceed 1).
inline julian_date tt_julian_date(const tai_instant& t) noexcept {
  const std::int64_t day = t.s >= 0 ? t.s / 86400 : -((-t.s + 86399) / 86400);  // floor
  const std::int64_t second_of_day = t.s - day * 86400;
  return {2400000.5 + double(tai_origin_mjd + day),
          (double(second_of_day) + double(t.ps) * 1e-12 + tt_minus_tai_s) / seconds_per_day};
}

/// The Sun's apparent place from the Earth's centre.
template <class S>
struct sun_position {
  Vector3<S> u_N;  ///< unit vector to the Sun, GCRF components
  S distance_m;    ///< Earth-Sun distance [m]
  Vector3<S> r_N_m() const noexcept { return u_N * distance_m; }  ///< the Sun's position [m]
};

/// The Sun's apparent direction and distance at TT `tt` (Meeus 1998, chapter 25; T in Julian
/// centuries of TT from J2000.0, Meeus's dynamical time; angles in degrees):
///   L0 = 280.46646 + 36000.76983 T + 0.0003032 T^2         geometric mean longitude (25.2)
///   M = 357.52911 + 35999.05029 T - 0.0001537 T^2          mean anomaly (25.3)
///   e = 0.016708634 - 0.000042037 T - 0.0000001267 T^2     eccentricity (25.4)
///   C = (1.914602 - 0.004817 T - 0.000014 T^2) sin M + (0.019993 - 0.000101 T) sin 2M
///       + 0.000289 sin 3M                                  equation of the centre
///   Omega = 125.04 - 1934.136 T
///   lambda = L0 + C - 0.00569 - 0.00478 sin Omega          apparent longitude, beta = 0
///   R = 1.000001018 (1 - e^2) / (1 + e cos(M + C))         distance [au] (25.5)
///   eps = eps0 + 0.00256 cos Omega, eps0 = 23 deg 26' 21.448" - 46.8150" T - 0.00059" T^2
///         + 0.001813" T^3                                  true obliquity (22.2, 25.8)
/// The true-of-date unit vector is (cos lambda, cos eps sin lambda, sin eps sin lambda).
template <class S = double>
sun_position<S> sun_position_gcrf(const julian_date& tt) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const double deg = static_cast<double>(constants::pi) / 180.0;
  const double T = julian_centuries_since_j2000(tt);
  const double L0 = std::remainder(280.46646 + 36000.76983 * T + 0.0003032 * T * T, 360.0);
  const double M = std::remainder(357.52911 + 35999.05029 * T - 0.0001537 * T * T, 360.0) * deg;
  const double e = 0.016708634 - 0.000042037 * T - 0.0000001267 * T * T;
  const double C = (1.914602 - 0.004817 * T - 0.000014 * T * T) * std::sin(M) +
                   (0.019993 - 0.000101 * T) * std::sin(2.0 * M) + 0.000289 * std::sin(3.0 * M);
  const double omega = (125.04 - 1934.136 * T) * deg;
  const double lambda = (L0 + C - 0.00569 - 0.00478 * std::sin(omega)) * deg;
  const double r_au = 1.000001018 * (1.0 - e * e) / (1.0 + e * std::cos(M + C * deg));
  const double eps0_arcsec = 84381.448 - 46.8150 * T - 0.00059 * T * T + 0.001813 * T * T * T;
  const double eps = (eps0_arcsec / 3600.0 + 0.00256 * std::cos(omega)) * deg;
  const Vector3<double> u_tod(std::cos(lambda), std::cos(eps) * std::sin(lambda),
                              std::sin(eps) * std::sin(lambda));
  const Vector3<double> u_gcrf = gcrf_to_true_of_date<double>(tt).transpose() * u_tod;
  return {u_gcrf.cast<S>(), static_cast<S>(r_au * astronomical_unit_m)};
}

/// The same at an exact instant.
template <class S = double>
sun_position<S> sun_position_gcrf(const tai_instant& t) noexcept {
  return sun_position_gcrf<S>(tt_julian_date(t));
}

/// The Sun's apparent direction from the Earth's centre, GCRF unit vector.
template <class S = double>
Vector3<S> sun_direction_gcrf(const tai_instant& t) noexcept {
  return sun_position_gcrf<S>(t).u_N;
}

/// The Sun's direction seen from a spacecraft at r_N [m] (GCRF): the unit vector of
/// R u - r_N. The parallax from the Earth's centre is at most |r| / R (4.5e-5 rad in LEO, 2.8e-4
/// rad at GEO), larger than the theory's error outside LEO: a Sun sensor model should use this.
template <class S>
Vector3<S> sun_direction_from(const sun_position<S>& sun, const Vector3<S>& r_N) noexcept {
  return (sun.r_N_m() - r_N).normalized();
}

}  // namespace dipole
