// The 50-digit references at general parameters and phases (tests/data/seed_general_visible.csv:
// random inclination, radius, tilt, moment, mu, Earth rate, RAAN, u0, theta0, pole longitude,
// 0 <= t <= 20000 s), every row through the library (orbit_field_model) and through dipole-csv's
// flags, whose names map one to one onto the file's columns. The expected values were computed
// with mpmath outside the project (tests/data/PROVENANCE.md).
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "dipole/dipole.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/reference_csv.hpp"
#include "support/run_process.hpp"
#include "support/tolerance.hpp"

#ifndef DIPOLE_CSV_PATH
#error "DIPOLE_CSV_PATH must name the dipole-csv binary"
#endif

namespace test_general_reference {

using dipole::test::csv_row;
using Eigen::Vector3d;

namespace {
using dipole::test::numbers::eps;

using dipole::test::numbers::rad;

dipole::orbit_params<double> params_of(const csv_row& row) {
  dipole::orbit_params<double> p;
  p.inclination_rad = rad(row.number("i_deg"));
  p.radius_m = row.number("r0_m");
  p.tilt_rad = rad(row.number("eps_deg"));
  p.moment_Wbm = row.number("Me");
  p.mu_m3_s2 = row.number("mu");
  p.earth_rate_rad_s = row.number("we");
  p.raan_rad = rad(row.number("raan_deg"));
  p.arg_lat0_rad = rad(row.number("u0_deg"));
  p.gmst0_rad = rad(row.number("gmst0_deg"));
  p.pole_lon_rad = rad(row.number("pole_lon_deg"));
  return p;
}

// The file's stated bound (1e-14 + 2e-15 (w0 + we)|t|) K, which tolerance.hpp's
// field_bound_over_K (45 eps + 9 eps per radian of phase) implies in double.
double bound_T(const csv_row& row) {
  const double W = row.number("w0") + std::abs(row.number("we"));
  return (1e-14 + 2e-15 * W * std::abs(row.number("t_s"))) * row.number("K");
}

Vector3d reference_H(const csv_row& row) {
  return Vector3d(row.number("H1"), row.number("H2"), row.number("H3"));
}
}  // namespace

TEST_CASE("general phases: the library matches all 100 50-digit rows", "[reference][general]") {
  const auto rows = dipole::test::read_reference_csv("seed_general_visible.csv");
  REQUIRE(rows.size() == 100);
  double worst = 0, t_max = 0;
  for (const auto& row : rows) {
    INFO("case " << row.text("case"));
    const dipole::orbit_params<double> p = params_of(row);
    REQUIRE(dipole::validate(p).problem == dipole::param_problem::none);
    const dipole::orbit_field_model<double> m(p);
    // K = Me / r0^3 from the rounded inputs against the file's exact one: Me's rounding (u),
    // r0's (3 u through the cube), three operations (3 u): 7 u = 3.5 eps, relative.
    CHECK(std::abs(m.field_scale_T() - row.number("K")) <= 3.5 * eps * row.number("K"));
    // w0 = sqrt(mu / r0^3): mu's rounding and the division (2 u), r0^3 (5 u), halved by the
    // root, plus the root's own u: 4.5 u = 2.25 eps, relative.
    CHECK(std::abs(m.mean_motion_rad_s() - row.number("w0")) <= 2.25 * eps * row.number("w0"));
    const double t = row.number("t_s");
    t_max = std::max(t_max, t);
    const Vector3d H = m.field_O(t);
    const double err = (H - reference_H(row)).norm();
    worst = std::max(worst, err / bound_T(row));
    CHECK(err <= bound_T(row));
    const Vector3d u = dipole::unit_vector(H);
    const Vector3d u_ref(row.number("u1"), row.number("u2"), row.number("u3"));
    CHECK((u - u_ref).norm() <=
          dipole::test::unit_vector_bound<double>(bound_T(row), row.number("Hnorm")));
  }
  INFO("worst |H - reference| / bound = " << worst);
  CHECK(worst <= 1);
  CHECK(t_max > 1e4);  // the phase term of the bound is exercised, not only t = 0
}

TEST_CASE("general phases: dipole-csv's flags reproduce all 100 50-digit rows",
          "[reference][general][cli]") {
  const auto rows = dipole::test::read_reference_csv("seed_general_visible.csv");
  REQUIRE(rows.size() == 100);
  double worst = 0;
  for (const auto& row : rows) {
    INFO("case " << row.text("case"));
    // r0 in km is the file's r0_m / 1000, written as decimal text (exact: r0_m has one decimal).
    const std::string r0_m = row.text("r0_m");
    const std::string::size_type dot = r0_m.find('.');
    REQUIRE(dot != std::string::npos);
    REQUIRE(dot > 3);
    const std::string r0_km =
        r0_m.substr(0, dot - 3) + "." + r0_m.substr(dot - 3, 3) + r0_m.substr(dot + 1);
    const dipole::test::process_result r =
        dipole::test::run_process(DIPOLE_CSV_PATH, {"--inclination-deg",
                                                    row.text("i_deg"),
                                                    "--r0-km",
                                                    r0_km,
                                                    "--tilt-deg",
                                                    row.text("eps_deg"),
                                                    "--moment",
                                                    row.text("Me"),
                                                    "--mu",
                                                    row.text("mu"),
                                                    "--earth-rate",
                                                    row.text("we"),
                                                    "--raan-deg",
                                                    row.text("raan_deg"),
                                                    "--arg-lat-deg",
                                                    row.text("u0_deg"),
                                                    "--gmst-deg",
                                                    row.text("gmst0_deg"),
                                                    "--pole-lon-deg",
                                                    row.text("pole_lon_deg"),
                                                    "--t0",
                                                    row.text("t_s"),
                                                    "--samples",
                                                    "1"});
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    const std::string::size_type nl = r.out.find('\n');
    REQUIRE(nl != std::string::npos);
    const auto cells = dipole::test::split_csv_line(r.out.substr(nl + 1));
    REQUIRE(cells.size() == 7);
    CHECK(std::strtod(cells[0].c_str(), nullptr) == row.number("t_s"));  // t0 read exactly
    const Vector3d H(std::strtod(cells[1].c_str(), nullptr), std::strtod(cells[2].c_str(), nullptr),
                     std::strtod(cells[3].c_str(), nullptr));
    // The app rounds r0 once more (km * 1000): K by 3 u and w0 by 1.5 u relative, the latter a
    // phase error of 1.5 u w0 t with H moving 2K per radian; both far inside the bound's 45 eps
    // and 9 eps per radian of phase, which assume one rounding per input.
    const double err = (H - reference_H(row)).norm();
    worst = std::max(worst, err / bound_T(row));
    CHECK(err <= bound_T(row));
    const Vector3d u(std::strtod(cells[4].c_str(), nullptr), std::strtod(cells[5].c_str(), nullptr),
                     std::strtod(cells[6].c_str(), nullptr));
    const Vector3d u_ref(row.number("u1"), row.number("u2"), row.number("u3"));
    CHECK((u - u_ref).norm() <=
          dipole::test::unit_vector_bound<double>(bound_T(row), row.number("Hnorm")));
  }
  INFO("worst |H - reference| / bound = " << worst);
  CHECK(worst <= 1);
}

}  // namespace test_general_reference
