#pragma once
// The angle between two rotation matrices, for the frame tests.

#include <cmath>

#include "dipole/scalar.hpp"

namespace dipole::test {

/// The angle of the rotation A B^T [rad]: ||A - B||_F = 2 sqrt(2) sin(theta / 2) for rotations.
inline double rotation_angle(const Matrix3<double>& a, const Matrix3<double>& b) {
  return 2.0 * std::asin((a - b).norm() / (2.0 * std::sqrt(2.0)));
}

}  // namespace dipole::test
