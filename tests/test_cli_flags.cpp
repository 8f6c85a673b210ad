// dipole-csv's every flag, run as a tool, checked for its effect on the output against values
// computed here, independently of the app's own parsing (this file does not include apps/):
// the orbit parameters each flag stands for are written by hand from --help's units, the
// dipole's field comes from the vector computation of tests/support/vector_reference.hpp, the
// IGRF's from the library's synthesis (checked on the official values elsewhere) along an orbit
// built here. Each flag gets a non-default value, so a flag that is ignored, swapped with
// another, or left in degrees fails its test case.
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/dipole.hpp"
// After the dipole headers (scalar.hpp forward-declares AutoDiffScalar).
#include <unsupported/Eigen/AutoDiff>

#include "support/catch.hpp"
#include "support/igrf_scales.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/numbers.hpp"
#include "support/reference_csv.hpp"
#include "support/run_process.hpp"
#include "support/text_file.hpp"
#include "support/tolerance.hpp"
#include "support/vector_reference.hpp"

#ifndef DIPOLE_CSV_PATH
#error "DIPOLE_CSV_PATH must name the dipole-csv binary"
#endif

namespace test_cli_flags {

using dipole::orbit_params;
using dipole::test::process_result;
using dipole::test::run_process;
using dipole::test::slurp;
using Eigen::Vector3d;

namespace {
const std::string csv_app = DIPOLE_CSV_PATH;
using dipole::test::numbers::eps;

// Degrees to radians through a pi written here, not the library's constant.
using dipole::test::numbers::rad;

// The report's run (README's table, n = 20), written out by hand: what the app must use for
// every flag that is not given.
orbit_params<double> report_run() {
  orbit_params<double> p;
  p.moment_Wbm = 7.943e15;
  p.mu_m3_s2 = 3.98601e14;
  p.inclination_rad = rad(90);                  // 80 + 0.5 n deg
  p.radius_m = (6378.14 + 500 + 2 * 20) * 1e3;  // (6378.14 + 500 + 2 n) km
  p.earth_rate_rad_s = 7.29e-5;
  p.tilt_rad = rad(11.7);
  p.raan_rad = 0;
  p.arg_lat0_rad = 0;
  p.gmst0_rad = 0;
  p.pole_lon_rad = rad(-90);
  return p;
}

struct csv_output {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

csv_output parse_csv(const std::string& text) {
  csv_output out;
  std::istringstream in(text);
  std::string line;
  if (std::getline(in, line)) out.header = dipole::test::split_csv_line(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const auto& cell : dipole::test::split_csv_line(line))
      row.push_back(std::strtod(cell.c_str(), nullptr));
    out.rows.push_back(std::move(row));
  }
  return out;
}

csv_output run_csv(const std::vector<std::string>& args) {
  const process_result r = run_process(csv_app, args);
  INFO("dipole-csv stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  return parse_csv(r.out);
}

// A short run that spans about a day, so every phase and rate matters: 25 rows, 3617 s apart.
const std::vector<std::string> grid = {"--samples", "25", "--dt", "3617"};

std::vector<std::string> with_grid(std::vector<std::string> flags) {
  flags.insert(flags.end(), grid.begin(), grid.end());
  return flags;
}

// The app's closed form against the vector computation at time t, in units of K:
// the two paths' 64 eps (tolerance.hpp), the closed form's own bound (its inputs' rounding and
// the phase w0 t's, tolerance.hpp), and the angles rounded once more on one side than the other
// (5 angles, <= 1 ulp of 2 pi = 4 eps each, H moves by <= 2K per radian): 40 eps.
double field_tol_over_K(const orbit_params<double>& p, double t) {
  const double W = p.mean_motion_rad_s() + std::abs(p.earth_rate_rad_s);
  return dipole::test::vector_vs_closed_form_over_K<double> +
         dipole::test::field_bound_over_K<double>(W, t) + 40 * eps;
}

enum class frame { orbit, eci, ecef };

Vector3d expected_field(const orbit_params<double>& p, double t, frame f) {
  switch (f) {
    case frame::eci: return dipole::test::vector_reference_field_N(p, t);
    case frame::ecef: return dipole::test::vector_reference_field_E(p, t);
    default: return dipole::test::vector_reference_field_O(p, t);
  }
}

// Every row: t_k = t0 + k dt, the field against the vector computation, the unit vector
// columns against H / |H| (an exact round trip of the printed H, so 2 eps + the 2 |dH|/|H| of
// unit_vector_bound).
void check_dipole_rows(const csv_output& out, const orbit_params<double>& p, double t0, double dt,
                       std::size_t samples, frame f = frame::orbit) {
  REQUIRE(out.rows.size() == samples);
  const double K = p.field_scale_T();
  double worst = 0;
  for (std::size_t k = 0; k < out.rows.size(); ++k) {
    const auto& row = out.rows[k];
    REQUIRE(row.size() >= 7);
    const double t = t0 + double(k) * dt;
    // t0 + k dt rounded once (or fused): within 1 ulp of the larger of t0 and k dt.
    CHECK(std::abs(row[0] - t) <= eps * std::max(std::abs(t0), double(k) * std::abs(dt)));
    const Vector3d H(row[1], row[2], row[3]);
    const Vector3d ref = expected_field(p, t, f);
    const double tol = field_tol_over_K(p, t) * K;
    worst = std::max(worst, (H - ref).norm() / (tol));
    CHECK((H - ref).norm() <= tol);
    const Vector3d u(row[4], row[5], row[6]);
    CHECK((u - H / H.norm()).norm() <= dipole::test::unit_vector_bound<double>(0, 1));
  }
  INFO("worst |H - vector reference| / tolerance = " << worst);
  CHECK(worst <= 1);
}

// A flag that changes the orbit or the dipole: the rows must follow the parameters p.
void check_dipole_flag(const std::vector<std::string>& flags, const orbit_params<double>& p) {
  INFO("flags: " << [&] {
    std::string s;
    for (const auto& f : flags) s += f + " ";
    return s;
  }());
  const csv_output out = run_csv(with_grid(flags));
  CHECK(out.header.size() == 7);
  check_dipole_rows(out, p, 0, 3617, 25);
  // Not the default: the flag moved the field by far more than the tolerance somewhere.
  const orbit_params<double> d = report_run();
  double moved = 0;
  for (std::size_t k = 0; k < out.rows.size(); ++k) {
    const double t = double(k) * 3617;
    moved = std::max(
        moved, (expected_field(p, t, frame::orbit) - expected_field(d, t, frame::orbit)).norm() /
                   d.field_scale_T());
  }
  CHECK(moved > 1e-6);
}
}  // namespace

TEST_CASE("no flag: the report's run, written out by hand", "[cli][flags]") {
  const csv_output out = run_csv(grid);
  check_dipole_rows(out, report_run(), 0, 3617, 25);
}

TEST_CASE("dipole-csv --n sets i = 80 + 0.5 n deg and r0 = 6878.14 + 2 n km", "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.inclination_rad = rad(80 + 0.5 * 7);
  p.radius_m = (6878.14 + 2 * 7) * 1e3;
  check_dipole_flag({"--n", "7"}, p);
}

TEST_CASE("dipole-csv --inclination-deg is the inclination in degrees", "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.inclination_rad = rad(51.6);
  check_dipole_flag({"--inclination-deg", "51.6"}, p);
}

TEST_CASE("dipole-csv --r0-km is the orbit radius in km", "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.radius_m = 7200.5e3;
  check_dipole_flag({"--r0-km", "7200.5"}, p);
}

TEST_CASE("dipole-csv --altitude-km is the height above 6378.14 km", "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.radius_m = (6378.14 + 780) * 1e3;
  check_dipole_flag({"--altitude-km", "780"}, p);
}

TEST_CASE("dipole-csv --tilt-deg is the dipole's tilt in degrees", "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.tilt_rad = rad(23.4);
  check_dipole_flag({"--tilt-deg", "23.4"}, p);
}

TEST_CASE("dipole-csv --moment is Me in Wb m", "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.moment_Wbm = 6.1e15;
  check_dipole_flag({"--moment", "6.1e15"}, p);
}

TEST_CASE("dipole-csv --mu is the gravitational parameter in m^3/s^2", "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.mu_m3_s2 = 3.2e14;
  check_dipole_flag({"--mu", "3.2e14"}, p);
}

TEST_CASE("dipole-csv --earth-rate is the Earth's rotation rate in rad/s", "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.earth_rate_rad_s = -1.3e-4;
  check_dipole_flag({"--earth-rate", "-1.3e-4"}, p);
}

TEST_CASE("dipole-csv --raan-deg is the ascending node's right ascension in degrees",
          "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.raan_rad = rad(47);
  check_dipole_flag({"--raan-deg", "47"}, p);
}

TEST_CASE("dipole-csv --arg-lat-deg is the argument of latitude at t = 0 in degrees",
          "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.arg_lat0_rad = rad(-33);
  check_dipole_flag({"--arg-lat-deg", "-33"}, p);
}

TEST_CASE("dipole-csv --gmst-deg is the Earth rotation angle at t = 0 in degrees", "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.gmst0_rad = rad(118);
  check_dipole_flag({"--gmst-deg", "118"}, p);
}

TEST_CASE("dipole-csv --pole-lon-deg is the boreal pole's east longitude in degrees",
          "[cli][flags]") {
  orbit_params<double> p = report_run();
  p.pole_lon_rad = rad(61);
  check_dipole_flag({"--pole-lon-deg", "61"}, p);
}

TEST_CASE("dipole-csv --raan-deg and --gmst-deg together, each in its place", "[cli][flags]") {
  // The phase is delta = phi_p + theta0 + 90 deg - Omega: a swap of the two flags changes it.
  orbit_params<double> p = report_run();
  p.raan_rad = rad(-20);
  p.gmst0_rad = rad(75);
  check_dipole_flag({"--raan-deg", "-20", "--gmst-deg", "75"}, p);
}

TEST_CASE("dipole-csv --t0, --dt and --samples: row k is at t0 + k dt, samples rows",
          "[cli][flags]") {
  const orbit_params<double> p = report_run();
  const csv_output out = run_csv({"--t0", "12345.5", "--dt", "3.25", "--samples", "17"});
  check_dipole_rows(out, p, 12345.5, 3.25, 17);
  const csv_output neg = run_csv({"--t0", "-7000", "--dt", "501", "--samples", "30"});
  check_dipole_rows(neg, p, -7000, 501, 30);
}

TEST_CASE("dipole-csv --frame eci and ecef: the components in that frame", "[cli][flags][frames]") {
  orbit_params<double> p = report_run();
  p.raan_rad = rad(33);
  p.arg_lat0_rad = rad(-71);
  p.gmst0_rad = rad(150);
  p.inclination_rad = rad(51.6);
  const std::vector<std::string> geometry = {"--raan-deg", "33",  "--arg-lat-deg",     "-71",
                                             "--gmst-deg", "150", "--inclination-deg", "51.6"};
  for (const auto& [name, f] : {std::pair<std::string, frame>{"orbit", frame::orbit},
                                {"eci", frame::eci},
                                {"ecef", frame::ecef}}) {
    INFO("--frame " << name);
    std::vector<std::string> args = with_grid(geometry);
    args.insert(args.end(), {"--frame", name});
    const csv_output out = run_csv(args);
    REQUIRE(out.header.size() == 7);
    const std::string tag = f == frame::eci ? "_ECI" : f == frame::ecef ? "_ECEF" : "";
    CHECK(out.header[1] == "Hx" + tag + "_T");
    check_dipole_rows(out, p, 0, 3617, 25, f);
  }
}

namespace {
// The vector computation's exact time derivative in frame f, by AutoDiff.
Vector3d expected_rate(const orbit_params<double>& p, double t, frame f) {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const orbit_params<AD> pa = p.cast<AD>();
  const AD ta(t, 1, 0);
  const dipole::Vector3<AD> B = f == frame::eci    ? dipole::test::vector_reference_field_N(pa, ta)
                                : f == frame::ecef ? dipole::test::vector_reference_field_E(pa, ta)
                                                   : dipole::test::vector_reference_field_O(pa, ta);
  return Vector3d(B[0].derivatives()[0], B[1].derivatives()[0], B[2].derivatives()[0]);
}
}  // namespace

TEST_CASE("dipole-csv --rate: the time derivative of the frame's components",
          "[cli][flags][rates]") {
  orbit_params<double> p = report_run();
  p.raan_rad = rad(20);
  p.arg_lat0_rad = rad(10);
  p.gmst0_rad = rad(75);
  const std::vector<std::string> geometry = {"--raan-deg", "20", "--arg-lat-deg", "10",
                                             "--gmst-deg", "75", "--rate"};
  const double K = p.field_scale_T();
  // Rates are at most 2K per component per rad/s of the fastest frequency, 2 w0 + |we|
  // (test_rates.cpp); the two paths differ by the field's tolerance in those units.
  const double W = 2 * p.mean_motion_rad_s() + std::abs(p.earth_rate_rad_s);
  for (const auto& [name, f] : {std::pair<std::string, frame>{"orbit", frame::orbit},
                                {"eci", frame::eci},
                                {"ecef", frame::ecef}}) {
    INFO("--frame " << name);
    std::vector<std::string> args = with_grid(geometry);
    args.insert(args.end(), {"--frame", name});
    const csv_output out = run_csv(args);
    REQUIRE(out.header.size() == 10);
    CHECK(out.header[7].rfind("dHx", 0) == 0);
    check_dipole_rows(out, p, 0, 3617, 25, f);
    for (const auto& row : out.rows) {
      const double t = row[0];
      const Vector3d dH(row[7], row[8], row[9]);
      const double tol = field_tol_over_K(p, t) * 2 * K * W;
      CHECK((dH - expected_rate(p, t, f)).norm() <= tol);
    }
  }
}

namespace {
// The IGRF along the orbit p at time t in frame f, from the library's synthesis at a position
// built here: r_E = r0 r_hat turned by -theta, B_E from the model, back by +theta.
Vector3d expected_igrf(const orbit_params<double>& p, const dipole::igrf_model<double>& m, double t,
                       frame f) {
  const auto s = dipole::test::vector_reference_at(p, t);
  const Vector3d r_E = dipole::test::vector_reference_to_E(s, Vector3d(p.radius_m * s.r_hat));
  const Vector3d B_E = m.field_E(r_E);
  if (f == frame::ecef) return B_E;
  const double c = std::cos(s.theta), sn = std::sin(s.theta);
  const Vector3d B_N(c * B_E[0] - sn * B_E[1], sn * B_E[0] + c * B_E[1], B_E[2]);
  return f == frame::eci ? B_N : dipole::test::vector_reference_to_O(s, B_N);
}

void check_igrf_rows(const csv_output& out, const orbit_params<double>& p, double year, int degree,
                     frame f) {
  const auto built = dipole::make_igrf_model<double>(year, degree);
  REQUIRE(built.ok());
  REQUIRE(out.rows.size() == 25);
  for (const auto& row : out.rows) {
    const double t = row[0];
    const Vector3d B(row[1], row[2], row[3]);
    const Vector3d ref = expected_igrf(p, built.value, t, f);
    // Position and rotations rounded differently on the two sides: a few eps of r0 and of the
    // angles (the phase w0 t's 9 eps per radian, tolerance.hpp); the field changes by
    // <= (3 + N) |B| per unit of relative position (degree N). 64 eps + the phase term, times
    // (3 + 13), rounded up to 1024 eps |B| + the phase part.
    const double W = p.mean_motion_rad_s() + std::abs(p.earth_rate_rad_s);
    const double tol = (1024 * eps + 16 * 9 * eps * W * std::abs(t)) * ref.norm();
    CHECK((B - ref).norm() <= tol);
  }
}
}  // namespace

TEST_CASE("dipole-csv --model igrf with --epoch and --max-degree: that model along the orbit",
          "[cli][flags][igrf]") {
  orbit_params<double> p = report_run();
  p.inclination_rad = rad(63);
  p.raan_rad = rad(40);
  p.gmst0_rad = rad(-20);
  for (const auto& [name, f] : {std::pair<std::string, frame>{"orbit", frame::orbit},
                                {"eci", frame::eci},
                                {"ecef", frame::ecef}}) {
    INFO("--frame " << name);
    const csv_output out = run_csv(
        with_grid({"--model", "igrf", "--epoch", "2003.7", "--max-degree", "6", "--inclination-deg",
                   "63", "--raan-deg", "40", "--gmst-deg", "-20", "--frame", name}));
    check_igrf_rows(out, p, 2003.7, 6, f);
  }
  // --model igrf alone: epoch 2025.0, degree 13.
  check_igrf_rows(run_csv(with_grid({"--model", "igrf"})), report_run(), 2025.0, 13, frame::orbit);
  // The three flags each change the rows: a model at another epoch or degree is far off.
  const auto a = run_csv(with_grid({"--model", "igrf", "--epoch", "1965"}));
  const auto b = run_csv(with_grid({"--model", "igrf", "--max-degree", "2"}));
  const auto c = run_csv(with_grid({"--model", "igrf"}));
  check_igrf_rows(a, report_run(), 1965, 13, frame::orbit);
  check_igrf_rows(b, report_run(), 2025.0, 2, frame::orbit);
  CHECK(std::abs(a.rows[3][1] - c.rows[3][1]) > 1e-8);
  CHECK(std::abs(b.rows[3][1] - c.rows[3][1]) > 1e-8);
}

namespace {
using AD1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

// expected_igrf's path on AutoDiff, seeded d/dt = 1: the exact time derivative of those
// columns, through the library's field synthesis (igrf_model::field_E on AutoDiff), not its
// gradient. Also r_E and v_E = dr_E/dt, for the degree-1 dipole check.
dipole::Vector3<AD1> expected_igrf_ad(const orbit_params<double>& p,
                                      const dipole::igrf_model<double>& m, double t, frame f,
                                      dipole::Vector3<AD1>* r_E_out = nullptr) {
  const orbit_params<AD1> pa = p.cast<AD1>();
  const auto s = dipole::test::vector_reference_at(pa, AD1(t, 1, 0));
  const dipole::Vector3<AD1> r_E =
      dipole::test::vector_reference_to_E(s, dipole::Vector3<AD1>(pa.radius_m * s.r_hat));
  if (r_E_out) *r_E_out = r_E;
  const dipole::Vector3<AD1> B_E = m.field_E(r_E);
  if (f == frame::ecef) return B_E;
  using std::cos;
  using std::sin;
  const AD1 c = cos(s.theta), sn = sin(s.theta);
  const dipole::Vector3<AD1> B_N(c * B_E[0] - sn * B_E[1], sn * B_E[0] + c * B_E[1], B_E[2]);
  return f == frame::eci ? B_N : dipole::test::vector_reference_to_O(s, B_N);
}

Vector3d derivative(const dipole::Vector3<AD1>& v) {
  return Vector3d(v[0].derivatives()[0], v[1].derivatives()[0], v[2].derivatives()[0]);
}
}  // namespace

TEST_CASE("dipole-csv --model igrf --rate: the analytic rate is d/dt of the field columns",
          "[cli][flags][igrf][rates]") {
  // The app's rate is G v (the gradient) turned into the frame's rate; the reference is
  // AutoDiff through the field synthesis along the vector computation's path. Both are exact
  // derivatives of the same columns, so they differ by rounding only: each rounds like a
  // synthesis on the gradient's scale (32 eps, igrf_synthesis_rel) times |v| <= r w, w = w0 +
  // |we|; the frame's turning terms (w x B, the rotations) a few roundings of |B| w (16 eps);
  // and the phase's rounding in the state (check_igrf_rows' 16 x 9 eps w |t|) moves the point
  // along the orbit, on the rate's scale (N + 3) |B| w <= 16 |B| w.
  orbit_params<double> p = report_run();
  p.inclination_rad = rad(63);
  p.raan_rad = rad(40);
  p.gmst0_rad = rad(-20);
  const double W = p.mean_motion_rad_s() + std::abs(p.earth_rate_rad_s);
  for (int degree : {1, 6, 13}) {
    const auto built = dipole::make_igrf_model<double>(2003.7, degree);
    REQUIRE(built.ok());
    const auto dip = dipole::make_epoch_dipole<double>(2003.7);
    for (const auto& [name, f] : {std::pair<std::string, frame>{"orbit", frame::orbit},
                                  {"eci", frame::eci},
                                  {"ecef", frame::ecef}}) {
      INFO("--frame " << name << " --max-degree " << degree);
      const csv_output out =
          run_csv(with_grid({"--model", "igrf", "--epoch", "2003.7", "--max-degree",
                             std::to_string(degree), "--inclination-deg", "63", "--raan-deg", "40",
                             "--gmst-deg", "-20", "--frame", name, "--rate"}));
      REQUIRE(out.header.size() == 10);
      CHECK(out.header[7].rfind("dHx", 0) == 0);
      for (const auto& row : out.rows) {
        const double t = row[0];
        const Vector3d dB(row[7], row[8], row[9]);
        dipole::Vector3<AD1> r_E;
        const dipole::Vector3<AD1> ref = expected_igrf_ad(p, built.value, t, f, &r_E);
        const double B = Vector3d(ref[0].value(), ref[1].value(), ref[2].value()).norm();
        const double r = p.radius_m;
        const double tol = (2.0 * dipole::test::igrf_synthesis_rel<double> *
                                dipole::test::gradient_scale_T_m(built.value, r) * r +
                            16 * eps * B + 16 * 9 * eps * W * std::abs(t) * 16 * B) *
                           W;
        CHECK((dB - derivative(ref)).norm() <= tol);
        CHECK(derivative(ref).norm() > 1e6 * tol);  // a bound far below the rate itself
        if (degree == 1 && f == frame::ecef) {
          // Degree 1 is IGRF's centred dipole: the vector dipole's closed-form gradient
          // (vector_dipole::gradient_E) times the Earth-relative velocity gives the same rate.
          const Vector3d rE(r_E[0].value(), r_E[1].value(), r_E[2].value());
          const Vector3d dip_rate = dip.value.vector().gradient_E(rE) * derivative(r_E);
          CHECK((dB - dip_rate).norm() <= tol);
        }
      }
    }
  }
}

TEST_CASE("dipole-csv --epoch with the dipole model: IGRF-14's dipole of that year",
          "[cli][flags][igrf]") {
  // The centred dipole of the epoch from its degree-1 Gauss coefficients, derived here:
  // B0 = sqrt(g10^2 + g11^2 + h11^2) is the equatorial field at r = a, so Me = B0 a^3 (K = Me /
  // r^3 is the closed form's equatorial field); the boreal pole, where the moment's opposite
  // points, is at colatitude acos(-g10 / B0) and east longitude atan2(-h11, -g11).
  const auto m = dipole::make_igrf_model<double>(1987.25).value;
  const double g10 = m.g_T(1, 0), g11 = m.g_T(1, 1), h11 = m.h_T(1, 1);
  const double B0 = std::sqrt(g10 * g10 + g11 * g11 + h11 * h11);
  const double a = 6371.2e3;
  orbit_params<double> p = report_run();
  p.moment_Wbm = B0 * a * a * a;
  p.tilt_rad = std::acos(-g10 / B0);
  p.pole_lon_rad = std::atan2(-h11, -g11);
  check_dipole_flag({"--epoch", "1987.25"}, p);
  // Explicit flags still win over the epoch's values.
  p.tilt_rad = rad(15);
  check_dipole_flag({"--epoch", "1987.25", "--tilt-deg", "15"}, p);
}

namespace {}  // namespace

TEST_CASE("dipole-csv -o, --output, --sync and --threads write the same bytes as standard output",
          "[cli][flags]") {
  // These flags must not change a byte (what --sync adds, an fsync, and what --threads adds,
  // parallel formatting, cannot be seen in the output: see test_cli.cpp for the faults).
  char tmpl[] = "/tmp/dipole-flags-XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  const std::vector<std::string> run = {"--samples", "40000", "--dt", "0.7", "--n", "3"};
  const process_result ref = run_process(csv_app, run);
  REQUIRE(ref.status == 0);
  check_dipole_rows(
      parse_csv(ref.out),
      [] {
        orbit_params<double> p = report_run();
        p.inclination_rad = rad(81.5);
        p.radius_m = (6878.14 + 6) * 1e3;
        return p;
      }(),
      0, 0.7, 40000);
  // Each variant's flags, and the file it writes.
  const std::vector<std::pair<std::vector<std::string>, std::string>> variants = {
      {{"-o", dir + "/a.csv"}, dir + "/a.csv"},
      {{"--output", dir + "/b.csv", "--sync"}, dir + "/b.csv"},
      {{"--threads", "3", "-o", dir + "/c.csv"}, dir + "/c.csv"},
      {{"--threads", "1", "-o", dir + "/d.csv"}, dir + "/d.csv"}};
  for (const auto& [flags, file] : variants) {
    std::vector<std::string> args = run;
    args.insert(args.end(), flags.begin(), flags.end());
    const process_result r = run_process(csv_app, args);
    INFO(flags[0] << " " << flags[1]);
    CHECK(r.status == 0);
    CHECK(r.out.empty());
    CHECK((slurp(file) == ref.out));  // (the bytes are not printed on failure: 5.6 MB)
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST_CASE("every flag in --help has its test here or in test_compare_columns.cpp", "[cli][flags]") {
  // A new flag without a test of its effect fails this list.
  const std::set<std::string> tested = {"--n",
                                        "--inclination-deg",
                                        "--r0-km",
                                        "--altitude-km",
                                        "--tilt-deg",
                                        "--moment",
                                        "--mu",
                                        "--earth-rate",
                                        "--raan-deg",
                                        "--arg-lat-deg",
                                        "--gmst-deg",
                                        "--pole-lon-deg",
                                        "--frame",
                                        "--rate",
                                        "--model",
                                        "--epoch",
                                        "--max-degree",
                                        "--compare",
                                        "--compare-series",
                                        "--compare-model",  // test_wmm_apps.cpp
                                        "--model-file",     // test_model_file_tools.cpp
                                        "--dt",
                                        "--samples",
                                        "--t0",
                                        "--threads",
                                        "--output",
                                        "--sync",
                                        "--first-index",  // test_cli.cpp: sharded runs
                                        "--no-header",    // test_cli.cpp: sharded runs
                                        "--format",  // npy_against_csv.py: bit-exact vs the CSV
                                        "--help",
                                        "--version"};  // --help, --version: test_cli.cpp
  const process_result r = run_process(csv_app, {"--help"});
  REQUIRE(r.status == 0);
  std::set<std::string> in_help;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    // Flags are the option lines' first words: "  --name ..." or "  -o, --output ...".
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      if (w.back() == ',') w.pop_back();
      if (w.rfind("--", 0) == 0 && w.size() > 2 && std::isalpha(static_cast<unsigned char>(w[2])))
        in_help.insert(w.substr(0, w.find_first_of("=[]|):.")));
    }
  }
  for (const auto& flag : in_help) {
    INFO(flag << " is in --help");
    CHECK(tested.count(flag) == 1);
  }
  CHECK(in_help.size() >= 25);
}

}  // namespace test_cli_flags
