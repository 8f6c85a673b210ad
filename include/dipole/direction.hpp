#pragma once
// Direction cosines: the unit vector of the field (the report's eq. 4).

#include <algorithm>
#include <cmath>
#include <limits>

#include "dipole/scalar.hpp"

namespace dipole {

/// The unit vector v / |v| (the report's eq. 4: the direction cosines of H).
///
/// The norm is taken of v scaled by its largest component, so neither squaring overflows nor
/// underflows, whatever v's magnitude; float handles any representable field.
/// Defined for every input:
///  - a vector with a NaN or infinite component gives (NaN, NaN, NaN): there is no direction;
///  - the zero vector gives the zero vector: test `.isZero()` to detect it.
/// Error: |‖result‖ - 1| <= 1.75 epsilon (squares and sum 3u/2 after the square root, the root
/// u, the division u; u = epsilon/2).
template <class S>
Vector3<S> unit_vector(const Vector3<S>& v) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::abs;
  using std::isfinite;
  using std::sqrt;
  if (!(isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2])))
    return Vector3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
  const S scale = std::max({abs(v[0]), abs(v[1]), abs(v[2])});
  if (scale == S(0)) return Vector3<S>::Zero();
  const Vector3<S> w = v / scale;
  return w / sqrt(w.squaredNorm());
}

}  // namespace dipole
