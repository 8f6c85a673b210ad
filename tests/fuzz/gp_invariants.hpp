#pragma once
// What every GP reader (gp_reader.hpp) promises of what it returns, for the fuzz targets: a
// refusal is one line naming the text; each accepted set passes check() (so SGP4 starts from
// it), with its values in range (0 <= e < 1, 0 <= i <= pi, n > 0, the epoch within its day,
// the names NUL-terminated), at increasing lines (XML and JSON may hold several sets on one
// line: there, lines that do not decrease). Any broken promise aborts.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "dipole/io/gp_fields.hpp"
#include "dipole/sgp4.hpp"

namespace dipole::fuzz {

inline void check_refusal(const std::string& why, const std::string& file) {
  if (why.rfind(file, 0) != 0 || why.find('\n') != std::string::npos) std::abort();
}

/// How the lines of a reader's sets follow each other.
enum class set_lines { increasing, non_decreasing };

inline void check_sets(const std::vector<dipole::io::gp_record>& sets,
                       set_lines order = set_lines::increasing) {
  int last_line = 0;
  for (const dipole::io::gp_record& r : sets) {
    const dipole::gp_elements& g = r.elements;
    if (!dipole::check(g).ok()) std::abort();
    if (!(g.eccentricity >= 0 && g.eccentricity < 1)) std::abort();
    if (!(g.inclination_rad >= 0 && g.inclination_rad <= 3.1415926535897936)) std::abort();
    if (!(g.mean_motion_rad_s > 0) || !std::isfinite(g.mean_motion_rad_s)) std::abort();
    if (g.epoch.ps_of_day < 0 || g.epoch.ps_of_day >= 86401 * dipole::ps_per_s) std::abort();
    if (g.object_name[dipole::gp_name_capacity] != '\0') std::abort();
    if (g.international_designator[sizeof g.international_designator - 1] != '\0') std::abort();
    if (r.line < last_line || (order == set_lines::increasing && r.line == last_line)) std::abort();
    last_line = r.line;
    const auto e = dipole::sgp4_elements_of(g);
    if (!e.ok()) std::abort();
    (void)dipole::sgp4(e.value).propagate_s(0.0);
  }
}

}  // namespace dipole::fuzz
