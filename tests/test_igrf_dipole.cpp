// The dipole limit: the degree-1 model equals the vector dipole built from g10, g11, h11,
// computed here from the table's printed values (data/igrf14coeffs.txt, rows g 1 0, g 1 1,
// h 1 1) and the closed formula B = (a/r)^3 [3 (m.r_hat) r_hat - m], m = (g11, h11, g10)
// (docs/igrf-notes.md, "The dipole terms"); and the epoch dipole's numbers.
#include <cmath>
#include <random>

#include "dipole/epoch_dipole.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/params.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"

using namespace dipole;

namespace {

struct dipole_terms {
  double year;
  long double g10, g11, h11;  // nT, worked out by hand from the table's text
};

// 2025.0 as printed; 2027.5 = 2025.0 + 2.5 SV (SV 12.6, 10.0, -21.5 nT/yr); 2012.5 = the mean
// of 2010.0 (-29496.57, -1586.42, 4944.26) and 2015.0 (-29441.46, -1501.77, 4795.99);
// 1900.0 as printed; 1947.0 = 1945.0 + 0.4 (1950.0 - 1945.0) with 1945 (-30594, -2285, 5810) and
// 1950 (-30554, -2250, 5815).
const dipole_terms cases[] = {
    {2025.0, -29350.0L, -1410.3L, 4545.5L},       {2027.5, -29318.5L, -1385.3L, 4491.75L},
    {2012.5, -29469.015L, -1544.095L, 4870.125L}, {1900.0, -31543.0L, -2298.0L, 5922.0L},
    {1947.0, -30578.0L, -2271.0L, 5812.0L},
};

constexpr long double a_m = 6371200.0L;  // IGRF reference radius

Eigen::Matrix<long double, 3, 1> dipole_field_T(const dipole_terms& c,
                                                const Eigen::Matrix<long double, 3, 1>& r) {
  const Eigen::Matrix<long double, 3, 1> m_T(c.g11 * 1e-9L, c.h11 * 1e-9L, c.g10 * 1e-9L);
  const long double rn = r.norm();
  const Eigen::Matrix<long double, 3, 1> rh = r / rn;
  const long double k = std::pow(a_m / rn, 3.0L);
  return k * (3.0L * m_T.dot(rh) * rh - m_T);
}

}  // namespace

TEMPLATE_TEST_CASE("degree 1 equals the vector dipole from g10, g11, h11", "[igrf][dipole]", float,
                   double) {
  using S = TestType;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const dipole_terms& c : cases) {
    INFO("year " << c.year);
    const auto model = make_igrf_model<S>(double(static_cast<S>(c.year)), 1);
    REQUIRE(model.ok());
    const auto ed = make_epoch_dipole<S>(double(static_cast<S>(c.year)));
    REQUIRE(ed.ok());
    for (int k = 0; k < 200; ++k) {
      // Random directions (the poles included) and radii from a to 7 a.
      Vector3<S> r(S(u(rng)), S(u(rng)), S(u(rng)));
      if (k == 0) r = Vector3<S>(S(0), S(0), S(1));
      if (k == 1) r = Vector3<S>(S(0), S(0), S(-1));
      r *= S(6371200.0 * (4.0 + 3.0 * u(rng))) / r.norm();
      const auto B_ref = dipole_field_T(c, r.template cast<long double>());
      const long double bound = static_cast<long double>(test::short_formula_rel<S>) * B_ref.norm();
      CHECK((model.value.field_E(r).template cast<long double>() - B_ref).norm() <= bound);
      CHECK((ed.value.vector().field_E(r).template cast<long double>() - B_ref).norm() <= bound);
    }
  }
}

TEMPLATE_TEST_CASE("the epoch dipole of 2025.0: B0, Me, tilt and pole longitude", "[igrf][dipole]",
                   float, double) {
  using S = TestType;
  const auto ed = make_epoch_dipole<S>(2025.0);
  REQUIRE(ed.ok());
  const epoch_dipole<S>& d = ed.value;
  // Published rounded values (data/PROVENANCE.md and docs/igrf-notes.md): |g1| = 29733.4 nT,
  // Me = 7.69e15 Wb m, tilt 9.21 deg, pole at 72.76 deg W; each within half its last digit.
  CHECK(std::abs(double(d.B0_T) * 1e9 - 29733.4) <= 0.05);
  CHECK(std::abs(double(d.moment_Wbm) - 7.69e15) <= 0.005e15);
  CHECK(std::abs(double(d.tilt_rad) * 180.0 / double(constants::pi) - 9.21) <= 0.005);
  CHECK(std::abs(double(d.pole_lon_rad) * 180.0 / double(constants::pi) + 72.76) <= 0.005);
  // The same from the formulas, in long double from the printed coefficients.
  const long double g10 = -29350.0L, g11 = -1410.3L, h11 = 4545.5L;
  const long double B0 = std::sqrt(g10 * g10 + g11 * g11 + h11 * h11) * 1e-9L;
  const long double rel = 4.0L * static_cast<long double>(std::numeric_limits<S>::epsilon());
  CHECK(std::abs(static_cast<long double>(d.B0_T) - B0) <= rel * B0);
  CHECK(std::abs(static_cast<long double>(d.moment_Wbm) - B0 * a_m * a_m * a_m) <=
        rel * B0 * a_m * a_m * a_m);
  CHECK(std::abs(static_cast<long double>(d.tilt_rad) - std::acos(-g10 * 1e-9L / B0)) <= rel);
  CHECK(std::abs(static_cast<long double>(d.pole_lon_rad) - std::atan2(-h11, -g11)) <= rel);
  // The moment points into the southern hemisphere, and away from the boreal pole.
  CHECK(d.m_hat_E()[2] < S(0));
  CHECK(std::abs(d.m_hat_E().norm() - S(1)) <= S(2) * std::numeric_limits<S>::epsilon());
}

TEMPLATE_TEST_CASE("the epoch dipole fills orbit_params and keeps the rest", "[igrf][dipole]",
                   float, double) {
  using S = TestType;
  const auto ed = make_epoch_dipole<S>(2025.0);
  const orbit_params<S> report = report_case<S>(20);
  const orbit_params<S> p = ed.value.apply_to(report);
  CHECK(p.moment_Wbm == ed.value.moment_Wbm);
  CHECK(p.tilt_rad == ed.value.tilt_rad);
  CHECK(p.pole_lon_rad == ed.value.pole_lon_rad);
  CHECK(p.inclination_rad == report.inclination_rad);
  CHECK(p.radius_m == report.radius_m);
  CHECK(p.mu_m3_s2 == report.mu_m3_s2);
  CHECK(p.earth_rate_rad_s == report.earth_rate_rad_s);
  CHECK(p.raan_rad == report.raan_rad);
  CHECK(p.gmst0_rad == report.gmst0_rad);
  CHECK(validate(p).ok());
  // The 1970s report constant against the 2025 epoch: 7.943e15 vs 7.69e15 Wb m.
  CHECK(p.moment_Wbm < report.moment_Wbm);
}

TEMPLATE_TEST_CASE("the epoch dipole follows the time rule's range and warning", "[igrf][dipole]",
                   float, double) {
  using S = TestType;
  CHECK(make_epoch_dipole<S>(1899.5).status().problem == igrf_problem::year_out_of_range);
  CHECK(std::isnan(make_epoch_dipole<S>(1899.5).value.moment_Wbm));
  CHECK(make_epoch_dipole<S>(2035.5).status().problem == igrf_problem::year_out_of_range);
  CHECK(make_epoch_dipole<S>(std::numeric_limits<double>::quiet_NaN()).status().problem ==
        igrf_problem::year_not_finite);
  const auto late = make_epoch_dipole<S>(2031.0);
  CHECK(late.ok());
  CHECK(late.status().extrapolation_warning);
  CHECK_FALSE(make_epoch_dipole<S>(2030.0).status().extrapolation_warning);
}
