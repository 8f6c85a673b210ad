// Earth orientation against ERFA (liberfa, the C edition of IAU SOFA): the Earth rotation angle
// (eraEra00), GMST 1982 (eraGmst82), the IAU 2000B nutation (eraNut00b), the frame bias
// (eraBp06), GCRF -> ITRF with polar motion (eraC2t06a, IAU 2006/2000A), TEME (from eraPnm80 and
// eraEqeq94, IAU 1976/1980), and the rate of the rotation (central differences of eraC2t06a).
#include <erfa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "dipole/earth_orientation.hpp"
#include "support/catch.hpp"
#include "support/random_utc.hpp"
#include "support/rotation_angle.hpp"

using dipole::julian_date;
using dipole::Matrix3;

namespace {

constexpr double mas = dipole::rad_per_arcsec * 1e-3;

Matrix3<double> from_erfa(const double r[3][3]) {
  Matrix3<double> m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i][j];
  return m;
}

using dipole::test::rotation_angle;

double angle_difference(double a, double b) {
  return std::fabs(std::remainder(a - b, static_cast<double>(dipole::constants::two_pi)));
}

// One instant: UTC from the random draw, and its TT and UT1 through ERFA (so that both sides
// get the same times; the time chain is tested in test_time_erfa).
struct instant {
  julian_date tt, ut1;
};
instant erfa_instant(const dipole::utc_civil& t, double dut1) {
  double u1 = 0, u2 = 0, a1 = 0, a2 = 0, t1 = 0, t2 = 0, b1 = 0, b2 = 0;
  eraDtf2d("UTC", t.year, t.month, t.day, t.hour, t.minute, t.second, &u1, &u2);
  eraUtctai(u1, u2, &a1, &a2);
  eraTaitt(a1, a2, &t1, &t2);
  eraUtcut1(u1, u2, dut1, &b1, &b2);
  return {{t1, t2}, {b1, b2}};
}

}  // namespace

TEST_CASE("ERA, GMST82, nutation, bias and GCRF->ITRF against ERFA at 20000 instants",
          "[earth_orientation][erfa]") {
  dipole::test::random_utc draw(20260103ULL);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> dut1_draw(-0.89, 0.89);
  // Polar motion up to 0.6 arcsec, the range seen since 1900.
  std::uniform_real_distribution<double> pole_draw(-0.6 * dipole::rad_per_arcsec,
                                                   0.6 * dipole::rad_per_arcsec);
  double worst_era = 0, worst_gmst = 0, worst_dpsi = 0, worst_deps = 0, worst_c2t = 0;
  double worst_c2t_no_pm = 0, worst_teme = 0;
  for (int k = 0; k < 20000; ++k) {
    const instant at = erfa_instant(draw.next(), dut1_draw(rng));
    const dipole::polar_motion pm{pole_draw(rng), pole_draw(rng)};

    worst_era = std::max(worst_era, angle_difference(dipole::earth_rotation_angle(at.ut1),
                                                     eraEra00(at.ut1.jd1, at.ut1.jd2)));
    worst_gmst = std::max(
        worst_gmst, angle_difference(dipole::gmst82(at.ut1), eraGmst82(at.ut1.jd1, at.ut1.jd2)));

    double dpsi = 0, deps = 0;
    eraNut00b(at.tt.jd1, at.tt.jd2, &dpsi, &deps);
    const dipole::nutation_angles n = dipole::nutation_iau2000b(at.tt);
    worst_dpsi = std::max(worst_dpsi, std::fabs(n.dpsi - dpsi));
    worst_deps = std::max(worst_deps, std::fabs(n.deps - deps));

    double c2t[3][3];
    eraC2t06a(at.tt.jd1, at.tt.jd2, at.ut1.jd1, at.ut1.jd2, pm.xp_rad, pm.yp_rad, c2t);
    worst_c2t = std::max(worst_c2t,
                         rotation_angle(dipole::gcrf_to_itrf(at.tt, at.ut1, pm), from_erfa(c2t)));
    eraC2t06a(at.tt.jd1, at.tt.jd2, at.ut1.jd1, at.ut1.jd2, 0.0, 0.0, c2t);
    worst_c2t_no_pm = std::max(worst_c2t_no_pm,
                               rotation_angle(dipole::gcrf_to_itrf(at.tt, at.ut1), from_erfa(c2t)));

    // TEME the classical way: R3(equation of equinoxes 1994) N80 P76 (no frame bias), against
    // ours: R3(-GMST82) times our GCRF -> TIRS.
    double pn80[3][3];
    eraPnm80(at.tt.jd1, at.tt.jd2, pn80);
    const Matrix3<double> teme_erfa =
        dipole::detail::rot3(eraEqeq94(at.tt.jd1, at.tt.jd2)) * from_erfa(pn80);
    worst_teme =
        std::max(worst_teme, rotation_angle(dipole::gcrf_to_teme(at.tt, at.ut1), teme_erfa));
  }
  std::printf(
      "earth orientation vs ERFA, worst over 20000 instants: ERA %.3g rad, GMST82 %.3g rad, "
      "dpsi %.3g rad, deps %.3g rad, C2T %.4f mas (without polar motion %.4f mas), "
      "TEME vs IAU 1976/1980 %.1f mas\n",
      worst_era, worst_gmst, worst_dpsi, worst_deps, worst_c2t / mas, worst_c2t_no_pm / mas,
      worst_teme / mas);
  // Both sides reduce the day fractions first and sum the same terms in double; what is left is
  // rounding at the size of the largest term. ERA: 0.0027378 Tu reaches 50 turns over 1972-2050
  // (half an ulp: 3.6e-15 turn), Tu itself is rounded at 18263 days (5e-15 turn after the
  // factor), three sums of up to 51 turns (1.1e-14 turn): 1.9e-14 turn = 1.2e-13 rad, plus the
  // product 2 pi turns rounded at ~320 rad (2.8e-14 rad): 1.5e-13 rad a side, 3e-13 rad for the
  // two. GMST82: 8640184.8 s T reaches 4.3e6 s (ulp 9.3e-10 s): T's rounding (4.3e-10 s), the
  // product's and two sums' (1.4e-9 s) make 1.8e-9 s = 1.3e-13 rad, plus the product by 2 pi /
  // 86400 at ~314 rad (2.8e-14): 1.6e-13 rad a side, 3.5e-13 rad for the two. (The 1e-12
  // is looser; a uniformly ~1e-14 bound is below what double allows at these magnitudes: the
  // measured worst cases are 5.7e-14 and 1.1e-13 rad.)
  CHECK(worst_era <= 3e-13);
  CHECK(worst_gmst <= 3.5e-13);
  // The same 77 terms and fundamental arguments: the sums agree to rounding, a few ulp of a
  // ~1e-4 rad sum (ulp 1.4e-20 rad) over 77 terms; 1e-17 rad is far below one unit of the table
  // (0.1 microarcsecond = 4.8e-13 rad), so any copying error in a coefficient would show.
  CHECK(worst_dpsi <= 1e-17);
  CHECK(worst_deps <= 1e-17);
  // 2 mas: the bound; 2000B leaves out the 2000A planetary and small luni-solar terms
  // (~1 mas, McCarthy & Luzum 2003), and s is truncated at 0.5 microarcsecond.
  CHECK(worst_c2t <= 2.0 * mas);
  CHECK(worst_c2t_no_pm <= 2.0 * mas);
  // TEME built from IAU 2006/2000B against IAU 1976/1980: the 1976 precession rate is off by
  // ~0.3 arcsec/century (Lieske 1977 vs Capitaine 2003), i.e. <= 0.16 arcsec over 1972-2050,
  // plus the 1980 nutation's ~0.05 arcsec errors and the 23 mas frame bias; a sign or axis error
  // would show as degrees.
  CHECK(worst_teme <= 0.25 * dipole::rad_per_arcsec);
}

TEST_CASE("TEME -> ITRF is ERFA's polar motion times R3(eraGmst82)", "[earth_orientation][erfa]") {
  // The classical route built from ERFA's pieces: eraPom00(xp, yp, eraSp00) R3(GMST82). This
  // checks our rotation conventions and the polar-motion matrix on their own.
  dipole::test::random_utc draw(20260105ULL);
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const instant at = erfa_instant(draw.next(), -0.2);
    const dipole::polar_motion pm{0.3 * dipole::rad_per_arcsec, -0.5 * dipole::rad_per_arcsec};
    double w[3][3], r[3][3];
    eraPom00(pm.xp_rad, pm.yp_rad, eraSp00(at.tt.jd1, at.tt.jd2), w);
    eraIr(r);
    eraRz(eraGmst82(at.ut1.jd1, at.ut1.jd2), r);
    const Matrix3<double> expected = from_erfa(w) * from_erfa(r);
    worst = std::max(worst, rotation_angle(dipole::teme_to_itrf(at.tt, at.ut1, pm), expected));
  }
  std::printf("TEME->ITRF vs eraPom00 * R3(eraGmst82): worst %.3g rad\n", worst);
  // GMST82 against eraGmst82 within 3.5e-13 rad (derived above), then products of three
  // rotations (a few eps, 1e-15 rad): 4e-13 rad.
  CHECK(worst <= 4e-13);
}

TEST_CASE("EME2000 is the frame bias of eraBp06", "[earth_orientation][erfa]") {
  double rb[3][3], rp[3][3], rbp[3][3];
  eraBp06(dipole::jd_j2000, 0.0, rb, rp, rbp);
  // The same four polynomials at t = 0: the matrices agree to rounding (a few 1e-17).
  CHECK(rotation_angle(dipole::gcrf_to_eme2000(), from_erfa(rb)) <= 1e-15);
  // And the bias is the known ~23 mas rotation (IERS Conventions (2010) section 5.4.4:
  // xi0 = -16.617 mas, eta0 = -6.8192 mas, dalpha0 = -14.6 mas gives 23.3 mas).
  const double bias = rotation_angle(dipole::gcrf_to_eme2000(), Matrix3<double>::Identity());
  CHECK(bias > 22.0 * mas);
  CHECK(bias < 24.0 * mas);
  std::printf("GCRF -> EME2000 frame bias: %.4f mas\n", bias / mas);
}

TEST_CASE("Angular velocity: the GCRF->ITRF rate against central differences of eraC2t06a",
          "[earth_orientation][erfa]") {
  dipole::test::random_utc draw(20260104ULL);
  const double h_days = 1.0 / 86400.0;  // 1 s
  double worst = 0, worst_v = 0;
  for (int k = 0; k < 200; ++k) {
    const instant at = erfa_instant(draw.next(), 0.3);
    const dipole::polar_motion pm{0.2 * dipole::rad_per_arcsec, 0.4 * dipole::rad_per_arcsec};
    double plus[3][3], minus[3][3];
    eraC2t06a(at.tt.jd1, at.tt.jd2 + h_days, at.ut1.jd1, at.ut1.jd2 + h_days, pm.xp_rad, pm.yp_rad,
              plus);
    eraC2t06a(at.tt.jd1, at.tt.jd2 - h_days, at.ut1.jd1, at.ut1.jd2 - h_days, pm.xp_rad, pm.yp_rad,
              minus);
    const Matrix3<double> rate_fd = (from_erfa(plus) - from_erfa(minus)) / 2.0;  // per second
    const dipole::earth_frame<double> f = dipole::earth_frame_at(at.tt, at.ut1, pm);
    worst = std::max(worst, (f.rate() - rate_fd).norm());
    // A point fixed in the ITRF: its GCRF velocity back to ITRF is zero.
    const dipole::Vector3<double> r_itrf(6378137.0, 1000e3, 3000e3);
    const dipole::Vector3<double> r_gcrf = f.position_gcrf(r_itrf);
    const dipole::Vector3<double> v_gcrf = f.velocity_gcrf(r_itrf, dipole::Vector3<double>::Zero());
    worst_v = std::max(worst_v, f.velocity_itrf(r_gcrf, v_gcrf).norm());
  }
  std::printf(
      "GCRF->ITRF rate vs central differences of eraC2t06a: worst %.3g /s; ITRF-fixed point "
      "round trip %.3g m/s\n",
      worst, worst_v);
  // The left-out precession-nutation rate is < 3e-11 rad/s (precession 50"/yr = 7.7e-12,
  // nutation's largest rates ~6e-12 rad/s); the central difference over 1 s errs by
  // omega^3 h^2 / 6 ~ 6e-14 plus rounding 1e-16 / 1 s. Bound: 5e-11 /s.
  CHECK(worst <= 5e-11);
  // Round trip of the velocity formulas for |r| = 7.1e6 m: omega x r is ~520 m/s (ulp 1.1e-13
  // m/s); each of the two rotations (three products, two sums a component) and the two cross
  // products (two products, a difference) rounds at most ~3 ulp of 520 m/s, 1.3e-12 m/s in
  // all a component, and the position's round trip R^T R r errs by ~3 ulp of 7e6 m (2.8e-9 m,
  // 2e-13 m/s after omega): 1.5e-12 m/s a component, 2.6e-12 m/s as a norm: 3e-12 m/s.
  CHECK(worst_v <= 3e-12);
}

TEST_CASE("Frames in float and long double follow the double ones", "[earth_orientation]") {
  const julian_date tt{2460000.5, 0.25}, ut1{2460000.5, 0.2496};
  const Matrix3<double> d = dipole::gcrf_to_itrf(tt, ut1);
  const Matrix3<float> f = dipole::gcrf_to_itrf<float>(tt, ut1);
  const Matrix3<long double> l = dipole::gcrf_to_itrf<long double>(tt, ut1);
  // Entries rounded once to the narrower type: half an ulp of 1 in float (6e-8).
  CHECK((f.cast<double>() - d).cwiseAbs().maxCoeff() <= 6e-8);
  // long double gets the double values exactly (computed in double, widened).
  CHECK((l.cast<double>() - d).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("earth_orientation_at: TT, UT1 and the frame of one UTC instant",
          "[earth_orientation][erfa]") {
  dipole::test::random_utc draw(20260106ULL);
  const dipole::polar_motion pm{0.1 * dipole::rad_per_arcsec, -0.3 * dipole::rad_per_arcsec};
  const double dut1 = -0.4;
  double worst_tt_s = 0, worst_ut1_s = 0, worst_c2t = 0;
  for (int k = 0; k < 2000; ++k) {
    const dipole::utc_civil t = draw.next();
    const auto got = dipole::earth_orientation_at(t, dut1, pm);
    REQUIRE(got.ok());
    // The two-argument form, fed by hand the dates it needs: the same bytes.
    const julian_date utc = dipole::utc_to_julian_date(t).value;
    const julian_date tt = dipole::utc_to_tt(utc).value, ut1 = dipole::utc_to_ut1(utc, dut1).value;
    const dipole::earth_frame<double> by_hand = dipole::earth_frame_at(tt, ut1, pm);
    CHECK(got.value.frame.gcrf_to_itrf == by_hand.gcrf_to_itrf);
    CHECK(got.value.frame.omega_itrf == by_hand.omega_itrf);
    CHECK(dipole::earth_orientation_at(utc, dut1, pm).value.frame.gcrf_to_itrf ==
          by_hand.gcrf_to_itrf);
    // And against ERFA's own chain: the dates, then eraC2t06a.
    const instant at = erfa_instant(t, dut1);
    worst_tt_s = std::max(
        worst_tt_s,
        std::fabs(((got.value.tt.jd1 - at.tt.jd1) + (got.value.tt.jd2 - at.tt.jd2)) * 86400.0));
    worst_ut1_s = std::max(
        worst_ut1_s,
        std::fabs(((got.value.ut1.jd1 - at.ut1.jd1) + (got.value.ut1.jd2 - at.ut1.jd2)) * 86400.0));
    double c2t[3][3];
    eraC2t06a(at.tt.jd1, at.tt.jd2, at.ut1.jd1, at.ut1.jd2, pm.xp_rad, pm.yp_rad, c2t);
    worst_c2t = std::max(worst_c2t, rotation_angle(got.value.frame.gcrf_to_itrf, from_erfa(c2t)));
  }
  // test_time_erfa's bound on the dates (1e-9 s: a few roundings of a day fraction, ulp 1e-11
  // s), and this file's 2 mas on the matrix (the 2000B truncation).
  CHECK(worst_tt_s <= 1e-9);
  CHECK(worst_ut1_s <= 1e-9);
  CHECK(worst_c2t <= 2.0 * mas);
  // Swapping TT and UT1 in the two-argument form turns the Earth by TT - UT1 = 32.184 s + 37 s -
  // dUT1 = 69.584 s of rotation (0.29 deg, 35 km at 7000 km); the precession-nutation taken 70 s
  // off moves < 70 s x 3e-11 rad/s = 2e-9 rad, 4e-7 of it: 1e-6 relative.
  const auto got = dipole::earth_orientation_at(dipole::utc_civil{2024, 6, 1, 0, 0, 0.0}, dut1, pm);
  const double swap = rotation_angle(dipole::gcrf_to_itrf(got.value.ut1, got.value.tt, pm),
                                     got.value.frame.gcrf_to_itrf);
  CHECK(std::fabs(swap - 69.584 * dipole::earth_rotation_rate_rad_s) <= 1e-6 * swap);

  // Errors: those of the time chain, with NaN values.
  const auto bad_dut1 = dipole::earth_orientation_at(dipole::utc_civil{2024, 6, 1, 0, 0, 0.0}, 1.5);
  CHECK(bad_dut1.error.field == dipole::time_field::dut1);
  CHECK(bad_dut1.error.value == 1.5);
  CHECK(std::isnan(bad_dut1.value.frame.gcrf_to_itrf(0, 0)));
  CHECK(std::isnan(bad_dut1.value.tt.jd1));
  const auto bad_day = dipole::earth_orientation_at(dipole::utc_civil{2023, 2, 29, 0, 0, 0.0});
  CHECK(bad_day.error.field == dipole::time_field::day);
  CHECK(std::isnan(bad_day.value.frame.omega_itrf[2]));
}

TEST_CASE("GCRF->ITRF with the celestial-pole offsets dX, dY against ERFA's CIO chain",
          "[earth_orientation][erfa]") {
  // ERFA's route for the offsets (SOFA cookbook "Earth attitude", section 5.5): eraXys06a's X,
  // Y, s; X + dX, Y + dY into eraC2ixys; eraEra00; eraPom00 with eraSp00; eraC2tcio. Without
  // offsets this is eraC2t06a.
  dipole::test::random_utc draw(20261224ULL);
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> pole_draw(-0.6 * dipole::rad_per_arcsec,
                                                   0.6 * dipole::rad_per_arcsec);
  // dX, dY up to 1 mas (Bulletin A's are a few tenths).
  std::uniform_real_distribution<double> offset_draw(-1.0 * mas, 1.0 * mas);
  double worst = 0, worst_effect = 0, smallest_effect = 1;
  for (int k = 0; k < 2000; ++k) {
    const instant at = erfa_instant(draw.next(), 0.1);
    const dipole::polar_motion pm{pole_draw(rng), pole_draw(rng)};
    const dipole::cip_offsets d{offset_draw(rng), offset_draw(rng)};
    auto erfa_c2t = [&](double dx, double dy) {
      double x = 0, y = 0, s = 0, rc2i[3][3], rpom[3][3], rc2t[3][3];
      eraXys06a(at.tt.jd1, at.tt.jd2, &x, &y, &s);
      eraC2ixys(x + dx, y + dy, s, rc2i);
      eraPom00(pm.xp_rad, pm.yp_rad, eraSp00(at.tt.jd1, at.tt.jd2), rpom);
      eraC2tcio(rc2i, eraEra00(at.ut1.jd1, at.ut1.jd2), rpom, rc2t);
      return from_erfa(rc2t);
    };
    const Matrix3<double> erfa_with = erfa_c2t(d.dx_rad, d.dy_rad), erfa_without = erfa_c2t(0, 0);
    const Matrix3<double> ours_with = dipole::gcrf_to_itrf(at.tt, at.ut1, pm, d);
    const Matrix3<double> ours_without = dipole::gcrf_to_itrf(at.tt, at.ut1, pm);
    worst = std::max(worst, rotation_angle(ours_with, erfa_with));
    // The offsets' own effect, the rotation they add, on both sides.
    const Matrix3<double> effect_ours = ours_with * ours_without.transpose();
    const Matrix3<double> effect_erfa = erfa_with * erfa_without.transpose();
    worst_effect = std::max(worst_effect, rotation_angle(effect_ours, effect_erfa));
    smallest_effect =
        std::min(smallest_effect, rotation_angle(effect_ours, Matrix3<double>::Identity()) /
                                      std::hypot(d.dx_rad, d.dy_rad));
  }
  std::printf(
      "dX, dY vs ERFA's chain over 2000 instants: worst %.4f mas; the offsets' effect "
      "agrees to %.3g rad; effect / |dXY| at least %.6f\n",
      worst / mas, worst_effect, smallest_effect);
  // The whole: as eraC2t06a without offsets (the 2000B nutation), 2 mas.
  CHECK(worst <= 2.0 * mas);
  // The offsets' effect: the same rotation on both sides, to second order in the models'
  // 1 mas difference times dXY (1 mas x 1 mas = 2.4e-17 rad) and rounding: each element of
  // the two 3x3 products (three terms each, of two rounded matrices) carries ~4 ulp = 4.4e-16,
  // the Frobenius norm of nine such ~1.3e-15, times rotation_angle's 2 / (2 sqrt 2): 1e-15 a
  // side, 2e-15 for the two.
  CHECK(worst_effect <= 2e-15);
  // And it is the offset itself: the pole turned by |dXY| (a lost or doubled offset would be 0
  // or 2); s taken from the model's X, Y changes this by dX Y / 2 < 1e-11 rad.
  CHECK(smallest_effect >= 0.999);
}
