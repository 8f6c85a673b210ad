// The Earth-orientation series (include/dipole/eop_series.hpp): linear interpolation between
// entries, hand-derived; UT1 - UTC across the leap second at the end of 2016-12-31 (the step
// removed, UT1 continuous through 23:59:60); the span, the predicted flag, the missing dX, dY;
// validate(); and the series through instant_from_utc and field_along_trajectory (the same as
// the constants it interpolates to). The values against astropy: test_eop_astropy.cpp.
#include <cmath>
#include <cstring>
#include <limits>

#include "dipole/eop_series.hpp"
#include "dipole/instant.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_models.hpp"
#include "support/catch.hpp"

namespace {

constexpr double missing = std::numeric_limits<double>::quiet_NaN();
constexpr double arcsec = dipole::rad_per_arcsec;

// Four days around the leap second at the end of 2016-12-31 (MJD 57753), the values of IERS
// finals2000A (Bulletin B) rounded; the last two days predicted and without dX, dY.
const dipole::eop_entry leap_days[] = {
    {57752, -0.4078, 0.0743 * arcsec, 0.2705 * arcsec, 0.1e-3 * arcsec, -0.2e-3 * arcsec, 1.0e-3,
     false},
    {57753, -0.4089, 0.0756 * arcsec, 0.2697 * arcsec, 0.3e-3 * arcsec, -0.1e-3 * arcsec, 1.2e-3,
     false},
    {57754, 0.5912, 0.0771 * arcsec, 0.2688 * arcsec, missing, missing, 0.9e-3, true},
    {57755, 0.5903, 0.0785 * arcsec, 0.2679 * arcsec, missing, missing, 0.8e-3, true},
};
const dipole::eop_series series{leap_days, 4};

dipole::tai_instant utc(const char* text) {
  dipole::tai_instant t;
  REQUIRE(dipole::parse_instant(text, dipole::time_scale::utc, {}, t).ok());
  return t;
}

}  // namespace

TEST_CASE("eop_series: linear between entries, hand-derived", "[eop]") {
  REQUIRE(dipole::validate(series).ok());
  // 2016-12-30 06:00 UTC: a quarter of the way from the first entry to the second.
  const auto v = dipole::eop_values_at(series, utc("2016-12-30T06:00:00Z"));
  REQUIRE(v.ok());
  // f = 0.25 exactly; each value u0 + f (u1 - u0): a few ulps of the operands (< 1e-16 s,
  // < 1e-21 rad), so 1e-15 relative is loose by ten.
  CHECK(v.value.dut1_s == Approx(-0.4078 + 0.25 * (-0.4089 + 0.4078)).epsilon(1e-15));
  CHECK(v.value.pm.xp_rad == Approx((0.0743 + 0.25 * 0.0013) * arcsec).epsilon(1e-15));
  CHECK(v.value.pm.yp_rad == Approx((0.2705 - 0.25 * 0.0008) * arcsec).epsilon(1e-15));
  CHECK(v.value.has_dxy);
  CHECK(v.value.dxy.dx_rad == Approx(0.15e-3 * arcsec).epsilon(1e-14));
  CHECK(v.value.dxy.dy_rad == Approx(-0.175e-3 * arcsec).epsilon(1e-14));
  CHECK(v.value.lod_s == Approx(1.05e-3).epsilon(1e-14));
  CHECK_FALSE(v.value.predicted);
  // The same instant as a UTC Julian date gives the same values (the day fraction 0.25 exact).
  const auto j = dipole::eop_values_at(series, dipole::julian_date{2400000.5 + 57752, 0.25});
  REQUIRE(j.ok());
  CHECK(j.value.dut1_s == v.value.dut1_s);
  CHECK(j.value.pm.xp_rad == v.value.pm.xp_rad);
  // At an entry's own midnight: that entry's values (f = 0, the sums exact).
  const auto at = dipole::eop_values_at(series, utc("2016-12-31T00:00:00Z"));
  REQUIRE(at.ok());
  CHECK(at.value.dut1_s == -0.4089);
  CHECK(at.value.pm.yp_rad == 0.2697 * arcsec);
}

TEST_CASE("eop_series: UT1 - UTC across the 2016-12-31 leap second, the step removed", "[eop]") {
  // 2016-12-31T12:00:00: f = 43200 / 86401 (the day has 86401 s); UT1 - TAI is interpolated,
  // so UT1 - UTC = u0 + f (u1 - u0 - 1).
  const double f = 43200.0 / 86401.0;
  const auto mid = dipole::eop_values_at(series, utc("2016-12-31T12:00:00Z"));
  REQUIRE(mid.ok());
  // The formula's few roundings on values below 1 s: 1e-15 s.
  CHECK(std::fabs(mid.value.dut1_s - (-0.4089 + f * (0.5912 + 0.4089 - 1.0))) <= 1e-15);
  // Through 23:59:60, UT1 = (UTC seconds of the day) + (UT1 - UTC) runs on at the rate of TAI:
  // from 23:59:59.5 to 23:59:60.5 and to 00:00:00.5 of the next day, one second each, to the
  // drift of UT1 - TAI over that second: 1.2e-9 s/s on 12-31, -1.04e-8 s/s on 01-01 (the
  // entries' slopes), so below 1.1e-8 s, plus rounding at 86400 s (ulp 1.5e-11 s).
  auto ut1_seconds = [](const char* text, double seconds_of_day_s) {
    const auto v = dipole::eop_values_at(series, utc(text));
    REQUIRE(v.ok());
    return seconds_of_day_s + v.value.dut1_s;
  };
  const double before = ut1_seconds("2016-12-31T23:59:59.5Z", 86399.5);
  const double inside = ut1_seconds("2016-12-31T23:59:60.5Z", 86400.5);
  // UT1's Julian date counts 86400 s a day: the next day's 0 h UTC is 86400 s on from 12-31's.
  const double after = ut1_seconds("2017-01-01T00:00:00.5Z", 86400.0 + 0.5);
  CHECK(std::fabs((inside - before) - 1.0) <= 1.1e-8);
  CHECK(std::fabs((after - inside) - 1.0) <= 1.1e-8);
  // Interpolating UT1 - UTC through the jump instead would put 23:59:60.5 at about -0.41 + 1 s:
  // the check above fails by ~1 s.
  CHECK(std::fabs(inside - (86400.5 - 0.4089)) <= 1e-4);
  // The next day's values are predicted: an instant using them says so.
  CHECK(mid.value.predicted);
  // dX, dY missing at the third entry: not applied between the second and the third.
  CHECK_FALSE(mid.value.has_dxy);
  CHECK(mid.value.dxy.dx_rad == 0.0);
  CHECK(std::isnan(mid.value.lod_s) == false);
}

TEST_CASE("eop_series: a time outside the series names its span", "[eop]") {
  const auto before = dipole::eop_values_at(series, utc("2016-12-29T23:59:59Z"));
  CHECK(before.error.problem == dipole::eop_problem::outside);
  CHECK(before.error.first_mjd == 57752);
  CHECK(before.error.last_mjd == 57755);
  const auto after = dipole::eop_values_at(series, utc("2017-01-02T00:00:00.001Z"));
  CHECK(after.error.problem == dipole::eop_problem::outside);
  const std::string text = dipole::message(after.error).text;
  CHECK(text.find("outside the Earth-orientation series, MJD 57752 to 57755 (2016-12-30 to "
                  "2017-01-02)") != std::string::npos);
  // The last entry's own midnight is inside.
  const auto last = dipole::eop_values_at(series, utc("2017-01-02T00:00:00Z"));
  REQUIRE(last.ok());
  CHECK(last.value.dut1_s == 0.5903);
  const auto bad = dipole::eop_values_at(series, dipole::julian_date{missing, 0.0});
  CHECK(bad.error.problem == dipole::eop_problem::bad_time);
}

TEST_CASE("eop_series: validate", "[eop]") {
  CHECK(dipole::validate(dipole::eop_series{}).problem == dipole::eop_problem::empty);
  dipole::eop_entry e[3] = {leap_days[0], leap_days[1], leap_days[2]};  // the first three
  e[2].mjd = 57753;
  auto v = dipole::validate(dipole::eop_series{e, 3});
  CHECK(v.problem == dipole::eop_problem::not_ordered);
  CHECK(v.index == 2);
  e[2].mjd = 57754;
  e[1].xp_rad = missing;
  CHECK(dipole::validate(dipole::eop_series{e, 3}).problem == dipole::eop_problem::not_finite);
  e[1].xp_rad = 0.0;
  e[1].dut1_s = 0.9;
  CHECK(dipole::validate(dipole::eop_series{e, 3}).problem == dipole::eop_problem::dut1_too_large);
  e[1].dut1_s = 0.0;
  e[0].mjd = 41316;
  CHECK(dipole::validate(dipole::eop_series{e, 3}).problem == dipole::eop_problem::before_1972);
  // A single entry: only its own midnight.
  const dipole::eop_series one{leap_days, 1};
  CHECK(dipole::eop_values_at(one, utc("2016-12-30T00:00:00Z")).ok());
  CHECK_FALSE(dipole::eop_values_at(one, utc("2016-12-30T00:00:01Z")).ok());
}

TEST_CASE("eop_series through the trajectory: the same sample as its interpolated constants",
          "[eop]") {
  const dipole::trajectory_dipole_model<double> model;
  const dipole::Vector3<double> r(6778137.0, 1000.0, 2000.0), v(0.0, 7668.0, 10.0);
  for (const char* text : {"2016-12-30T06:00:00Z", "2016-12-31T23:59:60.5Z"}) {
    const dipole::tai_instant t = utc(text);
    const dipole::julian_date jd = dipole::utc_julian_date(dipole::utc_from_tai(t.s, 0.0));
    const auto values = dipole::eop_values_at(series, jd);
    REQUIRE(values.ok());
    dipole::earth_orientation_inputs with_series;
    with_series.series = series;
    dipole::earth_orientation_inputs constants{values.value.dut1_s, values.value.pm, {}};
    for (auto frame : {dipole::state_frame::gcrf, dipole::state_frame::teme}) {
      const auto a = dipole::field_along_trajectory<double>(
          model, jd, r, v, frame, dipole::field_frame::gcrf, true, with_series);
      const auto b = dipole::field_along_trajectory<double>(
          model, jd, r, v, frame, dipole::field_frame::gcrf, true, constants);
      REQUIRE(a.ok());
      REQUIRE(b.ok());
      if (frame == dipole::state_frame::teme || !values.value.has_dxy) {
        // No dX, dY in the ITRF position (a TEME state's does not use the CIP; none at the leap
        // second): the same numbers to the bit; the GCRF field too where there are none.
        CHECK(a.r_itrf_m == b.r_itrf_m);
        if (!values.value.has_dxy) CHECK(a.B_T == b.B_T);
      } else {
        // With dX, dY (0.15, -0.175 mas here): the CIP's offset turns the GCRS about an axis
        // (-dY, dX, 0) up to sign, which moves a point on the GCRF x axis by |dX| r (~5 mm at
        // 6778 km); r's y and z parts (3e-4 of it) change that by less than 1 %.
        const double moved = (a.r_itrf_m - b.r_itrf_m).norm();
        CHECK(moved == Approx(std::fabs(values.value.dxy.dx_rad) * r.norm()).epsilon(0.01));
      }
    }
  }
  // Outside the series: the sample's error says so, with the span.
  dipole::earth_orientation_inputs with_series;
  with_series.series = series;
  const auto out = dipole::field_along_trajectory<double>(
      model, dipole::julian_date{2400000.5 + 57760, 0.0}, r, v, dipole::state_frame::gcrf,
      dipole::field_frame::itrf, false, with_series);
  CHECK(out.error.problem == dipole::trajectory_field_problem::outside_eop_series);
  CHECK(out.error.eop.last_mjd == 57755);
}
