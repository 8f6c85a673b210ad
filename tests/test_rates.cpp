// Rates: orbit_field_model::rate_O (dH/dt in the rotating orbit frame) and
// vector_dipole::gradient_E (dB/dr), each against central finite differences, against
// Eigen::AutoDiffScalar, and against each other through the product rule
//     dH_O/dt = dcm_ON dB_N/dt - omega_ON_O x H_O,   dB_N/dt = G_N (v_N - we z x r_N) + we z x B_N.
// The gradient is asserted symmetric (curl B = 0) and trace-free (div B = 0).
#include <cmath>
#include <random>

#include "dipole/dipole.hpp"
// After the dipole headers (scalar.hpp forward-declares AutoDiffScalar).
#include <unsupported/Eigen/AutoDiff>

#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/random_orbit.hpp"
#include "support/tolerance.hpp"
#include "support/tolerance_vector.hpp"

using namespace dipole;

namespace {
using dipole::test::numbers::pi;

using dipole::test::rng_t;

using dipole::test::random_params;

// The power of two nearest x (> 0): steps that are powers of two keep t +- h and r +- h exact
// when t and r are multiples of h.
template <class S>
S power_of_two_near(S x) {
  return std::ldexp(S(1), int(std::lround(std::log2(x))));
}

// The field's rate scale: each component of dH/dt is at most 2 K (w0 + |we|) (orbit_field.hpp).
template <class S>
S rate_scale(const orbit_field_model<S>& m) {
  return m.field_scale_T() * (m.mean_motion_rad_s() + std::abs(m.earth_rate_rad_s()));
}

// The inertial field's rate along the circular orbit from the gradient (product rule):
// dB_N/dt = G_N (v_N - we z x r_N) + we z x B_N, then into the rotating frame.
template <class S>
Vector3<S> rate_O_by_product_rule(const orbit_params<S>& p, S t) {
  const state_N<S> s = circular_state_N(p, t);
  const S theta = earth_rotation_angle_rad(p, t);
  const vector_dipole<S> d = vector_dipole<S>::from_params(p);
  const Vector3<S> z = Vector3<S>::UnitZ();
  const Vector3<S> B_N = d.field_N(s.r_N, theta);
  const Vector3<S> v_rel = s.v_N - p.earth_rate_rad_s * z.cross(s.r_N);  // velocity over Earth
  const Vector3<S> dB_N = d.gradient_N(s.r_N, theta) * v_rel + p.earth_rate_rad_s * z.cross(B_N);
  const Matrix3<S> C = dcm_ON(s.r_N, s.v_N);
  const Vector3<S> H = C * B_N;
  return C * dB_N - omega_ON_O(s.r_N, s.v_N).cross(H);
}
}  // namespace

TEMPLATE_TEST_CASE("field_and_rate_O's H equals field_O bit for bit, and the rate at t = 0 by hand",
                   "[rates]", float, double) {
  using S = TestType;
  rng_t rng(0xB17ULL);
  for (int k = 0; k < 2000; ++k) {
    const orbit_params<S> p = random_params<S>(rng);
    const orbit_field_model<S> m(p);
    const S t = S(rng.uni(-2e4, 2e4));
    Vector3<S> H, dH;
    m.field_and_rate_O(t, H, dH);
    // Same operations in the same order as field_O, a separate code path (the orbit_field.hpp
    // contract). (rate_O is field_and_rate_O's dH, so comparing those would assert nothing: the
    // rate is checked against finite differences, AutoDiff and the product rule below.)
    REQUIRE(H == m.field_O(t));
  }
  // The report's case at t = 0: dH2/dt = K we sin(eps) sin(i) sin(e) = 0 (e = 0), and
  // dH3/dt = 2K [w0 A + we sin(eps)] with A = sin(i - eps) (docs/errata.md, C1): checked to 8 eps.
  const orbit_params<S> p = report_case<S>();
  const orbit_field_model<S> m(p);
  const Vector3<S> dH0 = m.rate_O(S(0));
  const S K = m.field_scale_T(), w0 = m.mean_motion_rad_s(), we = m.earth_rate_rad_s();
  const S se = std::sin(p.tilt_rad);
  CHECK(dH0[1] == S(0));
  CHECK(std::abs(dH0[2] - S(2) * K * (w0 * std::sin(p.inclination_rad - p.tilt_rad) + we * se)) <=
        S(8) * test::eps<S> * rate_scale(m));
}

TEMPLATE_TEST_CASE("rate_O equals the central finite difference of field_O", "[rates][fd]", float,
                   double) {
  using S = TestType;
  rng_t rng(0xFD0ULL);
  S worst = 0, widest = 0;
  for (int k = 0; k < 5000; ++k) {
    const orbit_params<S> p = random_params<S>(rng);
    const orbit_field_model<S> m(p);
    const S K = m.field_scale_T();
    const S W = m.mean_motion_rad_s() + std::abs(m.earth_rate_rad_s());  // fastest frequency
    // Step and tolerance. Central difference error per component:
    //   truncation h^2 |H'''| / 6, with |H'''| <= 4 K W^3 (H3 is 2K times a sum of sinusoids
    //   of frequencies w0 and w0 +- we whose amplitudes sum to <= 2, differentiated thrice);
    //   rounding 2 dH / (2h), dH = field_bound_over_K(W, t) K the closed form's error bound
    //   (tolerance.hpp), which includes the rounding of the phase w0 t.
    // h = eps^(1/3) / W balances the two (both ~eps^(2/3) K W); rounded to a power of two and
    // t to a multiple of h, so that t +- h are exact.
    const S h = power_of_two_near(std::cbrt(test::eps<S>) / W);
    const S t = std::round(S(rng.uni(-2e4, 2e4)) / h) * h;
    const Vector3<S> fd = (m.field_O(S(t + h)) - m.field_O(S(t - h))) / (S(2) * h);
    const Vector3<S> dH = m.rate_O(t);
    const S trunc = S(4) * K * W * W * W * h * h / S(6);
    const S round = test::field_bound_over_K<S>(W, std::abs(t) + h) * K / h;
    const S err = (fd - dH).cwiseAbs().maxCoeff();
    worst = std::max(worst, err / (trunc + round));
    widest = std::max(widest, (trunc + round) / (K * W));
    CHECK(err <= trunc + round);
  }
  INFO("worst error / (truncation + rounding bound) = " << worst);
  INFO("widest bound / (K W) = " << widest);
  // The bound is not vacuous: a wrong term in dH/dt is of order K W, while the bound is
  // ~eps^(2/3) (46 + 9 W t) K W: at most 2e-8 K W in double, 1.5e-2 K W in float (1.2e-2 at
  // the largest t of these draws).
  CHECK(widest <= (sizeof(S) == sizeof(double) ? S(2e-8) : S(1.5e-2)));
}

TEST_CASE("rate_O equals the AutoDiff derivative of field_O (double)", "[rates][autodiff]") {
  // orbit_field_model<AutoDiffScalar<float>> does not build warning-free: scalar_cast builds
  // the AD scalar from a double (scalar.hpp). So the closed form is differentiated in double
  // here, and float is covered through the vector path below.
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  rng_t rng(0xAD0ULL);
  for (int k = 0; k < 5000; ++k) {
    const orbit_params<double> p = random_params<double>(rng);
    const double t = rng.uni(-2e4, 2e4);
    const orbit_field_model<double> m(p);
    const orbit_field_model<AD> ma(p.cast<AD>());
    const Vector3<AD> Ha = ma.field_O(AD(t, 1, 0));
    const Eigen::Vector3d dH_ad(Ha[0].derivatives()[0], Ha[1].derivatives()[0],
                                Ha[2].derivatives()[0]);
    const double W = m.mean_motion_rad_s() + std::abs(m.earth_rate_rad_s());
    // The same trigonometry, differentiated in another operation order: the closed form's
    // error bound in units of K W (as tests/test_autodiff.cpp argues).
    CHECK((dH_ad - m.rate_O(t)).norm() <= test::field_bound_over_K<double>(W, t) * rate_scale(m));
  }
}

TEMPLATE_TEST_CASE("rate_O equals the AutoDiff derivative of dcm_ON(t) * B_N(t)",
                   "[rates][autodiff][frames]", float, double) {
  using S = TestType;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<S, 1, 1>>;
  rng_t rng(0xAD1ULL);
  S worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const orbit_params<S> p = random_params<S>(rng);
    const S t = S(rng.uni(-2e4, 2e4));
    const orbit_field_model<S> m(p);
    // The general path, all of it differentiated in time: orbit state, frame, Earth angle and
    // vector dipole. Independent of the closed form and its hand-derived rate.
    const orbit_params<AD> pa = p.template cast<AD>();
    const AD ta(t, 1, 0);
    const state_N<AD> s = circular_state_N(pa, ta);
    const Vector3<AD> Ha = dcm_ON(s.r_N, s.v_N) * vector_dipole<AD>::from_params(pa).field_N(
                                                      s.r_N, earth_rotation_angle_rad(pa, ta));
    const Vector3<S> dH_ad(Ha[0].derivatives()[0], Ha[1].derivatives()[0], Ha[2].derivatives()[0]);
    const S W = m.mean_motion_rad_s() + std::abs(m.earth_rate_rad_s());
    // Each side within its own bound in units of K W: the closed form's (phase included) and
    // the vector path's (vector_vs_closed_form_over_K, the same comparison for values).
    const S tol =
        (test::field_bound_over_K<S>(W, t) + test::vector_vs_closed_form_over_K<S>)*rate_scale(m);
    const S err = (dH_ad - m.rate_O(t)).norm();
    worst = std::max(worst, err / rate_scale(m));
    CHECK(err <= tol);
  }
  INFO("worst |dH_AD - rate_O| / (K W) = " << worst / test::eps<S> << " eps");
  CHECK(worst > S(0));
}

TEMPLATE_TEST_CASE("rate_O equals the product rule with gradient_N and omega_ON_O",
                   "[rates][frames]", float, double) {
  using S = TestType;
  rng_t rng(0x9A0DULL);
  S worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const orbit_params<S> p = random_params<S>(rng);
    const S t = S(rng.uni(-2e4, 2e4));
    const orbit_field_model<S> m(p);
    const Vector3<S> dH = rate_O_by_product_rule(p, t);
    // G v ~ (3K/r0)(6 r0 W): the vector path's rounding on terms up to ~6 K W, plus the closed
    // form's bound: 2 (field bound + vector_vs_closed_form) K W.
    const S W = m.mean_motion_rad_s() + std::abs(m.earth_rate_rad_s());
    const S tol = S(2) * (test::field_bound_over_K<S>(W, t) +
                          test::vector_vs_closed_form_over_K<S>)*rate_scale(m);
    const S err = (dH - m.rate_O(t)).norm();
    worst = std::max(worst, err / rate_scale(m));
    CHECK(err <= tol);
  }
  INFO("worst |dH_product_rule - rate_O| / (K W) = " << worst / test::eps<S> << " eps");
  // Leaving out the frame's rotation, or the Earth's, is wrong by ~K w0 or ~K we: far above tol.
  const orbit_params<S> p = report_case<S>();
  const orbit_field_model<S> m(p);
  const state_N<S> s = circular_state_N(p, S(1000));
  const Matrix3<S> C = dcm_ON(s.r_N, s.v_N);
  const vector_dipole<S> d = vector_dipole<S>::from_params(p);
  const S theta = earth_rotation_angle_rad(p, S(1000));
  const Vector3<S> inertial_only = C * (d.gradient_N(s.r_N, theta) * s.v_N);
  CHECK((inertial_only - m.rate_O(S(1000))).norm() > S(0.1) * rate_scale(m));
}

TEMPLATE_TEST_CASE("gradient_E: finite differences, AutoDiff, symmetric and trace-free",
                   "[rates][gradient]", float, double) {
  using S = TestType;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<S, 3, 1>>;
  rng_t rng(0x96ADULL);
  S worst_fd = 0, worst_ad = 0, worst_trace = 0, worst_ad_sym = 0;
  for (int k = 0; k < 5000; ++k) {
    const S Me = S(rng.uni(1e15, 1e16));
    const vector_dipole<S> d =
        vector_dipole<S>::from_pole(Me, S(rng.uni(0, pi)), S(rng.uni(-pi, pi)));
    const double rn = rng.uni(6.4e6, 4.2e7);
    // Step and tolerance. Along a line, the third derivative of a component of B is
    // Me D^5(1/r) contracted with unit vectors, bounded by 5! Me / rho^6 (the derivatives of
    // 1/r along a line are k! P_k / r^(k+1) with |P_k| <= 1, and a symmetric multilinear form
    // is bounded by its diagonal), rho = r - h the closest approach: truncation 20 h^2 Me/rho^6.
    // Rounding: each field evaluation within 25 eps of Me / rho^3 (vector_field_over_k), so
    // 2 * 25 eps Me / rho^3 / (2h); r +- h are exact. Both ~eps^(2/3) at h = eps^(1/3) r.
    const S h = power_of_two_near(S(std::cbrt(double(test::eps<S>)) * rn));
    Vector3<S> r = (rn * rng.unit()).cast<S>();
    for (int i = 0; i < 3; ++i) r[i] = std::round(r[i] / h) * h;  // r +- h exact
    const S n = r.norm(), rho = n - h;
    const S scale = S(3) * Me / (n * n * n * n);  // 3 Me / r^4: the gradient's size
    const Matrix3<S> G = d.gradient_E(r);

    // Symmetric exactly (computed so), and trace-free to rounding (tolerance_vector.hpp).
    REQUIRE(G == G.transpose());
    worst_trace = std::max(worst_trace, std::abs(G.trace()) / scale);
    CHECK(std::abs(G.trace()) <= test::vector_gradient_trace_over_3k_r<S> * scale);

    Matrix3<S> fd;
    for (int j = 0; j < 3; ++j) {
      Vector3<S> rp = r, rm = r;
      rp[j] += h;
      rm[j] -= h;
      fd.col(j) = (d.field_E(rp) - d.field_E(rm)) / (S(2) * h);
    }
    // Written as (Me / rho^4) [20 (h/rho)^2 + 25 eps rho/h]: rho^6 overflows float.
    const S Me_rho4 = Me / rho / rho / rho / rho, q = h / rho;
    const S tol_fd = Me_rho4 * (S(20) * q * q + test::vector_field_over_k<S> / q);
    const S err_fd = (fd - G).cwiseAbs().maxCoeff();
    worst_fd = std::max(worst_fd, err_fd / tol_fd);
    CHECK(err_fd <= tol_fd);

    // AutoDiff Jacobian of field_E.
    Vector3<AD> ra;
    for (int i = 0; i < 3; ++i) ra[i] = AD(r[i], 3, i);
    const Vector3<AD> Ba = vector_dipole<AD>(AD(Me), d.m_hat_E().template cast<AD>()).field_E(ra);
    Matrix3<S> J;
    for (int i = 0; i < 3; ++i) J.row(i) = Ba[i].derivatives().transpose();
    // Each within the gradient budget of the exact Jacobian (tolerance_vector.hpp): 2 x 72 eps.
    const S gb = test::vector_gradient_over_3k_r<S> * scale;
    const S err_ad = (J - G).cwiseAbs().maxCoeff();
    worst_ad = std::max(worst_ad, err_ad / scale);
    CHECK(err_ad <= S(2) * gb);
    // The field itself, differentiated without the gradient's formula, is curl- and
    // divergence-free: the physics, not the algebra. J's entries are each within the budget,
    // so the asymmetry is within 2 and the trace within 3 budgets.
    worst_ad_sym = std::max(worst_ad_sym, (J - J.transpose()).cwiseAbs().maxCoeff() / scale);
    CHECK((J - J.transpose()).cwiseAbs().maxCoeff() <= S(2) * gb);
    CHECK(std::abs(J.trace()) <= S(3) * gb);
  }
  INFO("worst FD error / bound = " << worst_fd << "; AD "
                                   << worst_ad / test::eps<S> << " eps; trace "
                                   << worst_trace / test::eps<S> << " eps; AD asymmetry "
                                   << worst_ad_sym / test::eps<S> << " eps");
  CHECK(worst_fd > S(0));
}
