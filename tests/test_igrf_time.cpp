// The time rule (docs/igrf-notes.md, "Time"): exact values at every epoch, continuity and the right
// slope on both sides of each epoch (the SV exactly from 2025.0 on), the validity range and its
// warning. Expected coefficients come from the text of data/igrf14coeffs.txt, read by the test's
// own parser (tests/support/igrf_table.hpp), not from the generated header.
#include <algorithm>
#include <cmath>
#include <limits>

#include "dipole/igrf.hpp"
#include "support/catch.hpp"
#include "support/igrf_table.hpp"

using namespace dipole;

namespace {

constexpr int first_epoch = 1900;
constexpr int last_epoch = 2025;

/// Slope [nT/yr] of a row just after epoch year T (the 5-year difference, or the SV from 2025).
long double slope_after(const test::igrf_table_row& row, int T) {
  const auto k = static_cast<std::size_t>((T - first_epoch) / 5);
  if (T >= last_epoch) return row.sv_nT_per_year;
  return (row.values_nT[k + 1] - row.values_nT[k]) / 5.0L;
}
/// Slope [nT/yr] of a row just before epoch year T > 1900.
long double slope_before(const test::igrf_table_row& row, int T) {
  const auto k = static_cast<std::size_t>((T - first_epoch) / 5);
  return (row.values_nT[k] - row.values_nT[k - 1]) / 5.0L;
}

template <class S>
S coefficient_T(const igrf_model<S>& m, const test::igrf_table_row& row) {
  return row.kind == 'g' ? m.g_T(row.n, row.m) : m.h_T(row.n, row.m);
}

template <class S>
igrf_model<S> model_at(S year) {
  const auto built = make_igrf_model<S>(double(year));
  REQUIRE(built.ok());
  return built.value;
}

}  // namespace

TEMPLATE_TEST_CASE("at each epoch every coefficient is the table's value", "[igrf][time]", float,
                   double) {
  using S = TestType;
  const auto table = test::read_igrf_table();
  for (int T = first_epoch; T <= last_epoch; T += 5) {
    INFO("epoch " << T);
    const igrf_model<S> m = model_at<S>(static_cast<S>(T));
    for (const auto& [key, row] : table) {
      INFO(row.kind << " " << row.n << " " << row.m);
      const long double v_T =
          row.values_nT[static_cast<std::size_t>((T - first_epoch) / 5)] * 1e-9L;
      // The decimal value rounded to double, 1e-9 rounded to double, their product rounded
      // (a float model rounds that once more, by less than its own u): 3 u = 1.5 eps.
      CHECK(std::abs(static_cast<long double>(coefficient_T(m, row)) - v_T) <=
            1.5L * static_cast<long double>(std::numeric_limits<S>::epsilon()) * std::abs(v_T));
    }
  }
}

TEMPLATE_TEST_CASE("both sides of every epoch: continuous, with the right slope", "[igrf][time]",
                   float, double) {
  // Catches a jump at an epoch, the SV applied across the wrong interval and a wrong factor 5.
  using S = TestType;
  const auto table = test::read_igrf_table();
  // delta is exact in S next to the epochs (a multiple of the ulp of 2035 in both types).
  const S delta = std::is_same_v<S, float> ? S(0.25) : S(1.0 / 1024.0);
  for (int T = first_epoch; T <= last_epoch; T += 5) {
    INFO("epoch " << T);
    const igrf_model<S> at = model_at<S>(static_cast<S>(T));
    const igrf_model<S> after = model_at<S>(static_cast<S>(T) + delta);
    const igrf_model<S> before = T > first_epoch ? model_at<S>(static_cast<S>(T) - delta) : at;
    for (const auto& [key, row] : table) {
      INFO(row.kind << " " << row.n << " " << row.m);
      const long double v = static_cast<long double>(coefficient_T(at, row));
      // Each coefficient is rounded once to S (|g| <= 31543 nT); the difference of two such,
      // over delta, errs by 2 ulp(|g|) / delta.
      const long double tol = 2.0L * static_cast<long double>(std::numeric_limits<S>::epsilon()) *
                              31543e-9L / static_cast<long double>(delta);
      const long double s_after = (static_cast<long double>(coefficient_T(after, row)) - v) /
                                  static_cast<long double>(delta);
      CHECK(std::abs(s_after - slope_after(row, T) * 1e-9L) <= tol);
      if (T > first_epoch) {
        const long double s_before = (v - static_cast<long double>(coefficient_T(before, row))) /
                                     static_cast<long double>(delta);
        CHECK(std::abs(s_before - slope_before(row, T) * 1e-9L) <= tol);
      }
    }
  }
}

TEST_CASE("the SV starts exactly at 2025.0, not before", "[igrf][time]") {
  // g10: 2020-2025 slope (-29350.0 + 29403.41)/5 = 10.682 nT/yr, SV 12.6 nT/yr (table).
  const double d = 1.0 / 1024.0;
  const double g_2025 = model_at(2025.0).g_T(1, 0);
  const double slope_before = (g_2025 - model_at(2025.0 - d).g_T(1, 0)) / d;
  const double slope_after = (model_at(2025.0 + d).g_T(1, 0) - g_2025) / d;
  // Each value rounds once or twice (<= 2 ulp(3e-5 T) = 6.8e-21 T) and the difference once more:
  // 3 ulp / d = 1.04e-17 T/yr, rounded up to 2e-17. The two slopes differ by 1.9e-9 T/yr.
  CHECK(std::abs(slope_before - 10.682e-9) <= 2e-17);
  CHECK(std::abs(slope_after - 12.6e-9) <= 2e-17);
  CHECK(std::abs(model_at(2030.0).g_T(1, 0) - (-29350.0 + 5 * 12.6) * 1e-9) <= 1e-20);
  CHECK(std::abs(model_at(2034.5).g_T(1, 0) - (-29350.0 + 9.5 * 12.6) * 1e-9) <= 1e-20);
}

TEST_CASE("between epochs the coefficients are the linear interpolation", "[igrf][time]") {
  const auto table = test::read_igrf_table();
  for (int T = first_epoch; T < last_epoch; T += 5) {
    for (const double frac : {0.1, 0.5, 0.77}) {
      const double t = T + 5.0 * frac;
      const igrf_model<double> m = model_at(t);
      const long double w = (static_cast<long double>(t) - T) / 5.0L;
      for (const auto& [key, row] : table) {
        const auto k = static_cast<std::size_t>((T - first_epoch) / 5);
        const long double v =
            (row.values_nT[k] + w * (row.values_nT[k + 1] - row.values_nT[k])) * 1e-9L;
        // v0 + w (v1 - v0) in double from v0, v1 each within 3 u (see above), w within u, and
        // three more roundings: < 11 u = 5.5 eps of the larger |v|; 6 eps.
        const long double vmax =
            std::max(std::abs(row.values_nT[k]), std::abs(row.values_nT[k + 1])) * 1e-9L;
        CHECK(std::abs(static_cast<long double>(coefficient_T(m, row)) - v) <=
              6.0L * static_cast<long double>(std::numeric_limits<double>::epsilon()) * vmax);
      }
    }
  }
}

TEST_CASE("degrees 11-13 are zero before 2000 and ramp in over 1995-2000", "[igrf][time]") {
  // Table: g 11 0 is 0 up to 1995.0 and 2.7 nT at 2000.0.
  CHECK(model_at(1994.9).g_T(11, 0) == 0.0);
  CHECK(model_at(1995.0).g_T(11, 0) == 0.0);
  CHECK(std::abs(model_at(1997.5).g_T(11, 0) - 1.35e-9) <= 1e-24);
  // So before 1995 the degree-10 and degree-13 models give the same field, bit for bit (the
  // extra terms have zero weights).
  const auto m10 = make_igrf_model<double>(1990.0, 10).value;
  const auto m13 = make_igrf_model<double>(1990.0, 13).value;
  const Eigen::Vector3d r(4.1e6, -3.3e6, 3.9e6);
  CHECK(m10.field_E(r) == m13.field_E(r));
}

TEMPLATE_TEST_CASE("decimal years outside [1900, 2035] fail, and after 2030 a warning",
                   "[igrf][time]", float, double) {
  using S = TestType;
  const S inf = std::numeric_limits<S>::infinity();
  struct expectation {
    S year;
    igrf_problem problem;
    bool warning;
  };
  const expectation cases[] = {
      {S(1900), igrf_problem::none, false},
      {S(1899.99), igrf_problem::year_out_of_range, false},
      {S(-1e30), igrf_problem::year_out_of_range, false},
      {S(2029.75), igrf_problem::none, false},
      {S(2030), igrf_problem::none, false},
      {S(2030.25), igrf_problem::none, true},
      {S(2035), igrf_problem::none, true},
      {S(2035.01), igrf_problem::year_out_of_range, false},
      {inf, igrf_problem::year_not_finite, false},
      {-inf, igrf_problem::year_not_finite, false},
      {std::numeric_limits<S>::quiet_NaN(), igrf_problem::year_not_finite, false},
  };
  for (const expectation& c : cases) {
    INFO("year " << c.year);
    const auto built = make_igrf_model<S>(double(c.year));
    CHECK(built.status().problem == c.problem);
    CHECK(built.status().extrapolation_warning == c.warning);
    CHECK(built.value.status().problem == c.problem);
    const Vector3<S> B = built.value.field_E(Vector3<S>(S(7e6), S(0), S(0)));
    if (c.problem == igrf_problem::none) {
      CHECK(B.allFinite());
    } else {
      CHECK(B.array().isNaN().all());  // a failed model cannot be used by mistake
      CHECK(std::isnan(built.value.g_T(1, 0)));
    }
  }
}

TEMPLATE_TEST_CASE("max_degree outside [1, 13] fails", "[igrf][time]", float, double) {
  using S = TestType;
  for (const int N : {-1, 0, 14, 100}) {
    const auto built = make_igrf_model<S>(2020.0, N);
    CHECK(built.status().problem == igrf_problem::degree_out_of_range);
  }
  for (int N = 1; N <= 13; ++N) {
    const auto built = make_igrf_model<S>(2020.0, N);
    REQUIRE(built.ok());
    CHECK(built.value.max_degree() == N);
    CHECK(built.value.g_T(N, 0) != S(0));
    CHECK(built.value.g_T(N + 1, 0) == S(0));  // truncated
  }
  // The allowed range comes from the set, not from the message text.
  CHECK(allowed_degrees(igrf14).min_degree == 1);
  CHECK(allowed_degrees(igrf14).max_degree == 13);
  CHECK(std::string(to_string(igrf_problem::degree_out_of_range)).find("13") == std::string::npos);
  CHECK(std::string(make_igrf_model<S>(2000.0).value.set_name()) == "igrf14");
}
