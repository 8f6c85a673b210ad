// The library's shape: one validating factory per model with ok()/status() and no conversion to
// bool, coefficient sets that carry every number an app states (so a WMM-style set is data
// only), decimal years kept as double, the epoch dipole as a vector_dipole, model_field_O for
// any Earth-fixed model, and the comparison's per-sample errors equal to its statistics.
#include <cmath>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#include "dipole/dipole.hpp"
#include "dipole/igrf_compare.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/tolerance.hpp"

using namespace dipole;

namespace {

// A one-epoch set with a linear SV, as WMM2025 is laid out: epoch 2025.0, valid 2025.0-2030.0,
// no warning band. Degree 1 only; made-up round numbers [nT, nT/yr] (not WMM's).
constexpr char one_epoch_kind[] = {'g', 'g', 'h'};
constexpr unsigned char one_epoch_degree[] = {1, 1, 1};
constexpr unsigned char one_epoch_order[] = {0, 1, 1};
constexpr long double one_epoch_values_nT[] = {-29000.0L, 8.0L, -1500.0L, 10.0L, 4500.0L, -20.0L};
constexpr igrf_coefficient_set one_epoch_set = {"test1",
                                                "TEST-1",
                                                1,
                                                3,
                                                1,
                                                2025,
                                                5,
                                                6371200.0L,
                                                2030.0,
                                                2030.0,
                                                2025.0,
                                                one_epoch_kind,
                                                one_epoch_degree,
                                                one_epoch_order,
                                                one_epoch_values_nT};

}  // namespace

TEST_CASE("param_error has ok() and no conversion to bool", "[params][api]") {
  STATIC_REQUIRE_FALSE(std::is_constructible_v<bool, param_error>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<param_error, bool>);
  STATIC_REQUIRE_FALSE(std::is_constructible_v<bool, igrf_status>);
  CHECK(validate(report_case<double>()).ok());
}

TEMPLATE_TEST_CASE("make_orbit_field_model validates, then builds the closed form", "[params][api]",
                   float, double) {
  using S = TestType;
  const orbit_params<S> p = report_case<S>();
  const orbit_field_model_result<S> good = make_orbit_field_model(p);
  REQUIRE(good.ok());
  CHECK(good.status().problem == param_problem::none);
  CHECK(good.value.field_O(S(123)) == orbit_field_model<S>(p).field_O(S(123)));  // same model
  orbit_params<S> bad = p;
  bad.radius_m = S(1e6);  // inside the Earth
  const orbit_field_model_result<S> r = make_orbit_field_model(bad);
  CHECK_FALSE(r.ok());
  CHECK(r.status().field == param_field::radius);
  CHECK(r.status().problem == param_problem::not_above_earth_radius);
}

TEST_CASE("igrf14 states its own numbers, and apps read them from the set", "[igrf][sets][api]") {
  CHECK(igrf14.max_degree == 13);
  CHECK(igrf14.first_epoch_year == 1900);
  CHECK(igrf14.valid_until_year == 2035.0);
  CHECK(igrf14.warn_after_year == 2030.0);
  CHECK(igrf14.default_epoch_year == 2025.0);
  const igrf_year_range y = allowed_years(igrf14);
  CHECK(y.first_year == 1900.0);
  CHECK(y.last_year == 2035.0);
  CHECK(allowed_degrees(igrf14).max_degree == 13);
  CHECK(make_igrf_model<double>(igrf14.default_epoch_year).value.max_degree() == 13);
}

TEMPLATE_TEST_CASE("a one-epoch set with a linear SV (WMM's layout) is data only",
                   "[igrf][sets][api]", float, double) {
  using S = TestType;
  const auto m = make_igrf_model<S>(2027.5, one_epoch_set);
  REQUIRE(m.ok());
  CHECK_FALSE(m.status().extrapolation_warning);
  CHECK(m.value.max_degree() == 1);
  // g10(2027.5) = -29000 + 2.5 * 8 nT, rounded once into S from the double evaluation:
  // half an ulp relative, 1 eps.
  const double g10 = (-29000.0 + 2.5 * 8.0) * 1e-9;
  CHECK(std::abs(double(m.value.g_T(1, 0)) - g10) <= double(test::eps<S>) * std::abs(g10));
  CHECK(make_igrf_model<S>(2030.0, one_epoch_set).ok());
  CHECK_FALSE(make_igrf_model<S>(2030.0, one_epoch_set).status().extrapolation_warning);
  CHECK(make_igrf_model<S>(2024.99, one_epoch_set).status().problem ==
        igrf_problem::year_out_of_range);
  CHECK(make_igrf_model<S>(2030.01, one_epoch_set).status().problem ==
        igrf_problem::year_out_of_range);
  CHECK(make_igrf_model<S>(2027.0, 2, one_epoch_set).status().problem ==
        igrf_problem::degree_out_of_range);
  // The series handles it with two columns (the epoch and the SV).
  const igrf_series<S, 2> series(one_epoch_set);
  REQUIRE(series.status().ok());
  igrf_model<S> from_series;
  REQUIRE(series.model_at(2027.5, from_series).ok());
  const Vector3<S> r(S(4e6), S(-3e6), S(5e6));
  // One interpolation of folded weights against the fold of interpolated coefficients.
  CHECK((from_series.field_E(r) - m.value.field_E(r)).norm() <=
        test::igrf_synthesis_rel<S> * m.value.field_E(r).norm());
  // The epoch dipole follows the same rules.
  CHECK(make_epoch_dipole<S>(2027.5, one_epoch_set).ok());
  CHECK_FALSE(make_epoch_dipole<S>(2031.0, one_epoch_set).ok());
}

TEMPLATE_TEST_CASE("each failure has its own problem code", "[igrf][api]", float, double) {
  using S = TestType;
  const igrf_model<S> never_built;
  CHECK(never_built.status().problem == igrf_problem::not_built);
  CHECK(std::isnan(never_built.field_E(Vector3<S>(S(7e6), S(0), S(0)))[0]));
  // igrf14 has 26 epochs: a series sized for fewer says so.
  const auto small = std::make_unique<igrf_series<S, 10>>();
  CHECK(small->status().problem == igrf_problem::too_many_epochs);
  // A set whose degree exceeds the synthesis' storage.
  igrf_coefficient_set too_deep = one_epoch_set;
  too_deep.max_degree = 14;
  CHECK(make_igrf_model<S>(2026.0, 1, too_deep).status().problem ==
        igrf_problem::set_degree_unsupported);
  CHECK(std::string(to_string(igrf_problem::not_built)) !=
        std::string(to_string(igrf_problem::year_not_finite)));
}

TEST_CASE("the decimal year stays a double in a float model", "[igrf][api]") {
  // 2024 + 1/8760 (one hour later) is not a float: a float year would round it to 2024.0001.
  const double year = 2024.0 + 1.0 / 8760.0;
  REQUIRE(double(float(year)) != year);
  CHECK(make_igrf_model<float>(year).value.decimal_year() == year);
  CHECK(make_epoch_dipole<float>(year).value.decimal_year == year);
  const auto series = std::make_unique<igrf_series<float>>();
  igrf_model<float> m;
  REQUIRE(series->model_at(year, m).ok());
  CHECK(m.decimal_year() == year);
}

TEMPLATE_TEST_CASE("the epoch dipole is a vector_dipole equal to the degree-1 model",
                   "[igrf][dipole][api]", float, double) {
  using S = TestType;
  const epoch_dipole_result<S> ed = make_epoch_dipole<S>(2025.0);
  REQUIRE(ed.ok());
  const vector_dipole<S> d = ed.value.vector();
  CHECK(d.moment_Wbm() == ed.value.moment_Wbm);
  // Pole angles through m_hat and atan2 against the direct atan2 of the coefficients: a few
  // roundings of unit-size numbers, 4 eps times pi.
  CHECK(std::abs(d.pole_colat_rad() - ed.value.tilt_rad) <= S(4) * test::eps<S> * S(3.2));
  CHECK(std::abs(d.pole_lon_rad() - ed.value.pole_lon_rad) <= S(4) * test::eps<S> * S(3.2));
  const auto deg1 = make_igrf_model<S>(2025.0, 1).value;
  for (const Vector3<S>& r : {Vector3<S>(S(7e6), S(0), S(0)), Vector3<S>(S(0), S(0), S(-7e6)),
                              Vector3<S>(S(3e6), S(-4e6), S(5e6))}) {
    const Vector3<S> B = deg1.field_E(r);
    // vector_dipole's bound 25 eps Me / r^3 <= 25 eps |B|, plus the degree-1 synthesis'
    // short formula (16 eps |B|) and m_hat's three roundings (2 eps): 43 eps |B|.
    CHECK((d.field_E(r) - B).norm() <= S(43) * test::eps<S> * B.norm());
  }
}

TEMPLATE_TEST_CASE("model_field_O takes any Earth-fixed model", "[frames][api]", float, double) {
  using S = TestType;
  const orbit_params<S> p = report_case<S>();
  const orbit_field_model<S> closed(p);
  const vector_dipole<S> d = vector_dipole<S>::from_params(p);
  const S K = p.field_scale_T(), w = p.mean_motion_rad_s() + p.earth_rate_rad_s;
  for (int k = 0; k <= 50; ++k) {
    const S t = S(97) * S(k);
    // Both are short formulas of the same rounded phases: twice the closed form's bound.
    CHECK((model_field_O(p, d, t) - closed.field_O(t)).norm() <=
          S(2) * test::field_bound_over_K<S>(w, t) * K);
  }
}

TEMPLATE_TEST_CASE("the comparison's per-sample errors make its statistics", "[igrf][compare][api]",
                   float, double) {
  using S = TestType;
  const orbit_params<S> p = report_case<S>();
  const auto igrf = make_igrf_model<S>(2025.0).value;
  std::vector<dipole_igrf_sample<S>> seen;
  const dipole_igrf_comparison<S> c = compare_dipole_igrf(
      p, igrf, S(5), S(20), 300, [&](const dipole_igrf_sample<S>& e) { seen.push_back(e); });
  REQUIRE(seen.size() == 300);
  CHECK(c.samples == 300);
  CHECK(seen.front().t_s == S(5));
  CHECK(seen.back().t_s == S(5) + S(299) * S(20));
  double sum2 = 0, max_angle = 0;
  for (const auto& e : seen) {
    sum2 += double(e.angle_rad) * double(e.angle_rad);
    max_angle = std::max(max_angle, double(e.angle_rad));
  }
  CHECK(double(c.max_angle_rad) == double(S(max_angle)));
  // The sum in double of the same squares in the same order; the rms differs by the rounding
  // of each sample's angle into S (1 ulp relative) and the root: 2 eps.
  CHECK(std::abs(double(c.rms_angle_rad) - std::sqrt(sum2 / 300)) <=
        2 * double(test::eps<S>) * double(c.rms_angle_rad));
  // And the sink-free overload gives the same statistics.
  CHECK(compare_dipole_igrf(p, igrf, S(5), S(20), 300).rms_angle_rad == c.rms_angle_rad);
}
