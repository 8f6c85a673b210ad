#pragma once
// Whether a spacecraft is lit: the Earth's shadow as a cylinder and as cones (umbra, penumbra,
// antumbra), with the fraction of the Sun's disc seen. The Earth is a sphere of the WGS 84
// equatorial radius (the flattening moves the shadow's edge by at most 21 km, about 3 s of a LEO
// pass), no atmosphere (refraction and absorption widen the penumbra by a few seconds).
//
// Positions in any one frame (the GCRF with sun_direction.hpp's Sun), metres. Undefined, and then
// NaN with region `undefined`: a non-finite input, a spacecraft inside the Earth (|r| <= R_E) or
// the Sun on the spacecraft.

#include <cmath>
#include <limits>

#include "dipole/frames.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The Sun's radius [m]: the IAU 2015 nominal solar radius (Resolution B3).
inline constexpr double sun_radius_m = 6.957e8;

/// Where a spacecraft is relative to the Earth's shadow.
enum class shadow_region : unsigned char {
  sunlit,    ///< the whole disc seen
  penumbra,  ///< part of the disc hidden
  umbra,     ///< no part seen
  antumbra,  ///< the Earth inside the disc (an annular eclipse: beyond the umbra's apex)
  undefined  ///< an input out of the domain (see the file's comment)
};

/// What the spacecraft sees of the Sun: the fraction of the disc's area [0, 1] and the region.
template <class S>
struct illumination {
  S lit_fraction;
  shadow_region region;
};

namespace detail {
/// u - sin u for u in [0, 2 pi], without the cancellation at small u: below 1 its Taylor series
/// u^3/3! - u^5/5! + ... + u^19/19! (the next term, u^21/21!, is below 2e-20 for u < 1, 1.2e-19
/// of the value), above 1 the difference itself (it keeps u - sin u > 0.158 u).
template <class S>
S u_minus_sin_u(const S& u) noexcept {
  if (!(u < S(1))) return u - std::sin(u);
  const S v = u * u;
  // (u - sin u) / u^3 = sum_k (-1)^k v^k / (2k + 3)!, by Horner from k = 8 down.
  const long double inv_factorial[9] = {1.0L / 6,
                                        -1.0L / 120,
                                        1.0L / 5040,
                                        -1.0L / 362880,
                                        1.0L / 39916800,
                                        -1.0L / 6227020800.0L,
                                        1.0L / 1307674368000.0L,
                                        -1.0L / 355687428096000.0L,
                                        1.0L / 121645100408832000.0L};
  S p = scalar_cast<S>(inv_factorial[8]);
  for (int k = 7; k >= 0; --k) p = p * v + scalar_cast<S>(inv_factorial[k]);
  return u * v * p;
}
}  // namespace detail

/// The cylindrical shadow: lit unless the spacecraft is behind the Earth (r . u < 0) and within
/// R_E of the Earth-Sun line, |r - (r . u) u| < R_E (Vallado 2013, sec. 5.3, "cylindrical
/// shadow model"). u_sun_N: the unit vector to the Sun. Returns 1 (sunlit) or 0 (umbra).
template <class S>
illumination<S> cylindrical_shadow(const Vector3<S>& r_N, const Vector3<S>& u_sun_N) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const S R = scalar_cast<S>(wgs84::semi_major_axis_m);
  if (!r_N.allFinite() || !u_sun_N.allFinite() || !(r_N.norm() > R))
    return {std::numeric_limits<S>::quiet_NaN(), shadow_region::undefined};
  const S along = r_N.dot(u_sun_N);
  const bool hidden = along < S(0) && (r_N - along * u_sun_N).norm() < R;
  return hidden ? illumination<S>{S(0), shadow_region::umbra}
                : illumination<S>{S(1), shadow_region::sunlit};
}

/// The conical shadow with the penumbra fraction (Montenbruck & Gill, "Satellite Orbits", 2000,
/// sec. 3.4.2, eqs. 3.85-3.87): seen from the spacecraft, the Sun is a disc of angular radius
/// a = asin(R_sun / |s - r|), the Earth one of b = asin(R_E / |r|), their centres c apart,
/// c = acos(-r . (s - r) / (|r| |s - r|)). Then
///   c >= a + b:    sunlit, 1
///   c <= b - a:    umbra, 0
///   c <= a - b:    antumbra, 1 - (b / a)^2
///   otherwise:     penumbra, 1 - A / (pi a^2), with the overlap of the two discs
///                  A = a^2 acos(x / a) + b^2 acos((c - x) / b) - c y,
///                  x = (c^2 + a^2 - b^2) / (2 c), y = sqrt(a^2 - x^2)
/// (the discs taken as flat: their radii are below 0.02 rad from LEO upwards for the Sun, and
/// the area is exact to O(a^2) relative, 1e-5 of the fraction).
/// r_sun_N: the Sun's position [m] (sun_position<S>::r_N_m()).
template <class S>
illumination<S> conical_shadow(const Vector3<S>& r_N, const Vector3<S>& r_sun_N) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  using std::acos;
  using std::asin;
  using std::sqrt;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S R_E = scalar_cast<S>(wgs84::semi_major_axis_m);
  const S R_sun = static_cast<S>(sun_radius_m);
  const Vector3<S> to_sun = r_sun_N - r_N;
  const S r = r_N.norm(), d = to_sun.norm();
  if (!r_N.allFinite() || !r_sun_N.allFinite() || !(r > R_E) || !(d > R_sun))
    return {nan, shadow_region::undefined};
  const S a = asin(R_sun / d);
  const S b = asin(R_E / r);
  // The angle between -r and s - r, by atan2 (acos loses half the digits near 0 and pi).
  const S c = std::atan2(r_N.cross(to_sun).norm(), -r_N.dot(to_sun));
  if (c >= a + b) return {S(1), shadow_region::sunlit};
  if (c <= b - a) return {S(0), shadow_region::umbra};
  if (c <= a - b) return {S(1) - (b / a) * (b / a), shadow_region::antumbra};
  // The overlap as two circular segments, each rho^2 (u - sin u) / 2 with u twice the half-angle
  // its chord subtends at its circle's centre: the same A, without the cancellation of the
  // form above (from LEO b is 1.2 rad and acos((c - x) / b) near 0: in float the textbook sum
  // loses the whole fraction). The chord's half-length y from the triangle (a, b, c) by Heron.
  const S heron = (a + b + c) * (b + c - a) * (a - b + c) * (a + b - c);
  const S y = sqrt(std::fmax(heron, S(0))) / (S(2) * c);
  const S x = ((c - b) * (c + b) + a * a) / (S(2) * c);  // Sun's centre to the chord
  const S alpha_sun = std::atan2(y, x), alpha_earth = std::atan2(y, c - x);
  const S overlap = (a * a * detail::u_minus_sin_u(S(2) * alpha_sun) +
                     b * b * detail::u_minus_sin_u(S(2) * alpha_earth)) /
                    S(2);
  const S pi = scalar_cast<S>(constants::pi);
  const S lit = S(1) - overlap / (pi * a * a);
  return {std::fmin(std::fmax(lit, S(0)), S(1)), shadow_region::penumbra};
}

}  // namespace dipole
