#pragma once
// The sizes the IGRF tests scale their rounding bounds by: per degree, a bound on the terms of
// B on a sphere, and the same for one spatial derivative (tests/test_igrf_gradient.cpp states
// the bounds in these units).

#include <cmath>

#include "dipole/igrf_model.hpp"

namespace dipole::test {

/// S_n = (a/r)^(n+2) (2n + 1) sum_m (|c_nm| + |d_nm|) for the coefficients c(kind, n, m), kind
/// 'g' or 'h' (the model's, or their rates): a bound on |B_n| (or its rate) anywhere on the
/// sphere of radius r (each component of -grad of a unit Schmidt harmonic is at most
/// (n + 1) |P| + n |dP| + n |P/sin| <= 2n + 1 in size, |P_n^m| <= 1).
template <class Coefficient>
double igrf_degree_bound(const igrf_model<double>& m, int n, double r, const Coefficient& c) {
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) sum += std::abs(c('g', n, k)) + std::abs(c('h', n, k));
  return std::pow(m.reference_radius_m() / r, n + 2) * double(2 * n + 1) * sum;
}

/// The model's own coefficients, as igrf_degree_bound reads them.
inline auto model_coefficients(const igrf_model<double>& m) {
  return [&m](char kind, int n, int k) { return kind == 'g' ? m.g_T(n, k) : m.h_T(n, k); };
}

/// S_n of the model's own coefficients [T].
inline double degree_bound_T(const igrf_model<double>& m, int n, double r) {
  return igrf_degree_bound(m, n, r, model_coefficients(m));
}

/// The field's size for rounding, sum_n S_n [T].
inline double field_scale_T(const igrf_model<double>& m, double r) {
  double s = 0.0;
  for (int n = 1; n <= m.max_degree(); ++n) s += degree_bound_T(m, n, r);
  return s;
}

/// The gradient's size for rounding, sum_n (n + 2)/r S_n (one derivative of a degree-n term
/// r^-(n+2) scales it by at most (n + 2)/r), of the coefficients c [T/m, or T/(m yr) for rates].
template <class Coefficient>
double gradient_scale(const igrf_model<double>& m, double r, const Coefficient& c) {
  double s = 0.0;
  for (int n = 1; n <= m.max_degree(); ++n) s += double(n + 2) / r * igrf_degree_bound(m, n, r, c);
  return s;
}

/// The same of the model's own coefficients [T/m].
inline double gradient_scale_T_m(const igrf_model<double>& m, double r) {
  return gradient_scale(m, r, model_coefficients(m));
}

}  // namespace dipole::test
