// Local frames: dcm_NED_E (orthonormal, det +1, the right axes), spherical <-> Cartesian, WGS84
// geodetic <-> geocentric (known points, the surface relation tan(lat_gc) = (1 - e^2) tan(lat_gd),
// round trips) and the psi rotation into the geodetic frame, whose sign is pinned here.
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/LU>  // determinant()

#include "dipole/geodetic.hpp"
#include "dipole/igrf.hpp"
#include "dipole/ned.hpp"
#include "dipole/params.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"

using namespace dipole;

TEMPLATE_TEST_CASE("dcm_NED_E is a rotation: orthonormal with determinant +1", "[frames]", float,
                   double) {
  using S = TestType;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const S tol = test::rotation_entry_abs<S>;
  for (int k = 0; k < 1000; ++k) {
    S colat = S(std::acos(2 * u(rng) - 1)), lon = S(2 * u(rng) * double(constants::pi));
    if (k == 0) colat = S(0);
    if (k == 1) colat = deg_to_rad<S>(180.0L);
    const Matrix3<S> R = dcm_NED_E<S>(colat, lon);
    CHECK((R * R.transpose() - Matrix3<S>::Identity()).cwiseAbs().maxCoeff() <= tol);
    CHECK(std::abs(R.determinant() - S(1)) <= tol);
    CHECK((dcm_E_NED<S>(colat, lon) - R.transpose()).cwiseAbs().maxCoeff() == S(0));
    // D is the inward radial direction.
    const Vector3<S> r_hat = position_E_from_spherical<S>(S(1), colat, lon);
    CHECK((R * r_hat - Vector3<S>(S(0), S(0), S(-1))).cwiseAbs().maxCoeff() <= tol);
  }
}

TEMPLATE_TEST_CASE("dcm_NED_E has the right axes at known points", "[frames]", float, double) {
  using S = TestType;
  const S tol = test::rotation_entry_abs<S>;
  const S half_pi = deg_to_rad<S>(90.0L);
  // Equator, longitude 0: north = +z, east = +y, down = -x.
  const Matrix3<S> R = dcm_NED_E<S>(half_pi, S(0));
  CHECK((R * Vector3<S>::UnitZ() - Vector3<S>::UnitX()).norm() <= tol);
  CHECK((R * Vector3<S>::UnitY() - Vector3<S>::UnitY()).norm() <= tol);
  CHECK((R * Vector3<S>::UnitX() + Vector3<S>::UnitZ()).norm() <= tol);
  // Equator, longitude 90 deg: east = -x.
  CHECK((dcm_NED_E<S>(half_pi, half_pi) * Vector3<S>::UnitX() + Vector3<S>::UnitY()).norm() <= tol);
  // North pole along meridian 0: north = -x (toward the pole from the x side means moving to
  // -x past it), down = -z.
  const Matrix3<S> P = dcm_NED_E<S>(S(0), S(0));
  CHECK((P * Vector3<S>::UnitX() + Vector3<S>::UnitX()).norm() <= tol);
  CHECK((P * Vector3<S>::UnitZ() + Vector3<S>::UnitZ()).norm() <= tol);
}

TEMPLATE_TEST_CASE("spherical and Cartesian positions round-trip", "[frames]", float, double) {
  using S = TestType;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const S eps = std::numeric_limits<S>::epsilon();
  for (int k = 0; k < 1000; ++k) {
    const S r = S(6.4e6 + 3.6e7 * u(rng));
    const S colat = S(std::acos(2 * u(rng) - 1)), lon = S((2 * u(rng) - 1) * double(constants::pi));
    const spherical_position<S> s =
        spherical_from_position_E(position_E_from_spherical(r, colat, lon));
    // Sines, cosines and products (<= 4 u), then hypot and atan2 (<= 2 u each): 8 eps.
    CHECK(std::abs(s.radius_m - r) <= S(8) * eps * r);
    CHECK(std::abs(s.colat_rad - colat) <= S(8) * eps);
    CHECK(std::abs(std::remainder(s.lon_rad - lon, S(2) * deg_to_rad<S>(180.0L))) <=
          S(8) * eps / std::max(std::sin(colat), S(1e-3)));
  }
}

TEMPLATE_TEST_CASE("WGS84 geodetic to Earth-fixed at known points", "[frames][geodetic]", float,
                   double) {
  using S = TestType;
  const S eps = std::numeric_limits<S>::epsilon();
  const S a = S(6378137.0), b = S(6356752.314245);  // WGS84 (docs/igrf-notes.md "Geodetic input")
  const geocentric_point<S> eq = geocentric_from_geodetic<S>({S(0), S(0), S(0)});
  CHECK((eq.r_E - Vector3<S>(a, S(0), S(0))).norm() <= S(2) * eps * a);
  CHECK(std::abs(eq.sin_psi) <= S(2) * eps);
  const geocentric_point<S> np = geocentric_from_geodetic<S>({deg_to_rad<S>(90.0L), S(0), S(1000)});
  // b is printed to 1e-6 m (6356752.314245179... m): that rounding plus 4 eps of a.
  CHECK(std::abs(np.r_E[2] - (b + S(1000))) <= S(4) * eps * a + S(5e-7));
  CHECK(std::abs(np.r_E[0]) <= S(4) * eps * a);
  CHECK(std::abs(np.sin_psi) <= S(4) * eps);
  CHECK(std::abs(np.cos_psi - S(1)) <= S(4) * eps);
}

TEST_CASE("on the ellipsoid tan(lat_gc) = (1 - e^2) tan(lat_gd), and psi peaks near 45 deg",
          "[frames][geodetic]") {
  const long double e2 = wgs84::eccentricity_squared;
  double psi_max = 0.0, lat_at_max = 0.0;
  for (int k = -89; k <= 89; ++k) {
    const long double lat_gd = k * constants::pi / 180.0L;
    const long double lat_gc = std::atan((1.0L - e2) * std::tan(lat_gd));
    const geocentric_point<double> g = geocentric_from_geodetic<double>({double(lat_gd), 0.3, 0.0});
    const double psi = std::atan2(g.sin_psi, g.cos_psi);
    // psi = theta_gc - theta_gd = lat_gd - lat_gc; the conversion has ~10 roundings: 1e-15 rad.
    CHECK(std::abs(psi - double(lat_gd - lat_gc)) <= 1e-15);
    // acos amplifies cos_colat's few roundings (4 eps) by 1/sin(colat), plus its own 1 ulp.
    const double colat_gc = double(constants::pi / 2 - lat_gc);
    CHECK(std::abs(std::acos(g.cos_colat) - colat_gc) <=
          (8.0 / std::sin(colat_gc) + 2.0) * std::numeric_limits<double>::epsilon());
    if (psi > psi_max) {
      psi_max = psi;
      lat_at_max = k;
    }
  }
  // The largest geodetic - geocentric latitude difference: 11.5 arcmin (0.1924 deg) at 45 deg.
  CHECK(std::abs(psi_max * 180.0 / double(constants::pi) - 0.1924) <= 0.0001);
  CHECK(lat_at_max == 45.0);
}

TEMPLATE_TEST_CASE("geodetic -> Earth-fixed -> geodetic round-trips", "[frames][geodetic]", float,
                   double) {
  using S = TestType;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const S eps = std::numeric_limits<S>::epsilon();
  for (int k = 0; k < 2000; ++k) {
    geodetic_position<S> p{S(std::asin(2 * u(rng) - 1)), S((2 * u(rng) - 1) * 3.14159),
                           S(-5e3 + 4e7 * u(rng) * u(rng))};
    if (k == 0) p.lat_rad = deg_to_rad<S>(90.0L);
    if (k == 1) p.lat_rad = deg_to_rad<S>(-90.0L);
    if (k == 2) p.lat_rad = S(0);
    const geodetic_position<S> q = geodetic_from_position_E(position_E_from_geodetic(p));
    INFO("lat " << p.lat_rad << " h " << p.height_m);
    // Each way rounds the position at ~8 u of |r| (Vermeille's closed form is stable outside
    // the 43 km core region); angles to 16 eps, height to 16 eps of |r|.
    const S r = S(6.4e6) + std::abs(p.height_m);
    CHECK(std::abs(q.lat_rad - p.lat_rad) <= S(16) * eps);
    CHECK(std::abs(q.height_m - p.height_m) <= S(16) * eps * r);
    if (std::cos(p.lat_rad) > S(1e-3))
      CHECK(std::abs(q.lon_rad - p.lon_rad) <= S(16) * eps / std::cos(p.lat_rad));
  }
}

TEMPLATE_TEST_CASE("the psi rotation maps geocentric NED onto geodetic NED (sign pinned)",
                   "[frames][geodetic]", float, double) {
  using S = TestType;
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const S tol = S(2) * test::rotation_entry_abs<S>;
  for (int k = 0; k < 500; ++k) {
    const geodetic_position<S> p{S(std::asin(2 * u(rng) - 1)), S(6.28 * u(rng)), S(2e6 * u(rng))};
    const geocentric_point<S> g = geocentric_from_geodetic(p);
    const S colat_gc = std::atan2(g.sin_colat, g.cos_colat);
    const S colat_gd = deg_to_rad<S>(90.0L) - p.lat_rad;
    const S psi = std::atan2(g.sin_psi, g.cos_psi);
    // psi >= 0 in the north: the geocentric colatitude is the larger there.
    if (p.lat_rad > S(0.01)) CHECK(psi > S(0));
    if (p.lat_rad < S(-0.01)) CHECK(psi < S(0));
    const Matrix3<S> via_psi = dcm_NEDgd_NEDgc<S>(psi) * dcm_NED_E<S>(colat_gc, p.lon_rad);
    CHECK((via_psi - dcm_NED_E<S>(colat_gd, p.lon_rad)).cwiseAbs().maxCoeff() <= tol);
    CHECK((dcm_NEDgd_NEDgc_from_trig<S>(g.sin_psi, g.cos_psi) - dcm_NEDgd_NEDgc<S>(psi))
              .cwiseAbs()
              .maxCoeff() <= tol);
  }
}

TEMPLATE_TEST_CASE("the geodetic field is the geocentric field turned by psi", "[igrf][geodetic]",
                   float, double) {
  using S = TestType;
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto m = make_igrf_model<S>(2015.5).value;
  for (int k = 0; k < 300; ++k) {
    geodetic_position<S> p{S(std::asin(2 * u(rng) - 1)), S(6.28 * u(rng)), S(1e6 * u(rng))};
    if (k == 0) p.lat_rad = deg_to_rad<S>(90.0L);
    if (k == 1) p.lat_rad = deg_to_rad<S>(-90.0L);
    const geodetic_ned_field<S> gd = m.field_geodetic(p);
    const geocentric_point<S> g = geocentric_from_geodetic(p);
    const Vector3<S> B_gc =
        m.field(g.radius_m, std::atan2(g.sin_colat, g.cos_colat), p.lon_rad).B_NEDgc;
    const Vector3<S> B_gd = dcm_NEDgd_NEDgc_from_trig<S>(g.sin_psi, g.cos_psi) * B_gc;
    REQUIRE(gd.B_NEDgd.allFinite());
    // Two syntheses at positions equal to ~8 u (field gradient ~3|B|/r -> 24 u = 12 eps) plus
    // the rotations (short formulas).
    CHECK((B_gd - gd.B_NEDgd).norm() <=
          (test::igrf_two_syntheses_rel<S> + test::short_formula_rel<S>)*gd.B_NEDgd.norm());
  }
}
