// attitude_loop_example: from a TLE to an attitude. The ISS element set propagated by SGP4, the
// IGRF-14 field along it, a body turning slowly in inertial space, and its sensors simulated with
// the library's models: a magnetometer with known errors (dipole/magnetometer.hpp), a gyro
// (Farrenkopf's model, as tests/test_attitude_mekf.cpp) and a Sun sensor where lit
// (dipole/sun_sensor.hpp: Meeus's Sun, the Earth's conical shadow). Then the loop: the
// magnetometer calibrated against the model's |B| along the orbit from the first orbit's
// readings (TWOSTEP, dipole/magnetometer_calibration.hpp; no attitude needed), and the
// multiplicative EKF (dipole/attitude_mekf.hpp) on the readings corrected with that ESTIMATED
// calibration, from 30 deg off, over the three orbits at 1 Hz.
//
// Output CSV (standard output, or the file given as the only argument): t_s, err_deg (the
// attitude error angle), sigma3_deg (three times the filter's largest attitude sigma, the square
// root of its attitude covariance's largest eigenvalue), bias_err_deg_h (|beta - beta_est|),
// lit (the Sun's lit fraction), err_uncalibrated_deg (the same filter on the raw readings).
// Standard error: the calibration (each parameter's estimate,
// standard deviation and true value; the rms of |m| - |B| before and after) and a one-line
// summary of the attitude errors.
// Exit status: 0 ok; 1 output or estimation error; 2 bad arguments.

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/dipole.hpp"
#include "dipole/magnetometer_calibration.hpp"
#include "dipole/sun_sensor.hpp"

namespace {

// The ISS element set of Vallado's SGP4 verification (tests/data/tle_track_sets.tle).
constexpr std::string_view line1 =
    "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927";
constexpr std::string_view line2 =
    "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537";

constexpr double deg = 3.14159265358979323846 / 180.0;

// Sensor grades (as tests/test_attitude_mekf.cpp states them).
constexpr double gyro_arw = 5e-5;      // rad/s^(1/2): 0.17 deg/h^(1/2)
constexpr double gyro_bias_rw = 5e-7;  // rad/s^(3/2)
constexpr double mag_noise = 10e-9;    // T/sqrt(Hz): 7 nT per sample at 1 Hz
constexpr double mag_sigma_sample = mag_noise * 0.70710678118654752;  // D sqrt(f_s / 2) [T]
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

// One instant of the simulation: what the sensors read and what the flight software knows.
struct sample {
  double t_s = 0;
  Eigen::Quaterniond truth;
  Eigen::Vector3d beta, gyro, m_S, B_N, sun_B, sun_ref_N;
  double lit = 0;
};

// The true D of a sensor matrix M (m_S = M B + b): I + D = (M^-T M^-1)^(1/2)
// (magnetometer_calibration.hpp: the polar decomposition of M^-1).
Eigen::Matrix3d true_D(const Eigen::Matrix3d& M) {
  const Eigen::Matrix3d Mi = M.inverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Mi.transpose() * Mi);
  return es.operatorSqrt() - Eigen::Matrix3d::Identity();
}

int run(std::FILE* out) {
  dipole::tle t;
  if (!dipole::parse_tle(line1, line2, t).ok()) return 2;
  const dipole::sgp4 sat(t);
  const auto series = std::make_unique<dipole::igrf_series<double>>(13);
  const dipole::trajectory_igrf_model<double> igrf(*series);
  const auto start = dipole::utc_to_julian_date({2008, 9, 20, 13, 0, 0.0});
  if (!start.ok()) return 2;

  // The magnetometer's errors: a hard-iron bias of hundreds of nT; M = (I + D)^-1 with D
  // symmetric: percent-level scale factors and milliradian non-orthogonality. (An
  // antisymmetric part of M is a rotation of the sensor, which |B| cannot see: it needs an
  // attitude-dependent alignment, against the Sun sensor for example.)
  Eigen::Matrix3d D_true;
  D_true << -0.01, 0.002, -0.001, 0.002, 0.012, 0.003, -0.001, 0.003, -0.005;
  dipole::magnetometer_params<double> mp;
  mp.bias_T = Eigen::Vector3d(400e-9, -250e-9, 150e-9);
  mp.matrix = (Eigen::Matrix3d::Identity() + D_true).inverse();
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

  const double period_s = 2.0 * 3.14159265358979323846 / t.mean_motion_rad_s;
  const auto steps = static_cast<std::int64_t>(std::ceil(3.0 * period_s));
  const double dt = 1.0;
  const double gyro_sigma =
      std::sqrt(gyro_arw * gyro_arw / dt + gyro_bias_rw * gyro_bias_rw * dt / 12);

  // 1. The flight: three orbits of truth and sensor readings, sample 0 at t = 0.
  std::vector<sample> flight(std::size_t(steps) + 1);
  for (std::int64_t k = 0; k <= steps; ++k) {
    sample& s = flight[std::size_t(k)];
    s.t_s = double(k) * dt;
    if (k > 0) {
      // Truth and gyro (Crassidis & Junkins's discretisation of Farrenkopf's model).
      truth = Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * dt, -omega.normalized())) * truth;
      truth.normalize();
      const Eigen::Vector3d beta_next =
          beta + gyro_bias_rw * std::sqrt(dt) * normal3(100, std::uint64_t(k));
      s.gyro = omega + 0.5 * (beta + beta_next) + gyro_sigma * normal3(101, std::uint64_t(k));
      beta = beta_next;
    }
    s.truth = truth;
    s.beta = beta;
    // The orbit, the model field (GCRF) and the spacecraft's GCRF position.
    const dipole::julian_date utc{start.value.jd1, start.value.jd2 + s.t_s / 86400.0};
    const dipole::sgp4_result st = sat.propagate_s(dipole::seconds_since_epoch(t, utc));
    if (!st.ok()) return 1;
    const auto f =
        dipole::field_along_trajectory(igrf, utc, st.value.position_m, st.value.velocity_m_s,
                                       dipole::state_frame::teme, dipole::field_frame::gcrf, false);
    if (!f.ok()) return 1;
    const Eigen::Matrix3d C = truth.toRotationMatrix();
    s.B_N = f.B_T;
    s.m_S = mag_run.next(C * f.B_T);  // sensor axes = body axes here
    const dipole::sample_instant when = dipole::instant_from_utc(utc, {});
    const dipole::earth_frame<double> ef = dipole::earth_frame_at<double>(when.tt, when.ut1);
    const Eigen::Vector3d r_N = ef.position_gcrf(f.r_itrf_m);
    const dipole::sun_position<double> sun_N = dipole::sun_position_gcrf<double>(when.tt);
    const dipole::sun_sensor_reading<double> sun =
        dipole::read_sun_sensor<double>(C, sun_N, r_N, sun_noise, seed, std::uint64_t(k));
    s.sun_B = sun.u_B;
    // The reference is the Sun from the spacecraft, as the flight software would compute it.
    s.sun_ref_N = dipole::sun_direction_from(sun_N, r_N);
    s.lit = sun.lit_fraction;
  }

  // 2. Calibration: TWOSTEP on the first orbit's readings against the model's |B| along the
  // orbit (no attitude needed), with the noise sigma of the sensor's grade.
  const auto n_cal = static_cast<std::size_t>(std::ceil(period_s / dt));
  std::vector<double> cal_m(3 * n_cal), cal_B(n_cal);
  for (std::size_t k = 0; k < n_cal; ++k) {
    for (int i = 0; i < 3; ++i) cal_m[3 * k + std::size_t(i)] = flight[k].m_S[i];
    cal_B[k] = flight[k].B_N.norm();
  }
  dipole::twostep_options<double> copt;
  copt.noise_sigma_T = mag_sigma_sample;
  const dipole::calibration_result<double> cal =
      dipole::calibrate_twostep<double>({cal_m.data(), cal_B.data(), n_cal}, copt);
  if (!cal.ok()) {
    std::fprintf(stderr, "attitude_loop_example: calibration: %s\n", message(cal.error).text);
    return 1;
  }
  const Eigen::Matrix<double, 9, 1> est = cal.value.parameters();
  const Eigen::Matrix<double, 9, 1> sd = cal.value.standard_deviations();
  Eigen::Matrix<double, 9, 1> tru;
  const Eigen::Matrix3d Dt = true_D(mp.matrix);
  tru << mp.bias_T, Dt(0, 0), Dt(1, 1), Dt(2, 2), Dt(0, 1), Dt(0, 2), Dt(1, 2);
  const char* names[9] = {"b_x", "b_y", "b_z", "D11", "D22", "D33", "D12", "D13", "D23"};
  std::fprintf(stderr,
               "calibration: TWOSTEP on the first orbit, %zu readings, %d Gauss-Newton steps, "
               "reciprocal condition %.3g, noise sigma %.3f nT (the grade's), chi2 %.0f for "
               "%zu degrees of freedom\n",
               n_cal, cal.value.iterations, cal.value.reciprocal_condition,
               cal.value.noise_sigma_T * 1e9, cal.value.chi2, n_cal - dipole::calibration_unknowns);
  std::fprintf(stderr, "calibration: parameter estimate sd true (bias in nT)\n");
  for (int i = 0; i < 9; ++i) {
    const double u = i < 3 ? 1e9 : 1.0;  // the bias in nT, D dimensionless
    std::fprintf(stderr, "calibration: %s %.6g %.3g %.6g\n", names[i], est[i] * u, sd[i] * u,
                 tru[i] * u);
  }
  double rms_raw = 0, rms_cal = 0;
  for (std::size_t k = 0; k < n_cal; ++k) {
    rms_raw += std::pow(flight[k].m_S.norm() - cal_B[k], 2);
    rms_cal += std::pow(cal.value.corrected_T(flight[k].m_S).norm() - cal_B[k], 2);
  }
  std::fprintf(stderr, "calibration: rms of |m| - |B|: raw %.3f nT, corrected %.3f nT\n",
               std::sqrt(rms_raw / double(n_cal)) * 1e9, std::sqrt(rms_cal / double(n_cal)) * 1e9);

  // 3. The filter over the three orbits, 30 deg off about an axis, the bias unknown, on the
  // readings corrected with the ESTIMATED calibration, B_B = (I + D)(m_S - b_S).
  const Eigen::Quaterniond q0 = Eigen::Quaterniond(Eigen::AngleAxisd(
                                    30.0 * deg, Eigen::Vector3d(0.6, -0.8, 0).normalized())) *
                                flight[0].truth;
  dipole::Matrix6<double> P0 = dipole::Matrix6<double>::Zero();
  P0.topLeftCorner<3, 3>().diagonal().setConstant(std::pow(30.0 * deg, 2));
  P0.bottomRightCorner<3, 3>().diagonal().setConstant(std::pow(0.01 * deg, 2));
  auto filter =
      dipole::make_attitude_mekf<double>(q0, Eigen::Vector3d::Zero(), P0, {gyro_arw, gyro_bias_rw});
  if (!filter.ok()) return 2;
  // The same filter on the raw readings, for what the calibration is worth.
  auto raw_filter = filter;

  std::fprintf(out, "t_s,err_deg,sigma3_deg,bias_err_deg_h,lit,err_uncalibrated_deg\n");
  std::fprintf(out, "0,%.6g,%.6g,%.6g,nan,%.6g\n", angle_of(flight[0].truth, q0) / deg, 3.0 * 30.0,
               flight[0].beta.norm() / deg * 3600.0, angle_of(flight[0].truth, q0) / deg);
  double worst_lit = 0, worst_dark = 0, final_err = 0, worst_raw = 0;
  for (std::int64_t k = 1; k <= steps; ++k) {
    const sample& s = flight[std::size_t(k)];
    if (!filter.value.propagate(s.gyro, dt).ok()) return 1;
    const Eigen::Vector3d B_meas = cal.value.corrected_T(s.m_S);
    if (!filter.value.update_vector(B_meas, s.B_N, mag_sigma_filter).ok()) return 1;
    // A sensor sees the Sun (half its disc at least).
    if (s.lit > 0.5 && !filter.value.update_vector(s.sun_B, s.sun_ref_N, sun_noise).ok()) return 1;
    if (!raw_filter.value.propagate(s.gyro, dt).ok() ||
        !raw_filter.value.update_vector(s.m_S, s.B_N, mag_sigma_filter).ok() ||
        (s.lit > 0.5 && !raw_filter.value.update_vector(s.sun_B, s.sun_ref_N, sun_noise).ok()))
      return 1;
    const double err_raw = angle_of(s.truth, raw_filter.value.q_BN());

    const double err = angle_of(s.truth, filter.value.q_BN());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(
        filter.value.covariance().topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
    const double sigma3 = 3.0 * std::sqrt(es.eigenvalues()[2]);
    const double bias_err = (s.beta - filter.value.bias_rad_s()).norm() / deg * 3600.0;
    if (k % 10 == 0)
      std::fprintf(out, "%.0f,%.6g,%.6g,%.6g,%.6g,%.6g\n", s.t_s, err / deg, sigma3 / deg, bias_err,
                   s.lit, err_raw / deg);
    double& worst = s.lit > 0.5 ? worst_lit : worst_dark;
    if (s.t_s >= 600) {
      worst = std::max(worst, err);
      worst_raw = std::max(worst_raw, err_raw);
    }
    final_err = err;
  }
  std::fprintf(stderr,
               "attitude_loop_example: 3 orbits (%.0f s), calibrated on orbit 1, from 30 deg: "
               "worst error after 10 min %.3f deg lit, %.3f deg in eclipse (uncalibrated %.3f "
               "deg); final %.3f deg\n",
               double(steps) * dt, worst_lit / deg, worst_dark / deg, worst_raw / deg,
               final_err / deg);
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
