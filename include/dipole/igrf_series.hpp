#pragma once
// Every epoch of a coefficient set folded once: a model for any decimal year at the cost of one
// interpolation, for inputs whose year changes from one point to the next.

#include <array>
#include <cstddef>

#include "dipole/detail/igrf_factors.hpp"
#include "dipole/igrf_coefficients.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// Every epoch of a coefficient set folded once, so that a model for any decimal year costs one
/// linear interpolation of the folded weights (about 1000 multiply-adds, which vectorise)
/// instead of the fold of every coefficient that rebuild() does: the tool for inputs whose
/// year changes from one point to the next (dipole-field, GeographicLib's per-call time rule).
///
/// The fold is linear in the coefficients and the coefficients are linear in time between
/// epochs, so interpolating the folded weights gives the same model as folding the
/// interpolated coefficients, to rounding (tests/test_igrf_series.cpp); the same holds for the
/// rate weights (the secular variation), the slope of the two folded epochs or the folded SV.
/// Fixed-size storage: Columns (epochs + 1 for the SV) x ~1170 numbers, 250 KB for double;
/// build it once, and not on a small stack. Columns must be at least set.num_epochs + 1.
template <class S, int Columns>
class igrf_series {
  static_assert(std::is_floating_point_v<S>, "dipole: igrf_series needs a floating-point S");

 public:
  /// Folds every epoch and the SV of `set` at its full degree.
  explicit igrf_series(const igrf_coefficient_set& set = igrf14) noexcept
      : igrf_series(set.max_degree, set) {}

  /// Folds every epoch and the SV of `set`, truncated at max_degree. Check status(): it fails
  /// for a degree outside allowed_degrees(set) (degree_out_of_range), a set whose degree the
  /// synthesis cannot store (set_degree_unsupported) or with more than Columns - 1 epochs
  /// (too_many_epochs).
  explicit igrf_series(int max_degree, const igrf_coefficient_set& set = igrf14) noexcept
      : set_(&set), max_degree_(max_degree) {
    status_ = check_igrf_request(static_cast<long double>(set.first_epoch_year), max_degree, set);
    if (status_.ok() && set.max_degree > detail::igrf_storage_degree)
      status_.problem = igrf_problem::set_degree_unsupported;
    if (status_.ok() && set.num_epochs + 1 > Columns)
      status_.problem = igrf_problem::too_many_epochs;
    status_.extrapolation_warning = false;
    if (!status_.ok()) return;
    using W = typename detail::igrf_factors<S>::wide;
    igrf_model<S> scratch;
    scratch.max_degree_ = max_degree;
    for (int c = 0; c <= set.num_epochs; ++c) {
      // Column num_epochs is the SV: a pure rate, with no recursion factors.
      column& col = columns_[static_cast<std::size_t>(c)];
      scratch.fold(
          set, c < set.num_epochs, [&](int row) { return igrf_table_T<W>(set, row, c); }, col.g,
          col.h, col.terms);
    }
  }

  /// Sets `out` to the model at decimal_year (the rules of make_igrf_model) and returns how it
  /// went; on failure `out` returns NaN. with_gradient also maps the interpolated weights to
  /// the gradient's (about twice the interpolation's work; in S, so a float model's gradient
  /// weights are rounded twice); without it, out.field_and_gradient_E() keeps stale weights and
  /// out.has_gradient() is false.
  igrf_status model_at(double decimal_year, igrf_model<S>& out,
                       bool with_gradient = false) const noexcept {
    igrf_status st = status_;
    if (st.ok())
      st = check_igrf_request(static_cast<long double>(decimal_year), max_degree_, *set_);
    if (!st.ok()) {
      out.clear(st.problem);
      out.status_ = st;
      return st;
    }
    const igrf_time_point when(*set_, static_cast<long double>(decimal_year));
    const S w = static_cast<S>(when.weight);
    const column& a = columns_[static_cast<std::size_t>(when.column)];
    if (when.use_sv) {  // g(t) = g_last + SV (t - T_last), folded
      const column& sv = columns_[static_cast<std::size_t>(set_->num_epochs)];
      lerp_rate(a.terms, sv.terms, w, out.terms_);
      lerp_rate(a.g, sv.g, w, out.g_);
      lerp_rate(a.h, sv.h, w, out.h_);
      out.rate_terms_ = sv.terms;  // dg/dt = SV
      out.g_rate_ = sv.g;
      out.h_rate_ = sv.h;
    } else {  // g(t) = g_k + w (g_{k+1} - g_k), folded
      const int next = when.column + 1;
      const column& b = columns_[static_cast<std::size_t>(next)];
      lerp(a.terms, b.terms, w, out.terms_);
      lerp(a.g, b.g, w, out.g_);
      lerp(a.h, b.h, w, out.h_);
      // dg/dt = (g_{k+1} - g_k)/step (the k1, k2 slots become 0: the rate weights do not use
      // them, see igrf_model::fold)
      const S inv_step = S(1) / static_cast<S>(set_->epoch_step_years);
      slope(a.terms, b.terms, inv_step, out.rate_terms_);
      slope(a.g, b.g, inv_step, out.g_rate_);
      slope(a.h, b.h, inv_step, out.h_rate_);
    }
    out.status_ = st;
    out.max_degree_ = max_degree_;
    out.year_ = decimal_year;
    out.a_ = scalar_cast<S>(set_->reference_radius_m);
    out.set_name_ = set_->name;
    if (with_gradient) {
      out.fold_gradient_from_terms();
    } else {
      out.has_gradient_ = false;
    }
    return st;
  }

  /// How the fold went.
  const igrf_status& status() const noexcept { return status_; }
  /// The degree every model of this series is truncated at.
  int max_degree() const noexcept { return max_degree_; }

 private:
  struct column {
    std::array<S, detail::igrf_num_coeffs> g, h;
    std::array<S, detail::igrf_term_size * detail::igrf_num_vw> terms;
  };

  template <std::size_t N>
  static void lerp(const std::array<S, N>& a, const std::array<S, N>& b, const S& w,
                   std::array<S, N>& out) noexcept {
    for (std::size_t k = 0; k < N; ++k) out[k] = a[k] + w * (b[k] - a[k]);
  }
  template <std::size_t N>
  static void slope(const std::array<S, N>& a, const std::array<S, N>& b, const S& inv_step,
                    std::array<S, N>& out) noexcept {
    for (std::size_t k = 0; k < N; ++k) out[k] = (b[k] - a[k]) * inv_step;
  }
  template <std::size_t N>
  static void lerp_rate(const std::array<S, N>& a, const std::array<S, N>& rate, const S& dt,
                        std::array<S, N>& out) noexcept {
    for (std::size_t k = 0; k < N; ++k) out[k] = a[k] + rate[k] * dt;
  }

  const igrf_coefficient_set* set_;
  int max_degree_;
  igrf_status status_;
  std::array<column, static_cast<std::size_t>(Columns)> columns_{};
};

}  // namespace dipole
