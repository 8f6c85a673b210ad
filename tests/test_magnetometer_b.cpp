// A second translation unit with the sensor headers in the same binary as test_magnetometer.cpp:
// a missing `inline` in attitude.hpp, random.hpp or magnetometer.hpp fails the link
// (STYLE.md point 11).
#include "dipole/attitude.hpp"
#include "dipole/magnetometer.hpp"
#include "dipole/random.hpp"
#include "support/catch.hpp"

TEST_CASE("the sensor headers link from two translation units", "[magnetometer]") {
  dipole::magnetometer_params<double> p;
  p.noise_density_T_rtHz = 2e-9;
  p.sample_rate_Hz = 2;  // sigma = 2e-9 T exactly
  p.seed = 5;
  const auto m = dipole::make_magnetometer<double>(p);
  REQUIRE(m.ok());
  // The model's white noise is sigma times random.hpp's normal of (seed, k, stream 0, axis).
  CHECK(m.value.white_noise_T(11)[1] == 2e-9 * dipole::standard_normal(5u, 0u, 11u, 1u));
  CHECK(dipole::detail::floor_log2(std::uint64_t{1} << 40) == 40);
}
