// include/dipole/magnetometer.hpp: the statistics of the noise and the drift against bounds
// from the sample size, quantisation and saturation, validation, and reproducibility (threads,
// runs, seeds, first samples).
//
// Every statistical bound below is a two-sided 4-sigma band of an (asymptotically) normal
// estimator: a false-failure probability of 6.3e-5 each. The seeds are fixed, so a run that
// passes passes every time (the tests are reproducible, not flaky); a seed that happened to
// fall outside would fail every time, with the probability above.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "dipole/magnetometer.hpp"
#include "support/catch.hpp"

namespace {

using dipole::magnetometer;
using dipole::magnetometer_params;
using dipole::make_magnetometer;
using V = dipole::Vector3<double>;

struct moments {
  double mean[3] = {0, 0, 0};
  double sd[3] = {0, 0, 0};
};

// Mean and sample standard deviation (n - 1) of the three axes of m, two-pass.
moments moments_of(const std::vector<V>& m) {
  moments r;
  const double n = static_cast<double>(m.size());
  for (const V& v : m)
    for (int i = 0; i < 3; ++i) r.mean[i] += v[i] / n;
  for (const V& v : m)
    for (int i = 0; i < 3; ++i) r.sd[i] += (v[i] - r.mean[i]) * (v[i] - r.mean[i]);
  for (double& s : r.sd) s = std::sqrt(s / (n - 1));
  return r;
}

std::vector<V> run(const magnetometer<double>& m, const V& B_B, std::uint64_t first,
                   std::size_t count) {
  dipole::magnetometer_run<double> r(m, first);
  std::vector<V> out(count);
  for (V& v : out) v = r.next(B_B);
  return out;
}

magnetometer<double> build(const magnetometer_params<double>& p) {
  const auto b = make_magnetometer<double>(p);
  REQUIRE(b.ok());
  return b.value;
}

}  // namespace

TEST_CASE("white noise: mean at the bias, sd = D sqrt(fs / 2), for several rates and densities",
          "[magnetometer]") {
  struct setting {
    double fs_Hz, D_T_rtHz;
  };
  const setting settings[] = {{1.0, 2e-9}, {10.0, 1.5e-10}, {100.0, 4e-8}, {0.2, 7e-9}};
  const std::size_t N = 20000;
  for (const setting& s : settings) {
    magnetometer_params<double> p;
    p.sample_rate_Hz = s.fs_Hz;
    p.noise_density_T_rtHz = s.D_T_rtHz;
    p.bias_T = V(1.2e-7, -3.4e-7, 5e-8);
    p.seed = 20260101u + static_cast<std::uint64_t>(s.fs_Hz * 10);
    const magnetometer<double> m = build(p);
    const double sigma = s.D_T_rtHz * std::sqrt(s.fs_Hz / 2);  // the definition under test
    REQUIRE(m.white_sigma_T() == sigma);
    const moments r = moments_of(run(m, V::Zero(), 0, N));
    for (int i = 0; i < 3; ++i) {
      INFO("fs " << s.fs_Hz << " Hz, D " << s.D_T_rtHz << ", axis " << i << ": mean - b = "
                 << r.mean[i] - p.bias_T[i] << ", sd / sigma = " << r.sd[i] / sigma);
      // The sample mean of N normals has sd sigma / sqrt N.
      CHECK(std::abs(r.mean[i] - p.bias_T[i]) <= 4 * sigma / std::sqrt(double(N)));
      // The sample sd of N normals has sd sigma / sqrt(2 (N - 1)) (asymptotically normal).
      CHECK(std::abs(r.sd[i] - sigma) <= 4 * sigma / std::sqrt(2.0 * double(N - 1)));
    }
  }
}

TEST_CASE("the mean follows M C_SB B_B + b", "[magnetometer]") {
  magnetometer_params<double> p;
  p.matrix << 1.02, 0.003, -0.01, 0.004, 0.98, 0.02, -0.015, 0.006, 1.01;
  const Eigen::Quaterniond mount = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  p.mount_qw = mount.w();
  p.mount_qx = mount.x();
  p.mount_qy = mount.y();
  p.mount_qz = mount.z();
  p.bias_T = V(2e-7, 1e-7, -4e-7);
  p.noise_density_T_rtHz = 1e-9;
  p.sample_rate_Hz = 10;
  const magnetometer<double> m = build(p);
  // The mounting through the fma formula equals Eigen's toRotationMatrix (the convention):
  // each entry of either C is within ~3 roundings (u = eps/2) of exact, so they differ by
  // <= 3 eps; times M (row sums of |M| <= 1.05) and the product's own 3 roundings: 8 eps.
  const dipole::Matrix3<double> A_eigen = p.matrix * mount.toRotationMatrix();
  CHECK((m.sensor_matrix() - A_eigen).cwiseAbs().maxCoeff() <= 8 * 2.2204460492503131e-16);
  const V B_B(2.1e-5, -1.3e-5, 3.7e-5);
  const std::size_t N = 20000;
  const moments r = moments_of(run(m, B_B, 0, N));
  const V expected = A_eigen * B_B + p.bias_T;
  for (int i = 0; i < 3; ++i) {
    // 4 sigma / sqrt N as above; the model's A differs from A_eigen by 1e-15 |B|, far below.
    CHECK(std::abs(r.mean[i] - expected[i]) <= 4 * m.white_sigma_T() / std::sqrt(double(N)));
  }
}

TEST_CASE("Allan deviation of the white noise: slope -1/2, level D / sqrt(2 tau)",
          "[magnetometer]") {
  // For white noise of per-sample sigma at rate fs, the mean of m samples (tau = m / fs) has
  // variance sigma^2 / m, so AVAR(tau) = E[(ybar_{j+1} - ybar_j)^2] / 2 = sigma^2 / m and
  // ADEV(tau) = sigma / sqrt(tau fs) = D sqrt(fs / 2) / sqrt(tau fs) = D / sqrt(2 tau).
  magnetometer_params<double> p;
  p.sample_rate_Hz = 10;
  p.noise_density_T_rtHz = 1e-8;
  p.seed = 77;
  const magnetometer<double> m = build(p);
  const std::size_t N = 100000;
  const std::vector<V> y = run(m, V::Zero(), 0, N);
  double log_adev_first = 0, log_adev_last = 0, band_first = 0, band_last = 0;
  const std::size_t cluster_sizes[] = {1, 4, 16, 64, 256};
  for (std::size_t c : cluster_sizes) {
    const std::size_t clusters = N / c, K = clusters - 1;  // K differences
    std::vector<double> mean(clusters, 0.0);
    for (std::size_t j = 0; j < clusters; ++j) {
      for (std::size_t k = 0; k < c; ++k) mean[j] += y[j * c + k][0];
      mean[j] /= double(c);
    }
    double sum = 0;
    for (std::size_t j = 0; j < K; ++j) sum += (mean[j + 1] - mean[j]) * (mean[j + 1] - mean[j]);
    const double adev = std::sqrt(sum / (2.0 * double(K)));
    const double tau = double(c) / p.sample_rate_Hz;
    const double expected = p.noise_density_T_rtHz / std::sqrt(2 * tau);
    // Consecutive differences d_j share a cluster (correlation -1/2), so the sum of K squares
    // has variance 3 K v^2 (v = var d): the AVAR estimate has relative sd sqrt(3 / K), the ADEV
    // half that, sqrt(3 / (4 K)).
    const double rel_sd = std::sqrt(3.0 / (4.0 * double(K)));
    INFO("tau " << tau << " s: ADEV " << adev << ", expected " << expected
                << ", ratio - 1 = " << adev / expected - 1 << ", 4-sigma band " << 4 * rel_sd);
    CHECK(std::abs(adev / expected - 1) <= 4 * rel_sd);
    if (c == 1) {
      log_adev_first = std::log(adev);
      band_first = rel_sd;
    }
    if (c == 256) {
      log_adev_last = std::log(adev);
      band_last = rel_sd;
    }
  }
  // The slope between tau = 0.1 s and 25.6 s; its sd is the two relative sds over ln 256
  // (independent enough: the shortest clusters barely constrain the longest).
  const double slope = (log_adev_last - log_adev_first) / std::log(256.0);
  INFO("slope " << slope);
  CHECK(std::abs(slope + 0.5) <= 4 * std::hypot(band_first, band_last) / std::log(256.0));
}

TEST_CASE("Gauss-Markov drift: autocorrelation e^-1 at lag tau, variance sigma^2, any step",
          "[magnetometer]") {
  struct setting {
    double fs_Hz, tau_s;
  };
  // phi = e^-0.02 (fine steps) and phi = e^-0.5 (dt = tau / 2, where Euler's 1 - dt/tau = 0.5
  // would give a lag-tau correlation of 0.25, not e^-1 = 0.368).
  const setting settings[] = {{1.0, 50.0}, {0.2, 10.0}};
  const std::size_t N = 100000;
  for (const setting& s : settings) {
    magnetometer_params<double> p;
    p.sample_rate_Hz = s.fs_Hz;
    p.drift_sigma_T = 3e-7;
    p.drift_tau_s = s.tau_s;
    p.seed = 4242;
    const magnetometer<double> m = build(p);
    const double phi = std::exp(-1 / (s.fs_Hz * s.tau_s));
    CHECK(std::abs(m.drift_phi() - phi) <= 2 * 2.2204460492503131e-16 * phi);  // both ~1 ulp
    const std::size_t lag = static_cast<std::size_t>(std::lround(s.tau_s * s.fs_Hz));
    const std::vector<V> x = run(m, V::Zero(), 0, N);
    const double L = double(lag), p2 = phi * phi, p2L = std::pow(phi, 2 * L);
    // Bartlett's formula for an AR(1): var(rho_hat(L)) = [(1 + phi^2)(1 - phi^2L) / (1 - phi^2)
    // - 2 L phi^2L] / N; var(s^2) / sigma^4 = 2 (1 + phi^2) / ((1 - phi^2) N) (known mean 0).
    const double rho_sd = std::sqrt(((1 + p2) * (1 - p2L) / (1 - p2) - 2 * L * p2L) / double(N));
    const double var_rel_sd = std::sqrt(2 * (1 + p2) / ((1 - p2) * double(N)));
    for (int i = 0; i < 3; ++i) {
      double c0 = 0, cL = 0;
      for (std::size_t k = 0; k < N; ++k) {
        c0 += x[k][i] * x[k][i];
        if (k + lag < N) cL += x[k][i] * x[k + lag][i];
      }
      const double rho = (cL / double(N - lag)) / (c0 / double(N));
      const double var = c0 / double(N);
      INFO("fs " << s.fs_Hz << " tau " << s.tau_s << " axis " << i << ": rho(tau) = " << rho
                 << " (band " << 4 * rho_sd
                 << "), var / sigma^2 = " << var / (p.drift_sigma_T * p.drift_sigma_T) << " (band "
                 << 4 * var_rel_sd << ")");
      CHECK(std::abs(rho - std::exp(-1.0)) <= 4 * rho_sd);
      CHECK(std::abs(var / (p.drift_sigma_T * p.drift_sigma_T) - 1) <= 4 * var_rel_sd);
    }
  }
}

TEST_CASE("the drift starts from its stationary distribution", "[magnetometer]") {
  // Over 4000 seeds x 3 axes, x_0 and x_1 each have variance sigma^2: the sample variance of
  // n = 12000 normals (known mean 0) has relative sd sqrt(2 / n).
  magnetometer_params<double> p;
  p.drift_sigma_T = 1e-7;
  p.drift_tau_s = 30;
  const int seeds = 4000;
  double s0 = 0, s1 = 0;
  for (int s = 0; s < seeds; ++s) {
    p.seed = 1000u + static_cast<std::uint64_t>(s);
    const magnetometer<double> m = build(p);
    const dipole::magnetometer_drift d0 = m.drift_at(0), d1 = m.drift_at(1);
    for (int i = 0; i < 3; ++i) {
      s0 += d0.x_T[i] * d0.x_T[i];
      s1 += d1.x_T[i] * d1.x_T[i];
    }
  }
  const double n = 3.0 * seeds, sigma2 = p.drift_sigma_T * p.drift_sigma_T;
  CHECK(std::abs(s0 / n / sigma2 - 1) <= 4 * std::sqrt(2 / n));
  CHECK(std::abs(s1 / n / sigma2 - 1) <= 4 * std::sqrt(2 / n));
}

TEMPLATE_TEST_CASE("quantisation to whole LSBs, ties away from zero, exact saturation",
                   "[magnetometer]", float, double) {
  using S = TestType;
  using VS = dipole::Vector3<S>;
  magnetometer_params<S> p;
  p.noise_density_T_rtHz = S(3e-9);
  p.sample_rate_Hz = S(10);
  p.lsb_T = S(13e-9);  // not a power of two
  p.range_T = S(8e-5);
  auto made = make_magnetometer<S>(p);
  REQUIRE(made.ok());
  const magnetometer<S>& m = made.value;
  // floor(8e-5 / 13e-9) = floor(6153.846) = 6153 levels (by hand).
  const S top = S(6153) * S(13e-9);
  CHECK(m.saturation_level_T() == top);
  long clamped = 0;
  for (int k = 0; k < 4000; ++k) {
    // Fields from -1.5 to 1.5 times the range, so that both ends saturate.
    const S f = S(1.2e-4) * S(std::sin(0.01 * k));
    const VS B(f, S(-0.7) * f, S(0.3) * f);
    const dipole::magnetometer_drift d = m.drift_at(std::uint64_t(k));
    const VS y = m.unquantised_S(B, d), out = m.measure_S(B, d);
    for (int i = 0; i < 3; ++i) {
      const S count = std::round(out[i] / *p.lsb_T);
      // A whole number of LSB: out is count * LSB to the bit (the product the model forms).
      CHECK(out[i] == count * *p.lsb_T);
      if (std::abs(y[i]) > top) {
        ++clamped;
        CHECK(out[i] == std::copysign(top, y[i]));  // clamps exactly to the top level
      } else {
        // Within half an LSB of the unquantised value, plus the roundings of y / LSB and of
        // count * LSB, each u = eps / 2 relative to |y|: eps |y| in all.
        CHECK(std::abs(out[i] - y[i]) <=
              *p.lsb_T / 2 + std::numeric_limits<S>::epsilon() * std::abs(y[i]));
      }
    }
  }
  CHECK(clamped > 1000);  // the sweep did reach both ends

  // Ties: with a power-of-two LSB and no noise, y = 2.5 LSB exactly: rounds away from zero.
  magnetometer_params<S> q;
  q.lsb_T = S(0x1p-20);
  auto exact = make_magnetometer<S>(q);
  REQUIRE(exact.ok());
  const VS tie(S(2.5) * *q.lsb_T, S(-2.5) * *q.lsb_T, S(2.25) * *q.lsb_T);
  const VS got = exact.value.measure_S(tie, exact.value.drift_at(0));
  CHECK(got == VS(S(3) * *q.lsb_T, S(-3) * *q.lsb_T, S(2) * *q.lsb_T));

  // Without an LSB, saturation clamps to the range itself.
  magnetometer_params<S> r;
  r.range_T = S(6.5e-5);
  auto sat = make_magnetometer<S>(r);
  REQUIRE(sat.ok());
  const VS in(S(1e-4), S(-7e-5), S(6.4e-5));
  CHECK(sat.value.measure_S(in, sat.value.drift_at(0)) == VS(S(6.5e-5), S(-6.5e-5), S(6.4e-5)));
  // NaN in, NaN out (not clamped into a plausible number).
  CHECK(std::isnan(sat.value.measure_S(VS::Constant(std::numeric_limits<S>::quiet_NaN()),
                                       sat.value.drift_at(0))[0]));
}

TEMPLATE_TEST_CASE("a range that is a whole number of LSB keeps its top level", "[magnetometer]",
                   float, double) {
  using S = TestType;
  using VS = dipole::Vector3<S>;
  // 7e-5 / 1e-9 rounds to 69999.99999999999 in double: a bare floor loses the 70000th level.
  const auto levels = [](S range, S lsb) {
    magnetometer_params<S> p;
    p.lsb_T = lsb;
    p.range_T = range;
    auto made = make_magnetometer<S>(p);
    REQUIRE(made.ok());
    const magnetometer<S>& m = made.value;
    // A field far beyond the range reads the top level: a whole count of LSB.
    const VS out = m.measure_S(VS(S(1), S(-1), S(0)), m.drift_at(0));
    CHECK(out[0] == m.saturation_level_T());
    CHECK(out[1] == -m.saturation_level_T());
    return std::round(out[0] / lsb);
  };
  CHECK(levels(S(7e-5), S(1e-9)) == S(70000));
  CHECK(levels(S(8e-5), S(1e-9)) == S(80000));
  CHECK(levels(S(1e-4), S(3e-9)) == S(33333));        // 33333.33: not a multiple, floored
  CHECK(levels(S(69999.9e-9), S(1e-9)) == S(69999));  // 0.1 below a level: floored
  // Both ends of the range: with range = 70000 LSB exactly, the top level is 70000 LSB.
  CHECK(levels(S(70000) * S(0x1p-30), S(0x1p-30)) == S(70000));
}

TEST_CASE(
    "the same seed gives the same bytes: threads, runs, first samples, and other seeds differ",
    "[magnetometer]") {
  magnetometer_params<double> p;
  p.matrix << 1.01, 0.002, 0, -0.003, 0.99, 0.001, 0, 0.004, 1.0;
  p.mount_qw = 0.6;
  p.mount_qz = 0.8;
  p.bias_T = V(1e-7, 0, -2e-7);
  p.noise_density_T_rtHz = 5e-9;
  p.drift_sigma_T = 2e-7;
  p.drift_tau_s = 120;
  p.sample_rate_Hz = 5;
  p.lsb_T = 1e-9;
  p.range_T = 1e-4;
  p.seed = 987654321u;
  const magnetometer<double> m = build(p);
  const std::size_t N = 3000;
  std::vector<V> field(N);
  for (std::size_t k = 0; k < N; ++k) {
    const double t = double(k) / p.sample_rate_Hz;
    field[k] = V(3e-5 * std::cos(1e-3 * t), 2e-5 * std::sin(1e-3 * t), -1e-5);
  }
  const auto one_run = [&](const magnetometer<double>& mm) {
    std::vector<V> out(N);
    dipole::magnetometer_run<double> r(mm, 0);
    for (std::size_t k = 0; k < N; ++k) out[k] = r.next(field[k]);
    return out;
  };
  const auto same_bytes = [](const std::vector<V>& a, const std::vector<V>& b, std::size_t from) {
    return std::memcmp(a.data(), b.data() + from, a.size() * sizeof(V)) == 0;
  };
  const std::vector<V> serial = one_run(m);
  CHECK(same_bytes(serial, one_run(m), 0));  // a second run

  // Four threads, each a contiguous share of the sample indices, each starting its own run.
  std::vector<V> parallel(N);
  const std::size_t threads = 4;
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      const std::size_t first = N * t / threads, last = N * (t + 1) / threads;
      dipole::magnetometer_run<double> r(m, first);
      for (std::size_t k = first; k < last; ++k) parallel[k] = r.next(field[k]);
    });
  }
  for (std::thread& th : pool) th.join();
  CHECK(same_bytes(parallel, serial, 0));

  // A run that starts at sample 1234 gives that sample's bytes of the run from 0.
  const std::size_t k0 = 1234;
  std::vector<V> late(N - k0);
  dipole::magnetometer_run<double> r(m, k0);
  for (std::size_t k = k0; k < N; ++k) late[k - k0] = r.next(field[k]);
  CHECK(same_bytes(late, serial, k0));
  // The white noise alone is random access: the same at sample k from any object of the seed.
  CHECK(m.white_noise_T(2999) == build(p).white_noise_T(2999));

  // Another seed: different noise in (nearly) every sample. Two independent draws agree on all
  // three axes after 1 nT quantisation only when the noise difference (sd ~ 10 nT) rounds to
  // 0, well under 10% of samples.
  p.seed = 987654322u;
  const std::vector<V> other = one_run(build(p));
  std::size_t equal = 0;
  for (std::size_t k = 0; k < N; ++k) equal += other[k] == serial[k] ? 1u : 0u;
  CHECK(equal < N / 10);
}

TEST_CASE("the parameters are validated, naming the field", "[magnetometer]") {
  using F = dipole::magnetometer_field;
  using P = dipole::magnetometer_problem;
  struct bad_case {
    void (*set)(magnetometer_params<double>&);
    F field;
    P problem;
  };
  const bad_case cases[] = {
      {[](magnetometer_params<double>& p) { p.matrix(1, 2) = std::nan(""); }, F::matrix,
       P::not_finite},
      {[](magnetometer_params<double>& p) { p.mount_qw = 0.9; }, F::mount, P::not_unit},
      {[](magnetometer_params<double>& p) { p.mount_qx = std::nan(""); }, F::mount, P::not_finite},
      {[](magnetometer_params<double>& p) {
         p.bias_T[2] = std::numeric_limits<double>::infinity();
       },
       F::bias, P::not_finite},
      {[](magnetometer_params<double>& p) { p.noise_density_T_rtHz = -1e-9; }, F::noise_density,
       P::negative},
      {[](magnetometer_params<double>& p) { p.drift_sigma_T = -1e-9; }, F::drift_sigma,
       P::negative},
      {[](magnetometer_params<double>& p) { p.drift_tau_s = 0; }, F::drift_tau, P::not_positive},
      {[](magnetometer_params<double>& p) { p.drift_tau_s = std::nan(""); }, F::drift_tau,
       P::not_finite},
      {[](magnetometer_params<double>& p) { p.sample_rate_Hz = -5; }, F::sample_rate,
       P::not_positive},
      {[](magnetometer_params<double>& p) { p.lsb_T = 0.0; }, F::lsb, P::not_positive},
      {[](magnetometer_params<double>& p) { p.range_T = -1e-4; }, F::range, P::not_positive},
      {[](magnetometer_params<double>& p) {
         p.lsb_T = 1e-6;
         p.range_T = 5e-7;
       },
       F::range, P::below_lsb},
  };
  CHECK(dipole::validate(magnetometer_params<double>{}).ok());
  for (const bad_case& c : cases) {
    magnetometer_params<double> p;
    c.set(p);
    const auto made = make_magnetometer<double>(p);
    INFO(dipole::to_string(c.field) << " " << dipole::to_string(c.problem));
    CHECK(made.error.field == c.field);
    CHECK(made.error.problem == c.problem);
    CHECK(!made.ok());
  }
  CHECK(std::string(dipole::to_string(F::drift_tau)) == "drift_tau_s");
  CHECK(std::string(dipole::to_string(P::not_positive)) == "must be > 0");
}

TEST_CASE("a rejected sensor measures NaN, and the error names the bad value", "[magnetometer]") {
  magnetometer_params<double> p;
  p.noise_density_T_rtHz = 1e-9;
  p.drift_sigma_T = 1e-8;
  p.drift_tau_s = -1;
  const auto made = make_magnetometer<double>(p);
  REQUIRE(!made.ok());
  CHECK(made.error.field == dipole::magnetometer_field::drift_tau);
  CHECK(made.error.value == -1.0);
  CHECK(std::string(dipole::message(made.error).text) == "drift_tau_s = -1: must be > 0");
  const magnetometer<double>& m = made.value;
  CHECK(!m.valid());
  const V B(2e-5, -1e-5, 4e-5);
  dipole::magnetometer_run<double> run(m, 5);
  const V y = run.next(B);
  const V y_drift0 = m.measure_S(B, m.drift_start());
  const V u = m.unquantised_S(B, m.drift_at(3));
  const V n = m.white_noise_T(7);
  for (int i = 0; i < 3; ++i) {
    CHECK(std::isnan(y[i]));
    CHECK(std::isnan(y_drift0[i]));
    CHECK(std::isnan(u[i]));
    CHECK(std::isnan(n[i]));
    CHECK(std::isnan(m.drift_start().x_T[i]));
  }
  CHECK(std::isnan(m.drift_phi()));
  CHECK(std::isnan(m.drift_gain_T()));
  CHECK(std::isnan(m.sensor_matrix()(0, 0)));
  // The default sensor stays a working perfect one.
  CHECK(magnetometer<double>().valid());
  CHECK(magnetometer<double>().measure_S(B, {}) == B);
}

TEST_CASE("validation errors carry the offending value", "[magnetometer]") {
  using F = dipole::magnetometer_field;
  const auto error_of = [](void (*set)(magnetometer_params<double>&)) {
    magnetometer_params<double> p;
    set(p);
    return dipole::validate(p);
  };
  CHECK(std::isnan(
      error_of([](magnetometer_params<double>& p) { p.matrix(1, 2) = std::nan(""); }).value));
  // A non-unit mount names its norm: |(0.9, 0, 0, 0)| = 0.9.
  CHECK(error_of([](magnetometer_params<double>& p) { p.mount_qw = 0.9; }).value == 0.9);
  CHECK(error_of([](magnetometer_params<double>& p) {
          p.bias_T[2] = -std::numeric_limits<double>::infinity();
        }).value == -std::numeric_limits<double>::infinity());
  CHECK(error_of([](magnetometer_params<double>& p) { p.sample_rate_Hz = -5; }).value == -5.0);
  CHECK(error_of([](magnetometer_params<double>& p) { p.noise_density_T_rtHz = -2e-9; }).value ==
        -2e-9);
  const dipole::magnetometer_error below = error_of([](magnetometer_params<double>& p) {
    p.lsb_T = 1e-6;
    p.range_T = 5e-7;
  });
  CHECK(below.value == 5e-7);
  CHECK(std::string(dipole::message(below).text) == "range_T = 5e-07: must be at least one LSB");
  const dipole::magnetometer_error id =
      error_of([](magnetometer_params<double>& p) { p.sensor_id = 0x80000000u; });
  CHECK(id.field == F::sensor_id);
  CHECK(id.value == 2147483648.0);
  CHECK(error_of([](magnetometer_params<double>& p) { p.sensor_id = 0x7fffffffu; }).ok());
}

TEST_CASE("sensor_id: two sensors on one seed get independent noise, and id 0 keeps streams 0, 1",
          "[magnetometer]") {
  magnetometer_params<double> p;
  p.noise_density_T_rtHz = 1e-9;
  p.drift_sigma_T = 1e-8;
  p.drift_tau_s = 50;
  p.sample_rate_Hz = 10;
  p.seed = 42;
  const magnetometer<double> a = make_magnetometer<double>(p).value;
  p.sensor_id = 1;
  const magnetometer<double> b = make_magnetometer<double>(p).value;
  p.sensor_id = 7;
  const magnetometer<double> c = make_magnetometer<double>(p).value;
  CHECK(a.sensor_id() == 0);
  CHECK(c.sensor_id() == 7);
  const double sigma_n = 1e-9 * std::sqrt(5.0);
  for (std::uint64_t k = 0; k < 50; ++k) {
    for (int i = 0; i < 3; ++i) {
      const auto axis = static_cast<std::uint32_t>(i);
      // id 0: the white noise of stream 0, as before sensor_id existed.
      CHECK(a.white_noise_T(k)[i] == sigma_n * dipole::standard_normal(42, 0, k, axis));
      // id 1 and 7: streams 2 and 14.
      CHECK(b.white_noise_T(k)[i] == sigma_n * dipole::standard_normal(42, 2, k, axis));
      CHECK(c.white_noise_T(k)[i] == sigma_n * dipole::standard_normal(42, 14, k, axis));
      CHECK(a.white_noise_T(k)[i] != b.white_noise_T(k)[i]);
      CHECK(a.white_noise_T(k)[i] != c.white_noise_T(k)[i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    const auto axis = static_cast<std::uint32_t>(i);
    CHECK(a.drift_start().x_T[i] == 1e-8 * dipole::standard_normal(42, 1, 0, axis));
    CHECK(b.drift_start().x_T[i] == 1e-8 * dipole::standard_normal(42, 3, 0, axis));
    CHECK(a.drift_at(20).x_T[i] != b.drift_at(20).x_T[i]);
  }
}

TEST_CASE("the drift gain keeps full precision as dt / tau -> 0", "[magnetometer]") {
  // gain = sigma sqrt(1 - phi^2) = sigma sqrt(-expm1(-2 x)), x = dt / tau. Reference: glibc's
  // expm1 (< 1 ulp). Ours: deterministic_expm1 (<= 3 ulp), sqrt halves it, times sigma rounds:
  // <= 3 ulp of the gain. 1 - phi^2 from a rounded phi would be off by ~1e-16 / x relative
  // (1e-4 at x = 1e-12).
  for (const double tau_s : {1e12, 1e9, 1e6, 1e3, 10.0, 1.0, 0.3}) {
    magnetometer_params<double> p;
    p.drift_sigma_T = 1e-7;
    p.drift_tau_s = tau_s;
    p.sample_rate_Hz = 1;
    const magnetometer<double> m = make_magnetometer<double>(p).value;
    const double x = 1.0 / tau_s;
    const double reference = 1e-7 * std::sqrt(-std::expm1(-2.0 * x));
    INFO("dt/tau " << x);
    CHECK(std::abs(m.drift_gain_T() - reference) <= 3 * 2.2204460492503131e-16 * reference);
  }
}
