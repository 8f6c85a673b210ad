#pragma once
// Random inputs for the spherical-harmonic tests: points that crowd the poles, and decimal years
// that hit every IGRF epoch and its two sides.

#include <cmath>
#include <random>
#include <vector>

#include "dipole/constants.hpp"
#include "dipole/scalar.hpp"

namespace dipole::test {

/// A random Earth-fixed point [m], r from 6000 km to GEO; one in five within a micro-degree of
/// a pole, one in twenty exactly on one (k: the draw's index).
inline Eigen::Vector3d random_pole_rich_point(std::mt19937_64& rng, int k) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double micro = 1e-6 * double(constants::pi) / 180.0;
  const double r = 6.0e6 + 3.6e7 * u(rng) * u(rng);
  double colat = std::acos(2.0 * u(rng) - 1.0);
  if (k % 10 == 0) colat = k % 20 == 0 ? 0.0 : micro * u(rng);
  if (k % 10 == 5)
    colat = k % 20 == 5 ? double(constants::pi) : double(constants::pi) - micro * u(rng);
  const double lon = 2.0 * double(constants::pi) * u(rng);
  return {r * std::sin(colat) * std::cos(lon), r * std::sin(colat) * std::sin(lon),
          r * std::cos(colat)};
}

/// Decimal years: every IGRF epoch exactly and 1e-7 yr either side, 2030 and 2035, then
/// n_random uniform over [1900, 2035].
inline std::vector<double> igrf_test_years(std::mt19937_64& rng, int n_random) {
  std::vector<double> years;
  for (int T = 1900; T <= 2025; T += 5) {
    years.push_back(T);
    if (T > 1900) years.push_back(T - 1e-7);
    years.push_back(T + 1e-7);
  }
  years.push_back(2030.0);
  years.push_back(2035.0);
  std::uniform_real_distribution<double> u(1900.0, 2035.0);
  for (int k = 0; k < n_random; ++k) years.push_back(u(rng));
  return years;
}

}  // namespace dipole::test
