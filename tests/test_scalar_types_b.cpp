// The second TU calling the API (see test_scalar_types.cpp).
#include "dipole/dipole.hpp"

double field_from_other_tu(double t) {
  return dipole::field_O(dipole::report_case<double>(), t)[0];
}
