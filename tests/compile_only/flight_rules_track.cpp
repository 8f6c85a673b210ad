// The trajectory-field headers under flight-software rules: built with -fno-exceptions
// -fno-rtti and EIGEN_NO_IO (docs/style.md); the build fails if any of them pulls in
// <iostream>. Both model adapters are instantiated, in float and double; so are the body-frame
// field, the NED evaluator and dipole-csv's rows, with their per-sample calls noexcept.
#include <utility>

#include "dipole/body_field.hpp"
#include "dipole/ned_field.hpp"
#include "dipole/orbit_rows.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_models.hpp"

#include "flight_rules_check.hpp"  // last: checks what the headers above pulled in

namespace {
const dipole::igrf_series<double> series(13);  // 250 KB: static storage, built once
dipole::ned_field_evaluator evaluator(series, dipole::ned_kind::geodetic);  // 76 KB: static

static_assert(noexcept(std::declval<dipole::ned_field_evaluator&>().field_NED_years(
    0, nullptr, nullptr, nullptr, nullptr, nullptr)));
static_assert(noexcept(std::declval<const dipole::ned_field_evaluator&>().derivatives(0, 0, 0)));
static_assert(noexcept(std::declval<const dipole::dipole_rows&>().fill(0.0, nullptr)));
static_assert(noexcept(std::declval<const dipole::run_rows&>().fill(0, 0, nullptr, 0)));
}  // namespace

int main() {
  const auto utc = dipole::utc_to_julian_date(dipole::utc_civil{2025, 3, 1, 12, 0, 0.0});
  const dipole::trajectory_dipole_model<float> dip;
  const dipole::trajectory_igrf_model<double> igrf(series);
  const auto a = dipole::field_along_trajectory<float>(
      dip, utc.value, dipole::Vector3<float>(7e6f, 0.0f, 0.0f),
      dipole::Vector3<float>(0.0f, 7.5e3f, 0.0f), dipole::state_frame::gcrf,
      dipole::field_frame::orbit, true);
  const auto b = dipole::field_along_trajectory<double>(
      igrf, utc.value, dipole::Vector3<double>(7e6, 0.0, 1e5),
      dipole::Vector3<double>(0.0, 7.5e3, 1e2), dipole::state_frame::teme, dipole::field_frame::ned,
      true, {0.1, {1e-6, 2e-6}});
  const auto attitude = dipole::make_inertial_attitude<float>(1.0f, 0.0f, 0.0f, 0.0f);
  const auto c = dipole::field_along_trajectory_B<float>(
      dip, utc.value, 0.0, dipole::Vector3<float>(7e6f, 0.0f, 0.0f),
      dipole::Vector3<float>(0.0f, 7.5e3f, 0.0f), dipole::state_frame::gcrf, attitude.value, true,
      {});
  const double year = 2025.2, h_m = 4e5, colat = 1.0, lon = 0.5;
  double B[3];
  evaluator.field_NED_years(1, &year, &h_m, &colat, &lon, B);
  double row[10];
  const dipole::dipole_rows rows(dipole::report_case<double>(), dipole::orbit_row_frame::ecef,
                                 true);
  rows.fill(100.0, row);
  const bool ok = utc.ok() && a.ok() && b.ok() && c.ok() && a.B_T.allFinite() &&
                  b.dB_dt_T_s.allFinite() && std::isfinite(B[0]) && std::isfinite(row[9]);
  return ok ? 0 : 1;
}
