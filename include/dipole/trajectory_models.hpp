#pragma once
// The field models as trajectory_field.hpp uses them: one adapter per model, each answering
// "is this decimal year valid" and "B [T] in ECEF components at this year and ECEF position",
// plus the spatial rate along an ECEF velocity. Every call into the model headers of the
// library is in this file, so that a change of their API is adapted here and nowhere else.
//
// A third model (e.g. WMM2025) is one more class with the same four members:
//   field_model_check check(double decimal_year) const noexcept;
//   const char* name() const noexcept;
//   Vector3<S> field_E(double decimal_year, const Vector3<S>& r_E_m) const noexcept;
//   Vector3<S> spatial_rate_E(double decimal_year, const Vector3<S>& r_E_m,
//                             const Vector3<S>& v_E_m_s) const noexcept;

#include <cmath>
#include <limits>

#include "dipole/epoch_dipole.hpp"
#include "dipole/igrf_coefficients.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/igrf_series.hpp"
#include "dipole/scalar.hpp"
#include "dipole/vector_dipole.hpp"
#include "dipole/wmm2025.hpp"

namespace dipole {

/// Whether a model accepts a decimal year, and the years it accepts.
struct field_model_check {
  bool valid = true;
  double valid_from_year = 0.0;
  double valid_until_year = 0.0;

  constexpr bool ok() const noexcept { return valid; }
};

namespace detail {
/// The step of a central difference of a degree-n potential field along a straight line,
/// from the error bound (dipole-dominated field, |B| ~ r^-3, so that
/// |d^3 B / ds^3| <= 60 |B| / r^3 along any direction):
///   error(h) <= (h^2 / 6) 60 |B| / r^3 + rounding_eps |B| / h     (h: the step in metres)
/// minimal at h = r (rounding_eps / 20)^(1/3); with rounding_eps = 32 eps (the IGRF synthesis'
/// rounding bound, dipole/igrf_model.hpp) h = 7.1e-6 r for double, and the bound is then
/// 3 rounding_eps |B| / (2 h) = 1.0e-9 |B| / r, e.g. 7e-24 T/m x |v| at 7000 km: about
/// 5e-17 T/s (5e-8 nT/s) at 7.5 km/s.
template <class S>
S central_difference_step_m(const S& radius_m) noexcept {
  using std::cbrt;
  const S rounding_eps = S(32) * std::numeric_limits<S>::epsilon();
  return radius_m * cbrt(rounding_eps / S(20));
}
}  // namespace detail

/// IGRF-14's centred dipole of the sample's own decimal year (the degree-1 terms, interpolated
/// with IGRF's time rule), as a vector dipole: B in closed form and dB/dt from its analytic
/// gradient, dB_E/dt = G_E v_E.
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
    return at(decimal_year).field_E(r_E_m);
  }
  Vector3<S> spatial_rate_E(double decimal_year, const Vector3<S>& r_E_m,
                            const Vector3<S>& v_E_m_s) const noexcept {
    return at(decimal_year).gradient_E(r_E_m) * v_E_m_s;
  }

 private:
  static vector_dipole<S> at(double decimal_year) noexcept {
    return make_epoch_dipole<S>(decimal_year).dipole.vector();
  }
};

/// IGRF-14 truncated at a degree, at the sample's own decimal year, through a folded series
/// (dipole/igrf_series.hpp: one interpolation of the folded epochs per sample). The series is 250 KB:
/// the caller builds it once (on the heap) and keeps it alive while this adapter is used.
/// Until the analytic gradient of the spherical-harmonic synthesis exists, dB_E/dt along v_E is
/// a central difference with the step of detail::central_difference_step_m (bound stated
/// there: ~5e-8 nT/s in LEO, against rates of tens of nT/s).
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
    igrf_model<S> m;
    series_->model_at(decimal_year, m);
    return m.field_E(r_E_m);
  }
  Vector3<S> spatial_rate_E(double decimal_year, const Vector3<S>& r_E_m,
                            const Vector3<S>& v_E_m_s) const noexcept {
    const S speed = v_E_m_s.norm();
    if (!(speed > S(0))) return Vector3<S>::Zero();
    igrf_model<S> m;
    series_->model_at(decimal_year, m);
    const S tau = detail::central_difference_step_m(r_E_m.norm()) / speed;  // [s]
    const Vector3<S> step = v_E_m_s * tau;
    return (m.field_E(r_E_m + step) - m.field_E(r_E_m - step)) / (S(2) * tau);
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

}  // namespace dipole
