// The second TU calling the IGRF API (see test_igrf_scalar.cpp).
#include "dipole/dipole.hpp"

Eigen::Vector3d igrf_from_other_tu(double year, double r_m, double colat_rad, double lon_rad) {
  return dipole::make_igrf_model<double>(year).model.field(r_m, colat_rad, lon_rad).B_NED;
}
