// The library's rate transforms (frames.hpp: rate_N_from_O, rate_O_from_N, rate_E_from_N,
// rate_in_turning_frame) against central differences in time of the vector dipole's field
// (vector_dipole::field_N, field_E): the rates come from the closed form's analytic rate_O, the
// differences from another evaluator, so the transforms are checked, not restated.
#include <cmath>

#include "dipole/dipole.hpp"
#include "support/catch.hpp"
#include "support/random_orbit.hpp"
#include "support/tolerance.hpp"

using namespace dipole;

// The new templates instantiated for every scalar type under the project's warnings
// (docs/style.md, point 6).
namespace dipole {
#define DIPOLE_INSTANTIATE_RATES(S)                                                          \
  template Vector3<S> rate_in_turning_frame(const Matrix3<S>&, const Vector3<S>&,            \
                                            const Vector3<S>&, const Vector3<S>&) noexcept;  \
  template Vector3<S> rate_N_from_O(const Matrix3<S>&, const Vector3<S>&, const Vector3<S>&, \
                                    const Vector3<S>&) noexcept;                             \
  template Vector3<S> rate_O_from_N(const Matrix3<S>&, const Vector3<S>&, const Vector3<S>&, \
                                    const Vector3<S>&) noexcept;                             \
  template Vector3<S> rate_E_from_N(const Matrix3<S>&, const S&, const Vector3<S>&,          \
                                    const Vector3<S>&) noexcept;                             \
  template Vector3<S> model_field_O(const orbit_params<S>&, const vector_dipole<S>&,         \
                                    const S&) noexcept;                                      \
  template struct result<orbit_field_model<S>, param_error>;                                 \
  template orbit_field_model_result<S> make_orbit_field_model(const orbit_params<S>&) noexcept;
DIPOLE_INSTANTIATE_RATES(float)
DIPOLE_INSTANTIATE_RATES(double)
DIPOLE_INSTANTIATE_RATES(long double)
#undef DIPOLE_INSTANTIATE_RATES
}  // namespace dipole

namespace {

// Everything a test needs at one time along the circular orbit of p.
struct sample {
  Vector3<double> H_O, dH_O;  // closed form and its analytic rate, orbit frame
  Matrix3<double> dcm_ON, dcm_EN;
  Vector3<double> omega_ON_O;
};

sample at(const orbit_params<double>& p, double t) {
  const orbit_field_model<double> m(p);
  const state_N<double> s = circular_state_N(p, t);
  sample out;
  m.field_and_rate_O(t, out.H_O, out.dH_O);
  out.dcm_ON = dcm_ON(s.r_N, s.v_N);
  out.dcm_EN = dcm_EN(earth_rotation_angle_rad(p, t));
  out.omega_ON_O = omega_ON_O(s.r_N, s.v_N);
  return out;
}

// The vector dipole's field at the satellite at t, in N or in E components.
Vector3<double> B_N(const orbit_params<double>& p, double t) {
  return vector_dipole<double>::from_params(p).field_N(circular_state_N(p, t).r_N,
                                                       earth_rotation_angle_rad(p, t));
}
Vector3<double> B_E(const orbit_params<double>& p, double t) {
  return dcm_EN(earth_rotation_angle_rad(p, t)) * B_N(p, t);
}

// Tolerance of a central difference (B(t + h) - B(t - h)) / 2h against the exact rate, per
// component [T/s]. Truncation: h^2/6 |B'''| with |B'''| <= 12 K W^3: W = 2 w0 + |we| is the
// highest frequency of a dipole seen along a circular orbit (products of two components of r_hat
// turning at w0, times the moment turning at we), and the amplitudes of K [3 (m.r) r - m] sum to
// at most K (3 sqrt(3) 2 + 1) < 12 K per component. Rounding: each of the two fields is within 25 eps K of
// exact (vector_dipole.hpp) plus the phase rounding eps (|u| + |theta|) 2K of each evaluation,
// over 2h; plus the closed form's own bound (field_bound_over_K) in units of K W.
double difference_tolerance(const orbit_params<double>& p, double t, double h) {
  const double K = p.field_scale_T(), w0 = p.mean_motion_rad_s(), we = std::abs(p.earth_rate_rad_s);
  const double W = 2 * w0 + we;
  const double eps = test::eps<double>;
  const double phase = std::abs(p.arg_lat0_rad) + std::abs(p.gmst0_rad) + (w0 + we) * std::abs(t);
  const double truncation = h * h / 6 * 12 * K * W * W * W;
  const double rounding = 2 * (25 * eps * K + 2 * eps * (phase + 4) * 2 * K) / (2 * h);
  return truncation + rounding + test::field_bound_over_K<double>(w0 + we, t) * K * W;
}

}  // namespace

TEST_CASE("rate_N_from_O gives the inertial rate of the field", "[frames][rates]") {
  test::rng_t rng(0xF4A3ULL);
  for (int k = 0; k < 300; ++k) {
    const orbit_params<double> p = test::random_params<double>(rng);
    const double h = 1.0 / 64;  // a power of two: t +- h is exact for t a multiple of h
    const double t = h * std::round(rng.uni(-1e4, 1e4) / h);
    const sample s = at(p, t);
    const Vector3<double> dB_N =
        rate_N_from_O(Matrix3<double>(s.dcm_ON.transpose()), s.omega_ON_O, s.H_O, s.dH_O);
    const Vector3<double> diff = (B_N(p, t + h) - B_N(p, t - h)) / (2 * h);
    INFO("k " << k << " t " << t);
    CHECK((dB_N - diff).cwiseAbs().maxCoeff() <= difference_tolerance(p, t, h));
    // Not the naive rotation of the rate: the frame's turn matters (|w0 H| ~ K w0).
    const Vector3<double> naive = s.dcm_ON.transpose() * s.dH_O;
    CHECK((naive - diff).norm() > 100 * difference_tolerance(p, t, h));
  }
}

TEST_CASE("rate_E_from_N gives the Earth-fixed rate of the field", "[frames][rates]") {
  test::rng_t rng(0xE4A3ULL);
  for (int k = 0; k < 300; ++k) {
    const orbit_params<double> p = test::random_params<double>(rng);
    const double h = 1.0 / 64;
    const double t = h * std::round(rng.uni(-1e4, 1e4) / h);
    const sample s = at(p, t);
    const Matrix3<double> dcm_NO = s.dcm_ON.transpose();
    const Vector3<double> dB_N = rate_N_from_O(dcm_NO, s.omega_ON_O, s.H_O, s.dH_O);
    const Vector3<double> B_E_t = s.dcm_EN * (dcm_NO * s.H_O);
    const Vector3<double> dB_E = rate_E_from_N(s.dcm_EN, p.earth_rate_rad_s, B_E_t, dB_N);
    const Vector3<double> diff = (B_E(p, t + h) - B_E(p, t - h)) / (2 * h);
    INFO("k " << k << " t " << t);
    CHECK((dB_E - diff).cwiseAbs().maxCoeff() <= difference_tolerance(p, t, h));
  }
}

TEST_CASE("rate_O_from_N undoes rate_N_from_O, and a body frame uses the same rule",
          "[frames][rates]") {
  test::rng_t rng(0x0B0DULL);
  for (int k = 0; k < 1000; ++k) {
    const orbit_params<double> p = test::random_params<double>(rng);
    const double t = rng.uni(-1e4, 1e4);
    const sample s = at(p, t);
    const double K = p.field_scale_T();
    const double rate_scale = 2 * K * (p.mean_motion_rad_s() + std::abs(p.earth_rate_rad_s));
    const Vector3<double> dB_N =
        rate_N_from_O(Matrix3<double>(s.dcm_ON.transpose()), s.omega_ON_O, s.H_O, s.dH_O);
    const Vector3<double> back = rate_O_from_N(s.dcm_ON, s.omega_ON_O, s.H_O, dB_N);
    // Two rotations (3-term dot products of unit-size entries, 3 u each, plus the matrix's own
    // orthogonality error of a few eps) and two cross products of size <= 2K w0: 16 eps.
    CHECK((back - s.dH_O).cwiseAbs().maxCoeff() <= 16 * test::eps<double> * rate_scale);
  }
  // A frame A spinning at a constant rate w about z relative to N sees a fixed inertial vector
  // v_N turn backwards: v_A(t) = R_z(-w t) v_N, dv_A/dt = -w z x v_A (exactly, by hand).
  const double w = 0.3, t = 2.0;
  const Vector3<double> v_N(1.0, 2.0, 3.0);
  const Matrix3<double> dcm_AN = dcm_EN(w * t);  // the same rotation about z
  const Vector3<double> v_A = dcm_AN * v_N;
  const Vector3<double> dv_A =
      rate_in_turning_frame(dcm_AN, Vector3<double>(0, 0, w), v_A, Vector3<double>(0, 0, 0));
  const Vector3<double> by_hand(w * v_A[1], -w * v_A[0], 0.0);               // -w z x v_A
  CHECK((dv_A - by_hand).norm() <= 4 * test::eps<double> * w * v_N.norm());  // products: 1 u each
}
