#pragma once
// Earth-fixed (ECEF) Cartesian components <-> local north/east/down at a geocentric point, and
// geocentric spherical <-> Cartesian positions.
//
// Frame E: the Earth-fixed frame, x toward (colatitude 90 deg, longitude 0), z along the spin
// axis (north), y = z x x. Geocentric spherical coordinates: radius r [m], colatitude theta
// [rad] from +z, east longitude phi [rad] from +x toward +y.
// Frame NED at a point: N = -theta_hat (toward the north pole along the meridian), E = phi_hat,
// D = -r_hat; N x E = D, so the frame is right-handed.

#include <cmath>

#include "dipole/scalar.hpp"

namespace dipole {

/// The rotation that maps E components to NED components at the geocentric point with the
/// given sin and cos of colatitude theta and east longitude phi: v_NED = dcm_NED_E * v_E.
/// Rows are N, E, D in E components:
///   N = (-cos(th) cos(ph), -cos(th) sin(ph),  sin(th))
///   E = (-sin(ph),          cos(ph),          0      )
///   D = (-sin(th) cos(ph), -sin(th) sin(ph), -cos(th))
/// At a pole (sin(th) = 0) N and E are the limits along the meridian phi.
template <class S>
Matrix3<S> dcm_NED_E_from_trig(const S& sin_colat, const S& cos_colat, const S& sin_lon,
                               const S& cos_lon) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  Matrix3<S> dcm;
  dcm << -cos_colat * cos_lon, -cos_colat * sin_lon, sin_colat,  //
      -sin_lon, cos_lon, S(0),                                   //
      -sin_colat * cos_lon, -sin_colat * sin_lon, -cos_colat;
  return dcm;
}

/// dcm_NED_E at geocentric colatitude colat_rad [rad] and east longitude lon_rad [rad]: maps E
/// components to local north/east/down components. Orthonormal with determinant +1.
template <class S>
Matrix3<S> dcm_NED_E(const S& colat_rad, const S& lon_rad) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::cos;
  using std::sin;
  return dcm_NED_E_from_trig<S>(sin(colat_rad), cos(colat_rad), sin(lon_rad), cos(lon_rad));
}

/// dcm_E_NED = dcm_NED_E^T: maps NED components to E components.
template <class S>
Matrix3<S> dcm_E_NED(const S& colat_rad, const S& lon_rad) noexcept {
  return dcm_NED_E<S>(colat_rad, lon_rad).transpose();
}

/// A gradient (or any rank-2 tensor) G_E = dB_E/dr_E [T/m] in a local NED basis: C G_E C^T with
/// C = dcm_NED_E of that basis (its rows are the N, E, D unit vectors in E components), so
/// (G_NED)_ik = dB_i/ds_k with both the field components and the displacement s along N, E, D.
template <class S>
Matrix3<S> gradient_NED(const Matrix3<S>& G_E, const Matrix3<S>& dcm_NED_E) noexcept {
  return dcm_NED_E * G_E * dcm_NED_E.transpose();
}

/// The Earth-fixed position [m] of the point at radius radius_m [m] from the sines and cosines
/// of its colatitude (st, ct) and east longitude (sp, cp): r (st cp, st sp, ct).
template <class S>
Vector3<S> position_E_from_spherical_trig(const S& radius_m, const S& st, const S& ct, const S& sp,
                                          const S& cp) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  return Vector3<S>(radius_m * st * cp, radius_m * st * sp, radius_m * ct);
}

/// The same from the colatitude colat_rad [rad] and east longitude lon_rad [rad]:
/// r (sin th cos ph, sin th sin ph, cos th).
template <class S>
Vector3<S> position_E_from_spherical(const S& radius_m, const S& colat_rad,
                                     const S& lon_rad) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::cos;
  using std::sin;
  return position_E_from_spherical_trig<S>(radius_m, sin(colat_rad), cos(colat_rad), sin(lon_rad),
                                           cos(lon_rad));
}

/// Geocentric spherical coordinates of a point.
template <class S>
struct spherical_position {
  S radius_m;   ///< distance from the Earth's centre [m]
  S colat_rad;  ///< geocentric colatitude [rad], in [0, pi]
  S lon_rad;    ///< east longitude [rad], in [-pi, pi]; on the spin axis see below
};

/// The geocentric spherical coordinates of the Earth-fixed position r_E [m]. Colatitude from
/// atan2(rho, z), so it is accurate near the poles too. On the spin axis (rho = 0) any longitude
/// is right; atan2(y, x) then gives 0 (or +-pi when x is a negative zero).
template <class S>
spherical_position<S> spherical_from_position_E(const Vector3<S>& r_E) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::atan2;
  using std::hypot;
  const S rho = hypot(r_E[0], r_E[1]);
  return {hypot(rho, r_E[2]), atan2(rho, r_E[2]), atan2(r_E[1], r_E[0])};
}

}  // namespace dipole
