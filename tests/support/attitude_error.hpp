#pragma once
// The error of an attitude estimate, for the attitude filters' tests.

#include <Eigen/Geometry>

#include "dipole/scalar.hpp"

namespace dipole::test {

/// The body error angles theta of C_true = (I - [theta x]) C_est: R(q_true q_est^-1) = I + [phi x]
/// with phi = 2 vec, so theta = -2 vec (to first order).
inline Vector3<double> error_angles(const Eigen::Quaterniond& truth,
                                    const Eigen::Quaterniond& est) {
  Eigen::Quaterniond d = truth * est.conjugate();
  if (d.w() < 0) d.coeffs() = -d.coeffs();
  return -2.0 * d.vec();
}

}  // namespace dipole::test
