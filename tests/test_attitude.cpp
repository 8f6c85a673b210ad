// include/dipole/attitude.hpp: the quaternion convention on hand-worked cases, SLERP (midpoint,
// short way), the body rate and the body-frame field rate against central differences, the
// fixed attitudes, and the error values.
#include <cmath>
#include <limits>
#include <string>

#include "dipole/attitude.hpp"
#include "dipole/frames.hpp"
#include "dipole/params.hpp"
#include "support/catch.hpp"
#include "support/tolerance.hpp"

namespace {

using dipole::test::eps;

// The largest entry of |a - b| (vectors or matrices, any expression).
template <class A, class B>
typename A::Scalar max_abs_diff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// The active rotation by angle a about x, y or z, written out by hand (not from Eigen).
template <class S>
dipole::Matrix3<S> active_rotation(int axis, S a) {
  const S c = std::cos(a), s = std::sin(a);
  dipole::Matrix3<S> R;
  if (axis == 0) {
    R << 1, 0, 0, 0, c, -s, 0, s, c;
  } else if (axis == 1) {
    R << c, 0, s, 0, 1, 0, -s, 0, c;
  } else {
    R << c, -s, 0, s, c, 0, 0, 0, 1;
  }
  return R;
}

// A fixed, deterministic set of unit quaternions (no RNG, so every run sees the same ones).
template <class S>
Eigen::Quaternion<S> test_quaternion(int i) {
  const double a = 0.37 + 1.13 * i, b = 2.1 - 0.71 * i, c = 0.5 + 0.29 * i * i;
  Eigen::Quaternion<S> q(S(std::cos(a)), S(std::sin(a) * std::cos(b)),
                         S(std::sin(a) * std::sin(b) * std::cos(c)),
                         S(std::sin(a) * std::sin(b) * std::sin(c)));
  q.normalize();
  return q;
}

template <class S>
dipole::quaternion_sample<S> sample(S t, const Eigen::Quaternion<S>& q) {
  return {t, q.w(), q.x(), q.y(), q.z()};
}

}  // namespace

TEMPLATE_TEST_CASE("the convention: 90 degrees about each axis turns a vector as written",
                   "[attitude]", float, double) {
  using S = TestType;
  using V = dipole::Vector3<S>;
  const S h = std::sqrt(S(0.5));  // cos 45 deg = sin 45 deg
  // C_BN = active rotation by +90 deg: an inertial vector's body components turn by +90 deg.
  // About x: y -> z, z -> -y. About y: z -> x, x -> -z. About z: x -> y, y -> -x.
  const dipole::Matrix3<S> Cx = dipole::dcm_BN_of_quaternion(h, h, S(0), S(0));
  const dipole::Matrix3<S> Cy = dipole::dcm_BN_of_quaternion(h, S(0), h, S(0));
  const dipole::Matrix3<S> Cz = dipole::dcm_BN_of_quaternion(h, S(0), S(0), h);
  // Entries are 1 - 2h^2 or 2h^2: h rounded (u) and squared and doubled: 2 eps covers it.
  const S tol = 2 * eps<S>;
  CHECK(max_abs_diff(Cx * V::UnitY(), V::UnitZ()) <= tol);
  CHECK(max_abs_diff(Cx * V::UnitZ(), -V::UnitY()) <= tol);
  CHECK(max_abs_diff(Cx * V::UnitX(), V::UnitX()) <= tol);
  CHECK(max_abs_diff(Cy * V::UnitZ(), V::UnitX()) <= tol);
  CHECK(max_abs_diff(Cy * V::UnitX(), -V::UnitZ()) <= tol);
  CHECK(max_abs_diff(Cz * V::UnitX(), V::UnitY()) <= tol);
  CHECK(max_abs_diff(Cz * V::UnitY(), -V::UnitX()) <= tol);
  // The body axes are the rows: for q about z, body x is N's -y... i.e. N's x turned by -90 deg.
  CHECK(max_abs_diff(V(Cz.row(0).transpose()), V(-V::UnitY())) <= tol);

  // q and -q: every entry is a product of two components, so the signs cancel exactly.
  for (int i = 0; i < 8; ++i) {
    const Eigen::Quaternion<S> q = test_quaternion<S>(i);
    CHECK(dipole::dcm_BN_of_quaternion(q.w(), q.x(), q.y(), q.z()) ==
          dipole::dcm_BN_of_quaternion(-q.w(), -q.x(), -q.y(), -q.z()));
  }
}

TEMPLATE_TEST_CASE("SLERP: the midpoint, the short way, the rate of a hand-worked turn",
                   "[attitude]", float, double) {
  using S = TestType;
  const S pi = S(3.14159265358979323846L);
  const S h = std::sqrt(S(0.5));
  // Identity at t = 0, +90 deg about z at t = 2 s.
  const dipole::quaternion_sample<S> turn[] = {{S(0), S(1), S(0), S(0), S(0)},
                                               {S(2), h, S(0), S(0), h}};
  const auto made = dipole::make_attitude_series<S>(turn, 2);
  REQUIRE(made.ok());
  const dipole::attitude_result<S> mid = made.value.at(S(1));
  REQUIRE(mid.ok());
  // Halfway is +45 deg about z; a few roundings of quantities <= 1 in the quaternion
  // product, sin/cos and toRotationMatrix: 8 eps.
  CHECK(max_abs_diff(mid.value.dcm_BN, active_rotation<S>(2, pi / 4)) <= 8 * eps<S>);
  // C_BN = R_z(+w t) gives d(C_BN)/dt = -[omega x] C_BN with omega_BN_B = (0, 0, -w), w = pi/4.
  CHECK(max_abs_diff(mid.value.omega_BN_B, dipole::Vector3<S>(0, 0, -pi / 4)) <= 8 * eps<S>);

  // The same rotation given as -q at the end: SLERP must take the short way (45 deg, not the
  // other way round through 135 deg), and give the same attitude and rate at every time.
  const dipole::quaternion_sample<S> flipped[] = {{S(0), S(1), S(0), S(0), S(0)},
                                                  {S(2), -h, S(0), S(0), -h}};
  const auto made_flipped = dipole::make_attitude_series<S>(flipped, 2);
  REQUIRE(made_flipped.ok());
  for (int j = 0; j <= 8; ++j) {
    const S t = S(j) / S(4);
    const auto a = made.value.at(t), b = made_flipped.value.at(t);
    REQUIRE(b.ok());
    CHECK(max_abs_diff(a.value.dcm_BN, b.value.dcm_BN) <= 4 * eps<S>);  // same ops, +-
    CHECK(max_abs_diff(a.value.omega_BN_B, b.value.omega_BN_B) <= 4 * eps<S>);
  }

  // The SLERP midpoint of any two quaternions is the normalised sum (q0 + q1)/|q0 + q1| (the
  // midpoint of the great arc), with q1 -> -q1 when q0 . q1 < 0: an independent formula.
  for (int i = 0; i < 6; ++i) {
    const Eigen::Quaternion<S> q0 = test_quaternion<S>(i), q1 = test_quaternion<S>(i + 7);
    const dipole::quaternion_sample<S> two[] = {sample(S(10), q0), sample(S(13), q1)};
    const auto s = dipole::make_attitude_series<S>(two, 2);
    REQUIRE(s.ok());
    const S sign = q0.dot(q1) < 0 ? S(-1) : S(1);
    Eigen::Quaternion<S> sum(q0.coeffs() + sign * q1.coeffs());
    sum.normalize();
    INFO("pair " << i << ", q0 . q1 = " << q0.dot(q1));
    // Both sides a few roundings of unit-size quantities (sin/cos of the half angle, products).
    CHECK(max_abs_diff(s.value.at(S(11.5)).value.dcm_BN, sum.toRotationMatrix()) <= 16 * eps<S>);
    // At the samples themselves, the sample's own attitude.
    CHECK(max_abs_diff(s.value.at(S(10)).value.dcm_BN, q0.toRotationMatrix()) <= 4 * eps<S>);
    CHECK(max_abs_diff(s.value.at(S(13)).value.dcm_BN, q1.toRotationMatrix()) <= 16 * eps<S>);
  }
}

TEMPLATE_TEST_CASE("the body rate and dB_B/dt against central differences", "[attitude]", float,
                   double) {
  using S = TestType;
  using M = dipole::Matrix3<S>;
  using V = dipole::Vector3<S>;
  dipole::quaternion_sample<S> knots[6];
  for (int i = 0; i < 6; ++i)
    knots[i] = sample(S(3 * i) + S(0.25) * S(i * i), test_quaternion<S>(i));
  const auto made = dipole::make_attitude_series<S>(knots, 6);
  REQUIRE(made.ok());
  const dipole::attitude_series<S>& series = made.value;
  // A field that changes in N: B_N(t) = 3e-5 (cos 0.3t, sin 0.2t, 0.5 cos 0.1t) T.
  const auto B_N = [](S t) {
    return V(S(3e-5) * std::cos(S(0.3) * t), S(3e-5) * std::sin(S(0.2) * t),
             S(1.5e-5) * std::cos(S(0.1) * t));
  };
  const auto dB_N = [](S t) {
    return V(S(-0.9e-5) * std::sin(S(0.3) * t), S(0.6e-5) * std::cos(S(0.2) * t),
             S(-0.15e-5) * std::sin(S(0.1) * t));
  };
  for (int i = 0; i < 5; ++i) {
    for (const S frac : {S(0.2), S(0.5), S(0.8)}) {
      const S t = knots[i].t_s + frac * (knots[i + 1].t_s - knots[i].t_s);
      const auto a = series.at(t);
      REQUIRE(a.ok());
      const S w = a.value.omega_BN_B.norm();
      // Step h = cbrt(eps) / max(w, 1): balances the central difference's truncation, at most
      // |C'''| h^2 / 6 = w^3 h^2 / 6 per entry, against its rounding, 4 eps / h per entry (two
      // entries of error <= 4 eps each over 2h).
      const S h = std::cbrt(eps<S>) / std::max(w, S(1));
      const M Cp = series.at(t + h).value.dcm_BN, Cm = series.at(t - h).value.dcm_BN;
      const M W = -((Cp - Cm) / (2 * h)) * a.value.dcm_BN.transpose();  // = [omega x]
      const V omega_fd((W(2, 1) - W(1, 2)) / 2, (W(0, 2) - W(2, 0)) / 2, (W(1, 0) - W(0, 1)) / 2);
      // Entry bound times 3 for the product with C^T (rows of unit norm).
      const S tol = 3 * (w * w * w * h * h / 6 + 4 * eps<S> / h);
      INFO("segment " << i << " t = " << t << " |omega| = " << w);
      CHECK(max_abs_diff(omega_fd, a.value.omega_BN_B) <= tol);
      // Constant within a segment.
      CHECK(max_abs_diff(series.at(t + h).value.omega_BN_B, a.value.omega_BN_B) <=
            8 * eps<S> * std::max(w, S(1)));

      // dB_B/dt from field_rate_B against the central difference of B_B(t) = C_BN(t) B_N(t).
      const V fd = (dipole::field_B(series.at(t + h).value, B_N(t + h)) -
                    dipole::field_B(series.at(t - h).value, B_N(t - h))) /
                   (2 * h);
      const V rate = dipole::field_rate_B(a.value, B_N(t), dB_N(t));
      // Truncation (w + 0.3)^3 |B| h^2 / 6 (the fastest of the turn and the field), rounding
      // 4 eps |B| / h per component; |B| <= 4.5e-5 T.
      const S Bmax = S(4.5e-5), wf = w + S(0.3);
      CHECK(max_abs_diff(fd, rate) <= 3 * Bmax * (wf * wf * wf * h * h / 6 + 4 * eps<S> / h));
    }
  }
}

TEMPLATE_TEST_CASE("the fixed attitudes through one interface", "[attitude]", float, double) {
  using S = TestType;
  const dipole::orbit_params<S> p = dipole::report_case<S>();
  const dipole::state_N<S> s = dipole::circular_state_N(p, S(1234));

  const auto orbit = dipole::attitude_source<S>::orbit_aligned();
  const dipole::attitude_result<S> o = orbit.at(S(1234), s.r_N, s.v_N);
  REQUIRE(o.ok());
  CHECK(o.value.dcm_BN == dipole::dcm_ON(s.r_N, s.v_N));
  // On the circular orbit omega_ON_O = (0, -w0, 0) (frames.hpp): 4 eps relative covers
  // |r x v| / r^2 against sqrt(mu / r0^3).
  CHECK(std::abs(o.value.omega_BN_B[1] + p.mean_motion_rad_s()) <=
        4 * eps<S> * p.mean_motion_rad_s());
  CHECK(o.value.omega_BN_B[0] == 0);
  CHECK(o.value.omega_BN_B[2] == 0);
  const auto bad = orbit.at(S(0), dipole::Vector3<S>::Zero(), s.v_N);
  CHECK(bad.error.problem == dipole::attitude_problem::orbit_frame_undefined);
  CHECK(std::isnan(bad.value.dcm_BN(0, 0)));

  const S h = std::sqrt(S(0.5));
  const auto inertial = dipole::make_inertial_attitude<S>(h, S(0), h, S(0));
  REQUIRE(inertial.ok());
  const auto i1 = inertial.value.at(S(0), s.r_N, s.v_N),
             i2 = inertial.value.at(S(5e3), s.v_N, s.r_N);
  CHECK(i1.value.dcm_BN == i2.value.dcm_BN);  // fixed: independent of t and of the state
  CHECK(i1.value.omega_BN_B == dipole::Vector3<S>::Zero());
  CHECK(max_abs_diff(i1.value.dcm_BN, active_rotation<S>(1, S(1.57079632679489661923L))) <=
        2 * eps<S>);  // the 90-degree case above
  // A slightly non-unit quaternion (within 1e-6) is accepted and normalised.
  const auto near = dipole::make_inertial_attitude<S>(S(0.7071068), S(0), S(0), S(0.7071068));
  REQUIRE(near.ok());
  const dipole::Matrix3<S> C = near.value.at(S(0), s.r_N, s.v_N).value.dcm_BN;
  // Orthogonal to rounding after normalisation: 8 eps per entry of C C^T - I.
  CHECK(max_abs_diff(dipole::Matrix3<S>(C * C.transpose()), dipole::Matrix3<S>::Identity()) <=
        8 * eps<S>);

  dipole::quaternion_sample<S> knots[] = {{S(0), S(1), S(0), S(0), S(0)},
                                          {S(10), h, h, S(0), S(0)}};
  const auto series = dipole::make_attitude_series<S>(knots, 2);
  REQUIRE(series.ok());
  const auto from_series = dipole::attitude_source<S>::from_series(series.value);
  CHECK(from_series.at(S(5), s.r_N, s.v_N).value.dcm_BN == series.value.at(S(5)).value.dcm_BN);
}

TEMPLATE_TEST_CASE("attitude errors are values naming the sample", "[attitude]", float, double) {
  using S = TestType;
  using dipole::attitude_problem;
  const S h = std::sqrt(S(0.5));
  dipole::quaternion_sample<S> k[] = {
      {S(0), S(1), S(0), S(0), S(0)}, {S(1), h, h, S(0), S(0)}, {S(2), S(1), S(0), S(0), S(0)}};
  const auto good = dipole::make_attitude_series<S>(k, 3);
  REQUIRE(good.ok());
  // Outside the span is an error, never an extrapolation; the ends themselves are inside.
  CHECK(good.value.at(S(-1e-3)).error.problem == attitude_problem::time_outside_series);
  CHECK(good.value.at(S(2.001)).error.problem == attitude_problem::time_outside_series);
  CHECK(good.value.at(std::numeric_limits<S>::quiet_NaN()).error.problem ==
        attitude_problem::time_outside_series);
  CHECK(std::isnan(good.value.at(S(3)).value.omega_BN_B[0]));
  CHECK(good.value.at(S(0)).ok());
  CHECK(good.value.at(S(2)).ok());

  CHECK(dipole::make_attitude_series<S>(k, 1).error.problem == attitude_problem::too_few_samples);
  CHECK(dipole::attitude_series<S>().at(S(0)).error.problem == attitude_problem::too_few_samples);
  k[2].t_s = S(1);
  auto e = dipole::make_attitude_series<S>(k, 3).error;
  CHECK((e.problem == attitude_problem::times_not_increasing && e.index == 2));
  k[2].t_s = std::numeric_limits<S>::infinity();
  e = dipole::make_attitude_series<S>(k, 3).error;
  CHECK((e.problem == attitude_problem::time_not_finite && e.index == 2));
  k[2].t_s = S(2);
  k[1].qx = S(0.71);  // |q| = 1.0021
  e = dipole::make_attitude_series<S>(k, 3).error;
  CHECK((e.problem == attitude_problem::quaternion_not_unit && e.index == 1));
  k[1].qx = std::numeric_limits<S>::quiet_NaN();
  e = dipole::make_attitude_series<S>(k, 3).error;
  CHECK((e.problem == attitude_problem::quaternion_not_finite && e.index == 1));
  CHECK(dipole::make_inertial_attitude<S>(S(0), S(0), S(0), S(0)).error.problem ==
        attitude_problem::quaternion_not_unit);
  CHECK(std::string(dipole::to_string(attitude_problem::quaternion_not_unit)).find("norm 1") !=
        std::string::npos);
}

TEST_CASE("attitude errors carry the offending value", "[attitude]") {
  using dipole::attitude_problem;
  dipole::quaternion_sample<double> k[3] = {
      {0.0, 1, 0, 0, 0}, {1.0, 1, 0, 0, 0}, {0.5, 1, 0, 0, 0}};
  auto e = dipole::make_attitude_series<double>(k, 3).error;
  CHECK((e.problem == attitude_problem::times_not_increasing && e.index == 2 && e.value == 0.5));
  k[2].t_s = 2.0;
  k[1].qw = 1.5;  // |q| = 1.5
  e = dipole::make_attitude_series<double>(k, 3).error;
  CHECK((e.problem == attitude_problem::quaternion_not_unit && e.index == 1 && e.value == 1.5));
  CHECK(std::string(dipole::message(e).text) ==
        "quaternion must have norm 1 (within 1e-6): sample 1, value 1.5");
  k[1].qw = 1.0;
  k[1].qz = -std::numeric_limits<double>::infinity();
  e = dipole::make_attitude_series<double>(k, 3).error;
  CHECK((e.problem == attitude_problem::quaternion_not_finite &&
         e.value == -std::numeric_limits<double>::infinity()));
  CHECK(dipole::make_attitude_series<double>(k, 1).error.value == 1.0);
  k[1].qz = 0.0;
  const auto series = dipole::make_attitude_series<double>(k, 3);
  REQUIRE(series.ok());
  CHECK(series.value.at(2.25).error.value == 2.25);
  CHECK(dipole::make_inertial_attitude<double>(0.0, 0.0, 0.0, 0.5).error.value == 0.5);
  const dipole::Vector3<double> r(7e6, 0, 0);
  CHECK(dipole::orbit_aligned_attitude(r, dipole::Vector3<double>(1e3, 0, 0)).error.value == 7e6);
}

TEST_CASE("Basilisk's beta_BN and Markley's scalar-last q_BN: pass the conjugate", "[attitude]") {
  // Hand-worked: B is N turned by +90 deg about n3, so b1 = n2, b2 = -n1, b3 = n3; the rows of
  // [BN] are the body axes in N components. Basilisk's Euler parameters of that rotation (Schaub
  // & Junkins: beta0 = cos(Phi/2), beta_i = e_i sin(Phi/2)) are (cos 45, 0, 0, sin 45).
  const double h = std::sqrt(0.5);
  dipole::Matrix3<double> BN_by_hand;
  BN_by_hand << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  // One rounding of 0.5 in each product: a few eps.
  CHECK(max_abs_diff(dipole::dcm_BN_of_quaternion(h, -0.0, -0.0, -h), BN_by_hand) <=
        4 * eps<double>);
  // Passed unconjugated, it is the opposite turn.
  CHECK(max_abs_diff(dipole::dcm_BN_of_quaternion(h, 0.0, 0.0, h), BN_by_hand.transpose()) <=
        4 * eps<double>);

  // A general case against the written-out formulas. beta = (0.8, 0.36, -0.48, 0), unit.
  const double b0 = 0.8, b1 = 0.36, b2 = -0.48, b3 = 0.0;
  // Schaub & Junkins's [BN] = C(beta), row by row.
  dipole::Matrix3<double> C;
  C << b0 * b0 + b1 * b1 - b2 * b2 - b3 * b3, 2 * (b1 * b2 + b0 * b3), 2 * (b1 * b3 - b0 * b2),
      2 * (b1 * b2 - b0 * b3), b0 * b0 - b1 * b1 + b2 * b2 - b3 * b3, 2 * (b2 * b3 + b0 * b1),
      2 * (b1 * b3 + b0 * b2), 2 * (b2 * b3 - b0 * b1), b0 * b0 - b1 * b1 - b2 * b2 + b3 * b3;
  // Markley & Crassidis's A(q) = (q4^2 - |q|^2) I + 2 q q^T - 2 q4 [q x], q = (q1, q2, q3), q4.
  const dipole::Vector3<double> q(b1, b2, b3);
  const double q4 = b0;
  dipole::Matrix3<double> qx;
  qx << 0, -q[2], q[1], q[2], 0, -q[0], -q[1], q[0], 0;
  const dipole::Matrix3<double> A =
      (q4 * q4 - q.squaredNorm()) * dipole::Matrix3<double>::Identity() + 2 * q * q.transpose() -
      2 * q4 * qx;
  // Entries are sums of a few products of numbers <= 1: a few eps.
  CHECK(max_abs_diff(A, C) <= 4 * eps<double>);
  CHECK(max_abs_diff(dipole::dcm_BN_of_quaternion(b0, -b1, -b2, -b3), C) <= 4 * eps<double>);
  CHECK(max_abs_diff(dipole::dcm_BN_of_quaternion(b0, b1, b2, b3), C) > 0.5);
  // From Basilisk's MRP sigma_BN = beta_1:3 / (1 + beta0): (1 - s, -2 sigma) / (1 + s).
  const dipole::Vector3<double> sigma = q / (1 + b0);
  const double s = sigma.squaredNorm();
  const dipole::Vector3<double> v = -2 * sigma / (1 + s);
  CHECK(max_abs_diff(dipole::dcm_BN_of_quaternion((1 - s) / (1 + s), v[0], v[1], v[2]), C) <=
        8 * eps<double>);
}
