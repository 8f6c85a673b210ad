#pragma once
// How far the tilted-dipole closed form (orbit_field_model) is from the IGRF along the orbit:
// RMS and maximum direction and magnitude errors over a run of samples, and each sample's errors
// for whoever wants them. Statistics, not physics: the umbrella header dipole.hpp does not
// include it.

#include <cmath>
#include <type_traits>

#include <Eigen/Geometry>  // cross()

#include "dipole/igrf_model.hpp"
#include "dipole/orbit_field.hpp"
#include "dipole/orbit_model_field.hpp"
#include "dipole/params.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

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

/// The errors of one sample: the closed form's field B_d against the IGRF's B_i.
template <class S>
struct dipole_igrf_sample {
  S t_s;          ///< the sample's time [s]
  S angle_rad;    ///< atan2(|B_d x B_i|, B_d . B_i) [rad]
  S magnitude_T;  ///< |B_d| - |B_i| [T]
  S igrf_norm_T;  ///< |B_i| [T]
  S vector_rel;   ///< |B_d - B_i| / |B_i|
};

/// Accumulates the statistics of dipole_igrf_comparison one sample at a time, so that a caller
/// who also wants each sample's errors (a series file) computes them once. Sums are kept in
/// double (long double for a long double S).
template <class S>
class dipole_igrf_accumulator {
  using W = std::conditional_t<(sizeof(S) > sizeof(double)), S, double>;

 public:
  /// Adds the sample at t_s with closed-form field B_d and IGRF field B_i (same components)
  /// and returns its errors. The angle is atan2(|a x b|, a . b), accurate for small angles too.
  dipole_igrf_sample<S> add(const S& t_s, const Vector3<S>& B_d, const Vector3<S>& B_i) noexcept {
    using std::abs;
    using std::atan2;
    const W n_i = static_cast<W>(B_i.norm());
    const W angle = static_cast<W>(atan2(B_d.cross(B_i).norm(), B_d.dot(B_i)));
    const W magT = static_cast<W>(B_d.norm()) - n_i;
    const W mag = magT / n_i;
    const W vec = static_cast<W>((B_d - B_i).norm()) / n_i;
    sum_angle2_ += angle * angle;
    sum_mag2_ += mag * mag;
    sum_magT2_ += magT * magT;
    if (abs(magT) > max_magT_) max_magT_ = abs(magT);
    sum_vec2_ += vec * vec;
    if (angle > max_angle_) {
      max_angle_ = angle;
      t_max_ = static_cast<W>(t_s);
    }
    if (abs(mag) > max_mag_) max_mag_ = abs(mag);
    if (vec > max_vec_) max_vec_ = vec;
    ++samples_;
    return {t_s, static_cast<S>(angle), static_cast<S>(magT), static_cast<S>(n_i),
            static_cast<S>(vec)};
  }

  /// The statistics of the samples added so far (all zero without samples).
  dipole_igrf_comparison<S> result() const noexcept {
    using std::sqrt;
    dipole_igrf_comparison<S> c;
    c.samples = samples_;
    if (c.samples == 0) return c;
    const W n = static_cast<W>(c.samples);
    c.rms_angle_rad = static_cast<S>(sqrt(sum_angle2_ / n));
    c.max_angle_rad = static_cast<S>(max_angle_);
    c.t_max_angle_s = static_cast<S>(t_max_);
    c.rms_magnitude_T = static_cast<S>(sqrt(sum_magT2_ / n));
    c.max_magnitude_T = static_cast<S>(max_magT_);
    c.rms_magnitude_rel = static_cast<S>(sqrt(sum_mag2_ / n));
    c.max_magnitude_rel = static_cast<S>(max_mag_);
    c.rms_vector_rel = static_cast<S>(sqrt(sum_vec2_ / n));
    c.max_vector_rel = static_cast<S>(max_vec_);
    return c;
  }

 private:
  long samples_ = 0;
  W sum_angle2_ = 0, sum_mag2_ = 0, sum_vec2_ = 0, sum_magT2_ = 0;
  W max_angle_ = 0, max_mag_ = 0, max_vec_ = 0, t_max_ = 0, max_magT_ = 0;
};

/// Compares orbit_field_model(p) (the closed-form tilted dipole of p's moment, tilt and pole
/// longitude) with the IGRF `igrf` along p's orbit at t = t0_s + k dt_s, k = 0 .. num_samples-1
/// (model_field_O), and hands each sample's errors to sink(const dipole_igrf_sample<S>&) as it
/// goes. With p's dipole from make_epoch_dipole(year).value.apply_to() and a degree-1 igrf at
/// the same year, every error is rounding (tests/test_igrf_compare.cpp).
template <class S, class Sink>
dipole_igrf_comparison<S> compare_dipole_igrf(const orbit_params<S>& p, const igrf_model<S>& igrf,
                                              const S& t0_s, const S& dt_s, long num_samples,
                                              Sink&& sink) noexcept {
  const orbit_field_model<S> closed(p);
  dipole_igrf_accumulator<S> acc;
  for (long k = 0; k < num_samples; ++k) {
    const S t = t0_s + static_cast<S>(k) * dt_s;
    sink(acc.add(t, closed.field_O(t), model_field_O(p, igrf, t)));
  }
  return acc.result();
}

/// The same, keeping only the statistics.
template <class S>
dipole_igrf_comparison<S> compare_dipole_igrf(const orbit_params<S>& p, const igrf_model<S>& igrf,
                                              const S& t0_s, const S& dt_s,
                                              long num_samples) noexcept {
  return compare_dipole_igrf(p, igrf, t0_s, dt_s, num_samples, [](const dipole_igrf_sample<S>&) {});
}

}  // namespace dipole
