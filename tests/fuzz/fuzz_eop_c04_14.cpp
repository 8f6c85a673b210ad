// libFuzzer target: the IERS EOP 14 C04 reader (eopc04_14_IAU2000.62-now; eop_reader.hpp),
// without the format detection in front of it, so that every input reaches it. Beyond not
// crashing: the readers' promises (eop_invariants.hpp), and an accepted text read again through
// read_eop_text, when detected as the same format, gives the same days.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "dipole/io/eop_reader.hpp"
#include "eop_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dipole::io::eop_table t;
  std::string why;
  if (!dipole::io::read_iers_c04_14(text, "in", t, why)) {
    dipole::fuzz::check_eop_refusal(why, "in");
    return 0;
  }
  dipole::fuzz::check_eop_table(t);
  dipole::io::eop_format f{};
  if (dipole::io::detect_eop_format(text, "in", f, why) && f == t.format) {
    dipole::io::eop_table again;
    if (!dipole::io::read_eop_text(text, "in2000A", again, why)) std::abort();
    if (again.entries.size() != t.entries.size()) std::abort();
    for (std::size_t k = 0; k < t.entries.size(); ++k)
      if (again.entries[k].mjd != t.entries[k].mjd ||
          again.entries[k].dut1_s != t.entries[k].dut1_s)
        std::abort();
  }
  return 0;
}
