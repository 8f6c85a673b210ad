#pragma once
// The epoch dipole: the degree-1 part of an IGRF coefficient set at a decimal year, as the
// moment, tilt and pole longitude that orbit_params and the orbit-frame model use, and as the
// library's one vector dipole (vector_dipole) for its field.

#include <cmath>
#include <limits>

#include "dipole/igrf_coefficients.hpp"
#include "dipole/params.hpp"
#include "dipole/result.hpp"
#include "dipole/scalar.hpp"
#include "dipole/vector_dipole.hpp"

namespace dipole {

/// The centred dipole of an IGRF model at one decimal year (docs/igrf-notes.md, "The dipole
/// terms").
///
/// From the degree-1 Gauss coefficients g10, g11, h11 (interpolated with the set's time rule):
///   B0 = sqrt(g10^2 + g11^2 + h11^2)                     [T]
///   m_hat = (g11, h11, g10) / B0   (Earth-fixed; points into the southern hemisphere)
///   Me = B0 a^3                                          [Wb m = T m^3]
///   tilt = colatitude of the boreal geomagnetic pole = arccos(-g10 / B0), evaluated as
///          atan2(sqrt(g11^2 + h11^2), -g10) for accuracy near 0
///   pole longitude = atan2(-h11, -g11)                   [rad, east]
/// and the field
///   B(r) = (a/r)^3 B0 [3 (m_hat . r_hat) r_hat - m_hat] = Me [3 (m_hat . r) r - r^2 m_hat] / r^5,
/// which equals the degree-1 truncation of the model exactly; vector() is that field (the
/// library's one vector dipole, with its guards at r = 0 and against overflow). For 2025.0
/// (igrf14):
/// B0 = 29733.4 nT, Me = 7.69e15 Wb m, tilt 9.21 deg, pole longitude -72.76 deg.
template <class S>
struct epoch_dipole {
  static_assert(std::is_floating_point_v<S>, "dipole: epoch_dipole needs a floating-point S");

  double decimal_year;   ///< the year it was built for (a double whatever S is)
  S reference_radius_m;  ///< a [m]
  Vector3<S> g1_E;       ///< (g11, h11, g10) [T]: B0 times the moment direction, E components
  S B0_T;                ///< |g1| [T]: the equatorial dipole field at r = a
  S moment_Wbm;          ///< Me = B0 a^3 [Wb m = T m^3]
  S tilt_rad;            ///< colatitude of the boreal geomagnetic pole [rad], in [0, pi]
  S pole_lon_rad;        ///< east longitude of the boreal geomagnetic pole [rad], in [-pi, pi]
  /// (dg11/dt, dh11/dt, dg10/dt) [T/yr]: the degree-1 rates of the time rule at the year (the
  /// segment's slope, right-continuous at an epoch; the SV column after the last epoch).
  Vector3<S> g1_rate_E_T_per_yr;

  /// The unit moment direction in E components (points south: m_hat_E[2] < 0 for igrf14).
  Vector3<S> m_hat_E() const noexcept { return g1_E / B0_T; }

  /// The dipole as a vector field: vector().field_E(r_E), field_N, gradient_E ...
  vector_dipole<S> vector() const noexcept { return vector_dipole<S>(moment_Wbm, m_hat_E()); }

  /// The secular variation of the dipole as a vector field [T/yr]: B is linear in g1, so dB/dt
  /// at a fixed point is the field of the moment a^3 dg1/dt (vector_dipole with Me = a^3 and
  /// the unnormalised direction dg1/dt [T/yr]); equal to the SV of the degree-1 truncation.
  vector_dipole<S> vector_rate_per_yr() const noexcept {
    return vector_dipole<S>(reference_radius_m * reference_radius_m * reference_radius_m,
                            g1_rate_E_T_per_yr);
  }

  /// p with its dipole replaced by this one: moment_Wbm, tilt_rad and pole_lon_rad set, all
  /// other fields (orbit, Earth rate, phase) kept. The orbit-frame model then uses the epoch's
  /// dipole instead of the report's 1970s constants.
  orbit_params<S> apply_to(orbit_params<S> p) const noexcept {
    p.moment_Wbm = moment_Wbm;
    p.tilt_rad = tilt_rad;
    p.pole_lon_rad = pole_lon_rad;
    return p;
  }
};

/// An epoch dipole and how its build went (same rules as make_igrf_model: fails outside
/// allowed_years(set), warns after set.warn_after_year). On failure the numbers are NaN.
template <class S>
using epoch_dipole_result = result<epoch_dipole<S>, igrf_status>;

/// The epoch dipole of `set` (default igrf14) at decimal_year [year]: linear interpolation
/// between the epochs, the secular variation after the last one (docs/igrf-notes.md, "Time").
template <class S>
epoch_dipole_result<S> make_epoch_dipole(double decimal_year,
                                         const igrf_coefficient_set& set = igrf14) noexcept {
  static_assert(std::is_floating_point_v<S>, "dipole: make_epoch_dipole needs a floating-point S");
  using std::atan2;
  using std::hypot;
  using std::sqrt;
  epoch_dipole_result<S> out;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  out.value = {decimal_year, nan, Vector3<S>::Constant(nan), nan, nan,
               nan,          nan, Vector3<S>::Constant(nan)};
  out.error = check_igrf_request(static_cast<long double>(decimal_year), 1, set);
  if (!out.error.ok()) return out;
  const igrf_time_point when(set, static_cast<long double>(decimal_year));
  long double g10 = 0.0L, g11 = 0.0L, h11 = 0.0L;
  Vector3<S> rate = Vector3<S>::Zero();  // the rates of (g11, h11, g10)
  for (int row = 0; row < set.num_rows; ++row) {
    if (set.degree[row] != 1) continue;
    const long double v = igrf_gauss_coefficient_T<long double>(set, when, row);
    const S v_rate = scalar_cast<S>(when.rate_T_per_yr<long double>(set, row));
    if (set.order[row] == 0) {
      g10 = v;
      rate[2] = v_rate;
    } else if (set.kind[row] == 'g') {
      g11 = v;
      rate[0] = v_rate;
    } else {
      h11 = v;
      rate[1] = v_rate;
    }
  }
  const long double B0 = sqrt(g10 * g10 + g11 * g11 + h11 * h11);
  const long double a = set.reference_radius_m;
  epoch_dipole<S>& d = out.value;
  d.reference_radius_m = scalar_cast<S>(a);
  d.g1_E = Vector3<S>(scalar_cast<S>(g11), scalar_cast<S>(h11), scalar_cast<S>(g10));
  d.B0_T = scalar_cast<S>(B0);
  d.moment_Wbm = scalar_cast<S>(B0 * a * a * a);
  d.tilt_rad = scalar_cast<S>(atan2(hypot(g11, h11), -g10));
  d.pole_lon_rad = scalar_cast<S>(atan2(-h11, -g11));
  d.g1_rate_E_T_per_yr = rate;
  return out;
}

}  // namespace dipole
