#pragma once
// Many samples of the orbit-frame field on a uniform time grid, into storage the caller owns.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "dipole/orbit_field.hpp"
#include "dipole/params.hpp"
#include "dipole/scalar.hpp"

#if defined(__AVX__) || defined(__SSE2__) || defined(_M_X64)
#include <immintrin.h>
#elif defined(__aarch64__) && defined(__ARM_NEON)
#include <arm_neon.h>
#endif

// The kernels' output arrays never overlap each other or the tables; saying so lets the
// compiler vectorise without run-time alias checks. Every compiler we build with has it.
#if defined(__GNUC__) || defined(__clang__) || defined(_MSC_VER)
#define DIPOLE_RESTRICT __restrict
#else
#define DIPOLE_RESTRICT
#endif

namespace dipole {

/// The optional outputs of orbit_field_batch::stream, besides H_O which is always filled.
/// Combine with |, test with has().
enum class batch_output : unsigned {
  field = 0u,      ///< H_O only [T]
  time = 1u << 0,  ///< also t_k [s]
  unit = 1u << 1,  ///< also H_O / |H_O| [1] (the report's eq. 4)
  rate = 1u << 2,  ///< also dH_O/dt [T/s]
};
constexpr batch_output operator|(batch_output a, batch_output b) noexcept {
  return static_cast<batch_output>(static_cast<unsigned>(a) | static_cast<unsigned>(b));
}
/// True if `set` contains every output of `flag`.
constexpr bool has(batch_output set, batch_output flag) noexcept {
  return (static_cast<unsigned>(set) & static_cast<unsigned>(flag)) == static_cast<unsigned>(flag);
}

/// Structure-of-arrays destinations for orbit_field_batch::fill. Each group (t; H; unit; rate)
/// is filled if its pointers are non-null and skipped if null; within a group all three are
/// given or none. Arrays hold n elements each and must not overlap one another.
template <class S>
struct field_columns {
  S* t_s = nullptr;      ///< t_k [s]
  S* Hx_T = nullptr;     ///< H_O x component [T]
  S* Hy_T = nullptr;     ///< H_O y component [T]
  S* Hz_T = nullptr;     ///< H_O z component [T]
  S* ux = nullptr;       ///< (H_O / |H_O|) x [1]
  S* uy = nullptr;       ///< (H_O / |H_O|) y [1]
  S* uz = nullptr;       ///< (H_O / |H_O|) z [1]
  S* dHx_T_s = nullptr;  ///< dH_O/dt x [T/s]
  S* dHy_T_s = nullptr;  ///< dH_O/dt y [T/s]
  S* dHz_T_s = nullptr;  ///< dH_O/dt z [T/s]
};

/// One block of consecutive samples, as orbit_field_batch::stream hands it to the sink. The
/// pointers address `size` elements on the streaming call's stack and are valid only during
/// the sink call. Optional columns not asked for are nullptr.
template <class S>
struct field_block {
  std::int64_t k0;   ///< grid index of the block's first sample: element j is t_{k0 + j}
  std::size_t size;  ///< number of samples, 1 ... block_size
  const S* t_s;      ///< t_k [s], or nullptr without batch_output::time
  const S* Hx_T;     ///< H_O x [T]
  const S* Hy_T;     ///< H_O y [T]
  const S* Hz_T;     ///< H_O z [T]
  const S* ux;       ///< (H_O / |H_O|) x [1], or nullptr without batch_output::unit
  const S* uy;       ///< (H_O / |H_O|) y [1]
  const S* uz;       ///< (H_O / |H_O|) z [1]
  const S* dHx_T_s;  ///< dH_O/dt x [T/s], or nullptr without batch_output::rate
  const S* dHy_T_s;  ///< dH_O/dt y [T/s]
  const S* dHz_T_s;  ///< dH_O/dt z [T/s]
};

/// The closed form of orbit_field_model, evaluated on the uniform grid t_k = t0 + S(k) dt
/// (k = k0 ... k0 + n - 1; t computed from k, never accumulated) many samples at a time.
///
/// How it is fast. Per sample, orbit_field_model::field_O calls sin and cos of u = u0 + w0 t
/// and of e = we t + delta. Here the grid is cut at every multiple of M = block_size in k; at
/// such an anchor a, (cos, sin) of u_a and e_a are computed directly, exactly as field_O does.
/// Sample k = a + j (0 <= j < M) is then the anchor turned by the angle j w0 dt (and j we dt),
/// by angle addition with a table (cos, sin)(j w0 dt), (cos, sin)(j we dt) built once here:
///     cos(u_a + j w0 dt) = cos(u_a) cos(j w0 dt) - sin(u_a) sin(j w0 dt),  likewise sin, e.
/// Each sample is one rotation away from a direct sin/cos, so nothing accumulates: the error
/// does not grow with M (only the table's angle rounding, 2 u w0 M |dt| below, does, and it is
/// dwarfed by the phase rounding both paths share). So M is chosen for speed: M = 256 makes the
/// anchors' four sin/cos ~1/64 call per sample and keeps the table, 4 M scalars (8 KiB in
/// double), in L1 cache. The per-sample loops have no calls and no dependence between samples;
/// GCC vectorises them (checked with -fopt-info-vec). Results do not depend on how a run is cut
/// into calls, nor on the output form (fill, stream, Eigen): the same numbers bit for bit.
///
/// Sample k's phase is anchor a's, as field_O rounds it, plus (k - a) w0 dt, the table's
/// angle; field_O(t_k) instead rounds t_k and w0 t_k itself. The two differ by the phase
/// rounding below, of the order of w0 ulp(t_k): they are equally accurate.
///
/// Accuracy (tests/test_batch.cpp). Against orbit_field_model::field_O at the same t_k, per
/// component, with u the unit roundoff (epsilon/2) and tau = |t0| + (|k| + M) |dt|:
///     |H_batch - H_scalar| <= K u [46 + 4 (|u0| + |delta|) + (16 tau + 4 M |dt|)(w0 + |we|)]
/// i.e. (23 + ...) epsilon K: both paths' phase rounding (u |u0| + 4 u w0 tau each, for t, w0 t
/// and the sum) times |dH/du| <= 2K, the table's angle rounding (2 u w0 M |dt|), and 46 u from
/// one-ulp sin/cos, the table's ulp, the rotation's three roundings (8.5 u per (cos, sin) pair,
/// times |dH/du| + |dH/de| <= 4K) and 6 u of products per path. Observed: 14 epsilon K in double
/// and 12 in float over the report's run (the bound there: 74); at most 0.4 of the bound over
/// 1e7 samples and over random orbits. This is the form of field_O's own bound against exact
/// values (docs/errata.md, "Accuracy"), and below it: the batch is as accurate as the scalar path.
/// The rate dH/dt obeys the same bound with 33 for 23 (more products) in units of
/// K (w0 + |we|) instead of K; the unit vector, 2.5 times the field bound (over K) plus
/// 5 epsilon (|d(H/|H|)| <= 2 |dH| / |H|, |H| >= K, and both paths' normalisation).
///
/// For float, double and long double (not AutoDiff: use orbit_field_model for derivatives).
/// Requires |k| < 2^62. The object holds the table (4 M scalars); build it once per grid.
template <class S>
class orbit_field_batch {
  static_assert(std::is_floating_point_v<S>,
                "dipole: orbit_field_batch needs float, double or long double");

 public:
  /// M: samples per anchor, and the largest block a sink receives.
  static constexpr int block_size = 256;

  /// Precomputes the model and the rotation tables for the grid t_k = t0 + S(k) dt [s].
  /// The parameters are assumed valid (see validate()).
  orbit_field_batch(const orbit_params<S>& p, const S& t0_s, const S& dt_s) noexcept
      : model_(p), t0_(t0_s), dt_(dt_s) {
    using std::cos;
    using std::sin;
    const S K = model_.field_scale_T();
    // 2^-floor(log2 K): scales H into [1, 4) exactly, so |H|^2 neither under- nor overflows.
    unit_scale_ = std::ldexp(S(1), -std::ilogb(K));
    const S du = model_.mean_motion_rad_s() * dt_;  // w0 dt: one rounding
    const S de = model_.earth_rate_rad_s() * dt_;   // we dt
    for (int j = 0; j < block_size; ++j) {
      const std::size_t i = static_cast<std::size_t>(j);
      cos_du_[i] = cos(S(j) * du);
      sin_du_[i] = sin(S(j) * du);
      cos_de_[i] = cos(S(j) * de);
      sin_de_[i] = sin(S(j) * de);
    }
  }

  /// t_k = t0 + S(k) dt [s], the time of grid sample k.
  S time_s(std::int64_t k) const noexcept { return t0_ + static_cast<S>(k) * dt_; }

  /// t0 [s] and dt [s] of the grid.
  const S& t0_s() const noexcept { return t0_; }
  const S& dt_s() const noexcept { return dt_; }

  /// The scalar model the batch evaluates.
  const orbit_field_model<S>& model() const noexcept { return model_; }

  /// Fills n samples k = k0 ... k0 + n - 1 into the non-null groups of `out` (element i is
  /// sample k0 + i). Writes only into `out`; no allocation.
  void fill(std::int64_t k0, std::size_t n, const field_columns<S>& out) const noexcept {
    block_storage scratch;  // H when the caller does not want it but wants the unit vector
    for_each_segment(k0, n, [&](std::int64_t a, int jb, int je, std::size_t i) {
      const bool own_H = out.Hx_T != nullptr;
      const dest d{out.t_s ? out.t_s + i : nullptr,
                   own_H ? out.Hx_T + i : scratch.H[0].data(),
                   own_H ? out.Hy_T + i : scratch.H[1].data(),
                   own_H ? out.Hz_T + i : scratch.H[2].data(),
                   out.ux ? out.ux + i : nullptr,
                   out.uy ? out.uy + i : nullptr,
                   out.uz ? out.uz + i : nullptr,
                   out.dHx_T_s ? out.dHx_T_s + i : nullptr,
                   out.dHy_T_s ? out.dHy_T_s + i : nullptr,
                   out.dHz_T_s ? out.dHz_T_s + i : nullptr};
      segment(a, jb, je, d);
    });
  }

  /// Fills H_O_T.cols() samples from k0: column i is H_O(t_{k0+i}) [T].
  void fill(std::int64_t k0, Eigen::Ref<Eigen::Matrix<S, 3, Eigen::Dynamic>> H_O_T) const noexcept {
    fill_3xn(k0, H_O_T, nullptr);
  }

  /// Fills H_O_T.cols() samples from k0: column i of H_O_T is H_O(t_{k0+i}) [T], column i of
  /// unit_O its unit vector [1]. Both must have the same number of columns.
  void fill(std::int64_t k0, Eigen::Ref<Eigen::Matrix<S, 3, Eigen::Dynamic>> H_O_T,
            Eigen::Ref<Eigen::Matrix<S, 3, Eigen::Dynamic>> unit_O) const noexcept {
    eigen_assert(unit_O.cols() == H_O_T.cols());
    fill_3xn(k0, H_O_T, &unit_O);
  }

  /// Streams n samples from k0 through sink(const field_block<S>&), block by block. Blocks
  /// end at multiples of block_size in k, so the first and last may be shorter. `what` selects
  /// the optional columns. The block lives on this call's stack (10 * block_size scalars, 20 KiB
  /// in double); no allocation.
  template <class Sink>
  void stream(std::int64_t k0, std::size_t n, batch_output what, Sink&& sink) const
      noexcept(noexcept(sink(std::declval<const field_block<S>&>()))) {
    block_storage b;
    const bool want_t = has(what, batch_output::time), want_u = has(what, batch_output::unit),
               want_r = has(what, batch_output::rate);
    const dest d{want_t ? b.t.data() : nullptr,
                 b.H[0].data(),
                 b.H[1].data(),
                 b.H[2].data(),
                 want_u ? b.u[0].data() : nullptr,
                 want_u ? b.u[1].data() : nullptr,
                 want_u ? b.u[2].data() : nullptr,
                 want_r ? b.r[0].data() : nullptr,
                 want_r ? b.r[1].data() : nullptr,
                 want_r ? b.r[2].data() : nullptr};
    for_each_segment(k0, n, [&](std::int64_t a, int jb, int je, std::size_t) {
      segment(a, jb, je, d);
      const field_block<S> view{a + jb, static_cast<std::size_t>(je - jb),
                                d.t,    d.hx,
                                d.hy,   d.hz,
                                d.ux,   d.uy,
                                d.uz,   d.rx,
                                d.ry,   d.rz};
      sink(view);
    });
  }

 private:
  using column = std::array<S, block_size>;
  struct block_storage {
    column t;
    column H[3];
    column u[3];
    column r[3];
  };
  // Where one segment's outputs go; null skips a group (H is always written).
  struct dest {
    S *t, *hx, *hy, *hz, *ux, *uy, *uz, *rx, *ry, *rz;
  };

  // Calls f(a, jb, je, i) for each run of samples k = a + jb ... a + je - 1 that shares the
  // anchor a (a multiple of M); i is the offset of the run's first sample from k0.
  template <class F>
  static void for_each_segment(std::int64_t k0, std::size_t n, F&& f) {
    constexpr std::int64_t M = block_size;
    std::int64_t k = k0;
    const std::int64_t k_end = k0 + static_cast<std::int64_t>(n);
    while (k < k_end) {
      std::int64_t a = k / M * M;  // floor to a multiple of M, also for negative k
      if (a > k) a -= M;
      const std::int64_t e = (k_end - a < M) ? k_end : a + M;
      f(a, static_cast<int>(k - a), static_cast<int>(e - a), static_cast<std::size_t>(k - k0));
      k = e;
    }
  }

  // Samples a + jb ... a + je - 1 into d (element 0 is sample a + jb).
  void segment(std::int64_t a, int jb, int je, const dest& d) const noexcept {
    using std::cos;
    using std::sin;
    // The anchor, exactly as orbit_field_model::field_O computes t, u and e.
    const S t_a = time_s(a);
    const S u = model_.arg_lat0_rad() + model_.mean_motion_rad_s() * t_a;
    const S e = model_.earth_rate_rad_s() * t_a + model_.dipole_phase_rad();
    const S cos_u = cos(u), sin_u = sin(u), cos_e = cos(e), sin_e = sin(e);
    if (d.rx != nullptr) {
      kernel<true>(jb, je - jb, cos_u, sin_u, cos_e, sin_e, d.hx, d.hy, d.hz, d.rx, d.ry, d.rz);
    } else {
      kernel<false>(jb, je - jb, cos_u, sin_u, cos_e, sin_e, d.hx, d.hy, d.hz, nullptr, nullptr,
                    nullptr);
    }
    if (d.t != nullptr) times(a, jb, je - jb, d.t);
    if (d.ux != nullptr) unit(je - jb, d.hx, d.hy, d.hz, d.ux, d.uy, d.uz);
  }

  // H (and dH/dt) of n samples from table row jb, anchored at (cos, sin) of u_a and of e_a.
  template <bool with_rate>
  void kernel(int jb, int n, S cos_ua, S sin_ua, S cos_ea, S sin_ea, S* DIPOLE_RESTRICT hx,
              S* DIPOLE_RESTRICT hy, S* DIPOLE_RESTRICT hz, S* DIPOLE_RESTRICT rx,
              S* DIPOLE_RESTRICT ry, S* DIPOLE_RESTRICT rz) const noexcept {
    const S* DIPOLE_RESTRICT Cu = cos_du_.data() + jb;
    const S* DIPOLE_RESTRICT Su = sin_du_.data() + jb;
    const S* DIPOLE_RESTRICT Ce = cos_de_.data() + jb;
    const S* DIPOLE_RESTRICT Se = sin_de_.data() + jb;
    const orbit_field_invariants<S> c = model_.invariants_T();  // the scalar path's own values
    const S w0 = model_.mean_motion_rad_s(), we = model_.earth_rate_rad_s();
    for (int i = 0; i < n; ++i) {
      // Angle addition: (u_a + j w0 dt), (e_a + j we dt).
      const S cos_u = cos_ua * Cu[i] - sin_ua * Su[i];
      const S sin_u = sin_ua * Cu[i] + cos_ua * Su[i];
      const S cos_e = cos_ea * Ce[i] - sin_ea * Se[i];
      const S sin_e = sin_ea * Ce[i] + cos_ea * Se[i];
      // Eqs. (1)-(3) and their rate: the scalar path's one definition (orbit_field.hpp).
      S H1, H2, H3, dH1, dH2, dH3;
      orbit_field_eqs<with_rate>(c, w0, we, cos_u, sin_u, cos_e, sin_e, H1, H2, H3, dH1, dH2, dH3);
      hx[i] = H1;
      hy[i] = H2;
      hz[i] = H3;
      if constexpr (with_rate) {
        rx[i] = dH1;
        ry[i] = dH2;
        rz[i] = dH3;
      }
    }
  }

  // t_k = t0 + S(k) dt for k = a + jb ... As S(a) + S(j) when S(a) is exact (a is a multiple
  // of 2^8, so up to 2^(digits + 8)): then the sum is exact before its one rounding and equals
  // S(k), and the int-to-S conversion vectorises; else S(k) one by one.
  void times(std::int64_t a, int jb, int n, S* DIPOLE_RESTRICT t) const noexcept {
    constexpr std::int64_t exact_limit = std::int64_t(1)
                                         << (std::numeric_limits<S>::digits + 8 < 62
                                                 ? std::numeric_limits<S>::digits + 8
                                                 : 62);
    const S t0 = t0_, dt = dt_;
    if (a < exact_limit && a > -exact_limit) {
      const S sa = static_cast<S>(a);
      for (int i = 0; i < n; ++i) t[i] = t0 + (sa + static_cast<S>(jb + i)) * dt;
    } else {
      for (int i = 0; i < n; ++i) t[i] = time_s(a + jb + i);
    }
  }

  // u = H / |H|, computed as h / sqrt(h.h) with h = H 2^-floor(log2 K) (exact scaling), then
  // one division and three products: 3 u more than a correctly rounded quotient per component.
  void unit(int n, const S* DIPOLE_RESTRICT hx, const S* DIPOLE_RESTRICT hy,
            const S* DIPOLE_RESTRICT hz, S* DIPOLE_RESTRICT ux, S* DIPOLE_RESTRICT uy,
            S* DIPOLE_RESTRICT uz) const noexcept {
    const S s = unit_scale_;
    for (int i = 0; i < n; ++i) {
      const S x = hx[i] * s, y = hy[i] * s, z = hz[i] * s;
      uz[i] = x * x + y * y + z * z;  // |h|^2 in [1, 16), kept in uz until the last pass
    }
    sqrt_in_place(uz, n);
    for (int i = 0; i < n; ++i) {
      const S inv = S(1) / uz[i];
      ux[i] = (hx[i] * s) * inv;
      uy[i] = (hy[i] * s) * inv;
      uz[i] = (hz[i] * s) * inv;
    }
  }

  // x[i] = sqrt(x[i]), correctly rounded. Written with SIMD intrinsics because a std::sqrt call
  // (which may set errno) stops auto-vectorisation unless -fno-math-errno; Eigen's packet
  // sqrt is an approximation under EIGEN_FAST_MATH for float and for AVX-512 double.
  static void sqrt_in_place(S* x, int n) noexcept {
    int i = 0;
#if defined(__AVX__)
    if constexpr (std::is_same_v<S, double>) {
      for (; i + 4 <= n; i += 4) _mm256_storeu_pd(x + i, _mm256_sqrt_pd(_mm256_loadu_pd(x + i)));
    } else if constexpr (std::is_same_v<S, float>) {
      for (; i + 8 <= n; i += 8) _mm256_storeu_ps(x + i, _mm256_sqrt_ps(_mm256_loadu_ps(x + i)));
    }
#elif defined(__SSE2__) || defined(_M_X64)
    if constexpr (std::is_same_v<S, double>) {
      for (; i + 2 <= n; i += 2) _mm_storeu_pd(x + i, _mm_sqrt_pd(_mm_loadu_pd(x + i)));
    } else if constexpr (std::is_same_v<S, float>) {
      for (; i + 4 <= n; i += 4) _mm_storeu_ps(x + i, _mm_sqrt_ps(_mm_loadu_ps(x + i)));
    }
#elif defined(__aarch64__) && defined(__ARM_NEON)
    if constexpr (std::is_same_v<S, double>) {
      for (; i + 2 <= n; i += 2) vst1q_f64(x + i, vsqrtq_f64(vld1q_f64(x + i)));
    } else if constexpr (std::is_same_v<S, float>) {
      for (; i + 4 <= n; i += 4) vst1q_f32(x + i, vsqrtq_f32(vld1q_f32(x + i)));
    }
#endif
    using std::sqrt;
    for (; i < n; ++i) x[i] = sqrt(x[i]);
  }

  void fill_3xn(std::int64_t k0, Eigen::Ref<Eigen::Matrix<S, 3, Eigen::Dynamic>>& H,
                Eigen::Ref<Eigen::Matrix<S, 3, Eigen::Dynamic>>* unit_O) const noexcept {
    block_storage b;
    const dest d{nullptr,
                 b.H[0].data(),
                 b.H[1].data(),
                 b.H[2].data(),
                 unit_O ? b.u[0].data() : nullptr,
                 unit_O ? b.u[1].data() : nullptr,
                 unit_O ? b.u[2].data() : nullptr,
                 nullptr,
                 nullptr,
                 nullptr};
    const std::size_t n = static_cast<std::size_t>(H.cols());
    for_each_segment(k0, n, [&](std::int64_t a, int jb, int je, std::size_t i0) {
      segment(a, jb, je, d);
      const Eigen::Index c0 = static_cast<Eigen::Index>(i0);
      for (int j = 0; j < je - jb; ++j) {
        const std::size_t s = static_cast<std::size_t>(j);
        for (int r = 0; r < 3; ++r) H(r, c0 + j) = b.H[r][s];
        if (unit_O)
          for (int r = 0; r < 3; ++r) (*unit_O)(r, c0 + j) = b.u[r][s];
      }
    });
  }

  orbit_field_model<S> model_;
  S t0_, dt_;
  S unit_scale_;
  column cos_du_, sin_du_, cos_de_, sin_de_;  // (cos, sin)(j w0 dt), (cos, sin)(j we dt)
};

}  // namespace dipole
