// Frame rotations (frames.hpp): dcm_EN, dcm_NE, dcm_ON are rotations (orthonormal, det +1) and
// map the vectors that define them where they must; the circular-orbit state has the geometry
// of the closed form; and the closed form equals the vector dipole rotated by dcm_ON
// (docs/style.md, point 9) for any Omega, u0, theta0, phi_p.
#include <cmath>
#include <limits>
#include <random>

#include "dipole/dipole.hpp"
// After the dipole headers (scalar.hpp forward-declares AutoDiffScalar).
#include <unsupported/Eigen/AutoDiff>

#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/random_orbit.hpp"
#include "support/tolerance.hpp"
#include "support/vector_reference.hpp"

using namespace dipole;

namespace {
using LD = long double;
using M3L = Matrix3<LD>;

using dipole::test::numbers::pi;

// max |R R^T - I| and |det R - 1|, evaluated in long double so that the check's own rounding
// (2^-64 relative) does not count against the matrix's.
template <class S>
LD orthonormality_error(const Matrix3<S>& R) {
  const M3L Rl = R.template cast<LD>();
  return (Rl * Rl.transpose() - M3L::Identity()).cwiseAbs().maxCoeff();
}
template <class S>
LD det_error(const Matrix3<S>& R) {
  const M3L Rl = R.template cast<LD>();
  // det = x . (y x z) for the rows x, y, z.
  const LD det =
      Rl.row(0).dot(Vector3<LD>(Rl.row(1).transpose()).cross(Vector3<LD>(Rl.row(2).transpose())));
  return std::abs(det - 1);
}

using dipole::test::rng_t;
}  // namespace

TEMPLATE_TEST_CASE("dcm_EN and dcm_NE are rotations about Z by the Earth angle", "[frames]", float,
                   double) {
  using S = TestType;
  rng_t rng(0xE1ULL);
  // cos and sin are each within 1 ulp (<= eps relative) in glibc, so c^2 + s^2 is within
  // 2 eps of 1; the off-diagonal products cancel exactly in long double. Hence 2 eps.
  const LD tol = LD(2) * LD(test::eps<S>);
  for (int k = 0; k < 20000; ++k) {
    const S theta = S(rng.uni(-1e3, 1e3));
    const Matrix3<S> EN = dcm_EN(theta), NE = dcm_NE(theta);
    REQUIRE(orthonormality_error(EN) <= tol);
    REQUIRE(det_error(EN) <= tol);
    REQUIRE(orthonormality_error(NE) <= tol);
    REQUIRE(det_error(NE) <= tol);
    // Built from the same cos and sin: the transpose exactly.
    REQUIRE(NE == EN.transpose());
    // The inertial direction at angle theta in the equator is the Earth-fixed x axis; the spin
    // axis is fixed. Row 0 gives c^2 + s^2 (2 eps, as above, plus 1.5 eps for the two squares
    // and the sum, done in S); row 1 gives -s c + c s = 0 exactly: 4 eps.
    const Vector3<S> dir_N(std::cos(theta), std::sin(theta), S(0));
    CHECK((EN * dir_N - Vector3<S>::UnitX()).norm() <= S(4) * test::eps<S>);
    CHECK(EN * Vector3<S>::UnitZ() == Vector3<S>::UnitZ());
  }
  CHECK(dcm_EN(S(0)) == Matrix3<S>::Identity());
  // Turning by a then b is turning by a + b: each matrix within 2 eps per element of the exact
  // rotation, so the product within 2 (2 + 2) eps plus the sum a + b's rounding (<= 4 eps for
  // |a + b| < 8 rad); 16 eps.
  for (int k = 0; k < 2000; ++k) {
    const S a = S(rng.uni(-4, 4)), b = S(rng.uni(-4, 4));
    const Matrix3<S> diff = dcm_EN(a) * dcm_EN(b) - dcm_EN(S(a + b));
    CHECK(diff.cwiseAbs().maxCoeff() <= S(16) * test::eps<S>);
  }
}

TEMPLATE_TEST_CASE("dcm_ON is a rotation for any orbit, with x along v's transverse part",
                   "[frames]", float, double) {
  using S = TestType;
  rng_t rng(0x0E1ULL);
  LD worst_orth = 0, worst_det = 0;
  for (int k = 0; k < 20000; ++k) {
    // Elliptical or hyperbolic states alike: any r, any v whose flight-path angle gamma (between
    // v and the local horizontal) is within 80 deg, so |v| / |v_transverse| = 1/cos(gamma) <= 5.8.
    const Eigen::Vector3d r_hat = rng.unit();
    Eigen::Vector3d h_dir = rng.unit().cross(r_hat).normalized();
    // Made orthogonal to r_hat to rounding: a cross product with a random vector nearly along
    // r_hat leaves h_dir . r_hat at u / sin(angle), an error of the input, not of dcm_ON.
    h_dir = (h_dir - h_dir.dot(r_hat) * r_hat).normalized();
    const Eigen::Vector3d t_hat = h_dir.cross(r_hat);  // transverse direction
    const double gamma = rng.uni(-80, 80) * pi / 180;
    const double r = rng.uni(6.4e6, 4e8), v = rng.uni(100, 2e4);
    const Eigen::Vector3d r_d = r * r_hat;
    const Eigen::Vector3d v_d = v * (std::cos(gamma) * t_hat + std::sin(gamma) * r_hat);
    const Vector3<S> r_N = r_d.cast<S>(), v_N = v_d.cast<S>();
    const Matrix3<S> R = dcm_ON(r_N, v_N);
    const LD cond = LD(1) / LD(std::cos(gamma));
    // z = -r_hat and y are unit to 2 eps (unit_vector's bound, doubled as a squared norm);
    // y . z is the rounding of the cross product z x v_hat (~sqrt(3) u) over its length
    // cos(gamma), i.e. <= cond eps; x = y x z adds ~3 u to its norm and dots: (4 + cond) eps.
    const LD tol = (LD(4) + cond) * LD(test::eps<S>);
    worst_orth = std::max(worst_orth, orthonormality_error(R) / LD(test::eps<S>) / (4 + cond));
    worst_det = std::max(worst_det, det_error(R) / LD(test::eps<S>) / (4 + cond));
    REQUIRE(orthonormality_error(R) <= tol);
    REQUIRE(det_error(R) <= tol);
    // The definitions, checked against the double-precision inputs: z = -r_hat, x = t_hat,
    // y = z x x = -h_hat. Each axis is within a few eps of S plus S's rounding of the inputs
    // (u per component); the t_hat direction inherits cond (as above): (4 + 2 cond) eps.
    const LD axis_tol = (LD(4) + 2 * cond) * LD(test::eps<S>);
    CHECK(LD((R.row(2).transpose().template cast<double>() + r_hat).norm()) <= axis_tol);
    CHECK(LD((R.row(0).transpose().template cast<double>() - t_hat).norm()) <= axis_tol);
    CHECK(LD((R.row(1).transpose().template cast<double>() + h_dir).norm()) <= axis_tol);
    // In O the velocity has no y part and a positive x part.
    const Vector3<S> v_O = R * v_N;
    CHECK(v_O[0] > S(0));
    CHECK(std::abs(v_O[1]) <= S(axis_tol) * S(v));
  }
  INFO("worst orthonormality / (4 + cond) eps = " << double(worst_orth)
                                                  << ", det: " << double(worst_det));
  CHECK(worst_orth <= 1);
}

TEMPLATE_TEST_CASE("dcm_ON of a degenerate or non-finite state is all NaN", "[frames]", float,
                   double) {
  using S = TestType;
  using V = Vector3<S>;
  const S inf = std::numeric_limits<S>::infinity(), nan = std::numeric_limits<S>::quiet_NaN();
  const V r(S(7e6), S(-1e6), S(2e5)), v(S(1e3), S(7e3), S(-5e2));
  const auto all_nan = [](const Matrix3<S>& M) { return M.array().isNaN().all(); };
  CHECK(all_nan(dcm_ON(V(V::Zero()), v)));  // r = 0: no nadir
  CHECK(all_nan(dcm_ON(r, V(V::Zero()))));  // v = 0: no velocity direction
  CHECK(all_nan(dcm_ON(r, V(S(-3) * r))));  // v parallel to r: no transverse part
  CHECK(all_nan(dcm_ON(V(inf, S(0), S(0)), v)));
  CHECK(all_nan(dcm_ON(r, V(S(0), nan, S(0)))));
  CHECK(omega_ON_O(V(V::Zero()), v).array().isNaN().all());
  CHECK(omega_ON_O(r, V(S(0), S(0), inf)).array().isNaN().all());
  // Scale does not matter: tiny and huge states give a finite rotation (no squares formed).
  const S tiny = std::numeric_limits<S>::min(), huge = std::numeric_limits<S>::max() / S(4);
  const Matrix3<S> R1 = dcm_ON(V(r.normalized() * tiny), V(v.normalized() * huge));
  CHECK(R1.allFinite());
  CHECK(orthonormality_error(R1) <= LD(8) * LD(test::eps<S>));
}

TEMPLATE_TEST_CASE("the circular state has the closed form's geometry", "[frames]", float, double) {
  using S = TestType;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<S, 1, 1>>;
  rng_t rng(0xC12CULL);
  for (int k = 0; k < 5000; ++k) {
    orbit_params<S> p = report_case<S>();
    p.inclination_rad = S(rng.uni(0, pi));
    p.radius_m = S(rng.uni(6.4e6, 5e7));
    p.raan_rad = S(rng.uni(-pi, pi));
    p.arg_lat0_rad = S(rng.uni(-pi, pi));
    const S t = S(rng.uni(-2e4, 2e4));
    const state_N<S> s = circular_state_N(p, t);
    const S r0 = p.radius_m, v0 = p.radius_m * p.mean_motion_rad_s();
    // |r| = r0, |v| = r0 w0, r . v = 0: unit vectors of two orthonormal rows of cos/sin
    // products, ~4 roundings each: 4 eps relative.
    const S tol = S(4) * test::eps<S>;
    CHECK(std::abs(s.r_N.norm() - r0) <= tol * r0);
    CHECK(std::abs(s.v_N.norm() - v0) <= tol * v0);
    CHECK(std::abs(s.r_N.dot(s.v_N)) <= tol * r0 * v0);
    // The orbit normal h_hat = (sin Omega sin i, -cos Omega sin i, cos i) (the node vector
    // z x h points at right ascension Omega).
    const S sO = std::sin(p.raan_rad), cO = std::cos(p.raan_rad);
    const S si = std::sin(p.inclination_rad), ci = std::cos(p.inclination_rad);
    const Vector3<S> h_hat(sO * si, -cO * si, ci);
    CHECK((s.r_N.cross(s.v_N) / (r0 * v0) - h_hat).norm() <= S(8) * test::eps<S>);
    // The same position as the test suite's independent reference geometry (Euler angles by
    // Eigen::AngleAxis): the same u rounding, different operation order: 8 eps of r0.
    const S u = p.arg_lat0_rad + p.mean_motion_rad_s() * t;
    const Matrix3<S> R = (Eigen::AngleAxis<S>(p.raan_rad, Vector3<S>::UnitZ()) *
                          Eigen::AngleAxis<S>(p.inclination_rad, Vector3<S>::UnitX()))
                             .toRotationMatrix();
    CHECK((s.r_N - r0 * R * Vector3<S>(std::cos(u), std::sin(u), S(0))).norm() <=
          S(8) * test::eps<S> * r0);
    // v_N is dr_N/dt: differentiate the position by AutoDiff. The derivative carries the same
    // rounding as the value, scaled by w0: 8 eps of r0 w0.
    const state_N<AD> sa = circular_state_N(p.template cast<AD>(), AD(t, 1, 0));
    const Vector3<S> dr(sa.r_N[0].derivatives()[0], sa.r_N[1].derivatives()[0],
                        sa.r_N[2].derivatives()[0]);
    CHECK((dr - s.v_N).norm() <= S(8) * test::eps<S> * v0);
  }
  // At u = 0 the satellite is at the ascending node: r_hat = (cos Omega, sin Omega, 0), v_z > 0.
  orbit_params<S> p = report_case<S>();
  p.raan_rad = S(0.7);
  const state_N<S> s0 = circular_state_N(p, S(0));
  CHECK(s0.r_N[2] == S(0));
  CHECK(s0.v_N[2] > S(0));
  CHECK((s0.r_N / p.radius_m - Vector3<S>(std::cos(S(0.7)), std::sin(S(0.7)), S(0))).norm() <=
        S(2) * test::eps<S>);
}

TEMPLATE_TEST_CASE("omega_ON_O is the rotation rate of dcm_ON for Keplerian states", "[frames]",
                   float, double) {
  using S = TestType;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<S, 1, 1>>;
  rng_t rng(0x0AE6AULL);
  const double mu = 3.986004418e14;
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    // A Keplerian state (elliptical: speed below escape), flight-path angle within 60 deg.
    const Eigen::Vector3d r_hat = rng.unit();
    Eigen::Vector3d h_dir = rng.unit().cross(r_hat).normalized();
    h_dir = (h_dir - h_dir.dot(r_hat) * r_hat).normalized();  // as in the test above
    const Eigen::Vector3d t_hat = h_dir.cross(r_hat);
    const double r = rng.uni(6.6e6, 4e7), gamma = rng.uni(-60, 60) * pi / 180;
    const double v = rng.uni(0.3, 1.35) * std::sqrt(mu / r);
    const Eigen::Vector3d r_d = r * r_hat;
    const Eigen::Vector3d v_d = v * (std::cos(gamma) * t_hat + std::sin(gamma) * r_hat);
    const Eigen::Vector3d a_d = -mu / (r * r) * r_hat;  // two-body acceleration, in plane
    // r(t) = r + v t + a t^2 / 2, v(t) = v + a t: exact first derivatives at t = 0.
    const AD t(S(0), 1, 0);
    Vector3<AD> r_t, v_t;
    for (int i = 0; i < 3; ++i) {
      r_t[i] = AD(S(r_d[i])) + AD(S(v_d[i])) * t;
      v_t[i] = AD(S(v_d[i])) + AD(S(a_d[i])) * t;
    }
    const Matrix3<AD> C = dcm_ON(r_t, v_t);
    Matrix3<S> C0, dC;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        C0(i, j) = C(i, j).value();
        dC(i, j) = C(i, j).derivatives()[0];
      }
    const Vector3<S> w = omega_ON_O(Vector3<S>(r_d.cast<S>()), Vector3<S>(v_d.cast<S>()));
    Matrix3<S> wx;
    wx << S(0), -w[2], w[1], w[2], S(0), -w[0], -w[1], w[0], S(0);
    // d(dcm_ON)/dt = -[w x] dcm_ON. The AD derivative of the normalisations carries a few eps
    // of each rate that flows through them: the frame's own |w|, and the rate of v_hat and of
    // |z x v_hat| = cos(gamma), up to |a| / (|v| cos gamma), which cancels only in exact
    // arithmetic. (4 + cond) eps of their sum, as for the value (cond = 1 / cos gamma <= 2
    // here): 6, rounded up to 8 eps. Measured 2.2 eps.
    const double rates = double(w.norm()) + a_d.norm() / (v * std::cos(gamma));
    const double err = double((dC + wx * C0).cwiseAbs().maxCoeff());
    worst = std::max(worst, err / (double(test::eps<S>) * rates));
    CHECK(err <= 8 * double(test::eps<S>) * rates);
    // The rate is that of the true anomaly, h / r^2. Both sides form |r x v|: each cross
    // component rounds by ~u r v, relative to |r x v| = r v cos(gamma) that is ~2 u cond, and
    // r_hat's direction error (~u) adds u cond; the norms, squares and divisions ~4 u in all.
    // Both sides: (2 + 3 cond) eps. Measured 4.0 eps (GCC), 4.7 (clang), at cond 1.43 (bound 6.3).
    const double rate = r_d.cross(v_d).norm() / (r * r);
    const double cond = 1 / std::cos(gamma);
    CHECK(std::abs(double(w[1]) + rate) <= (2 + 3 * cond) * double(test::eps<S>) * rate);
  }
  INFO("worst |d(dcm_ON)/dt + [w x] dcm_ON| / (eps rates) = " << worst);
  CHECK(worst <= 8);  // the per-point bound above, reported with the measured worst
}

TEMPLATE_TEST_CASE("the closed form equals dcm_ON * field_N for any Omega, u0, theta0, phi_p",
                   "[frames][vector]", float, double) {
  using S = TestType;
  rng_t rng(0xC105EDULL);
  const bool report_phase = GENERATE(true, false);
  S worst = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const orbit_params<S> p = dipole::test::random_params<S>(rng, !report_phase);
    REQUIRE(validate(p).ok());
    const S t = S(rng.uni(-2e4, 2e4));
    const orbit_field_model<S> model(p);
    const Vector3<S> H = model.field_O(t);
    // The general path: state, frame, Earth angle, vector dipole.
    const state_N<S> s = circular_state_N(p, t);
    const vector_dipole<S> dip = vector_dipole<S>::from_params(p);
    const Vector3<S> B_N = dip.field_N(s.r_N, earth_rotation_angle_rad(p, t));
    const Vector3<S> H_vec = dcm_ON(s.r_N, s.v_N) * B_N;
    worst = std::max(worst, (H - H_vec).norm() / model.field_scale_T());
    // And the suite's independent reference computation agrees with the library's frames.
    const Vector3<S> H_ref = test::vector_reference_field_O(p, t);
    CHECK((H_vec - H_ref).norm() <= test::vector_vs_closed_form_over_K<S> * model.field_scale_T());
  }
  INFO("worst |H_closed - dcm_ON B_N| / K = " << worst << " = " << worst / test::eps<S> << " eps");
  // Contract 1e-13 K: 64 eps = 1.4e-14 K in double (tolerance.hpp justifies it for the same
  // comparison: both paths see the same rounded u = u0 + w0 t; the phases theta0 + we t and
  // delta differ in rounding by <= 8 eps each at |phase| <= 12 rad, plus ~20 roundings of the
  // dot-product chain). Float: the same multiple of its epsilon.
  CHECK(worst <= test::vector_vs_closed_form_over_K<S>);
  if (std::is_same_v<S, double>) CHECK(worst <= S(1e-13));
}
