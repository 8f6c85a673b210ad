// The analytic gradient G = dB/dr of the spherical-harmonic synthesis
// (igrf_model::field_and_gradient_E): against central differences of the field with a derived
// bound, the field curl- and divergence-free to rounding (on its AutoDiff Jacobian), near and on
// the poles, at degrees 1, 2 and 13, the dipole's closed-form gradient at degree 1, NED bases,
// igrf_series, and float.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "dipole/epoch_dipole.hpp"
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
using test::degree_bound_T;
using test::field_scale_T;
using test::gradient_scale_T_m;

/// The third derivative's size, sum_n (n + 2)(n + 3)(n + 4)/r^3 S_n [T/m^3].
double third_scale_T_m3(const igrf_model<double>& m, double r) {
  double s = 0.0;
  for (int n = 1; n <= m.max_degree(); ++n)
    s += double((n + 2) * (n + 3) * (n + 4)) / (r * r * r) * degree_bound_T(m, n, r);
  return s;
}

/// Central differences of field_E, column k = dB/dx_k.
Eigen::Matrix3d central_gradient(const igrf_model<double>& m, const Eigen::Vector3d& r, double h) {
  Eigen::Matrix3d G;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[k] = h;
    G.col(k) = (m.field_E(r + e) - m.field_E(r - e)) / (2.0 * h);
  }
  return G;
}

}  // namespace

TEST_CASE("gradient: central differences at degrees 1, 2, 13, poles included", "[igrf][gradient]") {
  std::mt19937_64 rng(20261230);
  std::uniform_real_distribution<double> year(1900.0, 2035.0);
  for (int N : {1, 2, 13}) {
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const auto m_d = make_igrf_derivative_model<double>(year(rng), N);
      const auto& m = m_d.model();
      const Eigen::Vector3d r_E = dipole::test::random_pole_rich_point(rng, k);
      const double r = r_E.norm();
      // Central difference error per entry: truncation h^2/6 |d^3 B| plus rounding
      // 2 x 32 eps |B| / (2h) (igrf_synthesis_rel of each field, on the scale sum S_n).
      // h minimises the sum: h^3 = 3 rounding / third.
      const double rounding = test::igrf_synthesis_rel<double> * field_scale_T(m, r);
      const double third = third_scale_T_m3(m, r);
      const double h = std::cbrt(3.0 * rounding / third);
      const double bound = h * h / 6.0 * third + rounding / h;
      const auto fg = m_d.field_and_gradient_E(r_E);
      const Eigen::Matrix3d cd = central_gradient(m, r_E, h);
      INFO("N " << N << " r_E " << r_E.transpose() << " h " << h);
      // Each entry within the bound.
      CHECK((fg.G_E - cd).cwiseAbs().maxCoeff() <= bound);
      worst = std::max(worst, (fg.G_E - cd).cwiseAbs().maxCoeff() / bound);
      // A bound that is not empty: the gradient is 1e5 times larger.
      CHECK(fg.G_E.norm() > 1e5 * bound);
      // B from the same recursion equals field_E to two syntheses' rounding.
      CHECK((fg.B_E - m.field_E(r_E)).norm() <=
            test::igrf_two_syntheses_rel<double> * field_scale_T(m, r));
    }
    WARN("degree " << N << ": worst |G - central difference| / bound " << worst);
  }
}

TEST_CASE("gradient: the field is curl- and divergence-free, and G is symmetric and trace-free",
          "[igrf][gradient]") {
  // field_and_gradient_E sums G's five independent entries and mirrors them (G_zz = -G_xx -
  // G_yy), which is right only if the synthesised field is curl- and divergence-free. That
  // premise is checked on the field's own Jacobian, by AutoDiff through field_E (no gradient
  // code): each entry is within one synthesis' rounding (32 eps) of the gradient's scale of
  // the exact, symmetric and trace-free Jacobian, so an asymmetry is within two of them and the
  // trace within three.
  std::mt19937_64 rng(20261231);
  std::uniform_real_distribution<double> year(1900.0, 2035.0);
  double worst_asym = 0.0, worst_trace = 0.0;
  for (int N : {1, 2, 13}) {
    for (int k = 0; k < 1000; ++k) {
      const auto m_d = make_igrf_derivative_model<double>(year(rng), N);
      const Eigen::Vector3d r_E = dipole::test::random_pole_rich_point(rng, k);
      Vector3<AD3> x;
      for (int i = 0; i < 3; ++i) x[i] = AD3(r_E[i], 3, i);
      const Vector3<AD3> B = m_d.model().field_E(x);
      Eigen::Matrix3d J;
      for (int i = 0; i < 3; ++i) J.row(i) = B[i].derivatives().transpose();
      const double scale = gradient_scale_T_m(m_d.model(), r_E.norm());
      const double asym = (J - J.transpose()).cwiseAbs().maxCoeff();
      const double trace = std::abs(J.trace());
      INFO("N " << N << " r " << r_E.transpose());
      CHECK(asym <= test::igrf_two_syntheses_rel<double> * scale);
      CHECK(trace <= 3.0 * test::igrf_synthesis_rel<double> * scale);
      worst_asym = std::max(worst_asym, asym / scale / std::numeric_limits<double>::epsilon());
      worst_trace = std::max(worst_trace, trace / scale / std::numeric_limits<double>::epsilon());
      // The analytic G mirrors its upper triangle and closes its trace: exactly.
      const Eigen::Matrix3d G = m_d.field_and_gradient_E(r_E).G_E;
      CHECK(G == G.transpose());
      CHECK(G(2, 2) == -(G(0, 0) + G(1, 1)));
    }
  }
  WARN("field's AutoDiff Jacobian: worst asymmetry " << worst_asym << " eps, worst trace "
                                                     << worst_trace << " eps (of the scale)");
}

TEST_CASE("gradient at degree 1 equals the dipole's closed form", "[igrf][gradient][dipole]") {
  // epoch_dipole of the same year is the degree-1 truncation; vector_dipole::gradient_E is
  // its closed-form gradient. Two short formulas (short_formula_rel) on the gradient scale.
  std::mt19937_64 rng(20270101);
  std::uniform_real_distribution<double> year(1900.0, 2035.0);
  for (int k = 0; k < 1000; ++k) {
    const double t = year(rng);
    const auto m_d = make_igrf_derivative_model<double>(t, 1);
    const auto& m = m_d.model();
    const auto dip = make_epoch_dipole<double>(t);
    REQUIRE(dip.ok());
    const Eigen::Vector3d r_E = dipole::test::random_pole_rich_point(rng, k);
    const Eigen::Matrix3d G = m_d.field_and_gradient_E(r_E).G_E;
    const Eigen::Matrix3d G_dip = dip.value.vector().gradient_E(r_E);
    INFO("t " << t << " r_E " << r_E.transpose());
    CHECK((G - G_dip).cwiseAbs().maxCoeff() <=
          test::short_formula_rel<double> * gradient_scale_T_m(m, r_E.norm()));
  }
}

TEST_CASE("gradient in a NED basis: displacements along N, E, D", "[igrf][gradient][ned]") {
  // (C G C^T)_ik = d(C B)_i / ds_k for a displacement s along the fixed basis C = dcm_NED_E:
  // the central differences of the NED field along N, E, D, with the bound of the E test.
  std::mt19937_64 rng(20270102);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const auto m_d = make_igrf_derivative_model<double>(1900.0 + 135.0 * u(rng));
    const auto& m = m_d.model();
    const geodetic_position<double> p{(u(rng) - 0.5) * double(constants::pi),
                                      2.0 * double(constants::pi) * u(rng), 1e6 * u(rng)};
    const Eigen::Vector3d r_E = geocentric_from_geodetic(p).r_E;
    const Eigen::Matrix3d C = dcm_NED_E_from_trig<double>(std::cos(p.lat_rad), std::sin(p.lat_rad),
                                                          std::sin(p.lon_rad), std::cos(p.lon_rad));
    const Eigen::Matrix3d G_NED = gradient_NED<double>(m_d.field_and_gradient_E(r_E).G_E, C);
    const double r = r_E.norm();
    const double rounding = test::igrf_synthesis_rel<double> * field_scale_T(m, r);
    const double third = third_scale_T_m3(m, r);
    const double h = std::cbrt(3.0 * rounding / third);
    const double bound = h * h / 6.0 * third + rounding / h;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d e = C.row(j).transpose() * h;
      const Eigen::Vector3d d = C * (m.field_E(r_E + e) - m.field_E(r_E - e)) / (2.0 * h);
      // The rotation adds a few roundings of |G| (rotation_entry_abs per product).
      CHECK((G_NED.col(j) - d).cwiseAbs().maxCoeff() <=
            bound + 2.0 * test::rotation_entry_abs<double> * G_NED.norm());
    }
  }
}

TEST_CASE("igrf_series::model_at with the gradient gives make_igrf_model's",
          "[igrf][gradient][series]") {
  auto series = std::make_unique<igrf_series<double>>();
  REQUIRE(series->status().ok());
  std::mt19937_64 rng(20270103);
  std::uniform_real_distribution<double> year(1900.0, 2035.0);
  igrf_derivative_model<double> m_d;
  for (int k = 0; k < 300; ++k) {
    const double t = year(rng);
    REQUIRE(series->model_at(t, m_d, {false, true}).ok());
    CHECK(m_d.has_gradient());
    const auto direct_d = make_igrf_derivative_model<double>(t);
    const auto& direct = direct_d.model();
    CHECK(direct_d.has_gradient());
    const Eigen::Vector3d r_E = dipole::test::random_pole_rich_point(rng, k);
    // Interpolated folded weights against folded interpolated coefficients: both syntheses'
    // rounding on the gradient scale.
    CHECK((m_d.field_and_gradient_E(r_E).G_E - direct_d.field_and_gradient_E(r_E).G_E)
              .cwiseAbs()
              .maxCoeff() <=
          test::igrf_two_syntheses_rel<double> * gradient_scale_T_m(direct, r_E.norm()));
  }
  // A model rebuilt without the gradient after one with it: NaN, not the previous year's G.
  REQUIRE(series->model_at(1990.0, m_d, {true, true}).ok());
  REQUIRE(!std::isnan(m_d.field_and_gradient_E(Eigen::Vector3d(7e6, 0, 0)).G_E(0, 0)));
  REQUIRE(series->model_at(2000.0, m_d, {true, false}).ok());
  CHECK(!m_d.has_gradient());
  CHECK(m_d.has_secular_variation());
  const auto stale = m_d.field_and_gradient_E(Eigen::Vector3d(7e6, 0, 0));
  CHECK(std::isnan(stale.G_E(0, 0)));
  CHECK(std::isnan(stale.B_E[0]));
  // A model that failed to build has a NaN gradient.
  const auto bad = make_igrf_derivative_model<double>(1800.0);
  CHECK(!bad.ok());
  CHECK(std::isnan(bad.field_and_gradient_E(Eigen::Vector3d(7e6, 0, 0)).G_E(0, 0)));
}

TEST_CASE("gradient in float: built in double, rounded once", "[igrf][gradient][float]") {
  // The float weights are the double ones rounded once; the float synthesis then rounds like
  // the field (32 eps_float), plus the float position's rounding moving each degree-n term by
  // (n + 3) eps/2 relative: 2 x igrf_synthesis_rel<float> on the gradient scale.
  std::mt19937_64 rng(20270104);
  std::uniform_real_distribution<double> year(1900.0, 2035.0);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = year(rng);
    const auto md_d = make_igrf_derivative_model<double>(t);
    const auto& md = md_d.model();
    const auto mf_d = make_igrf_derivative_model<float>(t);
    const Eigen::Vector3d r_E =
        dipole::test::random_pole_rich_point(rng, k).cast<float>().cast<double>();
    const Eigen::Matrix3d G_d = md_d.field_and_gradient_E(r_E).G_E;
    const Eigen::Matrix3d G_f = mf_d.field_and_gradient_E(r_E.cast<float>()).G_E.cast<double>();
    const double rel = (G_f - G_d).cwiseAbs().maxCoeff() / gradient_scale_T_m(md, r_E.norm());
    worst = std::max(worst, rel / double(std::numeric_limits<float>::epsilon()));
    CHECK(rel <= double(test::igrf_two_syntheses_rel<float>));
  }
  WARN("gradient in float: worst " << worst << " eps_float of the gradient scale");
}
