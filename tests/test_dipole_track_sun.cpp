// dipole-track --sun-sensor, tested as a tool: the Sun's direction in body axes against the
// direction from the ephemeris's own GCRF positions to the Sun of dipole/sun_direction.hpp
// (tested against ERFA in test_sun_erfa), turned by the attitude in the test; the lit fraction
// against dipole/earth_shadow.hpp's (tested against ray tracing in test_earth_shadow); the noise's
// spread against its chi-square bounds; the columns' place; and the refusals.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "dipole/earth_shadow.hpp"
#include "dipole/sun_direction.hpp"
#include "support/catch.hpp"
#include "support/chi_square.hpp"
#include "support/circular_orbit_csv.hpp"
#include "support/csv_table.hpp"
#include "support/numbers.hpp"
#include "support/run_process.hpp"

#ifndef DIPOLE_TRACK_EXE
#error "DIPOLE_TRACK_EXE must name the dipole-track binary"
#endif

namespace test_dipole_track_sun {

using dipole::Vector3;

namespace {

using dipole::test::round_trip_decimal;

using dipole::test::numbers::pi;

/// A scratch directory with a circular GCRF orbit (a = 6878 km, i = 51.6 deg) every 60 s from
/// 2025-03-01T00:00:00Z for 100 minutes (the shadow crossed), as eph.csv; positions kept.
struct scratch {
  std::string dir;
  std::vector<Vector3<double>> r_m;
  scratch() {
    char t[] = "/tmp/dipole_track_sun_XXXXXX";
    REQUIRE(mkdtemp(t) != nullptr);
    dir = t;
    const std::string s = dipole::test::circular_orbit_csv(51.6 * pi / 180, 100);
    std::ofstream(eph(), std::ios::binary) << s;
    // The tool reads the same decimal text: km to m as the reader does, one product.
    const dipole::test::table csv = dipole::test::parse_csv(s);
    for (std::size_t k = 0; k < csv.rows.size(); ++k)
      r_m.emplace_back(csv.at(k, "x_km") * 1e3, csv.at(k, "y_km") * 1e3, csv.at(k, "z_km") * 1e3);
  }
  ~scratch() { std::system(("rm -rf '" + dir + "'").c_str()); }
  std::string eph() const { return dir + "/eph.csv"; }
};

dipole::test::process_result track(const scratch& s, std::vector<std::string> args) {
  args.insert(args.begin(), {"--ephemeris", s.eph()});
  return dipole::test::run_process(DIPOLE_TRACK_EXE, args);
}

dipole::test::table run_table(const scratch& s, const std::vector<std::string>& args) {
  const auto r = track(s, args);
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  REQUIRE(r.err.empty());
  return dipole::test::parse_csv(r.out);
}

// The instant of row k: 2025-03-01T00:00:00Z + 60 k s (TAI - UTC = 37 s that day).
dipole::tai_instant row_instant(std::size_t k) {
  return {dipole::tai_at_utc_midnight(dipole::mjd_from_date(2025, 3, 1)) + 60 * std::int64_t(k), 0};
}

}  // namespace

TEST_CASE("dipole-track --sun-sensor 0: the Sun in body axes and the lit fraction",
          "[track][sun]") {
  const scratch s;
  // 90 deg about z: v_B = (v_y, -v_x, v_z) (attitude.hpp: N's x axis has body components (0, 1, 0)).
  const double c = std::sqrt(0.5);
  const dipole::test::table t =
      run_table(s, {"--frame", "gcrf", "--attitude-inertial",
                    round_trip_decimal(c) + ",0,0," + round_trip_decimal(c), "--sun-sensor", "0"});
  REQUIRE(t.rows.size() == s.r_m.size());
  // Last columns, after the field (no magnetometer here).
  REQUIRE(t.names.size() == 16);
  CHECK(t.names[12] == "sx_B");
  CHECK(t.names[15] == "sun_lit");
  int lit = 0, dark = 0;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const dipole::sun_position<double> sun = dipole::sun_position_gcrf<double>(row_instant(k));
    const Vector3<double> u = (sun.r_N_m() - s.r_m[k]).normalized();
    const double f = dipole::conical_shadow<double>(s.r_m[k], sun.r_N_m()).lit_fraction;
    // The same doubles in the same functions: the lit fraction to the bit.
    CHECK(t.at(k, "sun_lit") == f);
    if (f > 0) {
      ++lit;
      // C_BN from cos 45 rounded: entries 0 and +-1 within 2 eps; the direction's own rounding
      // 2 eps per component: 8 eps.
      const double tol = 8 * 2.220446049250313e-16;
      CHECK(std::fabs(t.at(k, "sx_B") + u.y()) <= tol);
      CHECK(std::fabs(t.at(k, "sy_B") - u.x()) <= tol);
      CHECK(std::fabs(t.at(k, "sz_B") - u.z()) <= tol);
    } else {
      ++dark;
      CHECK(std::isnan(t.at(k, "sx_B")));
    }
  }
  CHECK(lit > 50);  // the orbit sees both
  CHECK(dark > 10);
}

TEST_CASE("dipole-track --sun-sensor NOISE: the spread, the seed, the columns' place",
          "[track][sun]") {
  const scratch s;
  const double sigma = 1e-3;
  const std::vector<std::string> base = {"--step", "60", "--attitude-orbit", "--mag-noise", "1e-9"};
  std::vector<std::string> clean_args = base, noisy_args = base;
  clean_args.insert(clean_args.end(), {"--sun-sensor", "0"});
  noisy_args.insert(noisy_args.end(), {"--sun-sensor", round_trip_decimal(sigma), "--seed", "7"});
  const dipole::test::table clean = run_table(s, clean_args);
  const dipole::test::table noisy = run_table(s, noisy_args);
  // After the magnetometer's columns.
  REQUIRE(noisy.names.size() == 19);
  CHECK(noisy.names[14] == "mz_S_T");
  CHECK(noisy.names[15] == "sx_B");
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < clean.rows.size(); ++k) {
    if (!(clean.at(k, "sun_lit") > 0)) continue;
    const Vector3<double> a(clean.at(k, "sx_B"), clean.at(k, "sy_B"), clean.at(k, "sz_B"));
    const Vector3<double> b(noisy.at(k, "sx_B"), noisy.at(k, "sy_B"), noisy.at(k, "sz_B"));
    CHECK(std::fabs(b.norm() - 1) < 1e-15);  // a normalised vector: a few ulps
    const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
    sum += angle * angle / (sigma * sigma);  // chi-square of 2 degrees (the two across-axes)
    ++n;
  }
  const dipole::test::interval bound = dipole::test::mean_chi_square_interval(2, n);
  std::printf("--sun-sensor %g: mean (angle / sigma)^2 = %.3f over %d rows (99.9%% [%.3f, %.3f])\n",
              sigma, sum / n, n, bound.low, bound.high);
  // The across-axes part of n ~ N(0, sigma^2 I_3) after normalising: chi-square of 2 to first
  // order in sigma (the next order, sigma^2 = 1e-6 relative, far inside the bound).
  CHECK(sum / n > bound.low);
  CHECK(sum / n < bound.high);
  // The same seed, the same bytes; another seed, other numbers.
  CHECK(track(s, noisy_args).out == track(s, noisy_args).out);
  std::vector<std::string> other = noisy_args;
  other.back() = "8";
  CHECK(track(s, other).out != track(s, noisy_args).out);
}

TEST_CASE("dipole-track --sun-sensor: refusals", "[track][sun]") {
  const scratch s;
  const auto no_attitude = track(s, {"--sun-sensor", "1e-3"});
  CHECK(no_attitude.status == 2);
  CHECK(no_attitude.err.find("--sun-sensor needs an attitude") != std::string::npos);
  const auto negative = track(s, {"--attitude-orbit", "--sun-sensor", "-1"});
  CHECK(negative.status == 2);
  CHECK(negative.err.find("--sun-sensor") != std::string::npos);
  CHECK(negative.out.empty());
}

}  // namespace test_dipole_track_sun
