// The field in body axes (include/dipole/body_field.hpp) against its definition, from the
// library's GCRF and orbit-frame samples and the attitude: B_B = C_BN B_N, dB_B/dt = C_BN dB_N/dt
// - omega_BN_B x B_B, and the orbit-aligned body as the orbit frame. The GCRF sample itself is
// tested against ERFA and GeographicLib elsewhere (test_dipole_track).
#include <cmath>
#include <memory>

#include "dipole/body_field.hpp"
#include "dipole/trajectory_models.hpp"
#include "support/catch.hpp"

namespace {

using dipole::Vector3;

const dipole::julian_date utc{2460800.5, 0.3125};
const Vector3<double> r_gcrf(6.5e6, 1.2e6, 2.1e6);
const Vector3<double> v_gcrf(-1.5e3, 6.9e3, 2.4e3);

}  // namespace

TEST_CASE("An inertial body: the GCRF field and rate turned by C_BN, bit for bit") {
  const dipole::trajectory_dipole_model<double> model;
  const auto q = dipole::make_inertial_attitude<double>(0.8, 0.2, -0.4, 0.4);
  REQUIRE(q.ok());
  const auto f = dipole::field_along_trajectory_B<double>(
      model, utc, 10.0, r_gcrf, v_gcrf, dipole::state_frame::gcrf, q.value, true, {});
  const auto n = dipole::field_along_trajectory<double>(
      model, utc, r_gcrf, v_gcrf, dipole::state_frame::gcrf, dipole::field_frame::gcrf, true, {});
  REQUIRE(f.ok());
  const auto a = q.value.at(10.0, r_gcrf, v_gcrf).value;
  const Vector3<double> B_B = a.dcm_BN * n.B_T;
  // omega = 0 for an inertial attitude: the body sees dB_N/dt turned, nothing more.
  const Vector3<double> dB_B = a.dcm_BN * n.dB_dt_T_s;
  for (int i = 0; i < 3; ++i) {
    CHECK(f.B_T[i] == B_B[i]);
    CHECK(f.dB_dt_T_s[i] == dB_B[i]);
  }
  CHECK(f.r_itrf_m == n.r_itrf_m);  // the rest of the sample as field_along_trajectory's
}

TEST_CASE("A turning body adds -omega x B_B to the turned rate") {
  const dipole::trajectory_dipole_model<double> model;
  // Two samples a quarter turn about z apart over 100 s: omega = (0, 0, pi/200) rad/s.
  const double c = std::sqrt(0.5);
  const dipole::quaternion_sample<double> knots[] = {{0.0, 1.0, 0.0, 0.0, 0.0},
                                                     {100.0, c, 0.0, 0.0, c}};
  const auto series = dipole::make_attitude_series<double>(knots, 2);
  REQUIRE(series.ok());
  const auto source = dipole::attitude_source<double>::from_series(series.value);
  const auto f = dipole::field_along_trajectory_B<double>(
      model, utc, 50.0, r_gcrf, v_gcrf, dipole::state_frame::gcrf, source, true, {});
  const auto n = dipole::field_along_trajectory<double>(
      model, utc, r_gcrf, v_gcrf, dipole::state_frame::gcrf, dipole::field_frame::gcrf, true, {});
  REQUIRE(f.ok());
  const auto a = source.at(50.0, r_gcrf, v_gcrf).value;
  // |omega| = (the quarter turn's angle) / 100 s: the knots' sqrt(0.5) rounds (eps/2), and the
  // angle from its half-angle cosine cos(pi/8) grows that by 1/sin(pi/8) = 2.6: 64 eps covers it.
  const double w = 3.141592653589793 / 200.0;
  REQUIRE(std::abs(a.omega_BN_B.norm() - w) <= 64 * 2.220446049250313e-16 * w);
  const Vector3<double> B_B = a.dcm_BN * n.B_T;
  const Vector3<double> dB_B = a.dcm_BN * n.dB_dt_T_s - a.omega_BN_B.cross(B_B);
  for (int i = 0; i < 3; ++i) {
    CHECK(f.B_T[i] == B_B[i]);
    CHECK(f.dB_dt_T_s[i] == dB_B[i]);
  }
  // Outside the series' span there is no attitude: an error, and no numbers.
  const auto outside = dipole::field_along_trajectory_B<double>(
      model, utc, 150.0, r_gcrf, v_gcrf, dipole::state_frame::gcrf, source, false, {});
  CHECK(outside.error.problem == dipole::trajectory_field_problem::attitude_not_available);
  CHECK(std::isnan(outside.B_T[0]));
}

TEST_CASE("An orbit-aligned body is the orbit frame") {
  const dipole::trajectory_dipole_model<double> model;
  const auto source = dipole::attitude_source<double>::orbit_aligned();
  const auto f = dipole::field_along_trajectory_B<double>(
      model, utc, 0.0, r_gcrf, v_gcrf, dipole::state_frame::gcrf, source, true, {});
  const auto o = dipole::field_along_trajectory<double>(
      model, utc, r_gcrf, v_gcrf, dipole::state_frame::gcrf, dipole::field_frame::orbit, true, {});
  REQUIRE(f.ok());
  for (int i = 0; i < 3; ++i) {
    CHECK(f.B_T[i] == o.B_T[i]);
    CHECK(f.dB_dt_T_s[i] == o.dB_dt_T_s[i]);
  }
}
