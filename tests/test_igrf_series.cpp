// igrf_series (every epoch folded once, then interpolated) is the fast path of rebuild() (fold
// the interpolated coefficients): the two give the same model, to rounding, on both sides of
// every epoch and in the SV span, for float and double (docs/style.md, point 9).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "dipole/igrf.hpp"
#include "dipole/wmm2025.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/random_igrf_inputs.hpp"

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
    const igrf_status st = series->model_at(double(t), fast);
    REQUIRE(st.ok());
    const auto slow = make_igrf_model<S>(double(t));
    REQUIRE(slow.ok());
    CHECK(st.extrapolation_warning == slow.status().extrapolation_warning);
    CHECK(fast.decimal_year() == double(t));  // the year is kept as a double
    // g interpolated in S from two rounded epoch values, against g interpolated in double and
    // rounded once: a few roundings, 4 eps.
    CHECK(std::abs(fast.g_T(1, 0) - slow.value.g_T(1, 0)) <=
          S(4) * std::numeric_limits<S>::epsilon() * std::abs(slow.value.g_T(1, 0)));
    const bool at_epoch = t <= S(2025) && std::fmod(t, S(5)) == S(0);
    for (const Vector3<S>& r : r_E) {
      const Vector3<S> B = slow.value.field_E(r);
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
  CHECK(series->model_at(1899.5, m).problem == igrf_problem::year_out_of_range);
  CHECK(std::isnan(m.field_E(Vector3<S>(S(7e6), S(0), S(0)))[0]));
  CHECK(series->model_at(std::numeric_limits<double>::quiet_NaN(), m).problem ==
        igrf_problem::year_not_finite);
  CHECK(series->model_at(2031.0, m).extrapolation_warning);
  CHECK(m.max_degree() == 8);
  CHECK(m.g_T(9, 0) == S(0));
  CHECK(m.g_T(8, 0) != S(0));
  CHECK(std::make_unique<igrf_series<S>>(14)->status().problem ==
        igrf_problem::degree_out_of_range);
}

namespace {

// Decimal years over all of `set`'s span: every epoch instant and 1e-7 yr either side, the end
// of the span (the SV extrapolation band's end for igrf14), then n_random uniform draws.
std::vector<double> years_over(const igrf_coefficient_set& set, std::mt19937_64& rng,
                               int n_random) {
  std::vector<double> years;
  for (int k = 0; k < set.num_epochs; ++k) {
    const double T = set.first_year() + double(set.epoch_step_years) * k;
    years.push_back(T);
    if (k > 0) years.push_back(T - 1e-7);
    years.push_back(T + 1e-7);
  }
  years.push_back(set.valid_until_year);
  std::uniform_real_distribution<double> u(set.first_year(), set.valid_until_year);
  for (int k = 0; k < n_random; ++k) years.push_back(u(rng));
  return years;
}

}  // namespace

TEMPLATE_TEST_CASE("the series' field equals the field of its model at any year and point",
                   "[igrf][series]", float, double) {
  using S = TestType;
  const S eps = std::numeric_limits<S>::epsilon();
  for (const igrf_coefficient_set* set : {&igrf14, &wmm2025}) {
    INFO(set->name);
    const auto series = std::make_unique<igrf_series<S>>(*set);
    REQUIRE(series->status().ok());
    const auto model = std::make_unique<igrf_derivative_model<S>>();
    const auto start = std::make_unique<igrf_model<S>>();
    const auto end = std::make_unique<igrf_model<S>>();
    std::mt19937_64 rng(23);
    int epochs_seen = 0, sv_seen = 0, warned_seen = 0;
    for (const double t : years_over(*set, rng, 120)) {
      INFO("year " << t);
      REQUIRE(series->model_at(t, *model, {true, false}).ok());
      REQUIRE(series->status_at(t).extrapolation_warning == model->status().extrapolation_warning);
      const igrf_time_point when(*set, static_cast<long double>(t));
      // The fields of the segment's two ends: the scale of the sums the series weighs.
      const double T_k = set->first_year() + double(set->epoch_step_years) * when.column;
      REQUIRE(series->model_at(T_k, *start).ok());
      REQUIRE(series->model_at(when.use_sv ? t : T_k + double(set->epoch_step_years), *end).ok());
      epochs_seen += when.weight == 0.0L;
      sv_seen += when.use_sv;
      warned_seen += model->status().extrapolation_warning;
      for (int k = 0; k < 20; ++k) {
        const Vector3<S> r = test::random_pole_rich_point(rng, k).cast<S>();
        const Vector3<S> B = model->model().field_E(r);
        const igrf_field_and_sv<S> f = series->field_and_sv_E(t, r);
        CHECK(series->field_E(t, r) == f.B_E);  // one code path
        const Vector3<S> sv = model->secular_variation_E_T_per_yr(r);
        if (when.weight == 0.0L) {
          CHECK(f.B_E == B);  // w = 0: the sum of column a alone, the model's weights, bit for bit
        } else {
          // The model's B errs by igrf_synthesis_rel |B|; the series' sums S(a), S(b) (or the
          // rate's, whose dt S(rate) is the segment's change) each by igrf_synthesis_rel of their
          // field, weighted (1 - w) and w, plus 3 roundings of the combination: two syntheses'
          // bound and 8 eps, relative to the largest of the three fields.
          const S scale = std::max({B.norm(), start->field_E(r).norm(), end->field_E(r).norm()});
          CHECK((f.B_E - B).norm() <= (test::igrf_two_syntheses_rel<S> + S(8) * eps) * scale);
        }
        if (when.use_sv || std::is_same_v<S, float>) {
          // The same rate column (the SV, or float's slope folded in double), the same sum.
          CHECK(f.dB_E_dt_T_per_yr == sv);
        } else {
          // (S(b) - S(a))/step against the sum of the folded slope (b - a)/step: each side's
          // error is a synthesis' of a field |B| over one step, igrf_synthesis_rel |B| / step,
          // and the slope's weights were rounded from differences of |B|-sized weights.
          const S scale = std::max(start->field_E(r).norm(), end->field_E(r).norm());
          CHECK((f.dB_E_dt_T_per_yr - sv).norm() <=
                (test::igrf_two_syntheses_rel<S> + S(8) * eps) * scale / S(set->epoch_step_years));
        }
      }
    }
    CHECK(epochs_seen == set->num_epochs);  // every epoch instant hit exactly
    CHECK(sv_seen > 0);
    if (set->warn_after_year < set->valid_until_year) CHECK(warned_seen > 0);
  }
}

TEMPLATE_TEST_CASE("the series' field is NaN where model_at fails", "[igrf][series]", float,
                   double) {
  using S = TestType;
  const Vector3<S> r(S(4.1e6), S(-3.3e6), S(3.9e6));
  const auto nan_field = [&](const auto& series, double t) {
    const igrf_field_and_sv<S> f = series.field_and_sv_E(t, r);
    return series.field_E(t, r).array().isNaN().all() && f.B_E.array().isNaN().all() &&
           f.dB_E_dt_T_per_yr.array().isNaN().all();
  };
  const auto series = std::make_unique<igrf_series<S>>(8);
  REQUIRE(series->status().ok());
  igrf_model<S> m;
  for (const double t : {1899.5, 2035.5, std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity()}) {
    INFO("year " << t);
    CHECK(series->status_at(t).problem == series->model_at(t, m).problem);
    CHECK(!series->status_at(t).ok());
    CHECK(nan_field(*series, t));
  }
  CHECK(series->status_at(1899.5).problem == igrf_problem::year_out_of_range);
  CHECK(!nan_field(*series, 1900.0));  // the first accepted year has a field
  CHECK(!nan_field(*series, 2035.0));  // and the last
  // WMM2025 accepts 2025.0-2030.0 only.
  const auto wmm = std::make_unique<igrf_series<S>>(wmm2025);
  CHECK(nan_field(*wmm, 2024.99));
  CHECK(nan_field(*wmm, 2030.01));
  CHECK(!nan_field(*wmm, 2030.0));
  // A series that failed to fold: a degree the set does not have, too many epochs for Columns.
  const auto bad_degree = std::make_unique<igrf_series<S>>(14);
  CHECK(bad_degree->status_at(2020.0).problem == igrf_problem::degree_out_of_range);
  CHECK(nan_field(*bad_degree, 2020.0));
  const auto too_few_columns = std::make_unique<igrf_series<S, 3>>(igrf14);
  CHECK(too_few_columns->status_at(2020.0).problem == igrf_problem::too_many_epochs);
  CHECK(nan_field(*too_few_columns, 2020.0));
}
