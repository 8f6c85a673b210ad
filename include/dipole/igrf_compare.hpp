#pragma once
// The IGRF field along the orbit of orbit_params, in orbit-frame components, and how far the
// tilted-dipole closed form (orbit_field_model) is from it: RMS and maximum direction and
// magnitude errors over a run of samples.

#include <cmath>
#include <type_traits>

#include <Eigen/Geometry>  // cross()

#include "dipole/frames.hpp"
#include "dipole/igrf.hpp"
#include "dipole/orbit_field.hpp"
#include "dipole/params.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The IGRF field [T] of `model` at the satellite of p at t_s seconds, in orbit-frame
/// components (the frame of orbit_field_model::field_O): the circular orbit's inertial state
/// (circular_state_N), turned into the Earth-fixed frame by the Earth rotation angle
/// theta = gmst0 + we t (dcm_EN), the field synthesised there, and brought back through N into
/// O (dcm_NE, dcm_ON; dipole/frames.hpp). Only the orbit of p is used (radius, inclination,
/// RAAN, u0, mu, Earth rate and GMST0), not its dipole.
template <class S>
Vector3<S> igrf_field_O(const orbit_params<S>& p, const igrf_model<S>& model,
                        const S& t_s) noexcept {
  const state_N<S> st = circular_state_N(p, t_s);
  const S theta = earth_rotation_angle_rad(p, t_s);
  const Vector3<S> r_E = dcm_EN(theta) * st.r_N;
  const Vector3<S> B_N = dcm_NE(theta) * model.field_E(r_E);
  return dcm_ON(st.r_N, st.v_N) * B_N;
}

/// Errors of the tilted-dipole closed form against the IGRF along an orbit.
template <class S>
struct dipole_igrf_comparison {
  long samples = 0;            ///< number of samples compared
  S rms_angle_rad = S(0);      ///< RMS angle between the two field vectors [rad]
  S max_angle_rad = S(0);      ///< largest angle [rad]
  S t_max_angle_s = S(0);      ///< when the largest angle occurs [s]
  S rms_magnitude_T = S(0);    ///< RMS of |B_dipole| - |B_igrf| [T]
  S max_magnitude_T = S(0);    ///< largest ||B_dipole| - |B_igrf|| [T]
  S rms_magnitude_rel = S(0);  ///< RMS of (|B_dipole| - |B_igrf|) / |B_igrf|
  S max_magnitude_rel = S(0);  ///< largest |(|B_dipole| - |B_igrf|)| / |B_igrf|
  S rms_vector_rel = S(0);     ///< RMS of |B_dipole - B_igrf| / |B_igrf|
  S max_vector_rel = S(0);     ///< largest |B_dipole - B_igrf| / |B_igrf|
};

/// Compares orbit_field_model(p) (the closed-form tilted dipole of p's moment, tilt and pole
/// longitude) with the IGRF `igrf` along p's orbit at t = t0_s + k dt_s, k = 0 .. num_samples-1.
/// The angle is atan2(|a x b|, a . b), accurate for small angles too. Sums are kept in double
/// (long double for a long double S). With p's dipole from make_epoch_dipole(year).apply_to()
/// and a degree-1 igrf at the same year, every error is rounding (tests/test_igrf_compare.cpp).
template <class S>
dipole_igrf_comparison<S> compare_dipole_igrf(const orbit_params<S>& p, const igrf_model<S>& igrf,
                                              const S& t0_s, const S& dt_s,
                                              long num_samples) noexcept {
  using std::abs;
  using std::atan2;
  using std::sqrt;
  using W = std::conditional_t<(sizeof(S) > sizeof(double)), S, double>;
  const orbit_field_model<S> closed(p);
  dipole_igrf_comparison<S> c;
  W sum_angle2 = 0, sum_mag2 = 0, sum_vec2 = 0, sum_magT2 = 0;
  W max_angle = 0, max_mag = 0, max_vec = 0, t_max = 0, max_magT = 0;
  for (long k = 0; k < num_samples; ++k) {
    const S t = t0_s + static_cast<S>(k) * dt_s;
    const Vector3<S> B_d = closed.field_O(t);
    const Vector3<S> B_i = igrf_field_O(p, igrf, t);
    const W n_i = static_cast<W>(B_i.norm());
    const W angle = static_cast<W>(atan2(B_d.cross(B_i).norm(), B_d.dot(B_i)));
    const W magT = static_cast<W>(B_d.norm()) - n_i;
    const W mag = magT / n_i;
    const W vec = static_cast<W>((B_d - B_i).norm()) / n_i;
    sum_angle2 += angle * angle;
    sum_mag2 += mag * mag;
    sum_magT2 += magT * magT;
    if (abs(magT) > max_magT) max_magT = abs(magT);
    sum_vec2 += vec * vec;
    if (angle > max_angle) {
      max_angle = angle;
      t_max = static_cast<W>(t);
    }
    if (abs(mag) > max_mag) max_mag = abs(mag);
    if (vec > max_vec) max_vec = vec;
  }
  c.samples = num_samples > 0 ? num_samples : 0;
  if (c.samples == 0) return c;
  const W n = static_cast<W>(c.samples);
  c.rms_angle_rad = static_cast<S>(sqrt(sum_angle2 / n));
  c.max_angle_rad = static_cast<S>(max_angle);
  c.t_max_angle_s = static_cast<S>(t_max);
  c.rms_magnitude_T = static_cast<S>(sqrt(sum_magT2 / n));
  c.max_magnitude_T = static_cast<S>(max_magT);
  c.rms_magnitude_rel = static_cast<S>(sqrt(sum_mag2 / n));
  c.max_magnitude_rel = static_cast<S>(max_mag);
  c.rms_vector_rel = static_cast<S>(sqrt(sum_vec2 / n));
  c.max_vector_rel = static_cast<S>(max_vec);
  return c;
}

}  // namespace dipole
