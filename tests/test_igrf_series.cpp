// igrf_series (every epoch folded once, then interpolated) is the fast path of rebuild() (fold
// the interpolated coefficients): the two give the same model, to rounding, on both sides of
// every epoch and in the SV span, for float and double (docs/style.md, point 9).
#include <cmath>
#include <memory>
#include <random>

#include "dipole/igrf.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"

using namespace dipole;

TEMPLATE_TEST_CASE("the series model equals the rebuilt model at any year", "[igrf][series]", float,
                   double) {
  using S = TestType;
  const auto series = std::make_unique<igrf_series<S>>();  // ~250 KB: not on the stack
  REQUIRE(series->status().ok());
  std::vector<S> years;
  const S d = std::is_same_v<S, float> ? S(0.25) : S(1.0 / 1024.0);
  for (int T = 1900; T <= 2025; T += 5) {
    years.push_back(S(T));
    if (T > 1900) years.push_back(S(T) - d);
    years.push_back(S(T) + d);
  }
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(1900.0, 2035.0);
  for (int k = 0; k < 200; ++k) years.push_back(S(u(rng)));
  years.push_back(S(2035));
  const Vector3<S> r_E[] = {Vector3<S>(S(4.1e6), S(-3.3e6), S(3.9e6)),
                            Vector3<S>(S(0), S(0), S(6.5e6)), Vector3<S>(S(2e7), S(1e7), S(-3e6))};
  igrf_model<S> fast;
  for (const S t : years) {
    INFO("year " << t);
    const igrf_status st = series->model_at(t, fast);
    REQUIRE(st.ok());
    const auto slow = make_igrf_model<S>(t);
    REQUIRE(slow.ok());
    CHECK(st.extrapolation_warning == slow.status().extrapolation_warning);
    CHECK(fast.decimal_year() == double(t));  // the year is kept as a double
    // g interpolated in S from two rounded epoch values, against g interpolated in double and
    // rounded once: a few roundings, 4 eps.
    CHECK(std::abs(fast.g_T(1, 0) - slow.model.g_T(1, 0)) <=
          S(4) * std::numeric_limits<S>::epsilon() * std::abs(slow.model.g_T(1, 0)));
    const bool at_epoch = t <= S(2025) && std::fmod(t, S(5)) == S(0);
    for (const Vector3<S>& r : r_E) {
      const Vector3<S> B = slow.model.field_E(r);
      if (at_epoch) {
        CHECK(fast.field_E(r) == B);  // w = 0: the same folded weights, bit for bit
      } else {
        // The weights differ by a few roundings of the interpolation; the sum maps them to
        // the field as a synthesis does.
        CHECK((fast.field_E(r) - B).norm() <= test::igrf_synthesis_rel<S> * B.norm());
      }
    }
  }
}

TEMPLATE_TEST_CASE("the series follows the same range rules", "[igrf][series]", float, double) {
  using S = TestType;
  const auto series = std::make_unique<igrf_series<S>>(8);
  REQUIRE(series->status().ok());
  CHECK(series->max_degree() == 8);
  igrf_model<S> m;
  CHECK(series->model_at(S(1899.5), m).problem == igrf_problem::year_out_of_range);
  CHECK(std::isnan(m.field_E(Vector3<S>(S(7e6), S(0), S(0)))[0]));
  CHECK(series->model_at(std::numeric_limits<S>::quiet_NaN(), m).problem ==
        igrf_problem::year_not_finite);
  CHECK(series->model_at(S(2031), m).extrapolation_warning);
  CHECK(m.max_degree() == 8);
  CHECK(m.g_T(9, 0) == S(0));
  CHECK(m.g_T(8, 0) != S(0));
  CHECK(std::make_unique<igrf_series<S>>(14)->status().problem ==
        igrf_problem::degree_out_of_range);
}
