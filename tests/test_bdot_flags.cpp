// bdot_example's every flag, run as a tool, checked for its effect on the output against values
// derived here by hand: the time grid from the orbital period, the B-dot law's energy loss
// scaling with the gain (unsaturated) and with the saturation (saturated), and the body-frame
// field's magnitude against the vector computation of tests/support/vector_reference.hpp.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dipole/params.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"
#include "support/reference_csv.hpp"
#include "support/run_process.hpp"
#include "support/vector_reference.hpp"

#ifndef DIPOLE_BDOT_PATH
#error "DIPOLE_BDOT_PATH must name the bdot_example binary"
#endif

namespace test_bdot_flags {

using dipole::test::process_result;
using dipole::test::run_process;

namespace {
using dipole::test::numbers::eps;
using dipole::test::numbers::pi;

// The report's orbit (n = 20), by hand: r0 = 6918.14 km, mu = 3.98601e14 m^3/s^2.
const double r0 = 6918.14e3, mu = 3.98601e14;
const double period_s = 2 * pi * std::sqrt(r0 * r0 * r0 / mu);

struct bdot_run {
  std::vector<std::vector<double>> rows;  // t, wx, wy, wz, |w|, Bx, By, Bz
  std::string text;
};

bdot_run run_bdot(const std::vector<std::string>& args) {
  const process_result r = run_process(DIPOLE_BDOT_PATH, args);
  INFO("bdot_example stderr: " << r.err);
  REQUIRE(r.status == 0);
  bdot_run out;
  out.text = r.out;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "t_s,wx_rad_s,wy_rad_s,wz_rad_s,w_norm_rad_s,Bx_T,By_T,Bz_T");
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const auto& c : dipole::test::split_csv_line(line))
      row.push_back(std::strtod(c.c_str(), nullptr));
    REQUIRE(row.size() == 8);
    out.rows.push_back(std::move(row));
  }
  REQUIRE(out.rows.size() >= 2);
  return out;
}

// Rotational kinetic energy w.J w / 2 with --help's J = diag(0.030, 0.032, 0.008) kg m^2.
double energy(const std::vector<double>& row) {
  return 0.5 * (0.030 * row[1] * row[1] + 0.032 * row[2] * row[2] + 0.008 * row[3] * row[3]);
}

double energy_loss(const bdot_run& r) { return energy(r.rows.front()) - energy(r.rows.back()); }
}  // namespace

TEST_CASE("bdot_example --orbits, --dt, --every: the time grid", "[bdot][flags]") {
  // ceil(X T / dt) steps of dt; a row every N steps, and the last step's.
  const double orbits = 0.02, dt = 0.25;
  const int every = 7;
  const bdot_run r = run_bdot({"--orbits", "0.02", "--dt", "0.25", "--every", "7"});
  const long steps = long(std::ceil(orbits * period_s / dt));
  const long rows = steps / every + 1 + (steps % every != 0 ? 1 : 0);
  REQUIRE(long(r.rows.size()) == rows);
  for (std::size_t k = 0; k + 1 < r.rows.size(); ++k)
    CHECK(r.rows[k][0] == double(k) * every * dt);  // exact: multiples of 2^-2
  CHECK(r.rows.back()[0] == double(steps) * dt);
  CHECK(r.rows.front()[1] == 0.1);  // the initial rate of --help: (0.10, -0.08, 0.06) rad/s
  CHECK(r.rows.front()[2] == -0.08);
  CHECK(r.rows.front()[3] == 0.06);
}

TEST_CASE("bdot_example --gain: unsaturated, the energy loss is proportional to the gain",
          "[bdot][flags]") {
  // m = -k dB/dt, torque m x B, dE/dt = w.(m x B) = -k |w x B|^2 to first order: linear in k.
  // The loss changes w by dE/E = 2.4e-3 at k = 200 over 0.05 orbit, the integrand by twice
  // that; 1% covers it. At these gains |m| = k |w| |B| <= 1.1e-3 A m^2, far below the
  // saturation 0.2.
  const bdot_run a = run_bdot({"--orbits", "0.05", "--gain", "100"});
  const bdot_run b = run_bdot({"--orbits", "0.05", "--gain", "200"});
  const bdot_run off = run_bdot({"--orbits", "0.05", "--gain", "0"});
  INFO("energy loss: gain 100 " << energy_loss(a) << " J, 200 " << energy_loss(b) << " J, 0 "
                                << energy_loss(off) << " J");
  CHECK(energy_loss(a) > 0);
  CHECK(std::abs(energy_loss(b) / energy_loss(a) - 2) <= 0.02);
  // Gain 0 is torque-free: RK4's drift (1.8e-7 relative over 3 orbits, bdot_example_test.sh)
  // is far below the loss at gain 100.
  CHECK(std::abs(energy_loss(off)) <= 1e-6 * energy(off.rows.front()));
  CHECK(std::abs(energy_loss(off)) < 1e-3 * energy_loss(a));
}

TEST_CASE("bdot_example --m-max: saturated, the energy loss is proportional to the saturation",
          "[bdot][flags]") {
  // At the default gain |k dB/dt| ~ 0.5 A m^2 is far above these limits, so the command is
  // always scaled down to a largest axis of m_max: the torque, hence the loss, scales with
  // m_max (1% as above).
  const bdot_run a = run_bdot({"--orbits", "0.05", "--m-max", "1e-4"});
  const bdot_run b = run_bdot({"--orbits", "0.05", "--m-max", "2e-4"});
  INFO("energy loss: m-max 1e-4 " << energy_loss(a) << " J, 2e-4 " << energy_loss(b) << " J");
  CHECK(energy_loss(a) > 0);
  CHECK(std::abs(energy_loss(b) / energy_loss(a) - 2) <= 0.02);
}

TEST_CASE("bdot_example --magnetometer: another rate estimate, the same field at t = 0",
          "[bdot][flags]") {
  const bdot_run lib = run_bdot({"--orbits", "0.05"});
  const bdot_run mag = run_bdot({"--orbits", "0.05", "--magnetometer"});
  REQUIRE(lib.rows.size() == mag.rows.size());
  CHECK(lib.rows[0] == mag.rows[0]);
  // A backward difference lags the library's rate: the trajectories part (by 0.15 % of the
  // energy loss over 0.05 orbit), while both still detumble.
  double apart = 0;
  for (std::size_t k = 0; k < lib.rows.size(); ++k)
    apart = std::max(apart, std::abs(lib.rows[k][4] - mag.rows[k][4]));
  CHECK(apart > 1e-9);
  CHECK(energy_loss(mag) > 0.5 * energy_loss(lib));
}

namespace {
/// The seconds bdot_example's summary says the command spent saturated.
double saturated_s(const process_result& r) {
  const std::size_t at = r.err.find("saturated ");
  REQUIRE(at != std::string::npos);
  return std::strtod(r.err.c_str() + at + 10, nullptr);
}
}  // namespace

TEST_CASE("bdot_example --magnetometer: the sensor noise reaches the command, seeds are exact",
          "[bdot][flags][magnetometer]") {
  const std::vector<std::string> base = {"--orbits", "0.2", "--magnetometer"};
  auto run = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), base.begin(), base.end());
    const process_result r = run_process(DIPOLE_BDOT_PATH, extra);
    REQUIRE(r.status == 0);
    return r;
  };
  const process_result a = run({}), again = run({}), other = run({"--seed", "2"});
  CHECK(a.out == again.out);  // the same seed: the same bytes
  CHECK(a.out != other.out);  // another seed: other noise, another trajectory
  // The command m = -k (m_k - m_k-1) / dt carries the readings' noise: per axis its standard
  // deviation is k sqrt(2) sigma / dt with sigma = D sqrt(f_s / 2) = D sqrt(1 / (2 dt)). At
  // D = 1e-6 T/sqrt(Hz), dt = 0.5 s, k = 1e5: 0.28 A m^2, above the 0.2 A m^2 limit, so the
  // largest axis saturates on most steps (1 - P(|z| < 0.71)^3 = 0.86 of them for the noise
  // alone). At the default 1e-8 the noise part is 0.0028 A m^2 and saturation is the field's
  // doing, only while the body still turns fast: as with the library's rate (177 s), under
  // 20 % of 0.2 orbit = 229 s.
  const double t_end = 0.2 * period_s;
  const double quiet = saturated_s(a), noisy = saturated_s(run({"--mag-noise", "1e-6"}));
  INFO("saturated: default noise " << quiet << " s, 1e-6 T/sqrt(Hz) " << noisy << " s of "
                                   << t_end);
  CHECK(noisy > 0.6 * t_end);
  CHECK(quiet < 0.2 * t_end);
  const double library = saturated_s(run_process(DIPOLE_BDOT_PATH, {"--orbits", "0.2"}));
  CHECK(std::abs(quiet - library) < 0.02 * t_end);
  // Without noise and quantisation the readings are the field plus the bias, which the
  // difference cancels (to rounding): the trajectory is that of differenced true fields, which
  // detumbles as the library's rate does (test "another rate estimate" above).
  const bdot_run lib = run_bdot({"--orbits", "0.2"});
  const bdot_run clean =
      run_bdot({"--orbits", "0.2", "--magnetometer", "--mag-noise", "0", "--mag-lsb", "0"});
  CHECK(energy_loss(clean) > 0.9 * energy_loss(lib));
  CHECK(energy_loss(clean) < 1.1 * energy_loss(lib));
}

TEST_CASE("bdot_example: the body-frame field has the orbit field's magnitude", "[bdot][field]") {
  // B_body = R B_O with R a rotation: |B_body| = |H(t)| of the report's dipole. R comes from a
  // quaternion integrated by RK4 and normalised (bdot_example.cpp), so |R| = 1 within a few eps;
  // against the vector computation's 64 eps K + the closed form's bound, 128 eps K in all.
  dipole::orbit_params<double> p;
  p.moment_Wbm = 7.943e15;
  p.mu_m3_s2 = mu;
  p.inclination_rad = pi / 2;
  p.radius_m = r0;
  p.earth_rate_rad_s = 7.29e-5;
  p.tilt_rad = 11.7 * pi / 180;
  p.pole_lon_rad = -pi / 2;
  const bdot_run r = run_bdot({"--orbits", "0.3", "--every", "50"});
  const double K = p.field_scale_T();
  double worst = 0;
  for (const auto& row : r.rows) {
    const double B = std::sqrt(row[5] * row[5] + row[6] * row[6] + row[7] * row[7]);
    const double H = dipole::test::vector_reference_field_O(p, row[0]).norm();
    worst = std::max(worst, std::abs(B - H) / (eps * K));
    CHECK(std::abs(B - H) <= 128 * eps * K);
    // |w| column is the norm of the three rate columns.
    CHECK(std::abs(row[4] - std::sqrt(row[1] * row[1] + row[2] * row[2] + row[3] * row[3])) <=
          2 * eps * row[4]);
  }
  INFO("worst ||B_body| - |H|| / (eps K) = " << worst);
  CHECK(worst <= 128);
}

TEST_CASE("bdot_example -o and --output write the bytes of standard output", "[bdot][flags]") {
  char tmpl[] = "/tmp/dipole-bdot-XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  const bdot_run ref = run_bdot({"--orbits", "0.05"});
  for (const std::string flag : {"-o", "--output"}) {
    const process_result r =
        run_process(DIPOLE_BDOT_PATH, {"--orbits", "0.05", flag, dir + "/b.csv"});
    CHECK(r.status == 0);
    CHECK(r.out.empty());
    std::ifstream in(dir + "/b.csv", std::ios::binary);
    CHECK((std::string(std::istreambuf_iterator<char>(in), {}) == ref.text));
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace test_bdot_flags
