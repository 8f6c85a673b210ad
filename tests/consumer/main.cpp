// The README's "the report's model in ten lines", built by a downstream project and run: the
// block between the markers is the README's, line for line (tests/test_app_help.cpp checks it).
#include <dipole/dipole.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

int main() {
  // README begin
  dipole::orbit_params<double> p = dipole::report_case<double>(20);  // or fill the fields, SI
  p.inclination_rad = dipole::deg_to_rad<double>(97.4);              // any field can be changed
  const auto built = dipole::make_orbit_field_model(p);              // validates, caches the trig
  if (!built.ok()) {                                                 // which field, and why
    std::fprintf(stderr, "%s: %s\n", to_string(built.status().field),
                 to_string(built.status().problem));
    return 2;
  }
  const Eigen::Vector3d H_O = built.value.field_O(100.0);  // tesla, orbit frame, at t = 100 s
  const Eigen::Vector3d u_O = dipole::unit_vector(H_O);    // eq. (4): the direction cosines
  // README end

  std::printf("%.17g %.17g %.17g\n", H_O[0], H_O[1], H_O[2]);
  // K <= |H| <= 2K (docs/errata.md, C4) and |u| = 1 within 2 eps (the README's bound): the
  // package works, not just links.
  const double K = built.value.field_scale_T();
  return (H_O.norm() >= K && H_O.norm() <= 2 * K &&
          std::abs(u_O.norm() - 1) <= 2 * std::numeric_limits<double>::epsilon())
             ? 0
             : 1;
}
