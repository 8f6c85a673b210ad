#pragma once
// Orbit and dipole parameters, the report's case from its student number n, and validation.

#include <cmath>
#include <type_traits>

#include "dipole/constants.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// Degrees to radians, rounded once: the product is formed in long double and then narrowed, so
/// that e.g. 90 deg gives the correctly rounded pi/2 of float and double.
template <class S, class Degrees>
constexpr S deg_to_rad(Degrees deg) noexcept {
  static_assert(std::is_arithmetic_v<Degrees>, "deg_to_rad takes a plain number of degrees");
  return scalar_cast<S>(static_cast<long double>(deg) * (constants::pi / 180.0L));
}

/// Everything the tilted-dipole orbit-frame model needs. SI units throughout.
///
/// Geometry (docs/errata.md, "Conventions"): a circular orbit of radius
/// `radius_m` and inclination `inclination_rad`, whose ascending node lies at right ascension
/// `raan_rad`; the satellite's argument of latitude is `arg_lat0_rad` at t = 0. The Earth's
/// rotation angle (GMST) is `gmst0_rad` at t = 0 and grows at `earth_rate_rad_s`. The boreal
/// geomagnetic pole sits at colatitude `tilt_rad` and east longitude `pole_lon_rad`; the moment
/// points the other way (into the southern hemisphere).
/// The defaults of the last four (0, 0, 0, -90 deg) are the report's phase (docs/errata.md,
/// "beta0 = +90 deg").
template <class S>
struct orbit_params {
  DIPOLE_REQUIRE_SCALAR(S);

  /// dipole moment Me = mu0 m / 4 pi [Wb m = T m^3], > 0
  S moment_Wbm;
  /// gravitational parameter mu [m^3/s^2], > 0
  S mu_m3_s2;
  /// orbit inclination i [rad], in [0, pi]
  S inclination_rad;
  /// orbit radius r0 [m], above the Earth radius
  S radius_m;
  /// Earth rotation rate we [rad/s], any sign
  S earth_rate_rad_s;
  /// dipole tilt eps: colatitude of the boreal geomagnetic pole [rad], [0, pi]
  S tilt_rad;
  /// right ascension of the ascending node Omega [rad]
  S raan_rad = S(0);
  /// argument of latitude at t = 0, u0 [rad]
  S arg_lat0_rad = S(0);
  /// Earth rotation angle at t = 0, theta0 [rad]
  S gmst0_rad = S(0);
  /// pole east longitude [rad]
  S pole_lon_rad = deg_to_rad<S>(constants::report_pole_lon_deg);

  /// Orbital rate w0 = sqrt(mu / r0^3) [rad/s] (report, section 1). Derived, never stored.
  S mean_motion_rad_s() const noexcept {
    using std::sqrt;
    return sqrt(mu_m3_s2 / (radius_m * radius_m * radius_m));
  }
  /// Field scale K = Me / r0^3 [T]: the equatorial field strength at the orbit radius.
  S field_scale_T() const noexcept { return moment_Wbm / (radius_m * radius_m * radius_m); }

  /// The same parameters in another scalar type (as Eigen's cast()).
  template <class T>
  orbit_params<T> cast() const {
    // clang-format off
    return {T(moment_Wbm), T(mu_m3_s2), T(inclination_rad), T(radius_m), T(earth_rate_rad_s),
            T(tilt_rad), T(raan_rad), T(arg_lat0_rad), T(gmst0_rad), T(pole_lon_rad)};
    // clang-format on
  }
};

/// The smallest and largest student numbers n the report's formulas are used for: n = 200 gives
/// i = 180 deg, the largest inclination there is.
inline constexpr int report_min_n = 0;
inline constexpr int report_max_n = 200;

/// The report's case for student number n (docs/errata.md, "Report case n"):
/// i = 80 + 0.5 n deg, r0 = (6378.14 + 500 + 2 n) km, Me = 7.943e15 Wb m, mu = 3.98601e14 m^3/s^2,
/// we = 7.29e-5 rad/s, eps = 11.7 deg, and the report's phase. n outside
/// [report_min_n, report_max_n] gives an inclination above 180 deg, which validate() rejects.
template <class S>
orbit_params<S> report_case(int n = constants::report_default_n) noexcept {
  namespace c = constants;
  const long double nl = n;
  orbit_params<S> p{
      static_cast<S>(c::report_moment_Wbm),
      static_cast<S>(c::report_mu_m3_s2),
      deg_to_rad<S>(c::report_base_inclination_deg + c::report_inclination_per_n_deg * nl),
      static_cast<S>(c::report_earth_radius_m + c::report_base_altitude_m +
                     c::report_altitude_per_n_m * nl),
      static_cast<S>(c::report_earth_rate_rad_s),
      deg_to_rad<S>(c::report_tilt_deg)};
  return p;
}

/// Which parameter a validation failure is about.
enum class param_field : unsigned char {
  none,
  moment,
  mu,
  inclination,
  radius,
  earth_rate,
  tilt,
  raan,
  arg_lat0,
  gmst0,
  pole_lon
};

/// Why a parameter was rejected.
enum class param_problem : unsigned char {
  none,
  not_finite,              ///< NaN or infinite
  not_positive,            ///< must be > 0
  not_above_earth_radius,  ///< r0 must exceed constants::report_earth_radius_m
  out_of_range,            ///< an angle outside [0, pi]
  not_representable        ///< derived K or w0 overflows or underflows the scalar type
};

/// The result of validate(): ok() or the first failing field and the reason.
struct param_error {
  param_field field = param_field::none;
  param_problem problem = param_problem::none;

  /// True if the parameters passed. There is no conversion to bool: test ok() by name.
  constexpr bool ok() const noexcept { return problem == param_problem::none; }
};

/// The member name of a field, e.g. "radius_m".
constexpr const char* to_string(param_field f) noexcept {
  switch (f) {
    case param_field::none: return "none";
    case param_field::moment: return "moment_Wbm";
    case param_field::mu: return "mu_m3_s2";
    case param_field::inclination: return "inclination_rad";
    case param_field::radius: return "radius_m";
    case param_field::earth_rate: return "earth_rate_rad_s";
    case param_field::tilt: return "tilt_rad";
    case param_field::raan: return "raan_rad";
    case param_field::arg_lat0: return "arg_lat0_rad";
    case param_field::gmst0: return "gmst0_rad";
    case param_field::pole_lon: return "pole_lon_rad";
  }
  return "unknown";
}

/// What is allowed, as a sentence fragment, e.g. "must be finite".
constexpr const char* to_string(param_problem p) noexcept {
  switch (p) {
    case param_problem::none: return "ok";
    case param_problem::not_finite: return "must be finite";
    case param_problem::not_positive: return "must be > 0";
    case param_problem::not_above_earth_radius: return "must be above the Earth radius 6378140 m";
    case param_problem::out_of_range: return "must be in [0, pi] rad";
    case param_problem::not_representable:
      return "makes K = Me/r0^3 or w0 = sqrt(mu/r0^3) overflow or underflow the scalar type";
  }
  return "unknown";
}

/// Checks every field in declaration order and reports the first failure. Comparisons are made
/// in the scalar type itself, so a float radius is checked as the float the model will use.
template <class S>
param_error validate(const orbit_params<S>& p) noexcept {
  using std::isfinite;
  const S pi = scalar_cast<S>(constants::pi);
  const S values[] = {p.moment_Wbm, p.mu_m3_s2, p.inclination_rad, p.radius_m,  p.earth_rate_rad_s,
                      p.tilt_rad,   p.raan_rad, p.arg_lat0_rad,    p.gmst0_rad, p.pole_lon_rad};
  for (unsigned k = 0; k < sizeof(values) / sizeof(values[0]); ++k) {
    if (!isfinite(values[k])) return {static_cast<param_field>(k + 1), param_problem::not_finite};
  }
  if (!(p.moment_Wbm > S(0))) return {param_field::moment, param_problem::not_positive};
  if (!(p.mu_m3_s2 > S(0))) return {param_field::mu, param_problem::not_positive};
  if (!(p.inclination_rad >= S(0) && p.inclination_rad <= pi))
    return {param_field::inclination, param_problem::out_of_range};
  if (!(p.radius_m > scalar_cast<S>(constants::report_earth_radius_m)))
    return {param_field::radius, param_problem::not_above_earth_radius};
  if (!(p.tilt_rad >= S(0) && p.tilt_rad <= pi))
    return {param_field::tilt, param_problem::out_of_range};
  // The derived scales must be normal numbers of S: blame r0 if r0^3 overflows, else the
  // numerator that makes K or w0 overflow or underflow.
  const S r3 = p.radius_m * p.radius_m * p.radius_m;
  if (!std::isfinite(r3)) return {param_field::radius, param_problem::not_representable};
  if (!std::isnormal(p.field_scale_T()))
    return {param_field::moment, param_problem::not_representable};
  if (!std::isnormal(p.mean_motion_rad_s()))
    return {param_field::mu, param_problem::not_representable};
  return {};
}

}  // namespace dipole
