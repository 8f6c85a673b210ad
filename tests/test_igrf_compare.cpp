// The IGRF along an orbit in orbit-frame components (model_field_O) and the dipole-vs-IGRF
// comparison. Three independent paths meet: the degree-1 IGRF through model_field_O's frames,
// the vector dipole of tests/support/vector_reference.hpp (written from the physics), and the
// closed form of orbit_field_model.
#include <cmath>

#include "dipole/epoch_dipole.hpp"
#include "dipole/igrf_compare.hpp"
#include "support/catch.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/tolerance.hpp"
#include "support/vector_reference.hpp"

using namespace dipole;

namespace {
/// An orbit with every phase nonzero, with the epoch dipole of `year`.
template <class S>
orbit_params<S> test_orbit(S year) {
  orbit_params<S> p = report_case<S>(20);
  p.inclination_rad = deg_to_rad<S>(97.4L);
  p.raan_rad = deg_to_rad<S>(-35.0L);
  p.arg_lat0_rad = deg_to_rad<S>(12.5L);
  p.gmst0_rad = deg_to_rad<S>(200.0L);
  p.earth_rate_rad_s = S(7.2921150e-5);
  return make_epoch_dipole<S>(double(year)).value.apply_to(p);
}
}  // namespace

TEMPLATE_TEST_CASE(
    "model_field_O of the IGRF at degree 1 equals the vector dipole in the orbit frame",
    "[igrf][compare]", float, double) {
  using S = TestType;
  const orbit_params<S> p = test_orbit<S>(S(2025));
  const auto deg1 = make_igrf_model<S>(2025.0, 1).value;
  const S K = p.field_scale_T();
  for (int k = 0; k <= 60; ++k) {
    const S t = S(100) * S(k);
    const Vector3<S> ref = test::vector_reference_field_O(p, t);
    // Both see the same rounded angles and phases; each is a short formula of quantities
    // <= 2K, so their difference is rounding, bounded like the closed form's (docs/errata.md, "Accuracy").
    const S w = p.mean_motion_rad_s() + p.earth_rate_rad_s;
    CHECK((model_field_O(p, deg1, t) - ref).norm() <= S(2) * test::field_bound_over_K<S>(w, t) * K);
  }
}

TEMPLATE_TEST_CASE("the epoch dipole's closed form and the degree-1 IGRF agree to rounding",
                   "[igrf][compare]", float, double) {
  using S = TestType;
  const orbit_params<S> p = test_orbit<S>(S(2025));
  const auto deg1 = make_igrf_model<S>(2025.0, 1).value;
  const dipole_igrf_comparison<S> c = compare_dipole_igrf(p, deg1, S(0), S(10), 541);
  CHECK(c.samples == 541);
  // |B| >= K, so relative errors are bounded by the absolute bound over K at t <= 5400 s
  // (twice: both sides err), and an angle by the relative vector error.
  const S bound =
      S(2) * test::field_bound_over_K<S>(p.mean_motion_rad_s() + p.earth_rate_rad_s, S(5400));
  CHECK(c.max_vector_rel <= bound);
  CHECK(c.max_angle_rad <= bound);
  CHECK(c.max_magnitude_rel <= bound);
  CHECK(c.rms_angle_rad <= c.max_angle_rad);
}

TEST_CASE("along a day of orbits the epoch dipole is the best dipole for the full IGRF",
          "[igrf][compare]") {
  // The degree-1 terms are the least-squares dipole of the field over a sphere (the vector
  // spherical harmonics of different degrees are orthogonal: Lowes-Mauersberger), so a day of
  // samples, which covers the sphere, must find every other dipole worse in RMS: the report's
  // 1970s constants, the pole longitude with the wrong sign (a convention bug) and a moment
  // 3 % too large.
  const auto full = make_igrf_model<double>(2025.0).value;
  for (const long double inclination_deg : {97.4L, 51.6L}) {
    INFO("inclination " << double(inclination_deg));
    orbit_params<double> p = test_orbit<double>(2025.0);
    p.inclination_rad = deg_to_rad<double>(inclination_deg);
    const orbit_params<double> rc = report_case<double>(20);
    orbit_params<double> old = p, flipped = p, strong = p;
    old.moment_Wbm = rc.moment_Wbm;
    old.tilt_rad = rc.tilt_rad;
    old.pole_lon_rad = rc.pole_lon_rad;
    flipped.pole_lon_rad = -p.pole_lon_rad;
    strong.moment_Wbm = 1.03 * p.moment_Wbm;
    const auto epoch = compare_dipole_igrf(p, full, 0.0, 30.0, 2880);
    CHECK(epoch.samples == 2880);
    CHECK(epoch.rms_vector_rel < compare_dipole_igrf(old, full, 0.0, 30.0, 2880).rms_vector_rel);
    CHECK(epoch.rms_vector_rel <
          compare_dipole_igrf(flipped, full, 0.0, 30.0, 2880).rms_vector_rel);
    CHECK(epoch.rms_vector_rel < compare_dipole_igrf(strong, full, 0.0, 30.0, 2880).rms_vector_rel);
    // The non-dipole field is a sizeable part of the field at 500 km (~1/3 of |B| in RMS,
    // most in the South Atlantic Anomaly), but no dipole field reverses: an angle above
    // 1 deg somewhere, below 90 deg everywhere.
    CHECK(epoch.max_angle_rad > deg_to_rad<double>(1.0L));
    CHECK(epoch.max_angle_rad < deg_to_rad<double>(90.0L));
    CHECK(epoch.rms_angle_rad < epoch.max_angle_rad);
    CHECK(epoch.rms_vector_rel < epoch.max_vector_rel);
    CHECK(epoch.t_max_angle_s >= 0.0);
    CHECK(epoch.t_max_angle_s < 86400.0);
  }
}
