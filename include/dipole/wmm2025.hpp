#pragma once
// The World Magnetic Model 2025 (WMM2025, NOAA NCEI and BGS) as a coefficient set for the same
// synthesis as IGRF (dipole/igrf_model.hpp, dipole/igrf_series.hpp): only the table and the
// time rule differ (docs/igrf-notes.md, "The model"; Chulliat et al., The US/UK World Magnetic
// Model for 2025-2030, NOAA technical report, 2024).

#include "dipole/detail/wmm2025_coefficients.hpp"
#include "dipole/igrf_coefficients.hpp"

namespace dipole {

/// WMM2025: one epoch, 2025.0, degree and order 12, a linear secular variation
/// g(t) = g(2025.0) + (t - 2025.0) dg/dt, a = 6371.2 km. Valid 2025.0 to 2030.0; any other year
/// fails with igrf_problem::year_out_of_range. There is no warning band: the WMM report states
/// the model for 2025.0-2030.0 only and sanctions no extrapolation (it is replaced, not
/// extended, at the end of its span), so a later year is an error, not a degraded answer.
/// (GeographicLib's MagneticField tool evaluates past MaxTime up to a guard of 50 years; we
/// deliberately do not.)
inline constexpr igrf_coefficient_set wmm2025 = {"wmm2025",
                                                 "WMM2025",
                                                 detail::wmm2025_max_degree,
                                                 detail::wmm2025_num_rows,
                                                 detail::wmm2025_num_epochs,
                                                 detail::wmm2025_epoch_year,
                                                 0,  // epoch_step_years: unused with one epoch
                                                 6371200.0L,
                                                 2030.0,
                                                 2030.0,
                                                 2025.0,
                                                 detail::wmm2025_kind,
                                                 detail::wmm2025_degree,
                                                 detail::wmm2025_order,
                                                 detail::wmm2025_values_nT};

}  // namespace dipole
