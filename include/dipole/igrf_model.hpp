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
#include <limits>
#include <type_traits>

#include "dipole/detail/igrf_factors.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf_coefficients.hpp"
#include "dipole/ned.hpp"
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

/// The secular variation (the time derivative of the field at a fixed point, from the model's
/// time rule) at a point given in geocentric coordinates, in tesla per year.
template <class S>
struct geocentric_ned_sv {
  Vector3<S> dB_NEDgc_dt;  ///< geocentric north, east, down [T/yr]
  Vector3<S> dB_E_dt;      ///< Earth-fixed Cartesian components [T/yr]
};

/// The secular variation at a point given in WGS84 geodetic coordinates [T/yr]: the NED frame is
/// the geodetic one, as in geodetic_ned_field.
template <class S>
struct geodetic_ned_sv {
  Vector3<S> dB_NEDgd_dt;  ///< geodetic north, east, down [T/yr]
  Vector3<S> dB_E_dt;      ///< Earth-fixed Cartesian components [T/yr]
};

/// The field and its gradient at one point, in Earth-fixed components (igrf_model::
/// field_and_gradient_E).
template <class S>
struct field_and_gradient {
  Vector3<S> B_E;  ///< the field [T]
  Matrix3<S> G_E;  ///< G_ik = dB_i/dx_k [T/m]: symmetric and trace-free (B = -grad V, div B = 0)
};

template <class S, int Columns = igrf_data::igrf14_num_epochs + 1>
class igrf_series;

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
///
/// Secular variation (secular_variation_E() and the NED variants): the field is linear in the
/// coefficients, so dB/dt at a fixed point is the same synthesis with the rates dg/dt, dh/dt of
/// the time rule (igrf_time_point::rate_T) folded in place of g, h. The rate is that of the
/// segment the model's year lies on and is right-continuous: at an epoch instant T_k (e.g.
/// 2020.0) it is the slope of T_k..T_k + step (2020-2025), at and after the last epoch the
/// set's SV column (tests/test_igrf_sv.cpp checks both against GeographicLib).
///
/// Gradient (field_and_gradient_E(), gradient_NED()): G = dB/dr is the same kind of synthesis
/// one degree up. M&G (section 3.2, the partial derivatives of V_nm) give, with
/// f = (n - m + 2)(n - m + 1) and the code's V_nm (V_00 = a/r), for m >= 1:
///   dV_nm/dx = [-V_{n+1,m+1} + f V_{n+1,m-1}] / (2a),
///   dW_nm/dx = [-W_{n+1,m+1} + f W_{n+1,m-1}] / (2a),
///   dV_nm/dy = [-W_{n+1,m+1} - f W_{n+1,m-1}] / (2a),
///   dW_nm/dy = [ V_{n+1,m+1} + f V_{n+1,m-1}] / (2a);
/// for m = 0: dV_n0/dx = -V_{n+1,1}/a,  dV_n0/dy = -W_{n+1,1}/a  (W_n0 = 0), and for all m:
///   dV_nm/dz = -(n - m + 1) V_{n+1,m}/a,  dW_nm/dz = -(n - m + 1) W_{n+1,m}/a.
/// B_i = sum_j (w_ij^V V_j + w_ij^W W_j) over the folded terms j (degree <= N + 1), so
/// G_ik = sum_j (w_ij^V dV_j/dx_k + w_ij^W dW_j/dx_k) is a weighted sum of V/W of degree <= N + 2:
/// rebuild() maps the field's folded weights through these rules once (fold_gradient), and one
/// recursion to N + 2 then gives B and all nine G_ik, never dividing by sin(colatitude). The
/// nine are computed independently, so symmetry and zero trace hold to rounding only
/// (tests/test_igrf_gradient.cpp). A float model maps the double weights and rounds each once.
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
  template <class T, class = std::enable_if_t<!std::is_same_v<T, S>>>
  Vector3<T> field_E(const Vector3<T>& r_E) const noexcept {
    return synthesise_E<T>(terms_.data(), r_E[0], r_E[1], r_E[2]);
  }

  /// The field [T] and its gradient G = dB/dr [T/m] in Earth-fixed components at r_E [m], from
  /// one recursion to degree N + 2 (see the class comment). NaN for a model from
  /// igrf_series::model_at without the gradient (has_gradient()).
  field_and_gradient<S> field_and_gradient_E(const Vector3<S>& r_E) const noexcept {
    return synthesise_gradient_E(r_E[0], r_E[1], r_E[2]);
  }

  /// The gradient in a local NED basis: G_NED = C G_E C^T with C = dcm_NED_E of that basis (the
  /// rows of C are the N, E, D unit vectors in E components), so (G_NED)_ik = dB_i/dx_k with
  /// both the field components and the displacement along N, E, D [T/m].
  static Matrix3<S> gradient_NED(const Matrix3<S>& G_E, const Matrix3<S>& dcm_NED_E) noexcept {
    return dcm_NED_E * G_E * dcm_NED_E.transpose();
  }

  /// Whether field_and_gradient_E() has its weights (always after rebuild(); after
  /// igrf_series::model_at only when asked for).
  bool has_gradient() const noexcept { return has_gradient_; }

  /// The secular variation dB/dt [T/yr] in Earth-fixed components at the Earth-fixed position
  /// r_E [m]: the time derivative of field_E(r_E) under the set's time rule (see the class
  /// comment for the side an epoch instant takes). Same cost and rounding as field_E().
  Vector3<S> secular_variation_E(const Vector3<S>& r_E) const noexcept {
    return synthesise_E(rate_terms_.data(), r_E[0], r_E[1], r_E[2]);
  }
  /// The same on another scalar T (see the field_E template).
  template <class T, class = std::enable_if_t<!std::is_same_v<T, S>>>
  Vector3<T> secular_variation_E(const Vector3<T>& r_E) const noexcept {
    return synthesise_E<T>(rate_terms_.data(), r_E[0], r_E[1], r_E[2]);
  }

  /// The secular variation [T/yr] at the point of field(), in geocentric NED and Earth-fixed
  /// components (the NED frame is fixed at the point, so it rotates the rate as it rotates B).
  geocentric_ned_sv<S> secular_variation(const S& radius_m, const S& colat_rad,
                                         const S& lon_rad) const noexcept {
    using std::cos;
    using std::sin;
    const S st = sin(colat_rad), ct = cos(colat_rad), sl = sin(lon_rad), cl = cos(lon_rad);
    geocentric_ned_sv<S> f;
    f.dB_E_dt =
        secular_variation_E(Vector3<S>(radius_m * st * cl, radius_m * st * sl, radius_m * ct));
    f.dB_NEDgc_dt = dcm_NED_E_from_trig<S>(st, ct, sl, cl) * f.dB_E_dt;
    return f;
  }

  /// The secular variation [T/yr] at the point of field_geodetic(), in geodetic NED and
  /// Earth-fixed components.
  geodetic_ned_sv<S> secular_variation_geodetic(const geodetic_position<S>& p) const noexcept {
    using std::cos;
    using std::sin;
    const S sphi = sin(p.lat_rad), cphi = cos(p.lat_rad), sl = sin(p.lon_rad), cl = cos(p.lon_rad);
    const geocentric_point<S> g = geocentric_from_geodetic_trig<S>(sphi, cphi, sl, cl, p.height_m);
    geodetic_ned_sv<S> f;
    f.dB_E_dt = secular_variation_E(g.r_E);
    f.dB_NEDgd_dt = dcm_NED_E_from_trig<S>(cphi, sphi, sl, cl) * f.dB_E_dt;
    return f;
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
  /// The rate dg_n^m/dt [T/yr] of the time rule at the model's year (see secular_variation_E).
  S g_rate_T(int n, int m) const noexcept { return coefficient(g_rate_, n, m); }
  /// The rate dh_n^m/dt [T/yr] (0 for m = 0).
  S h_rate_T(int n, int m) const noexcept { return coefficient(h_rate_, n, m); }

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
        set, true, [&](int row) { return when.value_T<W>(set, row); }, g_, h_, terms_, true);
    fold(
        set, false, [&](int row) { return when.rate_T<W>(set, row); }, g_rate_, h_rate_,
        rate_terms_);
    return st;
  }
  /// The same at the set's full degree.
  igrf_status rebuild(double decimal_year, const igrf_coefficient_set& set = igrf14) noexcept {
    return rebuild(decimal_year, set.max_degree, set);
  }

 private:
  using coeffs = std::array<S, detail::igrf_num_coeffs>;
  using terms = std::array<S, detail::igrf_term_size * detail::igrf_num_vw>;
  static constexpr std::size_t grad_size =
      static_cast<std::size_t>(detail::igrf_grad_term_size * detail::igrf_grad_num_terms);
  using grad_terms = std::array<S, grad_size>;

  void clear(igrf_problem why) noexcept {
    const S nan = std::numeric_limits<S>::quiet_NaN();
    g_.fill(nan);
    h_.fill(nan);
    terms_.fill(nan);
    g_rate_.fill(nan);
    h_rate_.fill(nan);
    rate_terms_.fill(nan);
    grad_.fill(nan);
    has_gradient_ = false;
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
            coeffs& h, terms& t, bool gradient = false) noexcept {
    using F = detail::igrf_factors<S>;
    using W = typename F::wide;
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
    for (int row = 0; row < set.num_rows; ++row) {
      const int n = set.degree[row];
      if (n > max_degree_) continue;
      const int i = detail::tri(n, set.order[row]);
      const bool is_g = set.kind[row] == 'g';
      const W v = value_T(row);
      (is_g ? g : h)[static_cast<std::size_t>(i)] = static_cast<S>(v);
      const int which = 2 * i + (is_g ? 0 : 1);
      const auto& sc = F::scatter_of[static_cast<std::size_t>(which)];
      auto& acc = [&]() -> auto& {
        if constexpr (std::is_same_v<S, W>) {
          return t;
        } else {
          return wide_acc;
        }
      }
      ();
      for (int e = 0; e < 5; ++e)  // all 5: a fixed trip count the compiler unrolls
        acc[static_cast<std::size_t>(sc.slot[e])] += sc.factor[e] * v;
    }
    if constexpr (!std::is_same_v<S, W>) {
      for (std::size_t k = 0; k < terms_.size(); ++k)
        if (k % detail::igrf_term_size >= detail::igrf_xV) t[k] = static_cast<S>(wide_acc[k]);
      if (gradient) {  // from the wide weights, rounded once
        std::array<W, grad_size> wide_grad{};
        fold_gradient<W>(wide_acc.data(), wide_grad.data());
        for (std::size_t k = 0; k < grad_size; ++k) grad_[k] = static_cast<S>(wide_grad[k]);
      }
    } else if (gradient) {
      fold_gradient<S>(t.data(), grad_.data());
    }
    if (gradient) has_gradient_ = true;
  }

  /// Sets u (gradient layout) from the folded field weights w (field layout): the recursion
  /// factors of the prototype, the B weights copied, and each field weight w_ij pushed through
  /// M&G's derivative rules (class comment) onto the terms of the next degree.
  template <class W>
  void fold_gradient(const W* w, W* u) const noexcept {
    namespace d = detail;
    constexpr int T = d::igrf_term_size, GT = d::igrf_grad_term_size;
    for (std::size_t k = 0; k < grad_size; ++k)
      u[k] = static_cast<W>(d::igrf_factors<S>::grad_prototype[k]);
    const W c = W(1) / (W(2) * static_cast<W>(a_));  // 1 / (2a)
    const int top = max_degree_ + 1;                 // highest n' with a field weight
    for (int m = 0; m <= top; ++m) {
      for (int n = (m > 0 ? m : 1); n <= top; ++n) {
        const W* wj = w + T * d::igrf_term(n, m);
        W* uj = u + GT * d::igrf_grad_term(n, m);
        for (int i = 0; i < 3; ++i) {  // the B weights
          uj[d::igrf_grad_weight + 2 * i] = wj[d::igrf_xV + 2 * i];
          uj[d::igrf_grad_weight + 2 * i + 1] = m > 0 ? wj[d::igrf_xW + 2 * i] : W(0);
        }
        const W f = static_cast<W>((n - m + 2) * (n - m + 1));
        const W dz = static_cast<W>(n - m + 1);
        W* up = u + GT * d::igrf_grad_term(n + 1, m + 1);
        W* um = u + GT * d::igrf_grad_term(n + 1, m > 0 ? m - 1 : 0);
        W* uz = u + GT * d::igrf_grad_term(n + 1, m);
        for (int i = 0; i < 3; ++i) {
          const W wV = wj[d::igrf_xV + 2 * i];
          const W wW = m > 0 ? wj[d::igrf_xW + 2 * i] : W(0);  // W_n0 = 0
          // The V weight slots of G_ix, G_iy, G_iz (the W weight is the next slot).
          const int gx = d::igrf_grad_weight + 2 * (3 + 3 * i);
          const int gy = gx + 2, gz = gx + 4;
          if (m > 0) {
            up[gx] += -c * wV;
            up[gx + 1] += -c * wW;
            um[gx] += f * c * wV;
            um[gx + 1] += f * c * wW;
            up[gy + 1] += -c * wV;
            um[gy + 1] += -f * c * wV;
            up[gy] += c * wW;
            um[gy] += f * c * wW;
          } else {
            up[gx] += -W(2) * c * wV;
            up[gy + 1] += -W(2) * c * wV;
          }
          uz[gz] += -W(2) * c * dz * wV;
          uz[gz + 1] += -W(2) * c * dz * wW;
        }
      }
    }
    // Column 0 has no W (W_n0 = 0): dW_n1/dx and dV_n1/dy put f W_{n+1,0} there; clear it.
    for (int n = 0; n <= d::igrf_grad_degree; ++n)
      for (int k = 0; k < d::igrf_grad_outputs; ++k)
        u[GT * d::igrf_grad_term(n, 0) + d::igrf_grad_weight + 2 * k + 1] = W(0);
  }

  /// The gradient weights of a model whose field weights were interpolated (igrf_series).
  void fold_gradient_from_terms() noexcept {
    fold_gradient<S>(terms_.data(), grad_.data());
    has_gradient_ = true;
  }

  /// B [T] and G [T/m] in E components at (x, y, z) [m]: the recursion of synthesise_E to
  /// degree N + 2 on the gradient layout, 12 weighted sums (B, then G row-major).
  field_and_gradient<S> synthesise_gradient_E(const S& x, const S& y, const S& z) const noexcept {
    using std::sqrt;
    namespace d = detail;
    constexpr int GT = d::igrf_grad_term_size, K = d::igrf_grad_outputs, w0 = d::igrf_grad_weight;
    const int top = max_degree_ + 2;  // the gradient of degree n uses degree n + 2
    const S inv_r2 = S(1) / (x * x + y * y + z * z);
    const S a_r2 = a_ * inv_r2;
    const S xa = x * a_r2, ya = y * a_r2, za = z * a_r2, aa = a_ * a_r2;
    S acc[K] = {};
    {  // Column 0 (W_n0 = 0); degrees 0 and 1 carry no weight.
      const S* t = grad_.data();
      S V2 = sqrt(aa);
      S V1 = t[GT + d::igrf_k1] * za * V2;
      for (int n = 2; n <= top; ++n) {
        const S* tn = t + GT * n;
        const S V = tn[d::igrf_k1] * za * V1 - tn[d::igrf_k2] * aa * V2;
        for (int k = 0; k < K; ++k) acc[k] += tn[w0 + 2 * k] * V;
        V2 = V1;
        V1 = V;
      }
    }
    S Vd = sqrt(aa), Wd = S(0);
    for (int m = 1; m <= top; ++m) {
      const S fd = static_cast<S>(2 * m - 1);
      const S Vn = fd * (xa * Vd - ya * Wd);
      Wd = fd * (xa * Wd + ya * Vd);
      Vd = Vn;
      const S* t = grad_.data() + GT * d::igrf_grad_column_start(m);
      for (int k = 0; k < K; ++k) acc[k] += t[w0 + 2 * k] * Vd + t[w0 + 2 * k + 1] * Wd;
      if (m == top) break;
      const S* t1 = t + GT;
      S V2 = Vd, W2 = Wd;
      S V1 = t1[d::igrf_k1] * za * Vd, W1 = t1[d::igrf_k1] * za * Wd;
      for (int k = 0; k < K; ++k) acc[k] += t1[w0 + 2 * k] * V1 + t1[w0 + 2 * k + 1] * W1;
      for (int j = 2; j <= top - m; ++j) {
        const S* tn = t + GT * j;
        const S f1 = tn[d::igrf_k1] * za, f2 = tn[d::igrf_k2] * aa;
        const S V = f1 * V1 - f2 * V2;
        const S W = f1 * W1 - f2 * W2;
        for (int k = 0; k < K; ++k) acc[k] += tn[w0 + 2 * k] * V + tn[w0 + 2 * k + 1] * W;
        V2 = V1;
        V1 = V;
        W2 = W1;
        W1 = W;
      }
    }
    field_and_gradient<S> out;
    out.B_E = Vector3<S>(acc[0], acc[1], acc[2]);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) out.G_E(i, k) = acc[3 + 3 * i + k];
    return out;
  }

  /// B [T] in E components at (x, y, z) [m] for the weights `w` (terms_ for B, rate_terms_ for
  /// dB/dt; the recursion factors k1, k2 always come from terms_): the V/W recursions of M&G
  /// section 3.2, with the weighted sum taken as each term is made, so no V/W array is stored.
  ///   V_00 = a/r, W_00 = 0
  ///   V_mm = (2m - 1)(x~ V_{m-1,m-1} - y~ W_{m-1,m-1}),
  ///   W_mm = (2m - 1)(x~ W_{m-1,m-1} + y~ V_{m-1,m-1})
  ///   V_nm = k1 z~ V_{n-1,m} - k2 a~ V_{n-2,m}   (V_{m-1,m} = 0), the same for W
  /// with (x~, y~, z~) = (x, y, z) a / r^2 and a~ = a^2 / r^2.
  template <class T = S>
  Vector3<T> synthesise_E(const S* w, const T& x, const T& y, const T& z) const noexcept {
    using std::sqrt;
    namespace d = detail;
    constexpr int TS = d::igrf_term_size;
    const int top = max_degree_ + 1;  // the gradient of degree n uses degree n + 1
    const T inv_r2 = T(1) / (x * x + y * y + z * z);
    const T a_r2 = a_ * inv_r2;  // a / r^2
    const T xa = x * a_r2, ya = y * a_r2, za = z * a_r2, aa = a_ * a_r2;
    // Six accumulators, so the sums do not wait on each other.
    T bxV = T(0), bxW = T(0), byV = T(0), byW = T(0), bzV = T(0), bzW = T(0);
    {  // Column 0: W_n0 = 0. V_00 and V_10 carry no weight (there is no degree 0).
      const S* t = terms_.data();
      T V2 = sqrt(aa);                      // V_00 = a / r
      T V1 = t[TS + d::igrf_k1] * za * V2;  // V_10
      for (int n = 2; n <= top; ++n) {
        const S* tn = t + TS * n;
        const S* wn = w + TS * n;
        const T V = tn[d::igrf_k1] * za * V1 - tn[d::igrf_k2] * aa * V2;
        bxV += wn[d::igrf_xV] * V;
        byV += wn[d::igrf_yV] * V;
        bzV += wn[d::igrf_zV] * V;
        V2 = V1;
        V1 = V;
      }
    }
    T Vd = sqrt(aa), Wd = T(0);  // the diagonal V_mm, W_mm
    for (int m = 1; m <= top; ++m) {
      const S fd = static_cast<S>(2 * m - 1);
      const T Vn = fd * (xa * Vd - ya * Wd);
      Wd = fd * (xa * Wd + ya * Vd);
      Vd = Vn;
      const int at = TS * d::igrf_column_start(m);
      const S* t = terms_.data() + at;
      const S* wm = w + at;
      bxV += wm[d::igrf_xV] * Vd;
      bxW += wm[d::igrf_xW] * Wd;
      byV += wm[d::igrf_yV] * Vd;
      byW += wm[d::igrf_yW] * Wd;
      bzV += wm[d::igrf_zV] * Vd;
      bzW += wm[d::igrf_zW] * Wd;
      if (m == top) break;
      const S* t1 = t + TS;
      const S* w1 = wm + TS;
      T V2 = Vd, W2 = Wd;
      T V1 = t1[d::igrf_k1] * za * Vd, W1 = t1[d::igrf_k1] * za * Wd;
      bxV += w1[d::igrf_xV] * V1;
      bxW += w1[d::igrf_xW] * W1;
      byV += w1[d::igrf_yV] * V1;
      byW += w1[d::igrf_yW] * W1;
      bzV += w1[d::igrf_zV] * V1;
      bzW += w1[d::igrf_zW] * W1;
      for (int j = 2; j <= top - m; ++j) {
        const S* tn = t + TS * j;
        const S* wn = wm + TS * j;
        const T f1 = tn[d::igrf_k1] * za, f2 = tn[d::igrf_k2] * aa;
        const T V = f1 * V1 - f2 * V2;
        const T W = f1 * W1 - f2 * W2;
        bxV += wn[d::igrf_xV] * V;
        bxW += wn[d::igrf_xW] * W;
        byV += wn[d::igrf_yV] * V;
        byW += wn[d::igrf_yW] * W;
        bzV += wn[d::igrf_zV] * V;
        bzW += wn[d::igrf_zW] * W;
        V2 = V1;
        V1 = V;
        W2 = W1;
        W1 = W;
      }
    }
    return Vector3<T>(bxV + bxW, byV + byW, bzV + bzW);
  }

  coeffs g_, h_;            // Schmidt semi-normalised coefficients at the year [T]
  coeffs g_rate_, h_rate_;  // their rates under the time rule [T/yr]
  terms terms_;             // recursion factors and folded weights, see igrf_factors
  terms rate_terms_;        // folded rate weights [T/yr] (k1, k2 unused: taken from terms_)
  grad_terms grad_;         // recursion factors, B and G weights on the gradient layout
  bool has_gradient_ = false;
  S a_;
  double year_;
  int max_degree_;
  igrf_status status_;
  const char* set_name_ = "";

  template <class T, int C>
  friend class igrf_series;
};

/// A model and how its build went: the model holds its own status (status(), ok()). On failure
/// the model returns NaN.
template <class S>
struct igrf_model_result {
  igrf_model<S> model;

  bool ok() const noexcept { return model.ok(); }
  const igrf_status& status() const noexcept { return model.status(); }
};

/// The one validating factory: the model of `set` (default igrf14) at decimal_year [year],
/// truncated at max_degree. Fails (status().problem) for a non-finite year, a year outside
/// allowed_years(set) or a degree outside allowed_degrees(set); warns
/// (status().extrapolation_warning) for years after set.warn_after_year.
template <class S>
igrf_model_result<S> make_igrf_model(double decimal_year, int max_degree,
                                     const igrf_coefficient_set& set = igrf14) noexcept {
  static_assert(std::is_floating_point_v<S>, "dipole: make_igrf_model needs a floating-point S");
  igrf_model_result<S> out;
  out.model.rebuild(decimal_year, max_degree, set);
  return out;
}

/// The same at the set's full degree (set.max_degree).
template <class S>
igrf_model_result<S> make_igrf_model(double decimal_year,
                                     const igrf_coefficient_set& set = igrf14) noexcept {
  return make_igrf_model<S>(decimal_year, set.max_degree, set);
}

}  // namespace dipole
