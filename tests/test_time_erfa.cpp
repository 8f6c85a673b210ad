// Time scales against ERFA (liberfa, the C edition of the IAU SOFA library): civil UTC -> Julian
// date (eraDtf2d), UTC -> TAI (eraUtctai), TAI -> TT (eraTaitt), UTC -> UT1 (eraUtcut1) and back
// (eraTaiutc), at 20000 random instants 1972-2050, a fifth of them in leap-second minutes.
#include <erfa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dipole/time.hpp"
#include "support/catch.hpp"
#include "support/random_utc.hpp"

using dipole::julian_date;

namespace {

// Seconds between two two-part dates, differencing the parts first.
double seconds_between(const julian_date& a, double b1, double b2) {
  return ((a.jd1 - b1) + (a.jd2 - b2)) * 86400.0;
}

}  // namespace

TEST_CASE("UTC, TAI, TT and UT1 against ERFA at 20000 instants 1972-2050", "[time][erfa]") {
  // 1 ns (the issue asks 1 us): both sides keep the whole days in the first part and the day
  // fraction in the second (ulp 1.1e-16 day = 1e-11 s), and TAI, TT and UT1 add one offset of
  // under 70 s; a few such roundings stay below 1e-10 s.
  const double tol_s = 1e-9;
  dipole::test::random_utc draw(20260102ULL);
  double worst_jd = 0, worst_tai = 0, worst_tt = 0, worst_ut1 = 0, worst_back = 0, worst_civil = 0;
  long civil_mismatches = 0;
  long leap_minutes = 0;
  for (int k = 0; k < 20000; ++k) {
    const dipole::utc_civil t = draw.next();
    if (t.hour == 23 && t.minute == 59 && t.second >= 60.0) ++leap_minutes;
    double e1 = 0, e2 = 0;
    const int status =
        eraDtf2d("UTC", t.year, t.month, t.day, t.hour, t.minute, t.second, &e1, &e2);
    const auto jd = dipole::utc_to_julian_date(t);
    INFO(t.year << "-" << t.month << "-" << t.day << " " << t.hour << ":" << t.minute << ":"
                << t.second);
    REQUIRE(status >= 0);  // ERFA accepts it (status 1 = "dubious year" after its table)
    REQUIRE(jd.ok());
    worst_jd = std::max(worst_jd, std::fabs(seconds_between(jd.value, e1, e2)));
    // And back to civil time: the same fields, the second to the same tolerance.
    const auto civil = dipole::julian_date_to_utc(jd.value);
    REQUIRE(civil.ok());
    const bool same_fields = civil.value.year == t.year && civil.value.month == t.month &&
                             civil.value.day == t.day && civil.value.hour == t.hour &&
                             civil.value.minute == t.minute;
    // A second just below a whole minute may round up to 60.0 within the same minute: compare
    // the seconds of the day.
    const double day_s = 3600.0 * t.hour + 60.0 * t.minute + t.second;
    const double back_s =
        3600.0 * civil.value.hour + 60.0 * civil.value.minute + civil.value.second;
    worst_civil = std::max(worst_civil, std::fabs(back_s - day_s));
    if (!same_fields && std::fabs(back_s - day_s) > tol_s) ++civil_mismatches;

    double a1 = 0, a2 = 0;
    REQUIRE(eraUtctai(e1, e2, &a1, &a2) >= 0);
    const auto tai = dipole::utc_to_tai(jd.value);
    REQUIRE(tai.ok());
    worst_tai = std::max(worst_tai, std::fabs(seconds_between(tai.value, a1, a2)));

    double t1 = 0, t2 = 0;
    REQUIRE(eraTaitt(a1, a2, &t1, &t2) == 0);
    worst_tt = std::max(worst_tt, std::fabs(seconds_between(dipole::tai_to_tt(tai.value), t1, t2)));

    const double dut1 = -0.85 + 1.7 * std::fmod(0.618033988749895 * k, 1.0);  // in (-0.9, 0.9)
    double u1 = 0, u2 = 0;
    REQUIRE(eraUtcut1(e1, e2, dut1, &u1, &u2) >= 0);
    const auto ut1 = dipole::utc_to_ut1(jd.value, dut1);
    REQUIRE(ut1.ok());
    worst_ut1 = std::max(worst_ut1, std::fabs(seconds_between(ut1.value, u1, u2)));

    double b1 = 0, b2 = 0;
    REQUIRE(eraTaiutc(a1, a2, &b1, &b2) >= 0);
    const auto back = dipole::tai_to_utc(tai.value);
    REQUIRE(back.ok());
    // A UTC date on a leap-second day counts seconds / 86401; convert both to SI seconds via
    // the day fraction times our day length (ERFA uses the same convention).
    worst_back =
        std::max(worst_back, std::fabs(seconds_between(back.value, b1, b2)) *
                                 (dipole::seconds_per_day + 1.0) / dipole::seconds_per_day);
  }
  std::printf(
      "time vs ERFA, worst over 20000 instants (%ld in leap seconds): jd %.3g s, tai %.3g s, "
      "tt %.3g s, ut1 %.3g s, tai->utc %.3g s, jd->civil %.3g s\n",
      leap_minutes, worst_jd, worst_tai, worst_tt, worst_ut1, worst_back, worst_civil);
  CHECK(leap_minutes > 50);  // the leap-second seconds themselves were exercised
  CHECK(worst_jd <= tol_s);
  CHECK(worst_tai <= tol_s);
  CHECK(worst_tt <= tol_s);
  CHECK(worst_ut1 <= tol_s);
  CHECK(worst_back <= tol_s);
  CHECK(worst_civil <= tol_s);
  CHECK(civil_mismatches == 0);
}

TEST_CASE("TAI - UTC of every table day against eraDat", "[time][erfa]") {
  // Each day from 1972 to 2050: the whole-second offsets must agree exactly.
  long mismatches = 0;
  for (long mjd = dipole::mjd_from_date(1972, 1, 1); mjd <= dipole::mjd_from_date(2050, 12, 31);
       ++mjd) {
    const dipole::calendar_date d = dipole::date_from_mjd(mjd);
    double dat = 0;
    if (eraDat(d.year, d.month, d.day, 0.0, &dat) < 0) ++mismatches;
    if (dat != static_cast<double>(dipole::tai_minus_utc_on(mjd, dipole::default_leap_seconds())))
      ++mismatches;
  }
  CHECK(mismatches == 0);
}
