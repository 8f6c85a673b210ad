// include/dipole/magnetometer_calibration.hpp on the attitude loop example's orbit
// (examples/attitude_loop_example.cpp, issue 30): TWOSTEP WITHOUT a noise sigma, in double and
// float, where it once stopped with "Gauss-Newton did not converge (2.96e-05)".
//
// The readings are the example's, made the same way: the ISS element set of Vallado's SGP4
// verification propagated by the library's SGP4, IGRF-14 to degree 13 in GCRF along it, a body
// turning at a constant 0.04 deg/s in inertial space, and the library's magnetometer
// (dipole/magnetometer.hpp, as dipole-track reads it) with the example's bias (400, -250, 150)
// nT, D of percent scale and milliradian misalignment, 10 nT/sqrt(Hz) at 1 Hz (7.07 nT a
// sample), seed 30; the first orbit is the example's 5496 calibration readings.
// What made it fail where the test file beside this one (a body tumbling every 15 min) did
// not: the slow turn leaves the field in sensor axes far from balanced, so the centred estimate
// is 32 sigma off (5 there), and one Gauss-Newton step leaves 3e-5 sigma^2 of the 1 nT first
// pass (1e-10 there), above the tolerance; the next step was then refused by the cost with the
// trial point's own weights, whose minimum is not the iteration's fixed point.
// The truth in the estimator's terms: b_S = the sensor's bias; I + D the symmetric factor of
// the polar decomposition of M^-1 (JacobiSVD, independent of the header's Newton square root).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "dipole/dipole.hpp"
#include "dipole/magnetometer_calibration.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"

namespace {

using V = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
using P9 = Eigen::Matrix<double, 9, 1>;

using dipole::test::numbers::deg;
using dipole::test::numbers::pi;
constexpr std::size_t orbit_readings = 5496;  // ceil of the ISS's period at 1 Hz

/// The field in body axes and its magnitude at 1 Hz over three orbits from 2008-09-20T13:00Z:
/// the example's flight (computed once).
struct flight {
  std::vector<V> B_B;
  std::vector<double> B_T;
};

const flight& example_flight() {
  static const flight f = [] {
    flight out;
    dipole::tle t;
    REQUIRE(dipole::parse_tle("1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  "
                              "2927",
                              "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 "
                              "15.72125391563537",
                              t)
                .ok());
    const dipole::sgp4 sat(t);
    const auto series = std::make_unique<dipole::igrf_series<double>>(13);
    const dipole::trajectory_igrf_model<double> igrf(*series);
    const auto start = dipole::utc_to_julian_date({2008, 9, 20, 13, 0, 0.0});
    REQUIRE(start.ok());
    const V omega(0.02 * deg, -0.015 * deg, 0.03 * deg);
    Eigen::Quaterniond truth(Eigen::AngleAxisd(1.0, V(1, 2, 3).normalized()));
    for (std::size_t k = 0; k < 3 * orbit_readings; ++k) {
      if (k > 0) {
        truth = Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm(), -omega.normalized())) * truth;
        truth.normalize();
      }
      const dipole::julian_date utc{start.value.jd1, start.value.jd2 + double(k) / 86400.0};
      const dipole::sgp4_result st = sat.propagate_s(dipole::seconds_since_epoch(t, utc));
      REQUIRE(st.ok());
      const auto fs = dipole::field_along_trajectory(
          igrf, utc, st.value.position_m, st.value.velocity_m_s, dipole::state_frame::teme,
          dipole::field_frame::gcrf, false);
      REQUIRE(fs.ok());
      out.B_B.push_back(truth.toRotationMatrix() * fs.B_T);
      out.B_T.push_back(fs.B_T.norm());
    }
    return out;
  }();
  return f;
}

/// The example's magnetometer, of noise density `density` and seed `seed`.
dipole::magnetometer_params<double> example_sensor(std::uint64_t seed, double density) {
  M3 D;
  D << -0.01, 0.002, -0.001, 0.002, 0.012, 0.003, -0.001, 0.003, -0.005;
  dipole::magnetometer_params<double> p;
  p.bias_T = V(400e-9, -250e-9, 150e-9);
  p.matrix = (M3::Identity() + D).inverse();
  p.noise_density_T_rtHz = density;
  p.sample_rate_Hz = 1.0;
  p.seed = seed;
  return p;
}

P9 true_parameters(const dipole::magnetometer_params<double>& p) {
  const Eigen::JacobiSVD<M3> svd(p.matrix.inverse(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const M3 D = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose() -
               M3::Identity();
  P9 t;
  t << p.bias_T, D(0, 0), D(1, 1), D(2, 2), D(0, 1), D(0, 2), D(1, 2);
  return t;
}

template <class S>
struct sensor_readings {
  std::vector<S> m, B;
  double sigma_T = 0;
  dipole::calibration_readings<S> view() const { return {m.data(), B.data(), B.size()}; }
};

/// The first `count` readings of the sensor along the example's flight.
template <class S>
sensor_readings<S> read_readings(const dipole::magnetometer_params<double>& p, std::size_t count) {
  const flight& f = example_flight();
  const auto mag = dipole::make_magnetometer(p);
  REQUIRE(mag.ok());
  dipole::magnetometer_run<double> run(mag.value);
  sensor_readings<S> r;
  for (std::size_t k = 0; k < count; ++k) {
    const V y = run.next(f.B_B[k]);
    r.m.insert(r.m.end(), {S(y[0]), S(y[1]), S(y[2])});
    r.B.push_back(S(f.B_T[k]));
  }
  r.sigma_T = mag.value.white_sigma_T();
  return r;
}

template <class S>
double nees_in_double(const P9& e, const Eigen::Matrix<S, 9, 9>& P) {
  return e.dot(P.template cast<double>().ldlt().solve(e));
}

// chi2_9 at 1 - 1e-4: one estimate's NEES where its covariance is right (a false failure 1e-4)
constexpr double chi2_9_high = 33.7;

}  // namespace

TEST_CASE("TWOSTEP without a noise sigma converges on the attitude loop example's orbit") {
  const auto p = example_sensor(30, 10e-9);
  const sensor_readings<double> r = read_readings<double>(p, orbit_readings);
  const auto est = dipole::calibrate_twostep(r.view());
  INFO(dipole::message(est.error).text);
  REQUIRE(est.ok());
  const P9 e = est.value.parameters() - true_parameters(p);
  CHECK(nees_in_double(e, est.value.covariance) < chi2_9_high);
  // sigma^2 from chi2 / 5487: relative sd of sigma sqrt(1 / (2 5487)) = 0.95 %; 4 sd = 3.8 %
  CHECK(std::abs(est.value.noise_sigma_T / r.sigma_T - 1) < 0.038);
  CHECK(est.value.iterations < 10);  // converged, not stopped (measured: 2)
  // The estimate hardly depends on the sigma assumed: the weights scale with sigma^2 but for
  // the sigma^4 term, a relative (sigma / |B|)^2 ~ 1e-7 of them; the mean mu = sigma^2 tr(I + E)
  // of a wrong sigma shifts z by 3 (sigma^2 - sigma_a^2), for 1 nT given 1.5e-16 T^2, 2.6e-4 of
  // a reading's sd 2 sigma |B|, coherent over 5496 readings: 0.02 sigma (NEES 4e-4; measured
  // 7e-4 where |B| is weak). So the sensor's own sigma, 2 % from the estimated one (its mean
  // 1/26 of the 1 nT one's shift: NEES 1e-6), gives the same estimate within 3e-3 sigma (NEES
  // 1e-5), and one 7 times too small within a tenth of a sigma (NEES 1e-2); before issue 30's
  // fix both stopped with "Gauss-Newton did not converge".
  for (const double given : {r.sigma_T, 1e-9}) {
    dipole::twostep_options<double> opt;
    opt.noise_sigma_T = given;
    const auto known = dipole::calibrate_twostep(r.view(), opt);
    INFO("sigma given " << given << ": " << dipole::message(known.error).text);
    REQUIRE(known.ok());
    const P9 d = est.value.parameters() - known.value.parameters();
    CHECK(nees_in_double(d, est.value.covariance) < (given == r.sigma_T ? 1e-5 : 1e-2));
  }
}

TEST_CASE(
    "TWOSTEP without a noise sigma over seeds on the example's orbit is within its covariance") {
  // 20 seeds of the example's sensor, sigma estimated each time: the sum of NEES is chi-square
  // with 180 dof where the covariance (from the estimated sigma) is right: mean 180, sd
  // sqrt(360) = 19.0; the 4 sd band [104, 256] (a false failure 6e-5).
  double sum = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto p = example_sensor(seed, 10e-9);
    const sensor_readings<double> r = read_readings<double>(p, orbit_readings);
    const auto est = dipole::calibrate_twostep(r.view());
    INFO("seed " << seed << ": " << dipole::message(est.error).text);
    REQUIRE(est.ok());
    sum += nees_in_double(est.value.parameters() - true_parameters(p), est.value.covariance);
  }
  INFO("sum of NEES over 20 seeds " << sum);
  CHECK(sum > 104);
  CHECK(sum < 256);
}

TEST_CASE(
    "TWOSTEP in float on the example's orbit: without a sigma, and at float's rounding floor") {
  SECTION("the example's readings, sigma estimated") {
    const auto p = example_sensor(30, 10e-9);
    const sensor_readings<float> r = read_readings<float>(p, orbit_readings);
    const auto est = dipole::calibrate_twostep(r.view());
    INFO(dipole::message(est.error).text);
    REQUIRE(est.ok());
    // float's rounding of the readings (6e-8 relative, against a noise of 2e-4 relative) leaves
    // the estimate a draw of the same distribution
    CHECK(nees_in_double(est.value.parameters().cast<double>() - true_parameters(p),
                         est.value.covariance) < chi2_9_high);
    CHECK(std::abs(double(est.value.noise_sigma_T) / r.sigma_T - 1) < 0.038);  // as in double
  }
  SECTION("three orbits of a 1 nT/sqrt(Hz) sensor") {
    // 0.71 nT a sample, 16488 readings: theta's sd is then a few ulps of its components
    // (O(1e-2) in the header's scaled units), so no step in float gets below 1e-6 sigma^2
    // (measured: the steps stay at 1.2e-6 to 3.9e-6 for these seeds); the iteration stops at
    // that floor, within a five-hundredth of a sigma of the fixed point.
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const auto p = example_sensor(seed, 1e-9);
      const sensor_readings<float> r = read_readings<float>(p, 3 * orbit_readings);
      for (const bool given : {true, false}) {
        dipole::twostep_options<float> opt;
        if (given) opt.noise_sigma_T = float(r.sigma_T);
        const auto est = dipole::calibrate_twostep(r.view(), opt);
        INFO("seed " << seed << (given ? ", sigma given: " : ", sigma estimated: ")
                     << dipole::message(est.error).text);
        REQUIRE(est.ok());
        CHECK(nees_in_double(est.value.parameters().cast<double>() - true_parameters(p),
                             est.value.covariance) < chi2_9_high);
        CHECK(est.value.iterations < 10);  // stopped at the floor (measured: 3 or 4)
      }
    }
  }
}

TEST_CASE("TWOSTEP on noise-free readings: without a sigma in double, with one in float") {
  // The example's sensor without noise: the residuals are the arithmetic's and the sigma
  // estimated (in double) or given (in float) far above them.
  // (In float without a sigma the estimated sigma is the rounding's and the floor above a
  // tenth of it: refused as not converged, as before issue 30's fix.) The errors put in come
  // back to far below a noisy sensor's sd (0.5 nT and 1e-4 for the example's).
  const auto p = example_sensor(30, 0.0);
  const P9 truth = true_parameters(p);
  const sensor_readings<double> r = read_readings<double>(p, orbit_readings);
  const auto est = dipole::calibrate_twostep(r.view());
  INFO(dipole::message(est.error).text);
  REQUIRE(est.ok());
  const P9 e = est.value.parameters() - truth;
  INFO("bias error " << e.head<3>().transpose() << " T, D error " << e.tail<6>().transpose());
  // a reading's own rounding is eps |B| = 9e-21 T: bias within 10 of it, D within 50 eps
  // (measured 2e-21 T and 9e-16)
  CHECK(e.head<3>().cwiseAbs().maxCoeff() < 1e-19);  // T
  CHECK(e.tail<6>().cwiseAbs().maxCoeff() < 1e-14);
  const sensor_readings<float> rf = read_readings<float>(p, orbit_readings);
  dipole::twostep_options<float> opt;
  opt.noise_sigma_T = 1e-9f;
  const auto estf = dipole::calibrate_twostep(rf.view(), opt);
  INFO("float: " << dipole::message(estf.error).text);
  REQUIRE(estf.ok());
  const P9 ef = estf.value.parameters().cast<double>() - truth;
  INFO("float bias error " << ef.head<3>().transpose() << " T, D error "
                           << ef.tail<6>().transpose());
  // float: eps |B| = 4.8e-12 T; bias within 2 of it, D within 80 eps (measured 2.1e-13 T and
  // 9.5e-7)
  CHECK(ef.head<3>().cwiseAbs().maxCoeff() < 1e-11);  // T
  CHECK(ef.tail<6>().cwiseAbs().maxCoeff() < 1e-5);
}
