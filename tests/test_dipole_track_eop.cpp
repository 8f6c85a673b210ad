// dipole-track --eop, tested as a tool: along a GCRF ephemeris across the 2016-12-31 leap second
// and in 2026, each epoch's row with --eop equals the row of a run at that epoch alone with the
// instant's interpolated values passed as constants (--dut1, --xp-arcsec, --yp-arcsec; the
// values from the core's series, which test_eop_reader checks against astropy), plus the
// effect of dX, dY, computed here with ERFA's CIO chain (eraXys06a + dX, dY, eraC2ixys,
// eraC2tcio); and the refusals: a time outside the series, a malformed file, --eop with a
// constant, each exit 2 with one line and no output file.
#include <erfa.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dipole/eop_series.hpp"
#include "dipole/instant.hpp"
#include "dipole/io/eop_reader.hpp"
#include "dipole/io/strict_number.hpp"
#include "support/catch.hpp"
#include "support/csv_table.hpp"
#include "support/run_process.hpp"
#include "support/temp_file.hpp"
#include "support/text_file.hpp"

#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif

namespace test_dipole_track_eop {

namespace {

const std::string finals_2000a = std::string(DIPOLE_TEST_DATA_DIR) + "/finals2000A_1992_2027.all";

// A circular orbit (r = 6798 km, i = 51.6 deg, 92.5 min) in GCRF at the given UTC epochs; the
// states only need to be smooth and orbit-like: both runs read the same ones.
struct epoch_state {
  std::string utc;
  double r_km[3], v_km_s[3];
};
std::vector<epoch_state> orbit(const std::vector<std::string>& utc) {
  const double r = 6798.0, n = 2.0 * M_PI / 5550.0, inc = 51.6 * M_PI / 180.0;
  std::vector<epoch_state> out;
  dipole::tai_instant t0;
  REQUIRE(dipole::parse_instant(utc[0], dipole::time_scale::utc, {}, t0).ok());
  for (const std::string& u : utc) {
    dipole::tai_instant t;
    REQUIRE(dipole::parse_instant(u, dipole::time_scale::utc, {}, t).ok());
    const double a = n * dipole::seconds_between(t0, t);
    epoch_state s{
        u,
        {r * std::cos(a), r * std::sin(a) * std::cos(inc), r * std::sin(a) * std::sin(inc)},
        {-r * n * std::sin(a), r * n * std::cos(a) * std::cos(inc),
         r * n * std::cos(a) * std::sin(inc)}};
    out.push_back(s);
  }
  return out;
}

std::string ephemeris_csv(const std::vector<epoch_state>& states) {
  std::string text = "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n";
  for (const epoch_state& s : states) {
    text += s.utc;
    for (double c : s.r_km) text += "," + dipole::io::shortest(c);
    for (double c : s.v_km_s) text += "," + dipole::io::shortest(c);
    text += "\n";
  }
  return text;
}

dipole::test::process_result track(const std::vector<std::string>& args) {
  return dipole::test::run_process(DIPOLE_TRACK_EXE, args);
}

// ERFA's GCRS -> ITRS with the CIP offsets added (the SOFA route for dX, dY), UTC and dUT1 in.
void erfa_c2t(const std::string& utc, double dut1_s, double xp, double yp, double dx, double dy,
              double c2t[3][3]) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  double s = 0;
  REQUIRE(std::sscanf(utc.c_str(), "%d-%d-%dT%d:%d:%lfZ", &y, &mo, &d, &h, &mi, &s) == 6);
  double u1 = 0, u2 = 0, a1 = 0, a2 = 0, t1 = 0, t2 = 0, b1 = 0, b2 = 0;
  REQUIRE(eraDtf2d("UTC", y, mo, d, h, mi, s, &u1, &u2) == 0);
  eraUtctai(u1, u2, &a1, &a2);
  eraTaitt(a1, a2, &t1, &t2);
  eraUtcut1(u1, u2, dut1_s, &b1, &b2);
  double x = 0, yy = 0, sc = 0, rc2i[3][3], rpom[3][3];
  eraXys06a(t1, t2, &x, &yy, &sc);
  eraC2ixys(x + dx, yy + dy, sc, rc2i);
  eraPom00(xp, yp, eraSp00(t1, t2), rpom);
  eraC2tcio(rc2i, eraEra00(b1, b2), rpom, c2t);
}

struct row_values {
  double r_km[3], B_T[3];
};
row_values row_of(const dipole::test::table& t, std::size_t k, const char* frame_tag) {
  row_values v{};
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    v.r_km[i] = t.at(k, std::string(axes[i]) + "_itrf_km");
    v.B_T[i] = t.at(k, "B" + std::string(axes[i]) + "_" + frame_tag + "_T");
  }
  return v;
}

// Runs the chain for `epochs` with the EOP file `eop` (dX, dY read or not) and checks each row.
void check_chain(const std::vector<std::string>& epochs, const std::string& eop, bool dxdy) {
  dipole::test::temp_file eph("eop-eph");
  dipole::test::write_text(eph.path, ephemeris_csv(orbit(epochs)));
  dipole::io::eop_table table;
  std::string why;
  REQUIRE(dipole::io::read_eop_file(eop, table, why));
  for (const char* frame : {"itrf", "gcrf"}) {
    const char* tag = std::string(frame) == "itrf" ? "ITRF" : "GCRF";
    const auto with = track({"--ephemeris", eph.path, "--frame", frame, "--eop", eop});
    INFO(with.err);
    REQUIRE(with.status == 0);
    const dipole::test::table rows = dipole::test::parse_csv(with.out);
    REQUIRE(rows.rows.size() == epochs.size());
    const std::vector<epoch_state> states = orbit(epochs);
    for (std::size_t k = 0; k < epochs.size(); ++k) {
      dipole::tai_instant t;
      REQUIRE(dipole::parse_instant(epochs[k], dipole::time_scale::utc, {}, t).ok());
      const auto v = dipole::eop_values_at(table.series(), t);
      REQUIRE(v.ok());
      const double xp_as = v.value.pm.xp_rad / dipole::rad_per_arcsec;
      const double yp_as = v.value.pm.yp_rad / dipole::rad_per_arcsec;
      const auto alone =
          track({"--ephemeris", eph.path, "--frame", frame, "--start", epochs[k], "--stop",
                 epochs[k], "--dut1", dipole::io::shortest(v.value.dut1_s), "--xp-arcsec",
                 dipole::io::shortest(xp_as), "--yp-arcsec", dipole::io::shortest(yp_as)});
      INFO(epochs[k] << " " << alone.err);
      REQUIRE(alone.status == 0);
      const dipole::test::table one = dipole::test::parse_csv(alone.out);
      REQUIRE(one.rows.size() == 1);
      CHECK(one.rows[0][0] == rows.rows[k][0]);  // the same utc
      const row_values a = row_of(rows, k, tag), b = row_of(one, 0, tag);
      // The dX, dY effect on the position, from ERFA: (C(dX, dY) - C(0)) r_GCRF.
      double with_d[3][3], without_d[3][3];
      const double dx = dxdy ? v.value.dxy.dx_rad : 0.0, dy = dxdy ? v.value.dxy.dy_rad : 0.0;
      erfa_c2t(epochs[k], v.value.dut1_s, v.value.pm.xp_rad, v.value.pm.yp_rad, dx, dy, with_d);
      erfa_c2t(epochs[k], v.value.dut1_s, v.value.pm.xp_rad, v.value.pm.yp_rad, 0, 0, without_d);
      double moved_m = 0, miss_m = 0;
      for (int i = 0; i < 3; ++i) {
        double e = 0;
        for (int j = 0; j < 3; ++j) e += (with_d[i][j] - without_d[i][j]) * states[k].r_km[j];
        const double got = a.r_km[i] - b.r_km[i];
        miss_m = std::hypot(miss_m, (got - e) * 1000.0);
        moved_m = std::hypot(moved_m, e * 1000.0);
      }
      // The offsets do move it (0.02-0.3 mas here: 0.7-10 mm), far more than the bound below.
      if (dxdy) CHECK(moved_m > 1e-4);
      // The bound is 1 mm; what can differ is far less: the rows' printing (shortest
      // round trip, exact), the constants' decimal text (< 1e-15 relative: 7e-9 m), and ERFA's
      // effect of the offsets against ours (6e-16 rad, test_earth_orientation_erfa: 4e-9 m).
      // 1e-6 m is a hundred times that.
      CHECK(miss_m <= 1e-6);
      // The field: the same where there are no offsets (1e-4 nT, the bound); with
      // them, the position moved by moved_m changes B by at most its gradient, below
      // 3 |B| / r (a dipole's, 0.03 nT/m here), plus for GCRF components the rotation by
      // |dXY| of B (< 3e-5 nT).
      double dB = 0, B = 0;
      for (int i = 0; i < 3; ++i)
        dB = std::hypot(dB, a.B_T[i] - b.B_T[i]), B = std::hypot(B, a.B_T[i]);
      const double r_m = 6798e3;
      const double allowed_T =
          1e-13 + (dxdy ? 3.0 * B / r_m * moved_m + std::hypot(dx, dy) * B : 0.0);
      CHECK(dB <= allowed_T);
    }
  }
}

const std::vector<std::string> leap_epochs = {
    "2016-12-31T06:00:00Z",     "2016-12-31T23:59:59.5Z", "2016-12-31T23:59:60Z",
    "2016-12-31T23:59:60.75Z",  "2017-01-01T00:00:00Z",   "2017-01-01T00:00:00.25Z",
    "2017-01-01T13:17:00.125Z",
};
const std::vector<std::string> epochs_2026 = {"2026-06-01T00:00:00Z", "2026-06-01T07:31:12.5Z",
                                              "2026-06-01T19:00:00Z"};

}  // namespace

TEST_CASE("dipole-track --eop: each row is the run with that instant's values as constants",
          "[track][eop]") {
  // The file named without 2000A: columns 98-125 are not read (no dX, dY): the same rows.
  dipole::test::temp_file plain("finals");
  dipole::test::write_text(plain.path, dipole::test::slurp(finals_2000a));
  check_chain(leap_epochs, plain.path, false);
  check_chain(epochs_2026, plain.path, false);
}

TEST_CASE("dipole-track --eop with dX, dY: the rows move by ERFA's effect of the offsets",
          "[track][eop][erfa]") {
  check_chain(leap_epochs, finals_2000a, true);
  check_chain(epochs_2026, finals_2000a, true);
}

TEST_CASE("dipole-track --eop: refusals (exit 2, one line, no output file)", "[track][eop]") {
  dipole::test::temp_file eph("eop-eph");
  dipole::test::write_text(eph.path,
                           ephemeris_csv(orbit({"2027-01-31T00:00:00Z", "2027-01-31T00:00:01Z"})));
  dipole::test::temp_file bad("eop-bad");
  std::string text = dipole::test::slurp(finals_2000a);
  text[16] = 'X';  // line 1, column 17: the polar-motion flag
  dipole::test::write_text(bad.path, text);
  const std::string out_path = eph.path + ".out";
  struct refusal {
    std::vector<std::string> args;
    std::string said;
  };
  const refusal cases[] = {
      {{"--eop", finals_2000a},
       "the time 2027-01-31T00:00:01.000000Z is outside its Earth-orientation series, MJD 48622 "
       "to 61436 (1992-01-01 to 2027-01-31); allowed: times within the file's days"},
      {{"--eop", bad.path}, bad.path + " line 1 column 17: the polar-motion flag 'X' is refused"},
      {{"--eop", finals_2000a, "--yp-arcsec", "0.1"},
       "--eop and --yp-arcsec are exclusive; allowed: the file's values or the constants"},
      {{"--eop", eph.path + ".missing"}, eph.path + ".missing: cannot open"},
  };
  for (const refusal& c : cases) {
    std::vector<std::string> args = {"--ephemeris", eph.path, "--output", out_path};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = track(args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.said) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    struct stat st;
    CHECK(stat(out_path.c_str(), &st) != 0);
  }
  // The last day's own midnight is inside; its values are predictions, and a note says so.
  const auto last =
      track({"--ephemeris", eph.path, "--stop", "2027-01-31T00:00:00Z", "--eop", finals_2000a});
  CHECK(last.status == 0);
  CHECK(last.err == "dipole-track: note: --eop " + finals_2000a +
                        ": the last samples use predicted values (flag P)\n");
  // 2026-06: final values, no note.
  dipole::test::temp_file june("eop-eph");
  dipole::test::write_text(june.path, ephemeris_csv(orbit(epochs_2026)));
  const auto final_values = track({"--ephemeris", june.path, "--eop", finals_2000a});
  CHECK(final_values.status == 0);
  CHECK(final_values.err.empty());
}

TEST_CASE("dipole-track: a time after the leap-second table's expiry warns, naming it",
          "[track][leap_seconds]") {
  // The built-in table's expiry: 2027-06-28 (IERS Bulletin C 72, Leap_Second.dat).
  dipole::test::temp_file before("eop-eph"), after("eop-eph");
  dipole::test::write_text(before.path,
                           ephemeris_csv(orbit({"2027-06-27T00:00:00Z", "2027-06-27T23:59:59Z"})));
  dipole::test::write_text(after.path,
                           ephemeris_csv(orbit({"2027-06-27T23:59:59Z", "2027-07-01T00:00:00Z"})));
  const auto quiet = track({"--ephemeris", before.path});
  CHECK(quiet.status == 0);
  CHECK(quiet.err.empty());
  const auto warned = track({"--ephemeris", after.path});
  CHECK(warned.status == 0);
  CHECK(warned.err ==
        "dipole-track: warning: 2027-07-01 is on or after 2027-06-28, the expiry of the "
        "leap-second table: a leap second announced since is not applied\n");
  CHECK(std::count(warned.out.begin(), warned.out.end(), '\n') == 3);  // the rows all the same
}

TEST_CASE("dipole-track --gp --all --eop: each set's rows are its --norad run's with --eop",
          "[track][eop]") {
  const std::string gp = std::string(DIPOLE_TEST_DATA_DIR) + "/gp_omm.csv";
  const std::vector<std::string> grid = {"--start", "2026-07-20T00:00:00Z",
                                         "--stop",  "2026-07-20T00:10:00Z",
                                         "--step",  "120",
                                         "--eop",   finals_2000a};
  std::vector<std::string> all = {"--gp", gp, "--all"};
  all.insert(all.end(), grid.begin(), grid.end());
  const auto every = track(all);
  INFO(every.err);
  REQUIRE(every.status == 0);
  std::vector<std::string> one = {"--gp", gp, "--norad", "69991"};
  one.insert(one.end(), grid.begin(), grid.end());
  const auto single = track(one);
  REQUIRE(single.status == 0);
  // The --all rows of 69991 without their first column are the --norad run's rows.
  std::string rows;
  for (const std::string& line : dipole::test::lines_of(every.out))
    if (line.rfind("69991,", 0) == 0) rows += line.substr(6) + "\n";
  const std::vector<std::string> single_lines = dipole::test::lines_of(single.out);
  std::string expected;
  for (std::size_t k = 1; k < single_lines.size(); ++k) expected += single_lines[k] + "\n";
  CHECK(rows == expected);
  CHECK_FALSE(rows.empty());
  // And with constants the rows differ (the series is used).
  std::vector<std::string> constants = {"--gp", gp, "--norad", "69991"};
  constants.insert(constants.end(), grid.begin(), grid.end() - 2);
  CHECK(track(constants).out != single.out);
  // A --stop beyond the series: exit 2, one line.
  all[all.size() - 5] = "2027-03-01T00:00:00Z";  // the --stop value
  all[all.size() - 3] = "86400";                 // the --step value
  const auto outside = track(all);
  CHECK(outside.status == 2);
  CHECK(outside.out.empty());
  CHECK(outside.err.find("the time 2027-03-01T00:00:00.000000Z is outside its "
                         "Earth-orientation series") != std::string::npos);
}

TEST_CASE("dipole-track --gp --all --eop: the span is checked at each set's own rows",
          "[track][eop]") {
  // The finals file ends at MJD 61436 (2027-01-31), its own midnight inside. The grid from
  // 2027-01-30T23:58:00 every 100 s: 23:58:00, 23:59:40, then 2027-01-31T00:01:20 (by hand).
  const std::string gp = std::string(DIPOLE_TEST_DATA_DIR) + "/gp_omm.csv";
  auto run = [&](const std::string& stop, const std::string& out_path) {
    return track({"--gp", gp, "--all", "--start", "2027-01-30T23:58:00Z", "--stop", stop, "--step",
                  "100", "--eop", finals_2000a, "--skip-failed", "--output", out_path});
  };
  dipole::test::temp_file out("eop-gp-all");
  // --stop 00:00:30 is past the series, but the last row, 23:59:40, is within it: accepted.
  const auto inside = run("2027-01-31T00:00:30Z", out.path);
  INFO(inside.err);
  REQUIRE(inside.status == 0);
  const std::vector<std::string> lines = dipole::test::lines_of(dipole::test::slurp(out.path));
  REQUIRE(lines.size() > 2);
  CHECK(lines.back().find(",2027-01-30T23:59:40.000000Z,") != std::string::npos);
  // --stop 00:01:30: the last row, 00:01:20, is past the series: refused, naming that row and
  // the set (the file's first, 69991), exit 2, one line, no output file.
  const std::string refused_path = out.path + ".refused";
  const auto outside = run("2027-01-31T00:01:30Z", refused_path);
  CHECK(outside.status == 2);
  CHECK(std::count(outside.err.begin(), outside.err.end(), '\n') == 1);
  CHECK(outside.err.find(gp + ": object 69991 (DIPOLE TEST LEO), its last row: --eop " +
                         finals_2000a +
                         ": the time 2027-01-31T00:01:20.000000Z is outside its "
                         "Earth-orientation series, MJD 48622 to 61436") != std::string::npos);
  struct stat st;
  CHECK(stat(refused_path.c_str(), &st) != 0);
  // And at the start: a first row before 1992-01-01, the series' first day.
  const auto early = track({"--gp", gp, "--all", "--start", "1991-12-31T23:59:00Z", "--stop",
                            "1992-01-01T00:01:00Z", "--step", "60", "--eop", finals_2000a});
  CHECK(early.status == 2);
  CHECK(early.err.find("object 69991 (DIPOLE TEST LEO), its first row: --eop " + finals_2000a +
                       ": the time 1991-12-31T23:59:00.000000Z is outside") != std::string::npos);
}

}  // namespace test_dipole_track_eop
