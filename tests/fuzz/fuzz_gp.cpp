// libFuzzer target: the GP element-set reader (gp_reader.hpp: OMM KVN, CelesTrak CSV, TLEs,
// the format told from the content). Beyond not crashing, it checks its promises: a refusal is
// one non-empty line naming the text; an accepted text holds at least one set, each of which
// check() passes (so SGP4 starts from it) with its values in range (0 <= e < 1, 0 <= i <= pi,
// n > 0, the epoch within its day, the names NUL-terminated), at increasing lines, under
// distinct catalogue numbers, each found again by select_gp; and the same text twice is refused
// (every catalogue number is then repeated, or a CSV header is read as a row).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/gp_reader.hpp"
#include "dipole/sgp4.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<dipole::io::gp_record> sets;
  std::string why;
  if (!dipole::io::read_gp_text(text, "in", sets, why)) {
    if (why.rfind("in", 0) != 0 || why.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  if (sets.empty()) std::abort();
  int last_line = 0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const dipole::gp_elements& g = sets[k].elements;
    if (!dipole::check(g).ok()) std::abort();
    if (!(g.eccentricity >= 0 && g.eccentricity < 1)) std::abort();
    if (!(g.inclination_rad >= 0 && g.inclination_rad <= 3.1415926535897936)) std::abort();
    if (!(g.mean_motion_rad_s > 0) || !std::isfinite(g.mean_motion_rad_s)) std::abort();
    if (g.epoch.ps_of_day < 0 || g.epoch.ps_of_day >= 86401 * dipole::ps_per_s) std::abort();
    if (g.object_name[dipole::gp_name_capacity] != '\0') std::abort();
    if (g.international_designator[sizeof g.international_designator - 1] != '\0') std::abort();
    if (sets[k].line <= last_line) std::abort();
    last_line = sets[k].line;
    dipole::io::gp_selector sel;
    sel.kind = dipole::io::gp_selector::norad;
    sel.number = g.catalog_number;
    if (dipole::io::select_gp(sets, sel, "in", why) != long(k)) std::abort();
    const auto e = dipole::sgp4_elements_of(g);
    if (!e.ok()) std::abort();
    (void)dipole::sgp4(e.value).propagate_s(0.0);
  }
  std::string twice(text);
  twice += "\n";
  twice += text;
  std::vector<dipole::io::gp_record> again;
  if (dipole::io::read_gp_text(twice, "in", again, why)) std::abort();
  return 0;
}
