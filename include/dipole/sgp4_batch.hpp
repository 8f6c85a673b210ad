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

#include "dipole/simd_level.hpp"
#include "dipole/sgp4.hpp"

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
      inc[l] = ds::inclination_functions_at(std::sin(m[l].inclination),
                                            std::cos(m[l].inclination), s.gravity_.j3_over_j2());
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
      sin_u[l] = semi_major_axis_er[l] / radius_er[l] *
                 (sin_epw[l] - a_yN[l] - a_xN[l] * e_sin_E_over);
      cos_u[l] = semi_major_axis_er[l] / radius_er[l] *
                 (cos_epw[l] - a_xN[l] + a_yN[l] * e_sin_E_over);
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
      argument_of_latitude_k[l] =
          w[l] - 0.25 * k2_over_p_sq * inc[l].seven_cos2_minus_1 * sin_2u;
      node_k[l] = m[l].node + 1.5 * k2_over_p_sq * inc[l].cos_i * sin_2u;
      inclination_k[l] =
          m[l].inclination + 1.5 * k2_over_p_sq * inc[l].cos_i * inc[l].sin_i * cos_2u;
      radial_velocity_k[l] = radial_velocity[l] - mean_motion[l] * k2_over_p *
                                                      inc[l].one_minus_cos2 * sin_2u /
                                                      k.ke_er15_per_min;
      transverse_velocity_k[l] =
          transverse_velocity[l] +
          mean_motion[l] * k2_over_p *
              (inc[l].one_minus_cos2 * cos_2u + 1.5 * inc[l].three_cos2_minus_1) /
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
sgp4_propagate_batch_avx512(std::size_t count, const dipole::sgp4* const* sat, const double* seconds_s,
                            const sgp4_batch_output& out) noexcept {
  sgp4_propagate_batch_lanes<8>(count, sat, seconds_s, out);
}
#endif

}  // namespace detail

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
