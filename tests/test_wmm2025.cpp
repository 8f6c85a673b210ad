// WMM2025 through the IGRF synthesis: the set's own numbers and time rule, then every row of
// NOAA's official test values (tests/data/wmm2025_testvalues_visible.txt, provenance in
// tests/data/PROVENANCE.md): geodetic WGS84 input, field, magnetic elements and their rates.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "dipole/igrf.hpp"
#include "dipole/magnetic_elements.hpp"
#include "dipole/params.hpp"
#include "dipole/wmm2025.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/wmm_test_values.hpp"

using namespace dipole;
using dipole::test::read_wmm_test_values;
using dipole::test::wmm_test_value;

namespace {

// NOAA's file (tests/data/PROVENANCE.md): an exact double synthesis reproduces X within
// 7.2e-4 nT and Y, Z within 2.2e-6 nT, so 1e-3 nT holds the printed values' own residue.
constexpr double field_nT = 1e-3;
// The rates: printed to 1e-6 nT/yr, reproduced within 1e-6 nT/yr; 1e-5 leaves the last digit.
constexpr double rate_nT_yr = 1e-5;
// D and I are printed to 0.01 deg: half a printed unit, plus 1e-9 deg for the decimal parse.
constexpr double angle_deg = 0.005 + 1e-9;
// dD/dt, dI/dt are printed to 1e-6 deg/yr; 1e-5 deg/yr leaves the last printed digit.
constexpr double angle_rate_deg_yr = 1e-5;

using dipole::test::numbers::deg_per_rad;
using dipole::test::numbers::nT;

/// a - b for angles in degrees, wrapped into [-180, 180] (D near +-180 deg).
double angle_difference_deg(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d < -180.0) d += 360.0;
  return d;
}

geodetic_ned_field<double> wmm_field(const wmm_test_value& p) {
  const auto built = make_igrf_model<double>(p.year, wmm2025);
  REQUIRE(built.ok());
  REQUIRE_FALSE(built.status().extrapolation_warning);
  return built.value.field_geodetic(
      {deg_to_rad<double>(p.lat_deg), deg_to_rad<double>(p.lon_deg), p.height_km * 1000.0});
}

}  // namespace

TEST_CASE("wmm2025 states its own numbers: degree 12, epoch 2025.0, valid 2025.0-2030.0",
          "[wmm][sets]") {
  CHECK(std::string(wmm2025.name) == "wmm2025");
  CHECK(std::string(wmm2025.display_name) == "WMM2025");
  CHECK(wmm2025.max_degree == 12);
  CHECK(wmm2025.num_rows == 12 * 14);  // sum over n = 1..12 of (2n + 1)
  CHECK(wmm2025.num_epochs == 1);
  CHECK(wmm2025.last_epoch_year() == 2025.0L);
  CHECK(wmm2025.reference_radius_m == 6371200.0L);
  const igrf_year_range y = allowed_years(wmm2025);
  CHECK(y.first_year == 2025.0);
  CHECK(y.last_year == 2030.0);
  CHECK(y.warn_after_year == y.last_year);  // no warning band
  CHECK(allowed_degrees(wmm2025).max_degree == 12);
  CHECK(wmm2025.default_epoch_year == 2025.0);
}

TEST_CASE("wmm2025 rejects years outside 2025.0-2030.0 and never warns inside", "[wmm][sets]") {
  for (const double t : {2025.0, 2027.3, 2030.0}) {
    const auto m = make_igrf_model<double>(t, wmm2025);
    CHECK(m.ok());
    CHECK_FALSE(m.status().extrapolation_warning);
    CHECK(m.value.max_degree() == 12);
    CHECK(std::string(m.value.set_name()) == "wmm2025");
  }
  for (const double t :
       {std::nextafter(2025.0, 0.0), std::nextafter(2030.0, 3000.0), 2035.0, 2020.0}) {
    const auto m = make_igrf_model<double>(t, wmm2025);
    CHECK(m.status().problem == igrf_problem::year_out_of_range);
    CHECK(std::isnan(m.value.field_E(Eigen::Vector3d(7e6, 0.0, 0.0))[0]));
  }
  CHECK(make_igrf_model<double>(2026.0, 13, wmm2025).status().problem ==
        igrf_problem::degree_out_of_range);
  CHECK(make_igrf_model<double>(2026.0, 0, wmm2025).status().problem ==
        igrf_problem::degree_out_of_range);
}

TEST_CASE("wmm2025's time rule is g(2025.0) + (t - 2025.0) dg/dt with one epoch", "[wmm][time]") {
  // NOAA's WMM2025.COF, first lines: g10 = -29351.8 nT, dg10/dt = 12.0 nT/yr;
  // g11 = -1410.8, 9.7; h11 = 4545.4, -21.5 (data/WMM2025.COF).
  // The model's long double value narrowed once, the expectation's 3 double roundings: 4 ulp
  // of 3e4 nT.
  const double tol_T = 4.0 * 29351.8e-9 * std::numeric_limits<double>::epsilon();
  const auto at = [](double t) { return make_igrf_model<double>(t, wmm2025).value; };
  CHECK(std::abs(at(2025.0).g_T(1, 0) - -29351.8e-9) <= tol_T);
  CHECK(std::abs(at(2027.5).g_T(1, 0) - (-29351.8 + 2.5 * 12.0) * 1e-9) <= tol_T);
  CHECK(std::abs(at(2030.0).g_T(1, 1) - (-1410.8 + 5.0 * 9.7) * 1e-9) <= tol_T);
  CHECK(std::abs(at(2026.25).h_T(1, 1) - (4545.4 - 1.25 * 21.5) * 1e-9) <= tol_T);
  // The series (folded once, for a year per point) agrees with the per-year build.
  const auto series = std::make_unique<igrf_series<double>>(wmm2025);
  REQUIRE(series->status().ok());
  igrf_model<double> m;
  REQUIRE(series->model_at(2028.7, m).ok());
  const Eigen::Vector3d r_E(4.1e6, -3.3e6, 4.9e6);
  const Eigen::Vector3d B = at(2028.7).field_E(r_E);
  // Two syntheses of the same degree-12 model, folded in two orders: 2 x 32 eps |B|.
  CHECK((m.field_E(r_E) - B).norm() <= 64.0 * std::numeric_limits<double>::epsilon() * B.norm());
  CHECK(series->model_at(2030.5, m).problem == igrf_problem::year_out_of_range);
}

TEST_CASE("NOAA's WMM2025 test values: X Y Z H F within 0.001 nT and D I within 0.005 deg",
          "[wmm][official]") {
  const auto rows = read_wmm_test_values("wmm2025_testvalues_visible.txt");
  REQUIRE(rows.size() >= 50);
  double worst_field = 0.0, worst_angle = 0.0;
  for (const wmm_test_value& p : rows) {
    INFO(p.line);
    const Eigen::Vector3d B_nT = wmm_field(p).B_NEDgd * nT;
    const magnetic_elements<double> e = magnetic_elements_from_NED<double>(B_nT);
    const double dX = B_nT[0] - p.X_nT, dY = B_nT[1] - p.Y_nT, dZ = B_nT[2] - p.Z_nT;
    const double dH = e.horizontal - p.H_nT, dF = e.total - p.F_nT;
    CHECK(std::abs(dX) <= field_nT);
    CHECK(std::abs(dY) <= field_nT);
    CHECK(std::abs(dZ) <= field_nT);
    CHECK(std::abs(dH) <= field_nT);
    CHECK(std::abs(dF) <= field_nT);
    const double dD = angle_difference_deg(e.declination_rad * deg_per_rad, p.D_deg);
    const double dI = e.inclination_rad * deg_per_rad - p.I_deg;
    CHECK(std::abs(dD) <= angle_deg);
    CHECK(std::abs(dI) <= angle_deg);
    worst_field = std::max(
        {worst_field, std::abs(dX), std::abs(dY), std::abs(dZ), std::abs(dH), std::abs(dF)});
    worst_angle = std::max({worst_angle, std::abs(dD), std::abs(dI)});
  }
  WARN("WMM2025 test values: worst field " << worst_field << " nT, worst D/I " << worst_angle
                                           << " deg over " << rows.size() << " rows");
}

TEST_CASE("NOAA's WMM2025 test values: the element rates from NOAA's own field and SV",
          "[wmm][official][elements]") {
  // dD, dI, dH, dF from (X, Y, Z) and (dX, dY, dZ) as printed: checks the rate formulas of
  // magnetic_elements.hpp alone, whatever computes the SV.
  const auto rows = read_wmm_test_values("wmm2025_testvalues_visible.txt");
  REQUIRE(rows.size() >= 50);
  for (const wmm_test_value& p : rows) {
    INFO(p.line);
    const Eigen::Vector3d B(p.X_nT, p.Y_nT, p.Z_nT), dB(p.dX_nT_yr, p.dY_nT_yr, p.dZ_nT_yr);
    const magnetic_element_rates<double> r = magnetic_element_rates_from_NED<double>(B, dB);
    CHECK(std::abs(r.horizontal - p.dH_nT_yr) <= rate_nT_yr);
    CHECK(std::abs(r.total - p.dF_nT_yr) <= rate_nT_yr);
    CHECK(std::abs(r.declination_rad * deg_per_rad - p.dD_deg_yr) <= angle_rate_deg_yr);
    CHECK(std::abs(r.inclination_rad * deg_per_rad - p.dI_deg_yr) <= angle_rate_deg_yr);
  }
}

TEST_CASE("NOAA's WMM2025 test values: the secular variation and the element rates",
          "[wmm][official][sv]") {
  const auto rows = read_wmm_test_values("wmm2025_testvalues_visible.txt");
  REQUIRE(rows.size() >= 50);
  double worst_rate = 0.0, worst_angle_rate = 0.0;
  for (const wmm_test_value& p : rows) {
    INFO(p.line);
    const auto built = make_igrf_derivative_model<double>(p.year, wmm2025, {true, false});
    REQUIRE(built.ok());
    const geodetic_position<double> at{deg_to_rad<double>(p.lat_deg), deg_to_rad<double>(p.lon_deg),
                                       p.height_km * 1000.0};
    const Eigen::Vector3d B_nT = built.model().field_geodetic(at).B_NEDgd * nT;
    const Eigen::Vector3d dB_nT_yr =
        built.secular_variation_geodetic_T_per_yr(at).dB_NEDgd_dt_T_per_yr * nT;
    const magnetic_element_rates<double> r =
        magnetic_element_rates_from_NED<double>(B_nT, dB_nT_yr);
    const double d[5] = {dB_nT_yr[0] - p.dX_nT_yr, dB_nT_yr[1] - p.dY_nT_yr,
                         dB_nT_yr[2] - p.dZ_nT_yr, r.horizontal - p.dH_nT_yr, r.total - p.dF_nT_yr};
    for (const double e : d) {
      CHECK(std::abs(e) <= rate_nT_yr);
      worst_rate = std::max(worst_rate, std::abs(e));
    }
    const double dD = r.declination_rad * deg_per_rad - p.dD_deg_yr;
    const double dI = r.inclination_rad * deg_per_rad - p.dI_deg_yr;
    CHECK(std::abs(dD) <= angle_rate_deg_yr);
    CHECK(std::abs(dI) <= angle_rate_deg_yr);
    worst_angle_rate = std::max({worst_angle_rate, std::abs(dD), std::abs(dI)});
  }
  WARN("WMM2025 SV: worst " << worst_rate << " nT/yr, worst dD/dI " << worst_angle_rate
                            << " deg/yr over " << rows.size() << " rows");
}
