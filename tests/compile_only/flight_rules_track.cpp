// The trajectory-field headers under flight-software rules: built with -fno-exceptions
// -fno-rtti and EIGEN_NO_IO (docs/style.md); the build fails if any of them pulls in
// <iostream>. Both model adapters are instantiated, in float and double.
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_models.hpp"

#include "flight_rules_check.hpp"  // last: checks what the headers above pulled in

namespace {
const dipole::igrf_series<double> series(13);  // 250 KB: static storage, built once
}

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
  const bool ok = utc.ok() && a.ok() && b.ok() && a.B_T.allFinite() && b.dB_dt_T_s.allFinite();
  return ok ? 0 : 1;
}
