#pragma once
// Readers of leap-second tables into the core's leap_second_table (dipole/time.hpp), with
// their expiry, the format told from the content:
//   - IERS Leap_Second.dat (IERS Earth Orientation Centre, Paris Observatory): '#' comments, one
//     of them "File expires on D Month YYYY"; then a line per TAI - UTC step: MJD (as 41317.0),
//     day, month, year of its first day, TAI - UTC [s].
//   - IETF/NIST leap-seconds.list: '#' comments and the special lines "#$ NTP" (last update),
//     "#@ NTP" (expiry) and "#h W W W W W" (SHA-1 of the data, five hex words); then a line per
//     step: its first instant in NTP seconds (since 1900-01-01 00:00 UTC; MJD = NTP / 86400 +
//     15020) and TAI - UTC [s], a comment after '#'. The SHA-1 is of the #$ and #@ values and
//     each data line's two numbers, all whitespace and comments removed (the file's own note);
//     a #h line that does not match is refused.
// Strict: every step on the first day of a month, the table starting 1972-01-01 with 10 s and
// changing by 1 s a step (the core's validate), an expiry given; a malformed line names the file,
// line and column.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/sha1.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/io/text_file.hpp"
#include "dipole/time.hpp"

namespace dipole::io {

/// The formats read_leap_seconds_text tells apart.
enum class leap_second_format : unsigned char { iers_dat, ietf_list };

/// A file's table: the entries (table() views them, with the expiry).
struct leap_second_file {
  std::vector<dipole::leap_second_entry> entries;
  long expires_mjd = 0;
  leap_second_format format = leap_second_format::iers_dat;
  bool hash_checked = false;  ///< leap-seconds.list whose #h line matched

  dipole::leap_second_table table() const noexcept {
    return {entries.data(), entries.size(), expires_mjd};
  }
};

namespace leap_detail {

bool fail(std::string& why, const std::string& file, std::size_t line, std::size_t column,
          const std::string& what, const std::string& allowed);

/// The whitespace-separated tokens of a line, each with its 1-based column.
struct token {
  std::string_view text;
  std::size_t column;
};
std::vector<token> tokens(std::string_view line);

template <class F>
bool for_each_line(std::string_view text, F&& f) {
  std::size_t number = 0, at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == text.npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!f(line, ++number)) return false;
    at = end + 1;
  }
  return true;
}

/// The table checked whole (the core's validate) and its expiry given.
bool finish(leap_second_file& out, const std::string& file, bool expiry_seen,
            const char* expiry_line, std::string& why);

bool entry_of_mjd(long mjd, std::int64_t dat, leap_second_file& out);

constexpr long ntp_origin_mjd = 15020;  ///< 1900-01-01

}  // namespace leap_detail

/// IERS Leap_Second.dat (see the top of this file).
bool read_iers_leap_second_dat(std::string_view text, const std::string& file,
                               leap_second_file& out, std::string& why);

/// IETF/NIST leap-seconds.list (see the top of this file).
bool read_ietf_leap_seconds_list(std::string_view text, const std::string& file,
                                 leap_second_file& out, std::string& why);

/// A text's table, its format detected: leap-seconds.list if a line starts with "#@" or "#$",
/// else Leap_Second.dat.
bool read_leap_seconds_text(std::string_view text, const std::string& file, leap_second_file& out,
                            std::string& why);

/// The same from a file.
inline bool read_leap_seconds_file(const std::string& path, leap_second_file& out,
                                   std::string& why) {
  std::string text;
  return read_text_file(path, text, why) && read_leap_seconds_text(text, path, out, why);
}

}  // namespace dipole::io
