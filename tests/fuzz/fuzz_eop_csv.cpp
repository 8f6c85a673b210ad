// libFuzzer target: the CelesTrak EOP CSV reader (EOP-All.csv) (eop_reader.hpp), without the format detection in front of it, so
// that every input reaches it. Beyond not crashing: the readers' promises, checked by
// check_eop_reader (eop_invariants.hpp).
#include <cstdint>
#include <string>
#include <string_view>

#include "dipole/io/eop_reader.hpp"
#include "eop_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dipole::fuzz::check_eop_reader(
      data, size,
      [](std::string_view text, const std::string& file, dipole::io::eop_table& t,
         std::string& why) { return dipole::io::read_celestrak_eop_csv(text, file, t, why); });
  return 0;
}
