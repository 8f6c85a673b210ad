#pragma once
// An independent vector computation of the orbit-frame field, written from the physics, not
// from the closed form: position and velocity from the orbit's Euler angles, the moment from the
// pole's Earth-fixed coordinates turned by the Earth's rotation, B = K [3 (m.r) r - m], then
// projected on the orbit axes x = v_hat, z = -r_hat, y = z x x (docs/errata.md, "Conventions").
// The same field is also given in inertial (ECI) and Earth-fixed (ECEF) components, and the
// orbit's own unit vectors, for tests that check an app's --frame and IGRF paths.
#include <cmath>

#include <Eigen/Geometry>

#include "dipole/params.hpp"

namespace dipole::test {

/// The circular orbit and the dipole at time t, all in inertial (ECI) components.
template <class S>
struct vector_reference_state {
  Vector3<S> r_hat, v_hat;  ///< unit position and velocity
  Vector3<S> B_N;           ///< the dipole's field at r0 r_hat [T]
  S theta;                  ///< Earth rotation angle gmst0 + we t [rad]
};

template <class S>
vector_reference_state<S> vector_reference_at(const orbit_params<S>& p, S t) {
  using std::cos;
  using std::sin;
  using V = Vector3<S>;
  const S w0 = p.mean_motion_rad_s();
  const S u = p.arg_lat0_rad + w0 * t;
  // Inertial axes of the orbit plane: node direction, and the in-plane normal to it.
  const Eigen::AngleAxis<S> R_node(p.raan_rad, V::UnitZ());
  const Eigen::AngleAxis<S> R_incl(p.inclination_rad, V::UnitX());
  const Matrix3<S> R = (R_node * R_incl).toRotationMatrix();
  vector_reference_state<S> s;
  s.r_hat = R * V(cos(u), sin(u), S(0));
  s.v_hat = R * V(-sin(u), cos(u), S(0));
  // Boreal geomagnetic pole at colatitude eps, Earth-fixed longitude pole_lon; the Earth has
  // turned by gmst0 + we t. The moment points to the austral pole.
  s.theta = p.gmst0_rad + p.earth_rate_rad_s * t;
  const S lambda = s.theta + p.pole_lon_rad;
  const V north_pole(sin(p.tilt_rad) * cos(lambda), sin(p.tilt_rad) * sin(lambda), cos(p.tilt_rad));
  const V m_hat = -north_pole;
  const S K = p.field_scale_T();
  s.B_N = K * (S(3) * m_hat.dot(s.r_hat) * s.r_hat - m_hat);
  return s;
}

/// v (inertial components) in the orbit frame of s: x = v_hat, z = -r_hat, y = z x x.
template <class S>
Vector3<S> vector_reference_to_O(const vector_reference_state<S>& s, const Vector3<S>& v) {
  const Vector3<S> x = s.v_hat, z = -s.r_hat;
  const Vector3<S> y = z.cross(x);
  return Vector3<S>(v.dot(x), v.dot(y), v.dot(z));
}

/// v (inertial components) in Earth-fixed components: a turn by -theta about z.
template <class S>
Vector3<S> vector_reference_to_E(const vector_reference_state<S>& s, const Vector3<S>& v) {
  using std::cos;
  using std::sin;
  const S c = cos(s.theta), sn = sin(s.theta);
  return Vector3<S>(c * v[0] + sn * v[1], -sn * v[0] + c * v[1], v[2]);
}

template <class S>
Vector3<S> vector_reference_field_O(const orbit_params<S>& p, S t) {
  const vector_reference_state<S> s = vector_reference_at(p, t);
  return vector_reference_to_O(s, s.B_N);
}

template <class S>
Vector3<S> vector_reference_field_N(const orbit_params<S>& p, S t) {
  return vector_reference_at(p, t).B_N;
}

template <class S>
Vector3<S> vector_reference_field_E(const orbit_params<S>& p, S t) {
  const vector_reference_state<S> s = vector_reference_at(p, t);
  return vector_reference_to_E(s, s.B_N);
}

}  // namespace dipole::test
