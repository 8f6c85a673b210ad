// The second TU calling the IGRF API (see test_igrf_scalar.cpp).
#include "dipole/dipole.hpp"

double igrf_from_other_tu(double year) {
  return dipole::make_igrf_model<double>(year).model.field(7e6, 1.0, 2.0).B_NEDgc[2];
}
