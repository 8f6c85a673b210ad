// libFuzzer target: dipole-track's CCSDS OEM reader, fed the input as a file. Beyond not
// crashing: a refusal is one non-empty line; an accepted file has segments with strictly
// increasing times and a useable span inside their data; written back as an OEM
// (ephemeris_text.hpp) it reads again to the same segments: frames, interpolation, degree,
// useable spans, epochs to the picosecond, states.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "ephemeris_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/dipole-fuzz-oem-" + std::to_string(getpid());
  dipole::fuzz::write_file(path, data, size);
  dipole::io::ephemeris eph;
  std::string why;
  const bool ok = dipole::io::read_oem(path, eph, why);
  dipole::fuzz::check_reading(ok, eph, why);
  if (!ok) return 0;
  const std::string again = dipole::fuzz::oem_text(eph);
  dipole::fuzz::write_file(path, again.data(), again.size());
  dipole::io::ephemeris back;
  if (!dipole::io::read_oem(path, back, why)) std::abort();
  if (!dipole::fuzz::same_values(eph, back, true)) std::abort();
  return 0;
}
