// libFuzzer target: the CCSDS OMM KVN reader alone (gp_reader.hpp, read_omm_kvn), without the
// format detection in front of it, so that every input reaches the KVN parser. Beyond not
// crashing: the readers' promises (gp_invariants.hpp), one set per CCSDS_OMM_VERS header at
// most, and an accepted text read again with blank lines after it gives the same sets at the
// same lines (blank lines carry nothing, 502.0-B-3 section 7).
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/gp_reader.hpp"
#include "gp_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<dipole::io::gp_record> sets;
  std::string why;
  if (!dipole::io::read_omm_kvn(text, "in", sets, why)) {
    dipole::fuzz::check_refusal(why, "in");
    return 0;
  }
  dipole::fuzz::check_sets(sets);
  std::size_t headers = 0;
  for (std::size_t at = text.find("CCSDS_OMM_VERS"); at != std::string_view::npos;
       at = text.find("CCSDS_OMM_VERS", at + 1))
    ++headers;
  if (sets.size() > headers) std::abort();
  const std::string padded = std::string(text) + "\n\n";
  std::vector<dipole::io::gp_record> again;
  if (!dipole::io::read_omm_kvn(padded, "in", again, why)) std::abort();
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
