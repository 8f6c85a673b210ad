#pragma once
// The field along a trajectory in a spacecraft's body axes: field_along_trajectory's sample
// (trajectory_field.hpp) with B and its rate turned into the body frame of an attitude
// (attitude.hpp): B_B = C_BN B_N and, seen from the turning body, dB_B/dt = C_BN dB_N/dt -
// omega_BN_B x B_B (field_rate_B). An orbit-aligned body is the orbit frame itself: its sample is
// field_along_trajectory's in field_frame::orbit, as it is.

#include <limits>

#include "dipole/attitude.hpp"
#include "dipole/trajectory_field.hpp"

namespace dipole {

namespace detail {
template <class S, class Model, class Time>
trajectory_field_sample<S> field_along_trajectory_B_at(
    const Model& model, const Time& utc, double t_s, const Vector3<S>& r, const Vector3<S>& v,
    state_frame in, const attitude_source<S>& attitude, bool rate,
    const earth_orientation_inputs& eo) noexcept {
  if (attitude.type() == attitude_source<S>::kind::orbit_aligned)
    return field_along_trajectory<S>(model, utc, r, v, in, field_frame::orbit, rate, eo);
  trajectory_field_sample<S> f =
      field_along_trajectory<S>(model, utc, r, v, in, field_frame::gcrf, rate, eo);
  if (!f.ok()) return f;
  // The state is only read by an orbit-aligned attitude, handled above.
  const attitude_result<S> a = attitude.at(S(t_s), r, v);
  if (!a.ok()) {
    f.error.problem = trajectory_field_problem::attitude_not_available;
    f.B_T = f.dB_dt_T_s = Vector3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
    return f;
  }
  const Vector3<S> B_N = f.B_T;
  f.B_T = field_B(a.value, B_N);
  if (rate) f.dB_dt_T_s = field_rate_B(a.value, B_N, f.dB_dt_T_s);
  return f;
}
}  // namespace detail

/// The sample of `model` at the state (r, v) [m, m/s] in frame `in` at UTC `utc`, in the body
/// axes of `attitude` at t_s [s, the attitude's own time axis], with the body-frame rate if
/// asked. An attitude that cannot be had at t_s (outside its series) gives
/// trajectory_field_problem::attitude_not_available, with NaN field.
template <class S, class Model>
trajectory_field_sample<S> field_along_trajectory_B(const Model& model, const julian_date& utc,
                                                    double t_s, const Vector3<S>& r,
                                                    const Vector3<S>& v, state_frame in,
                                                    const attitude_source<S>& attitude, bool rate,
                                                    const earth_orientation_inputs& eo) noexcept {
  return detail::field_along_trajectory_B_at<S>(model, utc, t_s, r, v, in, attitude, rate, eo);
}

/// The same at the exact instant t (the sample of its UTC Julian date, bit for bit).
template <class S, class Model>
trajectory_field_sample<S> field_along_trajectory_B(const Model& model, const tai_instant& t,
                                                    double t_s, const Vector3<S>& r,
                                                    const Vector3<S>& v, state_frame in,
                                                    const attitude_source<S>& attitude, bool rate,
                                                    const earth_orientation_inputs& eo) noexcept {
  return detail::field_along_trajectory_B_at<S>(model, t, t_s, r, v, in, attitude, rate, eo);
}

}  // namespace dipole
