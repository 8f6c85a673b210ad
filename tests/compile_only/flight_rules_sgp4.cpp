// tle.hpp, gp_elements.hpp and sgp4.hpp under flight-software rules: built with -fno-exceptions -fno-rtti and
// EIGEN_NO_IO, and the build fails if either pulls in <iostream>.
#include "dipole/gp_elements.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"

#include "flight_rules_check.hpp"  // last: checks what the headers above pulled in

int main() {
  dipole::tle t;
  const dipole::tle_error e =
      dipole::parse_tle("1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
                        "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537", t);
  if (!e.ok()) return 1;
  dipole::gp_elements g = dipole::to_gp_elements(t);
  const auto start = dipole::sgp4_elements_of(g);
  if (!start.ok()) return 1;
  const dipole::sgp4 sat(start.value);
  return sat.propagate_s(5400.0).ok() && sat.propagate_s(5400.0).value.position_m.allFinite() ? 0
                                                                                              : 1;
}
