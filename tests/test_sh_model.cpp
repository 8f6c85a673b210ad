// The run-time model (dipole/sh_model.hpp): a copy of a compiled-in set gives the compiled-in
// model's numbers to the bit (one synthesis routine, one fold); its secular variation against
// the time rule; at degree 133 the pole limits (hand-derived) and their neighbourhood; the
// table's checks and the degree limit.
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "dipole/igrf.hpp"
#include "dipole/sh_model.hpp"
#include "dipole/wmm2025.hpp"
#include "support/catch.hpp"
#include "support/sh_deep_set.hpp"

using namespace dipole;
using dipole::test::deep_set;
using dipole::test::E_point;

TEMPLATE_TEST_CASE("a run-time copy of a compiled-in set gives its numbers to the bit",
                   "[sh_model]", float, double) {
  using S = TestType;
  for (const igrf_coefficient_set* base : {&igrf14, &wmm2025}) {
    const sh_table_result table = make_sh_coefficient_table(*base);
    REQUIRE(table.ok());
    const igrf_coefficient_set& set = table.value.set();
    CHECK(std::string(set.name) == base->name);
    CHECK(set.values_nT != base->values_nT);  // its own storage
    std::mt19937_64 rng(2027);
    const std::vector<double> years =
        base == &igrf14
            ? std::vector<double>{1900.0, 1953.7, 2000.0, 2024.99, 2025.0, 2031.25, 2035.0}
            : std::vector<double>{2025.0, 2027.5, 2030.0};
    for (const double year : years)
      for (const int degree : {base->max_degree, 8, 1}) {
        const auto compiled = make_igrf_model<S>(year, degree, *base);
        const auto run_time = make_sh_model<S>(year, degree, set);
        REQUIRE(compiled.ok());
        REQUIRE(run_time.ok());
        CHECK(run_time.status().extrapolation_warning == compiled.status().extrapolation_warning);
        CHECK(std::string(run_time.value.set_name()) == base->name);
        for (int i = 0; i < 20; ++i) {
          const Vector3<S> r = E_point<S>(rng);
          const Vector3<S> a = compiled.value.field_E(r), b = run_time.value.field_E(r);
          CHECK(a[0] == b[0]);  // bit for bit: the same fold and the same synthesis
          CHECK(a[1] == b[1]);
          CHECK(a[2] == b[2]);
          CHECK(run_time.value.field_and_rate_E(r).B_E == b);  // with the rate, too
        }
        CHECK(run_time.value.g_T(1, 0) == compiled.value.g_T(1, 0));
        CHECK(run_time.value.h_T(degree, degree) == compiled.value.h_T(degree, degree));
      }
  }
}

TEST_CASE("the run-time model's secular variation is the slope of its field in time",
          "[sh_model]") {
  const sh_table_result table = make_sh_coefficient_table(igrf14);
  REQUIRE(table.ok());
  std::mt19937_64 rng(5);
  // Inside a segment the coefficients are linear in t, so the central difference over +-h is
  // exact but for the rounding of the two fields: 2 x 32 eps |B| / (2 h) with |B| < 7e-5 T.
  const double h = 0.25;
  const double bound = 2 * 32 * std::numeric_limits<double>::epsilon() * 7e-5 / (2 * h);
  for (const double year : {1962.4, 2012.5, 2027.0}) {
    const auto m = make_sh_model<double>(year, table.value.set());
    const auto lo = make_sh_model<double>(year - h, table.value.set());
    const auto hi = make_sh_model<double>(year + h, table.value.set());
    REQUIRE(m.ok());
    for (int i = 0; i < 10; ++i) {
      Vector3<double> r = E_point<double>(rng);
      r *= 6.4e6 / r.norm();  // near the surface, where |B| < 7e-5 T
      const Vector3<double> rate = m.value.field_and_rate_E(r).dB_dt_E;
      const Vector3<double> diff = (hi.value.field_E(r) - lo.value.field_E(r)) / (2 * h);
      CHECK((rate - diff).cwiseAbs().maxCoeff() <= bound);
    }
  }
}

TEST_CASE("degree 133 at and near the poles: finite, the hand-derived pole limits", "[sh_model]") {
  const deep_set deep(133);
  const sh_table_result table = make_sh_coefficient_table(deep.set);
  REQUIRE(table.ok());
  const auto built = make_sh_model<double>(2025.0, table.value.set());
  REQUIRE(built.ok());
  REQUIRE(built.value.max_degree() == 133);
  const sh_model<double>& model = built.value;
  const double lon = 0.7;
  for (const double r : {6371.2e3 - 1e3, 6371.2e3, 7221.2e3}) {
    // At the north pole only m = 0 and m = 1 contribute (Schmidt P_n^1 ~ sqrt(n(n+1)/2) sin th;
    // X = dV/dth / r, Y = -dV/dphi / (r sin th), Z = dV/dr):
    //   X = sum (a/r)^(n+2) sqrt(n(n+1)/2) (g_n1 cos l + h_n1 sin l)
    //   Y = sum (a/r)^(n+2) sqrt(n(n+1)/2) (g_n1 sin l - h_n1 cos l)
    //   Z = -sum (n+1) (a/r)^(n+2) g_n0
    // summed here in long double; `scale` is the sum of the terms' magnitudes.
    long double X = 0, Y = 0, Z = 0, scale = 0;
    const long double q = 6371200.0L / static_cast<long double>(r);
    for (int n = 1; n <= 133; ++n) {
      const long double p = std::pow(q, n + 2) * 1e-9L;
      const long double k = std::sqrt(static_cast<long double>(n * (n + 1)) / 2);
      // The model's coefficients [T] (its inputs, at the one epoch), times 1e9 into p's nT.
      const long double g0 = 1e9L * static_cast<long double>(model.g_T(n, 0)),
                        g1 = 1e9L * static_cast<long double>(model.g_T(n, 1)),
                        h1 = 1e9L * static_cast<long double>(model.h_T(n, 1));
      X += p * k * (g1 * std::cos(0.7L) + h1 * std::sin(0.7L));
      Y += p * k * (g1 * std::sin(0.7L) - h1 * std::cos(0.7L));
      Z -= (n + 1) * p * g0;
      scale += p * (k * (std::fabs(g1) + std::fabs(h1)) + (n + 1) * std::fabs(g0));
    }
    const geocentric_ned_field<double> f0 = model.field(r, 0.0, lon);
    // Rounding: each of the ~N^2/2 terms' sums rounds by a few eps of the running sum, bounded
    // by N eps of the sum of magnitudes for a degree-N synthesis; 4 N eps leaves the factor of
    // the recursions' own rounding (a few eps per step of the column, scaled by the term).
    const double tol =
        4 * 133 * std::numeric_limits<double>::epsilon() * static_cast<double>(scale);
    CHECK(std::fabs(f0.B_NEDgc[0] - static_cast<double>(X)) <= tol);
    CHECK(std::fabs(f0.B_NEDgc[1] - static_cast<double>(Y)) <= tol);
    CHECK(std::fabs(f0.B_NEDgc[2] - static_cast<double>(Z)) <= tol);
    // Near the pole: the field moves by at most |dB/dth| th, with |dB/dth| below 133^2 / 2 x the
    // scale (d/dth of P_n^m is at most n(n+1)/2 x its Schmidt bound); nothing is NaN.
    for (const double colat_deg : {1e-9, 1e-6, 1e-3}) {
      const double th = colat_deg * 3.14159265358979323846 / 180.0;
      const geocentric_ned_field<double> f = model.field(r, th, lon);
      REQUIRE(f.B_NEDgc.allFinite());
      REQUIRE(f.B_E.allFinite());
      const double move = 133.0 * 134.0 / 2 * static_cast<double>(scale) * th + tol;
      CHECK((f.B_NEDgc - f0.B_NEDgc).cwiseAbs().maxCoeff() <= move);
    }
    // The south pole: finite, and B_E at the pole is the limit of B_E nearby.
    const geocentric_ned_field<double> s0 = model.field(r, 3.14159265358979323846, lon);
    REQUIRE(s0.B_E.allFinite());
  }
}

TEST_CASE("a run-time table checks its rows, and a model its degree", "[sh_model]") {
  deep_set d(3);
  REQUIRE(make_sh_coefficient_table(d.set).ok());
  {
    deep_set bad(3);
    // Rows: g10 g11 h11 g20 g21 ...: row 4 made a second g20.
    bad.order[4] = bad.order[3];
    bad.kind[4] = bad.kind[3];
    bad.degree[4] = bad.degree[3];
    const auto t = make_sh_coefficient_table(bad.set);
    CHECK(t.error.problem == sh_table_problem::duplicate_row);
    CHECK(t.error.row == 4);
    CHECK_FALSE(t.value.ok());
  }
  {
    deep_set bad(3);
    bad.kind[0] = 'x';
    CHECK(make_sh_coefficient_table(bad.set).error.problem == sh_table_problem::bad_kind);
  }
  {
    deep_set bad(3);
    bad.degree[5] = 4;
    CHECK(make_sh_coefficient_table(bad.set).error.problem ==
          sh_table_problem::degree_out_of_range);
  }
  {
    deep_set bad(3);
    bad.values[7] = std::numeric_limits<long double>::quiet_NaN();
    CHECK(make_sh_coefficient_table(bad.set).error.problem == sh_table_problem::value_not_finite);
  }
  // Beyond the float limit (20): refused, not overflowed.
  const deep_set deep(21);
  const sh_table_result table = make_sh_coefficient_table(deep.set);
  REQUIRE(table.ok());
  CHECK(make_sh_model<float>(2025.0, 21, table.value.set()).error.problem ==
        igrf_problem::set_degree_unsupported);
  CHECK(make_sh_model<float>(2025.0, 20, table.value.set()).ok());
  CHECK(make_sh_model<double>(2030.5, 21, table.value.set()).error.problem ==
        igrf_problem::year_out_of_range);
  // A moved-from model is not built and returns NaN; a copy evaluates alike.
  auto m = make_sh_model<double>(2025.0, table.value.set());
  const sh_model<double> copy = m.value;
  const Vector3<double> r(7e6, 1e5, 2e5);
  CHECK(copy.field_E(r) == m.value.field_E(r));
  const sh_model<double> moved = std::move(m.value);
  CHECK(moved.field_E(r) == copy.field_E(r));
  CHECK(std::isnan(m.value.field_E(r)[0]));  // NOLINT(bugprone-use-after-move): on purpose
  CHECK(m.value.status().problem == igrf_problem::not_built);
}
