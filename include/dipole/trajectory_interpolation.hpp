#pragma once
// Interpolation of a sampled trajectory (an ephemeris): Lagrange of a given degree on positions,
// and cubic Hermite on positions and velocities. A time outside the samples' span is an error
// value, never an extrapolation.
//
// Times are seconds on a uniform scale (TAI, TT or GPS seconds from an epoch of your choice;
// never UTC seconds across a leap second, which would put a 1 s kink into every polynomial).
//
// Error behaviour, for samples h seconds apart on an orbit of radius r and mean motion w (the
// k-th derivative of the position is then about r w^k):
//  - Lagrange of degree n through the n + 1 samples around t: error <= r (w h)^(n+1) c_n, with
//    c_n = max over the window of |prod (s - k)| / (n+1)! (s in units of h; c_1 = 1/8,
//    c_3 = 0.0234 and c_7 = 1.07e-3 at the middle of a centred window; larger towards the
//    data's ends, where the window cannot be centred). High degrees on coarse steps oscillate
//    (Runge): keep w h small (LEO, w = 1.1e-3 rad/s, r = 7000 km, h = 60 s: n = 3 gives ~3 m,
//    n = 7 ~3 micrometres).
//  - Cubic Hermite on the bracketing pair (positions and velocities): error <= h^4 / 384 times
//    max |r''''| = r (w h)^4 / 384 for the position (LEO, h = 60 s: ~0.4 m); the velocity it
//    returns is the derivative of the cubic, good to sqrt(3)/216 h^3 max|d4r/dt4|, i.e.
//    r w^4 h^3 / 125 (LEO, h = 60 s: ~2 cm/s).
// tests/test_trajectory_interpolation.cpp checks both bounds on a circular orbit, and that each
// scheme reproduces polynomials of its degree exactly.

#include <cmath>
#include <cstddef>

#include "dipole/scalar.hpp"

namespace dipole {

/// A non-owning view of a sampled trajectory: n strictly increasing times [s], positions and
/// (for Hermite) velocities. velocities may be null for Lagrange.
template <class S>
struct trajectory_view {
  const double* times_s = nullptr;
  const Vector3<S>* positions = nullptr;
  const Vector3<S>* velocities = nullptr;
  std::size_t size = 0;
};

/// Why an interpolation was refused.
enum class interpolation_problem : unsigned char {
  none,
  outside_span,          ///< t before the first or after the last sample
  too_few_samples,       ///< fewer samples than the scheme needs (degree + 1, or 2)
  bad_degree,            ///< Lagrange degree below 1 or above max_lagrange_degree
  times_not_increasing,  ///< sample times not strictly increasing (or not finite)
  not_finite,            ///< t is NaN or infinite
  no_velocities          ///< Hermite needs the velocities
};

/// The error value; for outside_span, value is t and [span_start_s, span_end_s] the span.
struct interpolation_error {
  interpolation_problem problem = interpolation_problem::none;
  double value = 0.0;
  double span_start_s = 0.0;
  double span_end_s = 0.0;

  constexpr bool ok() const noexcept { return problem == interpolation_problem::none; }
};

/// What is allowed, as a sentence fragment.
constexpr const char* to_string(interpolation_problem p) noexcept {
  switch (p) {
    case interpolation_problem::none: return "ok";
    case interpolation_problem::outside_span:
      return "must lie within the samples' span (no extrapolation)";
    case interpolation_problem::too_few_samples:
      return "needs at least degree + 1 samples (Lagrange) or 2 (Hermite)";
    case interpolation_problem::bad_degree: return "must be a degree from 1 to 15";
    case interpolation_problem::times_not_increasing:
      return "sample times must be finite and strictly increasing";
    case interpolation_problem::not_finite: return "must be finite";
    case interpolation_problem::no_velocities: return "Hermite interpolation needs velocities";
  }
  return "unknown";
}

/// The highest Lagrange degree accepted.
inline constexpr int max_lagrange_degree = 15;

/// An interpolated state: position and velocity (the derivative of the interpolant).
template <class S>
struct interpolated_state {
  Vector3<S> position = Vector3<S>::Zero();
  Vector3<S> velocity = Vector3<S>::Zero();
  interpolation_error error{};

  constexpr bool ok() const noexcept { return error.ok(); }
};

/// Checks that the sample times are finite and strictly increasing (O(n); call once per
/// trajectory, the interpolators assume it).
template <class S>
interpolation_error validate(const trajectory_view<S>& traj) noexcept {
  if (traj.times_s == nullptr || traj.positions == nullptr || traj.size == 0)
    return {interpolation_problem::too_few_samples, 0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < traj.size; ++k) {
    if (!std::isfinite(traj.times_s[k]) || (k > 0 && !(traj.times_s[k] > traj.times_s[k - 1])))
      return {interpolation_problem::times_not_increasing, static_cast<double>(k), 0.0, 0.0};
  }
  return {};
}

namespace detail {

/// The index i with times[i] <= t <= times[i + 1] (t inside the span, size >= 2), by bisection.
inline std::size_t bracket(const double* times, std::size_t size, double t) noexcept {
  std::size_t lo = 0, hi = size - 1;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (times[mid] <= t)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

template <class S>
interpolation_error check_time(const trajectory_view<S>& traj, double t,
                               std::size_t needed) noexcept {
  if (!std::isfinite(t)) return {interpolation_problem::not_finite, t, 0.0, 0.0};
  if (traj.times_s == nullptr || traj.positions == nullptr || traj.size < needed)
    return {interpolation_problem::too_few_samples, static_cast<double>(traj.size), 0.0, 0.0};
  const double first = traj.times_s[0], last = traj.times_s[traj.size - 1];
  if (!(t >= first && t <= last)) return {interpolation_problem::outside_span, t, first, last};
  return {};
}

}  // namespace detail

/// Lagrange interpolation of degree n (n + 1 samples, the window as centred on t as the data
/// allow) of the positions; the velocity is the derivative of the same polynomial. The basis
/// is formed from time differences only, so a large epoch offset cancels exactly.
template <class S>
interpolated_state<S> interpolate_lagrange(const trajectory_view<S>& traj, double t,
                                           int degree) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  interpolated_state<S> out;
  if (degree < 1 || degree > max_lagrange_degree) {
    out.error = {interpolation_problem::bad_degree, static_cast<double>(degree), 0.0, 0.0};
    return out;
  }
  const std::size_t points = static_cast<std::size_t>(degree) + 1;
  out.error = detail::check_time(traj, t, points);
  if (!out.ok()) return out;
  // The window [first, first + points): centred on the bracketing interval, clamped to the data.
  const std::size_t i = detail::bracket(traj.times_s, traj.size, t);
  const std::size_t left = (points - 1) / 2;  // samples at or before times[i] besides i itself
  std::size_t first = i >= left ? i - left : 0;
  if (first + points > traj.size) first = traj.size - points;

  // Basis l_j(t) = prod_{m != j} (t - t_m) / (t_j - t_m) and its derivative.
  for (std::size_t j = first; j < first + points; ++j) {
    double basis = 1.0, derivative = 0.0;
    for (std::size_t m = first; m < first + points; ++m) {
      if (m == j) continue;
      const double denominator = traj.times_s[j] - traj.times_s[m];
      const double factor = (t - traj.times_s[m]) / denominator;
      derivative = derivative * factor + basis / denominator;  // product rule, one factor at a time
      basis *= factor;
    }
    out.position += traj.positions[j] * scalar_from_double<S>(basis);
    out.velocity += traj.positions[j] * scalar_from_double<S>(derivative);
  }
  return out;
}

/// Cubic Hermite interpolation between the two samples bracketing t, from their positions and
/// velocities; returns the cubic's position and its derivative.
template <class S>
interpolated_state<S> interpolate_hermite(const trajectory_view<S>& traj, double t) noexcept {
  DIPOLE_REQUIRE_SCALAR(S);
  interpolated_state<S> out;
  out.error = detail::check_time(traj, t, 2);
  if (!out.ok()) return out;
  if (traj.velocities == nullptr) {
    out.error = {interpolation_problem::no_velocities, 0.0, 0.0, 0.0};
    return out;
  }
  const std::size_t i = detail::bracket(traj.times_s, traj.size, t);
  const double h = traj.times_s[i + 1] - traj.times_s[i];
  const double s = (t - traj.times_s[i]) / h;
  // The cubic Hermite basis on [0, 1] and its derivatives (d/ds).
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
  const double d00 = 6.0 * s * (s - 1.0), d10 = (1.0 - s) * (1.0 - 3.0 * s);
  const double d01 = -d00, d11 = s * (3.0 * s - 2.0);
  auto c = [](double x) { return scalar_from_double<S>(x); };
  const Vector3<S>& r0 = traj.positions[i];
  const Vector3<S>& r1 = traj.positions[i + 1];
  const Vector3<S>& v0 = traj.velocities[i];
  const Vector3<S>& v1 = traj.velocities[i + 1];
  out.position = r0 * c(h00) + v0 * c(h10 * h) + r1 * c(h01) + v1 * c(h11 * h);
  out.velocity = r0 * c(d00 / h) + v0 * c(d10) + r1 * c(d01 / h) + v1 * c(d11);
  return out;
}

}  // namespace dipole
