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
// docs/sgp4.md says what is implemented, the modes and constants, and the measured agreement
// with Vallado's verification set.
//
// Units inside follow the theory (Earth radii, minutes, radians); the API is SI: the epoch
// offset in minutes is the theory's own time argument, position in metres, velocity in m/s.
//
// Double precision only: float inputs alone cost tens of metres a day (docs/sgp4.md gives the
// measured cost); basic_sgp4<float> is refused at compile time.

#include <cmath>
#include <type_traits>

#include "dipole/detail/sgp4_deep_space.hpp"
#include "dipole/scalar.hpp"
#include "dipole/tle.hpp"

namespace dipole {

/// The Earth constants the mean elements were fitted with.
enum class sgp4_gravity {
  wgs72,      ///< WGS-72, the constants of the element sets (the default)
  wgs72_old,  ///< WGS-72 with the historical rounded xke = 0.0743669161 of [HR80]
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

/// The published SGP4 error codes ([V06], section on error handling).
enum class sgp4_error_code : int {
  none = 0,
  mean_elements = 1,           ///< mean eccentricity >= 1 or < -0.001 (or epoch e not in [0, 1))
  mean_motion = 2,             ///< mean motion <= 0
  perturbed_eccentricity = 3,  ///< eccentricity after the lunar-solar periodics < 0 or > 1
  semi_latus_rectum = 4,       ///< semi-latus rectum < 0
  suborbital_epoch = 5,        ///< not raised: [V06] retired it, decay shows as code 6
  decayed = 6                  ///< radius below one Earth radius: the satellite has decayed
};

/// What went wrong, if anything: the code and the offending value (eccentricity, mean motion in
/// rad/min, semi-latus rectum or radius in Earth radii).
struct sgp4_error {
  sgp4_error_code code = sgp4_error_code::none;
  double value = 0.0;

  constexpr bool ok() const noexcept { return code == sgp4_error_code::none; }
  constexpr explicit operator bool() const noexcept { return !ok(); }
};

/// A description of each code, e.g. for a CLI's one-line message.
constexpr const char* to_string(sgp4_error_code c) noexcept {
  switch (c) {
    case sgp4_error_code::none: return "no error";
    case sgp4_error_code::mean_elements: return "mean eccentricity not in [-0.001, 1)";
    case sgp4_error_code::mean_motion: return "mean motion not positive";
    case sgp4_error_code::perturbed_eccentricity: return "perturbed eccentricity not in [0, 1]";
    case sgp4_error_code::semi_latus_rectum: return "semi-latus rectum negative";
    case sgp4_error_code::suborbital_epoch: return "epoch elements are sub-orbital";
    case sgp4_error_code::decayed: return "satellite has decayed (radius below 1 Earth radius)";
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

/// A TEME state.
struct teme_state {
  Vector3<double> position_m;
  Vector3<double> velocity_m_s;
};

/// The result of one propagation: the state when error.ok(), else the error (state zero).
struct sgp4_result {
  teme_state state;
  sgp4_error error;

  bool ok() const noexcept { return error.ok(); }
};

/// The constants of a gravity model in the theory's units.
struct sgp4_constants {
  double radius_km;  ///< Earth's equatorial radius [km]
  double xke;        ///< sqrt(GM) [Earth radii^1.5 / min]
  double j2, j3, j4;

  static sgp4_constants of(sgp4_gravity g) noexcept {
    // WGS-72: GM = 398600.8 km^3/s^2, a = 6378.135 km; WGS-84: GM = 398600.5, a = 6378.137
    // (the values [V06] tabulates for SGP4); xke = 60 / sqrt(a^3 / GM).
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
};

/// Greenwich mean sidereal angle [rad] at a UT1 Julian date, IAU-82 (Aoki et al. 1982), as the
/// improved mode uses it for the deep-space resonance phase.
inline double sgp4_gmst82_rad(double jd_ut1) noexcept {
  constexpr double deg = detail::sgp4::pi / 180.0;
  const double t = (jd_ut1 - 2451545.0) / 36525.0;  // Julian centuries from J2000
  // GMST in seconds of time: 67310.54841 + (876600 h + 8640184.812866 s) T + 0.093104 T^2
  //                          - 6.2e-6 T^3.
  double s = -6.2e-6 * t * t * t + 0.093104 * t * t + (876600.0 * 3600.0 + 8640184.812866) * t +
             67310.54841;
  s = std::fmod(s * deg / 240.0, detail::sgp4::two_pi);  // 240 s of time per degree
  if (s < 0.0) s += detail::sgp4::two_pi;
  return s;
}

/// Greenwich sidereal angle [rad] of the AFSPC code, from days since 1950 Jan 0.0: a linear
/// rate from its 1970 value plus a quadratic term ([HR80] §10 THETAG, refined).
inline double sgp4_afspc_sidereal_rad(double epoch_1950) noexcept {
  constexpr double two_pi = detail::sgp4::two_pi;
  const double ts70 = epoch_1950 - 7305.0;  // days since 1970 Jan 0.0
  const double ds70 = std::floor(ts70 + 1.0e-8);
  const double tfrac = ts70 - ds70;
  constexpr double c1 = 1.72027916940703639e-2;  // rad/day beyond whole turns
  constexpr double thgr70 = 1.7321343856509374;  // angle at 1970 Jan 0.0 [rad]
  constexpr double fk5r = 5.07551419432269442e-15;
  const double c1p2p = c1 + two_pi;
  double g = std::fmod(thgr70 + c1 * ds70 + c1p2p * tfrac + ts70 * ts70 * fk5r, two_pi);
  if (g < 0.0) g += two_pi;
  return g;
}

/// An SGP4/SDP4 propagator initialised from one element set. It holds the derived constants
/// only: propagate() is const, reentrant and independent of earlier calls.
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

  /// The state at minutes_since_epoch (may be negative), or the SGP4 error at that time.
  sgp4_result propagate(double minutes_since_epoch) const noexcept;

  /// An error in the epoch elements (code 1 for e outside [0, 1), 2 for n <= 0), found before
  /// any propagation; propagate() then returns it at every time.
  const sgp4_error& initial_error() const noexcept { return initial_error_; }

  /// True for SDP4 (period >= 225 min).
  bool deep_space() const noexcept { return deep_space_; }
  /// Un-Kozai'd mean motion at epoch [rad/s] (the "Brouwer" mean motion of [HR80] §6).
  double mean_motion_unkozai_rad_s() const noexcept { return n0_ / 60.0; }
  const sgp4_options& options() const noexcept { return options_; }

 private:
  void init(const sgp4_elements& el, const sgp4_options& options) noexcept;

  sgp4_options options_;
  sgp4_constants k_{};
  sgp4_error initial_error_;
  // Epoch elements (radians, minutes).
  double ecc0_ = 0, incl0_ = 0, node0_ = 0, argp0_ = 0, m0_ = 0, bstar_ = 0;
  double n0_ = 0;  ///< un-Kozai'd mean motion [rad/min]
  double gsto_ = 0;
  bool deep_space_ = false;
  bool simple_drag_ = false;  ///< perigee below 220 km (or deep space): drop the higher terms
  // Secular rates and drag coefficients ([HR80] §6; names as there).
  double mdot_ = 0, argpdot_ = 0, nodedot_ = 0, nodecf_ = 0;
  double cc1_ = 0, cc4_ = 0, cc5_ = 0, t2cof_ = 0, t3cof_ = 0, t4cof_ = 0, t5cof_ = 0;
  double d2_ = 0, d3_ = 0, d4_ = 0;
  double omgcof_ = 0, xmcof_ = 0, eta_ = 0, delmo_ = 0, sinmao_ = 0;
  // Long-period and short-period coefficients.
  double aycof_ = 0, xlcof_ = 0, con41_ = 0, x1mth2_ = 0, x7thm1_ = 0;
  // Deep space.
  detail::sgp4::lunar_solar_terms lunar_solar_{};
  detail::sgp4::deep_space_secular deep_{};
};

using sgp4 = basic_sgp4<double>;

template <class S>
void basic_sgp4<S>::init(const sgp4_elements& el, const sgp4_options& options) noexcept {
  using std::cos;
  using std::pow;
  using std::sin;
  using std::sqrt;
  namespace ds = detail::sgp4;
  options_ = options;
  k_ = sgp4_constants::of(options.gravity);
  const double j2 = k_.j2, j3oj2 = k_.j3 / k_.j2, j4 = k_.j4, xke = k_.xke;
  const double re = k_.radius_km;

  ecc0_ = el.eccentricity;
  incl0_ = el.inclination_rad;
  node0_ = el.raan_rad;
  argp0_ = el.arg_perigee_rad;
  m0_ = el.mean_anomaly_rad;
  bstar_ = el.bstar_per_earth_radius;
  const double n_kozai = el.mean_motion_rad_s * 60.0;  // rad/min
  if (!(n_kozai > 0.0)) {
    initial_error_ = {sgp4_error_code::mean_motion, n_kozai};
    return;
  }
  if (!(ecc0_ >= 0.0 && ecc0_ < 1.0)) {
    initial_error_ = {sgp4_error_code::mean_elements, ecc0_};
    return;
  }

  // Recover the un-Kozai'd (Brouwer) mean motion and semi-major axis ([HR80] §6, first block):
  //   a1 = (ke/n0)^(2/3), d1 = 3/4 J2 (3 cos^2 i - 1) / (1 - e^2)^(3/2),
  //   delta1 = d1 / a1^2, a0 = a1 (1 - delta1/3 - delta1^2 - 134/81 delta1^3),
  //   delta0 = d1 / a0^2, n0'' = n0 / (1 + delta0).
  const double eccsq = ecc0_ * ecc0_;
  const double omeosq = 1.0 - eccsq;
  const double rteosq = sqrt(omeosq);
  const double cosio = cos(incl0_);
  const double cosio2 = cosio * cosio;
  const double ak = pow(xke / n_kozai, 2.0 / 3.0);
  const double d1 = 0.75 * j2 * (3.0 * cosio2 - 1.0) / (rteosq * omeosq);
  double del = d1 / (ak * ak);
  const double adel = ak * (1.0 - del * del - del * (1.0 / 3.0 + 134.0 * del * del / 81.0));
  del = d1 / (adel * adel);
  n0_ = n_kozai / (1.0 + del);

  const double ao = pow(xke / n0_, 2.0 / 3.0);  // a0'' [Earth radii]
  const double sinio = sin(incl0_);
  const double po = ao * omeosq;  // semi-latus rectum
  const double con42 = 1.0 - 5.0 * cosio2;
  con41_ = -con42 - cosio2 - cosio2;  // 3 cos^2 i - 1
  const double posq = po * po;
  const double rp = ao * (1.0 - ecc0_);  // perigee radius [Earth radii]

  // Sidereal angle at epoch, by mode.
  gsto_ = options.mode == sgp4_mode::afspc ? sgp4_afspc_sidereal_rad(el.epoch_days_since_1950)
                                           : sgp4_gmst82_rad(el.epoch_days_since_1950 + 2433281.5);

  // Atmospheric density parameters s and q0 of [HR80] §6 (s = 78 km above the surface,
  // q0 = 120 km), lowered for perigees below 156 km as [V06] prescribes.
  const double perigee_km = (rp - 1.0) * re;
  double sfour = 78.0 / re + 1.0;
  double qzms24 = pow((120.0 - 78.0) / re, 4.0);
  if (perigee_km < 156.0) {
    double s_km = perigee_km - 78.0;
    if (perigee_km < 98.0) s_km = 20.0;
    qzms24 = pow((120.0 - s_km) / re, 4.0);
    sfour = s_km / re + 1.0;
  }
  simple_drag_ = rp < 220.0 / re + 1.0;

  // Drag coefficients C1..C5 and the secular rates ([HR80] §6).
  const double pinvsq = 1.0 / posq;
  const double tsi = 1.0 / (ao - sfour);  // xi
  eta_ = ao * ecc0_ * tsi;
  const double etasq = eta_ * eta_;
  const double eeta = ecc0_ * eta_;
  const double psisq = std::fabs(1.0 - etasq);
  const double coef = qzms24 * pow(tsi, 4.0);
  const double coef1 = coef / pow(psisq, 3.5);
  const double cc2 = coef1 * n0_ *
                     (ao * (1.0 + 1.5 * etasq + eeta * (4.0 + etasq)) +
                      0.375 * j2 * tsi / psisq * con41_ * (8.0 + 3.0 * etasq * (8.0 + etasq)));
  cc1_ = bstar_ * cc2;
  double cc3 = 0.0;
  // C3 carries 1/e: dropped for e <= 1e-4 ([V06]).
  if (ecc0_ > 1.0e-4) cc3 = -2.0 * coef * tsi * j3oj2 * n0_ * sinio / ecc0_;
  x1mth2_ = 1.0 - cosio2;
  cc4_ = 2.0 * n0_ * coef1 * ao * omeosq *
         (eta_ * (2.0 + 0.5 * etasq) + ecc0_ * (0.5 + 2.0 * etasq) -
          j2 * tsi / (ao * psisq) *
              (-3.0 * con41_ * (1.0 - 2.0 * eeta + etasq * (1.5 - 0.5 * eeta)) +
               0.75 * x1mth2_ * (2.0 * etasq - eeta * (1.0 + etasq)) * cos(2.0 * argp0_)));
  cc5_ = 2.0 * coef1 * ao * omeosq * (1.0 + 2.75 * (etasq + eeta) + eeta * etasq);
  const double cosio4 = cosio2 * cosio2;
  const double temp1 = 1.5 * j2 * pinvsq * n0_;
  const double temp2 = 0.5 * temp1 * j2 * pinvsq;
  const double temp3 = -0.46875 * j4 * pinvsq * pinvsq * n0_;
  // Secular rates of M, omega and Omega from J2 (to second order) and J4.
  mdot_ = n0_ + 0.5 * temp1 * rteosq * con41_ +
          0.0625 * temp2 * rteosq * (13.0 - 78.0 * cosio2 + 137.0 * cosio4);
  argpdot_ = -0.5 * temp1 * con42 + 0.0625 * temp2 * (7.0 - 114.0 * cosio2 + 395.0 * cosio4) +
             temp3 * (3.0 - 36.0 * cosio2 + 49.0 * cosio4);
  const double xhdot1 = -temp1 * cosio;
  nodedot_ =
      xhdot1 + (0.5 * temp2 * (4.0 - 19.0 * cosio2) + 2.0 * temp3 * (3.0 - 7.0 * cosio2)) * cosio;
  const double xpidot = argpdot_ + nodedot_;
  omgcof_ = bstar_ * cc3 * cos(argp0_);
  xmcof_ = 0.0;
  if (ecc0_ > 1.0e-4) xmcof_ = -2.0 / 3.0 * coef * bstar_ / eeta;
  nodecf_ = 3.5 * omeosq * xhdot1 * cc1_;
  t2cof_ = 1.5 * cc1_;
  // Long-period coefficients of the J3 terms; 1 + cos i is kept off zero for i -> 180 deg.
  const double one_plus_cos = std::fabs(cosio + 1.0) > 1.5e-12 ? 1.0 + cosio : 1.5e-12;
  xlcof_ = -0.25 * j3oj2 * sinio * (3.0 + 5.0 * cosio) / one_plus_cos;
  aycof_ = -0.5 * j3oj2 * sinio;
  const double delmotemp = 1.0 + eta_ * cos(m0_);
  delmo_ = delmotemp * delmotemp * delmotemp;
  sinmao_ = sin(m0_);
  x7thm1_ = 7.0 * cosio2 - 1.0;

  // Deep space: period >= 225 min ([HR80] §10).
  if (ds::two_pi / n0_ >= 225.0) {
    deep_space_ = true;
    simple_drag_ = true;
    const ds::lunar_solar_setup c =
        ds::lunar_solar_coefficients(el.epoch_days_since_1950, ecc0_, argp0_, incl0_, node0_, n0_);
    lunar_solar_ = c.periodic;
    const ds::deep_space_inputs in{gsto_, ecc0_, incl0_,   node0_, argp0_, m0_,
                                   n0_,   mdot_, nodedot_, xpidot, xke};
    deep_ = ds::deep_space_secular_terms(c, in);
  }

  // Higher-order drag terms D2..D4 and the t^3..t^5 coefficients of the semi-major axis and
  // mean longitude ([HR80] §6), for perigees above 220 km only.
  if (!simple_drag_) {
    const double cc1sq = cc1_ * cc1_;
    d2_ = 4.0 * ao * tsi * cc1sq;
    const double temp = d2_ * tsi * cc1_ / 3.0;
    d3_ = (17.0 * ao + sfour) * temp;
    d4_ = 0.5 * temp * ao * tsi * (221.0 * ao + 31.0 * sfour) * cc1_;
    t3cof_ = d2_ + 2.0 * cc1sq;
    t4cof_ = 0.25 * (3.0 * d3_ + cc1_ * (12.0 * d2_ + 10.0 * cc1sq));
    t5cof_ = 0.2 *
             (3.0 * d4_ + 12.0 * cc1_ * d3_ + 6.0 * d2_ * d2_ + 15.0 * cc1sq * (2.0 * d2_ + cc1sq));
  }
}

template <class S>
sgp4_result basic_sgp4<S>::propagate(double t) const noexcept {
  using std::cos;
  using std::fabs;
  using std::fmod;
  using std::pow;
  using std::sin;
  using std::sqrt;
  namespace ds = detail::sgp4;
  constexpr double two_pi = ds::two_pi;
  sgp4_result out{{Vector3<double>::Zero(), Vector3<double>::Zero()}, initial_error_};
  if (!initial_error_.ok()) return out;
  const double j2 = k_.j2, j3oj2 = k_.j3 / k_.j2, xke = k_.xke;

  // Secular gravity and atmospheric drag ([HR80] §6).
  const double xmdf = m0_ + mdot_ * t;
  const double argpdf = argp0_ + argpdot_ * t;
  const double nodedf = node0_ + nodedot_ * t;
  ds::mean_elements m{ecc0_, incl0_, 0.0, argpdf, xmdf};
  const double t2 = t * t;
  m.node = nodedf + nodecf_ * t2;
  double tempa = 1.0 - cc1_ * t;
  double tempe = bstar_ * cc4_ * t;
  double templ = t2cof_ * t2;
  if (!simple_drag_) {
    const double delomg = omgcof_ * t;
    const double delmtemp = 1.0 + eta_ * cos(xmdf);
    const double delm = xmcof_ * (delmtemp * delmtemp * delmtemp - delmo_);
    const double temp = delomg + delm;
    m.mean_anomaly = xmdf + temp;
    m.argp = argpdf - temp;
    const double t3 = t2 * t;
    const double t4 = t3 * t;
    tempa = tempa - d2_ * t2 - d3_ * t3 - d4_ * t4;
    tempe = tempe + bstar_ * cc5_ * (sin(m.mean_anomaly) - sinmao_);
    templ = templ + t3cof_ * t3 + t4 * (t4cof_ + t * t5cof_);
  }
  double nm = n0_;
  if (deep_space_) {
    ds::apply_deep_space_secular(deep_, gsto_, argp0_, argpdot_, n0_, t, m, nm);
  }
  if (nm <= 0.0) {
    out.error = {sgp4_error_code::mean_motion, nm};
    return out;
  }
  const double am = pow(xke / nm, 2.0 / 3.0) * tempa * tempa;
  nm = xke / pow(am, 1.5);
  m.ecc -= tempe;
  // Error 1: mean eccentricity out of range ([V06]; the a < 0.95 test of older versions is
  // not applied, as in the revised code: decay is caught by code 6 below).
  if (m.ecc >= 1.0 || m.ecc < -0.001) {
    out.error = {sgp4_error_code::mean_elements, m.ecc};
    return out;
  }
  if (m.ecc < 1.0e-6) m.ecc = 1.0e-6;
  m.mean_anomaly += n0_ * templ;
  double xlm = m.mean_anomaly + m.argp + m.node;
  m.node = fmod(m.node, two_pi);
  m.argp = fmod(m.argp, two_pi);
  xlm = fmod(xlm, two_pi);
  m.mean_anomaly = fmod(xlm - m.argp - m.node, two_pi);

  // Lunar-solar periodics ([HR80] §10 DPPER).
  double sinip = sin(m.incl), cosip = cos(m.incl);
  double aycof = aycof_, xlcof = xlcof_;
  double con41 = con41_, x1mth2 = x1mth2_, x7thm1 = x7thm1_;
  if (deep_space_) {
    ds::add_lunar_solar_periodics(lunar_solar_, t, options_.mode == sgp4_mode::afspc, m);
    if (m.incl < 0.0) {
      m.incl = -m.incl;
      m.node += ds::pi;
      m.argp -= ds::pi;
    }
    if (m.ecc < 0.0 || m.ecc > 1.0) {
      out.error = {sgp4_error_code::perturbed_eccentricity, m.ecc};
      return out;
    }
    // The long-period and short-period coefficients at the perturbed inclination.
    sinip = sin(m.incl);
    cosip = cos(m.incl);
    aycof = -0.5 * j3oj2 * sinip;
    const double one_plus_cos = fabs(cosip + 1.0) > 1.5e-12 ? 1.0 + cosip : 1.5e-12;
    xlcof = -0.25 * j3oj2 * sinip * (3.0 + 5.0 * cosip) / one_plus_cos;
    const double cosisq = cosip * cosip;
    con41 = 3.0 * cosisq - 1.0;
    x1mth2 = 1.0 - cosisq;
    x7thm1 = 7.0 * cosisq - 1.0;
  }

  // Long-period periodics (J3), in the (a_xN, a_yN) = e (cos, sin) omega variables.
  const double axnl = m.ecc * cos(m.argp);
  double temp = 1.0 / (am * (1.0 - m.ecc * m.ecc));
  const double aynl = m.ecc * sin(m.argp) + temp * aycof;
  const double xl = m.mean_anomaly + m.argp + m.node + temp * xlcof * axnl;

  // Kepler's equation for E + omega, U = E + omega - e_y cos + e_x sin, Newton steps limited to
  // 0.95 rad, at most 10 ([HR80] §6; [V06]).
  const double u = fmod(xl - m.node, two_pi);
  double eo1 = u;
  double tem5 = 9999.9;
  double sineo1 = 0, coseo1 = 0;
  for (int k = 1; fabs(tem5) >= 1.0e-12 && k <= 10; ++k) {
    sineo1 = sin(eo1);
    coseo1 = cos(eo1);
    tem5 = 1.0 - coseo1 * axnl - sineo1 * aynl;
    tem5 = (u - aynl * coseo1 + axnl * sineo1 - eo1) / tem5;
    if (fabs(tem5) >= 0.95) tem5 = tem5 > 0.0 ? 0.95 : -0.95;
    eo1 += tem5;
  }

  // Short-period periodics (J2) and the osculating state ([HR80] §6).
  const double ecose = axnl * coseo1 + aynl * sineo1;
  const double esine = axnl * sineo1 - aynl * coseo1;
  const double el2 = axnl * axnl + aynl * aynl;
  const double pl = am * (1.0 - el2);
  if (pl < 0.0) {
    out.error = {sgp4_error_code::semi_latus_rectum, pl};
    return out;
  }
  const double rl = am * (1.0 - ecose);
  const double rdotl = sqrt(am) * esine / rl;
  const double rvdotl = sqrt(pl) / rl;
  const double betal = sqrt(1.0 - el2);
  temp = esine / (1.0 + betal);
  const double sinu = am / rl * (sineo1 - aynl - axnl * temp);
  const double cosu = am / rl * (coseo1 - axnl + aynl * temp);
  double su = std::atan2(sinu, cosu);
  const double sin2u = (cosu + cosu) * sinu;
  const double cos2u = 1.0 - 2.0 * sinu * sinu;
  temp = 1.0 / pl;
  const double temp1 = 0.5 * j2 * temp;
  const double temp2 = temp1 * temp;

  const double mrt = rl * (1.0 - 1.5 * temp2 * betal * con41) + 0.5 * temp1 * x1mth2 * cos2u;
  su -= 0.25 * temp2 * x7thm1 * sin2u;
  const double xnode = m.node + 1.5 * temp2 * cosip * sin2u;
  const double xinc = m.incl + 1.5 * temp2 * cosip * sinip * cos2u;
  const double mvt = rdotl - nm * temp1 * x1mth2 * sin2u / xke;
  const double rvdot = rvdotl + nm * temp1 * (x1mth2 * cos2u + 1.5 * con41) / xke;

  // Orientation: U along the radius, V along the transverse direction, in TEME.
  const double sinsu = sin(su), cossu = cos(su);
  const double snod = sin(xnode), cnod = cos(xnode);
  const double sini = sin(xinc), cosi = cos(xinc);
  const double xmx = -snod * cosi;
  const double xmy = cnod * cosi;
  const Vector3<double> uv(xmx * sinsu + cnod * cossu, xmy * sinsu + snod * cossu, sini * sinsu);
  const Vector3<double> vv(xmx * cossu - cnod * sinsu, xmy * cossu - snod * sinsu, sini * cossu);

  if (mrt < 1.0) {
    out.error = {sgp4_error_code::decayed, mrt};
    return out;
  }
  const double radius_m = k_.radius_km * 1000.0;
  const double speed_m_s = radius_m * xke / 60.0;  // Earth radii per minute -> m/s
  out.state.position_m = (mrt * radius_m) * uv;
  out.state.velocity_m_s = speed_m_s * (mvt * uv + rvdot * vv);
  return out;
}

}  // namespace dipole
