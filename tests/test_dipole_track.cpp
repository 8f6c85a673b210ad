// dipole-track, tested as a tool: the field along a GCRF ephemeris against an independent chain
// (ERFA for time and GCRF -> ITRF, GeographicLib's MagneticModel for IGRF-14, the decimal year
// by hand from the calendar), in every output frame and across 2025.0; the same states as CSV
// and as OEM in UTC, TAI, TT and GPS giving the same bytes; the rate columns against central
// differences of the field columns; and each bad input as its own case.
#include <erfa.h>
#include <sys/stat.h>
#include <unistd.h>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/MagneticModel.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/wmm2025.hpp"
#include "support/catch.hpp"
#include "support/csv_table.hpp"
#include "support/geographiclib_wmm2025.hpp"
#include "support/numbers.hpp"
#include "support/run_process.hpp"

#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif

namespace test_dipole_track {

namespace {

using dipole::test::numbers::pi;

// ---- a Keplerian orbit, sampled at 60 s (written by the test, never committed) ---------------

struct civil {
  int year, month, day, hour, minute;
  double second;
};

struct state {
  civil t;
  double r_km[3], v_km_s[3];
};

bool leap_year(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }
int month_days(int y, int m) {
  static const int d[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap_year(y) ? 29 : d[m - 1];
}

/// t plus s seconds (no leap seconds inside: the test's instants avoid leap-second days).
civil add_seconds(civil t, long s) {
  long total = t.hour * 3600L + t.minute * 60L + long(t.second) + s;
  while (total >= 86400) {
    total -= 86400;
    if (++t.day > month_days(t.year, t.month)) {
      t.day = 1;
      if (++t.month > 12) t.month = 1, ++t.year;
    }
  }
  while (total < 0) {
    total += 86400;
    if (--t.day < 1) {
      if (--t.month < 1) t.month = 12, --t.year;
      t.day = month_days(t.year, t.month);
    }
  }
  t.hour = int(total / 3600);
  t.minute = int((total % 3600) / 60);
  t.second = double(total % 60);
  return t;
}

/// A Keplerian orbit (a = 6878 km, e = 0.01, i = 51.6 deg) from Kepler's equation, in GCRF.
std::vector<state> kepler_ephemeris(const civil& start, int count, long step_s) {
  const double mu = 398600.4418, a = 6878.0, e = 0.01;
  const double inc = 51.6 * pi / 180, raan = 30 * pi / 180, argp = 40 * pi / 180;
  const double n = std::sqrt(mu / (a * a * a));
  std::vector<state> out;
  for (int k = 0; k < count; ++k) {
    const double M = n * double(k * step_s);
    double E = M;
    for (int it = 0; it < 40; ++it) E -= (E - e * std::sin(E) - M) / (1 - e * std::cos(E));
    const double x = a * (std::cos(E) - e), y = a * std::sqrt(1 - e * e) * std::sin(E);
    const double r = a * (1 - e * std::cos(E));
    const double vx = -std::sqrt(mu * a) / r * std::sin(E);
    const double vy = std::sqrt(mu * a) / r * std::sqrt(1 - e * e) * std::cos(E);
    const double cO = std::cos(raan), sO = std::sin(raan), ci = std::cos(inc), si = std::sin(inc),
                 cw = std::cos(argp), sw = std::sin(argp);
    const double P[3] = {cO * cw - sO * sw * ci, sO * cw + cO * sw * ci, sw * si};
    const double Q[3] = {-cO * sw - sO * cw * ci, -sO * sw + cO * cw * ci, cw * si};
    state s{add_seconds(start, k * step_s), {}, {}};
    for (int i = 0; i < 3; ++i) {
      s.r_km[i] = P[i] * x + Q[i] * y;
      s.v_km_s[i] = P[i] * vx + Q[i] * vy;
    }
    out.push_back(s);
  }
  return out;
}

std::string time_text(const civil& t, const char* zone = "Z") {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d%s", t.year, t.month, t.day, t.hour,
                t.minute, int(t.second), zone);
  return buf;
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);  // round-trips: the tool reads the same double
  return buf;
}

std::string temp_dir() {
  char t[] = "/tmp/dipole_track_XXXXXX";
  REQUIRE(mkdtemp(t) != nullptr);
  return t;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

std::string csv_text(const std::vector<state>& states) {
  std::string s = "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n";
  for (const state& st : states) {
    s += time_text(st.t);
    for (double v : st.r_km) s += "," + number(v);
    for (double v : st.v_km_s) s += "," + number(v);
    s += "\n";
  }
  return s;
}

/// The states as an OEM, their times shifted by `offset_s` into `time_system` (written with
/// the offset's fraction, e.g. TT = UTC + 69.184 s in 2025).
std::string oem_text(const std::vector<state>& states, const std::string& time_system,
                     long offset_s, const std::string& fraction) {
  auto when = [&](const civil& t) { return time_text(add_seconds(t, offset_s), "") + fraction; };
  std::string s =
      "CCSDS_OEM_VERS = 2.0\nCOMMENT a Keplerian test orbit\nCREATION_DATE = 2025-01-01T00:00:00\n"
      "ORIGINATOR = dipole tests\n\nMETA_START\nOBJECT_NAME = TESTSAT\nOBJECT_ID = 2025-001A\n"
      "CENTER_NAME = EARTH\nREF_FRAME = GCRF\nTIME_SYSTEM = " +
      time_system + "\nSTART_TIME = " + when(states.front().t) +
      "\nSTOP_TIME = " + when(states.back().t) +
      "\nINTERPOLATION = HERMITE\nINTERPOLATION_DEGREE = 3\nMETA_STOP\n\nCOMMENT data\n";
  for (const state& st : states) {
    s += when(st.t);
    for (double v : st.r_km) s += " " + number(v);
    for (double v : st.v_km_s) s += " " + number(v);
    s += "\n";
  }
  s += "\nCOVARIANCE_START\nEPOCH = " + when(states.front().t) +
       "\nCOV_REF_FRAME = RTN\n1.0\n0.1 1.0\nCOVARIANCE_STOP\n";
  return s;
}

// ---- running the tool and reading its columns --------------------------------------------

dipole::test::process_result track(const std::vector<std::string>& args) {
  return dipole::test::run_process(DIPOLE_TRACK_EXE, args);
}

using dipole::test::parse_csv;
using dipole::test::table;

// ---- the independent chain -----------------------------------------------------------------

using mat3 = double[3][3];

struct chain_instant {
  double utc1, utc2, tt1, tt2, ut11, ut12;
  double decimal_year;
};

chain_instant chain_time(const civil& t, double dut1_s) {
  chain_instant c{};
  REQUIRE(eraDtf2d("UTC", t.year, t.month, t.day, t.hour, t.minute, t.second, &c.utc1, &c.utc2) ==
          0);
  double tai1, tai2;
  REQUIRE(eraUtctai(c.utc1, c.utc2, &tai1, &tai2) == 0);
  REQUIRE(eraTaitt(tai1, tai2, &c.tt1, &c.tt2) == 0);
  REQUIRE(eraUtcut1(c.utc1, c.utc2, dut1_s, &c.ut11, &c.ut12) == 0);
  // The decimal year by hand: year + (days since 1 January 00:00) / days in that year.
  int day_of_year = t.day;
  for (int m = 1; m < t.month; ++m) day_of_year += month_days(t.year, m);
  const double seconds = t.hour * 3600.0 + t.minute * 60.0 + t.second;
  c.decimal_year =
      t.year + (day_of_year - 1 + seconds / 86400.0) / (leap_year(t.year) ? 366.0 : 365.0);
  return c;
}

void mat_vec(const mat3& m, const double* v, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
}
void mat_t_vec(const mat3& m, const double* v, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2];
}

/// B [nT] in every frame at a GCRF state, from ERFA and GeographicLib.
struct chain_field {
  double gcrf[3], teme[3], itrf[3], ned[3], orbit[3];
};

chain_field chain(const GeographicLib::MagneticModel& mag, const state& s, double dut1_s,
                  double xp_arcsec, double yp_arcsec) {
  const chain_instant c = chain_time(s.t, dut1_s);
  const double das2r = pi / 648000.0;  // radians per arcsecond
  const double xp = xp_arcsec * das2r, yp = yp_arcsec * das2r;
  mat3 c2t;
  eraC2t06a(c.tt1, c.tt2, c.ut11, c.ut12, xp, yp, c2t);
  double r_gcrf[3], r_itrf[3];
  for (int i = 0; i < 3; ++i) r_gcrf[i] = s.r_km[i] * 1000.0;
  mat_vec(c2t, r_gcrf, r_itrf);
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  double lat, lon, h;
  std::vector<double> M(9);
  earth.Reverse(r_itrf[0], r_itrf[1], r_itrf[2], lat, lon, h, M);
  double be, bn, bu;
  mag(c.decimal_year, lat, lon, h, be, bn, bu);
  chain_field f{};
  f.ned[0] = bn, f.ned[1] = be, f.ned[2] = -bu;
  const double enu[3] = {be, bn, bu};
  for (int i = 0; i < 3; ++i)  // M: local east/north/up -> ECEF, row-major
    f.itrf[i] = M[std::size_t(3 * i)] * enu[0] + M[std::size_t(3 * i + 1)] * enu[1] +
                M[std::size_t(3 * i + 2)] * enu[2];
  mat_t_vec(c2t, f.itrf, f.gcrf);
  // TEME: ITRF = W R3(GMST82) TEME (W: polar motion with TIO locator), so TEME = R3^T W^T ITRF.
  mat3 w;
  eraPom00(xp, yp, eraSp00(c.tt1, c.tt2), w);
  double pef[3];
  mat_t_vec(w, f.itrf, pef);
  const double g = eraGmst82(c.ut11, c.ut12);
  f.teme[0] = std::cos(g) * pef[0] - std::sin(g) * pef[1];
  f.teme[1] = std::sin(g) * pef[0] + std::cos(g) * pef[1];
  f.teme[2] = pef[2];
  // Orbit frame from the GCRF state: z = -r_hat, y = unit(z x v) (= -h_hat), x = y x z.
  const double* r = s.r_km;
  const double* v = s.v_km_s;
  const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double z[3] = {-r[0] / rn, -r[1] / rn, -r[2] / rn};
  double y[3] = {z[1] * v[2] - z[2] * v[1], z[2] * v[0] - z[0] * v[2], z[0] * v[1] - z[1] * v[0]};
  const double yn = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  for (double& q : y) q /= yn;
  const double x[3] = {y[1] * z[2] - y[2] * z[1], y[2] * z[0] - y[0] * z[2],
                       y[0] * z[1] - y[1] * z[0]};
  const double* axes[3] = {x, y, z};
  for (int i = 0; i < 3; ++i)
    f.orbit[i] = axes[i][0] * f.gcrf[0] + axes[i][1] * f.gcrf[1] + axes[i][2] * f.gcrf[2];
  return f;
}

const GeographicLib::MagneticModel& igrf14(int degree) {
  static const GeographicLib::MagneticModel full("igrf14", DIPOLE_TEST_DATA_DIR "/geographiclib");
  static const GeographicLib::MagneticModel dip("igrf14", DIPOLE_TEST_DATA_DIR "/geographiclib",
                                                GeographicLib::Geocentric::WGS84(), 1, 1);
  return degree == 1 ? dip : full;
}

struct frame_case {
  const char* name;
  const char* columns[3];
};
const frame_case frames[] = {
    {"gcrf", {"Bx_GCRF_T", "By_GCRF_T", "Bz_GCRF_T"}},
    {"teme", {"Bx_TEME_T", "By_TEME_T", "Bz_TEME_T"}},
    {"itrf", {"Bx_ITRF_T", "By_ITRF_T", "Bz_ITRF_T"}},
    {"ned", {"BN_T", "BE_T", "BD_T"}},
    {"orbit", {"Bx_O_T", "By_O_T", "Bz_O_T"}},
};

const double* chain_of(const chain_field& f, const std::string& frame) {
  if (frame == "gcrf") return f.gcrf;
  if (frame == "teme") return f.teme;
  if (frame == "itrf") return f.itrf;
  if (frame == "ned") return f.ned;
  return f.orbit;
}

/// The worst |tool - chain| [nT] over the samples and components, per frame.
void check_against_chain(const std::vector<state>& states, const std::string& model, int degree,
                         double tolerance_nT, const GeographicLib::MagneticModel* mag = nullptr) {
  const std::string dir = temp_dir();
  const std::string eph = dir + "/eph.csv";
  write_text(eph, csv_text(states));
  const double dut1 = 0.1234, xp = 0.12, yp = 0.34;
  std::vector<chain_field> want;
  for (const state& s : states) want.push_back(chain(mag ? *mag : igrf14(degree), s, dut1, xp, yp));
  for (const frame_case& fc : frames) {
    const auto r = track({"--ephemeris", eph, "--model", model, "--frame", fc.name, "--dut1",
                          number(dut1), "--xp-arcsec", number(xp), "--yp-arcsec", number(yp)});
    REQUIRE(r.status == 0);
    REQUIRE(r.err.empty());
    const table t = parse_csv(r.out);
    REQUIRE(t.rows.size() == states.size());
    double worst = 0;
    for (std::size_t k = 0; k < states.size(); ++k) {
      const double* w = chain_of(want[k], fc.name);
      for (int i = 0; i < 3; ++i)
        worst = std::max(worst, std::fabs(t.at(k, fc.columns[i]) * 1e9 - w[i]));
    }
    std::printf("dipole-track %s vs ERFA + GeographicLib, frame %s: worst %.3g nT\n", model.c_str(),
                fc.name, worst);
    CHECK(worst <= tolerance_nT);
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace

// The tolerance: our GCRF -> ITRF (IAU 2006/2000B) and eraC2t06a (IAU 2000A) differ by up to
// 1.01 mas (docs/time-and-frames.md), delta = 4.9e-9 rad. That turns the components by
// |B| delta and moves the point by |r| delta, which changes B by |grad B| |r| delta <= 3 |B|
// delta (dipole-dominated field): in all <= 4 |B| delta = 8.8e-4 nT at |B| = 45000 nT. Below
// 1e-3 nT; the two syntheses agree to 1e-10 nT (test_igrf_geographiclib).
TEST_CASE("dipole-track: IGRF-14 along a GCRF ephemeris against ERFA + GeographicLib",
          "[track][erfa][geographiclib]") {
  const auto states = kepler_ephemeris({2025, 3, 1, 0, 0, 0.0}, 95, 60);  // one orbit and a half
  check_against_chain(states, "igrf", 13, 1e-3);
}

TEST_CASE("dipole-track: across 2025.0, where IGRF-14 switches to its secular variation",
          "[track][erfa][geographiclib]") {
  const auto states = kepler_ephemeris({2024, 12, 31, 23, 30, 0.0}, 61, 60);
  check_against_chain(states, "igrf", 13, 1e-3);  // same bound as above
}

TEST_CASE("dipole-track: the epoch dipole against GeographicLib's degree-1 IGRF-14",
          "[track][erfa][geographiclib]") {
  const auto states = kepler_ephemeris({2026, 7, 15, 12, 0, 0.0}, 40, 60);
  check_against_chain(states, "dipole", 1, 1e-3);  // same bound as above
}

TEST_CASE("dipole-track --model wmm: WMM2025 against ERFA + GeographicLib's WMM2025",
          "[track][wmm][erfa][geographiclib]") {
  const std::string dir = dipole::test::write_geographiclib_wmm2025();
  {
    const GeographicLib::MagneticModel wmm("wmm2025", dir);
    const auto states = kepler_ephemeris({2026, 9, 30, 6, 0, 0.0}, 95, 60);
    check_against_chain(states, "wmm", 12, 1e-3, &wmm);  // the bound of the IGRF-14 case
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("dipole-track: the same states as CSV and as OEM in UTC, TAI, TT, GPS: same bytes",
          "[track][oem]") {
  const auto states = kepler_ephemeris({2025, 3, 1, 0, 0, 0.0}, 30, 60);
  const std::string dir = temp_dir();
  write_text(dir + "/eph.csv", csv_text(states));
  // In 2025 TAI - UTC = 37 s; TT = TAI + 32.184 s; GPS = TAI - 19 s.
  write_text(dir + "/utc.oem", oem_text(states, "UTC", 0, ""));
  write_text(dir + "/tai.oem", oem_text(states, "TAI", 37, ""));
  write_text(dir + "/tt.oem", oem_text(states, "TT", 69, ".184"));
  write_text(dir + "/gps.oem", oem_text(states, "GPS", 18, ""));
  for (const char* frame : {"gcrf", "ned", "orbit"}) {
    for (const char* step : {"", "17.5"}) {
      auto args = [&](std::vector<std::string> a) {
        a.insert(a.end(), {"--frame", frame, "--rate"});
        if (*step) a.insert(a.end(), {"--step", step});
        return a;
      };
      const auto csv = track(args({"--ephemeris", dir + "/eph.csv"}));
      REQUIRE(csv.status == 0);
      REQUIRE(parse_csv(csv.out).rows.size() == (*step ? std::size_t(100) : states.size()));
      for (const char* oem : {"utc", "tai", "tt", "gps"}) {
        const auto o = track(args({"--oem", dir + "/" + oem + ".oem"}));
        INFO(oem << " " << frame << " step '" << step << "': " << o.err);
        REQUIRE(o.status == 0);
        CHECK(o.out == csv.out);
      }
    }
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

// The rate columns against central differences of the field columns, (B(t+h) - B(t-h)) / 2h,
// along the interpolated (cubic Hermite) path, t in the middle of a 60 s interval, h = 2 s.
// The bound derived per sample: the difference's truncation error is h^2/6 |B'''|; the
// difference of D(h) and D(h/2) estimates it as (4/3)|D(h) - D(h/2)| ~ (h^2/6)|B'''|, so
// |rate - D(h)| <= 2 |D(h) - D(h/2)| + the printed field's rounding (eps |B| / h, twice) +
// the tool's own rate error (the analytic gradient's rounding, 64 eps of its scale, <= 16 |B| / r
// at degree 13 in LEO, times |v| <= 8 km/s, and the rotation terms' omitted precession-nutation
// rate, 3 |B| 3e-11 rad/s). The orbit frame's rate assumes no
// roll (in-plane acceleration): the Hermite path between Keplerian states is a combination of
// in-plane vectors, so it stays in the orbit plane and has none.
TEST_CASE("dipole-track: the rate columns against central differences of the field columns",
          "[track][rate]") {
  const auto states = kepler_ephemeris({2025, 3, 1, 0, 0, 0.0}, 30, 60);
  const std::string dir = temp_dir();
  const std::string eph = dir + "/eph.csv";
  write_text(eph, csv_text(states));
  const double h = 2.0;
  for (const char* model : {"igrf", "dipole"}) {
    for (const frame_case& fc : frames) {
      double worst_ratio = 0, worst_err = 0;
      for (int minute : {3, 11, 20}) {
        // t = minute:30; samples at t - h, t - h/2, t, t + h/2, t + h.
        const civil t0 = add_seconds({2025, 3, 1, 0, 0, 0.0}, minute * 60L + 28);
        const auto r = track({"--ephemeris", eph, "--model", model, "--frame", fc.name, "--rate",
                              "--start", time_text(t0), "--step", number(h / 2), "--stop",
                              time_text(add_seconds(t0, 4))});
        REQUIRE(r.status == 0);
        const table tb = parse_csv(r.out);
        REQUIRE(tb.rows.size() == 5);
        for (int i = 0; i < 3; ++i) {
          const std::string c = fc.columns[i];
          const std::string rate_col = "d" + c.substr(0, c.size() - 2) + "_dt_T_s";
          const double rate = tb.at(2, rate_col);
          const double d_h = (tb.at(4, c) - tb.at(0, c)) / (2 * h);
          const double d_h2 = (tb.at(3, c) - tb.at(1, c)) / h;
          const double B = tb.at(2, "B_T");
          const double rounding = 2 * 32 * 2.3e-16 * B / h;  // 32 eps |B| per field, 2 D's
          const double model_rate = 64 * 2.3e-16 * 16 * B / 6.4e6 * 8e3 + 3 * B * 3e-11;
          const double bound = 2 * std::fabs(d_h - d_h2) + rounding + model_rate;
          worst_err = std::max(worst_err, std::fabs(rate - d_h));
          worst_ratio = std::max(worst_ratio, std::fabs(rate - d_h) / bound);
          INFO(model << " " << c << " rate " << rate << " D(h) " << d_h << " D(h/2) " << d_h2);
          CHECK(std::fabs(rate - d_h) <= bound);
        }
      }
      std::printf("rate %s %s: worst |rate - D(h)| %.3g T/s, worst / bound %.3g\n", model, fc.name,
                  worst_err, worst_ratio);
    }
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

// ---- bad input: exit 2, one line naming the file and line (or the flag), no output file ----

namespace {
void expect_refused(const std::vector<std::string>& args, const std::string& dir,
                    const std::vector<std::string>& must_contain) {
  const std::string out = dir + "/out.csv";
  std::vector<std::string> a = args;
  a.insert(a.end(), {"-o", out});
  const auto r = track(a);
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  for (const auto& piece : must_contain) CHECK(r.err.find(piece) != std::string::npos);
  struct stat st {};
  CHECK(stat(out.c_str(), &st) != 0);  // no output file
  CHECK(r.out.empty());
}

std::string replace_line(const std::string& text, int line_no, const std::string& with) {
  std::istringstream in(text);
  std::string line, out;
  for (int k = 1; std::getline(in, line); ++k) out += (k == line_no ? with : line) + "\n";
  return out;
}

std::string replace_all(std::string s, const std::string& a, const std::string& b) {
  for (std::size_t p = s.find(a); p != std::string::npos; p = s.find(a, p + b.size()))
    s.replace(p, a.size(), b);
  return s;
}
}  // namespace

TEST_CASE("dipole-track: bad inputs, each refused with one line", "[track][bad]") {
  const auto states = kepler_ephemeris({2025, 3, 1, 0, 0, 0.0}, 10, 60);
  const std::string dir = temp_dir();
  const std::string csv = csv_text(states), oem = oem_text(states, "UTC", 0, "");
  auto with_csv = [&](const std::string& text) {
    write_text(dir + "/e.csv", text);
    return std::vector<std::string>{"--ephemeris", dir + "/e.csv"};
  };
  auto with_oem = [&](const std::string& text) {
    write_text(dir + "/e.oem", text);
    return std::vector<std::string>{"--oem", dir + "/e.oem"};
  };
  std::istringstream lines(csv);
  std::vector<std::string> L;
  for (std::string l; std::getline(lines, l);) L.push_back(l);

  SECTION("a malformed epoch") {
    expect_refused(with_csv(replace_line(csv, 4, replace_all(L[3], "T00:", "X00:"))), dir,
                   {"e.csv:4:", "allowed"});
  }
  SECTION("a month out of range") {
    expect_refused(with_csv(replace_line(csv, 3, replace_all(L[2], "2025-03-", "2025-13-"))), dir,
                   {"e.csv:3:", "month"});
  }
  SECTION("a non-increasing epoch") {
    expect_refused(with_csv(replace_line(csv, 5, L[3])), dir, {"e.csv:5:", "increasing"});
  }
  SECTION("epochs a picosecond apart, a day after the first: one double of seconds") {
    // 86400 s from the first epoch a double steps by 2^-36 s, so 1 ps later is the same node.
    const std::string v = L[1].substr(L[1].find(','));
    expect_refused(with_csv(L[0] + "\n2025-03-01T00:00:00Z" + v + "\n2025-03-02T00:00:00Z" + v +
                            "\n2025-03-02T00:00:00.000000000001Z" + v + "\n"),
                   dir, {"e.csv:4:", "1e-12 s after", "(86400 s)", "1.4551915228366852e-11 s"});
  }
  SECTION("a missing column") {
    expect_refused(with_csv(replace_line(csv, 6, L[5].substr(0, L[5].rfind(',')))), dir,
                   {"e.csv:6:", "7"});
  }
  SECTION("a NaN") {
    const std::string l =
        L[6].substr(0, L[6].find(',')) + ",nan" + L[6].substr(L[6].find(',', L[6].find(',') + 1));
    expect_refused(with_csv(replace_line(csv, 7, l)), dir, {"e.csv:7:", "finite"});
  }
  SECTION("a wrong header") {
    expect_refused(with_csv(replace_line(csv, 1, "utc,x,y,z,vx,vy,vz")), dir, {"e.csv:1:"});
  }
  SECTION("an invalid leap second") {
    expect_refused(
        with_csv(replace_line(csv, 2, "2025-06-30T23:59:60Z" + L[1].substr(L[1].find(',')))), dir,
        {"e.csv:2:", "leap second"});
  }
  SECTION("an unknown REF_FRAME") {
    expect_refused(with_oem(replace_all(oem, "REF_FRAME = GCRF", "REF_FRAME = ICRF")), dir,
                   {"e.oem:10:", "REF_FRAME", "GCRF"});
  }
  SECTION("an unknown TIME_SYSTEM") {
    expect_refused(with_oem(replace_all(oem, "TIME_SYSTEM = UTC", "TIME_SYSTEM = UT1")), dir,
                   {"e.oem:11:", "TIME_SYSTEM", "TAI"});
  }
  SECTION("an unknown CENTER_NAME") {
    expect_refused(with_oem(replace_all(oem, "CENTER_NAME = EARTH", "CENTER_NAME = MOON")), dir,
                   {"e.oem:9:", "CENTER_NAME", "EARTH"});
  }
  SECTION("a requested time outside the span") {
    auto a = with_csv(csv);
    a.insert(a.end(), {"--start", "2025-02-28T23:59:00Z"});
    expect_refused(a, dir,
                   {"--start", "2025-02-28T23:59:00Z", "2025-03-01T00:00:00.000000Z",
                    "2025-03-01T00:09:00.000000Z"});
  }
  SECTION("a requested time in a gap between segments") {
    // Two segments: 00:00-00:04 and 00:06-00:09 (the first five states, then the last four).
    std::string two = oem.substr(0, oem.find("COVARIANCE_START"));
    const std::string gap_line = time_text(states[5].t, "");
    two = replace_all(two, gap_line, "XX");  // drop state 5 below
    std::istringstream in(two);
    std::string l, out;
    while (std::getline(in, l)) {
      if (l.rfind("XX", 0) == 0) {
        out +=
            "META_START\nOBJECT_NAME = TESTSAT\nCENTER_NAME = EARTH\nREF_FRAME = GCRF\n"
            "TIME_SYSTEM = UTC\nSTART_TIME = " +
            time_text(states[6].t, "") + "\nSTOP_TIME = " + time_text(states[9].t, "") +
            "\nMETA_STOP\n";
        continue;
      }
      if (l.rfind("STOP_TIME", 0) == 0) l = "STOP_TIME = " + time_text(states[4].t, "");
      out += l + "\n";
    }
    auto a = with_oem(out);
    a.insert(a.end(), {"--step", "30"});
    expect_refused(
        a, dir,
        {"--step", "2025-03-01T00:04:30.000000Z", "gap", "00:04:00.000000Z", "00:06:00.000000Z"});
  }
  SECTION("a time outside the model's validity") {
    const auto late = kepler_ephemeris({2035, 12, 31, 23, 0, 0.0}, 5, 60);
    expect_refused(with_csv(csv_text(late)), dir, {"2035-12-31T23:00:00.000000Z", "1900", "2035"});
  }
  SECTION("a bad flag value") {
    auto a = with_csv(csv);
    a.insert(a.end(), {"--frame", "eci"});
    expect_refused(a, dir, {"--frame"});
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST_CASE("dipole-track --model wmm: a time before 2025.0 and degree 13 are refused",
          "[track][wmm][bad]") {
  const std::string dir = temp_dir();
  write_text(dir + "/old.csv", csv_text(kepler_ephemeris({2024, 12, 31, 23, 50, 0.0}, 5, 60)));
  write_text(dir + "/new.csv", csv_text(kepler_ephemeris({2026, 1, 1, 0, 0, 0.0}, 5, 60)));
  const dipole::igrf_year_range y = dipole::allowed_years(dipole::wmm2025);
  const std::string span = number(y.first_year) + " to " + number(y.last_year);
  expect_refused({"--ephemeris", dir + "/old.csv", "--model", "wmm"}, dir,
                 {"old.csv", "2024-12-31T23:50:00", "wmm", span});
  expect_refused({"--ephemeris", dir + "/new.csv", "--model", "wmm", "--max-degree", "13"}, dir,
                 {"--max-degree 13", "[1, 12]", "WMM2025"});
  expect_refused({"--ephemeris", dir + "/new.csv", "--model", "wmm", "--max-degree", "0"}, dir,
                 {"--max-degree", "0"});
  // The IGRF-14 run of the same file is accepted: the refusal is WMM2025's span.
  CHECK(track({"--ephemeris", dir + "/old.csv", "--model", "igrf"}).status == 0);
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST_CASE("dipole-track: | head closes the pipe: exit 141, nothing on stderr", "[track]") {
  const auto states = kepler_ephemeris({2025, 3, 1, 0, 0, 0.0}, 30, 60);
  const std::string dir = temp_dir();
  write_text(dir + "/e.csv", csv_text(states));
  const auto r = dipole::test::run_process(
      DIPOLE_TRACK_EXE, {"--ephemeris", dir + "/e.csv", "--step", "0.01"}, {}, {}, 100);
  CHECK(r.status == 141);
  CHECK(r.err.empty());
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST_CASE("dipole-track: one thread or several, the same bytes (more rows than one block)",
          "[track]") {
  const auto states = kepler_ephemeris({2025, 3, 1, 0, 0, 0.0}, 4, 60);
  const std::string dir = temp_dir();
  write_text(dir + "/e.csv", csv_text(states));
  // 180 s / 0.01 s = 18001 rows: more than the 16384-row blocks the threads format.
  const std::vector<std::string> a = {"--ephemeris", dir + "/e.csv", "--step", "0.01",
                                      "--rate",      "--model",      "dipole"};
  auto with = [&](const char* threads) {
    std::vector<std::string> b = a;
    b.insert(b.end(), {"--threads", threads});
    return track(b);
  };
  const auto one = with("1"), three = with("3");
  REQUIRE(one.status == 0);
  REQUIRE(three.status == 0);
  CHECK(parse_csv(one.out).rows.size() == 18001);
  CHECK(one.out == three.out);
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST_CASE("dipole-track: the batched rows (no --rate) equal the one-sample rows (--rate)",
          "[track][batch]") {
  // Without --rate a chunk's fields come from one batch call (field_along_trajectory_batch);
  // with it, each row is field_along_trajectory's. The same instants, positions and fields:
  // the same bytes in every column they share, across 2025.0 (two segments in one chunk).
  const auto states = kepler_ephemeris({2024, 12, 31, 23, 58, 0.0}, 6, 60);
  const std::string dir = temp_dir();
  write_text(dir + "/e.csv", csv_text(states));
  for (const char* model : {"igrf", "dipole"}) {
    for (const frame_case& fc : frames) {
      INFO(model << " " << fc.name);
      const std::vector<std::string> a = {"--ephemeris", dir + "/e.csv", "--model", model,
                                          "--frame",     fc.name,        "--step",  "3.7"};
      std::vector<std::string> with_rate = a;
      with_rate.push_back("--rate");
      const auto plain = track(a), rated = track(with_rate);
      REQUIRE(plain.status == 0);
      REQUIRE(rated.status == 0);
      const table p = parse_csv(plain.out), r = parse_csv(rated.out);
      REQUIRE(p.rows.size() == r.rows.size());
      REQUIRE(p.rows.size() > 64);  // more than one chunk of rows
      std::size_t differ = 0;
      const std::vector<std::string> shared = {
          "x_itrf_km", "lat_deg", "alt_km", fc.columns[0], fc.columns[1], fc.columns[2], "B_T"};
      for (std::size_t k = 0; k < p.rows.size(); ++k)
        for (const std::string& c : shared)
          if (!(p.at(k, c) == r.at(k, c))) ++differ;
      CHECK(differ == 0);
    }
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST_CASE("dipole-track: a write error (/dev/full) exits 1 naming the output", "[track]") {
  const auto states = kepler_ephemeris({2025, 3, 1, 0, 0, 0.0}, 4, 60);
  const std::string dir = temp_dir();
  write_text(dir + "/e.csv", csv_text(states));
  const auto r = track({"--ephemeris", dir + "/e.csv", "-o", "/dev/full"});
  CHECK(r.status == 1);
  CHECK(r.err.find("/dev/full") != std::string::npos);
  std::system(("rm -rf '" + dir + "'").c_str());
}

// The secular variation alone: a point at rest in ITRF (v = 0: no spatial rate, no transport
// rate), so the NED rate is IGRF's dB/dt at fixed position, against GeographicLib's analytic
// time derivative (nT/yr, divided by the year's seconds). Our central difference of +-1 h of a
// model linear in time between epochs is exact but for rounding: 2 x 32 eps |B| / 7200 s =
// 4.4e-23 T/s, against an SV of ~1e-15 T/s.
TEST_CASE("dipole-track: the secular variation at rest in ITRF against GeographicLib",
          "[track][geographiclib]") {
  const std::string dir = temp_dir();
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  double worst = 0;
  for (double lat : {-60.0, -10.0, 35.0, 80.0}) {
    for (double lon : {-150.0, 20.0, 100.0}) {
      double x, y, z;
      earth.Forward(lat, lon, 500e3, x, y, z);
      std::string csv = "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n";
      for (const char* t : {"2026-07-01T00:00:00Z", "2026-07-01T00:01:00Z"})
        csv += std::string(t) + "," + number(x / 1000) + "," + number(y / 1000) + "," +
               number(z / 1000) + ",0,0,0\n";
      write_text(dir + "/e.csv", csv);
      const auto r = track(
          {"--ephemeris", dir + "/e.csv", "--ephemeris-frame", "itrf", "--frame", "ned", "--rate"});
      REQUIRE(r.status == 0);
      const table tb = parse_csv(r.out);
      // 2026-07-01T00:00 UTC: day 182 of a common year.
      const double year = 2026 + 181.0 / 365.0;
      double be, bn, bu, bet, bnt, but;
      igrf14(13)(year, tb.at(0, "lat_deg"), tb.at(0, "lon_deg"), tb.at(0, "alt_km") * 1000, be, bn,
                 bu, bet, bnt, but);
      const double per_s = 1e-9 / (365.0 * 86400.0);  // nT/yr -> T/s
      const double want[3] = {bnt * per_s, bet * per_s, -but * per_s};
      const char* cols[3] = {"dBN_dt_T_s", "dBE_dt_T_s", "dBD_dt_T_s"};
      for (int i = 0; i < 3; ++i) {
        INFO(cols[i] << " " << tb.at(0, cols[i]) << " vs " << want[i]);
        CHECK(std::fabs(tb.at(0, cols[i]) - want[i]) <= 4.4e-23);
        worst = std::max(worst, std::fabs(tb.at(0, cols[i]) - want[i]));
      }
    }
  }
  std::printf("secular variation at rest vs GeographicLib: worst %.3g T/s\n", worst);
  std::system(("rm -rf '" + dir + "'").c_str());
}

// --ephemeris-frame teme: the same orbit given in TEME (converted here with ERFA: TEME =
// R3(GMST82)^T W^T C2T GCRF, xp = yp = 0) gives the ITRF positions and the field of the GCRF
// run. Bound: our GCRF -> ITRF (IAU 2000B) and ERFA's (2000A) differ by <= 1.01 mas, 3.5 cm at
// 7000 km; TEME -> ITRF is GMST82 in both. 1e-4 km on positions; on B, 3|B|/r per metre of
// position, 2e-11 T/m x 0.035 m < 1e-12 T. Velocities: the neglected rotation rate of
// TEME vs GCRF (precession-nutation, < 3e-11 rad/s) moves v by < 3e-7 m/s: not in these columns.
TEST_CASE("dipole-track --ephemeris-frame teme: TEME states give the GCRF run's output",
          "[track][erfa]") {
  const auto states = kepler_ephemeris({2025, 3, 1, 0, 0, 0.0}, 20, 60);
  std::vector<state> teme = states;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const chain_instant c = chain_time(states[k].t, 0.0);
    mat3 c2t;
    eraC2t06a(c.tt1, c.tt2, c.ut11, c.ut12, 0.0, 0.0, c2t);
    mat3 w;
    eraPom00(0.0, 0.0, eraSp00(c.tt1, c.tt2), w);
    const double g = eraGmst82(c.ut11, c.ut12);
    for (int part = 0; part < 2; ++part) {
      const double* in = part == 0 ? states[k].r_km : states[k].v_km_s;
      double* out = part == 0 ? teme[k].r_km : teme[k].v_km_s;
      double itrf[3], pef[3];
      mat_vec(c2t, in, itrf);
      mat_t_vec(w, itrf, pef);
      out[0] = std::cos(g) * pef[0] - std::sin(g) * pef[1];
      out[1] = std::sin(g) * pef[0] + std::cos(g) * pef[1];
      out[2] = pef[2];
    }
    // The velocity through C2T loses the Earth-rotation term that TEME keeps: add it back
    // (omega x r with GMST82's rate, in TEME, where the spin axis is z).
    const double omega = 7.292115146706979e-5;  // rad/s, GMST82's rate (eraGmst82 derivative)
    teme[k].v_km_s[0] -= omega * teme[k].r_km[1];
    teme[k].v_km_s[1] += omega * teme[k].r_km[0];
  }
  const std::string dir = temp_dir();
  write_text(dir + "/g.csv", csv_text(states));
  write_text(dir + "/t.csv", csv_text(teme));
  const auto a = track({"--ephemeris", dir + "/g.csv", "--frame", "itrf"});
  const auto b =
      track({"--ephemeris", dir + "/t.csv", "--ephemeris-frame", "teme", "--frame", "itrf"});
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  const table ta = parse_csv(a.out), tb = parse_csv(b.out);
  REQUIRE(ta.rows.size() == states.size());
  REQUIRE(tb.rows.size() == states.size());
  double worst_r = 0, worst_B = 0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    for (const char* col : {"x_itrf_km", "y_itrf_km", "z_itrf_km"})
      worst_r = std::max(worst_r, std::fabs(ta.at(k, col) - tb.at(k, col)));
    for (const char* col : {"Bx_ITRF_T", "By_ITRF_T", "Bz_ITRF_T"})
      worst_B = std::max(worst_B, std::fabs(ta.at(k, col) - tb.at(k, col)));
  }
  std::printf("TEME input vs GCRF input: worst %.3g km, %.3g T\n", worst_r, worst_B);
  CHECK(worst_r <= 1e-4);
  CHECK(worst_B <= 1e-12);
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace test_dipole_track
