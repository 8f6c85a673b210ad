#pragma once
// Attitude from vector observations (Wahba's problem): the C_BN that best maps known reference
// directions r_i (inertial, N) to the same directions measured in body axes b_i (B),
//   minimise  L(C) = 1/2 sum_i a_i |b_i - C r_i|^2,   a_i = sigma_tot^2 / sigma_i^2,
//   1 / sigma_tot^2 = sum_i 1 / sigma_i^2                (Wahba 1965; Shuster & Oh 1981),
// by TRIAD, Davenport's q-method and QUEST, each with its attitude covariance. The quaternion
// and C_BN follow attitude.hpp's convention (v_B = C_BN v_N, Eigen's scalar-first Hamilton
// quaternion); Shuster's quaternion (scalar last, A(q) = C_BN) is its conjugate: the formulas
// below are Shuster's, and their quaternion (e, q4) is returned as Eigen's (q4, -e).
//
// The measurement model is Shuster's QUEST model: b_i = C r_i + noise perpendicular to b_i,
// isotropic with variance sigma_i^2 per axis (sigma_i [rad], the sensor's angular noise). The
// covariance is that of the error angles theta in C_true = (I - [theta x]) C_est, body axes
// (Markley 2003's convention, the one of attitude_mekf.hpp):
//   P = [ sum_i sigma_i^-2 (I - b_i b_i^T) ]^-1           (Shuster & Oh 1981: the inverse
//                                                           Fisher information of the model)
// evaluated at b_i = C_est r_i. Its smallest eigenvalue is the geometry's: for two directions
// theta apart with equal weights, F's smallest eigenvalue over sum sigma^-2 is sin^2(theta/2).
//
// Degenerate input is an error value, not a number: fewer than two directions, a zero or
// non-finite vector, a sigma that is not positive and finite, and directions all parallel (in
// the body or in the reference) where the rotation about them is unobservable: the normalised
// information's smallest eigenvalue below 64 eps (for two directions an angle below 2.4e-7 rad
// in double, 5.5e-3 rad in float).
//
// Nothing is allocated (Eigen's fixed-size solvers); the observations are a view (pointer and
// count) the caller owns.

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>

#include "dipole/frames.hpp"
#include "dipole/result.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// One direction seen in body axes and known in the reference frame; sigma_rad its angular
/// noise (1 sigma per axis). b_B and r_N need not be unit vectors (they are normalised).
template <class S>
struct vector_observation {
  Vector3<S> b_B;
  Vector3<S> r_N;
  S sigma_rad;
};

/// Why an attitude could not be determined.
enum class attitude_determination_problem : unsigned char {
  none,
  too_few_vectors,     ///< needs two directions at least
  vector_not_finite,   ///< a component of b_B or r_N is NaN or infinite
  vector_zero,         ///< b_B or r_N has length 0
  sigma_not_positive,  ///< sigma_rad must be finite and > 0
  vectors_parallel     ///< all directions parallel: the rotation about them is unobservable
};

constexpr const char* to_string(attitude_determination_problem p) noexcept {
  switch (p) {
    case attitude_determination_problem::none: return "ok";
    case attitude_determination_problem::too_few_vectors:
      return "needs at least 2 vector observations";
    case attitude_determination_problem::vector_not_finite: return "vector must be finite";
    case attitude_determination_problem::vector_zero: return "vector must not be zero";
    case attitude_determination_problem::sigma_not_positive: return "sigma must be finite and > 0";
    case attitude_determination_problem::vectors_parallel:
      return "vectors must not all be parallel (attitude unobservable about them)";
  }
  return "unknown";
}

/// A failure: the problem, the index of the offending observation, and the offending value (the
/// count for too_few_vectors, the component or sigma, the geometry's smallest normalised
/// information eigenvalue for vectors_parallel).
struct attitude_determination_error {
  attitude_determination_problem problem = attitude_determination_problem::none;
  std::size_t index = 0;
  double value = 0.0;

  constexpr bool ok() const noexcept { return problem == attitude_determination_problem::none; }
};

struct attitude_determination_message {
  char text[128];
};
inline attitude_determination_message message(const attitude_determination_error& e) noexcept {
  attitude_determination_message m{};
  std::snprintf(m.text, sizeof m.text, "%s: observation %zu, value %.15g", to_string(e.problem),
                e.index, e.value);
  return m;
}

/// An attitude estimate: q_BN (C_BN = q_BN.toRotationMatrix()), C_BN, the covariance of the body
/// error angles [rad^2], and Wahba's loss L at the estimate (the normalised weights' residual:
/// 1 - lambda_max for the q-method and QUEST, L of TRIAD's C for TRIAD).
template <class S>
struct attitude_estimate {
  Eigen::Quaternion<S> q_BN;
  Matrix3<S> dcm_BN;
  Matrix3<S> covariance_rad2;
  S loss;
};

template <class S>
using attitude_estimate_result = result<attitude_estimate<S>, attitude_determination_error>;

namespace detail {

template <class S>
Matrix3<S> skew(const Vector3<S>& v) noexcept {
  Matrix3<S> m;
  m << S(0), -v.z(), v.y(), v.z(), S(0), -v.x(), -v.y(), v.x(), S(0);
  return m;
}

/// The normalised observations: unit vectors, weights a_i summing to 1, and 1/sigma_tot^2.
template <class S>
attitude_determination_error check_observation(const vector_observation<S>& o,
                                               std::size_t i) noexcept {
  using E = attitude_determination_error;
  using P = attitude_determination_problem;
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(o.b_B[k])) return E{P::vector_not_finite, i, static_cast<double>(o.b_B[k])};
    if (!std::isfinite(o.r_N[k])) return E{P::vector_not_finite, i, static_cast<double>(o.r_N[k])};
  }
  if (!(o.b_B.norm() > S(0)) || !(o.r_N.norm() > S(0))) return E{P::vector_zero, i, 0.0};
  if (!(o.sigma_rad > S(0)) || !std::isfinite(o.sigma_rad))
    return E{P::sigma_not_positive, i, static_cast<double>(o.sigma_rad)};
  return {};
}

template <class S>
attitude_determination_error check_observations(const vector_observation<S>* obs,
                                                std::size_t n) noexcept {
  if (n < 2 || obs == nullptr)
    return {attitude_determination_problem::too_few_vectors, 0, static_cast<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    const attitude_determination_error e = check_observation(obs[i], i);
    if (!e.ok()) return e;
  }
  return {};
}

/// The smallest eigenvalue of sum_i a_i (I - u_i u_i^T) over sum_i a_i, for the body (use_body)
/// or the reference directions.
template <class S>
S geometry_eigenvalue(const vector_observation<S>* obs, std::size_t n, bool use_body) noexcept {
  Matrix3<S> F = Matrix3<S>::Zero();
  S total = S(0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3<S> u = (use_body ? obs[i].b_B : obs[i].r_N).normalized();
    const S w = S(1) / (obs[i].sigma_rad * obs[i].sigma_rad);
    F += w * (Matrix3<S>::Identity() - u * u.transpose());
    total += w;
  }
  F /= total;
  const Eigen::SelfAdjointEigenSolver<Matrix3<S>> es(F, Eigen::EigenvaluesOnly);
  return es.eigenvalues()[0];
}

template <class S>
attitude_determination_error check_geometry(const vector_observation<S>* obs,
                                            std::size_t n) noexcept {
  const S limit = S(64) * std::numeric_limits<S>::epsilon();
  for (bool body : {true, false}) {
    const S g = geometry_eigenvalue(obs, n, body);
    if (!(g >= limit))
      return {attitude_determination_problem::vectors_parallel, 0, static_cast<double>(g)};
  }
  return {};
}

/// Wahba's attitude profile matrix B = sum_i a_i b_i r_i^T (weights normalised to sum 1).
template <class S>
Matrix3<S> attitude_profile(const vector_observation<S>* obs, std::size_t n) noexcept {
  S total = S(0);
  for (std::size_t i = 0; i < n; ++i) total += S(1) / (obs[i].sigma_rad * obs[i].sigma_rad);
  Matrix3<S> B = Matrix3<S>::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const S a = S(1) / (obs[i].sigma_rad * obs[i].sigma_rad * total);
    B += a * obs[i].b_B.normalized() * obs[i].r_N.normalized().transpose();
  }
  return B;
}

/// Wahba's loss of C with normalised weights.
template <class S>
S wahba_loss(const vector_observation<S>* obs, std::size_t n, const Matrix3<S>& C) noexcept {
  S total = S(0), loss = S(0);
  for (std::size_t i = 0; i < n; ++i) total += S(1) / (obs[i].sigma_rad * obs[i].sigma_rad);
  for (std::size_t i = 0; i < n; ++i) {
    const S a = S(1) / (obs[i].sigma_rad * obs[i].sigma_rad * total);
    loss += a * (obs[i].b_B.normalized() - C * obs[i].r_N.normalized()).squaredNorm();
  }
  return loss / S(2);
}

/// Shuster & Oh's covariance P = [sum sigma_i^-2 (I - b_i b_i^T)]^-1 at b_i = C r_i.
template <class S>
Matrix3<S> quest_covariance(const vector_observation<S>* obs, std::size_t n,
                            const Matrix3<S>& C) noexcept {
  Matrix3<S> F = Matrix3<S>::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3<S> b = C * obs[i].r_N.normalized();
    F += (Matrix3<S>::Identity() - b * b.transpose()) / (obs[i].sigma_rad * obs[i].sigma_rad);
  }
  const Matrix3<S> P = F.inverse();
  return (P + P.transpose()) / S(2);
}

/// Our quaternion from Shuster's (e, q4): the conjugate, normalised, with w >= 0.
template <class S>
Eigen::Quaternion<S> from_shuster(const Vector3<S>& e, const S& q4) noexcept {
  Eigen::Quaternion<S> q(q4, -e.x(), -e.y(), -e.z());
  q.normalize();
  if (q.w() < S(0)) q.coeffs() = -q.coeffs();
  return q;
}

template <class S>
attitude_estimate<S> estimate_of(const vector_observation<S>* obs, std::size_t n,
                                 const Eigen::Quaternion<S>& q, const S& loss) noexcept {
  const Matrix3<S> C = q.toRotationMatrix();
  return {q, C, quest_covariance(obs, n, C), loss};
}

}  // namespace detail

/// TRIAD (Black 1964; Shuster & Oh 1981, eqs. 1-9): the triads
///   t1 = u1,  t2 = (u1 x u2) / |u1 x u2|,  t3 = t1 x t2
/// of the body and the reference pair give C_BN = [t1b t2b t3b][t1r t2r t3r]^T. The first
/// observation is the anchor, reproduced exactly (give the more accurate first). Its covariance
/// (Shuster & Oh 1981, the TRIAD covariance), with the body directions b1, b2:
///   P = sigma1^2 I + |b1 x b2|^-2 [ (sigma2^2 - sigma1^2) b1 b1^T
///                                  + sigma1^2 (b1 . b2)(b1 b2^T + b2 b1^T) ].
template <class S>
attitude_estimate_result<S> triad(const vector_observation<S>& first,
                                  const vector_observation<S>& second) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const vector_observation<S> obs[2] = {first, second};
  attitude_determination_error e = detail::check_observations(obs, 2);
  if (e.ok()) e = detail::check_geometry(obs, 2);
  if (!e.ok()) return {{}, e};
  const auto triad_of = [](const Vector3<S>& u1, const Vector3<S>& u2) {
    Matrix3<S> t;
    t.col(0) = u1.normalized();
    t.col(1) = u1.cross(u2).normalized();
    t.col(2) = t.col(0).cross(t.col(1));
    return t;
  };
  const Matrix3<S> C =
      triad_of(first.b_B, second.b_B) * triad_of(first.r_N, second.r_N).transpose();
  const Eigen::Quaternion<S> q = [&] {
    Eigen::Quaternion<S> r(C);
    r.normalize();
    if (r.w() < S(0)) r.coeffs() = -r.coeffs();
    return r;
  }();
  const Vector3<S> b1 = first.b_B.normalized(), b2 = second.b_B.normalized();
  const S s1 = first.sigma_rad * first.sigma_rad, s2 = second.sigma_rad * second.sigma_rad;
  const Matrix3<S> P = s1 * Matrix3<S>::Identity() +
                       ((s2 - s1) * b1 * b1.transpose() +
                        s1 * b1.dot(b2) * (b1 * b2.transpose() + b2 * b1.transpose())) /
                           b1.cross(b2).squaredNorm();
  return {{q, q.toRotationMatrix(), P, detail::wahba_loss(obs, 2, C)}, {}};
}

/// Davenport's q-method (Davenport 1968; Shuster & Oh 1981, sec. 3; Markley & Mortari 2000): with
/// B = sum a_i b_i r_i^T, S = B + B^T, sigma = tr B, z = sum a_i b_i x r_i,
///   K = [ S - sigma I   z     ]
///       [ z^T           sigma ]
/// (Shuster's scalar-last order), the optimal quaternion is K's eigenvector of its largest
/// eigenvalue lambda_max, and L = 1 - lambda_max. Eigen's symmetric eigensolver, fixed 4 x 4.
template <class S>
attitude_estimate_result<S> q_method(const vector_observation<S>* obs, std::size_t n) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  attitude_determination_error e = detail::check_observations(obs, n);
  if (e.ok()) e = detail::check_geometry(obs, n);
  if (!e.ok()) return {{}, e};
  const Matrix3<S> B = detail::attitude_profile(obs, n);
  const Matrix3<S> Ss = B + B.transpose();
  const S sigma = B.trace();
  const Vector3<S> z(B(1, 2) - B(2, 1), B(2, 0) - B(0, 2), B(0, 1) - B(1, 0));
  Eigen::Matrix<S, 4, 4> K;
  K.template topLeftCorner<3, 3>() = Ss - sigma * Matrix3<S>::Identity();
  K.template topRightCorner<3, 1>() = z;
  K.template bottomLeftCorner<1, 3>() = z.transpose();
  K(3, 3) = sigma;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<S, 4, 4>> es(K);
  const Eigen::Matrix<S, 4, 1> v = es.eigenvectors().col(3);  // eigenvalues ascending
  const Eigen::Quaternion<S> q = detail::from_shuster(Vector3<S>(v.template head<3>()), v[3]);
  return {detail::estimate_of(obs, n, q, S(1) - es.eigenvalues()[3]), {}};
}

/// The same for an array of observations.
template <class S, std::size_t N>
attitude_estimate_result<S> q_method(const vector_observation<S> (&obs)[N]) noexcept {
  return q_method(obs, N);
}

namespace detail {

/// QUEST's core for one profile matrix B: lambda_max by Newton's method on the characteristic
/// equation, then Shuster's unnormalised quaternion (x, gamma). The equations are numbered as in
/// Shuster & Oh 1981.
template <class S>
struct quest_solution {
  Vector3<S> x;
  S gamma;
  S lambda;
};

template <class S>
quest_solution<S> quest_core(const Matrix3<S>& B) noexcept {
  using std::abs;
  const Matrix3<S> Ss = B + B.transpose();
  const S sigma = B.trace();
  const Vector3<S> z(B(1, 2) - B(2, 1), B(2, 0) - B(0, 2), B(0, 1) - B(1, 0));
  // kappa = tr(adj S) (the sum of the principal 2 x 2 minors), Delta = det S (eq. 63).
  const S kappa = Ss(1, 1) * Ss(2, 2) - Ss(1, 2) * Ss(2, 1) + Ss(0, 0) * Ss(2, 2) -
                  Ss(0, 2) * Ss(2, 0) + Ss(0, 0) * Ss(1, 1) - Ss(0, 1) * Ss(1, 0);
  const S Delta = Ss.determinant();
  // The characteristic equation of K (eqs. 70-71):
  //   lambda^4 - (a + b) lambda^2 - c lambda + (a b + c sigma - d) = 0,
  //   a = sigma^2 - kappa, b = sigma^2 + z^T z, c = Delta + z^T S z, d = z^T S^2 z.
  const S a = sigma * sigma - kappa;
  const S b = sigma * sigma + z.squaredNorm();
  const S c = Delta + z.dot(Ss * z);
  const S d = (Ss * z).squaredNorm();
  const S k = a * b + c * sigma - d;
  // Newton from lambda_0 = sum a_i = 1 (eq. 73), the largest root's upper bound: at most 30
  // steps, until a step no longer shrinks (it converges quadratically from there).
  S lambda = S(1), last_step = std::numeric_limits<S>::infinity();
  for (int it = 0; it < 30; ++it) {
    const S l2 = lambda * lambda;
    const S f = (l2 - (a + b)) * l2 - c * lambda + k;
    const S df = S(4) * l2 * lambda - S(2) * (a + b) * lambda - c;
    if (!(df != S(0))) break;
    const S step = f / df;
    if (!(abs(step) < last_step)) break;
    lambda -= step;
    last_step = abs(step);
    if (last_step == S(0)) break;
  }
  // (eqs. 66-69): alpha = lambda^2 - sigma^2 + kappa, beta = lambda - sigma,
  // gamma = (lambda + sigma) alpha - Delta, x = (alpha I + beta S + S^2) z; q ~ (x, gamma).
  const S alpha = lambda * lambda - sigma * sigma + kappa;
  const S beta = lambda - sigma;
  const S gamma = (lambda + sigma) * alpha - Delta;
  const Vector3<S> x = alpha * z + beta * (Ss * z) + Ss * (Ss * z);
  return {x, gamma, lambda};
}

}  // namespace detail

/// QUEST (Shuster & Oh 1981): the q-method's quaternion without the eigenproblem, lambda_max by
/// Newton's method on K's characteristic polynomial and the quaternion from its adjoint:
/// q = (x, gamma) / |(x, gamma)|. Near a rotation by pi, gamma -> 0 and the form loses its
/// digits; by the method of sequential rotations (Shuster & Oh 1981) it is also solved for the
/// reference frame turned by pi about x, y and z (r -> R r, R = diag(1, -1, -1) etc., B -> B R),
/// and the frame of largest |gamma| kept: C_BN = C' R. (Four solutions of 3 x 3 algebra each,
/// always: no threshold to tune.)
template <class S>
attitude_estimate_result<S> quest(const vector_observation<S>* obs, std::size_t n) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::abs;
  attitude_determination_error e = detail::check_observations(obs, n);
  if (e.ok()) e = detail::check_geometry(obs, n);
  if (!e.ok()) return {{}, e};
  const Matrix3<S> B = detail::attitude_profile(obs, n);
  // The frame with the largest |gamma|: K's eigenvalues, hence |(x, gamma)| = prod_j (lambda_max -
  // lambda_j), are the same in the four frames, so the largest |gamma| is the largest |q4'|,
  // at least 1/2 (q4' runs over q4, q1, q2, q3 up to sign). Choosing by |gamma| / |(x, gamma)|
  // instead fails at a rotation by pi exactly, where x and gamma are both rounding.
  detail::quest_solution<S> best = detail::quest_core(B);
  int turned = -1;  // the axis of the pi rotation applied, -1 for none
  for (int axis = 0; axis < 3; ++axis) {
    Matrix3<S> R = -Matrix3<S>::Identity();
    R(axis, axis) = S(1);
    const detail::quest_solution<S> s = detail::quest_core(Matrix3<S>(B * R));
    if (abs(s.gamma) > abs(best.gamma)) best = s, turned = axis;
  }
  Eigen::Quaternion<S> q = detail::from_shuster(best.x, best.gamma);
  if (turned >= 0) {
    Matrix3<S> R = -Matrix3<S>::Identity();
    R(turned, turned) = S(1);
    q = Eigen::Quaternion<S>(Matrix3<S>(q.toRotationMatrix() * R));
    q.normalize();
    if (q.w() < S(0)) q.coeffs() = -q.coeffs();
  }
  return {detail::estimate_of(obs, n, q, S(1) - best.lambda), {}};
}

/// The same for an array of observations.
template <class S, std::size_t N>
attitude_estimate_result<S> quest(const vector_observation<S> (&obs)[N]) noexcept {
  return quest(obs, N);
}

}  // namespace dipole
