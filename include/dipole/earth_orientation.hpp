#pragma once
// Earth orientation: the Earth rotation angle (IAU 2000) and GMST (IAU 1982), GCRF -> ITRF with
// IAU 2006 precession, IAU 2000B nutation, frame bias and optional polar motion (the CIO-based
// transformation of the IERS Conventions (2010), IERS Technical Note 36, chapter 5), the named
// frames EME2000 and TEME, and the Earth's angular velocity for rates between inertial and
// Earth-fixed frames. docs/time-and-frames.md defines the frames and gives their differences.
//
// Matrices map coordinates: r_ITRF = gcrf_to_itrf(...) * r_GCRF. Angles are computed in double
// from two-part Julian dates (julian_date, dipole/time.hpp) and the matrices are returned in
// the scalar S. Accuracy against the full IAU 2006/2000A model (ERFA eraC2t06a): 1.01 mas at
// worst over 1972-2050, the cost of the 77-term 2000B nutation
// (tests/test_earth_orientation_erfa.cpp measures it).

#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Geometry>

#include "dipole/constants.hpp"
#include "dipole/detail/iau2000b_nutation_series.hpp"
#include "dipole/detail/iau2006_cio_locator_series.hpp"
#include "dipole/scalar.hpp"
#include "dipole/sidereal_time.hpp"
#include "dipole/time.hpp"

namespace dipole {

/// Radians per arcsecond.
inline constexpr double rad_per_arcsec = static_cast<double>(constants::rad_per_arcsec);

/// The Earth's rotation rate [rad/s of UT1]: the rate of the Earth rotation angle, 2 pi x
/// 1.00273781191135448 / 86400 s (IERS Conventions (2010) eq. 5.15).
inline constexpr double earth_rotation_rate_rad_s =
    static_cast<double>(2.0L * constants::pi * 1.00273781191135448L / 86400.0L);

/// Polar motion: the CIP's coordinates in the ITRF [rad] (IERS Bulletin A/B give them in
/// arcseconds). Zero by default: the polar-motion rotation is then the s' rotation only (< 2e-10
/// rad), and the Earth-fixed axes are off by the pole's offset, up to ~0.6 arcsec (~20 m on the
/// ground).
struct polar_motion {
  double xp_rad = 0.0;
  double yp_rad = 0.0;
};

/// The celestial-pole offsets dX, dY [rad]: the observed CIP minus the IAU 2006/2000A model's,
/// as coordinates in the GCRS (IERS Conventions (2010) section 5.5.4, eq. 5.26; IERS Bulletin A
/// and the C04 series give them in mas, a few tenths at most: ~1 cm along a low orbit). Added to
/// the CIP's X, Y before the CIO locator s is read (s from the model's X, Y, as ERFA's route
/// eraXys06a + dX, dY -> eraC2ixys; the difference, dX Y / 2, is below 1e-11 rad). This
/// library's CIP comes from IAU 2000B nutation, within 1.01 mas of 2000A: the offsets are
/// applied to it all the same, so the pole moves by the observed offset.
struct cip_offsets {
  double dx_rad = 0.0;
  double dy_rad = 0.0;
};

namespace detail {

// The elementary rotations of the IERS Conventions (2010) chapter 5: R_i(a) rotates the axes
// by +a about axis i (so a vector's coordinates turn by -a).
inline Matrix3<double> rot1(double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3<double> r;
  r << 1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c;
  return r;
}
inline Matrix3<double> rot2(double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3<double> r;
  r << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return r;
}
inline Matrix3<double> rot3(double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3<double> r;
  r << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

template <class S>
Matrix3<S> to_scalar(const Matrix3<double>& m) noexcept {
  Matrix3<S> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = scalar_from_double<S>(m(i, j));
  return out;
}

/// A polynomial in t with coefficients c[0] + c[1] t + ... (Horner).
template <std::size_t N>
double polynomial(const double (&c)[N], double t) noexcept {
  double sum = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) sum = sum * t + c[k];
  return sum;
}

/// The Delaunay arguments l, l', F, D, Omega [rad] in the linear form IAU 2000B uses (Simon et
/// al. 1994, Astron. Astrophys. 282, 663, as given by McCarthy & Luzum 2003), t in Julian
/// centuries of TT.
struct delaunay_arguments {
  double l, lp, f, d, om;
};
inline delaunay_arguments delaunay_linear(double t) noexcept {
  const double circle = 1296000.0;  // arcseconds in a full turn
  auto arg = [&](double a0, double a1) { return std::fmod(a0 + a1 * t, circle) * rad_per_arcsec; };
  return {arg(485868.249036, 1717915923.2178), arg(1287104.79305, 129596581.0481),
          arg(335779.526232, 1739527262.8478), arg(1072260.70369, 1602961601.2090),
          arg(450160.398036, -6962890.5431)};
}

inline double combine(const delaunay_arguments& a, int l, int lp, int f, int d, int om) noexcept {
  return l * a.l + lp * a.lp + f * a.f + d * a.d + om * a.om;
}

}  // namespace detail

// The Earth rotation angle and GMST82 (and its rate) are in dipole/sidereal_time.hpp.

// --- Precession, nutation, frame bias ---------------------------------------------------------

/// The IAU 2006 precession as Fukushima-Williams angles [rad] (IERS Conventions (2010) eq.
/// 5.40, from Capitaine et al. 2003 and Hilton et al. 2006), frame bias included, and the mean
/// obliquity of the ecliptic eps_A (eq. 5.39).
struct precession_angles {
  double gamma_bar, phi_bar, psi_bar, eps_a;
};
inline precession_angles precession_iau2006(const julian_date& tt) noexcept {
  // DATA: IERS Conventions (2010) eqs. 5.39-5.40 [arcsec; t in Julian centuries of TT].
  static constexpr double gamma_bar[6] = {-0.052928,   10.556378,    0.4932044,
                                          -0.00031238, -0.000002788, 0.0000000260};
  static constexpr double phi_bar[6] = {84381.412819, -46.811016,   0.0511268,
                                        0.00053289,   -0.000000440, -0.0000000176};
  static constexpr double psi_bar[6] = {-0.041775,   5038.481484,  1.5584175,
                                        -0.00018522, -0.000026452, -0.0000000148};
  static constexpr double eps_a[6] = {84381.406,  -46.836769,   -0.0001831,
                                      0.00200340, -0.000000576, -0.0000000434};
  const double t = julian_centuries_since_j2000(tt);
  return {detail::polynomial(gamma_bar, t) * rad_per_arcsec,
          detail::polynomial(phi_bar, t) * rad_per_arcsec,
          detail::polynomial(psi_bar, t) * rad_per_arcsec,
          detail::polynomial(eps_a, t) * rad_per_arcsec};
}

/// Nutation in longitude and obliquity [rad].
struct nutation_angles {
  double dpsi, deps;
};

/// The IAU 2000B nutation (McCarthy & Luzum 2003): 77 luni-solar terms plus the fixed offsets
/// that stand in for the planetary terms, dpsi -0.135 mas and deps +0.388 mas. t in TT (TDB
/// would differ by < 2 ms, far below the model's precision).
inline nutation_angles nutation_iau2000b(const julian_date& tt) noexcept {
  const double t = julian_centuries_since_j2000(tt);
  const detail::delaunay_arguments a = detail::delaunay_linear(t);
  double dpsi = 0.0, deps = 0.0;        // [0.1 microarcsecond]
  for (std::size_t k = 77; k-- > 0;) {  // smallest terms first
    const detail::nutation_term& n = detail::iau2000b_nutation[k];
    const double arg = detail::combine(a, n.l, n.lp, n.f, n.d, n.om);
    const double s = std::sin(arg), c = std::cos(arg);
    dpsi += (n.a + n.a_t * t) * s + n.a_cos * c;
    deps += (n.b + n.b_t * t) * c + n.b_sin * s;
  }
  const double unit = 1e-7 * rad_per_arcsec;
  const double mas = 1e-3 * rad_per_arcsec;
  return {dpsi * unit - 0.135 * mas, deps * unit + 0.388 * mas};
}

/// GCRF -> true equator and equinox of date (bias, precession and nutation, "NPB"):
/// R1(-(eps_A + deps)) R3(-(psi_bar + dpsi)) R1(phi_bar) R3(gamma_bar) (IERS Conventions (2010)
/// eq. 5.40 with the nutation added to psi_bar and eps_A).
template <class S = double>
Matrix3<S> gcrf_to_true_of_date(const julian_date& tt) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const precession_angles p = precession_iau2006(tt);
  const nutation_angles n = nutation_iau2000b(tt);
  const Matrix3<double> m = detail::rot1(-(p.eps_a + n.deps)) *
                            detail::rot3(-(p.psi_bar + n.dpsi)) * detail::rot1(p.phi_bar) *
                            detail::rot3(p.gamma_bar);
  return detail::to_scalar<S>(m);
}

/// GCRF -> EME2000 (mean equator and equinox of J2000.0, the "J2000" frame of most propagators):
/// the frame bias, a fixed rotation of about 23 mas (the IAU 2006 bias: the precession angles
/// above at t = 0; IERS Conventions (2010) section 5.4.4).
template <class S = double>
Matrix3<S> gcrf_to_eme2000() noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const precession_angles p = precession_iau2006(julian_date{jd_j2000, 0.0});
  const Matrix3<double> m = detail::rot1(-p.eps_a) * detail::rot3(-p.psi_bar) *
                            detail::rot1(p.phi_bar) * detail::rot3(p.gamma_bar);
  return detail::to_scalar<S>(m);
}

/// The CIO locator s [rad] given the CIP's GCRS coordinates X, Y (IERS Conventions (2010) eq.
/// 5.16 with Table 5.2d, truncated: see detail/iau2006_cio_locator_series.hpp).
inline double cio_locator(const julian_date& tt, double x, double y) noexcept {
  const double t = julian_centuries_since_j2000(tt);
  const detail::delaunay_arguments a = detail::delaunay_linear(t);
  double by_power[4] = {0.0, 0.0, 0.0, 0.0};  // periodic sums multiplying t^0 .. t^3
  for (const detail::cio_locator_term& term : detail::cio_locator_terms) {
    const double arg = detail::combine(a, term.l, term.lp, term.f, term.d, term.om);
    by_power[term.power] += term.sin_uas * std::sin(arg) + term.cos_uas * std::cos(arg);
  }
  double coefficients[6];
  for (unsigned k = 0; k < 6; ++k)
    coefficients[k] = detail::cio_locator_polynomial_uas[k] + (k < 4 ? by_power[k] : 0.0);
  return detail::polynomial(coefficients, t) * 1e-6 * rad_per_arcsec - 0.5 * x * y;
}

/// GCRF -> CIRS (celestial intermediate reference system): the transpose of Q(t) of IERS
/// Conventions (2010) eq. 5.10, i.e. R3(-s) times the rotation that takes the CIP (X, Y, Z) to
/// the pole, with X, Y read from the NPB matrix (its third row is the CIP in the GCRS), plus
/// the celestial-pole offsets dxy.
template <class S = double>
Matrix3<S> gcrf_to_cirs(const julian_date& tt, const cip_offsets& dxy = {}) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const Matrix3<double> npb = gcrf_to_true_of_date<double>(tt);
  const double x_model = npb(2, 0), y_model = npb(2, 1);
  const double x = x_model + dxy.dx_rad, y = y_model + dxy.dy_rad;
  const double z = std::sqrt(1.0 - x * x - y * y);
  const double a = 1.0 / (1.0 + z);
  Matrix3<double> mt;  // transpose of eq. 5.10's matrix without its R3(s)
  mt << 1.0 - a * x * x, -a * x * y, -x, -a * x * y, 1.0 - a * y * y, -y, x, y, z;
  return detail::to_scalar<S>(detail::rot3(-cio_locator(tt, x_model, y_model)) * mt);
}

/// TIRS -> ITRF, the polar-motion matrix W^T = R1(-yp) R2(-xp) R3(s') with the TIO locator
/// s' = -47 microarcsecond t (IERS Conventions (2010) eqs. 5.3 and 5.13).
template <class S = double>
Matrix3<S> tirs_to_itrf(const julian_date& tt, const polar_motion& pm = {}) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const double s_prime = -47e-6 * rad_per_arcsec * julian_centuries_since_j2000(tt);
  return detail::to_scalar<S>(detail::rot1(-pm.yp_rad) * detail::rot2(-pm.xp_rad) *
                              detail::rot3(s_prime));
}

/// GCRF -> ITRF: W^T R3(ERA) Q^T (IERS Conventions (2010) eq. 5.1), with TT for precession and
/// nutation and UT1 for the rotation. Within ~1 mas of the IAU 2006/2000A transformation
/// (ERFA eraC2t06a) over 1980-2050; with the celestial-pole offsets dxy, of the same with
/// them added to the CIP (eraXys06a + dX, dY, eraC2ixys, eraC2tcio).
template <class S = double>
Matrix3<S> gcrf_to_itrf(const julian_date& tt, const julian_date& ut1, const polar_motion& pm = {},
                        const cip_offsets& dxy = {}) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const Matrix3<double> m = tirs_to_itrf<double>(tt, pm) * detail::rot3(earth_rotation_angle(ut1)) *
                            gcrf_to_cirs<double>(tt, dxy);
  return detail::to_scalar<S>(m);
}

/// TEME -> ITRF, the route for SGP4 states (Vallado et al. 2006, "Revisiting Spacetrack Report
/// #3", AIAA 2006-6753, section on TEME): R_pm R3(GMST82(UT1)). TEME's x axis is the mean
/// equinox of date projected on the true equator of date (IAU 1976/1980 theory); tt only feeds
/// s' in the polar motion matrix.
template <class S = double>
Matrix3<S> teme_to_itrf(const julian_date& tt, const julian_date& ut1,
                        const polar_motion& pm = {}) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  return detail::to_scalar<S>(tirs_to_itrf<double>(tt, pm) * detail::rot3(gmst82(ut1)));
}

/// GCRF -> TEME, through the Earth-fixed frame: R3(-GMST82) R3(ERA) Q^T. TEME's pole is the IAU
/// 2006/2000B CIP here, not the IAU 1980 one (measured: at most 83 mas apart over 1972-2050;
/// SGP4 itself is good to ~1 km, i.e. ~30 arcsec at LEO radius).
template <class S = double>
Matrix3<S> gcrf_to_teme(const julian_date& tt, const julian_date& ut1) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const Matrix3<double> m =
      detail::rot3(earth_rotation_angle(ut1) - gmst82(ut1)) * gcrf_to_cirs<double>(tt);
  return detail::to_scalar<S>(m);
}

// --- Angular velocity and rates ---------------------------------------------------------------

/// The Earth's angular velocity relative to the GCRF, in ITRF coordinates [rad/s]:
/// W^T (0, 0, dERA/dt). The precession-nutation rate (< 3e-11 rad/s, 4e-7 of the rotation) and
/// polar motion's rate are left out.
template <class S = double>
Vector3<S> earth_angular_velocity_itrf(const julian_date& tt,
                                       const polar_motion& pm = {}) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const Vector3<double> w =
      tirs_to_itrf<double>(tt, pm) * Vector3<double>(0.0, 0.0, earth_rotation_rate_rad_s);
  return Vector3<S>(scalar_from_double<S>(w[0]), scalar_from_double<S>(w[1]),
                    scalar_from_double<S>(w[2]));
}

/// The same angular velocity in GCRF coordinates [rad/s]: along the CIP, Q (0, 0, dERA/dt).
template <class S = double>
Vector3<S> earth_angular_velocity_gcrf(const julian_date& tt) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const Vector3<double> w =
      gcrf_to_cirs<double>(tt).transpose() * Vector3<double>(0.0, 0.0, earth_rotation_rate_rad_s);
  return Vector3<S>(scalar_from_double<S>(w[0]), scalar_from_double<S>(w[1]),
                    scalar_from_double<S>(w[2]));
}

/// The cross-product matrix [w]x, with [w]x v = w x v.
template <class S>
Matrix3<S> cross_matrix(const Vector3<S>& w) noexcept {
  Matrix3<S> m;
  m << S(0), -w[2], w[1], w[2], S(0), -w[0], -w[1], w[0], S(0);
  return m;
}

/// GCRF -> ITRF with its time derivative, the pieces for states:
///   r_ITRF = R r_GCRF,  v_ITRF = R v_GCRF - omega_itrf x r_ITRF = R v_GCRF + R_dot r_GCRF,
/// with R_dot = -[omega_itrf]x R. The inverse: r_GCRF = R^T r_ITRF, v_GCRF = R^T (v_ITRF +
/// omega_itrf x r_ITRF).
template <class S = double>
struct earth_frame {
  Matrix3<S> gcrf_to_itrf;
  Vector3<S> omega_itrf;  ///< the Earth's angular velocity in ITRF coordinates [rad/s]

  Matrix3<S> rate() const noexcept { return -cross_matrix(omega_itrf) * gcrf_to_itrf; }
  Vector3<S> position_itrf(const Vector3<S>& r_gcrf) const noexcept {
    return gcrf_to_itrf * r_gcrf;
  }
  Vector3<S> velocity_itrf(const Vector3<S>& r_gcrf, const Vector3<S>& v_gcrf) const noexcept {
    const Vector3<S> r_itrf = gcrf_to_itrf * r_gcrf;
    return gcrf_to_itrf * v_gcrf - omega_itrf.cross(r_itrf);
  }
  Vector3<S> position_gcrf(const Vector3<S>& r_itrf) const noexcept {
    return gcrf_to_itrf.transpose() * r_itrf;
  }
  Vector3<S> velocity_gcrf(const Vector3<S>& r_itrf, const Vector3<S>& v_itrf) const noexcept {
    return gcrf_to_itrf.transpose() * (v_itrf + omega_itrf.cross(r_itrf));
  }
};

/// The GCRF -> ITRF frame at an instant (TT and UT1 of the same instant), with polar motion and
/// the celestial-pole offsets.
template <class S = double>
earth_frame<S> earth_frame_at(const julian_date& tt, const julian_date& ut1,
                              const polar_motion& pm = {}, const cip_offsets& dxy = {}) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  return {gcrf_to_itrf<S>(tt, ut1, pm, dxy), earth_angular_velocity_itrf<S>(tt, pm)};
}

/// The TEME -> ITRF frame at an instant: the same structure with the rotation R_pm R3(GMST82)
/// and the angular velocity W^T (0, 0, dGMST82/dt) (the rate of the TEME frame's own angle).
template <class S = double>
earth_frame<S> teme_frame_at(const julian_date& tt, const julian_date& ut1,
                             const polar_motion& pm = {}) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const Matrix3<double> polar = tirs_to_itrf<double>(tt, pm);  // once for both (teme_to_itrf's)
  const Vector3<double> w = polar * Vector3<double>(0.0, 0.0, gmst82_rate_rad_s(ut1));
  return {detail::to_scalar<S>(polar * detail::rot3(gmst82(ut1))),
          Vector3<S>(scalar_from_double<S>(w[0]), scalar_from_double<S>(w[1]),
                     scalar_from_double<S>(w[2]))};
}

// --- The common path: one UTC instant ---------------------------------------------------------

/// The time scales of one instant and its GCRF -> ITRF frame.
template <class S = double>
struct earth_orientation_instant {
  julian_date tt;        ///< TT of the instant
  julian_date ut1;       ///< UT1 of the instant
  earth_frame<S> frame;  ///< earth_frame_at(tt, ut1, pm, dxy)
};

/// The Earth's orientation at a UTC instant (a UTC Julian date as utc_to_julian_date gives it)
/// with dUT1 = UT1 - UTC [s] and polar motion: TT (utc_to_tt), UT1 (utc_to_ut1) and
/// earth_frame_at(tt, ut1, pm), so that the two dates, both plain julian_date, cannot be swapped
/// (a swap is TT - UT1 ~ 69 s of rotation, 0.29 deg, ~35 km along a low orbit). Errors: those of
/// utc_to_tt and utc_to_ut1 (dUT1, the date, the table); then tt, ut1 and the frame are NaN.
/// With a series of the IERS's values instead of constants: dipole/eop_series.hpp.
template <class S = double>
time_result<earth_orientation_instant<S>> earth_orientation_at(
    const julian_date& utc, double dut1_s = 0.0, const polar_motion& pm = {},
    const leap_second_table& table = default_leap_seconds(), const cip_offsets& dxy = {}) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  time_result<earth_orientation_instant<S>> out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.value.tt = out.value.ut1 = {nan, nan};
  out.value.frame = {Matrix3<S>::Constant(scalar_from_double<S>(nan)),
                     Vector3<S>::Constant(scalar_from_double<S>(nan))};
  const time_result<julian_date> tt = utc_to_tt(utc, table);
  if (!tt.ok()) {
    out.error = tt.error;
    return out;
  }
  const time_result<julian_date> ut1 = utc_to_ut1(utc, dut1_s, table);
  if (!ut1.ok()) {
    out.error = ut1.error;
    return out;
  }
  out.value = {tt.value, ut1.value, earth_frame_at<S>(tt.value, ut1.value, pm, dxy)};
  return out;
}

/// The same from a civil UTC time (utc_to_julian_date first; its errors as well).
template <class S = double>
time_result<earth_orientation_instant<S>> earth_orientation_at(
    const utc_civil& utc, double dut1_s = 0.0, const polar_motion& pm = {},
    const leap_second_table& table = default_leap_seconds()) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  const time_result<julian_date> jd = utc_to_julian_date(utc, table);
  if (!jd.ok()) {
    time_result<earth_orientation_instant<S>> out =
        earth_orientation_at<S>(julian_date{std::numeric_limits<double>::quiet_NaN(), 0.0});
    out.error = jd.error;
    return out;
  }
  return earth_orientation_at<S>(jd.value, dut1_s, pm, table);
}

}  // namespace dipole
