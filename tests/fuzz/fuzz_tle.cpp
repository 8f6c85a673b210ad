// libFuzzer target: the TLE parser (tle.hpp), then SGP4 on whatever it accepts, and
// dipole-track's TLE file reader (tle_source.hpp) on the same bytes as a file. Beyond not
// crashing, it checks their promises: an accepted set has an Alpha-5 catalogue number
// (<= 339999); a refused one names line 0, 1 or 2 and says why; a file that reads keeps its
// first set, whose epoch instant is the set's own, and its first and last catalogue numbers
// are found again by --norad, with that number (or refused for an epoch before 1972); a
// refusal is one non-empty line; the same text as a GP element set holds the same fields.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "dipole/io/tle_source.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"

namespace {
void check_file(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/dipole-fuzz-tle-" + std::to_string(getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size != 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();
  dipole::io::tle_source first;
  std::string why;
  if (!dipole::io::read_tle_file(path, false, 0, first, why)) {
    if (why.empty() || why.find('\n') != std::string::npos) std::abort();
    return;
  }
  if (first.in_file.empty() || first.first_line < 1) std::abort();
  if (first.elements.catalog_number != first.in_file.front()) std::abort();
  const dipole::io::tai_instant at = dipole::tle_epoch_instant(first.elements);
  if (at.s != first.epoch.s || at.ps != first.epoch.ps) std::abort();
  for (const std::uint32_t n : {first.in_file.front(), first.in_file.back()}) {
    dipole::io::tle_source by_number;
    if (!dipole::io::read_tle_file(path, true, n, by_number, why)) {
      // Only the chosen set's epoch is held to 1972 on, and only it is refused for SGP4-XP:
      // another set may be older, or of ephemeris type 4.
      if (why.find("before 1972") == std::string::npos && why.find("SGP4-XP") == std::string::npos)
        std::abort();
      continue;
    }
    if (by_number.elements.catalog_number != n || by_number.first_line < first.first_line)
      std::abort();
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  check_file(data, size);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dipole::tle t;
  const dipole::tle_error e = dipole::parse_tle_text(text, t);
  if (!e.ok()) {
    if (e.line < 0 || e.line > 2 || to_string(e.problem) == nullptr) std::abort();
    return 0;
  }
  if (t.catalog_number > 339999u) std::abort();
  // The same text as a GP element set: the same fields, the exact epoch within its day, SGP4's
  // epoch the same double, refused by SGP4 only for ephemeris type 4.
  dipole::gp_elements g;
  if (!dipole::parse_tle_text(text, g).ok()) std::abort();
  if (g.catalog_number != t.catalog_number || g.ephemeris_type != t.ephemeris_type) std::abort();
  if (g.international_designator[sizeof g.international_designator - 1] != '\0') std::abort();
  if (g.epoch.ps_of_day < 0 || g.epoch.ps_of_day >= 86400 * dipole::ps_per_s) std::abort();
  if (g.epoch_days_since_1950() != t.epoch_days_since_1950()) std::abort();
  if (dipole::sgp4_elements_of(g).ok() != (t.ephemeris_type != 4)) std::abort();
  // Propagation of any accepted set: a state or an error value, never a crash or UB.
  const dipole::sgp4 sat(t);
  (void)sat.propagate_s(0.0);
  (void)sat.propagate_s(86400.0);
  return 0;
}
