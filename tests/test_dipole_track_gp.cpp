// dipole-track --gp: OMM KVN and XML, CelesTrak's and Space-Track's JSON, CelesTrak CSV and TLEs
// told from the content, a set chosen by
// --norad, --name or --object-id; its --states-only states against python-sgp4
// (tests/data/gp_omm_states.csv, tests/data/gen_gp_omm.py); every refusal exit 2, one line on
// standard error, no output file.

#include <dirent.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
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

namespace test_dipole_track_gp {

namespace {

const std::string kvn_path = DIPOLE_TEST_DATA_DIR "/gp_omm.kvn";
const std::string csv_path = DIPOLE_TEST_DATA_DIR "/gp_omm.csv";

dipole::test::process_result track(const std::vector<std::string>& args) {
  return dipole::test::run_process(DIPOLE_TRACK_EXE, args);
}

using dipole::test::slurp;
using dipole::test::write_text;

// python-sgp4's states of one catalogue number: tsince [min] -> x..vz [km, km/s].
std::map<int, std::vector<double>> oracle(const std::string& norad) {
  std::istringstream in(slurp(DIPOLE_TEST_DATA_DIR "/gp_omm_states.csv"));
  std::map<int, std::vector<double>> out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(norad + ",", 0) != 0) continue;
    std::istringstream row(line);
    std::vector<double> v;
    for (std::string c; std::getline(row, c, ',');) v.push_back(std::stod(c));
    out[int(v[1])] = std::vector<double>(v.begin() + 2, v.end());
  }
  return out;
}

// The worst differences of --states-only rows (t_s from the epoch) from the oracle's.
void check_against_oracle(const std::vector<std::string>& args, const std::string& norad) {
  const auto ref = oracle(norad);
  REQUIRE(ref.size() == 25);
  std::vector<std::string> a = args;
  // The grid -1 .. +1 day around the epoch every 2 h, as the oracle's.
  a.insert(a.end(), {"--states-only", "--step", "7200"});
  const auto first = track(a);
  INFO(first.err);
  REQUIRE(first.status == 0);
  const auto t0 = dipole::test::parse_csv(first.out);
  const std::string epoch = t0.rows.at(0).at(0);
  // The epoch as --start text minus a day: read from the default run's first row.
  std::tm tm{};
  REQUIRE(strptime(epoch.c_str(), "%Y-%m-%dT%H:%M:%S", &tm) != nullptr);
  const std::string frac = epoch.substr(19);  // ".ffffffZ"
  const time_t day_before = timegm(&tm) - 86400, day_after = timegm(&tm) + 86400;
  char lo[32], hi[32];
  std::strftime(lo, sizeof lo, "%Y-%m-%dT%H:%M:%S", std::gmtime(&day_before));
  std::strftime(hi, sizeof hi, "%Y-%m-%dT%H:%M:%S", std::gmtime(&day_after));
  a.insert(a.end(), {"--start", std::string(lo) + frac, "--stop", std::string(hi) + frac});
  const auto r = track(a);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto t = dipole::test::parse_csv(r.out);
  REQUIRE(t.rows.size() == 25);
  double worst_r = 0, worst_v = 0;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const int minutes = -1440 + int(k) * 120;
    REQUIRE(ref.count(minutes) == 1);
    for (int i = 0; i < 3; ++i) {
      worst_r = std::fmax(worst_r, std::fabs(std::stod(t.rows[k].at(std::size_t(2 + i))) -
                                             ref.at(minutes)[std::size_t(i)]));
      worst_v = std::fmax(worst_v, std::fabs(std::stod(t.rows[k].at(std::size_t(5 + i))) -
                                             ref.at(minutes)[std::size_t(3 + i)]));
    }
  }
  std::printf("--gp %s vs python-sgp4: %.3g km, %.3g km/s\n", norad.c_str(), worst_r, worst_v);
  // SGP4 in doubles both; the epoch's and units' roundings differ by ulps, the grid's time by
  // none (whole seconds from the epoch's microseconds): far below 1 mm and 1 nm/s.
  CHECK(worst_r < 1e-6);
  CHECK(worst_v < 1e-9);
}

}  // namespace

TEST_CASE("dipole-track --gp: KVN and CSV states against python-sgp4, each selector") {
  check_against_oracle({"--gp", kvn_path, "--norad", "987654321"}, "987654321");
  check_against_oracle({"--gp", csv_path, "--norad", "69991"}, "69991");
  check_against_oracle({"--gp", csv_path, "--name", "DIPOLE TEST MEO"}, "100042");
  check_against_oracle({"--gp", kvn_path, "--object-id", "2026-150C"}, "123456");
}

TEST_CASE("dipole-track --gp: one set without a selector, TLE content too") {
  char d[] = "/tmp/dipole_track_gp_XXXXXX";
  REQUIRE(mkdtemp(d) != nullptr);
  const std::string dir = d;
  const std::string csv = slurp(csv_path);
  const std::size_t row2 = csv.find('\n', csv.find('\n') + 1) + 1;
  write_text(dir + "/one.csv", csv.substr(0, row2));
  const std::string states = slurp(DIPOLE_TEST_DATA_DIR "/gp_omm_states.csv");
  const std::string l1 = states.substr(2, 69), l2 = states.substr(74, 69);
  write_text(dir + "/one.tle", "DIPOLE TEST LEO\n" + l1 + "\n" + l2 + "\n");
  const auto a = track({"--gp", dir + "/one.csv", "--states-only", "--step", "600"});
  const auto b = track({"--gp", dir + "/one.tle", "--states-only", "--step", "600"});
  const auto c = track({"--tle", dir + "/one.tle", "--states-only", "--step", "600"});
  INFO(a.err << b.err << c.err);
  CHECK(a.status == 0);
  CHECK(b.status == 0);
  CHECK(c.status == 0);
  // The CSV writes the TLE's digits: the same doubles, the same text.
  CHECK(a.out == b.out);
  CHECK(b.out == c.out);
  CHECK(std::count(a.out.begin(), a.out.end(), '\n') == 146);
  std::remove((dir + "/one.csv").c_str());
  std::remove((dir + "/one.tle").c_str());
  rmdir(dir.c_str());
}

TEST_CASE("dipole-track --gp: refusals exit 2 with one line and no output file") {
  char d[] = "/tmp/dipole_track_gp_XXXXXX";
  REQUIRE(mkdtemp(d) != nullptr);
  const std::string dir = d, out = dir + "/out.csv";
  const std::string kvn = slurp(kvn_path);
  const std::string first = kvn.substr(0, kvn.find("CCSDS_OMM_VERS", 1));
  auto expect_error = [&](std::vector<std::string> args, const std::string& part) {
    INFO(part);
    args.insert(args.end(), {"--output", out});
    const auto r = track(args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(part) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    std::ifstream written(out);
    CHECK_FALSE(written.good());
  };
  auto with = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = first;
    const std::size_t at = t.find(from);
    REQUIRE(at != std::string::npos);
    write_text(dir + "/" + name, t.replace(at, from.size(), to));
    return dir + "/" + name;
  };
  expect_error({"--gp", kvn_path},
               kvn_path + ": 4 element sets; allowed: one, or choose with --norad ID");
  expect_error({"--gp", kvn_path, "--norad", "5"},
               kvn_path + ": no element set with catalogue number 5 among its 4");
  expect_error({"--gp", kvn_path, "--name", "NOPE"}, "no element set with OBJECT_NAME 'NOPE'");
  expect_error({"--gp", kvn_path, "--norad", "5", "--name", "X"},
               "--norad and --name are exclusive");
  expect_error({"--tle", kvn_path, "--name", "X"}, "--name applies to --gp");
  expect_error({"--gp", kvn_path, "--tle", kvn_path}, "--tle and --gp are exclusive");
  expect_error({"--gp", kvn_path, "--norad", "1000000000"}, "is not a catalogue number");
  expect_error(
      {"--gp", with("xp.kvn", "EPHEMERIS_TYPE = 0", "EPHEMERIS_TYPE = 4"), "--norad", "69991"},
      "line 21: object 69991: EPHEMERIS_TYPE 4 is SGP4-XP");
  expect_error({"--gp", with("frame.kvn", "REF_FRAME = TEME", "REF_FRAME = ITRF")},
               "line 9: object 69991: REF_FRAME is not TEME");
  expect_error({"--gp", with("nobstar.kvn", "BSTAR = 0.00005\n", "")},
               "line 1: object 69991: BSTAR is missing");
  expect_error({"--gp", with("text.kvn", "BSTAR = 0.00005", "BSTAR = 5E-5x")},
               "BSTAR '5E-5x' is not a number");
  expect_error({"--gp", with("range.kvn", "ECCENTRICITY = 0.0005000", "ECCENTRICITY = -0.1")},
               "ECCENTRICITY -0.1 is out of range; allowed: 0 <= e < 1");
  write_text(dir + "/dup.kvn", first + first);
  expect_error({"--gp", dir + "/dup.kvn"}, "NORAD_CAT_ID 69991 also at line 1");
  write_text(dir + "/x.json", "[{\"OBJECT_NAME\":\"A\"}]\n");
  expect_error({"--gp", dir + "/x.json"},
               "x.json line 1: object 'A' (array element 1): OBJECT_ID is missing");
  expect_error({"--gp", dir + "/absent"}, "absent: cannot open");
  for (const char* f :
       {"xp.kvn", "frame.kvn", "nobstar.kvn", "text.kvn", "range.kvn", "dup.kvn", "x.json"})
    std::remove((dir + "/" + f).c_str());
  rmdir(dir.c_str());
}

TEST_CASE("dipole-track --gp: XML and both JSONs against python-sgp4, their refusals") {
  const std::string data = DIPOLE_TEST_DATA_DIR;
  check_against_oracle({"--gp", data + "/gp_omm.xml", "--norad", "987654321"}, "987654321");
  check_against_oracle({"--gp", data + "/gp_omm_celestrak.json", "--norad", "100042"}, "100042");
  check_against_oracle({"--gp", data + "/gp_omm_spacetrack.json", "--name", "DIPOLE TEST GEO"},
                       "123456");
  char d[] = "/tmp/dipole_track_gp_XXXXXX";
  REQUIRE(mkdtemp(d) != nullptr);
  const std::string dir = d, out = dir + "/out.csv";
  auto expect_error = [&](const std::string& name, const std::string& text,
                          const std::string& part) {
    INFO(part);
    write_text(dir + "/" + name, text);
    const auto r = track({"--gp", dir + "/" + name, "--states-only", "--output", out});
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.rfind("dipole-track: " + dir + "/" + name + " line ", 0) == 0);
    CHECK(r.err.find(part) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    std::ifstream written(out);
    CHECK_FALSE(written.good());
    std::remove((dir + "/" + name).c_str());
  };
  const std::string xml = slurp(data + "/gp_omm.xml");
  const std::string json = slurp(data + "/gp_omm_celestrak.json");
  expect_error("cut.xml", xml.substr(0, xml.size() / 2), "malformed XML");
  expect_error("xp.xml",
               xml.substr(0, xml.find("<EPHEMERIS_TYPE>0")) + "<EPHEMERIS_TYPE>4" +
                   xml.substr(xml.find("<EPHEMERIS_TYPE>0") + 17),
               "line 30: object 69991 (omm 1): EPHEMERIS_TYPE 4 is SGP4-XP");
  expect_error("cut.json", json.substr(0, json.size() / 2), "malformed JSON");
  expect_error("mixed.json",
               json.substr(0, json.find("\"BSTAR\":0.00005")) + "\"BSTAR\":\"0.00005\"" +
                   json.substr(json.find("\"BSTAR\":0.00005") + 16),
               "line 1: object 69991 (array element 1): BSTAR is a string where MEAN_MOTION is a "
               "number");
  rmdir(dir.c_str());
}

}  // namespace test_dipole_track_gp
