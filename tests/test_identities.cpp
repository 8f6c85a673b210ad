// The physical identities C1-C13 of docs/errata.md, over random parameters (docs/style.md, point 12).
#include <cmath>
#include <random>

#include "dipole/dipole.hpp"
#include "support/catch.hpp"
#include "support/tolerance.hpp"

using namespace dipole;

namespace {
template <class S>
struct random_case {
  std::mt19937_64 rng{0xC1C13ULL};
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  orbit_params<S> params() {
    const double pi = double(constants::pi);
    orbit_params<S> p = report_case<S>();
    p.moment_Wbm = S(uni(1e15, 1e16));
    p.mu_m3_s2 = S(uni(1e14, 1e15));
    p.inclination_rad = S(uni(0, pi));
    p.radius_m = S(uni(6.4e6, 5e7));
    p.earth_rate_rad_s = S(uni(-1e-4, 1e-4));
    p.tilt_rad = S(uni(0, pi));
    return p;
  }
  S time() { return S(uni(-2e4, 2e4)); }
};

// |dH| allowed for one model at time t [T] (docs/errata.md accuracy bound, see tolerance.hpp).
template <class S>
S bound(const orbit_field_model<S>& m, S t) {
  return test::field_bound_over_K<S>(
             std::abs(m.mean_motion_rad_s()) + std::abs(m.earth_rate_rad_s()), t) *
         m.field_scale_T();
}
constexpr int trials = 2000;
}  // namespace

TEMPLATE_TEST_CASE("C1: at t = 0, H3 = 0 exactly, H1 = K sin(i - eps), H2 = -K cos(i - eps)",
                   "[identity]", float, double) {
  using S = TestType;
  random_case<S> rc;
  for (int k = 0; k < trials; ++k) {
    const orbit_params<S> p = rc.params();
    const orbit_field_model<S> m(p);
    const Vector3<S> H = m.field_O(S(0));
    const S K = m.field_scale_T();
    REQUIRE(H[2] == S(0));
    // sin(i - eps) against the product form: a few roundings of quantities <= K.
    CHECK(std::abs(H[0] - K * std::sin(p.inclination_rad - p.tilt_rad)) <= bound(m, S(0)));
    CHECK(std::abs(H[1] + K * std::cos(p.inclination_rad - p.tilt_rad)) <= bound(m, S(0)));
  }
}

TEMPLATE_TEST_CASE("C2: H2 does not depend on w0 and lies between -K cos(i -+ eps)", "[identity]",
                   float, double) {
  using S = TestType;
  random_case<S> rc;
  for (int k = 0; k < trials; ++k) {
    orbit_params<S> p = rc.params();
    const S t = rc.time();
    const orbit_field_model<S> m(p);
    p.mu_m3_s2 *= S(3);  // a different w0, same K
    const orbit_field_model<S> m3(p);
    REQUIRE(m3.mean_motion_rad_s() != m.mean_motion_rad_s());
    const S H2 = m.field_O(t)[1];
    CHECK(m3.field_O(t)[1] == H2);  // exactly: H2's expression has no w0 in it
    const S K = m.field_scale_T();
    const S a = -K * std::cos(p.inclination_rad - p.tilt_rad);
    const S b = -K * std::cos(p.inclination_rad + p.tilt_rad);
    CHECK(H2 >= std::min(a, b) - bound(m, t));
    CHECK(H2 <= std::max(a, b) + bound(m, t));
  }
}

TEMPLATE_TEST_CASE("C3, C4: H1^2 + H2^2 + (H3/2)^2 = K^2 and K <= |H| <= 2K", "[identity]", float,
                   double) {
  using S = TestType;
  random_case<S> rc;
  for (int k = 0; k < trials; ++k) {
    const orbit_params<S> p = rc.params();
    const S t = rc.time();
    const orbit_field_model<S> m(p);
    const Vector3<S> H = m.field_O(t);
    const S K = m.field_scale_T();
    // A component error d moves a square by <= 2 |H_j| d <= 4 K d; three of them, plus the
    // squares' and sums' own rounding (4 eps of K^2).
    const S tol = S(12) * K * bound(m, t) + S(4) * test::eps<S> * K * K;
    CHECK(std::abs(H[0] * H[0] + H[1] * H[1] + (H[2] / 2) * (H[2] / 2) - K * K) <= tol);
    CHECK(std::abs(H.squaredNorm() - (K * K + S(0.75) * H[2] * H[2])) <= tol);
    CHECK(H.norm() >= K - S(3) * bound(m, t));
    CHECK(H.norm() <= S(2) * K + S(3) * bound(m, t));
  }
}

TEMPLATE_TEST_CASE("C5: H1, H2 even and H3 odd in t", "[identity]", float, double) {
  using S = TestType;
  random_case<S> rc;
  for (int k = 0; k < trials; ++k) {
    const orbit_field_model<S> m(rc.params());
    const S t = rc.time();
    const Vector3<S> a = m.field_O(t), b = m.field_O(-t);
    // Only sin/cos symmetry is involved (exact in glibc; <= 1 ulp each elsewhere): 2 eps K.
    const S tol = S(2) * test::eps<S> * m.field_scale_T();
    CHECK(std::abs(a[0] - b[0]) <= tol);
    CHECK(std::abs(a[1] - b[1]) <= tol);
    CHECK(std::abs(a[2] + b[2]) <= S(2) * tol);
  }
}

// C6-C9 each in its own test case, each on every draw: a SECTION inside the draw loop would run
// its leaf once per test-case run, i.e. at one parameter set instead of all of them.
namespace {
// One draw of C6-C9's inputs: the parameters, a time, and w0 t (w0 does not depend on the
// special values C6-C9 set: it is sqrt(mu / r0^3)).
template <class S>
struct special_draw {
  orbit_params<S> p;
  S t, w0, u, i, eps;
  explicit special_draw(random_case<S>& rc)
      : p(rc.params()),
        t(rc.time()),
        w0(p.mean_motion_rad_s()),
        u(w0 * t),
        i(p.inclination_rad),
        eps(p.tilt_rad) {}
};
}  // namespace

TEMPLATE_TEST_CASE("C6: we = 0 is the aligned dipole at inclination i - eps", "[identity]", float,
                   double) {
  using S = TestType;
  random_case<S> rc;
  for (int k = 0; k < trials; ++k) {
    special_draw<S> d(rc);
    d.p.earth_rate_rad_s = S(0);
    const orbit_field_model<S> m(d.p);
    const S K = m.field_scale_T();
    const Vector3<S> expect(K * std::cos(d.u) * std::sin(d.i - d.eps), -K * std::cos(d.i - d.eps),
                            S(2) * K * std::sin(d.u) * std::sin(d.i - d.eps));
    CHECK((m.field_O(d.t) - expect).norm() <= bound(m, d.t));
  }
}

TEMPLATE_TEST_CASE("C7: eps = 0 is the aligned dipole", "[identity]", float, double) {
  using S = TestType;
  random_case<S> rc;
  for (int k = 0; k < trials; ++k) {
    special_draw<S> d(rc);
    d.p.tilt_rad = S(0);
    const orbit_field_model<S> m(d.p);
    const S K = m.field_scale_T();
    const Vector3<S> expect(K * std::cos(d.u) * std::sin(d.i), -K * std::cos(d.i),
                            S(2) * K * std::sin(d.u) * std::sin(d.i));
    CHECK((m.field_O(d.t) - expect).norm() <= bound(m, d.t));
  }
}

TEMPLATE_TEST_CASE("C8: i = 0 and i = 180 deg turn with (w0 -+ we) t", "[identity]", float,
                   double) {
  using S = TestType;
  random_case<S> rc;
  const S pi = scalar_cast<S>(constants::pi);
  for (int k = 0; k < trials; ++k) {
    special_draw<S> d(rc);
    const S we = d.p.earth_rate_rad_s;
    d.p.inclination_rad = S(0);
    const orbit_field_model<S> m0(d.p);
    const S K = m0.field_scale_T();
    const S s = (d.w0 - we) * d.t;
    const Vector3<S> e0(-K * std::sin(d.eps) * std::cos(s), -K * std::cos(d.eps),
                        -S(2) * K * std::sin(d.eps) * std::sin(s));
    CHECK((m0.field_O(d.t) - e0).norm() <= bound(m0, d.t));
    d.p.inclination_rad = pi;
    const orbit_field_model<S> m180(d.p);
    const S s2 = (d.w0 + we) * d.t;
    const Vector3<S> e180(K * std::sin(d.eps) * std::cos(s2), K * std::cos(d.eps),
                          S(2) * K * std::sin(d.eps) * std::sin(s2));
    CHECK((m180.field_O(d.t) - e180).norm() <= bound(m180, d.t));
  }
}

TEMPLATE_TEST_CASE("C9: i = 90 deg", "[identity]", float, double) {
  using S = TestType;
  random_case<S> rc;
  const S pi = scalar_cast<S>(constants::pi);
  for (int k = 0; k < trials; ++k) {
    special_draw<S> d(rc);
    d.p.inclination_rad = pi / 2;
    const orbit_field_model<S> m(d.p);
    const S K = m.field_scale_T();
    const S e = d.p.earth_rate_rad_s * d.t;
    const Vector3<S> expect(
        K * (std::cos(d.u) * std::cos(d.eps) - std::sin(d.u) * std::sin(d.eps) * std::sin(e)),
        -K * std::sin(d.eps) * std::cos(e),
        S(2) * K *
            (std::sin(d.u) * std::cos(d.eps) + std::cos(d.u) * std::sin(d.eps) * std::sin(e)));
    CHECK((m.field_O(d.t) - expect).norm() <= bound(m, d.t));
  }
}

TEMPLATE_TEST_CASE("C10, C11: the phase symmetries", "[identity]", float, double) {
  using S = TestType;
  random_case<S> rc;
  const S pi = scalar_cast<S>(constants::pi);
  for (int k = 0; k < trials; ++k) {
    orbit_params<S> p = rc.params();
    const S t = rc.time();
    const orbit_field_model<S> m(p);
    const Vector3<S> H = m.field_O(t);
    // A phase shifted by the rounded pi: the shift's rounding (<= 1 ulp of pi) adds ~2 eps.
    const S tol = bound(m, t) + S(4) * test::eps<S> * m.field_scale_T();

    orbit_params<S> q = p;  // C10: u -> u + pi
    q.arg_lat0_rad = pi;
    const Vector3<S> H10 = orbit_field_model<S>(q).field_O(t);
    CHECK((H10 - Vector3<S>(-H[0], H[1], -H[2])).norm() <= tol);

    q = p;  // C11: (eps, e) -> (-eps, e + pi); the pole half a turn further east
    q.tilt_rad = -p.tilt_rad;
    q.pole_lon_rad = p.pole_lon_rad + pi;
    const Vector3<S> H11 = orbit_field_model<S>(q).field_O(t);
    CHECK((H11 - H).norm() <= tol);
  }
}

TEMPLATE_TEST_CASE("C12: H scales as Me and as r0^-3", "[identity]", float, double) {
  using S = TestType;
  random_case<S> rc;
  for (int k = 0; k < trials; ++k) {
    orbit_params<S> p = rc.params();
    const S t = rc.time();
    const Vector3<S> H = orbit_field_model<S>(p).field_O(t);
    orbit_params<S> q = p;
    q.moment_Wbm *= S(2);  // powers of two scale exactly
    CHECK(orbit_field_model<S>(q).field_O(t) == S(2) * H);
    q = p;
    q.radius_m *= S(2);
    q.mu_m3_s2 *= S(8);  // keeps w0 bit for bit, so only K changes
    CHECK(orbit_field_model<S>(q).field_O(t) == H / S(8));
    q = p;
    q.moment_Wbm *= S(3);  // rounded once in Me and once in K: 2 eps relative, plus the formula
    const orbit_field_model<S> m3(q);
    CHECK((m3.field_O(t) - S(3) * H).norm() <= S(2) * bound(m3, t));
  }
}
