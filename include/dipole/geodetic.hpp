#pragma once
// WGS84 geodetic latitude, longitude and height <-> Earth-fixed (geocentric) positions, and the
// rotation of a vector from the geocentric into the geodetic north/east/down frame.
//
// Frames as in dipole/ned.hpp. The geodetic NED frame at a point has D along the inward normal
// of the ellipsoid through it; it differs from the geocentric NED frame by a rotation about the
// common E axis by psi = theta_gc - theta_gd (geocentric minus geodetic colatitude), which is
// >= 0 in the northern hemisphere (the geocentric colatitude is the larger there).

#include <cmath>

#include "dipole/ned.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The WGS84 ellipsoid (NIMA TR8350.2, 3rd edition, 2000, table 3.1). Stored as long double so
/// each scalar type gets the correctly rounded value.
namespace wgs84 {
/// Semi-major axis a [m].
inline constexpr long double semi_major_axis_m = 6378137.0L;
/// Inverse flattening 1/f [1].
inline constexpr long double inverse_flattening = 298.257223563L;
/// Flattening f = (a - b) / a [1].
inline constexpr long double flattening = 1.0L / inverse_flattening;
/// First eccentricity squared e^2 = f (2 - f) [1].
inline constexpr long double eccentricity_squared = flattening * (2.0L - flattening);
/// Semi-minor axis b = a (1 - f) [m] (6356752.314245... m).
inline constexpr long double semi_minor_axis_m = semi_major_axis_m * (1.0L - flattening);
}  // namespace wgs84

/// A point given by WGS84 geodetic coordinates.
template <class S>
struct geodetic_position {
  S lat_rad;   ///< geodetic latitude [rad], in [-pi/2, pi/2]
  S lon_rad;   ///< east longitude [rad]
  S height_m;  ///< height above the ellipsoid along its normal [m]
};

/// The geocentric view of a geodetic point: what the field synthesis and the frame rotation need.
template <class S>
struct geocentric_point {
  Vector3<S> r_E;  ///< Earth-fixed position [m]
  S radius_m;      ///< |r_E| [m]
  S sin_colat;     ///< sin of the geocentric colatitude: rho / r
  S cos_colat;     ///< cos of the geocentric colatitude: z / r
  S sin_psi;       ///< sin(psi), psi = theta_gc - theta_gd
  S cos_psi;       ///< cos(psi)
};

/// The geocentric point of geodetic latitude phi (given by its sin and cos), east longitude
/// lambda (by its sin and cos) and height h_m [m] above the WGS84 ellipsoid:
///   N = a / sqrt(1 - e^2 sin^2 phi)                       (prime-vertical radius of curvature)
///   x = (N + h) cos phi cos lambda,  y = (N + h) cos phi sin lambda,
///   z = (N (1 - e^2) + h) sin phi
/// (the direct transformation, as recalled in the introduction of Vermeille 2002, cited below;
/// checked by the round trip through geodetic_from_position_E). psi from the geocentric
/// direction (rho, z) / r and the normal (cos phi, sin phi):
///   sin psi = (rho sin phi - z cos phi) / r,  cos psi = (rho cos phi + z sin phi) / r.
/// No division by cos phi: the poles are ordinary points.
template <class S>
geocentric_point<S> geocentric_from_geodetic_trig(const S& sin_lat, const S& cos_lat,
                                                  const S& sin_lon, const S& cos_lon,
                                                  const S& height_m) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::hypot;
  using std::sqrt;
  const S a = scalar_cast<S>(wgs84::semi_major_axis_m);
  const S e2 = scalar_cast<S>(wgs84::eccentricity_squared);
  const S N = a / sqrt(S(1) - e2 * sin_lat * sin_lat);
  const S rho = (N + height_m) * cos_lat;
  const S z = (N * (S(1) - e2) + height_m) * sin_lat;
  const S r = hypot(rho, z);
  geocentric_point<S> g;
  g.r_E = Vector3<S>(rho * cos_lon, rho * sin_lon, z);
  g.radius_m = r;
  g.sin_colat = rho / r;
  g.cos_colat = z / r;
  g.sin_psi = (rho * sin_lat - z * cos_lat) / r;
  g.cos_psi = (rho * cos_lat + z * sin_lat) / r;
  return g;
}

/// The geocentric point of the geodetic position p (latitude and longitude in radians, height
/// in metres).
template <class S>
geocentric_point<S> geocentric_from_geodetic(const geodetic_position<S>& p) noexcept {
  using std::cos;
  using std::sin;
  return geocentric_from_geodetic_trig<S>(sin(p.lat_rad), cos(p.lat_rad), sin(p.lon_rad),
                                          cos(p.lon_rad), p.height_m);
}

/// The Earth-fixed position [m] of the geodetic position p.
template <class S>
Vector3<S> position_E_from_geodetic(const geodetic_position<S>& p) noexcept {
  return geocentric_from_geodetic<S>(p).r_E;
}

/// The WGS84 geodetic coordinates of the Earth-fixed position r_E [m], in closed form
/// (Vermeille, J. Geodesy 76, 451-454, 2002, section 2, no iteration):
///   p = (x^2 + y^2) / a^2, q = (1 - e^2) z^2 / a^2, r = (p + q - e^4) / 6,
///   s = e^4 p q / (4 r^3), t = cbrt(1 + s + sqrt(s (2 + s))), u = r (1 + t + 1/t),
///   v = sqrt(u^2 + e^4 q), w = e^2 (u + v - q) / (2 v), k = sqrt(u + v + w^2) - w,
///   D = k rho / (k + e^2), phi = 2 atan(z / (D + sqrt(D^2 + z^2))),
///   h = (k + e^2 - 1) / k sqrt(D^2 + z^2).
/// Valid where r > 0, i.e. everywhere except a region within a e^2 ~ 43 km of the Earth's
/// centre; on the spin axis the longitude is 0 (atan2(0, 0)).
template <class S>
geodetic_position<S> geodetic_from_position_E(const Vector3<S>& r_E) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::atan;
  using std::atan2;
  using std::cbrt;
  using std::hypot;
  using std::sqrt;
  const S a = scalar_cast<S>(wgs84::semi_major_axis_m);
  const S e2 = scalar_cast<S>(wgs84::eccentricity_squared);
  const S e4 = e2 * e2;
  const S rho = hypot(r_E[0], r_E[1]);
  const S z = r_E[2];
  const S p = (rho / a) * (rho / a);
  const S q = (S(1) - e2) * (z / a) * (z / a);
  const S r = (p + q - e4) / S(6);
  const S s = e4 * p * q / (S(4) * r * r * r);
  const S t = cbrt(S(1) + s + sqrt(s * (S(2) + s)));
  const S u = r * (S(1) + t + S(1) / t);
  const S v = sqrt(u * u + e4 * q);
  const S w = e2 * (u + v - q) / (S(2) * v);
  const S k = sqrt(u + v + w * w) - w;
  const S D = k * rho / (k + e2);
  const S Dz = hypot(D, z);
  return {S(2) * atan(z / (D + Dz)), atan2(r_E[1], r_E[0]), (k + e2 - S(1)) / k * Dz};
}

/// The rotation about the common east axis that maps geocentric NED components to geodetic
/// NED components, given sin and cos of psi = theta_gc - theta_gd:
///   X_gd = X_gc cos psi + Z_gc sin psi,  Y_gd = Y_gc,  Z_gd = -X_gc sin psi + Z_gc cos psi
/// (docs/igrf-notes.md, "Geodetic input"; the sign is pinned by a test against dcm_NED_E at the
/// geodetic colatitude).
template <class S>
Matrix3<S> dcm_NEDgd_NEDgc_from_trig(const S& sin_psi, const S& cos_psi) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  Matrix3<S> dcm;
  dcm << cos_psi, S(0), sin_psi,  //
      S(0), S(1), S(0),           //
      -sin_psi, S(0), cos_psi;
  return dcm;
}

/// The same rotation from the angle psi = theta_gc - theta_gd [rad].
template <class S>
Matrix3<S> dcm_NEDgd_NEDgc(const S& psi_rad) noexcept {
  using std::cos;
  using std::sin;
  return dcm_NEDgd_NEDgc_from_trig<S>(sin(psi_rad), cos(psi_rad));
}

}  // namespace dipole
