#pragma once
// Random draws shared by the property tests: a seeded generator, and orbit parameters over the
// ranges the suite covers (LEO to beyond GEO, any inclination, tilt and phase).
#include <random>

#include <Eigen/Core>

#include "dipole/params.hpp"

namespace dipole::test {

struct rng_t {
  std::mt19937_64 gen;
  explicit rng_t(unsigned long long seed) : gen(seed) {}
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  /// A uniformly distributed direction.
  Eigen::Vector3d unit() {
    std::normal_distribution<double> n(0, 1);
    return Eigen::Vector3d(n(gen), n(gen), n(gen)).normalized();
  }
};

/// Orbit and dipole parameters drawn at random; with `any_phase` false the report's phase
/// (Omega = u0 = theta0 = 0, pole longitude -90 deg) is kept.
template <class S>
orbit_params<S> random_params(rng_t& rng, bool any_phase = true) {
  const double pi = double(constants::pi);
  orbit_params<S> p = report_case<S>();
  p.moment_Wbm = S(rng.uni(1e15, 1e16));
  p.mu_m3_s2 = S(rng.uni(1e14, 1e15));
  p.inclination_rad = S(rng.uni(0, pi));
  p.radius_m = S(rng.uni(6.4e6, 5e7));
  p.earth_rate_rad_s = S(rng.uni(-1e-4, 1e-4));
  p.tilt_rad = S(rng.uni(0, pi));
  if (any_phase) {
    p.raan_rad = S(rng.uni(-pi, pi));
    p.arg_lat0_rad = S(rng.uni(-pi, pi));
    p.gmst0_rad = S(rng.uni(-pi, pi));
    p.pole_lon_rad = S(rng.uni(-pi, pi));
  }
  return p;
}

}  // namespace dipole::test
