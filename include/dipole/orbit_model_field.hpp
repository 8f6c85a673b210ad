#pragma once
// The field of any Earth-fixed model (igrf_model, vector_dipole, a future WMM) along the circular
// orbit of orbit_params, in orbit-frame components: the frame of orbit_field_model::field_O.

#include "dipole/frames.hpp"
#include "dipole/params.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The field [T] of the Earth-fixed model `model` (anything with
/// `Vector3<S> field_E(const Vector3<S>& r_E) const`, r_E [m] in ECEF components) at the
/// satellite of p at t_s seconds, in orbit-frame components: the circular orbit's inertial state
/// (circular_state_N), turned into the Earth-fixed frame by the Earth rotation angle
/// theta = gmst0 + we t (dcm_EN), the field evaluated there, and brought back through N into O
/// (dcm_NE, dcm_ON; dipole/frames.hpp). Only the orbit of p is used (radius, inclination, RAAN,
/// u0, mu, Earth rate and GMST0), not its dipole.
template <class S, class EarthFixedModel>
Vector3<S> model_field_O(const orbit_params<S>& p, const EarthFixedModel& model,
                         const S& t_s) noexcept {
  const state_N<S> st = circular_state_N(p, t_s);
  const S theta = earth_rotation_angle_rad(p, t_s);
  const Vector3<S> r_E = dcm_EN(theta) * st.r_N;
  const Vector3<S> B_N = dcm_NE(theta) * Vector3<S>(model.field_E(r_E));
  return dcm_ON(st.r_N, st.v_N) * B_N;
}

}  // namespace dipole
