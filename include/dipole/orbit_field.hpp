#pragma once
// The analytic tilted-dipole field in the orbit frame (the report's eqs. 1-3, corrected).

#include <cmath>

#include "dipole/constants.hpp"
#include "dipole/params.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The geomagnetic field of a tilted, Earth-fixed dipole seen from a satellite on a circular
/// orbit, in orbit-frame components, as a closed-form function of time.
///
/// Orbit frame O (ERRATA.md, "Conventions"): x along the velocity, z toward nadir (-r_hat),
/// y = z x x, the negative orbit normal. Built once from orbit_params (the time-invariant
/// trigonometry is cached); field_O(t) is then cheap, noexcept and allocation-free.
///
/// With u = u0 + w0 t (argument of latitude), e = we t + delta (dipole phase) and
/// A = cos(eps) sin(i) - sin(eps) cos(i) cos(e), in tesla:
///
///     H1 =  K [ cos(u) A - sin(u) sin(eps) sin(e) ]             report eq. (1)
///     H2 = -K [ cos(eps) cos(i) + sin(eps) sin(i) cos(e) ]       eq. (2), corrected (ERRATA E1)
///     H3 = 2K [ sin(u) A + cos(u) sin(eps) sin(e) ]              eq. (3), corrected (ERRATA E2)
///
/// K = Me / r0^3, w0 = sqrt(mu / r0^3). The phase delta = phi_p + theta0 + pi/2 - Omega is the
/// angle by which the moment's azimuth, measured in the orbit's node frame, exceeds the report's
/// beta0 = 90 deg: the moment is m_hat = (sin eps cos b, sin eps sin b, -cos eps) in a frame whose
/// X axis points at the ascending node, with b = pi/2 + e. The report's phase (phi_p = -90 deg,
/// Omega = theta0 = u0 = 0) gives delta = 0 exactly: t = 0 at the ascending node, on the magnetic
/// equator.
///
/// Accuracy (ERRATA.md, "Accuracy"): in double, |dH| <= (1e-14 + 2e-15 (w0 + we)|t|) K against a
/// 50-digit evaluation; the error grows with the phase because sin and cos of a large argument
/// inherit the argument's rounding.
template <class S>
class orbit_field_model {
  DIPOLE_REQUIRE_SCALAR(S);

 public:
  /// Precomputes the invariant terms. The parameters are assumed valid (see validate()).
  explicit orbit_field_model(const orbit_params<S>& p) noexcept
      : K_(p.field_scale_T()),
        w0_(p.mean_motion_rad_s()),
        we_(p.earth_rate_rad_s),
        u0_(p.arg_lat0_rad),
        delta_((p.pole_lon_rad + scalar_cast<S>(constants::pi / 2)) + (p.gmst0_rad - p.raan_rad)) {
    using std::cos;
    using std::sin;
    const S ce = cos(p.tilt_rad), se = sin(p.tilt_rad);
    const S ci = cos(p.inclination_rad), si = sin(p.inclination_rad);
    K_ce_si_ = K_ * ce * si;
    K_se_ci_ = K_ * se * ci;
    K_se_ = K_ * se;
    K_ce_ci_ = K_ * ce * ci;
    K_se_si_ = K_ * se * si;
  }

  /// The field H(t) = (H1, H2, H3) in orbit-frame components [T], at t seconds after epoch.
  Vector3<S> field_O(const S& t_s) const noexcept { return field_from(phase_at(t_s)); }

  /// dH/dt [T/s]: the analytic time derivative of the orbit-frame components field_O(t), along
  /// the circular orbit. This is the rate of the components in the rotating orbit frame, the
  /// rate an orbit-fixed magnetometer would see: it contains the satellite's motion through the
  /// field, the Earth's rotation of the dipole (we), and the frame's own rotation (w0). In terms
  /// of the inertial field B_N(t) at the satellite and omega_ON_O = (0, -w0, 0):
  ///     dH/dt = dcm_ON dB_N/dt - omega_ON_O x H               (tests/test_rates.cpp)
  /// It is not dcm_ON dB_N/dt. Differentiating eqs. (1)-(3) with du/dt = w0, de/dt = we,
  /// dA/dt = we sin(eps) cos(i) sin(e), s = sin(eps):
  ///   dH1 =  K [-w0 sin(u) A + cos(u) dA - w0 cos(u) s sin(e) - we sin(u) s cos(e)]
  ///   dH2 =  K we s sin(i) sin(e)
  ///   dH3 = 2K [ w0 cos(u) A + sin(u) dA - w0 sin(u) s sin(e) + we cos(u) s cos(e)]
  /// Each component is bounded: |dH1| <= K (w0 + |we|), |dH2| <= K |we|, |dH3| <= 2K (w0 + |we|)
  /// (by C3, |cos(u) A - sin(u) sin(eps) sin(e)| <= 1). Accuracy: field_O's bound, in units of
  /// K (w0 + |we|) instead of K.
  Vector3<S> rate_O(const S& t_s) const noexcept {
    Vector3<S> H, dH;
    field_and_rate_O(t_s, H, dH);
    return dH;
  }

  /// H_O = field_O(t) [T] and dH_O = rate_O(t) [T/s] in one call, sharing the trigonometry.
  /// H_O is computed by the same operations as field_O, so it equals field_O(t) bit for bit.
  void field_and_rate_O(const S& t_s, Vector3<S>& H_O, Vector3<S>& dH_O) const noexcept {
    const phase p = phase_at(t_s);
    H_O = field_from(p);
    const S &cu = p.cu, &su = p.su, &ce = p.ce, &se = p.se, &KA = p.KA, &Kss = p.Kss;
    const S dKA = we_ * (K_se_ci_ * se);  // d(K A)/dt
    const S dKss = we_ * (K_se_ * ce);    // d(K sin(eps) sin(e))/dt
    const S w0KA = w0_ * KA, w0Kss = w0_ * Kss;
    dH_O = Vector3<S>((cu * dKA - su * w0KA) - (cu * w0Kss + su * dKss), we_ * (K_se_si_ * se),
                      S(2) * ((cu * w0KA + su * dKA) + (cu * dKss - su * w0Kss)));
  }

  /// The time-invariant products of eqs. (1)-(3) [T], for fast paths that must use exactly
  /// these values (batch.hpp): K cos(eps) sin(i), K sin(eps) cos(i), K sin(eps),
  /// K cos(eps) cos(i), K sin(eps) sin(i).
  struct invariants {
    S K_ce_si, K_se_ci, K_se, K_ce_ci, K_se_si;
  };
  invariants invariants_T() const noexcept {
    return {K_ce_si_, K_se_ci_, K_se_, K_ce_ci_, K_se_si_};
  }

  /// K = Me / r0^3 [T]. |H| lies in [K, 2K] (ERRATA C4).
  const S& field_scale_T() const noexcept { return K_; }
  /// w0 = sqrt(mu / r0^3) [rad/s].
  const S& mean_motion_rad_s() const noexcept { return w0_; }
  /// we [rad/s].
  const S& earth_rate_rad_s() const noexcept { return we_; }
  /// u0 [rad]: argument of latitude at t = 0.
  const S& arg_lat0_rad() const noexcept { return u0_; }
  /// delta [rad]: the dipole phase offset defined above (0 for the report's phase).
  const S& dipole_phase_rad() const noexcept { return delta_; }

 private:
  // The trigonometry at one time, shared by the field and its rate.
  struct phase {
    S cu, su, ce, se;  // cos and sin of u and of e
    S KA, Kss;         // K A and K sin(eps) sin(e)
  };
  phase phase_at(const S& t_s) const noexcept {
    using std::cos;
    using std::sin;
    const S u = u0_ + w0_ * t_s;
    const S e = we_ * t_s + delta_;
    phase p{cos(u), sin(u), cos(e), sin(e), S(0), S(0)};
    p.KA = K_ce_si_ - K_se_ci_ * p.ce;
    p.Kss = K_se_ * p.se;
    return p;
  }
  // Eqs. (1)-(3), corrected.
  Vector3<S> field_from(const phase& p) const noexcept {
    return Vector3<S>(p.cu * p.KA - p.su * p.Kss, -(K_ce_ci_ + K_se_si_ * p.ce),
                      S(2) * (p.su * p.KA + p.cu * p.Kss));
  }

  S K_, w0_, we_, u0_, delta_;
  S K_ce_si_, K_se_ci_, K_se_, K_ce_ci_, K_se_si_;
};

/// One-off evaluation: H(t) in orbit-frame components [T]. Builds the model each call; for many
/// samples build an orbit_field_model once.
template <class S>
Vector3<S> field_O(const orbit_params<S>& p, const S& t_s) noexcept {
  return orbit_field_model<S>(p).field_O(t_s);
}

}  // namespace dipole
