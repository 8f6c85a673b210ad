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
#include "dipole/igrf_derivatives.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/igrf_series.hpp"
#include "dipole/magnetic_elements.hpp"
#include "dipole/ned.hpp"
#include "dipole/orbit_field.hpp"
#include "dipole/orbit_model_field.hpp"
#include "dipole/params.hpp"
#include "dipole/scalar.hpp"
#include "dipole/sh_model.hpp"
#include "dipole/vector_dipole.hpp"
#include "dipole/version.hpp"
#include "dipole/wmm2025.hpp"

// Real times and real orbits: time scales, Earth orientation, trajectories, TLEs and SGP4.
#include "dipole/earth_orientation.hpp"
#include "dipole/eop_series.hpp"
#include "dipole/gp_elements.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/sidereal_time.hpp"
#include "dipole/sun_direction.hpp"
#include "dipole/time.hpp"
#include "dipole/tle.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_interpolation.hpp"
#include "dipole/trajectory_models.hpp"

// What a magnetometer reads: attitude, reproducible random numbers, the sensor; the Earth's
// shadow, attitude from vectors and the attitude filter.
#include "dipole/attitude.hpp"
#include "dipole/attitude_from_vectors.hpp"
#include "dipole/attitude_mekf.hpp"
#include "dipole/earth_shadow.hpp"
#include "dipole/magnetometer.hpp"
#include "dipole/random.hpp"
