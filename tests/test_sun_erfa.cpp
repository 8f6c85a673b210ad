// The Sun's apparent direction and distance (dipole/sun_direction.hpp, Meeus's low-accuracy
// theory) against ERFA over 1950-2050: the Earth's heliocentric and
// barycentric position and velocity from eraEpv00 (Bretagnon & Francou's VSOP2000-based fit,
// about 5e-8 au in position), the geometric Sun direction -p_h, then the annual aberration with
// eraAb (the Earth's barycentric velocity over c, the Sun's light deflection included). The light
// time (499 s) moves the Sun about the barycentre by at most 7 km: 5e-8 rad, left out. The
// result is the Sun's apparent (proper) direction in the GCRS, whose axes are the GCRF's.
#include <erfa.h>
#include <erfam.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "dipole/sun_direction.hpp"
#include "support/catch.hpp"

using dipole::julian_date;
using dipole::Vector3;

namespace {

struct erfa_sun {
  Vector3<double> u;   // apparent direction, GCRS
  double distance_au;  // geometric Earth-Sun distance
};

erfa_sun erfa_apparent_sun(const julian_date& tt) {
  double pvh[2][3], pvb[2][3];
  eraEpv00(tt.jd1, tt.jd2, pvh, pvb);
  double p[3] = {-pvh[0][0], -pvh[0][1], -pvh[0][2]};
  const double s = eraPm(p);
  double pn[3];
  eraSxp(1.0 / s, p, pn);
  double v[3];  // barycentric velocity of the Earth in units of c
  eraSxp(ERFA_AULT / ERFA_DAYSEC, pvb[1], v);
  const double bm1 = std::sqrt(1.0 - eraPm(v) * eraPm(v));
  double ppr[3];
  eraAb(pn, v, s, bm1, ppr);
  return {Vector3<double>(ppr[0], ppr[1], ppr[2]).normalized(), s};
}

double angle_between(const Vector3<double>& a, const Vector3<double>& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

TEST_CASE("Sun direction against ERFA eraEpv00 with aberration 1950-2050", "[sun][erfa]") {
  std::mt19937_64 rng(20261224);
  // TT Julian dates from 1950-01-01 to 2050-01-01.
  const double jd_1950 = 2433282.5, jd_2050 = 2469807.5;
  std::uniform_real_distribution<double> day(jd_1950, jd_2050);
  double worst_deg = 0, worst_au = 0, worst_float_deg = 0;
  for (int k = 0; k < 4000; ++k) {
    const double jd = day(rng);
    const julian_date tt{std::floor(jd), jd - std::floor(jd)};
    const erfa_sun ref = erfa_apparent_sun(tt);
    const dipole::sun_position<double> sun = dipole::sun_position_gcrf<double>(tt);
    const dipole::sun_position<float> sun_f = dipole::sun_position_gcrf<float>(tt);
    worst_deg = std::max(worst_deg, angle_between(sun.u_N, ref.u) * 180.0 / M_PI);
    worst_float_deg =
        std::max(worst_float_deg, angle_between(sun_f.u_N.cast<double>(), ref.u) * 180.0 / M_PI);
    worst_au = std::max(worst_au,
                        std::fabs(sun.distance_m / dipole::astronomical_unit_m - ref.distance_au));
    CHECK(std::fabs(sun.u_N.norm() - 1.0) <
          1e-15);  // a rotated unit vector: 3x3 products, a few ulps
  }
  std::printf("Sun vs ERFA 1950-2050: worst direction %.5f deg (float %.5f), distance %.2e au\n",
              worst_deg, worst_float_deg, worst_au);
  // Meeus's stated accuracy of the apparent longitude (Astronomical Algorithms, ch. 25).
  CHECK(worst_deg < 0.01);
  // The same, plus float's rounding of the unit vector (6e-8 rad = 3.4e-6 deg per component).
  CHECK(worst_float_deg < 0.01 + 1e-5);
  // R: what the theory leaves out, the Earth's offset from the Earth-Moon barycentre (4670 km =
  // 3.1e-5 au) and the planets' perturbations (Venus, Jupiter: a few 1e-5 au), with the dropped
  // terms of C (1e-5 au): 1e-4 au (8.1e-5 seen).
  CHECK(worst_au < 1e-4);
}

TEST_CASE("Sun direction at an exact instant equals that at its TT Julian date", "[sun]") {
  // 2024-03-20 03:06 UTC (the March equinox): TAI = UTC + 37 s.
  const dipole::tai_instant t{dipole::tai_at_utc_midnight(dipole::mjd_from_date(2024, 3, 20),
                                                          dipole::default_leap_seconds()) +
                                  3 * 3600 + 6 * 60,
                              0};
  const julian_date tt = dipole::tt_julian_date(t);
  // The same day's TT from ERFA's time scales, for the conversion itself.
  double u1 = 0, u2 = 0, a1 = 0, a2 = 0, t1 = 0, t2 = 0;
  eraDtf2d("UTC", 2024, 3, 20, 3, 6, 0.0, &u1, &u2);
  eraUtctai(u1, u2, &a1, &a2);
  eraTaitt(a1, a2, &t1, &t2);
  // Two doubles near 2.46e6 days: 1 ulp is 4.7e-10 day; the sum is formed differently.
  CHECK(std::fabs((tt.jd1 - t1) + (tt.jd2 - t2)) < 2e-9);
  const Vector3<double> u = dipole::sun_direction_gcrf<double>(t);
  CHECK(u == dipole::sun_position_gcrf<double>(tt).u_N);
  // At the equinox the Sun crosses the equator of date: declination 0 within the theory's 0.01 deg
  // (its declination moves 0.0001 deg in the minute between the instant and the equinox).
  const Vector3<double> u_tod = dipole::gcrf_to_true_of_date<double>(tt) * u;
  CHECK(std::fabs(std::asin(u_tod.z()) * 180.0 / M_PI) < 0.0101);
}
