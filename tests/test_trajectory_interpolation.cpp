// Trajectory interpolation: exact on polynomials of the scheme's degree, within the documented
// error bounds on a circular orbit (and close to them: the bounds are not loose), and error
// values for every refused input.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "dipole/trajectory_interpolation.hpp"
#include "support/catch.hpp"

using dipole::interpolation_problem;
using dipole::trajectory_view;
using dipole::Vector3;

namespace {

// max over s in [s_lo, s_hi] of |prod_k (s - node_k)| / (n + 1)!, nodes first .. first + n.
double lagrange_constant(int n, int first, double s_lo, double s_hi) {
  double factorial = 1;
  for (int k = 2; k <= n + 1; ++k) factorial *= k;
  double worst = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double s = s_lo + (s_hi - s_lo) * i / 2000.0;
    double p = 1;
    for (int k = first; k <= first + n; ++k) p *= s - k;
    worst = std::max(worst, std::fabs(p));
  }
  return worst / factorial;
}

struct circular_orbit {
  double radius = 7.0e6, rate = 1.1e-3;  // LEO: r = 7000 km, w = 1.1e-3 rad/s
  Vector3<double> r(double t) const {
    return {radius * std::cos(rate * t), radius * std::sin(rate * t), 0.0};
  }
  Vector3<double> v(double t) const {
    return {-radius * rate * std::sin(rate * t), radius * rate * std::cos(rate * t), 0.0};
  }
};

}  // namespace

TEST_CASE("Lagrange of degree n reproduces polynomials of degree n, and Hermite reproduces cubics",
          "[interpolation]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0), jitter(0.0, 0.6);
  for (int degree : {1, 2, 3, 5, 7, 9}) {
    // A vector polynomial of this degree with ~7e6 m values over 0..600 s, at uneven times.
    std::vector<Vector3<double>> c(static_cast<std::size_t>(degree) + 1);
    for (auto& ck : c)
      ck = Vector3<double>(coefficient(rng), coefficient(rng), coefficient(rng)) * 7e6;
    const auto p = [&](double t) {
      const double u = t / 600.0;
      Vector3<double> sum = Vector3<double>::Zero();
      for (std::size_t k = c.size(); k-- > 0;) sum = sum * u + c[k];
      return sum;
    };
    const auto dp = [&](double t) {
      const double u = t / 600.0;
      Vector3<double> sum = Vector3<double>::Zero();
      for (std::size_t k = c.size(); k-- > 1;) sum = sum * u + c[k] * static_cast<double>(k);
      return Vector3<double>(sum / 600.0);
    };
    std::vector<double> times;
    std::vector<Vector3<double>> positions, velocities;
    for (int k = 0; k < 20; ++k) {
      times.push_back(30.0 * (k + jitter(rng)));
      positions.push_back(p(times.back()));
      velocities.push_back(dp(times.back()));
    }
    const trajectory_view<double> traj{times.data(), positions.data(), velocities.data(),
                                       times.size()};
    REQUIRE(dipole::validate(traj).ok());
    double worst_r = 0, worst_v = 0, worst_hr = 0, worst_hv = 0;
    for (int i = 0; i <= 500; ++i) {
      const double t = times.front() + (times.back() - times.front()) * i / 500.0;
      const auto s = dipole::interpolate_lagrange(traj, t, degree);
      REQUIRE(s.ok());
      worst_r = std::max(worst_r, (s.position - p(t)).norm());
      worst_v = std::max(worst_v, (s.velocity - dp(t)).norm());
      if (degree == 3) {
        const auto h = dipole::interpolate_hermite(traj, t);
        REQUIRE(h.ok());
        worst_hr = std::max(worst_hr, (h.position - p(t)).norm());
        worst_hv = std::max(worst_hv, (h.velocity - dp(t)).norm());
      }
    }
    INFO("degree " << degree);
    // Rounding only: ~1e7 m values times a Lebesgue constant below ~100 for these nodes, a few
    // ulp (2e-9 m) each: 1e-5 m, and 1e-5 m / 30 s step for the velocity.
    CHECK(worst_r <= 1e-5);
    CHECK(worst_v <= 1e-6);
    CHECK(worst_hr <= 1e-5);
    CHECK(worst_hv <= 1e-6);
  }
}

TEST_CASE("on a circular LEO orbit the errors follow the documented bounds", "[interpolation]") {
  const circular_orbit orbit;
  const double h = 60.0;
  std::vector<double> times;
  std::vector<Vector3<double>> positions, velocities;
  for (int k = 0; k <= 60; ++k) {
    times.push_back(h * k);
    positions.push_back(orbit.r(times.back()));
    velocities.push_back(orbit.v(times.back()));
  }
  const trajectory_view<double> traj{times.data(), positions.data(), velocities.data(),
                                     times.size()};
  const double wh = orbit.rate * h;
  for (int n : {1, 3, 5, 7}) {
    const int left = (n - 1) / 2;
    // Centred windows in the middle of the data; at the ends the window runs from the first
    // sample, the worst case being nodes 0..n with t anywhere in [0, n].
    const double bound_mid = orbit.radius * std::pow(wh, n + 1) * lagrange_constant(n, -left, 0, 1);
    const double bound_end = orbit.radius * std::pow(wh, n + 1) * lagrange_constant(n, 0, 0, n);
    double worst_mid = 0, worst_all = 0;
    for (int i = 0; i <= 6000; ++i) {
      const double t = times.back() * i / 6000.0;
      const auto s = dipole::interpolate_lagrange(traj, t, n);
      REQUIRE(s.ok());
      const double e = (s.position - orbit.r(t)).norm();
      worst_all = std::max(worst_all, e);
      if (t >= 10 * h && t <= 50 * h) worst_mid = std::max(worst_mid, e);
    }
    INFO("degree " << n << ": mid " << worst_mid << " m (bound " << bound_mid << "), all "
                   << worst_all << " m (bound " << bound_end << ")");
    // The remainder theorem with |d^(n+1) r / dt^(n+1)| = r w^(n+1) exactly on a circle; 1e-7 m
    // of rounding on top (7e6 m values).
    CHECK(worst_mid <= bound_mid + 1e-7);
    CHECK(worst_all <= bound_end + 1e-7);
    // And the bound is reached to within a factor 2 (it is not a loose bound) where it is
    // well above rounding.
    if (bound_mid > 1e-6) CHECK(worst_mid >= 0.5 * bound_mid);
  }
  // Cubic Hermite: position h^4/384 r w^4, velocity sqrt(3)/216 h^3 r w^4.
  const double bound_r = orbit.radius * std::pow(wh, 4) / 384.0;
  const double bound_v =
      std::sqrt(3.0) / 216.0 * std::pow(h, 3) * orbit.radius * std::pow(orbit.rate, 4);
  double worst_r = 0, worst_v = 0;
  for (int i = 0; i <= 6000; ++i) {
    const double t = times.back() * i / 6000.0;
    const auto s = dipole::interpolate_hermite(traj, t);
    REQUIRE(s.ok());
    worst_r = std::max(worst_r, (s.position - orbit.r(t)).norm());
    worst_v = std::max(worst_v, (s.velocity - orbit.v(t)).norm());
  }
  INFO("Hermite: " << worst_r << " m (bound " << bound_r << "), " << worst_v << " m/s (bound "
                   << bound_v << ")");
  // The error terms hold to leading order; the next is (w h)^2 = 0.4 % smaller: 1 % of margin.
  CHECK(worst_r <= 1.01 * bound_r);
  CHECK(worst_r >= 0.5 * bound_r);
  CHECK(worst_v <= 1.01 * bound_v);
  CHECK(worst_v >= 0.5 * bound_v);
  // At the samples themselves both schemes return the samples (to rounding of 7e6 m).
  const auto at = dipole::interpolate_hermite(traj, times[17]);
  CHECK((at.position - positions[17]).norm() <= 1e-8);
  CHECK((dipole::interpolate_lagrange(traj, times[17], 7).position - positions[17]).norm() <= 1e-8);
}

TEST_CASE("interpolation refuses what it cannot do, with error values", "[interpolation][errors]") {
  const double times[] = {0.0, 60.0, 120.0, 180.0};
  const Vector3<double> r[] = {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  const trajectory_view<double> traj{times, r, nullptr, 4};
  const auto before = dipole::interpolate_lagrange(traj, -0.001, 3);
  CHECK(before.error.problem == interpolation_problem::outside_span);
  CHECK(before.error.value == -0.001);
  CHECK(before.error.span_start_s == 0.0);
  CHECK(before.error.span_end_s == 180.0);
  CHECK(dipole::interpolate_lagrange(traj, 180.001, 1).error.problem ==
        interpolation_problem::outside_span);
  CHECK(dipole::interpolate_lagrange(traj, 180.0, 3).ok());  // the span is closed
  CHECK(dipole::interpolate_lagrange(traj, std::numeric_limits<double>::quiet_NaN(), 3)
            .error.problem == interpolation_problem::not_finite);
  CHECK(dipole::interpolate_lagrange(traj, 10.0, 0).error.problem ==
        interpolation_problem::bad_degree);
  CHECK(dipole::interpolate_lagrange(traj, 10.0, 16).error.problem ==
        interpolation_problem::bad_degree);
  CHECK(dipole::interpolate_lagrange(traj, 10.0, 4).error.problem ==
        interpolation_problem::too_few_samples);
  CHECK(dipole::interpolate_hermite(traj, 10.0).error.problem ==
        interpolation_problem::no_velocities);
  const double unordered[] = {0.0, 60.0, 60.0, 180.0};
  CHECK(dipole::validate(trajectory_view<double>{unordered, r, nullptr, 4}).problem ==
        interpolation_problem::times_not_increasing);
  CHECK(dipole::validate(traj).ok());
  // Linear data: degree 1 and 3 both give it back exactly, in float too.
  const Vector3<float> rf[] = {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  const auto f =
      dipole::interpolate_lagrange(trajectory_view<float>{times, rf, nullptr, 4}, 90.0, 3);
  REQUIRE(f.ok());
  // A few float roundings of numbers near 2.5: 1e-6.
  CHECK(std::fabs(f.position[0] - 2.5f) <= 1e-6f);
  CHECK(std::fabs(f.velocity[0] - 1.0f / 60.0f) <= 1e-8f);
}
