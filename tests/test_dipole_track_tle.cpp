// dipole-track --tle, tested as a tool: the TEME states of --states-only against the library's
// SGP4 and against python-sgp4 (states computed outside this project, tests/data); the field
// along the ISS against an independent chain (python-sgp4 TEME states, ERFA's GMST82 and polar
// motion to ITRF, GeographicLib's MagneticModel with IGRF-14, the decimal year from ERFA's
// calendar); the choice of a set by catalogue number (Alpha-5 too); a decaying set; bad input.
#include <erfa.h>
#include <sys/stat.h>
#include <unistd.h>

#include <dirent.h>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/MagneticModel.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "support/catch.hpp"
#include "support/csv_table.hpp"
#include "support/numbers.hpp"
#include "support/run_process.hpp"
#include "support/text_file.hpp"

#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif

namespace test_dipole_track_tle {

namespace {

using dipole::test::numbers::pi;
const std::string sets_path = DIPOLE_TEST_DATA_DIR "/tle_track_sets.tle";
const std::string decay_path = DIPOLE_TEST_DATA_DIR "/tle_track_decay.tle";

dipole::test::process_result track(const std::vector<std::string>& args) {
  return dipole::test::run_process(DIPOLE_TRACK_EXE, args);
}

using dipole::test::parse_csv;
using dipole::test::table;

using dipole::test::slurp;
using dipole::test::write_text;

std::string temp_dir() {
  char t[] = "/tmp/dipole_track_tle_XXXXXX";
  REQUIRE(mkdtemp(t) != nullptr);
  return t;
}

std::vector<std::string> entries_of(const std::string& dir) {
  std::vector<std::string> out;
  DIR* d = opendir(dir.c_str());
  REQUIRE(d != nullptr);
  while (const dirent* e = readdir(d))
    if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") out.push_back(e->d_name);
  closedir(d);
  return out;
}

// ---- the oracle's states (python-sgp4, tests/data/tle_track_states.csv) ---------------------

struct oracle_state {
  double tsince_min;
  int error;
  double r_km[3], v_km_s[3];
};

/// The rows of the oracle file for one catalogue number (as the TLE writes it).
std::vector<oracle_state> oracle(const std::string& catalogue) {
  std::ifstream in(DIPOLE_TEST_DATA_DIR "/tle_track_states.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);
  std::vector<oracle_state> out;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = dipole::test::csv_line_cells(line);
    REQUIRE(f.size() == 9);
    if (f[0] != catalogue) continue;
    oracle_state s{};
    s.tsince_min = std::strtod(f[1].c_str(), nullptr);
    s.error = std::atoi(f[2].c_str());
    for (int i = 0; i < 3; ++i) {
      s.r_km[i] = std::strtod(f[std::size_t(3 + i)].c_str(), nullptr);
      s.v_km_s[i] = std::strtod(f[std::size_t(6 + i)].c_str(), nullptr);
    }
    out.push_back(s);
  }
  REQUIRE(!out.empty());
  return out;
}

/// The element set numbered `catalogue` in a file, parsed by the library (its data lines).
dipole::tle library_set(const std::string& path, const std::string& catalogue) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  for (std::size_t k = 0; k + 1 < lines.size(); ++k)
    if (lines[k].rfind("1 " + catalogue, 0) == 0) {
      dipole::tle t;
      REQUIRE(dipole::parse_tle(lines[k], lines[k + 1], t).ok());
      return t;
    }
  FAIL("no set " << catalogue << " in " << path);
  return {};
}

const char* state_columns[6] = {"x_teme_km",    "y_teme_km",    "z_teme_km",
                                "vx_teme_km_s", "vy_teme_km_s", "vz_teme_km_s"};

/// The worst |tool - python-sgp4| [km, km/s] of a --states-only run against the oracle rows.
void check_states(const table& t, const std::vector<oracle_state>& want, double step_s,
                  double& worst_r, double& worst_v) {
  REQUIRE(t.rows.size() == want.size());
  worst_r = worst_v = 0;
  for (std::size_t k = 0; k < want.size(); ++k) {
    REQUIRE(want[k].error == 0);
    CHECK(t.at(k, "t_s") == double(k) * step_s);
    CHECK(want[k].tsince_min * 60.0 == double(k) * step_s);
    for (int i = 0; i < 3; ++i) {
      worst_r = std::max(worst_r, std::fabs(t.at(k, state_columns[i]) - want[k].r_km[i]));
      worst_v = std::max(worst_v, std::fabs(t.at(k, state_columns[3 + i]) - want[k].v_km_s[i]));
    }
  }
}

// ---- the independent chain: ERFA (time, GMST82, polar motion), GeographicLib (IGRF-14) ------

using mat3 = double[3][3];

/// The UTC two-part Julian date of a TLE epoch "YYDDD.DDDDDDDD" plus `seconds`, from ERFA's
/// calendar (the day fraction is of 86400 s, as SGP4's time).
void tle_utc(int year, int day_of_year, double day_fraction, double seconds, double& utc1,
             double& utc2) {
  double djm0, djm;
  REQUIRE(eraCal2jd(year, 1, 1, &djm0, &djm) == 0);
  utc1 = djm0 + djm + double(day_of_year - 1);
  utc2 = day_fraction + seconds / 86400.0;
}

/// year + (days since 1 January 0 h) / (days in the year), with the year's length from ERFA.
double decimal_year(double utc1, double utc2) {
  int y, m, d;
  double fd;
  REQUIRE(eraJd2cal(utc1, utc2, &y, &m, &d, &fd) == 0);
  double a0, a1, b0, b1;
  REQUIRE(eraCal2jd(y, 1, 1, &a0, &a1) == 0);
  REQUIRE(eraCal2jd(y + 1, 1, 1, &b0, &b1) == 0);
  return y + ((utc1 - (a0 + a1)) + utc2) / ((b0 + b1) - (a0 + a1));
}

struct chain_sample {
  double r_itrf_km[3];
  double itrf[3], ned[3], teme[3];  // B [nT]
};

/// TEME state -> ITRF (W R3(GMST82(UT1)) with ERFA) -> IGRF-14 (GeographicLib).
chain_sample chain(const GeographicLib::MagneticModel& mag, const oracle_state& s, double utc1,
                   double utc2, double dut1_s, double xp_arcsec, double yp_arcsec) {
  double tai1, tai2, tt1, tt2, ut11, ut12;
  REQUIRE(eraUtctai(utc1, utc2, &tai1, &tai2) == 0);
  REQUIRE(eraTaitt(tai1, tai2, &tt1, &tt2) == 0);
  REQUIRE(eraUtcut1(utc1, utc2, dut1_s, &ut11, &ut12) == 0);
  const double das2r = pi / 648000.0;  // radians per arcsecond
  mat3 w;
  eraPom00(xp_arcsec * das2r, yp_arcsec * das2r, eraSp00(tt1, tt2), w);
  const double g = eraGmst82(ut11, ut12);
  // PEF = R3(g) TEME, ITRF = W PEF.
  const double* r = s.r_km;
  const double pef[3] = {std::cos(g) * r[0] + std::sin(g) * r[1],
                         -std::sin(g) * r[0] + std::cos(g) * r[1], r[2]};
  chain_sample c{};
  double r_m[3];
  for (int i = 0; i < 3; ++i) {
    c.r_itrf_km[i] = w[i][0] * pef[0] + w[i][1] * pef[1] + w[i][2] * pef[2];
    r_m[i] = c.r_itrf_km[i] * 1000.0;
  }
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  double lat, lon, h;
  std::vector<double> M(9);
  earth.Reverse(r_m[0], r_m[1], r_m[2], lat, lon, h, M);
  double be, bn, bu;
  mag(decimal_year(utc1, utc2), lat, lon, h, be, bn, bu);
  c.ned[0] = bn, c.ned[1] = be, c.ned[2] = -bu;
  const double enu[3] = {be, bn, bu};
  for (int i = 0; i < 3; ++i)  // M: local east/north/up -> ECEF, row-major
    c.itrf[i] = M[std::size_t(3 * i)] * enu[0] + M[std::size_t(3 * i + 1)] * enu[1] +
                M[std::size_t(3 * i + 2)] * enu[2];
  double b_pef[3];
  for (int i = 0; i < 3; ++i)  // W^T
    b_pef[i] = w[0][i] * c.itrf[0] + w[1][i] * c.itrf[1] + w[2][i] * c.itrf[2];
  c.teme[0] = std::cos(g) * b_pef[0] - std::sin(g) * b_pef[1];
  c.teme[1] = std::sin(g) * b_pef[0] + std::cos(g) * b_pef[1];
  c.teme[2] = b_pef[2];
  return c;
}

const GeographicLib::MagneticModel& igrf14() {
  static const GeographicLib::MagneticModel m("igrf14", DIPOLE_TEST_DATA_DIR "/geographiclib");
  return m;
}

}  // namespace

TEST_CASE("dipole-track --tle --states-only: the library's SGP4 and python-sgp4", "[track][tle]") {
  const auto r = track({"--tle", sets_path, "--states-only", "--step", "600"});
  REQUIRE(r.status == 0);
  REQUIRE(r.err.empty());
  const table t = parse_csv(r.out);
  CHECK(r.out.substr(0, r.out.find('\n')) ==
        "utc,t_s,x_teme_km,y_teme_km,z_teme_km,vx_teme_km_s,vy_teme_km_s,vz_teme_km_s");
  // The first set (the ISS), from its epoch 08264.51782528 (0.51782528 d = 44740.104192 s) to a
  // day later inclusive.
  REQUIRE(t.rows.size() == 145u);
  CHECK(t.rows.front()[0] == "2008-09-20T12:25:40.104192Z");
  CHECK(t.rows.back()[0] == "2008-09-21T12:25:40.104192Z");

  // The library's own propagator, called directly at k * 600 s.
  const dipole::tle iss = library_set(sets_path, "25544");
  const dipole::sgp4 sat(iss);
  double worst_lib_r = 0, worst_lib_v = 0;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const dipole::sgp4_result s = sat.propagate_s(double(k) * 600.0);
    REQUIRE(s.ok());
    for (int i = 0; i < 3; ++i) {
      worst_lib_r = std::max(worst_lib_r,
                             std::fabs(t.at(k, state_columns[i]) - s.value.position_m[i] / 1000.0));
      worst_lib_v = std::max(
          worst_lib_v, std::fabs(t.at(k, state_columns[3 + i]) - s.value.velocity_m_s[i] / 1000.0));
    }
  }
  // The tool's time since epoch is the UTC day count from the exact epoch to the sample (whole
  // seconds exact, the grid time's fraction rounded once), against k * 600 s rounded once:
  // within 2.5e-11 s; at 7.7 km/s, 2e-10 km.
  CHECK(worst_lib_r <= 2e-10);
  CHECK(worst_lib_v <= 1e-12);  // 2.5e-11 s at 9e-3 km/s^2, and the km/s value's ulp (1e-15)
  double worst_r = 0, worst_v = 0;
  check_states(t, oracle("25544"), 600.0, worst_r, worst_v);
  std::printf(
      "--states-only vs the library's SGP4: %.3g km, %.3g km/s; vs python-sgp4: %.3g km, "
      "%.3g km/s\n",
      worst_lib_r, worst_lib_v, worst_r, worst_v);
  // python-sgp4 and this SGP4 are the same equations in another operation order: the measured
  // worst is 1e-11 km; 1e-9 km is 100x that and still a millionth of the 1.2e-7 km to which
  // both reproduce Vallado's verification listing.
  CHECK(worst_r <= 1e-9);
  CHECK(worst_v <= 1e-12);

  // --format npy: the same columns as fields, one 64-byte record (datetime64 + 7 float64) a row;
  // the values themselves are the CSV's (track_npy_against_csv checks the writer).
  const auto npy = track({"--tle", sets_path, "--states-only", "--step", "600", "--format", "npy"});
  REQUIRE(npy.status == 0);
  REQUIRE(npy.out.size() > 10u);
  CHECK(npy.out.compare(0, 6, "\x93NUMPY") == 0);
  const std::size_t header_bytes =
      10 + std::size_t((unsigned char)npy.out[8]) + 256 * std::size_t((unsigned char)npy.out[9]);
  CHECK(npy.out.find("('x_teme_km', '<f8')") < header_bytes);
  CHECK(npy.out.find("('vz_teme_km_s', '<f8')") < header_bytes);
  CHECK(npy.out.size() - header_bytes == 145u * 64u);
}

TEST_CASE("dipole-track --tle --norad: the set with that catalogue number, Alpha-5 too",
          "[track][tle]") {
  const std::vector<std::string> base = {"--tle", sets_path, "--states-only", "--step", "3600"};
  auto run = [&](const std::string& id) {
    std::vector<std::string> a = base;
    a.push_back("--norad");
    a.push_back(id);
    return track(a);
  };
  for (const auto& c : {std::pair<std::string, std::string>{"5", "00005"}, {"B6251", "B6251"}}) {
    INFO("--norad " << c.first);
    const auto r = run(c.first);
    REQUIRE(r.status == 0);
    REQUIRE(r.err.empty());
    double worst_r = 0, worst_v = 0;
    check_states(parse_csv(r.out), oracle(c.second), 3600.0, worst_r, worst_v);
    std::printf("--norad %s vs python-sgp4: %.3g km, %.3g km/s\n", c.first.c_str(), worst_r,
                worst_v);
    CHECK(worst_r <= 1e-9);  // as for the ISS above (Vanguard's orbit is larger: 1e-11 km)
    CHECK(worst_v <= 1e-12);
  }
  // The same set however the number is written.
  CHECK(run("00005").out == run("5").out);
  CHECK(run("116251").out == run("B6251").out);  // B = 11: B6251 is 116251
  CHECK(run("25544").out == track({"--tle", sets_path, "--states-only", "--step", "3600"}).out);
  // The 3-line ISS and the two-line Vanguard differ: the choice is real.
  CHECK(run("5").out != run("25544").out);

  // A number not in the file: named, with those present.
  const auto missing = run("12345");
  CHECK(missing.status == 2);
  CHECK(missing.out.empty());
  CHECK(missing.err.find("12345") != std::string::npos);
  CHECK(missing.err.find("holds 3 (25544, 00005, B6251)") != std::string::npos);
  // Not a catalogue number: I and O are not Alpha-5 letters; above nine digits.
  for (const std::string bad : {"I0001", "O0001", "1000000000", "25544x", "-5", "a0005"}) {
    INFO("--norad " << bad);
    const auto r = run(bad);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("--norad: '" + bad + "' is not a catalogue number") != std::string::npos);
  }
}

TEST_CASE("dipole-track --tle: the defaults (epoch, a day, 10 s) and the field's columns",
          "[track][tle]") {
  const auto r = track({"--tle", sets_path, "--frame", "teme"});
  REQUIRE(r.status == 0);
  REQUIRE(r.err.empty());
  const table t = parse_csv(r.out);
  CHECK(t.names.size() == 12u);
  CHECK(t.names[8] == "Bx_TEME_T");
  REQUIRE(t.rows.size() == 8641u);  // 0, 10, ..., 86400 s
  CHECK(t.rows.front()[0] == "2008-09-20T12:25:40.104192Z");
  CHECK(t.rows.back()[0] == "2008-09-21T12:25:40.104192Z");
  CHECK(t.at(8640, "t_s") == 86400.0);
  // --start and --stop move the grid; the default stop is a day after --start.
  const auto shifted = track(
      {"--tle", sets_path, "--states-only", "--step", "43200", "--start", "2008-09-25T00:00:00Z"});
  REQUIRE(shifted.status == 0);
  const table s = parse_csv(shifted.out);
  REQUIRE(s.rows.size() == 3u);
  CHECK(s.rows[0][0] == "2008-09-25T00:00:00.000000Z");
  CHECK(s.rows[2][0] == "2008-09-26T00:00:00.000000Z");
}

TEST_CASE("dipole-track --tle: the ISS's field against python-sgp4 + ERFA + GeographicLib",
          "[track][tle][chain]") {
  const std::vector<oracle_state> states = oracle("25544");
  const double dut1 = 0.1234, xp = 0.12, yp = 0.34;
  struct frame_case {
    const char* name;
    const char* columns[3];
  };
  const frame_case frames[] = {{"itrf", {"Bx_ITRF_T", "By_ITRF_T", "Bz_ITRF_T"}},
                               {"ned", {"BN_T", "BE_T", "BD_T"}},
                               {"teme", {"Bx_TEME_T", "By_TEME_T", "Bz_TEME_T"}}};
  std::vector<chain_sample> want;
  for (const oracle_state& s : states) {
    double utc1, utc2;
    tle_utc(2008, 264, 0.51782528, s.tsince_min * 60.0, utc1, utc2);
    want.push_back(chain(igrf14(), s, utc1, utc2, dut1, xp, yp));
  }
  for (const frame_case& fc : frames) {
    INFO("--frame " << fc.name);
    const auto r = track({"--tle", sets_path, "--step", "600", "--frame", fc.name, "--dut1",
                          "0.1234", "--xp-arcsec", "0.12", "--yp-arcsec", "0.34"});
    REQUIRE(r.status == 0);
    REQUIRE(r.err.empty());
    const table t = parse_csv(r.out);
    REQUIRE(t.rows.size() == states.size());
    double worst_nT = 0, worst_km = 0;
    for (std::size_t k = 0; k < states.size(); ++k) {
      const double* w = fc.name[0] == 'i'   ? want[k].itrf
                        : fc.name[0] == 'n' ? want[k].ned
                                            : want[k].teme;
      for (int i = 0; i < 3; ++i) {
        worst_nT = std::max(worst_nT, std::fabs(t.at(k, fc.columns[i]) * 1e9 - w[i]));
        const char* pos[3] = {"x_itrf_km", "y_itrf_km", "z_itrf_km"};
        worst_km = std::max(worst_km, std::fabs(t.at(k, pos[i]) - want[k].r_itrf_km[i]));
      }
    }
    std::printf(
        "dipole-track --tle (ISS) vs python-sgp4 + ERFA + GeographicLib, frame %s: "
        "worst %.3g nT, ITRF position %.3g km\n",
        fc.name, worst_nT, worst_km);
    // The field (the target was 1e-3 nT; measured 2e-9 nT): the states' 1e-9 km bound at the
    // field's gradient, 3|B|/r < 0.03 nT/m, gives 3e-8 nT; GMST82 is the same polynomial in
    // both (1e-15 rad at 7000 km: 7e-9 m), and the two IGRF-14 sums differ by rounding only
    // (1e-15 of 6e4 nT). 1e-7 nT is that bound with a factor 3 for the sums.
    CHECK(worst_nT <= 1e-7);
    // Positions: the states' 1e-9 km bound, and GMST82's rounding, 7e-12 km.
    CHECK(worst_km <= 2e-9);
  }
}

TEST_CASE("dipole-track --tle: a set that decays stops the run, naming the time and the error",
          "[track][tle]") {
  const std::vector<oracle_state> fail = oracle("28872");
  REQUIRE(fail.size() == 1u);
  REQUIRE(fail[0].error == 6);  // python-sgp4: decayed
  // The time: epoch 05333.02012661 is 2005-11-29 + 2012661 x 864 us = 00:28:58.939104, plus the
  // oracle's minutes (whole minutes on the 60 s grid).
  auto text_at = [](long us) {  // microseconds into 2005-11-29 UTC
    char buf[64];
    std::snprintf(buf, sizeof buf, "2005-11-29T%02ld:%02ld:%02ld.%06ldZ", us / 3600000000L,
                  us / 60000000L % 60, us / 1000000L % 60, us % 1000000L);
    return std::string(buf);
  };
  const long fail_us = 2012661L * 864L + long(fail[0].tsince_min * 60.0) * 1000000L;
  const std::string when = text_at(fail_us);
  const std::string dir = temp_dir();
  const std::string out = dir + "/field.csv";
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, std::vector<std::string>{"--states-only"}}) {
    std::vector<std::string> args = {"--tle", decay_path, "--step", "60", "-o", out};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = track(args);
    CHECK(r.status == 2);
    INFO(r.err);
    CHECK(r.err.find("SGP4 fails at " + when) != std::string::npos);
    CHECK(r.err.find("satellite has decayed") != std::string::npos);
    CHECK(r.err.find("SGP4 error 6") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(entries_of(dir).empty());  // no output file, no temporary left
  }
  // To standard output: nothing written either (every time is propagated first).
  const auto r = track({"--tle", decay_path, "--step", "60"});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  // Up to the last good minute, the run succeeds.
  const auto ok = track({"--tle", decay_path, "--step", "60", "--stop",
                         text_at(fail_us - 60000000L), "--states-only"});
  CHECK(ok.status == 0);
  CHECK(parse_csv(ok.out).rows.size() == std::size_t(fail[0].tsince_min));
  rmdir(dir.c_str());
}

TEST_CASE("dipole-track --tle across the 2005-12-31 leap second: UTC days, as python-sgp4",
          "[track][tle]") {
  // The oracle: python-sgp4's states of a made-up set with epoch 2005-12-31 12:00 UTC
  // (tests/data/gen_gp_leap_second.py); its two TLE lines head the file after "# ".
  std::ifstream in(DIPOLE_TEST_DATA_DIR "/gp_leap_second_states.csv");
  REQUIRE(in);
  std::string line1, line2, line;
  REQUIRE(std::getline(in, line1));
  REQUIRE(std::getline(in, line2));
  REQUIRE(std::getline(in, line));  // header
  struct expected {
    dipole::tai_instant at;
    double state[6];
    bool seen = false;
  };
  auto instant = [](const std::string& text) {
    dipole::tai_instant t;
    REQUIRE(dipole::parse_instant(text, dipole::time_scale::utc, {true, false}, t).ok());
    return t;
  };
  std::vector<expected> want;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = dipole::test::csv_line_cells(line);
    REQUIRE(f.size() == 9);
    expected e{instant(f[0]), {}, false};
    for (int i = 0; i < 6; ++i) e.state[i] = std::strtod(f[std::size_t(3 + i)].c_str(), nullptr);
    want.push_back(e);
  }
  REQUIRE(want.size() == 10u);
  const std::string dir = temp_dir();
  const std::string path = dir + "/leap.tle";
  write_text(path, line1.substr(2) + "\n" + line2.substr(2) + "\n");
  // Grids in SI seconds from --start: the epoch and 18:00; half seconds through the leap second
  // (23:59:59 to 00:00:01, 23:59:60.5 among them); half-hours of the day after.
  const std::vector<std::vector<std::string>> grids = {
      {"--start", "2005-12-31T12:00:00Z", "--stop", "2005-12-31T18:00:00Z", "--step", "21600"},
      {"--start", "2005-12-31T23:59:59Z", "--stop", "2006-01-01T00:00:01Z", "--step", "0.5"},
      {"--start", "2006-01-01T00:00:00Z", "--stop", "2006-01-02T12:00:00Z", "--step", "1800"}};
  double worst_r = 0, worst_v = 0;
  for (const std::vector<std::string>& grid : grids) {
    std::vector<std::string> args = {"--tle", path, "--states-only"};
    args.insert(args.end(), grid.begin(), grid.end());
    const auto r = track(args);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const table t = parse_csv(r.out);
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
      const dipole::tai_instant at = instant(t.rows[k][0]);
      for (expected& e : want) {
        if (e.at.s != at.s || e.at.ps != at.ps) continue;
        e.seen = true;
        for (int i = 0; i < 3; ++i) {
          worst_r = std::max(worst_r, std::fabs(t.at(k, state_columns[i]) - e.state[i]));
          worst_v = std::max(worst_v, std::fabs(t.at(k, state_columns[3 + i]) - e.state[3 + i]));
        }
      }
    }
  }
  for (const expected& e : want) CHECK(e.seen);
  // As the --states-only test's bounds (rounding of two implementations of the same equations);
  // counting the leap second as SGP4 time would move this LEO by 7.7 km after it.
  CHECK(worst_r <= 1e-9);
  CHECK(worst_v <= 1e-12);
  std::remove(path.c_str());
  rmdir(dir.c_str());
}

TEST_CASE("dipole-track --tle: an SGP4-XP set (ephemeris type 4) is refused by name",
          "[track][tle]") {
  const std::string dir = temp_dir();
  const std::string path = dir + "/xp.tle";
  // The ISS's set with column 63 rewritten to 4, its checksum 7 -> 1 (4 more, modulo 10).
  write_text(path,
             "ISS (ZARYA)\n"
             "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 4  2921\n"
             "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537\n");
  const auto r = track({"--tle", path, "--states-only"});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  INFO(r.err);
  CHECK(r.err.find(path + " line 2: EPHEMERIS_TYPE 4 is SGP4-XP") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  std::remove(path.c_str());
  rmdir(dir.c_str());
}

TEST_CASE("dipole-track --tle: bad files and bad flags, one line each, exit 2", "[track][tle]") {
  const std::string dir = temp_dir();
  const std::string text = slurp(sets_path);
  auto lines_of = [](const std::string& s) {
    std::vector<std::string> v;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  };
  const std::vector<std::string> lines = lines_of(text);
  REQUIRE(lines.size() == 9u);
  auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& l : v) s += l + "\n";
    return s;
  };
  auto expect_error = [&](const std::vector<std::string>& args, const std::string& part) {
    INFO(part);
    const auto r = track(args);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    INFO(r.err);
    CHECK(r.err.find(part) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  };
  struct file_case {
    std::size_t line;  // 0-based line of the file to change
    std::string replacement;
    std::string message;
  };
  std::string b6251_2 = lines[8];
  b6251_2[68] = char('0' + (b6251_2[68] - '0' + 1) % 10);
  // Vanguard's line 2: a letter for the 0 of the mean motion "10.824..." (a 0 adds nothing to
  // the checksum, so the checksum still holds and the parser reaches the number).
  std::string letter = lines[5];
  const std::size_t zero = letter.find(" 10.824") + 2;
  REQUIRE(letter[zero] == '0');
  letter[zero] = 'x';
  std::string alpha = lines[7];  // I is not an Alpha-5 letter (the checksum is not reached)
  alpha[2] = 'I';
  std::string old = lines[1];  // the ISS's epoch year 08 -> 71: 1971 (the digit sum is kept)
  old.replace(18, 2, "71");
  const file_case cases[] = {
      {1, old, "line 2: the epoch year 1971 is before 1972"},
      {8, b6251_2, "line 9, column 69: checksum does not match"},
      {5, letter,
       "line 6, column " + std::to_string(zero + 1) + ": a letter where a number is required"},
      {7, alpha, "line 8, column 3: Alpha-5 catalogue letter must be A-Z without I and O"},
      {2, lines[2].substr(0, 60), "line 3: line is not 69 characters long"},
  };
  for (const file_case& c : cases) {
    std::vector<std::string> v = lines;
    v[c.line] = c.replacement;
    const std::string path = dir + "/bad.tle";
    write_text(path, joined(v));
    // Every set is checked, so a fault in a later set stops a run that chose an earlier one.
    expect_error({"--tle", path}, path + " " + c.message);
  }
  {
    std::vector<std::string> v(lines.begin(), lines.begin() + 8);  // the last set cut short
    write_text(dir + "/short.tle", joined(v));
    expect_error({"--tle", dir + "/short.tle"}, "the element set from line 7 ends early");
  }
  write_text(dir + "/empty.tle", "\n\n");
  expect_error({"--tle", dir + "/empty.tle"}, "no element set");
  expect_error({"--tle", dir + "/absent.tle"}, dir + "/absent.tle: cannot open");
  std::remove((dir + "/bad.tle").c_str());
  std::remove((dir + "/short.tle").c_str());
  std::remove((dir + "/empty.tle").c_str());
  rmdir(dir.c_str());

  // Flags.
  expect_error({"--tle", sets_path, "--ephemeris", "x.csv"}, "--ephemeris and --tle are exclusive");
  expect_error({"--tle", sets_path, "--oem", "x.oem"}, "--oem and --tle are exclusive");
  expect_error({"--norad", "5"},
               "give one of --ephemeris FILE, --oem FILE, --tle FILE or --gp FILE");
  expect_error({"--ephemeris", "x.csv", "--norad", "5"}, "--norad applies to --tle");
  expect_error({"--oem", "x.oem", "--states-only"}, "--states-only applies to --tle");
  expect_error({"--tle", sets_path, "--ephemeris-frame", "teme"},
               "--ephemeris-frame applies to --ephemeris");
  for (const std::string f :
       {"--frame", "--model", "--max-degree", "--dut1", "--xp-arcsec", "--yp-arcsec", "--rate"}) {
    std::vector<std::string> args = {"--tle", sets_path, "--states-only", f};
    if (f == "--frame") args.push_back("teme");
    if (f == "--model") args.push_back("igrf");
    if (f == "--max-degree") args.push_back("5");
    if (f == "--dut1" || f == "--xp-arcsec" || f == "--yp-arcsec") args.push_back("0.1");
    expect_error(args, f + " applies to the field; --states-only writes TEME states only");
  }
  expect_error({"--tle", sets_path, "--stop", "2008-09-20T00:00:00Z"}, "--stop is before --start");
  expect_error({"--tle", sets_path, "--step", "0"}, "--step");
}

}  // namespace test_dipole_track_tle
