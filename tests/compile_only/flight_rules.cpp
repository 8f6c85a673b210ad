// Every core header under flight-software rules: built with -fno-exceptions -fno-rtti and
// EIGEN_NO_IO (docs/style.md, point 10). The build fails if any of them pulls in <iostream>.
#include "dipole/dipole.hpp"
#include "dipole/igrf_compare.hpp"  // not in the umbrella, still a core header

#include "flight_rules_check.hpp"  // last: checks what the headers above pulled in

int main() {
  const dipole::orbit_field_model<float> model(dipole::report_case<float>());
  const dipole::Vector3<float> u = dipole::unit_vector(model.field_O(100.0f));
  return dipole::validate(dipole::report_case<double>()).ok() && u.allFinite() ? 0 : 1;
}
