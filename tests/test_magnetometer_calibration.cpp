// include/dipole/magnetometer_calibration.hpp: TWOSTEP, the ellipsoid fit and the sequential
// filter recover the errors magnetometer.hpp's sensor model puts in, with the statistics stated.
//
// The readings: a centred dipole (B = Me/r^3 (3 (mhat.rhat) rhat - mhat), Me = 7.94e15 T m^3,
// written here, not the library's) along a circular orbit of radius 6878 km, seen by a body
// tumbling about two skew axes, read by the library's sensor (dipole/magnetometer.hpp) with
// a bias of hundreds of nT, a matrix M of percent-level scale and milliradian misalignment, and
// 1-10 nT/sqrt(Hz) white noise, 300 readings 20 s apart (100 minutes: about an orbit).
// The truth in the estimator's terms: b_S = the sensor's bias, and I + D the symmetric factor
// of the polar decomposition of M^-1 (JacobiSVD: M^-1 = W S V^T, I + D = V S V^T; independent
// of the header's Newton square root).
//
// Statistical bounds: a sum of NEES over 100 seeds of 9 parameters each is chi-square with 900
// degrees of freedom where the covariance is right: mean 900, sd sqrt(1800) = 42.4; the bound
// is the two-sided 4-sigma band [730, 1070] (the normal approximation of chi2_900; a false
// failure 6e-5). The seeds are fixed: a run that passes passes every time.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "dipole/magnetometer.hpp"
#include "dipole/magnetometer_calibration.hpp"
#include "support/catch.hpp"

namespace {

using V = dipole::Vector3<double>;
using M3 = dipole::Matrix3<double>;
using P9 = Eigen::Matrix<double, 9, 1>;

struct geometry {
  double inclination_rad = 1.2;  ///< of the orbit
  double tilt_rad = 0.2;         ///< of the dipole from -Z
  double tumble_rad_s = 2 * 3.14159265358979 / 900;
  int count = 300;
  double dt_s = 20;
};

struct scenario {
  std::vector<V> B_B;
  std::vector<double> B_T;
};

scenario make_scenario(const geometry& g) {
  scenario s;
  const double Me = 7.94e15, r = 6878e3, w0 = std::sqrt(3.986004418e14 / (r * r * r));
  const V mhat(std::sin(g.tilt_rad) * std::cos(1.0), std::sin(g.tilt_rad) * std::sin(1.0),
               -std::cos(g.tilt_rad));
  const V axis = V(1, 2, 3).normalized(), axis2 = V(3, -1, 1).normalized();
  for (int k = 0; k < g.count; ++k) {
    const double t = k * g.dt_s, u = w0 * t;
    const V rh(std::cos(u), std::sin(u) * std::cos(g.inclination_rad),
               std::sin(u) * std::sin(g.inclination_rad));
    const V B = Me / (r * r * r) * (3 * mhat.dot(rh) * rh - mhat);
    // two spins about skew axes: the field sweeps the sensor's sphere, not one cone
    const M3 C_BN = Eigen::AngleAxisd(g.tumble_rad_s * t, axis).toRotationMatrix() *
                    Eigen::AngleAxisd(0.37 * g.tumble_rad_s * t, axis2).toRotationMatrix();
    s.B_B.push_back(C_BN * B);
    s.B_T.push_back(B.norm());
  }
  return s;
}

/// The sensor of seed `seed`: bias 100-600 nT per axis, scale 1 +- 2 %, misalignment of
/// 1-3 mrad, noise density 1-10 nT/sqrt(Hz), all drawn from the seed (deterministically).
dipole::magnetometer_params<double> sensor_of(std::uint64_t seed, double dt_s) {
  dipole::magnetometer_params<double> p;
  auto u = [&](std::uint32_t lane) {  // uniform-ish in [-1, 1] from the library's normals
    return std::tanh(dipole::standard_normal(seed, 99, 0, lane));
  };
  p.bias_T = V(350e-9 + 250e-9 * u(0), -350e-9 + 250e-9 * u(1), 350e-9 + 250e-9 * u(2));
  M3 M;
  M << 1 + 0.02 * u(3), 2e-3 * u(4), 3e-3 * u(5), 1e-3 * u(6), 1 + 0.02 * u(7), 2e-3 * u(8),
      3e-3 * u(9), 1e-3 * u(10), 1 + 0.02 * u(11);
  p.matrix = M;
  p.noise_density_T_rtHz = 5.5e-9 + 4.5e-9 * u(12);
  p.sample_rate_Hz = 1 / dt_s;
  p.seed = seed;
  return p;
}

/// (b_S, D6) of the sensor: the truth the estimators are after.
P9 truth_of(const dipole::magnetometer_params<double>& p) {
  const M3 Ainv = p.matrix.inverse();  // mount: identity
  const Eigen::JacobiSVD<M3> svd(Ainv, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const M3 D = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose() -
               M3::Identity();
  P9 t;
  t << p.bias_T, D(0, 0), D(1, 1), D(2, 2), D(0, 1), D(0, 2), D(1, 2);
  return t;
}

struct readings {
  std::vector<double> m, B;
  double sigma_T = 0;
  dipole::calibration_readings<double> view() const { return {m.data(), B.data(), B.size()}; }
};

readings read(const scenario& s, const dipole::magnetometer_params<double>& p) {
  const auto mag = dipole::make_magnetometer(p);
  REQUIRE(mag.ok());
  dipole::magnetometer_run<double> run(mag.value);
  readings r;
  for (std::size_t k = 0; k < s.B_B.size(); ++k) {
    const V y = run.next(s.B_B[k]);
    r.m.insert(r.m.end(), {y[0], y[1], y[2]});
    r.B.push_back(s.B_T[k]);
  }
  r.sigma_T = mag.value.white_sigma_T();
  return r;
}

double nees(const P9& e, const Eigen::Matrix<double, 9, 9>& P) { return e.dot(P.ldlt().solve(e)); }

constexpr int seeds = 100;
constexpr double chi2_900_low = 730, chi2_900_high = 1070;  // 900 -+ 4 sqrt(1800)

}  // namespace

TEST_CASE("TWOSTEP recovers the sensor model's bias and matrix within its covariance") {
  const geometry g;
  const scenario s = make_scenario(g);
  double sum = 0, sum_ellipsoid = 0, worst_bias_nT = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto p = sensor_of(std::uint64_t(seed), g.dt_s);
    const readings r = read(s, p);
    dipole::twostep_options<double> opt;
    opt.noise_sigma_T = r.sigma_T;
    const auto est = dipole::calibrate_twostep(r.view(), opt);
    REQUIRE(est.ok());
    const P9 e = est.value.parameters() - truth_of(p);
    sum += nees(e, est.value.covariance);
    worst_bias_nT = std::fmax(worst_bias_nT, e.head<3>().cwiseAbs().maxCoeff() * 1e9);
    const auto ell = dipole::calibrate_ellipsoid_fit(r.view());
    REQUIRE(ell.ok());
    sum_ellipsoid += nees(ell.value.parameters() - truth_of(p), est.value.covariance);
    // chi2 of the residuals: chi-square with 291 dof; 4 sigma = 4 sqrt(582) = 96.5.
    CHECK(std::abs(est.value.chi2 - 291) < 96.5);
  }
  INFO("sum of NEES over " << seeds << " seeds: " << sum << "; the ellipsoid fit's, against "
                           << "TWOSTEP's covariance: " << sum_ellipsoid << "; worst bias error "
                           << worst_bias_nT << " nT");
  CHECK(sum > chi2_900_low);
  CHECK(sum < chi2_900_high);
  // Cramer-Rao: no unbiased estimator beats F^-1, which TWOSTEP attains; the unweighted fit
  // (|B| from 25 to 50 uT along this orbit: weights 1/|B|^2 apart by 4) cannot do better.
  CHECK(sum_ellipsoid > sum);
}

TEST_CASE("Where |B| hardly varies the ellipsoid fit loses the scale and TWOSTEP keeps it") {
  // An equatorial orbit under a dipole tilted 2 degrees: |B| varies by about 3 %, so the free
  // constant of the ellipsoid fit (the centring) absorbs almost all of the overall scale tr(D)
  // (Alonso and Shuster 2002b, "Centering"); TWOSTEP's constraint k = c^T (I + E)^-1 c keeps it.
  geometry g;
  g.inclination_rad = 0.0;
  g.tilt_rad = 0.035;
  const scenario s = make_scenario(g);
  double sum = 0, sum_ellipsoid = 0, refused = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto p = sensor_of(std::uint64_t(1000 + seed), g.dt_s);
    const readings r = read(s, p);
    dipole::twostep_options<double> opt;
    opt.noise_sigma_T = r.sigma_T;
    const auto est = dipole::calibrate_twostep(r.view(), opt);
    INFO("seed " << seed << ": " << dipole::message(est.error).text);
    REQUIRE(est.ok());
    sum += nees(est.value.parameters() - truth_of(p), est.value.covariance);
    const auto ell = dipole::calibrate_ellipsoid_fit(r.view());
    if (!ell.ok()) {
      refused += 1;
      continue;
    }
    sum_ellipsoid += nees(ell.value.parameters() - truth_of(p), est.value.covariance);
  }
  INFO("TWOSTEP " << sum << ", ellipsoid fit " << sum_ellipsoid << " (" << refused << " refused)");
  CHECK(sum > chi2_900_low);
  CHECK(sum < chi2_900_high);
  // The ellipsoid fit far outside the chi-square band of an efficient estimator: its errors
  // are not those of the information the readings hold.
  CHECK(sum_ellipsoid > 10 * chi2_900_high);
}

TEST_CASE("Without the noise sigma TWOSTEP estimates it from the residuals") {
  const geometry g;
  const scenario s = make_scenario(g);
  for (int seed : {3, 17, 42}) {
    const auto p = sensor_of(std::uint64_t(seed), g.dt_s);
    const readings r = read(s, p);
    const auto est = dipole::calibrate_twostep(r.view());
    REQUIRE(est.ok());
    // sigma^2 from chi2 / 291: relative sd of sigma sqrt(1 / (2 291)) = 4.1 %; 4 sigma = 17 %.
    CHECK(std::abs(est.value.noise_sigma_T / r.sigma_T - 1) < 0.17);
    dipole::twostep_options<double> opt;
    opt.noise_sigma_T = r.sigma_T;
    const auto known = dipole::calibrate_twostep(r.view(), opt);
    REQUIRE(known.ok());
    // the same estimate: the weights scale with sigma^2 but for the sigma^4 term, a relative
    // (sigma / |B|)^2 ~ 1e-8 of the weights: far below a thousandth of a sigma
    const P9 d = est.value.parameters() - known.value.parameters();
    CHECK(nees(d, known.value.covariance) < 1e-6);
  }
}

TEST_CASE("The corrected readings give |B| back within the noise") {
  const geometry g;
  const scenario s = make_scenario(g);
  const auto p = sensor_of(5, g.dt_s);
  const readings r = read(s, p);
  dipole::twostep_options<double> opt;
  opt.noise_sigma_T = r.sigma_T;
  const auto est = dipole::calibrate_twostep(r.view(), opt);
  REQUIRE(est.ok());
  double before = 0, after = 0;
  for (std::size_t k = 0; k < r.B.size(); ++k) {
    const V m(r.m[3 * k], r.m[3 * k + 1], r.m[3 * k + 2]);
    before += std::pow(m.norm() - r.B[k], 2);
    after += std::pow(est.value.corrected_T(m).norm() - r.B[k], 2);
  }
  before = std::sqrt(before / double(r.B.size()));
  after = std::sqrt(after / double(r.B.size()));
  INFO("rms |B| residual before " << before * 1e9 << " nT, after " << after * 1e9 << " nT");
  // |m| - |B| is the projection of (I + D) n on the field's direction: sd sigma, the rms over
  // 300 within 4 sigma of it (relative sd 1 / sqrt(600) = 4.1 %); and the errors removed were
  // hundreds of nT.
  CHECK(after < 1.17 * r.sigma_T * 1.03);  // 1.03: |(I + D) n| is up to 3 % above |n|
  CHECK(after > 0.83 * r.sigma_T * 0.97);
  CHECK(before > 20 * after);
}

TEST_CASE("The sequential filter converges to the batch estimate within its covariance") {
  const geometry g;
  const scenario s = make_scenario(g);
  double worst_low = 1e9, worst_high = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    const auto p = sensor_of(std::uint64_t(seed), g.dt_s);
    const readings r = read(s, p);
    dipole::twostep_options<double> opt;
    opt.noise_sigma_T = r.sigma_T;
    const auto batch = dipole::calibrate_twostep(r.view(), opt);
    REQUIRE(batch.ok());
    dipole::calibration_filter<double> f(r.sigma_T);  // prior: 2 uT, 0.03
    for (std::size_t k = 0; k < r.B.size(); ++k)
      REQUIRE(f.update(V(r.m[3 * k], r.m[3 * k + 1], r.m[3 * k + 2]), r.B[k]).ok());
    const auto seq = f.estimate();
    CHECK(seq.count == r.B.size());
    const P9 d = seq.parameters() - batch.value.parameters();
    INFO("seed " << seed << ": (filter - batch) normalised by the filter's covariance "
                 << nees(d, seq.covariance));
    // chi2_9 at 1 - 1e-4 is 33.7: the difference of two efficient estimates of the same data
    // is far inside the filter's own covariance.
    CHECK(nees(d, seq.covariance) < 33.7);
    // and the two covariances: the filter cannot know more than the readings (sd >= the
    // batch's, less 10 % for its different linearisation points), and knows less where the
    // second-order term discounted its early readings
    for (int i = 0; i < 9; ++i) {
      const double ratio = seq.standard_deviations()[i] / batch.value.standard_deviations()[i];
      worst_low = std::fmin(worst_low, ratio);
      worst_high = std::fmax(worst_high, ratio);
    }
  }
  INFO("filter sd / batch sd from " << worst_low << " to " << worst_high);
  CHECK(worst_low > 0.9);   // measured 1.008
  CHECK(worst_high < 1.5);  // measured 1.19
}

TEST_CASE("TWOSTEP and the filter in float") {
  const geometry g;
  const scenario s = make_scenario(g);
  const auto p = sensor_of(11, g.dt_s);
  const readings r = read(s, p);
  std::vector<float> m(r.m.begin(), r.m.end()), B(r.B.begin(), r.B.end());
  dipole::twostep_options<float> opt;
  opt.noise_sigma_T = float(r.sigma_T);
  const auto est = dipole::calibrate_twostep(
      dipole::calibration_readings<float>{m.data(), B.data(), B.size()}, opt);
  REQUIRE(est.ok());
  const P9 e = est.value.parameters().cast<double>() - truth_of(p);
  // float's rounding of the readings (6e-8 relative, against a noise of 1e-4 relative) leaves
  // the estimate a draw of the same distribution: chi2_9 at 1 - 1e-4 is 33.7
  CHECK(nees(e, est.value.covariance.cast<double>()) < 33.7);
  dipole::calibration_filter<float> f(float(r.sigma_T));
  for (std::size_t k = 0; k < B.size(); ++k)
    REQUIRE(f.update(dipole::Vector3<float>(m[3 * k], m[3 * k + 1], m[3 * k + 2]), B[k]).ok());
  const P9 d = f.estimate().parameters().cast<double>() - truth_of(p);
  CHECK(nees(d, f.estimate().covariance.cast<double>()) < 33.7);
}

TEST_CASE("Calibration refuses bad inputs with error values") {
  using P = dipole::calibration_problem;
  const geometry g;
  const scenario s = make_scenario(g);
  const readings r = read(s, sensor_of(2, g.dt_s));
  dipole::twostep_options<double> opt;
  opt.noise_sigma_T = r.sigma_T;
  // fewer readings than unknowns + 1
  auto few = dipole::calibrate_twostep(
      dipole::calibration_readings<double>{r.m.data(), r.B.data(), 9}, opt);
  CHECK(few.error.problem == P::too_few_readings);
  CHECK(few.error.index == 9);
  CHECK(dipole::calibrate_twostep(dipole::calibration_readings<double>{r.m.data(), r.B.data(), 10},
                                  opt)
            .error.problem != P::too_few_readings);
  CHECK(dipole::calibrate_ellipsoid_fit(
            dipole::calibration_readings<double>{r.m.data(), r.B.data(), 9})
            .error.problem == P::too_few_readings);
  // a NaN reading, a zero magnitude: named by index
  readings bad = r;
  bad.m[3 * 17 + 1] = std::nan("");
  auto e = dipole::calibrate_twostep(bad.view(), opt);
  CHECK(e.error.problem == P::reading_not_finite);
  CHECK(e.error.index == 17);
  CHECK(std::string(dipole::message(e.error).text) == "reading 17: a reading is not finite (nan)");
  bad = r;
  bad.B[40] = 0;
  e = dipole::calibrate_twostep(bad.view(), opt);
  CHECK(e.error.problem == P::magnitude_not_positive);
  CHECK(e.error.index == 40);
  // sigma not positive
  opt.noise_sigma_T = -1e-9;
  CHECK(dipole::calibrate_twostep(r.view(), opt).error.problem == P::noise_not_positive);
  opt.noise_sigma_T = r.sigma_T;
  // A field fixed in sensor axes (no tumble, no turning: readings along one line) and a field
  // turning in one plane of the sensor (the tumble axis along the orbit normal of an
  // equatorial orbit under an untilted dipole: B along -Z always, turned about an axis...)
  // are unobservable.
  {
    readings line = r;
    for (std::size_t k = 0; k < line.B.size(); ++k) {
      const V m = V(0.6, 0.0, 0.8) * line.B[k] + V(3e-7, -2e-7, 1e-7);
      for (int i = 0; i < 3; ++i) line.m[3 * k + std::size_t(i)] = m[i];
    }
    const auto u = dipole::calibrate_twostep(line.view(), opt);
    CHECK(u.error.problem == P::unobservable);
    CHECK(dipole::calibrate_ellipsoid_fit(line.view()).error.problem == P::unobservable);
    readings plane = r;
    for (std::size_t k = 0; k < plane.B.size(); ++k) {
      const double a = 0.05 * double(k);
      const V m = V(std::cos(a), std::sin(a), 0.0) * plane.B[k] + V(3e-7, -2e-7, 1e-7);
      for (int i = 0; i < 3; ++i) plane.m[3 * k + std::size_t(i)] = m[i];
    }
    const auto q = dipole::calibrate_twostep(plane.view(), opt);
    CHECK(q.error.problem == P::unobservable);
    CHECK(q.error.value < 1e-8);
    // The same plane with the sensor's z exactly 0 (no bias there): the information matrix
    // has exact zero pivots, which a pseudo-inverse-like solve would hide.
    for (std::size_t k = 0; k < plane.B.size(); ++k) plane.m[3 * k + 2] = 0.0;
    const auto z = dipole::calibrate_twostep(plane.view(), opt);
    CHECK(z.error.problem == P::unobservable);
    CHECK(dipole::calibrate_ellipsoid_fit(plane.view()).error.problem == P::unobservable);
  }
  // the filter refuses a bad reading and keeps its state
  dipole::calibration_filter<double> f(r.sigma_T);
  CHECK(f.update(V(1e-5, std::nan(""), 0), 3e-5).problem == P::reading_not_finite);
  CHECK(f.update(V(1e-5, 0, 0), -3e-5).problem == P::magnitude_not_positive);
  CHECK(f.count() == 0);
  CHECK(f.estimate().parameters().isZero());
}
