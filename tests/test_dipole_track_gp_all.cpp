// dipole-track --gp FILE --all: every set of a file (LEO, MEO, Molniya, GEO; catalogue numbers
// of five, six and nine digits) on one grid. Each set's rows are the single --norad run's, byte
// for byte; every row of a file against python-sgp4 (tests/data/gp_all_states.csv,
// tests/data/gen_gp_all.py); the .npy record types read back; a set that decays mid-grid
// (tests/data/gp_decaying.kvn) stops the run naming it with no output, or with --skip-failed is
// left out and named on standard error; the options --all conflicts with.

#include <dirent.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "support/csv_table.hpp"
#include "support/run_process.hpp"
#include "support/text_file.hpp"

#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif

namespace test_dipole_track_gp_all {

namespace {

const std::string kvn_path = DIPOLE_TEST_DATA_DIR "/gp_omm.kvn";
const std::string csv_path = DIPOLE_TEST_DATA_DIR "/gp_omm.csv";
const std::string decaying_path = DIPOLE_TEST_DATA_DIR "/gp_decaying.kvn";
// The file order of the sets in gp_omm.kvn and gp_omm.csv (tests/data/gen_gp_omm.py).
const std::vector<std::string> file_order = {"69991", "100042", "987654321", "123456"};
// The oracle's grid (tests/data/gen_gp_all.py).
const std::vector<std::string> grid = {
    "--start", "2026-07-20T00:00:00Z", "--stop", "2026-07-21T00:00:00Z", "--step", "7200"};

dipole::test::process_result track(const std::vector<std::string>& args) {
  return dipole::test::run_process(DIPOLE_TRACK_EXE, args);
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

using dipole::test::slurp;
using dipole::test::write_text;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// A scratch directory, removed with what it holds.
struct scratch {
  std::string dir;
  scratch() {
    char d[] = "/tmp/dipole_track_gp_all_XXXXXX";
    REQUIRE(mkdtemp(d) != nullptr);
    dir = d;
  }
  ~scratch() {
    if (DIR* h = opendir(dir.c_str())) {
      while (const dirent* e = readdir(h))
        if (e->d_name[0] != '.') std::remove((dir + "/" + e->d_name).c_str());
      closedir(h);
    }
    rmdir(dir.c_str());
  }
};

// The --all run's rows of one catalogue number, without that column, after the single run's
// header: what the single --norad run prints.
std::string rows_of(const std::string& all_out, const std::string& norad,
                    const std::string& single_header) {
  std::string out = single_header + "\n";
  for (const std::string& line : lines_of(all_out))
    if (line.rfind(norad + ",", 0) == 0) out += line.substr(norad.size() + 1) + "\n";
  return out;
}

void check_same_as_single_runs(const std::string& path, const std::vector<std::string>& extra) {
  const auto all = track(with(with({"--gp", path, "--all"}, grid), extra));
  INFO(all.err);
  REQUIRE(all.status == 0);
  CHECK(all.err.empty());
  const std::vector<std::string> all_lines = lines_of(all.out);
  REQUIRE(all_lines.size() == 1 + 4 * 13);
  // Ordered by object (file order), then time.
  for (std::size_t k = 1; k < all_lines.size(); ++k)
    CHECK(all_lines[k].rfind(file_order[(k - 1) / 13] + ",", 0) == 0);
  for (const std::string& norad : file_order) {
    INFO("--norad " << norad);
    const auto one = track(with(with({"--gp", path, "--norad", norad}, grid), extra));
    REQUIRE(one.status == 0);
    const std::string header = lines_of(one.out).at(0);
    CHECK(all_lines[0] == "norad_cat_id," + header);
    CHECK(rows_of(all.out, norad, header) == one.out);
  }
  // The thread count changes nothing, nor whether the rows' states come from the check's
  // cache (the default) or are propagated again (--state-cache-mib 0).
  for (const char* threads : {"1", "2", "3"}) {
    const auto t = track(with(with({"--gp", path, "--all", "--threads", threads}, grid), extra));
    CHECK(t.status == 0);
    CHECK(t.out == all.out);
    const auto u = track(
        with(with({"--gp", path, "--all", "--threads", threads, "--state-cache-mib", "0"}, grid),
             extra));
    CHECK(u.status == 0);
    CHECK(u.out == all.out);
  }
}

}  // namespace

TEST_CASE("dipole-track --gp --all: each set's rows are its --norad run's, byte for byte") {
  check_same_as_single_runs(kvn_path, {"--states-only"});
  check_same_as_single_runs(csv_path, {"--states-only"});
  // The field too (the default IGRF-14 in ITRF, and NED with the rate).
  check_same_as_single_runs(kvn_path, {});
  check_same_as_single_runs(csv_path, {"--frame", "ned", "--rate", "--model", "dipole"});
}

TEST_CASE("dipole-track --gp --all: every row of a file against python-sgp4") {
  const auto r = track(with({"--gp", csv_path, "--all", "--states-only"}, grid));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto got = dipole::test::parse_csv(r.out);
  std::vector<std::vector<std::string>> ref;
  for (const std::string& line : lines_of(slurp(DIPOLE_TEST_DATA_DIR "/gp_all_states.csv")))
    if (!line.empty() && line[0] != '#' && line[0] != 'n')
      ref.push_back(dipole::test::csv_line_cells(line));
  REQUIRE(ref.size() == 4 * 13);
  REQUIRE(got.rows.size() == ref.size());
  double worst_r = 0, worst_v = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const auto& g = got.rows[k];
    const auto& e = ref[k];
    REQUIRE(g.size() == 9);
    CHECK(g[0] == e[0]);  // catalogue number
    // The same instant: ours with microseconds.
    CHECK(g[1] == e[1].substr(0, 19) + ".000000Z");
    for (std::size_t i = 0; i < 3; ++i) {
      worst_r = std::fmax(worst_r, std::fabs(std::stod(g[3 + i]) - std::stod(e[2 + i])));
      worst_v = std::fmax(worst_v, std::fabs(std::stod(g[6 + i]) - std::stod(e[5 + i])));
    }
  }
  std::printf("--gp --all vs python-sgp4: %.3g km, %.3g km/s\n", worst_r, worst_v);
  // SGP4/SDP4 in doubles both, 44 to 186 days from the epochs: the time since epoch rounds
  // differently (python's minutes, our seconds from the grid: a few ns), which the Molniya's
  // deep-space resonance terms carry to 1.5e-7 km here; the single-set test's bound.
  CHECK(worst_r < 1e-6);
  CHECK(worst_v < 1e-9);
}

TEST_CASE("dipole-track --gp --all --format npy: norad_cat_id an int64, then the CSV's values") {
  scratch s;
  const std::string npy_path = s.dir + "/all.npy";
  const auto csv = track(with({"--gp", kvn_path, "--all", "--states-only"}, grid));
  const auto npy = track(with(
      {"--gp", kvn_path, "--all", "--states-only", "--format", "npy", "--output", npy_path}, grid));
  INFO(npy.err);
  REQUIRE(csv.status == 0);
  REQUIRE(npy.status == 0);
  const std::string bytes = slurp(npy_path);
  REQUIRE(bytes.size() > 10u);
  REQUIRE(bytes.compare(0, 8, std::string("\x93NUMPY\x01\x00", 8)) == 0);
  const std::size_t header_bytes =
      10 + std::size_t((unsigned char)bytes[8]) + 256 * std::size_t((unsigned char)bytes[9]);
  const std::string header = bytes.substr(10, header_bytes - 10);
  CHECK(header.find("{'descr': [('norad_cat_id', '<i8'), ('utc', '<M8[us]'), ('t_s', '<f8'), "
                    "('x_teme_km', '<f8'), ('y_teme_km', '<f8'), ('z_teme_km', '<f8'), "
                    "('vx_teme_km_s', '<f8'), ('vy_teme_km_s', '<f8'), ('vz_teme_km_s', '<f8')], "
                    "'fortran_order': False, 'shape': (52,), }") == 0);
  const auto table = dipole::test::parse_csv(csv.out);
  REQUIRE(table.rows.size() == 52);
  constexpr std::size_t record = 9 * 8;
  REQUIRE(bytes.size() == header_bytes + 52 * record);
  // The grid's first instant in Unix microseconds: 2026-07-20 is day 20654 since 1970-01-01.
  const std::int64_t start_us = 20654LL * 86400 * 1000000;
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const char* rec = bytes.data() + header_bytes + k * record;
    std::int64_t norad = 0, utc_us = 0;
    std::uint64_t le = 0;
    for (int b = 7; b >= 0; --b) le = (le << 8) | (unsigned char)rec[b];
    std::memcpy(&norad, &le, 8);
    le = 0;
    for (int b = 7; b >= 0; --b) le = (le << 8) | (unsigned char)rec[8 + b];
    std::memcpy(&utc_us, &le, 8);
    CHECK(norad == std::stoll(table.rows[k][0]));
    CHECK(utc_us == start_us + std::int64_t(k % 13) * 7200 * 1000000);
    for (std::size_t i = 0; i < 7; ++i) {
      le = 0;
      for (int b = 7; b >= 0; --b) le = (le << 8) | (unsigned char)rec[16 + 8 * i + std::size_t(b)];
      double v;
      std::memcpy(&v, &le, 8);
      CHECK(v == std::strtod(table.rows[k][2 + i].c_str(), nullptr));  // shortest round-trip
    }
  }
}

TEST_CASE(
    "dipole-track --gp --all: a set SGP4 fails on stops the run, --skip-failed leaves it out") {
  scratch s;
  const std::string both = s.dir + "/with_decaying.kvn", out = s.dir + "/out.csv";
  write_text(both, slurp(kvn_path) + slurp(decaying_path));
  // python-sgp4's first failing grid time and error code (tests/data/gen_gp_all.py).
  const std::vector<std::string> ref_lines =
      lines_of(slurp(DIPOLE_TEST_DATA_DIR "/gp_all_states.csv"));
  const std::vector<std::string> fail = dipole::test::csv_line_cells(ref_lines.back().substr(2));
  REQUIRE(fail.size() == 3);
  const std::string named = both + ": object " + fail[0] +
                            " (DIPOLE TEST DECAYING): SGP4 fails at " + fail[1].substr(0, 19) +
                            ".000000Z";
  const std::string code = "(SGP4 error " + fail[2] + ",";
  for (const char* format : {"csv", "npy"})
    for (const bool to_file : {true, false}) {
      INFO(format << (to_file ? " to a file" : " to stdout"));
      std::vector<std::string> a =
          with({"--gp", both, "--all", "--states-only", "--format", format}, grid);
      if (to_file) a.insert(a.end(), {"--output", out});
      const auto r = track(a);
      INFO(r.err);
      CHECK(r.status == 2);
      CHECK(r.out.empty());
      CHECK(r.err.find(named) != std::string::npos);
      CHECK(r.err.find(code) != std::string::npos);
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      CHECK_FALSE(std::ifstream(out).good());
    }
  // --skip-failed: the others, as a file without the decaying set gives them; one line for it.
  const auto skip =
      track(with({"--gp", both, "--all", "--states-only", "--skip-failed", "--output", out}, grid));
  const auto others = track(with({"--gp", kvn_path, "--all", "--states-only"}, grid));
  INFO(skip.err);
  CHECK(skip.status == 0);
  CHECK(slurp(out) == others.out);
  CHECK(skip.err.find("dipole-track: skipped " + named) == 0);
  CHECK(std::count(skip.err.begin(), skip.err.end(), '\n') == 1);
  std::remove(out.c_str());
  // Nothing left: exit 2, no output, the set named, then why.
  const auto none = track(with(
      {"--gp", decaying_path, "--all", "--states-only", "--skip-failed", "--output", out}, grid));
  CHECK(none.status == 2);
  CHECK_FALSE(std::ifstream(out).good());
  const auto err = lines_of(none.err);
  REQUIRE(err.size() == 2);
  CHECK(err[0].find("skipped " + decaying_path + ": object 100777") != std::string::npos);
  CHECK(err[1].find("SGP4 fails for all 1 element sets on the grid") != std::string::npos);
}

TEST_CASE("dipole-track --gp --all: the options it conflicts with, exit 2, no output file") {
  scratch s;
  const std::string out = s.dir + "/out.csv";
  auto expect_error = [&](std::vector<std::string> args, const std::string& part) {
    INFO(part);
    args.insert(args.end(), {"--output", out});
    const auto r = track(args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(part) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(std::ifstream(out).good());
  };
  const std::vector<std::string> all = with({"--gp", kvn_path, "--all"}, grid);
  expect_error(with(all, {"--norad", "69991"}), "--all and --norad are exclusive");
  expect_error(with(all, {"--name", "DIPOLE TEST LEO"}), "--all and --name are exclusive");
  expect_error(with(all, {"--object-id", "2026-001A"}), "--all and --object-id are exclusive");
  expect_error(with({"--tle", kvn_path, "--all"}, grid), "--all applies to --gp");
  expect_error(with({"--ephemeris", kvn_path, "--all"}, grid), "--all applies to --gp");
  expect_error(with({"--oem", kvn_path, "--all"}, grid), "--all applies to --gp");
  expect_error(with({"--gp", kvn_path, "--norad", "69991", "--skip-failed"}, grid),
               "--skip-failed applies to --all");
  expect_error(with({"--gp", kvn_path, "--norad", "69991", "--state-cache-mib", "1"}, grid),
               "--state-cache-mib applies to --all");
  expect_error(with(all, {"--state-cache-mib", "-1"}), "--state-cache-mib");
  expect_error({"--gp", kvn_path, "--all", "--start", "2026-07-20T00:00:00Z"},
               "--all needs --stop");
  expect_error({"--gp", kvn_path, "--all", "--stop", "2026-07-20T00:00:00Z"},
               "--all needs --start");
  expect_error(with(all, {"--attitude-orbit"}), "--attitude-orbit is not taken with --all");
  expect_error(with(all, {"--mag-noise", "1e-9"}), "--mag-noise is not taken with --all");
  expect_error(with(all, {"--frame", "body"}), "--frame body needs an attitude");
  expect_error(with(all, {"--states-only", "--rate"}), "--rate applies to the field");
  expect_error({"--gp", kvn_path, "--all", "--start", "2026-07-21T00:00:00Z", "--stop",
                "2026-07-20T00:00:00Z"},
               "--stop is before --start");
  expect_error({"--gp", kvn_path, "--all", "--start", "2026-07-20T25:00:00Z", "--stop",
                "2026-07-21T00:00:00Z"},
               "--start: ");
}

}  // namespace test_dipole_track_gp_all
