// dipole-field --model-file: a built-in set's own file gives the built-in model's output byte
// for byte (field, SV, gradient, elements, both frames); WMMHR2025 (degree 133) gives NOAA's
// published row; every refusal is exit 2 with one line naming the file, line or flag.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/ned.hpp"
#include "dipole/params.hpp"
#include "dipole/sh_model.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/run_process.hpp"
#include "support/sh_deep_set.hpp"

#ifndef DIPOLE_FIELD_EXE
#error "DIPOLE_FIELD_EXE must name the dipole-field binary"
#endif
#ifndef DIPOLE_DATA_DIR
#error "DIPOLE_DATA_DIR must name data/"
#endif

namespace test_model_file_app {

using dipole::test::process_result;
using dipole::test::run_process;

namespace {

const std::string data = DIPOLE_DATA_DIR;

void expect_refused(const std::vector<std::string>& args, const std::string& input,
                    const std::string& what) {
  const process_result r = run_process(DIPOLE_FIELD_EXE, args, input);
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK(r.err.find(what) != std::string::npos);
  CHECK(r.err.find("dipole-field: ") == 0);
}

/// The numbers of output line `line` (1: the first after the header) of a CSV text.
bool read_row(const std::string& out, std::size_t line, std::vector<double>& row) {
  std::size_t at = 0;
  for (std::size_t k = 0; k < line; ++k) {
    at = out.find('\n', at);
    if (at == std::string::npos) return false;
    ++at;
  }
  const std::size_t end = out.find('\n', at);
  if (end == std::string::npos) return false;
  row.clear();
  const std::string text = out.substr(at, end - at);
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    row.push_back(std::strtod(text.substr(from, comma - from).c_str(), nullptr));
    from = comma + 1;
  }
  return true;
}

}  // namespace

TEST_CASE("dipole-field --model-file of a built-in set's file is the built-in model, byte for byte",
          "[model_file][tools]") {
  const std::string igrf_points =
      "1900,6371.2,0,0\n1953.7,7000,45.5,-120\n2020,6500,90,10\n2025,42164,179.999,359\n"
      "2031.5,6371.2,180,33\n";
  const std::string wmm_points = "2025,6371.2,10,0\n2027.5,6471.2,60,120\n2030,7000,170,240\n";
  for (const std::vector<std::string>& extra : {std::vector<std::string>{},
                                                {"--sv", "--elements"},
                                                {"--gradient", "--geodetic"},
                                                {"--max-degree", "5", "--sv"}}) {
    std::vector<std::string> built_in = extra, from_file = extra;
    from_file.insert(from_file.end(), {"--model-file", data + "/igrf14coeffs.txt"});
    const process_result a = run_process(DIPOLE_FIELD_EXE, built_in, igrf_points);
    const process_result b = run_process(DIPOLE_FIELD_EXE, from_file, igrf_points);
    REQUIRE(a.status == 0);
    CHECK(b.status == 0);
    CHECK(a.out == b.out);
    CHECK(a.err == b.err);  // the same extrapolation warning, naming IGRF-14
    built_in.insert(built_in.end(), {"--model", "wmm"});
    from_file.back() = data + "/WMM2025.COF";
    const process_result c = run_process(DIPOLE_FIELD_EXE, built_in, wmm_points);
    const process_result d = run_process(DIPOLE_FIELD_EXE, from_file, wmm_points);
    REQUIRE(c.status == 0);
    CHECK(d.status == 0);
    CHECK(c.out == d.out);
  }
}

TEST_CASE("dipole-field --model-file WMMHR2025.COF: NOAA's row at degree 133",
          "[model_file][tools]") {
  const process_result r =
      run_process(DIPOLE_FIELD_EXE, {"--model-file", data + "/WMMHR2025.COF", "--geodetic", "--sv"},
                  "2025.0,0,10,0\n");
  REQUIRE(r.status == 0);
  const std::size_t nl = r.out.find('\n');
  CHECK(r.out.substr(0, nl) ==
        "X_north_nT,Y_east_nT,Z_down_nT,F_nT,dX_nT_yr,dY_nT_yr,dZ_nT_yr,dF_nT_yr");
  double x = 0, y = 0, z = 0;
  REQUIRE(std::sscanf(r.out.c_str() + nl + 1, "%lf,%lf,%lf", &x, &y, &z) == 3);
  // NOAA prints 0.1 nT: half a printed unit, plus 1e-6 nT of our rounding.
  CHECK(std::fabs(x - 6517.4) <= 0.05 + 1e-6);
  CHECK(std::fabs(y - 144.8) <= 0.05 + 1e-6);
  CHECK(std::fabs(z - 54701.3) <= 0.05 + 1e-6);
}

TEST_CASE("dipole-field --model-file WMMHR2025.COF --sv --gradient: the run-time model's numbers",
          "[model_file][tools]") {
  // Two scattered points (the lane kernel: bit for bit field_E, then rotated and scaled), a
  // grid row of 24 points on one circle (the circle synthesis) and a point near the pole.
  std::string in = "2026.5,400,30,10\n2027,0,170,-50\n";
  for (int k = 0; k < 24; ++k) in += "2026.5,0,52.25," + std::to_string(15 * k) + "\n";
  in += "2026.5,0,1e-9,20\n";
  const process_result r = run_process(
      DIPOLE_FIELD_EXE,
      {"--model-file", data + "/WMMHR2025.COF", "--geodetic", "--sv", "--gradient"}, in);
  REQUIRE(r.status == 0);
  dipole::sh_coefficient_table table;
  std::string why;
  REQUIRE(dipole::io::read_sh_coefficient_file(data + "/WMMHR2025.COF", table, why));
  using dipole::test::numbers::eps;
  std::size_t line = 1;
  std::size_t start = 0;
  while (start < in.size()) {
    const std::size_t nl = in.find('\n', start);
    double year = 0, h_km = 0, colat = 0, lon = 0;
    REQUIRE(std::sscanf(in.c_str() + start, "%lf,%lf,%lf,%lf", &year, &h_km, &colat, &lon) == 4);
    start = nl + 1;
    std::vector<double> row;
    REQUIRE(read_row(r.out, line++, row));
    REQUIRE(row.size() == 4 + 4 + 9);
    const auto m = dipole::make_sh_model<double>(year, table.set());
    REQUIRE(m.ok());
    // The point as the CLI edge converts it (degrees to radians once; sin lat = cos colat).
    const double th = dipole::deg_to_rad<double>(static_cast<long double>(colat)),
                 ph = dipole::deg_to_rad<double>(static_cast<long double>(lon));
    const double st = std::sin(th), ct = std::cos(th), sp = std::sin(ph), cp = std::cos(ph);
    const dipole::geocentric_point<double> g =
        dipole::geocentric_from_geodetic_trig<double>(ct, st, sp, cp, h_km * 1e3);
    const dipole::Matrix3<double> C = dipole::dcm_NED_E_from_trig<double>(st, ct, sp, cp);
    const dipole::sh_field_and_rate<double> f = m.value.field_and_rate_E(g.r_E);
    const dipole::Vector3<double> B = C * f.B_E * 1e9, sv = C * f.dB_dt_E * 1e9;
    const dipole::Matrix3<double> G =
        dipole::gradient_NED<double>(m.value.field_and_gradient_E(g.r_E).G_E, C) * 1e12;
    // The scattered points: the same operations (bit for bit without FMA); the row through the
    // circle synthesis within its bound (dipole/detail/sh_circle.hpp, with the degree bound of
    // tests/support/sh_deep_set.hpp). 16 eps of the magnitude: room for a fused build.
    const double S = dipole::test::degree_bound_T(m.value, g.r_E.norm()) * 1e9;
    const double circle = (4.0 * 135 * (1 + 2 * std::sqrt(135.0)) + 8.0 * 133) * eps * S;
    const double tol = 16 * eps * B.norm() + circle;
    const double tol_sv = 16 * eps * sv.norm() + circle;
    for (int i = 0; i < 3; ++i) {
      CHECK(std::fabs(row[std::size_t(i)] - B[i]) <= tol);
      CHECK(std::fabs(row[std::size_t(4 + i)] - sv[i]) <= tol_sv);
    }
    // The gradient, point by point: the same synthesis, rotation and scaling (16 eps |G|: room
    // for a fused build).
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        CHECK(std::fabs(row[std::size_t(8 + 3 * i + k)] - G(i, k)) <= 16 * eps * G.norm());
  }
}

TEST_CASE("dipole-field --model-file refusals: exit 2, one line", "[model_file][tools]") {
  const std::string hr = data + "/WMMHR2025.COF";
  expect_refused({"--model-file", hr, "--model", "igrf"}, "", "--model-file and --model");
  expect_refused({"--model-file", "/nonexistent/x.cof"}, "", "/nonexistent/x.cof: cannot open");
  {
    // An IGRF table of degree 1 with 27 epochs (1900 .. 2030, as IGRF-15's will have): more
    // than the built-in path holds, so the run-time model evaluates it, gradient included.
    const std::string igrf27 = "model_file_app_27_epochs.txt";
    std::string header = "c/s deg ord", years = "g/h n m", rows[3] = {"g 1 0", "g 1 1", "h 1 1"};
    for (int k = 0; k < 27; ++k) {
      header += " IGRF";
      years += " " + std::to_string(1900 + 5 * k) + ".0";
      for (int i = 0; i < 3; ++i) rows[i] += " " + std::to_string((i == 0 ? -30000 : 1000) + k);
    }
    std::FILE* t = std::fopen(igrf27.c_str(), "wb");
    REQUIRE(t != nullptr);
    std::fputs((header + " SV\n" + years + " 2030-35\n").c_str(), t);
    for (const std::string& row : rows) std::fputs((row + " 1.0\n").c_str(), t);
    std::fclose(t);
    const process_result ok =
        run_process(DIPOLE_FIELD_EXE, {"--model-file", igrf27}, "2026,7000,90,0\n");
    CHECK(ok.status == 0);  // the field is offered
    const process_result grad =
        run_process(DIPOLE_FIELD_EXE, {"--model-file", igrf27, "--gradient"}, "2026,7000,90,0\n");
    CHECK(grad.status == 0);  // and the gradient
    std::vector<double> row;
    REQUIRE(read_row(grad.out, 1, row));
    REQUIRE(row.size() == 4 + 9);
    for (double v : row) CHECK(std::isfinite(v));
    // div B = 0: dX/dN + dY/dE + dZ/dD = 0 in any orthonormal basis (the rounding of 9 sums of
    // ~|G| size: 16 eps of the largest entry).
    double gmax = 0;
    for (int k = 4; k < 13; ++k) gmax = std::max(gmax, std::fabs(row[std::size_t(k)]));
    CHECK(std::fabs(row[4] + row[8] + row[12]) <= 16 * 2.220446049250313e-16 * gmax);
    std::remove(igrf27.c_str());
  }
  expect_refused(
      {"--model-file", hr, "--max-degree", "134"}, "",
      "--max-degree 134: max_degree must be in [1, the set's degree]; allowed: [1, 133]");
  expect_refused({"--model-file", data + "/WMM2025.COF", "--max-degree", "13"}, "",
                 "allowed: [1, 12] for WMM2025");
  expect_refused({"--model-file", hr}, "2030.5,6371.2,10,0\n", "line 1: field 1 (decimal_year)");
  // A malformed file: its own line named.
  const std::string bad = "model_file_app_bad.cof";
  std::FILE* f = std::fopen(bad.c_str(), "wb");
  REQUIRE(f != nullptr);
  std::fputs("2025.0 X 1/1/2025\n  1  0 1.0 0.0 0.0 0.0\n  1  1 1.0 2.O 0.0 0.0\n", f);
  std::fclose(f);
  expect_refused({"--model-file", bad}, "", bad + " line 3: h '2.O' is not a number");
  std::remove(bad.c_str());
}

}  // namespace test_model_file_app
