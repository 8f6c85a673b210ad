// libFuzzer target: the GP element-set reader (gp_reader.hpp: OMM KVN and XML, JSON, CelesTrak
// CSV, TLEs, the format told from the content). Beyond not crashing, it checks its promises: a refusal is
// one non-empty line naming the text; an accepted text holds at least one set, each of which
// check() passes (so SGP4 starts from it) with its values in range (0 <= e < 1, 0 <= i <= pi,
// n > 0, the epoch within its day, the names NUL-terminated), at increasing lines (XML and
// JSON: not decreasing), under
// distinct catalogue numbers, each found again by select_gp; and the same text twice is refused
// (every catalogue number is then repeated, or a CSV header is read as a row).
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/gp_reader.hpp"
#include "gp_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<dipole::io::gp_record> sets;
  std::string why;
  if (!dipole::io::read_gp_text(text, "in", sets, why)) {
    dipole::fuzz::check_refusal(why, "in");
    return 0;
  }
  if (sets.empty()) std::abort();
  dipole::io::gp_format format{};
  if (!dipole::io::detect_gp_format(text, "in", format, why)) std::abort();
  const bool one_line_many =
      format == dipole::io::gp_format::omm_xml || format == dipole::io::gp_format::gp_json;
  dipole::fuzz::check_sets(sets, one_line_many ? dipole::fuzz::set_lines::non_decreasing
                                               : dipole::fuzz::set_lines::increasing);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    dipole::io::gp_selector sel;
    sel.kind = dipole::io::gp_selector::norad;
    sel.number = sets[k].elements.catalog_number;
    if (dipole::io::select_gp(sets, sel, "in", why) != long(k)) std::abort();
  }
  std::string twice(text);
  twice += "\n";
  twice += text;
  std::vector<dipole::io::gp_record> again;
  if (dipole::io::read_gp_text(twice, "in", again, why)) std::abort();
  return 0;
}
