#pragma once
// A synthetic degree-N coefficient set for the run-time model's tests (tests/test_sh_model.cpp,
// test_sh_model_fast.cpp), random Earth-fixed points, and a bound of the field's size from a
// model's coefficients (for the fast paths' rounding bounds, there and in the apps' tests).
#include <cmath>
#include <random>
#include <vector>

#include "dipole/igrf_coefficients.hpp"
#include "dipole/scalar.hpp"

namespace dipole::test {

/// A degree-133 set with one epoch, degree 1 of IGRF-14's 2025 and random coefficients decaying
/// like WMMHR2025's crustal field above (|g| <= 3000 / n^2 nT, SV to degree 15).
struct deep_set {
  std::vector<char> kind;
  std::vector<unsigned char> degree, order;
  std::vector<long double> values;
  igrf_coefficient_set set{};

  explicit deep_set(int N) {
    std::mt19937_64 rng(27);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto add = [&](char k, int n, int m, long double v, long double sv) {
      kind.push_back(k);
      degree.push_back(static_cast<unsigned char>(n));
      order.push_back(static_cast<unsigned char>(m));
      values.push_back(v);
      values.push_back(sv);
    };
    for (int n = 1; n <= N; ++n)
      for (int m = 0; m <= n; ++m) {
        const long double scale = n == 1 ? 30000.0L : 3000.0L / (n * n);
        const long double sv_scale = n <= 15 ? 10.0L / n : 0.0L;
        const auto draw = [&] { return static_cast<long double>(u(rng)); };
        add('g', n, m, scale * draw(), sv_scale * draw());
        if (m > 0) add('h', n, m, scale * draw(), sv_scale * draw());
      }
    set = {"deep",
           "Deep",
           N,
           static_cast<int>(kind.size()),
           1,
           2025,
           0,
           6371200.0L,
           2030.0,
           2030.0,
           2025.0,
           kind.data(),
           degree.data(),
           order.data(),
           values.data()};
  }
};

template <class S>
inline Vector3<S> E_point(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> rad(6.3e6, 4.2e7), z(-1.0, 1.0), lon(-3.14159, 3.14159);
  const double r = rad(rng), c = z(rng), s = std::sqrt(1.0 - c * c), l = lon(rng);
  return Vector3<S>(static_cast<S>(r * s * std::cos(l)), static_cast<S>(r * s * std::sin(l)),
                    static_cast<S>(r * c));
}

/// An upper bound of max |B_n| over the sphere of radius r, summed over n [T], from the model's
/// coefficients alone. With Schmidt semi-normalised P_n^m, sum_m (P_n^m)^2 = 1, so by Cauchy-
/// Schwarz |V_n| <= a q^(n+1) sqrt(sum_m g^2 + h^2) (q = a/r); Bernstein's inequality on the
/// sphere (the surface gradient of a degree-n harmonic is at most n times its maximum) with the
/// radial factor (n + 1)/r gives |B_n| <= (2n + 1) q^(n+2) sqrt(sum_m g^2 + h^2). With order > 0
/// each term is also multiplied by prod_{k=1..order} (2n + 2k + 1)/r: the same inequality for a
/// derivative, a harmonic one degree up (the bound of B''' for the central differences).
template <class Model>
inline double degree_bound_T(const Model& m, double r, int order = 0) {
  double sum = 0;
  const double q = static_cast<double>(m.reference_radius_m()) / r;
  for (int n = 1; n <= m.max_degree(); ++n) {
    double c2 = 0;
    for (int k = 0; k <= n; ++k) {
      const auto g = static_cast<double>(m.g_T(n, k)), h = static_cast<double>(m.h_T(n, k));
      c2 += g * g + h * h;
    }
    double term = (2 * n + 1) * std::pow(q, n + 2) * std::sqrt(c2);
    for (int k = 1; k <= order; ++k) term *= (2 * n + 2 * k + 1) / r;
    sum += term;
  }
  return sum;
}

}  // namespace dipole::test
