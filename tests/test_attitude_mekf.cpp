// The attitude MEKF (dipole/attitude_mekf.hpp) over Monte Carlo runs of a simulated spacecraft:
// the normalised estimation error squared (NEES) of its 6-state within chi-square bounds after
// convergence, convergence from a 30 deg initial error within a stated time for stated sensor
// grades, float against double, and bad inputs as errors.
//
// The simulation is the test's own: a body turning at a constant rate; a gyro with Farrenkopf's
// model discretised as Crassidis & Junkins ("Optimal Estimation of Dynamic Systems", 2nd ed.,
// sec. 7.2.1: omega_meas(k+1) = omega(k+1) + (beta(k+1) + beta(k)) / 2 + (sigma_v^2 / dt +
// sigma_u^2 dt / 12)^(1/2) N, beta(k+1) = beta(k) + sigma_u dt^(1/2) N); a dipole field along a
// circular polar orbit of 95 min; a fixed Sun with the Earth's cylindrical shadow
// (earth_shadow.hpp), no Sun update in the shadow.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "dipole/attitude_mekf.hpp"
#include "dipole/earth_shadow.hpp"
#include "support/attitude_error.hpp"
#include "support/catch.hpp"
#include "support/chi_square.hpp"

using dipole::Matrix3;
using dipole::Vector3;

namespace {

// The sensor grades of the tests.
constexpr double sigma_v = 5e-5;      // gyro ARW [rad/s^(1/2)]: 0.17 deg/h^(1/2), a MEMS gyro
constexpr double sigma_u = 5e-7;      // gyro bias random walk [rad/s^(3/2)]
constexpr double sigma_b0 = 2e-4;     // initial bias spread [rad/s]: 41 deg/h
constexpr double sigma_mag = 100e-9;  // magnetometer noise per axis [T] (3.3 mrad of 30 uT)
constexpr double sigma_sun = 2e-3;    // Sun sensor noise per axis [rad] (0.11 deg)
constexpr double dt = 2.0;            // gyro and sensors at 0.5 Hz [s] (not 1: see the NEES test)

struct world {
  double orbit_rate = 2 * M_PI / 5700.0;
  double radius_m = 6.9e6;
  Vector3<double> sun_N = Vector3<double>(1, 0.4, 0.2).normalized();
  Vector3<double> r_N(double t) const {
    return radius_m * Vector3<double>(std::cos(orbit_rate * t), 0.0, std::sin(orbit_rate * t));
  }
  // A centred dipole, moment along -z: B = B0 (3 (m . r) r - m) [T].
  Vector3<double> field_N(double t) const {
    const Vector3<double> r = r_N(t).normalized(), m(0, 0, -1);
    return 2.5e-5 * (3.0 * m.dot(r) * r - m);
  }
};

using dipole::test::error_angles;

double angle_of(const Eigen::Quaterniond& truth, const Eigen::Quaterniond& est) {
  const Eigen::Quaterniond d = truth * est.conjugate();
  return 2.0 * std::atan2(d.vec().norm(), std::fabs(d.w()));
}

struct run_record {
  std::vector<double> nees;         // per step
  std::vector<double> angle_rad;    // attitude error per step
  std::vector<double> angle_f_rad;  // the float filter's
};

// One Monte Carlo run: the truth, the sensors, the double and float filters. P0's attitude sigma
// is `initial_error_rad` per axis; the initial error is drawn from it (draw_from_P0: the filter's
// own assumption, for the NEES) or is that angle about a random axis.
run_record run(std::uint64_t seed, double duration_s, double initial_error_rad, bool draw_from_P0) {
  const int steps = static_cast<int>(std::lround(duration_s / dt));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> N;
  const world w;
  const Vector3<double> axis = Vector3<double>(N(rng), N(rng), N(rng)).normalized();
  Eigen::Quaterniond truth(
      Eigen::AngleAxisd(2 * M_PI * std::uniform_real_distribution<double>()(rng),
                        Vector3<double>(N(rng), N(rng), N(rng)).normalized()));
  const Vector3<double> omega(0.0011, -0.0008, 0.0013);  // body rate [rad/s], 0.1 deg/s
  Vector3<double> beta = sigma_b0 * Vector3<double>(N(rng), N(rng), N(rng));
  // C_est = (I + [theta x]) C_true to first order, i.e. C_true = (I - [theta x]) C_est.
  const Vector3<double> theta0 =
      draw_from_P0 ? Vector3<double>(initial_error_rad * Vector3<double>(N(rng), N(rng), N(rng)))
                   : Vector3<double>(initial_error_rad * axis);
  const Eigen::Quaterniond q0 =
      Eigen::Quaterniond(Eigen::AngleAxisd(theta0.norm(), theta0.normalized())) * truth;
  dipole::Matrix6<double> P0 = dipole::Matrix6<double>::Zero();
  P0.topLeftCorner<3, 3>().diagonal().setConstant(initial_error_rad * initial_error_rad);
  P0.bottomRightCorner<3, 3>().diagonal().setConstant(sigma_b0 * sigma_b0);
  const dipole::gyro_noise<double> g{sigma_v, sigma_u};
  auto fd = dipole::make_attitude_mekf<double>(q0, Vector3<double>::Zero(), P0, g);
  auto ff = dipole::make_attitude_mekf<float>(q0.cast<float>(), Vector3<float>::Zero(),
                                              P0.cast<float>(), {float(sigma_v), float(sigma_u)});
  REQUIRE(fd.ok());
  REQUIRE(ff.ok());
  run_record rec;
  const double gyro_sigma = std::sqrt(sigma_v * sigma_v / dt + sigma_u * sigma_u * dt / 12.0);
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    // Truth: C <- exp(-[omega x] dt) C, the rotation by |omega| dt about -omega.
    truth = Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * dt, -omega.normalized())) * truth;
    truth.normalize();
    const Vector3<double> beta_next =
        beta + sigma_u * std::sqrt(dt) * Vector3<double>(N(rng), N(rng), N(rng));
    const Vector3<double> omega_meas =
        omega + 0.5 * (beta_next + beta) + gyro_sigma * Vector3<double>(N(rng), N(rng), N(rng));
    beta = beta_next;
    REQUIRE(fd.value.propagate(omega_meas, dt).ok());
    REQUIRE(ff.value.propagate(omega_meas.cast<float>(), float(dt)).ok());
    const Matrix3<double> C = truth.toRotationMatrix();
    const Vector3<double> B_N = w.field_N(t);
    const Vector3<double> B_meas = C * B_N + sigma_mag * Vector3<double>(N(rng), N(rng), N(rng));
    REQUIRE(fd.value.update_vector(B_meas, B_N, sigma_mag).ok());
    REQUIRE(ff.value.update_vector(B_meas.cast<float>(), B_N.cast<float>(), float(sigma_mag)).ok());
    if (dipole::cylindrical_shadow<double>(w.r_N(t), w.sun_N).lit_fraction == 1.0) {
      const Vector3<double> s_meas =
          C * w.sun_N + sigma_sun * Vector3<double>(N(rng), N(rng), N(rng));
      REQUIRE(fd.value.update_vector(s_meas, w.sun_N, sigma_sun).ok());
      REQUIRE(ff.value.update_vector(s_meas.cast<float>(), w.sun_N.cast<float>(), float(sigma_sun))
                  .ok());
    }
    dipole::Vector6<double> e;
    e << error_angles(truth, fd.value.q_BN()), beta - fd.value.bias_rad_s();
    rec.nees.push_back(e.dot(fd.value.covariance().inverse() * e));
    rec.angle_rad.push_back(angle_of(truth, fd.value.q_BN()));
    rec.angle_f_rad.push_back(angle_of(truth, ff.value.q_BN().cast<double>()));
  }
  return rec;
}

}  // namespace

TEST_CASE("MEKF: NEES within chi-square bounds over Monte Carlo runs", "[attitude_mekf]") {
  // 20 runs of 3000 s (half an orbit, the shadow crossed), the initial errors drawn from P0
  // (1 deg per axis, inside the linear region; the bias from its 41 deg/h spread). At dt = 2 s,
  // so that every dt of the discretisation counts (Q's sigma_v^2 dt, sigma_u^2 dt^3 / 3, ...:
  // at 1 s a dt dropped would not show).
  const int runs = 20;
  const double duration_s = 3000;
  // Checks 300 s apart from 600 s on (well-separated: the filter's memory is about 100 s).
  constexpr int n_checks = 9;
  double sum[n_checks] = {}, all = 0;
  std::size_t all_count = 0;
  for (int r = 0; r < runs; ++r) {
    const run_record rec = run(1000 + std::uint64_t(r), duration_s, 1.0 * M_PI / 180.0, true);
    for (int c = 0; c < n_checks; ++c)
      sum[c] += rec.nees[std::size_t(std::lround((600.0 + 300.0 * c) / dt) - 1)];
    for (double v : rec.nees) all += v;
    all_count += rec.nees.size();
  }
  std::printf("MEKF mean NEES over all steps and runs: %.3f (6 expected)\n",
              all / double(all_count));
  // At each check, the mean over the runs of a chi-square of 6 degrees, two-sided 99.9 %.
  const dipole::test::interval b = dipole::test::mean_chi_square_interval(6, runs);
  double pooled = 0;
  for (int c = 0; c < n_checks; ++c) {
    std::printf("MEKF mean NEES at t = %.0f s over %d runs: %.3f (99.9%% [%.3f, %.3f])\n",
                600.0 + 300.0 * c, runs, sum[c] / runs, b.low, b.high);
    CHECK(sum[c] / runs > b.low);
    CHECK(sum[c] / runs < b.high);
    pooled += sum[c];
  }
  // And pooled over the 9 x 20 (independent) draws: a band of about 6 +- 0.8, which sees a
  // process noise off by a factor of 2 (the mutant mekf-arw-dt-dropped, at dt = 2 s).
  const dipole::test::interval bp = dipole::test::mean_chi_square_interval(6, n_checks * runs);
  pooled /= n_checks * runs;
  std::printf("MEKF mean NEES pooled over %d checks x %d runs: %.3f (99.9%% [%.3f, %.3f])\n",
              n_checks, runs, pooled, bp.low, bp.high);
  CHECK(pooled > bp.low);
  CHECK(pooled < bp.high);
}

TEST_CASE("MEKF: convergence from 30 deg, double and float", "[attitude_mekf]") {
  // The grades above (MEMS gyro 0.17 deg/h^(1/2), 41 deg/h initial bias; magnetometer 100 nT;
  // Sun sensor 0.11 deg), 0.5 Hz, lit. Stated: from a 30 deg error about any axis the attitude error
  // is below 0.25 deg from 300 s on (two vectors fix the attitude within the first updates; the
  // bias, 41 deg/h at the start, is learnt over the next minutes as the body turns).
  double worst_after = 0, worst_float = 0, worst_float_gap = 0;
  for (int r = 0; r < 5; ++r) {
    const run_record rec = run(2000 + std::uint64_t(r), 1500, 30.0 * M_PI / 180.0, false);
    for (auto k = std::size_t(std::lround(300 / dt) - 1); k < rec.angle_rad.size(); ++k) {
      worst_after = std::max(worst_after, rec.angle_rad[k]);
      worst_float = std::max(worst_float, rec.angle_f_rad[k]);
      worst_float_gap = std::max(worst_float_gap, std::fabs(rec.angle_f_rad[k] - rec.angle_rad[k]));
    }
  }
  std::printf(
      "MEKF from 30 deg, after 300 s: worst error %.4f deg (float %.4f deg, gap %.2e deg)\n",
      worst_after * 180 / M_PI, worst_float * 180 / M_PI, worst_float_gap * 180 / M_PI);
  CHECK(worst_after < 0.25 * M_PI / 180.0);
  CHECK(worst_float < 0.25 * M_PI / 180.0);
  // Float's filter follows double's: its rounding (1.2e-7 relative per step, accumulated in the
  // quaternion over 1500 steps and damped by the updates) is far below the noise's 0.03 deg.
  CHECK(worst_float_gap < 0.01 * M_PI / 180.0);
}

TEST_CASE("MEKF: bad inputs are errors and change nothing", "[attitude_mekf]") {
  using P = dipole::mekf_problem;
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const dipole::Matrix6<double> P0 = dipole::Matrix6<double>::Identity() * 1e-2;
  const dipole::gyro_noise<double> g{sigma_v, sigma_u};
  CHECK(dipole::make_attitude_mekf<double>(q, Vector3<double>::Zero(), -P0, g).error.problem ==
        P::covariance_not_positive);
  CHECK(dipole::make_attitude_mekf<double>(q, Vector3<double>(std::nan(""), 0, 0), P0, g)
            .error.problem == P::not_finite);
  CHECK(dipole::make_attitude_mekf<double>(q, Vector3<double>::Zero(), P0, {-1.0, 0.0})
            .error.problem == P::noise_negative);
  auto f = dipole::make_attitude_mekf<double>(q, Vector3<double>::Zero(), P0, g);
  REQUIRE(f.ok());
  CHECK(f.value.propagate(Vector3<double>(0, 0, 1e-3), 0.0).problem == P::step_not_positive);
  CHECK(f.value.update_vector(Vector3<double>(1, 0, 0), Vector3<double>::Zero(), 1e-3).problem ==
        P::vector_zero);
  CHECK(f.value.update_vector(Vector3<double>(1, 0, 0), Vector3<double>(1, 0, 0), 0.0).problem ==
        P::noise_negative);
  CHECK(f.value.update_vector(Vector3<double>(std::nan(""), 0, 0), Vector3<double>(1, 0, 0), 1e-3)
            .problem == P::not_finite);
  CHECK(f.value.covariance() == P0);  // nothing changed
  CHECK(f.value.q_BN().coeffs() == q.coeffs());
}
