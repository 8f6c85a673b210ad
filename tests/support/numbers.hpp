#pragma once
// The constants the test sources write for themselves (pi, double's epsilon, degrees and
// radians, nanotesla), one copy for all: a unity build of an area program puts many test sources in one
// translation unit, where file-local copies of the same name would clash. Take them with
// using-declarations (`using dipole::test::numbers::pi;`), which may repeat.

#include <limits>

namespace dipole::test::numbers {

/// pi rounded to double, written here rather than taken from the library (the same double as
/// double(dipole::constants::pi)).
inline constexpr double pi = 3.14159265358979323846;
/// Radians per degree and degrees per radian, from that pi (each rounded once).
inline constexpr double deg = pi / 180;
inline constexpr double deg_per_rad = 180 / pi;
/// Nanotesla per tesla.
inline constexpr double nT = 1e9;
/// double's machine epsilon.
inline constexpr double eps = std::numeric_limits<double>::epsilon();

/// Degrees to radians through a long double pi written here, rounded to double once at the end.
inline double rad(double degrees) {
  return double(static_cast<long double>(degrees) * (3.14159265358979323846264338327950288L / 180));
}

}  // namespace dipole::test::numbers
