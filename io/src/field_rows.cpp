// The definitions of field_rows.hpp's functions, compiled once into dipole::io.
#include "dipole/io/field_rows.hpp"

namespace dipole::io {

std::string csv_header(orbit_row_frame frame, bool rate) {
  const char* tag = frame == orbit_row_frame::eci    ? "_ECI"
                    : frame == orbit_row_frame::ecef ? "_ECEF"
                                                     : "";
  std::string h = "t_s";
  for (const char* c : {"x", "y", "z"}) h += std::string(",H") + c + tag + "_T";
  for (const char* c : {"x", "y", "z"}) h += std::string(",H") + c + "0" + tag;
  if (rate)
    for (const char* c : {"x", "y", "z"}) h += std::string(",dH") + c + tag + "_dt_T_s";
  return h + "\n";
}

}  // namespace dipole::io
