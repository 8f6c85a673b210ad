#pragma once
// SDP4's deep-space part (orbits of period >= 225 min): the lunar and solar perturbation
// coefficients, their secular rates and long-period periodics (with the Lyddane form at small
// inclination), the 12-hour and 24-hour resonance terms and their integrator, and the AFSPC
// sidereal angle. Internal to dipole/sgp4.hpp.
//
// References:
//   [HR80] Hoots & Roehrich, Spacetrack Report #3, 1980, section 10 (DEEP: its entries DPINIT,
//          DPSEC, DPPER) and the equations it gives for the third-body and resonance terms;
//   [V06]  Vallado, Crawford, Hujsak & Kelso, "Revisiting Spacetrack Report #3", AIAA 2006-6753,
//          sections on the deep-space corrections (Lyddane choice, integrator restart, the
//          inclination test of the node rate) and appendix B;
//   [K66]  W. M. Kaula, "Theory of Satellite Geodesy", 1966: the notation F_lmp(i), G_lpq(e) of
//          the resonance terms.
// Units inside: Earth radii (er), minutes, radians (the theory's own units).

#include <cmath>

#include "dipole/constants.hpp"

namespace dipole::detail::sgp4 {

// --- The perturbing bodies -------------------------------------------------------------------

/// A perturbing body's mean orbit as SDP4 models it ([HR80] section 10 constants).
struct perturber {
  double eccentricity;         ///< e of the Sun's (Earth's) or the Moon's mean orbit [1]
  double strength;             ///< the body's perturbation strength factor [rad/min]
  double mean_motion_rad_min;  ///< n of the body's mean anomaly [rad/min]
};
inline constexpr perturber sun{0.01675, 2.9864797e-6, 1.19459e-5};
inline constexpr perturber moon{0.05490, 4.7968065e-7, 1.5835218e-4};

/// The ecliptic's obliquity (sin, cos) and the Sun's argument of perigee from the equinox
/// (cos, sin), as [HR80] section 10 fixes them.
inline constexpr double sin_obliquity = 0.39785416, cos_obliquity = 0.91744867;
inline constexpr double cos_sun_arg_perigee = 0.1945905, sin_sun_arg_perigee = -0.98088458;

/// The Earth's rotation rate [rad/min] of the resonance terms' sidereal angle.
inline constexpr double earth_rate_rad_min = 4.37526908801129966e-3;

/// The orientation of a perturber's orbit with respect to the satellite's: its argument of
/// perigee g, its inclination I to the reference plane and the offset h of its node from the
/// satellite's node (cos and sin of each).
struct perturber_orientation {
  double cos_g, sin_g, cos_I, sin_I, cos_h, sin_h;
};

/// Direction cosines between the perturber's perigee direction P (and Q, 90 deg ahead in its
/// orbit) and the satellite's axes: the node direction N, M (in the orbit plane, 90 deg past the
/// node), the orbit normal W, the perigee direction Ps and Qs (90 deg past the perigee).
/// [HR80] section 10 calls these a1..a6 and X1..X8.
struct perturber_direction_cosines {
  double P_N, P_M, Q_N, Q_M, P_W, Q_W;                // a1, a2, a3, a4, a5, a6
  double P_Ps, Q_Ps, P_Qs, Q_Qs;                      // X1, X2, X3, X4
  double P_W_sin_w, Q_W_sin_w, P_W_cos_w, Q_W_cos_w;  // X5, X6, X7, X8
};

inline perturber_direction_cosines direction_cosines(const perturber_orientation& o, double sin_i,
                                                     double cos_i, double sin_w,
                                                     double cos_w) noexcept {
  // The perturber's P and Q on the satellite's node direction N and on the equatorial direction
  // E (90 deg past N) and the pole Z, then turned by the satellite's inclination.
  const double P_N = o.cos_g * o.cos_h + o.sin_g * o.cos_I * o.sin_h;
  const double Q_N = -o.sin_g * o.cos_h + o.cos_g * o.cos_I * o.sin_h;
  const double P_E = -o.cos_g * o.sin_h + o.sin_g * o.cos_I * o.cos_h;
  const double P_Z = o.sin_g * o.sin_I;
  const double Q_E = o.sin_g * o.sin_h + o.cos_g * o.cos_I * o.cos_h;
  const double Q_Z = o.cos_g * o.sin_I;
  perturber_direction_cosines d{};
  d.P_N = P_N;
  d.Q_N = Q_N;
  d.P_M = cos_i * P_E + sin_i * P_Z;
  d.Q_M = cos_i * Q_E + sin_i * Q_Z;
  d.P_W = -sin_i * P_E + cos_i * P_Z;
  d.Q_W = -sin_i * Q_E + cos_i * Q_Z;
  // ... then by the satellite's argument of perigee.
  d.P_Ps = d.P_N * cos_w + d.P_M * sin_w;
  d.Q_Ps = d.Q_N * cos_w + d.Q_M * sin_w;
  d.P_Qs = -d.P_N * sin_w + d.P_M * cos_w;
  d.Q_Qs = -d.Q_N * sin_w + d.Q_M * cos_w;
  d.P_W_sin_w = d.P_W * sin_w;
  d.Q_W_sin_w = d.Q_W * sin_w;
  d.P_W_cos_w = d.P_W * cos_w;
  d.Q_W_cos_w = d.Q_W * cos_w;
  return d;
}

/// The coefficients Z_jk of the averaged third-body potential, quadratic in the direction
/// cosines ([HR80] section 10, Z1..Z33), and the scale factors of its rates.
struct third_body_terms {
  double Z1, Z2, Z3, Z11, Z12, Z13, Z21, Z22, Z23, Z31, Z32, Z33;
  double e_scale;        ///< S1 = -15 e S4: of the eccentricity rate
  double i_node_scale;   ///< S2 = -S3 / (2 beta): of the inclination and node rates
  double m_scale;        ///< S3 = C1 / n: of the mean anomaly rate
  double perigee_scale;  ///< S4 = S3 beta: of the perigee rate
  double e_secular;      ///< S5 = X1 X3 + X2 X4
  double e_periodic_f2;  ///< S6 = X2 X3 + X1 X4
  double e_periodic_f3;  ///< S7 = X2 X4 - X1 X3
};

inline third_body_terms third_body_terms_of(const perturber_direction_cosines& d, double strength,
                                            double ecc, double mean_motion) noexcept {
  const double e_sq = ecc * ecc;
  const double beta_sq = 1.0 - e_sq;
  const double beta = std::sqrt(beta_sq);
  third_body_terms z{};
  z.Z31 = 12.0 * d.P_Ps * d.P_Ps - 3.0 * d.P_Qs * d.P_Qs;
  z.Z32 = 24.0 * d.P_Ps * d.Q_Ps - 6.0 * d.P_Qs * d.Q_Qs;
  z.Z33 = 12.0 * d.Q_Ps * d.Q_Ps - 3.0 * d.Q_Qs * d.Q_Qs;
  const double z1_half = 3.0 * (d.P_N * d.P_N + d.P_M * d.P_M) + z.Z31 * e_sq;
  const double z2_half = 6.0 * (d.P_N * d.Q_N + d.P_M * d.Q_M) + z.Z32 * e_sq;
  const double z3_half = 3.0 * (d.Q_N * d.Q_N + d.Q_M * d.Q_M) + z.Z33 * e_sq;
  z.Z11 = -6.0 * d.P_N * d.P_W + e_sq * (-24.0 * d.P_Ps * d.P_W_cos_w - 6.0 * d.P_Qs * d.P_W_sin_w);
  z.Z12 = -6.0 * (d.P_N * d.Q_W + d.Q_N * d.P_W) +
          e_sq * (-24.0 * (d.Q_Ps * d.P_W_cos_w + d.P_Ps * d.Q_W_cos_w) -
                  6.0 * (d.P_Qs * d.Q_W_sin_w + d.Q_Qs * d.P_W_sin_w));
  z.Z13 = -6.0 * d.Q_N * d.Q_W + e_sq * (-24.0 * d.Q_Ps * d.Q_W_cos_w - 6.0 * d.Q_Qs * d.Q_W_sin_w);
  z.Z21 = 6.0 * d.P_M * d.P_W + e_sq * (24.0 * d.P_Ps * d.P_W_sin_w - 6.0 * d.P_Qs * d.P_W_cos_w);
  z.Z22 = 6.0 * (d.Q_M * d.P_W + d.P_M * d.Q_W) +
          e_sq * (24.0 * (d.Q_Ps * d.P_W_sin_w + d.P_Ps * d.Q_W_sin_w) -
                  6.0 * (d.Q_Qs * d.P_W_cos_w + d.P_Qs * d.Q_W_cos_w));
  z.Z23 = 6.0 * d.Q_M * d.Q_W + e_sq * (24.0 * d.Q_Ps * d.Q_W_sin_w - 6.0 * d.Q_Qs * d.Q_W_cos_w);
  // Z1 = 2 (3 (a1^2 + a2^2) + Z31 e^2) + beta^2 Z31, and likewise Z2, Z3.
  z.Z1 = 2.0 * z1_half + beta_sq * z.Z31;
  z.Z2 = 2.0 * z2_half + beta_sq * z.Z32;
  z.Z3 = 2.0 * z3_half + beta_sq * z.Z33;
  z.m_scale = strength * (1.0 / mean_motion);
  z.i_node_scale = -0.5 * z.m_scale / beta;
  z.perigee_scale = z.m_scale * beta;
  z.e_scale = -15.0 * ecc * z.perigee_scale;
  z.e_secular = d.P_Ps * d.P_Qs + d.Q_Ps * d.Q_Qs;
  z.e_periodic_f2 = d.Q_Ps * d.P_Qs + d.P_Ps * d.Q_Qs;
  z.e_periodic_f3 = d.Q_Ps * d.Q_Qs - d.P_Ps * d.P_Qs;
  return z;
}

/// Amplitudes of one body's long-period periodics in e, i, M, omega (+ Omega cos i) and Omega
/// sin i, on the functions of the body's true anomaly f: F2 = sin^2 f / 2 - 1/4,
/// F3 = -sin f cos f / 2, and sin f ([HR80] section 10: SE2, SE3, SI2, ..., SH3 for the Sun,
/// EE2, E3, XI2, ..., XH3 for the Moon).
struct body_periodic_amplitudes {
  double e_f2 = 0, e_f3 = 0;
  double i_f2 = 0, i_f3 = 0;
  double m_f2 = 0, m_f3 = 0, m_sin_f = 0;
  double perigee_f2 = 0, perigee_f3 = 0, perigee_sin_f = 0;
  double node_f2 = 0, node_f3 = 0;
};

inline body_periodic_amplitudes periodic_amplitudes_of(const third_body_terms& z,
                                                       double body_eccentricity,
                                                       double e_sq) noexcept {
  body_periodic_amplitudes a;
  a.e_f2 = 2.0 * z.e_scale * z.e_periodic_f2;
  a.e_f3 = 2.0 * z.e_scale * z.e_periodic_f3;
  a.i_f2 = 2.0 * z.i_node_scale * z.Z12;
  a.i_f3 = 2.0 * z.i_node_scale * (z.Z13 - z.Z11);
  a.m_f2 = -2.0 * z.m_scale * z.Z2;
  a.m_f3 = -2.0 * z.m_scale * (z.Z3 - z.Z1);
  a.m_sin_f = -2.0 * z.m_scale * (-21.0 - 9.0 * e_sq) * body_eccentricity;
  a.perigee_f2 = 2.0 * z.perigee_scale * z.Z32;
  a.perigee_f3 = 2.0 * z.perigee_scale * (z.Z33 - z.Z31);
  a.perigee_sin_f = -18.0 * z.perigee_scale * body_eccentricity;
  a.node_f2 = -2.0 * z.i_node_scale * z.Z22;
  a.node_f3 = -2.0 * z.i_node_scale * (z.Z23 - z.Z21);
  return a;
}

/// The long-period periodic coefficients of the Sun and the Moon, and their mean anomalies at
/// the epoch.
struct lunar_solar_periodic_coefficients {
  body_periodic_amplitudes sun, moon;
  double sun_mean_anomaly_epoch = 0;   ///< [rad]
  double moon_mean_anomaly_epoch = 0;  ///< [rad]
};

/// Everything the lunar-solar set-up produces: the periodics, and the third-body terms the
/// secular rates need.
struct lunar_solar_coefficients {
  lunar_solar_periodic_coefficients periodic;
  third_body_terms sun{}, moon{};
};

/// Lunar-solar set-up at the epoch, for epoch elements e, omega, i, Omega and mean motion n
/// [rad/min]; epoch_1950 in days since 1950 Jan 0.0 ([HR80] section 10, DPINIT).
inline lunar_solar_coefficients lunar_solar_coefficients_at_epoch(double epoch_1950, double ecc,
                                                                  double arg_perigee,
                                                                  double inclination, double node,
                                                                  double mean_motion) noexcept {
  constexpr double turn = static_cast<double>(constants::two_pi);
  const double sin_node = std::sin(node), cos_node = std::cos(node);
  const double sin_w = std::sin(arg_perigee), cos_w = std::cos(arg_perigee);
  const double sin_i = std::sin(inclination), cos_i = std::cos(inclination);
  const double e_sq = ecc * ecc;

  // The Moon's orbit at the epoch, from days since 1900 Jan 0.5: the longitude of its node on
  // the ecliptic, its inclination to the equator (cos, sin), the right ascension of its node
  // on the equator (sin, cos), and the argument of its perigee from that node.
  const double days_1900 = epoch_1950 + 18261.5;
  const double moon_node_longitude = std::fmod(4.5236020 - 9.2422029e-4 * days_1900, turn);
  const double sin_mnl = std::sin(moon_node_longitude), cos_mnl = std::cos(moon_node_longitude);
  const double cos_moon_incl = 0.91375164 - 0.03568096 * cos_mnl;
  const double sin_moon_incl = std::sqrt(1.0 - cos_moon_incl * cos_moon_incl);
  const double sin_moon_node_ra = 0.089683511 * sin_mnl / sin_moon_incl;
  const double cos_moon_node_ra = std::sqrt(1.0 - sin_moon_node_ra * sin_moon_node_ra);
  const double moon_perigee_longitude = 5.8351514 + 0.0019443680 * days_1900;
  const double node_to_equinox_arc =
      std::atan2(sin_obliquity * sin_mnl / sin_moon_incl,
                 cos_moon_node_ra * cos_mnl + cos_obliquity * sin_moon_node_ra * sin_mnl);
  const double moon_arg_perigee =
      moon_perigee_longitude + node_to_equinox_arc - moon_node_longitude;

  // The Sun's orbit is the ecliptic, its node the equinox; the Moon's node is offset from the
  // satellite's by the difference of right ascensions.
  const perturber_orientation sun_orbit{
      cos_sun_arg_perigee, sin_sun_arg_perigee, cos_obliquity, sin_obliquity, cos_node, sin_node};
  const perturber_orientation moon_orbit{std::cos(moon_arg_perigee),
                                         std::sin(moon_arg_perigee),
                                         cos_moon_incl,
                                         sin_moon_incl,
                                         cos_moon_node_ra * cos_node + sin_moon_node_ra * sin_node,
                                         sin_node * cos_moon_node_ra - cos_node * sin_moon_node_ra};

  lunar_solar_coefficients out;
  out.sun = third_body_terms_of(direction_cosines(sun_orbit, sin_i, cos_i, sin_w, cos_w),
                                sun.strength, ecc, mean_motion);
  out.moon = third_body_terms_of(direction_cosines(moon_orbit, sin_i, cos_i, sin_w, cos_w),
                                 moon.strength, ecc, mean_motion);
  out.periodic.sun = periodic_amplitudes_of(out.sun, sun.eccentricity, e_sq);
  out.periodic.moon = periodic_amplitudes_of(out.moon, moon.eccentricity, e_sq);
  out.periodic.moon_mean_anomaly_epoch =
      std::fmod(4.7199672 + 0.22997150 * days_1900 - moon_perigee_longitude, turn);
  out.periodic.sun_mean_anomaly_epoch = std::fmod(6.2565837 + 0.017201977 * days_1900, turn);
  return out;
}

// --- Long-period periodics (DPPER) ------------------------------------------------------------

/// Mean elements handed between the steps of the propagation.
struct mean_elements {
  double eccentricity, inclination, node, arg_perigee, mean_anomaly;
};

/// One body's periodic perturbations at t minutes from epoch.
struct body_periodics {
  double e, i, m, perigee, node;
};

inline body_periodics periodics_of(const body_periodic_amplitudes& a, const perturber& body,
                                   double mean_anomaly_epoch, double t) noexcept {
  // The body's true anomaly to first order in its eccentricity: f = M + 2 e sin M.
  const double mean_anomaly = mean_anomaly_epoch + body.mean_motion_rad_min * t;
  const double true_anomaly = mean_anomaly + 2.0 * body.eccentricity * std::sin(mean_anomaly);
  const double sin_f = std::sin(true_anomaly);
  const double F2 = 0.5 * sin_f * sin_f - 0.25;
  const double F3 = -0.5 * sin_f * std::cos(true_anomaly);
  return {a.e_f2 * F2 + a.e_f3 * F3, a.i_f2 * F2 + a.i_f3 * F3,
          a.m_f2 * F2 + a.m_f3 * F3 + a.m_sin_f * sin_f,
          a.perigee_f2 * F2 + a.perigee_f3 * F3 + a.perigee_sin_f * sin_f,
          a.node_f2 * F2 + a.node_f3 * F3};
}

/// Adds the lunar-solar long-period periodics at t minutes from epoch ([HR80] section 10 DPPER;
/// [V06]: the Lyddane switch on the perturbed inclination, at 0.2 rad). afspc: the node is kept
/// in [0, 2 pi) as the AFSPC code does in the Lyddane branch.
inline void add_lunar_solar_periodics(const lunar_solar_periodic_coefficients& k, double t,
                                      bool afspc, mean_elements& el) noexcept {
  constexpr double turn = static_cast<double>(constants::two_pi);
  constexpr double half_turn = static_cast<double>(constants::pi);
  const body_periodics s = periodics_of(k.sun, sun, k.sun_mean_anomaly_epoch, t);
  const body_periodics l = periodics_of(k.moon, moon, k.moon_mean_anomaly_epoch, t);
  const double delta_e = s.e + l.e;
  const double delta_i = s.i + l.i;
  const double delta_m = s.m + l.m;
  double delta_perigee = s.perigee + l.perigee;  // of omega + Omega cos i
  double delta_node = s.node + l.node;           // of Omega sin i

  el.inclination += delta_i;
  el.eccentricity += delta_e;
  const double sin_i = std::sin(el.inclination), cos_i = std::cos(el.inclination);
  if (el.inclination >= 0.2) {
    // Direct form: the node and perigee periodics divided by sin i.
    delta_node /= sin_i;
    delta_perigee -= cos_i * delta_node;
    el.arg_perigee += delta_perigee;
    el.node += delta_node;
    el.mean_anomaly += delta_m;
  } else {
    // Lyddane's form for small inclinations: perturb (sin i sin Omega, sin i cos Omega) and the
    // longitude M + omega + Omega cos i instead, which stay regular as i -> 0.
    const double sin_node = std::sin(el.node), cos_node = std::cos(el.node);
    double sin_i_sin_node = sin_i * sin_node;
    double sin_i_cos_node = sin_i * cos_node;
    sin_i_sin_node += delta_node * cos_node + delta_i * cos_i * sin_node;
    sin_i_cos_node += -delta_node * sin_node + delta_i * cos_i * cos_node;
    el.node = std::fmod(el.node, turn);
    if (afspc && el.node < 0.0) el.node += turn;
    double longitude = el.mean_anomaly + el.arg_perigee + cos_i * el.node;
    longitude += delta_m + delta_perigee - delta_i * el.node * sin_i;
    const double node_before = el.node;
    el.node = std::atan2(sin_i_sin_node, sin_i_cos_node);
    if (afspc && el.node < 0.0) el.node += turn;
    // Keep the new node on the same branch as the old one.
    if (std::fabs(node_before - el.node) > half_turn)
      el.node += el.node < node_before ? turn : -turn;
    el.mean_anomaly += delta_m;
    el.arg_perigee = longitude - el.mean_anomaly - cos_i * el.node;
  }
}

// --- Secular rates and resonance (DPINIT, DPSEC) ----------------------------------------------

/// Which resonance the orbit is in.
enum class resonance { none, synchronous_24h, half_day_12h };

/// The strengths of the tesseral harmonics in the resonance terms ([HR80] section 10 constants:
/// Q22, Q31, Q33 for the 24-h terms, the root-J_lm of the 12-h terms).
struct tesseral_strengths {
  double Q22, Q31, Q33;
  double J22, J32, J44, J52, J54;
};
inline constexpr tesseral_strengths tesseral{1.7891679e-6, 2.1460748e-6, 2.2123015e-7,
                                             1.7891679e-6, 3.7393792e-7, 7.3636953e-9,
                                             1.1428639e-7, 2.1765803e-9};

/// The longitudes lambda_lm of the tesseral harmonics [rad] the resonance terms are phased by
/// ([HR80] section 10 constants: FASX2, FASX4, FASX6 and G22 .. G54).
struct tesseral_phases {
  double lambda31_24h, lambda22_24h, lambda33_24h;
  double lambda22, lambda32, lambda44, lambda52, lambda54;
};
inline constexpr tesseral_phases tesseral_phase{0.13130908, 2.8843198, 0.37448087, 5.7686396,
                                                0.95240898, 1.8014998, 1.0508330,  4.4108898};

/// A cubic in e, c0 + c1 e + c2 e^2 + c3 e^3, evaluated in that order.
struct cubic_in_e {
  double c0, c1, c2, c3;
  double at(double e, double e_sq, double e_cubed) const noexcept {
    return c0 + c1 * e + c2 * e_sq + c3 * e_cubed;
  }
};

/// The eccentricity functions G_lpq(e) of the 12-h resonance terms [K66], as the polynomial fits
/// [HR80] section 10 (DPINIT) gives over ranges of e (e >= 0.5 in this resonance).
namespace g_fits {
// Below e = 0.65 and above.
inline constexpr cubic_in_e G211_low{3.616, -13.2470, 16.2900, 0.0};
inline constexpr cubic_in_e G211_high{-72.099, 331.819, -508.738, 266.724};
inline constexpr cubic_in_e G310_low{-19.302, 117.3900, -228.4190, 156.5910};
inline constexpr cubic_in_e G310_high{-346.844, 1582.851, -2415.925, 1246.113};
inline constexpr cubic_in_e G322_low{-18.9068, 109.7927, -214.6334, 146.5816};
inline constexpr cubic_in_e G322_high{-342.585, 1554.908, -2366.899, 1215.972};
inline constexpr cubic_in_e G410_low{-41.122, 242.6940, -471.0940, 313.9530};
inline constexpr cubic_in_e G410_high{-1052.797, 4758.686, -7193.992, 3651.957};
inline constexpr cubic_in_e G422_low{-146.407, 841.8800, -1629.014, 1083.4350};
inline constexpr cubic_in_e G422_high{-3581.690, 16178.110, -24462.770, 12422.520};
// G520: below 0.65, 0.65 .. 0.715, above 0.715.
inline constexpr cubic_in_e G520_low{-532.114, 3017.977, -5740.032, 3708.2760};
inline constexpr cubic_in_e G520_mid{1464.74, -4664.75, 3763.64, 0.0};
inline constexpr cubic_in_e G520_high{-5149.66, 29936.92, -54087.36, 31324.56};
// Below e = 0.7 and above.
inline constexpr cubic_in_e G533_low{-919.22770, 4988.6100, -9064.7700, 5542.21};
inline constexpr cubic_in_e G533_high{-37995.780, 161616.52, -229838.20, 109377.94};
inline constexpr cubic_in_e G521_low{-822.71072, 4568.6173, -8491.4146, 5337.524};
inline constexpr cubic_in_e G521_high{-51752.104, 218913.95, -309468.16, 146349.42};
inline constexpr cubic_in_e G532_low{-853.66600, 4690.2500, -8624.7700, 5341.4};
inline constexpr cubic_in_e G532_high{-40023.880, 170470.89, -242699.48, 115605.82};
}  // namespace g_fits

/// Secular lunar-solar rates and the resonance constants ([HR80] section 10 DPINIT).
struct deep_space_secular {
  // Secular rates from the Sun and Moon [1/min, rad/min].
  double e_rate = 0, i_rate = 0, mean_anomaly_rate = 0, node_rate = 0, arg_perigee_rate = 0;
  resonance kind = resonance::none;
  // 24-h resonance: the amplitudes of the (l, m) = (3, 1), (2, 2), (3, 3) terms in ndot.
  double amp31 = 0, amp22 = 0, amp33 = 0;
  // 12-h resonance: D_lmpq amplitudes [K66 indices].
  double D2201 = 0, D2211 = 0, D3210 = 0, D3222 = 0, D4410 = 0, D4422 = 0, D5220 = 0, D5232 = 0,
         D5421 = 0, D5433 = 0;
  double resonant_angle_rate_offset = 0;  ///< lambda-dot less the mean motion [rad/min]
  double resonant_angle_epoch = 0;        ///< lambda at epoch [rad]
};

/// Everything deep_space_secular needs from the near-Earth initialisation.
struct near_earth_epoch_state {
  double sidereal_angle;  ///< Greenwich sidereal angle at epoch [rad]
  double ecc, inclination, node, arg_perigee, mean_anomaly;     ///< epoch mean elements
  double mean_motion;                                           ///< n0'' [rad/min]
  double mean_anomaly_rate, node_rate, perigee_longitude_rate;  ///< near-Earth rates [rad/min]
  double ke;                                                    ///< sqrt(GM) [er^1.5 / min]
};

/// One body's secular rates of e, i, M, omega + Omega cos i, Omega sin i.
inline body_periodics secular_rates_of(const third_body_terms& z, double body_mean_motion,
                                       double e_sq) noexcept {
  return {z.e_scale * body_mean_motion * z.e_secular,
          z.i_node_scale * body_mean_motion * (z.Z11 + z.Z13),
          -body_mean_motion * z.m_scale * (z.Z1 + z.Z3 - 14.0 - 6.0 * e_sq),
          z.perigee_scale * body_mean_motion * (z.Z31 + z.Z33 - 6.0),
          -body_mean_motion * z.i_node_scale * (z.Z21 + z.Z23)};
}

inline deep_space_secular deep_space_secular_and_resonance(
    const lunar_solar_coefficients& c, const near_earth_epoch_state& in) noexcept {
  constexpr double turn = static_cast<double>(constants::two_pi);
  constexpr double half_turn = static_cast<double>(constants::pi);
  // The node rate is dropped within 3 deg of i = 0 and 180 deg, where it is singular ([V06]).
  constexpr double low_inclination = 5.2359877e-2;

  deep_space_secular out;
  const double ecc = in.ecc;
  const double e_sq = ecc * ecc;
  const double sin_i = std::sin(in.inclination), cos_i = std::cos(in.inclination);
  const double n = in.mean_motion;

  // Resonance class from the mean motion [rad/min]: 24-h band (period 1200..1800 min), 12-h
  // band with e >= 0.5 (period 680..760 min).
  if (n < 0.0052359877 && n > 0.0034906585) out.kind = resonance::synchronous_24h;
  if (n >= 8.26e-3 && n <= 9.24e-3 && ecc >= 0.5) out.kind = resonance::half_day_12h;

  const bool node_singular =
      in.inclination < low_inclination || in.inclination > half_turn - low_inclination;
  const body_periodics solar = secular_rates_of(c.sun, sun.mean_motion_rad_min, e_sq);
  const body_periodics lunar = secular_rates_of(c.moon, moon.mean_motion_rad_min, e_sq);
  double solar_node = node_singular ? 0.0 : solar.node;
  if (sin_i != 0.0) solar_node /= sin_i;
  const double solar_perigee = solar.perigee - cos_i * solar_node;
  out.e_rate = solar.e + lunar.e;
  out.i_rate = solar.i + lunar.i;
  out.mean_anomaly_rate = solar.m + lunar.m;
  const double lunar_node = node_singular ? 0.0 : lunar.node;
  out.arg_perigee_rate = solar_perigee + lunar.perigee;
  out.node_rate = solar_node;
  if (sin_i != 0.0) {
    out.arg_perigee_rate -= cos_i / sin_i * lunar_node;
    out.node_rate += lunar_node / sin_i;
  }

  if (out.kind == resonance::none) return out;
  const double theta = std::fmod(in.sidereal_angle, turn);
  const double inv_a = std::pow(n / in.ke, 2.0 / 3.0);  // 1 / a [1/er]

  if (out.kind == resonance::half_day_12h) {
    // Eccentricity functions G_lpq(e) (fits above) and inclination functions F_lmp(i) [K66].
    namespace g = g_fits;
    const double cos2_i = cos_i * cos_i;
    const double e_cubed = ecc * e_sq;
    const double G201 = -0.306 - (ecc - 0.64) * 0.440;
    const bool below_065 = ecc <= 0.65, below_07 = ecc < 0.7;
    const double G211 = (below_065 ? g::G211_low : g::G211_high).at(ecc, e_sq, e_cubed);
    const double G310 = (below_065 ? g::G310_low : g::G310_high).at(ecc, e_sq, e_cubed);
    const double G322 = (below_065 ? g::G322_low : g::G322_high).at(ecc, e_sq, e_cubed);
    const double G410 = (below_065 ? g::G410_low : g::G410_high).at(ecc, e_sq, e_cubed);
    const double G422 = (below_065 ? g::G422_low : g::G422_high).at(ecc, e_sq, e_cubed);
    const double G520 = (below_065     ? g::G520_low
                         : ecc > 0.715 ? g::G520_high
                                       : g::G520_mid)
                            .at(ecc, e_sq, e_cubed);
    const double G533 = (below_07 ? g::G533_low : g::G533_high).at(ecc, e_sq, e_cubed);
    const double G521 = (below_07 ? g::G521_low : g::G521_high).at(ecc, e_sq, e_cubed);
    const double G532 = (below_07 ? g::G532_low : g::G532_high).at(ecc, e_sq, e_cubed);
    const double sin2_i = sin_i * sin_i;
    const double F220 = 0.75 * (1.0 + 2.0 * cos_i + cos2_i);
    const double F221 = 1.5 * sin2_i;
    const double F321 = 1.875 * sin_i * (1.0 - 2.0 * cos_i - 3.0 * cos2_i);
    const double F322 = -1.875 * sin_i * (1.0 + 2.0 * cos_i - 3.0 * cos2_i);
    const double F441 = 35.0 * sin2_i * F220;
    const double F442 = 39.3750 * sin2_i * sin2_i;
    const double F522 = 9.84375 * sin_i *
                        (sin2_i * (1.0 - 2.0 * cos_i - 5.0 * cos2_i) +
                         0.33333333 * (-2.0 + 4.0 * cos_i + 6.0 * cos2_i));
    const double F523 = sin_i * (4.92187512 * sin2_i * (-2.0 - 4.0 * cos_i + 10.0 * cos2_i) +
                                 6.56250012 * (1.0 + 2.0 * cos_i - 3.0 * cos2_i));
    const double F542 =
        29.53125 * sin_i * (2.0 - 8.0 * cos_i + cos2_i * (-12.0 + 8.0 * cos_i + 10.0 * cos2_i));
    const double F543 =
        29.53125 * sin_i * (-2.0 - 8.0 * cos_i + cos2_i * (12.0 + 8.0 * cos_i - 10.0 * cos2_i));
    // D_lmpq = 3 n^2 a^-l ... J_lm F_lmp G_lpq, by degree l.
    double n2_inv_a_power = 3.0 * (n * n) * (inv_a * inv_a);  // 3 n^2 / a^2
    double factor = n2_inv_a_power * tesseral.J22;
    out.D2201 = factor * F220 * G201;
    out.D2211 = factor * F221 * G211;
    n2_inv_a_power *= inv_a;
    factor = n2_inv_a_power * tesseral.J32;
    out.D3210 = factor * F321 * G310;
    out.D3222 = factor * F322 * G322;
    n2_inv_a_power *= inv_a;
    factor = 2.0 * n2_inv_a_power * tesseral.J44;
    out.D4410 = factor * F441 * G410;
    out.D4422 = factor * F442 * G422;
    n2_inv_a_power *= inv_a;
    factor = n2_inv_a_power * tesseral.J52;
    out.D5220 = factor * F522 * G520;
    out.D5232 = factor * F523 * G532;
    factor = 2.0 * n2_inv_a_power * tesseral.J54;
    out.D5421 = factor * F542 * G521;
    out.D5433 = factor * F543 * G533;
    // lambda = M + 2 Omega - 2 theta.
    out.resonant_angle_epoch = std::fmod(in.mean_anomaly + in.node + in.node - theta - theta, turn);
    out.resonant_angle_rate_offset = in.mean_anomaly_rate + out.mean_anomaly_rate +
                                     2.0 * (in.node_rate + out.node_rate - earth_rate_rad_min) -
                                     in.mean_motion;
  } else {
    // 24-h (geosynchronous) resonance: G and F of the (2,2), (3,1), (3,3) terms.
    const double G200 = 1.0 + e_sq * (-2.5 + 0.8125 * e_sq);
    const double G310 = 1.0 + 2.0 * e_sq;
    const double G300 = 1.0 + e_sq * (-6.0 + 6.60937 * e_sq);
    const double F220 = 0.75 * (1.0 + cos_i) * (1.0 + cos_i);
    const double F311 = 0.9375 * sin_i * sin_i * (1.0 + 3.0 * cos_i) - 0.75 * (1.0 + cos_i);
    double F330 = 1.0 + cos_i;
    F330 = 1.875 * F330 * F330 * F330;
    const double three_n2_inv_a2 = 3.0 * n * n * inv_a * inv_a;
    out.amp22 = 2.0 * three_n2_inv_a2 * F220 * G200 * tesseral.Q22;
    out.amp33 = 3.0 * three_n2_inv_a2 * F330 * G300 * tesseral.Q33 * inv_a;
    out.amp31 = three_n2_inv_a2 * F311 * G310 * tesseral.Q31 * inv_a;
    // lambda = M + Omega + omega - theta.
    out.resonant_angle_epoch = std::fmod(in.mean_anomaly + in.node + in.arg_perigee - theta, turn);
    out.resonant_angle_rate_offset = in.mean_anomaly_rate + in.perigee_longitude_rate -
                                     earth_rate_rad_min + out.mean_anomaly_rate +
                                     out.arg_perigee_rate + out.node_rate - in.mean_motion;
  }
  return out;
}

/// The resonance's rates at the resonant angle lambda and mean motion n: ndot, lambda-dot and
/// nddot, for the 12-h terms at the argument of perigee omega.
struct resonance_rates {
  double mean_motion_rate, resonant_angle_rate, mean_motion_accel;
};

inline resonance_rates resonance_rates_at(const deep_space_secular& k, double lambda, double n,
                                          double omega) noexcept {
  const tesseral_phases& ph = tesseral_phase;
  resonance_rates r{};
  if (k.kind == resonance::synchronous_24h) {
    r.mean_motion_rate = k.amp31 * std::sin(lambda - ph.lambda31_24h) +
                         k.amp22 * std::sin(2.0 * (lambda - ph.lambda22_24h)) +
                         k.amp33 * std::sin(3.0 * (lambda - ph.lambda33_24h));
    r.resonant_angle_rate = n + k.resonant_angle_rate_offset;
    r.mean_motion_accel = k.amp31 * std::cos(lambda - ph.lambda31_24h) +
                          2.0 * k.amp22 * std::cos(2.0 * (lambda - ph.lambda22_24h)) +
                          3.0 * k.amp33 * std::cos(3.0 * (lambda - ph.lambda33_24h));
  } else {
    const double two_omega = omega + omega;
    const double two_lambda = lambda + lambda;
    r.mean_motion_rate = k.D2201 * std::sin(two_omega + lambda - ph.lambda22) +
                         k.D2211 * std::sin(lambda - ph.lambda22) +
                         k.D3210 * std::sin(omega + lambda - ph.lambda32) +
                         k.D3222 * std::sin(-omega + lambda - ph.lambda32) +
                         k.D4410 * std::sin(two_omega + two_lambda - ph.lambda44) +
                         k.D4422 * std::sin(two_lambda - ph.lambda44) +
                         k.D5220 * std::sin(omega + lambda - ph.lambda52) +
                         k.D5232 * std::sin(-omega + lambda - ph.lambda52) +
                         k.D5421 * std::sin(omega + two_lambda - ph.lambda54) +
                         k.D5433 * std::sin(-omega + two_lambda - ph.lambda54);
    r.resonant_angle_rate = n + k.resonant_angle_rate_offset;
    r.mean_motion_accel = k.D2201 * std::cos(two_omega + lambda - ph.lambda22) +
                          k.D2211 * std::cos(lambda - ph.lambda22) +
                          k.D3210 * std::cos(omega + lambda - ph.lambda32) +
                          k.D3222 * std::cos(-omega + lambda - ph.lambda32) +
                          k.D5220 * std::cos(omega + lambda - ph.lambda52) +
                          k.D5232 * std::cos(-omega + lambda - ph.lambda52) +
                          2.0 * (k.D4410 * std::cos(two_omega + two_lambda - ph.lambda44) +
                                 k.D4422 * std::cos(two_lambda - ph.lambda44) +
                                 k.D5421 * std::cos(omega + two_lambda - ph.lambda54) +
                                 k.D5433 * std::cos(-omega + two_lambda - ph.lambda54));
  }
  r.mean_motion_accel *= r.resonant_angle_rate;  // d(ndot)/dt = d(ndot)/d(lambda) lambda-dot
  return r;
}

/// Applies the deep-space secular rates and, in resonance, integrates the mean motion and the
/// resonant angle from the epoch to t [min] ([HR80] section 10 DPSEC). The integration always
/// restarts at the epoch ([V06]), so the result depends on t alone, not on earlier calls; the
/// fixed 720-min steps make that the same sequence of steps as a cached integrator takes.
/// Updates the elements and the mean motion n [rad/min].
inline void apply_deep_space_secular(const deep_space_secular& k, double sidereal_angle_epoch,
                                     double arg_perigee_epoch, double arg_perigee_rate,
                                     double mean_motion_epoch, double t, mean_elements& el,
                                     double& n) noexcept {
  constexpr double turn = static_cast<double>(constants::two_pi);
  constexpr double step_min = 720.0;
  constexpr double half_step_sq = 259200.0;  // step^2 / 2 [min^2]

  el.eccentricity += k.e_rate * t;
  el.inclination += k.i_rate * t;
  el.arg_perigee += k.arg_perigee_rate * t;
  el.node += k.node_rate * t;
  el.mean_anomaly += k.mean_anomaly_rate * t;
  if (k.kind == resonance::none) return;

  const double theta = std::fmod(sidereal_angle_epoch + t * earth_rate_rad_min, turn);
  // Second-order Taylor steps of the resonant angle lambda and the mean motion n.
  const double step = t > 0.0 ? step_min : -step_min;
  double time_reached = 0.0, lambda = k.resonant_angle_epoch, mean_motion = mean_motion_epoch;
  resonance_rates r{};
  double remaining = 0;
  for (;;) {
    r = resonance_rates_at(k, lambda, mean_motion,
                           arg_perigee_epoch + arg_perigee_rate * time_reached);
    if (std::fabs(t - time_reached) < step_min) {
      remaining = t - time_reached;
      break;
    }
    lambda += r.resonant_angle_rate * step + r.mean_motion_rate * half_step_sq;
    mean_motion += r.mean_motion_rate * step + r.mean_motion_accel * half_step_sq;
    time_reached += step;
  }
  n = mean_motion + r.mean_motion_rate * remaining +
      r.mean_motion_accel * remaining * remaining * 0.5;
  const double lambda_t =
      lambda + r.resonant_angle_rate * remaining + r.mean_motion_rate * remaining * remaining * 0.5;
  if (k.kind == resonance::synchronous_24h) {
    el.mean_anomaly =
        lambda_t - el.node - el.arg_perigee + theta;  // lambda = M + Omega + omega - theta
  } else {
    el.mean_anomaly = lambda_t - 2.0 * el.node + 2.0 * theta;  // lambda = M + 2 Omega - 2 theta
  }
}

// --- The AFSPC sidereal angle ------------------------------------------------------------------

/// Greenwich sidereal angle [rad] of the AFSPC code ('afspc' mode), from days since 1950 Jan
/// 0.0: a linear rate from its 1970 value plus a quadratic term ([HR80] section 10 THETAG, as
/// refined in [V06]).
inline double afspc_sidereal_angle(double epoch_1950) noexcept {
  constexpr double turn = static_cast<double>(constants::two_pi);
  const double days_1970 = epoch_1950 - 7305.0;  // days since 1970 Jan 0.0
  const double whole_days = std::floor(days_1970 + 1.0e-8);
  const double day_fraction = days_1970 - whole_days;
  constexpr double rate_beyond_turns = 1.72027916940703639e-2;  // rad/day beyond whole turns
  constexpr double angle_1970 = 1.7321343856509374;             // at 1970 Jan 0.0 [rad]
  constexpr double quadratic = 5.07551419432269442e-15;         // [rad/day^2]
  const double rate_per_day = rate_beyond_turns + turn;
  double g = std::fmod(angle_1970 + rate_beyond_turns * whole_days + rate_per_day * day_fraction +
                           days_1970 * days_1970 * quadratic,
                       turn);
  if (g < 0.0) g += turn;
  return g;
}

}  // namespace dipole::detail::sgp4
