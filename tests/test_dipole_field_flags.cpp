// dipole-field's flags, run as a tool, against values computed here: --model dipole against the
// centred dipole written from the degree-1 Gauss coefficients by hand, --max-degree N against
// the library's synthesis truncated at N (checked on the official values elsewhere) at the
// points' positions converted here. (--geodetic and the default model are checked on the
// official check values in test_dipole_field_app.cpp.)
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/igrf.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/reference_csv.hpp"
#include "support/run_process.hpp"

#ifndef DIPOLE_FIELD_EXE
#error "DIPOLE_FIELD_EXE must name the dipole-field binary"
#endif

namespace test_dipole_field_flags {

using Eigen::Vector3d;

namespace {
using dipole::test::numbers::deg;
using dipole::test::numbers::eps;

struct point {
  double year, r_km, colat_deg, lon_deg;
};
// Years before 2030 (no warning on stderr), a pole, both hemispheres, east and west.
const point points[] = {{2021.3, 6800, 37, 250},   {1950.5, 7000, 120, -45},
                        {2000.0, 6371.2, 0, 10},   {1987.25, 12000, 180, 300},
                        {2029.9, 6500, 90.5, 0.1}, {1903.7, 8000, 63.4, -170}};

std::vector<Vector3d> run_field(const std::vector<std::string>& args) {
  std::string input;
  for (const point& p : points) {
    std::ostringstream line;
    line.precision(17);
    line << p.year << ',' << p.r_km << ',' << p.colat_deg << ',' << p.lon_deg << '\n';
    input += line.str();
  }
  const dipole::test::process_result r = dipole::test::run_process(DIPOLE_FIELD_EXE, args, input);
  INFO("dipole-field stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "X_north_nT,Y_east_nT,Z_down_nT,F_nT");
  std::vector<Vector3d> out;
  while (std::getline(in, line)) {
    const auto c = dipole::test::split_csv_line(line);
    REQUIRE(c.size() == 4);
    const Vector3d B(std::strtod(c[0].c_str(), nullptr), std::strtod(c[1].c_str(), nullptr),
                     std::strtod(c[2].c_str(), nullptr));
    CHECK(std::abs(std::strtod(c[3].c_str(), nullptr) - B.norm()) <= 4 * eps * B.norm());
    out.push_back(B);
  }
  REQUIRE(out.size() == std::size(points));
  return out;
}

// The centred dipole of degree 1 in local north/east/down [nT]: V = a^3 (g.r) / r^3 with
// g = (g11, h11, g10), so B = -grad V = (a / r)^3 [3 (g.r_hat) r_hat - g]; north = -e_theta,
// east = e_lambda, down = -r_hat.
Vector3d dipole_NED_nT(const point& p) {
  const auto m = dipole::make_igrf_model<double>(p.year).value;
  const Vector3d g(m.g_T(1, 1), m.h_T(1, 1), m.g_T(1, 0));
  const double th = p.colat_deg * deg, la = p.lon_deg * deg;
  const Vector3d r_hat(std::sin(th) * std::cos(la), std::sin(th) * std::sin(la), std::cos(th));
  const Vector3d e_th(std::cos(th) * std::cos(la), std::cos(th) * std::sin(la), -std::sin(th));
  const Vector3d e_la(-std::sin(la), std::cos(la), 0);
  const double s = 6371.2 / p.r_km;
  const Vector3d B = s * s * s * (3 * g.dot(r_hat) * r_hat - g);
  return Vector3d(-B.dot(e_th), B.dot(e_la), -B.dot(r_hat)) * 1e9;
}
}  // namespace

TEST_CASE("dipole-field --model dipole: the degree-1 centred dipole, by hand", "[app][flags]") {
  const auto got = run_field({"--model", "dipole"});
  const auto full = run_field({});
  for (std::size_t k = 0; k < got.size(); ++k) {
    INFO("point " << k);
    const Vector3d ref = dipole_NED_nT(points[k]);
    // Both are a few dozen roundings of quantities <= |B| (the app through the degree-1
    // synthesis, this through the vector formula): 64 eps |B|.
    CHECK((got[k] - ref).norm() <= 64 * eps * ref.norm());
    CHECK((full[k] - ref).norm() > 10);  // the non-dipole field is thousands of nT here
  }
}

TEST_CASE("dipole-field --max-degree: the model truncated at that degree", "[app][flags]") {
  const auto three = run_field({"--max-degree", "3"});
  const auto full = run_field({});
  for (std::size_t k = 0; k < three.size(); ++k) {
    const point& p = points[k];
    INFO("point " << k);
    for (const int N : {3, 13}) {
      const auto m = dipole::make_igrf_model<double>(p.year, N).value;
      const Vector3d ref = m.field(p.r_km * 1e3, p.colat_deg * deg, p.lon_deg * deg).B_NEDgc * 1e9;
      // Same synthesis, inputs converted on both sides (km -> m, deg -> rad: 1 ulp each, the
      // field moving by (N + 2) |B| per unit of relative position and <= N |B| per radian):
      // 64 eps |B| at degree 13.
      CHECK(((N == 3 ? three[k] : full[k]) - ref).norm() <= 64 * eps * ref.norm());
    }
    CHECK((three[k] - full[k]).norm() > 1);  // degrees 4-13 matter
  }
}

}  // namespace test_dipole_field_flags
