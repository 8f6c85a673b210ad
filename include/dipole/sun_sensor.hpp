#pragma once
// What a Sun sensor reads: the Sun's direction from the spacecraft in body axes, with noise, and
// whether the Sun is seen (the Earth's conical shadow, earth_shadow.hpp). The Sun is
// sun_direction.hpp's (apparent, GCRF), the direction taken from the spacecraft (parallax
// included), the attitude attitude.hpp's C_BN.
//
// Noise: u_meas = (u_B + sigma n) / |u_B + sigma n|, n ~ N(0, I_3), so sigma [rad] per axis
// across the line of sight to first order (the component along it only rescales). n of sample k
// is random.hpp's standard_normal(seed, sun_sensor_stream, k, axis): reproducible, and
// independent of a magnetometer's draws (streams 2 id and 2 id + 1; ids below 2^31 - 1).
// In the umbra (lit fraction 0) the sensor reads nothing: u_meas is NaN. In the penumbra it reads
// the disc's centre (the centroid's shift, at most the Sun's 4.7 mrad radius, is not modelled).

#include <cstdint>
#include <limits>

#include "dipole/attitude.hpp"
#include "dipole/earth_shadow.hpp"
#include "dipole/random.hpp"
#include "dipole/sun_direction.hpp"
#include "dipole/trajectory_field.hpp"

namespace dipole {

/// The random stream of the Sun sensor's noise.
inline constexpr std::uint32_t sun_sensor_stream = 0xFFFFFFFFu;

/// A Sun sensor reading: the unit vector to the Sun in body axes (NaN in the umbra or when the
/// geometry is undefined) and the lit fraction of the Sun's disc (conical shadow; NaN undefined).
template <class S>
struct sun_sensor_reading {
  Vector3<S> u_B;
  S lit_fraction;
};

/// The reading at sample k, for the attitude C_BN, the Sun `sun` and the spacecraft at r_N [m]
/// (GCRF), with noise sigma_rad (>= 0; 0: the exact direction) from `seed`.
template <class S>
sun_sensor_reading<S> read_sun_sensor(const Matrix3<S>& dcm_BN, const sun_position<S>& sun,
                                      const Vector3<S>& r_N, const S& sigma_rad, std::uint64_t seed,
                                      std::uint64_t k) noexcept {
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const illumination<S> lit = conical_shadow<S>(r_N, sun.r_N_m());
  if (!(lit.lit_fraction > S(0))) return {Vector3<S>::Constant(nan), lit.lit_fraction};
  Vector3<S> u = dcm_BN * sun_direction_from(sun, r_N);
  if (sigma_rad > S(0)) {
    for (std::uint32_t axis = 0; axis < 3; ++axis)
      u[int(axis)] += sigma_rad * static_cast<S>(standard_normal(seed, sun_sensor_stream, k, axis));
    u.normalize();
  }
  return {u, lit.lit_fraction};
}

/// The reading along a trajectory: from a sample of trajectory_field.hpp (its ITRF state),
/// the sample's UTC and Earth orientation (for the GCRF state and the Sun's TT), the attitude at
/// t_s [s, its own time axis]. NaN where the instant or the attitude cannot be had.
template <class S, class Time>
sun_sensor_reading<S> sun_sensor_along_trajectory(const trajectory_field_sample<S>& f,
                                                  const Time& utc, double t_s,
                                                  const attitude_source<S>& attitude,
                                                  const earth_orientation_inputs& eo,
                                                  const S& sigma_rad, std::uint64_t seed,
                                                  std::uint64_t k) noexcept {
  const S nan = std::numeric_limits<S>::quiet_NaN();
  auto none = [nan] { return sun_sensor_reading<S>{Vector3<S>::Constant(nan), nan}; };
  if (!f.ok()) return none();
  const sample_instant when = detail::instant_of(utc, eo);
  if (!when.ok()) return none();
  const earth_frame<S> ef = earth_frame_at<S>(when.tt, when.ut1, when.pm, when.dxy);
  const Vector3<S> r_N = ef.position_gcrf(f.r_itrf_m);
  const Vector3<S> v_N = ef.velocity_gcrf(f.r_itrf_m, f.v_itrf_m_s);
  const attitude_result<S> a = attitude.at(S(t_s), r_N, v_N);
  if (!a.ok()) return none();
  return read_sun_sensor<S>(a.value.dcm_BN, sun_position_gcrf<S>(when.tt), r_N, sigma_rad, seed, k);
}

}  // namespace dipole
