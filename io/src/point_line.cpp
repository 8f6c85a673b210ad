// The definitions of point_line.hpp's functions, compiled once into dipole::io.
#include "dipole/io/point_line.hpp"

namespace dipole::io {

void point_field_specs(bool geodetic, point_field_spec (&specs)[4],
                       const igrf_coefficient_set& set) {
  specs[0] = {"decimal_year", allowed_years(set).first_year, allowed_years(set).last_year};
  specs[1] = geodetic ? point_field_spec{"altitude_km", -2500.0, 100000.0}
                      : point_field_spec{"radius_km", 3485.0, 100000.0};
  specs[2] = {"colatitude_deg", 0.0, 180.0};
  specs[3] = {"east_longitude_deg", -360.0, 360.0};
}

std::string range_text(const point_field_spec& s) {
  char range[80];
  std::snprintf(range, sizeof range, "[%g, %g]", s.lo, s.hi);
  return range;
}

int split_fields(std::string_view line, std::string_view* fields, int max) {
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

line_kind parse_point_line(std::string_view line, const point_field_spec (&specs)[4],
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
