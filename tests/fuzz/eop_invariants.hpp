#pragma once
// What every Earth-orientation reader (eop_reader.hpp) promises of what it returns, for the
// fuzz targets: a refusal is one line naming the text; an accepted series passes the core's
// validate() (days from 1972 in increasing order, finite UT1 - UTC and polar motion within
// 0.9 s), predicted_from is the first predicted day, and the series gives each entry's own
// values at its midnight and, halfway to the next, x_p and UT1 - TAI between theirs; and a text
// one reader accepts reads the same through the format detection. Any broken promise aborts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "dipole/eop_series.hpp"
#include "dipole/io/eop_reader.hpp"

namespace dipole::fuzz {

inline void check_eop_refusal(const std::string& why, const std::string& file) {
  if (why.rfind(file, 0) != 0 || why.find('\n') != std::string::npos) std::abort();
}

inline void check_eop_table(const dipole::io::eop_table& t) {
  const dipole::eop_series s = t.series();
  if (s.size == 0 || !dipole::validate(s).ok()) std::abort();
  if (t.predicted_from > s.size) std::abort();
  for (std::size_t k = 0; k < s.size; ++k)
    if (s.entries[k].predicted != (k >= t.predicted_from && s.entries[k].predicted)) std::abort();
  if (t.predicted_from < s.size && !s.entries[t.predicted_from].predicted) std::abort();
  for (std::size_t k = 0; k < s.size && k < 64; ++k) {
    const dipole::eop_entry& e = s.entries[k];
    const auto at = dipole::eop_values_at(s, dipole::julian_date{2400000.5 + double(e.mjd), 0.0});
    if (!at.ok() || at.value.dut1_s != e.dut1_s || at.value.pm.xp_rad != e.xp_rad) std::abort();
    if (k + 1 == s.size) break;
    const dipole::eop_entry& n = s.entries[k + 1];
    const double half = 0.5 * double(n.mjd - e.mjd);
    const auto mid = dipole::eop_values_at(s, dipole::julian_date{2400000.5 + double(e.mjd), half});
    if (!mid.ok()) std::abort();
    const double lo = std::fmin(e.xp_rad, n.xp_rad), hi = std::fmax(e.xp_rad, n.xp_rad);
    if (!(mid.value.pm.xp_rad >= lo - 1e-20 && mid.value.pm.xp_rad <= hi + 1e-20)) std::abort();
    // UT1 - TAI halfway lies between its values at the two entries (the step removed).
    const dipole::leap_second_table table = dipole::default_leap_seconds();
    const double u0 = e.dut1_s - dipole::tai_minus_utc_on(e.mjd, table);
    const double u1 = n.dut1_s - dipole::tai_minus_utc_on(n.mjd, table);
    const long mid_day = e.mjd + long(std::floor(half));
    const double u = mid.value.dut1_s - dipole::tai_minus_utc_on(mid_day, table);
    if (!(u >= std::fmin(u0, u1) - 1e-9 && u <= std::fmax(u0, u1) + 1e-9)) std::abort();
  }
  // Outside: after the last day.
  const auto after = dipole::eop_values_at(
      s, dipole::julian_date{2400000.5 + double(s.entries[s.size - 1].mjd), 0.5});
  if (after.error.problem != dipole::eop_problem::outside) std::abort();
}

/// A fuzz input through one reader, `read(text, file, table, why)` (the reader alone, without
/// the format detection in front of it, so that every input reaches it): a refusal names the
/// text in one line; an accepted table keeps the promises of check_eop_table and, when
/// read_eop_text detects the text as the same format, reads again through it to the same days
/// (named "in2000A", with which a finals text is read with columns 98-125 as dX, dY).
template <class Reader>
void check_eop_reader(const std::uint8_t* data, std::size_t size, Reader read) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dipole::io::eop_table t;
  std::string why;
  if (!read(text, "in", t, why)) {
    check_eop_refusal(why, "in");
    return;
  }
  check_eop_table(t);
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
}

}  // namespace dipole::fuzz
