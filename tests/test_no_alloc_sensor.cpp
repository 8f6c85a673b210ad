// The attitude, the random numbers and the magnetometer allocate nothing: the pattern of
// test_no_alloc.cpp (a counting global operator new, Eigen's malloc guard live without NDEBUG).
#include "support/counting_new.hpp"  // first: it sets up Eigen's malloc guard

#include <cmath>

#include "dipole/attitude.hpp"
#include "dipole/magnetometer.hpp"
#include "dipole/random.hpp"
#include "support/catch.hpp"

using dipole::test::allocation_count;

TEMPLATE_TEST_CASE("attitude, random and magnetometer allocate nothing", "[alloc]", float, double) {
  using S = TestType;
  using V = dipole::Vector3<S>;
  REQUIRE(dipole::test::allocation_counter_works());
  const S h = std::sqrt(S(0.5));
  const dipole::quaternion_sample<S> knots[] = {
      {S(0), S(1), S(0), S(0), S(0)}, {S(50), h, S(0), h, S(0)}, {S(100), S(0), S(1), S(0), S(0)}};
  const long before = allocation_count.load();
  Eigen::internal::set_is_malloc_allowed(false);
  S sum = 0;
  {
    const auto series = dipole::make_attitude_series<S>(knots, 3);
    const auto inertial = dipole::make_inertial_attitude<S>(h, h, S(0), S(0));
    const dipole::attitude_source<S> sources[] = {
        inertial.value, dipole::attitude_source<S>::orbit_aligned(),
        dipole::attitude_source<S>::from_series(series.value)};
    dipole::magnetometer_params<S> p;
    p.noise_density_T_rtHz = S(1e-9);
    p.drift_sigma_T = S(1e-7);
    p.drift_tau_s = S(20);
    p.lsb_T = S(1e-8);
    p.range_T = S(1e-4);
    const auto made = dipole::make_magnetometer<S>(p);
    dipole::magnetometer_run<S> run(made.value, 7);
    const V r(S(7e6), S(0), S(0)), v(S(0), S(7.5e3), S(0)), B_N(S(2e-5), S(-1e-5), S(3e-5));
    for (int k = 0; k < 100; ++k) {
      for (const auto& src : sources) {
        const auto a = src.at(S(k), r, v);
        const V B_B = dipole::field_B(a.value, B_N);
        sum += dipole::field_rate_B(a.value, B_N, V(S(1e-8), S(0), S(0)))[0] + run.next(B_B)[1];
      }
      sum += S(dipole::standard_normal(3u, 1u, std::uint64_t(k), 2u));
    }
    sum += S(made.value.drift_at(250).x_T[0] + made.value.white_noise_T(9)[2]);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(allocation_count.load() == before);
  CHECK(std::isfinite(sum));
}
