// The attitude, the random numbers and the magnetometer allocate nothing: the pattern of
// test_no_alloc.cpp (a counting global operator new, Eigen's malloc guard live without NDEBUG).
#include "support/counting_new.hpp"  // first: it sets up Eigen's malloc guard

#include <cmath>

#include "dipole/attitude.hpp"
#include "dipole/attitude_from_vectors.hpp"
#include "dipole/attitude_mekf.hpp"
#include "dipole/earth_shadow.hpp"
#include "dipole/magnetometer.hpp"
#include "dipole/random.hpp"
#include "dipole/sun_direction.hpp"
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

TEMPLATE_TEST_CASE("Sun, shadow, attitude from vectors and the MEKF allocate nothing", "[alloc]",
                   float, double) {
  using S = TestType;
  using V = dipole::Vector3<S>;
  REQUIRE(dipole::test::allocation_counter_works());
  const dipole::vector_observation<S> obs[3] = {
      {V(S(1), S(0), S(0)), V(S(0), S(1), S(0)), S(1e-3)},
      {V(S(0), S(0), S(1)), V(S(0), S(0), S(1)), S(2e-3)},
      {V(S(0), S(1), S(1)), V(S(-1), S(0), S(1)), S(5e-3)}};
  dipole::Matrix6<S> P0 = dipole::Matrix6<S>::Identity() * S(1e-2);
  const long before = allocation_count.load();
  Eigen::internal::set_is_malloc_allowed(false);
  S sum = S(0);
  {
    const auto sun = dipole::sun_position_gcrf<S>(dipole::tai_instant{1'500'000'000, 0});
    sum += dipole::conical_shadow<S>(V(S(-7e6), S(0), S(0)), sun.r_N_m()).lit_fraction;
    sum += dipole::cylindrical_shadow<S>(V(S(-7e6), S(0), S(0)), sun.u_N).lit_fraction;
    sum += dipole::triad(obs[0], obs[1]).value.loss + dipole::q_method(obs).value.loss +
           dipole::quest(obs).value.loss;
    auto f = dipole::make_attitude_mekf<S>(Eigen::Quaternion<S>::Identity(), V::Zero(), P0,
                                           {S(5e-5), S(5e-7)});
    for (int k = 0; k < 10; ++k) {
      (void)f.value.propagate(V(S(1e-3), S(0), S(0)), S(1));
      (void)f.value.update_vector(V(S(1), S(0.01), S(0)), V(S(1), S(0), S(0)), S(1e-3));
    }
    sum += f.value.covariance()(0, 0);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(allocation_count.load() == before);
  CHECK(std::isfinite(sum));
}
