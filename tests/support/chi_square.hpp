#pragma once
// Chi-square quantiles for the consistency tests of the estimators (NEES, normalised errors):
// the Wilson-Hilferty cube-root normal approximation, chi2_p(k) ~ k (1 - 2/(9k) + z_p
// sqrt(2/(9k)))^3 (Wilson & Hilferty 1931; Johnson, Kotz & Balakrishnan, "Continuous Univariate
// Distributions" vol. 1, eq. 18.24), whose relative error at z = 3.29 is below 1e-3 for k >= 30
// (below 1e-2 from k = 3): far inside the bounds' width, which the tests use with a margin.

#include <cmath>

namespace dipole::test {

/// The standard normal quantile of 0.9995 (two-sided 99.9 %: 0.05 % in each tail).
inline constexpr double z_9995 = 3.2905267314919;

/// The chi-square quantile of k degrees of freedom at the normal quantile z.
inline double chi_square_quantile(double k, double z) {
  const double h = 2.0 / (9.0 * k);
  const double c = 1.0 - h + z * std::sqrt(h);
  return k * c * c * c;
}

/// The two-sided 99.9 % interval of the mean of m draws of a chi-square of k degrees of freedom
/// (their sum is chi-square of m k degrees).
struct interval {
  double low, high;
};
inline interval mean_chi_square_interval(double k, double m) {
  return {chi_square_quantile(m * k, -z_9995) / m, chi_square_quantile(m * k, z_9995) / m};
}

}  // namespace dipole::test
