#pragma once
// Readers of spherical-harmonic coefficient files, for a model at run time
// (dipole/sh_model.hpp):
//   - NOAA's WMM format (.COF: WMM2010 ... WMM2025, WMMHR2025): a header line
//     `epoch model-name release-date`, then `n m g h dg/dt dh/dt` per line [nT, nT/yr], ended by
//     lines of 9s (NOAA's WMM2025 report; data/PROVENANCE.md). One epoch plus a linear SV; the
//     model is valid for the epoch to epoch + 5 years, with no warning band (as wmm2025).
//   - IAGA's IGRF table (igrf14coeffs.txt, data/PROVENANCE.md): '#' comments, a `c/s deg ord`
//     line, the epoch line `g/h n m 1900.0 ... 2025.0 2025-30`, then `g|h n m` and one value per
//     epoch [nT] and the SV [nT/yr]. Valid from the first epoch to the last + 10 years, with a
//     warning after the last + 5 (the rule of the official igrf14syn, as the compiled-in igrf14).
//   - IAGA's SHC format (IGRF's and its candidate models' SHC files; read_shc_text below).
// Strict: every (n, m) up to the file's highest degree exactly once, numbers that are plain
// decimals, nothing after the end lines; a refusal is one line naming the file, the line and what
// is wrong. The numbers are converted as the compiler converts the compiled-in tables' literals
// (correctly rounded to long double), so a compiled-in set's own file gives its model to the bit.

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/strict_number.hpp"
#include "dipole/io/text_file.hpp"
#include "dipole/sh_model.hpp"

namespace dipole::io {

namespace sh_file_detail {

std::vector<std::string_view> split(std::string_view line);

/// A plain decimal: optional '-', digits, optionally '.' and digits (the files' only form).
bool plain_decimal(std::string_view t) noexcept;

/// The decimal as long double, correctly rounded (as the compiled-in literals are).
bool decimal_value(std::string_view t, long double& out);

/// A degree or order: digits only, at most 3 of them.
bool small_integer(std::string_view t, int& out) noexcept;

inline std::string at(const std::string& file, int line) {
  return file + " line " + std::to_string(line) + ": ";
}

/// The rows as read, before they become a table.
struct rows {
  std::vector<char> kind;
  std::vector<unsigned char> degree, order;
  std::vector<long double> values;
  std::vector<int> line_of;  ///< the file line of each row
};

/// Marks coefficient (n, m; h or g) as read, growing `seen` (indexed 2 tri(n, m) + h) to n;
/// false when it was read before.
bool first_reading(std::vector<char>& seen, int n, int m, bool is_h);

/// Appends fields [first, first + count) of a row to r.values; a field that is not a plain
/// decimal is refused naming its 1-based column, after `where` (the file and line).
bool append_values(const std::vector<std::string_view>& f, std::size_t first, int count,
                   const std::string& where, rows& r, std::string& why);

/// Records a row's coefficient (its values already appended) and its file line.
void add_row(rows& r, char kind, int n, int m, int line);

/// Every (n, m) with n <= N, m <= n, present once: flags by tri(n, m) and kind.
bool complete(const rows& r, int N, const std::string& file, int last_line, std::string& why);

bool make_table(const rows& r, igrf_coefficient_set set, const std::string& file,
                sh_coefficient_table& out, std::string& why);

/// A set name from a model name: lower case, letters and digits only ("WMM-2025" -> "wmm2025").
std::string set_name_of(std::string_view display);

/// The lines of a text (\n separated; a final line without \n counts).
std::vector<std::string_view> lines_of(std::string_view text);

inline bool blank(std::string_view line) { return split(line).empty(); }

bool nines(std::string_view line);

}  // namespace sh_file_detail

/// Reads a WMM-format .COF text into `out`; false and a one-line `why` if it is not one.
bool read_wmm_cof_text(std::string_view text, const std::string& file, sh_coefficient_table& out,
                       std::string& why);

/// Reads an IAGA IGRF coefficient table (igrf14coeffs.txt's format) into `out`.
bool read_igrf_table_text(std::string_view text, const std::string& file, sh_coefficient_table& out,
                          std::string& why);

/// Reads an SHC file (IAGA's format for IGRF and its candidate models, also CHAOS's) into `out`:
/// '#' comment lines, the header `N_min N_max N_times spline_order N_step` (optionally the
/// validity's start and end years after them), the line of the N_times times [decimal years],
/// then rows `n m` and one value per time [nT], h_n^|m| in the rows with m < 0. The library's
/// time rule is IGRF's, so: N_min 1; spline order 1 (one time) or 2 (piecewise linear between
/// the times, which are whole years equally spaced; N_step, the knot spacing of higher orders,
/// is read and not used); B-splines of higher order (CHAOS's core field, order 6) are refused.
/// Valid from the first time to the last (no extrapolation: IGRF's SHC files carry the
/// predicted epoch as their last time), or to the header's validity end if it is later than
/// the last time; the rate after the last time is the last segment's slope (0 for one time).
bool read_shc_text(std::string_view text, const std::string& file, sh_coefficient_table& out,
                   std::string& why);

/// Whether a line is an SHC header: five integers (or five and two decimals).
bool is_shc_header(std::string_view line);

/// Reads any of the formats, told apart by the first line that is neither blank nor a '#'
/// comment: `c/s` or `g/h` starts an IGRF table, five integers an SHC file, anything else is
/// read as a WMM .COF.
bool read_sh_coefficient_text(std::string_view text, const std::string& file,
                              sh_coefficient_table& out, std::string& why);

/// The same from a file (read whole).
inline bool read_sh_coefficient_file(const std::string& path, sh_coefficient_table& out,
                                     std::string& why) {
  std::string text;
  return read_text_file(path, text, why) && read_sh_coefficient_text(text, path, out, why);
}

}  // namespace dipole::io
