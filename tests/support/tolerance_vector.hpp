#pragma once
// Tolerances of the vector dipole, frames and rates tests, as k * epsilon<S> * scale with k
// justified. Kept apart from tolerance.hpp only to avoid a merge conflict; same conventions.

#include "support/tolerance.hpp"

namespace dipole::test {

/// |B_computed - B_exact| of vector_dipole::field_E / field_N, in units of k = Me / r^3, for
/// exact (already rounded) inputs. First-order running error: r_hat within 2 eps per component
/// (scaled norm, root, division), s = m.r_hat within 3.5 eps; 3 s r_hat then carries
/// 3 (3.5 + 2) + 3 = 19.5 eps, "- m" 1.5 eps, k = Me / r / r / r 1.5 eps on a vector of norm
/// <= 2 (3 eps), the final product 1 eps: 25 eps. Measured: 15.5 eps, worst of 2e6 draws in
/// float and in double.
template <class S>
constexpr S vector_field_over_k = S(25) * eps<S>;

/// |G_computed - G_exact| per entry of vector_dipole::gradient_E, in units of 3 Me / r^4.
/// First order: the r_hat (2 eps) and s (3.5 eps) errors enter terms of size <= 5: <= 30 eps;
/// about 8 roundings of partial sums <= 6: <= 24 eps; 3 Me / r^4 (five roundings, 2.5 eps) on
/// an entry <= 6: 15 eps. 69 eps, hence 72. Measured: 25.6 eps (float), 22.9 eps (double),
/// worst of 1e6 draws; the AutoDiff Jacobian of field_E has the same budget (measured 17 eps).
template <class S>
constexpr S vector_gradient_over_3k_r = S(72) * eps<S>;

/// |trace G| of gradient_E, in units of 3 Me / r^4: the diagonal sums to
/// 2 (s' - s) + 5 s (1 - |r_hat|^2) plus roundings, with s' the entrywise re-summed m.r_hat
/// (1.5 eps apart), |r_hat|^2 within 2 eps of 1, and ~12 roundings of terms <= 6 (18 eps):
/// 31 eps, hence 32. Measured 15.4 eps.
template <class S>
constexpr S vector_gradient_trace_over_3k_r = S(32) * eps<S>;

}  // namespace dipole::test
