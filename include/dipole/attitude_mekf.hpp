#pragma once
// A multiplicative extended Kalman filter of the attitude (Lefferts, Markley & Shuster 1982,
// "Kalman filtering for spacecraft attitude estimation"; Markley 2003, "Attitude error
// representations for Kalman filtering"; Markley & Crassidis 2014, "Fundamentals of Spacecraft
// Attitude Determination and Control", sec. 6.2): the global attitude is a unit quaternion, the
// filter's state the 6-vector x = (theta, dbeta) of small body error angles and gyro-bias error,
//   C_true = (I - [theta x]) C_est,     beta_true = beta_est + dbeta,
// reset to zero after each update (the quaternion takes theta up multiplicatively). The attitude
// is attitude.hpp's C_BN (v_B = C_BN v_N, dC_BN/dt = -[omega x] C_BN).
//
// Gyro model (Farrenkopf 1978): omega_meas = omega + beta + eta_v, d(beta)/dt = eta_u, white
// noises of spectral densities sigma_v^2 (angle random walk, rad^2/s) and sigma_u^2 (bias random
// walk, rad^2/s^3). With the estimated rate w = omega_meas - beta_est, constant over a step dt:
//   theta' = -w x theta - dbeta - eta_v,   dbeta' = eta_u,
//   Phi = [ R   P12 ]   R = exp(-[w x] dt),
//         [ 0   I   ]   P12 = -int_0^dt exp(-[w x] s) ds
//       = -( I dt - (1 - cos(|w| dt)) / |w|^2 [w x] + (|w| dt - sin(|w| dt)) / |w|^3 [w x]^2 ),
//   Q = [ (sigma_v^2 dt + sigma_u^2 dt^3 / 3) I   -(sigma_u^2 dt^2 / 2) I ]
//       [ -(sigma_u^2 dt^2 / 2) I                  (sigma_u^2 dt) I       ]
// (Markley & Crassidis 2014, eqs. 6.83 and 6.93), P <- Phi P Phi^T + Q, and the quaternion turned
// by exactly the rotation R.
//
// A vector measurement y = C_BN r + v, v ~ N(0, sigma^2 I) (a magnetometer in tesla against the
// model field, or a Sun sensor's unit vector in rad of noise): h = C_est r,
//   y = h + [h x] theta + v,   H = [ [h x]  0 ],
// K = P H^T (H P H^T + sigma^2 I)^-1, x = K (y - h), and the Joseph form
// P <- (I - K H) P (I - K H)^T + sigma^2 K K^T, which keeps P symmetric and positive. (For a
// unit vector the noise is in fact perpendicular to it; sigma^2 I is the usual, slightly
// conservative, stand-in: Markley & Crassidis 2014, sec. 6.2.3.)
//
// Fixed sizes throughout: nothing is allocated; every call is noexcept. float and double.

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "dipole/attitude_from_vectors.hpp"
#include "dipole/frames.hpp"
#include "dipole/result.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

template <class S>
using Matrix6 = Eigen::Matrix<S, 6, 6>;
template <class S>
using Vector6 = Eigen::Matrix<S, 6, 1>;

/// The gyro's noise: angle random walk sigma_v [rad/s^(1/2)] (the rate's white noise density,
/// e.g. 0.15 deg/h^(1/2) = 4.4e-5 rad/s^(1/2)) and bias random walk sigma_u [rad/s^(3/2)].
template <class S>
struct gyro_noise {
  S angle_random_walk_rad_sqrt_s;
  S bias_random_walk_rad_s_sqrt_s;
};

/// Why a filter could not be made or a step taken (then nothing changed).
enum class mekf_problem : unsigned char {
  none,
  not_finite,               ///< an input is NaN or infinite
  noise_negative,           ///< a noise density or sigma below 0 (sigma of a measurement: <= 0)
  covariance_not_positive,  ///< the initial covariance is not symmetric positive definite
  step_not_positive,        ///< dt must be > 0
  vector_zero               ///< a reference vector of length 0
};

constexpr const char* to_string(mekf_problem p) noexcept {
  switch (p) {
    case mekf_problem::none: return "ok";
    case mekf_problem::not_finite: return "input must be finite";
    case mekf_problem::noise_negative: return "noise must be >= 0 (a measurement sigma > 0)";
    case mekf_problem::covariance_not_positive:
      return "covariance must be symmetric positive definite";
    case mekf_problem::step_not_positive: return "time step must be > 0";
    case mekf_problem::vector_zero: return "reference vector must not be zero";
  }
  return "unknown";
}

struct mekf_error {
  mekf_problem problem = mekf_problem::none;
  constexpr bool ok() const noexcept { return problem == mekf_problem::none; }
};

template <class S>
class attitude_mekf;

template <class S>
using attitude_mekf_build = result<attitude_mekf<S>, mekf_error>;

template <class S>
attitude_mekf_build<S> make_attitude_mekf(const Eigen::Quaternion<S>& q_BN,
                                          const Vector3<S>& bias_rad_s, const Matrix6<S>& P,
                                          const gyro_noise<S>& gyro) noexcept;

/// The filter: the estimate (q_BN, gyro bias) and the 6 x 6 covariance of (theta [rad], dbeta
/// [rad/s]). Made by make_attitude_mekf; propagate() with each gyro reading, update_vector() with
/// each vector measurement (magnetometer; Sun sensor where lit).
template <class S>
class attitude_mekf {
  static_assert(std::is_floating_point_v<S>, "dipole: the filter needs a floating-point S");

 public:
  const Eigen::Quaternion<S>& q_BN() const noexcept { return q_; }
  Matrix3<S> dcm_BN() const noexcept { return q_.toRotationMatrix(); }
  const Vector3<S>& bias_rad_s() const noexcept { return bias_; }
  const Matrix6<S>& covariance() const noexcept { return P_; }

  /// Propagates over dt [s] with the gyro's reading omega_meas_B [rad/s] (body axes), held
  /// constant over the step.
  mekf_error propagate(const Vector3<S>& omega_meas_B, const S& dt) noexcept {
    using std::cos;
    using std::sin;
    if (!omega_meas_B.allFinite() || !std::isfinite(dt)) return {mekf_problem::not_finite};
    if (!(dt > S(0))) return {mekf_problem::step_not_positive};
    const Vector3<S> w = omega_meas_B - bias_;
    const S wn = w.norm(), angle = wn * dt;
    const Matrix3<S> W = detail::skew(w);
    Matrix3<S> R, integral;
    if (angle > S(1e-3)) {
      R = Eigen::AngleAxis<S>(angle, Vector3<S>(-w / wn)).toRotationMatrix();
      integral = dt * Matrix3<S>::Identity() - (S(1) - cos(angle)) / (wn * wn) * W +
                 (angle - sin(angle)) / (wn * wn * wn) * (W * W);
    } else {
      // The series to the order kept above: the next terms are (angle)^3 / 6 and dt angle^3 / 24
      // relative, below 2e-10 at angle = 1e-3 (float's eps is 1.2e-7).
      R = Matrix3<S>::Identity() - dt * W + (dt * dt / S(2)) * (W * W);
      integral =
          dt * Matrix3<S>::Identity() - (dt * dt / S(2)) * W + (dt * dt * dt / S(6)) * (W * W);
    }
    // The quaternion turned by R: C <- R C, R = exp(-[w x] dt).
    if (wn > S(0)) q_ = Eigen::Quaternion<S>(Eigen::AngleAxis<S>(angle, Vector3<S>(-w / wn))) * q_;
    q_.normalize();
    Matrix6<S> Phi = Matrix6<S>::Identity();
    Phi.template topLeftCorner<3, 3>() = R;
    Phi.template topRightCorner<3, 3>() = -integral;
    const S sv2 = gyro_.angle_random_walk_rad_sqrt_s * gyro_.angle_random_walk_rad_sqrt_s;
    const S su2 = gyro_.bias_random_walk_rad_s_sqrt_s * gyro_.bias_random_walk_rad_s_sqrt_s;
    Matrix6<S> Q = Matrix6<S>::Zero();
    Q.template topLeftCorner<3, 3>().diagonal().setConstant(sv2 * dt + su2 * dt * dt * dt / S(3));
    Q.template topRightCorner<3, 3>().diagonal().setConstant(-su2 * dt * dt / S(2));
    Q.template bottomLeftCorner<3, 3>().diagonal().setConstant(-su2 * dt * dt / S(2));
    Q.template bottomRightCorner<3, 3>().diagonal().setConstant(su2 * dt);
    P_ = Phi * P_ * Phi.transpose() + Q;
    P_ = (P_ + P_.transpose()) / S(2);
    return {};
  }

  /// Updates with a vector measured in body axes, y_B, of the reference r_N (the same units:
  /// tesla for a magnetometer and the model field, any for a unit Sun vector), noise sigma per
  /// axis (y's unit).
  mekf_error update_vector(const Vector3<S>& y_B, const Vector3<S>& r_N, const S& sigma) noexcept {
    if (!y_B.allFinite() || !r_N.allFinite() || !std::isfinite(sigma))
      return {mekf_problem::not_finite};
    if (!(sigma > S(0))) return {mekf_problem::noise_negative};
    if (!(r_N.norm() > S(0))) return {mekf_problem::vector_zero};
    // In units of |r_N| (the same update: the model is linear in y, r and v): the innovation
    // covariance is then O(P + (sigma / |r|)^2), a magnetometer's 1e-14 T^2 would underflow
    // float's 3 x 3 algebra once P is small.
    const S scale = S(1) / r_N.norm();
    const S s = sigma * scale;
    const Vector3<S> h = q_.toRotationMatrix() * (r_N * scale);
    Eigen::Matrix<S, 3, 6> H = Eigen::Matrix<S, 3, 6>::Zero();
    H.template leftCols<3>() = detail::skew(h);
    const Matrix3<S> innovation_cov = H * P_ * H.transpose() + s * s * Matrix3<S>::Identity();
    // K = P H^T W^-1, as (W^-1 H P)^T by Cholesky (W symmetric positive definite).
    const Eigen::Matrix<S, 3, 6> HP = H * P_;
    const Eigen::Matrix<S, 6, 3> K = innovation_cov.llt().solve(HP).transpose();
    const Vector6<S> x = K * (y_B * scale - h);
    const Matrix6<S> I_KH = Matrix6<S>::Identity() - K * H;
    P_ = I_KH * P_ * I_KH.transpose() + (s * s) * (K * K.transpose());
    P_ = (P_ + P_.transpose()) / S(2);
    // C <- (I - [theta x]) C: the rotation by |theta| about -theta (exact, then renormalised).
    const Vector3<S> theta = x.template head<3>();
    const S t = theta.norm();
    if (t > S(0)) q_ = Eigen::Quaternion<S>(Eigen::AngleAxis<S>(t, Vector3<S>(-theta / t))) * q_;
    q_.normalize();
    bias_ += x.template tail<3>();
    return {};
  }

 private:
  template <class T>
  friend attitude_mekf_build<T> make_attitude_mekf(const Eigen::Quaternion<T>&, const Vector3<T>&,
                                                   const Matrix6<T>&,
                                                   const gyro_noise<T>&) noexcept;

  Eigen::Quaternion<S> q_ = Eigen::Quaternion<S>::Identity();
  Vector3<S> bias_ = Vector3<S>::Zero();
  Matrix6<S> P_ = Matrix6<S>::Identity();
  gyro_noise<S> gyro_{};
};

/// A filter from its initial estimate: q_BN (normalised here), the gyro bias [rad/s], the
/// covariance P of (theta, dbeta) (symmetric positive definite) and the gyro's noise (>= 0).
template <class S>
attitude_mekf_build<S> make_attitude_mekf(const Eigen::Quaternion<S>& q_BN,
                                          const Vector3<S>& bias_rad_s, const Matrix6<S>& P,
                                          const gyro_noise<S>& gyro) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  attitude_mekf<S> f;
  if (!q_BN.coeffs().allFinite() || !bias_rad_s.allFinite() || !P.allFinite() ||
      !std::isfinite(gyro.angle_random_walk_rad_sqrt_s) ||
      !std::isfinite(gyro.bias_random_walk_rad_s_sqrt_s))
    return {f, {mekf_problem::not_finite}};
  if (!(q_BN.norm() > S(0))) return {f, {mekf_problem::not_finite}};
  if (!(gyro.angle_random_walk_rad_sqrt_s >= S(0)) || !(gyro.bias_random_walk_rad_s_sqrt_s >= S(0)))
    return {f, {mekf_problem::noise_negative}};
  const Eigen::LLT<Matrix6<S>> llt(P);
  if (!P.isApprox(P.transpose()) || llt.info() != Eigen::Success)
    return {f, {mekf_problem::covariance_not_positive}};
  f.q_ = q_BN.normalized();
  f.bias_ = bias_rad_s;
  f.P_ = (P + P.transpose()) / S(2);
  f.gyro_ = gyro;
  return {f, {}};
}

}  // namespace dipole
