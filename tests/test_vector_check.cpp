// Independent check: the inertial vector dipole projected on the orbit axes equals the closed
// form within 1e-13 K, over random parameters, phases and times (docs/style.md, point 9).
#include <random>

#include "dipole/dipole.hpp"
#include "support/catch.hpp"
#include "support/tolerance.hpp"
#include "support/vector_reference.hpp"

using namespace dipole;

TEMPLATE_TEST_CASE("closed form equals the projected vector dipole", "[vector]", float, double) {
  using S = TestType;
  std::mt19937_64 rng(0x5eedULL);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  const double pi = double(constants::pi);
  const bool report_phase = GENERATE(true, false);
  S worst = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    orbit_params<S> p = report_case<S>();
    p.moment_Wbm = S(uni(1e15, 1e16));
    p.mu_m3_s2 = S(uni(1e14, 1e15));
    p.inclination_rad = S(uni(0, pi));
    p.radius_m = S(uni(6.4e6, 5e7));
    p.earth_rate_rad_s = S(uni(-1e-4, 1e-4));
    p.tilt_rad = S(uni(0, pi));
    if (!report_phase) {
      p.raan_rad = S(uni(-pi, pi));
      p.arg_lat0_rad = S(uni(-pi, pi));
      p.gmst0_rad = S(uni(-pi, pi));
      p.pole_lon_rad = S(uni(-pi, pi));
    }
    REQUIRE(validate(p).ok());
    // |t| up to 2e4 s keeps the phase below ~100 rad for the fastest orbits drawn.
    const S t = S(uni(-2e4, 2e4));
    const orbit_field_model<S> model(p);
    const Vector3<S> H = model.field_O(t);
    const Vector3<S> H_vec = test::vector_reference_field_O(p, t);
    // Both paths round w0 t the same way, so no phase term: only the formula's rounding.
    worst = std::max(worst, (H - H_vec).norm() / model.field_scale_T());
  }
  INFO("worst |dH|/K = " << worst << " = " << worst / test::eps<S> << " eps");
  CHECK(worst <= test::vector_vs_closed_form_over_K<S>);
}
