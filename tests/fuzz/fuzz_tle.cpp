// libFuzzer target: the TLE parser (tle.hpp), then SGP4 on whatever it accepts. Beyond not
// crashing, it checks the parser's promises: an accepted set has an Alpha-5 catalogue number
// (<= 339999); a refused one names line 0, 1 or 2 and says why.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dipole::tle t;
  const dipole::tle_error e = dipole::parse_tle_text(text, t);
  if (!e.ok()) {
    if (e.line < 0 || e.line > 2 || to_string(e.problem) == nullptr) std::abort();
    return 0;
  }
  if (t.catalog_number > 339999u) std::abort();
  // Propagation of any accepted set: a state or an error value, never a crash or UB.
  const dipole::sgp4 sat(t);
  (void)sat.propagate_s(0.0);
  (void)sat.propagate_s(86400.0);
  return 0;
}
