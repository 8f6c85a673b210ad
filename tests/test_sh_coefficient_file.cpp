// The coefficient-file readers (dipole/io/sh_coefficient_file.hpp): IGRF-14's and WMM2025's own
// files read at run time give the compiled-in sets' numbers and models to the bit; WMMHR2025 is
// read whole and reproduces NOAA's published row and test-value table, WMM2015 and WMM2020
// NOAA's test values; every malformed file is refused in one line
// naming the file, the line and what is wrong.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/igrf.hpp"
#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/params.hpp"
#include "dipole/sh_model.hpp"
#include "dipole/wmm2025.hpp"
#include "support/catch.hpp"
#if defined(DIPOLE_HAS_WMMHR2025)
#include "dipole/wmmhr2025.hpp"
#endif

#ifndef DIPOLE_DATA_DIR
#error "DIPOLE_DATA_DIR must name data/"
#endif

using namespace dipole;

namespace {

sh_coefficient_table read_or_fail(const std::string& path) {
  sh_coefficient_table t;
  std::string why;
  INFO(why);
  REQUIRE(io::read_sh_coefficient_file(path, t, why));
  REQUIRE(t.ok());
  return t;
}

/// The file's set equals the compiled-in one entry by entry (the long double values exactly),
/// and its models equal the compiled-in models bit for bit at random points.
void check_same_set(const igrf_coefficient_set& got, const igrf_coefficient_set& want,
                    const std::vector<double>& years) {
  CHECK(std::string(got.name) == want.name);
  CHECK(got.max_degree == want.max_degree);
  REQUIRE(got.num_rows == want.num_rows);
  REQUIRE(got.num_epochs == want.num_epochs);
  CHECK(got.first_epoch_year == want.first_epoch_year);
  CHECK((got.num_epochs == 1 || got.epoch_step_years == want.epoch_step_years));
  CHECK(got.reference_radius_m == want.reference_radius_m);
  CHECK(got.valid_until_year == want.valid_until_year);
  CHECK(got.warn_after_year == want.warn_after_year);
  CHECK(got.default_epoch_year == want.default_epoch_year);
  int differing = 0;
  for (int row = 0; row < want.num_rows; ++row) {
    differing += got.kind[row] != want.kind[row] || got.degree[row] != want.degree[row] ||
                 got.order[row] != want.order[row];
    for (int c = 0; c <= want.num_epochs; ++c)
      differing += got.values_nT[row * (want.num_epochs + 1) + c] !=
                   want.values_nT[row * (want.num_epochs + 1) + c];
  }
  CHECK(differing == 0);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double year : years) {
    const auto compiled = make_igrf_model<double>(year, want);
    const auto run_time = make_sh_model<double>(year, got);
    REQUIRE(compiled.ok());
    REQUIRE(run_time.ok());
    for (int i = 0; i < 50; ++i) {
      const Vector3<double> r(6.4e6 * u(rng), 6.4e6 * u(rng), 6.4e6 * u(rng));
      const Vector3<double> a = compiled.value.field_E(r), b = run_time.value.field_E(r);
      CHECK(a[0] == b[0]);  // bit for bit
      CHECK(a[1] == b[1]);
      CHECK(a[2] == b[2]);
    }
  }
}

/// The reader's verdict on `text`: empty if accepted, else the message.
std::string refusal(const std::string& text) {
  sh_coefficient_table t;
  std::string why;
  if (io::read_sh_coefficient_text(text, "m.cof", t, why)) return "";
  CHECK(why.find('\n') == std::string::npos);  // one line
  CHECK(why.rfind("m.cof", 0) == 0);           // naming the file
  return why.empty() ? "(empty message)" : why;
}

const std::string small_cof =
    "    2025.0            WMM-2025     11/13/2024\n"
    "  1  0  -29351.8       0.0       12.0        0.0\n"
    "  1  1   -1410.8    4545.4        9.7      -21.5\n"
    "  2  0   -2556.6       0.0      -11.6        0.0\n"
    "  2  1    2951.1   -3133.6       -5.2      -27.7\n"
    "  2  2    1649.3    -815.1       -8.0      -12.1\n"
    "999999999999999999999999999999999999999999999999\n"
    "999999999999999999999999999999999999999999999999\n";

const std::string small_igrf =
    "# 14th Generation International Geomagnetic Reference Field\n"
    "c/s deg ord DGRF IGRF SV\n"
    "g/h n m 2020.0 2025.0 2025-30\n"
    "g  1  0 -29404.8 -29350.0 12.6\n"
    "g  1  1  -1450.7  -1410.3 10.0\n"
    "h  1  1   4652.9   4545.5 -21.5\n";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("igrf14coeffs.txt read at run time is igrf14 to the bit", "[sh_file]") {
  const sh_coefficient_table t = read_or_fail(DIPOLE_DATA_DIR "/igrf14coeffs.txt");
  CHECK(std::string(t.set().display_name) == "IGRF-14");
  check_same_set(t.set(), igrf14, {1900.0, 1947.3, 2000.0, 2020.5, 2025.0, 2032.0});
}

TEST_CASE("WMM2025.COF read at run time is wmm2025 to the bit", "[sh_file]") {
  const sh_coefficient_table t = read_or_fail(DIPOLE_DATA_DIR "/WMM2025.COF");
  CHECK(std::string(t.set().display_name) == "WMM2025");
  check_same_set(t.set(), wmm2025, {2025.0, 2027.5, 2030.0});
  // Outside 2025.0-2030.0 the model refuses, as wmm2025 does.
  CHECK(make_sh_model<double>(2030.01, t.set()).error.problem == igrf_problem::year_out_of_range);
  CHECK(make_sh_model<double>(2024.99, t.set()).error.problem == igrf_problem::year_out_of_range);
}

TEST_CASE("WMMHR2025.COF: degree 133, and NOAA's published row", "[sh_file]") {
  const sh_coefficient_table t = read_or_fail(DIPOLE_DATA_DIR "/WMMHR2025.COF");
  const igrf_coefficient_set& s = t.set();
  CHECK(std::string(s.name) == "wmmhr2025");
  CHECK(s.max_degree == 133);
  CHECK(s.num_rows == 133 * 135);  // sum over n = 1..133 of (2n + 1) g and h
  CHECK(s.valid_until_year == 2030.0);
  const auto m = make_sh_model<double>(2025.0, s);
  REQUIRE(m.ok());
  // NOAA's row (WMMHR2025 report's test values, quoted in issue 27): 2025.0, 0 km, 80 N, 0 E.
  const geodetic_ned_field<double> f = m.value.field_geodetic({deg_to_rad<double>(80.0), 0.0, 0.0});
  // Printed to 0.1 nT: half a printed unit, plus 1e-6 nT for our own rounding.
  const double tol_nT = 0.05 + 1e-6;
  CHECK(std::fabs(f.B_NEDgd[0] * 1e9 - 6517.4) <= tol_nT);
  CHECK(std::fabs(f.B_NEDgd[1] * 1e9 - 144.8) <= tol_nT);
  CHECK(std::fabs(f.B_NEDgd[2] * 1e9 - 54701.3) <= tol_nT);
  // float cannot hold the degree (sh_max_degree<float> = 20): refused, or truncated on request.
  CHECK(make_sh_model<float>(2025.0, 133, s).error.problem == igrf_problem::set_degree_unsupported);
  CHECK(make_sh_model<float>(2025.0, s).value.max_degree() == 20);
}

TEST_CASE("a WMM .COF: each malformation is named with its line", "[sh_file]") {
  REQUIRE(refusal(small_cof).empty());
  const auto has = [](const std::string& why, const std::string& what) {
    INFO(why);
    CHECK(why.find(what) != std::string::npos);
  };
  // A missing degree (the last row of n = 2 gone): named after the last row.
  has(refusal(replace(small_cof, "  2  2    1649.3    -815.1       -8.0      -12.1\n", "")),
      "no g coefficient for n 2, m 2");
  has(refusal(replace(small_cof, "  2  1 ", "  2  0 ")), "line 5: n 2, m 0 a second time");
  has(refusal(replace(small_cof, "-1410.8", "-14x0.8")), "line 3: g '-14x0.8' is not a number");
  has(refusal(replace(small_cof, "-11.6", "1e5")), "line 4: dg/dt '1e5' is not a number");
  has(refusal(replace(small_cof, "  2  2 ", "141  2 ")),
      "line 6: degree n '141'; allowed: 1 to 140");
  has(refusal(replace(small_cof, "  2  2 ", "  2  3 ")), "line 6: order m '3'");
  has(refusal(replace(small_cof, "       0.0      -11.6", "       0.5      -11.6")),
      "line 4: h or dh/dt nonzero for m = 0");
  has(refusal(replace(small_cof, "        9.7      -21.5", "        9.7")), "line 3: 5 fields");
  has(refusal(replace(small_cof, "    2025.0 ", "    2025.5 ")), "line 1: epoch '2025.5'");
  has(refusal(replace(small_cof, "    2025.0 ", "    WMM ")), "line 1: header");
  has(refusal(small_cof.substr(0, small_cof.find("9999"))), "line 6: the file ends without");
  has(refusal(small_cof + "  3  0 1.0 0.0 0.0 0.0\n"), "line 9: '  3  0 1.0 0.0 0.0 0.0' after");
  has(refusal(""), "m.cof: empty");
}

TEST_CASE("an IGRF table: each malformation is named with its line", "[sh_file]") {
  REQUIRE(refusal(small_igrf).empty());
  sh_coefficient_table t;
  std::string why;
  REQUIRE(io::read_sh_coefficient_text(small_igrf, "m.cof", t, why));
  CHECK(std::string(t.set().name) == "igrf14");
  CHECK(t.set().num_epochs == 2);
  CHECK(t.set().epoch_step_years == 5);
  CHECK(t.set().valid_until_year == 2035.0);
  CHECK(t.set().warn_after_year == 2030.0);
  const auto has = [](const std::string& w, const std::string& what) {
    INFO(w);
    CHECK(w.find(what) != std::string::npos);
  };
  has(refusal(replace(small_igrf, "h  1  1   4652.9   4545.5 -21.5\n", "")),
      "no h coefficient for n 1, m 1");
  has(refusal(replace(small_igrf, "g  1  1 ", "g  1  0 ")), "line 5: g n 1, m 0 a second time");
  has(refusal(replace(small_igrf, "-1410.3", "-1410,3")), "line 5: column 5 '-1410,3'");
  has(refusal(replace(small_igrf, "h  1  1 ", "h  1  0 ")), "line 6: order m '0'");
  has(refusal(replace(small_igrf, "h  1  1 ", "x  1  1 ")), "line 6: kind 'x'");
  has(refusal(replace(small_igrf, " 12.6\n", "\n")), "line 4: 5 fields; allowed: 6");
  has(refusal(replace(small_igrf, "2025.0 2025-30", "2026.0 2025-30")),
      "line 3: SV column '2025-30'");
  has(refusal(replace(small_igrf, "2025.0 2025-30", "2020.0 2020-25")), "breaks the spacing");
  has(refusal(replace(small_igrf, "g/h n m", "g/h x m")), "line 3: epoch line");
  has(refusal(replace(small_igrf, "g/h n m 2020.0 2025.0 2025-30\n", "")), "line 3: 'g  1  0");
}

namespace {
const std::string small_shc =
    "# 14th Generation International Geomagnetic Reference Field\n"
    "# a comment\n"
    "  1  2  2  2  1\n"
    "     2020.0 2025.0\n"
    "  1  0 -29404.8 -29350.0\n"
    "  1  1  -1450.7  -1410.3\n"
    "  1 -1   4652.9   4545.5\n"
    "  2  0  -2500.0  -2556.0\n"
    "  2  1   2982.0   2951.0\n"
    "  2 -1  -2991.6  -3133.6\n"
    "  2  2   1677.0   1649.3\n"
    "  2 -2   -734.6   -815.1\n";
}  // namespace

TEST_CASE("an SHC rendering of IGRF-14 read at run time is igrf14's model to the bit",
          "[sh_file]") {
  // tests/data/igrf14.shc (gen_igrf14_shc.py): the table's epochs and the predicted 2030.0.
  const sh_coefficient_table t = read_or_fail(DIPOLE_TEST_DATA_DIR "/igrf14.shc");
  const igrf_coefficient_set& s = t.set();
  CHECK(std::string(s.display_name) == "IGRF-14");
  CHECK(s.max_degree == 13);
  CHECK(s.num_epochs == 27);
  CHECK(s.valid_until_year == 2030.0);  // no extrapolation past the last time
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // On the table's epochs and between them: the same interpolated numbers, the same bits.
  for (const double year : {1900.0, 1903.2, 1947.3, 2000.0, 2020.5, 2024.999, 2025.0}) {
    const auto compiled = make_igrf_model<double>(year, igrf14);
    const auto run_time = make_sh_model<double>(year, s);
    REQUIRE(compiled.ok());
    REQUIRE(run_time.ok());
    for (int i = 0; i < 40; ++i) {
      const Vector3<double> r(6.4e6 * u(rng), 6.4e6 * u(rng), 6.4e6 * u(rng));
      const Vector3<double> a = compiled.value.field_E(r), b = run_time.value.field_E(r);
      CHECK(a[0] == b[0]);  // bit for bit
      CHECK(a[1] == b[1]);
      CHECK(a[2] == b[2]);
    }
  }
  // 2025-2030: the SHC's segment to its 2030 column against igrf14's SV extrapolation, the same
  // line through different roundings: g(t) within a few ulps of 3e4 nT (1e-11 nT), so the field
  // within 32 eps |B| of each synthesis (igrf_model's bound) twice, plus 1e-20 T.
  for (const double year : {2026.5, 2030.0}) {
    const auto compiled = make_igrf_model<double>(year, igrf14);
    const auto run_time = make_sh_model<double>(year, s);
    REQUIRE(run_time.ok());
    for (int i = 0; i < 20; ++i) {
      const Vector3<double> r(6.4e6 * u(rng), 6.4e6 * u(rng), 6.4e6 * u(rng));
      const Vector3<double> a = compiled.value.field_E(r), b = run_time.value.field_E(r);
      CHECK((a - b).norm() <= 64 * 2.2e-16 * a.norm() + 1e-20);
    }
  }
  CHECK(make_sh_model<double>(2030.01, s).error.problem == igrf_problem::year_out_of_range);
}

TEST_CASE("an SHC file: each malformation is named with its line", "[sh_file]") {
  REQUIRE(refusal(small_shc).empty());
  sh_coefficient_table t;
  std::string why;
  REQUIRE(io::read_sh_coefficient_text(small_shc, "m.cof", t, why));
  CHECK(t.set().num_epochs == 2);
  CHECK(t.set().first_epoch_year == 2020);
  CHECK(t.set().epoch_step_years == 5);
  CHECK(t.set().valid_until_year == 2025.0);
  // h_1^1 (m = -1) at 2025: the value of its row; its rate the last segment's slope.
  const auto m = make_sh_model<double>(2025.0, t.set());
  REQUIRE(m.ok());
  // nT -> T once in long double then to double: within an ulp (~1e-21 T) of the decimal.
  CHECK(std::fabs(m.value.h_T(1, 1) - 4545.5e-9) <= 2e-21);
  CHECK(std::fabs(m.value.g_T(2, 2) - 1649.3e-9) <= 2e-21);
  const auto has = [](const std::string& w, const std::string& what) {
    INFO(w);
    CHECK(w.find(what) != std::string::npos);
  };
  has(refusal(replace(small_shc, "  2 -2   -734.6   -815.1\n", "")),
      "no h coefficient for n 2, m 2");
  has(refusal(replace(small_shc, "  2  1 ", "  2  0 ")), "line 9: n 2, m 0 a second time");
  has(refusal(replace(small_shc, "  2 -1 ", "  1 -1 ")), "line 10: n 1, m -1 a second time");
  has(refusal(replace(small_shc, "  2 -2 ", "  3 -2 ")),
      "line 12: degree n '3'; allowed: 1 to N_max = 2");
  has(refusal(replace(small_shc, "-1450.7", "-1450.7x")),
      "line 6: column 3 '-1450.7x' is not a number");
  has(refusal(replace(small_shc, "  2  2   1677.0", "  2  3   1677.0")), "line 11: order m '3'");
  has(refusal(replace(small_shc, "  1 -1 ", "  1 -0 ")), "line 7: order m '-0'");
  has(refusal(replace(small_shc, " -2556.0\n", "\n")), "line 8: 3 fields; allowed: 4");
  has(refusal(replace(small_shc, "  1  2  2  2  1", "  1  3  2  2  1")),
      "the highest degree is 2; allowed: N_max = 3");
  has(refusal(replace(small_shc, "  1  2  2  2  1", "  2  2  2  2  1")), "line 3: N_min 2");
  has(refusal(replace(small_shc, "  1  2  2  2  1", "  1  2  2  6  1")), "line 3: spline order 6");
  has(refusal(replace(small_shc, "2020.0 2025.0", "2020.0")),
      "line 4: 1 times; allowed: N_times = 2");
  has(refusal(replace(small_shc, "2020.0 2025.0", "2020.5 2025.0")), "line 4: time '2020.5'");
  has(refusal(replace(small_shc, "2020.0 2025.0", "2025.0 2020.0")), "breaks the spacing");
  has(refusal(replace(small_shc, "  1  2  2  2  1\n     2020.0 2025.0\n", "  1  2  2  2  1\n")),
      "line 4: 4 times");
}

TEST_CASE("WMM2020.COF read at run time reproduces NOAA's published test values", "[sh_file]") {
  // NOAA's rows (README-WMM-COEFS.txt of NOAA's WMM2020COF.zip, 12/10/2019; tests/data/
  // PROVENANCE.md): decimal year, height above WGS84 [km], geodetic lat, lon [deg], X, Y, Z [nT],
  // Xdot, Ydot, Zdot [nT/yr], each printed to 0.1.
  struct row {
    double year, h_km, lat, lon, X, Y, Z, dX, dY, dZ;
  };
  const row rows[] = {
      {2020.0, 66, 14, 143, 34916.8, 70.2, 8114.9, 29.6, -41.4, -46.4},
      {2020.0, 18, 0, 21, 29311.2, 536.0, -14589.0, -0.9, 51.2, 54.5},
      {2020.5, 6, -36, -137, 23948.6, 8791.9, -32897.6, -21.6, -3.8, 65.4},
      {2020.5, 63, 26, 81, 34737.7, 259.2, 30023.4, 5.9, 2.4, 128.2},
  };
  const sh_coefficient_table t = read_or_fail(DIPOLE_TEST_DATA_DIR "/wmm/WMM2020.COF");
  CHECK(std::string(t.set().display_name) == "WMM2020");
  for (const row& w : rows) {
    const auto m = make_sh_model<double>(w.year, t.set());
    REQUIRE(m.ok());
    const double lat = deg_to_rad<double>(w.lat), lon = deg_to_rad<double>(w.lon);
    const geocentric_point<double> p = geocentric_from_geodetic_trig<double>(
        std::sin(lat), std::cos(lat), std::sin(lon), std::cos(lon), w.h_km * 1000.0);
    const Matrix3<double> C =
        dcm_NED_E_from_trig<double>(std::cos(lat), std::sin(lat), std::sin(lon), std::cos(lon));
    const sh_field_and_rate<double> f = m.value.field_and_rate_E(p.r_E);
    const Vector3<double> B = C * f.B_E * 1e9, dB = C * f.dB_dt_E * 1e9;
    // Printed to 0.1 nT (nT/yr): half a printed unit, plus 1e-6 for our own rounding.
    const double tol = 0.05 + 1e-6;
    CHECK(std::fabs(B[0] - w.X) <= tol);
    CHECK(std::fabs(B[1] - w.Y) <= tol);
    CHECK(std::fabs(B[2] - w.Z) <= tol);
    CHECK(std::fabs(dB[0] - w.dX) <= tol);
    CHECK(std::fabs(dB[1] - w.dY) <= tol);
    CHECK(std::fabs(dB[2] - w.dZ) <= tol);
  }
}

namespace {

// A NOAA test-value row: decimal year, height above WGS84 [km], geodetic latitude and longitude
// [deg], X, Y, Z [nT] and their rates [nT/yr].
struct noaa_row {
  double year, h_km, lat, lon, X, Y, Z, dX, dY, dZ;
};

// The rows of a NOAA test-value table (tests/data/wmm/, PROVENANCE.md), '#' lines skipped;
// `columns` gives the 0-based column of each of noaa_row's fields after the position.
std::vector<noaa_row> noaa_rows(const std::string& path, const int (&columns)[6]) {
  std::ifstream in(path);
  std::vector<noaa_row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> v;
    for (double x; fields >> x;) v.push_back(x);
    REQUIRE(v.size() >= 18);
    rows.push_back({v[0], v[1], v[2], v[3], v[std::size_t(columns[0])], v[std::size_t(columns[1])],
                    v[std::size_t(columns[2])], v[std::size_t(columns[3])],
                    v[std::size_t(columns[4])], v[std::size_t(columns[5])]});
  }
  return rows;
}

// X, Y, Z and their rates of a model read at run time at a row's point, in the geodetic NED
// frame [nT, nT/yr].
struct noaa_values {
  Vector3<double> B, dB;
};
noaa_values noaa_values_at(const igrf_coefficient_set& set, const noaa_row& w, int degree) {
  const auto m = make_sh_model<double>(w.year, degree, set);
  REQUIRE(m.ok());
  const double lat = deg_to_rad<double>(w.lat), lon = deg_to_rad<double>(w.lon);
  const geocentric_point<double> p = geocentric_from_geodetic_trig<double>(
      std::sin(lat), std::cos(lat), std::sin(lon), std::cos(lon), w.h_km * 1000.0);
  const Matrix3<double> C =
      dcm_NED_E_from_trig<double>(std::cos(lat), std::sin(lat), std::sin(lon), std::cos(lon));
  const sh_field_and_rate<double> f = m.value.field_and_rate_E(p.r_E);
  return {C * f.B_E * 1e9, C * f.dB_dt_E * 1e9};
}

}  // namespace

TEST_CASE("WMMHR2025.COF read at run time reproduces NOAA's whole test-value table", "[sh_file]") {
  // NOAA's WMMHR2025_TEST_VALUES.txt (tests/data/PROVENANCE.md): 100 points, 2025.0 to 2029.5,
  // 0 to 98 km, X, Y, Z (columns 8-10) and their rates (15-17) printed to 1e-6 nT (nT/yr).
  const std::vector<noaa_row> rows =
      noaa_rows(DIPOLE_TEST_DATA_DIR "/wmm/WMMHR2025_TEST_VALUES.txt", {7, 8, 9, 14, 15, 16});
  REQUIRE(rows.size() == 100);
  const sh_coefficient_table t = read_or_fail(DIPOLE_DATA_DIR "/WMMHR2025.COF");
  // Y, dY/dt, dZ/dt: half a printed unit, plus two independent degree-133 syntheses' rounding
  // (2 x 4 N eps x 2 |B| <= 3e-8 nT at |B| < 6.3e4 nT, test_wmmhr_geographiclib.cpp).
  const double printed_tol = 5e-7 + 3e-8;
  // X, Z, dX/dt: NOAA's table is off its own printed digit there (measured: X 7.2e-4 nT at
  // 2026.5, 12 km, 33 N, 145 W, where pygeomag, independent, gives our X to 1e-6 nT): 1e-3.
  const double noaa_xz_tol = 1e-3;
  Vector3<double> worst = Vector3<double>::Zero(), worst_rate = Vector3<double>::Zero();
  double core_miss = 0;
  for (const noaa_row& w : rows) {
    INFO(w.year << " " << w.h_km << " km " << w.lat << " " << w.lon);
    const noaa_values v = noaa_values_at(t.set(), w, 133);
    const Vector3<double> want(w.X, w.Y, w.Z), want_rate(w.dX, w.dY, w.dZ);
    const Vector3<double> e = (v.B - want).cwiseAbs(), e_rate = (v.dB - want_rate).cwiseAbs();
    worst = worst.cwiseMax(e);
    worst_rate = worst_rate.cwiseMax(e_rate);
    CHECK(e[0] <= noaa_xz_tol);
    CHECK(e[1] <= printed_tol);
    CHECK(e[2] <= noaa_xz_tol);
    CHECK(e_rate[0] <= noaa_xz_tol);
    CHECK(e_rate[1] <= printed_tol);
    CHECK(e_rate[2] <= printed_tol);
    // The core alone (degree 15) misses the table: the crustal field is what is tested.
    core_miss =
        std::max(core_miss, (noaa_values_at(t.set(), w, 15).B - want).cwiseAbs().maxCoeff());
  }
  INFO("worst |X, Y, Z - NOAA| " << worst.transpose() << " nT; rates " << worst_rate.transpose());
  CHECK(core_miss > 10.0);
}

TEST_CASE("WMM2015.COF read at run time reproduces NOAA's published test values", "[sh_file]") {
  // NOAA's WMM2015testvalues.pdf (tests/data/PROVENANCE.md): 12 rows, 2015.0 and 2017.5, 0 and
  // 100 km, 80 N 0 E, 0 N 120 E, 80 S 240 E; X, Y, Z (columns 4-6) and their rates (12-14)
  // printed to 0.1 nT (nT/yr).
  const std::vector<noaa_row> rows =
      noaa_rows(DIPOLE_TEST_DATA_DIR "/wmm/WMM2015testvalues.txt", {4, 5, 6, 12, 13, 14});
  REQUIRE(rows.size() == 12);
  const sh_coefficient_table t = read_or_fail(DIPOLE_TEST_DATA_DIR "/wmm/WMM2015.COF");
  CHECK(std::string(t.set().display_name) == "WMM2015");
  for (const noaa_row& w : rows) {
    INFO(w.year << " " << w.h_km << " km " << w.lat << " " << w.lon);
    const noaa_values v = noaa_values_at(t.set(), w, t.set().max_degree);
    // Printed to 0.1 nT (nT/yr): half a printed unit, plus 1e-6 for our own rounding.
    const double tol = 0.05 + 1e-6;
    CHECK(std::fabs(v.B[0] - w.X) <= tol);
    CHECK(std::fabs(v.B[1] - w.Y) <= tol);
    CHECK(std::fabs(v.B[2] - w.Z) <= tol);
    CHECK(std::fabs(v.dB[0] - w.dX) <= tol);
    CHECK(std::fabs(v.dB[1] - w.dY) <= tol);
    CHECK(std::fabs(v.dB[2] - w.dZ) <= tol);
  }
}

#if defined(DIPOLE_HAS_WMMHR2025)
TEST_CASE("the built-in wmmhr2025 is WMMHR2025.COF read at run time, entry by entry", "[sh_file]") {
  const sh_coefficient_table t = read_or_fail(DIPOLE_DATA_DIR "/WMMHR2025.COF");
  const igrf_coefficient_set& got = t.set();
  const igrf_coefficient_set& want = wmmhr2025;
  CHECK(std::string(got.name) == want.name);
  CHECK(std::string(got.display_name) == want.display_name);
  CHECK(got.max_degree == want.max_degree);
  REQUIRE(got.num_rows == want.num_rows);
  CHECK(got.num_epochs == want.num_epochs);
  CHECK(got.first_epoch_year == want.first_epoch_year);
  CHECK(got.valid_until_year == want.valid_until_year);
  CHECK(got.warn_after_year == want.warn_after_year);
  CHECK(got.default_epoch_year == want.default_epoch_year);
  CHECK(got.reference_radius_m == want.reference_radius_m);
  int differing = 0;
  for (int row = 0; row < want.num_rows; ++row) {
    differing += got.kind[row] != want.kind[row] || got.degree[row] != want.degree[row] ||
                 got.order[row] != want.order[row];
    for (int c = 0; c < 2; ++c)
      differing += got.values_nT[2 * row + c] != want.values_nT[2 * row + c];
  }
  CHECK(differing == 0);
  // Outside 2025.0-2030.0 refused, as WMM2025.
  CHECK(make_sh_model<double>(2030.01, want).error.problem == igrf_problem::year_out_of_range);
  CHECK(make_sh_model<double>(2024.99, want).error.problem == igrf_problem::year_out_of_range);
  CHECK(make_sh_model<double>(2030.0, want).ok());
}
#endif
