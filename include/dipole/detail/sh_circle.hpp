#pragma once
// The spherical-harmonic synthesis of dipole/igrf_model.hpp along a circle of latitude: many
// points at one geocentric radius and colatitude (a row of a grid), where the Legendre part of
// the recursion is the same for all and only the longitude changes (the idea of GeographicLib's
// CircularEngine, here on the V/W recursion of Montenbruck & Gill and the folded weights of the
// compiled-in and run-time models). An implementation detail of dipole/sh_model.hpp.
//
// Why it works: the recursions of igrf_model::synthesise_sets_E are real-linear with the same
// factors for V and W, and the diagonal is V_mm + i W_mm = (2m - 1) (x~ + i y~)(V + i W)_{m-1},
// so at a point (rho cos l, rho sin l, z)
//   V_nm + i W_nm = R_nm e^{i m l},   R_nm = V_nm at (rho, 0, z) (where W_nm = 0).
// A field sum  sum_nm [wV_nm V_nm + wW_nm W_nm]  is therefore  sum_m [C_m cos ml + S_m sin ml]
// with C_m = sum_n wV_nm R_nm and S_m = sum_n wW_nm R_nm: once per circle, an O(N^2) recursion
// (one real column recursion per m, no W), then per point an O(N) sum over m, with
// (cos ml, sin ml) by the rotation (c, s) <- (c cos l - s sin l, s cos l + c sin l).
//
// Rounding (stated bound, tests/test_sh_model_fast.cpp): the column sums round as the one-point
// synthesis does (within 4 N eps of the sum of the degree terms' magnitudes); the rotation's m-th
// angle is within about (4m + 4) eps of e^{iml} (each step a complex product, at most ~2 sqrt(2)
// eps of relative error, plus the rounding of the input cos l, sin l), so column m's part errs by
// (4m + 4) eps (|C_m| + |S_m|); by Parseval sum_m |C_m| + |S_m| <= (1 + 2 sqrt(N + 2)) max|B| on
// the circle. In all: (4 (N + 2)(1 + 2 sqrt(N + 2)) + 4 N) eps of the field's size bound (3e-12 of
// it at N = 133; measured ~1e-16 of it, 1.4e-14 |B|: the bound is far from reached).
//
// No allocation: the column sums live on the stack, sized by the largest degree a run-time model
// evaluates (sh_circle_max_columns numbers per set and component, 13.6 KB for two sets in
// double).

#include <cmath>
#include <cstddef>

#include "dipole/detail/igrf_factors.hpp"
#include "dipole/detail/vw_pair.hpp"
#include "dipole/igrf_batch.hpp"  // DIPOLE_BATCH_MULTIVERSION

namespace dipole::detail {

/// The most columns (m = 0..N + 1) a circle synthesis holds: degree 140, sh_max_degree<double>.
inline constexpr int sh_circle_max_columns = 142;

/// The column sums of one circle: C_m and S_m (class comment) per set s and component i.
template <class S, std::size_t NW>
struct sh_circle_sums {
  S C[NW][3][sh_circle_max_columns];
  S Sn[NW][3][sh_circle_max_columns];
  int top = 0;  ///< the highest column, max_degree + 1
};

/// The column sums at (rho, 0, z) [m] of the NW weight arrays w (layout of storage degree
/// storage_degree, recursion factors from `factors`), reference radius a, degree max_degree
/// (max_degree + 1 < sh_circle_max_columns). The recursion is synthesise_sets_E's with y = 0.
template <class S, std::size_t NW>
void sh_circle_columns(const S* factors, const S* const (&w)[NW], const S& a, int max_degree,
                       int storage_degree, const S& rho, const S& z,
                       sh_circle_sums<S, NW>& out) noexcept {
  using std::sqrt;
  constexpr int TS = igrf_term_size;
  const int top = max_degree + 1;
  out.top = top;
  const S inv_r2 = S(1) / (rho * rho + z * z);
  const S a_r2 = a * inv_r2;
  const S xa = rho * a_r2, za = z * a_r2, aa = a * a_r2;
  const auto add = [&](int m, std::ptrdiff_t at, const S& R) DIPOLE_ALWAYS_INLINE {
    for (std::size_t s = 0; s < NW; ++s) {
      const S* ws = w[s] + at;
      out.C[s][0][m] += ws[igrf_xV] * R;
      out.C[s][1][m] += ws[igrf_yV] * R;
      out.C[s][2][m] += ws[igrf_zV] * R;
      out.Sn[s][0][m] += ws[igrf_xW] * R;
      out.Sn[s][1][m] += ws[igrf_yW] * R;
      out.Sn[s][2][m] += ws[igrf_zW] * R;
    }
  };
  for (std::size_t s = 0; s < NW; ++s)
    for (int i = 0; i < 3; ++i)
      for (int m = 0; m <= top; ++m) out.C[s][i][m] = out.Sn[s][i][m] = S(0);
  {  // Column 0: V_00, V_10 carry no weight; W_n0 = 0 (its W weights are 0).
    S V2 = sqrt(aa);
    S V1 = factors[TS + igrf_k1] * za * V2;
    for (int n = 2; n <= top; ++n) {
      const S* tn = factors + TS * n;
      const S V = tn[igrf_k1] * za * V1 - tn[igrf_k2] * aa * V2;
      add(0, tn - factors, V);
      V2 = V1;
      V1 = V;
    }
  }
  S Rd = sqrt(aa);  // the diagonal R_mm, from R_00 = a / r
  for (int m = 1; m <= top; ++m) {
    Rd = static_cast<S>(2 * m - 1) * (xa * Rd);
    const S* t = factors + TS * sh_column_start(m, storage_degree);
    add(m, t - factors, Rd);
    if (m == top) break;
    S R2 = Rd;
    S R1 = t[TS + igrf_k1] * za * Rd;
    add(m, t + TS - factors, R1);
    for (int j = 2; j <= top - m; ++j) {
      const S* tn = t + TS * j;
      const S R = tn[igrf_k1] * za * R1 - tn[igrf_k2] * aa * R2;
      add(m, tn - factors, R);
      R2 = R1;
      R1 = R;
    }
  }
}

/// The fields [T] (E components) of the NW sets at L points of the circle given by cos and sin
/// of their longitudes, into out[s][i][l]: sum_m C_m cos ml + S_m sin ml (class comment).
template <class S, std::size_t NW, int L>
void sh_circle_lanes(const sh_circle_sums<S, NW>& c, const S* cos_lon, const S* sin_lon,
                     S (&out)[NW][3][static_cast<std::size_t>(L)]) noexcept {
  constexpr auto N = static_cast<std::size_t>(L);
  S cm[N], sm[N], cl[N], sl[N];
  for (std::size_t l = 0; l < N; ++l) {
    cl[l] = cos_lon[l];
    sl[l] = sin_lon[l];
    cm[l] = S(1);
    sm[l] = S(0);
  }
  for (std::size_t s = 0; s < NW; ++s)
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t l = 0; l < N; ++l) out[s][i][l] = c.C[s][i][0];
  for (int m = 1; m <= c.top; ++m) {
    S C[NW][3], Sn[NW][3];
    for (std::size_t s = 0; s < NW; ++s)
      for (std::size_t i = 0; i < 3; ++i) {
        C[s][i] = c.C[s][i][m];
        Sn[s][i] = c.Sn[s][i][m];
      }
    for (std::size_t l = 0; l < N; ++l) {
      const S cn = cm[l] * cl[l] - sm[l] * sl[l];
      const S sn = sm[l] * cl[l] + cm[l] * sl[l];
      cm[l] = cn;
      sm[l] = sn;
      for (std::size_t s = 0; s < NW; ++s)
        for (std::size_t i = 0; i < 3; ++i) out[s][i][l] += C[s][i] * cn + Sn[s][i] * sn;
    }
  }
}

/// sh_circle_lanes over `count` points, L at a time, the tail padded with copies of its first
/// point; out[s][i] are arrays of count numbers.
template <class S, std::size_t NW, int L>
void sh_circle_points(const sh_circle_sums<S, NW>& c, std::size_t count, const S* cos_lon,
                      const S* sin_lon, S* const (&out)[NW][3]) noexcept {
  constexpr auto N = static_cast<std::size_t>(L);
  S b[NW][3][N], cl[N], sl[N];
  for (std::size_t k = 0; k < count; k += N) {
    const std::size_t n = count - k < N ? count - k : N;
    for (std::size_t l = 0; l < N; ++l) {
      const std::size_t from = k + (l < n ? l : 0);
      cl[l] = cos_lon[from];
      sl[l] = sin_lon[from];
    }
    sh_circle_lanes<S, NW, L>(c, cl, sl, b);
    for (std::size_t s = 0; s < NW; ++s)
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t l = 0; l < n; ++l) out[s][i][k + l] = b[s][i][l];
  }
}

#if DIPOLE_BATCH_MULTIVERSION
// The per-point sums recompiled for wider registers, as igrf_batch.hpp does for its lane kernel
// (see there: `flatten`, no FMA contraction, so every level rounds alike).
template <class S, std::size_t NW>
__attribute__((target("avx2"), flatten)) void sh_circle_points_avx2(
    const sh_circle_sums<S, NW>& c, std::size_t count, const S* cos_lon, const S* sin_lon,
    S* const (&out)[NW][3]) noexcept {
  sh_circle_points<S, NW, 8>(c, count, cos_lon, sin_lon, out);
}
template <class S, std::size_t NW>
__attribute__((target("avx2,fma,avx512f,avx512cd,avx512vl,avx512dq,avx512bw"),
               optimize("fp-contract=off"), flatten)) void
sh_circle_points_avx512(const sh_circle_sums<S, NW>& c, std::size_t count, const S* cos_lon,
                        const S* sin_lon, S* const (&out)[NW][3]) noexcept {
  sh_circle_points<S, NW, 16>(c, count, cos_lon, sin_lon, out);
}
#endif

}  // namespace dipole::detail
