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
inline void point_field_specs(bool geodetic, point_field_spec (&specs)[4],
                              const igrf_coefficient_set& set = igrf14) {
  specs[0] = {"decimal_year", allowed_years(set).first_year, allowed_years(set).last_year};
  specs[1] = geodetic ? point_field_spec{"altitude_km", -2500.0, 100000.0}
                      : point_field_spec{"radius_km", 3485.0, 100000.0};
  specs[2] = {"colatitude_deg", 0.0, 180.0};
  specs[3] = {"east_longitude_deg", -360.0, 360.0};
}

/// The range of a field as messages and --help state it: "[lo, hi]".
inline std::string range_text(const point_field_spec& s) {
  char range[80];
  std::snprintf(range, sizeof range, "[%g, %g]", s.lo, s.hi);
  return range;
}

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// Splits a line into fields separated by one comma (blanks around it allowed) or by blanks.
/// Returns the number of fields found (up to max stored, all counted), or -1 for an empty
/// field (",," or a leading or trailing comma).
inline int split_fields(std::string_view line, std::string_view* fields, int max) {
  std::size_t i = 0;
  const std::size_t n = line.size();
  int count = 0;
  while (i < n && is_blank(line[i])) ++i;
  if (i == n) return 0;
  while (true) {
    const std::size_t start = i;
    while (i < n && !is_blank(line[i]) && line[i] != ',') ++i;
    if (i == start) return -1;  // empty field
    if (count < max) fields[count] = line.substr(start, i - start);
    ++count;
    while (i < n && is_blank(line[i])) ++i;
    if (i == n) return count;
    if (line[i] == ',') {
      ++i;
      while (i < n && is_blank(line[i])) ++i;
      if (i == n) return -1;  // trailing comma
    }
  }
}

enum class line_kind { skip, point, bad };

/// Parses one line into v[0..3]. Blank lines and '#' comments are skipped; a bad line gives
/// a one-line reason naming the field and what is allowed.
inline line_kind parse_point_line(std::string_view line, const point_field_spec (&specs)[4],
                                  double (&v)[4], std::string& why) {
  std::size_t first = 0;
  while (first < line.size() && is_blank(line[first])) ++first;
  if (first == line.size() || line[first] == '#') return line_kind::skip;
  std::string_view fields[4];
  const int n = split_fields(line, fields, 4);
  if (n != 4) {
    why = n < 0 ? std::string("empty field; expected 4 fields separated by a comma or blanks")
                : "found " + std::to_string(n) + " fields; expected 4: decimal_year, " +
                      specs[1].name + ", colatitude_deg, east_longitude_deg";
    return line_kind::bad;
  }
  for (int k = 0; k < 4; ++k) {
    const point_field_spec& s = specs[k];
    if (!parse_finite_double(fields[k], v[k]) || !(v[k] >= s.lo && v[k] <= s.hi)) {
      why = "field " + std::to_string(k + 1) + " (" + s.name + ") '" + printable(fields[k]) +
            "': expected a finite number in " + range_text(s);
      return line_kind::bad;
    }
  }
  return line_kind::point;
}

}  // namespace dipole::io
