#pragma once
// An independent vector computation of the orbit-frame field, written from the physics, not
// from the closed form: position and velocity from the orbit's Euler angles, the moment from the
// pole's Earth-fixed coordinates turned by the Earth's rotation, B = K [3 (m.r) r - m], then
// projected on the orbit axes x = v_hat, z = -r_hat, y = z x x (docs/errata.md, "Conventions").
#include <cmath>

#include <Eigen/Geometry>

#include "dipole/params.hpp"

namespace dipole::test {

template <class S>
Vector3<S> vector_reference_field_O(const orbit_params<S>& p, S t) {
  using std::cos;
  using std::sin;
  using V = Vector3<S>;
  const S w0 = p.mean_motion_rad_s();
  const S u = p.arg_lat0_rad + w0 * t;
  // Inertial axes of the orbit plane: node direction, and the in-plane normal to it.
  const Eigen::AngleAxis<S> R_node(p.raan_rad, V::UnitZ());
  const Eigen::AngleAxis<S> R_incl(p.inclination_rad, V::UnitX());
  const Matrix3<S> R = (R_node * R_incl).toRotationMatrix();
  const V r_hat = R * V(cos(u), sin(u), S(0));
  const V v_hat = R * V(-sin(u), cos(u), S(0));
  // Boreal geomagnetic pole at colatitude eps, Earth-fixed longitude pole_lon; the Earth has
  // turned by gmst0 + we t. The moment points to the austral pole.
  const S lambda = p.gmst0_rad + p.earth_rate_rad_s * t + p.pole_lon_rad;
  const V north_pole(sin(p.tilt_rad) * cos(lambda), sin(p.tilt_rad) * sin(lambda), cos(p.tilt_rad));
  const V m_hat = -north_pole;
  const S K = p.field_scale_T();
  const V B = K * (S(3) * m_hat.dot(r_hat) * r_hat - m_hat);
  const V x = v_hat, z = -r_hat;
  const V y = z.cross(x);
  return V(B.dot(x), B.dot(y), B.dot(z));
}

}  // namespace dipole::test
