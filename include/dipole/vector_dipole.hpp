#pragma once
// The Earth-fixed centred dipole as a vector field: B at any position vector, in Earth-fixed or
// inertial components, and its spatial gradient. It serves any propagator's output, elliptical
// orbits included.

#include <cmath>

#include "dipole/constants.hpp"
#include "dipole/frames.hpp"
#include "dipole/params.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// A centred magnetic dipole fixed in the Earth (the "moment type"): the moment Me [Wb m = T m^3]
/// and its unit direction m_hat_E in Earth-fixed (ECEF) components. The moment points into the
/// southern hemisphere, away from the boreal geomagnetic pole.
///
/// Field (docs/errata.md, "Conventions"; docs/igrf-notes.md, "The dipole terms"):
///     B = (Me / r^3) [3 (m_hat . r_hat) r_hat - m_hat]                        [T]
/// Gradient dB_i/dr_j (differentiating the line above):
///     G = (3 Me / r^4) [r_hat m_hat^T + m_hat r_hat^T + (m_hat . r_hat)(I - 5 r_hat r_hat^T)]
/// which is symmetric (curl B = 0) and trace-free (div B = 0) outside the origin.
///
/// Defined for every input: r = 0 (the source, where B is singular) or any non-finite component
/// of r give all-NaN results. Elsewhere B is finite as long as Me / r^3 (Me / r^4 for G) is
/// representable; r is normalised by its largest component, so no square of r overflows.
/// Accuracy, for exact inputs: |dB| <= 25 eps Me / r^3 (first-order bound; 15.5 eps measured,
/// worst of 2e6 draws), and |dG_ij| <= 72 eps 3 Me / r^4 (bound; 26 eps measured); see
/// tests/support/tolerance_vector.hpp. Valid for float, double, long double and AutoDiffScalar.
template <class S>
class vector_dipole {
  DIPOLE_REQUIRE_SCALAR(S);

 public:
  /// From the moment Me [Wb m] and its direction in ECEF (assumed unit; not renormalised).
  vector_dipole(const S& moment_Wbm, const Vector3<S>& m_hat_E) noexcept
      : Me_(moment_Wbm), m_hat_E_(m_hat_E) {}

  /// From the moment Me [Wb m] and the boreal geomagnetic pole at colatitude pole_colat_rad and
  /// east longitude pole_lon_rad [rad]: m_hat_E = -(sin c cos l, sin c sin l, cos c).
  static vector_dipole from_pole(const S& moment_Wbm, const S& pole_colat_rad,
                                 const S& pole_lon_rad) noexcept {
    using std::cos;
    using std::sin;
    const S sc = sin(pole_colat_rad);
    return vector_dipole(moment_Wbm, Vector3<S>(-sc * cos(pole_lon_rad), -sc * sin(pole_lon_rad),
                                                -cos(pole_colat_rad)));
  }

  /// From IGRF-style degree-1 Gauss coefficients g10, g11, h11 [nT] with reference radius a [m]
  /// (docs/igrf-notes.md, "The dipole terms"): B0 = sqrt(g10^2 + g11^2 + h11^2),
  /// m_hat_E = (g11, h11, g10) / B0, Me = B0 a^3 with B0 in tesla. The field then equals the
  /// degree-1 truncation of the spherical-harmonic model exactly. All three zero give Me = 0
  /// and m_hat_E = 0 (the zero field).
  static vector_dipole from_gauss_nT(const S& g10_nT, const S& g11_nT, const S& h11_nT,
                                     const S& ref_radius_m) noexcept {
    using std::sqrt;
    const S B0_nT = sqrt(g10_nT * g10_nT + g11_nT * g11_nT + h11_nT * h11_nT);
    if (!(B0_nT > S(0))) return vector_dipole(S(0), Vector3<S>::Zero());
    const S B0_T = B0_nT * scalar_cast<S>(constants::tesla_per_nanotesla);  // the nT -> T step
    return vector_dipole(B0_T * (ref_radius_m * ref_radius_m * ref_radius_m),
                         Vector3<S>(g11_nT / B0_nT, h11_nT / B0_nT, g10_nT / B0_nT));
  }

  /// The dipole of orbit_params: Me = moment_Wbm, pole at colatitude tilt_rad and east
  /// longitude pole_lon_rad. With field_N at theta = earth_rotation_angle_rad(p, t) and the
  /// frame dcm_ON of circular_state_N(p, t), it reproduces orbit_field_model(p).field_O(t).
  static vector_dipole from_params(const orbit_params<S>& p) noexcept {
    return from_pole(p.moment_Wbm, p.tilt_rad, p.pole_lon_rad);
  }

  /// Me [Wb m = T m^3].
  const S& moment_Wbm() const noexcept { return Me_; }
  /// Unit direction of the moment, ECEF components.
  const Vector3<S>& m_hat_E() const noexcept { return m_hat_E_; }
  /// Colatitude of the boreal geomagnetic pole [rad], in [0, pi]: acos(-m_hat_E.z).
  S pole_colat_rad() const noexcept {
    using std::atan2;
    using std::sqrt;
    // atan2 of the horizontal and vertical parts: accurate near the poles, where acos is not.
    return atan2(sqrt(m_hat_E_[0] * m_hat_E_[0] + m_hat_E_[1] * m_hat_E_[1]), -m_hat_E_[2]);
  }
  /// East longitude of the boreal geomagnetic pole [rad], in [-pi, pi].
  S pole_lon_rad() const noexcept {
    using std::atan2;
    return atan2(-m_hat_E_[1], -m_hat_E_[0]);
  }

  /// B [T] in ECEF components at the ECEF position r_E [m].
  Vector3<S> field_E(const Vector3<S>& r_E) const noexcept { return field_at(r_E, m_hat_E_); }

  /// B [T] in ECI components at the ECI position r_N [m], the Earth having turned by theta
  /// [rad] (theta = theta0 + we t): B_N = dcm_NE(theta) * field_E(dcm_EN(theta) * r_N).
  /// Computed by turning the moment into N instead, which is the same rotation.
  Vector3<S> field_N(const Vector3<S>& r_N, const S& theta_rad) const noexcept {
    return field_at(r_N, moment_N(theta_rad));
  }

  /// dB/dr [T/m] in ECEF components: G(i, j) = dB_i / dr_j at r_E [m], so that
  /// dB_E = G * dr_E. Symmetric (exactly, as computed) and trace-free (to rounding).
  Matrix3<S> gradient_E(const Vector3<S>& r_E) const noexcept { return gradient_at(r_E, m_hat_E_); }

  /// dB/dr [T/m] in ECI components at r_N [m] and Earth rotation angle theta [rad]:
  /// dcm_NE(theta) * gradient_E(dcm_EN(theta) r_N) * dcm_EN(theta). It is the gradient at fixed
  /// time; the field's time derivative along a trajectory r_N(t) is
  ///   dB_N/dt = G_N (v_N - we z x r_N) + we z x B_N   (z = spin axis; see tests/test_rates.cpp).
  Matrix3<S> gradient_N(const Vector3<S>& r_N, const S& theta_rad) const noexcept {
    return gradient_at(r_N, moment_N(theta_rad));
  }

 private:
  Vector3<S> moment_N(const S& theta_rad) const noexcept {
    using std::cos;
    using std::sin;
    const S c = cos(theta_rad), s = sin(theta_rad);
    // dcm_NE(theta) * m_hat_E, written out.
    return Vector3<S>(c * m_hat_E_[0] - s * m_hat_E_[1], s * m_hat_E_[0] + c * m_hat_E_[1],
                      m_hat_E_[2]);
  }

  // Both frames share the formula; m_hat is in the components of r.
  Vector3<S> field_at(const Vector3<S>& r, const Vector3<S>& m_hat) const noexcept {
    Vector3<S> r_hat;
    S r_m;
    if (!position_ok(r, r_hat, r_m)) return Vector3<S>::Constant(detail::quiet_nan<S>());
    const S k = Me_ / r_m / r_m / r_m;  // Me / r^3, no r^3 formed (it overflows first)
    return k * (S(3) * m_hat.dot(r_hat) * r_hat - m_hat);
  }

  Matrix3<S> gradient_at(const Vector3<S>& r, const Vector3<S>& m_hat) const noexcept {
    Vector3<S> r_hat;
    S r_m;
    if (!position_ok(r, r_hat, r_m)) return Matrix3<S>::Constant(detail::quiet_nan<S>());
    const S k = S(3) * (Me_ / r_m / r_m / r_m / r_m);  // 3 Me / r^4
    const S mr = m_hat.dot(r_hat);
    Matrix3<S> G;
    // Upper triangle and diagonal from the formula, mirrored: symmetric by construction.
    for (int i = 0; i < 3; ++i) {
      for (int j = i; j < 3; ++j) {
        const S delta = i == j ? S(1) : S(0);
        G(i, j) = k * (r_hat[i] * m_hat[j] + m_hat[i] * r_hat[j] +
                       mr * (delta - S(5) * r_hat[i] * r_hat[j]));
        G(j, i) = G(i, j);
      }
    }
    return G;
  }

  static bool position_ok(const Vector3<S>& r, Vector3<S>& r_hat, S& r_m) noexcept {
    if (!detail::all_finite_real(r)) return false;
    r_m = detail::norm_and_unit(r, r_hat);
    return r_m > S(0);
  }

  S Me_;
  Vector3<S> m_hat_E_;
};

}  // namespace dipole
