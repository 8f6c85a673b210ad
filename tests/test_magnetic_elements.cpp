// The magnetic elements D, I, H, F and their rates (dipole/magnetic_elements.hpp): exact values
// of a Pythagorean field, the rates against AutoDiff along a straight path, where D is NaN, and
// what D means at a geographic pole. NOAA's own values are in test_wmm2025.cpp.
#include <cmath>
#include <limits>
#include <random>

#include "dipole/igrf.hpp"
#include "dipole/magnetic_elements.hpp"
#include "dipole/params.hpp"
#include "dipole/wmm2025.hpp"
// After Eigen/Core, which this header does not include itself.
#include <unsupported/Eigen/AutoDiff>

#include "support/catch.hpp"

using namespace dipole;

namespace {
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

/// a - b for angles in radians, wrapped into [-pi, pi].
double angle_difference_rad(double a, double b) {
  const double two_pi = 2.0 * double(constants::pi);
  double d = std::fmod(a - b, two_pi);
  if (d > double(constants::pi)) d -= two_pi;
  if (d < -double(constants::pi)) d += two_pi;
  return d;
}
}  // namespace

TEMPLATE_TEST_CASE("elements of (3 4 12) are H 5 F 13 and D I from atan2", "[elements]", float,
                   double, long double) {
  using S = TestType;
  const S eps = std::numeric_limits<S>::epsilon();
  const S scale = S(1e-5);  // a field of tens of microtesla
  const magnetic_elements<S> e =
      magnetic_elements_from_NED<S>(Vector3<S>(S(3) * scale, S(4) * scale, S(12) * scale));
  // One sqrt of an exactly representable sum of squares of rounded inputs: 2 eps relative.
  CHECK(std::abs(e.horizontal - S(5) * scale) <= S(2) * eps * S(5) * scale);
  CHECK(std::abs(e.total - S(13) * scale) <= S(3) * eps * S(13) * scale);
  // atan2 of two inputs carrying one rounding each: 2 eps relative of an O(1) angle.
  using std::atan2;
  CHECK(std::abs(e.declination_rad - atan2(S(4), S(3))) <= S(2) * eps);
  CHECK(std::abs(e.inclination_rad - atan2(S(12), S(5))) <= S(4) * eps);
  // West and up: D negative, I negative (field pointing up, southern hemisphere).
  const magnetic_elements<S> w =
      magnetic_elements_from_NED<S>(Vector3<S>(S(3) * scale, -S(4) * scale, -S(12) * scale));
  CHECK(w.declination_rad < S(0));
  CHECK(w.inclination_rad < S(0));
  // Southward horizontal field: |D| > 90 deg.
  CHECK(std::abs(magnetic_elements_from_NED<S>(Vector3<S>(-scale, S(0.1) * scale, scale))
                     .declination_rad) > S(constants::pi) / S(2));
}

TEST_CASE("element rates equal AutoDiff of the elements along B + t dB", "[elements][rates]") {
  std::mt19937_64 rng(0xE1E3E7ULL);
  std::uniform_real_distribution<double> field(-6e-5, 6e-5), rate(-2e-7, 2e-7);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d B(field(rng), field(rng), field(rng));
    const Eigen::Vector3d dB(rate(rng), rate(rng), rate(rng));
    Vector3<AD> B_t;
    for (int i = 0; i < 3; ++i) B_t[i] = AD(B[i], Eigen::Matrix<double, 1, 1>(dB[i]));
    const magnetic_elements<AD> e = magnetic_elements_from_NED<AD>(B_t);
    const magnetic_element_rates<double> r = magnetic_element_rates_from_NED<double>(B, dB);
    INFO("B " << B.transpose() << " dB " << dB.transpose());
    // Two roundings orders of the same few-operation rational formula; relative to the rate
    // scale |dB| / H (the angles) and |dB| (the intensities), 64 eps covers the H -> 0
    // cancellation of random draws (H >= 1e-3 |B| in 2000 draws, so 1/H amplifies < 1e3 ulps
    // only when both formulas are near H = 0, which the threshold excludes).
    const double H = std::hypot(B[0], B[1]);
    if (H < 1e-2 * B.norm()) continue;
    const double tol = 64.0 * std::numeric_limits<double>::epsilon();
    CHECK(std::abs(r.horizontal - e.horizontal.derivatives()[0]) <= tol * dB.norm());
    CHECK(std::abs(r.total - e.total.derivatives()[0]) <= tol * dB.norm());
    CHECK(std::abs(r.declination_rad - e.declination_rad.derivatives()[0]) <= tol * dB.norm() / H);
    CHECK(std::abs(r.inclination_rad - e.inclination_rad.derivatives()[0]) <= tol * dB.norm() / H);
  }
}

TEST_CASE("D and its rate are NaN where H = 0 and I is +-90 deg there", "[elements][poles]") {
  const Eigen::Vector3d down(0.0, 0.0, 5e-5), dB(1e-8, -2e-8, 3e-8);
  const magnetic_elements<double> e = magnetic_elements_from_NED<double>(down);
  CHECK(std::isnan(e.declination_rad));
  CHECK(e.inclination_rad == double(constants::pi) / 2.0);
  CHECK(e.horizontal == 0.0);
  CHECK(e.total == 5e-5);
  const magnetic_element_rates<double> r = magnetic_element_rates_from_NED<double>(down, dB);
  CHECK(std::isnan(r.declination_rad));
  CHECK(std::isnan(r.inclination_rad));
  CHECK(std::isnan(r.horizontal));
  CHECK(r.total == 3e-8);  // dF = Z dZ / F exactly
  CHECK(magnetic_elements_from_NED<double>(-down).inclination_rad == -double(constants::pi) / 2.0);
  // No field at all: D and I undefined, dF too.
  const magnetic_elements<double> zero =
      magnetic_elements_from_NED<double>(Eigen::Vector3d::Zero());
  CHECK(std::isnan(zero.declination_rad));
  CHECK(std::isnan(zero.inclination_rad));
  CHECK(zero.total == 0.0);
  CHECK(std::isnan(magnetic_element_rates_from_NED<double>(Eigen::Vector3d::Zero(), dB).total));
  // Any H > 0, however small, has a D: the smallest normal X gives 0 (north), Y gives 90 deg.
  const double tiny = std::numeric_limits<double>::min();
  CHECK(magnetic_elements_from_NED<double>(Eigen::Vector3d(tiny, 0.0, 5e-5)).declination_rad ==
        0.0);
  CHECK(magnetic_elements_from_NED<double>(Eigen::Vector3d(0.0, tiny, 5e-5)).declination_rad ==
        double(constants::pi) / 2.0);
}

TEST_CASE("at a geographic pole D is measured from the given meridian's north",
          "[elements][poles]") {
  // NED at a pole is the limit along the meridian of the given longitude (dipole/ned.hpp):
  // at the north pole N = -(cos lon, sin lon, 0), so turning the longitude by +L turns N by +L
  // about the spin axis and D (clockwise from N) by +L; at the south pole by -L. H, Z and F
  // do not depend on the longitude.
  const auto m = make_igrf_model<double>(2026.0, wmm2025);
  REQUIRE(m.ok());
  for (const double lat_deg : {90.0, -90.0}) {
    const double sign = lat_deg > 0.0 ? 1.0 : -1.0;
    const auto at = [&](double lon_deg) {
      return m.value.field_geodetic(
          {deg_to_rad<double>(lat_deg), deg_to_rad<double>(lon_deg), 400e3});
    };
    const Eigen::Vector3d B0 = at(0.0).B_NEDgd;
    const magnetic_elements<double> e0 = magnetic_elements_from_NED<double>(B0);
    REQUIRE(e0.horizontal > 1e-6);  // the dip poles are far from the geographic ones
    for (const double lon_deg : {30.0, -115.0, 180.0}) {
      const magnetic_elements<double> e = magnetic_elements_from_NED<double>(at(lon_deg).B_NEDgd);
      INFO("lat " << lat_deg << " lon " << lon_deg);
      // The same field vector in frames turned by exact-ish rotations (sin/cos of lon rounded):
      // 1e-12 rad of angle, 1e-18 T of intensity (|B| 6e-5 T times 16 eps).
      CHECK(std::abs(angle_difference_rad(e.declination_rad - e0.declination_rad,
                                          sign * deg_to_rad<double>(lon_deg))) <= 1e-12);
      CHECK(std::abs(e.horizontal - e0.horizontal) <= 1e-18);
      CHECK(std::abs(e.total - e0.total) <= 1e-18);
      CHECK(std::abs(e.inclination_rad - e0.inclination_rad) <= 1e-12);
    }
  }
}
