// The attitude, random, magnetometer, Sun, shadow, attitude-determination and filter headers under flight-software rules: built with
// -fno-exceptions -fno-rtti and EIGEN_NO_IO (STYLE.md point 10), no <iostream>, and the
// per-sample calls noexcept (checked with std::declval arguments).
#include <utility>

#include "dipole/attitude.hpp"
#include "dipole/attitude_from_vectors.hpp"
#include "dipole/attitude_mekf.hpp"
#include "dipole/earth_shadow.hpp"
#include "dipole/magnetometer.hpp"
#include "dipole/magnetometer_calibration.hpp"
#include "dipole/random.hpp"
#include "dipole/sun_direction.hpp"

#include "flight_rules_check.hpp"  // last: checks what the headers above pulled in

namespace {
using dipole::Vector3;
template <class S>
void check_noexcept() {
  static_assert(noexcept(dipole::standard_normal(1u, 0u, 2u, 3u)));
  static_assert(noexcept(dipole::deterministic_exp(-1.0)));
  static_assert(
      noexcept(dipole::make_magnetometer<S>(std::declval<dipole::magnetometer_params<S>>())));
  static_assert(noexcept(std::declval<const dipole::magnetometer<S>&>().measure_S(
      std::declval<const Vector3<S>&>(), std::declval<const dipole::magnetometer_drift&>())));
  static_assert(noexcept(std::declval<const dipole::magnetometer<S>&>().drift_at(5u)));
  static_assert(noexcept(
      std::declval<dipole::magnetometer_run<S>&>().next(std::declval<const Vector3<S>&>())));
  static_assert(
      noexcept(dipole::calibrate_twostep<S>(std::declval<const dipole::calibration_readings<S>&>(),
                                            std::declval<const dipole::twostep_options<S>&>())));
  static_assert(noexcept(dipole::calibrate_ellipsoid_fit<S>(
      std::declval<const dipole::calibration_readings<S>&>(), S(0))));
  static_assert(noexcept(std::declval<dipole::calibration_filter<S>&>().update(
      std::declval<const Vector3<S>&>(), S(0))));
  static_assert(noexcept(std::declval<const dipole::calibration_filter<S>&>().estimate()));
  static_assert(noexcept(dipole::make_attitude_series<S>(nullptr, 0)));
  static_assert(noexcept(std::declval<const dipole::attitude_series<S>&>().at(S(0))));
  static_assert(noexcept(std::declval<const dipole::attitude_source<S>&>().at(
      S(0), std::declval<const Vector3<S>&>(), std::declval<const Vector3<S>&>())));
  static_assert(noexcept(dipole::field_rate_B(std::declval<const dipole::attitude_sample<S>&>(),
                                              std::declval<const Vector3<S>&>(),
                                              std::declval<const Vector3<S>&>())));
  static_assert(noexcept(dipole::sun_position_gcrf<S>(std::declval<const dipole::tai_instant&>())));
  static_assert(noexcept(dipole::conical_shadow<S>(std::declval<const Vector3<S>&>(),
                                                   std::declval<const Vector3<S>&>())));
  static_assert(noexcept(dipole::cylindrical_shadow<S>(std::declval<const Vector3<S>&>(),
                                                       std::declval<const Vector3<S>&>())));
  using obs = dipole::vector_observation<S>;
  static_assert(noexcept(dipole::triad(std::declval<const obs&>(), std::declval<const obs&>())));
  static_assert(noexcept(dipole::q_method(std::declval<const obs*>(), std::size_t(2))));
  static_assert(noexcept(dipole::quest(std::declval<const obs*>(), std::size_t(2))));
  static_assert(noexcept(dipole::make_attitude_mekf<S>(
      std::declval<const Eigen::Quaternion<S>&>(), std::declval<const Vector3<S>&>(),
      std::declval<const dipole::Matrix6<S>&>(), std::declval<const dipole::gyro_noise<S>&>())));
  static_assert(noexcept(std::declval<dipole::attitude_mekf<S>&>().propagate(
      std::declval<const Vector3<S>&>(), S(1))));
  static_assert(noexcept(std::declval<dipole::attitude_mekf<S>&>().update_vector(
      std::declval<const Vector3<S>&>(), std::declval<const Vector3<S>&>(), S(1))));
}
}  // namespace

int main() {
  check_noexcept<float>();
  check_noexcept<double>();
  dipole::magnetometer_params<float> p;
  p.noise_density_T_rtHz = 1e-9f;
  p.lsb_T = 1e-8f;
  const auto m = dipole::make_magnetometer<float>(p);
  dipole::magnetometer_run<float> run(m.value, 10);
  const Vector3<float> out = run.next(Vector3<float>(2e-5f, 0, -1e-5f));
  const auto a = dipole::attitude_source<double>::orbit_aligned().at(
      0.0, Vector3<double>(7e6, 0, 0), Vector3<double>(0, 7.5e3, 0));
  const dipole::vector_observation<float> obs[2] = {
      {Vector3<float>(1, 0, 0), Vector3<float>(0, 1, 0), 1e-3f},
      {Vector3<float>(0, 0, 1), Vector3<float>(0, 0, 1), 1e-3f}};
  const auto q = dipole::quest(obs);
  const auto sun = dipole::sun_position_gcrf<float>(dipole::tai_instant{1'500'000'000, 0});
  return m.ok() && out.allFinite() && a.ok() && q.ok() && sun.u_N.allFinite() ? 0 : 1;
}
