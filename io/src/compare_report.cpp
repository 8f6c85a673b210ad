// The definitions of compare_report.hpp's functions, compiled once into dipole::io.
#include "dipole/io/compare_report.hpp"

namespace dipole::io {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace dipole::io
