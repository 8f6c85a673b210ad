#pragma once
// Attitude: how the body frame B is turned relative to the inertial frame N, and the field and
// its rate in body axes (docs/magnetometer.md, "Attitude").
//
// The convention, once (scalar first, Hamilton product, Eigen's order of arguments):
//   v_B = C_BN v_N,   C_BN = Eigen::Quaternion<S>(qw, qx, qy, qz).toRotationMatrix().
// So q = (cos(a/2), sin(a/2) n) makes C_BN the active rotation by +a about n: a fixed inertial
// vector's body components turn by +a about n (q = (cos 45 deg, 0, 0, sin 45 deg): N's x axis
// has body components (0, 1, 0)); the body axes, the rows of C_BN, are N's axes turned by -a.
// A quaternion that maps body to inertial components (q_NB, as in ROS) is the conjugate of this
// one. q and -q give the same C_BN.
// From Basilisk's Euler parameters beta_BN = (b0, b1, b2, b3) (scalar first; v_B = [BN] v_N with
// [BN]_12 = 2 (b1 b2 + b0 b3), Schaub & Junkins, "Analytical Mechanics of Space Systems") pass
// (b0, -b1, -b2, -b3); from Markley & Crassidis's (and Shuster's) q_BN = (q1, q2, q3, q4)
// (scalar last; A(q) = (q4^2 - |q1:3|^2) I + 2 q1:3 q1:3^T - 2 q4 [q1:3 x], A_12 = 2 (q1 q2 +
// q3 q4), "Fundamentals of Spacecraft Attitude Determination and Control", 2014) pass (q4, -q1,
// -q2, -q3): ours is the conjugate of both. From Basilisk's MRP sigma_BN (s = |sigma|^2):
// beta_BN = (1 - s, 2 sigma) / (1 + s), so pass (1 - s, -2 sigma) / (1 + s).
// The body rate omega_BN_B (B relative to N, in B components, rad/s) obeys
//   d(C_BN)/dt = -[omega_BN_B x] C_BN,
// the convention of frames.hpp's omega_ON_O, so a field seen in the body changes at
//   dB_B/dt = C_BN dB_N/dt - omega_BN_B x B_B.
//
// Three attitudes, behind one call (attitude_source::at): a quaternion time series interpolated
// by SLERP (the caller owns the samples; nothing is allocated), an inertially fixed attitude,
// and the orbit-aligned one (body axes = orbit-frame axes: x along the transverse velocity,
// z nadir, as frames.hpp's dcm_ON).

#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "dipole/frames.hpp"
#include "dipole/result.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// C_BN of the quaternion (qw, qx, qy, qz), taken as it is (the caller normalises): the
/// convention of this header, Eigen::Quaternion<S>(qw, qx, qy, qz).toRotationMatrix().
template <class S>
Matrix3<S> dcm_BN_of_quaternion(const S& qw, const S& qx, const S& qy, const S& qz) noexcept {
  static_assert(std::is_floating_point_v<S>, "dipole: attitude needs a floating-point S");
  return Eigen::Quaternion<S>(qw, qx, qy, qz).toRotationMatrix();
}

/// How far |q| may be from 1 for a quaternion to be accepted [-]: 1e-6, so that one typed with
/// seven significant digits passes. Accepted quaternions are normalised before use.
template <class S>
inline constexpr S unit_quaternion_tolerance = S(1e-6L);

/// The attitude at one time: C_BN (v_B = C_BN v_N) and omega_BN_B [rad/s].
template <class S>
struct attitude_sample {
  Matrix3<S> dcm_BN;
  Vector3<S> omega_BN_B;
};

/// Why an attitude could not be built or evaluated.
enum class attitude_problem : unsigned char {
  none,
  too_few_samples,        ///< a series needs at least 2 samples
  time_not_finite,        ///< a sample time is NaN or infinite
  times_not_increasing,   ///< sample times must increase strictly
  quaternion_not_finite,  ///< a quaternion component is NaN or infinite
  quaternion_not_unit,    ///< | |q| - 1 | > unit_quaternion_tolerance
  time_outside_series,    ///< t before the first or after the last sample (no extrapolation)
  orbit_frame_undefined   ///< r = 0, v parallel to r, or a non-finite state (dcm_ON is NaN)
};

/// What is allowed, as a sentence fragment.
constexpr const char* to_string(attitude_problem p) noexcept {
  switch (p) {
    case attitude_problem::none: return "ok";
    case attitude_problem::too_few_samples: return "needs at least 2 attitude samples";
    case attitude_problem::time_not_finite: return "sample time must be finite";
    case attitude_problem::times_not_increasing: return "sample times must increase strictly";
    case attitude_problem::quaternion_not_finite: return "quaternion must be finite";
    case attitude_problem::quaternion_not_unit: return "quaternion must have norm 1 (within 1e-6)";
    case attitude_problem::time_outside_series:
      return "time must lie within the attitude series (no extrapolation)";
    case attitude_problem::orbit_frame_undefined:
      return "orbit frame needs a finite r != 0 and a velocity not parallel to r";
  }
  return "unknown";
}

/// An attitude failure: the problem, for a series the index of the offending sample, and the
/// offending value: the time [s] (time_not_finite, times_not_increasing, time_outside_series),
/// the first non-finite component or the norm (quaternion_not_finite, quaternion_not_unit), the
/// sample count (too_few_samples), |r| [m] (orbit_frame_undefined).
struct attitude_error {
  attitude_problem problem = attitude_problem::none;
  std::size_t index = 0;
  double value = 0.0;

  constexpr bool ok() const noexcept { return problem == attitude_problem::none; }
};

/// A one-line message for an error, e.g. "quaternion must have norm 1 (within 1e-6): sample 3,
/// value 1.5".
struct attitude_message {
  char text[128];
};
inline attitude_message message(const attitude_error& e) noexcept {
  attitude_message m{};
  std::snprintf(m.text, sizeof m.text, "%s: sample %zu, value %.15g", to_string(e.problem), e.index,
                e.value);
  return m;
}

/// An attitude sample, or why there is none (then the sample is NaN).
template <class S>
using attitude_result = result<attitude_sample<S>, attitude_error>;

/// A value built by a factory (a series, an attitude source), or why it could not be built.
template <class T>
using attitude_build = result<T, attitude_error>;

/// One sample of an attitude time series: time [s] and the quaternion of C_BN (convention above).
template <class S>
struct quaternion_sample {
  S t_s;
  S qw, qx, qy, qz;
};

namespace detail {

template <class S>
attitude_sample<S> nan_attitude() noexcept {
  const S nan = std::numeric_limits<S>::quiet_NaN();
  return {Matrix3<S>::Constant(nan), Vector3<S>::Constant(nan)};
}

template <class S>
attitude_problem check_quaternion(const S& qw, const S& qx, const S& qy, const S& qz) noexcept {
  using std::abs;
  using std::isfinite;
  if (!(isfinite(qw) && isfinite(qx) && isfinite(qy) && isfinite(qz)))
    return attitude_problem::quaternion_not_finite;
  const S norm = Eigen::Matrix<S, 4, 1>(qw, qx, qy, qz).norm();  // Eigen scales: no overflow
  if (!(abs(norm - S(1)) <= unit_quaternion_tolerance<S>))
    return attitude_problem::quaternion_not_unit;
  return attitude_problem::none;
}

/// The value an attitude_error names for a rejected quaternion: its first non-finite component,
/// else its norm.
template <class S>
double quaternion_bad_value(const S& qw, const S& qx, const S& qy, const S& qz) noexcept {
  for (const S& c : {qw, qx, qy, qz}) {
    if (!std::isfinite(c)) return static_cast<double>(c);
  }
  return static_cast<double>(Eigen::Matrix<S, 4, 1>(qw, qx, qy, qz).norm());
}

template <class S>
Eigen::Quaternion<S> unit_quaternion(const quaternion_sample<S>& k) noexcept {
  return Eigen::Quaternion<S>(k.qw, k.qx, k.qy, k.qz).normalized();
}

}  // namespace detail

/// A quaternion time series over samples the caller owns (a view: pointer and count; the
/// samples must outlive the series and not change). Between two samples the attitude follows
/// the SLERP arc the short way (q1 is replaced by -q1 when q0 . q1 < 0, the same rotation):
///   q(t) = q0 (q0^-1 q1)^s,   s = (t - t0) / (t1 - t0),
/// which turns at the constant rate  omega_BN_B = -(theta / (t1 - t0)) C_BN(q0) n,  where
/// q0^-1 q1 = (cos(theta/2), sin(theta/2) n), theta in [0, pi]: from C_BN(t) = C_BN(q0) R(n, s
/// theta) and d(C_BN)/dt = -[omega x] C_BN (docs/magnetometer.md, "Attitude"). At a sample time
/// the rate is that of the segment starting there (of the last segment at the last sample).
template <class S>
class attitude_series {
  static_assert(std::is_floating_point_v<S>, "dipole: attitude needs a floating-point S");

 public:
  template <class T>
  friend attitude_build<attitude_series<T>> make_attitude_series(const quaternion_sample<T>*,
                                                                 std::size_t) noexcept;

  /// An empty series: at() reports too_few_samples.
  attitude_series() noexcept = default;

  std::size_t size() const noexcept { return count_; }
  S first_time_s() const noexcept { return count_ ? samples_[0].t_s : S(0); }
  S last_time_s() const noexcept { return count_ ? samples_[count_ - 1].t_s : S(0); }

  /// The attitude at t [s] (t within [first, last] sample time, else time_outside_series).
  /// O(log count) to find the segment.
  attitude_result<S> at(const S& t_s) const noexcept {
    using std::atan2;
    using std::cos;
    using std::sin;
    if (count_ < 2)
      return {detail::nan_attitude<S>(),
              {attitude_problem::too_few_samples, 0, static_cast<double>(count_)}};
    if (!(t_s >= samples_[0].t_s && t_s <= samples_[count_ - 1].t_s))
      return {detail::nan_attitude<S>(),
              {attitude_problem::time_outside_series, 0, static_cast<double>(t_s)}};
    std::size_t lo = 0, hi = count_ - 1;  // invariant: t_lo <= t <= t_hi
    while (hi - lo > 1) {
      const std::size_t mid = lo + (hi - lo) / 2;
      (samples_[mid].t_s <= t_s ? lo : hi) = mid;
    }
    const Eigen::Quaternion<S> q0 = detail::unit_quaternion(samples_[lo]);
    Eigen::Quaternion<S> q1 = detail::unit_quaternion(samples_[hi]);
    if (q0.dot(q1) < S(0)) q1.coeffs() = -q1.coeffs();    // the short way: -q1 is the same turn
    const Eigen::Quaternion<S> dq = q0.conjugate() * q1;  // w = q0 . q1 >= 0
    const S vec_norm = dq.vec().norm();
    const S half_angle = atan2(vec_norm, dq.w());  // theta / 2 in [0, pi/2]
    // (theta / 2) n, well defined as vec_norm -> 0 (half_angle / vec_norm -> 1).
    const Vector3<S> half_rotation =
        vec_norm > S(0) ? Vector3<S>(dq.vec() * (half_angle / vec_norm)) : Vector3<S>::Zero();
    const S h = samples_[hi].t_s - samples_[lo].t_s;
    const S s = (t_s - samples_[lo].t_s) / h;
    const S a = s * half_angle;
    const Vector3<S> n_sin =
        vec_norm > S(0) ? Vector3<S>(dq.vec() * (sin(a) / vec_norm)) : Vector3<S>::Zero();
    const Eigen::Quaternion<S> partial(cos(a), n_sin[0], n_sin[1], n_sin[2]);
    const Eigen::Quaternion<S> q = q0 * partial;
    const Matrix3<S> C0 = q0.toRotationMatrix();
    return {{q.toRotationMatrix(), Vector3<S>(-(S(2) / h) * (C0 * half_rotation))}, {}};
  }

 private:
  attitude_series(const quaternion_sample<S>* samples, std::size_t count) noexcept
      : samples_(samples), count_(count) {}

  const quaternion_sample<S>* samples_ = nullptr;
  std::size_t count_ = 0;
};

/// Checks every sample (finite time, strictly increasing, finite unit quaternion) and returns
/// the series or the first failure with its index. O(count), nothing allocated.
template <class S>
attitude_build<attitude_series<S>> make_attitude_series(const quaternion_sample<S>* samples,
                                                        std::size_t count) noexcept {
  attitude_build<attitude_series<S>> out{attitude_series<S>(), {}};
  if (samples == nullptr || count < 2) {
    out.error = {attitude_problem::too_few_samples, 0, static_cast<double>(count)};
    return out;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const quaternion_sample<S>& k = samples[i];
    if (!std::isfinite(k.t_s)) {
      out.error = {attitude_problem::time_not_finite, i, static_cast<double>(k.t_s)};
      return out;
    }
    if (i > 0 && !(k.t_s > samples[i - 1].t_s)) {
      out.error = {attitude_problem::times_not_increasing, i, static_cast<double>(k.t_s)};
      return out;
    }
    const attitude_problem q = detail::check_quaternion(k.qw, k.qx, k.qy, k.qz);
    if (q != attitude_problem::none) {
      out.error = {q, i, detail::quaternion_bad_value(k.qw, k.qx, k.qy, k.qz)};
      return out;
    }
  }
  out.value = attitude_series<S>(samples, count);
  return out;
}

/// The orbit-aligned (nadir-pointing) attitude at the state (r_N [m], v_N [m/s]): body axes =
/// orbit-frame axes, C_BN = dcm_ON(r, v) and omega_BN_B = omega_ON_O(r, v) (frames.hpp; an
/// in-plane acceleration is assumed, as there).
template <class S>
attitude_result<S> orbit_aligned_attitude(const Vector3<S>& r_N, const Vector3<S>& v_N) noexcept {
  static_assert(std::is_floating_point_v<S>, "dipole: attitude needs a floating-point S");
  const Matrix3<S> C = dcm_ON(r_N, v_N);
  if (!std::isfinite(C(0, 0)))
    return {detail::nan_attitude<S>(),
            {attitude_problem::orbit_frame_undefined, 0, static_cast<double>(r_N.norm())}};
  return {{C, omega_ON_O(r_N, v_N)}, {}};
}

/// One of the three attitudes behind one call, so that a tool can take any of them.
template <class S>
class attitude_source {
  static_assert(std::is_floating_point_v<S>, "dipole: attitude needs a floating-point S");

 public:
  enum class kind : unsigned char { inertial, orbit_aligned, series };

  template <class T>
  friend attitude_build<attitude_source<T>> make_inertial_attitude(const T&, const T&, const T&,
                                                                   const T&) noexcept;
  /// Body axes = orbit-frame axes (orbit_aligned_attitude).
  static attitude_source orbit_aligned() noexcept { return attitude_source(kind::orbit_aligned); }
  /// A quaternion time series (the series' samples must outlive the source).
  static attitude_source from_series(const attitude_series<S>& series) noexcept {
    attitude_source out(kind::series);
    out.series_ = series;
    return out;
  }

  kind type() const noexcept { return kind_; }

  /// The attitude at t [s] of a satellite at (r_N [m], v_N [m/s]); each kind uses what it needs.
  attitude_result<S> at(const S& t_s, const Vector3<S>& r_N, const Vector3<S>& v_N) const noexcept {
    switch (kind_) {
      case kind::inertial: return {fixed_, {}};
      case kind::orbit_aligned: return orbit_aligned_attitude(r_N, v_N);
      case kind::series: return series_.at(t_s);
    }
    return {detail::nan_attitude<S>(), {attitude_problem::too_few_samples, 0}};
  }

 private:
  explicit attitude_source(kind k) noexcept : kind_(k), fixed_(detail::nan_attitude<S>()) {}

  kind kind_;
  attitude_sample<S> fixed_;
  attitude_series<S> series_;
};

/// Inertially fixed: C_BN of the unit quaternion (qw, qx, qy, qz) (normalised), omega = 0.
template <class S>
attitude_build<attitude_source<S>> make_inertial_attitude(const S& qw, const S& qx, const S& qy,
                                                          const S& qz) noexcept {
  attitude_build<attitude_source<S>> out{attitude_source<S>(attitude_source<S>::kind::inertial),
                                         {}};
  const attitude_problem p = detail::check_quaternion(qw, qx, qy, qz);
  if (p != attitude_problem::none) {
    out.error = {p, 0, detail::quaternion_bad_value(qw, qx, qy, qz)};
    out.value.fixed_ = detail::nan_attitude<S>();
    return out;
  }
  const Eigen::Quaternion<S> q = Eigen::Quaternion<S>(qw, qx, qy, qz).normalized();
  out.value.fixed_ = {q.toRotationMatrix(), Vector3<S>::Zero()};
  return out;
}

/// The field in body axes [T]: B_B = C_BN B_N.
template <class S>
Vector3<S> field_B(const attitude_sample<S>& a, const Vector3<S>& B_N) noexcept {
  return a.dcm_BN * B_N;
}

/// The field's rate seen in the turning body [T/s]: dB_B/dt = C_BN dB_N/dt - omega_BN_B x B_B,
/// from d(C_BN B_N)/dt with d(C_BN)/dt = -[omega_BN_B x] C_BN.
template <class S>
Vector3<S> field_rate_B(const attitude_sample<S>& a, const Vector3<S>& B_N,
                        const Vector3<S>& dB_N_dt) noexcept {
  const Vector3<S> B_B = a.dcm_BN * B_N;
  return a.dcm_BN * dB_N_dt - a.omega_BN_B.cross(B_B);
}

}  // namespace dipole
