#pragma once
// The field models as trajectory_field.hpp uses them: one adapter per model, each answering
// "is this decimal year valid" and "B [T] in ECEF components at this year and ECEF position",
// plus the spatial rate along an ECEF velocity and the secular variation at a fixed point.
// Every call into the model headers of the library is in this file, so that a change of their
// API is adapted here and nowhere else.
//
// A third model (e.g. WMM2025) is one more class with the same four members:
//   field_model_check check(double decimal_year) const noexcept;
//   const char* name() const noexcept;
//   Vector3<S> field_E(double decimal_year, const Vector3<S>& r_E_m) const noexcept;
//   field_and_rate<S> field_and_rate_E(double decimal_year, const Vector3<S>& r_E_m,
//                                      const Vector3<S>& v_E_m_s) const noexcept;
// the last giving B_E [T] and dB_E/dt [T/s] = G_E v_E (along the ECEF velocity) + the secular
// variation at fixed r_E, from one model per sample; its B_E is field_E's, bit for bit. A model
// may also have
//   void field_E_batch(std::size_t count, const double* decimal_year, const S* x_m,
//                      const S* y_m, const S* z_m, S* Bx_T, S* By_T, S* Bz_T) const noexcept;
// field_E at many points, each at its own year (the IGRF and WMM adapters: the series batch);
// without it, field_along_trajectory_batch calls field_E point by point.

#include <cmath>
#include <cstddef>

#include "dipole/epoch_dipole.hpp"
#include "dipole/igrf_batch.hpp"
#include "dipole/igrf_coefficients.hpp"
#include "dipole/igrf_derivatives.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/igrf_series.hpp"
#include "dipole/scalar.hpp"
#include "dipole/sh_model.hpp"
#include "dipole/time.hpp"
#include "dipole/vector_dipole.hpp"
#include "dipole/wmm2025.hpp"

namespace dipole {

/// The field and its time derivative seen from the Earth-fixed frame at one sample.
template <class S>
struct field_and_rate {
  Vector3<S> B_E;          ///< the field [T], ECEF components
  Vector3<S> dB_E_dt_T_s;  ///< G_E v_E plus the secular variation [T/s], ECEF components
};

/// Whether a model accepts a decimal year, and the years it accepts.
struct field_model_check {
  bool valid = true;
  double valid_from_year = 0.0;
  double valid_until_year = 0.0;

  constexpr bool ok() const noexcept { return valid; }
};

namespace detail {
/// Seconds in the calendar year a decimal year lies in: the secular variation [T/yr] of the
/// models is per decimal year, and a decimal year advances by 1/(days_in_year 86400 s) per
/// second within its year (dipole/time.hpp, decimal_year).
inline double seconds_in_decimal_year(double decimal_year) noexcept {
  return static_cast<double>(days_in_year(static_cast<int>(std::floor(decimal_year)))) *
         seconds_per_day;
}

/// A secular variation [T/yr], in T/s at that year.
template <class S>
Vector3<S> per_second(const Vector3<S>& per_year, double decimal_year) noexcept {
  return per_year / scalar_cast<S>(static_cast<long double>(seconds_in_decimal_year(decimal_year)));
}

/// The rate an Earth-fixed observer sees along the track [T/s]: dB_E/dt = G_E v_E (the
/// gradient G_E [T/m] along the ECEF velocity [m/s]) + the secular variation [T/yr] at fixed
/// r_E, in T/s of the sample's year. One expression for every spherical-harmonic adapter.
template <class S>
Vector3<S> track_rate_E(const Matrix3<S>& G_E, const Vector3<S>& v_E_m_s,
                        const Vector3<S>& sv_T_per_yr, double decimal_year) noexcept {
  return G_E * v_E_m_s + per_second<S>(sv_T_per_yr, decimal_year);
}
}  // namespace detail

/// IGRF-14's centred dipole of the sample's own decimal year (the degree-1 terms, interpolated
/// with IGRF's time rule), as a vector dipole: B in closed form, dB/dt = G_E v_E from its
/// analytic gradient plus the secular variation, the field of the degree-1 rates' dipole
/// (epoch_dipole::vector_rate_per_yr; the dipole is the degree-1 truncation exactly,
/// dipole/epoch_dipole.hpp, so this is that model's SV). No SH model is built.
template <class S>
class trajectory_dipole_model {
 public:
  field_model_check check(double decimal_year) const noexcept {
    const igrf_coefficient_set& set = igrf14;
    return {check_igrf_request(static_cast<long double>(decimal_year), 1, set).ok(),
            static_cast<double>(set.first_epoch_year), static_cast<double>(set.valid_until_year)};
  }
  const char* name() const noexcept { return "dipole"; }

  Vector3<S> field_E(double decimal_year, const Vector3<S>& r_E_m) const noexcept {
    return make_epoch_dipole<S>(decimal_year).value.vector().field_E(r_E_m);
  }
  field_and_rate<S> field_and_rate_E(double decimal_year, const Vector3<S>& r_E_m,
                                     const Vector3<S>& v_E_m_s) const noexcept {
    const epoch_dipole<S> d = make_epoch_dipole<S>(decimal_year).value;
    const vector_dipole<S> dip = d.vector();
    field_and_rate<S> out;
    out.B_E = dip.field_E(r_E_m);
    out.dB_E_dt_T_s = dip.gradient_E(r_E_m) * v_E_m_s +
                      detail::per_second<S>(d.vector_rate_per_yr().field_E(r_E_m), decimal_year);
    return out;
  }
};

/// IGRF-14 truncated at a degree, at the sample's own decimal year, through a folded series
/// (dipole/igrf_series.hpp). The series is 250 KB: the caller builds it once (on the heap) and
/// keeps it alive while this adapter is used. field_E is the series' field_E: one recursion at
/// r_E weighing the two folded columns of the year's segment, no model made per sample.
/// field_and_rate_E takes B and the secular variation (in T/s of the sample's year) from the
/// series' field_and_sv_E, the same sums, so its B_E is field_E's bit for bit, and the spatial
/// part along v_E, G_E v_E, from the analytic gradient of one igrf_derivative_model per sample
/// (the series' model_at with the gradient only; field_and_gradient_E). Their rounding: 64 eps
/// of the gradient's scale times |v| (tests/test_igrf_gradient.cpp), ~1e-15 relative, i.e.
/// ~1e-14 nT/s against rates of tens of nT/s in LEO.
template <class S>
class trajectory_igrf_model {
 public:
  explicit trajectory_igrf_model(const igrf_series<S>& series) noexcept : series_(&series) {}

  field_model_check check(double decimal_year) const noexcept {
    const igrf_coefficient_set& set = igrf14;
    return {
        check_igrf_request(static_cast<long double>(decimal_year), series_->max_degree(), set).ok(),
        static_cast<double>(set.first_epoch_year), static_cast<double>(set.valid_until_year)};
  }
  const char* name() const noexcept { return "igrf"; }

  Vector3<S> field_E(double decimal_year, const Vector3<S>& r_E_m) const noexcept {
    return series_->field_E(decimal_year, r_E_m);
  }
  /// field_E at `count` points, each at its own year: igrf_series_field_E_batch, bit for bit
  /// field_E's values (on a build without FMA contraction).
  void field_E_batch(std::size_t count, const double* decimal_year, const S* x_m, const S* y_m,
                     const S* z_m, S* Bx_T, S* By_T, S* Bz_T) const noexcept {
    igrf_series_field_E_batch(*series_, count, decimal_year, x_m, y_m, z_m, Bx_T, By_T, Bz_T);
  }
  field_and_rate<S> field_and_rate_E(double decimal_year, const Vector3<S>& r_E_m,
                                     const Vector3<S>& v_E_m_s) const noexcept {
    const igrf_field_and_sv<S> f = series_->field_and_sv_E(decimal_year, r_E_m);
    igrf_derivative_model<S> m;  // 47 KB for double; only the field and the gradient filled
    series_->model_at(decimal_year, m, {false, true});
    field_and_rate<S> out;
    out.B_E = f.B_E;
    out.dB_E_dt_T_s = detail::track_rate_E<S>(m.field_and_gradient_E(r_E_m).G_E, v_E_m_s,
                                              f.dB_E_dt_T_per_yr, decimal_year);
    return out;
  }

 private:
  const igrf_series<S>* series_;
};

/// WMM2025 truncated at a degree, at the sample's own decimal year: the IGRF adapter's field
/// and rate code on a series folded from wmm2025 (`igrf_series<S>(degree, wmm2025)`, kept alive
/// by the caller), with WMM2025's own validity (2025.0-2030.0, no extrapolation).
template <class S>
class trajectory_wmm_model : public trajectory_igrf_model<S> {
 public:
  explicit trajectory_wmm_model(const igrf_series<S>& series) noexcept
      : trajectory_igrf_model<S>(series), max_degree_(series.max_degree()) {}

  field_model_check check(double decimal_year) const noexcept {
    const igrf_coefficient_set& set = wmm2025;
    return {check_igrf_request(static_cast<long double>(decimal_year), max_degree_, set).ok(),
            set.first_year(), set.valid_until_year};
  }
  const char* name() const noexcept { return "wmm"; }

 private:
  int max_degree_;
};

/// A coefficient set read at run time that fits a series (degree <= 13, at most IGRF-14's
/// epochs: igrf_series<S>(degree, table.set())): the IGRF adapter's field and rate on it, with
/// the set's own validity and time rule. A compiled-in set's own file gives its numbers to the
/// bit (the same literals, the same fold).
template <class S>
class trajectory_series_model : public trajectory_igrf_model<S> {
 public:
  explicit trajectory_series_model(const igrf_series<S>& series) noexcept
      : trajectory_igrf_model<S>(series), series_(&series) {}

  field_model_check check(double decimal_year) const noexcept {
    const igrf_coefficient_set& set = series_->set();
    return {
        check_igrf_request(static_cast<long double>(decimal_year), series_->max_degree(), set).ok(),
        set.first_year(), set.valid_until_year};
  }
  const char* name() const noexcept { return series_->set().name; }

 private:
  const igrf_series<S>* series_;
};

/// A coefficient set read at run time of any degree (up to sh_max_degree<S>): one sh_model per
/// epoch T_k, made by the caller at T_k (make_sh_model), each giving B(T_k) and the rate of the
/// segment that starts there (the SV after the last epoch) from one synthesis, so that
///   B(t) = B(T_k) + (t - T_k) dB/dt_k,
/// the set's piecewise-linear time rule (the coefficients are linear in t on a segment, and the
/// field is linear in them). Its rounding: a synthesis each (igrf_model's bound scaled by the
/// degree, dipole/sh_model.hpp) plus one multiply-add, against a series' interpolation of
/// folded columns: the same class, not the same bits. The rate, as the series adapter's
/// (detail::track_rate_E): G(t) v_E + dB/dt_k, the gradient by the same time rule,
///   G(t) = G(T_k) + (t - T_k) dG/dt_k
/// (sh_model::field_and_gradient_E and rate_and_rate_gradient_E: exact on the segment, the
/// gradient being linear in the coefficients too), where the series adapter folds a model at t:
/// the same quantity, rounded in another order (the gradient's 64 eps of its scale each, plus
/// the multiply-add).
template <class S>
class trajectory_sh_model {
 public:
  /// `epochs` holds set.num_epochs models, the k-th built at T_k; both outlive this adapter.
  trajectory_sh_model(const sh_model<S>* epochs, const igrf_coefficient_set& set) noexcept
      : epochs_(epochs), set_(&set) {}

  field_model_check check(double decimal_year) const noexcept {
    return {
        check_igrf_request(static_cast<long double>(decimal_year), epochs_[0].max_degree(), *set_)
            .ok(),
        set_->first_year(), set_->valid_until_year};
  }
  const char* name() const noexcept { return set_->name; }

  Vector3<S> field_E(double decimal_year, const Vector3<S>& r_E_m) const noexcept {
    const segment at = segment_of(decimal_year);
    const sh_field_and_rate<S> f = at.model->field_and_rate_E(r_E_m);
    return f.B_E + at.years * f.dB_dt_E;
  }
  /// B_E is field_E's, bit for bit; dB_E/dt [T/s] as the class comment says.
  field_and_rate<S> field_and_rate_E(double decimal_year, const Vector3<S>& r_E_m,
                                     const Vector3<S>& v_E_m_s) const noexcept {
    const segment at = segment_of(decimal_year);
    const sh_field_and_rate<S> f = at.model->field_and_rate_E(r_E_m);
    const Matrix3<S> G_k = at.model->field_and_gradient_E(r_E_m).G_E;
    const field_and_gradient<S> d = at.model->rate_and_rate_gradient_E(r_E_m);
    field_and_rate<S> out;
    out.B_E = f.B_E + at.years * f.dB_dt_E;
    out.dB_E_dt_T_s =
        detail::track_rate_E<S>(G_k + at.years * d.G_E, v_E_m_s, f.dB_dt_E, decimal_year);
    return out;
  }

 private:
  /// The model of the segment a year lies on and t - T_k [yr] (the weight itself after the last
  /// epoch, a fraction of the step before).
  struct segment {
    const sh_model<S>* model;
    S years;
  };
  segment segment_of(double decimal_year) const noexcept {
    const igrf_time_point when(*set_, static_cast<long double>(decimal_year));
    const long double years =
        when.use_sv ? when.weight : when.weight * static_cast<long double>(set_->epoch_step_years);
    return {&epochs_[when.column], scalar_cast<S>(years)};
  }

  const sh_model<S>* epochs_;
  const igrf_coefficient_set* set_;
};

}  // namespace dipole
