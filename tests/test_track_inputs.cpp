// dipole-track's inputs against independent expectations (issue 24): an OEM in each REF_FRAME
// gives the bytes of the same states as CSV with --ephemeris-frame, and EME2000 states go
// through ERFA's frame bias; Lagrange interpolation of each degree reproduces polynomial
// trajectories of that degree (positions and velocities); the useable span bounds the rows at
// both ends; the sensor's first sample index is rounded at steps where t0 / step is not exact;
// TEME velocities and the TEME rate against ERFA; the geodetic columns against GeographicLib.
#include <erfa.h>
#include <unistd.h>

#include <GeographicLib/Geocentric.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "support/csv_table.hpp"
#include "support/numbers.hpp"
#include "support/run_process.hpp"
#include "support/text_file.hpp"

#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif

namespace test_track_inputs {

namespace {

using dipole::test::numbers::eps;
using dipole::test::numbers::pi;

using dipole::test::parse_csv;
using dipole::test::table;

// ---- files and the tool ---------------------------------------------------------------------

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);  // round-trips: the tool reads the same double
  return buf;
}

using dipole::test::write_text;

struct scratch {
  std::string dir;
  scratch() {
    char t[] = "/tmp/dipole_track_inputs_XXXXXX";
    REQUIRE(mkdtemp(t) != nullptr);
    dir = t;
  }
  ~scratch() { std::system(("rm -rf '" + dir + "'").c_str()); }
  std::string file(const std::string& name, const std::string& text) const {
    write_text(dir + "/" + name, text);
    return dir + "/" + name;
  }
};

dipole::test::process_result track(const std::vector<std::string>& args) {
  return dipole::test::run_process(DIPOLE_TRACK_EXE, args);
}

table run_table(const std::vector<std::string>& args) {
  const auto r = track(args);
  INFO("dipole-track stderr: " << r.err);
  REQUIRE(r.status == 0);
  REQUIRE(r.err.empty());
  return parse_csv(r.out);
}

/// 2025-03-01 plus s seconds (s within that day and the next: no leap second there), as
/// "2025-03-DDThh:mm:ss[.ffffff]".
std::string time_2025_03(double s, bool z = true) {
  const long whole = long(std::floor(s));
  const long micro = std::lround((s - double(whole)) * 1e6);
  const int day = 1 + int(whole / 86400);
  const long sec = whole % 86400;
  char buf[64];
  if (micro != 0)
    std::snprintf(buf, sizeof buf, "2025-03-%02dT%02ld:%02ld:%02ld.%06ld%s", day, sec / 3600,
                  (sec % 3600) / 60, sec % 60, micro, z ? "Z" : "");
  else
    std::snprintf(buf, sizeof buf, "2025-03-%02dT%02ld:%02ld:%02ld%s", day, sec / 3600,
                  (sec % 3600) / 60, sec % 60, z ? "Z" : "");
  return buf;
}

struct state {
  double t_s;  ///< seconds after 2025-03-01T00:00:00 UTC
  double r_km[3], v_km_s[3];
};

std::string csv_text(const std::vector<state>& states) {
  std::string s = "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n";
  for (const state& st : states) {
    s += time_2025_03(st.t_s);
    for (double v : st.r_km) s += "," + number(v);
    for (double v : st.v_km_s) s += "," + number(v);
    s += "\n";
  }
  return s;
}

struct oem_meta {
  std::string frame = "GCRF";
  std::string interpolation = "HERMITE";
  int degree = 3;
  std::string useable_start, useable_stop;  ///< empty: not given
};

std::string oem_text(const std::vector<state>& states, const oem_meta& m) {
  std::string s =
      "CCSDS_OEM_VERS = 2.0\nCREATION_DATE = 2025-01-01T00:00:00\nORIGINATOR = dipole tests\n"
      "\nMETA_START\nOBJECT_NAME = TESTSAT\nOBJECT_ID = 2025-001A\nCENTER_NAME = EARTH\n"
      "REF_FRAME = " +
      m.frame + "\nTIME_SYSTEM = UTC\nSTART_TIME = " + time_2025_03(states.front().t_s, false) +
      "\nSTOP_TIME = " + time_2025_03(states.back().t_s, false) + "\n";
  if (!m.useable_start.empty()) s += "USEABLE_START_TIME = " + m.useable_start + "\n";
  if (!m.useable_stop.empty()) s += "USEABLE_STOP_TIME = " + m.useable_stop + "\n";
  s += "INTERPOLATION = " + m.interpolation +
       "\nINTERPOLATION_DEGREE = " + std::to_string(m.degree) + "\nMETA_STOP\n\n";
  for (const state& st : states) {
    s += time_2025_03(st.t_s, false);
    for (double v : st.r_km) s += " " + number(v);
    for (double v : st.v_km_s) s += " " + number(v);
    s += "\n";
  }
  return s;
}

/// A Keplerian orbit (a = 6878 km, e = 0.01, i = 51.6 deg) from Kepler's equation, every
/// step_s from 2025-03-01T00:00:00Z.
std::vector<state> kepler(int count, double step_s) {
  const double mu = 398600.4418, a = 6878.0, e = 0.01;
  const double inc = 51.6 * pi / 180, raan = 30 * pi / 180, argp = 40 * pi / 180;
  const double n = std::sqrt(mu / (a * a * a));
  const double cO = std::cos(raan), sO = std::sin(raan), ci = std::cos(inc), si = std::sin(inc),
               cw = std::cos(argp), sw = std::sin(argp);
  const double P[3] = {cO * cw - sO * sw * ci, sO * cw + cO * sw * ci, sw * si};
  const double Q[3] = {-cO * sw - sO * cw * ci, -sO * sw + cO * cw * ci, cw * si};
  std::vector<state> out;
  for (int k = 0; k < count; ++k) {
    const double M = n * k * step_s;
    double E = M;
    for (int it = 0; it < 40; ++it) E -= (E - e * std::sin(E) - M) / (1 - e * std::cos(E));
    const double x = a * (std::cos(E) - e), y = a * std::sqrt(1 - e * e) * std::sin(E);
    const double r = a * (1 - e * std::cos(E));
    const double vx = -std::sqrt(mu * a) / r * std::sin(E);
    const double vy = std::sqrt(mu * a) / r * std::sqrt(1 - e * e) * std::cos(E);
    state s{k * step_s, {}, {}};
    for (int i = 0; i < 3; ++i) {
      s.r_km[i] = P[i] * x + Q[i] * y;
      s.v_km_s[i] = P[i] * vx + Q[i] * vy;
    }
    out.push_back(s);
  }
  return out;
}

// ---- ERFA's frames ----------------------------------------------------------------------------

using mat3 = double[3][3];

void mat_vec(const mat3& m, const double* v, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
}

struct erfa_instant {
  double tt1, tt2, ut11, ut12;
};

/// TT and UT1 (dUT1 = 0) of 2025-03-01 plus s seconds UTC.
erfa_instant erfa_time(double s) {
  double utc1, utc2, tai1, tai2;
  const long whole = long(std::floor(s));
  REQUIRE(eraDtf2d("UTC", 2025, 3, 1 + int(whole / 86400), int((whole % 86400) / 3600),
                   int((whole % 3600) / 60), double(whole % 60) + (s - double(whole)), &utc1,
                   &utc2) == 0);
  erfa_instant c{};
  REQUIRE(eraUtctai(utc1, utc2, &tai1, &tai2) == 0);
  REQUIRE(eraTaitt(tai1, tai2, &c.tt1, &c.tt2) == 0);
  REQUIRE(eraUtcut1(utc1, utc2, 0.0, &c.ut11, &c.ut12) == 0);
  return c;
}

/// GCRF -> TEME at an instant (xp = yp = 0): TEME = R3(GMST82)^T W^T C2T GCRF.
void gcrf_to_teme(const erfa_instant& c, mat3 out) {
  mat3 c2t, w;
  eraC2t06a(c.tt1, c.tt2, c.ut11, c.ut12, 0.0, 0.0, c2t);
  eraPom00(0.0, 0.0, eraSp00(c.tt1, c.tt2), w);
  const double g = eraGmst82(c.ut11, c.ut12);
  mat3 r3t = {{std::cos(g), -std::sin(g), 0}, {std::sin(g), std::cos(g), 0}, {0, 0, 1}};
  mat3 wt_c2t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      wt_c2t[i][j] = w[0][i] * c2t[0][j] + w[1][i] * c2t[1][j] + w[2][i] * c2t[2][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out[i][j] = r3t[i][0] * wt_c2t[0][j] + r3t[i][1] * wt_c2t[1][j] + r3t[i][2] * wt_c2t[2][j];
}

/// GMST82's rate [rad/s] by its published derivative (Aoki et al. 1982): the ratio of
/// sidereal to UT1 time 1.002737909350795 + 5.9006e-11 T - 5.9e-15 T^2, T in Julian centuries.
double gmst82_rate_published(const erfa_instant& c) {
  const double T = ((c.ut11 - 2451545.0) + c.ut12) / 36525.0;
  return (1.002737909350795 + (5.9006e-11 - 5.9e-15 * T) * T) * 2 * pi / 86400.0;
}

/// The states converted from GCRF to TEME with ERFA's rotation R. TEME is quasi-inertial: it
/// turns against GCRF only by precession-nutation (< 3e-11 rad/s), so v_TEME = R v_GCRF to
/// 3e-11 |r| = 2e-7 m/s.
std::vector<state> teme_of(const std::vector<state>& gcrf) {
  std::vector<state> out = gcrf;
  for (state& s : out) {
    const erfa_instant c = erfa_time(s.t_s);
    mat3 m;
    gcrf_to_teme(c, m);
    double r[3], v[3];
    mat_vec(m, s.r_km, r);
    mat_vec(m, s.v_km_s, v);
    for (int i = 0; i < 3; ++i) s.r_km[i] = r[i], s.v_km_s[i] = v[i];
  }
  return out;
}

const char* const itrf_pos[3] = {"x_itrf_km", "y_itrf_km", "z_itrf_km"};

}  // namespace

// ---- REF_FRAME ---------------------------------------------------------------------------------

TEST_CASE(
    "dipole-track: an OEM in each REF_FRAME gives the bytes of its states as CSV with "
    "--ephemeris-frame",
    "[track][oem][frames]") {
  const scratch s;
  const auto states = kepler(21, 60.0);
  const std::string csv = s.file("eph.csv", csv_text(states));
  struct frame_pair {
    const char* oem;
    const char* flag;
  };
  const frame_pair pairs[] = {{"GCRF", "gcrf"},
                              {"EME2000", "eme2000"},
                              {"TEME", "teme"},
                              {"ITRF2014", "itrf"},
                              {"ITRF-93", "itrf"}};
  std::vector<std::string> outputs;
  for (const frame_pair& p : pairs) {
    oem_meta m;
    m.frame = p.oem;
    const std::string oem = s.file(std::string("eph_") + p.flag + ".oem", oem_text(states, m));
    for (const char* frame : {"itrf", "orbit"}) {
      const std::vector<std::string> common = {"--frame", frame, "--rate", "--step", "17"};
      std::vector<std::string> a = {"--ephemeris", csv, "--ephemeris-frame", p.flag};
      std::vector<std::string> b = {"--oem", oem};
      a.insert(a.end(), common.begin(), common.end());
      b.insert(b.end(), common.begin(), common.end());
      const auto from_csv = track(a), from_oem = track(b);
      INFO(p.oem << " --frame " << frame << ": " << from_csv.err << from_oem.err);
      REQUIRE(from_csv.status == 0);
      REQUIRE(from_oem.status == 0);
      CHECK(from_oem.out == from_csv.out);
      if (std::string(frame) == "itrf") outputs.push_back(from_oem.out);
    }
  }
  // The frames are told apart: the same numbers in GCRF, EME2000, TEME and ITRF are four
  // different orbits (ITRF2014 and ITRF-93 are one).
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) CHECK(outputs[i] != outputs[j]);
  CHECK(outputs[3] == outputs[4]);
}

// EME2000 = B GCRF, B the IAU 2006 frame bias (eraBp06's rb, about 23 mas): states given in
// EME2000 give the ITRF positions of the GCRF states. Bound: our GCRF -> ITRF (IAU 2006/2000B)
// and eraC2t06a (2000A) differ by <= 1.01 mas, 3.4 cm at 6947 km: 5e-5 km. Reading EME2000 as
// GCRF moves the points by the bias, checked here to exceed 0.15 m on the orbit.
TEST_CASE("dipole-track: EME2000 states through ERFA's frame bias (eraBp06)",
          "[track][oem][frames][erfa]") {
  const scratch s;
  const auto gcrf = kepler(31, 60.0);
  double rb[3][3], rp[3][3], rbp[3][3];
  eraBp06(2451545.0, 0.0, rb, rp, rbp);  // rb, the bias, is the same at every date
  std::vector<state> eme = gcrf;
  for (std::size_t k = 0; k < gcrf.size(); ++k) {
    mat_vec(rb, gcrf[k].r_km, eme[k].r_km);
    mat_vec(rb, gcrf[k].v_km_s, eme[k].v_km_s);
  }
  oem_meta m;
  m.frame = "EME2000";
  const std::string oem = s.file("eme.oem", oem_text(eme, m));
  const std::string csv = s.file("eme.csv", csv_text(eme));
  const table from_oem = run_table({"--oem", oem, "--frame", "itrf"});
  const table from_csv =
      run_table({"--ephemeris", csv, "--ephemeris-frame", "eme2000", "--frame", "itrf"});
  REQUIRE(from_oem.rows.size() == gcrf.size());
  REQUIRE(from_csv.rows.size() == gcrf.size());
  double worst = 0, worst_unbiased = HUGE_VAL;
  for (std::size_t k = 0; k < gcrf.size(); ++k) {
    const erfa_instant c = erfa_time(gcrf[k].t_s);
    mat3 c2t;
    eraC2t06a(c.tt1, c.tt2, c.ut11, c.ut12, 0.0, 0.0, c2t);
    double want[3], unbiased[3];
    mat_vec(c2t, gcrf[k].r_km, want);
    mat_vec(c2t, eme[k].r_km, unbiased);  // the EME2000 numbers taken as GCRF
    double miss = 0;
    for (int i = 0; i < 3; ++i) {
      worst = std::max(worst, std::fabs(from_oem.at(k, itrf_pos[i]) - want[i]));
      worst = std::max(worst, std::fabs(from_csv.at(k, itrf_pos[i]) - want[i]));
      miss += (unbiased[i] - want[i]) * (unbiased[i] - want[i]);
    }
    worst_unbiased = std::min(worst_unbiased, std::sqrt(miss));
  }
  std::printf("EME2000 input vs ERFA: worst %.3g km; the bias moves the points >= %.3g km\n", worst,
              worst_unbiased);
  REQUIRE(worst_unbiased > 1.5e-4);  // the test can see a missing bias
  CHECK(worst <= 5e-5);
}

// ---- Lagrange interpolation -------------------------------------------------------------------

namespace {

/// Chebyshev T_n(x) and its derivative, by the three-term recurrences (long double).
void chebyshev(int n, long double x, long double& T, long double& dT) {
  long double t0 = 1, t1 = x, d0 = 0, d1 = 1;
  if (n == 0) {
    T = 1, dT = 0;
    return;
  }
  for (int k = 2; k <= n; ++k) {
    const long double t2 = 2 * x * t1 - t0, d2 = 2 * t1 + 2 * x * d1 - d0;
    t0 = t1, t1 = t2, d0 = d1, d1 = d2;
  }
  T = t1, dT = d1;
}

/// A trajectory in ITRF whose positions and velocities are polynomials of degree `degree` in t
/// (an OEM's velocities are interpolated as their own series, so they get a degree-n term of
/// their own): r(t) = r0 + A T_n(tau) + B tau, v(t) = dr/dt + C T_n(tau), tau = (t - mid) /
/// half on the span [0, span_s]. |r - r0| <= |A| + |B| on the span.
struct polynomial_orbit {
  int degree;
  double span_s;
  void at(double t, double r_km[3], double v_km_s[3]) const {
    static const long double r0[3] = {6000.0L, 2500.0L, 2800.0L};
    static const long double A[3] = {90.0L, -70.0L, 60.0L}, B[3] = {-40.0L, 55.0L, 35.0L};
    static const long double C[3] = {0.5L, 0.3L, -0.4L};
    const long double half = (long double)span_s / 2.0L, tau = ((long double)t - half) / half;
    long double T, dT;
    chebyshev(degree, tau, T, dT);
    for (int i = 0; i < 3; ++i) {
      r_km[i] = double(r0[i] + A[i] * T + B[i] * tau);
      v_km_s[i] = double((A[i] * dT + B[i]) / half + C[i] * T);
    }
  }
};

/// The largest Lebesgue function sum_j |l_j(t)| over the windows of degree + 1 consecutive
/// nodes (spacing h from 0) that hold t: a bound on how interpolation amplifies the nodes'
/// rounding, whichever window the tool picks.
double lebesgue_bound(int degree, int nodes, double h, double t) {
  double worst = 1;
  for (int first = 0; first + degree < nodes; ++first) {
    if (t < first * h || t > (first + degree) * h) continue;
    double sum = 0;
    for (int j = first; j <= first + degree; ++j) {
      double l = 1;
      for (int m = first; m <= first + degree; ++m)
        if (m != j) l *= (t - m * h) / ((j - m) * h);
      sum += std::fabs(l);
    }
    worst = std::max(worst, sum);
  }
  return worst;
}

}  // namespace

// Lagrange of degree n reproduces a polynomial of degree n exactly; only the nodes' rounding
// (half an ulp of each coordinate) and the evaluation's (each basis value a product of 2n
// factors, each one rounding) are left: bound (2n + 4) eps Lambda max|r| per coordinate, Lambda
// the Lebesgue function (computed here). Degree n - 1 misses the top term by |A| 2^(n-1) / half^n
// times the node polynomial: metres, checked here to exceed the bound 100 times.
TEST_CASE("dipole-track: OEM LAGRANGE of each degree reproduces polynomial trajectories",
          "[track][oem][lagrange]") {
  const scratch s;
  const double h = 60.0;
  for (int degree = 1; degree <= 15; ++degree) {
    const int nodes = degree + 2;
    const polynomial_orbit orbit{degree, (nodes - 1) * h};
    std::vector<state> states;
    for (int k = 0; k < nodes; ++k) {
      state st{k * h, {}, {}};
      orbit.at(st.t_s, st.r_km, st.v_km_s);
      states.push_back(st);
    }
    oem_meta m;
    m.frame = "ITRF2014";
    m.interpolation = "LAGRANGE";
    m.degree = degree;
    const std::string oem = s.file("lagrange.oem", oem_text(states, m));
    // Samples between the nodes (7 s does not divide 60 s), and the exact states there as CSV:
    // the tool's rows from those states are the expected rows (no interpolation).
    std::vector<state> exact;
    for (double t = 0; t <= orbit.span_s; t += 7.0) {
      state st{t, {}, {}};
      orbit.at(t, st.r_km, st.v_km_s);
      exact.push_back(st);
    }
    const std::string csv = s.file("exact.csv", csv_text(exact));
    const table got = run_table({"--oem", oem, "--step", "7", "--frame", "itrf", "--rate"});
    const table want =
        run_table({"--ephemeris", csv, "--ephemeris-frame", "itrf", "--frame", "itrf", "--rate"});
    REQUIRE(got.rows.size() == exact.size());
    REQUIRE(want.rows.size() == exact.size());
    double worst_ratio = 0, weakest_power = HUGE_VAL;
    for (std::size_t k = 0; k < exact.size(); ++k) {
      const double t = exact[k].t_s;
      const double lambda = lebesgue_bound(degree, nodes, h, t);
      const double r_bound = (2 * degree + 4) * eps * lambda * 9000.0;  // |r| < 9000 km
      // Velocities: |v| < (|A| n^2 + |B|) / half + |C| (Markov's inequality), amplified alike.
      const double v_scale = (90.0 * degree * degree + 55.0) / (orbit.span_s / 2) + 0.5;
      const double v_bound = (2 * degree + 4) * eps * lambda * v_scale;
      for (int i = 0; i < 3; ++i) {
        INFO("degree " << degree << " t " << t << " axis " << i);
        const double dr = std::fabs(got.at(k, itrf_pos[i]) - exact[k].r_km[i]);
        CHECK(dr <= r_bound);
        worst_ratio = std::max(worst_ratio, dr / r_bound);
      }
      // The rate dB_E/dt = grad B . v: a velocity error dv moves it by <= 3 |B| / r |dv|, a
      // position error dr by <= 12 |B| / r^2 |v| |dr|; plus the printed rates' rounding.
      const double B = want.at(k, "B_T"), rn = 6.5e6;  // r > 6500 km on this path
      for (const char* c : {"dBx_ITRF_dt_T_s", "dBy_ITRF_dt_T_s", "dBz_ITRF_dt_T_s"}) {
        INFO("degree " << degree << " t " << t << " " << c);
        const double bound = 3 * B / rn * (v_bound * 1e3) * 2 +
                             12 * B / (rn * rn) * (v_scale * 1e3) * (r_bound * 1e3) * 2 +
                             64 * eps * std::fabs(want.at(k, c));
        CHECK(std::fabs(got.at(k, c) - want.at(k, c)) <= bound);
      }
      // The degree below: its error at t (the top Chebyshev term's n-th derivative over n!
      // times the node polynomial of the nearest n nodes), against the bound.
      if (std::fmod(t, h) != 0.0) {
        const int first = std::clamp(int(std::floor(t / h)) - (degree - 1) / 2, 0, nodes - degree);
        double node_poly = 1;
        for (int j = first; j < first + degree; ++j) node_poly *= (t - j * h);
        // The largest component's top coefficient: |A + B| = 95 km at degree 1, |A| = 90 km.
        const double top = degree == 1 ? 95.0 : 90.0;
        const double lead = top * std::pow(2.0, degree - 1) / std::pow(orbit.span_s / 2, degree);
        weakest_power = std::min(weakest_power, std::fabs(lead * node_poly) / r_bound);
      }
    }
    std::printf(
        "Lagrange degree %d: worst error / bound %.3g; degree %d would miss by >= %.3g "
        "bounds\n",
        degree, worst_ratio, degree - 1, weakest_power);
    CHECK(weakest_power > 100);
  }
}

// ---- the useable span -------------------------------------------------------------------------

TEST_CASE("dipole-track: USEABLE_START_TIME and USEABLE_STOP_TIME bound the rows at both ends",
          "[track][oem][useable]") {
  const scratch s;
  const auto states = kepler(21, 60.0);  // 00:00 to 00:20
  const std::string full = s.file("full.oem", oem_text(states, {}));
  oem_meta m;
  m.useable_start = "2025-03-01T00:03:00";
  m.useable_stop = "2025-03-01T00:14:30";
  const std::string part = s.file("part.oem", oem_text(states, m));
  // Without --step: the file's epochs within the useable span, 00:03 to 00:14.
  const table epochs = run_table({"--oem", part});
  REQUIRE(epochs.rows.size() == 12);
  CHECK(epochs.rows.front()[0] == "2025-03-01T00:03:00.000000Z");
  CHECK(epochs.rows.back()[0] == "2025-03-01T00:14:00.000000Z");
  // With --step: from the useable start to the useable stop, 00:03:00 to 00:14:30.
  const table grid = run_table({"--oem", part, "--step", "30"});
  REQUIRE(grid.rows.size() == 24);
  CHECK(grid.rows.front()[0] == "2025-03-01T00:03:00.000000Z");
  CHECK(grid.rows.back()[0] == "2025-03-01T00:14:30.000000Z");
  CHECK(grid.at(0, "t_s") == 0.0);
  // The rows are the full file's at the same instants (all but t_s, counted from the start).
  const table whole = run_table({"--oem", full, "--step", "30"});
  REQUIRE(whole.rows.size() == 41);
  for (std::size_t k = 0; k < grid.rows.size(); ++k) {
    const std::vector<std::string>& a = grid.rows[k];
    const std::vector<std::string>& b = whole.rows[k + 6];
    REQUIRE(a.size() == b.size());
    for (std::size_t c = 0; c < a.size(); ++c)
      if (grid.names[c] != "t_s") CHECK(a[c] == b[c]);
  }
  // --start before the useable start and --stop after its stop are refused, naming the span.
  for (const auto& flag :
       std::vector<std::vector<std::string>>{{"--start", "2025-03-01T00:02:59Z"},
                                             {"--stop", "2025-03-01T00:14:31Z"},
                                             {"--start", "2025-03-01T00:00:00Z"},
                                             {"--stop", "2025-03-01T00:20:00Z"}}) {
    std::vector<std::string> a = {"--oem", part, "--step", "30"};
    a.insert(a.end(), flag.begin(), flag.end());
    const auto r = track(a);
    INFO(flag[0] << " " << flag[1] << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("outside the span") != std::string::npos);
    CHECK(r.err.find("2025-03-01T00:03:00") != std::string::npos);
    CHECK(r.err.find("2025-03-01T00:14:30") != std::string::npos);
  }
  // At the span's ends, they are taken.
  const table ends = run_table({"--oem", part, "--step", "30", "--start", "2025-03-01T00:03:00Z",
                                "--stop", "2025-03-01T00:14:30Z"});
  CHECK(ends.rows.size() == 24);
}

// ---- the sensor's sample index ----------------------------------------------------------------

// The noise of sample k is fixed by (seed, k, axis), k = round(t / step), t since the first
// epoch. At --step 0.1 a --start of t0 = 0.3 s gives t0 / step = 2.9999999999999996 (0.1 is
// not exact): a run from there must give each instant the noise of the run from the epoch.
// Without quantisation the readings differ only by the field at the two runs' t (a few ulps
// of t < 20 s apart: 1e-14 s x |dB/dt| < 2e-7 T/s), far below 1e-15 T; one index off changes
// the noise by ~sigma = 3 nT.
TEST_CASE("dipole-track: the sensor's first sample index is rounded where t0 / step is not exact",
          "[track][sensor]") {
  const scratch s;
  const std::string csv = s.file("eph.csv", csv_text(kepler(3, 60.0)));
  const std::vector<std::string> sensor = {
      "--ephemeris", csv,      "--frame", "body",   "--attitude-inertial", "1,0,0,0", "--mag-noise",
      "3e-9",        "--step", "0.1",     "--stop", "2025-03-01T00:00:20Z"};
  auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = sensor;
    a.insert(a.end(), extra.begin(), extra.end());
    return run_table(a);
  };
  const table base = run({});
  REQUIRE(base.rows.size() == 201);
  int inexact = 0;
  for (const char* start : {"00.3", "00.7", "02.3", "04.1", "05.7", "12.9"}) {
    // The tool's t0: whole seconds plus picoseconds times 1e-12 (ephemeris_file.hpp).
    const double t0 =
        double(std::atoi(start)) + double(std::lround(std::atof(start) * 10) % 10) * 1e11 * 1e-12;
    inexact += std::floor(t0 / 0.1) != std::round(t0 / 0.1);
    const table late = run({"--start", std::string("2025-03-01T00:00:") + start + "Z"});
    const std::size_t shift = std::size_t(std::lround(t0 / 0.1));
    REQUIRE(late.rows.size() == base.rows.size() - shift);
    double worst = 0;
    for (std::size_t k = 0; k < late.rows.size(); ++k) {
      REQUIRE(late.rows[k][0] == base.rows[k + shift][0]);  // the same instant
      for (const char* c : {"mx_S_T", "my_S_T", "mz_S_T"})
        worst = std::max(worst, std::fabs(late.at(k, c) - base.at(k + shift, c)));
    }
    INFO("--start 00:00:" << start);
    CHECK(worst <= 1e-15);
  }
  REQUIRE(inexact >= 2);  // the case the test is for: truncation would be one sample short
}

// ---- TEME: velocities and the rate ------------------------------------------------------------

// The orbit frame and every rate use the velocity: TEME states (converted with ERFA) give the
// GCRF run's orbit-frame field and its rate. Bounds: the two GCRF -> TEME chains differ by
// <= 1.01 mas (5e-9 rad; 2000B against 2000A); the neglected TEME-against-GCRF rotation rate
// (< 3e-11 rad/s) moves v by < 2e-7 m/s. B_O turns with the orbit frame: |B| 1e-8 = 5e-13 T,
// plus the position's 3 |B| / r x 3.4 cm = 7.4e-13 T: < 2e-12 T. The rate: |dB/dt| 1e-8 relative plus the
// frame error times |B| |w_ON| (1.2e-3 rad/s) and the gradient at dv: < 1e-14 T/s.
TEST_CASE(
    "dipole-track --ephemeris-frame teme: the velocities, through the orbit frame and the "
    "rate",
    "[track][teme][erfa]") {
  const scratch s;
  const auto gcrf = kepler(21, 60.0);
  const std::string g = s.file("g.csv", csv_text(gcrf));
  const std::string t = s.file("t.csv", csv_text(teme_of(gcrf)));
  for (const char* frame : {"orbit", "gcrf", "ned"}) {
    const table a = run_table({"--ephemeris", g, "--frame", frame, "--rate", "--step", "30"});
    const table b = run_table({"--ephemeris", t, "--ephemeris-frame", "teme", "--frame", frame,
                               "--rate", "--step", "30"});
    REQUIRE(a.rows.size() == b.rows.size());
    double worst_B = 0, worst_rate = 0;
    for (std::size_t k = 0; k < a.rows.size(); ++k)
      for (std::size_t c = 0; c < a.names.size(); ++c) {
        const std::string& name = a.names[c];
        if (name.rfind("dB", 0) == 0)
          worst_rate = std::max(worst_rate, std::fabs(a.at(k, name) - b.at(k, name)));
        else if (name.rfind("B", 0) == 0)
          worst_B = std::max(worst_B, std::fabs(a.at(k, name) - b.at(k, name)));
      }
    std::printf("TEME vs GCRF input, --frame %s: worst %.3g T, rate %.3g T/s\n", frame, worst_B,
                worst_rate);
    INFO("--frame " << frame);
    CHECK(worst_B <= 2e-12);
    CHECK(worst_rate <= 1e-14);
  }
}

// The TEME rate by another route than central differences: dB_TEME/dt = R dB_GCRF/dt, R the
// GCRF -> TEME rotation (ERFA's), because TEME turns against GCRF only by precession-nutation
// (< 3e-11 rad/s: |B| 3e-11 = 1.5e-15 T/s). Bound: that, plus R's error against the tool's
// own (<= 1.01 mas, 5e-9 |dB/dt|, dB/dt < 3e-7 T/s: 1.5e-15 T/s), plus rounding: 4e-15 T/s.
// The GCRF rate is inertial, tested against its own central differences elsewhere; here the
// TEME frame's rotation rate (GMST82's, against Aoki et al.'s published derivative) is what
// the two rates' agreement needs.
TEST_CASE("dipole-track --frame teme --rate: the GCRF rate turned into TEME by ERFA",
          "[track][teme][rate][erfa]") {
  const scratch s;
  const auto gcrf = kepler(31, 60.0);
  const std::string g = s.file("g.csv", csv_text(gcrf));
  const table tg = run_table({"--ephemeris", g, "--frame", "gcrf", "--rate", "--step", "45"});
  const table tt = run_table({"--ephemeris", g, "--frame", "teme", "--rate", "--step", "45"});
  REQUIRE(tg.rows.size() == tt.rows.size());
  double worst = 0, worst_B = 0, smallest_spin_term = HUGE_VAL;
  for (std::size_t k = 0; k < tg.rows.size(); ++k) {
    const double t = 45.0 * double(k);
    const erfa_instant c = erfa_time(t);
    mat3 m;
    gcrf_to_teme(c, m);
    const double dB_g[3] = {tg.at(k, "dBx_GCRF_dt_T_s"), tg.at(k, "dBy_GCRF_dt_T_s"),
                            tg.at(k, "dBz_GCRF_dt_T_s")};
    const double B_g[3] = {tg.at(k, "Bx_GCRF_T"), tg.at(k, "By_GCRF_T"), tg.at(k, "Bz_GCRF_T")};
    double dB_t[3], B_t[3];
    mat_vec(m, dB_g, dB_t);
    mat_vec(m, B_g, B_t);
    const char* rate_cols[3] = {"dBx_TEME_dt_T_s", "dBy_TEME_dt_T_s", "dBz_TEME_dt_T_s"};
    const char* cols[3] = {"Bx_TEME_T", "By_TEME_T", "Bz_TEME_T"};
    for (int i = 0; i < 3; ++i) {
      worst = std::max(worst, std::fabs(tt.at(k, rate_cols[i]) - dB_t[i]));
      worst_B = std::max(worst_B, std::fabs(tt.at(k, cols[i]) - B_t[i]));
    }
    // The Earth-spin term a wrong TEME rate would leave: |w x B| with GMST82's published rate.
    const double w = gmst82_rate_published(c);
    smallest_spin_term = std::min(smallest_spin_term, w * std::hypot(B_t[0], B_t[1]));
  }
  std::printf(
      "TEME rate vs ERFA-turned GCRF rate: worst %.3g T/s (B %.3g T); spin term >= %.3g "
      "T/s\n",
      worst, worst_B, smallest_spin_term);
  CHECK(worst_B <= 1e-12);  // |B| 5e-9 rad + rounding
  CHECK(worst <= 4e-15);
  REQUIRE(smallest_spin_term * 1e-3 > 4e-15);  // a spin-rate error of 0.1% would show
}

// ---- the geodetic columns -----------------------------------------------------------------------

// ITRF states at known WGS84 latitude, longitude and height (GeographicLib's Forward), from
// the poles to the equator, both sides of the antimeridian, 200 km to 36000 km: the tool's
// lat_deg, lon_deg, alt_km, and GeographicLib's Reverse of its x/y/z columns. Bounds: the
// printed position is the input's (shortest round trip, km to m and back: 1 ulp), Vermeille's
// closed form is exact up to rounding (a few ulps of the angles: 1e-13 deg; of the height,
// 1e-9 m at 42000 km); GeographicLib's Reverse is good to 5 nm: 1e-12 deg and 1e-11 km.
TEST_CASE("dipole-track: lat_deg, lon_deg, alt_km against GeographicLib's Geocentric",
          "[track][geodetic][geographiclib]") {
  const scratch s;
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  const double lats[] = {-89.95, -60.0, -33.3, -0.01, 0.0, 12.5, 45.0, 71.2, 89.99};
  const double lons[] = {-179.99, -90.0, 0.0, 37.7, 179.99};
  const double heights_km[] = {200.0, 550.0, 20200.0, 35786.0};
  std::vector<state> states;
  std::vector<double> lat_in, lon_in, h_in;
  double t = 0;
  for (double lat : lats)
    for (double lon : lons)
      for (double h : heights_km) {
        double x, y, z;
        earth.Forward(lat, lon, h * 1000.0, x, y, z);
        state st{t, {x / 1000.0, y / 1000.0, z / 1000.0}, {0.1, 7.0, -0.2}};
        states.push_back(st);
        lat_in.push_back(lat), lon_in.push_back(lon), h_in.push_back(h);
        t += 60.0;
      }
  const std::string csv = s.file("itrf.csv", csv_text(states));
  const table got = run_table({"--ephemeris", csv, "--ephemeris-frame", "itrf"});
  REQUIRE(got.rows.size() == states.size());
  double worst_angle = 0, worst_h = 0, worst_reverse_angle = 0, worst_reverse_h = 0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const double lat = got.at(k, "lat_deg"), lon = got.at(k, "lon_deg"), h = got.at(k, "alt_km");
    INFO("lat " << lat_in[k] << " lon " << lon_in[k] << " h " << h_in[k]);
    worst_angle = std::max({worst_angle, std::fabs(lat - lat_in[k]), std::fabs(lon - lon_in[k])});
    worst_h = std::max(worst_h, std::fabs(h - h_in[k]));
    double rlat, rlon, rh;
    earth.Reverse(got.at(k, "x_itrf_km") * 1000.0, got.at(k, "y_itrf_km") * 1000.0,
                  got.at(k, "z_itrf_km") * 1000.0, rlat, rlon, rh);
    worst_reverse_angle =
        std::max({worst_reverse_angle, std::fabs(lat - rlat), std::fabs(lon - rlon)});
    worst_reverse_h = std::max(worst_reverse_h, std::fabs(h - rh / 1000.0));
  }
  std::printf(
      "geodetic columns: vs Forward's inputs %.3g deg, %.3g km; vs Reverse %.3g deg, "
      "%.3g km\n",
      worst_angle, worst_h, worst_reverse_angle, worst_reverse_h);
  CHECK(worst_angle <= 1e-11);
  CHECK(worst_h <= 1e-10);
  CHECK(worst_reverse_angle <= 1e-11);
  CHECK(worst_reverse_h <= 1e-10);
}

// ---- times before UTC began ---------------------------------------------------------------------

// UTC begins at 1972-01-01T00:00:00 UTC = 00:00:10 TAI = 00:00:42.184 TT (= 1971-12-31T23:59:51
// GPS, which no GPS time from 1972 on precedes). An OEM time in TAI or TT before that has no UTC
// date (nor a decimal year): refused by name, as a UTC time before 1972 is; the first UTC second
// itself is taken.
TEST_CASE("dipole-track: an OEM time before 1972-01-01 UTC in TAI or TT is refused",
          "[track][oem][bad]") {
  const scratch s;
  struct when {
    const char* system;
    const char* before;
    const char* first;
  };
  const when cases[] = {{"TAI", "1972-01-01T00:00:09.999", "1972-01-01T00:00:10"},
                        {"TT", "1972-01-01T00:00:42.183", "1972-01-01T00:00:42.184"}};
  for (const when& w : cases) {
    auto oem = [&](const std::string& t0) {
      return "CCSDS_OEM_VERS = 2.0\nMETA_START\nCENTER_NAME = EARTH\nREF_FRAME = ITRF2014\n"
             "TIME_SYSTEM = " +
             std::string(w.system) + "\nSTART_TIME = " + t0 +
             "\nSTOP_TIME = 1972-01-01T00:02:00\nMETA_STOP\n" + t0 +
             " 7000 0 0 0 7.5 0\n1972-01-01T00:02:00 6990 450 0 -0.5 7.4 0\n";
    };
    const auto bad = track({"--oem", s.file("bad.oem", oem(w.before)), "--model", "dipole"});
    INFO(w.system << " " << w.before << ": " << bad.err);
    CHECK(bad.status == 2);
    CHECK(bad.out.empty());
    CHECK(bad.err.find(w.before) != std::string::npos);
    CHECK(bad.err.find("before 1972-01-01T00:00:00 UTC") != std::string::npos);
    const auto good = track({"--oem", s.file("good.oem", oem(w.first)), "--model", "dipole"});
    INFO(good.err);
    CHECK(good.status == 0);
  }
}

// An open bound is not a value: --dut1 must lie strictly inside (-0.9, 0.9) s (the IERS keeps
// |UT1 - UTC| < 0.9 s), refused at the flag with its range, not later by the time scales.
TEST_CASE("dipole-track: a flag at its open bound is refused, naming the range",
          "[track][flags][bad]") {
  const scratch s;
  const std::string csv = s.file("eph.csv", csv_text(kepler(3, 60.0)));
  for (const char* v : {"-0.9", "0.9"}) {
    const auto r = track({"--ephemeris", csv, "--dut1", v});
    INFO("--dut1 " << v << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("--dut1") != std::string::npos);
    CHECK(r.err.find("-0.9 < X < 0.9") != std::string::npos);
  }
  CHECK(track({"--ephemeris", csv, "--dut1", "-0.8999999"}).status == 0);
}

}  // namespace test_track_inputs
