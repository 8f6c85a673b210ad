#pragma once
// The high-resolution World Magnetic Model 2025 (WMMHR2025, NOAA NCEI and BGS) as a coefficient
// set for the run-time synthesis (dipole/sh_model.hpp): WMM2025's time rule and span, degree
// 133 (the core field and its secular variation to degree 15, the crustal field to 133, static).
// Built in by the CMake option DIPOLE_WMMHR (on in a top-level build), whose configure step generates
// dipole/detail/wmmhr2025_coefficients.hpp from data/WMMHR2025.COF and defines
// DIPOLE_HAS_WMMHR2025. Its table: 17955 rows of a value and an SV, 575 KB in long double; a
// model made from it (sh_model<double>, degree 133) holds about 1.2 MB.
//
// Its degree is beyond the compiled-in sets' fixed storage (igrf_model, igrf_series: degree
// 13): evaluate it with make_sh_model<S>(year, wmmhr2025) (double: degree 133; float: up to 20,
// sh_max_degree<float>).

#if !defined(DIPOLE_HAS_WMMHR2025)
#error \
    "dipole: WMMHR2025 is not built in (CMake option DIPOLE_WMMHR=OFF); read data/WMMHR2025.COF at run time instead (dipole/io/sh_coefficient_file.hpp)"
#endif

#include "dipole/detail/wmmhr2025_coefficients.hpp"
#include "dipole/igrf_coefficients.hpp"

namespace dipole {

/// WMMHR2025: one epoch, 2025.0, degree and order 133, a linear secular variation to degree 15
/// (zero above), a = 6371.2 km. Valid 2025.0 to 2030.0 and refused outside, as wmm2025 (no
/// warning band: NOAA sanctions no extrapolation).
inline constexpr igrf_coefficient_set wmmhr2025 = {"wmmhr2025",
                                                   "WMMHR2025",
                                                   detail::wmmhr2025_max_degree,
                                                   detail::wmmhr2025_num_rows,
                                                   detail::wmmhr2025_num_epochs,
                                                   detail::wmmhr2025_epoch_year,
                                                   0,  // epoch_step_years: unused with one epoch
                                                   6371200.0L,
                                                   2030.0,
                                                   2030.0,
                                                   2025.0,
                                                   detail::wmmhr2025_kind,
                                                   detail::wmmhr2025_degree,
                                                   detail::wmmhr2025_order,
                                                   detail::wmmhr2025_values_nT};

}  // namespace dipole
