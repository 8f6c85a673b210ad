// Prints, for each element set of sgp4_cases.hpp, its two lines and our TEME states at the
// benchmark's times, for bench/sgp4_vs_wheel.py to check against the `sgp4` wheel before it
// compares their speeds. Output lines (km, km/s, %.17g):
//   tle <name> <line 1> | <line 2>
//   state <name> <minutes since epoch> <x> <y> <z> <vx> <vy> <vz>
#include <cstdio>

#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "sgp4_cases.hpp"

int main() {
  for (const dipole::bench::tle_lines& c : dipole::bench::all_cases) {
    dipole::tle t;
    if (!dipole::parse_tle(c.line1, c.line2, t).ok()) {
      std::fprintf(stderr, "sgp4_states: cannot parse the set %s\n", c.name);
      return 1;
    }
    const dipole::sgp4 sat(t);
    std::printf("tle %s %s | %s\n", c.name, c.line1, c.line2);
    for (int k = 0; k < dipole::bench::num_times; ++k) {
      const double minutes = dipole::bench::minutes_at(k);
      const dipole::sgp4_result r = sat.propagate_minutes(minutes);
      if (!r.ok()) {
        std::fprintf(stderr, "sgp4_states: %s fails at %g min: %s\n", c.name, minutes,
                     dipole::to_string(r.error.problem));
        return 1;
      }
      const auto& p = r.value.position_m;
      const auto& v = r.value.velocity_m_s;
      std::printf("state %s %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", c.name, minutes,
                  p[0] / 1e3, p[1] / 1e3, p[2] / 1e3, v[0] / 1e3, v[1] / 1e3, v[2] / 1e3);
    }
  }
  return 0;
}
