#pragma once
// The spherical-harmonic synthesis of dipole/igrf_model.hpp at many points in one call: the
// points go through the recursion a few at a time ("lanes") in lock-step, so that each step of
// the recursion is one vector operation across the lanes' points (SSE2 on baseline x86-64).

#include <cmath>
#include <cstddef>

#include "dipole/detail/igrf_factors.hpp"
#include "dipole/igrf_model.hpp"

namespace dipole {

/// The lane width igrf_field_E_batch uses by default, the fastest measured
/// (bench/bench_igrf.cpp, GCC 12 -O3): with SSE2 only, 2 doubles (one register per value:
/// 4 or 8 run out of the 16 registers) and 8 floats; with AVX, 8 of either.
template <class S>
inline constexpr int igrf_batch_default_lanes =
#if defined(__AVX__)
    8;
#else
    sizeof(S) <= 4 ? 8 : 2;
#endif

/// The only code that reads an igrf_model's folded terms besides the model itself (the model
/// befriends it): the lane kernel of igrf_field_E_batch.
template <class S>
struct igrf_batch_access {
  /// B [T] in E components at the L points (x, y, z) [m]: the same operations, in the same
  /// order, as igrf_model::synthesise_E (the M&G section 3.2 recursion; see there), applied to
  /// L points at once. Without floating-point contraction (no FMA: the x86-64 baseline) each
  /// lane is therefore bit-identical to field_E at its point.
  template <int L>
  static void lanes(const igrf_model<S>& model, const S* x, const S* y, const S* z, S* bx, S* by,
                    S* bz) noexcept {
    using std::sqrt;
    namespace d = detail;
    constexpr auto N = static_cast<std::size_t>(L);
    constexpr int T = d::igrf_term_size;
    const int top = model.max_degree_ + 1;  // the gradient of degree n uses degree n + 1
    const S a = model.a_;
    S xa[N], ya[N], za[N], aa[N], r0[N];
    for (std::size_t l = 0; l < N; ++l) {
      const S inv_r2 = S(1) / (x[l] * x[l] + y[l] * y[l] + z[l] * z[l]);
      const S a_r2 = a * inv_r2;  // a / r^2
      xa[l] = x[l] * a_r2;
      ya[l] = y[l] * a_r2;
      za[l] = z[l] * a_r2;
      aa[l] = a * a_r2;
      r0[l] = sqrt(aa[l]);  // V_00 = a / r
    }
    S bxV[N], bxW[N], byV[N], byW[N], bzV[N], bzW[N];
    S V1[N], V2[N], W1[N], W2[N];
    const S* terms = model.terms_.data();
    {  // Column 0: W_n0 = 0. V_00 and V_10 carry no weight (there is no degree 0).
      const S k1 = terms[T + d::igrf_k1];
      for (std::size_t l = 0; l < N; ++l) {
        bxV[l] = byV[l] = bzV[l] = bxW[l] = byW[l] = bzW[l] = S(0);
        V2[l] = r0[l];
        V1[l] = k1 * za[l] * V2[l];  // V_10
      }
      for (int n = 2; n <= top; ++n) {
        const S* tn = terms + T * n;
        const S k1n = tn[d::igrf_k1], k2n = tn[d::igrf_k2];
        const S wx = tn[d::igrf_xV], wy = tn[d::igrf_yV], wz = tn[d::igrf_zV];
        for (std::size_t l = 0; l < N; ++l) {
          const S V = k1n * za[l] * V1[l] - k2n * aa[l] * V2[l];
          bxV[l] += wx * V;
          byV[l] += wy * V;
          bzV[l] += wz * V;
          V2[l] = V1[l];
          V1[l] = V;
        }
      }
    }
    S Vd[N], Wd[N];  // the diagonal V_mm, W_mm
    for (std::size_t l = 0; l < N; ++l) {
      Vd[l] = r0[l];
      Wd[l] = S(0);
    }
    for (int m = 1; m <= top; ++m) {
      const S fd = static_cast<S>(2 * m - 1);
      const S* t = terms + T * d::igrf_column_start(m);
      for (std::size_t l = 0; l < N; ++l) {
        const S Vn = fd * (xa[l] * Vd[l] - ya[l] * Wd[l]);
        Wd[l] = fd * (xa[l] * Wd[l] + ya[l] * Vd[l]);
        Vd[l] = Vn;
        bxV[l] += t[d::igrf_xV] * Vd[l];
        bxW[l] += t[d::igrf_xW] * Wd[l];
        byV[l] += t[d::igrf_yV] * Vd[l];
        byW[l] += t[d::igrf_yW] * Wd[l];
        bzV[l] += t[d::igrf_zV] * Vd[l];
        bzW[l] += t[d::igrf_zW] * Wd[l];
      }
      if (m == top) break;
      const S* t1 = t + T;
      for (std::size_t l = 0; l < N; ++l) {
        V2[l] = Vd[l];
        W2[l] = Wd[l];
        V1[l] = t1[d::igrf_k1] * za[l] * Vd[l];
        W1[l] = t1[d::igrf_k1] * za[l] * Wd[l];
        bxV[l] += t1[d::igrf_xV] * V1[l];
        bxW[l] += t1[d::igrf_xW] * W1[l];
        byV[l] += t1[d::igrf_yV] * V1[l];
        byW[l] += t1[d::igrf_yW] * W1[l];
        bzV[l] += t1[d::igrf_zV] * V1[l];
        bzW[l] += t1[d::igrf_zW] * W1[l];
      }
      for (int j = 2; j <= top - m; ++j) {
        const S* tn = t + T * j;
        const S k1n = tn[d::igrf_k1], k2n = tn[d::igrf_k2];
        const S wxV = tn[d::igrf_xV], wxW = tn[d::igrf_xW], wyV = tn[d::igrf_yV],
                wyW = tn[d::igrf_yW], wzV = tn[d::igrf_zV], wzW = tn[d::igrf_zW];
        for (std::size_t l = 0; l < N; ++l) {
          const S f1 = k1n * za[l], f2 = k2n * aa[l];
          const S V = f1 * V1[l] - f2 * V2[l];
          const S W = f1 * W1[l] - f2 * W2[l];
          bxV[l] += wxV * V;
          bxW[l] += wxW * W;
          byV[l] += wyV * V;
          byW[l] += wyW * W;
          bzV[l] += wzV * V;
          bzW[l] += wzW * W;
          V2[l] = V1[l];
          V1[l] = V;
          W2[l] = W1[l];
          W1[l] = W;
        }
      }
    }
    for (std::size_t l = 0; l < N; ++l) {
      bx[l] = bxV[l] + bxW[l];
      by[l] = byV[l] + byW[l];
      bz[l] = bzV[l] + bzW[l];
    }
  }
};

/// B [T] in Earth-fixed components at `count` Earth-fixed points (x_m[k], y_m[k], z_m[k]) [m],
/// into (Bx_T[k], By_T[k], Bz_T[k]): the same values as model.field_E at each point (bit for
/// bit on a build without FMA contraction; see igrf_batch_access::lanes), Lanes points at a
/// time. The points' arrays are structure-of-arrays; an output array may be an input array
/// (in place), otherwise they must not overlap. A tail of count % Lanes points goes through
/// the same kernel, padded with copies of its first point. No allocation; count = 0 does
/// nothing. A model that failed to build gives NaN, like field_E.
template <class S, int Lanes = igrf_batch_default_lanes<S>>
void igrf_field_E_batch(const igrf_model<S>& model, std::size_t count, const S* x_m, const S* y_m,
                        const S* z_m, S* Bx_T, S* By_T, S* Bz_T) noexcept {
  static_assert(Lanes >= 1, "dipole: igrf_field_E_batch needs at least one lane");
  constexpr auto L = static_cast<std::size_t>(Lanes);
  S x[L], y[L], z[L], bx[L], by[L], bz[L];
  std::size_t k = 0;
  for (; k + L <= count; k += L) {
    // Copies in and out: the kernel's arrays are its own, so the outputs may alias the inputs.
    for (std::size_t l = 0; l < L; ++l) {
      x[l] = x_m[k + l];
      y[l] = y_m[k + l];
      z[l] = z_m[k + l];
    }
    igrf_batch_access<S>::template lanes<Lanes>(model, x, y, z, bx, by, bz);
    for (std::size_t l = 0; l < L; ++l) {
      Bx_T[k + l] = bx[l];
      By_T[k + l] = by[l];
      Bz_T[k + l] = bz[l];
    }
  }
  const std::size_t rest = count - k;
  if (rest == 0) return;
  for (std::size_t l = 0; l < L; ++l) {
    const std::size_t from = k + (l < rest ? l : 0);  // pad with a real point: no 0/0
    x[l] = x_m[from];
    y[l] = y_m[from];
    z[l] = z_m[from];
  }
  igrf_batch_access<S>::template lanes<Lanes>(model, x, y, z, bx, by, bz);
  for (std::size_t l = 0; l < rest; ++l) {
    Bx_T[k + l] = bx[l];
    By_T[k + l] = by[l];
    Bz_T[k + l] = bz[l];
  }
}

}  // namespace dipole
