#pragma once
// A three-axis magnetometer: what a sensor bolted to the body reads (docs/magnetometer.md).
//
//   m_S = sat(Q(M C_SB B_B + b + b_drift(t_k) + n_k)),   sample k at t_k = k / f_s,
//
//  - B_B [T]: the true field in body axes (attitude.hpp: B_B = C_BN B_N);
//  - C_SB: the mounting, v_S = C_SB v_B, from a unit quaternion in the convention of
//    attitude.hpp (C_SB = Eigen::Quaternion(qw, qx, qy, qz).toRotationMatrix());
//  - M: 3x3 scale factors, misalignment and soft iron (identity by default);
//  - b [T]: a constant (hard-iron) bias;
//  - b_drift [T]: per axis a first-order Gauss-Markov process of steady-state sigma and
//    correlation time tau, discretised exactly for the step dt = 1/f_s:
//      x_{k+1} = phi x_k + sigma sqrt(1 - phi^2) w_{k+1},   phi = exp(-dt / tau),
//    with 1 - phi^2 = -expm1(-2 dt / tau) (random.hpp's deterministic_expm1: full precision
//    as dt / tau -> 0, where fma(-phi, phi, 1) keeps only ~1e-16 tau / dt of it), which is the
//    exact transition of dx/dt = -x / tau + white noise at any dt (not Euler's 1 - dt/tau), started
//    from its stationary distribution: x_0 = sigma w_0;
//  - n_k [T]: white noise of noise density D [T/sqrt(Hz)], with per-sample standard deviation
//      sigma_n = D sqrt(f_s / 2):
//    D is the one-sided amplitude spectral density (what sensor datasheets quote), flat over
//    0 <= f <= f_s/2 (Nyquist); the variance is its integral over that band, D^2 f_s / 2. (Some
//    implementations use D sqrt(f_s), the two-sided or "1 Hz bandwidth" reading, a factor sqrt 2
//    apart: the place where they disagree.) Its Allan deviation is sigma_n / sqrt(tau f_s) =
//    D / sqrt(2 tau);
//  - Q: quantisation to the LSB [T], round to nearest with ties away from zero (std::round);
//  - sat: clamping to +-range [T]; with an LSB as well, to the largest level not above the
//    range, floor(range / LSB) LSB, so that every output is a whole number of LSB (a quotient
//    within 4 eps of a whole number n counts as n: 7e-5 / 1e-9 gives 70000 levels, not the
//    69999 a bare floor of the rounded quotient gives).
//
// Reproducible noise (random.hpp): w and n of sample k depend only on (seed, sensor_id, k,
// axis): the normal of Philox counter (k, axis, stream) under key seed, stream 2 sensor_id for
// the white noise and 2 sensor_id + 1 for the drift (sensor_id 0: streams 0 and 1), so that
// sensors sharing a seed have independent noise. The white noise is random access. The drift is a
// recursion: its value at sample k is defined as the recursion run from sample 0 (drift_at(k)
// computes it in O(k) steps, the same operations in the same order whoever calls it), so a run that
// starts at sample k0, or a thread that computes samples [k0, k1), gets the same bytes as one run
// from 0. The arithmetic after the normals is written with explicit std::fma wherever a product
// meets a sum, so an FMA-contracting compiler cannot change it: for the same B_B bytes, parameters
// and seed, the output bytes are the same on every IEEE-754 platform where random_bytes_portable.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <type_traits>

#include "dipole/attitude.hpp"
#include "dipole/random.hpp"
#include "dipole/result.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The sensor's parameters. SI units; defaults: a perfect sensor read at 1 Hz.
template <class S>
struct magnetometer_params {
  static_assert(std::is_floating_point_v<S>, "dipole: the magnetometer needs a floating-point S");

  /// M: scale factors, misalignment, soft iron [-] (m_S = M C_SB B_B + ...)
  Matrix3<S> matrix = Matrix3<S>::Identity();
  /// the mounting C_SB as a unit quaternion (scalar first; attitude.hpp's convention)
  S mount_qw = S(1), mount_qx = S(0), mount_qy = S(0), mount_qz = S(0);
  /// constant (hard-iron) bias b in sensor axes [T]
  Vector3<S> bias_T = Vector3<S>::Zero();
  /// white-noise density D [T/sqrt(Hz)], one-sided: sigma per sample = D sqrt(f_s / 2); >= 0
  S noise_density_T_rtHz = S(0);
  /// steady-state standard deviation of the Gauss-Markov bias drift [T], >= 0 (0: no drift)
  S drift_sigma_T = S(0);
  /// correlation time tau of the drift [s], > 0
  S drift_tau_s = S(3600);
  /// sample rate f_s [Hz], > 0: sample k is taken at t = k / f_s after the run's start
  S sample_rate_Hz = S(1);
  /// quantisation step [T], > 0; absent: no quantisation
  std::optional<S> lsb_T;
  /// saturation: outputs are clamped to +-range [T], > 0; absent: no saturation
  std::optional<S> range_T;
  /// the noise seed: (seed, sensor_id, sample, axis) fixes every random number
  std::uint64_t seed = 1;
  /// which sensor of several sharing a seed, < 2^31: its noise streams are 2 id and 2 id + 1
  /// (0: the streams 0 and 1 of a single sensor)
  std::uint32_t sensor_id = 0;
};

/// Which parameter a validation failure is about.
enum class magnetometer_field : unsigned char {
  none,
  matrix,
  mount,
  bias,
  noise_density,
  drift_sigma,
  drift_tau,
  sample_rate,
  lsb,
  range,
  sensor_id
};

/// Why it was rejected.
enum class magnetometer_problem : unsigned char {
  none,
  not_finite,    ///< NaN or infinite
  negative,      ///< must be >= 0
  not_positive,  ///< must be > 0
  not_unit,      ///< the mount quaternion's norm differs from 1 by more than 1e-6
  below_lsb,     ///< range < LSB: every output would be 0
  too_large      ///< sensor_id >= 2^31 (its stream 2 id would wrap onto another sensor's)
};

/// The parameter's member name, e.g. "drift_tau_s".
constexpr const char* to_string(magnetometer_field f) noexcept {
  switch (f) {
    case magnetometer_field::none: return "none";
    case magnetometer_field::matrix: return "matrix";
    case magnetometer_field::mount: return "mount quaternion";
    case magnetometer_field::bias: return "bias_T";
    case magnetometer_field::noise_density: return "noise_density_T_rtHz";
    case magnetometer_field::drift_sigma: return "drift_sigma_T";
    case magnetometer_field::drift_tau: return "drift_tau_s";
    case magnetometer_field::sample_rate: return "sample_rate_Hz";
    case magnetometer_field::lsb: return "lsb_T";
    case magnetometer_field::range: return "range_T";
    case magnetometer_field::sensor_id: return "sensor_id";
  }
  return "unknown";
}

/// What is allowed, as a sentence fragment.
constexpr const char* to_string(magnetometer_problem p) noexcept {
  switch (p) {
    case magnetometer_problem::none: return "ok";
    case magnetometer_problem::not_finite: return "must be finite";
    case magnetometer_problem::negative: return "must be >= 0";
    case magnetometer_problem::not_positive: return "must be > 0";
    case magnetometer_problem::not_unit: return "must have norm 1 (within 1e-6)";
    case magnetometer_problem::below_lsb: return "must be at least one LSB";
    case magnetometer_problem::too_large: return "must be < 2^31";
  }
  return "unknown";
}

/// The result of validation: ok() or the first failing field, why, and the offending value (the
/// first non-finite entry of a matrix or vector, the mount quaternion's norm when it is not unit).
struct magnetometer_error {
  magnetometer_field field = magnetometer_field::none;
  magnetometer_problem problem = magnetometer_problem::none;
  double value = 0.0;

  constexpr bool ok() const noexcept { return problem == magnetometer_problem::none; }
};

/// A one-line message for an error, e.g. "drift_tau_s = -1: must be > 0".
struct magnetometer_message {
  char text[96];
};
inline magnetometer_message message(const magnetometer_error& e) noexcept {
  magnetometer_message m{};
  std::snprintf(m.text, sizeof m.text, "%s = %.15g: %s", to_string(e.field), e.value,
                to_string(e.problem));
  return m;
}

namespace detail {
/// The first non-finite entry of a matrix or vector (NaN if all are finite: not called then).
template <class Derived>
double first_non_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    if (!std::isfinite(m.coeff(i))) return static_cast<double>(m.coeff(i));
  }
  return std::numeric_limits<double>::quiet_NaN();
}
}  // namespace detail

/// sensor_id must be below this: its streams 2 id and 2 id + 1 must fit in 32 bits.
inline constexpr std::uint32_t max_sensor_id_exclusive = std::uint32_t{1} << 31;

/// Checks the parameters in declaration order and reports the first failure.
template <class S>
magnetometer_error validate(const magnetometer_params<S>& p) noexcept {
  using F = magnetometer_field;
  using P = magnetometer_problem;
  using std::isfinite;
  if (!p.matrix.allFinite()) return {F::matrix, P::not_finite, detail::first_non_finite(p.matrix)};
  switch (detail::check_quaternion(p.mount_qw, p.mount_qx, p.mount_qy, p.mount_qz)) {
    case attitude_problem::none: break;
    case attitude_problem::quaternion_not_finite:
      return {F::mount, P::not_finite,
              detail::quaternion_bad_value(p.mount_qw, p.mount_qx, p.mount_qy, p.mount_qz)};
    default:
      return {F::mount, P::not_unit,
              detail::quaternion_bad_value(p.mount_qw, p.mount_qx, p.mount_qy, p.mount_qz)};
  }
  if (!p.bias_T.allFinite()) return {F::bias, P::not_finite, detail::first_non_finite(p.bias_T)};
  const auto non_negative = [](const S& x, F f) -> magnetometer_error {
    const double v = static_cast<double>(x);
    if (!isfinite(x)) return {f, P::not_finite, v};
    if (!(x >= S(0))) return {f, P::negative, v};
    return {};
  };
  const auto positive = [](const S& x, F f) -> magnetometer_error {
    const double v = static_cast<double>(x);
    if (!isfinite(x)) return {f, P::not_finite, v};
    if (!(x > S(0))) return {f, P::not_positive, v};
    return {};
  };
  magnetometer_error e = non_negative(p.noise_density_T_rtHz, F::noise_density);
  if (e.ok()) e = non_negative(p.drift_sigma_T, F::drift_sigma);
  if (e.ok()) e = positive(p.drift_tau_s, F::drift_tau);
  if (e.ok()) e = positive(p.sample_rate_Hz, F::sample_rate);
  if (e.ok() && p.lsb_T) e = positive(*p.lsb_T, F::lsb);
  if (e.ok() && p.range_T) e = positive(*p.range_T, F::range);
  if (e.ok() && p.lsb_T && p.range_T && *p.range_T < *p.lsb_T)
    e = {F::range, P::below_lsb, static_cast<double>(*p.range_T)};
  if (e.ok() && p.sensor_id >= max_sensor_id_exclusive)
    e = {F::sensor_id, P::too_large, static_cast<double>(p.sensor_id)};
  return e;
}

/// The drift's state at one sample: the sample index and the three drift values [T].
struct magnetometer_drift {
  std::uint64_t sample = 0;
  double x_T[3] = {0.0, 0.0, 0.0};
};

template <class S>
class magnetometer;

/// A magnetometer, or why its parameters were rejected (then a sensor whose every output is NaN).
template <class S>
using magnetometer_build = result<magnetometer<S>, magnetometer_error>;

namespace detail {

/// C of the unit quaternion q (attitude.hpp's convention: Eigen's toRotationMatrix formula),
/// with every product that meets a sum inside an explicit fma (no contraction can change it).
template <class S>
Matrix3<S> dcm_of_quaternion_fma(S w, S x, S y, S z) noexcept {
  using std::fma;
  const S n = std::sqrt(fma(w, w, fma(x, x, fma(y, y, z * z))));
  w /= n;
  x /= n;
  y /= n;
  z /= n;
  const S tx = S(2) * x, ty = S(2) * y, tz = S(2) * z;
  Matrix3<S> R;
  R(0, 0) = fma(-ty, y, fma(-tz, z, S(1)));
  R(0, 1) = fma(ty, x, -(tz * w));
  R(0, 2) = fma(tz, x, ty * w);
  R(1, 0) = fma(ty, x, tz * w);
  R(1, 1) = fma(-tx, x, fma(-tz, z, S(1)));
  R(1, 2) = fma(tz, y, -(tx * w));
  R(2, 0) = fma(tz, x, -(ty * w));
  R(2, 1) = fma(tz, y, tx * w);
  R(2, 2) = fma(-tx, x, fma(-ty, y, S(1)));
  return R;
}

/// Row i of A times v, as fma(A_i2, v_2, fma(A_i1, v_1, A_i0 v_0)).
template <class S>
S row_times_fma(const Matrix3<S>& A, int i, const Vector3<S>& v) noexcept {
  return std::fma(A(i, 2), v[2], std::fma(A(i, 1), v[1], A(i, 0) * v[0]));
}

}  // namespace detail

/// The sensor model, built by make() from validated parameters. Immutable: the per-run state
/// (the drift) is a magnetometer_drift the caller holds, or a magnetometer_run.
template <class S>
class magnetometer {
  static_assert(std::is_floating_point_v<S>, "dipole: the magnetometer needs a floating-point S");

 public:
  /// The noise streams of random.hpp's standard_normal (lane = axis 0, 1, 2) for sensor_id 0;
  /// sensor id uses white_stream_of(id) and drift_stream_of(id).
  static constexpr std::uint32_t white_stream = 0, drift_stream = 1;
  static constexpr std::uint32_t white_stream_of(std::uint32_t id) noexcept {
    return 2 * id + white_stream;
  }
  static constexpr std::uint32_t drift_stream_of(std::uint32_t id) noexcept {
    return 2 * id + drift_stream;
  }

  template <class T>
  friend magnetometer_build<T> make_magnetometer(const magnetometer_params<T>&) noexcept;

  /// A perfect sensor (identity, no errors), read at 1 Hz.
  magnetometer() noexcept : magnetometer(magnetometer_params<S>{}) {}

  /// M C_SB [-], computed once.
  const Matrix3<S>& sensor_matrix() const noexcept { return A_; }
  /// The white noise's standard deviation per sample, D sqrt(f_s / 2) [T].
  double white_sigma_T() const noexcept { return white_sigma_; }
  /// The drift's factor per sample, phi = exp(-1 / (f_s tau)) [-] (random.hpp's
  /// deterministic_exp).
  double drift_phi() const noexcept { return phi_; }
  /// Outputs clamp to +-this [T] (infinite without saturation).
  S saturation_level_T() const noexcept { return top_; }
  std::uint64_t seed() const noexcept { return seed_; }
  std::uint32_t sensor_id() const noexcept { return (white_stream_ - white_stream) / 2; }
  /// The drift's gain per step, sigma sqrt(1 - phi^2) = sigma sqrt(-expm1(-2 / (f_s tau))) [T].
  double drift_gain_T() const noexcept { return drift_gain_; }
  /// False for the sensor make() returns on a validation failure (all its outputs are NaN).
  bool valid() const noexcept { return valid_; }

  /// The white noise of sample k [T], sensor axes: sigma_n times the normals of (seed, k, axis),
  /// each product rounded (measure_S adds the same noise inside one fma, rounded once with the
  /// sum).
  Vector3<double> white_noise_T(std::uint64_t k) const noexcept {
    if (!valid_) return Vector3<double>::Constant(std::numeric_limits<double>::quiet_NaN());
    Vector3<double> n = Vector3<double>::Zero();
    if (white_sigma_ > 0.0) {
      for (std::uint32_t axis = 0; axis < 3; ++axis)
        n[static_cast<Eigen::Index>(axis)] =
            white_sigma_ * standard_normal(seed_, white_stream_, k, axis);
    }
    return n;
  }

  /// The drift at sample 0, drawn from the stationary distribution: x_0 = sigma w_0.
  magnetometer_drift drift_start() const noexcept {
    magnetometer_drift d;
    if (!valid_) {
      for (double& x : d.x_T) x = std::numeric_limits<double>::quiet_NaN();
    } else if (drift_sigma_ > 0.0) {
      for (std::uint32_t axis = 0; axis < 3; ++axis)
        d.x_T[axis] = drift_sigma_ * standard_normal(seed_, drift_stream_, 0, axis);
    }
    return d;
  }

  /// One step: the drift at sample k + 1 from the drift at k,
  /// x = fma(phi, x, sigma sqrt(1 - phi^2) w_{k+1}) (NaN stays NaN).
  void advance(magnetometer_drift& d) const noexcept {
    ++d.sample;
    if (!(drift_sigma_ > 0.0)) return;
    for (std::uint32_t axis = 0; axis < 3; ++axis) {
      const double w = standard_normal(seed_, drift_stream_, d.sample, axis);
      d.x_T[axis] = std::fma(phi_, d.x_T[axis], drift_gain_ * w);
    }
  }

  /// The drift at sample k: drift_start() advanced k times (O(k); O(1) without drift). The
  /// same bytes as any run that reaches k by advance().
  magnetometer_drift drift_at(std::uint64_t k) const noexcept {
    magnetometer_drift d = drift_start();
    if (!valid_ || !(drift_sigma_ > 0.0)) {
      d.sample = k;
      return d;
    }
    while (d.sample < k) advance(d);
    return d;
  }

  /// Everything before quantisation and saturation, for the sample d.sample [T], per axis
  ///   y_i = fma(sigma_n, z_i, ((A_i . B_B) + b_i) + x_i)   (A = M C_SB, in S).
  Vector3<S> unquantised_S(const Vector3<S>& B_B, const magnetometer_drift& d) const noexcept {
    if (!valid_) return Vector3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
    const Vector3<double> z = white_noise_unit(d.sample);
    Vector3<S> y;
    for (int i = 0; i < 3; ++i) {
      S acc = detail::row_times_fma(A_, i, B_B) + bias_[i];
      acc = acc + static_cast<S>(d.x_T[i]);
      if (white_sigma_ > 0.0)
        acc = std::fma(static_cast<S>(white_sigma_), static_cast<S>(z[i]), acc);
      y[i] = acc;
    }
    return y;
  }

  /// The measurement m_S [T] of the sample d.sample, for the true field B_B [T]. NaN in, NaN
  /// out.
  Vector3<S> measure_S(const Vector3<S>& B_B, const magnetometer_drift& d) const noexcept {
    if (!valid_) return Vector3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
    Vector3<S> y = unquantised_S(B_B, d);
    for (int i = 0; i < 3; ++i) y[i] = quantise_and_clamp(y[i]);
    return y;
  }

  /// Q then sat of one axis: with an LSB, c = round(y / LSB) (ties away from zero) clamped to
  /// +-floor(range / LSB) (see top_count), times LSB; without, y clamped to +-range.
  S quantise_and_clamp(S y) const noexcept {
    if (has_lsb_) {
      S c = std::round(y / lsb_);
      if (c > max_count_) {
        c = max_count_;
      } else if (c < -max_count_) {
        c = -max_count_;
      }
      return c * lsb_;
    }
    if (y > top_) return top_;
    if (y < -top_) return -top_;
    return y;
  }

 private:
  explicit magnetometer(const magnetometer_params<S>& p) noexcept
      : bias_(p.bias_T),
        seed_(p.seed),
        white_stream_(white_stream_of(p.sensor_id)),
        drift_stream_(drift_stream_of(p.sensor_id)) {
    const Matrix3<S> C_SB =
        detail::dcm_of_quaternion_fma(p.mount_qw, p.mount_qx, p.mount_qy, p.mount_qz);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        A_(i, j) = std::fma(p.matrix(i, 2), C_SB(2, j),
                            std::fma(p.matrix(i, 1), C_SB(1, j), p.matrix(i, 0) * C_SB(0, j)));
      }
    }
    const double fs = static_cast<double>(p.sample_rate_Hz);
    white_sigma_ = static_cast<double>(p.noise_density_T_rtHz) * std::sqrt(fs * 0.5);
    drift_sigma_ = static_cast<double>(p.drift_sigma_T);
    const double dt_over_tau = (1.0 / fs) / static_cast<double>(p.drift_tau_s);
    phi_ = deterministic_exp(-dt_over_tau);
    drift_gain_ = drift_sigma_ * std::sqrt(-deterministic_expm1(-2.0 * dt_over_tau));
    has_lsb_ = p.lsb_T.has_value();
    lsb_ = has_lsb_ ? *p.lsb_T : S(0);
    const S range = p.range_T ? *p.range_T : std::numeric_limits<S>::infinity();
    max_count_ = has_lsb_ ? top_count(range, lsb_) : S(0);
    top_ = has_lsb_ ? max_count_ * lsb_ : range;
  }

  /// The number of whole LSB levels within +-range: floor(range / LSB), except that a quotient
  /// within 4 eps (relative) of a whole number n counts as n. range and LSB typed in decimal
  /// are each rounded (0.5 eps), and so is the division (0.5 eps): a range that is an exact
  /// multiple of the LSB, e.g. 7e-5 / 1e-9 = 69999.99999999999 in double, keeps its top level
  /// 70000 (a bare floor gives 69999); 4 eps leaves a margin over the 1.5 eps those roundings
  /// can make.
  static S top_count(S range, S lsb) noexcept {
    const S q = range / lsb;
    if (!std::isfinite(q)) return q;
    const S n = std::round(q);
    return std::abs(q - n) <= S(4) * std::numeric_limits<S>::epsilon() * n ? n : std::floor(q);
  }

  /// The sensor make() returns on a validation failure: every value NaN.
  static magnetometer failed() noexcept {
    magnetometer m;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.valid_ = false;
    m.A_ = Matrix3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
    m.bias_ = Vector3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
    m.white_sigma_ = m.drift_sigma_ = m.phi_ = m.drift_gain_ = nan;
    m.top_ = m.max_count_ = std::numeric_limits<S>::quiet_NaN();
    return m;
  }

  Vector3<double> white_noise_unit(std::uint64_t k) const noexcept {
    Vector3<double> z = Vector3<double>::Zero();
    if (white_sigma_ > 0.0) {
      for (std::uint32_t axis = 0; axis < 3; ++axis)
        z[static_cast<Eigen::Index>(axis)] = standard_normal(seed_, white_stream_, k, axis);
    }
    return z;
  }

  Matrix3<S> A_;
  Vector3<S> bias_;
  std::uint64_t seed_;
  std::uint32_t white_stream_ = white_stream, drift_stream_ = drift_stream;
  bool valid_ = true;
  double white_sigma_ = 0, drift_sigma_ = 0, phi_ = 0, drift_gain_ = 0;
  bool has_lsb_ = false;
  S lsb_ = S(0), max_count_ = S(0), top_ = S(0);
};

/// Validates and builds; on failure the error names the field and its value, and the sensor
/// returned measures NaN (every output: measure_S, unquantised_S, the noise, the drift, the
/// accessors), so that a failure that is not checked cannot pass for a measurement.
template <class S>
magnetometer_build<S> make_magnetometer(const magnetometer_params<S>& p) noexcept {
  const magnetometer_error e = validate(p);
  if (!e.ok()) return {magnetometer<S>::failed(), e};
  return {magnetometer<S>(p), {}};
}

/// A run of consecutive samples from first_sample on: measures sample() and steps the drift.
/// A run started at k0 gives, for every k >= k0, the bytes a run from 0 gives for k.
template <class S>
class magnetometer_run {
 public:
  explicit magnetometer_run(const magnetometer<S>& m, std::uint64_t first_sample = 0) noexcept
      : m_(m), drift_(m.drift_at(first_sample)) {}

  /// The sample the next call measures.
  std::uint64_t sample() const noexcept { return drift_.sample; }
  const magnetometer_drift& drift() const noexcept { return drift_; }

  /// m_S [T] of sample(), for the true field B_B [T]; then moves to the next sample.
  Vector3<S> next(const Vector3<S>& B_B) noexcept {
    Vector3<S> m = m_.measure_S(B_B, drift_);
    m_.advance(drift_);
    return m;
  }

 private:
  magnetometer<S> m_;
  magnetometer_drift drift_;
};

}  // namespace dipole
