// libFuzzer target: the leap-second readers (leap_second_reader.hpp: IERS Leap_Second.dat and
// IETF leap-seconds.list, the format told from the content). Beyond not crashing: a refusal is
// one line naming the text; an accepted table passes the core's validate() and has an expiry,
// every entry on a month's first day; a leap-seconds.list with a #h line was hash-checked; and
// the core reads the UTC day length of every step's eve as 86400 + the step.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "dipole/io/leap_second_reader.hpp"
#include "dipole/time.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dipole::io::leap_second_file f;
  std::string why;
  if (!dipole::io::read_leap_seconds_text(text, "in", f, why)) {
    if (why.rfind("in", 0) != 0 || why.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  const dipole::leap_second_table t = f.table();
  if (t.size == 0 || !dipole::validate(t).ok() || t.expires_mjd <= 0) std::abort();
  if (f.format == dipole::io::leap_second_format::ietf_list &&
      (text.find("\n#h") != std::string_view::npos || text.rfind("#h", 0) == 0) && !f.hash_checked)
    std::abort();
  for (std::size_t k = 1; k < t.size; ++k) {
    const dipole::leap_second_entry& e = t.entries[k];
    const long eve = dipole::mjd_from_date(e.year, e.month, 1) - 1;
    const int step = e.tai_minus_utc_s - t.entries[k - 1].tai_minus_utc_s;
    if (dipole::utc_day_length_s(eve, t) != 86400.0 + step) std::abort();
  }
  return 0;
}
