#pragma once
// Every tolerance of the suite, in one place, each as k * epsilon<S> * scale with k justified.

#include <cmath>
#include <limits>

namespace dipole::test {

template <class S>
constexpr S eps = std::numeric_limits<S>::epsilon();

/// Bound on |H_computed - H_exact| / K for the closed form at time t (docs/errata.md, "Accuracy").
/// In double it is the bound docs/errata.md justifies, (1e-14 + 2e-15 (w0 + we)|t|) K, i.e.
/// 45 eps for input rounding (Me, mu, i, eps, r0 -> K, w0), four sin/cos of <= 1 ulp and the
/// formula's products, plus 9 eps per radian of phase, which sin/cos inherit from the rounded
/// argument w0 t. The same multiples of epsilon are used for float.
template <class S>
S field_bound_over_K(S phase_rate_rad_s, S t_s) {
  using std::abs;
  return (S(45) + S(9) * phase_rate_rad_s * abs(t_s)) * eps<S>;
}

/// |‖unit_vector(v)‖ - 1|: squares and sum (3u, halved by the root), the root (u), the
/// division (u) give 3.5 u = 1.75 eps; rounded up to 2 eps. The test takes the norm in a wider
/// type, so its own error does not count.
template <class S>
constexpr S unit_norm_bound = S(2) * eps<S>;

/// |d(v/|v|)| <= 2 |dv| / |v|: a perturbation dv of v moves the unit vector by at most twice
/// its relative size (the perpendicular part once, the norm change once).
template <class S>
S unit_vector_bound(S field_bound_abs, S norm) {
  return S(2) * field_bound_abs / norm + unit_norm_bound<S>;
}

/// K = Me / (r0 r0 r0): three roundings plus the input's: 4 u = 2 eps, relative.
/// w0 = sqrt(mu / r0^3): 4 u before the root, halved, plus the root's u: 3 u, rounded to 2 eps.
template <class S>
constexpr S derived_scale_rel_bound = S(2) * eps<S>;

/// The vector dipole projected on the orbit axes against the closed form (contract: 1e-13 K).
/// Both paths see the same rounded angles; the vector path adds a 3x3 dot-product chain of
/// ~20 roundings of quantities <= 2K, and phase sums of up to ~12 rad (<= 8 eps each); 23 eps
/// was the worst of 40000 draws in either type. 64 eps = 1.4e-14 K in double.
template <class S>
constexpr S vector_vs_closed_form_over_K = S(64) * eps<S>;

}  // namespace dipole::test
