// The spherical-harmonic synthesis on Eigen::AutoDiffScalar (igrf_model::field_E<T> and
// igrf_derivative_model::secular_variation_E_T_per_yr<T>): a model built in double, evaluated on
// AutoDiff positions, gives the exact Jacobian of its own rounding-free formula, against which the
// analytic gradient (field_and_gradient_E) is checked; and the AutoDiff value is the double path.
#include <cmath>
#include <limits>
#include <random>

#include "dipole/igrf.hpp"
#include "dipole/params.hpp"
// After Eigen/Core, which this header does not include itself.
#include <unsupported/Eigen/AutoDiff>

#include "support/catch.hpp"
#include "support/igrf_scales.hpp"
#include "support/igrf_tolerance.hpp"
#include "support/random_igrf_inputs.hpp"

using namespace dipole;

namespace {
using AD3 = Eigen::AutoDiffScalar<Eigen::Vector3d>;

/// The gradient's size for rounding [T/m] (support/igrf_scales.hpp); with rates = true the
/// same of the SV's rates [T/(m yr)].
double gradient_scale_T_m(const igrf_derivative_model<double>& m_d, double r, bool rates = false) {
  if (!rates) return test::gradient_scale_T_m(m_d.model(), r);
  return test::gradient_scale(m_d.model(), r, [&](char kind, int n, int k) {
    return kind == 'g' ? m_d.g_rate_T_per_yr(n, k) : m_d.h_rate_T_per_yr(n, k);
  });
}

Vector3<AD3> seeded(const Eigen::Vector3d& r) {
  Vector3<AD3> x;
  for (int i = 0; i < 3; ++i) x[i] = AD3(r[i], 3, i);
  return x;
}
}  // namespace

TEST_CASE("AutoDiff through the synthesis: the Jacobian is the analytic gradient",
          "[igrf][autodiff][gradient]") {
  // Two roundings of the same derivative (the forward-mode chain through the V/W recursion,
  // and the folded gradient weights): each like a synthesis, 32 eps of the gradient scale.
  std::mt19937_64 rng(20270201);
  std::uniform_real_distribution<double> year(1900.0, 2035.0);
  double worst = 0.0;
  for (int N : {1, 2, 13}) {
    for (int k = 0; k < 1000; ++k) {
      const auto m_d = make_igrf_derivative_model<double>(year(rng), N);
      const auto& m = m_d.model();
      const Eigen::Vector3d r = dipole::test::random_pole_rich_point(rng, k);
      const Vector3<AD3> B = m.field_E(seeded(r));
      Eigen::Matrix3d J;
      for (int i = 0; i < 3; ++i) J.row(i) = B[i].derivatives().transpose();
      const auto fg = m_d.field_and_gradient_E(r);
      // The value is the double path bit for bit (same operations in the same order; the
      // target is built with -ffp-contract=off so that neither path is fused differently).
      CHECK(Eigen::Vector3d(B[0].value(), B[1].value(), B[2].value()) == m.field_E(r));
      const double scale = gradient_scale_T_m(m_d, r.norm());
      INFO("N " << N << " r " << r.transpose());
      CHECK((J - fg.G_E).cwiseAbs().maxCoeff() <= test::igrf_two_syntheses_rel<double> * scale);
      worst = std::max(worst, (J - fg.G_E).cwiseAbs().maxCoeff() / scale /
                                  std::numeric_limits<double>::epsilon());
    }
  }
  WARN("AutoDiff Jacobian vs analytic gradient: worst " << worst << " eps of the scale");
}

TEST_CASE("AutoDiff through the SV synthesis: its value is secular_variation_E",
          "[igrf][autodiff][sv]") {
  // The SV is the same synthesis on the rate weights: on AutoDiff its value is the double
  // SV bit for bit, and its Jacobian (dSV/dr) is symmetric and trace-free like G's.
  std::mt19937_64 rng(20270202);
  std::uniform_real_distribution<double> year(1900.0, 2035.0);
  for (int k = 0; k < 500; ++k) {
    const auto m_d = make_igrf_derivative_model<double>(year(rng));
    const Eigen::Vector3d r = dipole::test::random_pole_rich_point(rng, k);
    const Vector3<AD3> sv = m_d.secular_variation_E_T_per_yr(seeded(r));
    CHECK(Eigen::Vector3d(sv[0].value(), sv[1].value(), sv[2].value()) ==
          m_d.secular_variation_E_T_per_yr(r));
    Eigen::Matrix3d J;
    for (int i = 0; i < 3; ++i) J.row(i) = sv[i].derivatives().transpose();
    // Each entry rounds like a synthesis on the SV's gradient scale (as for G above).
    const double bound =
        test::igrf_two_syntheses_rel<double> * gradient_scale_T_m(m_d, r.norm(), true);
    CHECK((J - J.transpose()).cwiseAbs().maxCoeff() <= bound);
    CHECK(std::abs(J.trace()) <= bound);
    CHECK(J.norm() > 1e6 * bound);
  }
}
