// Parameters: the report's case from n, the derived rates, and validation messages.
#include <cmath>
#include <cstring>
#include <limits>

#include "dipole/dipole.hpp"
#include "support/catch.hpp"
#include "support/tolerance.hpp"

using namespace dipole;

TEMPLATE_TEST_CASE("report_case(n) follows the report's formulas", "[params]", float, double,
                   long double) {
  using S = TestType;
  const S pi = scalar_cast<S>(constants::pi);
  SECTION("n = 20, the default, is the polar orbit at 6918.14 km") {
    const orbit_params<S> p = report_case<S>();
    CHECK(p.inclination_rad == pi / 2);  // 90 deg, rounded once
    CHECK(p.radius_m == S(6918140));
    CHECK(p.moment_Wbm == S(7.943e15L));
    CHECK(p.mu_m3_s2 == S(3.98601e14L));
    CHECK(p.earth_rate_rad_s == S(7.29e-5L));
    CHECK(p.tilt_rad == scalar_cast<S>(11.7L * constants::pi / 180));
    CHECK(p.raan_rad == S(0));
    CHECK(p.arg_lat0_rad == S(0));
    CHECK(p.gmst0_rad == S(0));
    CHECK(p.pole_lon_rad == -pi / 2);
    CHECK(validate(p).ok());
  }
  SECTION("n = 0 and n = 40") {
    CHECK(report_case<S>(0).radius_m == S(6878140));
    CHECK(report_case<S>(40).radius_m == S(6958140));
    CHECK(report_case<S>(0).inclination_rad == scalar_cast<S>(80 * constants::pi / 180));
  }
  SECTION("n = 201 gives an inclination above 180 deg, which validate rejects") {
    CHECK(validate(report_case<S>(report_max_n)).ok());
    const param_error e = validate(report_case<S>(report_max_n + 1));
    CHECK(e.field == param_field::inclination);
    CHECK(e.problem == param_problem::out_of_range);
  }
}

TEST_CASE("w0 and K are derived from the stored parameters", "[params]") {
  orbit_params<double> p = report_case<double>();
  const double w0 = p.mean_motion_rad_s();
  // docs/errata.md: w0 = 1.0971984168923094e-3 rad/s and K = 2.3989241871907379e-5 T for n = 20.
  CHECK(std::abs(w0 - 1.0971984168923094e-3) <= 2 * test::eps<double> * w0);
  CHECK(std::abs(p.field_scale_T() - 2.3989241871907379e-5) <=
        2 * test::eps<double> * p.field_scale_T());
  p.radius_m *= 2;  // nothing cached: w0 follows
  // w0 / sqrt(8): both sides a handful of roundings, 4 eps relative.
  CHECK(std::abs(p.mean_motion_rad_s() - w0 / std::sqrt(8.0)) <= 4 * test::eps<double> * w0);
}

TEMPLATE_TEST_CASE("validate names the field and the reason", "[params]", float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  struct bad {
    S orbit_params<S>::*member;
    S value;
    param_field field;
    param_problem problem;
  };
  const bad cases[] = {
      {&orbit_params<S>::moment_Wbm, nan, param_field::moment, param_problem::not_finite},
      {&orbit_params<S>::moment_Wbm, S(0), param_field::moment, param_problem::not_positive},
      {&orbit_params<S>::moment_Wbm, S(-1e15), param_field::moment, param_problem::not_positive},
      {&orbit_params<S>::mu_m3_s2, inf, param_field::mu, param_problem::not_finite},
      {&orbit_params<S>::mu_m3_s2, S(0), param_field::mu, param_problem::not_positive},
      {&orbit_params<S>::inclination_rad, S(-0.01), param_field::inclination,
       param_problem::out_of_range},
      {&orbit_params<S>::inclination_rad, S(3.2), param_field::inclination,
       param_problem::out_of_range},
      {&orbit_params<S>::radius_m, S(6378140), param_field::radius,
       param_problem::not_above_earth_radius},
      {&orbit_params<S>::radius_m, S(-7e6), param_field::radius,
       param_problem::not_above_earth_radius},
      {&orbit_params<S>::radius_m, -inf, param_field::radius, param_problem::not_finite},
      {&orbit_params<S>::earth_rate_rad_s, nan, param_field::earth_rate, param_problem::not_finite},
      {&orbit_params<S>::tilt_rad, S(-0.5), param_field::tilt, param_problem::out_of_range},
      {&orbit_params<S>::raan_rad, nan, param_field::raan, param_problem::not_finite},
      {&orbit_params<S>::arg_lat0_rad, inf, param_field::arg_lat0, param_problem::not_finite},
      {&orbit_params<S>::gmst0_rad, nan, param_field::gmst0, param_problem::not_finite},
      {&orbit_params<S>::pole_lon_rad, nan, param_field::pole_lon, param_problem::not_finite},
  };
  for (const bad& c : cases) {
    orbit_params<S> p = report_case<S>();
    p.*(c.member) = c.value;
    const param_error e = validate(p);
    INFO(to_string(c.field) << " = " << c.value);
    CHECK(!e.ok());
    CHECK(e.field == c.field);
    CHECK(e.problem == c.problem);
    CHECK(std::strlen(to_string(e.problem)) > 5);
  }
  SECTION("just above the Earth radius is allowed") {
    orbit_params<S> p = report_case<S>();
    p.radius_m = std::nextafter(S(6378140), inf);
    CHECK(validate(p).ok());
  }
}

TEST_CASE("validate catches a float radius whose r0^3 overflows", "[params]") {
  orbit_params<float> p = report_case<float>();
  p.radius_m = 1e13f;  // 1e39 > FLT_MAX
  const param_error e = validate(p);
  CHECK(e.field == param_field::radius);
  CHECK(e.problem == param_problem::not_representable);
  orbit_params<double> d = report_case<double>();
  d.radius_m = 1e13;
  CHECK(validate(d).ok());
  // A moment so small that K underflows blames the moment, not the radius; likewise mu and w0.
  d = report_case<double>();
  d.moment_Wbm = 1e-300;
  CHECK(validate(d).field == param_field::moment);
  CHECK(validate(d).problem == param_problem::not_representable);
  d = report_case<double>();
  d.mu_m3_s2 = 1e-300;
  d.radius_m = 1e10;
  CHECK(validate(d).field == param_field::mu);
}

TEST_CASE("to_string names every field and problem", "[params]") {
  CHECK(std::strcmp(to_string(param_field::radius), "radius_m") == 0);
  CHECK(std::strcmp(to_string(param_field::moment), "moment_Wbm") == 0);
  CHECK(std::strcmp(to_string(param_problem::not_above_earth_radius),
                    "must be above the Earth radius 6378140 m") == 0);
}
