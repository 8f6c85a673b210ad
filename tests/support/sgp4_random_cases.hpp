#pragma once
// The rows of tests/data/sgp4_random_cases.csv (random element sets and python-sgp4's states,
// tests/data/gen_sgp4_cases.py), for the tests of the scalar propagator and of the batch.

#include <string>

#include "dipole/sgp4.hpp"
#include "support/reference_csv.hpp"

namespace dipole::test {

/// The propagator's options a row was computed with: its columns gravity (wgs72, wgs72old or
/// wgs84) and mode (a: AFSPC, otherwise improved).
inline dipole::sgp4_options sgp4_options_of(const csv_row& row) {
  dipole::sgp4_options o;
  const std::string& g = row.text("gravity");
  o.gravity = g == "wgs84"      ? dipole::sgp4_gravity::wgs84
              : g == "wgs72old" ? dipole::sgp4_gravity::wgs72_old
                                : dipole::sgp4_gravity::wgs72;
  o.mode = row.text("mode") == "a" ? dipole::sgp4_mode::afspc : dipole::sgp4_mode::improved;
  return o;
}

}  // namespace dipole::test
