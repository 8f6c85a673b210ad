// How far the float gradient of the SH synthesis (igrf_model<float>::field_and_gradient_E) is
// from the double one, relative to |G| (Frobenius), in eps_float: the measurement behind
// compare.cpp's gradient_synthesis_rel, made as igrf_tolerance.hpp's field bound was (the worst
// over many random points and years, then a factor 2 of margin). Host only; prints the worst.
//   usage: embedded_gradient_rounding [YEARS [POINTS_PER_YEAR]]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>

#include "dipole/igrf.hpp"

int main(int argc, char** argv) {
  const int years = argc > 1 ? std::atoi(argv[1]) : 200;
  const int points = argc > 2 ? std::atoi(argv[2]) : 1000;
  if (years <= 0 || points <= 0) {
    std::fprintf(stderr, "embedded_gradient_rounding: YEARS and POINTS_PER_YEAR must be > 0\n");
    return 2;
  }
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double pi = std::acos(-1.0), a = 6371200.0;
  const double eps_f = double(std::numeric_limits<float>::epsilon());
  double worst = 0, worst_r = 0, worst_year = 0;
  for (int y = 0; y < years; ++y) {
    const double year = 1900.0 + 135.0 * u(rng);  // IGRF-14's span and its SV extrapolation
    // Heap: the derivative models are 47 and 24 KB.
    const auto md = std::make_unique<dipole::igrf_derivative_model<double>>();
    const auto mf = std::make_unique<dipole::igrf_derivative_model<float>>();
    if (!md->rebuild(year, 13, dipole::igrf14, {false, true}).ok() ||
        !mf->rebuild(year, 13, dipole::igrf14, {false, true}).ok())
      return 2;
    for (int k = 0; k < points; ++k) {
      // r in [0.9 a, 1.3 a] (the embedded points' range), any direction, poles included.
      const double r = a * (0.9 + 0.4 * u(rng));
      double colat = std::acos(2.0 * u(rng) - 1.0);
      if (k % 50 == 0) colat = 0.0;
      if (k % 50 == 25) colat = pi;
      const double lon = 2.0 * pi * u(rng);
      const Eigen::Vector3f rf(float(r * std::sin(colat) * std::cos(lon)),
                               float(r * std::sin(colat) * std::sin(lon)),
                               float(r * std::cos(colat)));
      const Eigen::Matrix3d G_d = md->field_and_gradient_E(rf.cast<double>()).G_E;
      const Eigen::Matrix3d G_f = mf->field_and_gradient_E(rf).G_E.cast<double>();
      const double e = (G_f - G_d).cwiseAbs().maxCoeff() / (eps_f * G_d.norm());
      if (e > worst) {
        worst = e;
        worst_r = r / a;
        worst_year = year;
      }
    }
  }
  std::printf(
      "worst max_ik |G_float - G_double| = %.3g eps_float |G| over %d points "
      "(at r = %.3f a, year %.2f)\n",
      worst, years * points, worst_r, worst_year);
  return 0;
}
