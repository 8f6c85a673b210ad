// libFuzzer target: dipole-track's CSV ephemeris reader, fed the input as a file. Beyond not
// crashing: a refusal is one non-empty line; an accepted file has strictly increasing times,
// and written back (ephemeris_text.hpp: times to the picosecond, numbers that round-trip) it
// reads again to the same epochs and states.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "ephemeris_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/dipole-fuzz-ephemeris-" + std::to_string(getpid());
  dipole::fuzz::write_file(path, data, size);
  dipole::io::ephemeris eph;
  std::string why;
  const bool ok = dipole::io::read_csv_ephemeris(path, dipole::state_frame::gcrf, eph, why);
  dipole::fuzz::check_reading(ok, eph, why);
  if (!ok) return 0;
  const std::string again = dipole::fuzz::csv_text(eph);
  dipole::fuzz::write_file(path, again.data(), again.size());
  dipole::io::ephemeris back;
  if (!dipole::io::read_csv_ephemeris(path, dipole::state_frame::gcrf, back, why)) std::abort();
  if (!dipole::fuzz::same_values(eph, back, true)) std::abort();
  return 0;
}
