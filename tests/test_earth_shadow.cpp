// The Earth's shadow (dipole/earth_shadow.hpp) against a direct geometric computation: rays from
// the spacecraft to points of the Sun's disc, each tested for a hit on the Earth's sphere
// (the ray r + t d, t > 0, meets |x| = R_E iff r . d < 0 and (r . d)^2 - (|r|^2 - R_E^2) >= 0).
// The lit fraction is the share of unblocked rays over an equal-solid-angle grid of the disc;
// the cylinder is one ray, parallel to the Earth-Sun line.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dipole/earth_shadow.hpp"
#include "dipole/sun_direction.hpp"
#include "support/catch.hpp"

using dipole::Vector3;

namespace {

const double R_E = 6378137.0;
const double au = dipole::astronomical_unit_m;

bool ray_hits_earth(const Vector3<double>& r, const Vector3<double>& d) {
  const double rd = r.dot(d);
  return rd < 0 && rd * rd - (r.squaredNorm() - R_E * R_E) >= 0;
}

// The share of the Sun's disc seen from r: n x n cells of equal solid angle over the cone of
// half-angle a about the Sun's direction (polar cap coordinates: cos(theta) uniform in
// [cos a, 1], phi uniform), each cell's centre ray tested.
double ray_traced_fraction(const Vector3<double>& r, const Vector3<double>& s, int n) {
  const Vector3<double> w = (s - r).normalized();
  const double a = std::asin(dipole::sun_radius_m / (s - r).norm());
  const Vector3<double> e1 = w.unitOrthogonal(), e2 = w.cross(e1);
  int lit = 0;
  for (int i = 0; i < n; ++i) {
    const double cos_t = 1.0 - (1.0 - std::cos(a)) * (i + 0.5) / n;
    const double sin_t = std::sqrt(1.0 - cos_t * cos_t);
    for (int j = 0; j < n; ++j) {
      const double phi = 2.0 * M_PI * (j + 0.5) / n;
      const Vector3<double> d = cos_t * w + sin_t * (std::cos(phi) * e1 + std::sin(phi) * e2);
      if (!ray_hits_earth(r, d)) ++lit;
    }
  }
  return double(lit) / double(n * n);
}

}  // namespace

TEST_CASE("Conical shadow fraction against rays traced to the Sun's disc", "[shadow]") {
  const Vector3<double> s(au, 0, 0);
  double worst = 0;
  int penumbra = 0, umbra = 0, sunlit = 0, antumbra = 0;
  // Altitudes from LEO to beyond the umbra's apex (1.38e6 km), the angle from the anti-Sun
  // direction swept across the shadow's edge.
  for (double h : {400e3, 2000e3, 35786e3, 2.0e9}) {
    const double rho = R_E + h;
    // Near the Earth about the cylinder's edge (near the cones' edges); beyond the apex about the
    // axis, where the Earth's disc lies inside the Sun's.
    const double centre = h < 1e8 ? std::asin(R_E / rho) : 0.0;
    const double step = h < 1e8 ? 8e-4 : 4e-4;
    for (int k = 0; k <= 40; ++k) {
      const double theta = centre + (k - 20) * step;
      const Vector3<double> r = rho * Vector3<double>(-std::cos(theta), std::sin(theta), 0.0);
      const dipole::illumination<double> got = dipole::conical_shadow<double>(r, s);
      const double want = ray_traced_fraction(r, s, 300);
      worst = std::max(worst, std::fabs(got.lit_fraction - want));
      // The grid's error: cells cut by the limb, about n of n^2 in the polar grid's worst row,
      // 1/n = 3.3e-3; the flat-disc formula's error O(a |1/b - cot b|) < 1e-4 (a = 4.7e-3 rad).
      CHECK(std::fabs(got.lit_fraction - want) < 4e-3);
      CHECK(got.lit_fraction >= 0.0);
      CHECK(got.lit_fraction <= 1.0);
      if (want == 1.0) CHECK(got.region == dipole::shadow_region::sunlit);
      if (want == 0.0) CHECK(got.region == dipole::shadow_region::umbra);
      switch (got.region) {
        case dipole::shadow_region::penumbra: ++penumbra; break;
        case dipole::shadow_region::umbra: ++umbra; break;
        case dipole::shadow_region::sunlit: ++sunlit; break;
        case dipole::shadow_region::antumbra: ++antumbra; break;
        case dipole::shadow_region::undefined: FAIL("undefined region"); break;
      }
    }
  }
  std::printf("conical shadow vs ray tracing: worst |fraction difference| %.2e\n", worst);
  // The sweep reaches every region.
  CHECK(penumbra > 20);
  CHECK(umbra > 10);
  CHECK(sunlit > 10);
  CHECK(antumbra > 0);
}

TEST_CASE("Cylindrical shadow against one ray along the Earth-Sun line", "[shadow]") {
  const Vector3<double> u = Vector3<double>(0.3, -0.8, 0.5).normalized();
  int hidden = 0;
  for (int k = 0; k < 2000; ++k) {
    // Points on a shell of 7000 km, spread by a golden-angle spiral.
    const double z = 1.0 - (k + 0.5) / 1000.0;
    const double phi = k * 2.399963229728653;
    const double rho = std::sqrt(1.0 - z * z);
    const Vector3<double> r = 7.0e6 * Vector3<double>(rho * std::cos(phi), rho * std::sin(phi), z);
    const dipole::illumination<double> got = dipole::cylindrical_shadow<double>(r, u);
    const bool want_hidden = ray_hits_earth(r, u);
    CHECK((got.lit_fraction == 0.0) == want_hidden);
    CHECK((got.region == dipole::shadow_region::umbra) == want_hidden);
    hidden += want_hidden ? 1 : 0;
  }
  // The cylinder's share of the shell: (1 - sqrt(1 - (R_E/r)^2)) / 2 = 0.29 of it.
  CHECK(hidden > 500);
  CHECK(hidden < 700);
}

TEST_CASE("Shadow functions: undefined inputs, float", "[shadow]") {
  const Vector3<double> s(au, 0, 0);
  const double nan = std::nan("");
  CHECK(dipole::conical_shadow<double>(Vector3<double>(1e6, 0, 0), s).region ==
        dipole::shadow_region::undefined);
  CHECK(std::isnan(dipole::conical_shadow<double>(Vector3<double>(nan, 0, 0), s).lit_fraction));
  CHECK(dipole::cylindrical_shadow<double>(Vector3<double>(0, 0, 0), Vector3<double>(1, 0, 0))
            .region == dipole::shadow_region::undefined);
  // Float: the angles b and c (1.2 rad) to about 1e-7 rad each, a (4.7e-3 rad) to 6e-8 of itself;
  // the fraction's slope across the penumbra is about 1 / (2a) per radian of c - b, so 2e-7 rad
  // of c - b moves it by 2e-5; 1e-4 leaves the segments' roundings room.
  const double rho = R_E + 500e3;
  const double theta = std::asin(R_E / rho);
  const Vector3<double> r = rho * Vector3<double>(-std::cos(theta), std::sin(theta), 0);
  const double d = dipole::conical_shadow<double>(r, s).lit_fraction;
  const float f = dipole::conical_shadow<float>(r.cast<float>(), s.cast<float>()).lit_fraction;
  CHECK(d > 0.1);
  CHECK(d < 0.9);
  std::printf("conical shadow float - double at the penumbra: %.2e\n", double(f) - d);
  CHECK(std::fabs(double(f) - d) < 1e-4);
}
