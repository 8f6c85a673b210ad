#pragma once
// SDP4's deep-space steps over lanes, for the fast SGP4 batch (sgp4_batch_access::fast_block in
// dipole/sgp4_batch.hpp): the lunar-solar secular rates, the 12-hour and 24-hour resonances with
// their fixed-step integrator, and the lunar-solar long-period periodics (with Lyddane's form at
// small inclination), across L lanes in lock-step. The theory and its equations are those of
// dipole/detail/sgp4_deep_space.hpp ([HR80] section 10 DPSEC and DPPER, [V06]); this file does
// the same operations, in the same order, as apply_deep_space_secular and
// add_lunar_solar_periodics, with these differences:
//  - sin, cos and atan2 are detail::lane_math's (stated ulp bounds), the reductions to one turn
//    fmod_turn below (within 1 ulp of std::fmod(x, 2 pi)); each body's sin f and the perturbed
//    inclination's sin i are rotations (lane_math::rotate) of sin M and of the epoch's sin i0;
//  - the integrator's states after each step count are kept per block (fill_steps), so that
//    the grid's times share them (the same operations: the same values);
//  - in the resonance rates, the sines and cosines of the ten (12-h) or three (24-h) resonant
//    arguments come from sin/cos of lambda and omega by the angle-addition formulas, the
//    tesseral phases' cos/sin being constants (each a few ulp from the direct evaluation);
//  - every per-lane branch is a select: the lanes may be near-Earth (all their deep-space
//    constants zero, every added term exactly 0), deep-space without resonance, or in either
//    resonance with different step counts; a block-level test skips what no lane needs.
// docs/sgp4.md derives the bound on the difference from the scalar path, and why resonant
// lanes beyond max_resonance_steps take the scalar path instead.
// Units: the theory's (Earth radii, minutes, radians).

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "dipole/detail/lane_math.hpp"
#include "dipole/detail/sgp4_deep_space.hpp"

DIPOLE_LANE_MATH_BEGIN
namespace dipole::detail::sgp4 {

/// The resonance integrator steps (720 min each) a lane may take in the fast kernel: past this
/// (|t| >= (max_resonance_steps + 1) x 720 min = 10.5 days), the bound of docs/sgp4.md on the
/// integrator's accumulated rounding is not promised, and the fast kernel hands the block's
/// lanes to the scalar path (sgp4_exact_pair).
inline constexpr int max_resonance_steps = 20;

/// The largest a sqrt((1 + e) / (1 - e)) [er] of a deep-space set the fast kernel takes (the
/// most the position moves per radian of E or M: a at apogee, more near a perigee of high e):
/// 78 er = 5e5 km, where the kernel's relative error of 1e-13 stays below 5e-8 km
/// (docs/sgp4.md). Sets beyond it (orbits reaching past 5e5 km, or of e near 1) take the
/// scalar path.
inline constexpr double max_fast_lever_er = 78.0;

namespace lane_phases {
// cos and sin of the tesseral phases of tesseral_phase (and of 3 lambda33_24h; 2 lambda22_24h
// is lambda22), each the double nearest the exact value for the double phase (mpmath, 200 bits).
inline constexpr double cos31 = 0x1.fb97a564bcfc8p-1, sin31 = 0x1.0c261c49f20c9p-3;
inline constexpr double cos33x3 = 0x1.baf68f4cb1ee3p-2, sin33x3 = 0x1.cd9ddbca01abdp-1;
inline constexpr double cos22 = 0x1.bdb452ee24fdfp-1, sin22 = -0x1.f7f3661c1789fp-2;
inline constexpr double cos32 = 0x1.28d14f229cfd6p-1, sin32 = 0x1.a12f5a9591314p-1;
inline constexpr double cos44 = -0x1.d44cf5dbe55f5p-3, sin44 = 0x1.f26f596e1c003p-1;
inline constexpr double cos52 = 0x1.fcc5cdc8fecf3p-2, sin52 = 0x1.bc552f117f578p-1;
inline constexpr double cos54 = -0x1.301435cef43eep-2, sin54 = -0x1.e8e7a75a1d630p-1;
}  // namespace lane_phases

/// True if a Kepler step of this size might stop the scalar path's iteration where the fast
/// kernel's goes on, or the reverse: |step| within 10 % of the 1e-12 rad test. The scalar path
/// keeps sin and cos of E + omega from before its last step, so the two would differ by up to
/// 1e-12 rad, 4e-8 km at the geosynchronous radius and more beyond (near-Earth radii stay
/// within the near-Earth bound, docs/sgp4.md); the two paths' steps differ by less than 5e-14
/// rad (their residuals by a few ulp of 2 pi, over 1 - e > 0.05), so outside the band both
/// stop alike. A deep-space lane so flagged takes the scalar path (deep_space_lanes::redo).
DIPOLE_ALWAYS_INLINE inline bool kepler_step_unsure(double step) noexcept {
  const double a = std::fabs(step);
  return (a > 0.9e-12) & (a < 1.1e-12);
}

/// std::fmod(x, T) for the double T nearest 2 pi (the scalar path's `turn`), |x| < 2^20 T,
/// within 1 ulp of the result: x - k T with k = trunc(x / T), T split as T1 + T2 (T1 of 33 bits,
/// T2 exact in 15), so that k T1 and k T2 are exact; the result then moved by T into fmod's
/// range (the sign of x, magnitude below T) where k came out one off.
DIPOLE_ALWAYS_INLINE inline double fmod_turn(double x) noexcept {
  constexpr double turn = 6.283185307179586;  // the double nearest 2 pi
  constexpr double turn_1 = 0x1.921fb54400000p+2, turn_2 = 0x1.0b46000000000p-32;
  constexpr double inv_turn = 1.0 / turn;
  const double q = x * inv_turn;
  // trunc(q) branch-free: q rounded to an integer, moved one towards zero if it overshot.
  double k = (q + lane_math::round_magic) - lane_math::round_magic;
  k = ((q >= 0.0) & (k > q)) ? k - 1.0 : k;
  k = ((q < 0.0) & (k < q)) ? k + 1.0 : k;
  double r = (x - k * turn_1) - k * turn_2;
  r = ((x >= 0.0) & (r < 0.0)) ? r + turn : r;
  r = ((x < 0.0) & (r > 0.0)) ? r - turn : r;
  r = r >= turn ? r - turn : r;
  r = r <= -turn ? r + turn : r;
  return r;
}

/// The deep-space constants of L lanes (structure of arrays), gathered from the scalar
/// propagators' (set_lane; clear_lane for a near-Earth lane), and the lanes' stages.
template <std::size_t N>
struct deep_space_lanes {
  // Secular lunar-solar rates [1/min, rad/min] (deep_space_secular).
  double e_rate[N], i_rate[N], M_rate[N], node_rate[N], w_rate[N];
  // Resonance: 1 in a lane of that class, else 0; amplitudes, lambda's epoch value and rate
  // offset, the sidereal angle at epoch, omega's epoch value and near-Earth rate, n0''.
  double res24[N], res12[N];
  double amp31[N], amp22[N], amp33[N];
  double D2201[N], D2211[N], D3210[N], D3222[N], D4410[N], D4422[N], D5220[N], D5232[N], D5421[N],
      D5433[N];
  double lambda0[N], lambda_rate_offset[N], theta0[N], w0[N], wdot[N], n0[N];
  // Lunar-solar periodics: each body's (0 the Sun, 1 the Moon) amplitudes
  // (body_periodic_amplitudes, one row per field) and mean anomaly at epoch.
  enum amplitude : std::size_t {
    e_f2,
    e_f3,
    i_f2,
    i_f3,
    m_f2,
    m_f3,
    m_sin_f,
    perigee_f2,
    perigee_f3,
    perigee_sin_f,
    node_f2,
    node_f3,
    amp_count
  };
  double amp[2][amp_count][N];
  double M0_body[2][N];
  double deep[N], afspc[N], j3_over_j2[N], far[N], incl0[N];
  bool any_deep = false, any24 = false, any12 = false;
  /// 1 in a lane whose state the fast kernel does not promise (a threshold of the scalar path
  /// within the two paths' difference: check_kepler_step, periodics): the caller writes the
  /// scalar path's state there instead.
  double redo[N];
  // Set by keep_unreduced(): the angles before their reduction to one turn.
  double M_unreduced[N], argp_unreduced[N], node_unreduced[N];
  // The integrator's state after k steps (k = 0 .. max_resonance_steps) forwards (d = 0, step
  // +720 min) and backwards (d = 1, -720 min), and the rates there: a lane's sequence of steps
  // depends on its set and the sign of t alone, so the grid's times share it. Filled on demand
  // (steps_filled[d] entries valid), by the operations the scalar path's loop performs.
  struct integrator_states {
    double lambda[max_resonance_steps + 1][N], n[max_resonance_steps + 1][N];
    double ndot[max_resonance_steps + 1][N], lambda_dot[max_resonance_steps + 1][N];
    double nddot[max_resonance_steps + 1][N];
  };
  integrator_states steps[2];
  int steps_filled[2] = {0, 0};

  /// A near-Earth lane: every constant zero, so that each deep-space term adds exactly 0.
  void clear_lane(std::size_t l) noexcept {
    e_rate[l] = i_rate[l] = M_rate[l] = node_rate[l] = w_rate[l] = 0.0;
    res24[l] = res12[l] = amp31[l] = amp22[l] = amp33[l] = 0.0;
    D2201[l] = D2211[l] = D3210[l] = D3222[l] = D4410[l] = D4422[l] = 0.0;
    D5220[l] = D5232[l] = D5421[l] = D5433[l] = 0.0;
    lambda0[l] = lambda_rate_offset[l] = theta0[l] = w0[l] = wdot[l] = n0[l] = 0.0;
    for (std::size_t b = 0; b < 2; ++b) {
      for (std::size_t f = 0; f < amp_count; ++f) amp[b][f][l] = 0.0;
      M0_body[b][l] = 0.0;
    }
    deep[l] = afspc[l] = j3_over_j2[l] = redo[l] = far[l] = incl0[l] = 0.0;
  }

  void set_lane(std::size_t l, const deep_space_secular& k,
                const lunar_solar_periodic_coefficients& p, double sidereal_angle_epoch,
                double arg_perigee_epoch, double arg_perigee_rate, double mean_motion_epoch,
                bool afspc_mode, double j3_j2, double ecc_epoch, double incl_epoch,
                double ke) noexcept {
    e_rate[l] = k.e_rate, i_rate[l] = k.i_rate, M_rate[l] = k.mean_anomaly_rate;
    node_rate[l] = k.node_rate, w_rate[l] = k.arg_perigee_rate;
    const bool is24 = k.kind == resonance::synchronous_24h,
               is12 = k.kind == resonance::half_day_12h;
    res24[l] = is24 ? 1.0 : 0.0, res12[l] = is12 ? 1.0 : 0.0;
    any24 = any24 || is24, any12 = any12 || is12;
    amp31[l] = k.amp31, amp22[l] = k.amp22, amp33[l] = k.amp33;
    D2201[l] = k.D2201, D2211[l] = k.D2211, D3210[l] = k.D3210, D3222[l] = k.D3222;
    D4410[l] = k.D4410, D4422[l] = k.D4422, D5220[l] = k.D5220, D5232[l] = k.D5232;
    D5421[l] = k.D5421, D5433[l] = k.D5433;
    lambda0[l] = k.resonant_angle_epoch, lambda_rate_offset[l] = k.resonant_angle_rate_offset;
    theta0[l] = sidereal_angle_epoch, w0[l] = arg_perigee_epoch, wdot[l] = arg_perigee_rate;
    n0[l] = mean_motion_epoch;
    for (std::size_t b = 0; b < 2; ++b) {
      const body_periodic_amplitudes& a = b == 0 ? p.sun : p.moon;
      const double values[amp_count] = {a.e_f2,       a.e_f3,          a.i_f2,    a.i_f3,
                                        a.m_f2,       a.m_f3,          a.m_sin_f, a.perigee_f2,
                                        a.perigee_f3, a.perigee_sin_f, a.node_f2, a.node_f3};
      for (std::size_t f = 0; f < amp_count; ++f) amp[b][f][l] = values[f];
    }
    M0_body[0][l] = p.sun_mean_anomaly_epoch, M0_body[1][l] = p.moon_mean_anomaly_epoch;
    deep[l] = 1.0, afspc[l] = afspc_mode ? 1.0 : 0.0, j3_over_j2[l] = j3_j2, redo[l] = 0.0;
    incl0[l] = incl_epoch;
    // lever^6 = a^6 ((1 + e) / (1 - e))^3 with a^3 = (ke / n0'')^2: no root needed.
    const double a_cubed = (ke / mean_motion_epoch) * (ke / mean_motion_epoch);
    const double ratio = (1.0 + ecc_epoch) / (1.0 - ecc_epoch);
    const double lever_6 = a_cubed * a_cubed * ratio * ratio * ratio;
    constexpr double max_lever_3 = max_fast_lever_er * max_fast_lever_er * max_fast_lever_er;
    far[l] = lever_6 <= max_lever_3 * max_lever_3 ? 0.0 : 1.0;
    any_deep = true;
  }

  /// [HR80] DPSEC at t [min] (apply_deep_space_secular): the secular rates added to the elements
  /// and, in resonance, the mean motion and the mean anomaly from the integrated resonant angle.
  /// axis_er: in, (ke / n0'')^(2/3); out, (ke / n)^(2/3) at the integrated n. bad: set to 1 in a
  /// lane whose n is not positive, moved by more than 1 % (the cube root's Newton start), or
  /// beyond max_resonance_steps, and in a lane beyond max_fast_lever_er.
  DIPOLE_ALWAYS_INLINE void secular(const double* t, const double* ke, double* e, double* incl,
                                    double* node, double* argp, double* M, double* axis_er,
                                    double* bad) noexcept {
    for (std::size_t l = 0; l < N; ++l) {
      e[l] += e_rate[l] * t[l];
      incl[l] += i_rate[l] * t[l];
      argp[l] += w_rate[l] * t[l];
      node[l] += node_rate[l] * t[l];
      M[l] += M_rate[l] * t[l];
      bad[l] = far[l] != 0.0 ? 1.0 : bad[l];
    }
    if (!(any24 | any12)) return;
    // The integrator steps a lane until its |t - reached| < 720: each lane's step count first
    // (the scalar path's loop test alone), then its state after that many steps and the rates
    // there from the table of integrator states (fill_steps), which the grid's times share:
    // the values the scalar path's loop finishes with, to the bit of the kernel's arithmetic.
    constexpr double step_min = 720.0;
    double reached[N], step[N], count[N];
    int need[2] = {0, 0};  // the most steps a lane takes forwards, backwards
    for (std::size_t l = 0; l < N; ++l) {
      reached[l] = 0.0, count[l] = 0.0;
      step[l] = t[l] > 0.0 ? step_min : -step_min;
    }
    for (int pass = 0;; ++pass) {
      std::int64_t any = 0;  // an integer OR: a reduction the vectoriser takes
      for (std::size_t l = 0; l < N; ++l) {
        const bool on = (res24[l] + res12[l] != 0.0) & (std::fabs(t[l] - reached[l]) >= step_min);
        reached[l] = on ? reached[l] + step[l] : reached[l];
        count[l] = on ? count[l] + 1.0 : count[l];
        any |= on ? std::int64_t(1) : 0;
      }
      if (any == 0) break;
      if (pass == max_resonance_steps) {  // a lane needs more steps than the bound covers
        for (std::size_t l = 0; l < N; ++l) bad[l] = 1.0;
        return;
      }
    }
    std::size_t k_of[N], d_of[N];
    for (std::size_t l = 0; l < N; ++l) {
      k_of[l] = static_cast<std::size_t>(count[l]);
      d_of[l] = t[l] > 0.0 ? 0 : 1;
      const int k = static_cast<int>(k_of[l]);
      need[d_of[l]] = k > need[d_of[l]] ? k : need[d_of[l]];
    }
    for (std::size_t d = 0; d < 2; ++d) fill_steps(d, need[d]);
    double lambda[N], n[N], ndot[N], lambda_dot[N], nddot[N];
    for (std::size_t l = 0; l < N; ++l) {
      const integrator_states& s = steps[d_of[l]];
      const std::size_t k = k_of[l];
      lambda[l] = s.lambda[k][l], n[l] = s.n[k][l], ndot[l] = s.ndot[k][l];
      lambda_dot[l] = s.lambda_dot[k][l], nddot[l] = s.nddot[k][l];
    }
    for (std::size_t l = 0; l < N; ++l) {
      const double rest = t[l] - reached[l];
      const double n_t = n[l] + ndot[l] * rest + nddot[l] * rest * rest * 0.5;
      const double lambda_t = lambda[l] + lambda_dot[l] * rest + ndot[l] * rest * rest * 0.5;
      const double theta = fmod_turn(theta0[l] + t[l] * earth_rate_rad_min);
      const double M24 =
          lambda_t - node[l] - argp[l] + theta;  // lambda = M + Omega + omega - theta
      const double M12 = lambda_t - 2.0 * node[l] + 2.0 * theta;  // lambda = M + 2 Omega - 2 theta
      const bool r24 = res24[l] != 0.0, r12 = res12[l] != 0.0;
      M[l] = r24 ? M24 : (r12 ? M12 : M[l]);
      // (ke / n)^(2/3) by Newton on y^3 = (ke / n)^2 from y0 = (ke / n0'')^(2/3): relative
      // error (2/3) 1e-2 -> 4.5e-5 -> 2e-9 -> 4e-18 (each step squares it): the rounding after four.
      const bool in_band = (n_t > 0.0) & (std::fabs(n_t - n0[l]) <= 1.0e-2 * n0[l]);
      const double n_safe = in_band ? n_t : n0[l];
      const double c = (ke[l] / n_safe) * (ke[l] / n_safe);
      double y = axis_er[l];
      y = (y + y + c / (y * y)) * (1.0 / 3.0);
      y = (y + y + c / (y * y)) * (1.0 / 3.0);
      y = (y + y + c / (y * y)) * (1.0 / 3.0);
      y = (y + y + c / (y * y)) * (1.0 / 3.0);
      const bool resonant = r24 | r12;
      axis_er[l] = resonant ? y : axis_er[l];
      bad[l] = (resonant & !in_band) ? 1.0 : bad[l];
    }
  }

  /// The integrator's states of direction d (0: t > 0) through step count k (each lane's
  /// state after j steps and the rates there, j <= k), those not yet in steps[d]: the
  /// Euler-Maclaurin (second-order Taylor) steps of lambda and n, 720 min each, from the
  /// epoch, the rates evaluated at each state, as the scalar path's loop.
  DIPOLE_ALWAYS_INLINE void fill_steps(std::size_t d, int k) noexcept {
    constexpr double half_step_sq = 259200.0;
    const double step = d == 0 ? 720.0 : -720.0;
    integrator_states& s = steps[d];
    for (int j = steps_filled[d]; j <= k; ++j) {
      const auto J = static_cast<std::size_t>(j);
      double reached[N];
      for (std::size_t l = 0; l < N; ++l) {
        if (j == 0) {
          s.lambda[0][l] = lambda0[l], s.n[0][l] = n0[l], reached[l] = 0.0;
          continue;
        }
        s.lambda[J][l] =
            s.lambda[J - 1][l] + (s.lambda_dot[J - 1][l] * step + s.ndot[J - 1][l] * half_step_sq);
        s.n[J][l] = s.n[J - 1][l] + (s.ndot[J - 1][l] * step + s.nddot[J - 1][l] * half_step_sq);
        reached[l] = static_cast<double>(j) * step;  // the loop's sum of steps, exact
      }
      rates(s.lambda[J], s.n[J], reached, s.ndot[J], s.lambda_dot[J], s.nddot[J]);
    }
    steps_filled[d] = k + 1 > steps_filled[d] ? k + 1 : steps_filled[d];
  }

  /// The resonance's ndot, lambda-dot and nddot at each lane's (lambda, n) and time reached
  /// (resonance_rates_at), zero in a lane of no resonance.
  DIPOLE_ALWAYS_INLINE void rates(const double* lambda, const double* n, const double* reached,
                                  double* ndot, double* lambda_dot, double* nddot) const noexcept {
    namespace lm = lane_math;
    namespace ph = lane_phases;
    for (std::size_t l = 0; l < N; ++l) {
      ndot[l] = 0.0, nddot[l] = 0.0;
      lambda_dot[l] = n[l] + lambda_rate_offset[l];
    }
    if (any24) {
      for (std::size_t l = 0; l < N; ++l) {
        double s1, c1;
        lm::sincos(lambda[l], s1, c1);
        const double s2 = 2.0 * s1 * c1, c2 = c1 * c1 - s1 * s1;      // of 2 lambda
        const double s3 = s2 * c1 + c2 * s1, c3 = c2 * c1 - s2 * s1;  // of 3 lambda
        // sin and cos of lambda - lambda31, 2 (lambda - lambda22), 3 (lambda - lambda33).
        const double sA = s1 * ph::cos31 - c1 * ph::sin31, cA = c1 * ph::cos31 + s1 * ph::sin31;
        const double sB = s2 * ph::cos22 - c2 * ph::sin22, cB = c2 * ph::cos22 + s2 * ph::sin22;
        const double sC = s3 * ph::cos33x3 - c3 * ph::sin33x3,
                     cC = c3 * ph::cos33x3 + s3 * ph::sin33x3;
        const double on = res24[l];
        ndot[l] += on * (amp31[l] * sA + amp22[l] * sB + amp33[l] * sC);
        nddot[l] += on * (amp31[l] * cA + 2.0 * amp22[l] * cB + 3.0 * amp33[l] * cC);
      }
    }
    if (any12) {
      for (std::size_t l = 0; l < N; ++l) {
        double sl, cl, sw, cw;
        lm::sincos(lambda[l], sl, cl);
        lm::sincos(w0[l] + wdot[l] * reached[l], sw, cw);
        const double s2l = 2.0 * sl * cl, c2l = cl * cl - sl * sl;
        const double s2w = 2.0 * sw * cw, c2w = cw * cw - sw * sw;
        // The resonant arguments before their phases: 2w + l, l, w + l, l - w, 2w + 2l, 2l,
        // w + 2l, 2l - w.
        const double s_a = s2w * cl + c2w * sl, c_a = c2w * cl - s2w * sl;
        const double s_b = sw * cl + cw * sl, c_b = cw * cl - sw * sl;
        const double s_c = sl * cw - cl * sw, c_c = cl * cw + sl * sw;
        const double s_d = s2w * c2l + c2w * s2l, c_d = c2w * c2l - s2w * s2l;
        const double s_e = sw * c2l + cw * s2l, c_e = cw * c2l - sw * s2l;
        const double s_f = s2l * cw - c2l * sw, c_f = c2l * cw + s2l * sw;
        // sin(x - phi) = sin x cos phi - cos x sin phi; cos(x - phi) = cos x cos phi + sin x sin phi.
        const double n_sum = D2201[l] * (s_a * ph::cos22 - c_a * ph::sin22) +
                             D2211[l] * (sl * ph::cos22 - cl * ph::sin22) +
                             D3210[l] * (s_b * ph::cos32 - c_b * ph::sin32) +
                             D3222[l] * (s_c * ph::cos32 - c_c * ph::sin32) +
                             D4410[l] * (s_d * ph::cos44 - c_d * ph::sin44) +
                             D4422[l] * (s2l * ph::cos44 - c2l * ph::sin44) +
                             D5220[l] * (s_b * ph::cos52 - c_b * ph::sin52) +
                             D5232[l] * (s_c * ph::cos52 - c_c * ph::sin52) +
                             D5421[l] * (s_e * ph::cos54 - c_e * ph::sin54) +
                             D5433[l] * (s_f * ph::cos54 - c_f * ph::sin54);
        const double a_sum = D2201[l] * (c_a * ph::cos22 + s_a * ph::sin22) +
                             D2211[l] * (cl * ph::cos22 + sl * ph::sin22) +
                             D3210[l] * (c_b * ph::cos32 + s_b * ph::sin32) +
                             D3222[l] * (c_c * ph::cos32 + s_c * ph::sin32) +
                             D5220[l] * (c_b * ph::cos52 + s_b * ph::sin52) +
                             D5232[l] * (c_c * ph::cos52 + s_c * ph::sin52) +
                             2.0 * (D4410[l] * (c_d * ph::cos44 + s_d * ph::sin44) +
                                    D4422[l] * (c2l * ph::cos44 + s2l * ph::sin44) +
                                    D5421[l] * (c_e * ph::cos54 + s_e * ph::sin54) +
                                    D5433[l] * (c_f * ph::cos54 + s_f * ph::sin54));
        const double on = res12[l];
        ndot[l] += on * n_sum;
        nddot[l] += on * a_sum;
      }
    }
    for (std::size_t l = 0; l < N; ++l) nddot[l] *= lambda_dot[l];
  }

  /// Keeps M, omega and Omega before the caller reduces them to one turn with the true 2 pi:
  /// periodics() reduces the deep-space lanes' again as the scalar path does, by fmod with the
  /// double `turn` (which differs from 2 pi by 2.4e-16: k turns of a mean anomaly of years
  /// would move by k x 2.4e-16 rad, 3e-13 rad after 3.5 years of a 12-hour orbit).
  DIPOLE_ALWAYS_INLINE void keep_unreduced(const double* M, const double* argp,
                                           const double* node) noexcept {
    for (std::size_t l = 0; l < N; ++l)
      M_unreduced[l] = M[l], argp_unreduced[l] = argp[l], node_unreduced[l] = node[l];
  }

  /// Flags for redo the deep-space lanes of those with unsure[l] != 0 (kepler_step_unsure).
  DIPOLE_ALWAYS_INLINE void redo_if_deep(const double* unsure) noexcept {
    for (std::size_t l = 0; l < N; ++l)
      redo[l] = ((unsure[l] != 0.0) & (deep[l] != 0.0)) ? 1.0 : redo[l];
  }

  /// Body b's (0 the Sun, 1 the Moon) periodics of lane l at t [min] (periodics_of): its true
  /// anomaly to first order in its eccentricity, f = M + 2 e sin M, F2 = sin^2 f / 2 - 1/4,
  /// F3 = -sin f cos f / 2, and the e, i, M, perigee and node terms into out[0 .. 5).
  DIPOLE_ALWAYS_INLINE void body_terms(std::size_t b, std::size_t l, double t,
                                       double (&out)[5]) const noexcept {
    namespace lm = lane_math;
    const perturber& body = b == 0 ? sun : moon;
    const double(&a)[amp_count][N] = amp[b];
    const double Mb = M0_body[b][l] + body.mean_motion_rad_min * t;
    double sM, cM, sf, cf;
    lm::sincos(Mb, sM, cM);
    // sin f, cos f by rotating M's by 2 e sin M, |2 e sin M| <= 0.1098 (the Moon's e): the
    // small-angle series' truncation there is below 0.1098^11 / 11! = 7.1e-19 (sin) and
    // 0.1098^12 / 12! = 6.5e-21 (cos), so within a few ulp of 1 as the full sine.
    lm::rotate(sM, cM, 2.0 * body.eccentricity * sM, sf, cf);
    const double F2 = 0.5 * sf * sf - 0.25, F3 = -0.5 * sf * cf;
    out[0] = a[e_f2][l] * F2 + a[e_f3][l] * F3;
    out[1] = a[i_f2][l] * F2 + a[i_f3][l] * F3;
    out[2] = a[m_f2][l] * F2 + a[m_f3][l] * F3 + a[m_sin_f][l] * sf;
    out[3] = a[perigee_f2][l] * F2 + a[perigee_f3][l] * F3 + a[perigee_sin_f][l] * sf;
    out[4] = a[node_f2][l] * F2 + a[node_f3][l] * F3;
  }

  /// [HR80] DPPER at t [min] (add_lunar_solar_periodics), then the flip of a negative
  /// inclination and the inclination functions at the perturbed inclination, in the deep-space
  /// lanes only (the others keep their elements and their epoch functions). M, argp, node: as
  /// the caller reduced them to one turn; deep-space lanes reduce the values keep_unreduced()
  /// kept with fmod_turn instead, in the scalar path's order (Lyddane's form uses the node's
  /// value, not only its angle). bad: set to 1 in a lane whose perturbed eccentricity is
  /// outside [0, 1].
  DIPOLE_ALWAYS_INLINE void periodics(const double* t, double* e, double* incl, double* node,
                                      double* argp, double* M, double* inc_sin, double* inc_cos,
                                      double* inc_3c2m1, double* inc_1mc2, double* inc_7c2m1,
                                      double* inc_ay, double* inc_l, double* bad) noexcept {
    namespace lm = lane_math;
    constexpr double turn = 6.283185307179586, half_turn = 3.141592653589793;
    if (!any_deep) return;
    double de[N], di[N], dnode[N], dw[N], dm[N], s_i[N], c_i[N], lyd[N], delta_incl[N];
    for (std::size_t l = 0; l < N; ++l) {  // each body's terms, the Sun's then the Moon's
      double sun_terms[5], moon_terms[5];
      body_terms(0, l, t[l], sun_terms);
      body_terms(1, l, t[l], moon_terms);
      de[l] = sun_terms[0] + moon_terms[0], di[l] = sun_terms[1] + moon_terms[1];
      dm[l] = sun_terms[2] + moon_terms[2], dw[l] = sun_terms[3] + moon_terms[3];
      dnode[l] = sun_terms[4] + moon_terms[4];
    }
    for (std::size_t l = 0; l < N; ++l) {
      const bool on = deep[l] != 0.0;
      incl[l] = on ? incl[l] + di[l] : incl[l];
      e[l] = on ? e[l] + de[l] : e[l];
      // The reductions of propagate_minutes: node, omega, the mean longitude, then M from it.
      const double node_r = fmod_turn(node_unreduced[l]);
      const double argp_r = fmod_turn(argp_unreduced[l]);
      const double longitude_r = fmod_turn(M_unreduced[l] + argp_unreduced[l] + node_unreduced[l]);
      node[l] = on ? node_r : node[l];
      argp[l] = on ? argp_r : argp[l];
      M[l] = on ? fmod_turn(longitude_r - argp_r - node_r) : M[l];
      delta_incl[l] = on ? incl[l] - incl0[l] : 0.0;  // (a near-Earth lane's is not used)
      lyd[l] = (on & (incl[l] < 0.2)) ? 1.0 : 0.0;
      // Lyddane's form and the direct one differ at second order: a lane whose inclination is
      // within 1e-12 rad of the switch (the two paths' inclinations differ by < 1e-15 rad)
      // takes the scalar path.
      redo[l] = (on & (std::fabs(incl[l] - 0.2) < 1.0e-12)) ? 1.0 : redo[l];
    }
    // sin i and cos i by rotating the epoch's (inc_sin, inc_cos on entry: libm's sin i0, cos
    // i0) by i - i0 (the lunar-solar secular and periodic terms, far below 1/16 rad within the
    // kernel's 10.5 resonant days and for years otherwise), unless a lane's exceeds it.
    if (lm::any_beyond(delta_incl, lm::small_angle)) {
      for (std::size_t l = 0; l < N; ++l) lm::sincos(incl[l], s_i[l], c_i[l]);
    } else {
      for (std::size_t l = 0; l < N; ++l)
        lm::rotate(inc_sin[l], inc_cos[l], delta_incl[l], s_i[l], c_i[l]);
    }
    for (std::size_t l = 0; l < N; ++l) {
      const bool on = deep[l] != 0.0;
      // The direct form: the node and perigee periodics divided by sin i.
      const double delta_node = dnode[l] / s_i[l];
      const bool direct = on & !(incl[l] < 0.2);
      argp[l] = direct ? argp[l] + (dw[l] - c_i[l] * delta_node) : argp[l];
      node[l] = direct ? node[l] + delta_node : node[l];
      M[l] = direct ? M[l] + dm[l] : M[l];
    }
    if (lm::any_beyond(lyd, 0.0)) {
      // Lyddane's form for small inclinations: (sin i sin Omega, sin i cos Omega) and the
      // longitude M + omega + Omega cos i perturbed instead.
      for (std::size_t l = 0; l < N; ++l) {
        double s_n, c_n;
        lm::sincos(node[l], s_n, c_n);
        const double sin_i_sin_node = s_i[l] * s_n + (dnode[l] * c_n + di[l] * c_i[l] * s_n);
        const double sin_i_cos_node = s_i[l] * c_n + (-dnode[l] * s_n + di[l] * c_i[l] * c_n);
        const bool af = afspc[l] != 0.0;
        double node_before = node[l];
        node_before = (af & (node_before < 0.0)) ? node_before + turn : node_before;
        double longitude = M[l] + argp[l] + c_i[l] * node_before;
        longitude = longitude + (dm[l] + dw[l] - di[l] * node_before * s_i[l]);
        double node_new = lm::atan2(sin_i_sin_node, sin_i_cos_node);
        node_new = (af & (node_new < 0.0)) ? node_new + turn : node_new;
        // The new node on the old one's branch.
        const bool jump = std::fabs(node_before - node_new) > half_turn;
        node_new = jump ? (node_new < node_before ? node_new + turn : node_new - turn) : node_new;
        const double M_new = M[l] + dm[l];
        const double argp_new = longitude - M_new - c_i[l] * node_new;
        const bool on = lyd[l] != 0.0;
        node[l] = on ? node_new : node[l];
        M[l] = on ? M_new : M[l];
        argp[l] = on ? argp_new : argp[l];
      }
    }
    for (std::size_t l = 0; l < N; ++l) {
      const bool on = deep[l] != 0.0;
      // A retrograde crossing of i = 0: the orbit described with -i, Omega + pi, omega - pi.
      const bool flip = on & (incl[l] < 0.0);
      incl[l] = flip ? -incl[l] : incl[l];
      node[l] = flip ? node[l] + half_turn : node[l];
      argp[l] = flip ? argp[l] - half_turn : argp[l];
      bad[l] = (on & ((e[l] < 0.0) | (e[l] > 1.0))) ? 1.0 : bad[l];
      // inclination_functions_at(sin i, cos i) at the (flipped) perturbed inclination.
      const double s = flip ? -s_i[l] : s_i[l], c = c_i[l];
      const double cos2 = c * c;
      const double one_plus_cos = std::fabs(c + 1.0) > 1.5e-12 ? 1.0 + c : 1.5e-12;
      const double k = j3_over_j2[l];
      inc_sin[l] = on ? s : inc_sin[l];
      inc_cos[l] = on ? c : inc_cos[l];
      inc_3c2m1[l] = on ? 3.0 * cos2 - 1.0 : inc_3c2m1[l];
      inc_1mc2[l] = on ? 1.0 - cos2 : inc_1mc2[l];
      inc_7c2m1[l] = on ? 7.0 * cos2 - 1.0 : inc_7c2m1[l];
      inc_ay[l] = on ? -0.5 * k * s : inc_ay[l];
      inc_l[l] = on ? -0.25 * k * s * (3.0 + 5.0 * c) / one_plus_cos : inc_l[l];
    }
  }
};

}  // namespace dipole::detail::sgp4
DIPOLE_LANE_MATH_END
