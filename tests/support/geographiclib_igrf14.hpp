#pragma once
// GeographicLib's MagneticModel of IGRF-14 from tests/data/geographiclib (tests/data/PROVENANCE.md),
// loaded once per process: the independent implementation the IGRF tests compare with.

#include <GeographicLib/MagneticModel.hpp>

namespace dipole::test {

inline const GeographicLib::MagneticModel& geographiclib_igrf14() {
  static const GeographicLib::MagneticModel mag("igrf14", DIPOLE_TEST_DATA_DIR "/geographiclib");
  return mag;
}

}  // namespace dipole::test
