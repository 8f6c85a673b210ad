#pragma once
// The International Geomagnetic Reference Field, all of it: the coefficient sets and their time
// rule (igrf_coefficients.hpp), the synthesis at one decimal year (igrf_model.hpp) and the
// per-point-year series (igrf_series.hpp).

#include "dipole/igrf_coefficients.hpp"
#include "dipole/igrf_derivatives.hpp"
#include "dipole/igrf_model.hpp"
#include "dipole/igrf_series.hpp"
