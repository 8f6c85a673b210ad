// The secular variation dB/dt of the spherical-harmonic models (igrf_derivative_model::
// secular_variation_E_T_per_yr and its NED variants): against GeographicLib's MagneticModel, which
// returns the field's time derivative from its own time rule (tests/data/geographiclib/, provenance
// in tests/data/PROVENANCE.md), at epoch instants, through igrf_series, against a central
// difference of the field in time, and for a one-epoch set with a linear SV (WMM2025's table).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <GeographicLib/MagneticModel.hpp>

#include "dipole/detail/wmm2025_coefficients.hpp"
#include "dipole/epoch_dipole.hpp"
#include "dipole/igrf.hpp"
#include "dipole/params.hpp"
#include "support/catch.hpp"
#include "support/geographiclib_igrf14.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/random_igrf_inputs.hpp"

using namespace dipole;

namespace {

using dipole::test::geographiclib_igrf14;

/// sum_n (a/r)^(n+2) (2n + 1) sum_m (|c_nm| + |d_nm|) for the coefficients c, d (the g, h or
/// their rates): a bound on the size of the degree-n terms of B (or dB/dt) on the sphere of
/// radius r (tests/test_igrf_gradient.cpp, degree_bound_T, derives it).
template <class Coefficient>
double term_scale(const igrf_model<double>& m, double r, Coefficient&& c) {
  double s = 0.0;
  for (int n = 1; n <= m.max_degree(); ++n) {
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) sum += std::abs(c('g', n, k)) + std::abs(c('h', n, k));
    s += std::pow(m.reference_radius_m() / r, n + 2) * double(2 * n + 1) * sum;
  }
  return s;
}

/// The bound [nT/yr] for the SV of two independent double implementations (ours, GeographicLib)
/// at radius r: each synthesis rounds within 32 eps of the SV's term scale
/// (igrf_synthesis_rel), and each takes a rate as the difference of two double epoch values
/// over 5 years, within ~2 eps |g| / 5 per coefficient (both values and the quotient rounded),
/// so 2 eps of the field's term scale / 5 per implementation.
double sv_independent_nT_yr(const igrf_derivative_model<double>& d, double r) {
  const igrf_model<double>& m = d.model();
  const double eps = std::numeric_limits<double>::epsilon();
  const double sv_scale = term_scale(m, r, [&](char kind, int n, int k) {
    return kind == 'g' ? d.g_rate_T_per_yr(n, k) : d.h_rate_T_per_yr(n, k);
  });
  const double field_scale = term_scale(
      m, r, [&](char kind, int n, int k) { return kind == 'g' ? m.g_T(n, k) : m.h_T(n, k); });
  return 1e9 * (test::igrf_two_syntheses_rel<double> * sv_scale + 4.0 * eps * field_scale / 5.0);
}

/// A random Earth-fixed point [m], r from 6000 km to GEO, one in five within a micro-degree of
/// a pole.
Eigen::Vector3d random_point(std::mt19937_64& rng, int k) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double micro = 1e-6 * double(constants::pi) / 180.0;
  const double r = 6.0e6 + 3.6e7 * u(rng) * u(rng);
  double colat = std::acos(2.0 * u(rng) - 1.0);
  if (k % 10 == 0) colat = micro * u(rng);
  if (k % 10 == 5) colat = double(constants::pi) - micro * u(rng);
  const double lon = 2.0 * double(constants::pi) * u(rng);
  return {r * std::sin(colat) * std::cos(lon), r * std::sin(colat) * std::sin(lon),
          r * std::cos(colat)};
}

/// WMM2025's table as a one-epoch set with a linear SV (test-local: the library's own WMM set
/// arrives with the WMM work; only the data layout matters here).
constexpr igrf_coefficient_set wmm2025_table = {"wmm2025-test",
                                                "WMM2025 (test)",
                                                detail::wmm2025_max_degree,
                                                detail::wmm2025_num_rows,
                                                detail::wmm2025_num_epochs,
                                                detail::wmm2025_epoch_year,
                                                5,
                                                6371200.0L,
                                                2030.0,
                                                2030.0,
                                                2025.0,
                                                detail::wmm2025_kind,
                                                detail::wmm2025_degree,
                                                detail::wmm2025_order,
                                                detail::wmm2025_values_nT};

}  // namespace

TEST_CASE(
    "SV: 10079 points (every epoch instant included) agree with GeographicLib to the two "
    "implementations' rounding",
    "[igrf][sv][geographiclib]") {
  const auto& mag = geographiclib_igrf14();
  std::mt19937_64 rng(20261216);
  const std::vector<double> years = dipole::test::igrf_test_years(rng, 10000);
  double worst = 0.0, worst_rel = 0.0;
  for (std::size_t k = 0; k < years.size(); ++k) {
    const double t = years[k];
    const auto built = make_igrf_derivative_model<double>(t);
    REQUIRE(built.ok());
    const Eigen::Vector3d r_E = random_point(rng, int(k));
    double bx, by, bz, bxt, byt, bzt;
    mag.FieldGeocentric(t, r_E[0], r_E[1], r_E[2], bx, by, bz, bxt, byt, bzt);
    const Eigen::Vector3d sv_gl(bxt, byt, bzt);  // nT/yr
    const Eigen::Vector3d sv = built.secular_variation_E_T_per_yr(r_E) * 1e9;
    const double err = (sv - sv_gl).norm();
    INFO("t " << t << " r_E " << r_E.transpose());
    const double bound = sv_independent_nT_yr(built, r_E.norm());
    CHECK(err <= bound);
    worst = std::max(worst, err);
    worst_rel = std::max(worst_rel, err / bound);
  }
  WARN("SV against GeographicLib: worst difference " << worst << " nT/yr, " << worst_rel
                                                     << " of the bound");
}

TEST_CASE("SV truncated at degrees 1 and 2 agrees with GeographicLib's truncated model",
          "[igrf][sv][geographiclib]") {
  // The same comparison with both models truncated (GeographicLib's Nmax = Mmax = N): the
  // low degrees' rates alone, where a wrong factor would not hide among the others.
  std::mt19937_64 rng(20261224);
  const std::vector<double> years = dipole::test::igrf_test_years(rng, 1000);
  for (int N : {1, 2}) {
    const GeographicLib::MagneticModel mag("igrf14", DIPOLE_TEST_DATA_DIR "/geographiclib",
                                           GeographicLib::Geocentric::WGS84(), N, N);
    for (std::size_t k = 0; k < years.size(); ++k) {
      const double t = years[k];
      const auto built = make_igrf_derivative_model<double>(t, N);
      REQUIRE(built.ok());
      const Eigen::Vector3d r_E = random_point(rng, int(k));
      double bx, by, bz, bxt, byt, bzt;
      mag.FieldGeocentric(t, r_E[0], r_E[1], r_E[2], bx, by, bz, bxt, byt, bzt);
      const Eigen::Vector3d sv = built.secular_variation_E_T_per_yr(r_E) * 1e9;
      INFO("N " << N << " t " << t << " r_E " << r_E.transpose());
      CHECK((sv - Eigen::Vector3d(bxt, byt, bzt)).norm() <=
            sv_independent_nT_yr(built, r_E.norm()));
      CHECK(sv.norm() > 0.0);
    }
  }
}

TEST_CASE("SV in geodetic NED agrees with GeographicLib's (east, north, up) rates",
          "[igrf][sv][geographiclib][geodetic]") {
  const auto& mag = geographiclib_igrf14();
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<double> years = dipole::test::igrf_test_years(rng, 2000);
  for (std::size_t k = 0; k < years.size(); ++k) {
    const double t = years[k];
    const auto built = make_igrf_derivative_model<double>(t);
    REQUIRE(built.ok());
    const double lat_deg = -90.0 + 180.0 * u(rng);
    const double lon_deg = -180.0 + 360.0 * u(rng);
    const double h_m = -1e3 + 1e6 * u(rng);
    double Be, Bn, Bu, Bet, Bnt, But;
    mag(t, lat_deg, lon_deg, h_m, Be, Bn, Bu, Bet, Bnt, But);
    const geodetic_position<double> p{deg_to_rad<double>(lat_deg), deg_to_rad<double>(lon_deg),
                                      h_m};
    const auto sv = built.secular_variation_geodetic_T_per_yr(p);
    INFO("t " << t << " lat " << lat_deg << " lon " << lon_deg << " h " << h_m);
    const double r = geocentric_from_geodetic(p).r_E.norm();
    CHECK((sv.dB_NEDgd_dt_T_per_yr * 1e9 - Eigen::Vector3d(Bnt, Bet, -But)).norm() <=
          sv_independent_nT_yr(built, r));
    // The E components are those of secular_variation_E at the same point.
    CHECK(
        (sv.dB_E_dt_T_per_yr - built.secular_variation_E_T_per_yr(geocentric_from_geodetic(p).r_E))
            .norm() == 0.0);
  }
}

TEST_CASE("SV at an epoch instant is the slope of the segment that starts there",
          "[igrf][sv][time]") {
  // Rows 0..2 of the table are g10, g11, h11 (n = 1, m = 0, 1). At 2020.0 the rate is
  // (g(2025) - g(2020))/5, the same as anywhere in [2020, 2025); 1e-9 yr before, it is the
  // 2015-2020 slope; at 2025.0 and after, the SV column.
  const auto at = [](double t) { return make_igrf_derivative_model<double>(t); };
  const auto table = [](int row, int column) { return igrf_table_T<double>(igrf14, row, column); };
  const int k2020 = (2020 - 1900) / 5, k2015 = k2020 - 1, k2025 = k2020 + 1;
  const double slope_2020 = (table(0, k2025) - table(0, k2020)) / 5.0;
  const double slope_2015 = (table(0, k2020) - table(0, k2015)) / 5.0;
  const double sv_2025 = table(0, igrf14.num_epochs);
  // The model computes the same slope in the same operations: equal exactly.
  CHECK(at(2020.0).g_rate_T_per_yr(1, 0) == slope_2020);
  CHECK(at(2024.999).g_rate_T_per_yr(1, 0) == slope_2020);
  CHECK(at(2020.0 - 1e-9).g_rate_T_per_yr(1, 0) == slope_2015);
  CHECK(at(2025.0).g_rate_T_per_yr(1, 0) == sv_2025);
  CHECK(at(2035.0).g_rate_T_per_yr(1, 0) == sv_2025);
  CHECK(at(1900.0).g_rate_T_per_yr(1, 0) == (table(0, 1) - table(0, 0)) / 5.0);
  CHECK(slope_2020 != slope_2015);
  // The field's rate is then the same everywhere on the segment, and differs across an epoch.
  const Eigen::Vector3d r_E(4.0e6, -3.0e6, 4.5e6);
  CHECK(at(2020.0).secular_variation_E_T_per_yr(r_E) ==
        at(2022.5).secular_variation_E_T_per_yr(r_E));
  CHECK(at(2020.0).secular_variation_E_T_per_yr(r_E) !=
        at(2020.0 - 1e-9).secular_variation_E_T_per_yr(r_E));
  CHECK(at(2025.0).secular_variation_E_T_per_yr(r_E) ==
        at(2031.0).secular_variation_E_T_per_yr(r_E));
}

TEST_CASE("SV equals a central difference of the field in time inside a segment", "[igrf][sv]") {
  // Inside one segment the field is linear in t, so the central difference has no truncation
  // error: only the rounding of the two fields, 2 x 32 eps |B| / (2 h) (igrf_synthesis_rel),
  // plus that of the interpolated coefficients (< eps |g|, below the former).
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    // 0..24: the 25 interpolation segments 1900-2025; 25, 26: the SV span 2025-2035 in two bins.
    const int segment = int(u(rng) * 27.0);
    const double t0 = 1900.0 + 5.0 * segment, h = 1.0;
    const double t = t0 + h + (5.0 - 2.0 * h) * u(rng);  // t +- h stays inside the segment
    const Eigen::Vector3d r_E = random_point(rng, k);
    const auto m = make_igrf_derivative_model<double>(t);
    const Eigen::Vector3d cd = (make_igrf_model<double>(t + h).value.field_E(r_E) -
                                make_igrf_model<double>(t - h).value.field_E(r_E)) /
                               (2.0 * h);
    const double B = m.field_E(r_E).norm();
    INFO("t " << t << " r_E " << r_E.transpose());
    CHECK((m.secular_variation_E_T_per_yr(r_E) - cd).norm() <=
          test::igrf_synthesis_rel<double> * B / h);
  }
}

TEST_CASE("igrf_series::model_at gives the SV of make_igrf_model", "[igrf][sv][series]") {
  auto series = std::make_unique<igrf_series<double>>();
  REQUIRE(series->status().ok());
  std::mt19937_64 rng(20261219);
  const std::vector<double> years = dipole::test::igrf_test_years(rng, 400);
  igrf_derivative_model<double> m;
  for (std::size_t k = 0; k < years.size(); ++k) {
    const double t = years[k];
    REQUIRE(series->model_at(t, m).ok());
    const auto direct = make_igrf_derivative_model<double>(t);
    const Eigen::Vector3d r_E = random_point(rng, int(k));
    const Eigen::Vector3d sv = direct.secular_variation_E_T_per_yr(r_E);
    INFO("t " << t);
    // The slope of two folded epochs against the fold of the slopes: each weight differs by a
    // few roundings of the epoch weights, whose size is that of the field's weights, so the
    // difference is bounded by two syntheses' rounding relative to |B| (not to |SV|).
    CHECK((m.secular_variation_E_T_per_yr(r_E) - sv).norm() <=
          test::igrf_two_syntheses_rel<double> * direct.field_E(r_E).norm());
    // The same two double epoch values on both sides: (b - a) * (1/5 rounded) against
    // (b - a) / 5, three roundings of u = eps/2 apart at most.
    CHECK(std::abs(m.g_rate_T_per_yr(1, 0) - direct.g_rate_T_per_yr(1, 0)) <=
          1.5 * std::numeric_limits<double>::epsilon() * std::abs(direct.g_rate_T_per_yr(1, 0)));
  }
}

TEST_CASE("SV of a one-epoch set with a linear SV (WMM2025's table)", "[igrf][sv][wmm]") {
  // Rate = the SV column at every accepted year; the field is linear in t over the whole span,
  // so a central difference over the span matches to rounding (as above).
  const auto t2026 = make_igrf_derivative_model<double>(2026.0, wmm2025_table);
  const auto t2029 = make_igrf_derivative_model<double>(2029.0, wmm2025_table);
  const auto t2025 = make_igrf_derivative_model<double>(2025.0, wmm2025_table);
  REQUIRE(t2025.ok());
  REQUIRE(t2026.ok());
  REQUIRE(t2029.ok());
  CHECK(t2025.g_rate_T_per_yr(1, 0) == igrf_table_T<double>(wmm2025_table, 0, 1));
  std::mt19937_64 rng(20261220);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d r_E = random_point(rng, k);
    const double mid = 2027.5, h = 1.5;
    const auto m = make_igrf_derivative_model<double>(mid, wmm2025_table);
    const Eigen::Vector3d cd = (t2029.field_E(r_E) - t2026.field_E(r_E)) / (2 * h);
    const Eigen::Vector3d sv = m.secular_variation_E_T_per_yr(r_E);
    CHECK((sv - cd).norm() <= test::igrf_synthesis_rel<double> * m.field_E(r_E).norm() / h);
    CHECK(sv == t2025.secular_variation_E_T_per_yr(r_E));  // the same SV column folded
    CHECK(sv.norm() > 0.0);
  }
}

/// The rms of |dB/dt| over the sphere of radius r [T/yr] (the Lowes-Mauersberger spectrum
/// of the rates, sum_n (n + 1) (a/r)^(2n+4) sum_m (dg^2 + dh^2)): the size of the SV's terms at
/// r, which unlike |dB/dt| itself does not vanish where the terms cancel.
double sv_rms_T_yr(const igrf_derivative_model<double>& m, double r) {
  double sum = 0.0;
  for (int n = 1; n <= m.model().max_degree(); ++n) {
    double power = 0.0;
    for (int k = 0; k <= n; ++k)
      power += m.g_rate_T_per_yr(n, k) * m.g_rate_T_per_yr(n, k) +
               m.h_rate_T_per_yr(n, k) * m.h_rate_T_per_yr(n, k);
    sum += double(n + 1) * std::pow(m.model().reference_radius_m() / r, 2 * n + 4) * power;
  }
  return std::sqrt(sum);
}

TEST_CASE("SV in float: built in double, rounded once", "[igrf][sv][float]") {
  // The float model folds the same double rates and rounds each weight once; its synthesis
  // rounds like the field's (igrf_synthesis_rel), relative to the size of the SV's terms (the
  // rms over the sphere, sv_rms_T_yr), not to the local |dB/dt|, which can cancel to near 0.
  // The float position's rounding (eps/2 relative) moves each degree-n term by up to
  // (n + 2) eps/2. Worst seen over 2e5 points (this loop at 200000): 41.7 eps_float, so
  // 2 x igrf_synthesis_rel = 64 eps_float.
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> u(1900.0, 2035.0);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = u(rng);
    const auto md = make_igrf_derivative_model<double>(t);
    const auto mf = make_igrf_derivative_model<float>(t);
    const Eigen::Vector3d r_E = random_point(rng, k);
    const Eigen::Vector3d sv_d = md.secular_variation_E_T_per_yr(r_E);
    const Eigen::Vector3d sv_f = mf.secular_variation_E_T_per_yr(r_E.cast<float>()).cast<double>();
    const double rel = (sv_f - sv_d).norm() / sv_rms_T_yr(md, r_E.norm());
    worst = std::max(worst, rel / double(std::numeric_limits<float>::epsilon()));
    CHECK(rel <= double(test::igrf_two_syntheses_rel<float>));
  }
  WARN("SV in float: worst " << worst << " eps_float relative to the rms SV at r");
}

TEST_CASE("SV of a float igrf_series: the segment slopes are folded in double",
          "[igrf][sv][float][series]") {
  // The slope of two float-rounded epoch columns would lose eps_float |g| / |g_{k+1} - g_k| to
  // cancellation (~1e-4 of the SV, some 1000 eps_float); folded in double and rounded once, the
  // float series' SV rounds like the float rebuild's (the test above): 64 eps_float of the rms
  // SV at r.
  auto series = std::make_unique<igrf_series<float>>();
  REQUIRE(series->status().ok());
  std::mt19937_64 rng(20261222);
  const std::vector<double> years = dipole::test::igrf_test_years(rng, 1000);
  auto m = std::make_unique<igrf_derivative_model<float>>();
  double worst = 0.0;
  for (std::size_t k = 0; k < years.size(); ++k) {
    const double t = years[k];
    REQUIRE(series->model_at(t, *m, {true, false}).ok());
    const auto md = make_igrf_derivative_model<double>(t, igrf14, {true, false});
    const Eigen::Vector3d r_E = random_point(rng, int(k));
    const Eigen::Vector3d sv_d = md.secular_variation_E_T_per_yr(r_E);
    const Eigen::Vector3d sv_f = m->secular_variation_E_T_per_yr(r_E.cast<float>()).cast<double>();
    const double rel = (sv_f - sv_d).norm() / sv_rms_T_yr(md, r_E.norm());
    worst = std::max(worst, rel / double(std::numeric_limits<float>::epsilon()));
    INFO("t " << t);
    CHECK(rel <= double(test::igrf_two_syntheses_rel<float>));
  }
  WARN("float series SV: worst " << worst << " eps_float relative to the rms SV at r");
}

TEST_CASE("the epoch dipole's rate dipole gives the SV of the degree-1 model",
          "[igrf][sv][dipole]") {
  // B of a dipole is linear in g1, so the field of the moment a^3 dg1/dt is dB/dt of the
  // degree-1 truncation. Two short formulas (short_formula_rel) relative to |SV|, which for a
  // dipole field is at least (a/r)^3 |dg1/dt| and never cancels; plus the model's rates, the
  // slope of two double epoch values (each within eps/2 of the table's; the dipole's rates
  // are taken in long double): up to eps |g| / step per coefficient, so in the field at most
  // eps/step sum_i |g_i| 2 (a/r)^3 <= 2 sqrt(3) eps |g1| (a/r)^3 / step <= 4 eps |B| / step
  // (|B| >= (a/r)^3 |g1| for a dipole).
  std::mt19937_64 rng(20261223);
  const std::vector<double> years = dipole::test::igrf_test_years(rng, 1000);
  double worst = 0.0;
  for (std::size_t k = 0; k < years.size(); ++k) {
    const double t = years[k];
    const auto dip = make_epoch_dipole<double>(t);
    REQUIRE(dip.ok());
    const auto m1 = make_igrf_derivative_model<double>(t, 1, igrf14, {true, false});
    const Eigen::Vector3d r_E = random_point(rng, int(k));
    const Eigen::Vector3d sv = m1.secular_variation_E_T_per_yr(r_E);
    INFO("t " << t << " r_E " << r_E.transpose());
    const double eps = std::numeric_limits<double>::epsilon();
    CHECK((dip.value.vector_rate_per_yr().field_E(r_E) - sv).norm() <=
          test::short_formula_rel<double> * sv.norm() + 4.0 * eps * m1.field_E(r_E).norm() / 5.0);
    worst = std::max(worst, (dip.value.vector_rate_per_yr().field_E(r_E) - sv).norm() /
                                (eps * m1.field_E(r_E).norm() / 5.0));
  }
  WARN("rate dipole vs degree-1 SV: worst " << worst << " eps |B| / step");
}
