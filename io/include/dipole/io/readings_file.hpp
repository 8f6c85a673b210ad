#pragma once
// Reading magnetometer readings for dipole-calibrate: a CSV whose header names the columns utc,
// mx_S_T, my_S_T and mz_S_T (as dipole-track writes them with a magnetometer flag; any other
// columns, in any order, are ignored), one reading a line: utc as
// YYYY-MM-DDThh:mm:ss[.fraction]Z, the components in tesla in sensor axes. Times strictly
// increasing. Every refusal is one line naming the file, the line and the column.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/ephemeris_file.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/io/text_file.hpp"

namespace dipole::io {

struct magnetometer_readings {
  std::string path;
  std::vector<tai_instant> times;
  std::vector<double> m_S_T;       ///< three per reading: x, y, z [T]
  std::vector<std::size_t> lines;  ///< each reading's line in the file (1-based)
};

inline constexpr const char* readings_columns[4] = {"utc", "mx_S_T", "my_S_T", "mz_S_T"};

/// Reads the readings of the text `text` (the contents of `path`, named in the messages).
bool parse_magnetometer_readings(const std::string& path, std::string_view text,
                                 magnetometer_readings& out, std::string& why);

/// Reads the file `path`; false and one line in `why` if it cannot be read or is malformed.
bool read_magnetometer_readings(const std::string& path, magnetometer_readings& out,
                                std::string& why);

}  // namespace dipole::io
