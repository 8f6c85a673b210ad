#pragma once
// Tolerances of the IGRF tests, each with its reason (kept apart from tolerance.hpp only to
// avoid merge conflicts; same conventions: k * epsilon<S> * scale, k justified).

#include <cmath>
#include <limits>

namespace dipole::test {

/// The official check values (igrf14syn output): the program's stated accuracy, 0.1 nT per
/// component (../shared/reference/README.md; an exact double synthesis reaches 0.014 nT
/// geocentric and 0.08 nT geodetic, so the bound has room but is not loose).
inline constexpr double igrf_official_nT = 0.1;

/// The bound for two independent double syntheses (ours and GeographicLib's
/// MagneticModel) [nT].
inline constexpr double igrf_independent_nT = 1e-3;

/// Rounding of one synthesis at degree 13, relative to |B|: ~120 V/W terms, each a product of
/// a rounded coefficient and a recursion value carrying ~n roundings, summed with
/// cancellation. Worst seen: 13.8 eps in float and ~9 eps in double over 2e5 random points
/// (r in [a, 1.2 a], any angle, any year); 32 eps gives a factor 2 of margin.
template <class S>
constexpr S igrf_synthesis_rel = S(32) * std::numeric_limits<S>::epsilon();

/// True if two paths of the same operations may round differently: a build that contracts
/// a * b + c into one fused operation may do so in one path and not the other.
inline constexpr bool may_fuse =
#if defined(__FMA__) || defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF)
    true;
#else
    false;
#endif

/// Two syntheses that both err by igrf_synthesis_rel: twice it, relative to |B|.
template <class S>
constexpr S igrf_two_syntheses_rel = S(2) * igrf_synthesis_rel<S>;

/// The same field from two algebraically equal formulas of a few operations (the degree-1
/// synthesis against the closed-form dipole, or a frame rotation of a vector): the sectorial
/// and column recursions to degree 2 and the closed form each take < 10 roundings of
/// quantities <= 2 |B|; 16 eps relative to |B|.
template <class S>
constexpr S short_formula_rel = S(16) * std::numeric_limits<S>::epsilon();

/// Entries of a product of two rotation matrices built from the same sines and cosines: each
/// entry is a 3-term dot product of rounded unit-size numbers, 3 u per term plus the
/// inputs' u: 4 eps absolute.
template <class S>
constexpr S rotation_entry_abs = S(4) * std::numeric_limits<S>::epsilon();

}  // namespace dipole::test
