// The README's ten-line example, built by a downstream project.
#include <dipole/dipole.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const dipole::orbit_params<double> p = dipole::report_case<double>(20);
  const auto built = dipole::make_orbit_field_model(p);  // validates, caches the trig
  if (!built.ok()) return 1;
  const dipole::orbit_field_model<double>& model = built.model;
  const Eigen::Vector3d H_O = model.field_O(100.0);      // tesla, orbit frame
  const Eigen::Vector3d u_O = dipole::unit_vector(H_O);  // direction cosines
  std::printf("%.17g %.17g %.17g\n", H_O[0], H_O[1], H_O[2]);
  // K <= |H| <= 2K (docs/errata.md, C4) and |u| = 1: the package works, not just links.
  const double K = model.field_scale_T();
  return (H_O.norm() >= K && H_O.norm() <= 2 * K && std::abs(u_O.norm() - 1) < 1e-15) ? 0 : 1;
}
