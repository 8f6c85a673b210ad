// libFuzzer target: dipole-field's line parser (geocentric and geodetic). Beyond not crashing,
// it checks the parser's promises: a point has four finite fields within their stated ranges;
// a bad line has a one-line, non-empty reason.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "dipole/io/point_line.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  for (const bool geodetic : {false, true}) {
    dipole::io::point_field_spec specs[4];
    dipole::io::point_field_specs(geodetic, specs);
    double v[4] = {0, 0, 0, 0};
    std::string why;
    switch (dipole::io::parse_point_line(line, specs, v, why)) {
      case dipole::io::line_kind::skip: break;
      case dipole::io::line_kind::point:
        for (int k = 0; k < 4; ++k)
          if (!(v[k] >= specs[k].lo && v[k] <= specs[k].hi)) std::abort();
        break;
      case dipole::io::line_kind::bad:
        if (why.empty() || why.find('\n') != std::string::npos) std::abort();
        break;
    }
  }
  return 0;
}
