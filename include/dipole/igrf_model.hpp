#pragma once
// The spherical-harmonic synthesis of a coefficient set (dipole/igrf_coefficients.hpp) at one
// decimal year: a model object that gives the field anywhere outside the Earth's centre, poles
// included, in Earth-fixed, geocentric NED and geodetic NED components.
//
// Conventions (docs/igrf-notes.md, "The model"; Alken et al., Earth Planets Space 73, 49, 2021):
//   V = a sum_{n=1..N} (a/r)^{n+1} sum_{m=0..n} [g_n^m cos(m phi) + h_n^m sin(m phi)] P_n^m(cos th)
// with Schmidt semi-normalised P_n^m without the Condon-Shortley phase, a = 6371.2 km, geocentric
// spherical (r, th colatitude, phi east longitude), and B = -grad V. Earth-fixed frame E and local
// frame NED as in dipole/ned.hpp; the NED components are the X (north), Y (east), Z (down) of the
// IGRF literature.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "dipole/detail/igrf_factors.hpp"
#include "dipole/detail/vw_pair.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf_coefficients.hpp"
#include "dipole/ned.hpp"
#include "dipole/result.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The field at one point given in geocentric coordinates, in tesla, in two sets of components.
template <class S>
struct geocentric_ned_field {
  Vector3<S> B_NEDgc;  ///< geocentric north, east, down (X, Y, Z of the IGRF literature) [T]
  Vector3<S> B_E;      ///< Earth-fixed Cartesian components [T]
};

/// The field at one point given in WGS84 geodetic coordinates, in tesla: the NED frame here is
/// the geodetic one (D along the ellipsoid's inward normal; dipole/geodetic.hpp).
template <class S>
struct geodetic_ned_field {
  Vector3<S> B_NEDgd;  ///< geodetic north, east, down (X, Y, Z of the IGRF literature) [T]
  Vector3<S> B_E;      ///< Earth-fixed Cartesian components [T]
};

template <class S, int Columns = igrf_data::igrf14_num_epochs + 1>
class igrf_series;
template <class S>
struct igrf_batch_access;  // dipole/igrf_batch.hpp
template <class S>
class igrf_derivative_model;
template <class S>
class sh_model;  // dipole/sh_model.hpp

/// The IGRF main field at one decimal year, truncated at max_degree, ready to evaluate.
///
/// Built by make_igrf_model() (or rebuilt in place by rebuild(), the same rules), which
/// interpolates the coefficients to the year once and folds the Schmidt and gradient factors
/// into them; each evaluation then costs one O(N^2) recursion, is noexcept and allocates
/// nothing (fixed-size storage for degree 13).
///
/// Synthesis: the Cartesian V_nm/W_nm recursion of Montenbruck & Gill (Satellite Orbits, 2000,
/// section 3.2, the recursions for V_nm, W_nm and the acceleration), written there for gravity
/// and applied to the magnetic potential with GM/R -> a and unnormalised coefficients
/// C = s_nm g, S = s_nm h. It never
/// divides by sin(colatitude), so the poles are ordinary points: B_E is exact there and B_NED is
/// the limit along the given meridian. Degree 1 alone is exactly the dipole
/// (a/r)^3 B0 [3 (m.r) r - m], m = (g11, h11, g10)/B0 (see dipole/epoch_dipole.hpp).
/// The decimal year is a double whatever S is: a float year would be quantised to ~1 hour.
/// The secular variation and the gradient are in dipole/igrf_derivatives.hpp
/// (igrf_derivative_model): a field-only model neither stores nor folds them.
///
/// Accuracy (tests/test_igrf_official.cpp, test_igrf_geographiclib.cpp): in double the official
/// check values (igrf14syn output, good to ~0.01 nT) are matched within 0.014 nT geocentric and
/// 0.08 nT geodetic, GeographicLib's MagneticModel within 1.0e-10 nT (2.5e-15 relative) at
/// 24000 random points. Rounding is below 32 eps |B| in float and double (13.8 eps_float seen,
/// i.e. < 0.07 nT at the surface in float). Valid for any r > 0 (the potential's own domain
/// is outside the sources); at r = 0 the field is infinite.
template <class S>
class igrf_model {
  static_assert(std::is_floating_point_v<S>,
                "dipole: igrf_model needs a floating-point scalar (float, double, long double)");

 public:
  using scalar = S;

  /// A model not built yet (status not_built): every field it returns is NaN. Use
  /// make_igrf_model(), or rebuild() in place.
  igrf_model() noexcept { clear(igrf_problem::not_built); }

  /// The field [T] in Earth-fixed components at the Earth-fixed position r_E [m].
  Vector3<S> field_E(const Vector3<S>& r_E) const noexcept {
    return synthesise_E(terms_.data(), r_E[0], r_E[1], r_E[2]);
  }

  /// The same synthesis on another scalar T (e.g. Eigen::AutoDiffScalar, to differentiate with
  /// respect to the position): the weights, made in S, are converted to T term by term.
  /// T must not be a built-in arithmetic type: a float position on a double model is a
  /// conversion to make explicitly, not a silent float synthesis.
  template <class T, class = std::enable_if_t<!std::is_arithmetic_v<T>>>
  Vector3<T> field_E(const Vector3<T>& r_E) const noexcept {
    return synthesise_E<T>(terms_.data(), r_E[0], r_E[1], r_E[2]);
  }

  /// The field [T] at geocentric radius radius_m [m], colatitude colat_rad [rad] and east
  /// longitude lon_rad [rad], in geocentric north/east/down and in Earth-fixed components. At
  /// a pole (colatitude 0 or pi) NED is the limit along the meridian lon_rad.
  geocentric_ned_field<S> field(const S& radius_m, const S& colat_rad,
                                const S& lon_rad) const noexcept {
    using std::cos;
    using std::sin;
    return field_trig(radius_m, sin(colat_rad), cos(colat_rad), sin(lon_rad), cos(lon_rad));
  }

  /// As field(), from sin and cos of the geocentric colatitude and of the longitude.
  geocentric_ned_field<S> field_trig(const S& radius_m, const S& sin_colat, const S& cos_colat,
                                     const S& sin_lon, const S& cos_lon) const noexcept {
    geocentric_ned_field<S> f;
    f.B_E = synthesise_E(terms_.data(), radius_m * sin_colat * cos_lon,
                         radius_m * sin_colat * sin_lon, radius_m * cos_colat);
    f.B_NEDgc = dcm_NED_E_from_trig<S>(sin_colat, cos_colat, sin_lon, cos_lon) * f.B_E;
    return f;
  }

  /// The field [T] in geocentric north/east/down components (see field()).
  Vector3<S> field_NEDgc(const S& radius_m, const S& colat_rad, const S& lon_rad) const noexcept {
    return field(radius_m, colat_rad, lon_rad).B_NEDgc;
  }

  /// The field [T] in the geodetic north/east/down frame (D along the WGS84 ellipsoid's inward
  /// normal) at the WGS84 geodetic position p (latitude and longitude [rad], height [m]).
  geodetic_ned_field<S> field_geodetic(const geodetic_position<S>& p) const noexcept {
    using std::cos;
    using std::sin;
    return field_geodetic_trig(sin(p.lat_rad), cos(p.lat_rad), sin(p.lon_rad), cos(p.lon_rad),
                               p.height_m);
  }

  /// As field_geodetic(), from sin and cos of the geodetic latitude and of the longitude. The
  /// geodetic NED frame is dcm_NED_E at the geodetic colatitude (sin th_gd = cos lat).
  geodetic_ned_field<S> field_geodetic_trig(const S& sin_lat, const S& cos_lat, const S& sin_lon,
                                            const S& cos_lon, const S& height_m) const noexcept {
    const geocentric_point<S> g =
        geocentric_from_geodetic_trig<S>(sin_lat, cos_lat, sin_lon, cos_lon, height_m);
    geodetic_ned_field<S> f;
    f.B_E = field_E(g.r_E);
    f.B_NEDgd = dcm_NED_E_from_trig<S>(cos_lat, sin_lat, sin_lon, cos_lon) * f.B_E;
    return f;
  }

  /// The interpolated Schmidt semi-normalised coefficient g_n^m [T] (0 if (n, m) is outside
  /// the truncated model, NaN if the model failed to build).
  S g_T(int n, int m) const noexcept { return coefficient(g_, n, m); }
  /// The interpolated Schmidt semi-normalised coefficient h_n^m [T] (0 for m = 0).
  S h_T(int n, int m) const noexcept { return coefficient(h_, n, m); }
  /// The degree at which the model is truncated (0 if it failed to build).
  int max_degree() const noexcept { return max_degree_; }
  /// The decimal year the model was built for (NaN if it failed to build).
  double decimal_year() const noexcept { return year_; }
  /// The reference radius a [m].
  const S& reference_radius_m() const noexcept { return a_; }
  /// How the build went (a default-constructed model reports not_built).
  const igrf_status& status() const noexcept { return status_; }
  /// True if the model was built (status().ok()).
  bool ok() const noexcept { return status_.ok(); }
  /// The name of the coefficient set, e.g. "igrf14".
  const char* set_name() const noexcept { return set_name_; }

  /// Rebuilds this model in place for `set` at decimal_year, truncated at max_degree, and
  /// returns how it went (the same rules as make_igrf_model, which calls it). Saves copying a
  /// model when the year changes often (e.g. one per input line); on failure the model returns
  /// NaN.
  igrf_status rebuild(double decimal_year, int max_degree,
                      const igrf_coefficient_set& set = igrf14) noexcept {
    return rebuild_keeping(decimal_year, max_degree, set, nullptr);
  }
  /// The same at the set's full degree.
  igrf_status rebuild(double decimal_year, const igrf_coefficient_set& set = igrf14) noexcept {
    return rebuild(decimal_year, set.max_degree, set);
  }

 private:
  using wide = typename detail::igrf_factors<S>::wide;

  /// rebuild(), which also leaves the folded weights before their rounding to S in
  /// wide_weights when S is narrower than the build type (zero-initialised by the caller,
  /// igrf_term_size * igrf_num_vw numbers; igrf_derivative_model maps them to the gradient).
  igrf_status rebuild_keeping(double decimal_year, int max_degree, const igrf_coefficient_set& set,
                              wide* wide_weights) noexcept {
    igrf_status st = check_igrf_request(static_cast<long double>(decimal_year), max_degree, set);
    if (st.ok() && set.max_degree > detail::igrf_storage_degree)
      st.problem = igrf_problem::set_degree_unsupported;
    if (!st.ok()) {
      clear(st.problem);
      status_ = st;
      return st;
    }
    status_ = st;
    max_degree_ = max_degree;
    year_ = decimal_year;
    a_ = scalar_cast<S>(set.reference_radius_m);
    set_name_ = set.name;
    using W = typename detail::igrf_factors<S>::wide;
    const igrf_time_point when(set, static_cast<long double>(decimal_year));
    fold(
        set, true, [&](int row) { return when.value_T<W>(set, row); }, g_, h_, terms_,
        wide_weights);
    return st;
  }
  using coeffs = std::array<S, detail::igrf_num_coeffs>;
  using terms = std::array<S, detail::igrf_term_size * detail::igrf_num_vw>;
  void clear(igrf_problem why) noexcept {
    const S nan = std::numeric_limits<S>::quiet_NaN();
    g_.fill(nan);
    h_.fill(nan);
    terms_.fill(nan);
    a_ = nan;
    year_ = std::numeric_limits<double>::quiet_NaN();
    max_degree_ = 0;
    status_ = igrf_status{};
    status_.problem = why;
    set_name_ = "";
  }

  S coefficient(const coeffs& c, int n, int m) const noexcept {
    if (!status_.ok()) return std::numeric_limits<S>::quiet_NaN();
    if (n < 1 || n > max_degree_ || m < 0 || m > n) return S(0);
    return c[static_cast<std::size_t>(detail::tri(n, m))];
  }

  /// Sets g, h and t from the coefficients value_T(row) [T] (evaluated in the wide type
  /// W): each coefficient, times its constant factors, is added to the weights of the terms it
  /// multiplies (igrf_factors::scatter). Without recursion factors (k1 = k2 = 0) the terms are a
  /// pure rate (the rate weights, igrf_series's SV column): the synthesis takes its recursion
  /// factors from terms_ and only the weights from a rate array.
  template <class Value>
  void fold(const igrf_coefficient_set& set, bool recursion_factors, Value&& value_T, coeffs& g,
            coeffs& h, terms& t, wide* wide_weights = nullptr) noexcept {
    using F = detail::igrf_factors<S>;
    using W = wide;
    g.fill(S(0));
    h.fill(S(0));
    if (recursion_factors) {
      t = F::prototype;
    } else {
      t.fill(S(0));
    }
    // The weights are sums of up to two products: accumulate in W, round to S once.
    [[maybe_unused]] std::array<
        W, std::is_same_v<S, W> ? 1 : detail::igrf_term_size * detail::igrf_num_vw>
        wide_acc{};
    W* acc = nullptr;
    if constexpr (std::is_same_v<S, W>) {
      acc = t.data();
    } else {
      acc = wide_weights != nullptr ? wide_weights : wide_acc.data();
    }
    for (int row = 0; row < set.num_rows; ++row) {
      const int n = set.degree[row];
      if (n > max_degree_) continue;
      const int i = detail::tri(n, set.order[row]);
      const bool is_g = set.kind[row] == 'g';
      const W v = value_T(row);
      (is_g ? g : h)[static_cast<std::size_t>(i)] = static_cast<S>(v);
      const int which = 2 * i + (is_g ? 0 : 1);
      const auto& sc = F::scatter_of[static_cast<std::size_t>(which)];
      for (int e = 0; e < 5; ++e)  // all 5: a fixed trip count the compiler unrolls
        acc[sc.slot[e]] += sc.factor[e] * v;
    }
    if constexpr (!std::is_same_v<S, W>) {
      for (std::size_t k = 0; k < t.size(); ++k)
        if (k % detail::igrf_term_size >= detail::igrf_xV) t[k] = static_cast<S>(acc[k]);
    }
  }

  /// B [T] in E components at (x, y, z) [m] for the weights `w` (terms_ for B, the rate weights for
  /// dB/dt; the recursion factors k1, k2 always come from terms_): synthesise_sets_E with one set.
  template <class T = S>
  Vector3<T> synthesise_E(const S* w, const T& x, const T& y, const T& z) const noexcept {
    return synthesise_sets_E<1, T>(terms_.data(), {w}, a_, max_degree_, x, y, z)[0];
  }

  /// The fields [T] in E components at (x, y, z) [m] of NW weight arrays w[s] at once: one pass
  /// of the V/W recursions of M&G section 3.2 (factors k1, k2 from `factors`, a terms array whose
  /// k1, k2 slots are filled: a model's or an epoch column's), each term added to every set's
  /// sums as it is made, so no V/W array is stored. The sums are linear in the weights: two sets
  /// (igrf_series's two columns of a segment) give the field at any time on it from one pass.
  ///   V_00 = a/r, W_00 = 0
  ///   V_mm = (2m - 1)(x~ V_{m-1,m-1} - y~ W_{m-1,m-1}),
  ///   W_mm = (2m - 1)(x~ W_{m-1,m-1} + y~ V_{m-1,m-1})
  ///   V_nm = k1 z~ V_{n-1,m} - k2 a~ V_{n-2,m}   (V_{m-1,m} = 0), the same for W
  /// with (x~, y~, z~) = (x, y, z) a / r^2 and a~ = a^2 / r^2. storage_degree is the layout's
  /// (detail::sh_column_start): the compiled-in one, or a run-time model's (dipole/sh_model.hpp),
  /// which shares this routine, so that both round alike.
  template <std::size_t NW, class T = S>
  static std::array<Vector3<T>, NW> synthesise_sets_E(
      const S* factors, const std::array<const S*, NW>& w, const S& a, int max_degree, const T& x,
      const T& y, const T& z, int storage_degree = detail::igrf_storage_degree) noexcept {
    using std::sqrt;
    namespace d = detail;
    constexpr int TS = d::igrf_term_size;
    const int top = max_degree + 1;  // B of degree n uses V/W of degree n + 1
    const T inv_r2 = T(1) / (x * x + y * y + z * z);
    const T a_r2 = a * inv_r2;  // a / r^2
    const T xa = x * a_r2, ya = y * a_r2, za = z * a_r2, aa = a * a_r2;
    // Per set, the sums of x, y, z as (V part, W part) pairs: a term's weights of V and of W
    // are adjacent slots (igrf_xV, igrf_xW, ...), so one packed multiply and one packed add
    // take both where S is T. Each lane's sum is the same additions in the same order as six
    // scalar sums (so one set rounds as the one-set synthesis always has), and three pairs per
    // set leave registers free for the recursion.
    static_assert(d::igrf_xW == d::igrf_xV + 1 && d::igrf_yW == d::igrf_yV + 1 &&
                      d::igrf_zW == d::igrf_zV + 1,
                  "dipole: a term's V and W weights must be adjacent");
    // Packed only where Eigen vectorises a pair (two doubles in one SSE2 or NEON register);
    // elsewhere (float, a microcontroller, AutoDiff) two plain scalars, so that no unvectorised
    // Eigen expression costs calls at -Os (docs/embedded.md counts the instructions).
    constexpr bool packed = std::is_same_v<S, T> && detail::vectorised_pair<T>;
    using pair = std::conditional_t<packed, Eigen::Array<T, 2, 1>, detail::scalar_pair<T>>;
    struct sums {
      pair x, y, z;
    };
    std::array<sums, NW> acc;
    for (sums& b : acc) b.x = b.y = b.z = pair::Constant(T(0));
    // The weights of the term whose factors are at `term` in set s (the same offset in every
    // set's array).
    const auto weights = [&](std::size_t s, const S* term)
                             DIPOLE_ALWAYS_INLINE { return w[s] + (term - factors); };
    const auto add_V = [&](const S* term, const T& V) DIPOLE_ALWAYS_INLINE {
      for (std::size_t s = 0; s < NW; ++s) {
        const S* ws = weights(s, term);
        sums& b = acc[s];
        b.x[0] += ws[d::igrf_xV] * V;
        b.y[0] += ws[d::igrf_yV] * V;
        b.z[0] += ws[d::igrf_zV] * V;
      }
    };
    const auto add_VW = [&](const S* term, const pair& VW) DIPOLE_ALWAYS_INLINE {
      for (std::size_t s = 0; s < NW; ++s) {
        const S* ws = weights(s, term);
        sums& b = acc[s];
        if constexpr (packed) {
          using weight_pair = Eigen::Map<const pair>;
          b.x += weight_pair(ws + d::igrf_xV) * VW;
          b.y += weight_pair(ws + d::igrf_yV) * VW;
          b.z += weight_pair(ws + d::igrf_zV) * VW;
        } else {  // lane by lane (and for an AutoDiffScalar T, the products S * T)
          b.x[0] += ws[d::igrf_xV] * VW[0];
          b.x[1] += ws[d::igrf_xW] * VW[1];
          b.y[0] += ws[d::igrf_yV] * VW[0];
          b.y[1] += ws[d::igrf_yW] * VW[1];
          b.z[0] += ws[d::igrf_zV] * VW[0];
          b.z[1] += ws[d::igrf_zW] * VW[1];
        }
      }
    };
    {  // Column 0: W_n0 = 0. V_00 and V_10 carry no weight (there is no degree 0).
      const S* t = factors;
      T V2 = sqrt(aa);                      // V_00 = a / r
      T V1 = t[TS + d::igrf_k1] * za * V2;  // V_10
      for (int n = 2; n <= top; ++n) {
        const S* tn = t + TS * n;
        const T V = tn[d::igrf_k1] * za * V1 - tn[d::igrf_k2] * aa * V2;
        add_V(tn, V);
        V2 = V1;
        V1 = V;
      }
    }
    // Columns m >= 1 with V and W as pairs (V_nm, W_nm): the recursions apply the same factors
    // to both. The diagonal's (x~ V - y~ W, x~ W + y~ V) is x~ (V, W) + y~ (-W, V), exactly.
    const pair swap_sign(T(-1), T(1));
    pair VWd(sqrt(aa), T(0));  // the diagonal (V_mm, W_mm), from (V_00, W_00)
    for (int m = 1; m <= top; ++m) {
      const S fd = static_cast<S>(2 * m - 1);
      const pair next = fd * (xa * VWd + ya * (VWd.reverse() * swap_sign));  // no aliasing
      VWd = next;
      const S* t = factors + TS * d::sh_column_start(m, storage_degree);
      add_VW(t, VWd);
      if (m == top) break;
      const S* t1 = t + TS;
      pair VW2 = VWd;
      pair VW1 = (t1[d::igrf_k1] * za) * VWd;
      add_VW(t1, VW1);
      for (int j = 2; j <= top - m; ++j) {
        const S* tn = t + TS * j;
        const T f1 = tn[d::igrf_k1] * za, f2 = tn[d::igrf_k2] * aa;
        const pair VW = f1 * VW1 - f2 * VW2;
        add_VW(tn, VW);
        VW2 = VW1;
        VW1 = VW;
      }
    }
    std::array<Vector3<T>, NW> B;
    for (std::size_t s = 0; s < NW; ++s) {
      const sums& b = acc[s];
      B[s] = Vector3<T>(b.x[0] + b.x[1], b.y[0] + b.y[1], b.z[0] + b.z[1]);
    }
    return B;
  }

  coeffs g_, h_;  // Schmidt semi-normalised coefficients at the year [T]
  terms terms_;   // recursion factors and folded weights, see igrf_factors
  S a_;
  double year_;
  int max_degree_;
  igrf_status status_;
  const char* set_name_ = "";

  template <class T, int C>
  friend class igrf_series;
  friend class igrf_derivative_model<S>;
  friend struct igrf_batch_access<S>;
  friend class sh_model<S>;
};

/// A model and how its build went (the model holds its own status too). On failure
/// the model returns NaN.
template <class S>
using igrf_model_result = result<igrf_model<S>, igrf_status>;

/// The one validating factory: the model of `set` (default igrf14) at decimal_year [year],
/// truncated at max_degree. Fails (status().problem) for a non-finite year, a year outside
/// allowed_years(set) or a degree outside allowed_degrees(set); warns
/// (status().extrapolation_warning) for years after set.warn_after_year.
template <class S>
igrf_model_result<S> make_igrf_model(double decimal_year, int max_degree,
                                     const igrf_coefficient_set& set = igrf14) noexcept {
  static_assert(std::is_floating_point_v<S>, "dipole: make_igrf_model needs a floating-point S");
  igrf_model_result<S> out;
  out.value.rebuild(decimal_year, max_degree, set);
  out.error = out.value.status();  // the model keeps its own status too
  return out;
}

/// The same at the set's full degree (set.max_degree).
template <class S>
igrf_model_result<S> make_igrf_model(double decimal_year,
                                     const igrf_coefficient_set& set = igrf14) noexcept {
  return make_igrf_model<S>(decimal_year, set.max_degree, set);
}

}  // namespace dipole
