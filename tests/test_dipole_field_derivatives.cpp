// dipole-field --sv and --gradient, run as a tool: the columns' names and order, the values
// against the library's own entry points at the points converted here (the library's
// gradient and SV are checked against independent references in test_igrf_gradient.cpp and
// test_igrf_sv.cpp), the gradient symmetric and trace-free, the dipole model's closed-form
// gradient and degree-1 SV, and the bad flag combinations.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/epoch_dipole.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf.hpp"
#include "support/catch.hpp"
#include "support/igrf_scales.hpp"
#include "support/numbers.hpp"
#include "support/reference_csv.hpp"
#include "support/run_process.hpp"

#ifndef DIPOLE_FIELD_EXE
#error "DIPOLE_FIELD_EXE must name the dipole-field binary"
#endif

namespace test_dipole_field_derivatives {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
using dipole::test::numbers::deg;
using dipole::test::numbers::eps;

struct point {
  double year, second_km, colat_deg, lon_deg;
};
// Years before 2030, the poles, both hemispheres, an epoch instant (2020.0).
const point points[] = {{2021.3, 6800, 37, 250},   {1950.5, 7000, 120, -45},
                        {2020.0, 6371.2, 0, 10},   {1987.25, 12000, 180, 300},
                        {2029.9, 6500, 90.5, 0.1}, {1903.7, 8000, 63.4, -170}};

struct table {
  std::string header;
  std::vector<std::vector<double>> rows;
};

dipole::test::process_result run_raw(const std::vector<std::string>& args, bool geodetic) {
  std::string input;
  for (const point& p : points) {
    std::ostringstream line;
    line.precision(17);
    // Geodetic: the second field is an altitude; use the radius minus 6371.2 km.
    line << p.year << ',' << (geodetic ? p.second_km - 6371.2 : p.second_km) << ',' << p.colat_deg
         << ',' << p.lon_deg << '\n';
    input += line.str();
  }
  return dipole::test::run_process(DIPOLE_FIELD_EXE, args, input);
}

table run_field(const std::vector<std::string>& args, bool geodetic = false) {
  const auto r = run_raw(args, geodetic);
  INFO("dipole-field stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  std::istringstream in(r.out);
  table t;
  std::getline(in, t.header);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const auto& c : dipole::test::split_csv_line(line))
      row.push_back(std::strtod(c.c_str(), nullptr));
    t.rows.push_back(row);
  }
  REQUIRE(t.rows.size() == std::size(points));
  return t;
}

const std::string field_columns = "X_north_nT,Y_east_nT,Z_down_nT,F_nT";
const std::string sv_columns = ",dX_nT_yr,dY_nT_yr,dZ_nT_yr,dF_nT_yr";
const std::string gradient_columns =
    ",dX_dN_nT_km,dX_dE_nT_km,dX_dD_nT_km,dY_dN_nT_km,dY_dE_nT_km,dY_dD_nT_km,dZ_dN_nT_km,"
    "dZ_dE_nT_km,dZ_dD_nT_km";

/// The point's Earth-fixed position [m] and its NED basis (rows N, E, D in E components).
void place(const point& p, bool geodetic, Vector3d& r_E, Matrix3d& C) {
  const double th = p.colat_deg * deg, la = p.lon_deg * deg;
  C = dipole::dcm_NED_E<double>(th, la);
  if (geodetic) {
    const dipole::geodetic_position<double> g{(90.0 - p.colat_deg) * deg, la,
                                              (p.second_km - 6371.2) * 1e3};
    r_E = dipole::geocentric_from_geodetic(g).r_E;
  } else {
    r_E = p.second_km * 1e3 *
          Vector3d(std::sin(th) * std::cos(la), std::sin(th) * std::sin(la), std::cos(th));
  }
}

}  // namespace

TEST_CASE("dipole-field --gradient: the library's gradient in the output's NED basis",
          "[app][gradient]") {
  for (const bool geodetic : {false, true}) {
    INFO("geodetic " << geodetic);
    std::vector<std::string> args = {"--gradient"};
    if (geodetic) args.push_back("--geodetic");
    const table t = run_field(args, geodetic);
    CHECK(t.header == field_columns + gradient_columns);
    const table plain = run_field(
        geodetic ? std::vector<std::string>{"--geodetic"} : std::vector<std::string>{}, geodetic);
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
      const point& p = points[k];
      INFO("point " << k);
      const auto& row = t.rows[k];
      REQUIRE(row.size() == 13);
      // The field columns are those without --gradient, byte for byte after parsing.
      for (int i = 0; i < 4; ++i) CHECK(row[std::size_t(i)] == plain.rows[k][std::size_t(i)]);
      Matrix3d G_app;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) G_app(i, j) = row[std::size_t(4 + 3 * i + j)];
      const auto m_d = dipole::make_igrf_derivative_model<double>(p.year);
      const auto& m = m_d.model();
      Vector3d r_E;
      Matrix3d C;
      place(p, geodetic, r_E, C);
      const Matrix3d G_ref = dipole::gradient_NED<double>(m_d.field_and_gradient_E(r_E).G_E, C) *
                             1e12;  // T/m -> nT/km
      // The app's series model (interpolated weights) against the rebuilt one, the inputs
      // converted on both sides (1 ulp each, moving G by (N + 3) of the scale per unit of
      // relative position) and the rotation: 2 x 32 eps + 16 eps of the gradient scale.
      const double scale = dipole::test::gradient_scale_T_m(m, r_E.norm()) * 1e12;
      CHECK((G_app - G_ref).cwiseAbs().maxCoeff() <= 80 * eps * scale);
      // Symmetric and trace-free: each entry rounded within that budget.
      CHECK((G_app - G_app.transpose()).cwiseAbs().maxCoeff() <= 80 * eps * scale);
      CHECK(std::abs(G_app.trace()) <= 80 * eps * scale);
      CHECK(G_app.norm() > 1e6 * 80 * eps * scale);
    }
  }
}

TEST_CASE("dipole-field --sv: the library's secular variation and dF", "[app][sv]") {
  for (const bool geodetic : {false, true}) {
    INFO("geodetic " << geodetic);
    std::vector<std::string> args = {"--sv"};
    if (geodetic) args.push_back("--geodetic");
    const table t = run_field(args, geodetic);
    CHECK(t.header == field_columns + sv_columns);
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
      const point& p = points[k];
      INFO("point " << k);
      const auto& row = t.rows[k];
      REQUIRE(row.size() == 8);
      const Vector3d B(row[0], row[1], row[2]), dB(row[4], row[5], row[6]);
      const auto m_d = dipole::make_igrf_derivative_model<double>(p.year);
      Vector3d r_E;
      Matrix3d C;
      place(p, geodetic, r_E, C);
      const Vector3d ref = C * m_d.secular_variation_E_T_per_yr(r_E) * 1e9;
      // The interpolated rate weights against the folded rates, the inputs converted on both
      // sides: 2 x 32 eps + 16 eps of |B| (the rate weights' rounding is relative to the
      // epochs' weights, test_igrf_sv.cpp) in nT per year of epoch span (5 years).
      CHECK((dB - ref).norm() <= 80 * eps * B.norm() / 5.0);
      // dF = B . dB / F, from the printed columns: a 3-term dot product, 4 eps of |dB|.
      CHECK(std::abs(row[7] - B.dot(dB) / row[3]) <= 4 * eps * dB.norm() + 1e-15);
    }
  }
  // At 2020.0 the rate is that of 2020-2025, not 2015-2020: the same as at 2022.
  const auto at = [](const char* year) {
    const auto r =
        dipole::test::run_process(DIPOLE_FIELD_EXE, {"--sv"}, std::string(year) + ",7000,50,20\n");
    REQUIRE(r.status == 0);
    std::istringstream in(r.out);
    std::string header, line;
    std::getline(in, header);
    std::getline(in, line);
    const auto c = dipole::test::split_csv_line(line);
    return Vector3d(std::strtod(c[4].c_str(), nullptr), std::strtod(c[5].c_str(), nullptr),
                    std::strtod(c[6].c_str(), nullptr));
  };
  // The same rate weights, so equal to their rounding in the interpolation (exact here).
  CHECK((at("2020.0") - at("2022.0")).norm() <= 1e-12);
  CHECK((at("2020.0") - at("2019.9999")).norm() > 1e-3);
}

TEST_CASE("dipole-field --sv --gradient: SV columns, then the gradient's", "[app][sv][gradient]") {
  const table both = run_field({"--gradient", "--sv"});
  CHECK(both.header == field_columns + sv_columns + gradient_columns);
  const table sv = run_field({"--sv"}), g = run_field({"--gradient"});
  for (std::size_t k = 0; k < both.rows.size(); ++k) {
    REQUIRE(both.rows[k].size() == 17);
    for (std::size_t i = 0; i < 8; ++i) CHECK(both.rows[k][i] == sv.rows[k][i]);
    for (std::size_t i = 0; i < 9; ++i) CHECK(both.rows[k][8 + i] == g.rows[k][4 + i]);
  }
}

TEST_CASE("dipole-field --model dipole --gradient --sv: the vector dipole and degree 1",
          "[app][gradient][sv]") {
  const table t = run_field({"--model", "dipole", "--sv", "--gradient"});
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const point& p = points[k];
    INFO("point " << k);
    const auto& row = t.rows[k];
    Vector3d r_E;
    Matrix3d C;
    place(p, false, r_E, C);
    const auto dip = dipole::make_epoch_dipole<double>(p.year);
    REQUIRE(dip.ok());
    const Matrix3d G_ref = C * dip.value.vector().gradient_E(r_E) * C.transpose() * 1e12;
    Matrix3d G_app;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) G_app(i, j) = row[std::size_t(8 + 3 * i + j)];
    // Closed form on both sides, inputs converted on both: 64 eps of |G|.
    CHECK((G_app - G_ref).cwiseAbs().maxCoeff() <= 64 * eps * G_ref.norm());
    // The SV: the closed-form field of the degree-1 rates' dipole on both sides (64 eps of
    // |SV|), which is degree 1's SV (test_igrf_sv.cpp derives the bound: 16 eps |SV| plus the
    // model's double rates, 4 eps |B| / step).
    const Vector3d sv_ref = C * dip.value.vector_rate_per_yr().field_E(r_E) * 1e9;
    CHECK((Vector3d(row[4], row[5], row[6]) - sv_ref).norm() <= 64 * eps * sv_ref.norm());
    const auto m1_d = dipole::make_igrf_derivative_model<double>(p.year, 1);
    const Vector3d sv_1 = C * m1_d.secular_variation_E_T_per_yr(r_E) * 1e9;
    CHECK((sv_1 - sv_ref).norm() <=
          16 * eps * sv_ref.norm() + 4 * eps * m1_d.field_E(r_E).norm() * 1e9 / 5.0);
    // Not the full model's: degrees 2-13 change the SV by nT/yr.
    const auto m_d = dipole::make_igrf_derivative_model<double>(p.year);
    CHECK((C * m_d.secular_variation_E_T_per_yr(r_E) * 1e9 - sv_ref).norm() > 0.1);
  }
}

TEST_CASE("dipole-field --sv / --gradient: bad uses are one line and exit 2", "[app][flags]") {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--sv=yes"}, {"--gradient=1"}, {"--sv", "--sv"}, {"--gradient", "--gradient"}}) {
    const auto r = run_raw(args, false);
    INFO(args[0] << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(args[0].substr(0, args[0].find('='))) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);  // one line
  }
}

}  // namespace test_dipole_field_derivatives
