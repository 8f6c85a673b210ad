#pragma once
// dipole-csv's --frame words and the header line that names its columns; the rows' numbers are
// the library's (dipole/orbit_rows.hpp).

#include <cstddef>
#include <cstdint>
#include <string>

#include "dipole/io/named.hpp"
#include "dipole/orbit_rows.hpp"

namespace dipole::io {

using dipole::orbit_row_frame;

/// dipole-csv's --frame words, in --help order, with the frame each names.
inline constexpr named<orbit_row_frame> output_frame_names[] = {{"orbit", orbit_row_frame::orbit},
                                                                {"eci", orbit_row_frame::eci},
                                                                {"ecef", orbit_row_frame::ecef}};

/// The header line. The orbit frame keeps the report's names (Hx_T ...); the others carry the
/// frame in every name. Rates are d(column)/dt in T/s.
std::string csv_header(orbit_row_frame frame, bool rate);

}  // namespace dipole::io
