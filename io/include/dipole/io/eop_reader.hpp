#pragma once
// Readers of Earth-orientation files into the core's series (dipole/eop_series.hpp), the
// format told from the content:
//   - IERS finals (finals2000A.all, .data, .daily; finals.all): the fixed columns of the IERS
//     ReadMe (readme.finals2000A): the date (cols 1-6) and MJD (8-15), the Bulletin A flags
//     (17, 58, 96), x_p, y_p (19-27, 38-46 arcsec), UT1 - UTC (59-68 s), LOD (80-86 ms), dX, dY
//     (98-106, 117-125 mas), and the Bulletin B values (x_p, y_p 135-154 arcsec, UT1 - UTC
//     155-165 s, dX, dY 166-185 mas). As astropy's IERS_A does (astropy.utils.iers,
//     IERS_A._combine_a_b_columns): Bulletin B where the line has it, else Bulletin A, and a
//     day is predicted where a Bulletin A value used has flag P. Lines that hold only the date
//     (the days the IERS will fill) are allowed at the end, and left out. Columns 98-125 hold
//     dX, dY in finals2000A but dPsi, dEps of IAU 1980 nutation in finals.all, and the text does
//     not say which: they are read as dX, dY only when the file's name says 2000A.
//   - IERS EOP 20 C04 (eopc04.1962-now, "EOP (IERS) 20 C04" in its '#' header): the fixed
//     columns of its ReadMe: date and hour (1-16), MJD (17-26), x_p, y_p (27-50 arcsec),
//     UT1 - UTC (51-62 s), dX, dY (63-86 arcsec), LOD (111-122 s). Final values: none predicted.
//   - IERS EOP 14 C04 (eopc04_14_IAU2000.62-now, eopc04_14.62-now; "EOP (IERS) 14 C04" in the
//     header before the first data line, which is text or '#' lines): the columns of its
//     FORMAT(3(I4),I7,2(F11.6),2(F12.7),2(F11.6),2(F11.6),2(F11.7),2(F12.6)): year, month, day
//     (1-12), MJD (13-19), x_p, y_p (20-41 arcsec), UT1 - UTC (42-53 s), LOD (54-65 s), dX, dY
//     (66-87 arcsec; dPsi, dEps of IAU 1980 in eopc04_14.62-now, whose column header says so:
//     then they are not read), then their six errors (88-155). Final values: none predicted.
//   - CelesTrak's EOP-All.csv: the header DATE,MJD,X,Y,UT1-UTC,LOD,DPSI,DEPS,DX,DY,DAT,DATA_TYPE,
//     then one day a line: X, Y, DX, DY in arcsec, UT1-UTC and LOD in s, DAT = TAI - UTC [s]
//     (checked against the leap-second table: a file that knows a newer leap second is refused),
//     DATA_TYPE O (observed) or P (predicted).
// Days before 1972-01-01 (where this library has no UTC) are left out. Strict: a malformed line
// is refused with the file, line and column and what is allowed there; the days must increase.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/eop_series.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/io/text_file.hpp"
#include "dipole/time.hpp"

namespace dipole::io {

/// The formats read_eop_text tells apart.
enum class eop_format : unsigned char { iers_finals, iers_c04, celestrak_csv, iers_c04_14 };

constexpr const char* to_string(eop_format f) noexcept {
  switch (f) {
    case eop_format::iers_finals: return "IERS finals";
    case eop_format::iers_c04: return "IERS EOP 20 C04";
    case eop_format::celestrak_csv: return "CelesTrak EOP CSV";
    case eop_format::iers_c04_14: return "IERS EOP 14 C04";
  }
  return "unknown";
}

/// A file's series: the entries (the core's eop_series views them), its format, and the first
/// predicted entry (entries.size() if none).
struct eop_table {
  std::vector<dipole::eop_entry> entries;
  eop_format format = eop_format::iers_finals;
  std::size_t predicted_from = 0;

  dipole::eop_series series() const noexcept { return {entries.data(), entries.size()}; }
};

namespace eop_detail {

constexpr double mas = dipole::rad_per_arcsec * 1e-3;

/// The 1-based columns from..to of line (shorter where the line ends before).
inline std::string_view columns(std::string_view line, std::size_t from, std::size_t to) {
  if (line.size() < from) return {};
  return line.substr(from - 1, (to < line.size() ? to : line.size()) - from + 1);
}
inline bool blank(std::string_view s) noexcept { return s.find_first_not_of(' ') == s.npos; }
std::string_view trim(std::string_view s) noexcept;

/// A refusal: "FILE line N column C: WHAT; allowed: ALLOWED".
bool fail(std::string& why, const std::string& file, std::size_t line, std::size_t column,
          const std::string& what, const std::string& allowed);

/// Reads one line's fields, each by its 1-based columns, refusing with the column.
struct line_reader {
  std::string_view line;
  const std::string& file;
  std::size_t number;
  std::string& why;

  /// A number in columns from..to (blank: optional gives NaN, else refused).
  bool real(std::size_t from, std::size_t to, const char* name, bool optional, double& out) {
    const std::string_view f = columns(line, from, to);
    if (blank(f)) {
      if (optional) {
        out = std::numeric_limits<double>::quiet_NaN();
        return true;
      }
      return fail(why, file, number, from, std::string(name) + " is missing",
                  "a number in columns " + std::to_string(from) + "-" + std::to_string(to));
    }
    if (!parse_finite_double(trim(f), out))
      return fail(why, file, number, from,
                  std::string(name) + " '" + printable(f) + "' is not a number",
                  "a number in columns " + std::to_string(from) + "-" + std::to_string(to));
    return true;
  }
  /// An integer in columns from..to (leading blanks allowed).
  bool integer(std::size_t from, std::size_t to, const char* name, std::int64_t& out) {
    const std::string_view f = columns(line, from, to);
    if (f.size() != to - from + 1 || !parse_integer(trim(f), out))
      return fail(why, file, number, from,
                  std::string(name) + " '" + printable(f) + "' is not an integer",
                  "an integer in columns " + std::to_string(from) + "-" + std::to_string(to));
    return true;
  }
  /// A one-character flag at column c, one of `allowed`.
  bool flag(std::size_t c, const char* name, std::string_view allowed, char& out) {
    const std::string_view f = columns(line, c, c);
    if (f.size() != 1 || allowed.find(f[0]) == allowed.npos)
      return fail(why, file, number, c, std::string(name) + " '" + printable(f) + "' is refused",
                  "one of '" + std::string(allowed) + "'");
    out = f[0];
    return true;
  }
  /// The MJD in columns from..to: a whole day (F.2 with .00), matching the date.
  bool day(std::size_t from, std::size_t to, int year, int month, int day_of_month, long& mjd) {
    double v = 0.0;
    if (!real(from, to, "MJD", false, v)) return false;
    if (!(v == std::floor(v)) || v < 0.0 || v > 3.0e6)
      return fail(why, file, number, from, "MJD " + shortest(v) + " is not a whole day",
                  "the MJD of 0 h UTC of the line's date");
    mjd = long(v);
    if (month < 1 || month > 12 || day_of_month < 1 ||
        day_of_month > dipole::days_in_month(year, month) ||
        dipole::mjd_from_date(year, month, day_of_month) != mjd)
      return fail(why, file, number, 1,
                  "the date " + std::to_string(year) + "-" + std::to_string(month) + "-" +
                      std::to_string(day_of_month) + " is not MJD " + std::to_string(mjd),
                  "the calendar date of the line's MJD");
    return true;
  }
};

/// Splits a text into lines (without '\n' or a final '\r'), calling f(line, number) for each;
/// stops at the first false. A final line break ends the last line, not a new empty one.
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

/// The largest |x_p|, |y_p| accepted [arcsec], as dipole-track's --xp-arcsec, --yp-arcsec: the
/// pole has stayed within 0.6 arcsec of the reference since 1900.
constexpr double max_abs_pole_arcsec = 2.0;

/// The entry appended in day order (and days before 1972 left out); columns for the messages.
struct value_columns {
  std::size_t mjd, xp, yp, dut1;
};
bool append(eop_table& out, const dipole::eop_entry& e, const std::string& file, std::size_t line,
            const value_columns& c, std::string& why);

/// The end of a read: at least one day, and where the predictions start.
bool finish(eop_table& out, const std::string& file, std::string& why);

inline bool contains(std::string_view text, std::string_view what) noexcept {
  return text.find(what) != text.npos;
}

}  // namespace eop_detail

/// The IERS finals format (see the top of this file); `dxdy`: columns 98-125 are dX, dY
/// (finals2000A), else they are not read (finals.all's dPsi, dEps).
bool read_iers_finals(std::string_view text, const std::string& file, bool dxdy, eop_table& out,
                      std::string& why);

/// The IERS EOP 20 C04 format (see the top of this file).
bool read_iers_c04(std::string_view text, const std::string& file, eop_table& out,
                   std::string& why);

namespace eop_detail {
/// The header of an EOP 14 C04 text: the lines before its first data line (one that starts
/// with a digit, the year).
std::string_view c04_14_header(std::string_view text) noexcept;
}  // namespace eop_detail

/// The IERS EOP 14 C04 format (see the top of this file): dX, dY read unless the column header
/// names dPsi, dEps (the IAU 1980 file).
bool read_iers_c04_14(std::string_view text, const std::string& file, eop_table& out,
                      std::string& why);

/// CelesTrak's EOP CSV (see the top of this file); DAT checked against `table`.
bool read_celestrak_eop_csv(
    std::string_view text, const std::string& file, eop_table& out, std::string& why,
    const dipole::leap_second_table& table = dipole::default_leap_seconds());

/// The format of a text: CelesTrak's CSV if it starts with "DATE,MJD,", EOP 20 C04 if it
/// starts with a '#' header that names "20 C04", EOP 14 C04 if the lines before its first data
/// line (one starting with a digit) name "14 C04", IERS finals if its first line has the
/// finals layout (cols 1-6 the date, col 7 blank, an MJD with its '.' in col 13).
bool detect_eop_format(std::string_view text, const std::string& file, eop_format& out,
                       std::string& why);

/// A text's series, its format detected (`file` names it in messages and, for the finals
/// format, says whether columns 98-125 are dX, dY: a name with "2000A"); a TAI - UTC column
/// (CelesTrak's) is checked against `table`.
bool read_eop_text(std::string_view text, const std::string& file, eop_table& out, std::string& why,
                   const dipole::leap_second_table& table = dipole::default_leap_seconds());

/// The same from a file.
inline bool read_eop_file(const std::string& path, eop_table& out, std::string& why,
                          const dipole::leap_second_table& table = dipole::default_leap_seconds()) {
  std::string text;
  return read_text_file(path, text, why) && read_eop_text(text, path, out, why, table);
}

}  // namespace dipole::io
