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
#include "support/numbers.hpp"
#include "support/run_process.hpp"
#include "support/text_file.hpp"

#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif
#ifndef DIPOLE_CALIBRATE_EXE
#error "DIPOLE_CALIBRATE_EXE must name the dipole-calibrate binary"
#endif

namespace test_dipole_calibrate {

namespace {

using dipole::test::circular_orbit_csv;
using dipole::test::round_trip_decimal;
using dipole::test::slurp;
using dipole::test::write_text;

using dipole::test::numbers::pi;

/// One row of an attitude CSV (utc,qw,qx,qy,qz), each number in round_trip_decimal's text.
std::string quaternion_row(const char* when, const Eigen::Quaterniond& c) {
  return std::string(when) + "," + round_trip_decimal(c.w()) + "," + round_trip_decimal(c.x()) +
         "," + round_trip_decimal(c.y()) + "," + round_trip_decimal(c.z()) + "\n";
}

/// "x,y,z" of a three-vector, each number in round_trip_decimal's text.
std::string triple(const double (&v)[3]) {
  return round_trip_decimal(v[0]) + "," + round_trip_decimal(v[1]) + "," + round_trip_decimal(v[2]);
}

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
      q += quaternion_row(when, c);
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

/// The first `count` numbers after "key": in dipole-calibrate's JSON (read by the key's
/// position).
std::vector<double> json_numbers(const std::string& json, const std::string& key, int count) {
  std::vector<double> v;
  std::size_t at = json.find("\"" + key + "\": ");
  REQUIRE(at != std::string::npos);
  at += key.size() + 3;
  while (int(v.size()) < count) {
    while (at < json.size() && !(std::isdigit(json[at]) || json[at] == '-')) ++at;
    REQUIRE(at < json.size());
    std::size_t used = 0;
    v.push_back(std::stod(json.substr(at), &used));
    at += used;
  }
  return v;
}

/// The truth of a sensor matrix M in the estimator's terms: I + D = the symmetric polar factor
/// of M^-1 (JacobiSVD: M^-1 = W S V^T, I + D = V S V^T).
Eigen::Matrix3d true_D(const Eigen::Matrix3d& M) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M.inverse(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose() -
         Eigen::Matrix3d::Identity();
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
      DIPOLE_TRACK_EXE, {"--ephemeris", s.eph(), "--stop", "2025-03-01T01:40:00Z", "--step", "10",
                         "--attitude", s.att(), "--mag-bias", triple(bias), "--mag-matrix", matrix,
                         "--mag-noise", "5e-9", "--seed", "3", "-o", readings});
  INFO("dipole-track: " << track.err);
  REQUIRE(track.status == 0);
  const auto r = calibrate({"--readings", readings, "--ephemeris", s.eph(), "--json"});
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());  // well observable: no warning
  auto array_after = [&](const std::string& key, int count) {
    return json_numbers(r.out, key, count);
  };
  const std::vector<double> b = array_after("bias_S_T", 3), b_sd = array_after("bias_S_sd_T", 3);
  const std::vector<double> D = array_after("D", 9), D_sd = array_after("D_sd", 9);
  // The truth: b_S = --mag-bias; I + D = the symmetric polar factor of M^-1.
  Eigen::Matrix3d Mm;
  Mm << M[0], M[1], M[2], M[3], M[4], M[5], M[6], M[7], M[8];
  const Eigen::Matrix3d D_true = true_D(Mm);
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

TEST_CASE("dipole-calibrate without --noise-nT on the attitude loop example's kind of readings",
          "[calibrate]") {
  // examples/attitude_loop_example.cpp's flight through dipole-track: the ISS element set (SGP4),
  // IGRF-14, a body turning at 0.04 deg/s in inertial space (quaternions every 10 s: SLERP is
  // exact for a constant axis), one orbit at 1 Hz (5496 readings), the example's bias, D and
  // 10 nT/sqrt(Hz) (7.07 nT a sample). Before issue 30's fix dipole-calibrate stopped here with
  // "Gauss-Newton did not converge (0.00199003)" without --noise-nT, and "(3.96375e-05)" even
  // with --noise-nT 7.0710678: the slow turn leaves the centred estimate 100 sigma off, and the
  // second Gauss-Newton step was refused by a cost that was not the iteration's.
  const scratch s;
  write_text(s.path("iss.tle"),
             "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927\n"
             "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537\n");
  const Eigen::Vector3d omega = Eigen::Vector3d(0.02, -0.015, 0.03) * (pi / 180);
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()));
  std::string q = "utc,qw,qx,qy,qz\n";
  for (int k = 0; k <= 560; ++k) {  // 2008-09-20T13:00:00Z to 14:33:20Z
    const int t = 10 * k;
    const Eigen::Quaterniond c =
        Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * t, -omega.normalized())) * q0;
    char when[40];
    std::snprintf(when, sizeof when, "2008-09-20T%02d:%02d:%02dZ", 13 + t / 3600, (t / 60) % 60,
                  t % 60);
    q += quaternion_row(when, c);
  }
  write_text(s.path("turn.csv"), q);
  Eigen::Matrix3d D;
  D << -0.01, 0.002, -0.001, 0.002, 0.012, 0.003, -0.001, 0.003, -0.005;
  const Eigen::Matrix3d M = (Eigen::Matrix3d::Identity() + D).inverse();
  std::string matrix;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) matrix += (i + j ? "," : "") + round_trip_decimal(M(i, j));
  const double bias[3] = {400e-9, -250e-9, 150e-9};
  const std::string readings = s.path("readings.csv");
  const auto track =
      dipole::test::run_process(DIPOLE_TRACK_EXE, {"--tle",        s.path("iss.tle"),
                                                   "--start",      "2008-09-20T13:00:00Z",
                                                   "--stop",       "2008-09-20T14:31:35Z",
                                                   "--step",       "1",
                                                   "--attitude",   s.path("turn.csv"),
                                                   "--mag-bias",   triple(bias),
                                                   "--mag-matrix", matrix,
                                                   "--mag-noise",  "1e-8",
                                                   "--seed",       "30",
                                                   "-o",           readings});
  INFO("dipole-track: " << track.err);
  REQUIRE(track.status == 0);
  const auto r = calibrate({"--readings", readings, "--tle", s.path("iss.tle"), "--json"});
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("\"noise_estimated\": true") != std::string::npos);
  CHECK(json_numbers(r.out, "readings", 1)[0] == 5496);
  // sigma from chi2 / 5487: relative sd sqrt(1 / (2 5487)) = 0.95 %, 4 sd 3.8 %
  const double sigma = 1e-8 * std::sqrt(0.5);
  CHECK(std::abs(json_numbers(r.out, "noise_sigma_T", 1)[0] / sigma - 1) < 0.038);
  const std::vector<double> b = json_numbers(r.out, "bias_S_T", 3);
  const std::vector<double> b_sd = json_numbers(r.out, "bias_S_sd_T", 3);
  const std::vector<double> De = json_numbers(r.out, "D", 9);
  const std::vector<double> D_sd = json_numbers(r.out, "D_sd", 9);
  const Eigen::Matrix3d D_true = true_D(M);
  // each of the 9 within 4.5 sd (a false failure below 1e-4 for 9 normals, the sd from an
  // estimated sigma 1 % wide)
  for (int i = 0; i < 3; ++i) {
    INFO("bias " << i << ": " << b[std::size_t(i)] << " +- " << b_sd[std::size_t(i)]);
    CHECK(std::abs(b[std::size_t(i)] - bias[i]) < 4.5 * b_sd[std::size_t(i)]);
    CHECK(b_sd[std::size_t(i)] < 1e-9);  // 7 nT over 5496 readings: the bias known to < 1 nT
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const std::size_t k = std::size_t(3 * i + j);
      INFO("D " << i << j << ": " << De[k] << " +- " << D_sd[k] << ", truth " << D_true(i, j));
      CHECK(std::abs(De[k] - D_true(i, j)) < 4.5 * D_sd[k]);
    }
  // The same readings with the sensor's sigma given: the same estimate (the sigma's scale does
  // not move it: within a thousandth of its sd, far below the JSON's 17 digits' worth)
  const auto given = calibrate(
      {"--readings", readings, "--tle", s.path("iss.tle"), "--json", "--noise-nT", "7.0710678"});
  INFO("given: " << given.err);
  REQUIRE(given.status == 0);
  const std::vector<double> bg = json_numbers(given.out, "bias_S_T", 3);
  for (int i = 0; i < 3; ++i)
    CHECK(std::abs(bg[std::size_t(i)] - b[std::size_t(i)]) < 1e-3 * b_sd[std::size_t(i)]);
}

TEST_CASE("dipole-calibrate warns where the geometry is poorly observable, refuses where not",
          "[calibrate]") {
  // An inertially fixed body on the ISS orbit: the field turns about the orbit's plane only, so
  // the geometry is poor over an hour (reciprocal condition of the information measured 1.1e-5,
  // below the warning's 1e-4 and far above the refusal's sqrt(eps) = 1.5e-8) and unobservable
  // over 15 min (4e-12). 10 nT/sqrt(Hz) at 0.1 Hz: sigma 2.24 nT; M = I: D = 0.
  const scratch s;
  write_text(s.path("iss.tle"),
             "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927\n"
             "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537\n");
  const double bias[3] = {400e-9, -250e-9, 150e-9};
  auto readings_until = [&](const std::string& stop, const std::string& name) {
    const std::string path = s.path(name);
    const auto track = dipole::test::run_process(
        DIPOLE_TRACK_EXE, {"--tle", s.path("iss.tle"), "--start", "2008-09-20T13:00:00Z", "--stop",
                           stop, "--step", "10", "--attitude-inertial", "1,0,0,0", "--mag-bias",
                           triple(bias), "--mag-noise", "1e-8", "--seed", "30", "-o", path});
    INFO("dipole-track: " << track.err);
    REQUIRE(track.status == 0);
    return path;
  };
  const std::string hour = readings_until("2008-09-20T14:00:00Z", "hour.csv");
  const auto r = calibrate({"--readings", hour, "--tle", s.path("iss.tle"), "--json"});
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.rfind("dipole-calibrate: warning: the geometry is poorly observable (reciprocal "
                    "condition ",
                    0) == 0);
  CHECK(r.err.find("below 1e-4") != std::string::npos);
  CHECK(r.err.find('\n') == r.err.size() - 1);  // one line
  CHECK(r.out.find("\"poorly_observable\": true") != std::string::npos);
  const double rc = json_numbers(r.out, "reciprocal_condition", 1)[0];
  CHECK(rc < 1e-4);
  CHECK(rc > 1.5e-8);
  // The estimate is still honest: each parameter within 4.5 of its (now large) standard
  // deviations of the truth (a false failure below 1e-4 for 9 normals).
  const std::vector<double> b = json_numbers(r.out, "bias_S_T", 3);
  const std::vector<double> b_sd = json_numbers(r.out, "bias_S_sd_T", 3);
  const std::vector<double> D = json_numbers(r.out, "D", 9);
  const std::vector<double> D_sd = json_numbers(r.out, "D_sd", 9);
  for (std::size_t i = 0; i < 3; ++i) CHECK(std::abs(b[i] - bias[i]) < 4.5 * b_sd[i]);
  for (std::size_t k = 0; k < 9; ++k) CHECK(std::abs(D[k]) < 4.5 * D_sd[k]);
  // and the text output states the same warning
  const auto text = calibrate({"--readings", hour, "--tle", s.path("iss.tle")});
  CHECK(text.status == 0);
  CHECK(text.err == r.err);

  const std::string quarter = readings_until("2008-09-20T13:15:00Z", "quarter.csv");
  const auto u = calibrate({"--readings", quarter, "--tle", s.path("iss.tle")});
  INFO("stderr: " << u.err);
  CHECK(u.status == 2);
  CHECK(u.out.empty());
  CHECK(u.err.find("quarter.csv: the geometry is unobservable") != std::string::npos);
  CHECK(u.err.find('\n') == u.err.size() - 1);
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

}  // namespace test_dipole_calibrate
