// The time and Earth-orientation functions allocate nothing: a test-only global operator new
// counts every allocation, and Eigen's runtime malloc guard asserts on any of its own (built
// without NDEBUG so that the guard is live).
#include "support/counting_new.hpp"  // first: it sets up Eigen's malloc guard

#include <cmath>

#include "dipole/earth_orientation.hpp"
#include "dipole/time.hpp"
#include "support/catch.hpp"

using dipole::test::allocation_count;

TEST_CASE("time scales and frames allocate nothing", "[alloc]") {
  REQUIRE(dipole::test::allocation_counter_works());
  const long before = allocation_count.load();
  Eigen::internal::set_is_malloc_allowed(false);
  double sum = 0;
  for (int k = 0; k < 100; ++k) {
    const dipole::utc_civil t{2016, 12, 31, 23, 59, 59.5 + 0.01 * k};
    const auto utc = dipole::utc_to_julian_date(t);
    const auto tt = dipole::utc_to_tt(utc.value);
    const auto ut1 = dipole::utc_to_ut1(utc.value, -0.4);
    const auto year = dipole::decimal_year(utc.value);
    const dipole::earth_frame<double> f = dipole::earth_frame_at(tt.value, ut1.value, {1e-6, 2e-6});
    const dipole::earth_frame<float> g = dipole::teme_frame_at<float>(tt.value, ut1.value);
    const dipole::Vector3<double> r(7e6, 0.0, 0.0), v(0.0, 7.5e3, 0.0);
    sum += f.velocity_itrf(r, v)[0] + static_cast<double>(g.rate()(0, 0)) + year.value +
           dipole::gcrf_to_teme(tt.value, ut1.value)(0, 0) + dipole::gcrf_to_eme2000()(1, 1);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(allocation_count.load() == before);
  CHECK(std::isfinite(sum));
}
