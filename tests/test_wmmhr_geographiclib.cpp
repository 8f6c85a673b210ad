// WMMHR2025 (degree 133) read at run time against GeographicLib's MagneticModel on its own
// conversion of the same COF (tests/data/geographiclib/wmmhr2025.wmm, provenance in
// tests/data/PROVENANCE.md): field and secular variation at random points from -1 km to
// 850 km, 2025.0 to 2030.0, poles and their neighbourhood included.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/MagneticCircle.hpp>
#include <GeographicLib/MagneticModel.hpp>

#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/params.hpp"
#include "dipole/sh_model.hpp"
#include "support/catch.hpp"
#include "support/sh_deep_set.hpp"

using namespace dipole;

namespace {

// Two independent double syntheses of degree N = 133 (ours: the V/W recursions; GeographicLib:
// Clenshaw sums of normalised Legendre functions): each rounds within a few N eps of the sum of
// the terms' magnitudes, which at the surface is ~2x |B| (the crustal terms are small); their
// difference is within 2 x 4 N eps x 2 |B| = 4.7e-13 |B|. Measured: 1.4e-14 |B| (7e-10 nT).
constexpr double two_syntheses_rel = 2 * 4 * 133 * 2.220446049250313e-16 * 2;
// The SV (degree 15, SV coefficients to 0.0001 nT/yr): the same bound relative to |B|, as the
// rate synthesis shares the recursion terms (its sums are of rate weights times the same V, W).
constexpr double two_rates_rel = two_syntheses_rel;

}  // namespace

TEST_CASE("WMMHR2025 at degree 133 agrees with GeographicLib's MagneticModel",
          "[sh_file][geographiclib]") {
  sh_coefficient_table table;
  std::string why;
  REQUIRE(io::read_sh_coefficient_file(DIPOLE_DATA_DIR "/WMMHR2025.COF", table, why));
  const GeographicLib::MagneticModel mag("wmmhr2025", DIPOLE_TEST_DATA_DIR "/geographiclib");
  REQUIRE(mag.Degree() == 133);
  const GeographicLib::Geocentric& wgs84 = GeographicLib::Geocentric::WGS84();
  std::mt19937_64 rng(20250127);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0, worst_rate = 0, worst_geodetic = 0;
  const double to_deg = 180.0 / 3.14159265358979323846;
  for (int k = 0; k < 120; ++k) {
    const double t = 2025.0 + 5.0 * u(rng);
    const auto built = make_sh_model<double>(t, table.set());
    REQUIRE(built.ok());
    // Latitude: 1 point in 4 at or within a milli-degree of a pole.
    const double pole_offsets_deg[] = {0.0, 1e-9, 1e-6, 1e-3};
    double lat_deg = std::asin(2 * u(rng) - 1) * to_deg;
    if (k % 4 == 0)
      lat_deg = (k % 8 == 0 ? 90.0 : -90.0) - (k % 8 == 0 ? 1 : -1) * pole_offsets_deg[(k / 8) % 4];
    const double lon_deg = -180.0 + 360.0 * u(rng);
    const double h_m = -1e3 + 851e3 * u(rng);
    double X, Y, Z;
    wgs84.Forward(lat_deg, lon_deg, h_m, X, Y, Z);
    double bx, by, bz, bxt, byt, bzt;
    mag.FieldGeocentric(t, X, Y, Z, bx, by, bz, bxt, byt, bzt);
    const Vector3<double> B_gl(bx, by, bz), dB_gl(bxt, byt, bzt);
    const sh_field_and_rate<double> ours = built.value.field_and_rate_E(Vector3<double>(X, Y, Z));
    REQUIRE(ours.B_E.allFinite());
    const double e = (ours.B_E * 1e9 - B_gl).norm() / B_gl.norm();
    const double e_rate = (ours.dB_dt_E * 1e9 - dB_gl).norm() / B_gl.norm();
    INFO("t " << t << " lat " << lat_deg << " lon " << lon_deg << " h " << h_m);
    CHECK(e <= two_syntheses_rel);
    // The brief's absolute aim, 1e-6 nT, is 40 times the bound above at |B| < 7e4 nT.
    CHECK((ours.B_E * 1e9 - B_gl).norm() <= 1e-6);
    CHECK(e_rate <= two_rates_rel);
    worst = std::max(worst, e);
    worst_rate = std::max(worst_rate, e_rate);
    // Geodetic NED: as above plus the two geodetic conversions (a few eps each).
    double Be, Bn, Bu;
    mag(t, lat_deg, lon_deg, h_m, Be, Bn, Bu);
    const Vector3<double> ned_gl(Bn, Be, -Bu);
    const Vector3<double> ned =
        built.value.field_geodetic({deg_to_rad<double>(lat_deg), deg_to_rad<double>(lon_deg), h_m})
            .B_NEDgd *
        1e9;
    if (std::fabs(lat_deg) < 90.0 - 1e-4) {  // at a pole the two NED frames' meridians differ
      const double eg = (ned - ned_gl).norm() / ned_gl.norm();
      CHECK(eg <= two_syntheses_rel + 1e-13);  // + the conversions' ~100 eps of |B|
      worst_geodetic = std::max(worst_geodetic, eg);
    }
  }
  WARN("WMMHR2025 vs GeographicLib: worst " << worst << " of |B| (field), " << worst_rate
                                            << " (SV), " << worst_geodetic << " (geodetic NED)");
}

TEST_CASE("WMMHR2025 along circles of latitude agrees with GeographicLib's MagneticCircle",
          "[sh_file][geographiclib]") {
  sh_coefficient_table table;
  std::string why;
  REQUIRE(io::read_sh_coefficient_file(DIPOLE_DATA_DIR "/WMMHR2025.COF", table, why));
  const GeographicLib::MagneticModel mag("wmmhr2025", DIPOLE_TEST_DATA_DIR "/geographiclib");
  const GeographicLib::Geocentric& wgs84 = GeographicLib::Geocentric::WGS84();
  const double t = 2028.25;
  const auto built = make_sh_model<double>(t, table.set());
  REQUIRE(built.ok());
  const double eps = std::numeric_limits<double>::epsilon();
  // Rows of a 1-degree grid (and the pole's neighbourhood), each through our circle synthesis
  // and GeographicLib's circle engine (its Clenshaw sums along the circle).
  for (const double lat_deg : {89.999, 72.5, 37.25, 0.0, -45.0, -89.999999})
    for (const double h_m : {0.0, 400e3}) {
      double rho = 0, y0 = 0, z = 0;
      wgs84.Forward(lat_deg, 0.0, h_m, rho, y0, z);
      const std::size_t n = 360;
      std::vector<double> c(n), s(n), B[6];
      for (std::size_t k = 0; k < n; ++k) {
        const double lon = deg_to_rad<double>(static_cast<double>(k));
        c[k] = std::cos(lon);
        s[k] = std::sin(lon);
      }
      for (std::vector<double>& v : B) v.resize(n);
      built.value.field_and_rate_circle_E(rho, z, n, c.data(), s.data(), B[0].data(), B[1].data(),
                                          B[2].data(), B[3].data(), B[4].data(), B[5].data());
      const GeographicLib::MagneticCircle circle = mag.Circle(t, lat_deg, h_m);
      // Two independent syntheses (two_syntheses_rel of |B|, the test above) plus our circle's
      // rotation (dipole/detail/sh_circle.hpp: (4 (N + 2)(1 + 2 sqrt(N + 2)) + 4 N) eps of the
      // degree bound, tests/support/sh_deep_set.hpp).
      const double S = test::degree_bound_T(built.value, std::hypot(rho, z)) * 1e9;
      const double rotation = (4.0 * 135 * (1 + 2 * std::sqrt(135.0)) + 4.0 * 133) * eps * S;
      const double lat = deg_to_rad<double>(lat_deg);
      for (std::size_t k = 0; k < n; ++k) {
        double be = 0, bn = 0, bu = 0, bet = 0, bnt = 0, but = 0;
        circle(static_cast<double>(k), be, bn, bu, bet, bnt, but);
        const Matrix3<double> C =
            dcm_NED_E_from_trig<double>(std::cos(lat), std::sin(lat), s[k], c[k]);
        const Vector3<double> ned = C * Vector3<double>(B[0][k], B[1][k], B[2][k]) * 1e9;
        const Vector3<double> sv = C * Vector3<double>(B[3][k], B[4][k], B[5][k]) * 1e9;
        const Vector3<double> ned_gl(bn, be, -bu), sv_gl(bnt, bet, -but);
        // + the frames' rotations, 1e-13 of |B| as in the test above.
        const double tol = (two_syntheses_rel + 1e-13) * ned_gl.norm() + rotation;
        CHECK((ned - ned_gl).norm() <= tol);
        CHECK((sv - sv_gl).norm() <= tol);
      }
    }
}
