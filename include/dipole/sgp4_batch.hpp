#pragma once
// SGP4/SDP4 for many (element set, time) pairs in one call: the pairs go through the theory a
// few at a time ("lanes") in lock-step, structure of arrays, so that each step of the theory
// is one loop across the lanes. Near-Earth and deep-space sets, and sets that fail, mix freely
// in one batch: a lane that fails (decay, eccentricity out of range, ...) gets its own error and
// a zero state, and the other lanes go on.
//
// Bit for bit the scalar path: every lane performs the IEEE operations of
// basic_sgp4::propagate_minutes (dipole/sgp4.hpp), in the same order, calling the same libm
// functions (sin, cos, atan2, pow, fmod, sqrt) on the same arguments; the deep-space steps
// (detail::sgp4::apply_deep_space_secular and add_lunar_solar_periodics) are the scalar
// functions themselves, called per lane. No floating-point contraction (no FMA) at any level.
// So each lane's state equals sgp4::propagate_s's to the bit, on every simd_level; the tests
// (tests/test_sgp4_batch.cpp) check it over Vallado's verification set and random sets.
//
// What the lanes buy: the arithmetic between the libm calls runs across the lanes; the libm
// calls stay one per lane (a vector sin with its own rounding would break the equality).
// docs/benchmarks/ has the measured cost and where the time goes.

#include <cstddef>

#include "dipole/detail/lane_math.hpp"
#include "dipole/detail/sgp4_deep_space_lanes.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/simd_level.hpp"

namespace dipole {

namespace detail::sgp4_fast {
/// The fast kernel's per-set constants, one column each in sgp4_batch_sets (see
/// sgp4_batch_access::fast_constants for what each holds).
enum field : std::size_t {
  e0,
  i0,
  node0,
  w0,
  M0,
  n0,
  Mdot,
  wdot,
  nodedot,
  node_t2,  // epoch elements and secular rates
  C1,
  C4b,
  C5b,
  D2,
  D3,
  D4,
  eta,
  wrate,
  Mscale,
  eta3,
  sinM0,
  L2,
  L3,
  L4,
  L5,  // drag
  a_nodrag,
  ke,
  inv_ke,
  k2,
  Re_m,
  speed,  // (ke / n0'')^(2/3), gravity, scales to SI
  inc_sin,
  inc_cos,
  inc_3c2m1,
  inc_1mc2,
  inc_7c2m1,
  inc_ay,
  inc_l,        // inclination functions
  usable,       // 1 for a near-Earth set accepted at its epoch, else 0
  deep_usable,  // 1 for a deep-space set accepted at its epoch (deep_space_lanes), else 0
  field_count
};

/// The angles whose sines the grid rotates from one time to the next (angle_carry).
enum carried : std::size_t {
  carried_M,     // M_DF = M0 + Mdot t
  carried_w,     // omega before its reduction to one turn
  carried_E,     // E + omega, Kepler's solution (its start at the next time: kepler_start)
  carried_node,  // the node before its reduction, plus its short-period term
  carried_count
};

/// Every carried angle's value x and its sine s and cosine c at the last time of a grid block
/// (the near-Earth kernel writes them at each time). When `rotate` is set, the next time takes
/// each sine by rotating these by d = x' - x (lane_math::rotate) instead of a full sine. d is
/// the difference of the two times' angles as computed, not a step times a rate, so the
/// rotated angle does not drift from the computed x'; what does accumulate is the rotations'
/// rounding, some 2.3 ulp of 1 a step (docs/sgp4.md), so the grid takes full sines again every
/// `reseed` times. Kepler's E + omega is carried differently: its next start is predicted from
/// this time's root (kepler_start), and its sine rotated to that start.
template <std::size_t N>
struct angle_carry {
  static constexpr int reseed = 32;
  double x[carried_count][N], s[carried_count][N], c[carried_count][N];
  /// Kepler's equation at the last time: U, and dE/dU = 1 / (1 - e cos E) and
  /// d2E/dU2 / 2 = -(e sin E) / (2 (1 - e cos E)^3) at its root (kepler_start).
  double U[N], slope[N], curve[N];
  /// The roundings E + omega's carried sine took since its last full sine, in units of one
  /// rotation's (the start counts 2, each Newton step 1); the grid takes full sines before
  /// a time that could take it beyond kepler_budget (its bound: docs/sgp4.md).
  int kepler_rotations = 0;
  static constexpr int kepler_budget = 128;
  /// The most one time adds: the start's 2 and Kepler's 10 steps.
  static constexpr int kepler_most_a_time = 12;
  /// Whether the grid's next time may rotate, `rotated` times after the last full sines: not
  /// at a reseed, nor where E + omega's roundings could pass their budget.
  constexpr bool may_rotate(int rotated) const noexcept {
    return rotated != 0 && rotated < reseed &&
           kepler_rotations + kepler_most_a_time <= kepler_budget;
  }
  /// In: rotate from x, s, c at this time. Out: whether the kernel did (it takes full sines
  /// if a lane's M_DF moved more than rotate_limit since the last time).
  bool rotate = false;
  /// The largest |d| of M_DF that rotates; U moves by about as much, omega and the node by far
  /// less (a lane whose d exceeds lane_math::small_angle anyway makes the block redo the time).
  static constexpr double rotate_limit = 0.875 * lane_math::small_angle;
};
}  // namespace detail::sgp4_fast
/// Where a batch writes: TEME position [m] and velocity [m/s] as structure of arrays, one
/// entry per (set, time) pair, and each pair's error (none when the state is good; else the
/// state is zero, as sgp4_result's).
struct sgp4_batch_output {
  double* x_m;
  double* y_m;
  double* z_m;
  double* vx_m_s;
  double* vy_m_s;
  double* vz_m_s;
  sgp4_error* error;
};

/// The fast kernel on a block with deep-space lanes (sgp4_batch_access::fast_block<L, true>)
/// as a function parameter of the fast drivers, so that a driver compiled with contraction
/// calls one compiled without (detail::sgp4_deep_block_avx2, ...): the deep-space bound of
/// docs/sgp4.md rests on the secular angles rounding as the scalar path's, and over years they
/// reach 1e3 rad, where a fused multiply-add's other rounding (an ulp, 2e-13 rad) moves a
/// position by up to 1e-7 km at the largest lever a sqrt((1 + e) / (1 - e)) taken.
template <int L>
using sgp4_deep_block_fn = bool (*)(const double* c, std::size_t stride, const double* t_min,
                                    double (&r)[3][std::size_t(L)], double (&v)[3][std::size_t(L)],
                                    double (&failed)[std::size_t(L)],
                                    detail::sgp4::deep_space_lanes<std::size_t(L)>* deep) noexcept;

/// The only code besides basic_sgp4 that reads its derived constants (it befriends this): the
/// lane kernel of the batch.
struct sgp4_batch_access {
  /// Lanes l = 0..L-1: sat[l] at t_min[l] minutes since its epoch, into entry first + l of out.
  /// The operations of basic_sgp4::propagate_minutes, in its order, across the lanes (see there
  /// for the theory and its references; the comments here name the steps only).
  template <int L>
  static void lanes(const sgp4* const* sat, const double* t_min, const sgp4_batch_output& out,
                    std::size_t first) noexcept {
    namespace ds = detail::sgp4;
    constexpr auto N = static_cast<std::size_t>(L);
    constexpr double turn = static_cast<double>(constants::two_pi);
    constexpr double half_turn = static_cast<double>(constants::pi);
    bool live[N];
    sgp4_error err[N];
    double t[N], n0[N], mean_anomaly_df[N], axis_factor[N], eccentricity_drop[N];
    double mean_longitude_drag[N], mean_motion[N], semi_major_axis_er[N], mean_longitude[N];
    double w[N];  // scratch: a libm call's result per lane
    ds::mean_elements m[N];
    ds::inclination_functions inc[N];

    // --- Secular gravity and the secular drag that every set has.
    for (std::size_t l = 0; l < N; ++l) {
      const sgp4& s = *sat[l];
      err[l] = s.initial_error_;
      live[l] = err[l].ok();
      t[l] = t_min[l];
      n0[l] = s.mean_motion_unkozai_rad_min_;
      mean_anomaly_df[l] = s.mean_anomaly0_ + s.rates_.mean_anomaly * t[l];
      const double arg_perigee_df = s.arg_perigee0_ + s.rates_.arg_perigee * t[l];
      const double node_df = s.node0_ + s.rates_.node * t[l];
      m[l] = {s.eccentricity0_, s.inclination0_, 0.0, arg_perigee_df, mean_anomaly_df[l]};
      const double t2 = t[l] * t[l];
      m[l].node = node_df + s.drag_.node_t2 * t2;
      axis_factor[l] = 1.0 - s.drag_.C1 * t[l];
      eccentricity_drop[l] = s.bstar_ * s.drag_.C4 * t[l];
      mean_longitude_drag[l] = s.drag_.mean_longitude_t2 * t2;
    }
    // --- The drag terms of perigees of 220 km and more.
    for (std::size_t l = 0; l < N; ++l)
      if (!sat[l]->drag_.truncated) w[l] = std::cos(mean_anomaly_df[l]);
    for (std::size_t l = 0; l < N; ++l) {
      const sgp4& s = *sat[l];
      if (s.drag_.truncated) continue;
      const double delta_arg_perigee = s.drag_.arg_perigee_rate * t[l];
      const double eta_cos_m = 1.0 + s.drag_.eta * w[l];
      const double delta_mean_anomaly =
          s.drag_.mean_anomaly_scale *
          (eta_cos_m * eta_cos_m * eta_cos_m - s.drag_.epoch_eta_cos_m_cubed);
      const double delta = delta_arg_perigee + delta_mean_anomaly;
      m[l].mean_anomaly = mean_anomaly_df[l] + delta;
      m[l].arg_perigee = m[l].arg_perigee - delta;
      const double t2 = t[l] * t[l];
      const double t3 = t2 * t[l];
      const double t4 = t3 * t[l];
      axis_factor[l] = axis_factor[l] - s.drag_.D2 * t2 - s.drag_.D3 * t3 - s.drag_.D4 * t4;
    }
    for (std::size_t l = 0; l < N; ++l)
      if (!sat[l]->drag_.truncated) w[l] = std::sin(m[l].mean_anomaly);
    for (std::size_t l = 0; l < N; ++l) {
      const sgp4& s = *sat[l];
      if (s.drag_.truncated) continue;
      const double t3 = t[l] * t[l] * t[l];
      const double t4 = t3 * t[l];
      eccentricity_drop[l] = eccentricity_drop[l] + s.bstar_ * s.drag_.C5 * (w[l] - s.drag_.sin_m0);
      mean_longitude_drag[l] = mean_longitude_drag[l] + s.drag_.mean_longitude_t3 * t3 +
                               t4 * (s.drag_.mean_longitude_t4 + t[l] * s.drag_.mean_longitude_t5);
    }
    // --- Deep space: the lunar-solar secular rates and the resonance integration, per lane.
    for (std::size_t l = 0; l < N; ++l) {
      const sgp4& s = *sat[l];
      mean_motion[l] = n0[l];
      if (s.deep_space_ && live[l])
        ds::apply_deep_space_secular(s.deep_, s.sidereal_angle_at_epoch_, s.arg_perigee0_,
                                     s.rates_.arg_perigee, n0[l], t[l], m[l], mean_motion[l]);
      if (live[l] && mean_motion[l] <= 0.0) {
        err[l] = {sgp4_error_code::mean_motion, mean_motion[l] / 60.0, ""};
        live[l] = false;
      }
    }
    // Error 1 before a and n, as the scalar path (neither enters it).
    for (std::size_t l = 0; l < N; ++l) {
      m[l].eccentricity -= eccentricity_drop[l];
      if (live[l] && (m[l].eccentricity >= 1.0 || m[l].eccentricity < -0.001)) {
        err[l] = {sgp4_error_code::mean_elements, m[l].eccentricity, ""};
        live[l] = false;
      }
      if (m[l].eccentricity < 1.0e-6) m[l].eccentricity = 1.0e-6;
      m[l].mean_anomaly += n0[l] * mean_longitude_drag[l];
      mean_longitude[l] = m[l].mean_anomaly + m[l].arg_perigee + m[l].node;
    }
    for (std::size_t l = 0; l < N; ++l)
      semi_major_axis_er[l] =
          live[l] ? std::pow(sat[l]->gravity_.ke_er15_per_min / mean_motion[l], 2.0 / 3.0) *
                        axis_factor[l] * axis_factor[l]
                  : 1.0;
    for (std::size_t l = 0; l < N; ++l)
      if (live[l])
        mean_motion[l] = sat[l]->gravity_.ke_er15_per_min / std::pow(semi_major_axis_er[l], 1.5);
    // --- The angles reduced to one turn, through the mean longitude.
    for (std::size_t l = 0; l < N; ++l) {
      if (!live[l]) continue;
      m[l].node = std::fmod(m[l].node, turn);
      m[l].arg_perigee = std::fmod(m[l].arg_perigee, turn);
      mean_longitude[l] = std::fmod(mean_longitude[l], turn);
      m[l].mean_anomaly = std::fmod(mean_longitude[l] - m[l].arg_perigee - m[l].node, turn);
    }
    // --- Deep space: the lunar-solar periodics, per lane, and the inclination functions.
    for (std::size_t l = 0; l < N; ++l) {
      const sgp4& s = *sat[l];
      inc[l] = s.epoch_inclination_;
      if (!s.deep_space_ || !live[l]) continue;
      ds::add_lunar_solar_periodics(s.lunar_solar_, t[l], s.options_.mode == sgp4_mode::afspc,
                                    m[l]);
      if (m[l].inclination < 0.0) {
        m[l].inclination = -m[l].inclination;
        m[l].node += half_turn;
        m[l].arg_perigee -= half_turn;
      }
      if (m[l].eccentricity < 0.0 || m[l].eccentricity > 1.0) {
        err[l] = {sgp4_error_code::perturbed_eccentricity, m[l].eccentricity, ""};
        live[l] = false;
        continue;
      }
      inc[l] = ds::inclination_functions_at(std::sin(m[l].inclination), std::cos(m[l].inclination),
                                            s.gravity_.j3_over_j2());
    }

    // --- Long-period periodics (J3) and Kepler's equation for E + omega.
    double a_xN[N], a_yN[N], kepler_u[N], epw[N], sin_epw[N], cos_epw[N];
    double cos_w[N];
    for (std::size_t l = 0; l < N; ++l) {  // sin and cos of one angle in one loop: one sincos
      cos_w[l] = std::cos(m[l].arg_perigee);
      w[l] = std::sin(m[l].arg_perigee);
    }
    for (std::size_t l = 0; l < N; ++l) a_xN[l] = m[l].eccentricity * cos_w[l];
    for (std::size_t l = 0; l < N; ++l) {
      const double inv_a_beta_sq =
          1.0 / (semi_major_axis_er[l] * (1.0 - m[l].eccentricity * m[l].eccentricity));
      a_yN[l] = m[l].eccentricity * w[l] + inv_a_beta_sq * inc[l].long_period_ay;
      const double mean_longitude_lp = m[l].mean_anomaly + m[l].arg_perigee + m[l].node +
                                       inv_a_beta_sq * inc[l].long_period_l * a_xN[l];
      w[l] = mean_longitude_lp - m[l].node;
    }
    for (std::size_t l = 0; l < N; ++l) kepler_u[l] = std::fmod(w[l], turn);
    bool iterating[N];
    for (std::size_t l = 0; l < N; ++l) {
      epw[l] = kepler_u[l];
      sin_epw[l] = cos_epw[l] = 0.0;
      iterating[l] = live[l];
    }
    for (int iteration = 0; iteration < 10; ++iteration) {
      bool any = false;
      for (std::size_t l = 0; l < N; ++l) {
        if (!iterating[l]) continue;
        any = true;
        sin_epw[l] = std::sin(epw[l]);
        cos_epw[l] = std::cos(epw[l]);
      }
      if (!any) break;
      for (std::size_t l = 0; l < N; ++l) {
        if (!iterating[l]) continue;
        double newton_step = 1.0 - cos_epw[l] * a_xN[l] - sin_epw[l] * a_yN[l];
        newton_step =
            (kepler_u[l] - a_yN[l] * cos_epw[l] + a_xN[l] * sin_epw[l] - epw[l]) / newton_step;
        if (std::fabs(newton_step) >= 0.95) newton_step = newton_step > 0.0 ? 0.95 : -0.95;
        epw[l] += newton_step;
        if (std::fabs(newton_step) < 1.0e-12) iterating[l] = false;
      }
    }

    // --- The osculating quantities before the short-period periodics.
    double radius_er[N], radial_velocity[N], transverse_velocity[N], beta_L[N];
    double semi_latus_rectum_er[N], sin_u[N], cos_u[N];
    for (std::size_t l = 0; l < N; ++l) {
      const double e_cos_E = a_xN[l] * cos_epw[l] + a_yN[l] * sin_epw[l];
      const double e_sin_E = a_xN[l] * sin_epw[l] - a_yN[l] * cos_epw[l];
      const double e_L_sq = a_xN[l] * a_xN[l] + a_yN[l] * a_yN[l];
      semi_latus_rectum_er[l] = semi_major_axis_er[l] * (1.0 - e_L_sq);
      if (live[l] && semi_latus_rectum_er[l] < 0.0) {
        err[l] = {sgp4_error_code::semi_latus_rectum,
                  semi_latus_rectum_er[l] * (sat[l]->gravity_.earth_radius_km * 1000.0), ""};
        live[l] = false;
      }
      if (!live[l]) {  // keep the square roots below finite
        semi_latus_rectum_er[l] = semi_major_axis_er[l] = 1.0;
        radius_er[l] = 1.0;
        beta_L[l] = 1.0;
        radial_velocity[l] = transverse_velocity[l] = sin_u[l] = cos_u[l] = 0.0;
        continue;
      }
      radius_er[l] = semi_major_axis_er[l] * (1.0 - e_cos_E);
      radial_velocity[l] = std::sqrt(semi_major_axis_er[l]) * e_sin_E / radius_er[l];
      transverse_velocity[l] = std::sqrt(semi_latus_rectum_er[l]) / radius_er[l];
      beta_L[l] = std::sqrt(1.0 - e_L_sq);
      const double e_sin_E_over = e_sin_E / (1.0 + beta_L[l]);
      sin_u[l] =
          semi_major_axis_er[l] / radius_er[l] * (sin_epw[l] - a_yN[l] - a_xN[l] * e_sin_E_over);
      cos_u[l] =
          semi_major_axis_er[l] / radius_er[l] * (cos_epw[l] - a_xN[l] + a_yN[l] * e_sin_E_over);
    }
    for (std::size_t l = 0; l < N; ++l) w[l] = std::atan2(sin_u[l], cos_u[l]);

    // --- Short-period periodics (J2).
    double radius_k[N], argument_of_latitude_k[N], node_k[N], inclination_k[N];
    double radial_velocity_k[N], transverse_velocity_k[N];
    for (std::size_t l = 0; l < N; ++l) {
      const ds::gravity_constants& k = sat[l]->gravity_;
      const double sin_2u = (cos_u[l] + cos_u[l]) * sin_u[l];
      const double cos_2u = 1.0 - 2.0 * sin_u[l] * sin_u[l];
      const double inv_p = 1.0 / semi_latus_rectum_er[l];
      const double k2_over_p = 0.5 * k.j2 * inv_p;
      const double k2_over_p_sq = k2_over_p * inv_p;
      radius_k[l] =
          radius_er[l] * (1.0 - 1.5 * k2_over_p_sq * beta_L[l] * inc[l].three_cos2_minus_1) +
          0.5 * k2_over_p * inc[l].one_minus_cos2 * cos_2u;
      argument_of_latitude_k[l] = w[l] - 0.25 * k2_over_p_sq * inc[l].seven_cos2_minus_1 * sin_2u;
      node_k[l] = m[l].node + 1.5 * k2_over_p_sq * inc[l].cos_i * sin_2u;
      inclination_k[l] =
          m[l].inclination + 1.5 * k2_over_p_sq * inc[l].cos_i * inc[l].sin_i * cos_2u;
      radial_velocity_k[l] = radial_velocity[l] - mean_motion[l] * k2_over_p *
                                                      inc[l].one_minus_cos2 * sin_2u /
                                                      k.ke_er15_per_min;
      transverse_velocity_k[l] = transverse_velocity[l] + mean_motion[l] * k2_over_p *
                                                              (inc[l].one_minus_cos2 * cos_2u +
                                                               1.5 * inc[l].three_cos2_minus_1) /
                                                              k.ke_er15_per_min;
    }

    // --- Unit vectors and the state in SI.
    double sin_uk[N], cos_uk[N], sin_node[N], cos_node[N], sin_ik[N], cos_ik[N];
    for (std::size_t l = 0; l < N; ++l) {
      sin_uk[l] = std::sin(argument_of_latitude_k[l]);
      cos_uk[l] = std::cos(argument_of_latitude_k[l]);
    }
    for (std::size_t l = 0; l < N; ++l) {
      sin_node[l] = std::sin(node_k[l]);
      cos_node[l] = std::cos(node_k[l]);
    }
    for (std::size_t l = 0; l < N; ++l) {
      sin_ik[l] = std::sin(inclination_k[l]);
      cos_ik[l] = std::cos(inclination_k[l]);
    }
    for (std::size_t l = 0; l < N; ++l) {
      const ds::gravity_constants& k = sat[l]->gravity_;
      const double earth_radius_m = k.earth_radius_km * 1000.0;
      const double m_x = -sin_node[l] * cos_ik[l];
      const double m_y = cos_node[l] * cos_ik[l];
      const double U[3] = {m_x * sin_uk[l] + cos_node[l] * cos_uk[l],
                           m_y * sin_uk[l] + sin_node[l] * cos_uk[l], sin_ik[l] * sin_uk[l]};
      const double V[3] = {m_x * cos_uk[l] - cos_node[l] * sin_uk[l],
                           m_y * cos_uk[l] - sin_node[l] * sin_uk[l], sin_ik[l] * cos_uk[l]};
      if (live[l] && radius_k[l] < 1.0) {
        err[l] = {sgp4_error_code::decayed, radius_k[l] * earth_radius_m, ""};
        live[l] = false;
      }
      const double r_m = radius_k[l] * earth_radius_m;
      const double speed_m_s = earth_radius_m * k.ke_er15_per_min / 60.0;
      double r[3] = {0.0, 0.0, 0.0}, v[3] = {0.0, 0.0, 0.0};
      if (live[l]) {
        for (int i = 0; i < 3; ++i) {
          r[i] = r_m * U[i];
          v[i] = speed_m_s * (radial_velocity_k[l] * U[i] + transverse_velocity_k[l] * V[i]);
        }
      }
      const std::size_t o = first + l;
      out.x_m[o] = r[0], out.y_m[o] = r[1], out.z_m[o] = r[2];
      out.vx_m_s[o] = v[0], out.vy_m_s[o] = v[1], out.vz_m_s[o] = v[2];
      out.error[o] = err[l];
    }
  }

  /// The fast kernel's constants of one set (sgp4_batch_sets' columns): field f of the set at
  /// c[f * stride]. The drag terms of perigees below 220 km are stored as zeros (so that the
  /// kernel adds them without a branch), B* folded into C4 and C5 as the scalar path's
  /// left-to-right B* C4 t and B* C5 (...) round.
  static void fast_constants(const sgp4& s, double* c, std::size_t stride) noexcept;

  /// The deep-space constants of the sets sat[0 .. lanes) into d's lanes (lane l >= lanes
  /// takes sat[lanes - 1]'s); a near-Earth set's or one refused at its epoch cleared.
  template <std::size_t N>
  static void deep_constants(const sgp4* const* sat, std::size_t lanes,
                             detail::sgp4::deep_space_lanes<N>& d) noexcept;

  /// The fast kernel on one block of L sets: the sets' constants at c (field f of lane l at
  /// c[f * stride + l]), lane l at t_min[l] minutes since its epoch, TEME position [m] and
  /// velocity [m/s] into r and v. failed[l] is 1 where lane l is not the fast kernel's (a set
  /// not usable: refused at its epoch, or deep space in a kernel without Deep; without Deep,
  /// more than max_fast_minutes from its epoch), fails (any SGP4 error), is not finite, does
  /// not converge in Kepler's equation, or (Deep) is one that deep_space_lanes hands to the
  /// scalar path (its r and v are then not to be used), else 0; the lanes are independent.
  /// Returns whether no lane failed. The theory's stages are separate loops, in the scalar
  /// path's order. Deep: the deep-space lanes' constants in *deep (deep_constants; its
  /// per-time fields are overwritten), the deep-space steps at the scalar path's stage
  /// boundaries; without Deep the near-Earth kernel alone. carry (near-Earth only, the grid):
  /// the angles of the block's previous time, from which this time's sines rotate if
  /// carry->rotate (see angle_carry); failed[l] is then 2 where lane l's angle moved beyond
  /// lane_math::small_angle (the caller redoes the time without rotating), and the kernel
  /// leaves this time's angles and sines in *carry.
  /// The near-Earth kernel's bound is derived for |t| <= 30 days (docs/sgp4.md: with FMA the
  /// rounding of n0 t grows with t); its lanes further from their epoch take the scalar path.
  /// The Deep kernel is compiled without contraction (n0 t rounds as the scalar path's).
  static constexpr double max_fast_minutes = 30.0 * 1440.0;
  template <int L, bool Deep = false>
  static bool fast_block(const double* c, std::size_t stride, const double* t_min,
                         double (&r)[3][std::size_t(L)], double (&v)[3][std::size_t(L)],
                         double (&failed)[std::size_t(L)],
                         detail::sgp4::deep_space_lanes<std::size_t(L)>* deep = nullptr,
                         detail::sgp4_fast::angle_carry<std::size_t(L)>* carry = nullptr) noexcept;

  /// The fast kernel for the pairs (sat[l], seconds_s[l]), l = 0..L-1, into entries first + l
  /// of out, on fast_block (its constants gathered from the sets first; a block with a
  /// deep-space lane on deep_block); the lanes it declines through sgp4_exact_pair (the scalar
  /// path), which gives them its errors.
  template <int L>
  static void fast_lanes(const sgp4* const* sat, const double* seconds_s,
                         const sgp4_batch_output& out, std::size_t first,
                         sgp4_deep_block_fn<L> deep_block) noexcept;
};

/// The batch with L lanes, compiled for the including translation unit's instruction set (no
/// run-time choice): entry k is sat[k] at seconds_s[k] seconds since its epoch, as
/// sat[k]->propagate_s(seconds_s[k]). A tail of count % L pairs is padded with copies of the
/// batch's first pair (computed, not written).
template <int L>
void sgp4_propagate_batch_lanes(std::size_t count, const sgp4* const* sat, const double* seconds_s,
                                const sgp4_batch_output& out) noexcept {
  constexpr auto N = static_cast<std::size_t>(L);
  double t[N];
  std::size_t k = 0;
  for (; k + N <= count; k += N) {
    for (std::size_t l = 0; l < N; ++l) t[l] = seconds_s[k + l] / 60.0;  // as propagate_s
    sgp4_batch_access::lanes<L>(sat + k, t, out, k);
  }
  if (k == count) return;
  const std::size_t rest = count - k;
  const sgp4* s[N];
  double x[N], y[N], z[N], vx[N], vy[N], vz[N];
  sgp4_error e[N];
  for (std::size_t l = 0; l < N; ++l) {
    const std::size_t from = l < rest ? k + l : 0;
    s[l] = sat[from];
    t[l] = seconds_s[from] / 60.0;
  }
  sgp4_batch_access::lanes<L>(s, t, {x, y, z, vx, vy, vz, e}, 0);
  for (std::size_t l = 0; l < rest; ++l) {
    out.x_m[k + l] = x[l], out.y_m[k + l] = y[l], out.z_m[k + l] = z[l];
    out.vx_m_s[k + l] = vx[l], out.vy_m_s[k + l] = vy[l], out.vz_m_s[k + l] = vz[l];
    out.error[k + l] = e[l];
  }
}

/// One pair through the scalar path into entry o of out: s.propagate_s(seconds_s), its error
/// and its state (zero with an error). The fast kernels' fallback for the lanes they decline;
/// not inlined, so that the kernels' options (contraction at AVX2 and AVX-512) do not reach it
/// and it stays the scalar path.
__attribute__((noinline)) inline void sgp4_exact_pair(const sgp4& s, double seconds_s,
                                                      const sgp4_batch_output& out,
                                                      std::size_t o) noexcept {
  const sgp4_result r = s.propagate_s(seconds_s);
  out.x_m[o] = r.value.position_m[0], out.y_m[o] = r.value.position_m[1];
  out.z_m[o] = r.value.position_m[2];
  out.vx_m_s[o] = r.value.velocity_m_s[0], out.vy_m_s[o] = r.value.velocity_m_s[1];
  out.vz_m_s[o] = r.value.velocity_m_s[2];
  out.error[o] = r.error;
}

DIPOLE_LANE_MATH_BEGIN

inline void sgp4_batch_access::fast_constants(const sgp4& s, double* c,
                                              std::size_t stride) noexcept {
  namespace f = detail::sgp4_fast;
  const auto put = [c, stride](f::field k, double value) { c[std::size_t(k) * stride] = value; };
  const detail::sgp4::drag_coefficients& d = s.drag_;
  const double full = d.truncated ? 0.0 : 1.0;  // the terms of perigees of 220 km and more
  put(f::e0, s.eccentricity0_), put(f::i0, s.inclination0_), put(f::node0, s.node0_);
  put(f::w0, s.arg_perigee0_), put(f::M0, s.mean_anomaly0_);
  put(f::n0, s.mean_motion_unkozai_rad_min_);
  put(f::Mdot, s.rates_.mean_anomaly), put(f::wdot, s.rates_.arg_perigee);
  put(f::nodedot, s.rates_.node), put(f::node_t2, d.node_t2);
  put(f::C1, d.C1), put(f::C4b, s.bstar_ * d.C4), put(f::C5b, full * (s.bstar_ * d.C5));
  put(f::D2, full * d.D2), put(f::D3, full * d.D3), put(f::D4, full * d.D4);
  put(f::eta, d.eta), put(f::wrate, full * d.arg_perigee_rate);
  put(f::Mscale, full * d.mean_anomaly_scale), put(f::eta3, d.epoch_eta_cos_m_cubed);
  put(f::sinM0, d.sin_m0), put(f::L2, d.mean_longitude_t2);
  put(f::L3, full * d.mean_longitude_t3), put(f::L4, full * d.mean_longitude_t4);
  put(f::L5, full * d.mean_longitude_t5);
  put(f::a_nodrag, s.axis_without_drag_er_);
  put(f::ke, s.gravity_.ke_er15_per_min), put(f::inv_ke, 1.0 / s.gravity_.ke_er15_per_min);
  put(f::k2, 0.5 * s.gravity_.j2);
  const double earth_radius_m = s.gravity_.earth_radius_km * 1000.0;
  put(f::Re_m, earth_radius_m), put(f::speed, earth_radius_m * s.gravity_.ke_er15_per_min / 60.0);
  const detail::sgp4::inclination_functions& i = s.epoch_inclination_;
  put(f::inc_sin, i.sin_i), put(f::inc_cos, i.cos_i), put(f::inc_3c2m1, i.three_cos2_minus_1);
  put(f::inc_1mc2, i.one_minus_cos2), put(f::inc_7c2m1, i.seven_cos2_minus_1);
  put(f::inc_ay, i.long_period_ay), put(f::inc_l, i.long_period_l);
  put(f::usable, !s.deep_space_ && s.initial_error_.ok() ? 1.0 : 0.0);
  put(f::deep_usable, s.deep_space_ && s.initial_error_.ok() ? 1.0 : 0.0);
}

template <std::size_t N>
inline void sgp4_batch_access::deep_constants(const sgp4* const* sat, std::size_t lanes,
                                              detail::sgp4::deep_space_lanes<N>& d) noexcept {
  for (std::size_t l = 0; l < N; ++l) {
    const sgp4& s = *sat[l < lanes ? l : lanes - 1];
    if (!s.deep_space_ || !s.initial_error_.ok()) {
      d.clear_lane(l);
      continue;
    }
    d.set_lane(l, s.deep_, s.lunar_solar_, s.sidereal_angle_at_epoch_, s.arg_perigee0_,
               s.rates_.arg_perigee, s.mean_motion_unkozai_rad_min_,
               s.options_.mode == sgp4_mode::afspc, s.gravity_.j3_over_j2(), s.eccentricity0_,
               s.inclination0_, s.gravity_.ke_er15_per_min);
  }
}

// The fast kernel. Conditions combine with | (not ||) and the selects take computed values:
// no branch in a loop across the lanes. Where a rotation by a small angle replaces a sine (the
// drag's delta M, the Kepler steps of a block with e > 0.1, the grid's M_DF), a branch on "any
// lane's angle too large for lane_math::rotate" takes the full sine for the block instead; the
// short-period du and di and the smaller Kepler steps are bounded below lm::small_angle (see
// there), and the grid's other carried angles ask for a redo (failed[l] = 2).
namespace detail::sgp4_fast {
/// sin x and cos x of the lanes into s, c: with `rotate`, by rotating the carried angle k's
/// sine and cosine by d = x - (its x), moved_far[l] set to 1 where |d| >
/// lane_math::small_angle; else lane_math's full sincos. With a carry, x, s and c are left in
/// it for the next time.
template <std::size_t N>
DIPOLE_ALWAYS_INLINE inline void carried_sincos(angle_carry<N>* carry, carried k, bool rotate,
                                                const double (&x)[N], double (&s)[N],
                                                double (&c)[N], double (&moved_far)[N]) noexcept {
  namespace lm = lane_math;
  if (rotate) {
    for (std::size_t l = 0; l < N; ++l) {
      const double d = x[l] - carry->x[k][l];
      moved_far[l] = std::fabs(d) > lm::small_angle ? 1.0 : moved_far[l];
      lm::rotate(carry->s[k][l], carry->c[k][l], d, s[l], c[l]);
    }
  } else {
    for (std::size_t l = 0; l < N; ++l) lm::sincos(x[l], s[l], c[l]);
  }
  if (carry == nullptr) return;
  for (std::size_t l = 0; l < N; ++l)
    carry->x[k][l] = x[l], carry->s[k][l] = s[l], carry->c[k][l] = c[l];
}

/// Kepler's start E0 (in U's turn) and its sine and cosine at a grid time after the carry's:
/// the last root E' advanced by its Taylor series in dU = U - U' (reduced to one turn), E0 =
/// E' + dU (dE/dU + dU d2E/dU2 / 2), the sine by rotating the carried one (|E0 - E'| <=
/// small_angle; a lane whose step would exceed it takes E' + dU, and moved_far where even that
/// does). The prediction misses the root by at most |d3E/dU3| |dU|^3 / 6 (about 1e-6 rad for
/// e = 0.02 and a LEO's minute, dU = 0.07): Newton's first step from there meets the stop.
template <std::size_t N>
DIPOLE_ALWAYS_INLINE inline void kepler_start(const angle_carry<N>& carry, const double (&U)[N],
                                              double (&E0)[N], double (&s)[N], double (&c)[N],
                                              double (&moved_far)[N]) noexcept {
  namespace lm = lane_math;
  for (std::size_t l = 0; l < N; ++l) {
    const double dU = lm::reduce_turn(U[l] - carry.U[l]);
    const double predicted = dU * (carry.slope[l] + carry.curve[l] * dU);
    const double d = std::fabs(predicted) <= lm::small_angle ? predicted : dU;
    moved_far[l] = std::fabs(d) > lm::small_angle ? 1.0 : moved_far[l];
    // E' - U' is E's offset from U within this turn: E0 in the turn of this time's U.
    E0[l] = U[l] + ((carry.x[carried_E][l] - carry.U[l]) + (d - dU));
    lm::rotate(carry.s[carried_E][l], carry.c[carried_E][l], d, s[l], c[l]);
  }
}
}  // namespace detail::sgp4_fast

template <int L, bool Deep>
DIPOLE_ALWAYS_INLINE inline bool sgp4_batch_access::fast_block(
    const double* c, std::size_t stride, const double* t_min, double (&r)[3][std::size_t(L)],
    double (&v)[3][std::size_t(L)], double (&failed)[std::size_t(L)],
    [[maybe_unused]] detail::sgp4::deep_space_lanes<std::size_t(L)>* deep,
    [[maybe_unused]] detail::sgp4_fast::angle_carry<std::size_t(L)>* carry) noexcept {
  namespace lm = detail::lane_math;
  namespace f = detail::sgp4_fast;
  constexpr auto N = static_cast<std::size_t>(L);
  const double *e0 = c + f::e0 * stride, *i0 = c + f::i0 * stride, *node0 = c + f::node0 * stride,
               *w0 = c + f::w0 * stride;
  const double *M0 = c + f::M0 * stride, *n0 = c + f::n0 * stride, *Mdot = c + f::Mdot * stride,
               *wdot = c + f::wdot * stride;
  const double *nodedot = c + f::nodedot * stride, *node_t2 = c + f::node_t2 * stride,
               *C1 = c + f::C1 * stride;
  const double *C4b = c + f::C4b * stride, *C5b = c + f::C5b * stride, *D2 = c + f::D2 * stride,
               *D3 = c + f::D3 * stride;
  const double *D4 = c + f::D4 * stride, *eta = c + f::eta * stride, *wrate = c + f::wrate * stride;
  const double *Mscale = c + f::Mscale * stride, *eta3 = c + f::eta3 * stride,
               *sinM0 = c + f::sinM0 * stride;
  const double *L2 = c + f::L2 * stride, *L3 = c + f::L3 * stride, *L4 = c + f::L4 * stride,
               *L5 = c + f::L5 * stride;
  const double *a_nodrag = c + f::a_nodrag * stride, *ke = c + f::ke * stride,
               *inv_ke = c + f::inv_ke * stride;
  const double *k2 = c + f::k2 * stride, *Re_m = c + f::Re_m * stride,
               *speed = c + f::speed * stride;
  const double *inc_sin = c + f::inc_sin * stride, *inc_cos = c + f::inc_cos * stride;
  const double *inc_3c2m1 = c + f::inc_3c2m1 * stride, *inc_1mc2 = c + f::inc_1mc2 * stride;
  const double *inc_7c2m1 = c + f::inc_7c2m1 * stride, *inc_ay = c + f::inc_ay * stride,
               *inc_l = c + f::inc_l * stride;
  const double* usable = c + f::usable * stride;
  [[maybe_unused]] const double* deep_usable = c + f::deep_usable * stride;
  [[maybe_unused]] double af_of[N], inc_deep[7][N], kepler_unsure[N];
  if constexpr (Deep)
    for (std::size_t l = 0; l < N; ++l) deep->redo[l] = 0.0, kepler_unsure[l] = 0.0;

  // --- Secular gravity and drag (as lanes<L>; the drag terms of perigees below 220 km are
  // zero constants). sin M' = sin(M_df + delta) by rotating M_df's sine and cosine.
  double e[N], incl[N], node[N], argp[N], M[N], a[N], n[N], bad[N];
  double Mp[N], delta[N], s_M[N], c_M[N], s_Mp[N], ml_drag[N], sqrt_a[N], Mdf[N];
  // Grid (carry): rotate this time's sines from the last time's unless M_DF moved too far.
  [[maybe_unused]] double moved_far[N];  // lanes whose carried angles moved beyond small_angle
  [[maybe_unused]] bool rotate = false;
  if constexpr (!Deep) {
    for (std::size_t l = 0; l < N; ++l) Mdf[l] = M0[l] + Mdot[l] * t_min[l], moved_far[l] = 0.0;
    if (carry != nullptr && carry->rotate) {
      double d[N];
      for (std::size_t l = 0; l < N; ++l) d[l] = Mdf[l] - carry->x[f::carried_M][l];
      rotate = !lm::any_beyond(d, carry->rotate_limit);
      carry->rotate = rotate;
    }
    f::carried_sincos(carry, f::carried_M, rotate, Mdf, s_M, c_M, moved_far);
  } else {
    for (std::size_t l = 0; l < N; ++l) {
      Mdf[l] = M0[l] + Mdot[l] * t_min[l];
      lm::sincos(Mdf[l], s_M[l], c_M[l]);
    }
  }
  for (std::size_t l = 0; l < N; ++l) {
    const double tl = t_min[l], t2 = tl * tl, t3 = t2 * tl, t4 = t3 * tl;
    const double wdf = w0[l] + wdot[l] * tl;
    node[l] = node0[l] + nodedot[l] * tl + node_t2[l] * t2;
    const double eta_cos_m = 1.0 + eta[l] * c_M[l];
    delta[l] = wrate[l] * tl + Mscale[l] * (eta_cos_m * eta_cos_m * eta_cos_m - eta3[l]);
    Mp[l] = Mdf[l] + delta[l];
    argp[l] = wdf - delta[l];
    const double af = 1.0 - C1[l] * tl - (D2[l] * t2 + D3[l] * t3 + D4[l] * t4);
    ml_drag[l] = L2[l] * t2 + (L3[l] * t3 + t4 * (L4[l] + tl * L5[l]));
    incl[l] = i0[l];
    if constexpr (Deep) {  // a, n after the deep-space secular step (it may change n)
      af_of[l] = af, a[l] = a_nodrag[l], e[l] = e0[l], M[l] = Mp[l], bad[l] = 0.0;
      continue;
    }
    a[l] = a_nodrag[l] * af * af;
    const double rs = lm::rsqrt_positive(a[l]);
    n[l] = ke[l] * (rs * rs * rs);
    sqrt_a[l] = a[l] * rs;
  }
  if constexpr (Deep) {
    // --- Deep space: the lunar-solar secular rates and the resonances, on the elements after
    // the drag's delta M and delta omega (a: in (ke / n0'')^(2/3), out (ke / n)^(2/3)).
    deep->secular(t_min, ke, e, incl, node, argp, M, a, bad);
    for (std::size_t l = 0; l < N; ++l) {
      a[l] = a[l] * af_of[l] * af_of[l];
      const double rs = lm::rsqrt_positive(a[l]);
      n[l] = ke[l] * (rs * rs * rs);
      sqrt_a[l] = a[l] * rs;
    }
  }
  if (lm::any_beyond(delta, lm::small_angle)) {
    for (std::size_t l = 0; l < N; ++l) {
      double cos_unused;
      lm::sincos(Mp[l], s_Mp[l], cos_unused);
    }
  } else {
    for (std::size_t l = 0; l < N; ++l) {
      double cos_unused;
      lm::rotate(s_M[l], c_M[l], delta[l], s_Mp[l], cos_unused);
    }
  }
  for (std::size_t l = 0; l < N; ++l) {
    const double edrop = C4b[l] * t_min[l] + C5b[l] * (s_Mp[l] - sinM0[l]);
    if constexpr (Deep) {
      double ecc = e[l] - edrop;
      bad[l] = ((bad[l] != 0.0) | (usable[l] + deep_usable[l] == 0.0) | (ecc >= 1.0) |
                (ecc < -0.001) | !(a[l] > 0.0))
                   ? 1.0
                   : 0.0;
      e[l] = ecc < 1.0e-6 ? 1.0e-6 : ecc;
      M[l] = M[l] + n0[l] * ml_drag[l];
      continue;
    }
    double ecc = e0[l] - edrop;
    // Beyond 30 days from epoch the near-Earth kernel's bound (docs/sgp4.md) is not derived:
    // the scalar path there.
    const bool too_far = !Deep && !(std::fabs(t_min[l]) <= max_fast_minutes);
    bad[l] =
        ((usable[l] == 0.0) | too_far | (ecc >= 1.0) | (ecc < -0.001) | !(a[l] > 0.0)) ? 1.0 : 0.0;
    ecc = ecc < 1.0e-6 ? 1.0e-6 : ecc;
    e[l] = ecc;
    M[l] = Mp[l] + n0[l] * ml_drag[l];
  }
  if constexpr (Deep) {
    // --- The reductions to one turn, then deep space: the lunar-solar periodics and the
    // inclination functions at the perturbed inclination (per time, so into inc_deep).
    deep->keep_unreduced(M, argp, node);
    for (std::size_t l = 0; l < N; ++l) {
      const double mean_longitude = M[l] + argp[l] + node[l];
      node[l] = lm::reduce_turn(node[l]);
      argp[l] = lm::reduce_turn(argp[l]);
      M[l] = lm::reduce_turn(lm::reduce_turn(mean_longitude) - argp[l] - node[l]);
      inc_deep[0][l] = inc_sin[l], inc_deep[1][l] = inc_cos[l], inc_deep[2][l] = inc_3c2m1[l];
      inc_deep[3][l] = inc_1mc2[l], inc_deep[4][l] = inc_7c2m1[l], inc_deep[5][l] = inc_ay[l];
      inc_deep[6][l] = inc_l[l];
    }
    deep->periodics(t_min, e, incl, node, argp, M, inc_deep[0], inc_deep[1], inc_deep[2],
                    inc_deep[3], inc_deep[4], inc_deep[5], inc_deep[6], bad);
    inc_sin = inc_deep[0], inc_cos = inc_deep[1], inc_3c2m1 = inc_deep[2];
    inc_1mc2 = inc_deep[3], inc_7c2m1 = inc_deep[4], inc_ay = inc_deep[5], inc_l = inc_deep[6];
  }

  // --- Long-period periodics (J3), the reductions to one turn and Kepler's equation. After
  // the first sine of E + omega, each Newton step rotates it (lm::rotate) unless a lane's step
  // exceeds lm::small_angle.
  double axn[N], ayn[N], U[N], epw[N], s_epw[N], c_epw[N], live[N];
  double s_w[N], c_w[N];
  [[maybe_unused]] double node_x[N];  // near-Earth: the node before its reduction
  if constexpr (Deep) {
    for (std::size_t l = 0; l < N; ++l) lm::sincos(argp[l], s_w[l], c_w[l]);  // reduced above
  } else {
    // omega's sine of its value before the reduction (the same angle: within 2 ulp of it).
    f::carried_sincos(carry, f::carried_w, rotate, argp, s_w, c_w, moved_far);
    for (std::size_t l = 0; l < N; ++l) {
      const double mean_longitude = M[l] + argp[l] + node[l];
      node_x[l] = node[l];
      node[l] = lm::reduce_turn(node[l]);
      argp[l] = lm::reduce_turn(argp[l]);
      M[l] = lm::reduce_turn(lm::reduce_turn(mean_longitude) - argp[l] - node[l]);
    }
  }
  for (std::size_t l = 0; l < N; ++l) {
    axn[l] = e[l] * c_w[l];
    const double inv_a_beta_sq = 1.0 / (a[l] * (1.0 - e[l] * e[l]));
    ayn[l] = e[l] * s_w[l] + inv_a_beta_sq * inc_ay[l];
    const double mean_longitude_lp = M[l] + argp[l] + node[l] + inv_a_beta_sq * inc_l[l] * axn[l];
    U[l] = lm::reduce_turn(mean_longitude_lp - node[l]);
    epw[l] = U[l];
    live[l] = 1.0;
  }
  if constexpr (!Deep) {
    if (rotate) f::kepler_start(*carry, U, epw, s_epw, c_epw, moved_far);
  }
  if (Deep || !rotate)
    for (std::size_t l = 0; l < N; ++l) lm::sincos(epw[l], s_epw[l], c_epw[l]);
  // Newton's error after a step d is at most q d^2 (1.03 q d^2 for q d <= 0.01), q = e / (2 (1 -
  // e)) >= max|f''| / (2 min|f'|) for f(E) = E - axn sin E + ayn cos E - U, e <= |axn| + |ayn|:
  // a lane stops once q d^2 <= 5e-13, at most 0.52e-12 rad from the root (the scalar path stops
  // at a step below 1e-12 and keeps the iterate before it: within 1e-12). For e >= 0.9, q is
  // 1e12: it stops at |d| <= 7e-13, as the scalar path.
  // The steps: |d_1| = |f(U)| / f'(U) <= e / (1 - e), then |d_k+1| <= q d_k^2 (Taylor: f after
  // a Newton step is f'' d_k^2 / 2, |f''| <= e), so for e <= 0.1 no step exceeds 0.112 and
  // the block skips the per-step test for a full sine (one test instead of one a step).
  double q[N], e_bound[N];
  for (std::size_t l = 0; l < N; ++l) {
    e_bound[l] = std::fabs(axn[l]) + std::fabs(ayn[l]);
    q[l] = e_bound[l] < 0.9 ? 0.5 * e_bound[l] / (1.0 - e_bound[l]) : 1e12;
  }
  const bool small_steps = !lm::any_beyond(e_bound, 0.1);
  [[maybe_unused]] int steps = 0;  // Kepler's steps taken by the block
  for (int iteration = 0; iteration < 10; ++iteration) {
    ++steps;
    double step[N];
    for (std::size_t l = 0; l < N; ++l) {
      const double s_e = s_epw[l], c_e = c_epw[l];
      double d =
          (U[l] - ayn[l] * c_e + axn[l] * s_e - epw[l]) / (1.0 - c_e * axn[l] - s_e * ayn[l]);
      d = d >= 0.95 ? 0.95 : d;  // |step| limited to 0.95
      d = d <= -0.95 ? -0.95 : d;
      if constexpr (Deep) {
        // A deep-space lane stops as the scalar path, at a step below 1e-12 whose sine it
        // does not take (its radius makes the near-Earth rule's 1e-12 rad too much); within
        // the band of kepler_step_unsure the two paths may stop apart: the scalar path's.
        const bool is_deep = deep->deep[l] != 0.0, on = live[l] != 0.0;
        kepler_unsure[l] =
            (is_deep & on & detail::sgp4::kepler_step_unsure(d)) ? 1.0 : kepler_unsure[l];
        const bool stop = is_deep ? std::fabs(d) < 1.0e-12 : q[l] * d * d <= 5e-13;
        step[l] = (is_deep & stop) ? 0.0 : live[l] * d;
        live[l] = stop ? 0.0 : live[l];
      } else {
        step[l] = live[l] * d;  // live is 1 or 0
        live[l] = q[l] * d * d <= 5e-13 ? 0.0 : live[l];
      }
      epw[l] += step[l];
      lm::rotate(s_e, c_e, step[l], s_epw[l], c_epw[l]);  // replaced below if a step is large
    }
    if (!small_steps && lm::any_beyond(step, lm::small_angle))
      for (std::size_t l = 0; l < N; ++l) lm::sincos(epw[l], s_epw[l], c_epw[l]);
    // (A grid's start from the last time's root often stops every lane at the first step.)
    if (!lm::any_beyond(live, 0.0)) break;
  }
  // A lane still iterating after the scalar path's 10 sines has not converged: not bounded.
  for (std::size_t l = 0; l < N; ++l) bad[l] += live[l];  // bad: nonzero
  if constexpr (!Deep) {
    if (carry != nullptr)
      carry->kepler_rotations = (rotate ? carry->kepler_rotations + 2 : 0) + steps;
  }
  if constexpr (Deep) {
    deep->redo_if_deep(kepler_unsure);
    for (std::size_t l = 0; l < N; ++l) bad[l] += deep->redo[l];
  }

  // --- The osculating quantities and the short-period periodics (J2). sin and cos of u + du
  // and of i + di by rotating u's (sin_u, cos_u are its sine and cosine: Lyddane's identity)
  // and the epoch inclination's, unless a lane's du or di exceeds lm::small_angle.
  double s_u[N], c_u[N], du[N], di[N], node_k[N], radius_k[N], rdot_k[N], rfdot_k[N];
  [[maybe_unused]] double slope[N], curve[N];  // dE/dU and d2E/dU2 / 2 at the root
  // Near-Earth: node_k of the node before its reduction (the same angle within 2 ulp of it).
  const double* node_base = Deep ? node : node_x;
  for (std::size_t l = 0; l < N; ++l) {
    const double e_cos_E = axn[l] * c_epw[l] + ayn[l] * s_epw[l];
    const double e_sin_E = axn[l] * s_epw[l] - ayn[l] * c_epw[l];
    const double e_L_sq = axn[l] * axn[l] + ayn[l] * ayn[l];
    const double p_L = a[l] * (1.0 - e_L_sq);
    const double radius = a[l] * (1.0 - e_cos_E);
    const double inv_r = 1.0 / radius;
    const double rdot = sqrt_a[l] * e_sin_E * inv_r;
    const double beta_L = lm::sqrt_positive(1.0 - e_L_sq);
    const double rfdot = sqrt_a[l] * beta_L * inv_r;  // sqrt(p_L) = sqrt(a) beta_L
    const double e_sin_E_over = e_sin_E / (1.0 + beta_L);
    const double a_over_r = a[l] * inv_r;  // 1 / (1 - e cos E): dE/dU
    slope[l] = a_over_r, curve[l] = -0.5 * e_sin_E * (a_over_r * a_over_r * a_over_r);
    const double sin_u = a_over_r * (s_epw[l] - ayn[l] - axn[l] * e_sin_E_over);
    const double cos_u = a_over_r * (c_epw[l] - axn[l] + ayn[l] * e_sin_E_over);
    const double sin_2u = (cos_u + cos_u) * sin_u;
    const double cos_2u = 1.0 - 2.0 * sin_u * sin_u;
    const double inv_p = 1.0 / p_L;
    const double k2_over_p = k2[l] * inv_p;
    const double k2_over_p_sq = k2_over_p * inv_p;
    radius_k[l] = radius * (1.0 - 1.5 * k2_over_p_sq * beta_L * inc_3c2m1[l]) +
                  0.5 * k2_over_p * inc_1mc2[l] * cos_2u;
    du[l] = -0.25 * k2_over_p_sq * inc_7c2m1[l] * sin_2u;
    node_k[l] = node_base[l] + 1.5 * k2_over_p_sq * inc_cos[l] * sin_2u;
    di[l] = 1.5 * k2_over_p_sq * inc_cos[l] * inc_sin[l] * cos_2u;
    rdot_k[l] = rdot - n[l] * k2_over_p * inc_1mc2[l] * sin_2u * inv_ke[l];
    rfdot_k[l] = rfdot + n[l] * k2_over_p * (inc_1mc2[l] * cos_2u + 1.5 * inc_3c2m1[l]) * inv_ke[l];
    s_u[l] = sin_u, c_u[l] = cos_u;
    // p_L >= 0.1 bounds du and di by lm::small_angle (below); smaller p_L (a perigee deep
    // below the ground, so decayed) takes the scalar path.
    bad[l] = ((bad[l] != 0.0) | !(p_L >= 0.1) | (radius_k[l] < 1.0)) ? 1.0 : 0.0;
  }

  if constexpr (!Deep) {
    if (carry != nullptr) {  // Kepler's next start (kepler_start)
      for (std::size_t l = 0; l < N; ++l) {
        carry->x[f::carried_E][l] = epw[l], carry->s[f::carried_E][l] = s_epw[l];
        carry->c[f::carried_E][l] = c_epw[l], carry->U[l] = U[l];
        carry->slope[l] = slope[l], carry->curve[l] = curve[l];
      }
    }
  }

  // --- Unit vectors and the state in SI.
  // |du| <= 1.5 k2 / p_L^2 and |di| <= 0.75 k2 / p_L^2, with k2 = J2 / 2 < 5.5e-4 and p_L >=
  // 0.1 (else the lane is bad): at most 0.083 rad, within lm::small_angle: no test.
  double s_uk[N], c_uk[N], s_ik[N], c_ik[N];
  for (std::size_t l = 0; l < N; ++l) {
    lm::rotate(s_u[l], c_u[l], du[l], s_uk[l], c_uk[l]);
    lm::rotate(inc_sin[l], inc_cos[l], di[l], s_ik[l], c_ik[l]);
  }
  double s_nodes[N], c_nodes[N];
  if constexpr (Deep) {
    for (std::size_t l = 0; l < N; ++l) lm::sincos(node_k[l], s_nodes[l], c_nodes[l]);
  } else {
    f::carried_sincos(carry, f::carried_node, rotate, node_k, s_nodes, c_nodes, moved_far);
  }
  for (std::size_t l = 0; l < N; ++l) {
    const double s_node = s_nodes[l], c_node = c_nodes[l];
    const double m_x = -s_node * c_ik[l];
    const double m_y = c_node * c_ik[l];
    const double Ux = m_x * s_uk[l] + c_node * c_uk[l], Uy = m_y * s_uk[l] + s_node * c_uk[l];
    const double Uz = s_ik[l] * s_uk[l];
    const double Vx = m_x * c_uk[l] - c_node * s_uk[l], Vy = m_y * c_uk[l] - s_node * s_uk[l];
    const double Vz = s_ik[l] * c_uk[l];
    const double r_m = radius_k[l] * Re_m[l];
    r[0][l] = r_m * Ux, r[1][l] = r_m * Uy, r[2][l] = r_m * Uz;
    v[0][l] = speed[l] * (rdot_k[l] * Ux + rfdot_k[l] * Vx);
    v[1][l] = speed[l] * (rdot_k[l] * Uy + rfdot_k[l] * Vy);
    v[2][l] = speed[l] * (rdot_k[l] * Uz + rfdot_k[l] * Vz);
    const double sum = r[0][l] + r[1][l] + r[2][l] + v[0][l] + v[1][l] + v[2][l];
    failed[l] = ((bad[l] != 0.0) | (sum - sum != 0.0)) ? 1.0 : 0.0;
    if constexpr (!Deep) failed[l] = moved_far[l] != 0.0 ? 2.0 : failed[l];
  }
  return !lm::any_beyond(failed, 0.0);
}

template <int L>
DIPOLE_ALWAYS_INLINE inline void sgp4_batch_access::fast_lanes(
    const sgp4* const* sat, const double* seconds_s, const sgp4_batch_output& out,
    std::size_t first, sgp4_deep_block_fn<L> deep_block) noexcept {
  constexpr auto N = static_cast<std::size_t>(L);
  double c[detail::sgp4_fast::field_count * N];  // the constants, gathered into lane columns
  double t[N];
  for (std::size_t l = 0; l < N; ++l) {
    fast_constants(*sat[l], c + l, N);
    t[l] = seconds_s[l] / 60.0;  // as propagate_s
  }
  double r[3][N], v[3][N], failed[N];
  bool any_deep = false;
  for (std::size_t l = 0; l < N; ++l)
    any_deep = any_deep || c[detail::sgp4_fast::deep_usable * N + l] != 0.0;
  if (any_deep) {
    detail::sgp4::deep_space_lanes<N> deep;
    deep_constants(sat, N, deep);
    deep_block(c, N, t, r, v, failed, &deep);
  } else {
    fast_block<L>(c, N, t, r, v, failed);
  }
  for (std::size_t l = 0; l < N; ++l) {
    const std::size_t o = first + l;
    if (failed[l] != 0.0) {
      sgp4_exact_pair(*sat[l], seconds_s[l], out, o);
      continue;
    }
    out.x_m[o] = r[0][l], out.y_m[o] = r[1][l], out.z_m[o] = r[2][l];
    out.vx_m_s[o] = v[0][l], out.vy_m_s[o] = v[1][l], out.vz_m_s[o] = v[2][l];
    out.error[o] = {};
  }
}

/// The portable sgp4_deep_block_fn (the baseline level has no fused multiply-add).
template <int L>
bool sgp4_deep_block(const double* c, std::size_t stride, const double* t_min,
                     double (&r)[3][std::size_t(L)], double (&v)[3][std::size_t(L)],
                     double (&failed)[std::size_t(L)],
                     detail::sgp4::deep_space_lanes<std::size_t(L)>* deep) noexcept {
  return sgp4_batch_access::fast_block<L, true>(c, stride, t_min, r, v, failed, deep);
}

/// The exact kernel on one block of pairs (sat[l] at t_min[l] minutes), for the fast driver's
/// blocks without a lane accepted at its epoch: a function parameter of the driver, so that a driver
/// compiled with contraction calls one compiled without (detail::sgp4_exact_block_avx2, ...).
using sgp4_exact_block_fn = void (*)(const sgp4* const* sat, const double* t_min,
                                     const sgp4_batch_output& out, std::size_t first) noexcept;
template <int L>
void sgp4_exact_block(const sgp4* const* sat, const double* t_min, const sgp4_batch_output& out,
                      std::size_t first) noexcept {
  sgp4_batch_access::lanes<L>(sat, t_min, out, first);
}

/// One block of L pairs for sgp4_propagate_batch_fast_lanes: the fast kernel if a lane is
/// accepted at its epoch (near-Earth or deep-space), else the exact kernel.
template <int L, sgp4_exact_block_fn exact, sgp4_deep_block_fn<L> deep_block>
DIPOLE_ALWAYS_INLINE inline void sgp4_fast_pair_block(const sgp4* const* s, const double* seconds,
                                                      const sgp4_batch_output& o,
                                                      std::size_t first) noexcept {
  constexpr auto N = static_cast<std::size_t>(L);
  bool any_accepted = false;
  for (std::size_t l = 0; l < N; ++l) any_accepted = any_accepted || s[l]->initial_error().ok();
  if (any_accepted) {
    sgp4_batch_access::fast_lanes<L>(s, seconds, o, first, deep_block);
    return;
  }
  double t[N];
  for (std::size_t l = 0; l < N; ++l) t[l] = seconds[l] / 60.0;  // as propagate_s
  exact(s, t, o, first);
}

/// sgp4_propagate_batch_lanes on the fast kernel (sgp4_batch_access::fast_lanes): the lanes it
/// declines (failures, deep-space lanes deep_space_lanes hands over) through the scalar path,
/// the blocks without an accepted lane through the exact kernel (exact).
template <int L, sgp4_exact_block_fn exact = sgp4_exact_block<L>,
          sgp4_deep_block_fn<L> deep_block = sgp4_deep_block<L>>
void sgp4_propagate_batch_fast_lanes(std::size_t count, const sgp4* const* sat,
                                     const double* seconds_s,
                                     const sgp4_batch_output& out) noexcept {
  constexpr auto N = static_cast<std::size_t>(L);
  std::size_t k = 0;
  for (; k + N <= count; k += N)
    sgp4_fast_pair_block<L, exact, deep_block>(sat + k, seconds_s + k, out, k);
  if (k == count) return;
  const std::size_t rest = count - k;
  const sgp4* s[N];
  double seconds[N], x[N], y[N], z[N], vx[N], vy[N], vz[N];
  sgp4_error e[N];
  for (std::size_t l = 0; l < N; ++l) {
    const std::size_t from = l < rest ? k + l : k;
    s[l] = sat[from];
    seconds[l] = seconds_s[from];
  }
  sgp4_fast_pair_block<L, exact, deep_block>(s, seconds, {x, y, z, vx, vy, vz, e}, 0);
  for (std::size_t l = 0; l < rest; ++l) {
    out.x_m[k + l] = x[l], out.y_m[k + l] = y[l], out.z_m[k + l] = z[l];
    out.vx_m_s[k + l] = vx[l], out.vy_m_s[k + l] = vy[l], out.vz_m_s[k + l] = vz[l];
    out.error[k + l] = e[l];
  }
}

DIPOLE_LANE_MATH_END

/// The fast kernel's constants of many sets, built once, as structure of arrays (one column of
/// doubles per constant, padded to a multiple of sgp4_batch_sets::lane_multiple with copies of
/// the last set), for sgp4_propagate_grid_fast: no gather from the sgp4 objects per state. The
/// storage is the caller's (no allocation here): storage_size(count) doubles, which must
/// outlive this object, as must sat[0 .. count) and the sets they point to (the exact kernel
/// reads them for the deep-space and failing blocks).
class sgp4_batch_sets {
 public:
  /// Every level's lane count divides this.
  static constexpr std::size_t lane_multiple = 8;
  static constexpr std::size_t padded_size(std::size_t count) noexcept {
    return (count + lane_multiple - 1) / lane_multiple * lane_multiple;
  }
  /// The doubles of storage that count sets take.
  static constexpr std::size_t storage_size(std::size_t count) noexcept {
    return detail::sgp4_fast::field_count * padded_size(count);
  }
  /// No sets.
  sgp4_batch_sets() noexcept = default;
  /// The constants of sat[0 .. count) into storage (storage_size(count) doubles).
  sgp4_batch_sets(const sgp4* const* sat, std::size_t count, double* storage) noexcept
      : sat_(sat), count_(count), stride_(padded_size(count)), columns_(storage) {
    for (std::size_t i = 0; i < stride_; ++i)
      sgp4_batch_access::fast_constants(*sat[i < count ? i : count - 1], storage + i, stride_);
  }
  std::size_t size() const noexcept { return count_; }
  const sgp4* const* sets() const noexcept { return sat_; }
  /// Column f (detail::sgp4_fast::field) from set i on.
  const double* constants(std::size_t i) const noexcept { return columns_ + i; }
  std::size_t stride() const noexcept { return stride_; }
  /// Whether any of sets i .. i + lanes - 1 is near-Earth and accepted at its epoch.
  bool any_fast(std::size_t i, std::size_t lanes) const noexcept {
    return any_of(detail::sgp4_fast::usable, i, lanes);
  }
  /// Whether any of sets i .. i + lanes - 1 is deep-space and accepted at its epoch.
  bool any_deep(std::size_t i, std::size_t lanes) const noexcept {
    return any_of(detail::sgp4_fast::deep_usable, i, lanes);
  }

 private:
  bool any_of(detail::sgp4_fast::field f, std::size_t i, std::size_t lanes) const noexcept {
    const double* flag = columns_ + f * stride_ + i;
    for (std::size_t l = 0; l < lanes; ++l)
      if (flag[l] != 0.0) return true;
    return false;
  }

  const sgp4* const* sat_ = nullptr;
  std::size_t count_ = 0, stride_ = 0;
  double* columns_ = nullptr;
};

DIPOLE_LANE_MATH_BEGIN

/// The block of sets i .. i + L - 1 of the grid (one with a deep-space set) at every time, on
/// deep_block, its deep-space constants gathered once; the lanes it declines through the
/// scalar path. Not inlined into the grid drivers: their near-Earth loop keeps its frame.
template <int L, sgp4_deep_block_fn<L> deep_block>
__attribute__((noinline)) void sgp4_grid_deep_block(const sgp4_batch_sets& sets, std::size_t i,
                                                    std::size_t times, const double* seconds_s,
                                                    const sgp4_batch_output& out) noexcept {
  constexpr auto N = static_cast<std::size_t>(L);
  const std::size_t n = sets.size();
  const sgp4* const* sat = sets.sets();
  const std::size_t rest = n - i < N ? n - i : N;  // the tail's constants are padded
  detail::sgp4::deep_space_lanes<N> deep;
  sgp4_batch_access::deep_constants(sat + i, rest, deep);
  for (std::size_t j = 0; j < times; ++j) {
    const std::size_t o = j * n + i;
    double t[N];
    for (std::size_t l = 0; l < N; ++l) t[l] = seconds_s[o + (l < rest ? l : rest - 1)] / 60.0;
    double r[3][N], v[3][N], failed[N];
    deep_block(sets.constants(i), sets.stride(), t, r, v, failed, &deep);
    for (std::size_t l = 0; l < rest; ++l) {
      if (failed[l] != 0.0) {
        sgp4_exact_pair(*sat[i + l], seconds_s[o + l], out, o + l);
        continue;
      }
      out.x_m[o + l] = r[0][l], out.y_m[o + l] = r[1][l], out.z_m[o + l] = r[2][l];
      out.vx_m_s[o + l] = v[0][l], out.vy_m_s[o + l] = v[1][l], out.vz_m_s[o + l] = v[2][l];
      out.error[o + l] = {};
    }
  }
}

/// Whether a lane of a near-Earth fast_block with a carry asks for the time to be redone.
template <std::size_t N>
DIPOLE_ALWAYS_INLINE inline bool grid_redo_asked(const double (&failed)[N]) noexcept {
  bool any = false;
  for (std::size_t l = 0; l < N; ++l) any = any || failed[l] == 2.0;
  return any;
}

/// sgp4_propagate_grid_fast with L lanes: for each block of L sets, every time in order (the
/// block's constants stay in the cache; three of each time's sines rotated from the previous
/// time's and Kepler's start predicted from its last root, detail::sgp4_fast::angle_carry);
/// the lanes the fast kernel declines through the scalar path, the blocks with a deep-space
/// set through sgp4_grid_deep_block.
template <int L, sgp4_deep_block_fn<L> deep_block = sgp4_deep_block<L>>
void sgp4_propagate_grid_fast_lanes(const sgp4_batch_sets& sets, std::size_t times,
                                    const double* seconds_s,
                                    const sgp4_batch_output& out) noexcept {
  constexpr auto N = static_cast<std::size_t>(L);
  const std::size_t n = sets.size();
  const sgp4* const* sat = sets.sets();
  for (std::size_t i = 0; i < n; i += N) {
    const std::size_t rest = n - i < N ? n - i : N;  // the tail's constants are padded
    if (sets.any_deep(i, rest)) {
      sgp4_grid_deep_block<L, deep_block>(sets, i, times, seconds_s, out);
      continue;
    }
    const bool any_fast = sets.any_fast(i, rest);
    // The block's angles from one time to the next: sines by rotation, full ones every
    // angle_carry::reseed times (and where an angle moved too far).
    detail::sgp4_fast::angle_carry<N> carry{};
    int rotated = 0;  // times since the last full sines
    for (std::size_t j = 0; j < times; ++j) {
      const std::size_t o = j * n + i;
      if (!any_fast) {  // refused at their epochs: the scalar path's errors
        for (std::size_t l = 0; l < rest; ++l)
          sgp4_exact_pair(*sat[i + l], seconds_s[o + l], out, o + l);
        continue;
      }
      double t[N];
      if (rest == N) {
        for (std::size_t l = 0; l < N; ++l) t[l] = seconds_s[o + l] / 60.0;  // as propagate_s
      } else {
        for (std::size_t l = 0; l < N; ++l) t[l] = seconds_s[o + (l < rest ? l : rest - 1)] / 60.0;
      }
      double r[3][N], v[3][N], failed[N];
      carry.rotate = carry.may_rotate(rotated);
      bool ok = sgp4_batch_access::fast_block<L>(sets.constants(i), sets.stride(), t, r, v, failed,
                                                 nullptr, &carry);
      if (!ok && carry.rotate && grid_redo_asked(failed)) {  // a lane's angle moved too far
        carry.rotate = false;
        ok = sgp4_batch_access::fast_block<L>(sets.constants(i), sets.stride(), t, r, v, failed,
                                              nullptr, &carry);
      }
      rotated = carry.rotate ? rotated + 1 : 1;
      if (ok && rest == N) {
        for (std::size_t l = 0; l < N; ++l) {
          out.x_m[o + l] = r[0][l], out.y_m[o + l] = r[1][l], out.z_m[o + l] = r[2][l];
          out.vx_m_s[o + l] = v[0][l], out.vy_m_s[o + l] = v[1][l], out.vz_m_s[o + l] = v[2][l];
          out.error[o + l] = {};
        }
        continue;
      }
      for (std::size_t l = 0; l < rest; ++l) {
        if (failed[l] != 0.0) {
          sgp4_exact_pair(*sat[i + l], seconds_s[o + l], out, o + l);
          continue;
        }
        out.x_m[o + l] = r[0][l], out.y_m[o + l] = r[1][l], out.z_m[o + l] = r[2][l];
        out.vx_m_s[o + l] = v[0][l], out.vy_m_s[o + l] = v[1][l], out.vz_m_s[o + l] = v[2][l];
        out.error[o + l] = {};
      }
    }
  }
}

DIPOLE_LANE_MATH_END

/// The lane count of the portable kernel and of each level's (what one kernel call computes).
inline constexpr int sgp4_batch_default_lanes = 4;
constexpr std::size_t sgp4_batch_lanes(simd_level level) noexcept {
  return level == simd_level::baseline ? std::size_t(sgp4_batch_default_lanes) : 8;
}

namespace detail {

#if DIPOLE_BATCH_MULTIVERSION
// The lane kernel recompiled for wider registers, as igrf_batch.hpp's: `flatten` inlines it so
// that all of it is generated for the target; AVX2 without FMA, AVX-512 (which implies FMA)
// with fp-contract=off, so that no level fuses a * b + c and every level rounds as the scalar
// path. The libm calls are the same functions at every level.
__attribute__((target("avx2"), flatten)) inline void sgp4_propagate_batch_avx2(
    std::size_t count, const dipole::sgp4* const* sat, const double* seconds_s,
    const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_lanes<8>(count, sat, seconds_s, out);
}
__attribute__((target("avx2,fma,avx512f,avx512cd,avx512vl,avx512dq,avx512bw"),
               optimize("fp-contract=off"), flatten)) inline void
sgp4_propagate_batch_avx512(std::size_t count, const dipole::sgp4* const* sat,
                            const double* seconds_s, const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_lanes<8>(count, sat, seconds_s, out);
}
// The exact kernel on one block at each level, for the fast drivers' blocks without a
// near-Earth lane: not inlined into them (they contract), compiled as the exact batch above.
__attribute__((target("avx2"), optimize("fp-contract=off"), flatten, noinline)) inline void
sgp4_exact_block_avx2(const dipole::sgp4* const* sat, const double* t_min,
                      const sgp4_batch_output& out, std::size_t first) noexcept {
  sgp4_batch_access::lanes<8>(sat, t_min, out, first);
}
__attribute__((target("avx2,fma,avx512f,avx512cd,avx512vl,avx512dq,avx512bw"),
               optimize("fp-contract=off"), flatten, noinline)) inline void
sgp4_exact_block_avx512(const dipole::sgp4* const* sat, const double* t_min,
                        const sgp4_batch_output& out, std::size_t first) noexcept {
  sgp4_batch_access::lanes<8>(sat, t_min, out, first);
}
#endif

// The fast kernel's versions, in the lane-math region (its options: see lane_math.hpp). It
// promises a bound, not equality: AVX2 and AVX-512 contract a * b + c into FMA
// (fp-contract=fast over the region's off; the bound in docs/sgp4.md holds either way). Their
// lanes that fall back (failures, the deep-space lanes handed over) call sgp4_exact_pair, which is not inlined: those
// stay the scalar path's.
DIPOLE_LANE_MATH_BEGIN
#if DIPOLE_BATCH_MULTIVERSION
// The blocks with deep-space lanes at each level: not inlined into the drivers (they
// contract), no contraction here (see sgp4_deep_block_fn).
__attribute__((target("avx2"), flatten, noinline)) inline bool sgp4_deep_block_avx2(
    const double* c, std::size_t stride, const double* t_min, double (&r)[3][8], double (&v)[3][8],
    double (&failed)[8], sgp4::deep_space_lanes<8>* deep) noexcept {
  return sgp4_batch_access::fast_block<8, true>(c, stride, t_min, r, v, failed, deep);
}
__attribute__((target("avx2,fma,avx512f,avx512cd,avx512vl,avx512dq,avx512bw"), flatten,
               noinline)) inline bool
sgp4_deep_block_avx512(const double* c, std::size_t stride, const double* t_min, double (&r)[3][8],
                       double (&v)[3][8], double (&failed)[8],
                       sgp4::deep_space_lanes<8>* deep) noexcept {
  return sgp4_batch_access::fast_block<8, true>(c, stride, t_min, r, v, failed, deep);
}
__attribute__((target("avx2,fma"), DIPOLE_LANE_MATH_CONTRACT, flatten)) inline void
sgp4_propagate_batch_fast_avx2(std::size_t count, const dipole::sgp4* const* sat,
                               const double* seconds_s, const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_fast_lanes<8, sgp4_exact_block_avx2, sgp4_deep_block_avx2>(count, sat,
                                                                                  seconds_s, out);
}
__attribute__((target("avx2,fma,avx512f,avx512cd,avx512vl,avx512dq,avx512bw"),
               DIPOLE_LANE_MATH_CONTRACT, flatten)) inline void
sgp4_propagate_batch_fast_avx512(std::size_t count, const dipole::sgp4* const* sat,
                                 const double* seconds_s, const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_fast_lanes<8, sgp4_exact_block_avx512, sgp4_deep_block_avx512>(
      count, sat, seconds_s, out);
}
__attribute__((target("avx2,fma"), DIPOLE_LANE_MATH_CONTRACT, flatten)) inline void
sgp4_propagate_grid_fast_avx2(const sgp4_batch_sets& sets, std::size_t times,
                              const double* seconds_s, const sgp4_batch_output& out) noexcept {
  sgp4_propagate_grid_fast_lanes<8, sgp4_deep_block_avx2>(sets, times, seconds_s, out);
}
__attribute__((target("avx2,fma,avx512f,avx512cd,avx512vl,avx512dq,avx512bw"),
               DIPOLE_LANE_MATH_CONTRACT, flatten)) inline void
sgp4_propagate_grid_fast_avx512(const sgp4_batch_sets& sets, std::size_t times,
                                const double* seconds_s, const sgp4_batch_output& out) noexcept {
  sgp4_propagate_grid_fast_lanes<8, sgp4_deep_block_avx512>(sets, times, seconds_s, out);
}
#endif
__attribute__((flatten)) inline void sgp4_propagate_batch_fast_baseline(
    std::size_t count, const dipole::sgp4* const* sat, const double* seconds_s,
    const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_fast_lanes<sgp4_batch_default_lanes>(count, sat, seconds_s, out);
}
__attribute__((flatten)) inline void sgp4_propagate_grid_fast_baseline(
    const sgp4_batch_sets& sets, std::size_t times, const double* seconds_s,
    const sgp4_batch_output& out) noexcept {
  sgp4_propagate_grid_fast_lanes<sgp4_batch_default_lanes>(sets, times, seconds_s, out);
}

DIPOLE_LANE_MATH_END

}  // namespace detail

/// Every set of `sets` at every time: entry j * n + i (n = sets.size(), time j outer) is set i
/// at seconds_s[j * n + i] seconds since its epoch, within the fast batch's bound of
/// sgp4::propagate_s (docs/sgp4.md), the errors the scalar path's; on the given level's
/// kernel. Returns false, and writes nothing, if simd_supports(level) is false.
inline bool sgp4_propagate_grid_fast_at(simd_level level, const sgp4_batch_sets& sets,
                                        std::size_t times, const double* seconds_s,
                                        const sgp4_batch_output& out) noexcept {
  if (!simd_supports(level)) return false;
  switch (level) {
#if DIPOLE_BATCH_MULTIVERSION
    case simd_level::avx512:
      detail::sgp4_propagate_grid_fast_avx512(sets, times, seconds_s, out);
      break;
    case simd_level::avx2:
      detail::sgp4_propagate_grid_fast_avx2(sets, times, seconds_s, out);
      break;
#endif
    default: detail::sgp4_propagate_grid_fast_baseline(sets, times, seconds_s, out); break;
  }
  return true;
}

/// sgp4_propagate_grid_fast_at on the widest level the processor runs.
inline void sgp4_propagate_grid_fast(const sgp4_batch_sets& sets, std::size_t times,
                                     const double* seconds_s,
                                     const sgp4_batch_output& out) noexcept {
  sgp4_propagate_grid_fast_at(simd_widest_level(), sets, times, seconds_s, out);
}

/// The fast batch on the given level's kernel: each state within 1e-7 km and 1e-10 km/s of
/// sgp4::propagate_s's (the bound: docs/sgp4.md), the errors the scalar path's. Returns false,
/// and writes nothing, if simd_supports(level) is false.
inline bool sgp4_propagate_batch_fast_at(simd_level level, std::size_t count,
                                         const sgp4* const* sat, const double* seconds_s,
                                         const sgp4_batch_output& out) noexcept {
  if (!simd_supports(level)) return false;
  switch (level) {
#if DIPOLE_BATCH_MULTIVERSION
    case simd_level::avx512:
      detail::sgp4_propagate_batch_fast_avx512(count, sat, seconds_s, out);
      break;
    case simd_level::avx2:
      detail::sgp4_propagate_batch_fast_avx2(count, sat, seconds_s, out);
      break;
#endif
    default: detail::sgp4_propagate_batch_fast_baseline(count, sat, seconds_s, out); break;
  }
  return true;
}

/// sgp4_propagate_batch_fast_at on the widest level the processor runs.
inline void sgp4_propagate_batch_fast(std::size_t count, const sgp4* const* sat,
                                      const double* seconds_s,
                                      const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_fast_at(simd_widest_level(), count, sat, seconds_s, out);
}

/// The batch on the given level's kernel (for tests and benchmarks of each level). Returns
/// false, and writes nothing, if simd_supports(level) is false.
inline bool sgp4_propagate_batch_at(simd_level level, std::size_t count, const sgp4* const* sat,
                                    const double* seconds_s,
                                    const sgp4_batch_output& out) noexcept {
  if (!simd_supports(level)) return false;
  switch (level) {
#if DIPOLE_BATCH_MULTIVERSION
    case simd_level::avx512: detail::sgp4_propagate_batch_avx512(count, sat, seconds_s, out); break;
    case simd_level::avx2: detail::sgp4_propagate_batch_avx2(count, sat, seconds_s, out); break;
#endif
    default:
      sgp4_propagate_batch_lanes<sgp4_batch_default_lanes>(count, sat, seconds_s, out);
      break;
  }
  return true;
}

/// count (element set, time) pairs: entry k is sat[k] at seconds_s[k] seconds since its epoch,
/// bit for bit sat[k]->propagate_s(seconds_s[k]), on the widest level the processor runs.
inline void sgp4_propagate_batch(std::size_t count, const sgp4* const* sat, const double* seconds_s,
                                 const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_at(simd_widest_level(), count, sat, seconds_s, out);
}

}  // namespace dipole
