// libFuzzer target: dipole-track's ephemeris readers (CSV and CCSDS OEM), fed the input as a
// file. Beyond not crashing, it checks their promises: an accepted file has segments whose
// times strictly increase; a refused one gives a one-line, non-empty reason.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dipole/io/ephemeris_file.hpp"

namespace {
void check(bool ok, const dipole::io::ephemeris& eph, const std::string& why) {
  if (!ok) {
    if (why.empty() || why.find('\n') != std::string::npos) std::abort();
    return;
  }
  if (eph.segments.empty()) std::abort();
  for (const auto& seg : eph.segments) {
    if (seg.t_s.empty() || seg.t_s.size() != seg.r_m.size()) std::abort();
    for (std::size_t k = 1; k < seg.t_s.size(); ++k)
      if (!(seg.t_s[k] > seg.t_s[k - 1])) std::abort();
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/dipole-fuzz-ephemeris-" + std::to_string(getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size != 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  {
    dipole::io::ephemeris eph;
    std::string why;
    const bool ok = dipole::io::read_csv_ephemeris(path, dipole::state_frame::gcrf, eph, why);
    check(ok, eph, why);
  }
  {
    dipole::io::ephemeris eph;
    std::string why;
    const bool ok = dipole::io::read_oem(path, eph, why);
    check(ok, eph, why);
  }
  return 0;
}
