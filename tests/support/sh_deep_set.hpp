#pragma once
// A synthetic degree-N coefficient set for the run-time model's tests (tests/test_sh_model.cpp,
// test_sh_model_fast.cpp), and random Earth-fixed points.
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

}  // namespace dipole::test
