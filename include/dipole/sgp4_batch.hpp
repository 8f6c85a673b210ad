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
#include "dipole/sgp4.hpp"
#include "dipole/simd_level.hpp"

namespace dipole {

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
    for (std::size_t l = 0; l < N; ++l)
      semi_major_axis_er[l] =
          live[l] ? std::pow(sat[l]->gravity_.ke_er15_per_min / mean_motion[l], 2.0 / 3.0) *
                        axis_factor[l] * axis_factor[l]
                  : 1.0;
    for (std::size_t l = 0; l < N; ++l)
      if (live[l])
        mean_motion[l] = sat[l]->gravity_.ke_er15_per_min / std::pow(semi_major_axis_er[l], 1.5);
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

  /// The fast kernel: lanes l = 0..L-1 as lanes<L>, near-Earth sets only, with the libm calls
  /// replaced by detail::lane_math (sin/cos, atan2, the reductions to one turn), a * sqrt(a)
  /// for pow(a, 1.5) and the set's own (ke / n0'')^(2/3); everything else as lanes<L>. Every
  /// loop is branch-free, so that it vectorises. Returns false, writing nothing, if a lane is
  /// deep-space, refused at its epoch, fails (any SGP4 error) or is not finite: the caller
  /// then runs lanes<L>, which gives those lanes the scalar path's errors.
  template <int L>
  static bool fast_lanes(const sgp4* const* sat, const double* t_min, const sgp4_batch_output& out,
                         std::size_t first) noexcept;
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

DIPOLE_LANE_MATH_BEGIN

template <int L>
bool sgp4_batch_access::fast_lanes(const sgp4* const* sat, const double* t_min,
                                   const sgp4_batch_output& out, std::size_t first) noexcept {
  namespace lm = detail::lane_math;
  constexpr auto N = static_cast<std::size_t>(L);
  for (std::size_t l = 0; l < N; ++l)
    if (sat[l]->deep_space_ || !sat[l]->initial_error_.ok()) return false;
  // The constants, gathered once into lane arrays.
  double t[N], e0[N], i0[N], node0[N], w0[N], M0[N], bstar[N], n0[N], Mdot[N], wdot[N], nodedot[N],
      node_t2[N], C1[N], C4[N], C5[N], D2[N], D3[N], D4[N], eta[N], wrate[N], Mscale[N], eta3[N],
      sinM0[N], L2[N], L3[N], L4[N], L5[N], trunc[N], a_nodrag[N], ke[N], j2[N], Re_m[N];
  double inc_sin[N], inc_cos[N], inc_3c2m1[N], inc_1mc2[N], inc_7c2m1[N], inc_ay[N], inc_l[N];
  for (std::size_t l = 0; l < N; ++l) {
    const sgp4& s = *sat[l];
    t[l] = t_min[l];
    e0[l] = s.eccentricity0_, i0[l] = s.inclination0_, node0[l] = s.node0_;
    w0[l] = s.arg_perigee0_, M0[l] = s.mean_anomaly0_, bstar[l] = s.bstar_;
    n0[l] = s.mean_motion_unkozai_rad_min_;
    Mdot[l] = s.rates_.mean_anomaly, wdot[l] = s.rates_.arg_perigee, nodedot[l] = s.rates_.node;
    const detail::sgp4::drag_coefficients& d = s.drag_;
    node_t2[l] = d.node_t2, C1[l] = d.C1, C4[l] = d.C4, C5[l] = d.C5;
    D2[l] = d.D2, D3[l] = d.D3, D4[l] = d.D4, eta[l] = d.eta, wrate[l] = d.arg_perigee_rate;
    Mscale[l] = d.mean_anomaly_scale, eta3[l] = d.epoch_eta_cos_m_cubed, sinM0[l] = d.sin_m0;
    L2[l] = d.mean_longitude_t2, L3[l] = d.mean_longitude_t3, L4[l] = d.mean_longitude_t4;
    L5[l] = d.mean_longitude_t5, trunc[l] = d.truncated ? 0.0 : 1.0;
    a_nodrag[l] = s.axis_without_drag_er_;
    ke[l] = s.gravity_.ke_er15_per_min, j2[l] = s.gravity_.j2;
    Re_m[l] = s.gravity_.earth_radius_km * 1000.0;
    const detail::sgp4::inclination_functions& f = s.epoch_inclination_;
    inc_sin[l] = f.sin_i, inc_cos[l] = f.cos_i, inc_3c2m1[l] = f.three_cos2_minus_1;
    inc_1mc2[l] = f.one_minus_cos2, inc_7c2m1[l] = f.seven_cos2_minus_1;
    inc_ay[l] = f.long_period_ay, inc_l[l] = f.long_period_l;
  }
  // Secular gravity and drag, down to the long-period periodics (as lanes<L>; the drag terms of
  // perigees below 220 km multiplied by 0 rather than skipped). Conditions combine with | (not
  // ||) and the selects take computed values: no branch in a loop.
  double e[N], incl[N], node[N], argp[N], M[N], a[N], n[N], bad[N];
  for (std::size_t l = 0; l < N; ++l) {
    const double tl = t[l], t2 = tl * tl, t3 = t2 * tl, t4 = t3 * tl;
    const double Mdf = M0[l] + Mdot[l] * tl;
    const double wdf = w0[l] + wdot[l] * tl;
    node[l] = node0[l] + nodedot[l] * tl + node_t2[l] * t2;
    double s_M, c_M;
    lm::sincos(Mdf, s_M, c_M);
    const double eta_cos_m = 1.0 + eta[l] * c_M;
    const double delta =
        trunc[l] * (wrate[l] * tl + Mscale[l] * (eta_cos_m * eta_cos_m * eta_cos_m - eta3[l]));
    const double Mp = Mdf + delta;
    argp[l] = wdf - delta;
    const double af = 1.0 - C1[l] * tl - trunc[l] * (D2[l] * t2 + D3[l] * t3 + D4[l] * t4);
    double s_Mp, c_Mp;
    lm::sincos(Mp, s_Mp, c_Mp);
    const double edrop = bstar[l] * C4[l] * tl + trunc[l] * bstar[l] * C5[l] * (s_Mp - sinM0[l]);
    const double ml_drag = L2[l] * t2 + trunc[l] * (L3[l] * t3 + t4 * (L4[l] + tl * L5[l]));
    a[l] = a_nodrag[l] * af * af;
    n[l] = ke[l] / (a[l] * lm::sqrt_positive(a[l]));
    double ecc = e0[l] - edrop;
    bad[l] = ((ecc >= 1.0) | (ecc < -0.001) | !(a[l] > 0.0)) ? 1.0 : 0.0;
    ecc = ecc < 1.0e-6 ? 1.0e-6 : ecc;
    e[l] = ecc;
    incl[l] = i0[l];
    M[l] = Mp + n0[l] * ml_drag;
  }
  // Long-period periodics (J3), the reductions to one turn and Kepler's equation.
  double axn[N], ayn[N], U[N], epw[N], s_epw[N], c_epw[N], live[N];
  for (std::size_t l = 0; l < N; ++l) {
    const double mean_longitude = M[l] + argp[l] + node[l];
    node[l] = lm::reduce_turn(node[l]);
    argp[l] = lm::reduce_turn(argp[l]);
    M[l] = lm::reduce_turn(lm::reduce_turn(mean_longitude) - argp[l] - node[l]);
    double s_w, c_w;
    lm::sincos(argp[l], s_w, c_w);
    axn[l] = e[l] * c_w;
    const double inv_a_beta_sq = 1.0 / (a[l] * (1.0 - e[l] * e[l]));
    ayn[l] = e[l] * s_w + inv_a_beta_sq * inc_ay[l];
    const double mean_longitude_lp = M[l] + argp[l] + node[l] + inv_a_beta_sq * inc_l[l] * axn[l];
    U[l] = lm::reduce_turn(mean_longitude_lp - node[l]);
    epw[l] = U[l];
    s_epw[l] = c_epw[l] = 0.0;
    live[l] = 1.0;
  }
  for (int iteration = 0; iteration < 10; ++iteration) {
    double any = 0.0;
    for (std::size_t l = 0; l < N; ++l) {
      double s_e, c_e;
      lm::sincos(epw[l], s_e, c_e);
      const bool on = live[l] != 0.0;
      s_epw[l] = on ? s_e : s_epw[l];
      c_epw[l] = on ? c_e : c_epw[l];
      double step = 1.0 - c_e * axn[l] - s_e * ayn[l];
      step = (U[l] - ayn[l] * c_e + axn[l] * s_e - epw[l]) / step;
      step = step >= 0.95 ? 0.95 : step;  // |step| limited to 0.95
      step = step <= -0.95 ? -0.95 : step;
      epw[l] = on ? epw[l] + step : epw[l];
      const bool done = std::fabs(step) < 1.0e-12;
      live[l] = (on & !done) ? 1.0 : 0.0;
      any += live[l];
    }
    if (any == 0.0) break;
  }
  // The osculating quantities, the short-period periodics (J2), the unit vectors, the state.
  double r[3][N], v[3][N];
  for (std::size_t l = 0; l < N; ++l) {
    const double e_cos_E = axn[l] * c_epw[l] + ayn[l] * s_epw[l];
    const double e_sin_E = axn[l] * s_epw[l] - ayn[l] * c_epw[l];
    const double e_L_sq = axn[l] * axn[l] + ayn[l] * ayn[l];
    const double p_L = a[l] * (1.0 - e_L_sq);
    const double radius = a[l] * (1.0 - e_cos_E);
    const double rdot = lm::sqrt_positive(a[l]) * e_sin_E / radius;
    const double rfdot = lm::sqrt_positive(p_L) / radius;
    const double beta_L = lm::sqrt_positive(1.0 - e_L_sq);
    const double e_sin_E_over = e_sin_E / (1.0 + beta_L);
    const double sin_u = a[l] / radius * (s_epw[l] - ayn[l] - axn[l] * e_sin_E_over);
    const double cos_u = a[l] / radius * (c_epw[l] - axn[l] + ayn[l] * e_sin_E_over);
    const double u = lm::atan2(sin_u, cos_u);
    const double sin_2u = (cos_u + cos_u) * sin_u;
    const double cos_2u = 1.0 - 2.0 * sin_u * sin_u;
    const double inv_p = 1.0 / p_L;
    const double k2_over_p = 0.5 * j2[l] * inv_p;
    const double k2_over_p_sq = k2_over_p * inv_p;
    const double radius_k = radius * (1.0 - 1.5 * k2_over_p_sq * beta_L * inc_3c2m1[l]) +
                            0.5 * k2_over_p * inc_1mc2[l] * cos_2u;
    const double u_k = u - 0.25 * k2_over_p_sq * inc_7c2m1[l] * sin_2u;
    const double node_k = node[l] + 1.5 * k2_over_p_sq * inc_cos[l] * sin_2u;
    const double incl_k = incl[l] + 1.5 * k2_over_p_sq * inc_cos[l] * inc_sin[l] * cos_2u;
    const double rdot_k = rdot - n[l] * k2_over_p * inc_1mc2[l] * sin_2u / ke[l];
    const double rfdot_k =
        rfdot + n[l] * k2_over_p * (inc_1mc2[l] * cos_2u + 1.5 * inc_3c2m1[l]) / ke[l];
    double s_uk, c_uk, s_node, c_node, s_ik, c_ik;
    lm::sincos(u_k, s_uk, c_uk);
    lm::sincos(node_k, s_node, c_node);
    lm::sincos(incl_k, s_ik, c_ik);
    const double m_x = -s_node * c_ik;
    const double m_y = c_node * c_ik;
    const double Ux = m_x * s_uk + c_node * c_uk, Uy = m_y * s_uk + s_node * c_uk, Uz = s_ik * s_uk;
    const double Vx = m_x * c_uk - c_node * s_uk, Vy = m_y * c_uk - s_node * s_uk, Vz = s_ik * c_uk;
    const double r_m = radius_k * Re_m[l];
    const double speed = Re_m[l] * ke[l] / 60.0;
    r[0][l] = r_m * Ux, r[1][l] = r_m * Uy, r[2][l] = r_m * Uz;
    v[0][l] = speed * (rdot_k * Ux + rfdot_k * Vx);
    v[1][l] = speed * (rdot_k * Uy + rfdot_k * Vy);
    v[2][l] = speed * (rdot_k * Uz + rfdot_k * Vz);
    const double sum = r[0][l] + r[1][l] + r[2][l] + v[0][l] + v[1][l] + v[2][l];
    bad[l] = ((bad[l] != 0.0) | (p_L < 0.0) | (radius_k < 1.0) | (sum - sum != 0.0)) ? 1.0 : 0.0;
  }
  double any_bad = 0.0;
  for (std::size_t l = 0; l < N; ++l) any_bad += bad[l];
  if (any_bad != 0.0) return false;
  for (std::size_t l = 0; l < N; ++l) {
    const std::size_t o = first + l;
    out.x_m[o] = r[0][l], out.y_m[o] = r[1][l], out.z_m[o] = r[2][l];
    out.vx_m_s[o] = v[0][l], out.vy_m_s[o] = v[1][l], out.vz_m_s[o] = v[2][l];
    out.error[o] = {};
  }
  return true;
}

/// sgp4_propagate_batch_lanes with the fast kernel (sgp4_batch_access::fast_lanes) for the
/// blocks of L near-Earth pairs that propagate, the exact kernel for the other blocks.
template <int L>
void sgp4_propagate_batch_fast_lanes(std::size_t count, const sgp4* const* sat,
                                     const double* seconds_s,
                                     const sgp4_batch_output& out) noexcept {
  constexpr auto N = static_cast<std::size_t>(L);
  double t[N];
  std::size_t k = 0;
  for (; k + N <= count; k += N) {
    for (std::size_t l = 0; l < N; ++l) t[l] = seconds_s[k + l] / 60.0;
    if (!sgp4_batch_access::fast_lanes<L>(sat + k, t, out, k))
      sgp4_batch_access::lanes<L>(sat + k, t, out, k);
  }
  if (k == count) return;
  const std::size_t rest = count - k;
  const sgp4* s[N];
  double x[N], y[N], z[N], vx[N], vy[N], vz[N];
  sgp4_error e[N];
  for (std::size_t l = 0; l < N; ++l) {
    const std::size_t from = l < rest ? k + l : k;
    s[l] = sat[from];
    t[l] = seconds_s[from] / 60.0;
  }
  const sgp4_batch_output tail{x, y, z, vx, vy, vz, e};
  if (!sgp4_batch_access::fast_lanes<L>(s, t, tail, 0)) sgp4_batch_access::lanes<L>(s, t, tail, 0);
  for (std::size_t l = 0; l < rest; ++l) {
    out.x_m[k + l] = x[l], out.y_m[k + l] = y[l], out.z_m[k + l] = z[l];
    out.vx_m_s[k + l] = vx[l], out.vy_m_s[k + l] = vy[l], out.vz_m_s[k + l] = vz[l];
    out.error[k + l] = e[l];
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
#endif

// The fast kernel's versions, in the lane-math region (its options: see lane_math.hpp). It
// promises a bound, not equality, but its blocks that fall back to the exact kernel (deep
// space, failures) stay exact: no contraction here either.
DIPOLE_LANE_MATH_BEGIN
#if DIPOLE_BATCH_MULTIVERSION
__attribute__((target("avx2"), flatten)) inline void sgp4_propagate_batch_fast_avx2(
    std::size_t count, const dipole::sgp4* const* sat, const double* seconds_s,
    const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_fast_lanes<8>(count, sat, seconds_s, out);
}
__attribute__((target("avx2,fma,avx512f,avx512cd,avx512vl,avx512dq,avx512bw"), flatten)) inline void
sgp4_propagate_batch_fast_avx512(std::size_t count, const dipole::sgp4* const* sat,
                                 const double* seconds_s, const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_fast_lanes<8>(count, sat, seconds_s, out);
}
#endif
__attribute__((flatten)) inline void sgp4_propagate_batch_fast_baseline(
    std::size_t count, const dipole::sgp4* const* sat, const double* seconds_s,
    const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_fast_lanes<sgp4_batch_default_lanes>(count, sat, seconds_s, out);
}

DIPOLE_LANE_MATH_END

}  // namespace detail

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
