#pragma once
// The epoch dipole: the degree-1 part of an IGRF coefficient set at a decimal year, as the
// moment, tilt and pole longitude that orbit_params and the orbit-frame model use.

#include <cmath>
#include <limits>

#include "dipole/igrf.hpp"
#include "dipole/params.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The centred dipole of an IGRF model at one decimal year (IGRF_NOTES.md, "The dipole terms").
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
/// which equals the degree-1 truncation of the model exactly. For 2025.0 (igrf14):
/// B0 = 29733.4 nT, Me = 7.69e15 Wb m, tilt 9.21 deg, pole longitude -72.76 deg.
template <class S>
struct epoch_dipole {
  static_assert(std::is_floating_point_v<S>, "dipole: epoch_dipole needs a floating-point S");

  S decimal_year;        ///< the year it was built for
  S reference_radius_m;  ///< a [m]
  Vector3<S> g1_E;       ///< (g11, h11, g10) [T]: B0 times the moment direction, E components
  S B0_T;                ///< |g1| [T]: the equatorial dipole field at r = a
  S moment_Wbm;          ///< Me = B0 a^3 [Wb m = T m^3]
  S tilt_rad;            ///< colatitude of the boreal geomagnetic pole [rad], in [0, pi]
  S pole_lon_rad;        ///< east longitude of the boreal geomagnetic pole [rad], in [-pi, pi]

  /// The unit moment direction in E components (points south: m_hat_E[2] < 0 for igrf14).
  Vector3<S> m_hat_E() const noexcept { return g1_E / B0_T; }

  /// The dipole field [T] in E components at the Earth-fixed position r_E_m [m] (r > 0):
  /// a^3 [3 (g1 . r) r - r^2 g1] / r^5.
  Vector3<S> field_E(const Vector3<S>& r_E_m) const noexcept {
    using std::sqrt;
    const S r2 = r_E_m.squaredNorm();
    const S a = reference_radius_m;
    const S inv_r = S(1) / sqrt(r2);
    const S k = (a * inv_r) * (a * inv_r) * (a * inv_r) / r2;  // a^3 / r^5
    return k * (S(3) * g1_E.dot(r_E_m) * r_E_m - r2 * g1_E);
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
/// [1900, 2035] for igrf14, warns after 2030). On failure the numbers are NaN.
template <class S>
struct epoch_dipole_result {
  epoch_dipole<S> dipole;
  igrf_status status;

  bool ok() const noexcept { return status.ok(); }
};

/// The epoch dipole of `set` (default igrf14) at decimal_year [year]: linear interpolation
/// between the 5-year epochs, the secular variation after the last one (IGRF_NOTES.md, "Time").
template <class S>
epoch_dipole_result<S> make_epoch_dipole(const S& decimal_year,
                                         const igrf_coefficient_set& set = igrf14) noexcept {
  static_assert(std::is_floating_point_v<S>, "dipole: make_epoch_dipole needs a floating-point S");
  using std::atan2;
  using std::hypot;
  using std::sqrt;
  epoch_dipole_result<S> out;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  out.dipole = {decimal_year, nan, Vector3<S>::Constant(nan), nan, nan, nan, nan};
  out.status = check_igrf_request(static_cast<long double>(decimal_year), 1, set);
  if (!out.status.ok()) return out;
  const igrf_time_point when(set, static_cast<long double>(decimal_year));
  long double g10 = 0.0L, g11 = 0.0L, h11 = 0.0L;
  for (int row = 0; row < set.num_rows; ++row) {
    if (set.degree[row] != 1) continue;
    const long double v = igrf_gauss_coefficient_T<long double>(set, when, row);
    if (set.order[row] == 0) {
      g10 = v;
    } else if (set.kind[row] == 'g') {
      g11 = v;
    } else {
      h11 = v;
    }
  }
  const long double B0 = sqrt(g10 * g10 + g11 * g11 + h11 * h11);
  const long double a = set.reference_radius_m;
  epoch_dipole<S>& d = out.dipole;
  d.reference_radius_m = scalar_cast<S>(a);
  d.g1_E = Vector3<S>(scalar_cast<S>(g11), scalar_cast<S>(h11), scalar_cast<S>(g10));
  d.B0_T = scalar_cast<S>(B0);
  d.moment_Wbm = scalar_cast<S>(B0 * a * a * a);
  d.tilt_rad = scalar_cast<S>(atan2(hypot(g11, h11), -g10));
  d.pole_lon_rad = scalar_cast<S>(atan2(-h11, -g11));
  return out;
}

}  // namespace dipole
