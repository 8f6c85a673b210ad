// The exact-instant path of the trajectory code (include/dipole/trajectory_field.hpp,
// body_field.hpp): instant_from_tai and the tai_instant overloads of field_along_trajectory,
// field_along_trajectory_batch and field_along_trajectory_B against the UTC Julian date path
// they replace (the date utc_julian_date(utc_from_tai(t.s, t.ps * 1e-12)), as dipole-track and
// the Python module formed it): bit for bit, errors included, at instants around the leap
// seconds of 2015-06-30 and 2016-12-31, at UTC's start in 1972, a picosecond before midnight,
// and at random instants over 1972-2040.
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "dipole/body_field.hpp"
#include "dipole/instant.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_models.hpp"
#include "support/catch.hpp"

using namespace dipole;

namespace {

/// The instant of a UTC day (MJD) and picoseconds into it.
tai_instant at(long mjd, std::int64_t ps_of_day) {
  return instant_of(utc_day_time{mjd, ps_of_day});
}

/// The date the Julian-date path formed from an instant.
julian_date date_of(const tai_instant& t) {
  return utc_julian_date(utc_from_tai(t.s, double(t.ps) * 1e-12));
}

bool same(const julian_date& a, const julian_date& b) { return a.jd1 == b.jd1 && a.jd2 == b.jd2; }

/// The instants of the test: every quarter second from 2 s before to 2 s after the midnights that
/// end the leap-second days 2015-06-30 (MJD 57203) and 2016-12-31 (MJD 57753), and a normal one
/// (2024-02-29, MJD 60369); UTC's first second and a picosecond before a midnight; random ones.
std::vector<tai_instant> instants() {
  std::vector<tai_instant> out;
  constexpr std::int64_t s = ps_per_s;
  for (const long mjd : {57203L, 57753L, 60369L}) {
    const std::int64_t day_ps = std::int64_t(utc_day_length_s(mjd, default_leap_seconds())) * s;
    for (std::int64_t q = -8; q <= 8; ++q) {
      const std::int64_t ps = day_ps + q * (s / 4);
      out.push_back(ps < day_ps ? at(mjd, ps) : at(mjd + 1, ps - day_ps));
    }
    out.push_back(at(mjd, day_ps - 1));  // the last picosecond of the day
  }
  out.push_back(at(tai_origin_mjd, 0));  // 1972-01-01T00:00:00 UTC
  out.push_back(at(tai_origin_mjd, 1));
  std::mt19937_64 rng(23);
  std::uniform_int_distribution<long> day(tai_origin_mjd, 66154);  // to 2040-01-01
  std::uniform_int_distribution<std::int64_t> ps(0, 86400 * s - 1);
  for (int k = 0; k < 3000; ++k) out.push_back(at(day(rng), ps(rng)));
  return out;
}

}  // namespace

TEST_CASE("instant_from_tai gives instant_from_utc's values of the instant's date, bit for bit",
          "[trajectory][instant][leap]") {
  const std::vector<tai_instant> ts = instants();
  for (const double dut1 : {0.0, -0.4, 0.8999}) {
    std::size_t mismatches = 0;
    for (const tai_instant& t : ts) {
      // Instants to 2040: past the built-in table's expiry, allowed (compared, not refused).
      earth_orientation_inputs eo{dut1, {}};
      eo.allow_past_leap_second_expiry = true;
      const sample_instant a = instant_from_tai(t, eo);
      const sample_instant b = instant_from_utc(date_of(t), eo);
      REQUIRE(a.ok() == b.ok());
      if (!same(a.tt, b.tt) || !same(a.ut1, b.ut1) || !(a.decimal_year == b.decimal_year))
        ++mismatches;
    }
    INFO("dUT1 " << dut1);
    CHECK(mismatches == 0);
  }
  // Inside the leap second 2016-12-31T23:59:60.5: TT is TAI + 32.184 s, TAI - UTC then 36 s
  // (37 s from the next midnight), and the decimal year is still 2016's.
  const sample_instant leap = instant_from_tai(at(57753, 86400 * ps_per_s + ps_per_s / 2), {});
  REQUIRE(leap.ok());
  CHECK(leap.tt.jd1 == 2400000.5 + 57753.0);
  CHECK(leap.decimal_year < 2017.0);
  CHECK(leap.decimal_year > 2016.99999);
  // The same first error: dUT1's, and before 1972 the date's.
  const sample_instant bad = instant_from_tai(at(60369, 0), {2.0, {}});
  CHECK(bad.error.field == time_field::dut1);
  CHECK(bad.error.problem == instant_from_utc(date_of(at(60369, 0)), {2.0, {}}).error.problem);
  const tai_instant early{5, 0};  // 5 s after 1972-01-01T00:00:00 TAI: 1971 in UTC
  const sample_instant e = instant_from_tai(early, {});
  CHECK(e.error.problem == time_problem::before_1972);
  CHECK(e.error.problem == instant_from_utc(date_of(early), {}).error.problem);
}

TEMPLATE_TEST_CASE("field_along_trajectory at an instant is the sample at its date, bit for bit",
                   "[trajectory][instant]", float, double) {
  using S = TestType;
  const auto series = std::make_unique<igrf_series<S>>(13);  // ~250 KB: not on the stack
  const trajectory_igrf_model<S> igrf(*series);
  const trajectory_dipole_model<S> dipole_model;
  earth_orientation_inputs eo{0.2, {1e-6, -2e-6}};
  eo.allow_past_leap_second_expiry = true;  // instants to 2040 (instants())
  const Vector3<S> r(S(6.5e6), S(1.2e6), S(2.1e6)), v(S(-1.5e3), S(6.9e3), S(2.4e3));
  const field_frame outs[] = {field_frame::gcrf, field_frame::teme, field_frame::itrf,
                              field_frame::ned, field_frame::orbit};
  const state_frame ins[] = {state_frame::gcrf, state_frame::eme2000, state_frame::teme,
                             state_frame::itrf};
  std::vector<tai_instant> ts = instants();
  ts.resize(60);         // the leap seconds, the midnights and a few random ones
  ts.push_back({5, 0});  // refused: before 1972
  auto same_sample = [](const trajectory_field_sample<S>& a, const trajectory_field_sample<S>& b) {
    if (a.error.problem != b.error.problem) return false;
    if (!a.ok()) return true;
    const auto bits = [](const Vector3<S>& x, const Vector3<S>& y) {
      return (x.array() == y.array()).all() || (x.array().isNaN() && y.array().isNaN()).all();
    };
    return a.decimal_year == b.decimal_year && bits(a.r_itrf_m, b.r_itrf_m) &&
           bits(a.v_itrf_m_s, b.v_itrf_m_s) && bits(a.B_T, b.B_T) && bits(a.dB_dt_T_s, b.dB_dt_T_s);
  };
  std::size_t mismatches = 0, compared = 0;
  for (const tai_instant& t : ts)
    for (const state_frame in : ins)
      for (const field_frame out : outs)
        for (const bool rate : {false, true}) {
          const julian_date jd = date_of(t);
          mismatches += !same_sample(field_along_trajectory<S>(igrf, t, r, v, in, out, rate, eo),
                                     field_along_trajectory<S>(igrf, jd, r, v, in, out, rate, eo));
          mismatches +=
              !same_sample(field_along_trajectory<S>(dipole_model, t, r, v, in, out, rate, eo),
                           field_along_trajectory<S>(dipole_model, jd, r, v, in, out, rate, eo));
          compared += 2;
        }
  CHECK(compared == ts.size() * 4 * 5 * 2 * 2);
  CHECK(mismatches == 0);

  // The batch at instants is the batch at their dates.
  const std::size_t n = ts.size();
  std::vector<julian_date> dates(n);
  std::vector<Vector3<S>> rs(n, r), vs(n, v);
  std::vector<state_frame> frames(n);
  for (std::size_t k = 0; k < n; ++k) dates[k] = date_of(ts[k]), frames[k] = ins[k % 4];
  for (const field_frame out : outs) {
    std::vector<trajectory_field_sample<S>> a(n), b(n);
    field_along_trajectory_batch<S>(igrf, n, ts.data(), rs.data(), vs.data(), frames.data(), out,
                                    eo, a.data());
    field_along_trajectory_batch<S>(igrf, n, dates.data(), rs.data(), vs.data(), frames.data(), out,
                                    eo, b.data());
    std::size_t batch_mismatches = 0;
    for (std::size_t k = 0; k < n; ++k) batch_mismatches += !same_sample(a[k], b[k]);
    CHECK(batch_mismatches == 0);
    CHECK(!a.back().ok());  // the refused instant was reached
  }

  // The body frame: an inertial attitude and the orbit-aligned one.
  const auto q = make_inertial_attitude<S>(S(0.8), S(0.2), S(-0.4), S(0.4));
  REQUIRE(q.ok());
  const attitude_source<S> aligned = attitude_source<S>::orbit_aligned();
  for (const tai_instant& t : ts)
    for (const attitude_source<S>* body : {&q.value, &aligned}) {
      const auto a =
          field_along_trajectory_B<S>(igrf, t, 10.0, r, v, state_frame::gcrf, *body, true, eo);
      const auto b = field_along_trajectory_B<S>(igrf, date_of(t), 10.0, r, v, state_frame::gcrf,
                                                 *body, true, eo);
      CHECK(same_sample(a, b));
    }
}
