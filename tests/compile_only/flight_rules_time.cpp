// The time, Earth-orientation and interpolation headers under flight-software rules: built with
// -fno-exceptions -fno-rtti and EIGEN_NO_IO (STYLE.md point 10); the build fails if any of them
// pulls in <iostream>.
#include "dipole/earth_orientation.hpp"
#include "dipole/eop_series.hpp"
#include "dipole/instant.hpp"
#include "dipole/time.hpp"
#include "dipole/trajectory_interpolation.hpp"

#include "flight_rules_check.hpp"  // last: checks what the headers above pulled in

int main() {
  const auto utc = dipole::utc_to_julian_date(dipole::utc_civil{2016, 12, 31, 23, 59, 60.5});
  const auto tt = dipole::utc_to_tt(utc.value);
  const auto ut1 = dipole::utc_to_ut1(utc.value, 0.1);
  const dipole::earth_frame<float> f = dipole::earth_frame_at<float>(tt.value, ut1.value);
  const double times[] = {0.0, 60.0};
  const dipole::Vector3<float> r[] = {{7e6f, 0.0f, 0.0f}, {7e6f, 4.6e5f, 0.0f}};
  const dipole::Vector3<float> v[] = {{0.0f, 7.5e3f, 0.0f}, {-5e2f, 7.5e3f, 0.0f}};
  const auto s = dipole::interpolate_hermite(dipole::trajectory_view<float>{times, r, v, 2}, 30.0);
  dipole::tai_instant at;
  const bool text_ok =
      dipole::parse_instant("2016-366T23:59:60.25Z", dipole::time_scale::utc, {true, true}, at)
          .ok();
  const dipole::eop_entry days[] = {{57753, -0.4089, 3.7e-7, 1.3e-6},
                                    {57754, 0.5912, 3.7e-7, 1.3e-6}};
  const auto eo = dipole::earth_orientation_at<float>(utc.value, dipole::eop_series{days, 2});
  const bool ok =
      utc.ok() && tt.ok() && ut1.ok() && s.ok() && f.gcrf_to_itrf.allFinite() && text_ok && eo.ok();
  return ok ? 0 : 1;
}
