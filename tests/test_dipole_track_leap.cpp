// dipole-track --leap-seconds, tested as a tool: a leap-second file with a fictitious leap
// second at the end of 2027-06-30 (tests/data/leap-seconds_fictitious_2027.list, written by
// gen_leap_seconds_list.py) gives the track across it a 23:59:60 row, t_s steps by exactly the
// step across it, and the decimal year (seen in the field of a fixed ITRF position, which
// depends on nothing else) follows that table; the same run with the built-in table has no such
// row and warns after its expiry. The expected rows are derived here by hand: the UTC labels
// and t_s from the tables' definitions, the decimal years from the library's convention
// (year + (whole days since 1 January + seconds / day length) / days in the year) with the
// day lengths written out, and the field at those years from IGRF-14 itself. Also: the loaded
// table's expiry, the ephemeris's own 23:59:60, and the refusals (exit 2, one line, no output).
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dipole/igrf_series.hpp"
#include "support/catch.hpp"
#include "support/csv_table.hpp"
#include "support/run_process.hpp"
#include "support/temp_file.hpp"
#include "support/text_file.hpp"

#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif

namespace test_dipole_track_leap {

namespace {

const std::string fictitious =
    std::string(DIPOLE_TEST_DATA_DIR) + "/leap-seconds_fictitious_2027.list";

dipole::test::process_result track(const std::vector<std::string>& args) {
  return dipole::test::run_process(DIPOLE_TRACK_EXE, args);
}

// A satellite held at a fixed ITRF point (6778 km on the x axis, at rest): its ITRF position is
// the same at every row (the Hermite of two equal states, zero velocities), so the field there
// changes only with the decimal year (IGRF-14's secular variation, about 2.5e-16 T/s here).
std::string fixed_itrf_ephemeris(const std::string& from, const std::string& to) {
  return "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n" + from + ",6778,0,0,0,0,0\n" + to +
         ",6778,0,0,0,0,0\n";
}

const std::vector<std::string> across = {
    "--ephemeris-frame",   "itrf", "--step", "1", "--start", "2027-06-30T23:59:58Z", "--stop",
    "2027-07-01T00:00:01Z"};

struct expected_row {
  std::string utc;
  double t_s;
  double decimal_year;
};

// Checks the rows against the expected labels, t_s and the field at the expected years.
void check_rows(const dipole::test::table& t, const std::vector<expected_row>& expected) {
  REQUIRE(t.rows.size() == expected.size());
  const dipole::igrf_series<double> igrf;
  const dipole::Vector3<double> r(6778000.0, 0.0, 0.0);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    INFO(expected[k].utc);
    CHECK(t.rows[k][t.col("utc")] == expected[k].utc);
    CHECK(t.at(k, "t_s") == expected[k].t_s);  // exactly: whole seconds from --start
    CHECK(t.at(k, "x_itrf_km") == 6778.0);
    const dipole::Vector3<double> B = igrf.field_E(expected[k].decimal_year, r);
    const char* axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      // The year to a rounding (1e-13 yr = 3e-6 s) moves B by < 1e-21 T; a second moves it
      // by about 2.5e-16 T (Bx): 1e-19 T tells the rows' years apart to a thousandth of a second.
      CHECK(std::fabs(t.at(k, "B" + std::string(axes[i]) + "_ITRF_T") - B[i]) <= 1e-19);
    }
  }
}

}  // namespace

TEST_CASE("dipole-track --leap-seconds: a fictitious leap second gives the 23:59:60 row",
          "[track][leap_seconds]") {
  dipole::test::temp_file eph("leap-eph");
  dipole::test::write_text(eph.path,
                           fixed_itrf_ephemeris("2027-06-30T23:59:50Z", "2027-07-01T00:00:10Z"));
  std::vector<std::string> args = {"--ephemeris", eph.path, "--leap-seconds", fictitious};
  args.insert(args.end(), across.begin(), across.end());
  const auto with = track(args);
  INFO(with.err);
  REQUIRE(with.status == 0);
  CHECK(with.err.empty());  // 2027-07-01 is before the file's expiry, 2028-06-28
  // 2027-06-30 is day 181 (180 whole days since 1 January, 2027 not a leap year), and in the
  // file's table it lasts 86401 s; 2027-07-01 starts 181 whole days in. Five rows a second
  // apart: 23:59:58, 23:59:59, 23:59:60, then 00:00:00 and 00:00:01 of the next day.
  const double y = 2027.0, days = 365.0;
  check_rows(dipole::test::parse_csv(with.out),
             {{"2027-06-30T23:59:58.000000Z", 0.0, y + (180.0 + 86398.0 / 86401.0) / days},
              {"2027-06-30T23:59:59.000000Z", 1.0, y + (180.0 + 86399.0 / 86401.0) / days},
              {"2027-06-30T23:59:60.000000Z", 2.0, y + (180.0 + 86400.0 / 86401.0) / days},
              {"2027-07-01T00:00:00.000000Z", 3.0, y + 181.0 / days},
              {"2027-07-01T00:00:01.000000Z", 4.0, y + (181.0 + 1.0 / 86400.0) / days}});

  // The built-in table: no leap second there (a day of 86400 s), four rows, and a warning
  // naming its expiry, 2027-06-28 (IERS Bulletin C 72).
  args.erase(args.begin() + 2, args.begin() + 4);
  const auto built_in = track(args);
  REQUIRE(built_in.status == 0);
  CHECK(built_in.err ==
        "dipole-track: warning: 2027-07-01 is on or after 2027-06-28, the expiry of the "
        "leap-second table: a leap second announced since is not applied\n");
  CHECK(built_in.out.find(":60") == std::string::npos);
  check_rows(dipole::test::parse_csv(built_in.out),
             {{"2027-06-30T23:59:58.000000Z", 0.0, y + (180.0 + 86398.0 / 86400.0) / days},
              {"2027-06-30T23:59:59.000000Z", 1.0, y + (180.0 + 86399.0 / 86400.0) / days},
              {"2027-07-01T00:00:00.000000Z", 2.0, y + 181.0 / days},
              {"2027-07-01T00:00:01.000000Z", 3.0, y + (181.0 + 1.0 / 86400.0) / days}});
}

TEST_CASE("dipole-track --leap-seconds: the file's 23:59:60 in the input, and its own expiry",
          "[track][leap_seconds]") {
  // An ephemeris with a state at the fictitious leap second: read with the file's table, its
  // epochs are the rows (t_s 0, 1, 2: the leap second counts); refused with the built-in one.
  dipole::test::temp_file eph("leap-eph");
  dipole::test::write_text(eph.path,
                           "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n"
                           "2027-06-30T23:59:59Z,6778,0,0,0,0,0\n"
                           "2027-06-30T23:59:60Z,6778,0,0,0,0,0\n"
                           "2027-07-01T00:00:00Z,6778,0,0,0,0,0\n");
  const auto read =
      track({"--ephemeris", eph.path, "--ephemeris-frame", "itrf", "--leap-seconds", fictitious});
  REQUIRE(read.status == 0);
  const dipole::test::table t = dipole::test::parse_csv(read.out);
  REQUIRE(t.rows.size() == 3);
  CHECK(t.rows[1][0] == "2027-06-30T23:59:60.000000Z");
  CHECK(t.at(1, "t_s") == 1.0);
  CHECK(t.at(2, "t_s") == 2.0);
  const auto refused = track({"--ephemeris", eph.path});
  CHECK(refused.status == 2);
  CHECK(refused.err.find(eph.path + ":3: time '2027-06-30T23:59:60Z' is not a leap second") !=
        std::string::npos);
  CHECK(refused.err.find("(the last: 2016-12-31)") != std::string::npos);

  // After the file's own expiry (2028-06-28 = MJD 61950) the warning names that date.
  dipole::test::temp_file late("leap-eph");
  dipole::test::write_text(late.path,
                           fixed_itrf_ephemeris("2028-06-27T00:00:00Z", "2028-06-28T00:00:00Z"));
  const auto warned =
      track({"--ephemeris", late.path, "--ephemeris-frame", "itrf", "--leap-seconds", fictitious});
  CHECK(warned.status == 0);
  CHECK(warned.err ==
        "dipole-track: warning: 2028-06-28 is on or after 2028-06-28, the expiry of the "
        "leap-second table: a leap second announced since is not applied\n");
}

TEST_CASE("dipole-track --leap-seconds: refusals (exit 2, one line, no output file)",
          "[track][leap_seconds]") {
  dipole::test::temp_file eph("leap-eph");
  dipole::test::write_text(eph.path,
                           fixed_itrf_ephemeris("2027-06-30T23:59:50Z", "2027-07-01T00:00:10Z"));
  dipole::test::temp_file bad_step("leap-bad"), bad_hash("leap-bad"), bad_line("leap-bad");
  std::string text = dipole::test::slurp(fictitious);
  std::string changed = text;
  changed.replace(changed.find("\t38\t"), 4, "\t39\t");  // the last step's TAI - UTC
  dipole::test::write_text(bad_step.path, changed);
  changed = text;
  changed.replace(changed.find("#h\t197c2a6f"), 11, "#h\t197c2a6e");  // the hash's first word
  dipole::test::write_text(bad_hash.path, changed);
  changed = text;
  changed.replace(changed.find("\t37\t"), 4, "\t3x\t");
  dipole::test::write_text(bad_line.path, changed);
  const std::string out_path = eph.path + ".out";
  struct refusal {
    std::string file, said;
  };
  const refusal cases[] = {
      {bad_step.path, bad_step.path + ": the table must change TAI-UTC by +-1 s per entry"},
      {bad_hash.path, bad_hash.path + " line 40 column 1: the #h SHA-1 does not match"},
      {bad_line.path, bad_line.path + " line "},
      {eph.path + ".missing", eph.path + ".missing: cannot open"},
  };
  for (const refusal& c : cases) {
    const auto r = track({"--ephemeris", eph.path, "--output", out_path, "--leap-seconds", c.file});
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("dipole-track: " + c.said) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    struct stat st;
    CHECK(stat(out_path.c_str(), &st) != 0);
  }
}

}  // namespace test_dipole_track_leap
