// Must not compile: SGP4 in float is refused with a readable message (docs/sgp4.md).
#include "dipole/sgp4.hpp"

int main() {
  const dipole::basic_sgp4<float> sat(dipole::tle{});
  return sat.propagate_s(0.0).ok() ? 0 : 1;
}
