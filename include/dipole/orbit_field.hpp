#pragma once
// The analytic tilted-dipole field in the orbit frame (the report's eqs. 1-3, corrected).

#include <cmath>

#include "dipole/constants.hpp"
#include "dipole/params.hpp"
#include "dipole/result.hpp"
#include "dipole/scalar.hpp"

namespace dipole {

/// The geomagnetic field of a tilted, Earth-fixed dipole seen from a satellite on a circular
/// orbit, in orbit-frame components, as a closed-form function of time.
///
/// Orbit frame O (docs/errata.md, "Conventions"): x along the velocity, z toward nadir (-r_hat),
/// y = z x x, the negative orbit normal. Built once from orbit_params (the time-invariant
/// trigonometry is cached); field_O(t) is then cheap, noexcept and allocation-free.
///
/// With u = u0 + w0 t (argument of latitude), e = we t + delta (dipole phase) and
/// A = cos(eps) sin(i) - sin(eps) cos(i) cos(e), in tesla:
///
///     H1 =  K [ cos(u) A - sin(u) sin(eps) sin(e) ]             report eq. (1)
///     H2 = -K [ cos(eps) cos(i) + sin(eps) sin(i) cos(e) ]       eq. (2), corrected (errata E1)
///     H3 = 2K [ sin(u) A + cos(u) sin(eps) sin(e) ]              eq. (3), corrected (errata E2)
///
/// K = Me / r0^3, w0 = sqrt(mu / r0^3). The phase delta = phi_p + theta0 + pi/2 - Omega is the
/// angle by which the moment's azimuth, measured in the orbit's node frame, exceeds the report's
/// beta0 = 90 deg: the moment is m_hat = (sin eps cos b, sin eps sin b, -cos eps) in a frame whose
/// X axis points at the ascending node, with b = pi/2 + e. The report's phase (phi_p = -90 deg,
/// Omega = theta0 = u0 = 0) gives delta = 0 exactly: t = 0 at the ascending node, on the magnetic
/// equator.
///
/// Accuracy (docs/errata.md, "Accuracy"): in double, |dH| <= (1e-14 + 2e-15 (w0 + we)|t|) K against a
/// 50-digit evaluation; the error grows with the phase because sin and cos of a large argument
/// inherit the argument's rounding.
///
/// Build it with make_orbit_field_model(p), which validates p; the constructor assumes valid
/// parameters. Eqs. (1)-(3) and their rate are written once, in orbit_field_eqs below, which the
/// batch path (batch.hpp) calls too.
/// The time-invariant products of eqs. (1)-(3) [T]: K cos(eps) sin(i), K sin(eps) cos(i),
/// K sin(eps), K cos(eps) cos(i), K sin(eps) sin(i).
template <class S>
struct orbit_field_invariants {
  S K_cos_eps_sin_i, K_sin_eps_cos_i, K_sin_eps, K_cos_eps_cos_i, K_sin_eps_sin_i;
};

/// Eqs. (1)-(3), corrected, and (if with_rate) their time derivative, from cos and sin of the
/// argument of latitude u and of the dipole phase e at one time: the one definition that
/// orbit_field_model and orbit_field_batch both use. With KA = K A and Kss = K sin(eps) sin(e),
///   H1 = cos(u) KA - sin(u) Kss,  H2 = -(K cos(eps) cos(i) + K sin(eps) sin(i) cos(e)),
///   H3 = 2 (sin(u) KA + cos(u) Kss),
/// and, with d(KA)/dt = we K sin(eps) cos(i) sin(e), d(Kss)/dt = we K sin(eps) cos(e),
///   dH1 = (cos(u) dKA - sin(u) w0 KA) - (cos(u) w0 Kss + sin(u) dKss),
///   dH2 = we K sin(eps) sin(i) sin(e),
///   dH3 = 2 ((cos(u) w0 KA + sin(u) dKA) + (cos(u) dKss - sin(u) w0 Kss)).
/// Inline, branch-free and call-free, so that the batch loop still vectorises.
template <bool with_rate, class S>
inline void orbit_field_eqs(const orbit_field_invariants<S>& c, const S& w0, const S& we,
                            const S& cos_u, const S& sin_u, const S& cos_e, const S& sin_e, S& H1,
                            S& H2, S& H3, S& dH1, S& dH2, S& dH3) noexcept {
  const S KA = c.K_cos_eps_sin_i - c.K_sin_eps_cos_i * cos_e;  // K A
  const S Kss = c.K_sin_eps * sin_e;                           // K sin(eps) sin(e)
  H1 = cos_u * KA - sin_u * Kss;
  H2 = -(c.K_cos_eps_cos_i + c.K_sin_eps_sin_i * cos_e);
  H3 = S(2) * (sin_u * KA + cos_u * Kss);
  if constexpr (with_rate) {
    const S dKA = we * (c.K_sin_eps_cos_i * sin_e);  // d(K A)/dt
    const S dKss = we * (c.K_sin_eps * cos_e);       // d(K sin(eps) sin(e))/dt
    const S w0KA = w0 * KA, w0Kss = w0 * Kss;
    dH1 = (cos_u * dKA - sin_u * w0KA) - (cos_u * w0Kss + sin_u * dKss);
    dH2 = we * (c.K_sin_eps_sin_i * sin_e);
    dH3 = S(2) * ((cos_u * w0KA + sin_u * dKA) + (cos_u * dKss - sin_u * w0Kss));
  }
}

template <class S>
class orbit_field_model {
  DIPOLE_REQUIRE_SCALAR(S);

 public:
  /// Precomputes the invariant terms. The parameters are assumed valid: make_orbit_field_model
  /// checks them first.
  explicit orbit_field_model(const orbit_params<S>& p) noexcept
      : K_(p.field_scale_T()),
        w0_(p.mean_motion_rad_s()),
        we_(p.earth_rate_rad_s),
        u0_(p.arg_lat0_rad),
        delta_((p.pole_lon_rad + scalar_cast<S>(constants::pi / 2)) + (p.gmst0_rad - p.raan_rad)) {
    using std::cos;
    using std::sin;
    const S cos_eps = cos(p.tilt_rad), sin_eps = sin(p.tilt_rad);
    const S cos_i = cos(p.inclination_rad), sin_i = sin(p.inclination_rad);
    c_.K_cos_eps_sin_i = K_ * cos_eps * sin_i;
    c_.K_sin_eps_cos_i = K_ * sin_eps * cos_i;
    c_.K_sin_eps = K_ * sin_eps;
    c_.K_cos_eps_cos_i = K_ * cos_eps * cos_i;
    c_.K_sin_eps_sin_i = K_ * sin_eps * sin_i;
  }

  /// The field H(t) = (H1, H2, H3) in orbit-frame components [T], at t seconds after epoch.
  Vector3<S> field_O(const S& t_s) const noexcept {
    const phase p = phase_at(t_s);
    Vector3<S> H;
    S unused;
    orbit_field_eqs<false>(c_, w0_, we_, p.cos_u, p.sin_u, p.cos_e, p.sin_e, H[0], H[1], H[2],
                           unused, unused, unused);
    return H;
  }

  /// dH/dt [T/s]: the analytic time derivative of the orbit-frame components field_O(t), along
  /// the circular orbit. This is the rate of the components in the rotating orbit frame, the
  /// rate an orbit-fixed magnetometer would see: it contains the satellite's motion through the
  /// field, the Earth's rotation of the dipole (we), and the frame's own rotation (w0). In terms
  /// of the inertial field B_N(t) at the satellite and omega_ON_O = (0, -w0, 0):
  ///     dH/dt = dcm_ON dB_N/dt - omega_ON_O x H               (rate_O_from_N, frames.hpp)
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
    orbit_field_eqs<true>(c_, w0_, we_, p.cos_u, p.sin_u, p.cos_e, p.sin_e, H_O[0], H_O[1], H_O[2],
                          dH_O[0], dH_O[1], dH_O[2]);
  }

  /// The time-invariant products of eqs. (1)-(3) [T], for fast paths that must use exactly
  /// these values (batch.hpp).
  const orbit_field_invariants<S>& invariants_T() const noexcept { return c_; }

  /// K = Me / r0^3 [T]. |H| lies in [K, 2K] (docs/errata.md, C4).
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
  // cos and sin of u = u0 + w0 t and of e = we t + delta at one time.
  struct phase {
    S cos_u, sin_u, cos_e, sin_e;
  };
  phase phase_at(const S& t_s) const noexcept {
    using std::cos;
    using std::sin;
    const S u = u0_ + w0_ * t_s;
    const S e = we_ * t_s + delta_;
    return {cos(u), sin(u), cos(e), sin(e)};
  }

  S K_, w0_, we_, u0_, delta_;
  orbit_field_invariants<S> c_;
};

/// A closed-form model and the validation of the parameters it was built from. On failure
/// (ok() false) the model is built anyway but its values mean nothing.
template <class S>
using orbit_field_model_result = result<orbit_field_model<S>, param_error>;

/// The one validating factory of the closed form: validate(p), then the model. No exceptions.
template <class S>
orbit_field_model_result<S> make_orbit_field_model(const orbit_params<S>& p) noexcept {
  return {orbit_field_model<S>(p), validate(p)};
}

/// One-off evaluation: H(t) in orbit-frame components [T]. Builds the model each call; for many
/// samples build an orbit_field_model once. The parameters are assumed valid.
template <class S>
Vector3<S> field_O(const orbit_params<S>& p, const S& t_s) noexcept {
  return orbit_field_model<S>(p).field_O(t_s);
}

}  // namespace dipole
