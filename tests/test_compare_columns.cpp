// dipole-csv --compare and --compare-series, run as a tool at degree > 1 (where the magnitude
// columns are not zero), every column of the table and of the series against a computation made
// here: the IGRF from the library's synthesis (checked on the official values elsewhere) at
// positions built here, the two dipoles from the vector computation of
// tests/support/vector_reference.hpp with parameters written by hand (the epoch's dipole from
// its Gauss coefficients), and the statistics summed here. No apps/ code is used. Above degree
// 13 (a WMMHR2025 file, the run-time model) the reference field is GeographicLib's.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#if defined(DIPOLE_TEST_GEOGRAPHICLIB)
#include <GeographicLib/MagneticModel.hpp>
#endif

#include "dipole/dipole.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/reference_csv.hpp"
#include "support/run_process.hpp"
#include "support/text_file.hpp"
#include "support/vector_reference.hpp"

#ifndef DIPOLE_CSV_PATH
#error "DIPOLE_CSV_PATH must name the dipole-csv binary"
#endif

namespace test_compare_columns {

using dipole::orbit_params;
using dipole::test::lines_of;
using dipole::test::slurp;
using Eigen::Vector3d;

namespace {
using dipole::test::numbers::deg_per_rad;
using dipole::test::numbers::eps;

using dipole::test::numbers::rad;

// The cells of a Markdown table row "| a | b | ... |", trimmed; "\\|" is a bar inside a cell.
std::vector<std::string> table_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t k = 0; k < line.size(); ++k) {
    if (line[k] == '\\' && k + 1 < line.size() && line[k + 1] == '|') {
      cell += "\\|";
      ++k;
    } else if (line[k] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += line[k];
    }
  }
  // Drop what precedes the first bar and follows the last, and trim the rest.
  if (!cells.empty()) cells.erase(cells.begin());
  for (auto& c : cells) {
    const auto a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    c = a == std::string::npos ? "" : c.substr(a, b - a + 1);
  }
  return cells;
}

double number(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// The IGRF in orbit-frame components at time t (see test_cli_flags.cpp): the position built
// here, turned into the Earth-fixed frame, the model's field, turned back.
Vector3d igrf_O(const orbit_params<double>& p, const dipole::igrf_model<double>& m, double t) {
  const auto s = dipole::test::vector_reference_at(p, t);
  const Vector3d B_E =
      m.field_E(dipole::test::vector_reference_to_E(s, Vector3d(p.radius_m * s.r_hat)));
  const double c = std::cos(s.theta), sn = std::sin(s.theta);
  const Vector3d B_N(c * B_E[0] - sn * B_E[1], sn * B_E[0] + c * B_E[1], B_E[2]);
  return dipole::test::vector_reference_to_O(s, B_N);
}

// One dipole's errors against the IGRF, summed here.
struct errors {
  double sum_angle2 = 0, max_angle = 0, sum_dF2 = 0, max_dF = 0, sum_rel2 = 0, max_rel = 0;
  std::size_t n = 0;
  void add(double angle_deg, double dF_nT, double F_nT) {
    sum_angle2 += angle_deg * angle_deg;
    max_angle = std::max(max_angle, angle_deg);
    sum_dF2 += dF_nT * dF_nT;
    max_dF = std::max(max_dF, std::abs(dF_nT));
    const double rel = dF_nT / F_nT;
    sum_rel2 += rel * rel;
    max_rel = std::max(max_rel, std::abs(rel));
    ++n;
  }
  double rms_angle() const { return std::sqrt(sum_angle2 / double(n)); }
  double rms_dF() const { return std::sqrt(sum_dF2 / double(n)); }
  double rms_rel() const { return std::sqrt(sum_rel2 / double(n)); }
};
}  // namespace

TEST_CASE("dipole-csv --compare at degree 10: every column of the table and of the series",
          "[cli][compare][igrf]") {
  char tmpl[] = "/tmp/dipole-compare-XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  const std::string series_path = dir + "/series.csv";
  const double year = 2012.5, t0 = 100, dt = 2;
  const int degree = 10, samples = 3000;
  const dipole::test::process_result r =
      dipole::test::run_process(DIPOLE_CSV_PATH, {"--compare", "--compare-series",
                                                  series_path, "--inclination-deg",
                                                  "63",        "--r0-km",
                                                  "7000",      "--raan-deg",
                                                  "40",        "--arg-lat-deg",
                                                  "10",        "--gmst-deg",
                                                  "-20",       "--tilt-deg",
                                                  "9",         "--moment",
                                                  "8.1e15",    "--pole-lon-deg",
                                                  "-60",       "--epoch",
                                                  "2012.5",    "--max-degree",
                                                  "10",        "--samples",
                                                  "3000",      "--dt",
                                                  "2",         "--t0",
                                                  "100"});
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());

  // The flags' dipole, by hand, and the epoch's own dipole from its Gauss coefficients:
  // B0 = |(g10, g11, h11)| is the equatorial field at r = a, so Me = B0 a^3; the boreal pole
  // is at colatitude acos(-g10 / B0), east longitude atan2(-h11, -g11).
  orbit_params<double> p;
  p.moment_Wbm = 8.1e15;
  p.mu_m3_s2 = 3.98601e14;
  p.inclination_rad = rad(63);
  p.radius_m = 7000e3;
  p.earth_rate_rad_s = 7.29e-5;
  p.tilt_rad = rad(9);
  p.raan_rad = rad(40);
  p.arg_lat0_rad = rad(10);
  p.gmst0_rad = rad(-20);
  p.pole_lon_rad = rad(-60);
  const auto igrf = dipole::make_igrf_model<double>(year, degree);
  REQUIRE(igrf.ok());
  const double g10 = igrf.value.g_T(1, 0), g11 = igrf.value.g_T(1, 1), h11 = igrf.value.h_T(1, 1);
  const double B0 = std::sqrt(g10 * g10 + g11 * g11 + h11 * h11);
  orbit_params<double> own = p;
  own.moment_Wbm = B0 * 6371.2e3 * 6371.2e3 * 6371.2e3;
  own.tilt_rad = std::acos(-g10 / B0);
  own.pole_lon_rad = std::atan2(-h11, -g11);
  const orbit_params<double> dipoles[2] = {p, own};

  // The series, row by row.
  const auto series = lines_of(slurp(series_path));
  REQUIRE(series.size() == std::size_t(samples) + 1);
  CHECK(series[0] == "t_s,angle_1_deg,dF_1_nT,angle_2_deg,dF_2_nT,F_igrf_nT");
  errors e[2];
  double worst_angle = 0, worst_dF = 0, worst_F = 0;
  for (int k = 0; k < samples; ++k) {
    const auto cells = dipole::test::split_csv_line(series[std::size_t(k) + 1]);
    REQUIRE(cells.size() == 6);
    const double t = t0 + double(k) * dt;
    CHECK(std::abs(number(cells[0]) - t) <= eps * t);
    const Vector3d B_i = igrf_O(p, igrf.value, t);
    const double F = B_i.norm();
    // Both sides' fields are within ~1e-13 of each other relative to |B| (the position's and
    // rotations' roundings times the degree's gradient, test_cli_flags.cpp: 1024 eps, and the
    // dipoles' 64 eps + phase term): dF within 2 such errors, the angle within 2 of them in
    // radians. 2048 eps |B| covers both, plus the phase rounding at t <= 6100 s (9 eps/rad).
    const double W = p.mean_motion_rad_s() + p.earth_rate_rad_s;
    const double rel_tol = 2048 * eps + 32 * 9 * eps * W * t;
    worst_F = std::max(worst_F, std::abs(number(cells[5]) - F * 1e9) / (rel_tol * F * 1e9));
    CHECK(std::abs(number(cells[5]) - F * 1e9) <= rel_tol * F * 1e9);
    for (int d = 0; d < 2; ++d) {
      const Vector3d B_d = dipole::test::vector_reference_field_O(dipoles[d], t);
      const double angle = std::atan2(B_d.cross(B_i).norm(), B_d.dot(B_i)) * deg_per_rad;
      const double dF = (B_d.norm() - F) * 1e9;
      const double got_angle = number(cells[std::size_t(1 + 2 * d)]);
      const double got_dF = number(cells[std::size_t(2 + 2 * d)]);
      worst_angle = std::max(worst_angle, std::abs(got_angle - angle) / (rel_tol * deg_per_rad));
      worst_dF = std::max(worst_dF, std::abs(got_dF - dF) / (rel_tol * 2 * F * 1e9));
      CHECK(std::abs(got_angle - angle) <= rel_tol * deg_per_rad);
      CHECK(std::abs(got_dF - dF) <= rel_tol * 2 * F * 1e9);  // |B_d| <= 2 |B_i| here
      e[d].add(angle, dF, F * 1e9);
    }
  }
  INFO("worst series errors / tolerance: angle " << worst_angle << ", dF " << worst_dF << ", F "
                                                 << worst_F);
  CHECK(worst_angle <= 1);
  // Degree 10: the dipoles miss the magnitude by thousands of nT (not 0, as at degree 1).
  CHECK(e[0].rms_dF() > 100);
  CHECK(e[1].rms_dF() > 100);

  // The table: title, orbit, blank, header, rule, two dipoles.
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == 7);
  CHECK(lines[0].find("(degree 10, epoch 2012.50)") != std::string::npos);
  CHECK(lines[1].find("3000 samples, t = 100 ... 6098 s.") != std::string::npos);
  const auto head = table_cells(lines[3]);
  REQUIRE(head.size() == 10);
  CHECK(head[6] == "\\|B\\| RMS (nT)");
  for (int d = 0; d < 2; ++d) {
    const auto c = table_cells(lines[std::size_t(5 + d)]);
    INFO("table row: " << lines[std::size_t(5 + d)]);
    REQUIRE(c.size() == 10);
    CHECK(c[0] == (d == 0 ? "the flags' dipole" : "IGRF-14 dipole of the epoch"));
    const orbit_params<double>& q = dipoles[d];
    // Printed to 4 significant digits (Me), 2 decimals (angles), 0 (nT), 1 (%): half a unit
    // of the last digit, plus the statistics' own error (far below it).
    CHECK(std::abs(number(c[1]) - q.moment_Wbm) <= 5e-4 * q.moment_Wbm);
    CHECK(std::abs(number(c[2]) - q.tilt_rad * deg_per_rad) <= 0.005 + 1e-9);
    CHECK(std::abs(number(c[3]) - q.pole_lon_rad * deg_per_rad) <= 0.005 + 1e-9);
    CHECK(std::abs(number(c[4]) - e[d].rms_angle()) <= 0.005 + 1e-9);
    CHECK(std::abs(number(c[5]) - e[d].max_angle) <= 0.005 + 1e-9);
    CHECK(std::abs(number(c[6]) - e[d].rms_dF()) <= 0.5 + 1e-6);
    CHECK(std::abs(number(c[7]) - e[d].max_dF) <= 0.5 + 1e-6);
    CHECK(std::abs(number(c[8]) - 100 * e[d].rms_rel()) <= 0.05 + 1e-9);
    CHECK(std::abs(number(c[9]) - 100 * e[d].max_rel) <= 0.05 + 1e-9);
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

#if defined(DIPOLE_TEST_GEOGRAPHICLIB)
// --compare above degree 13: WMMHR2025 (degree 133) read at run time is the compared model.
// The reference field is GeographicLib's MagneticModel on its own conversion of the same COF
// (tests/data/geographiclib/wmmhr2025.wmm, tests/data/PROVENANCE.md) at positions built here;
// the epoch's dipole from the COF's degree-1 rows read here (g(t) = g + (t - 2025) dg).
TEST_CASE("dipole-csv --compare with a degree-133 model file against GeographicLib",
          "[cli][compare][wmmhr][geographiclib]") {
  char tmpl[] = "/tmp/dipole-compare-hr-XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  const std::string series_path = dir + "/series.csv";
  const std::string cof = std::string(DIPOLE_DATA_DIR) + "/WMMHR2025.COF";
  const double year = 2027.3, t0 = 40, dt = 13;
  const int samples = 400;
  const dipole::test::process_result r =
      dipole::test::run_process(DIPOLE_CSV_PATH, {"--compare", "--compare-series",
                                                  series_path, "--model-file",
                                                  cof,         "--inclination-deg",
                                                  "97",        "--r0-km",
                                                  "6720",      "--raan-deg",
                                                  "-70",       "--arg-lat-deg",
                                                  "25",        "--gmst-deg",
                                                  "110",       "--tilt-deg",
                                                  "11",        "--moment",
                                                  "7.9e15",    "--pole-lon-deg",
                                                  "-72",       "--epoch",
                                                  "2027.3",    "--samples",
                                                  "400",       "--dt",
                                                  "13",        "--t0",
                                                  "40"});
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());

  orbit_params<double> p;
  p.moment_Wbm = 7.9e15;
  p.mu_m3_s2 = 3.98601e14;
  p.inclination_rad = rad(97);
  p.radius_m = 6720e3;
  p.earth_rate_rad_s = 7.29e-5;
  p.tilt_rad = rad(11);
  p.raan_rad = rad(-70);
  p.arg_lat0_rad = rad(25);
  p.gmst0_rad = rad(110);
  p.pole_lon_rad = rad(-72);
  // The degree-1 rows "n m g h dg dh" [nT, nT/yr] of the COF, at the epoch (2025.0 + dt).
  long double g10 = 0, g11 = 0, h11 = 0;
  {
    std::ifstream in(cof);
    std::string line;
    std::getline(in, line);  // the header
    int found = 0;
    while (std::getline(in, line) && found < 2) {
      std::istringstream row(line);
      int n = 0, m = 0;
      long double g = 0, h = 0, dg = 0, dh = 0;
      if (!(row >> n >> m >> g >> h >> dg >> dh) || n != 1) continue;
      const long double since = static_cast<long double>(year) - 2025.0L;
      if (m == 0) g10 = (g + since * dg) * 1e-9L;
      if (m == 1) {
        g11 = (g + since * dg) * 1e-9L;
        h11 = (h + since * dh) * 1e-9L;
      }
      ++found;
    }
    REQUIRE(found == 2);
  }
  const long double B0 = std::sqrt(g10 * g10 + g11 * g11 + h11 * h11);
  orbit_params<double> own = p;
  own.moment_Wbm = double(B0 * 6371.2e3L * 6371.2e3L * 6371.2e3L);  // the COF's radius 6371.2 km
  own.tilt_rad = double(std::acos(-g10 / B0));
  own.pole_lon_rad = double(std::atan2(-h11, -g11));
  const orbit_params<double> dipoles[2] = {p, own};

  const GeographicLib::MagneticModel mag("wmmhr2025", DIPOLE_TEST_DATA_DIR "/geographiclib");
  REQUIRE(mag.Degree() == 133);
  // The same model cut at the core's degree 15: the crustal terms, which the series must hold.
  const GeographicLib::MagneticModel core("wmmhr2025", DIPOLE_TEST_DATA_DIR "/geographiclib",
                                          GeographicLib::Geocentric::WGS84(), 15);
  auto field_O = [&](const GeographicLib::MagneticModel& m, double t) {
    const auto s = dipole::test::vector_reference_at(p, t);
    const Vector3d r_E = dipole::test::vector_reference_to_E(s, Vector3d(p.radius_m * s.r_hat));
    double bx, by, bz, bxt, byt, bzt;  // [nT], and the rates (not used)
    m.FieldGeocentric(year, r_E[0], r_E[1], r_E[2], bx, by, bz, bxt, byt, bzt);
    const double c = std::cos(s.theta), sn = std::sin(s.theta);
    const Vector3d B_E = Vector3d(bx, by, bz) * 1e-9;
    const Vector3d B_N(c * B_E[0] - sn * B_E[1], sn * B_E[0] + c * B_E[1], B_E[2]);
    return dipole::test::vector_reference_to_O(s, B_N);
  };

  const auto series = lines_of(slurp(series_path));
  REQUIRE(series.size() == std::size_t(samples) + 1);
  CHECK(series[0] == "t_s,angle_1_deg,dF_1_nT,angle_2_deg,dF_2_nT,F_igrf_nT");
  errors e[2];
  double worst = 0, crustal = 0;
  for (int k = 0; k < samples; ++k) {
    const auto cells = dipole::test::split_csv_line(series[std::size_t(k) + 1]);
    REQUIRE(cells.size() == 6);
    const double t = t0 + double(k) * dt;
    CHECK(std::abs(number(cells[0]) - t) <= eps * t);
    const Vector3d B_i = field_O(mag, t);
    const double F = B_i.norm();
    // Two independent degree-133 syntheses differ by at most 2 x 4 N eps x (sum of the terms'
    // magnitudes <= 2 |B|) (test_wmmhr_geographiclib.cpp), plus the positions' and rotations'
    // roundings of the degree-10 case above (2048 eps |B| and the phase term).
    const double W = p.mean_motion_rad_s() + p.earth_rate_rad_s;
    const double rel_tol = 2 * 4 * 133 * eps * 2 + 2048 * eps + 32 * 9 * eps * W * t;
    worst = std::max(worst, std::abs(number(cells[5]) - F * 1e9) / (rel_tol * F * 1e9));
    crustal = std::max(crustal, std::abs(field_O(core, t).norm() - F) / (rel_tol * F));
    CHECK(std::abs(number(cells[5]) - F * 1e9) <= rel_tol * F * 1e9);
    for (int d = 0; d < 2; ++d) {
      const Vector3d B_d = dipole::test::vector_reference_field_O(dipoles[d], t);
      const double angle = std::atan2(B_d.cross(B_i).norm(), B_d.dot(B_i)) * deg_per_rad;
      const double dF = (B_d.norm() - F) * 1e9;
      CHECK(std::abs(number(cells[std::size_t(1 + 2 * d)]) - angle) <= rel_tol * deg_per_rad);
      CHECK(std::abs(number(cells[std::size_t(2 + 2 * d)]) - dF) <= rel_tol * 2 * F * 1e9);
      e[d].add(angle, dF, F * 1e9);
    }
  }
  INFO("worst |B| error / tolerance " << worst << "; degree 16-133 part / tolerance " << crustal);
  CHECK(worst <= 1);
  // At 350 km the crustal terms move |B| by far more than the tolerance: a series cut at the
  // core would fail the checks above.
  CHECK(crustal > 100);

  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == 7);
  CHECK(lines[0] ==
        "Centred dipoles against WMMHR2025 (degree 133, epoch 2027.30) along the orbit:");
  CHECK(lines[1].find("400 samples, t = 40 ... 5227 s.") != std::string::npos);
  for (int d = 0; d < 2; ++d) {
    const auto c = table_cells(lines[std::size_t(5 + d)]);
    INFO("table row: " << lines[std::size_t(5 + d)]);
    REQUIRE(c.size() == 10);
    CHECK(c[0] == (d == 0 ? "the flags' dipole" : "WMMHR2025 dipole of the epoch"));
    const orbit_params<double>& q = dipoles[d];
    // Printed digits as in the degree-10 case: half a unit of the last one, plus the statistics'
    // own error (far below it).
    CHECK(std::abs(number(c[1]) - q.moment_Wbm) <= 5e-4 * q.moment_Wbm);
    CHECK(std::abs(number(c[2]) - q.tilt_rad * deg_per_rad) <= 0.005 + 1e-9);
    CHECK(std::abs(number(c[3]) - q.pole_lon_rad * deg_per_rad) <= 0.005 + 1e-9);
    CHECK(std::abs(number(c[4]) - e[d].rms_angle()) <= 0.005 + 1e-9);
    CHECK(std::abs(number(c[5]) - e[d].max_angle) <= 0.005 + 1e-9);
    CHECK(std::abs(number(c[6]) - e[d].rms_dF()) <= 0.5 + 1e-6);
    CHECK(std::abs(number(c[7]) - e[d].max_dF) <= 0.5 + 1e-6);
    CHECK(std::abs(number(c[8]) - 100 * e[d].rms_rel()) <= 0.05 + 1e-9);
    CHECK(std::abs(number(c[9]) - 100 * e[d].max_rel) <= 0.05 + 1e-9);
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}
#endif

}  // namespace test_compare_columns
