// attitude_loop_example: from a TLE to an attitude. The ISS element set propagated by SGP4, the
// IGRF-14 field along it, a body turning slowly in inertial space, and its sensors simulated with
// the library's models: a magnetometer with known errors (dipole/magnetometer.hpp), a gyro
// (Farrenkopf's model, as tests/test_attitude_mekf.cpp) and a Sun sensor where lit
// (dipole/sun_sensor.hpp: Meeus's Sun, the Earth's conical shadow). The multiplicative EKF
// (dipole/attitude_mekf.hpp) starts 30 deg off and runs for three orbits at 1 Hz.
//
// Output CSV (standard output, or the file given as the only argument): t_s, err_deg (the
// attitude error angle), sigma3_deg (three times the filter's largest attitude sigma, the square
// root of its attitude covariance's largest eigenvalue), bias_err_deg_h (|beta - beta_est|),
// lit (the Sun's lit fraction). A one-line summary goes to standard error.
// Exit status: 0 ok; 1 output error; 2 bad arguments.

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "dipole/dipole.hpp"
#include "dipole/sun_sensor.hpp"

namespace {

// The ISS element set of Vallado's SGP4 verification (tests/data/tle_track_sets.tle).
constexpr std::string_view line1 =
    "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927";
constexpr std::string_view line2 =
    "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537";

constexpr double deg = 3.14159265358979323846 / 180.0;

// Sensor grades (as tests/test_attitude_mekf.cpp states them).
constexpr double gyro_arw = 5e-5;            // rad/s^(1/2): 0.17 deg/h^(1/2)
constexpr double gyro_bias_rw = 5e-7;        // rad/s^(3/2)
constexpr double mag_noise = 10e-9;          // T/sqrt(Hz): 7 nT per sample at 1 Hz
constexpr double mag_sigma_filter = 100e-9;  // T: what the filter assumes (noise and model error)
constexpr double sun_noise = 2e-3;           // rad per axis (0.11 deg)
constexpr std::uint64_t seed = 30;

Eigen::Vector3d normal3(std::uint32_t stream, std::uint64_t k) {
  return {dipole::standard_normal(seed, stream, k, 0), dipole::standard_normal(seed, stream, k, 1),
          dipole::standard_normal(seed, stream, k, 2)};
}

double angle_of(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a * b.conjugate();
  return 2.0 * std::atan2(d.vec().norm(), std::fabs(d.w()));
}

int run(std::FILE* out) {
  dipole::tle t;
  if (!dipole::parse_tle(line1, line2, t).ok()) return 2;
  const dipole::sgp4 sat(t);
  const auto series = std::make_unique<dipole::igrf_series<double>>(13);
  const dipole::trajectory_igrf_model<double> igrf(*series);
  const auto start = dipole::utc_to_julian_date({2008, 9, 20, 13, 0, 0.0});
  if (!start.ok()) return 2;

  // The magnetometer's known errors: a hard-iron bias, percent-level scale and milliradian
  // misalignment (M), white noise.
  dipole::magnetometer_params<double> mp;
  mp.bias_T = Eigen::Vector3d(400e-9, -250e-9, 150e-9);
  mp.matrix << 1.01, 0.002, -0.001, 0.0, 0.99, 0.003, 0.001, -0.002, 1.005;
  mp.noise_density_T_rtHz = mag_noise;
  mp.sample_rate_Hz = 1.0;
  mp.seed = seed;
  const auto mag = dipole::make_magnetometer<double>(mp);
  if (!mag.ok()) return 2;
  dipole::magnetometer_run<double> mag_run(mag.value);

  // Truth: a body turning at a constant rate in inertial space; a gyro bias of 0.005 deg/s.
  const Eigen::Vector3d omega(0.02 * deg, -0.015 * deg, 0.03 * deg);
  Eigen::Quaterniond truth(Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()));
  Eigen::Vector3d beta(0.005 * deg, -0.003 * deg, 0.004 * deg);

  // The filter: 30 deg off about an axis, the bias unknown.
  const Eigen::Quaterniond q0 = Eigen::Quaterniond(Eigen::AngleAxisd(
                                    30.0 * deg, Eigen::Vector3d(0.6, -0.8, 0).normalized())) *
                                truth;
  dipole::Matrix6<double> P0 = dipole::Matrix6<double>::Zero();
  P0.topLeftCorner<3, 3>().diagonal().setConstant(std::pow(30.0 * deg, 2));
  P0.bottomRightCorner<3, 3>().diagonal().setConstant(std::pow(0.01 * deg, 2));
  auto filter =
      dipole::make_attitude_mekf<double>(q0, Eigen::Vector3d::Zero(), P0, {gyro_arw, gyro_bias_rw});
  if (!filter.ok()) return 2;

  const double period_s = 2.0 * 3.14159265358979323846 / t.mean_motion_rad_s;
  const auto steps = static_cast<std::int64_t>(std::ceil(3.0 * period_s));
  const double dt = 1.0;
  const double gyro_sigma =
      std::sqrt(gyro_arw * gyro_arw / dt + gyro_bias_rw * gyro_bias_rw * dt / 12);
  std::fprintf(out, "t_s,err_deg,sigma3_deg,bias_err_deg_h,lit\n");
  std::fprintf(out, "0,%.6g,%.6g,%.6g,nan\n", angle_of(truth, q0) / deg, 3.0 * 30.0,
               beta.norm() / deg * 3600.0);
  double worst_after_10min = 0, final_err = 0;
  for (std::int64_t k = 1; k <= steps; ++k) {
    const double t_s = double(k) * dt;
    // Truth and gyro (Crassidis & Junkins's discretisation of Farrenkopf's model).
    truth = Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * dt, -omega.normalized())) * truth;
    truth.normalize();
    const Eigen::Vector3d beta_next =
        beta + gyro_bias_rw * std::sqrt(dt) * normal3(100, std::uint64_t(k));
    const Eigen::Vector3d gyro =
        omega + 0.5 * (beta + beta_next) + gyro_sigma * normal3(101, std::uint64_t(k));
    beta = beta_next;
    if (!filter.value.propagate(gyro, dt).ok()) return 1;

    // The orbit, the model field (GCRF) and the spacecraft's GCRF position.
    const dipole::julian_date utc{start.value.jd1, start.value.jd2 + t_s / 86400.0};
    const dipole::sgp4_result s = sat.propagate_s(dipole::seconds_since_epoch(t, utc));
    if (!s.ok()) return 1;
    const auto f =
        dipole::field_along_trajectory(igrf, utc, s.value.position_m, s.value.velocity_m_s,
                                       dipole::state_frame::teme, dipole::field_frame::gcrf, false);
    if (!f.ok()) return 1;
    const Eigen::Matrix3d C = truth.toRotationMatrix();
    const Eigen::Vector3d m_S = mag_run.next(C * f.B_T);  // sensor axes = body axes here

    // ---- Calibration goes here (issue 30: TWOSTEP, dipole-calibrate) ----------------------
    // The bias b and matrix M should be those estimated from the readings against |B| of the
    // model along the orbit. That API is not in the library yet: until it is, this example
    // undoes the KNOWN errors, B_B = M^-1 (m_S - b), a stand-in for the estimates.
    const Eigen::Vector3d B_meas = mp.matrix.inverse() * (m_S - mp.bias_T);
    // -------------------------------------------------------------------------------------
    if (!filter.value.update_vector(B_meas, f.B_T, mag_sigma_filter).ok()) return 1;

    const dipole::sample_instant when = dipole::instant_from_utc(utc, {});
    const dipole::earth_frame<double> ef = dipole::earth_frame_at<double>(when.tt, when.ut1);
    const Eigen::Vector3d r_N = ef.position_gcrf(f.r_itrf_m);
    const dipole::sun_position<double> sun_N = dipole::sun_position_gcrf<double>(when.tt);
    const dipole::sun_sensor_reading<double> sun =
        dipole::read_sun_sensor<double>(C, sun_N, r_N, sun_noise, seed, std::uint64_t(k));
    // A sensor sees the Sun (half its disc at least): the reference is the Sun from the
    // spacecraft, as the flight software would compute it from its orbit.
    if (sun.lit_fraction > 0.5 &&
        !filter.value.update_vector(sun.u_B, dipole::sun_direction_from(sun_N, r_N), sun_noise)
             .ok())
      return 1;

    const double err = angle_of(truth, filter.value.q_BN());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(
        filter.value.covariance().topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
    const double sigma3 = 3.0 * std::sqrt(es.eigenvalues()[2]);
    const double bias_err = (beta - filter.value.bias_rad_s()).norm() / deg * 3600.0;
    if (k % 10 == 0)
      std::fprintf(out, "%.0f,%.6g,%.6g,%.6g,%.6g\n", t_s, err / deg, sigma3 / deg, bias_err,
                   sun.lit_fraction);
    if (t_s >= 600) worst_after_10min = std::max(worst_after_10min, err);
    final_err = err;
  }
  std::fprintf(stderr,
               "attitude_loop_example: 3 orbits (%.0f s), from 30 deg: worst error after 10 min "
               "%.3f deg, final %.3f deg\n",
               double(steps) * dt, worst_after_10min / deg, final_err / deg);
  return std::ferror(out) ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
    std::fprintf(stderr, "usage: attitude_loop_example [OUT.csv]\n");
    return 2;
  }
  std::FILE* out = argc == 2 ? std::fopen(argv[1], "w") : stdout;
  if (!out) {
    std::fprintf(stderr, "attitude_loop_example: cannot write '%s'\n", argv[1]);
    return 1;
  }
  const int status = run(out);
  if (argc == 2 && std::fclose(out) != 0) return 1;
  return status;
}
