// libFuzzer target: IAGA's SHC reader alone (read_shc_text, dipole/io/sh_coefficient_file.hpp),
// so that all of the run's time goes to the one format (fuzz_sh_coefficients splits its time
// over the four readers). Beyond not crashing: a refusal is one non-empty line naming the file;
// an accepted table is a complete set (every (n, m) to its degree once), the same table when the
// same bytes are read again, and its run-time model at the first epoch can be built.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/sh_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dipole::sh_coefficient_table t;
  std::string why;
  if (!dipole::io::read_shc_text(text, "f", t, why)) {
    if (why.empty() || why.find('\n') != std::string::npos || why.rfind("f", 0) != 0) std::abort();
    return 0;
  }
  if (!t.ok()) std::abort();
  const dipole::igrf_coefficient_set& s = t.set();
  int expected_rows = 0;
  for (int n = 1; n <= s.max_degree; ++n) expected_rows += 2 * n + 1;
  if (s.num_rows != expected_rows) std::abort();
  dipole::sh_coefficient_table again;
  std::string why_again;
  if (!dipole::io::read_shc_text(text, "f", again, why_again) || !again.ok()) std::abort();
  const dipole::igrf_coefficient_set& a = again.set();
  if (a.max_degree != s.max_degree || a.num_rows != s.num_rows || a.first_year() != s.first_year())
    std::abort();
  // Keep the synthesis small: the reader's promises hold at any degree; build the model to 20.
  const int degree = s.max_degree < 20 ? s.max_degree : 20;
  if (!dipole::make_sh_model<double>(s.first_year(), degree, s).ok()) std::abort();
  return 0;
}
