#pragma once
// Umbrella header: the whole core library (no I/O). The comparison statistics
// (dipole/igrf_compare.hpp) are not physics and are included on their own.

#include "dipole/batch.hpp"
#include "dipole/constants.hpp"
#include "dipole/direction.hpp"
#include "dipole/epoch_dipole.hpp"
#include "dipole/frames.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf_coefficients.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/igrf_series.hpp"
#include "dipole/ned.hpp"
#include "dipole/orbit_field.hpp"
#include "dipole/orbit_model_field.hpp"
#include "dipole/params.hpp"
#include "dipole/scalar.hpp"
#include "dipole/vector_dipole.hpp"
#include "dipole/version.hpp"
