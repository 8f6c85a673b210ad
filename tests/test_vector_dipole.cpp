// The vector dipole (vector_dipole.hpp): its moment from (Me, pole) and from IGRF Gauss
// coefficients against the published 2025 dipole numbers; its field against the degree-1
// spherical-harmonic synthesis written from docs/igrf-notes.md, against -grad V by AutoDiff, and
// against a long double evaluation; exact symmetries; and the defined behaviour at r = 0 and
// for non-finite input.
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
#include "support/tolerance_vector.hpp"

// Every public template of vector_dipole.hpp and frames.hpp instantiated for float, double and
// long double under the project's -Wconversion -Wdouble-promotion -Werror (docs/style.md, point 6).
namespace dipole {
template class vector_dipole<float>;
template class vector_dipole<double>;
template class vector_dipole<long double>;
template struct state_N<float>;
template struct state_N<double>;
template struct state_N<long double>;
#define DIPOLE_INSTANTIATE_FRAMES(S)                                              \
  template Matrix3<S> dcm_EN(const S&) noexcept;                                  \
  template Matrix3<S> dcm_NE(const S&) noexcept;                                  \
  template Matrix3<S> dcm_ON(const Vector3<S>&, const Vector3<S>&) noexcept;      \
  template Vector3<S> omega_ON_O(const Vector3<S>&, const Vector3<S>&) noexcept;  \
  template S earth_rotation_angle_rad(const orbit_params<S>&, const S&) noexcept; \
  template state_N<S> circular_state_N(const orbit_params<S>&, const S&) noexcept;
DIPOLE_INSTANTIATE_FRAMES(float)
DIPOLE_INSTANTIATE_FRAMES(double)
DIPOLE_INSTANTIATE_FRAMES(long double)
#undef DIPOLE_INSTANTIATE_FRAMES
}  // namespace dipole

using namespace dipole;

namespace {
using dipole::test::numbers::deg;
using dipole::test::numbers::pi;

// IGRF-14, 2025.0 dipole terms [nT] and the reference radius a = 6371.2 km
// (shared/data/PROVENANCE.md "Dipole terms at 2025.0", from the IAGA release table
// igrf14coeffs.txt lines 5-7; a from docs/igrf-notes.md "The model").
constexpr double g10_2025_nT = -29350.0, g11_2025_nT = -1410.3, h11_2025_nT = 4545.5;
constexpr double igrf_radius_m = 6371200.0;

using dipole::test::rng_t;

// The degree-1 spherical-harmonic field in ECEF [T], written from docs/igrf-notes.md "The model"
// (not from the library): B_r = 2 (a/r)^3 [g10 cos th + (g11 cos ph + h11 sin ph) sin th],
// B_th = (a/r)^3 [g10 sin th - (g11 cos ph + h11 sin ph) cos th],
// B_ph = (a/r)^3 (g11 sin ph - h11 cos ph), then along r_hat, th_hat, ph_hat.
template <class S>
Vector3<S> degree1_synthesis_E(const Vector3<S>& r_E, S g10, S g11, S h11, S a) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const S rho = std::hypot(r_E[0], r_E[1]);
  const S r = std::hypot(rho, r_E[2]);
  const S th = atan2(rho, r_E[2]), ph = atan2(r_E[1], r_E[0]);
  const S ct = cos(th), st = sin(th), cp = cos(ph), sp = sin(ph);
  const S q = a / r, f = q * q * q;
  const S Sc = g11 * cp + h11 * sp;
  const S Br = S(2) * f * (g10 * ct + Sc * st);
  const S Bt = f * (g10 * st - Sc * ct);
  const S Bp = f * (g11 * sp - h11 * cp);
  const Vector3<S> e_r(st * cp, st * sp, ct), e_t(ct * cp, ct * sp, -st), e_p(-sp, cp, S(0));
  return S(1e-9) * (Br * e_r + Bt * e_t + Bp * e_p);  // nT -> T (the test's own conversion)
}
}  // namespace

TEMPLATE_TEST_CASE("the IGRF 2025 dipole: B0, Me and the pole match the published values",
                   "[vector_dipole]", float, double) {
  using S = TestType;
  const vector_dipole<S> d = vector_dipole<S>::from_gauss_nT(S(g10_2025_nT), S(g11_2025_nT),
                                                             S(h11_2025_nT), S(igrf_radius_m));
  // Published to the digits given (docs/igrf-notes.md "The dipole terms"): B0 = 29 733.4 nT,
  // pole colatitude 9.21 deg, east longitude -72.76 deg, Me = 7.69e15 T m^3. Tolerances are half
  // the last quoted digit (the computation itself is good to a few eps, far below that).
  const double B0_T = double(d.moment_Wbm()) / (igrf_radius_m * igrf_radius_m * igrf_radius_m);
  CHECK_THAT(B0_T * 1e9, Catch::Matchers::WithinAbs(29733.4, 0.05));
  CHECK_THAT(double(d.moment_Wbm()), Catch::Matchers::WithinAbs(7.69e15, 0.005e15));
  CHECK_THAT(double(d.pole_colat_rad()) / deg, Catch::Matchers::WithinAbs(9.21, 0.005));
  CHECK_THAT(double(d.pole_lon_rad()) / deg, Catch::Matchers::WithinAbs(-72.76, 0.005));
  // m_hat is unit to the rounding of three divisions by a correctly rounded root: 2 eps.
  CHECK(std::abs(double(d.m_hat_E().norm()) - 1) <= 2 * double(test::eps<S>));
  // The moment points south (g10 < 0 means m_hat.z = g10/B0 < 0).
  CHECK(d.m_hat_E()[2] < S(0));
}

TEMPLATE_TEST_CASE("from_pole and from_gauss_nT describe the same dipole", "[vector_dipole]", float,
                   double) {
  using S = TestType;
  rng_t rng(0x90125ULL);
  for (int k = 0; k < 5000; ++k) {
    const S colat = S(rng.uni(0.01, pi - 0.01)), lon = S(rng.uni(-pi + 0.01, pi - 0.01));
    const S Me = S(rng.uni(1e15, 1e16));
    const vector_dipole<S> d = vector_dipole<S>::from_pole(Me, colat, lon);
    // Round trip of the pole angles: cos/sin (1 ulp each) then atan2 (1 ulp): a few eps of the
    // angle's scale (pi); 4 eps * pi.
    CHECK(std::abs(d.pole_colat_rad() - colat) <= S(4) * test::eps<S> * S(pi));
    CHECK(std::abs(d.pole_lon_rad() - lon) <= S(4) * test::eps<S> * S(pi));
    // Gauss coefficients of that dipole: B0 = Me / a^3, (g11, h11, g10) = B0 m_hat, in nT.
    const double a = igrf_radius_m;
    const double B0_nT = double(Me) / (a * a * a) * 1e9;
    const Eigen::Vector3d gh = B0_nT * d.m_hat_E().template cast<double>();
    const vector_dipole<S> g = vector_dipole<S>::from_gauss_nT(S(gh[2]), S(gh[0]), S(gh[1]), S(a));
    // Me through B0 a^3: the rounding of the inputs (u each), the root, the product: 4 eps.
    CHECK(std::abs(g.moment_Wbm() - Me) <= S(4) * test::eps<S> * Me);
    CHECK((g.m_hat_E() - d.m_hat_E()).norm() <= S(4) * test::eps<S>);
  }
  // The orbit parameters' pole convention: the report's case puts the boreal pole at
  // colatitude 11.7 deg, longitude -90 deg, so the moment points to +y and -z in ECEF.
  const vector_dipole<S> r = vector_dipole<S>::from_params(report_case<S>());
  CHECK(r.m_hat_E()[1] > S(0));
  CHECK(r.m_hat_E()[2] < S(0));
  CHECK(std::abs(r.m_hat_E()[0]) <= S(2) * test::eps<S>);  // cos(-pi/2) rounded, times sin
}

TEMPLATE_TEST_CASE("field_E equals the degree-1 spherical-harmonic synthesis", "[vector_dipole]",
                   float, double) {
  using S = TestType;
  rng_t rng(0x5FE2ULL);
  const vector_dipole<S> d = vector_dipole<S>::from_gauss_nT(S(g10_2025_nT), S(g11_2025_nT),
                                                             S(h11_2025_nT), S(igrf_radius_m));
  S worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vector3<S> r_E = (rng.uni(6.4e6, 4.2e7) * rng.unit()).cast<S>();
    const Vector3<S> B = d.field_E(r_E);
    const Vector3<S> B_sh =
        degree1_synthesis_E(r_E, S(g10_2025_nT), S(g11_2025_nT), S(h11_2025_nT), S(igrf_radius_m));
    const S q = S(igrf_radius_m) / r_E.norm();
    const S scale = S(29733.4e-9) * q * q * q;  // B0 (a/r)^3 [T]: |B| is between 1x and 2x it
    worst = std::max(worst, (B - B_sh).norm() / scale);
  }
  INFO("worst |B - B_sh| / (B0 (a/r)^3) = " << worst / test::eps<S> << " eps");
  // The library's budget (25 eps) plus the synthesis's: two atan2 angles and their cos and
  // sin (~4 eps on the unit vectors), (a/r)^3 (3 eps), ~12 products and sums of terms
  // <= 2 B0 (a/r)^3 (~16 eps): 48 eps in all.
  CHECK(worst <= test::vector_field_over_k<S> + S(23) * test::eps<S>);
}

TEMPLATE_TEST_CASE("field_E is -grad V, V = Me (m_hat . r) / r^3, by AutoDiff", "[vector_dipole]",
                   float, double) {
  using S = TestType;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<S, 3, 1>>;
  rng_t rng(0x6AADULL);
  S worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const vector_dipole<S> d =
        vector_dipole<S>::from_pole(S(rng.uni(1e15, 1e16)), S(rng.uni(0, pi)), S(rng.uni(-pi, pi)));
    const Vector3<S> r = (rng.uni(6.4e6, 4.2e7) * rng.unit()).cast<S>();
    // The dipole's scalar potential (B = -grad V, docs/igrf-notes.md "The model", n = 1),
    // differentiated by AD.
    Vector3<AD> ra;
    for (int i = 0; i < 3; ++i) ra[i] = AD(r[i], 3, i);
    const AD rn = sqrt(ra.squaredNorm());
    const Vector3<AD> m = d.m_hat_E().template cast<AD>();
    // Divided by r three times: AD's quotient rule squares the divisor, and r^6 overflows float.
    const AD V = AD(d.moment_Wbm()) * (m.dot(ra) / rn / rn / rn);
    const Vector3<S> B_pot = -V.derivatives();
    const Vector3<S> B = d.field_E(r);
    const S n = r.norm();
    worst = std::max(worst, (B - B_pot).norm() / (d.moment_Wbm() / (n * n * n)));
  }
  INFO("worst |B + grad V| / (Me / r^3) = " << worst / test::eps<S> << " eps");
  // The library's budget, and the same again for the AD path (r from a root, m.r, three
  // quotient rules of the same structure): 2 x 25 eps of Me / r^3.
  CHECK(worst <= S(2) * test::vector_field_over_k<S>);
}

TEMPLATE_TEST_CASE("field_E against a long double evaluation", "[vector_dipole]", float, double) {
  using S = TestType;
  using L = long double;
  rng_t rng(0x1D0EULL);
  S worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const vector_dipole<S> d =
        vector_dipole<S>::from_pole(S(rng.uni(1e15, 1e16)), S(rng.uni(0, pi)), S(rng.uni(-pi, pi)));
    const Vector3<S> r = (rng.uni(6.4e6, 4.2e7) * rng.unit()).cast<S>();
    const Vector3<S> B = d.field_E(r);
    // The same physics in long double from the same (rounded) inputs.
    const Vector3<L> rl = r.template cast<L>(), ml = d.m_hat_E().template cast<L>();
    const L n = std::sqrt(rl.squaredNorm());
    const Vector3<L> rh = rl / n;
    const L kl = L(d.moment_Wbm()) / (n * n * n);
    const Vector3<L> Bl = kl * (3 * ml.dot(rh) * rh - ml);
    worst = std::max(worst, S((B.template cast<L>() - Bl).norm() / kl));
  }
  INFO("worst |B - B_long_double| / (Me / r^3) = " << worst / test::eps<S> << " eps");
  // The budget the header states (tolerance_vector.hpp); the reference's own error, in long
  // double, is below 1e-3 eps of double.
  CHECK(worst <= test::vector_field_over_k<S>);
}

TEMPLATE_TEST_CASE("field_E's exact symmetries: odd power scaling and evenness in r",
                   "[vector_dipole]", float, double) {
  using S = TestType;
  rng_t rng(0x5CA1EULL);
  for (int k = 0; k < 5000; ++k) {
    const S Me = S(rng.uni(1e15, 1e16));
    const vector_dipole<S> d =
        vector_dipole<S>::from_pole(Me, S(rng.uni(0, pi)), S(rng.uni(-pi, pi)));
    const Vector3<S> r = (rng.uni(6.4e6, 4.2e7) * rng.unit()).cast<S>();
    const Vector3<S> B = d.field_E(r);
    // r -> 2r scales B by exactly 1/8 (every step is a power-of-two scaling, no rounding).
    CHECK(d.field_E(Vector3<S>(S(2) * r)) == B / S(8));
    // B(-r) = B(r) bit for bit: r_hat flips sign exactly, and so does m . r_hat.
    CHECK(d.field_E(Vector3<S>(-r)) == B);
    // Linear in Me: doubling the moment doubles B exactly.
    const vector_dipole<S> d2(S(2) * Me, d.m_hat_E());
    CHECK(d2.field_E(r) == S(2) * B);
    // On the magnetic equator B = -k m_hat; on the axis B = 2 k m_hat (k = Me / r^3).
    const Vector3<S> m = d.m_hat_E();
    // The budget, plus ~8 eps for the test's own rounding of the positions and of k.
    const Vector3<S> eq = m.unitOrthogonal() * r.norm(), ax = m * r.norm();
    const S n_eq = eq.norm(), k_eq = Me / (n_eq * n_eq * n_eq);
    const S n_ax = ax.norm(), k_ax = Me / (n_ax * n_ax * n_ax);
    const S tol = test::vector_field_over_k<S> + S(8) * test::eps<S>;
    CHECK((d.field_E(eq) + k_eq * m).norm() <= tol * k_eq);
    CHECK((d.field_E(ax) - S(2) * k_ax * m).norm() <= tol * k_ax);
  }
}

TEMPLATE_TEST_CASE("field_N is field_E seen from the inertial frame", "[vector_dipole][frames]",
                   float, double) {
  using S = TestType;
  rng_t rng(0xF1E1DULL);
  for (int k = 0; k < 5000; ++k) {
    const vector_dipole<S> d =
        vector_dipole<S>::from_pole(S(rng.uni(1e15, 1e16)), S(rng.uni(0, pi)), S(rng.uni(-pi, pi)));
    const Vector3<S> r_N = (rng.uni(6.4e6, 4.2e7) * rng.unit()).cast<S>();
    const S theta = S(rng.uni(-50, 50));
    const Vector3<S> B_N = d.field_N(r_N, theta);
    const Vector3<S> B_via_E = dcm_NE(theta) * d.field_E(dcm_EN(theta) * r_N);
    const S n = r_N.norm(), kk = d.moment_Wbm() / (n * n * n);
    // Two field evaluations (25 eps each); the moment's rotation on one side and r's on the
    // other (2 eps each, test_frames) enter B like r_hat's error, <= 3 x 2 eps each; the
    // rotation of B (2 eps of |B| <= 2k) 4 eps: 66 eps of k.
    CHECK((B_N - B_via_E).norm() <=
          (S(2) * test::vector_field_over_k<S> + S(16) * test::eps<S>)*kk);
    // The gradient likewise: two budgets, and a third for the rotations of the moment, of r
    // and of G (dcm_NE G dcm_EN): 3 x 72 eps of 3 Me / r^4.
    const Matrix3<S> G_N = d.gradient_N(r_N, theta);
    const Matrix3<S> G_via_E = dcm_NE(theta) * d.gradient_E(dcm_EN(theta) * r_N) * dcm_EN(theta);
    CHECK((G_N - G_via_E).cwiseAbs().maxCoeff() <=
          S(3) * test::vector_gradient_over_3k_r<S> * S(3) * kk / n);
  }
}

TEMPLATE_TEST_CASE("the vector dipole's defined behaviour at r = 0 and for non-finite input",
                   "[vector_dipole]", float, double) {
  using S = TestType;
  using V = Vector3<S>;
  const vector_dipole<S> d = vector_dipole<S>::from_params(report_case<S>());
  const S inf = std::numeric_limits<S>::infinity(), nan = std::numeric_limits<S>::quiet_NaN();
  const auto all_nan_v = [](const V& v) { return v.array().isNaN().all(); };
  const auto all_nan_m = [](const Matrix3<S>& M) { return M.array().isNaN().all(); };
  // r = 0 is the source: no field is defined there.
  CHECK(all_nan_v(d.field_E(V(V::Zero()))));
  CHECK(all_nan_v(d.field_N(V(V::Zero()), S(1))));
  CHECK(all_nan_m(d.gradient_E(V(V::Zero()))));
  CHECK(all_nan_m(d.gradient_N(V(V::Zero()), S(1))));
  // Any non-finite component.
  for (const V& bad : {V(nan, S(7e6), S(0)), V(S(7e6), inf, S(0)), V(S(0), S(0), -inf)}) {
    CHECK(all_nan_v(d.field_E(bad)));
    CHECK(all_nan_m(d.gradient_E(bad)));
    CHECK(all_nan_v(d.field_N(bad, S(0.3))));
  }
  // Far away the field vanishes without NaN (no r^2 or r^3 is formed to overflow).
  const S far = std::numeric_limits<S>::max() / S(2);
  CHECK(d.field_E(V(far, far, S(0))).allFinite());
  CHECK(d.gradient_E(V(far, S(0), far)).allFinite());
  // Close to the source the field is large but finite while Me / r^3 is representable: at 1 m
  // it is Me = 7.9e15 T.
  CHECK(d.field_E(V(S(1), S(0), S(0))).allFinite());
  // A zero moment gives the zero field.
  const vector_dipole<S> z = vector_dipole<S>::from_gauss_nT(S(0), S(0), S(0), S(6371200));
  CHECK(z.moment_Wbm() == S(0));
  CHECK(z.field_E(V(S(7e6), S(1), S(2))) == V::Zero());
  CHECK(z.gradient_E(V(S(7e6), S(1), S(2))) == Matrix3<S>::Zero());
}

TEST_CASE("the vector dipole and frame calls are noexcept", "[vector_dipole][frames]") {
  using V = Vector3<double>;
  // declval arguments, since an Eigen temporary's constructor is not noexcept (docs/style.md, point 10).
#define DIPOLE_D std::declval<const vector_dipole<double>&>()
#define DIPOLE_R std::declval<const V&>()
  STATIC_REQUIRE(noexcept(DIPOLE_D.field_E(DIPOLE_R)));
  STATIC_REQUIRE(noexcept(DIPOLE_D.field_N(DIPOLE_R, 0.0)));
  STATIC_REQUIRE(noexcept(DIPOLE_D.gradient_E(DIPOLE_R)));
  STATIC_REQUIRE(noexcept(DIPOLE_D.gradient_N(DIPOLE_R, 0.0)));
  STATIC_REQUIRE(noexcept(vector_dipole<float>::from_gauss_nT(1.0f, 2.0f, 3.0f, 4.0f)));
  STATIC_REQUIRE(noexcept(vector_dipole<float>::from_pole(1.0f, 2.0f, 3.0f)));
  STATIC_REQUIRE(noexcept(dcm_EN(0.0)));
  STATIC_REQUIRE(noexcept(dcm_NE(0.0f)));
  STATIC_REQUIRE(noexcept(dcm_ON(DIPOLE_R, DIPOLE_R)));
  STATIC_REQUIRE(noexcept(omega_ON_O(DIPOLE_R, DIPOLE_R)));
  STATIC_REQUIRE(noexcept(circular_state_N(std::declval<const orbit_params<double>&>(), 0.0)));
#define DIPOLE_M std::declval<const orbit_field_model<double>&>()
  STATIC_REQUIRE(noexcept(DIPOLE_M.rate_O(0.0)));
  STATIC_REQUIRE(noexcept(DIPOLE_M.field_and_rate_O(0.0, std::declval<V&>(), std::declval<V&>())));
#undef DIPOLE_M
#undef DIPOLE_R
#undef DIPOLE_D
}

TEST_CASE("long double runs the vector path and agrees with double", "[vector_dipole][frames]") {
  const orbit_params<long double> pl = report_case<long double>();
  const orbit_params<double> pd = report_case<double>();
  const long double t = 1234.5L;
  const state_N<long double> s = circular_state_N(pl, t);
  const Vector3<long double> H =
      dcm_ON(s.r_N, s.v_N) *
      vector_dipole<long double>::from_params(pl).field_N(s.r_N, earth_rotation_angle_rad(pl, t));
  const Eigen::Vector3d Hd = orbit_field_model<double>(pd).field_O(1234.5);
  // Double's closed-form bound at this t dominates (tolerance.hpp); long double adds ~1e-3 of it.
  const double K = pd.field_scale_T();
  CHECK((H.cast<double>() - Hd).norm() <= test::field_bound_over_K<double>(1.2e-3, 1234.5) * K);
}
