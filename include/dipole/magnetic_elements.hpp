#pragma once
// The magnetic elements of a field given in local north/east/down components (X, Y, Z of the
// geomagnetic literature): declination D, inclination I, horizontal intensity H, total
// intensity F, and their rates from the rate of (X, Y, Z).
//
// Definitions (Chulliat et al., The US/UK World Magnetic Model for 2025-2030, technical report,
// section "Magnetic elements"; the same in the IGRF papers):
//   H = sqrt(X^2 + Y^2),  F = sqrt(H^2 + Z^2),  D = atan2(Y, X),  I = atan2(Z, H)
// and, differentiating them,
//   dH = (X dX + Y dY) / H,   dF = (X dX + Y dY + Z dZ) / F,
//   dD = (X dY - Y dX) / H^2, dI = (H dZ - Z dH) / F^2.
//
// Where D is undefined: D is the angle of the horizontal field from the frame's north. It is
// undefined where H = 0 (at the magnetic dip poles, and wherever the field vanishes), and there
// D, dD/dt and dH/dt are NaN rather than atan2's arbitrary 0. Near such a point D is
// ill-conditioned (dD ~ |dB| / H). At a geographic pole D is defined, but only relative to the
// NED frame the field was given in: the field syntheses give NED there as the limit along the
// meridian of the given longitude (dipole/ned.hpp), so D at a pole is measured from that
// meridian's north direction (it changes with the longitude given, as the grid variation does).
// I and dF/dt are NaN only where F = 0 (the field vanishes). dI/dt is NaN where H = 0 too:
// H = |(X, Y)| has a kink there, so I = +-pi/2 has only one-sided rates.

#include <cmath>
#include <limits>
#include <type_traits>

#include "dipole/scalar.hpp"

namespace dipole {

/// D, I, H, F of one field: angles [rad], intensities in the field's unit (tesla at the API).
template <class S>
struct magnetic_elements {
  S declination_rad;  ///< D: east of north, in (-pi, pi]; NaN where H = 0
  S inclination_rad;  ///< I: below the horizontal (positive down), in [-pi/2, pi/2]; NaN where F = 0
  S horizontal;       ///< H = sqrt(X^2 + Y^2) [T]
  S total;            ///< F = |B| [T]
};

/// The rates of D, I, H, F per unit time of the given field rate (per year for the secular
/// variation in T/yr, per second for T/s).
template <class S>
struct magnetic_element_rates {
  S declination_rad;  ///< dD/dt [rad per time unit]; NaN where H = 0
  S inclination_rad;  ///< dI/dt [rad per time unit]; NaN where H = 0
  S horizontal;       ///< dH/dt [T per time unit]; NaN where H = 0
  S total;            ///< dF/dt [T per time unit]; NaN where F = 0
};

namespace detail {
/// sqrt(a^2 + b^2) without underflow or overflow for the floating-point types (std::hypot);
/// an AutoDiff scalar has no hypot and takes the plain formula.
template <class S>
S hypot_of(const S& a, const S& b) noexcept {
  if constexpr (std::is_floating_point_v<S>) {
    return std::hypot(a, b);
  } else {
    using std::sqrt;
    return sqrt(a * a + b * b);
  }
}
}  // namespace detail

/// The elements of the field B_NED = (X, Y, Z) (north, east, down).
template <class S>
magnetic_elements<S> magnetic_elements_from_NED(const Vector3<S>& B_NED) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::atan2;
  const S& X = B_NED[0];
  const S& Y = B_NED[1];
  const S& Z = B_NED[2];
  const S nan = std::numeric_limits<S>::quiet_NaN();
  magnetic_elements<S> e;
  e.horizontal = detail::hypot_of<S>(X, Y);
  e.total = detail::hypot_of<S>(e.horizontal, Z);
  e.declination_rad = e.horizontal > S(0) ? S(atan2(Y, X)) : nan;
  e.inclination_rad = e.total > S(0) ? S(atan2(Z, e.horizontal)) : nan;
  return e;
}

/// The rates of the elements from the field B_NED = (X, Y, Z) and its rate dB_NED = (dX, dY, dZ)
/// in the same frame (the frame itself not turning, as the local frame at a fixed point). The
/// quotients are taken through the unit ratios X/H, Y/H, H/F, Z/F, so that no H^2 or F^2 under-
/// or overflows.
template <class S>
magnetic_element_rates<S> magnetic_element_rates_from_NED(const Vector3<S>& B_NED,
                                                          const Vector3<S>& dB_NED) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S H = detail::hypot_of<S>(B_NED[0], B_NED[1]);
  const S F = detail::hypot_of<S>(H, B_NED[2]);
  magnetic_element_rates<S> r{nan, nan, nan, nan};
  if (F > S(0)) r.total = (B_NED[0] * dB_NED[0] + B_NED[1] * dB_NED[1] + B_NED[2] * dB_NED[2]) / F;
  if (!(H > S(0))) return r;
  const S north = B_NED[0] / H, east = B_NED[1] / H;  // cos D, sin D
  r.horizontal = north * dB_NED[0] + east * dB_NED[1];
  r.declination_rad = (north * dB_NED[1] - east * dB_NED[0]) / H;
  r.inclination_rad = ((H / F) * dB_NED[2] - (B_NED[2] / F) * r.horizontal) / F;
  return r;
}

}  // namespace dipole
