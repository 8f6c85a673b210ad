// An independent implementation: GeographicLib's MagneticModel (Debian libgeographiclib-dev)
// reading the same IGRF-14 table in its own format (tests/data/geographiclib/, provenance in
// tests/data/PROVENANCE.md). Its synthesis is Clenshaw summation in Cartesian form and its
// time rule interpolates the two epochs' fields, so it shares no code or algorithm with ours.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <GeographicLib/MagneticModel.hpp>

#include "dipole/igrf.hpp"
#include "dipole/params.hpp"
#include "support/catch.hpp"
#include "support/geographiclib_igrf14.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/random_igrf_inputs.hpp"

using namespace dipole;

namespace {

using dipole::test::geographiclib_igrf14;

/// A colatitude [rad]: one point in five within a micro-degree of a pole (some exactly on it).
double test_colatitude(std::mt19937_64& rng, int k) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double micro = 1e-6 * double(constants::pi) / 180.0;
  switch (k % 10) {
    case 0: return k % 20 == 0 ? 0.0 : micro * u(rng);
    case 5: return k % 20 == 5 ? double(constants::pi) : double(constants::pi) - micro * u(rng);
    default: return std::acos(2.0 * u(rng) - 1.0);
  }
}

}  // namespace

TEST_CASE("geocentric: 12000 random points agree with GeographicLib within 1e-3 nT",
          "[igrf][geographiclib]") {
  const auto& mag = geographiclib_igrf14();
  std::mt19937_64 rng(20260101);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<double> years = dipole::test::igrf_test_years(rng, 12000 - 79);
  REQUIRE(years.size() == 12000);
  double worst_nT = 0.0, worst_rel = 0.0;
  int polar = 0;
  for (std::size_t k = 0; k < years.size(); ++k) {
    const double t = years[k];
    const auto built = make_igrf_model<double>(t);
    REQUIRE(built.ok());
    // Radius from 6000 km (inside the Earth: still a valid potential) to GEO.
    const double r = 6.0e6 + 3.6e7 * u(rng) * u(rng);
    const double colat = test_colatitude(rng, int(k));
    const double lon = 2.0 * double(constants::pi) * u(rng);
    if (std::sin(colat) < 2e-8) ++polar;
    const Eigen::Vector3d r_E(r * std::sin(colat) * std::cos(lon),
                              r * std::sin(colat) * std::sin(lon), r * std::cos(colat));
    double bx, by, bz, bxt, byt, bzt;
    mag.FieldGeocentric(t, r_E[0], r_E[1], r_E[2], bx, by, bz, bxt, byt, bzt);
    const Eigen::Vector3d B_gl_nT(bx, by, bz);
    const Eigen::Vector3d B_nT = built.value.field_E(r_E) * 1e9;
    const double err = (B_nT - B_gl_nT).norm();
    INFO("t " << t << " r " << r << " colat " << colat << " lon " << lon);
    CHECK(err <= test::igrf_independent_nT);
    CHECK(err <= test::igrf_two_syntheses_rel<double> * B_gl_nT.norm());
    worst_nT = std::max(worst_nT, err);
    worst_rel = std::max(worst_rel, err / B_gl_nT.norm());
  }
  CHECK(polar >= 2000);
  WARN("geocentric: worst difference " << worst_nT << " nT (" << worst_rel << " relative)");
}

TEST_CASE("geodetic: 12000 random points agree with GeographicLib within 1e-3 nT",
          "[igrf][geographiclib][geodetic]") {
  const auto& mag = geographiclib_igrf14();
  std::mt19937_64 rng(20260102);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<double> years = dipole::test::igrf_test_years(rng, 12000 - 79);
  double worst_nT = 0.0;
  for (std::size_t k = 0; k < years.size(); ++k) {
    const double t = years[k];
    const auto built = make_igrf_model<double>(t);
    REQUIRE(built.ok());
    const double lat_deg = 90.0 - test_colatitude(rng, int(k)) * 180.0 / double(constants::pi);
    const double lon_deg = -180.0 + 360.0 * u(rng);
    const double h_m = -1e3 + 1e6 * u(rng);  // the model file's MinHeight..MaxHeight
    double Be, Bn, Bu;
    mag(t, lat_deg, lon_deg, h_m, Be, Bn, Bu);
    const Eigen::Vector3d B_gl_nT(Bn, Be, -Bu);  // east/north/up -> north/east/down
    const geodetic_position<double> p{deg_to_rad<double>(lat_deg), deg_to_rad<double>(lon_deg),
                                      h_m};
    const Eigen::Vector3d B_nT = built.value.field_geodetic(p).B_NEDgd * 1e9;
    const double err = (B_nT - B_gl_nT).norm();
    INFO("t " << t << " lat " << lat_deg << " lon " << lon_deg << " h " << h_m);
    CHECK(err <= test::igrf_independent_nT);
    // Plus the two implementations' geodetic conversions and frame rotations (short formulas).
    CHECK(err <=
          (test::igrf_two_syntheses_rel<double> + test::short_formula_rel<double>)*B_gl_nT.norm());
    worst_nT = std::max(worst_nT, err);
  }
  WARN("geodetic: worst difference " << worst_nT << " nT");
}
