// --model wmm, --elements and --compare-model as the apps run them: dipole-field against NOAA's
// WMM2025 test values (tests/data/wmm2025_testvalues_visible.txt), its elements against the
// formulas written here, dipole-csv's WMM2025 rows against the library's synthesis at a known
// position, and every new bad input: exit 2, one line naming the value and the set's range, no
// output file. (dipole-track --model wmm is in test_dipole_track.cpp.)
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/igrf.hpp"
#include "dipole/igrf_series.hpp"
#include "dipole/ned.hpp"
#include "dipole/params.hpp"
#include "dipole/wmm2025.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/reference_csv.hpp"
#include "support/run_process.hpp"
#include "support/wmm_test_values.hpp"

#ifndef DIPOLE_FIELD_EXE
#error "DIPOLE_FIELD_EXE must name the dipole-field binary"
#endif
#ifndef DIPOLE_CSV_PATH
#error "DIPOLE_CSV_PATH must name the dipole-csv binary"
#endif

namespace test_wmm_apps {

using dipole::test::process_result;
using dipole::test::run_process;

namespace {

using dipole::test::numbers::deg_per_rad;

std::string text_of(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::vector<std::vector<double>> numbers_of(const std::string& csv, std::string& header) {
  std::istringstream in(csv);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    for (const std::string& c : dipole::test::split_csv_line(line))
      row.push_back(std::strtod(c.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

std::string scratch_path(const std::string& name) {
  return "/tmp/dipole_wmm_apps_" + std::to_string(getpid()) + "_" + name;
}

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

/// A refused run: exit 2, exactly one line on stderr holding every piece, no output file.
void expect_refused(const char* exe, std::vector<std::string> args, const std::string& input,
                    const std::vector<std::string>& pieces) {
  const std::string out = scratch_path("refused.csv");
  args.insert(args.end(), {"-o", out});
  const process_result r = run_process(exe, args, input);
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  for (const std::string& p : pieces) CHECK(r.err.find(p) != std::string::npos);
  CHECK_FALSE(exists(out));
}

std::string wmm_years_text() {
  const dipole::igrf_year_range y = dipole::allowed_years(dipole::wmm2025);
  return "[" + text_of(y.first_year) + ", " + text_of(y.last_year) + "]";
}
std::string wmm_degrees_text() {
  return "[1, " + std::to_string(dipole::allowed_degrees(dipole::wmm2025).max_degree) + "]";
}

}  // namespace

TEST_CASE("dipole-field --model wmm --geodetic --elements reproduces NOAA's test values",
          "[app][wmm][elements]") {
  const auto rows = dipole::test::read_wmm_test_values("wmm2025_testvalues_visible.txt");
  std::string input;
  for (const auto& p : rows)
    input += text_of(p.year) + " " + text_of(p.height_km) + " " + text_of(90.0 - p.lat_deg) + " " +
             text_of(p.lon_deg) + "\n";
  const process_result r =
      run_process(DIPOLE_FIELD_EXE, {"--model", "wmm", "--geodetic", "--elements"}, input);
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());  // no extrapolation warning: WMM2025 has no warning band
  std::string header;
  const auto out = numbers_of(r.out, header);
  CHECK(header == "X_north_nT,Y_east_nT,Z_down_nT,F_nT,D_deg,I_deg,H_nT");
  REQUIRE(out.size() == rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& p = rows[k];
    const auto& v = out[k];
    INFO(p.line);
    REQUIRE(v.size() == 7);
    // NOAA's file: 1e-3 nT for the field and intensities, half of the printed 0.01 deg (plus
    // the decimal parse) for D and I (tests/data/PROVENANCE.md).
    CHECK(std::abs(v[0] - p.X_nT) <= 1e-3);
    CHECK(std::abs(v[1] - p.Y_nT) <= 1e-3);
    CHECK(std::abs(v[2] - p.Z_nT) <= 1e-3);
    CHECK(std::abs(v[3] - p.F_nT) <= 1e-3);
    CHECK(std::abs(v[4] - p.D_deg) <= 0.005 + 1e-9);
    CHECK(std::abs(v[5] - p.I_deg) <= 0.005 + 1e-9);
    CHECK(std::abs(v[6] - p.H_nT) <= 1e-3);
  }
}

TEST_CASE("dipole-field --model wmm --geodetic --elements --sv: NOAA's rates, in column order",
          "[app][wmm][elements][sv]") {
  const auto rows = dipole::test::read_wmm_test_values("wmm2025_testvalues_visible.txt");
  std::string input;
  for (const auto& p : rows)
    input += text_of(p.year) + "," + text_of(p.height_km) + "," + text_of(90.0 - p.lat_deg) + "," +
             text_of(p.lon_deg) + "\n";
  const process_result r =
      run_process(DIPOLE_FIELD_EXE, {"--model", "wmm", "--geodetic", "--elements", "--sv"}, input);
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  std::string header;
  const auto out = numbers_of(r.out, header);
  CHECK(header ==
        "X_north_nT,Y_east_nT,Z_down_nT,F_nT,D_deg,I_deg,H_nT,dX_nT_yr,dY_nT_yr,dZ_nT_yr,dF_nT_yr,"
        "dD_deg_yr,dI_deg_yr,dH_nT_yr");
  REQUIRE(out.size() == rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& p = rows[k];
    const auto& v = out[k];
    INFO(p.line);
    REQUIRE(v.size() == 14);
    // NOAA's file: the nT/yr rates within 1e-5 nT/yr, dD/dt and dI/dt within 1e-5 deg/yr
    // (printed to 1e-6; tests/data/PROVENANCE.md).
    CHECK(std::abs(v[7] - p.dX_nT_yr) <= 1e-5);
    CHECK(std::abs(v[8] - p.dY_nT_yr) <= 1e-5);
    CHECK(std::abs(v[9] - p.dZ_nT_yr) <= 1e-5);
    CHECK(std::abs(v[10] - p.dF_nT_yr) <= 1e-5);
    CHECK(std::abs(v[11] - p.dD_deg_yr) <= 1e-5);
    CHECK(std::abs(v[12] - p.dI_deg_yr) <= 1e-5);
    CHECK(std::abs(v[13] - p.dH_nT_yr) <= 1e-5);
  }
}

TEST_CASE("dipole-field --elements: D I H of the printed X Y Z, for igrf and dipole too",
          "[app][elements]") {
  const std::string input = "2021.3 6800 37 250\n1950.5,7000,120,-45\n2000 6371.2 0 10\n";
  for (const char* model : {"igrf", "dipole"}) {
    const process_result r = run_process(DIPOLE_FIELD_EXE, {"--model", model, "--elements"}, input);
    REQUIRE(r.status == 0);
    std::string header;
    const auto out = numbers_of(r.out, header);
    CHECK(header == "X_north_nT,Y_east_nT,Z_down_nT,F_nT,D_deg,I_deg,H_nT");
    REQUIRE(out.size() == 3);
    for (const auto& v : out) {
      REQUIRE(v.size() == 7);
      const double H = std::hypot(v[0], v[1]);
      // The printed numbers round-trip; D, I, H are a few roundings of them: 1e-12 relative.
      CHECK(std::abs(v[6] - H) <= 1e-12 * H);
      CHECK(std::abs(v[4] - std::atan2(v[1], v[0]) * deg_per_rad) <= 1e-12 * 180.0);
      CHECK(std::abs(v[5] - std::atan2(v[2], H) * deg_per_rad) <= 1e-12 * 180.0);
    }
  }
  // Without --elements the columns are the four of before.
  const process_result plain = run_process(DIPOLE_FIELD_EXE, {}, input);
  CHECK(plain.out.rfind("X_north_nT,Y_east_nT,Z_down_nT,F_nT\n", 0) == 0);
}

TEST_CASE("dipole-field --model wmm --max-degree N is WMM2025 truncated at N", "[app][wmm]") {
  const process_result r = run_process(DIPOLE_FIELD_EXE, {"--model", "wmm", "--max-degree", "4"},
                                       "2028.25 6900 71 33\n");
  REQUIRE(r.status == 0);
  std::string header;
  const auto out = numbers_of(r.out, header);
  REQUIRE(out.size() == 1);
  const auto m12 = dipole::make_igrf_model<double>(2028.25, dipole::wmm2025).value;
  const double colat = 71.0 / deg_per_rad, lon = 33.0 / deg_per_rad;
  const Eigen::Vector3d full = m12.field(6.9e6, colat, lon).B_NEDgc * 1e9;
  // dipole-field's field: the degree-4 WMM series at the year (igrf_series::field_E) on the
  // position and NED frame it makes from the sines (the app's own arithmetic, 6.9e6 m radius).
  const auto series = std::make_unique<dipole::igrf_series<double>>(4, dipole::wmm2025);
  const double colat_app = dipole::deg_to_rad<double>(71.0L),
               lon_app = dipole::deg_to_rad<double>(33.0L);
  const double st = std::sin(colat_app), ct = std::cos(colat_app), sp = std::sin(lon_app),
               cp = std::cos(lon_app);
  const Eigen::Vector3d want =
      dipole::dcm_NED_E_from_trig<double>(st, ct, sp, cp) *
      series->field_E(2028.25, Eigen::Vector3d(6.9e6 * st * cp, 6.9e6 * st * sp, 6.9e6 * ct)) * 1e9;
  const Eigen::Vector3d got(out[0][0], out[0][1], out[0][2]);
  // The same operations but the rotation's order and the nT scaling: a short formula's
  // rounding, 16 eps |B|.
  CHECK((got - want).norm() <= 16 * std::numeric_limits<double>::epsilon() * want.norm());
  CHECK((got - full).norm() > 1.0);  // degrees 5-12 are nT-size: the truncation is real
}

TEST_CASE("dipole-field --model wmm: bad years and degrees are refused with WMM2025's ranges",
          "[app][wmm][bad]") {
  for (const char* year : {"2024.999", "2030.001", "1990"}) {
    const std::string out = scratch_path("field.csv");
    const process_result r = run_process(DIPOLE_FIELD_EXE, {"--model", "wmm", "-o", out},
                                         std::string(year) + " 6800 40 50\n");
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(std::string("'") + year + "'") != std::string::npos);
    CHECK(r.err.find(wmm_years_text()) != std::string::npos);
    CHECK_FALSE(exists(out));
  }
  expect_refused(DIPOLE_FIELD_EXE, {"--model", "wmm", "--max-degree", "13"}, "",
                 {"--max-degree 13", wmm_degrees_text(), "WMM2025"});
  expect_refused(DIPOLE_FIELD_EXE, {"--model", "wmm", "--max-degree", "0"}, "", {"'0'"});
  expect_refused(DIPOLE_FIELD_EXE, {"--model", "wmm2025"}, "", {"wmm2025", "wmm"});
  expect_refused(DIPOLE_FIELD_EXE, {"--model", "dipole", "--max-degree", "3"}, "",
                 {"--max-degree", "--model wmm"});
  expect_refused(DIPOLE_FIELD_EXE, {"--elements=yes"}, "", {"--elements"});
}

TEST_CASE("dipole-csv --model wmm: WMM2025 at the orbit's known first position", "[app][wmm]") {
  // At t = 0 with RAAN, argument of latitude and GMST 0 the satellite is at (r0, 0, 0) in
  // ECEF, exactly (cos 0 = 1, sin 0 = 0).
  const process_result r =
      run_process(DIPOLE_CSV_PATH, {"--model", "wmm", "--epoch", "2027.5", "--frame", "ecef",
                                    "--r0-km", "7000", "--samples", "1"});
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  std::string header;
  const auto out = numbers_of(r.out, header);
  REQUIRE(out.size() == 1);
  const Eigen::Vector3d got(out[0][1], out[0][2], out[0][3]);
  const Eigen::Vector3d r_E(7e6, 0.0, 0.0);
  const Eigen::Vector3d wmm =
      dipole::make_igrf_model<double>(2027.5, dipole::wmm2025).value.field_E(r_E);
  const Eigen::Vector3d igrf = dipole::make_igrf_model<double>(2027.5).value.field_E(r_E);
  // The same synthesis at the same exact position: only the output rotation (identity at
  // GMST 0) could round, 4 eps |B|.
  CHECK((got - wmm).norm() <= 4 * std::numeric_limits<double>::epsilon() * wmm.norm());
  CHECK((got - igrf).norm() > 1e-10);  // and it is not IGRF-14 (they differ by ~nT)
  // Without --epoch the set's default epoch (2025.0) and full degree (12).
  const process_result d = run_process(DIPOLE_CSV_PATH, {"--model", "wmm", "--samples", "3"});
  const process_result e =
      run_process(DIPOLE_CSV_PATH, {"--model", "wmm", "--samples", "3", "--epoch",
                                    text_of(dipole::wmm2025.default_epoch_year), "--max-degree",
                                    std::to_string(dipole::wmm2025.max_degree)});
  REQUIRE(d.status == 0);
  CHECK(d.out == e.out);
}

TEST_CASE("dipole-csv --compare --compare-model wmm holds the dipoles against WMM2025",
          "[app][wmm][compare]") {
  const process_result r = run_process(
      DIPOLE_CSV_PATH, {"--compare", "--compare-model", "wmm", "--samples", "200", "--dt", "30"});
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("Centred dipoles against WMM2025 (degree 12, epoch 2025.00)") !=
        std::string::npos);
  CHECK(r.out.find("| WMM2025 dipole of the epoch |") != std::string::npos);
  const process_result igrf =
      run_process(DIPOLE_CSV_PATH, {"--compare", "--samples", "200", "--dt", "30"});
  REQUIRE(igrf.status == 0);
  CHECK(igrf.out.find("Centred dipoles against IGRF-14 (degree 13") != std::string::npos);
  CHECK(igrf.out.find("| IGRF-14 dipole of the epoch |") != std::string::npos);
  const process_result same = run_process(
      DIPOLE_CSV_PATH, {"--compare", "--compare-model", "igrf", "--samples", "200", "--dt", "30"});
  CHECK(same.out == igrf.out);  // igrf is the default
}

TEST_CASE("dipole-csv: bad --model wmm and --compare-model inputs are refused with one line",
          "[app][wmm][bad]") {
  expect_refused(DIPOLE_CSV_PATH, {"--model", "wmm", "--epoch", "2024.5"}, "",
                 {"--epoch 2024.5", wmm_years_text(), "WMM2025"});
  expect_refused(DIPOLE_CSV_PATH, {"--model", "wmm", "--epoch", "2031"}, "",
                 {"--epoch 2031", wmm_years_text()});
  expect_refused(DIPOLE_CSV_PATH, {"--compare", "--compare-model", "wmm", "--epoch", "2020"}, "",
                 {"--epoch 2020", wmm_years_text()});
  expect_refused(DIPOLE_CSV_PATH, {"--model", "wmm", "--max-degree", "13"}, "",
                 {"--max-degree 13", wmm_degrees_text(), "WMM2025"});
  expect_refused(DIPOLE_CSV_PATH, {"--model", "wmm", "--epoch", "1800"}, "",
                 {"'1800'", "wmm " + wmm_years_text()});
  expect_refused(DIPOLE_CSV_PATH, {"--compare-model", "wmm"}, "", {"--compare-model", "--compare"});
  expect_refused(DIPOLE_CSV_PATH, {"--compare", "--compare-model", "dipole"}, "",
                 {"--compare-model", "'dipole'", "igrf, wmm"});
  // IGRF-14 still takes the years WMM2025 refuses.
  CHECK(run_process(DIPOLE_CSV_PATH, {"--model", "igrf", "--epoch", "2024.5", "--samples", "1"})
            .status == 0);
}

}  // namespace test_wmm_apps
