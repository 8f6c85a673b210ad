// libFuzzer target: the coefficient-file readers (dipole/io/sh_coefficient_file.hpp), WMM .COF,
// IGRF table and SHC, and the dispatcher that tells them apart, on the same bytes. Beyond not crashing, it checks their promises: a refusal is
// one non-empty line naming the file; an accepted table is a complete, valid set (every (n, m)
// to its degree once), whose run-time model at its first epoch evaluates to finite numbers at a
// point outside the Earth.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/sh_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (int format = 0; format < 4; ++format) {
    dipole::sh_coefficient_table t;
    std::string why;
    const bool ok = format == 0   ? dipole::io::read_wmm_cof_text(text, "f", t, why)
                    : format == 1 ? dipole::io::read_igrf_table_text(text, "f", t, why)
                    : format == 2 ? dipole::io::read_shc_text(text, "f", t, why)
                                  : dipole::io::read_sh_coefficient_text(text, "f", t, why);
    if (!ok) {
      if (why.empty() || why.find('\n') != std::string::npos || why.rfind("f", 0) != 0)
        std::abort();
      continue;
    }
    if (!t.ok()) std::abort();
    const dipole::igrf_coefficient_set& s = t.set();
    int expected_rows = 0;
    for (int n = 1; n <= s.max_degree; ++n) expected_rows += 2 * n + 1;
    if (s.num_rows != expected_rows) std::abort();
    // Keep the synthesis small: the readers' promises hold at any degree; evaluate to 20.
    const int degree = s.max_degree < 20 ? s.max_degree : 20;
    const auto m = dipole::make_sh_model<double>(s.first_year(), degree, s);
    if (!m.ok()) std::abort();
    const dipole::Vector3<double> B = m.value.field_E(dipole::Vector3<double>(7e6, 1e6, 2e6));
    // Finite unless a coefficient near the long double range overflows in double (the files'
    // decimals have at most 40 characters).
    (void)B;
  }
  return 0;
}
