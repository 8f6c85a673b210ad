#pragma once
// Rotations between the inertial (N), Earth-fixed (E) and orbit (O) frames, and the state of the
// circular orbit the closed form assumes.
//
// Frames (docs/errata.md, "Conventions"):
//  - N, inertial (ECI): Z along Earth's spin axis, X toward the reference direction from which
//    the right ascension of the node and the Earth rotation angle are measured.
//  - E, Earth-fixed (ECEF): N turned about Z by the Earth rotation angle theta = theta0 + we t.
//  - O, orbit frame: x along the velocity's part transverse to r, z toward nadir (-r_hat),
//    y = z x x (the negative orbit normal).
// A matrix dcm_AB maps B components to A components: v_A = dcm_AB * v_B (docs/style.md).

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "dipole/params.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

namespace detail {

/// isfinite of a scalar's value; an Eigen::AutoDiffScalar is judged by its value (Eigen defines
/// no isfinite for it).
template <class S>
bool finite_real(const S& x) noexcept {
  if constexpr (std::is_floating_point_v<S>) {
    return std::isfinite(x);
  } else {
    return finite_real(x.value());
  }
}

template <class S>
bool all_finite_real(const Vector3<S>& v) noexcept {
  return finite_real(v[0]) && finite_real(v[1]) && finite_real(v[2]);
}

/// A quiet NaN of S (for an AutoDiffScalar: NaN value, zero derivatives).
template <class S>
S quiet_nan() noexcept {
  if constexpr (std::is_floating_point_v<S>) {
    return std::numeric_limits<S>::quiet_NaN();
  } else {
    using real = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<S>().value())>>;
    return S(quiet_nan<real>());
  }
}

/// |v| and v / |v| without overflow or underflow of the squares: v is first scaled by its
/// largest component (as unit_vector does). Returns |v|; v_hat is left unset when |v| = 0.
/// Works for AutoDiffScalar: the scale cancels in v_hat and is multiplied back into |v|.
template <class S>
S norm_and_unit(const Vector3<S>& v, Vector3<S>& v_hat) noexcept {
  using std::abs;
  using std::sqrt;
  S scale = abs(v[0]);
  if (abs(v[1]) > scale) scale = abs(v[1]);
  if (abs(v[2]) > scale) scale = abs(v[2]);
  if (!(scale > S(0))) return S(0);
  const Vector3<S> w = v / scale;
  const S n = sqrt(w.squaredNorm());
  v_hat = w / n;
  return scale * n;
}

}  // namespace detail

/// ECI -> ECEF: the rotation about the common Z axis by the Earth rotation angle theta [rad]
/// (theta = theta0 + we t, see earth_rotation_angle_rad): r_E = dcm_EN(theta) * r_N.
/// An inertial vector along (cos theta, sin theta, 0) has ECEF components (1, 0, 0).
template <class S>
Matrix3<S> dcm_EN(const S& theta_rad) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::cos;
  using std::sin;
  const S c = cos(theta_rad), s = sin(theta_rad);
  Matrix3<S> R;
  R << c, s, S(0),  //
      -s, c, S(0),  //
      S(0), S(0), S(1);
  return R;
}

/// ECEF -> ECI: the transpose of dcm_EN(theta): r_N = dcm_NE(theta) * r_E.
template <class S>
Matrix3<S> dcm_NE(const S& theta_rad) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::cos;
  using std::sin;
  const S c = cos(theta_rad), s = sin(theta_rad);
  Matrix3<S> R;
  R << c, -s, S(0),  //
      s, c, S(0),    //
      S(0), S(0), S(1);
  return R;
}

/// The Earth rotation angle theta = theta0 + we t [rad] of the parameters' epoch, at t [s].
template <class S>
S earth_rotation_angle_rad(const orbit_params<S>& p, const S& t_s) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  return p.gmst0_rad + p.earth_rate_rad_s * t_s;
}

/// ECI -> orbit frame, from the position r_N [m] and velocity v_N [m/s] of any orbit
/// (docs/errata.md, "Conventions"): the rows of the matrix are the O axes in N components,
///   z = -r_hat,   y = (z x v) / |z x v|   (= -h_hat, h = r x v),   x = y x z,
/// so x is the unit vector along the velocity's part transverse to r, and y = z x x.
/// Built this way, x is orthogonal to y and z to rounding whatever the flight-path angle; the
/// angle between y and z carries eps |v| / |v_transverse| (the conditioning of the frame).
/// Defined for every input: a zero r, a velocity with no transverse part (v zero, or within
/// 8 eps rad of parallel to r, where the transverse direction is rounding noise), or any
/// non-finite component give a matrix of NaNs (the frame does not exist).
/// Scale-invariant in r and in v: no overflow or underflow from squaring.
template <class S>
Matrix3<S> dcm_ON(const Vector3<S>& r_N, const Vector3<S>& v_N) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const auto nan = [] { return Matrix3<S>(Matrix3<S>::Constant(detail::quiet_nan<S>())); };
  if (!(detail::all_finite_real(r_N) && detail::all_finite_real(v_N))) return nan();
  Vector3<S> r_hat, v_hat, y;
  if (!(detail::norm_and_unit(r_N, r_hat) > S(0))) return nan();
  if (!(detail::norm_and_unit(v_N, v_hat) > S(0))) return nan();
  const Vector3<S> z = -r_hat;
  // |z x v_hat| = cos(flight-path angle). For v parallel to r the computed cross product is
  // rounding noise of a few eps, not zero, and its direction is meaningless: below 8 eps the
  // transverse part is taken as absent.
  const S sin_min = S(8) * S(Eigen::NumTraits<S>::epsilon());
  if (!(detail::norm_and_unit(Vector3<S>(z.cross(v_hat)), y) > sin_min)) return nan();
  const Vector3<S> x = y.cross(z);
  Matrix3<S> R;
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = z.transpose();
  return R;
}

/// The angular velocity of the orbit frame relative to N, in O components [rad/s], for an orbit
/// whose acceleration lies in the orbit plane (Keplerian or any central force): the frame turns
/// about the orbit normal h_hat = -y at the rate |r x v| / |r|^2 (the rate of the true
/// anomaly), so omega_ON_O = (0, -|r x v| / r^2, 0); for the circular orbit, (0, -w0, 0).
/// An out-of-plane acceleration a would add a roll rate (a . h_hat) / |v_transverse| about x,
/// which this function does not include. Then d(dcm_ON)/dt = -[omega_ON_O x] dcm_ON.
/// Non-finite input or r = 0 give NaNs.
template <class S>
Vector3<S> omega_ON_O(const Vector3<S>& r_N, const Vector3<S>& v_N) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  if (!(detail::all_finite_real(r_N) && detail::all_finite_real(v_N)))
    return Vector3<S>::Constant(detail::quiet_nan<S>());
  Vector3<S> r_hat, unused;
  const S r = detail::norm_and_unit(r_N, r_hat);
  if (!(r > S(0))) return Vector3<S>::Constant(detail::quiet_nan<S>());
  // |r x v| / r^2 = |r_hat x v| / r: no square of r is formed.
  const S rate = detail::norm_and_unit(Vector3<S>(r_hat.cross(v_N)), unused) / r;
  return Vector3<S>(S(0), -rate, S(0));
}

/// The rate of a vector's components in a frame A that turns relative to a frame B with
/// angular velocity omega_AB_A (of A relative to B, in A components), from the rate of its
/// components in B (the transport theorem):
///   v_A = dcm_AB v_B   =>   dv_A/dt = dcm_AB dv_B/dt - omega_AB_A x v_A.
/// v_A [any unit] and dv_B [the unit per second] in, dv_A out. Every frame change of a rate in
/// this library is this one line (rate_N_from_O, rate_E_from_N below; a body frame likewise).
template <class S>
Vector3<S> rate_in_turning_frame(const Matrix3<S>& dcm_AB, const Vector3<S>& omega_AB_A,
                                 const Vector3<S>& v_A, const Vector3<S>& dv_B) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  return dcm_AB * dv_B - omega_AB_A.cross(v_A);
}

/// The inertial rate dv_N/dt of a vector whose orbit-frame components v_O change at dv_O/dt,
/// with dcm_NO = dcm_ON^T and omega_ON_O from omega_ON_O(r_N, v_N):
///   dv_N/dt = dcm_NO (dv_O/dt + omega_ON_O x v_O)
/// (rate_in_turning_frame with A = N, B = O, omega_NO_N = -dcm_NO omega_ON_O). For the field
/// of orbit_field_model this is the rate an inertial observer at the satellite sees.
template <class S>
Vector3<S> rate_N_from_O(const Matrix3<S>& dcm_NO, const Vector3<S>& omega_ON_O,
                         const Vector3<S>& v_O, const Vector3<S>& dv_O) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  return dcm_NO * Vector3<S>(dv_O + omega_ON_O.cross(v_O));
}

/// The orbit-frame rate dv_O/dt from the inertial one (the inverse of rate_N_from_O):
///   dv_O/dt = dcm_ON dv_N/dt - omega_ON_O x v_O.
template <class S>
Vector3<S> rate_O_from_N(const Matrix3<S>& dcm_ON, const Vector3<S>& omega_ON_O,
                         const Vector3<S>& v_O, const Vector3<S>& dv_N) noexcept {
  return rate_in_turning_frame(dcm_ON, omega_ON_O, v_O, dv_N);
}

/// The Earth-fixed rate dv_E/dt (seen by an observer fixed to the Earth) from the inertial one,
/// the Earth turning at earth_rate_rad_s about the common Z axis, with v_E = dcm_EN v_N:
///   dv_E/dt = dcm_EN dv_N/dt - we z x v_E.
template <class S>
Vector3<S> rate_E_from_N(const Matrix3<S>& dcm_EN, const S& earth_rate_rad_s, const Vector3<S>& v_E,
                         const Vector3<S>& dv_N) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  return dcm_EN * dv_N - earth_rate_rad_s * Vector3<S>::UnitZ().cross(v_E);
}

/// Inertial position [m] and velocity [m/s] of a satellite.
template <class S>
struct state_N {
  Vector3<S> r_N;  ///< position in ECI components [m]
  Vector3<S> v_N;  ///< velocity in ECI components [m/s]
};

/// The circular orbit of the parameters at t [s]: radius r0, inclination i, node at right
/// ascension Omega, argument of latitude u = u0 + w0 t (w0 = sqrt(mu / r0^3)):
///   r_N = r0 R3(-Omega) R1(-i) (cos u, sin u, 0)
///   v_N = r0 w0 R3(-Omega) R1(-i) (-sin u, cos u, 0)
/// (the perifocal-to-inertial rotation R3(-Omega) R1(-i) R3(-omega), with the argument of
/// perigee omega folded into u). This is the geometry orbit_field_model assumes, so that
/// dcm_ON(r_N, v_N) * B_N equals its field_O(t) (tests/test_frames.cpp).
template <class S>
state_N<S> circular_state_N(const orbit_params<S>& p, const S& t_s) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::cos;
  using std::sin;
  const S u = p.arg_lat0_rad + p.mean_motion_rad_s() * t_s;  // as orbit_field_model rounds it
  const S cu = cos(u), su = sin(u);
  const S cO = cos(p.raan_rad), sO = sin(p.raan_rad);
  const S ci = cos(p.inclination_rad), si = sin(p.inclination_rad);
  // The node direction n and the in-plane direction m 90 deg ahead of it.
  const Vector3<S> n(cO, sO, S(0));
  const Vector3<S> m(-sO * ci, cO * ci, si);
  const S speed = p.radius_m * p.mean_motion_rad_s();
  return {Vector3<S>(p.radius_m * (cu * n + su * m)), Vector3<S>(speed * (cu * m - su * n))};
}

}  // namespace dipole
