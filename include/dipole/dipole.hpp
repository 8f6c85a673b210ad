#pragma once
// Umbrella header: the whole core library (no I/O).

#include "dipole/batch.hpp"
#include "dipole/constants.hpp"
#include "dipole/direction.hpp"
#include "dipole/epoch_dipole.hpp"
#include "dipole/frames.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf.hpp"
#include "dipole/igrf_compare.hpp"
#include "dipole/ned.hpp"
#include "dipole/orbit_field.hpp"
#include "dipole/params.hpp"
#include "dipole/scalar.hpp"
#include "dipole/vector_dipole.hpp"
#include "dipole/version.hpp"
