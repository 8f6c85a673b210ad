#pragma once
// Every epoch of a coefficient set folded once: a model for any decimal year at the cost of one
// interpolation, for inputs whose year changes from one point to the next.

#include <array>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "dipole/detail/igrf_factors.hpp"
#include "dipole/igrf_coefficients.hpp"
#include "dipole/igrf_derivatives.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The field and its secular variation at one point (igrf_series::field_and_sv_E).
template <class S>
struct igrf_field_and_sv {
  Vector3<S> B_E;               ///< the field [T], Earth-fixed components
  Vector3<S> dB_E_dt_T_per_yr;  ///< its secular variation at the fixed point [T/yr]
};

/// Where a decimal year falls in an igrf_series: the two weight columns whose syntheses S_0, S_1
/// at a point give the field at that year, and how (igrf_series::weights_at). On a segment
/// between epochs, S_1 is the next epoch's column: B = S_0 + w (S_1 - S_0), dB/dt = (S_1 - S_0) /
/// step. Where S_1 is a rate (the SV column beyond the last epoch, or a narrow S's folded
/// slope): B = S_0 + along S_1, dB/dt = S_1.
template <class S>
struct igrf_year_weights {
  const S* factors = nullptr;  ///< the recursion factors (S_0's: the rate columns have none)
  const S* first = nullptr;    ///< S_0's weights
  const S* second = nullptr;   ///< S_1's weights
  S along = S(0);              ///< w (the segment's fraction), or t - T_k [yr] for a rate
  S step_years = S(0);         ///< the epoch step [yr]
  S radius_m = S(0);           ///< the reference radius a [m]
  int max_degree = 0;
  bool second_is_rate = false;  ///< S_1 is a rate [T/yr], not the next epoch
  igrf_status status{};         ///< status_at(year); the rest is meaningful only if it is ok()

  /// B from the two sums (per component, or a whole vector: the same operations).
  template <class T>
  T field(const T& s0, const T& s1) const noexcept {
    // The batch's sums are written through igrf_sets_E_batch_at's run-time dispatch, which
    // clang-tidy's analyzer cannot follow: it calls them garbage (tests/test_igrf_batch.cpp
    // checks every sum against the one-point synthesis).
    // NOLINTNEXTLINE(clang-analyzer-core.UndefinedBinaryOperatorResult)
    if (second_is_rate) return s0 + along * s1;
    return s0 + along * (s1 - s0);  // NOLINT(clang-analyzer-core.UndefinedBinaryOperatorResult)
  }
  /// dB/dt [T/yr] from the two sums.
  template <class T>
  T secular_variation(const T& s0, const T& s1) const noexcept {
    if (second_is_rate) return s1;
    return (s1 - s0) / step_years;
  }
};

/// Every epoch of a coefficient set folded once, so that a model for any decimal year costs one
/// linear interpolation of the folded weights (model_at: about 1200 multiply-adds, which
/// vectorise, into a 9 KB model) instead of the fold of every coefficient that rebuild() does:
/// the tool for inputs whose year changes from one point to the next (dipole-field,
/// GeographicLib's per-call time rule). For one point per year, field_E (and field_and_sv_E)
/// makes no model: one recursion at the point weighs the segment's two folded columns, about
/// 1.6 syntheses' time in double, 0.6 of model_at then field_E (bench/bench_igrf.cpp,
/// series_field_E); in float, whose (V, W) pairs do not vectorise, 1.5 syntheses, about as
/// fast as model_at then field_E.
///
/// The fold is linear in the coefficients and the coefficients are linear in time between epochs,
/// so interpolating the folded weights gives the same model as folding the interpolated
/// coefficients, to rounding (tests/test_igrf_series.cpp); the same holds for the rate weights (the
/// secular variation), the slope of the two folded epochs or the folded SV. A float series folds
/// the segment slopes in double too (the slope of two float-rounded epochs would lose ~eps_float
/// |g| / |g_{k+1} - g_k| ~ 1e-4 of the SV to cancellation). Fixed-size storage: Columns (epochs + 1
/// for the SV) x ~1170 numbers, 250 KB for double (float: the same with the slopes); build it once,
/// and not on a small stack. Columns must be at least set.num_epochs + 1.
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
      : set_(&set), max_degree_(max_degree), radius_(scalar_cast<S>(set.reference_radius_m)) {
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
    if constexpr (folds_slopes) {
      // A narrow S: the slope of two S-rounded epochs would lose ~eps_S |g| / |g_{k+1} - g_k|
      // of the rate to cancellation (1e-4 of the SV in float); fold the slopes in W instead.
      const W step = static_cast<W>(set.epoch_step_years);
      for (int c = 0; c + 1 < set.num_epochs; ++c) {
        column& col = slopes_[static_cast<std::size_t>(c)];
        scratch.fold(
            set, false,
            [&](int row) {
              return (igrf_table_T<W>(set, row, c + 1) - igrf_table_T<W>(set, row, c)) / step;
            },
            col.g, col.h, col.terms);
      }
    }
  }

  /// Sets `out` to the model at decimal_year (the rules of make_igrf_model) and returns how it
  /// went; on failure `out` returns NaN.
  igrf_status model_at(double decimal_year, igrf_model<S>& out) const noexcept {
    const igrf_status st = status_at(decimal_year);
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
    } else {  // g(t) = g_k + w (g_{k+1} - g_k), folded
      const column& b = columns_[static_cast<std::size_t>(when.column) + 1];
      lerp(a.terms, b.terms, w, out.terms_);
      lerp(a.g, b.g, w, out.g_);
      lerp(a.h, b.h, w, out.h_);
    }
    out.status_ = st;
    out.max_degree_ = max_degree_;
    out.year_ = decimal_year;
    out.a_ = radius_;
    out.set_name_ = set_->name;
    return st;
  }

  /// The field [T] in Earth-fixed components at the Earth-fixed position r_E [m] at decimal_year:
  /// model_at(decimal_year, m) then m.field_E(r_E), to rounding, without making the model. The
  /// synthesis is linear in the weights and the weights are linear in time on a segment, so one
  /// recursion at r_E weighs both of the segment's columns, a and b (or a and the rate column):
  ///   B(t) = S(a) + w (S(b) - S(a)),   or S(a) + (t - T_k) S(rate)
  /// (see the class comment for its cost against model_at's interpolation then one synthesis).
  /// The same checks as model_at (status_at); NaN if they fail. At an epoch instant (w = 0) it is
  /// m.field_E(r_E) bit for bit; elsewhere S(a) and S(b) each round like a synthesis.
  Vector3<S> field_E(double decimal_year, const Vector3<S>& r_E) const noexcept {
    return field_and_sv_E(decimal_year, r_E).B_E;
  }

  /// How a request at decimal_year goes: the fold's status, then check_igrf_request (the year's
  /// range, the degree). model_at and field_E apply it.
  igrf_status status_at(double decimal_year) const noexcept {
    if (!status_.ok()) return status_;
    return check_igrf_request(static_cast<long double>(decimal_year), max_degree_, *set_);
  }

  /// The same with the derivatives asked for (igrf_derivatives): the secular variation is the
  /// folded segment slope or SV column (no fold at run time), the gradient maps the interpolated
  /// field weights (about twice the interpolation's work; in S, so a float model's gradient
  /// weights are rounded twice). What is not asked for returns NaN.
  igrf_status model_at(double decimal_year, igrf_derivative_model<S>& out,
                       igrf_derivatives what = {}) const noexcept {
    out.has_sv_ = out.has_gradient_ = false;
    const igrf_status st = model_at(decimal_year, out.field_);
    if (!st.ok()) return st;
    if (what.secular_variation) {
      const igrf_time_point when(*set_, static_cast<long double>(decimal_year));
      if (when.use_sv) {  // dg/dt = SV
        const column& sv = columns_[static_cast<std::size_t>(set_->num_epochs)];
        out.rate_terms_ = sv.terms;
        out.g_rate_ = sv.g;
        out.h_rate_ = sv.h;
      } else if constexpr (folds_slopes) {  // the slope folded in the wide type
        const column& r = slopes_[static_cast<std::size_t>(when.column)];
        out.rate_terms_ = r.terms;
        out.g_rate_ = r.g;
        out.h_rate_ = r.h;
      } else {  // dg/dt = (g_{k+1} - g_k)/step of the folded columns (k1, k2 slots: 0)
        const column& a = columns_[static_cast<std::size_t>(when.column)];
        const column& b = columns_[static_cast<std::size_t>(when.column) + 1];
        const S inv_step = S(1) / static_cast<S>(set_->epoch_step_years);
        slope(a.terms, b.terms, inv_step, out.rate_terms_);
        slope(a.g, b.g, inv_step, out.g_rate_);
        slope(a.h, b.h, inv_step, out.h_rate_);
      }
      out.has_sv_ = true;
    }
    if (what.gradient) {
      out.template fold_gradient<S>(out.field_.terms_.data(), out.grad_.data());
      out.has_gradient_ = true;
    }
    return st;
  }

  /// field_E and, from the same two-set synthesis, the secular variation dB/dt [T/yr] at fixed
  /// r_E under the set's time rule (the rate of the segment t lies on, as
  /// igrf_derivative_model's): (S(b) - S(a))/step in double; in float the sum of the slope
  /// folded in double, or of the SV, which keeps their precision. NaN if status_at fails.
  igrf_field_and_sv<S> field_and_sv_E(double decimal_year, const Vector3<S>& r_E) const noexcept {
    const igrf_year_weights<S> at = weights_at(decimal_year);
    if (!at.status.ok()) {
      const Vector3<S> nan = Vector3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
      return {nan, nan};
    }
    const std::array<Vector3<S>, 2> sums = igrf_model<S>::template synthesise_sets_E<2>(
        at.factors, {at.first, at.second}, radius_, max_degree_, r_E[0], r_E[1], r_E[2]);
    return {at.field(sums[0], sums[1]), at.secular_variation(sums[0], sums[1])};
  }

  /// The two columns field_and_sv_E weighs at decimal_year and how it combines their sums (for
  /// a synthesis of many points at once: igrf_series_field_E_batch). status_at(decimal_year)
  /// first; the pointers are null if it fails.
  igrf_year_weights<S> weights_at(double decimal_year) const noexcept {
    igrf_year_weights<S> at;
    at.status = status_at(decimal_year);
    at.step_years = static_cast<S>(set_->epoch_step_years);
    at.radius_m = radius_;
    at.max_degree = max_degree_;
    if (!at.status.ok()) return at;
    const igrf_time_point when(*set_, static_cast<long double>(decimal_year));
    at.factors = at.first = columns_[static_cast<std::size_t>(when.column)].terms.data();
    long double along = when.weight;  // w, or t - T_k [yr] for a rate
    if (when.use_sv) {
      at.second = columns_[static_cast<std::size_t>(set_->num_epochs)].terms.data();
      at.second_is_rate = true;
    } else if constexpr (folds_slopes) {
      at.second = slopes_[static_cast<std::size_t>(when.column)].terms.data();
      at.second_is_rate = true;
      along = when.weight * static_cast<long double>(set_->epoch_step_years);
    } else {
      at.second = columns_[static_cast<std::size_t>(when.column) + 1].terms.data();
    }
    at.along = static_cast<S>(along);
    return at;
  }

  /// How the fold went.
  const igrf_status& status() const noexcept { return status_; }
  /// The degree every model of this series is truncated at.
  int max_degree() const noexcept { return max_degree_; }
  /// The coefficient set it was folded from (its span and time rule).
  const igrf_coefficient_set& set() const noexcept { return *set_; }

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

  // A narrow S folds the segment slopes (a set of Columns - 1 epochs has Columns - 2).
  static constexpr bool folds_slopes =
      !std::is_same_v<S, typename detail::igrf_factors<S>::wide> && Columns > 2;

  const igrf_coefficient_set* set_;
  int max_degree_;
  S radius_;  // the set's reference radius a [m]
  igrf_status status_;
  std::array<column, static_cast<std::size_t>(Columns)> columns_{};
  // A narrow S only: the segment slopes (g_{k+1} - g_k)/step folded in the wide type.
  std::array<column, folds_slopes ? static_cast<std::size_t>(Columns - 2) : 0> slopes_{};
};

}  // namespace dipole
