// The vector dipole, the frames and the rates allocate nothing: the pattern of
// test_no_alloc.cpp (a counting global operator new, Eigen's malloc guard live without NDEBUG)
// applied to the API of vector_dipole.hpp, frames.hpp and orbit_field_model::rate_O.
#include "support/counting_new.hpp"  // first: it sets up Eigen's malloc guard

#include "dipole/dipole.hpp"
#include "support/catch.hpp"

using dipole::test::allocation_count;

TEMPLATE_TEST_CASE("the vector path, rates and gradients allocate nothing", "[alloc]", float,
                   double) {
  using S = TestType;
  using namespace dipole;
  REQUIRE(dipole::test::allocation_counter_works());

  const long before = allocation_count.load();
  Eigen::internal::set_is_malloc_allowed(false);
  const orbit_params<S> p = report_case<S>();
  const orbit_field_model<S> model(p);
  const vector_dipole<S> dip = vector_dipole<S>::from_params(p);
  const vector_dipole<S> igrf =
      vector_dipole<S>::from_gauss_nT(S(-29350), S(-1410.3), S(4545.5), S(6371200));
  S sum = 0;
  for (long k = 0; k < 5400; ++k) {
    const S t = S(k);
    const state_N<S> s = circular_state_N(p, t);
    const S theta = earth_rotation_angle_rad(p, t);
    const Vector3<S> H = dcm_ON(s.r_N, s.v_N) * dip.field_N(s.r_N, theta);
    const Matrix3<S> G = dip.gradient_N(s.r_N, theta) + igrf.gradient_E(dcm_EN(theta) * s.r_N);
    Vector3<S> H_O, dH_O;
    model.field_and_rate_O(t, H_O, dH_O);
    sum += H[0] + G(0, 1) + dH_O[2] + model.rate_O(t)[1] + omega_ON_O(s.r_N, s.v_N)[1] +
           (dcm_NE(theta) * igrf.field_E(s.r_N))[2];
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(allocation_count.load() == before);
  CHECK(std::isfinite(sum));
}
