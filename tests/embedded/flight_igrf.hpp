#pragma once
// A "flight" coefficient set: IGRF-14's last epoch (2025.0) and its secular variation only,
// cut from the full table at compile time, so that only these two columns reach the flash
// (the full table is 27 columns). It is an ordinary igrf_coefficient_set: make_igrf_model and
// rebuild() take it unchanged, and for years from 2025.0 on they give the model the full set
// gives, bit for bit (the same time rule: g(t) = g_2025 + SV (t - 2025), the same fold).
#include <array>

#include "dipole/igrf.hpp"

namespace embedded_cases {

namespace data = dipole::igrf_data;

inline constexpr int flight_epoch_column = data::igrf14_num_epochs - 1;

constexpr std::array<long double, 2 * data::igrf14_num_rows> make_flight_values() noexcept {
  std::array<long double, 2 * data::igrf14_num_rows> v{};
  for (int row = 0; row < data::igrf14_num_rows; ++row) {
    const int at = row * data::igrf14_num_columns;
    v[static_cast<std::size_t>(2 * row)] = data::igrf14_values_nT[at + flight_epoch_column];
    v[static_cast<std::size_t>(2 * row + 1)] = data::igrf14_values_nT[at + flight_epoch_column + 1];
  }
  return v;
}
inline constexpr std::array<long double, 2 * data::igrf14_num_rows> flight_values_nT =
    make_flight_values();

inline constexpr dipole::igrf_coefficient_set igrf14_flight = {
    "igrf14-2025",
    "IGRF-14 (2025 epoch only)",
    data::igrf14_max_degree,
    data::igrf14_num_rows,
    1,
    data::igrf14_first_epoch_year + data::igrf14_epoch_step_years* flight_epoch_column,
    data::igrf14_epoch_step_years,
    dipole::igrf14.reference_radius_m,
    dipole::igrf14.valid_until_year,
    dipole::igrf14.warn_after_year,
    dipole::igrf14.default_epoch_year,
    data::igrf14_kind,
    data::igrf14_degree,
    data::igrf14_order,
    flight_values_nT.data()};

}  // namespace embedded_cases
