// dipole-calibrate as a tool, end to end: dipole-track's magnetometer readings (a known bias,
// matrix and noise, a tumbling attitude) calibrated against the same orbit; the estimate within
// its stated standard deviations of the truth; the bad inputs refused with one line, exit 2 and
// nothing on standard output.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "support/catch.hpp"
#include "support/circular_orbit_csv.hpp"
#include "support/csv_table.hpp"
#include "support/run_process.hpp"
#include "support/text_file.hpp"

#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif
#ifndef DIPOLE_CALIBRATE_EXE
#error "DIPOLE_CALIBRATE_EXE must name the dipole-calibrate binary"
#endif

namespace {

using dipole::test::circular_orbit_csv;
using dipole::test::round_trip_decimal;
using dipole::test::slurp;
using dipole::test::write_text;

constexpr double pi = 3.14159265358979323846;

/// A circular GCRF orbit (a = 6878 km, i = 80 deg) every 60 s for 200 minutes from
/// 2025-03-01T00:00:00Z, and a body tumbling about two skew axes (quaternions every 10 s).
struct scratch {
  std::string dir;
  scratch() {
    char t[] = "/tmp/dipole_calibrate_XXXXXX";
    REQUIRE(mkdtemp(t) != nullptr);
    dir = t;
    write_text(eph(), circular_orbit_csv(80 * pi / 180, 200));
    std::string q = "utc,qw,qx,qy,qz\n";
    const Eigen::Vector3d a1 = Eigen::Vector3d(1, 2, 3).normalized();
    const Eigen::Vector3d a2 = Eigen::Vector3d(3, -1, 1).normalized();
    for (int k = 0; k <= 1200; ++k) {
      const double time_s = 10.0 * k, w = 2 * pi / 900;
      const Eigen::Quaterniond c(Eigen::AngleAxisd(w * time_s, a1) *
                                 Eigen::AngleAxisd(0.37 * w * time_s, a2));
      char when[40];
      std::snprintf(when, sizeof when, "2025-03-01T%02d:%02d:%02dZ", k / 360, (k / 6) % 60,
                    (k % 6) * 10);
      q += std::string(when) + "," + round_trip_decimal(c.w()) + "," + round_trip_decimal(c.x()) +
           "," + round_trip_decimal(c.y()) + "," + round_trip_decimal(c.z()) + "\n";
    }
    write_text(att(), q);
  }
  ~scratch() { std::system(("rm -rf '" + dir + "'").c_str()); }
  std::string eph() const { return dir + "/eph.csv"; }
  std::string att() const { return dir + "/att.csv"; }
  std::string path(const std::string& name) const { return dir + "/" + name; }
};

dipole::test::process_result calibrate(std::vector<std::string> args) {
  return dipole::test::run_process(DIPOLE_CALIBRATE_EXE, args);
}

}  // namespace

TEST_CASE("dipole-calibrate recovers dipole-track's magnetometer errors", "[calibrate]") {
  const scratch s;
  const double bias[3] = {420e-9, -260e-9, 150e-9};
  const double M[9] = {1.012, 0.002, -0.001, 0.0015, 0.991, 0.003, -0.0025, 0.001, 1.018};
  std::string matrix;
  for (int i = 0; i < 9; ++i) matrix += (i ? "," : "") + round_trip_decimal(M[i]);
  const std::string readings = s.path("readings.csv");
  // 100 minutes every 10 s: 601 readings; 5 nT/sqrt(Hz) at 0.1 Hz: sigma 1.118 nT
  const auto track = dipole::test::run_process(
      DIPOLE_TRACK_EXE,
      {"--ephemeris", s.eph(), "--stop", "2025-03-01T01:40:00Z", "--step", "10", "--attitude",
       s.att(), "--mag-bias",
       round_trip_decimal(bias[0]) + "," + round_trip_decimal(bias[1]) + "," +
           round_trip_decimal(bias[2]),
       "--mag-matrix", matrix, "--mag-noise", "5e-9", "--seed", "3", "-o", readings});
  INFO("dipole-track: " << track.err);
  REQUIRE(track.status == 0);
  const auto r = calibrate({"--readings", readings, "--ephemeris", s.eph(), "--json"});
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());  // well observable: no warning
  // The JSON's numbers, read by the keys' positions.
  auto array_after = [&](const std::string& key, int count) {
    std::vector<double> v;
    std::size_t at = r.out.find("\"" + key + "\": [");
    REQUIRE(at != std::string::npos);
    at += key.size() + 4;
    while (int(v.size()) < count) {
      while (at < r.out.size() && !(std::isdigit(r.out[at]) || r.out[at] == '-')) ++at;
      std::size_t used = 0;
      v.push_back(std::stod(r.out.substr(at), &used));
      at += used;
    }
    return v;
  };
  const std::vector<double> b = array_after("bias_S_T", 3), b_sd = array_after("bias_S_sd_T", 3);
  const std::vector<double> D = array_after("D", 9), D_sd = array_after("D_sd", 9);
  // The truth: b_S = --mag-bias; I + D = the symmetric polar factor of M^-1.
  Eigen::Matrix3d Mm;
  Mm << M[0], M[1], M[2], M[3], M[4], M[5], M[6], M[7], M[8];
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(Mm.inverse(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d D_true =
      svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose() -
      Eigen::Matrix3d::Identity();
  // Each of the 9 within 4.5 sd (the noise's sigma estimated from 592 dof: 3 % wide; a
  // false failure below 1e-4 for 9 normals)
  for (int i = 0; i < 3; ++i) {
    INFO("bias " << i << ": " << b[std::size_t(i)] << " +- " << b_sd[std::size_t(i)]);
    CHECK(std::abs(b[std::size_t(i)] - bias[i]) < 4.5 * b_sd[std::size_t(i)]);
    CHECK(b_sd[std::size_t(i)] < 2e-9);  // a bias of hundreds of nT known to nT
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const std::size_t k = std::size_t(3 * i + j);
      INFO("D " << i << j << ": " << D[k] << " +- " << D_sd[k] << ", truth " << D_true(i, j));
      CHECK(std::abs(D[k] - D_true(i, j)) < 4.5 * D_sd[k]);
    }
  const auto text = calibrate({"--readings", readings, "--ephemeris", s.eph()});
  REQUIRE(text.status == 0);
  CHECK(text.out.find("bias b_S [nT]:") != std::string::npos);
  CHECK(text.out.find("(estimated from the residuals)") != std::string::npos);
}

TEST_CASE("dipole-calibrate refuses bad inputs: one line, exit 2, no output", "[calibrate]") {
  const scratch s;
  const std::string readings = s.path("readings.csv");
  const auto track = dipole::test::run_process(
      DIPOLE_TRACK_EXE, {"--ephemeris", s.eph(), "--stop", "2025-03-01T00:30:00Z", "--step", "10",
                         "--attitude", s.att(), "--mag-noise", "5e-9", "-o", readings});
  REQUIRE(track.status == 0);
  const std::string all = slurp(readings);
  auto refused = [&](const std::vector<std::string>& args, const std::string& words) {
    const auto r = calibrate(args);
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(words) != std::string::npos);
    CHECK(r.err.find('\n') == r.err.size() - 1);
  };
  SECTION("fewer readings than unknowns") {
    std::istringstream in(all);
    std::string line, few;
    for (int k = 0; k < 10 && std::getline(in, line); ++k) few += line + "\n";  // 9 readings
    write_text(s.path("few.csv"), few);
    refused({"--readings", s.path("few.csv"), "--ephemeris", s.eph()},
            "9 readings; allowed: at least 10");
  }
  SECTION("an unobservable geometry: the same reading at every time") {
    std::istringstream in(all);
    std::string line, fixed;
    std::getline(in, line);
    fixed = "utc,mx_S_T,my_S_T,mz_S_T\n";
    for (int k = 0; k < 100 && std::getline(in, line); ++k)
      fixed += line.substr(0, line.find(',')) + ",1e-5,2e-5,-1e-5\n";
    write_text(s.path("fixed.csv"), fixed);
    refused({"--readings", s.path("fixed.csv"), "--ephemeris", s.eph(), "--noise-nT", "1"},
            "unobservable");
  }
  SECTION("a reading outside the orbit's span") {
    write_text(s.path("late.csv"),
               all + "2025-03-01T05:00:00.000000Z,1,0,0,0,0,0,0,0,0,0,0,1e-5,0,0\n");
    refused({"--readings", s.path("late.csv"), "--ephemeris", s.eph()}, "is outside the span of");
  }
  SECTION("a time not after the previous reading's") {
    std::istringstream in(all);
    std::string header, first, second, rest, line;
    std::getline(in, header);
    std::getline(in, first);
    std::getline(in, second);
    while (std::getline(in, line)) rest += line + "\n";
    write_text(s.path("swapped.csv"), header + "\n" + second + "\n" + first + "\n" + rest);
    refused({"--readings", s.path("swapped.csv"), "--ephemeris", s.eph()},
            "swapped.csv:3: utc 2025-03-01T00:00:00.000000Z is not after the previous reading's");
  }
  SECTION("a header without the sensor's columns") {
    write_text(s.path("nohead.csv"), "utc,t_s\n2025-03-01T00:00:00Z,0\n");
    refused({"--readings", s.path("nohead.csv"), "--ephemeris", s.eph()},
            "the header has no column mx_S_T");
  }
  SECTION("no orbit, two orbits") {
    refused({"--readings", readings}, "give the orbit");
    refused({"--readings", readings, "--ephemeris", s.eph(), "--oem", s.eph()}, "are exclusive");
  }
}
