#pragma once
// The field along a trajectory: for a state (r, v) in GCRF, EME2000, TEME or ITRF at a UTC
// instant, the field of a model at that instant's own decimal year, in GCRF, TEME, ITRF, the
// local geodetic NED frame or the orbit frame, with its time derivative seen in that frame.
// docs/time-and-frames.md defines the frames and time scales.
//
// The model is any adapter of dipole/trajectory_models.hpp. Its year follows the sample:
// decimal_year(utc) of dipole/time.hpp for every sample, no epoch held over a run.
//
// Rates, "seen in the frame F": for B_F = C_FE B_E with C_FE turning,
//   dB_F/dt = C_FE dB_E/dt + (dC_FE/dt) B_E
// and dB_E/dt = (spatial part along the ECEF velocity) + (secular variation at fixed r):
//   inertial (GCRF, TEME):  dC_IE/dt = C_IE [w x]  (w: the Earth's angular velocity, ITRF
//                           components; dC_EI/dt = -[w x] C_EI, dipole/earth_orientation.hpp),
//                           so dB_I/dt = C_IE (dB_E/dt + w x B_E);
//   NED (geodetic):         the frame turns relative to ITRF with the transport rate
//                           rho = (l' cos(lat), -lat', -l' sin(lat)) (NED components), with
//                           lat' = v_N / (M + h), l' cos(lat) = v_E / (N + h) (M, N the WGS84
//                           meridian and prime-vertical radii), so dB_NED/dt = C_NE dB_E/dt -
//                           rho x B_NED; undefined at the poles (l' sin(lat) diverges);
//   orbit frame O:          from the GCRF state, dB_O/dt = C_ON dB_N/dt - w_ON_O x B_O
//                           (dipole/frames.hpp: in-plane acceleration, no roll rate).
// The secular variation is the model's own (the adapter's field_and_rate_E: the time rule's rate
// of the coefficients, per second of the sample's year): IGRF is linear in time between its
// 5-year epochs, so the rate is piecewise constant and takes, at an epoch instant, the slope of
// the segment that starts there (dipole/igrf_model.hpp). Its size: tens of nT per year,
// ~1e-6 nT/s. The Earth's rotation vector is the constant-rate one
// (precession-nutation and polar-motion rates, < 3e-11 rad/s, are left out: a relative 4e-7 of the
// rotation term; docs/time-and-frames.md).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include "dipole/earth_orientation.hpp"
#include "dipole/eop_series.hpp"
#include "dipole/frames.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/instant.hpp"
#include "dipole/ned.hpp"
#include "dipole/scalar.hpp"
#include "dipole/time.hpp"
#include "dipole/trajectory_models.hpp"

namespace dipole {

/// The frame of the given state.
enum class state_frame : unsigned char { gcrf, eme2000, teme, itrf };
/// The frame of the field components.
enum class field_frame : unsigned char { gcrf, teme, itrf, ned, orbit };

/// The Earth-orientation inputs: dUT1 = UT1 - UTC [s] (|dUT1| < 0.9 s) and polar motion as
/// constants, or a series of the IERS's values (dipole/eop_series.hpp, validated by the
/// caller), interpolated at each sample, with its celestial-pole offsets where it has them. A
/// series that is not empty replaces the constants. The leap-second table turns each UTC time
/// into TAI (and gives its decimal year): the built-in one, or one read at run time (it views
/// the caller's entries, which must outlive the inputs, as the series does). A UTC day on or
/// after the table's expiry (past_expiry, dipole/time.hpp) is an error value
/// (time_problem::past_table_expiry), unless the caller allows it (a program that warns
/// instead, as dipole-track does: the table may then miss a leap second announced since).
struct earth_orientation_inputs {
  double dut1_s = 0.0;
  polar_motion pm{};
  eop_series series{};
  leap_second_table leap_seconds = default_leap_seconds();
  bool allow_past_leap_second_expiry = false;
};

/// Why a sample has no field.
enum class trajectory_field_problem : unsigned char {
  none,
  bad_time,                ///< the UTC instant or dUT1 is refused (see `time`)
  outside_eop_series,      ///< the instant is outside the Earth-orientation series (see `eop`)
  year_not_valid,          ///< the model does not accept the sample's decimal year
  state_not_finite,        ///< a position or velocity component is NaN or infinite
  attitude_not_available,  ///< the body frame's attitude cannot be had then (body_field.hpp)
};

constexpr const char* to_string(trajectory_field_problem p) noexcept {
  switch (p) {
    case trajectory_field_problem::none: return "ok";
    case trajectory_field_problem::bad_time: return "the time is refused";
    case trajectory_field_problem::outside_eop_series:
      return "the time is outside the Earth-orientation series";
    case trajectory_field_problem::year_not_valid:
      return "the decimal year is outside the model's validity";
    case trajectory_field_problem::state_not_finite: return "the state must be finite";
    case trajectory_field_problem::attitude_not_available:
      return "the attitude is not available at the sample";
  }
  return "unknown";
}

/// The error value: the problem, the time error behind bad_time, the series' error behind
/// outside_eop_series, and for year_not_valid the year and the years the model accepts.
struct trajectory_field_error {
  trajectory_field_problem problem = trajectory_field_problem::none;
  time_error time{};
  double decimal_year = 0.0;
  double valid_from_year = 0.0;
  double valid_until_year = 0.0;
  eop_error eop{};

  constexpr bool ok() const noexcept { return problem == trajectory_field_problem::none; }
};

/// One sample of the field along the trajectory.
template <class S>
struct trajectory_field_sample {
  Vector3<S> r_itrf_m = Vector3<S>::Zero();         ///< position, ITRF [m]
  Vector3<S> v_itrf_m_s = Vector3<S>::Zero();       ///< velocity relative to ITRF, ITRF components
  geodetic_position<S> geodetic{S(0), S(0), S(0)};  ///< WGS84 latitude, longitude, height
  double decimal_year = 0.0;                        ///< the model's time for this sample
  Vector3<S> B_T = Vector3<S>::Zero();              ///< B in the requested frame [T]
  Vector3<S> dB_dt_T_s = Vector3<S>::Zero();        ///< dB/dt seen in that frame [T/s] (if asked)
  trajectory_field_error error{};

  constexpr bool ok() const noexcept { return error.ok(); }
};

/// The instants a sample needs, from its UTC Julian date: TT, UT1 and the decimal year, and the
/// polar motion and celestial-pole offsets at the instant.
struct sample_instant {
  julian_date tt{};
  julian_date ut1{};
  double decimal_year = 0.0;
  polar_motion pm{};
  cip_offsets dxy{};
  time_error error{};
  eop_error eop{};  ///< the series' refusal of the instant (outside its span)

  constexpr bool ok() const noexcept { return error.ok() && eop.ok(); }
};

namespace detail {
/// The sample's instants from its UTC day and second `s`: the Earth orientation (the series'
/// values at that second, or the constants), then TT, UT1 and the decimal year.
inline sample_instant sample_instant_of_split(const utc_day_seconds& s,
                                              const earth_orientation_inputs& eo,
                                              const leap_second_table& table) noexcept {
  sample_instant out;
  if (!eo.allow_past_leap_second_expiry && past_expiry(s.mjd, table))
    return out.error = {time_field::julian_date, time_problem::past_table_expiry,
                        double(table.expires_mjd)},
           out;
  double dut1_s = eo.dut1_s;
  out.pm = eo.pm;
  if (eo.series.size > 0) {
    const eop_result<eop_values> v = eop_at(eo.series, s.mjd, s.seconds, table);
    if (!v.ok()) return out.eop = v.error, out;
    dut1_s = v.value.dut1_s;
    out.pm = v.value.pm;
    out.dxy = v.value.dxy;  // zero where the series has none
  }
  if (const time_error e = validate_dut1(dut1_s); !e.ok()) return out.error = e, out;
  out.tt = tai_to_tt(tai_from_split(s));
  out.ut1 = ut1_from_split(s, dut1_s);
  out.decimal_year = decimal_year_from_split(s);
  return out;
}
}  // namespace detail

/// utc_to_tt, utc_to_ut1 and decimal_year of utc with eo's leap-second table (the same values
/// and the same first error: the date's, the table's expiry, then dUT1's, or the series'), from
/// one split of the date into its UTC day and seconds; dUT1, polar motion and dX, dY from eo's
/// series where it has one.
inline sample_instant instant_from_utc(const julian_date& utc,
                                       const earth_orientation_inputs& eo) noexcept {
  const leap_second_table& table = eo.leap_seconds;
  const time_result<detail::utc_day_seconds> s = detail::split_utc(utc, table);
  if (!s.ok()) {
    sample_instant out;
    out.error = s.error;
    return out;
  }
  return detail::sample_instant_of_split(s.value, eo, table);
}

/// instant_from_utc of the exact instant t: the same values, bit for bit, as of its UTC Julian
/// date utc_julian_date(utc_from_tai(t.s, t.ps * 1e-12)), and the same first error. The UTC day
/// and second come from the instant's integers, so the date is neither formed as two doubles
/// nor split back into its day: the arithmetic left is split_utc's on the day fraction (the
/// same roundings, hence the same bits). An instant before the table's first day, or beyond the
/// dates split_utc takes, goes through the date to get its error.
inline sample_instant instant_from_tai(const tai_instant& t,
                                       const earth_orientation_inputs& eo) noexcept {
  const leap_second_table& table = eo.leap_seconds;
  const utc_split u = utc_from_tai(t.s, double(t.ps) * 1e-12, table);
  const double mjd_limit = 3.0e6;  // split_utc's: day numbers beyond year 9999 are refused
  if (!detail::check_table_usable(table).ok() || u.mjd < first_table_mjd(table) ||
      t.s < tai_at_utc_midnight(first_table_mjd(table), table) || !(double(u.mjd) < mjd_limit))
    return instant_from_utc(utc_julian_date(u, table), eo);
  // split_utc of {2400000.5 + mjd, jd2}: the day part is exact, the fraction is jd2 itself.
  const double jd2 = (double(u.second_of_day) + u.fraction) / utc_day_length_s(u.mjd, table);
  detail::utc_day_seconds day{u.mjd, jd2, 0, 0.0};
  if (jd2 >= 1.0) day.seconds = jd2 - 1.0, ++day.mjd;
  day.tai_minus_utc_s = tai_minus_utc_on(day.mjd, table);
  day.day_length_s =
      seconds_per_day + double(tai_minus_utc_on(day.mjd + 1, table) - day.tai_minus_utc_s);
  day.seconds *= day.day_length_s;
  return detail::sample_instant_of_split(day, eo, table);
}

namespace detail {
template <class S>
bool finite_state(const Vector3<S>& r, const Vector3<S>& v) noexcept {
  return all_finite_real(r) && all_finite_real(v);
}

/// The transport rate of the geodetic NED frame relative to ITRF, NED components [rad/s].
template <class S>
Vector3<S> ned_transport_rate(const geodetic_position<S>& g, const Vector3<S>& v_ned) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S a = scalar_cast<S>(wgs84::semi_major_axis_m);
  const S e2 = scalar_cast<S>(wgs84::eccentricity_squared);
  const S sl = sin(g.lat_rad), cl = cos(g.lat_rad);
  const S w = sqrt(S(1) - e2 * sl * sl);
  const S N = a / w;                          // prime-vertical radius of curvature
  const S M = a * (S(1) - e2) / (w * w * w);  // meridian radius of curvature
  const S lat_rate = v_ned[0] / (M + g.height_m);
  const S lon_rate_cos = v_ned[1] / (N + g.height_m);  // l' cos(lat)
  return Vector3<S>(lon_rate_cos, -lat_rate, -lon_rate_cos * sl / cl);
}
}  // namespace detail

namespace detail {

/// What a sample computes before its field and uses after it: the GCRF <-> ITRF frame (the
/// identity unless a GCRF quantity is used), the GCRF state, and the instants (a TEME output
/// frame is made from them).
template <class S>
struct trajectory_frames {
  earth_frame<S> ef{Matrix3<S>::Identity(), Vector3<S>::Zero()};
  Vector3<S> r_I = Vector3<S>::Zero(), v_I = Vector3<S>::Zero();
  julian_date tt{}, ut1{};
  polar_motion pm{};  ///< the sample's (the constant or the series' value)
};

/// The sample up to its field: out's error (if any), decimal year, ITRF state and geodetic
/// position, and the frames trajectory_finish needs.
/// The sample's instants: of a UTC Julian date, or of an exact instant (the same bits).
inline sample_instant instant_of(const julian_date& utc,
                                 const earth_orientation_inputs& eo) noexcept {
  return instant_from_utc(utc, eo);
}
inline sample_instant instant_of(const tai_instant& t,
                                 const earth_orientation_inputs& eo) noexcept {
  return instant_from_tai(t, eo);
}

template <class S, class Model, class Time>
trajectory_frames<S> trajectory_prelude(const Model& model, const Time& utc, const Vector3<S>& r_m,
                                        const Vector3<S>& v_m_s, state_frame in_frame,
                                        field_frame out_frame, const earth_orientation_inputs& eo,
                                        trajectory_field_sample<S>& out) noexcept {
  trajectory_frames<S> fr;
  out = trajectory_field_sample<S>{};
  if (!finite_state(r_m, v_m_s)) {
    out.error.problem = trajectory_field_problem::state_not_finite;
    return fr;
  }
  const sample_instant when = instant_of(utc, eo);
  if (!when.ok()) {
    out.error.problem = when.error.ok() ? trajectory_field_problem::outside_eop_series
                                        : trajectory_field_problem::bad_time;
    out.error.time = when.error;
    out.error.eop = when.eop;
    return fr;
  }
  fr.tt = when.tt;
  fr.ut1 = when.ut1;
  fr.pm = when.pm;
  out.decimal_year = when.decimal_year;
  const field_model_check valid = model.check(when.decimal_year);
  if (!valid.ok()) {
    out.error = {trajectory_field_problem::year_not_valid,
                 {},
                 when.decimal_year,
                 valid.valid_from_year,
                 valid.valid_until_year};
    return fr;
  }

  // The state in GCRF and in ITRF. The GCRF frame (precession-nutation: most of a sample's
  // cost) only where a GCRF quantity is used: a GCRF or EME2000 state, GCRF or orbit components.
  const bool gcrf_used = in_frame == state_frame::gcrf || in_frame == state_frame::eme2000 ||
                         out_frame == field_frame::gcrf || out_frame == field_frame::orbit;
  earth_frame<S>& ef = fr.ef;
  if (gcrf_used) ef = earth_frame_at<S>(when.tt, when.ut1, when.pm, when.dxy);
  Vector3<S> r_I = r_m, v_I = v_m_s, r_E = r_m, v_E = v_m_s;
  switch (in_frame) {
    case state_frame::eme2000: {
      const Matrix3<S> to_gcrf = gcrf_to_eme2000<S>().transpose();
      r_I = to_gcrf * r_m;
      v_I = to_gcrf * v_m_s;
    }
      [[fallthrough]];
    case state_frame::gcrf:
      r_E = ef.position_itrf(r_I);
      v_E = ef.velocity_itrf(r_I, v_I);
      break;
    case state_frame::teme: {
      const earth_frame<S> tf = teme_frame_at<S>(when.tt, when.ut1, when.pm);
      r_E = tf.position_itrf(r_m);
      v_E = tf.velocity_itrf(r_m, v_m_s);
      if (gcrf_used) r_I = ef.position_gcrf(r_E), v_I = ef.velocity_gcrf(r_E, v_E);
      break;
    }
    case state_frame::itrf:
      r_E = r_m;
      v_E = v_m_s;
      if (gcrf_used) r_I = ef.position_gcrf(r_E), v_I = ef.velocity_gcrf(r_E, v_E);
      break;
  }
  fr.r_I = r_I;
  fr.v_I = v_I;
  out.r_itrf_m = r_E;
  out.v_itrf_m_s = v_E;
  out.geodetic = geodetic_from_position_E<S>(r_E);
  return fr;
}

/// The sample after its field: B_E (and with want_rate dB_E/dt, both ECEF components) in
/// out_frame, into out.
template <class S>
void trajectory_finish(const trajectory_frames<S>& fr, const Vector3<S>& B_E,
                       const Vector3<S>& dB_E, field_frame out_frame, bool want_rate,
                       trajectory_field_sample<S>& out) noexcept {
  const earth_frame<S>& ef = fr.ef;
  const Vector3<S>& w_E = ef.omega_itrf;
  switch (out_frame) {
    case field_frame::itrf:
      out.B_T = B_E;
      out.dB_dt_T_s = dB_E;
      break;
    case field_frame::gcrf:
      out.B_T = ef.gcrf_to_itrf.transpose() * B_E;
      if (want_rate) out.dB_dt_T_s = ef.gcrf_to_itrf.transpose() * (dB_E + w_E.cross(B_E));
      break;
    case field_frame::teme: {
      const earth_frame<S> tf = teme_frame_at<S>(fr.tt, fr.ut1, fr.pm);
      out.B_T = tf.gcrf_to_itrf.transpose() * B_E;  // gcrf_to_itrf holds TEME -> ITRF here
      if (want_rate)
        out.dB_dt_T_s = tf.gcrf_to_itrf.transpose() * (dB_E + tf.omega_itrf.cross(B_E));
      break;
    }
    case field_frame::ned: {
      using std::cos;
      using std::sin;
      const S sl = sin(out.geodetic.lat_rad), cl = cos(out.geodetic.lat_rad);
      const S so = sin(out.geodetic.lon_rad), co = cos(out.geodetic.lon_rad);
      // The geodetic NED frame is dcm_NED_E at the geodetic colatitude (dipole/geodetic.hpp).
      const Matrix3<S> C_NE = dcm_NED_E_from_trig<S>(cl, sl, so, co);
      out.B_T = C_NE * B_E;
      if (want_rate) {
        const Vector3<S> rho = ned_transport_rate<S>(out.geodetic, C_NE * out.v_itrf_m_s);
        out.dB_dt_T_s = rate_in_turning_frame<S>(C_NE, rho, out.B_T, dB_E);
      }
      break;
    }
    case field_frame::orbit: {
      const Matrix3<S> C_ON = dcm_ON<S>(fr.r_I, fr.v_I);
      const Matrix3<S> C_NE = ef.gcrf_to_itrf.transpose();
      const Vector3<S> B_N = C_NE * B_E;
      out.B_T = C_ON * B_N;
      if (want_rate) {
        const Vector3<S> dB_N = C_NE * (dB_E + w_E.cross(B_E));
        out.dB_dt_T_s = rate_O_from_N<S>(C_ON, omega_ON_O<S>(fr.r_I, fr.v_I), out.B_T, dB_N);
      }
      break;
    }
  }
  if (!want_rate) out.dB_dt_T_s = Vector3<S>::Constant(quiet_nan<S>());
}

/// Whether Model has field_E_batch (dipole/trajectory_models.hpp).
template <class Model, class S, class = void>
struct has_field_E_batch : std::false_type {};
template <class Model, class S>
struct has_field_E_batch<
    Model, S,
    std::void_t<decltype(std::declval<const Model&>().field_E_batch(
        std::size_t{}, static_cast<const double*>(nullptr), static_cast<const S*>(nullptr),
        static_cast<const S*>(nullptr), static_cast<const S*>(nullptr), static_cast<S*>(nullptr),
        static_cast<S*>(nullptr), static_cast<S*>(nullptr)))>> : std::true_type {};

}  // namespace detail

namespace detail {
template <class S, class Model, class Time>
trajectory_field_sample<S> field_along_trajectory_at(const Model& model, const Time& utc,
                                                     const Vector3<S>& r_m, const Vector3<S>& v_m_s,
                                                     state_frame in_frame, field_frame out_frame,
                                                     bool want_rate,
                                                     const earth_orientation_inputs& eo) noexcept;
template <class S, class Model, class Time>
void field_along_trajectory_batch_at(const Model& model, std::size_t count, const Time* utc,
                                     const Vector3<S>* r_m, const Vector3<S>* v_m_s,
                                     const state_frame* in_frame, field_frame out_frame,
                                     const earth_orientation_inputs& eo,
                                     trajectory_field_sample<S>* out) noexcept;
}  // namespace detail

/// The field of `model` (an adapter of dipole/trajectory_models.hpp) at the state (r_m, v_m_s)
/// given in `in_frame` at the UTC Julian date utc, in `out_frame`; with `want_rate`, also its
/// time derivative seen in out_frame. noexcept, no allocation.
template <class S, class Model>
trajectory_field_sample<S> field_along_trajectory(
    const Model& model, const julian_date& utc, const Vector3<S>& r_m, const Vector3<S>& v_m_s,
    state_frame in_frame, field_frame out_frame, bool want_rate,
    const earth_orientation_inputs& eo = {}) noexcept {
  return detail::field_along_trajectory_at<S>(model, utc, r_m, v_m_s, in_frame, out_frame,
                                              want_rate, eo);
}

/// The same at the exact instant t (dipole/instant.hpp): the sample of its UTC Julian date,
/// bit for bit, without the date (instant_from_tai).
template <class S, class Model>
trajectory_field_sample<S> field_along_trajectory(
    const Model& model, const tai_instant& t, const Vector3<S>& r_m, const Vector3<S>& v_m_s,
    state_frame in_frame, field_frame out_frame, bool want_rate,
    const earth_orientation_inputs& eo = {}) noexcept {
  return detail::field_along_trajectory_at<S>(model, t, r_m, v_m_s, in_frame, out_frame, want_rate,
                                              eo);
}

template <class S, class Model, class Time>
trajectory_field_sample<S> detail::field_along_trajectory_at(
    const Model& model, const Time& utc, const Vector3<S>& r_m, const Vector3<S>& v_m_s,
    state_frame in_frame, field_frame out_frame, bool want_rate,
    const earth_orientation_inputs& eo) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  trajectory_field_sample<S> out;
  const detail::trajectory_frames<S> fr =
      detail::trajectory_prelude(model, utc, r_m, v_m_s, in_frame, out_frame, eo, out);
  if (!out.ok()) return out;
  // One model per sample: with the rate, B and dB_E/dt (along the ECEF velocity, plus the
  // secular variation at fixed r) come from the same one.
  Vector3<S> B_E, dB_E = Vector3<S>::Zero();
  if (want_rate) {
    const field_and_rate<S> f =
        model.field_and_rate_E(out.decimal_year, out.r_itrf_m, out.v_itrf_m_s);
    B_E = f.B_E;
    dB_E = f.dB_E_dt_T_s;
  } else {
    B_E = model.field_E(out.decimal_year, out.r_itrf_m);
  }
  detail::trajectory_finish<S>(fr, B_E, dB_E, out_frame, want_rate, out);
  return out;
}

/// field_along_trajectory without the rate at `count` samples (utc[k], r_m[k], v_m_s[k],
/// in_frame[k]) into out[k]: the same values, with the field of a model that has field_E_batch
/// (IGRF, WMM: the series batch, each sample at its own year) synthesised many samples at a
/// time. A sample with an error gets it, as field_along_trajectory gives it. noexcept, no
/// allocation: 32 samples' frames (about 6 KB in double) on the stack.
template <class S, class Model>
void field_along_trajectory_batch(const Model& model, std::size_t count, const julian_date* utc,
                                  const Vector3<S>* r_m, const Vector3<S>* v_m_s,
                                  const state_frame* in_frame, field_frame out_frame,
                                  const earth_orientation_inputs& eo,
                                  trajectory_field_sample<S>* out) noexcept {
  detail::field_along_trajectory_batch_at<S>(model, count, utc, r_m, v_m_s, in_frame, out_frame, eo,
                                             out);
}

/// The same at exact instants t[k] (the samples of their UTC Julian dates, bit for bit).
template <class S, class Model>
void field_along_trajectory_batch(const Model& model, std::size_t count, const tai_instant* t,
                                  const Vector3<S>* r_m, const Vector3<S>* v_m_s,
                                  const state_frame* in_frame, field_frame out_frame,
                                  const earth_orientation_inputs& eo,
                                  trajectory_field_sample<S>* out) noexcept {
  detail::field_along_trajectory_batch_at<S>(model, count, t, r_m, v_m_s, in_frame, out_frame, eo,
                                             out);
}

template <class S, class Model, class Time>
void detail::field_along_trajectory_batch_at(const Model& model, std::size_t count, const Time* utc,
                                             const Vector3<S>* r_m, const Vector3<S>* v_m_s,
                                             const state_frame* in_frame, field_frame out_frame,
                                             const earth_orientation_inputs& eo,
                                             trajectory_field_sample<S>* out) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  constexpr std::size_t chunk = 32;
  detail::trajectory_frames<S> fr[chunk];
  std::size_t index[chunk];
  double year[chunk];
  S x[chunk], y[chunk], z[chunk];
  for (std::size_t from = 0; from < count; from += chunk) {
    const std::size_t n = count - from < chunk ? count - from : chunk;
    std::size_t g = 0;  // the samples of the chunk that reach their field
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = from + j;
      trajectory_field_sample<S>& o = out[k];
      fr[j] = detail::trajectory_prelude(model, utc[k], r_m[k], v_m_s[k], in_frame[k], out_frame,
                                         eo, o);
      if (!o.ok()) continue;
      index[g] = j;
      year[g] = o.decimal_year;
      x[g] = o.r_itrf_m[0], y[g] = o.r_itrf_m[1], z[g] = o.r_itrf_m[2];
      ++g;
    }
    if constexpr (detail::has_field_E_batch<Model, S>::value) {
      model.field_E_batch(g, year, x, y, z, x, y, z);  // in place: B over the positions
    } else {
      for (std::size_t q = 0; q < g; ++q) {
        const Vector3<S> B = model.field_E(year[q], Vector3<S>(x[q], y[q], z[q]));
        x[q] = B[0], y[q] = B[1], z[q] = B[2];
      }
    }
    for (std::size_t q = 0; q < g; ++q) {
      const std::size_t j = index[q];
      detail::trajectory_finish<S>(fr[j], Vector3<S>(x[q], y[q], z[q]), Vector3<S>::Zero(),
                                   out_frame, false, out[from + j]);
    }
  }
}

}  // namespace dipole
