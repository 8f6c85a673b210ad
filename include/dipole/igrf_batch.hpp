#pragma once
// The spherical-harmonic synthesis of dipole/igrf_model.hpp at many points in one call: the
// points go through the recursion a few at a time ("lanes") in lock-step, so that each step of
// the recursion is one vector operation across the lanes' points. On x86-64 built with GCC for
// the baseline instruction set, the same kernel is also compiled for AVX2 and AVX-512 and the
// widest the processor has is picked at run time, bit-identical to the others.

#include <cmath>
#include <cstddef>

#include "dipole/detail/igrf_factors.hpp"
#include "dipole/igrf_model.hpp"

namespace dipole {

/// The lane width of the portable kernel (igrf_field_E_batch_lanes) by default, among the
/// fastest measured (bench/bench_igrf.cpp, GCC 12 -O3): with SSE2 only, 2 doubles (2, 4 and 8
/// are within 5%) and 8 floats; with AVX, 8 of either.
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

/// igrf_field_E_batch with Lanes points at a time, compiled for the instruction set of the
/// including translation unit (no run-time choice): the kernel every simd_level runs. A tail of
/// count % Lanes points goes through the same kernel, padded with copies of its first point.
template <class S, int Lanes = igrf_batch_default_lanes<S>>
void igrf_field_E_batch_lanes(const igrf_model<S>& model, std::size_t count, const S* x_m,
                              const S* y_m, const S* z_m, S* Bx_T, S* By_T, S* Bz_T) noexcept {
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

/// The instruction sets igrf_field_E_batch has a kernel for. `baseline` is the kernel compiled
/// with the including translation unit's own flags (SSE2 on a default x86-64 build, whatever
/// -march gives otherwise); the others exist only on x86-64 with GCC in a build that does not
/// already target AVX2 (DIPOLE_BATCH_MULTIVERSION). Like any header-only template code, the
/// kernels assume one set of instruction-set flags per binary: translation units built with
/// and without -mavx2 share the portable kernel's template instances.
enum class simd_level { baseline, avx2, avx512 };

/// The name of a level, for reports: "baseline", "avx2" or "avx512".
constexpr const char* simd_level_name(simd_level level) noexcept {
  return level == simd_level::avx512 ? "avx512" : level == simd_level::avx2 ? "avx2" : "baseline";
}

#if !defined(DIPOLE_BATCH_MULTIVERSION)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX2__)
#define DIPOLE_BATCH_MULTIVERSION 1
#else
#define DIPOLE_BATCH_MULTIVERSION 0
#endif
#endif

namespace detail {

#if DIPOLE_BATCH_MULTIVERSION
// The lane kernel recompiled for wider registers: `flatten` inlines it (and everything it calls)
// so that all of it is generated for the target. The targets are lists of instruction sets, not
// an `arch=`: GCC does not inline across different arches, which a -march=<older CPU> build
// would make them. Neither may contract a * b + c into one fused
// operation (AVX2 here is without FMA; AVX-512 implies FMA, hence fp-contract=off), so every
// level performs the same IEEE operations in the same order and rounds the same: bit-identical
// to the baseline kernel and to igrf_model::field_E. The lane counts are the fastest measured
// (bench/bench_igrf.cpp, GCC 12 -O3): 8 in AVX2's 16 registers, 16 in AVX-512's 32.
template <class S>
__attribute__((target("avx2"), flatten)) void igrf_field_E_batch_avx2(const igrf_model<S>& model,
                                                                      std::size_t count,
                                                                      const S* x_m, const S* y_m,
                                                                      const S* z_m, S* Bx_T,
                                                                      S* By_T, S* Bz_T) noexcept {
  igrf_field_E_batch_lanes<S, 8>(model, count, x_m, y_m, z_m, Bx_T, By_T, Bz_T);
}
template <class S>
__attribute__((target("avx2,fma,avx512f,avx512cd,avx512vl,avx512dq,avx512bw"),
               optimize("fp-contract=off"), flatten)) void
igrf_field_E_batch_avx512(const igrf_model<S>& model, std::size_t count, const S* x_m, const S* y_m,
                          const S* z_m, S* Bx_T, S* By_T, S* Bz_T) noexcept {
  igrf_field_E_batch_lanes<S, 16>(model, count, x_m, y_m, z_m, Bx_T, By_T, Bz_T);
}
#endif

}  // namespace detail

/// Whether this processor and build can run level's kernel.
inline bool igrf_batch_supports(simd_level level) noexcept {
#if DIPOLE_BATCH_MULTIVERSION
  __builtin_cpu_init();  // idempotent; needed if called before libgcc's constructors ran
#endif
  switch (level) {
    case simd_level::baseline: return true;
#if DIPOLE_BATCH_MULTIVERSION
    case simd_level::avx2: return __builtin_cpu_supports("avx2");
    case simd_level::avx512:  // x86-64-v4: F, CD, VL, DQ, BW
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512bw");
#else
    case simd_level::avx2:
    case simd_level::avx512: return false;
#endif
  }
  return false;
}

/// The widest level this processor and build support: what igrf_field_E_batch runs.
inline simd_level igrf_batch_level() noexcept {
  if (igrf_batch_supports(simd_level::avx512)) return simd_level::avx512;
  if (igrf_batch_supports(simd_level::avx2)) return simd_level::avx2;
  return simd_level::baseline;
}

/// igrf_field_E_batch on the given level's kernel (for tests and benchmarks of each level).
/// Returns false, and writes nothing, if igrf_batch_supports(level) is false.
template <class S>
bool igrf_field_E_batch_at(simd_level level, const igrf_model<S>& model, std::size_t count,
                           const S* x_m, const S* y_m, const S* z_m, S* Bx_T, S* By_T,
                           S* Bz_T) noexcept {
  if (!igrf_batch_supports(level)) return false;
  switch (level) {
#if DIPOLE_BATCH_MULTIVERSION
    case simd_level::avx512:
      detail::igrf_field_E_batch_avx512(model, count, x_m, y_m, z_m, Bx_T, By_T, Bz_T);
      return true;
    case simd_level::avx2:
      detail::igrf_field_E_batch_avx2(model, count, x_m, y_m, z_m, Bx_T, By_T, Bz_T);
      return true;
#endif
    default: igrf_field_E_batch_lanes(model, count, x_m, y_m, z_m, Bx_T, By_T, Bz_T); return true;
  }
}

/// B [T] in Earth-fixed components at `count` Earth-fixed points (x_m[k], y_m[k], z_m[k]) [m],
/// into (Bx_T[k], By_T[k], Bz_T[k]): the same values as model.field_E at each point (bit for
/// bit on a build without FMA contraction; see igrf_batch_access::lanes), on the widest kernel
/// the processor runs (igrf_batch_level). The points' arrays are structure-of-arrays; an output
/// array may be an input array (in place), otherwise they must not overlap. No allocation;
/// count = 0 does nothing. A model that failed to build gives NaN, like field_E.
template <class S>
void igrf_field_E_batch(const igrf_model<S>& model, std::size_t count, const S* x_m, const S* y_m,
                        const S* z_m, S* Bx_T, S* By_T, S* Bz_T) noexcept {
  igrf_field_E_batch_at(igrf_batch_level(), model, count, x_m, y_m, z_m, Bx_T, By_T, Bz_T);
}

}  // namespace dipole
