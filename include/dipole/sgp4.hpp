#pragma once
// SGP4/SDP4: the analytic propagator of NORAD two-line element sets, giving the TEME position
// and velocity at a time from the element set's epoch.
//
// Written from the published theory, as revised in
//   [HR80] F. R. Hoots and R. L. Roehrich, "Models for Propagation of NORAD Element Sets",
//          Spacetrack Report #3, 1980: section 6 (SGP4) and section 10 (DEEP, for SDP4);
//   [V06]  D. A. Vallado, P. Crawford, R. Hujsak and T. S. Kelso, "Revisiting Spacetrack
//          Report #3", AIAA 2006-6753, and its appendix B (the corrections this code follows:
//          un-Kozai mean motion, perigee-dependent s and q0, low-eccentricity drag terms,
//          Lyddane choice on the perturbed inclination, integrator restarts, error codes).
// The code follows the theory's steps in [HR80] section 6's order; each block cites its
// equations. docs/sgp4.md says what is implemented, the modes and constants, and the measured
// agreement with Vallado's verification set.
//
// Units inside follow the theory (Earth radii "er", minutes, radians); the API is SI: time since
// epoch in seconds (propagate_s), position in metres, velocity in m/s, error values in SI.
//
// Double precision only: float inputs alone cost tens of metres a day (docs/sgp4.md gives the
// measured cost); basic_sgp4<float> is refused at compile time.

#include <cmath>
#include <type_traits>

#include "dipole/constants.hpp"
#include "dipole/detail/sgp4_deep_space.hpp"
#include "dipole/gp_elements.hpp"
#include "dipole/result.hpp"
#include "dipole/scalar.hpp"
#include "dipole/sidereal_time.hpp"
#include "dipole/tle.hpp"

namespace dipole {

/// The Earth constants the mean elements were fitted with.
enum class sgp4_gravity {
  wgs72,      ///< WGS-72, the constants of the element sets (the default)
  wgs72_old,  ///< WGS-72 with the historical rounded ke = 0.0743669161 of [HR80]
  wgs84       ///< WGS-84 (not what the element sets were fitted with; for comparisons)
};

/// Operating mode of [V06].
enum class sgp4_mode {
  improved,  ///< 'i': the revised sidereal time (IAU-82 GMST) and node handling
  afspc      ///< 'a': as the AFSPC operational code (1970-based sidereal time, node in [0,2pi))
};

/// Options of the propagator.
struct sgp4_options {
  sgp4_gravity gravity = sgp4_gravity::wgs72;
  sgp4_mode mode = sgp4_mode::improved;
};

/// The published SGP4 error codes 1..6 ([V06], section on error handling), and this library's
/// own codes from 7 on for elements the theory does not define (not in the published set).
enum class sgp4_error_code : int {
  none = 0,
  mean_elements = 1,           ///< mean eccentricity >= 1 or < -0.001 (or epoch e not in [0, 1))
  mean_motion = 2,             ///< mean motion <= 0
  perturbed_eccentricity = 3,  ///< eccentricity after the lunar-solar periodics < 0 or > 1
  semi_latus_rectum = 4,       ///< semi-latus rectum < 0
  suborbital_epoch = 5,        ///< not raised: [V06] retired it, decay shows as code 6
  decayed = 6,                 ///< radius below one Earth radius: the satellite has decayed
  not_finite = 7,              ///< (this library) an epoch element is NaN or infinite
  out_of_range = 8             ///< (this library) the epoch inclination is not in [0, pi]
};

/// What went wrong, if anything: the problem, the offending value in SI (eccentricity [1], mean
/// motion [rad/s], semi-latus rectum or radius [m], inclination [rad]) and, for an epoch
/// element, its name (the sgp4_elements member).
struct sgp4_error {
  sgp4_error_code problem = sgp4_error_code::none;
  double value = 0.0;
  const char* element = "";  ///< the sgp4_elements member at fault, or "" if not one

  constexpr bool ok() const noexcept { return problem == sgp4_error_code::none; }
};

/// A description of each problem, e.g. for a CLI's one-line message.
constexpr const char* to_string(sgp4_error_code c) noexcept {
  switch (c) {
    case sgp4_error_code::none: return "no error";
    case sgp4_error_code::mean_elements: return "mean eccentricity not in [-0.001, 1)";
    case sgp4_error_code::mean_motion: return "mean motion not positive";
    case sgp4_error_code::perturbed_eccentricity: return "perturbed eccentricity not in [0, 1]";
    case sgp4_error_code::semi_latus_rectum: return "semi-latus rectum negative";
    case sgp4_error_code::suborbital_epoch: return "epoch elements are sub-orbital";
    case sgp4_error_code::decayed: return "satellite has decayed (radius below 1 Earth radius)";
    case sgp4_error_code::not_finite: return "an epoch element is not a finite number";
    case sgp4_error_code::out_of_range: return "epoch inclination not in [0, pi] rad";
  }
  return "unknown";
}

/// The mean elements SGP4 starts from (what a TLE or an OMM message holds).
struct sgp4_elements {
  double epoch_days_since_1950;   ///< epoch [days since 1950 Jan 0.0 UTC]
  double bstar_per_earth_radius;  ///< drag term B* [1 / Earth radius]
  double inclination_rad;
  double raan_rad;
  double eccentricity;
  double arg_perigee_rad;
  double mean_anomaly_rad;
  double mean_motion_rad_s;  ///< Kozai mean motion [rad/s]

  static sgp4_elements from(const tle& t) noexcept {
    return {t.epoch_days_since_1950(),
            t.bstar_per_earth_radius,
            t.inclination_rad,
            t.raan_rad,
            t.eccentricity,
            t.arg_perigee_rad,
            t.mean_anomaly_rad,
            t.mean_motion_rad_s};
  }
};

/// The mean elements SGP4 starts from, of a GP element set (dipole/gp_elements.hpp), or the
/// element set's refusal (check(gp_elements): SGP4-XP, another theory, a catalogue number above
/// nine digits), named. The values are those sgp4_elements::from(tle) gives for the same TLE,
/// bit for bit (the epoch's days since 1950 round alike).
inline result<sgp4_elements, gp_error> sgp4_elements_of(const gp_elements& g) noexcept {
  if (const gp_error e = check(g); !e.ok()) return {{}, e};
  return {{g.epoch_days_since_1950(), g.bstar_per_earth_radius, g.inclination_rad, g.raan_rad,
           g.eccentricity, g.arg_perigee_rad, g.mean_anomaly_rad, g.mean_motion_rad_s},
          {}};
}

/// A TEME state.
struct teme_state {
  Vector3<double> position_m;
  Vector3<double> velocity_m_s;
};

/// The result of one propagation: the state when error.ok(), else the error (state zero).
using sgp4_result = result<teme_state, sgp4_error>;

namespace detail::sgp4 {

/// The constants of a gravity model in the theory's units ([HR80] section 12 lists ke, k2 =
/// J2/2, A30 = -J3, k4 = -3/8 J4 and aE; [V06] tabulates the WGS-72 and WGS-84 values).
struct gravity_constants {
  double earth_radius_km;  ///< aE, Earth's equatorial radius [km]
  double ke_er15_per_min;  ///< ke = sqrt(GM) [er^1.5 / min]
  double j2, j3, j4;       ///< zonal harmonics [1]
  double j3_over_j2() const noexcept { return j3 / j2; }
};

inline gravity_constants gravity_constants_of(sgp4_gravity g) noexcept {
  // WGS-72: GM = 398600.8 km^3/s^2, a = 6378.135 km; WGS-84: GM = 398600.5, a = 6378.137
  // (the values [V06] tabulates for SGP4); ke = 60 / sqrt(a^3 / GM).
  switch (g) {
    case sgp4_gravity::wgs72_old:
      return {6378.135, 0.0743669161, 0.001082616, -0.00000253881, -0.00000165597};
    case sgp4_gravity::wgs84:
      return {6378.137, 60.0 / std::sqrt(6378.137 * 6378.137 * 6378.137 / 398600.5),
              0.00108262998905, -0.00000253215306, -0.00000161098761};
    case sgp4_gravity::wgs72: break;
  }
  return {6378.135, 60.0 / std::sqrt(6378.135 * 6378.135 * 6378.135 / 398600.8), 0.001082616,
          -0.00000253881, -0.00000165597};
}

/// The original ("Brouwer", un-Kozai'd) mean motion n0'' and semi-major axis a0'' recovered
/// from the element set's Kozai mean motion ([HR80] section 6, the first six equations).
struct original_mean_motion {
  double mean_motion_rad_min;  ///< n0''
  double semi_major_axis_er;   ///< a0'' [er]
};

inline original_mean_motion recover_original_mean_motion(double kozai_mean_motion_rad_min,
                                                         double cos_i, double beta0_sq,
                                                         const gravity_constants& k) noexcept {
  const double beta0 = std::sqrt(beta0_sq);
  const double cos2_i = cos_i * cos_i;
  // a1 = (ke / n0)^(2/3)
  const double a1 = std::pow(k.ke_er15_per_min / kozai_mean_motion_rad_min, 2.0 / 3.0);
  // delta = (3/2) k2 (3 cos^2 i - 1) / (a^2 beta0^3), k2 = J2/2: the a-free factor is shared.
  const double j2_factor = 0.75 * k.j2 * (3.0 * cos2_i - 1.0) / (beta0 * beta0_sq);
  const double delta1 = j2_factor / (a1 * a1);
  // a0 = a1 (1 - delta1/3 - delta1^2 - (134/81) delta1^3)
  const double a0 =
      a1 * (1.0 - delta1 * delta1 - delta1 * (1.0 / 3.0 + 134.0 * delta1 * delta1 / 81.0));
  const double delta0 = j2_factor / (a0 * a0);
  // n0'' = n0 / (1 + delta0); a0'' from n0'' by Kepler's third law ([V06]: equal to
  // a0 / (1 - delta0) to the order of the theory, and what the verification set was made with).
  const double n0 = kozai_mean_motion_rad_min / (1.0 + delta0);
  return {n0, std::pow(k.ke_er15_per_min / n0, 2.0 / 3.0)};
}

/// The atmospheric density parameters of the drag model ([HR80] section 6: s = aE (1 + 78 km /
/// aE), (q0 - s)^4 with q0 = 120 km), lowered for low perigees as [V06] prescribes: perigee
/// height below 156 km gives s* = perigee - 78 km, below 98 km s* = 20 km.
struct density_parameters {
  double s_er;                  ///< s, radius of the density reference [er]
  double q0_minus_s_fourth_er;  ///< (q0 - s)^4 [er^4]
};

inline density_parameters density_parameters_for(double perigee_height_km,
                                                 double earth_radius_km) noexcept {
  constexpr double s_height_km = 78.0, q0_height_km = 120.0;
  if (perigee_height_km >= 156.0) {
    return {s_height_km / earth_radius_km + 1.0,
            std::pow((q0_height_km - s_height_km) / earth_radius_km, 4.0)};
  }
  const double s_star_km = perigee_height_km < 98.0 ? 20.0 : perigee_height_km - s_height_km;
  return {s_star_km / earth_radius_km + 1.0,
          std::pow((q0_height_km - s_star_km) / earth_radius_km, 4.0)};
}

/// The functions of the inclination the periodics use ([HR80] section 6, theta = cos i), and the
/// J3 long-period coefficients. Built at the epoch inclination, and for SDP4 again at the
/// inclination perturbed by the Sun and Moon.
struct inclination_functions {
  double sin_i, cos_i;
  double three_cos2_minus_1;  ///< 3 theta^2 - 1
  double one_minus_cos2;      ///< 1 - theta^2
  double seven_cos2_minus_1;  ///< 7 theta^2 - 1
  /// Coefficient of 1/(a beta^2) in a_yNL: A30 sin i / (4 k2 a_E) = -J3/J2 sin i / 2.
  double long_period_ay;
  /// Coefficient of a_xN/(a beta^2) in L_L: that of a_yNL times (3 + 5 theta) / (2 (1 + theta)),
  /// with 1 + theta kept from zero (1.5e-12) for i -> 180 deg ([V06]).
  double long_period_l;
};

inline inclination_functions inclination_functions_at(double sin_i, double cos_i,
                                                      double j3_over_j2) noexcept {
  const double cos2 = cos_i * cos_i;
  const double one_plus_cos = std::fabs(cos_i + 1.0) > 1.5e-12 ? 1.0 + cos_i : 1.5e-12;
  return {sin_i,
          cos_i,
          3.0 * cos2 - 1.0,
          1.0 - cos2,
          7.0 * cos2 - 1.0,
          -0.5 * j3_over_j2 * sin_i,
          -0.25 * j3_over_j2 * sin_i * (3.0 + 5.0 * cos_i) / one_plus_cos};
}

/// The drag coefficients of [HR80] section 6 (C1..C5, D2..D4) and the coefficients of the
/// secular drag update built from them.
struct drag_coefficients {
  double C1 = 0, C4 = 0, C5 = 0;
  double D2 = 0, D3 = 0, D4 = 0;
  double eta = 0;  ///< eta = a0'' e0 xi
  /// Mean longitude's drag polynomial: (3/2) C1 t^2 + (D2 + 2 C1^2) t^3 + ... t^5.
  double mean_longitude_t2 = 0, mean_longitude_t3 = 0, mean_longitude_t4 = 0, mean_longitude_t5 = 0;
  double arg_perigee_rate = 0;    ///< B* C3 cos(omega0), the drag rate of omega [1/min]
  double mean_anomaly_scale = 0;  ///< -(2/3) (q0 - s)^4 B* xi^4 / (e0 eta), the delta M factor
  double node_t2 = 0;             ///< -(21/2) n0'' k2 theta / (a0''^2 beta0^2) C1: Omega's t^2 term
  double epoch_eta_cos_m_cubed = 0;  ///< (1 + eta cos M0)^3
  double sin_m0 = 0;                 ///< sin M0
  /// Perigee below 220 km (and every deep-space orbit): the D2..D4, C5 and delta omega/delta M
  /// terms are dropped ([HR80] section 6, last paragraph).
  bool truncated = false;
};

/// The secular rates of M, omega and Omega from J2 (to second order) and J4 ([HR80] section 6,
/// the Mdot, omegadot and Omegadot equations).
struct secular_rates {
  double mean_anomaly = 0;      ///< Mdot [rad/min] (including n0'')
  double arg_perigee = 0;       ///< omegadot [rad/min]
  double node = 0;              ///< Omegadot [rad/min]
  double node_first_order = 0;  ///< -3 k2 n0'' theta / (a0''^2 beta0^4), the J2 first-order part
};

inline secular_rates secular_rates_of(double n0, double p0_sq_inv, double beta0, double cos_i,
                                      const gravity_constants& k) noexcept {
  const double cos2 = cos_i * cos_i;
  const double cos4 = cos2 * cos2;
  // 3 k2 n0'' / p0^2 (k2 = J2/2), its second-order companion 3 k2^2 n0'' / p0^4 and the J4
  // factor -(15/32) J4 n0'' / p0^4, p0 = a0'' beta0^2.
  const double j2_first_order = 1.5 * k.j2 * p0_sq_inv * n0;
  const double j2_second_order = 0.5 * j2_first_order * k.j2 * p0_sq_inv;
  const double j4_term = -0.46875 * k.j4 * p0_sq_inv * p0_sq_inv * n0;
  secular_rates out;
  const double three_cos2_minus_1 = -(1.0 - 5.0 * cos2) - cos2 - cos2;
  out.mean_anomaly = n0 + 0.5 * j2_first_order * beta0 * three_cos2_minus_1 +
                     0.0625 * j2_second_order * beta0 * (13.0 - 78.0 * cos2 + 137.0 * cos4);
  out.arg_perigee = -0.5 * j2_first_order * (1.0 - 5.0 * cos2) +
                    0.0625 * j2_second_order * (7.0 - 114.0 * cos2 + 395.0 * cos4) +
                    j4_term * (3.0 - 36.0 * cos2 + 49.0 * cos4);
  out.node_first_order = -j2_first_order * cos_i;
  out.node =
      out.node_first_order +
      (0.5 * j2_second_order * (4.0 - 19.0 * cos2) + 2.0 * j4_term * (3.0 - 7.0 * cos2)) * cos_i;
  return out;
}

}  // namespace detail::sgp4

struct sgp4_batch_access;  // dipole/sgp4_batch.hpp: the lane kernel reads the derived constants

/// An SGP4/SDP4 propagator initialised from one element set. It holds the derived constants
/// only: propagate_s() is const, reentrant and independent of earlier calls.
template <class S = double>
class basic_sgp4 {
  static_assert(std::is_same_v<S, double>,
                "dipole::basic_sgp4 is double only: rounding a TLE's elements to float alone "
                "moves a LEO satellite by ~20 m within a day, float seconds since epoch by "
                "~12 m more, before any float arithmetic (docs/sgp4.md)");

 public:
  explicit basic_sgp4(const sgp4_elements& el, const sgp4_options& options = {}) noexcept {
    init(el, options);
  }
  explicit basic_sgp4(const tle& t, const sgp4_options& options = {}) noexcept
      : basic_sgp4(sgp4_elements::from(t), options) {}

  /// The state at seconds_since_epoch [s] (may be negative), or the SGP4 error at that time.
  /// seconds_since_epoch(gp_elements, instant) (dipole/gp_elements.hpp) gives the time from an
  /// instant, in UTC days as the theory counts them.
  sgp4_result propagate_s(double seconds_since_epoch) const noexcept {
    return propagate_minutes(seconds_since_epoch / 60.0);
  }

  /// The same in the theory's own time argument, minutes since epoch (the unit of the
  /// verification set's listings).
  sgp4_result propagate_minutes(double minutes_since_epoch) const noexcept;

  /// An error in the epoch elements (code 1 for e outside [0, 1), 2 for n <= 0, 7 for a
  /// non-finite element, 8 for i outside [0, pi]), found before any propagation;
  /// propagate_s() then returns it at every time.
  const sgp4_error& initial_error() const noexcept { return initial_error_; }

  /// True for SDP4 (period >= 225 min).
  bool deep_space() const noexcept { return deep_space_; }
  /// True for SDP4 in the 12-hour or the 24-hour resonance ([HR80] section 10).
  bool deep_resonance() const noexcept {
    return deep_space_ && deep_.kind != detail::sgp4::resonance::none;
  }
  /// Original (un-Kozai'd) mean motion n0'' at epoch [rad/s] ([HR80] section 6).
  double mean_motion_unkozai_rad_s() const noexcept { return mean_motion_unkozai_rad_min_ / 60.0; }
  const sgp4_options& options() const noexcept { return options_; }

 private:
  friend struct sgp4_batch_access;
  void init(const sgp4_elements& el, const sgp4_options& options) noexcept;

  sgp4_options options_;
  detail::sgp4::gravity_constants gravity_{};
  sgp4_error initial_error_;
  // Epoch mean elements [rad], B* [1/er] and n0'' [rad/min].
  double eccentricity0_ = 0, inclination0_ = 0, node0_ = 0, arg_perigee0_ = 0;
  double mean_anomaly0_ = 0, bstar_ = 0;
  double mean_motion_unkozai_rad_min_ = 0;
  double sidereal_angle_at_epoch_ = 0;  ///< theta_G at epoch [rad], by mode
  /// (ke / n0'')^(2/3) [er], as propagate_minutes computes it for a near-Earth set: for the
  /// fast batch (dipole/sgp4_batch.hpp), which has no pow of its own.
  double axis_without_drag_er_ = 0;
  bool deep_space_ = false;
  detail::sgp4::secular_rates rates_{};
  detail::sgp4::drag_coefficients drag_{};
  detail::sgp4::inclination_functions epoch_inclination_{};
  detail::sgp4::lunar_solar_periodic_coefficients lunar_solar_{};
  detail::sgp4::deep_space_secular deep_{};
};

using sgp4 = basic_sgp4<double>;

template <class S>
void basic_sgp4<S>::init(const sgp4_elements& el, const sgp4_options& options) noexcept {
  namespace ds = detail::sgp4;
  options_ = options;
  gravity_ = ds::gravity_constants_of(options.gravity);
  const ds::gravity_constants& k = gravity_;

  // Elements the theory does not define: refused by name before anything is computed from them.
  const struct {
    const char* name;
    double value;
  } fields[] = {{"epoch_days_since_1950", el.epoch_days_since_1950},
                {"bstar_per_earth_radius", el.bstar_per_earth_radius},
                {"inclination_rad", el.inclination_rad},
                {"raan_rad", el.raan_rad},
                {"eccentricity", el.eccentricity},
                {"arg_perigee_rad", el.arg_perigee_rad},
                {"mean_anomaly_rad", el.mean_anomaly_rad},
                {"mean_motion_rad_s", el.mean_motion_rad_s}};
  for (const auto& f : fields) {
    if (!std::isfinite(f.value)) {
      initial_error_ = {sgp4_error_code::not_finite, f.value, f.name};
      return;
    }
  }
  if (!(el.inclination_rad >= 0.0 && el.inclination_rad <= static_cast<double>(constants::pi))) {
    initial_error_ = {sgp4_error_code::out_of_range, el.inclination_rad, "inclination_rad"};
    return;
  }

  eccentricity0_ = el.eccentricity;
  inclination0_ = el.inclination_rad;
  node0_ = el.raan_rad;
  arg_perigee0_ = el.arg_perigee_rad;
  mean_anomaly0_ = el.mean_anomaly_rad;
  bstar_ = el.bstar_per_earth_radius;
  const double kozai_mean_motion_rad_min = el.mean_motion_rad_s * 60.0;
  if (!(kozai_mean_motion_rad_min > 0.0)) {
    initial_error_ = {sgp4_error_code::mean_motion, el.mean_motion_rad_s, "mean_motion_rad_s"};
    return;
  }
  if (!(eccentricity0_ >= 0.0 && eccentricity0_ < 1.0)) {
    initial_error_ = {sgp4_error_code::mean_elements, eccentricity0_, "eccentricity"};
    return;
  }

  // --- [HR80] section 6: original mean motion and semi-major axis (a1, delta1, a0, delta0,
  // n0'', a0'').
  const double e0 = eccentricity0_;
  const double beta0_sq = 1.0 - e0 * e0;  // beta0^2 = 1 - e0^2
  const double beta0 = std::sqrt(beta0_sq);
  const double cos_i0 = std::cos(inclination0_);  // theta
  const double sin_i0 = std::sin(inclination0_);
  const ds::original_mean_motion original =
      ds::recover_original_mean_motion(kozai_mean_motion_rad_min, cos_i0, beta0_sq, k);
  const double n0 = original.mean_motion_rad_min;
  const double a0 = original.semi_major_axis_er;
  mean_motion_unkozai_rad_min_ = n0;
  const double semi_latus_rectum0_er = a0 * beta0_sq;  // p0 = a0'' beta0^2
  const double p0_sq_inv = 1.0 / (semi_latus_rectum0_er * semi_latus_rectum0_er);
  epoch_inclination_ = ds::inclination_functions_at(sin_i0, cos_i0, k.j3_over_j2());
  // The epoch's 3 theta^2 - 1, in the rounding the verification set was made with.
  const double cos2_i0 = cos_i0 * cos_i0;
  epoch_inclination_.three_cos2_minus_1 = -(1.0 - 5.0 * cos2_i0) - cos2_i0 - cos2_i0;
  const double three_cos2_minus_1 = epoch_inclination_.three_cos2_minus_1;

  // Greenwich sidereal angle at epoch (for the deep-space resonance phase), by mode: IAU-82
  // GMST of the epoch's UT1 ~ UTC ('improved'), or the AFSPC code's 1970-based angle.
  sidereal_angle_at_epoch_ = options.mode == sgp4_mode::afspc
                                 ? ds::afspc_sidereal_angle(el.epoch_days_since_1950)
                                 : gmst82(julian_date{2433281.5, el.epoch_days_since_1950});

  // --- [HR80] section 6: s and (q0 - s)^4 from the perigee height ([V06] for low perigees).
  const double perigee_radius_er = a0 * (1.0 - e0);
  const double perigee_height_km = (perigee_radius_er - 1.0) * k.earth_radius_km;
  const ds::density_parameters density =
      ds::density_parameters_for(perigee_height_km, k.earth_radius_km);
  drag_.truncated = perigee_radius_er < 220.0 / k.earth_radius_km + 1.0;

  // --- [HR80] section 6: xi, eta and the drag coefficients C1..C5.
  const double xi = 1.0 / (a0 - density.s_er);  // xi = 1 / (a0'' - s)
  const double eta = a0 * e0 * xi;              // eta = a0'' e0 xi
  drag_.eta = eta;
  const double eta_sq = eta * eta;
  const double e0_eta = e0 * eta;
  const double one_minus_eta_sq = std::fabs(1.0 - eta_sq);
  const double q0s4_xi4 = density.q0_minus_s_fourth_er * std::pow(xi, 4.0);  // (q0-s)^4 xi^4
  const double q0s4_xi4_psi = q0s4_xi4 / std::pow(one_minus_eta_sq, 3.5);    // ... (1-eta^2)^-7/2
  // C2 = (q0-s)^4 xi^4 n0'' (1-eta^2)^(-7/2) [a0'' (1 + 3/2 eta^2 + 4 e0 eta + e0 eta^3)
  //      + 3/2 k2 xi / (1-eta^2) (-1/2 + 3/2 theta^2) (8 + 24 eta^2 + 3 eta^4)]
  const double C2 = q0s4_xi4_psi * n0 *
                    (a0 * (1.0 + 1.5 * eta_sq + e0_eta * (4.0 + eta_sq)) +
                     0.375 * k.j2 * xi / one_minus_eta_sq * three_cos2_minus_1 *
                         (8.0 + 3.0 * eta_sq * (8.0 + eta_sq)));
  drag_.C1 = bstar_ * C2;  // C1 = B* C2
  // C3 = (q0-s)^4 xi^5 A30 n0'' aE sin i0 / (k2 e0): carries 1/e0, dropped for e0 <= 1e-4 ([V06]).
  const double C3 = e0 > 1.0e-4 ? -2.0 * q0s4_xi4 * xi * k.j3_over_j2() * n0 * sin_i0 / e0 : 0.0;
  // C4 = 2 n0'' (q0-s)^4 xi^4 a0'' beta0^2 (1-eta^2)^(-7/2) ([2 eta (1 + e0 eta) + e0/2 + eta^3/2]
  //      - 2 k2 xi / (a0'' (1-eta^2)) [3 (1 - 3 theta^2) (1 + 3/2 eta^2 - 2 e0 eta - e0 eta^3/2)
  //      + 3/4 (1 - theta^2) (2 eta^2 - e0 eta - e0 eta^3) cos 2 omega0])
  drag_.C4 =
      2.0 * n0 * q0s4_xi4_psi * a0 * beta0_sq *
      (eta * (2.0 + 0.5 * eta_sq) + e0 * (0.5 + 2.0 * eta_sq) -
       k.j2 * xi / (a0 * one_minus_eta_sq) *
           (-3.0 * three_cos2_minus_1 * (1.0 - 2.0 * e0_eta + eta_sq * (1.5 - 0.5 * e0_eta)) +
            0.75 * epoch_inclination_.one_minus_cos2 * (2.0 * eta_sq - e0_eta * (1.0 + eta_sq)) *
                std::cos(2.0 * arg_perigee0_)));
  // C5 = 2 (q0-s)^4 xi^4 a0'' beta0^2 (1-eta^2)^(-7/2) [1 + 11/4 eta (eta + e0) + e0 eta^3]
  drag_.C5 =
      2.0 * q0s4_xi4_psi * a0 * beta0_sq * (1.0 + 2.75 * (eta_sq + e0_eta) + e0_eta * eta_sq);

  // --- [HR80] section 6: secular rates of M, omega and Omega.
  rates_ = ds::secular_rates_of(n0, p0_sq_inv, beta0, cos_i0, k);

  // --- [HR80] section 6: coefficients of the secular drag update.
  drag_.arg_perigee_rate = bstar_ * C3 * std::cos(arg_perigee0_);  // delta omega = this x t
  drag_.mean_anomaly_scale = e0 > 1.0e-4 ? -2.0 / 3.0 * q0s4_xi4 * bstar_ / e0_eta : 0.0;
  // Omega's t^2 term: -(21/2) (n0'' k2 theta / (a0''^2 beta0^2)) C1 = (7/2) beta0^2 x (the
  // first-order J2 node rate) x C1.
  drag_.node_t2 = 3.5 * beta0_sq * rates_.node_first_order * drag_.C1;
  drag_.mean_longitude_t2 = 1.5 * drag_.C1;
  const double epoch_eta_cos_m = 1.0 + eta * std::cos(mean_anomaly0_);
  drag_.epoch_eta_cos_m_cubed = epoch_eta_cos_m * epoch_eta_cos_m * epoch_eta_cos_m;
  drag_.sin_m0 = std::sin(mean_anomaly0_);

  axis_without_drag_er_ = std::pow(k.ke_er15_per_min / n0, 2.0 / 3.0);

  // --- [HR80] section 10 (DEEP), for periods of 225 min and more.
  constexpr double turn = static_cast<double>(constants::two_pi);
  if (turn / n0 >= 225.0) {
    deep_space_ = true;
    drag_.truncated = true;
    const ds::lunar_solar_coefficients c = ds::lunar_solar_coefficients_at_epoch(
        el.epoch_days_since_1950, e0, arg_perigee0_, inclination0_, node0_, n0);
    lunar_solar_ = c.periodic;
    const ds::near_earth_epoch_state in{sidereal_angle_at_epoch_,
                                        e0,
                                        inclination0_,
                                        node0_,
                                        arg_perigee0_,
                                        mean_anomaly0_,
                                        n0,
                                        rates_.mean_anomaly,
                                        rates_.node,
                                        rates_.arg_perigee + rates_.node,
                                        k.ke_er15_per_min};
    deep_ = ds::deep_space_secular_and_resonance(c, in);
  }

  // --- [HR80] section 6: D2..D4 and the t^3..t^5 coefficients of the semi-major axis and mean
  // longitude, for perigees of 220 km and more only.
  if (!drag_.truncated) {
    const double C1 = drag_.C1;
    const double C1_sq = C1 * C1;
    const double s = density.s_er;
    drag_.D2 = 4.0 * a0 * xi * C1_sq;                        // D2 = 4 a0'' xi C1^2
    const double d2_xi_c1_third = drag_.D2 * xi * C1 / 3.0;  // (4/3) a0'' xi^2 C1^3
    drag_.D3 = (17.0 * a0 + s) * d2_xi_c1_third;             // D3 = (4/3) a0'' xi^2 (17 a + s) C1^3
    // D4 = (2/3) a0'' xi^3 (221 a0'' + 31 s) C1^4
    drag_.D4 = 0.5 * d2_xi_c1_third * a0 * xi * (221.0 * a0 + 31.0 * s) * C1;
    drag_.mean_longitude_t3 = drag_.D2 + 2.0 * C1_sq;
    drag_.mean_longitude_t4 = 0.25 * (3.0 * drag_.D3 + C1 * (12.0 * drag_.D2 + 10.0 * C1_sq));
    drag_.mean_longitude_t5 =
        0.2 * (3.0 * drag_.D4 + 12.0 * C1 * drag_.D3 + 6.0 * drag_.D2 * drag_.D2 +
               15.0 * C1_sq * (2.0 * drag_.D2 + C1_sq));
  }
}

template <class S>
sgp4_result basic_sgp4<S>::propagate_minutes(double t) const noexcept {
  namespace ds = detail::sgp4;
  constexpr double turn = static_cast<double>(constants::two_pi);
  constexpr double half_turn = static_cast<double>(constants::pi);
  sgp4_result out{{Vector3<double>::Zero(), Vector3<double>::Zero()}, initial_error_};
  if (!initial_error_.ok()) return out;
  const ds::gravity_constants& k = gravity_;
  const double earth_radius_m = k.earth_radius_km * 1000.0;
  const double n0 = mean_motion_unkozai_rad_min_;

  // --- Secular gravity ([HR80] section 6: M_DF, omega_DF, Omega_DF).
  const double mean_anomaly_df = mean_anomaly0_ + rates_.mean_anomaly * t;
  const double arg_perigee_df = arg_perigee0_ + rates_.arg_perigee * t;
  const double node_df = node0_ + rates_.node * t;
  ds::mean_elements m{eccentricity0_, inclination0_, 0.0, arg_perigee_df, mean_anomaly_df};

  // --- Secular drag ([HR80] section 6: delta omega, delta M, M_p, omega, Omega, e, a, IL).
  const double t2 = t * t;
  m.node = node_df + drag_.node_t2 * t2;
  double axis_factor = 1.0 - drag_.C1 * t;           // a = a0'' (this)^2
  double eccentricity_drop = bstar_ * drag_.C4 * t;  // e = e0 - (this)
  double mean_longitude_drag =
      drag_.mean_longitude_t2 * t2;  // IL = M_p + omega + Omega + n0'' (this)
  if (!drag_.truncated) {
    const double delta_arg_perigee = drag_.arg_perigee_rate * t;
    const double eta_cos_m = 1.0 + drag_.eta * std::cos(mean_anomaly_df);
    const double delta_mean_anomaly =
        drag_.mean_anomaly_scale *
        (eta_cos_m * eta_cos_m * eta_cos_m - drag_.epoch_eta_cos_m_cubed);
    const double delta = delta_arg_perigee + delta_mean_anomaly;
    m.mean_anomaly = mean_anomaly_df + delta;  // M_p
    m.arg_perigee = arg_perigee_df - delta;
    const double t3 = t2 * t;
    const double t4 = t3 * t;
    axis_factor = axis_factor - drag_.D2 * t2 - drag_.D3 * t3 - drag_.D4 * t4;
    eccentricity_drop =
        eccentricity_drop + bstar_ * drag_.C5 * (std::sin(m.mean_anomaly) - drag_.sin_m0);
    mean_longitude_drag = mean_longitude_drag + drag_.mean_longitude_t3 * t3 +
                          t4 * (drag_.mean_longitude_t4 + t * drag_.mean_longitude_t5);
  }
  // --- [HR80] section 10 DPSEC: lunar-solar secular rates and the resonance integration.
  double mean_motion = n0;
  if (deep_space_) {
    ds::apply_deep_space_secular(deep_, sidereal_angle_at_epoch_, arg_perigee0_, rates_.arg_perigee,
                                 n0, t, m, mean_motion);
  }
  if (mean_motion <= 0.0) {
    out.error = {sgp4_error_code::mean_motion, mean_motion / 60.0, ""};
    return out;
  }
  m.eccentricity -= eccentricity_drop;
  // Error 1: mean eccentricity out of range ([V06]; the a < 0.95 test of older versions is
  // not applied, as in the revised code: decay is caught by code 6 below). Tested before a
  // and n, which it does not use: a decayed set's times skip the two pow calls.
  if (m.eccentricity >= 1.0 || m.eccentricity < -0.001) {
    out.error = {sgp4_error_code::mean_elements, m.eccentricity, ""};
    return out;
  }
  const double semi_major_axis_er =
      std::pow(k.ke_er15_per_min / mean_motion, 2.0 / 3.0) * axis_factor * axis_factor;
  mean_motion = k.ke_er15_per_min / std::pow(semi_major_axis_er, 1.5);  // n = ke / a^(3/2)
  if (m.eccentricity < 1.0e-6) m.eccentricity = 1.0e-6;
  m.mean_anomaly += n0 * mean_longitude_drag;
  // The angles reduced to one turn, through the mean longitude M + omega + Omega.
  double mean_longitude = m.mean_anomaly + m.arg_perigee + m.node;
  m.node = std::fmod(m.node, turn);
  m.arg_perigee = std::fmod(m.arg_perigee, turn);
  mean_longitude = std::fmod(mean_longitude, turn);
  m.mean_anomaly = std::fmod(mean_longitude - m.arg_perigee - m.node, turn);

  // --- [HR80] section 10 DPPER: lunar-solar long-period periodics, and the periodics'
  // inclination functions at the perturbed inclination.
  ds::inclination_functions inc = epoch_inclination_;
  if (deep_space_) {
    ds::add_lunar_solar_periodics(lunar_solar_, t, options_.mode == sgp4_mode::afspc, m);
    if (m.inclination < 0.0) {  // a retrograde crossing of i = 0: flip the orbit's description
      m.inclination = -m.inclination;
      m.node += half_turn;
      m.arg_perigee -= half_turn;
    }
    if (m.eccentricity < 0.0 || m.eccentricity > 1.0) {
      out.error = {sgp4_error_code::perturbed_eccentricity, m.eccentricity, ""};
      return out;
    }
    inc = ds::inclination_functions_at(std::sin(m.inclination), std::cos(m.inclination),
                                       k.j3_over_j2());
  }

  // --- [HR80] section 6: long-period periodics (J3) in a_xN = e cos omega, a_yN = e sin omega.
  const double a_xN = m.eccentricity * std::cos(m.arg_perigee);
  const double inv_a_beta_sq = 1.0 / (semi_major_axis_er * (1.0 - m.eccentricity * m.eccentricity));
  const double a_yN = m.eccentricity * std::sin(m.arg_perigee) + inv_a_beta_sq * inc.long_period_ay;
  const double mean_longitude_lp =  // L_T = IL + L_L
      m.mean_anomaly + m.arg_perigee + m.node + inv_a_beta_sq * inc.long_period_l * a_xN;

  // --- [HR80] section 6: Kepler's equation for E + omega, U = L_T - Omega, solved by Newton
  // steps (E+w)_{i+1} = (E+w)_i + Delta, Delta = (U - a_yN cos + a_xN sin - (E+w)_i) /
  // (1 - a_yN sin - a_xN cos), each limited to 0.95 rad, at most 10 ([V06]).
  const double kepler_u = std::fmod(mean_longitude_lp - m.node, turn);
  double eccentric_anomaly_plus_perigee = kepler_u;
  double sin_epw = 0, cos_epw = 0;
  for (int iteration = 0; iteration < 10; ++iteration) {
    sin_epw = std::sin(eccentric_anomaly_plus_perigee);
    cos_epw = std::cos(eccentric_anomaly_plus_perigee);
    double newton_step = 1.0 - cos_epw * a_xN - sin_epw * a_yN;
    newton_step =
        (kepler_u - a_yN * cos_epw + a_xN * sin_epw - eccentric_anomaly_plus_perigee) / newton_step;
    if (std::fabs(newton_step) >= 0.95) newton_step = newton_step > 0.0 ? 0.95 : -0.95;
    eccentric_anomaly_plus_perigee += newton_step;
    if (std::fabs(newton_step) < 1.0e-12) break;
  }

  // --- [HR80] section 6: the osculating quantities before the short-period periodics.
  const double e_cos_E = a_xN * cos_epw + a_yN * sin_epw;
  const double e_sin_E = a_xN * sin_epw - a_yN * cos_epw;
  const double e_L_sq = a_xN * a_xN + a_yN * a_yN;
  const double semi_latus_rectum_er = semi_major_axis_er * (1.0 - e_L_sq);  // p_L
  if (semi_latus_rectum_er < 0.0) {
    out.error = {sgp4_error_code::semi_latus_rectum, semi_latus_rectum_er * earth_radius_m, ""};
    return out;
  }
  const double radius_er = semi_major_axis_er * (1.0 - e_cos_E);  // r = a (1 - e cos E)
  const double radial_velocity = std::sqrt(semi_major_axis_er) * e_sin_E / radius_er;  // rdot / ke
  const double transverse_velocity = std::sqrt(semi_latus_rectum_er) / radius_er;  // r fdot / ke
  const double beta_L = std::sqrt(1.0 - e_L_sq);
  const double e_sin_E_over = e_sin_E / (1.0 + beta_L);
  const double sin_u = semi_major_axis_er / radius_er * (sin_epw - a_yN - a_xN * e_sin_E_over);
  const double cos_u = semi_major_axis_er / radius_er * (cos_epw - a_xN + a_yN * e_sin_E_over);
  const double argument_of_latitude = std::atan2(sin_u, cos_u);  // u
  const double sin_2u = (cos_u + cos_u) * sin_u;
  const double cos_2u = 1.0 - 2.0 * sin_u * sin_u;

  // --- [HR80] section 6: short-period periodics (J2): Delta r, Delta u, Delta Omega, Delta i,
  // Delta rdot, Delta r fdot, with k2 / p_L and k2 / p_L^2.
  const double inv_p = 1.0 / semi_latus_rectum_er;
  const double k2_over_p = 0.5 * k.j2 * inv_p;
  const double k2_over_p_sq = k2_over_p * inv_p;
  const double radius_k = radius_er * (1.0 - 1.5 * k2_over_p_sq * beta_L * inc.three_cos2_minus_1) +
                          0.5 * k2_over_p * inc.one_minus_cos2 * cos_2u;
  const double argument_of_latitude_k =
      argument_of_latitude - 0.25 * k2_over_p_sq * inc.seven_cos2_minus_1 * sin_2u;
  const double node_k = m.node + 1.5 * k2_over_p_sq * inc.cos_i * sin_2u;
  const double inclination_k = m.inclination + 1.5 * k2_over_p_sq * inc.cos_i * inc.sin_i * cos_2u;
  const double radial_velocity_k =
      radial_velocity - mean_motion * k2_over_p * inc.one_minus_cos2 * sin_2u / k.ke_er15_per_min;
  const double transverse_velocity_k =
      transverse_velocity + mean_motion * k2_over_p *
                                (inc.one_minus_cos2 * cos_2u + 1.5 * inc.three_cos2_minus_1) /
                                k.ke_er15_per_min;

  // --- [HR80] section 6: unit vectors. M = (-sin Omega cos i, cos Omega cos i, sin i),
  // N = (cos Omega, sin Omega, 0); U = M sin u + N cos u (radial), V = M cos u - N sin u.
  const double sin_uk = std::sin(argument_of_latitude_k), cos_uk = std::cos(argument_of_latitude_k);
  const double sin_node = std::sin(node_k), cos_node = std::cos(node_k);
  const double sin_ik = std::sin(inclination_k), cos_ik = std::cos(inclination_k);
  const double m_x = -sin_node * cos_ik;
  const double m_y = cos_node * cos_ik;
  const Vector3<double> radial(m_x * sin_uk + cos_node * cos_uk, m_y * sin_uk + sin_node * cos_uk,
                               sin_ik * sin_uk);
  const Vector3<double> transverse(m_x * cos_uk - cos_node * sin_uk,
                                   m_y * cos_uk - sin_node * sin_uk, sin_ik * cos_uk);

  if (radius_k < 1.0) {
    out.error = {sgp4_error_code::decayed, radius_k * earth_radius_m, ""};
    return out;
  }
  // r = r_k U; rdot = rdot_k U + (r fdot)_k V, in er and er/min x ke, then SI.
  const double speed_m_s = earth_radius_m * k.ke_er15_per_min / 60.0;
  out.value.position_m = (radius_k * earth_radius_m) * radial;
  out.value.velocity_m_s =
      speed_m_s * (radial_velocity_k * radial + transverse_velocity_k * transverse);
  return out;
}

}  // namespace dipole
