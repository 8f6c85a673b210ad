// libFuzzer target: the CCSDS OMM XML reader alone (omm_xml.hpp, read_omm_xml), without the
// format detection in front of it, so that every input reaches pugixml and the OMM walk. Beyond
// not crashing: the readers' promises (gp_invariants.hpp), one set per <omm at most, and an
// accepted text read again with white space after it gives the same sets at the same lines
// (white space after the root element is not content, XML 1.0 section 2.8).
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/omm_xml.hpp"
#include "gp_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<dipole::io::gp_record> sets;
  std::string why;
  if (!dipole::io::read_omm_xml(text, "in", sets, why)) {
    dipole::fuzz::check_refusal(why, "in");
    return 0;
  }
  dipole::fuzz::check_sets(sets, dipole::fuzz::set_lines::non_decreasing);
  std::size_t messages = 0;
  for (std::size_t at = text.find("<omm"); at != std::string_view::npos;
       at = text.find("<omm", at + 1))
    ++messages;
  if (sets.size() > messages) std::abort();
  const std::string padded = std::string(text) + "\n \n";
  std::vector<dipole::io::gp_record> again;
  if (!dipole::io::read_omm_xml(padded, "in", again, why)) std::abort();
  if (again.size() != sets.size()) std::abort();
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const dipole::gp_elements &a = sets[k].elements, &b = again[k].elements;
    if (again[k].line != sets[k].line) std::abort();
    if (a.catalog_number != b.catalog_number || a.epoch.mjd != b.epoch.mjd ||
        a.epoch.ps_of_day != b.epoch.ps_of_day || a.mean_motion_rad_s != b.mean_motion_rad_s ||
        a.eccentricity != b.eccentricity || a.bstar_per_earth_radius != b.bstar_per_earth_radius ||
        std::strcmp(a.object_name, b.object_name) != 0)
      std::abort();
  }
  return 0;
}
