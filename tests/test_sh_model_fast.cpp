// The run-time model's fast paths and derivatives at degree 133 (dipole/sh_model.hpp): the batch
// against field_E and field_and_rate_E (to the bit), the circle of latitude against field_E
// (within its derived rounding bound), the gradient against central differences and the secular
// variation against the slope in time (each within a bound derived from the coefficients), at
// random points and at and near the poles (colatitudes 0, 1e-9, 1e-6, 1e-3 degrees).
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "dipole/sh_model.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/numbers.hpp"
#include "support/sh_deep_set.hpp"

using namespace dipole;
using dipole::test::deep_set;
using dipole::test::degree_bound_T;
using dipole::test::E_point;

namespace {

/// Random points (E_point) and, at two radii, the poles and their neighbourhood (colatitudes 0,
/// 1e-9, 1e-6 and 1e-3 degrees, north and south).
std::vector<Vector3<double>> fast_path_points(int random) {
  std::mt19937_64 rng(133);
  std::vector<Vector3<double>> p;
  for (int i = 0; i < random; ++i) p.push_back(E_point<double>(rng));
  const double deg = 3.14159265358979323846 / 180.0;
  for (const double r : {6371.2e3, 6771.2e3})
    for (const double colat_deg : {0.0, 1e-9, 1e-6, 1e-3})
      for (const double sign : {1.0, -1.0}) {
        const double th = colat_deg * deg;
        p.emplace_back(r * std::sin(th) * std::cos(0.3), r * std::sin(th) * std::sin(0.3),
                       sign * r * std::cos(th));
      }
  return p;
}

sh_model<double> deep_model(double year) {
  static const deep_set deep(133);
  static const sh_table_result table = make_sh_coefficient_table(deep.set);
  REQUIRE(table.ok());
  auto built = make_sh_model<double>(year, table.value.set());
  REQUIRE(built.ok());
  REQUIRE(built.value.max_degree() == 133);
  return std::move(built.value);
}

using dipole::test::numbers::eps;

}  // namespace

TEMPLATE_TEST_CASE("the run-time model's batch is field_E and field_and_rate_E, to the bit",
                   "[sh_model][batch]", float, double) {
  using S = TestType;
  const int N = sh_max_degree<S> < 133 ? sh_max_degree<S> : 133;
  const deep_set deep(N);
  const sh_table_result table = make_sh_coefficient_table(deep.set);
  REQUIRE(table.ok());
  const auto built = make_sh_model<S>(2027.5, table.value.set());
  REQUIRE(built.ok());
  const sh_model<S>& model = built.value;
  const std::vector<Vector3<double>> p = fast_path_points(29);  // 45 points: a tail in every kernel
  const std::size_t n = p.size();
  std::vector<S> x(n), y(n), z(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = static_cast<S>(p[k][0]);
    y[k] = static_cast<S>(p[k][1]);
    z[k] = static_cast<S>(p[k][2]);
  }
  std::vector<S> B[3], B2[3], R[3];
  for (int i = 0; i < 3; ++i) B[i].assign(n, S(-1)), B2[i].assign(n, S(-1)), R[i].assign(n, S(-1));
  model.field_E_batch(n, x.data(), y.data(), z.data(), B[0].data(), B[1].data(), B[2].data());
  model.field_and_rate_E_batch(n, x.data(), y.data(), z.data(), B2[0].data(), B2[1].data(),
                               B2[2].data(), R[0].data(), R[1].data(), R[2].data());
  std::size_t mismatches = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vector3<S> r(x[k], y[k], z[k]);
    const Vector3<S> b = model.field_E(r);
    const sh_field_and_rate<S> fr = model.field_and_rate_E(r);
    const Vector3<S> bb(B[0][k], B[1][k], B[2][k]), bb2(B2[0][k], B2[1][k], B2[2][k]),
        rr(R[0][k], R[1][k], R[2][k]);
    if (!bb.allFinite() || !rr.allFinite()) ++mismatches;
    if (!test::may_fuse) {
      // The lane kernel is the one-point synthesis run on many points: the same operations in
      // the same order, so bit for bit.
      if (!(bb == b && bb2 == fr.B_E && rr == fr.dB_dt_E)) ++mismatches;
    } else {
      // A fused build may contract differently in each path: each within 4 N eps of the sum of
      // the terms' magnitudes (degree_bound_T), so twice that apart.
      const S tol = S(2 * 4 * N) * std::numeric_limits<S>::epsilon() *
                    static_cast<S>(degree_bound_T(model, p[k].norm()));
      if (!((bb - b).norm() <= tol && (bb2 - fr.B_E).norm() <= tol)) ++mismatches;
    }
  }
  CHECK(mismatches == 0);
  const sh_model<S> not_built;
  not_built.field_E_batch(1, x.data(), y.data(), z.data(), B[0].data(), B[1].data(), B[2].data());
  CHECK(std::isnan(B[0][0]));  // a model not built gives NaN, as field_E does
}

TEST_CASE("degree 133 along a circle of latitude: within the rotation's bound of field_E",
          "[sh_model][circle]") {
  const int N = 133;
  const sh_model<double> model = deep_model(2026.0);
  std::mt19937_64 rng(1440);
  std::uniform_real_distribution<double> lon(-3.14159, 3.14159);
  const double deg = 3.14159265358979323846 / 180.0;
  double worst = 0;
  for (const double r : {6370.2e3, 6371.2e3, 7221.2e3})
    for (const double colat_deg :
         {0.0, 1e-9, 1e-6, 1e-3, 10.0, 45.0, 90.0, 135.0, 180.0 - 1e-3, 180.0 - 1e-9, 180.0}) {
      const double th = colat_deg * deg, rho = r * std::sin(th), z = r * std::cos(th);
      const std::size_t n = 37;  // a tail in every lane width
      std::vector<double> c(n), s(n), B[3], R[3], B1[3];
      for (std::size_t k = 0; k < n; ++k) {
        const double l = k == 0 ? 0.0 : lon(rng);
        c[k] = std::cos(l);
        s[k] = std::sin(l);
      }
      for (int i = 0; i < 3; ++i) B[i].resize(n), R[i].resize(n), B1[i].resize(n);
      model.field_and_rate_circle_E(rho, z, n, c.data(), s.data(), B[0].data(), B[1].data(),
                                    B[2].data(), R[0].data(), R[1].data(), R[2].data());
      model.field_circle_E(rho, z, n, c.data(), s.data(), B1[0].data(), B1[1].data(), B1[2].data());
      // The bound (dipole/detail/sh_circle.hpp): the rotation's m-th angle errs by (4m + 4) eps
      // and, by Parseval, sum_m |C_m| + |S_m| <= (1 + 2 sqrt(N + 2)) max|B| on the circle, with
      // max|B| <= degree_bound_T; plus the column sums' and field_E's own 4 N eps each. The
      // rate's sums ride on the same recursion with weights below the field's here (the deep
      // set's SV is at most 10 nT/yr a degree, its values 3000 / n^2 nT or more): the same bound.
      const double scale = degree_bound_T(model, r);
      const double tol = (4.0 * (N + 2) * (1 + 2 * std::sqrt(N + 2.0)) + 8.0 * N) * eps * scale;
      for (std::size_t k = 0; k < n; ++k) {
        const Vector3<double> p(rho * c[k], rho * s[k], z);
        const sh_field_and_rate<double> f = model.field_and_rate_E(p);
        const Vector3<double> b(B[0][k], B[1][k], B[2][k]), rr(R[0][k], R[1][k], R[2][k]),
            b1(B1[0][k], B1[1][k], B1[2][k]);
        REQUIRE(b.allFinite());
        REQUIRE(rr.allFinite());
        CHECK((b - f.B_E).cwiseAbs().maxCoeff() <= tol);
        CHECK((rr - f.dB_dt_E).cwiseAbs().maxCoeff() <= tol);
        CHECK(b1 == b);  // the one-set and the two-set circle: the field's same operations
        if (k == 0)  // longitude 0: no rotation yet, only the column sums' rounding and field_E's
          CHECK((b - f.B_E).cwiseAbs().maxCoeff() <= 8.0 * N * eps * scale);
        worst = std::max(worst, (b - f.B_E).cwiseAbs().maxCoeff() / scale);
      }
    }
  INFO("worst |circle - field_E| / degree bound: " << worst);
  CHECK(worst < 8.0 * 133 * eps);  // measured ~1e-16: the rotation's bound above is not reached
}

TEST_CASE("degree 133 gradient: central differences within their derived bound, poles included",
          "[sh_model][gradient]") {
  const int N = 133;
  const sh_model<double> model = deep_model(2026.0);
  const double h = 2.0;  // [m]: near the minimum of h^2/6 B''' + 4 N eps S / h at the surface
  for (const Vector3<double>& p : fast_path_points(12)) {
    const double r = p.norm();
    // A central difference of field_E along e_k errs by h^2/6 max|d^3 B/dx_k^3| (Taylor, the
    // maximum over r - h and beyond bounded by degree_bound_T of order 3 at r - h) plus the
    // rounding of two syntheses, 2 x 4 N eps S / (2h).
    const double trunc = h * h / 6 * degree_bound_T(model, r - h, 3);
    const double round = 2 * 4 * N * eps * degree_bound_T(model, r - h) / (2 * h);
    const field_and_gradient<double> fg = model.field_and_gradient_E(p);
    REQUIRE(fg.G_E.allFinite());
    // Its B: the same sums one degree deeper (4 N eps each of the bound).
    CHECK((fg.B_E - model.field_E(p)).cwiseAbs().maxCoeff() <=
          8.0 * N * eps * degree_bound_T(model, r));
    for (int k = 0; k < 3; ++k) {
      Vector3<double> d = Vector3<double>::Zero();
      d[k] = h;
      const Vector3<double> cd = (model.field_E(p + d) - model.field_E(p - d)) / (2 * h);
      for (int i = 0; i < 3; ++i) CHECK(std::fabs(fg.G_E(i, k) - cd[i]) <= trunc + round);
    }
  }
}

TEST_CASE("degree 133 secular variation: the slope of the field in time, poles included",
          "[sh_model][sv]") {
  const int N = 133;
  const double t = 2027.25, dt = 0.5;
  const sh_model<double> m = deep_model(t), lo = deep_model(t - dt), hi = deep_model(t + dt);
  for (const Vector3<double>& p : fast_path_points(12)) {
    // One epoch plus a linear SV: the central difference is exact but for rounding, each field
    // within 4 N eps of its degree bound plus eps of it for the coefficients' g0 + dt g' (the
    // larger model's bound for both), over 2 dt.
    const double S = std::max(degree_bound_T(lo, p.norm()), degree_bound_T(hi, p.norm()));
    const double tol = 2 * (4 * N + 1) * eps * S / (2 * dt);
    const Vector3<double> rate = m.field_and_rate_E(p).dB_dt_E;
    REQUIRE(rate.allFinite());
    const Vector3<double> diff = (hi.field_E(p) - lo.field_E(p)) / (2 * dt);
    CHECK((rate - diff).cwiseAbs().maxCoeff() <= tol);
  }
}

// The fast paths are noexcept (docs/style.md point 10), checked on declval arguments.
namespace {
using M = sh_model<double>;
#define DIPOLE_M std::declval<const M&>()
#define DIPOLE_P std::declval<double*>()
#define DIPOLE_D std::declval<const double&>()
static_assert(noexcept(DIPOLE_M.field_E_batch(1, DIPOLE_P, DIPOLE_P, DIPOLE_P, DIPOLE_P, DIPOLE_P,
                                              DIPOLE_P)));
static_assert(noexcept(DIPOLE_M.field_and_rate_E_batch(1, DIPOLE_P, DIPOLE_P, DIPOLE_P, DIPOLE_P,
                                                       DIPOLE_P, DIPOLE_P, DIPOLE_P, DIPOLE_P,
                                                       DIPOLE_P)));
static_assert(noexcept(DIPOLE_M.field_circle_E(DIPOLE_D, DIPOLE_D, 1, DIPOLE_P, DIPOLE_P, DIPOLE_P,
                                               DIPOLE_P, DIPOLE_P)));
static_assert(noexcept(DIPOLE_M.field_and_rate_circle_E(DIPOLE_D, DIPOLE_D, 1, DIPOLE_P, DIPOLE_P,
                                                        DIPOLE_P, DIPOLE_P, DIPOLE_P, DIPOLE_P,
                                                        DIPOLE_P, DIPOLE_P)));
static_assert(noexcept(DIPOLE_M.field_and_gradient_E(std::declval<const Vector3<double>&>())));
#undef DIPOLE_M
#undef DIPOLE_P
#undef DIPOLE_D
}  // namespace
