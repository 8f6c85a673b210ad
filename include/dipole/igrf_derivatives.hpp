#pragma once
// The derivatives of the spherical-harmonic field of dipole/igrf_model.hpp: the secular
// variation dB/dt at a fixed point (the time rule's rate) and the gradient G = dB/dr, in a
// model that also holds the field. Opt-in: a field-only igrf_model neither stores nor folds them.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "dipole/detail/igrf_factors.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf_coefficients.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/ned.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The secular variation (the time derivative of the field at a fixed point, from the model's
/// time rule) at a point given in geocentric coordinates, in tesla per (decimal) year.
template <class S>
struct geocentric_ned_sv {
  Vector3<S> dB_NEDgc_dt_T_per_yr;  ///< geocentric north, east, down [T/yr]
  Vector3<S> dB_E_dt_T_per_yr;      ///< Earth-fixed Cartesian components [T/yr]
};

/// The secular variation at a point given in WGS84 geodetic coordinates [T/yr]: the NED frame is
/// the geodetic one, as in geodetic_ned_field.
template <class S>
struct geodetic_ned_sv {
  Vector3<S> dB_NEDgd_dt_T_per_yr;  ///< geodetic north, east, down [T/yr]
  Vector3<S> dB_E_dt_T_per_yr;      ///< Earth-fixed Cartesian components [T/yr]
};

/// The field and its gradient at one point, in Earth-fixed components (igrf_derivative_model::
/// field_and_gradient_E).
template <class S>
struct field_and_gradient {
  Vector3<S> B_E;  ///< the field [T]
  Matrix3<S> G_E;  ///< G_ik = dB_i/dx_k [T/m]: symmetric and trace-free (B = -grad V, div B = 0)
};

namespace detail {

/// The gradient layout of a field layout of storage degree D (dipole/detail/igrf_factors.hpp):
/// the terms of the field layout one degree up (n'' <= D + 2, i.e. the field layout of storage
/// degree D + 1), each igrf_grad_term_size numbers (k1, k2, then the 8 V and the 8 W weights).
/// The compiled-in one (D = 13) is igrf_grad_term.
constexpr int sh_grad_term(int n, int m, int storage_degree) noexcept {
  return sh_term(n, m, storage_degree + 1);
}
/// Numbers in the gradient layout of storage degree D.
constexpr int sh_grad_size(int storage_degree) noexcept {
  return igrf_grad_term_size * sh_num_terms(storage_degree + 1);
}

/// Sets u (the gradient layout of storage degree D, sh_grad_size(D) numbers, every one written)
/// from the folded field weights w (the field layout of storage degree D) of a model of degree
/// max_degree and reference radius a: the recursion factors (igrf_factors' expressions, so the
/// compiled-in grad_prototype's values), the B weights copied, and each field weight w_ij pushed
/// through the derivative rules (igrf_derivative_model's class comment) onto the terms of the
/// next degree. The same operations at any D: the compiled-in models and a run-time one
/// (dipole/sh_model.hpp) round alike.
template <class S, class W>
void sh_fold_gradient(const W* w, W* u, const W& a, int max_degree, int storage_degree) noexcept {
  namespace d = detail;
  constexpr int T = d::igrf_term_size, GT = d::igrf_grad_term_size;
  const int D = storage_degree;
  const auto size = static_cast<std::size_t>(sh_grad_size(D));
  for (std::size_t k = 0; k < size; ++k) u[k] = W(0);
  for (int m = 0; m <= D + 2; ++m) {  // igrf_factors::make_grad_prototype
    for (int n = m + 1; n <= D + 2; ++n) {
      W* un = u + GT * sh_grad_term(n, m, D);
      const long double dn = static_cast<long double>(n - m);
      un[d::igrf_k1] = static_cast<W>(scalar_cast<S>(static_cast<long double>(2 * n - 1) / dn));
      un[d::igrf_k2] = static_cast<W>(scalar_cast<S>(static_cast<long double>(n + m - 1) / dn));
    }
  }
  const W c = W(1) / (W(2) * a);   // 1 / (2a)
  const int top = max_degree + 1;  // highest n' with a field weight
  for (int m = 0; m <= top; ++m) {
    for (int n = (m > 0 ? m : 1); n <= top; ++n) {
      const W* wj = w + T * d::sh_term(n, m, D);
      W* uj = u + GT * sh_grad_term(n, m, D);
      for (int i = 0; i < 3; ++i) {  // the B weights
        uj[d::igrf_grad_V + i] = wj[d::igrf_xV + 2 * i];
        uj[d::igrf_grad_W + i] = m > 0 ? wj[d::igrf_xW + 2 * i] : W(0);
      }
      const W f = static_cast<W>((n - m + 2) * (n - m + 1));
      const W dz = static_cast<W>(n - m + 1);
      W* up = u + GT * sh_grad_term(n + 1, m + 1, D);
      W* um = u + GT * sh_grad_term(n + 1, m > 0 ? m - 1 : 0, D);
      W* uz = u + GT * sh_grad_term(n + 1, m, D);
      for (int i = 0; i < 3; ++i) {
        const W wV = wj[d::igrf_xV + 2 * i];
        const W wW = m > 0 ? wj[d::igrf_xW + 2 * i] : W(0);  // W_n0 = 0
        // The V weight slots of G_ix, G_iy, G_iz (those stored: see igrf_grad_slot); their W
        // weights are dW slots further.
        constexpr int dW = d::igrf_grad_W - d::igrf_grad_V;
        const int sx = d::igrf_grad_slot(i, 0), sy = d::igrf_grad_slot(i, 1),
                  sz = d::igrf_grad_slot(i, 2);
        const int gx = d::igrf_grad_V + sx, gy = d::igrf_grad_V + sy, gz = d::igrf_grad_V + sz;
        if (sx >= 0) {
          if (m > 0) {
            up[gx] += -c * wV;
            up[gx + dW] += -c * wW;
            um[gx] += f * c * wV;
            um[gx + dW] += f * c * wW;
          } else {
            up[gx] += -W(2) * c * wV;
          }
        }
        if (sy >= 0) {
          if (m > 0) {
            up[gy + dW] += -c * wV;
            um[gy + dW] += -f * c * wV;
            up[gy] += c * wW;
            um[gy] += f * c * wW;
          } else {
            up[gy + dW] += -W(2) * c * wV;
          }
        }
        if (sz >= 0) {
          uz[gz] += -W(2) * c * dz * wV;
          uz[gz + dW] += -W(2) * c * dz * wW;
        }
      }
    }
  }
  // Column 0 has no W (W_n0 = 0): dW_n1/dx and dV_n1/dy put f W_{n+1,0} there; clear it.
  for (int n = 0; n <= D + 2; ++n)
    for (int k = 0; k < d::igrf_grad_outputs; ++k)
      u[GT * sh_grad_term(n, 0, D) + d::igrf_grad_W + k] = W(0);
}

/// B [T] and G [T/m] in E components at (x, y, z) [m] from the gradient layout `grad` of storage
/// degree D (sh_fold_gradient): the recursion of igrf_model::synthesise_sets_E to degree
/// max_degree + 2, 8 weighted sums (B, then G's independent entries). Never divides by
/// sin(colatitude): the poles are ordinary points.
template <class S>
field_and_gradient<S> sh_synthesise_gradient_E(const S* grad, const S& a, int max_degree,
                                               int storage_degree, const S& x, const S& y,
                                               const S& z) noexcept {
  using std::sqrt;
  namespace d = detail;
  constexpr int GT = d::igrf_grad_term_size, K = d::igrf_grad_outputs;
  using acc_t = Eigen::Matrix<S, K, 1>;
  using weights = Eigen::Map<const acc_t>;  // 8 contiguous weights, unaligned
  const int top = max_degree + 2;           // G of degree n uses V/W of degree n + 2
  const S inv_r2 = S(1) / (x * x + y * y + z * z);
  const S a_r2 = a * inv_r2;
  const S xa = x * a_r2, ya = y * a_r2, za = z * a_r2, aa = a * a_r2;
  // Two accumulators (V and W terms), so the sums do not wait on each other.
  acc_t accV = acc_t::Zero(), accW = acc_t::Zero();
  {  // Column 0 (W_n0 = 0); degrees 0 and 1 carry no weight.
    const S* t = grad;
    S V2 = sqrt(aa);
    S V1 = t[GT + d::igrf_k1] * za * V2;
    for (int n = 2; n <= top; ++n) {
      const S* tn = t + GT * n;
      const S V = tn[d::igrf_k1] * za * V1 - tn[d::igrf_k2] * aa * V2;
      accV.noalias() += weights(tn + d::igrf_grad_V) * V;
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
    const S* t = grad + GT * sh_grad_term(m, m, storage_degree);
    accV.noalias() += weights(t + d::igrf_grad_V) * Vd;
    accW.noalias() += weights(t + d::igrf_grad_W) * Wd;
    if (m == top) break;
    const S* t1 = t + GT;
    S V2 = Vd, W2 = Wd;
    S V1 = t1[d::igrf_k1] * za * Vd, W1 = t1[d::igrf_k1] * za * Wd;
    accV.noalias() += weights(t1 + d::igrf_grad_V) * V1;
    accW.noalias() += weights(t1 + d::igrf_grad_W) * W1;
    for (int j = 2; j <= top - m; ++j) {
      const S* tn = t + GT * j;
      const S f1 = tn[d::igrf_k1] * za, f2 = tn[d::igrf_k2] * aa;
      const S V = f1 * V1 - f2 * V2;
      const S W = f1 * W1 - f2 * W2;
      accV.noalias() += weights(tn + d::igrf_grad_V) * V;
      accW.noalias() += weights(tn + d::igrf_grad_W) * W;
      V2 = V1;
      V1 = V;
      W2 = W1;
      W1 = W;
    }
  }
  const acc_t acc = accV + accW;
  field_and_gradient<S> out;
  out.B_E = Vector3<S>(acc[0], acc[1], acc[2]);
  // Outside the sources B = -grad V and div B = 0: G is symmetric and trace-free, so its
  // five independent entries are summed and the other four follow.
  out.G_E << acc[3], acc[4], acc[5],  //
      acc[4], acc[6], acc[7],         //
      acc[5], acc[7], -(acc[3] + acc[6]);
  return out;
}

}  // namespace detail

/// Which derivatives an igrf_derivative_model folds (each costs about one more fold of the field;
/// what is not asked for returns NaN).
struct igrf_derivatives {
  bool secular_variation = true;  ///< dB/dt at a fixed point
  bool gradient = true;           ///< G = dB/dr
};

/// A field model (igrf_model, model()) with the secular variation and the gradient of its field,
/// as asked for at build time (igrf_derivatives). Built by make_igrf_derivative_model() or
/// rebuild() (make_igrf_model's rules), or by igrf_series::model_at. 47 KB for double (the field
/// model alone is 9.4 KB): build it once and reuse it when the year changes.
///
/// Secular variation (secular_variation_E_T_per_yr() and the NED variants; docs/igrf-notes.md,
/// "Secular variation and gradient"): the field is linear in the coefficients, so dB/dt at a
/// fixed point is the same synthesis with the rates dg/dt, dh/dt of the time rule
/// (igrf_time_point::rate_T_per_yr) folded in place of g, h. The rate is that of the segment
/// the model's year lies on and is right-continuous: at an epoch instant T_k (e.g. 2020.0) it is
/// the slope of T_k..T_k + step (2020-2025), at and after the last epoch the set's SV column
/// (tests/test_igrf_sv.cpp checks both against GeographicLib). Per decimal year, not per second:
/// a decimal year's length depends on the calendar year (trajectory_models.hpp converts).
///
/// Gradient (field_and_gradient_E(); gradient_NED() of dipole/ned.hpp for a local basis):
/// G = dB/dr is the same kind of synthesis one degree up. Montenbruck & Gill (Satellite Orbits,
/// 2000, eq. 3.33, after Cunningham, Celestial Mechanics 2, 207, 1970) give the acceleration of
/// a potential sum C_nm V_nm + S_nm W_nm as sums of V/W one degree up; read for a unit
/// coefficient (C_nm = 1 or S_nm = 1, the others 0) they are the derivatives of V_nm and W_nm
/// themselves. With f = (n - m + 2)(n - m + 1) and the code's V_nm (V_00 = a/r), for m >= 1:
///   dV_nm/dx = [-V_{n+1,m+1} + f V_{n+1,m-1}] / (2a),
///   dW_nm/dx = [-W_{n+1,m+1} + f W_{n+1,m-1}] / (2a),
///   dV_nm/dy = [-W_{n+1,m+1} - f W_{n+1,m-1}] / (2a),
///   dW_nm/dy = [ V_{n+1,m+1} + f V_{n+1,m-1}] / (2a);
/// for m = 0: dV_n0/dx = -V_{n+1,1}/a,  dV_n0/dy = -W_{n+1,1}/a  (W_n0 = 0), and for all m:
///   dV_nm/dz = -(n - m + 1) V_{n+1,m}/a,  dW_nm/dz = -(n - m + 1) W_{n+1,m}/a.
/// B_i = sum_j (w_ij^V V_j + w_ij^W W_j) over the folded terms j (degree <= N + 1), so
/// G_ik = sum_j (w_ij^V dV_j/dx_k + w_ij^W dW_j/dx_k) is a weighted sum of V/W of degree <= N + 2:
/// the build maps the field's folded weights through these rules once (fold_gradient), and one
/// recursion to N + 2 then gives B and G, never dividing by sin(colatitude). Only G's five
/// independent entries are summed (G_xx, G_xy, G_xz, G_yy, G_yz); G_yx, G_zx, G_zy are their
/// mirrors and G_zz = -G_xx - G_yy, since outside the sources B = -grad V is curl- and
/// divergence-free. That the field synthesised is so (the premise) is tested on its AutoDiff
/// Jacobian, and all nine entries against it and against central differences
/// (tests/test_igrf_gradient.cpp, test_igrf_autodiff.cpp). A float model maps the double weights and rounds each once
/// (from igrf_series: the float weights, so rounded twice).
template <class S>
class igrf_derivative_model {
  static_assert(std::is_floating_point_v<S>,
                "dipole: igrf_derivative_model needs a floating-point scalar");

 public:
  using scalar = S;

  /// A model not built yet: its field and derivatives are NaN.
  igrf_derivative_model() noexcept = default;

  /// Rebuilds the field (igrf_model::rebuild's rules) and the derivatives asked for.
  igrf_status rebuild(double decimal_year, int max_degree, const igrf_coefficient_set& set = igrf14,
                      igrf_derivatives what = {}) noexcept {
    has_sv_ = has_gradient_ = false;
    using W = typename detail::igrf_factors<S>::wide;
    constexpr bool narrow = !std::is_same_v<S, W>;
    // A float model's gradient comes from the field weights before their rounding to float.
    [[maybe_unused]] std::array<W, narrow ? detail::igrf_term_size * detail::igrf_num_vw : 1>
        wide_weights{};
    const igrf_status st = field_.rebuild_keeping(
        decimal_year, max_degree, set, narrow && what.gradient ? wide_weights.data() : nullptr);
    if (!st.ok()) return st;
    if (what.secular_variation) {
      const igrf_time_point when(set, static_cast<long double>(decimal_year));
      field_.fold(
          set, false, [&](int row) { return when.rate_T_per_yr<W>(set, row); }, g_rate_, h_rate_,
          rate_terms_);
      has_sv_ = true;
    }
    if (what.gradient) {
      if constexpr (narrow) {
        std::array<W, grad_size> wide_grad;  // every entry is set by fold_gradient
        fold_gradient<W>(wide_weights.data(), wide_grad.data());
        for (std::size_t k = 0; k < grad_size; ++k) grad_[k] = static_cast<S>(wide_grad[k]);
      } else {
        fold_gradient<S>(field_.terms_.data(), grad_.data());
      }
      has_gradient_ = true;
    }
    return st;
  }
  /// The same at the set's full degree.
  igrf_status rebuild(double decimal_year, const igrf_coefficient_set& set = igrf14,
                      igrf_derivatives what = {}) noexcept {
    return rebuild(decimal_year, set.max_degree, set, what);
  }

  /// The field model (field_E, field, field_geodetic, the coefficients, status).
  const igrf_model<S>& model() const noexcept { return field_; }
  /// The field [T] in Earth-fixed components at r_E [m] (model().field_E).
  Vector3<S> field_E(const Vector3<S>& r_E) const noexcept { return field_.field_E(r_E); }
  /// How the build went (that of the field model).
  const igrf_status& status() const noexcept { return field_.status(); }
  /// True if the model was built.
  bool ok() const noexcept { return field_.ok(); }
  /// Whether the secular variation was folded (asked for and built).
  bool has_secular_variation() const noexcept { return has_sv_; }
  /// Whether the gradient was folded (asked for and built).
  bool has_gradient() const noexcept { return has_gradient_; }

  /// The secular variation dB/dt [T/yr] in Earth-fixed components at the Earth-fixed position
  /// r_E [m]: the time derivative of field_E(r_E) under the set's time rule (see the class
  /// comment for the side an epoch instant takes). Same cost and rounding as field_E(). NaN
  /// without has_secular_variation().
  Vector3<S> secular_variation_E_T_per_yr(const Vector3<S>& r_E) const noexcept {
    if (!has_sv_) return Vector3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
    return field_.synthesise_E(rate_terms_.data(), r_E[0], r_E[1], r_E[2]);
  }
  /// The same on another, non-arithmetic scalar T (see igrf_model::field_E).
  template <class T, class = std::enable_if_t<!std::is_arithmetic_v<T>>>
  Vector3<T> secular_variation_E_T_per_yr(const Vector3<T>& r_E) const noexcept {
    if (!has_sv_) return Vector3<T>::Constant(T(std::numeric_limits<S>::quiet_NaN()));
    return field_.template synthesise_E<T>(rate_terms_.data(), r_E[0], r_E[1], r_E[2]);
  }

  /// The secular variation [T/yr] at the point of igrf_model::field(), in geocentric NED and
  /// Earth-fixed components (the NED frame is fixed at the point, so it turns the rate as it
  /// turns B).
  geocentric_ned_sv<S> secular_variation_T_per_yr(const S& radius_m, const S& colat_rad,
                                                  const S& lon_rad) const noexcept {
    using std::cos;
    using std::sin;
    const S st = sin(colat_rad), ct = cos(colat_rad), sl = sin(lon_rad), cl = cos(lon_rad);
    geocentric_ned_sv<S> f;
    f.dB_E_dt_T_per_yr = secular_variation_E_T_per_yr(
        Vector3<S>(radius_m * st * cl, radius_m * st * sl, radius_m * ct));
    f.dB_NEDgc_dt_T_per_yr = dcm_NED_E_from_trig<S>(st, ct, sl, cl) * f.dB_E_dt_T_per_yr;
    return f;
  }

  /// The secular variation [T/yr] at the point of igrf_model::field_geodetic(), in geodetic NED
  /// and Earth-fixed components.
  geodetic_ned_sv<S> secular_variation_geodetic_T_per_yr(
      const geodetic_position<S>& p) const noexcept {
    using std::cos;
    using std::sin;
    const S sphi = sin(p.lat_rad), cphi = cos(p.lat_rad), sl = sin(p.lon_rad), cl = cos(p.lon_rad);
    const geocentric_point<S> g = geocentric_from_geodetic_trig<S>(sphi, cphi, sl, cl, p.height_m);
    geodetic_ned_sv<S> f;
    f.dB_E_dt_T_per_yr = secular_variation_E_T_per_yr(g.r_E);
    f.dB_NEDgd_dt_T_per_yr = dcm_NED_E_from_trig<S>(cphi, sphi, sl, cl) * f.dB_E_dt_T_per_yr;
    return f;
  }

  /// The rate dg_n^m/dt [T/yr] of the time rule at the model's year (0 outside the truncated
  /// model, NaN without has_secular_variation()).
  S g_rate_T_per_yr(int n, int m) const noexcept { return rate(g_rate_, n, m); }
  /// The rate dh_n^m/dt [T/yr] (0 for m = 0).
  S h_rate_T_per_yr(int n, int m) const noexcept { return rate(h_rate_, n, m); }

  /// The field [T] and its gradient G = dB/dr [T/m] in Earth-fixed components at r_E [m], from
  /// one recursion to degree N + 2 (see the class comment). NaN without has_gradient() (never
  /// the weights of a previous build).
  field_and_gradient<S> field_and_gradient_E(const Vector3<S>& r_E) const noexcept {
    if (!has_gradient_) {
      const S nan = std::numeric_limits<S>::quiet_NaN();
      return {Vector3<S>::Constant(nan), Matrix3<S>::Constant(nan)};
    }
    return synthesise_gradient_E(r_E[0], r_E[1], r_E[2]);
  }

 private:
  using coeffs = std::array<S, detail::igrf_num_coeffs>;
  using terms = std::array<S, detail::igrf_term_size * detail::igrf_num_vw>;
  static constexpr std::size_t grad_size = static_cast<std::size_t>(detail::igrf_grad_term_size) *
                                           static_cast<std::size_t>(detail::igrf_grad_num_terms);
  using grad_terms = std::array<S, grad_size>;

  S rate(const coeffs& c, int n, int m) const noexcept {
    if (!has_sv_) return std::numeric_limits<S>::quiet_NaN();
    if (n < 1 || n > field_.max_degree_ || m < 0 || m > n) return S(0);
    return c[static_cast<std::size_t>(detail::tri(n, m))];
  }

  /// Sets u (gradient layout) from the folded field weights w (field layout): see
  /// detail::sh_fold_gradient, on the compiled-in layouts.
  template <class W>
  void fold_gradient(const W* w, W* u) const noexcept {
    detail::sh_fold_gradient<S, W>(w, u, static_cast<W>(field_.a_), field_.max_degree_,
                                   detail::igrf_storage_degree);
  }

  /// B [T] and G [T/m] in E components at (x, y, z) [m] (detail::sh_synthesise_gradient_E on
  /// the compiled-in gradient layout).
  field_and_gradient<S> synthesise_gradient_E(const S& x, const S& y, const S& z) const noexcept {
    return detail::sh_synthesise_gradient_E<S>(grad_.data(), field_.a_, field_.max_degree_,
                                               detail::igrf_storage_degree, x, y, z);
  }

  igrf_model<S> field_;     // the field; its terms_ also give the rates' recursion factors
  coeffs g_rate_, h_rate_;  // the coefficients' rates under the time rule [T/yr]
  terms rate_terms_;        // folded rate weights [T/yr] (k1, k2 unused: taken from field_)
  grad_terms grad_;         // recursion factors, B and G weights on the gradient layout
  bool has_sv_ = false, has_gradient_ = false;

  template <class T, int C>
  friend class igrf_series;
};

/// The field and the derivatives asked for of `set` at decimal_year, truncated at max_degree
/// (make_igrf_model's rules; check ok()).
template <class S>
igrf_derivative_model<S> make_igrf_derivative_model(double decimal_year, int max_degree,
                                                    const igrf_coefficient_set& set = igrf14,
                                                    igrf_derivatives what = {}) noexcept {
  igrf_derivative_model<S> out;
  out.rebuild(decimal_year, max_degree, set, what);
  return out;
}

/// The same at the set's full degree.
template <class S>
igrf_derivative_model<S> make_igrf_derivative_model(double decimal_year,
                                                    const igrf_coefficient_set& set = igrf14,
                                                    igrf_derivatives what = {}) noexcept {
  return make_igrf_derivative_model<S>(decimal_year, set.max_degree, set, what);
}

}  // namespace dipole
