#pragma once
// Attitude-independent magnetometer calibration against the model field (docs/calibration.md):
// from readings m_k [T] in sensor axes and the model's magnitude |B_k| [T] at the same instants,
// the sensor's bias and its symmetric scale/misalignment matrix, with their covariance.
//
// The model (Alonso and Shuster 2002b, "Complete linear attitude-independent magnetometer
// calibration", J. Astronaut. Sci. 50(4) 477-490, eq. 2, with the noise after the sensor, as
// magnetometer.hpp's m_S = M C_SB B_B + b + n):
//
//   m_k = (I + D)^-1 U B_k + b_S + n_k,    n_k ~ N(0, sigma^2 I),
//
//  - D symmetric, I + D positive definite; U orthogonal (the mounting and the attitude: not
//    observable from magnitudes, and not estimated). Any sensor matrix A = M C_SB is of this
//    form: A^-1 = U^T (I + D) is its polar decomposition, so (I + D)^2 = A^-T A^-1;
//  - b_S [T] the sensor's bias (magnetometer.hpp's b), the centre of the readings' ellipsoid;
//  - the corrected reading (I + D)(m_k - b_S) equals U B_k up to (I + D) n_k: |B_k| back.
//
// The estimated quantities follow the paper: with E = (I + D)^2 - I = 2D + D^2 and
// c = (I + D)^2 b_S (the paper's c = (I + D) b with its bias b = (I + D) b_S),
//
//   z_k = |m_k|^2 - |B_k|^2 = 2 m_k.c - S(m_k).E6 - c^T (I + E)^-1 c + v_k    (AS 2002b eq. 7-11)
//
// S(m) = (m1^2, m2^2, m3^2, 2 m1 m2, 2 m1 m3, 2 m2 m3), E6 = (E11, E22, E33, E12, E13, E23).
// The noise of the scalar measurement: with eps = (I + D) n (covariance Sigma = sigma^2 (I + E)),
// |U B|^2 = |y - eps|^2 for y = (I + D)(m - b_S) = U B + eps, so v = 2 (U B).eps + |eps|^2,
//   mean mu = tr Sigma = sigma^2 tr(I + E),
//   variance s_k^2 = 4 (U B)^T Sigma (U B) + 2 tr Sigma^2              (AS 2002a eq. 9-10, this form)
// with U B taken as y (the paper's approximation; the first step, before any estimate, takes
// |B_k| and E = 0: s_k^2 = 4 sigma^2 |B_k|^2 + 6 sigma^4).
//
// TWOSTEP (Alonso and Shuster 2002a, "TWOSTEP: a fast robust algorithm for attitude-independent
// magnetometer-bias determination", J. Astronaut. Sci. 50(4) 433-451, extended to D in 2002b):
//  1. the centred estimate: with weights w_k = 1 / s_k^2, L_k = (2 m_k, -S(m_k)) and the
//     weighted means Lbar, zbar, theta* = Ftilde^-1 sum w_k (L_k - Lbar)(z_k - zbar), Ftilde =
//     sum w_k (L_k - Lbar)(L_k - Lbar)^T (2002b eq. 24-29): exact except that the nonlinear term
//     c^T (I + E)^-1 c is left free (eliminated by the centring);
//  2. Gauss-Newton on the whole likelihood from theta*: theta <- theta + F^-1 sum w_k psi_k r_k,
//     r_k = z_k - mu - h_k(theta), psi_k = dh_k/dtheta = (2 (m_k - b_S), -(S(m_k) - S(b_S)))
//     (2002a eq. 32-36, 2002b eq. 38-41), F = sum w_k psi_k psi_k^T the Fisher information,
//     with the noise's mean mu and weights w_k of theta_i held through the step (the sum with
//     the trial point's own weights has another minimum, which moves with the sigma assumed),
//     until the step is below `tolerance` in the standard deviations of the covariance
//     returned (dtheta^T F dtheta, times dof / chi2 where sigma is estimated), or stops
//     shrinking below `stall_tolerance` (the rounding floor of theta in S). A step of more than
//     a sigma that raises the weighted sum is halved.
// The covariance of theta is F^-1 at the estimate (the Cramer-Rao bound: 2002b eq. 42); that of
// (b_S, D) is J F^-1 J^T with J of b_S = (I + E)^-1 c and I + D = (I + E)^(1/2) (on the
// eigenvectors V of I + E = V diag(l) V^T, dD = V [(V^T dE V)_ij / (sqrt l_i + sqrt l_j)] V^T).
//
// The sequential form (Crassidis, Lai and Harman 2005, "Real-time attitude-independent
// three-axis magnetometer calibration", J. Guid. Control Dyn. 28(1) 115-120, sec. III): an
// extended Kalman filter on x = (b, D6), b = (I + D) b_S the paper's bias, constant (process
// noise Q optional), one reading at a time in O(81) memory:
//   h(x) = -m^T (2D + D^2) m + 2 m^T (I + D) b - |b|^2,
//   H = (2 y^T, -2 (y1 m1, y2 m2, y3 m3, y1 m2 + y2 m1, y1 m3 + y3 m1, y2 m3 + y3 m2)),
//   y = (I + D) m - b   (the paper's eq. 18-20 in this notation),
//   K = P H^T / (H P H^T + R), x += K (z - mu - h(x) - tr(Hh P) / 2),
//   P = (I - K H) P (I - K H)^T + K R K^T,   R = s^2 + tr(Hh P Hh P) / 2,
// with the second-order terms of the Hessian Hh of h (exactly quadratic in x: the Gaussian
// second-order filter): measured here, the plain EKF from a wide prior settles 20-30 sigma off
// the batch estimate, this one within its covariance (docs/calibration.md).
//
// The baseline (the plain ellipsoid fit): ordinary least squares of the quadric
// z_k = 2 m_k.c - S(m_k).E6 - k with k free and every reading weighted alike: the algebraic
// ellipsoid fit with the model's |B_k|^2 on the right. It is TWOSTEP's step 1 without the
// weights; it loses the information the constraint k = c^T (I + E)^-1 c carries, which is all
// there is on the overall scale when |B_k| hardly varies (2002b sec. "Centering"), and it weights
// strong-field readings as the weak ones.
//
// Observability (2002b sec. "Observability"): the nine parameters are determined when F is
// positive definite; the readings must turn through enough directions in sensor axes (a field
// confined to a plane or a cone in sensor axes leaves combinations of D and b_S free) and, for
// the centred step, |B_k| must vary. The check is on the reciprocal condition number of F in
// dimensionless units (readings divided by the rms of |B_k|): below min_reciprocal_condition
// the fit is refused (calibration_problem::unobservable), its value returned.
//
// Units: SI at the API (T); the computation runs on readings divided by the rms |B_k| (the
// parameters O(1e-2), F's entries O(N / sigma'^2)), which float can hold.

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <optional>
#include <type_traits>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "dipole/result.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The readings and the model's magnitudes, as the caller holds them: reading k is
/// m_S_T[3k], m_S_T[3k + 1], m_S_T[3k + 2] (sensor axes x, y, z) [T] and B_T[k] = |B_k| [T].
template <class S>
struct calibration_readings {
  const S* m_S_T = nullptr;
  const S* B_T = nullptr;
  std::size_t count = 0;
};

/// The number of unknowns: b_S (3) and D (6).
inline constexpr std::size_t calibration_unknowns = 9;
/// The ellipsoid fit's unknowns: c, E6 and the free constant.
inline constexpr std::size_t ellipsoid_fit_unknowns = 10;

/// Why a calibration failed.
enum class calibration_problem : unsigned char {
  none,
  too_few_readings,        ///< fewer than the unknowns + 1 (the centring takes one)
  reading_not_finite,      ///< a reading's component is NaN or infinite (index, value)
  magnitude_not_positive,  ///< a model magnitude is not finite or not > 0 (index, value)
  noise_not_positive,      ///< sigma is not finite or not > 0 (value)
  unobservable,            ///< the information matrix's reciprocal condition is too small (value)
  not_positive_definite,   ///< the estimate's I + E is not positive definite (an eigenvalue)
  not_converged            ///< Gauss-Newton did not meet the tolerance (the last step, value)
};

constexpr const char* to_string(calibration_problem p) noexcept {
  switch (p) {
    case calibration_problem::none: return "ok";
    case calibration_problem::too_few_readings: return "too few readings for the unknowns";
    case calibration_problem::reading_not_finite: return "a reading is not finite";
    case calibration_problem::magnitude_not_positive:
      return "a model magnitude is not finite and > 0";
    case calibration_problem::noise_not_positive: return "the noise sigma must be finite and > 0";
    case calibration_problem::unobservable:
      return "the geometry is unobservable: the field does not turn enough in sensor axes";
    case calibration_problem::not_positive_definite:
      return "the estimate's (I + D)^2 is not positive definite";
    case calibration_problem::not_converged: return "Gauss-Newton did not converge";
  }
  return "unknown";
}

/// The error: ok(), or the problem with the reading's index and the offending value (the
/// reciprocal condition for unobservable, the eigenvalue, the last normalised step).
struct calibration_error {
  calibration_problem problem = calibration_problem::none;
  std::size_t index = 0;
  double value = 0.0;

  constexpr bool ok() const noexcept { return problem == calibration_problem::none; }
};

struct calibration_message {
  char text[160];
};
/// One line, e.g. "reading 12: a reading is not finite (nan)".
inline calibration_message message(const calibration_error& e) noexcept {
  calibration_message m{};
  using P = calibration_problem;
  switch (e.problem) {
    case P::reading_not_finite:
    case P::magnitude_not_positive:
      std::snprintf(m.text, sizeof m.text, "reading %zu: %s (%.17g)", e.index, to_string(e.problem),
                    e.value);
      break;
    case P::too_few_readings:
      std::snprintf(m.text, sizeof m.text, "%s: %zu readings, at least %zu needed",
                    to_string(e.problem), e.index, calibration_unknowns + 1);
      break;
    case P::unobservable:
      std::snprintf(m.text, sizeof m.text, "%s (reciprocal condition of the information %.3g)",
                    to_string(e.problem), e.value);
      break;
    default:
      std::snprintf(m.text, sizeof m.text, "%s (%.6g)", to_string(e.problem), e.value);
      break;
  }
  return m;
}

/// The estimate: m = (I + D)^-1 U B + b_S + n.
template <class S>
struct magnetometer_calibration {
  /// b_S [T]: the sensor's bias (sensor axes)
  Vector3<S> bias_T = Vector3<S>::Zero();
  /// D [-], symmetric
  Matrix3<S> D = Matrix3<S>::Zero();
  /// covariance of (b_S [T], D11, D22, D33, D12, D13, D23) [T^2, T, -]
  Eigen::Matrix<S, 9, 9> covariance = Eigen::Matrix<S, 9, 9>::Zero();
  /// the weighted residual sum sum w_k r_k^2 at the estimate (chi-square with count - 9
  /// degrees of freedom where the noise sigma is right)
  S chi2 = S(0);
  /// the readings used
  std::size_t count = 0;
  /// Gauss-Newton steps taken (0 for the ellipsoid fit)
  int iterations = 0;
  /// the reciprocal condition number of the (dimensionless) information matrix
  S reciprocal_condition = S(0);
  /// the noise sigma used [T] (given, or estimated from the residuals)
  S noise_sigma_T = S(0);

  /// sigma of each parameter: sqrt of the covariance's diagonal, same order
  Eigen::Matrix<S, 9, 1> standard_deviations() const noexcept {
    return covariance.diagonal().cwiseMax(S(0)).cwiseSqrt();
  }
  /// (b_S, D6) as one vector, the covariance's order
  Eigen::Matrix<S, 9, 1> parameters() const noexcept {
    Eigen::Matrix<S, 9, 1> p;
    p << bias_T, D(0, 0), D(1, 1), D(2, 2), D(0, 1), D(0, 2), D(1, 2);
    return p;
  }
  /// The corrected reading (I + D)(m - b_S) [T]: U B_k up to the noise, |B_k| back.
  Vector3<S> corrected_T(const Vector3<S>& m_S_T) const noexcept {
    return (Matrix3<S>::Identity() + D) * (m_S_T - bias_T);
  }
};

template <class S>
using calibration_result = result<magnetometer_calibration<S>, calibration_error>;

template <class S>
struct twostep_options {
  /// sigma of the white noise per axis per reading [T] (magnetometer.hpp's
  /// D sqrt(f_s / 2)); absent: estimated from the residuals (a first pass with 1 nT, then
  /// sigma^2 = (1 nT)^2 chi2 / (count - 9) and the fit again)
  std::optional<S> noise_sigma_T;
  /// the most Gauss-Newton steps
  int max_iterations = 50;
  /// stop when the Gauss-Newton step is below this in the standard deviations of the
  /// covariance returned, squared (dtheta^T P^-1 dtheta, with P from the estimated sigma where
  /// sigma is estimated): 1e-6 is a thousandth of a sigma
  S tolerance = S(1e-6);
  /// or when the step stops shrinking (by 4 from one iteration to the next) below this: the
  /// rounding floor of theta in S (float, many readings of a quiet sensor); 1e-2 is a tenth
  /// of a sigma
  S stall_tolerance = S(1e-2);
  /// refuse below this reciprocal condition of F (dimensionless): sqrt(eps) of S
  S min_reciprocal_condition = std::sqrt(std::numeric_limits<S>::epsilon());
};

namespace detail {

template <class S>
using vec9 = Eigen::Matrix<S, 9, 1>;
template <class S>
using mat9 = Eigen::Matrix<S, 9, 9>;
template <class S>
using vec6 = Eigen::Matrix<S, 6, 1>;

/// S(m) = (m1^2, m2^2, m3^2, 2 m1 m2, 2 m1 m3, 2 m2 m3): S(m).E6 = m^T E m.
template <class S>
vec6<S> quadratic_terms(const Vector3<S>& m) noexcept {
  vec6<S> s;
  s << m[0] * m[0], m[1] * m[1], m[2] * m[2], S(2) * m[0] * m[1], S(2) * m[0] * m[2],
      S(2) * m[1] * m[2];
  return s;
}

/// The symmetric matrix of (X11, X22, X33, X12, X13, X23).
template <class S, class V>
Matrix3<S> symmetric_of(const V& x) noexcept {
  Matrix3<S> X;
  X << x[0], x[3], x[4], x[3], x[1], x[5], x[4], x[5], x[2];
  return X;
}

template <class S>
vec6<S> six_of(const Matrix3<S>& X) noexcept {
  vec6<S> x;
  x << X(0, 0), X(1, 1), X(2, 2), X(0, 1), X(0, 2), X(1, 2);
  return x;
}

/// The unit symmetric perturbation of component j of E6 (both entries of an off-diagonal).
template <class S>
Matrix3<S> unit_symmetric(int j) noexcept {
  vec6<S> e = vec6<S>::Zero();
  e[j] = S(1);
  return symmetric_of<S>(e);
}

/// The reciprocal condition number lambda_min / lambda_max of a symmetric positive
/// semi-definite matrix, by power iteration for lambda_max and inverse iteration (LDLT) for
/// lambda_min, 40 steps each from the vector of ones (ample for the 1e-8 decisions made on it);
/// 0 for a singular or non-finite matrix. (Not Eigen's eigen-solver nor LDLT::rcond: GCC 12
/// warns -Wmaybe-uninitialized inside both for fixed sizes.)
template <class S, int N>
S reciprocal_condition(const Eigen::Matrix<S, N, N>& F) noexcept {
  using Vec = Eigen::Matrix<S, N, 1>;
  if (!F.allFinite()) return S(0);
  const Eigen::LDLT<Eigen::Matrix<S, N, N>> ldlt(F);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return S(0);
  // A zero pivot: LDLT's solve treats it as a pseudo-inverse would, so the inverse iteration
  // below would never see that null space (readings with one axis exactly 0 give it).
  if (!(ldlt.vectorD().minCoeff() > S(0))) return S(0);
  Vec u = Vec::Ones().normalized(), v = u;
  S top = S(0), bottom_inv = S(0);
  for (int i = 0; i < 40; ++i) {
    const Vec Fu = F * u;
    top = Fu.norm();
    if (!(top > S(0))) return S(0);
    u = Fu / top;
    const Vec w = ldlt.solve(v);
    bottom_inv = w.norm();
    if (!std::isfinite(bottom_inv) || !(bottom_inv > S(0))) return S(0);
    v = w / bottom_inv;
  }
  const S rc = S(1) / (bottom_inv * top);
  return std::isfinite(rc) ? rc : S(0);
}

/// The symmetric square root X = (I + E)^(1/2) by Newton's iteration X <- (X + (I + E) X^-1) / 2
/// from X = I (all iterates commute with I + E; quadratic convergence for I + E positive
/// definite, Higham 2008 "Functions of Matrices" eq. 6.12); false if I + E is not positive
/// definite.
template <class S>
bool symmetric_sqrt(const Matrix3<S>& IE, Matrix3<S>& X) noexcept {
  const Eigen::LLT<Matrix3<S>> llt(IE);
  if (llt.info() != Eigen::Success || !IE.allFinite()) return false;
  X = Matrix3<S>::Identity();
  for (int i = 0; i < 60; ++i) {
    const Matrix3<S> next = S(0.5) * (X + IE * X.inverse());
    const S change = (next - X).cwiseAbs().maxCoeff();
    X = S(0.5) * (next + next.transpose());
    if (!(change > S(4) * std::numeric_limits<S>::epsilon())) break;
  }
  return X.allFinite();
}

/// Reading k, scaled: m / scale and |B| / scale.
template <class S>
Vector3<S> reading(const calibration_readings<S>& r, std::size_t k, S inv_scale) noexcept {
  return Vector3<S>(r.m_S_T[3 * k], r.m_S_T[3 * k + 1], r.m_S_T[3 * k + 2]) * inv_scale;
}

/// Checks the readings; on success sets the scale, the rms of |B_k| [T].
template <class S>
calibration_error check_readings(const calibration_readings<S>& r, std::size_t min_count,
                                 S& scale) noexcept {
  if (r.count < min_count || r.m_S_T == nullptr || r.B_T == nullptr)
    return {calibration_problem::too_few_readings, r.count, 0.0};
  long double sum = 0.0L;
  for (std::size_t k = 0; k < r.count; ++k) {
    for (std::size_t i = 0; i < 3; ++i)
      if (!std::isfinite(r.m_S_T[3 * k + i]))
        return {calibration_problem::reading_not_finite, k,
                static_cast<double>(r.m_S_T[3 * k + i])};
    const S b = r.B_T[k];
    if (!std::isfinite(b) || !(b > S(0)))
      return {calibration_problem::magnitude_not_positive, k, static_cast<double>(b)};
    sum += static_cast<long double>(b) * static_cast<long double>(b);
  }
  scale = static_cast<S>(std::sqrt(sum / static_cast<long double>(r.count)));
  return {};
}

/// The state of the Gauss-Newton iteration in scaled units: theta = (c, E6).
template <class S>
struct twostep_state {
  vec9<S> theta = vec9<S>::Zero();
  Matrix3<S> E = Matrix3<S>::Zero();
  Vector3<S> b = Vector3<S>::Zero();       ///< b_S = (I + E)^-1 c
  Matrix3<S> ID = Matrix3<S>::Identity();  ///< I + D
  bool positive = true;

  explicit twostep_state(const vec9<S>& t) noexcept : theta(t) {
    E = symmetric_of<S>(theta.template tail<6>());
    const Matrix3<S> IE = Matrix3<S>::Identity() + E;
    positive = symmetric_sqrt(IE, ID);
    if (!positive) return;
    b = IE.llt().solve(theta.template head<3>());
  }
  /// the constraint c^T (I + E)^-1 c = c.b_S
  S constraint() const noexcept { return theta.template head<3>().dot(b); }
  /// h_k(theta)
  S h(const Vector3<S>& m) const noexcept {
    return S(2) * m.dot(theta.template head<3>()) -
           quadratic_terms(m).dot(theta.template tail<6>()) - constraint();
  }
  /// psi_k = dh_k / dtheta
  vec9<S> psi(const Vector3<S>& m) const noexcept {
    vec9<S> p;
    p.template head<3>() = S(2) * (m - b);
    p.template tail<6>() = quadratic_terms(b) - quadratic_terms(m);
    return p;
  }
  /// s_k^2 / sigma^2 and mu / sigma^2 pieces: the variance of v_k for sigma (scaled)
  S variance(const Vector3<S>& m, S sigma2) const noexcept {
    const Vector3<S> y = ID * (m - b);
    const Matrix3<S> IE = Matrix3<S>::Identity() + E;
    return S(4) * sigma2 * y.dot(IE * y) + S(2) * sigma2 * sigma2 * (IE * IE).trace();
  }
  S mean(S sigma2) const noexcept { return sigma2 * (S(3) + E.trace()); }
};

/// d(b_S, D6) / d(c, E6) at the state (scaled units).
template <class S>
mat9<S> calibration_jacobian(const twostep_state<S>& st) noexcept {
  mat9<S> J = mat9<S>::Zero();
  const Matrix3<S> IE = Matrix3<S>::Identity() + st.E;
  const Matrix3<S> IE_inv = IE.inverse();
  J.template block<3, 3>(0, 0) = IE_inv;  // db_S/dc
  // dE = (I + D) dD + dD (I + D) (the derivative of (I + D)^2 = I + E): a 6x6 linear map of dD,
  // inverted.
  Eigen::Matrix<S, 6, 6> sylvester;
  for (int j = 0; j < 6; ++j) {
    const Matrix3<S> dD = unit_symmetric<S>(j);
    sylvester.col(j) = six_of<S>(Matrix3<S>(st.ID * dD + dD * st.ID));
  }
  const Eigen::Matrix<S, 6, 6> dD_dE = sylvester.partialPivLu().inverse();
  for (int j = 0; j < 6; ++j) {
    const Matrix3<S> dE = unit_symmetric<S>(j);
    J.template block<3, 1>(0, 3 + j) = -(IE_inv * (dE * st.b));  // db_S/dE = -(I+E)^-1 dE b_S
  }
  J.template block<6, 6>(3, 3) = dD_dE;
  return J;
}

/// The estimate in SI from theta (scaled) and its covariance in theta (scaled).
template <class S>
magnetometer_calibration<S> calibration_of(const twostep_state<S>& st, const mat9<S>& P_theta,
                                           S scale) noexcept {
  magnetometer_calibration<S> out;
  out.bias_T = st.b * scale;
  out.D = st.ID - Matrix3<S>::Identity();
  const mat9<S> J = calibration_jacobian(st);
  mat9<S> P = J * P_theta * J.transpose();
  Eigen::Matrix<S, 9, 1> units = Eigen::Matrix<S, 9, 1>::Ones();
  units.template head<3>().setConstant(scale);
  P = units.asDiagonal() * P * units.asDiagonal();
  out.covariance = S(0.5) * (P + P.transpose());
  return out;
}

/// One TWOSTEP run for a known sigma (scaled units inside).
template <class S>
calibration_result<S> twostep_known_noise(const calibration_readings<S>& r, S sigma_T, S scale,
                                          const twostep_options<S>& opt,
                                          bool estimate_sigma) noexcept {
  using P = calibration_problem;
  const S inv = S(1) / scale;
  const S sigma = sigma_T * inv, sigma2 = sigma * sigma;
  const std::size_t n = r.count;
  // Step 1, the centred estimate: the weighted means, then the centred normal equations.
  S wsum = S(0), zbar = S(0);
  vec9<S> Lbar = vec9<S>::Zero();
  auto L_of = [](const Vector3<S>& m) {
    vec9<S> L;
    L.template head<3>() = S(2) * m;
    L.template tail<6>() = -quadratic_terms(m);
    return L;
  };
  auto first_weight = [&](S B) { return S(1) / (S(4) * sigma2 * B * B + S(6) * sigma2 * sigma2); };
  for (std::size_t k = 0; k < n; ++k) {
    const Vector3<S> m = reading(r, k, inv);
    const S B = r.B_T[k] * inv;
    const S w = first_weight(B);
    wsum += w;
    zbar += w * (m.squaredNorm() - B * B);
    Lbar += w * L_of(m);
  }
  zbar /= wsum;
  Lbar /= wsum;
  mat9<S> Ft = mat9<S>::Zero();
  vec9<S> g = vec9<S>::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Vector3<S> m = reading(r, k, inv);
    const S B = r.B_T[k] * inv;
    const S w = first_weight(B);
    const vec9<S> dL = L_of(m) - Lbar;
    Ft.noalias() += w * dL * dL.transpose();
    g += w * dL * (m.squaredNorm() - B * B - zbar);
  }
  // Solved with a ridge of min_reciprocal_condition times the mean diagonal, which leaves the
  // directions the centring cannot see (|B_k| nearly constant: the overall scale) near 0 and
  // the others as they are; step 2 determines the former through the constraint.
  const S ridge = opt.min_reciprocal_condition * Ft.trace() / S(9);
  const vec9<S> theta = (Ft + ridge * mat9<S>::Identity()).ldlt().solve(g);
  // Step 2, Gauss-Newton on the whole likelihood. The noise statistics of v_k (its mean mu
  // and variance s_k^2, hence the weights) are those of the current estimate and held fixed
  // through a step, as in Alonso and Shuster's iteration (F and the weights at theta_i): the
  // step minimises sum w_k(theta_i) r_k(theta)^2, and the line search measures that sum. (The
  // sum with the trial point's own weights has another minimum: its gradient holds
  // sum r_k^2 dw_k/dtheta, which grows with chi2 / N, so it is no estimating equation and it
  // moves with an assumed sigma; Gauss-Newton steps toward the fixed point stall against it.)
  auto cost_and_normal = [&](const twostep_state<S>& at, const twostep_state<S>& noise, mat9<S>* F,
                             vec9<S>* grad) {
    S cost = S(0);
    if (F) F->setZero();
    if (grad) grad->setZero();
    const S mu = noise.mean(sigma2);
    for (std::size_t k = 0; k < n; ++k) {
      const Vector3<S> m = reading(r, k, inv);
      const S B = r.B_T[k] * inv;
      const S w = S(1) / noise.variance(m, sigma2);
      const S res = m.squaredNorm() - B * B - mu - at.h(m);
      cost += w * res * res;
      if (F) {
        const vec9<S> p = at.psi(m);
        F->noalias() += w * p * p.transpose();
        *grad += w * res * p;
      }
    }
    return cost;
  };
  twostep_state<S> st(theta);
  if (!st.positive) st = twostep_state<S>(vec9<S>::Zero());  // a start I + E cannot take
  mat9<S> F;
  vec9<S> grad;
  S cost = cost_and_normal(st, st, &F, &grad);
  const S dof = static_cast<S>(n - calibration_unknowns);
  int it = 0;
  S last_step = std::numeric_limits<S>::infinity();
  bool converged = false;
  for (; it < opt.max_iterations; ++it) {
    const S rc = reciprocal_condition<S, 9>(F);
    if (!(rc >= opt.min_reciprocal_condition))
      return {{}, {P::unobservable, n, static_cast<double>(rc)}};
    const vec9<S> step = F.ldlt().solve(grad);
    // The stopping rule: the step in the standard deviations of the covariance the estimate
    // will carry, squared: dtheta^T P^-1 dtheta. For the sigma of this pass P = F^-1; where
    // sigma is still to be estimated (the 1 nT first pass), P = (chi2 / dof) F^-1 (sigma^2
    // from chi2 / dof scales F^-1 so), so dtheta^T F dtheta dof / chi2: the same rule whatever
    // sigma the pass assumed.
    const S in_sigmas = step.dot(F * step) * (estimate_sigma && cost > S(0) ? dof / cost : S(1));
    // Near the fixed point the steps shrink by orders of magnitude per iteration (measured:
    // from 1e3 to 1e-6 to 1e-16 sigma^2); a step that does not fall below a quarter of the last
    // (half of it in sigmas) is one the arithmetic cannot take: theta's components (O(1e-2)
    // here) hold a change only down to their ulp, eps |theta|, and theta's sd shrinks with
    // sigma / sqrt(N): in float the steps stay at 1e-6 to 4e-6 sigma^2 for 5000-16000
    // readings of a 1 nT sensor, above the tolerance. Such a floor is accepted below stall_tolerance: the estimate is then as near the
    // fixed point as S holds it.
    const bool stalled = in_sigmas < opt.stall_tolerance && in_sigmas > S(0.25) * last_step;
    last_step = in_sigmas;
    if (!(in_sigmas >= opt.tolerance) || stalled) {  // converged: the step is taken whole
      const twostep_state<S> last(st.theta + step);
      if (last.positive) st = last;
      cost = cost_and_normal(st, st, &F, &grad);
      converged = true;
      ++it;
      break;
    }
    S alpha = S(1);
    twostep_state<S> next(st.theta + step);
    // Within a sigma (in_sigmas <= 1) the step is taken whole: there the linearisation holds
    // (the constraint's curvature changes the step by a relative O(|dtheta|), 1e-4 of it or
    // less), and the decrease the step makes in the sum, dtheta^T F dtheta, is not above the
    // sum's rounding where the type is short (sqrt(N) eps chi2: 0.04 in float for 5000
    // readings at chi2 = N), so a test of the sum would halve it at random. A longer step is halved while it raises the sum beyond its rounding
    // (a relative 16 eps).
    if (in_sigmas > S(1)) {
      S next_cost = next.positive ? cost_and_normal(next, st, nullptr, nullptr)
                                  : std::numeric_limits<S>::infinity();
      const S accept = cost * (S(1) + S(16) * std::numeric_limits<S>::epsilon());
      for (int halving = 0; halving < 30 && !(next_cost <= accept); ++halving) {
        alpha *= S(0.5);
        next = twostep_state<S>(st.theta + alpha * step);
        next_cost = next.positive ? cost_and_normal(next, st, nullptr, nullptr)
                                  : std::numeric_limits<S>::infinity();
      }
    }
    if (!next.positive) break;
    st = next;
    cost = cost_and_normal(st, st, &F, &grad);
  }
  if (!st.positive) {
    return {{}, {P::not_positive_definite, n, 0.0}};
  }
  if (!converged) return {{}, {P::not_converged, n, static_cast<double>(last_step)}};
  const S rc = reciprocal_condition<S, 9>(F);
  if (!(rc >= opt.min_reciprocal_condition))
    return {{}, {P::unobservable, n, static_cast<double>(rc)}};
  const mat9<S> P_theta = F.ldlt().solve(mat9<S>::Identity());
  magnetometer_calibration<S> out = calibration_of(st, P_theta, scale);
  out.chi2 = cost;
  out.count = n;
  out.iterations = it;
  out.reciprocal_condition = rc;
  out.noise_sigma_T = sigma_T;
  return {out, {}};
}

}  // namespace detail

/// TWOSTEP: the centred estimate, then Gauss-Newton; the covariance is the Fisher information's
/// inverse. Needs at least 10 readings; allocates nothing. The first failure found is returned
/// (a bad reading with its index, the noise, the geometry, the convergence).
template <class S>
calibration_result<S> calibrate_twostep(const calibration_readings<S>& readings,
                                        const twostep_options<S>& opt = {}) noexcept {
  static_assert(std::is_floating_point_v<S>, "dipole: the calibration needs a floating-point S");
  using P = calibration_problem;
  S scale = S(0);
  if (const calibration_error e = detail::check_readings(readings, calibration_unknowns + 1, scale);
      !e.ok())
    return {{}, e};
  if (opt.noise_sigma_T) {
    const S s = *opt.noise_sigma_T;
    if (!std::isfinite(s) || !(s > S(0)))
      return {{}, {P::noise_not_positive, 0, static_cast<double>(s)}};
    return detail::twostep_known_noise(readings, s, scale, opt, false);
  }
  // sigma unknown: its scale hardly moves the estimate (the weights scale with it, up to the
  // sigma^4 term, and are held through each step; the mean mu = sigma^2 tr(I + E) shifts it by
  // a few hundredths of a sigma), so a first pass with 1 nT gives the residuals, and sigma^2
  // follows from chi2 / (count - 9). The first pass stops on its step in the sigmas of that
  // estimated covariance, not in the 1 nT one (chi2 / dof times tighter); the second, with
  // the estimated sigma, gives the estimate and its covariance F^-1.
  const S first = S(1e-9);
  calibration_result<S> r0 = detail::twostep_known_noise(readings, first, scale, opt, true);
  if (!r0.ok()) return r0;
  const S dof = static_cast<S>(readings.count - calibration_unknowns);
  const S sigma = first * std::sqrt(r0.value.chi2 / dof);
  if (!std::isfinite(sigma) || !(sigma > S(0))) return r0;  // an exact fit: keep 1 nT
  return detail::twostep_known_noise(readings, sigma, scale, opt, false);
}

/// The plain ellipsoid fit (the baseline): ordinary least squares of
/// |m_k|^2 - |B_k|^2 = 2 m_k.c - S(m_k).E6 - k, k free, every reading weighted alike; b_S and D
/// from c and E as for TWOSTEP. No noise model: the covariance is left NaN, chi2 is the
/// residual sum of squares in T^4. Refused where its 10x10 normal matrix's reciprocal
/// condition is below min_reciprocal_condition (a nearly constant |B_k| makes it so).
template <class S>
calibration_result<S> calibrate_ellipsoid_fit(
    const calibration_readings<S>& readings,
    S min_reciprocal_condition = std::sqrt(std::numeric_limits<S>::epsilon())) noexcept {
  static_assert(std::is_floating_point_v<S>, "dipole: the calibration needs a floating-point S");
  using P = calibration_problem;
  using mat10 = Eigen::Matrix<S, 10, 10>;
  using vec10 = Eigen::Matrix<S, 10, 1>;
  S scale = S(0);
  if (const calibration_error e = detail::check_readings(readings, ellipsoid_fit_unknowns, scale);
      !e.ok())
    return {{}, e};
  const S inv = S(1) / scale;
  mat10 N = mat10::Zero();
  vec10 g = vec10::Zero();
  for (std::size_t k = 0; k < readings.count; ++k) {
    const Vector3<S> m = detail::reading(readings, k, inv);
    const S B = readings.B_T[k] * inv;
    vec10 a;
    a.template head<3>() = S(2) * m;
    a.template segment<6>(3) = -detail::quadratic_terms(m);
    a[9] = S(-1);
    N.noalias() += a * a.transpose();
    g += a * (m.squaredNorm() - B * B);
  }
  const S rc = detail::reciprocal_condition<S, 10>(N);
  if (!(rc >= min_reciprocal_condition))
    return {{}, {P::unobservable, readings.count, static_cast<double>(rc)}};
  const vec10 x = N.ldlt().solve(g);
  const detail::twostep_state<S> st(x.template head<9>());
  if (!st.positive) return {{}, {P::not_positive_definite, readings.count, 0.0}};
  magnetometer_calibration<S> out;
  out.bias_T = st.b * scale;
  out.D = st.ID - Matrix3<S>::Identity();
  out.covariance.setConstant(std::numeric_limits<S>::quiet_NaN());
  S rss = S(0);
  for (std::size_t k = 0; k < readings.count; ++k) {
    const Vector3<S> m = detail::reading(readings, k, inv);
    const S B = readings.B_T[k] * inv;
    vec10 a;
    a.template head<3>() = S(2) * m;
    a.template segment<6>(3) = -detail::quadratic_terms(m);
    a[9] = S(-1);
    const S res = m.squaredNorm() - B * B - a.dot(x);
    rss += res * res;
  }
  const S s2 = scale * scale;
  out.chi2 = rss * s2 * s2;
  out.count = readings.count;
  out.reciprocal_condition = rc;
  out.noise_sigma_T = std::numeric_limits<S>::quiet_NaN();
  return {out, {}};
}

/// The sequential calibration (Crassidis, Lai and Harman 2005): an EKF on x = (b, D6) with
/// b = (I + D) b_S, fed one reading at a time; fixed memory (9 + 81 numbers), no allocation.
/// Units inside: readings divided by scale_T (a typical |B|), so that float holds them.
template <class S>
class calibration_filter {
  static_assert(std::is_floating_point_v<S>, "dipole: the calibration needs a floating-point S");

 public:
  /// Starts at b_S = 0, D = 0 with standard deviations bias_sigma_T [T] and D_sigma [-] (the
  /// prior: a few times the errors expected, not more; measured (docs/calibration.md), from
  /// 2 uT and 0.03 against errors up to 600 nT and 2 % it settles within its covariance of the
  /// batch estimate, from 10 uT and 0.1 some 150 (normalised) off: start it from a TWOSTEP of
  /// the first readings where the errors are not known that well), the reading noise sigma [T]
  /// per axis, and the process noise per reading (variance added to each state's diagonal;
  /// 0: constant).
  calibration_filter(S noise_sigma_T, S bias_sigma_T = S(2e-6), S D_sigma = S(0.03),
                     S scale_T = S(4e-5), S bias_process_T2 = S(0), S D_process = S(0)) noexcept
      : scale_(scale_T), sigma2_((noise_sigma_T / scale_T) * (noise_sigma_T / scale_T)) {
    const S bs = bias_sigma_T / scale_T;
    P_.setZero();
    Q_.setZero();
    for (int i = 0; i < 3; ++i) {
      P_(i, i) = bs * bs;
      Q_(i, i) = bias_process_T2 / (scale_T * scale_T);
    }
    for (int i = 3; i < 9; ++i) {
      P_(i, i) = D_sigma * D_sigma;
      Q_(i, i) = D_process;
    }
    x_.setZero();
  }

  /// One reading m [T] (sensor axes) with the model's |B| [T] at its instant. A non-finite
  /// reading or a bad magnitude is refused (the state is left as it was).
  calibration_error update(const Vector3<S>& m_S_T, S B_T) noexcept {
    using Pr = calibration_problem;
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(m_S_T[i]))
        return {Pr::reading_not_finite, count_, static_cast<double>(m_S_T[i])};
    if (!std::isfinite(B_T) || !(B_T > S(0)))
      return {Pr::magnitude_not_positive, count_, static_cast<double>(B_T)};
    const S inv = S(1) / scale_;
    const Vector3<S> m = m_S_T * inv;
    const S B = B_T * inv;
    P_ += Q_;
    // h is exactly quadratic in x, so the Gaussian second-order filter (Jazwinski 1970,
    // "Stochastic Processes and Filtering Theory", sec. 9.3; Gelb 1974 table 6.1-1) gives the
    // exact mean and variance of h(x) for x ~ N(x_, P): h + tr(Hh P) / 2 and
    // H P H^T + tr(Hh P Hh P) / 2, with Hh the Hessian (constant in x). Without those terms an
    // EKF started from a wide prior grows confident before it is right.
    const Vector3<S> b = x_.template head<3>();
    const Matrix3<S> Dm = detail::symmetric_of<S>(x_.template tail<6>());
    const Matrix3<S> ID = Matrix3<S>::Identity() + Dm;
    const Vector3<S> y = ID * m - b;  // the corrected field
    const Matrix3<S> E = S(2) * Dm + Dm * Dm;
    const S h = -m.dot(E * m) + S(2) * m.dot(ID * b) - b.squaredNorm();
    detail::vec9<S> H;
    H.template head<3>() = S(2) * y;
    Vector3<S> dDm[6];  // dD_j m for the six components
    for (int j = 0; j < 6; ++j) {
      dDm[j] = detail::unit_symmetric<S>(j) * m;
      H[3 + j] = S(-2) * y.dot(dDm[j]);
    }
    // Hh: d2h/db2 = -2 I, d2h/db dD_j = 2 dD_j m, d2h/dD_i dD_j = -2 (dD_i m).(dD_j m).
    detail::mat9<S> Hh = detail::mat9<S>::Zero();
    Hh.template block<3, 3>(0, 0) = S(-2) * Matrix3<S>::Identity();
    for (int j = 0; j < 6; ++j) {
      Hh.template block<3, 1>(0, 3 + j) = S(2) * dDm[j];
      Hh.template block<1, 3>(3 + j, 0) = S(2) * dDm[j].transpose();
      for (int i = 0; i < 6; ++i) Hh(3 + i, 3 + j) = S(-2) * dDm[i].dot(dDm[j]);
    }
    // v = 2 (U B).eps + |eps|^2, eps = (I + D) n: mean sigma^2 tr(I + E), variance as TWOSTEP's.
    const Matrix3<S> IE = Matrix3<S>::Identity() + E;
    const detail::mat9<S> HhP = Hh * P_;
    const S R = S(4) * sigma2_ * y.dot(IE * y) + S(2) * sigma2_ * sigma2_ * (IE * IE).trace() +
                S(0.5) * (HhP * HhP).trace();
    const S mu = sigma2_ * IE.trace();
    const S z = m.squaredNorm() - B * B - mu;
    const detail::vec9<S> PH = P_ * H;
    const detail::vec9<S> K = PH / (H.dot(PH) + R);
    x_ += K * (z - h - S(0.5) * HhP.trace());
    const detail::mat9<S> IKH = detail::mat9<S>::Identity() - K * H.transpose();
    P_ = IKH * P_ * IKH.transpose() + (R * K) * K.transpose();  // Joseph form
    P_ = S(0.5) * (P_ + P_.transpose());
    ++count_;
    return {};
  }

  std::size_t count() const noexcept { return count_; }

  /// The estimate as TWOSTEP's: b_S = (I + D)^-1 b and D, covariance of (b_S [T], D6) by the
  /// Jacobian of b_S = (I + D)^-1 b.
  magnetometer_calibration<S> estimate() const noexcept {
    magnetometer_calibration<S> out;
    const Matrix3<S> Dm = detail::symmetric_of<S>(x_.template tail<6>());
    const Matrix3<S> ID_inv = (Matrix3<S>::Identity() + Dm).inverse();
    const Vector3<S> bS = ID_inv * x_.template head<3>();
    detail::mat9<S> J = detail::mat9<S>::Identity();
    J.template block<3, 3>(0, 0) = ID_inv;
    for (int j = 0; j < 6; ++j)
      J.template block<3, 1>(0, 3 + j) = -(ID_inv * (detail::unit_symmetric<S>(j) * bS));
    detail::mat9<S> P = J * P_ * J.transpose();
    Eigen::Matrix<S, 9, 1> units = Eigen::Matrix<S, 9, 1>::Ones();
    units.template head<3>().setConstant(scale_);
    P = units.asDiagonal() * P * units.asDiagonal();
    out.bias_T = bS * scale_;
    out.D = Dm;
    out.covariance = S(0.5) * (P + P.transpose());
    out.count = count_;
    out.reciprocal_condition = detail::reciprocal_condition<S, 9>(P_);
    out.noise_sigma_T = std::sqrt(sigma2_) * scale_;
    return out;
  }

 private:
  S scale_;
  S sigma2_;
  detail::vec9<S> x_;
  detail::mat9<S> P_, Q_;
  std::size_t count_ = 0;
};

}  // namespace dipole

// The project's own programs link dipole_precompiled (cmake/dipolePrecompiled.cmake), which
// defines DIPOLE_PRECOMPILED_INSTANCES as `extern` for them and as nothing in its one source:
// these instances are then compiled once per build, not again in every source that calls them
// (under GCC -O3 TWOSTEP's 9x9 solves were 19 s of dipole-calibrate.cpp's 40 s; see
// docs/test-time.md). A user of the headers alone defines nothing and gets them inline.
#ifdef DIPOLE_PRECOMPILED_INSTANCES
namespace dipole {
// The one instance that several of the project's sources call (dipole-calibrate, the attitude
// loop example, two test sources); the others are each called from a single source.
DIPOLE_PRECOMPILED_INSTANCES template calibration_result<double> calibrate_twostep<double>(
    const calibration_readings<double>&, const twostep_options<double>&) noexcept;
}  // namespace dipole
#endif
