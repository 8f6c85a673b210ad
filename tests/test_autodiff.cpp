// The model runs on Eigen::AutoDiffScalar, and its time derivative equals the analytic one,
// differentiated here by hand from docs/errata.md's eqs. (1)-(3).
#include <cmath>
#include <random>

#include "dipole/dipole.hpp"
// After Eigen/Core, which this header does not include itself.
#include <unsupported/Eigen/AutoDiff>

#include "support/catch.hpp"
#include "support/tolerance.hpp"

using namespace dipole;

namespace {
using AD_t = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;  // one derivative: d/dt

// d/dt of eqs. (1)-(3) with u = w0 t, e = we t (report phase), chain rule by hand.
Eigen::Vector3d analytic_rate(const orbit_params<double>& p, double t) {
  const double K = p.field_scale_T(), w0 = p.mean_motion_rad_s(), we = p.earth_rate_rad_s;
  const double c = std::cos(p.tilt_rad), s = std::sin(p.tilt_rad);
  const double ci = std::cos(p.inclination_rad), si = std::sin(p.inclination_rad);
  const double cu = std::cos(w0 * t), su = std::sin(w0 * t);
  const double cE = std::cos(we * t), sE = std::sin(we * t);
  const double A = c * si - s * ci * cE;
  const double dA = s * ci * sE * we;
  return {K * (-w0 * su * A + cu * dA - w0 * cu * s * sE - su * s * cE * we), K * s * si * sE * we,
          2 * K * (w0 * cu * A + su * dA - w0 * su * s * sE + cu * s * cE * we)};
}
}  // namespace

TEST_CASE("AutoDiffScalar gives the analytic dH/dt", "[autodiff]") {
  std::mt19937_64 rng(0xADULL);
  std::uniform_real_distribution<double> time(-2e4, 2e4), incl(0, 3.14159), rate(-1e-4, 1e-4);
  for (int k = 0; k < 500; ++k) {
    orbit_params<double> p = report_case<double>();
    p.inclination_rad = incl(rng);
    p.earth_rate_rad_s = rate(rng);
    const double t = time(rng);
    const orbit_field_model<AD_t> model(p.cast<AD_t>());
    const Vector3<AD_t> H = model.field_O(AD_t(t, 1, 0));  // seed d/dt = 1
    const Eigen::Vector3d H_plain = orbit_field_model<double>(p).field_O(t);
    const Eigen::Vector3d dH(H[0].derivatives()[0], H[1].derivatives()[0], H[2].derivatives()[0]);
    const Eigen::Vector3d dH_ref = analytic_rate(p, t);
    const double K = p.field_scale_T(), w0 = p.mean_motion_rad_s();
    // The value is the plain double path bit for bit (same operations).
    CHECK(Eigen::Vector3d(H[0].value(), H[1].value(), H[2].value()) == H_plain);
    // |dH/dt| <= 2K (w0 + |we|) (1 + ...): scale the field bound by the rate scale; two
    // differently ordered sums of ~10 terms each, so the same 45 eps + phase term suffice.
    const double rate_scale = K * (w0 + std::abs(p.earth_rate_rad_s));
    CHECK((dH - dH_ref).norm() <=
          test::field_bound_over_K<double>(w0 + std::abs(p.earth_rate_rad_s), t) * rate_scale);
  }
}

TEST_CASE("AutoDiffScalar<float> gives the analytic dH/dt", "[autodiff]") {
  // The float path, differentiated by AutoDiff, against the double hand derivative at the same
  // (float-rounded) parameters: the float field bound, scaled by the rate K (w0 + |we|).
  using ADf = Eigen::AutoDiffScalar<Eigen::Matrix<float, 1, 1>>;
  std::mt19937_64 rng(0xADF0ULL);
  std::uniform_real_distribution<double> time(-2e4, 2e4), incl(0, 3.14159), rate(-1e-4, 1e-4);
  for (int k = 0; k < 500; ++k) {
    orbit_params<float> pf = report_case<float>();
    pf.inclination_rad = float(incl(rng));
    pf.earth_rate_rad_s = float(rate(rng));
    const float t = float(time(rng));
    const orbit_field_model<ADf> model(pf.cast<ADf>());
    const Vector3<ADf> H = model.field_O(ADf(t, 1, 0));
    const Eigen::Vector3d dH(double(H[0].derivatives()[0]), double(H[1].derivatives()[0]),
                             double(H[2].derivatives()[0]));
    const orbit_params<double> pd = pf.cast<double>();
    const Eigen::Vector3d dH_ref = analytic_rate(pd, double(t));
    const double w = pd.mean_motion_rad_s() + std::abs(pd.earth_rate_rad_s);
    CHECK((dH - dH_ref).norm() <=
          double(test::field_bound_over_K<float>(float(w), t)) * pd.field_scale_T() * w);
  }
}
