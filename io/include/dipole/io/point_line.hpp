#pragma once
// One input line of dipole-field: "decimal_year, radius_km (or altitude_km), colatitude_deg,
// east_longitude_deg", separated by a comma or by blanks, each field strict and in range.
// Separate from main() so that the fuzzer drives exactly what the app runs.

#include <cstdio>
#include <string>
#include <string_view>

#include "dipole/igrf_coefficients.hpp"
#include "dipole/io/strict_number.hpp"

namespace dipole::io {

struct point_field_spec {
  const char* name;
  double lo, hi;
};

/// The four fields' names and ranges; the second depends on --geodetic, the years on the set.
void point_field_specs(bool geodetic, point_field_spec (&specs)[4],
                       const igrf_coefficient_set& set = igrf14);

/// The range of a field as messages and --help state it: "[lo, hi]".
std::string range_text(const point_field_spec& s);

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// Splits a line into fields separated by one comma (blanks around it allowed) or by blanks.
/// Returns the number of fields found (up to max stored, all counted), or -1 for an empty
/// field (",," or a leading or trailing comma).
int split_fields(std::string_view line, std::string_view* fields, int max);

enum class line_kind { skip, point, bad };

/// Parses one line into v[0..3]. Blank lines and '#' comments are skipped; a bad line gives
/// a one-line reason naming the field and what is allowed.
line_kind parse_point_line(std::string_view line, const point_field_spec (&specs)[4],
                           double (&v)[4], std::string& why);

}  // namespace dipole::io
