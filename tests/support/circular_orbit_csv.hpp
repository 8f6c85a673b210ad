#pragma once
// A circular GCRF orbit as an ephemeris CSV, the --ephemeris input of the tests that run
// dipole-track and dipole-calibrate as tools.

#include <cmath>
#include <cstdio>
#include <string>

namespace dipole::test {

/// The "%.17g" text of v, which reads back to the same double.
inline std::string round_trip_decimal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The CSV "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s" of a circular orbit of radius 6878 km
/// and inclination `inc_rad` in GCRF (the ascending node on x, the satellite there at the
/// start), sampled every 60 s from 2025-03-01T00:00:00Z for `minutes` minutes (minutes + 1
/// rows, minutes < 1440); each number in round_trip_decimal's text.
inline std::string circular_orbit_csv(double inc_rad, int minutes) {
  const double mu = 398600.4418, a = 6878.0;  // Earth's GM [km^3/s^2], the radius [km]
  const double n = std::sqrt(mu / (a * a * a));
  std::string s = "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n";
  for (int k = 0; k <= minutes; ++k) {
    const double u = n * 60.0 * k;
    const double x = a * std::cos(u), y = a * std::sin(u);
    const double vx = -a * n * std::sin(u), vy = a * n * std::cos(u);
    char when[40];
    std::snprintf(when, sizeof when, "2025-03-01T%02d:%02d:00Z", k / 60, k % 60);
    s += std::string(when) + "," + round_trip_decimal(x) + "," +
         round_trip_decimal(y * std::cos(inc_rad)) + "," +
         round_trip_decimal(y * std::sin(inc_rad)) + "," + round_trip_decimal(vx) + "," +
         round_trip_decimal(vy * std::cos(inc_rad)) + "," +
         round_trip_decimal(vy * std::sin(inc_rad)) + "\n";
  }
  return s;
}

}  // namespace dipole::test
