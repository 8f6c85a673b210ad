#pragma once
// The spherical-harmonic synthesis of dipole/igrf_model.hpp at many points in one call: the
// points go through the recursion a few at a time ("lanes") in lock-step, so that each step of
// the recursion is one vector operation across the lanes' points. On x86-64 built with GCC for
// the baseline instruction set, the same kernel is also compiled for AVX2 and AVX-512 and the
// widest the processor has is picked at run time, bit-identical to the others.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "dipole/detail/igrf_factors.hpp"
#include "dipole/detail/vw_pair.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/igrf_series.hpp"
#include "dipole/simd_level.hpp"

namespace dipole {

/// The lane width of the portable kernel (igrf_field_E_batch_lanes) by default, among the
/// fastest measured (bench/bench_igrf.cpp, GCC 12 -O3): with SSE2 only, 4 doubles (182 ns a
/// point, against 283 for 2 and 230 for 8) and 8 floats (4 to 16 within 10%); with AVX, 8 of
/// either.
template <class S>
inline constexpr int igrf_batch_default_lanes =
#if defined(__AVX__)
    8;
#else
    sizeof(S) <= 4 ? 8 : 4;
#endif

/// What one batch synthesis reads: the recursion factors k1, k2 (a terms array whose k1, k2
/// slots are filled: a model's or an epoch column's), NW weight arrays of the same layout (a
/// model's terms, igrf_series's epoch, slope or SV columns), the reference radius a [m] and the
/// degree, and the layout's storage degree (detail::sh_column_start: the compiled-in sets' 13,
/// or a run-time model's own, dipole/sh_model.hpp). The sums are linear in the weights
/// (igrf_model::synthesise_sets_E).
template <class S, std::size_t NW>
struct igrf_synthesis_input {
  const S* factors;
  std::array<const S*, NW> weights;
  S a;
  int max_degree;
  int storage_degree = detail::igrf_storage_degree;
};

/// The only code that reads an igrf_model's folded terms besides the model itself (the model
/// befriends it): the lane kernel of igrf_field_E_batch and its inputs.
template <class S>
struct igrf_batch_access {
  /// The two sums igrf_series::field_and_sv_E makes at one point for the year's weights `at`
  /// (igrf_model::synthesise_sets_E), for the batch's points that take the one-point path.
  static std::array<Vector3<S>, 2> one_point(const igrf_year_weights<S>& at, const S& x, const S& y,
                                             const S& z) noexcept {
    return igrf_model<S>::template synthesise_sets_E<2>(at.factors, {at.first, at.second},
                                                        at.radius_m, at.max_degree, x, y, z);
  }

  /// A model's own factors and weights: its field.
  static igrf_synthesis_input<S, 1> input_of(const igrf_model<S>& model) noexcept {
    return {model.terms_.data(), {model.terms_.data()}, model.a_, model.max_degree_};
  }

  /// The fields [T] in E components of the NW weight sets at the L points (x, y, z) [m], into
  /// out[s][0..2][l]: the same operations, in the same order, as igrf_model::synthesise_sets_E
  /// (the M&G section 3.2 recursion; see there), applied to L points at once. Without
  /// floating-point contraction (no FMA: the x86-64 baseline) each lane's set s is therefore
  /// bit-identical to the one-point synthesis of that set (field_E for a model's own set).
  template <int L, std::size_t NW>
  static void lanes(const igrf_synthesis_input<S, NW>& in, const S* x, const S* y, const S* z,
                    S (&out)[NW][3][static_cast<std::size_t>(L)]) noexcept {
    using std::sqrt;
    namespace d = detail;
    constexpr auto N = static_cast<std::size_t>(L);
    constexpr std::size_t T = d::igrf_term_size;
    const int top = in.max_degree + 1;  // the gradient of degree n uses degree n + 1
    const S a = in.a;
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
    // Per set and component, the V part and the W part of the sum (synthesise_sets_E's pairs).
    S sV[NW][3][N], sW[NW][3][N];
    S V1[N], V2[N], W1[N], W2[N];
    const S* f = in.factors;
    // The weights of the term at offset o in every set: x, y, z of V, then of W.
    struct term_weights {
      S v[3][NW], w[3][NW];
    };
    const auto weights_at = [&](std::size_t o) DIPOLE_ALWAYS_INLINE {
      term_weights t;
      for (std::size_t s = 0; s < NW; ++s) {
        const S* w = in.weights[s] + o;
        t.v[0][s] = w[d::igrf_xV], t.v[1][s] = w[d::igrf_yV], t.v[2][s] = w[d::igrf_zV];
        t.w[0][s] = w[d::igrf_xW], t.w[1][s] = w[d::igrf_yW], t.w[2][s] = w[d::igrf_zW];
      }
      return t;
    };
    // Adds lane l's V (and W) of a term to every set's sums, in the one-point synthesis' order.
    const auto add_V = [&](const term_weights& t, std::size_t l, const S& V) DIPOLE_ALWAYS_INLINE {
      for (std::size_t s = 0; s < NW; ++s)
        for (std::size_t i = 0; i < 3; ++i) sV[s][i][l] += t.v[i][s] * V;
    };
    const auto add_VW = [&](const term_weights& t, std::size_t l, const S& V, const S& W)
                            DIPOLE_ALWAYS_INLINE {
                              for (std::size_t s = 0; s < NW; ++s)
                                for (std::size_t i = 0; i < 3; ++i) {
                                  sV[s][i][l] += t.v[i][s] * V;
                                  sW[s][i][l] += t.w[i][s] * W;
                                }
                            };
    for (std::size_t s = 0; s < NW; ++s)
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t l = 0; l < N; ++l) sV[s][i][l] = sW[s][i][l] = S(0);
    {  // Column 0: W_n0 = 0. V_00 and V_10 carry no weight (there is no degree 0).
      const S k1 = f[T + d::igrf_k1];
      for (std::size_t l = 0; l < N; ++l) {
        V2[l] = r0[l];
        V1[l] = k1 * za[l] * V2[l];  // V_10
      }
      for (int n = 2; n <= top; ++n) {
        const std::size_t o = T * static_cast<std::size_t>(n);
        const S k1n = f[o + d::igrf_k1], k2n = f[o + d::igrf_k2];
        const term_weights tw = weights_at(o);
        for (std::size_t l = 0; l < N; ++l) {
          const S V = k1n * za[l] * V1[l] - k2n * aa[l] * V2[l];
          add_V(tw, l, V);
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
      const std::size_t o = T * static_cast<std::size_t>(d::sh_column_start(m, in.storage_degree));
      const term_weights td = weights_at(o);
      for (std::size_t l = 0; l < N; ++l) {
        const S Vn = fd * (xa[l] * Vd[l] - ya[l] * Wd[l]);
        Wd[l] = fd * (xa[l] * Wd[l] + ya[l] * Vd[l]);
        Vd[l] = Vn;
        add_VW(td, l, Vd[l], Wd[l]);
      }
      if (m == top) break;
      const std::size_t o1 = o + T;
      const S k1 = f[o1 + d::igrf_k1];
      const term_weights t1 = weights_at(o1);
      for (std::size_t l = 0; l < N; ++l) {
        V2[l] = Vd[l];
        W2[l] = Wd[l];
        V1[l] = k1 * za[l] * Vd[l];
        W1[l] = k1 * za[l] * Wd[l];
        add_VW(t1, l, V1[l], W1[l]);
      }
      for (int j = 2; j <= top - m; ++j) {
        const std::size_t oj = o + T * static_cast<std::size_t>(j);
        const S k1n = f[oj + d::igrf_k1], k2n = f[oj + d::igrf_k2];
        const term_weights tj = weights_at(oj);
        for (std::size_t l = 0; l < N; ++l) {
          const S f1 = k1n * za[l], f2 = k2n * aa[l];
          const S V = f1 * V1[l] - f2 * V2[l];
          const S W = f1 * W1[l] - f2 * W2[l];
          add_VW(tj, l, V, W);
          V2[l] = V1[l];
          V1[l] = V;
          W2[l] = W1[l];
          W1[l] = W;
        }
      }
    }
    for (std::size_t s = 0; s < NW; ++s)
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t l = 0; l < N; ++l) out[s][i][l] = sV[s][i][l] + sW[s][i][l];
  }
};

/// The fields [T] in E components of in's NW weight sets at `count` Earth-fixed points
/// (x_m[k], y_m[k], z_m[k]) [m], into out[s][i][k] (set s, component i), Lanes points at a time
/// on the instruction set of the including translation unit. A tail of count % Lanes points
/// goes through the same kernel, padded with copies of its first point.
template <class S, int Lanes, std::size_t NW>
void igrf_sets_E_batch_lanes(const igrf_synthesis_input<S, NW>& in, std::size_t count, const S* x_m,
                             const S* y_m, const S* z_m, S* const (&out)[NW][3]) noexcept {
  static_assert(Lanes >= 1, "dipole: igrf_field_E_batch needs at least one lane");
  constexpr auto L = static_cast<std::size_t>(Lanes);
  S x[L], y[L], z[L], b[NW][3][L];
  std::size_t k = 0;
  const auto put = [&](std::size_t from, std::size_t n) DIPOLE_ALWAYS_INLINE {
    for (std::size_t s = 0; s < NW; ++s)
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t l = 0; l < n; ++l) out[s][i][from + l] = b[s][i][l];
  };
  for (; k + L <= count; k += L) {
    // Copies in and out: the kernel's arrays are its own, so the outputs may alias the inputs.
    for (std::size_t l = 0; l < L; ++l) {
      x[l] = x_m[k + l];
      y[l] = y_m[k + l];
      z[l] = z_m[k + l];
    }
    igrf_batch_access<S>::template lanes<Lanes, NW>(in, x, y, z, b);
    put(k, L);
  }
  const std::size_t rest = count - k;
  if (rest == 0) return;
  for (std::size_t l = 0; l < L; ++l) {
    const std::size_t from = k + (l < rest ? l : 0);  // pad with a real point: no 0/0
    x[l] = x_m[from];
    y[l] = y_m[from];
    z[l] = z_m[from];
  }
  igrf_batch_access<S>::template lanes<Lanes, NW>(in, x, y, z, b);
  put(k, rest);
}

/// igrf_field_E_batch with Lanes points at a time, compiled for the instruction set of the
/// including translation unit (no run-time choice): the kernel every simd_level runs. A tail of
/// count % Lanes points goes through the same kernel, padded with copies of its first point.
template <class S, int Lanes = igrf_batch_default_lanes<S>>
void igrf_field_E_batch_lanes(const igrf_model<S>& model, std::size_t count, const S* x_m,
                              const S* y_m, const S* z_m, S* Bx_T, S* By_T, S* Bz_T) noexcept {
  S* const out[1][3] = {{Bx_T, By_T, Bz_T}};
  igrf_sets_E_batch_lanes<S, Lanes, 1>(igrf_batch_access<S>::input_of(model), count, x_m, y_m, z_m,
                                       out);
}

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
template <class S, std::size_t NW>
__attribute__((target("avx2"), flatten)) void igrf_sets_E_batch_avx2(
    const igrf_synthesis_input<S, NW>& in, std::size_t count, const S* x_m, const S* y_m,
    const S* z_m, S* const (&out)[NW][3]) noexcept {
  igrf_sets_E_batch_lanes<S, 8, NW>(in, count, x_m, y_m, z_m, out);
}
template <class S, std::size_t NW>
__attribute__((target("avx2,fma,avx512f,avx512cd,avx512vl,avx512dq,avx512bw"),
               optimize("fp-contract=off"), flatten)) void
igrf_sets_E_batch_avx512(const igrf_synthesis_input<S, NW>& in, std::size_t count, const S* x_m,
                         const S* y_m, const S* z_m, S* const (&out)[NW][3]) noexcept {
  igrf_sets_E_batch_lanes<S, 16, NW>(in, count, x_m, y_m, z_m, out);
}
#endif

}  // namespace detail

/// Whether this processor and build can run level's kernel (dipole/simd_level.hpp).
inline bool igrf_batch_supports(simd_level level) noexcept { return simd_supports(level); }

/// The widest level this processor and build support: what igrf_field_E_batch runs.
inline simd_level igrf_batch_level() noexcept { return simd_widest_level(); }

/// igrf_sets_E_batch_lanes on the given level's kernel: the fields of in's NW weight sets at
/// the points, into out[s][i][k]. Returns false, and writes nothing, if
/// igrf_batch_supports(level) is false.
template <class S, std::size_t NW>
bool igrf_sets_E_batch_at(simd_level level, const igrf_synthesis_input<S, NW>& in,
                          std::size_t count, const S* x_m, const S* y_m, const S* z_m,
                          S* const (&out)[NW][3]) noexcept {
  if (!igrf_batch_supports(level)) return false;
  switch (level) {
#if DIPOLE_BATCH_MULTIVERSION
    case simd_level::avx512:
      detail::igrf_sets_E_batch_avx512<S, NW>(in, count, x_m, y_m, z_m, out);
      return true;
    case simd_level::avx2:
      detail::igrf_sets_E_batch_avx2<S, NW>(in, count, x_m, y_m, z_m, out);
      return true;
#endif
    default:
      igrf_sets_E_batch_lanes<S, igrf_batch_default_lanes<S>, NW>(in, count, x_m, y_m, z_m, out);
      return true;
  }
}

/// igrf_field_E_batch on the given level's kernel (for tests and benchmarks of each level).
/// Returns false, and writes nothing, if igrf_batch_supports(level) is false.
template <class S>
bool igrf_field_E_batch_at(simd_level level, const igrf_model<S>& model, std::size_t count,
                           const S* x_m, const S* y_m, const S* z_m, S* Bx_T, S* By_T,
                           S* Bz_T) noexcept {
  S* const out[1][3] = {{Bx_T, By_T, Bz_T}};
  return igrf_sets_E_batch_at<S, 1>(level, igrf_batch_access<S>::input_of(model), count, x_m, y_m,
                                    z_m, out);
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

/// The lane count of a level's kernel: what one kernel call computes at once.
template <class S>
constexpr std::size_t igrf_batch_lanes(simd_level level) noexcept {
  return level == simd_level::avx512 ? 16
         : level == simd_level::avx2 ? 8
                                     : static_cast<std::size_t>(igrf_batch_default_lanes<S>);
}

/// igrf_series_field_E_batch on the given level's kernel (for tests and benchmarks of each
/// level). Returns false, and writes nothing, if igrf_batch_supports(level) is false.
template <std::size_t Block = 32, class S, int Columns>
bool igrf_series_field_E_batch_at(simd_level level, const igrf_series<S, Columns>& series,
                                  std::size_t count, const double* decimal_year, const S* x_m,
                                  const S* y_m, const S* z_m, S* Bx_T, S* By_T, S* Bz_T) noexcept {
  static_assert(Block >= 1, "dipole: igrf_series_field_E_batch needs a block of at least 1");
  if (!igrf_batch_supports(level)) return false;
  constexpr std::size_t block = Block;
  const std::size_t min_group = (igrf_batch_lanes<S>(level) + 3) / 4;
  igrf_year_weights<S> at[block];
  bool done[block];
  std::size_t index[block];
  S gx[block], gy[block], gz[block], sums[2][3][block];
  S* const out[2][3] = {{sums[0][0], sums[0][1], sums[0][2]}, {sums[1][0], sums[1][1], sums[1][2]}};
  for (std::size_t from = 0; from < count; from += block) {
    const std::size_t n = count - from < block ? count - from : block;
    for (std::size_t j = 0; j < n; ++j) {
      at[j] = series.weights_at(decimal_year[from + j]);
      done[j] = false;
    }
    for (std::size_t j = 0; j < n; ++j) {
      if (done[j]) continue;
      if (!at[j].status.ok()) {
        const S nan = std::numeric_limits<S>::quiet_NaN();
        Bx_T[from + j] = By_T[from + j] = Bz_T[from + j] = nan;
        done[j] = true;
        continue;
      }
      // The points of the block on j's segment, gathered.
      std::size_t g = 0;
      for (std::size_t i = j; i < n; ++i) {
        if (done[i] || !at[i].status.ok() || at[i].first != at[j].first ||
            at[i].second != at[j].second)
          continue;
        index[g] = i;
        gx[g] = x_m[from + i], gy[g] = y_m[from + i], gz[g] = z_m[from + i];
        ++g;
      }
      if (g >= min_group) {
        const igrf_synthesis_input<S, 2> in{
            at[j].factors, {at[j].first, at[j].second}, at[j].radius_m, at[j].max_degree};
        igrf_sets_E_batch_at<S, 2>(level, in, g, gx, gy, gz, out);
      }
      for (std::size_t q = 0; q < g; ++q) {
        const std::size_t i = index[q], k = from + i;
        if (g >= min_group) {
          Bx_T[k] = at[i].field(sums[0][0][q], sums[1][0][q]);
          By_T[k] = at[i].field(sums[0][1][q], sums[1][1][q]);
          Bz_T[k] = at[i].field(sums[0][2][q], sums[1][2][q]);
        } else {
          // series.field_E's own synthesis and combination, on the weights already found.
          const std::array<Vector3<S>, 2> one =
              igrf_batch_access<S>::one_point(at[i], gx[q], gy[q], gz[q]);
          const Vector3<S> B = at[i].field(one[0], one[1]);
          Bx_T[k] = B[0], By_T[k] = B[1], Bz_T[k] = B[2];
        }
        done[i] = true;
      }
    }
  }
  return true;
}

/// B [T] in Earth-fixed components at `count` Earth-fixed points (x_m[k], y_m[k], z_m[k]) [m],
/// each at its own decimal year decimal_year[k], into (Bx_T[k], By_T[k], Bz_T[k]): the values of
/// series.field_E(decimal_year[k], r_k), bit for bit on a build without FMA contraction, with
/// the synthesis run many points at a time. Points whose years fall on the same segment of the
/// series (all of them, for a track of a few days) share one two-set kernel call: the sums of
/// the segment's two columns (igrf_year_weights), combined per point with its own weight. A
/// segment with too few points in a block to fill a quarter of the kernel's lanes takes the
/// one-point path (a padded call costs about lanes / 4 one-point syntheses of two sets,
/// bench/bench_igrf.cpp). A year the series refuses (series.status_at) gives NaN. Arrays and
/// aliasing as igrf_field_E_batch: an output may be an input array. No allocation: a block of
/// Block points' state is on the stack, about 160 bytes a point in double (5 KB for the default
/// 32). Years spread over many segments want a larger block (dipole-field's 512: about 19 points
/// per segment of IGRF-14's 26 for uniform years: 25 between epochs, then the SV's). On the widest level the processor runs
/// (igrf_batch_level).
template <std::size_t Block = 32, class S, int Columns>
void igrf_series_field_E_batch(const igrf_series<S, Columns>& series, std::size_t count,
                               const double* decimal_year, const S* x_m, const S* y_m, const S* z_m,
                               S* Bx_T, S* By_T, S* Bz_T) noexcept {
  igrf_series_field_E_batch_at<Block>(igrf_batch_level(), series, count, decimal_year, x_m, y_m,
                                      z_m, Bx_T, By_T, Bz_T);
}

}  // namespace dipole
