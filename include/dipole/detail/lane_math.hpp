#pragma once
// Branch-free double-precision sin/cos, atan2 and angle reduction for lane loops: plain IEEE
// arithmetic (no libm call, no table), so that a loop over lanes calling them vectorises. Used
// by the fast SGP4 batch (dipole/sgp4_batch.hpp, sgp4_propagate_batch_fast).
//
// Methods and bounds (double, round to nearest, no FMA assumed):
//  - Argument reduction: Cody & Waite, "Software Manual for the Elementary Functions", 1980,
//    ch. 8: x - k c1 - k c2 - k c3 with pi/2 (or 2 pi) split into two 33-bit parts and a
//    53-bit tail (the splits are the exact binary expansion of pi, computed with Python's
//    fractions from 150 decimal digits). k c1 and k c2 are exact for |k| < 2^20, so for
//    |x| < 1.6e6 rad (pi/2) or 6.5e6 rad (2 pi) the reduced argument carries at most
//    2 ulp(r) + |k| 2^-120 absolute error.
//  - sin and cos on |r| <= pi/4: their Taylor series to r^15 and r^16 (coefficients 1/n!,
//    exact rational, rounded once); the truncation is below (pi/4)^17/17! = 4.6e-17 and
//    (pi/4)^18/18! = 2.0e-18 (< 0.5 ulp of results >= 0.7 ... and relative to r for sin),
//    Horner's evaluation in r^2 adds at most 1.5 ulp. Bound: 3 ulp of the result, plus the
//    reduction's error, for |x| < 1.6e6 rad (tests/test_sgp4_batch.cpp measures it against
//    glibc's sin/cos, itself < 1 ulp).
//  - atan on [0, 1]: three halvings atan z = 2 atan(z / (1 + sqrt(1 + z^2))) (each exact in
//    real arithmetic, each adding at most 3 ulp relative in double) to |z| <= tan(pi/32) =
//    0.0985, then the Taylor series to z^15 (truncation < z^17/17 < 4.1e-19 relative);
//    atan2 by the octant identities. Bound: 12 ulp relative to atan2's value plus 1 ulp of
//    pi (the identities' pi/2 - a and pi - a). atan2(0, 0) is NaN here (not needed by SGP4).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "dipole/detail/vw_pair.hpp"  // DIPOLE_ALWAYS_INLINE

// The functions compile to branch-free vector code only where GCC may drop errno and FP-trap
// semantics (no-math-errno: a sqrt keeps a libm call for errno otherwise; no-trapping-math: a
// select on a comparison may stay a branch). Neither changes a value. GCC takes them from a
// pragma (an optimize attribute does not reach the errno handling) and inlines only between
// functions of the same options: the fast kernels of dipole/sgp4_batch.hpp are defined in the
// same region (DIPOLE_LANE_MATH_BEGIN .. DIPOLE_LANE_MATH_END), fp-contract=off included so
// that the exact kernel's blocks among them stay exact.
#if defined(__GNUC__) && !defined(__clang__)
#define DIPOLE_LANE_MATH_BEGIN \
  _Pragma("GCC push_options")  \
      _Pragma("GCC optimize(\"fp-contract=off\", \"no-math-errno\", \"no-trapping-math\")")
#define DIPOLE_LANE_MATH_END _Pragma("GCC pop_options")
// The region's options with contraction, for kernels that promise a bound rather than equality
// (a function's optimize attribute replaces the region's options: all three are restated).
#define DIPOLE_LANE_MATH_CONTRACT optimize("fp-contract=fast", "no-math-errno", "no-trapping-math")
#else
#define DIPOLE_LANE_MATH_BEGIN
#define DIPOLE_LANE_MATH_END
#define DIPOLE_LANE_MATH_CONTRACT
#endif

DIPOLE_LANE_MATH_BEGIN
namespace dipole::detail::lane_math {

inline constexpr double round_magic = 6755399441055744.0;  // 1.5 x 2^52: x + this - this = rint x

/// pi/2 = half_pi_1 + half_pi_2 + half_pi_3 (33 + 33 + 53 bits).
inline constexpr double half_pi_1 = 0x1.921fb54400000p+0;
inline constexpr double half_pi_2 = 0x1.0b4611a600000p-34;
inline constexpr double half_pi_3 = 0x1.3198a2e037073p-69;
inline constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
/// 2 pi = two_pi_1 + two_pi_2 + two_pi_3.
inline constexpr double two_pi_1 = 0x1.921fb54400000p+2;
inline constexpr double two_pi_2 = 0x1.0b4611a600000p-32;
inline constexpr double two_pi_3 = 0x1.3198a2e037073p-67;
inline constexpr double one_over_two_pi = 0x1.45f306dc9c883p-3;
inline constexpr double pi = 0x1.921fb54442d18p+1;
inline constexpr double half_pi = 0x1.921fb54442d18p+0;

/// 1/sqrt x and sqrt x for normal x > 0 (the kernels check their arguments apart), without libm: GCC keeps
/// a libm call behind std::sqrt for errno unless the whole translation unit has
/// -fno-math-errno (neither an optimize attribute nor pragma reaches that pass), and that
/// branch stops a loop from vectorising. 1/sqrt x from the exponent halved (the integer
/// shift-and-subtract estimate, relative error < 3.5e-2; C. Lomont, "Fast inverse square
/// root", 2003, for the constant's derivation), four Newton steps r (3 - x r^2) / 2 (each
/// squares the relative error: 3.5e-2 -> 1.8e-3 -> 5e-6 -> 4e-11 -> 2e-21), then x r: within
/// 4 ulp of sqrt x (1/sqrt x: within 3 ulp).
DIPOLE_ALWAYS_INLINE inline double rsqrt_positive(double x) noexcept {
  std::uint64_t bits;  // unsigned: defined (and wrapping) for the x <= 0 of failing lanes too
  std::memcpy(&bits, &x, sizeof bits);
  bits = 0x5fe6eb50c7b537a9u - (bits >> 1);
  double r;
  std::memcpy(&r, &bits, sizeof r);
  const double half_x = 0.5 * x;
  r = r * (1.5 - half_x * r * r);
  r = r * (1.5 - half_x * r * r);
  r = r * (1.5 - half_x * r * r);
  r = r * (1.5 - half_x * r * r);
  return r;
}
DIPOLE_ALWAYS_INLINE inline double sqrt_positive(double x) noexcept {
  return x * rsqrt_positive(x);
}

/// The largest |d| sincos_small takes.
inline constexpr double small_angle = 0.125;

/// sin d and cos d for |d| <= small_angle: the Taylor series to d^9 and d^10 (truncation below
/// d^11/11! = 2.9e-18, relative to sin d below d^10/11! = 2.4e-17, 0.11 ulp, and d^12/12! =
/// 3.1e-20), Horner's evaluation in d^2: within 1.2 ulp of the result.
DIPOLE_ALWAYS_INLINE inline void sincos_small(double d, double& s, double& c) noexcept {
  const double z = d * d;
  s = d + d * z * (-1.0 / 6.0 + z * (1.0 / 120.0 + z * (-1.0 / 5040.0 + z * (1.0 / 362880.0))));
  c = 1.0 - 0.5 * z +
      z * z * (1.0 / 24.0 + z * (-1.0 / 720.0 + z * (1.0 / 40320.0 + z * (-1.0 / 3628800.0))));
}

/// sin(x + d) and cos(x + d) from s0 = sin x, c0 = cos x, |d| <= small_angle, by the angle
/// addition formulas: the error of (s0, c0) plus sincos_small's plus 2 ulp of 1.
DIPOLE_ALWAYS_INLINE inline void rotate(double s0, double c0, double d, double& s,
                                        double& c) noexcept {
  double sd, cd;
  sincos_small(d, sd, cd);
  s = s0 * cd + c0 * sd;
  c = c0 * cd - s0 * sd;
}

/// x - 2 pi k, k = rint(x / 2 pi): the angle in [-pi, pi] (up to the rounding above).
DIPOLE_ALWAYS_INLINE inline double reduce_turn(double x) noexcept {
  const double k = (x * one_over_two_pi + round_magic) - round_magic;
  return ((x - k * two_pi_1) - k * two_pi_2) - k * two_pi_3;
}

/// sin x and cos x together.
DIPOLE_ALWAYS_INLINE inline void sincos(double x, double& s, double& c) noexcept {
  const double k = (x * two_over_pi + round_magic) - round_magic;
  // k mod 4 as k/4 - rint(k/4): 0, 0.25, +-0.5, -0.25 for quadrants 0, 1, 2, 3 (in doubles,
  // so that the selects below vectorise on SSE2 too).
  const double k4 = k * 0.25;
  const double quarter = k4 - ((k4 + round_magic) - round_magic);
  const double r = ((x - k * half_pi_1) - k * half_pi_2) - k * half_pi_3;
  const double z = r * r;
  // sin r = r (1 - z/3! + z^2/5! - ... - z^7/15!), cos r = 1 - z/2! + ... + z^8/16!
  const double ps =
      -1.0 / 6.0 +
      z * (1.0 / 120.0 + z * (-1.0 / 5040.0 +
                              z * (1.0 / 362880.0 +
                                   z * (-1.0 / 39916800.0 +
                                        z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0))))));
  const double sin_r = r + r * z * ps;
  const double pc =
      1.0 / 24.0 +
      z * (-1.0 / 720.0 +
           z * (1.0 / 40320.0 + z * (-1.0 / 3628800.0 + z * (1.0 / 479001600.0 +
                                                             z * (-1.0 / 87178291200.0 +
                                                                  z * (1.0 / 20922789888000.0))))));
  const double cos_r = 1.0 - 0.5 * z + z * z * pc;
  const bool odd = (quarter == 0.25) | (quarter == -0.25);  // | not ||: no branch
  const bool half = (quarter == 0.5) | (quarter == -0.5);
  const double s0 = odd ? cos_r : sin_r;
  const double c0 = odd ? sin_r : cos_r;
  s = (half | (quarter == -0.25)) ? -s0 : s0;  // quadrants 2, 3
  c = (half | (quarter == 0.25)) ? -c0 : c0;   // quadrants 1, 2
}

/// Whether |x[l]| > limit for any lane: the block-wide tests, in a loop of their own (a sum or
/// an early exit inside a lane loop would keep that loop from vectorising).
template <std::size_t N>
DIPOLE_ALWAYS_INLINE inline bool any_beyond(const double (&x)[N], double limit) noexcept {
  std::int64_t any = 0;  // an integer OR: a reduction the vectoriser takes
  for (std::size_t l = 0; l < N; ++l) any |= std::fabs(x[l]) > limit ? std::int64_t(1) : 0;
  return any != 0;
}

/// atan2(y, x) in [-pi, pi] (atan2(0, 0) is NaN).
DIPOLE_ALWAYS_INLINE inline double atan2(double y, double x) noexcept {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const bool swap = ay > ax;
  double z = (swap ? ax : ay) / (swap ? ay : ax);  // in [0, 1]
  z = z / (1.0 + sqrt_positive(1.0 + z * z));
  z = z / (1.0 + sqrt_positive(1.0 + z * z));
  z = z / (1.0 + sqrt_positive(1.0 + z * z));
  const double w = z * z;
  // atan z = z (1 - w/3 + w^2/5 - ... - w^7/15)
  const double p =
      -1.0 / 3.0 +
      w * (1.0 / 5.0 +
           w * (-1.0 / 7.0 +
                w * (1.0 / 9.0 + w * (-1.0 / 11.0 + w * (1.0 / 13.0 + w * (-1.0 / 15.0))))));
  double a = 8.0 * (z + z * w * p);
  a = swap ? half_pi - a : a;
  a = x < 0.0 ? pi - a : a;
  return y < 0.0 ? -a : a;
}

}  // namespace dipole::detail::lane_math
DIPOLE_LANE_MATH_END
