#pragma once
// Two-line element sets (TLE): parsing the fixed-column text into a plain struct of numbers.
//
// The format is the one NORAD/USSPACECOM distributes (described in Hoots & Roehrich, Spacetrack
// Report #3, 1980, and in Vallado et al., "Revisiting Spacetrack Report #3", AIAA 2006-6753,
// appendix; columns below are 1-based as those documents count them). Every field is stored in SI
// or in the unit its member name states. Parsing allocates nothing and throws nothing: a bad line
// gives a tle_error naming the line, the column and what the column must hold.
//
// A TLE is one encoding of a GP element set (dipole/gp_elements.hpp): parse_tle yields either
// this column-level record (`tle`, with the TLE's own epoch fields) or the format-free
// gp_elements (to_gp_elements of it). Propagation is separate (dipole/sgp4.hpp): these are mean
// elements of the SGP4 theory, which only make sense to that propagator.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dipole/constants.hpp"
#include "dipole/gp_elements.hpp"
#include "dipole/instant.hpp"
#include "dipole/time.hpp"

namespace dipole {

/// What is wrong with a TLE, if anything.
enum class tle_problem {
  none,
  line_length,         ///< a data line is not 69 characters long (a trailing '\r' is ignored)
  checksum,            ///< column 69 is not the sum of the digits (and '-' as 1) modulo 10
  line_number,         ///< column 1 is not '1' on the first data line, '2' on the second
  catalog_mismatch,    ///< the catalogue numbers of lines 1 and 2 differ (columns 3-7)
  expected_digit,      ///< a column that must hold a digit holds something else
  expected_space,      ///< a separator column that must be blank is not
  letter_in_number,    ///< a letter where a number's digit, sign or point is required
  expected_sign,       ///< a sign column holds something other than ' ', '+' or '-'
  expected_point,      ///< a column that must hold the decimal point does not
  bad_alpha5,          ///< the first catalogue character is a letter not allowed (I, O) or lower
  bad_classification,  ///< column 8 of line 1 is not 'U', 'C', 'S' or blank
  name_too_long,       ///< the name line has more than 24 characters (after a "0 " prefix)
  missing_line,        ///< the text has fewer than two data lines
  epoch_day_range      ///< the epoch's day of year (columns 21-23) is not in 1..days in the year
};

/// The result of parsing: ok() or the first problem found, with its place.
struct tle_error {
  tle_problem problem = tle_problem::none;
  int line = 0;    ///< 1 or 2 for the data lines, 0 for the name line
  int column = 0;  ///< 1-based column of the offending character (0: the whole line)

  constexpr bool ok() const noexcept { return problem == tle_problem::none; }
};

/// A short description of a problem, e.g. "checksum does not match".
constexpr const char* to_string(tle_problem p) noexcept {
  switch (p) {
    case tle_problem::none: return "no error";
    case tle_problem::line_length: return "line is not 69 characters long";
    case tle_problem::checksum: return "checksum does not match (digits summed, '-' as 1, mod 10)";
    case tle_problem::line_number: return "line number must be 1 on line 1 and 2 on line 2";
    case tle_problem::catalog_mismatch: return "catalogue numbers of lines 1 and 2 differ";
    case tle_problem::expected_digit: return "a digit is required";
    case tle_problem::expected_space: return "a blank is required";
    case tle_problem::letter_in_number: return "a letter where a number is required";
    case tle_problem::expected_sign: return "a sign (' ', '+' or '-') is required";
    case tle_problem::expected_point: return "a decimal point is required";
    case tle_problem::bad_alpha5: return "Alpha-5 catalogue letter must be A-Z without I and O";
    case tle_problem::bad_classification: return "classification must be U, C, S or blank";
    case tle_problem::name_too_long: return "name line longer than 24 characters";
    case tle_problem::missing_line: return "two data lines are required";
    case tle_problem::epoch_day_range:
      return "epoch day of year must be 1..365 (1..366 in a leap year)";
  }
  return "unknown";
}

/// One element set. Angles in radians, rates in SI, epoch as year and day of year (UTC).
struct tle {
  char name[25] = {};  ///< satellite name from a three-line set (up to 24 characters), else empty
  std::uint32_t catalog_number = 0;       ///< NORAD catalogue number, Alpha-5 decoded (0..339999)
  char classification = ' ';              ///< 'U' unclassified, 'C', 'S', or ' '
  char international_designator[9] = {};  ///< columns 10-17 of line 1, trailing blanks removed
  int epoch_year = 0;                     ///< four-digit year: 57-99 -> 19xx, 00-56 -> 20xx
  double epoch_day_of_year = 0;           ///< day of year with fraction, 1.0 = 1 January 0h UTC
  double epoch_jd_day = 0;                ///< Julian date of 0h UTC of the epoch's day (ends in .5)
  double epoch_day_fraction = 0;          ///< fraction of that day (columns 25-32 exactly)
  double mean_motion_dot_rad_s2 = 0;      ///< first time derivative of mean motion [rad/s^2]
  double mean_motion_ddot_rad_s3 = 0;     ///< second time derivative of mean motion [rad/s^3]
  double bstar_per_earth_radius = 0;      ///< SGP4 drag term B* [1 / Earth radius]
  int ephemeris_type = 0;                 ///< column 63 of line 1 (0 or blank for SGP4 sets)
  int element_set_number = 0;             ///< columns 65-68 of line 1
  double inclination_rad = 0;             ///< mean inclination [rad]
  double raan_rad = 0;                    ///< mean right ascension of the ascending node [rad]
  double eccentricity = 0;                ///< mean eccentricity [1]
  double arg_perigee_rad = 0;             ///< mean argument of perigee [rad]
  double mean_anomaly_rad = 0;            ///< mean mean anomaly [rad]
  double mean_motion_rad_s = 0;           ///< Kozai mean mean motion [rad/s]
  std::uint32_t revolution_number = 0;    ///< revolution number at epoch (columns 64-68 of line 2)

  /// The epoch as days since 1950 January 0.0 UTC (JD 2433281.5), the time SGP4's
  /// initialisation takes, computed as the reference implementations compute it: the Julian
  /// date (day + fraction, one rounding to double, ~4.7e-10 day) less 2433281.5. The verification
  /// set (tcppver.out) was generated so; the exact sum differs by up to 2.3e-10 day, which moves
  /// deep-space states by up to 4e-6 km through the lunar-solar phases.
  double epoch_days_since_1950() const noexcept {
    return (epoch_jd_day + epoch_day_fraction) - 2433281.5;
  }

  /// The epoch as a two-part UTC Julian date (0 h of the day, fraction of the day), the form
  /// dipole/time.hpp and dipole/earth_orientation.hpp take. The fraction is the TLE's fraction
  /// of 86400 s (element sets carry no leap-second information).
  constexpr julian_date epoch_utc() const noexcept { return {epoch_jd_day, epoch_day_fraction}; }
};

/// Seconds from the element set's epoch to the UTC instant utc (negative before the epoch), the
/// time basic_sgp4::propagate_s takes. Days count 86400 s: SGP4's time argument is UTC-based and
/// ignores a leap second between the epoch and utc, as the element sets themselves do. Within a
/// day that ends with a leap second a julian_date's fraction is of 86401 s (time.hpp), which
/// this reads as of 86400 s (up to 1 s off on that day): seconds_since_epoch(gp_elements,
/// instant) (dipole/gp_elements.hpp) counts exactly.
constexpr double seconds_since_epoch(const tle& t, const julian_date& utc) noexcept {
  return ((utc.jd1 - t.epoch_jd_day) + (utc.jd2 - t.epoch_day_fraction)) * seconds_per_day;
}

/// Options of parse_tle.
struct tle_parse_options {
  /// Verify the column-69 checksums. Only hand-edited test sets need this false.
  bool verify_checksum = true;
};

namespace detail::tle_parse {

constexpr bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
constexpr bool is_letter(char c) noexcept {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

/// The error for a character that should have been a digit at 0-based index i of line L.
constexpr tle_error not_a_digit(int line, std::size_t i, char c) noexcept {
  return {is_letter(c) ? tle_problem::letter_in_number : tle_problem::expected_digit, line,
          static_cast<int>(i) + 1};
}

/// 10^k for k in 0..22, each exact in double.
constexpr double exact_power_of_ten(int k) noexcept {
  double p = 1.0;
  for (int j = 0; j < k; ++j) p *= 10.0;
  return p;
}

/// A line without its trailing '\r' (files written on Windows).
constexpr std::string_view without_cr(std::string_view s) noexcept {
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  return s;
}

/// The column-69 checksum of a 69-character line: digits summed, '-' counting 1, modulo 10.
constexpr int checksum_of(std::string_view line) noexcept {
  int sum = 0;
  for (std::size_t i = 0; i < 68; ++i) {
    const char c = line[i];
    if (is_digit(c)) sum += c - '0';
    if (c == '-') sum += 1;
  }
  return sum % 10;
}

/// Reads columns [first, last] (1-based, inclusive) of a line.
class columns {
 public:
  constexpr columns(std::string_view line, int line_number) noexcept
      : line_(line), number_(line_number) {}

  /// A blank separator column.
  constexpr tle_error space(int column) const noexcept {
    if (at(column) != ' ') return {tle_problem::expected_space, number_, column};
    return {};
  }

  /// An unsigned integer: leading blanks, then digits only (all blank reads as 0 if allowed).
  constexpr tle_error unsigned_integer(int first, int last, std::uint32_t& out,
                                       bool all_blank_ok) const noexcept {
    std::uint32_t v = 0;
    int c = first;
    while (c <= last && at(c) == ' ') ++c;
    if (c > last) {
      if (!all_blank_ok) return {tle_problem::expected_digit, number_, last};
      out = 0;
      return {};
    }
    for (; c <= last; ++c) {
      const char ch = at(c);
      if (!is_digit(ch)) return not_a_digit(number_, static_cast<std::size_t>(c - 1), ch);
      v = v * 10u + static_cast<std::uint32_t>(ch - '0');
    }
    out = v;
    return {};
  }

  /// A decimal number "[blanks][sign][digits][.digits]" in columns [first, last], with at least
  /// one digit. The digits form one integer divided by an exact power of ten: a single rounding,
  /// so the double is the correctly rounded value of the text (up to 15 digits).
  constexpr tle_error decimal(int first, int last, double& out) const noexcept {
    int c = first;
    while (c <= last && at(c) == ' ') ++c;
    bool negative = false;
    if (c <= last && (at(c) == '-' || at(c) == '+')) {
      negative = at(c) == '-';
      ++c;
    }
    std::uint64_t mantissa = 0;
    int digits = 0;
    int fraction_digits = 0;
    bool seen_point = false;
    for (; c <= last; ++c) {
      const char ch = at(c);
      if (ch == '.' && !seen_point) {
        seen_point = true;
        continue;
      }
      if (!is_digit(ch)) return not_a_digit(number_, static_cast<std::size_t>(c - 1), ch);
      mantissa = mantissa * 10u + static_cast<std::uint64_t>(ch - '0');
      ++digits;
      if (seen_point) ++fraction_digits;
    }
    if (digits == 0) return {tle_problem::expected_digit, number_, last};
    const double v = static_cast<double>(mantissa) / exact_power_of_ten(fraction_digits);
    out = negative ? -v : v;
    return {};
  }

  /// Digits with an implied leading decimal point: "0000884" -> 0.0000884.
  constexpr tle_error implied_point(int first, int last, double& out) const noexcept {
    std::uint64_t mantissa = 0;
    for (int c = first; c <= last; ++c) {
      const char ch = at(c);
      if (!is_digit(ch)) return not_a_digit(number_, static_cast<std::size_t>(c - 1), ch);
      mantissa = mantissa * 10u + static_cast<std::uint64_t>(ch - '0');
    }
    out = static_cast<double>(mantissa) / exact_power_of_ten(last - first + 1);
    return {};
  }

  /// The implied-point, implied-exponent field of 8 columns "SMMMMMSE" (e.g. " 28098-4" =
  /// 0.28098e-4, "-13525-3" = -0.13525e-3): a sign, five mantissa digits with the point before
  /// them, the exponent's sign and one exponent digit. Blank mantissa digits read as 0 (older
  /// sets write "00000 0" or blanks for a zero term).
  constexpr tle_error implied_exponent(int first, double& out) const noexcept {
    const char sign = at(first);
    if (sign != ' ' && sign != '+' && sign != '-') {
      return {is_letter(sign) ? tle_problem::letter_in_number : tle_problem::expected_sign, number_,
              first};
    }
    std::uint64_t mantissa = 0;
    for (int c = first + 1; c <= first + 5; ++c) {
      const char ch = at(c);
      if (ch == ' ') {
        mantissa *= 10u;
        continue;
      }
      if (!is_digit(ch)) return not_a_digit(number_, static_cast<std::size_t>(c - 1), ch);
      mantissa = mantissa * 10u + static_cast<std::uint64_t>(ch - '0');
    }
    const char exp_sign = at(first + 6);
    if (exp_sign != ' ' && exp_sign != '+' && exp_sign != '-') {
      return {is_letter(exp_sign) ? tle_problem::letter_in_number : tle_problem::expected_sign,
              number_, first + 6};
    }
    const char exp_digit = at(first + 7);
    if (!is_digit(exp_digit)) {
      return not_a_digit(number_, static_cast<std::size_t>(first + 7 - 1), exp_digit);
    }
    // value = mantissa * 10^(e - 5): one exact integer scaled by one exact power of ten.
    const int e = (exp_sign == '-' ? -1 : 1) * (exp_digit - '0') - 5;
    const double m = static_cast<double>(mantissa);
    const double v = e >= 0 ? m * exact_power_of_ten(e) : m / exact_power_of_ten(-e);
    out = sign == '-' ? -v : v;
    return {};
  }

  /// The catalogue number in columns 3-7: five digits (leading blanks allowed), or Alpha-5, a
  /// letter A-Z without I and O standing for 10..33 followed by four digits.
  constexpr tle_error catalog(std::uint32_t& out) const noexcept {
    const char first = at(3);
    if (is_letter(first)) {
      if (first < 'A' || first > 'Z' || first == 'I' || first == 'O') {
        return {tle_problem::bad_alpha5, number_, 3};
      }
      // A=10 .. H=17, J=18 .. N=22, P=23 .. Z=33 (I and O skipped, they look like 1 and 0).
      int value = 10 + (first - 'A');
      if (first > 'I') --value;
      if (first > 'O') --value;
      std::uint32_t low = 0;
      for (int c = 4; c <= 7; ++c) {
        const char ch = at(c);
        if (!is_digit(ch)) return not_a_digit(number_, static_cast<std::size_t>(c - 1), ch);
        low = low * 10u + static_cast<std::uint32_t>(ch - '0');
      }
      out = static_cast<std::uint32_t>(value) * 10000u + low;
      return {};
    }
    return unsigned_integer(3, 7, out, false);
  }

  constexpr char at(int column) const noexcept {
    return line_[static_cast<std::size_t>(column - 1)];
  }

 private:
  std::string_view line_;
  int number_;
};

/// Length, line number and checksum of one data line.
constexpr tle_error check_line(std::string_view line, int number,
                               const tle_parse_options& options) noexcept {
  if (line.size() != 69) return {tle_problem::line_length, number, 0};
  if (line[0] != static_cast<char>('0' + number)) return {tle_problem::line_number, number, 1};
  if (options.verify_checksum) {
    const char c = line[68];
    if (!is_digit(c) || c - '0' != checksum_of(line)) return {tle_problem::checksum, number, 69};
  }
  return {};
}

#define DIPOLE_TLE_TRY(expr)               \
  do {                                     \
    const ::dipole::tle_error e_ = (expr); \
    if (!e_.ok()) return e_;               \
  } while (false)

inline tle_error parse_line1(std::string_view line, tle& out) noexcept {
  const columns col(line, 1);
  DIPOLE_TLE_TRY(col.space(2));
  DIPOLE_TLE_TRY(col.catalog(out.catalog_number));
  const char cls = col.at(8);
  if (cls != 'U' && cls != 'C' && cls != 'S' && cls != ' ') {
    return {tle_problem::bad_classification, 1, 8};
  }
  out.classification = cls;
  DIPOLE_TLE_TRY(col.space(9));
  std::size_t n = 0;
  for (int c = 10; c <= 17; ++c) out.international_designator[n++] = col.at(c);
  while (n > 0 && out.international_designator[n - 1] == ' ') --n;
  out.international_designator[n] = '\0';
  DIPOLE_TLE_TRY(col.space(18));
  // Epoch: two-digit year (columns 19-20), day of year with fraction (21-32).
  for (int c = 19; c <= 20; ++c) {
    if (!is_digit(col.at(c))) return not_a_digit(1, static_cast<std::size_t>(c - 1), col.at(c));
  }
  const int yy = (col.at(19) - '0') * 10 + (col.at(20) - '0');
  out.epoch_year = yy < 57 ? 2000 + yy : 1900 + yy;
  // Day of year DDD.DDDDDDDD: the whole day (leading blanks allowed) and the fraction apart,
  // each exact or correctly rounded.
  std::uint32_t day = 0;
  DIPOLE_TLE_TRY(col.unsigned_integer(21, 23, day, false));
  // Day 1 is 1 January; the fraction (columns 25-32) is below one day, so a day within
  // 1..days_in_year keeps the instant inside the epoch's year (day 366 in leap years only).
  if (day < 1 || day > static_cast<std::uint32_t>(days_in_year(out.epoch_year))) {
    return {tle_problem::epoch_day_range, 1, 21};
  }
  if (col.at(24) != '.') {
    return {is_letter(col.at(24)) ? tle_problem::letter_in_number : tle_problem::expected_point, 1,
            24};
  }
  DIPOLE_TLE_TRY(col.implied_point(25, 32, out.epoch_day_fraction));
  out.epoch_day_of_year = static_cast<double>(day) + out.epoch_day_fraction;
  // JD of 0h of day 1 of the year: 1950 January 1.0 is JD 2433282.5, plus 365 days a year and
  // one per leap year passed (every fourth year is one within 1957..2056).
  const int years = out.epoch_year - 1950;
  const int leap_days = (out.epoch_year - 1 - 1948) / 4;  // leap years 1952 .. epoch_year - 1
  out.epoch_jd_day =
      2433281.5 + static_cast<double>(365 * years + leap_days) + static_cast<double>(day);
  DIPOLE_TLE_TRY(col.space(33));
  // ndot/2 in rev/day^2 (columns 34-43), nddot/6 in rev/day^3 (45-52, implied point/exponent).
  double ndot_half_rev_day2 = 0;
  DIPOLE_TLE_TRY(col.decimal(34, 43, ndot_half_rev_day2));
  DIPOLE_TLE_TRY(col.space(44));
  double nddot_sixth_rev_day3 = 0;
  DIPOLE_TLE_TRY(col.implied_exponent(45, nddot_sixth_rev_day3));
  DIPOLE_TLE_TRY(col.space(53));
  DIPOLE_TLE_TRY(col.implied_exponent(54, out.bstar_per_earth_radius));
  DIPOLE_TLE_TRY(col.space(62));
  const char eph = col.at(63);
  if (eph != ' ' && !is_digit(eph)) return not_a_digit(1, 62, eph);
  out.ephemeris_type = eph == ' ' ? 0 : eph - '0';
  DIPOLE_TLE_TRY(col.space(64));
  std::uint32_t set_number = 0;
  DIPOLE_TLE_TRY(col.unsigned_integer(65, 68, set_number, true));
  out.element_set_number = static_cast<int>(set_number);
  const double rev = 2.0 * static_cast<double>(constants::pi);
  out.mean_motion_dot_rad_s2 = 2.0 * ndot_half_rev_day2 * rev / (seconds_per_day * seconds_per_day);
  out.mean_motion_ddot_rad_s3 =
      6.0 * nddot_sixth_rev_day3 * rev / (seconds_per_day * seconds_per_day * seconds_per_day);
  return {};
}

inline tle_error parse_line2(std::string_view line, tle& out) noexcept {
  const columns col(line, 2);
  DIPOLE_TLE_TRY(col.space(2));
  std::uint32_t catalog = 0;
  DIPOLE_TLE_TRY(col.catalog(catalog));
  if (catalog != out.catalog_number) return {tle_problem::catalog_mismatch, 2, 3};
  DIPOLE_TLE_TRY(col.space(8));
  const double deg = static_cast<double>(constants::pi) / 180.0;
  double inclination_deg = 0, raan_deg = 0, arg_perigee_deg = 0, mean_anomaly_deg = 0;
  DIPOLE_TLE_TRY(col.decimal(9, 16, inclination_deg));
  DIPOLE_TLE_TRY(col.space(17));
  DIPOLE_TLE_TRY(col.decimal(18, 25, raan_deg));
  DIPOLE_TLE_TRY(col.space(26));
  DIPOLE_TLE_TRY(col.implied_point(27, 33, out.eccentricity));
  DIPOLE_TLE_TRY(col.space(34));
  DIPOLE_TLE_TRY(col.decimal(35, 42, arg_perigee_deg));
  DIPOLE_TLE_TRY(col.space(43));
  DIPOLE_TLE_TRY(col.decimal(44, 51, mean_anomaly_deg));
  DIPOLE_TLE_TRY(col.space(52));
  double mean_motion_rev_day = 0;
  DIPOLE_TLE_TRY(col.decimal(53, 63, mean_motion_rev_day));
  DIPOLE_TLE_TRY(col.unsigned_integer(64, 68, out.revolution_number, true));
  out.inclination_rad = inclination_deg * deg;
  out.raan_rad = raan_deg * deg;
  out.arg_perigee_rad = arg_perigee_deg * deg;
  out.mean_anomaly_rad = mean_anomaly_deg * deg;
  out.mean_motion_rad_s =
      mean_motion_rev_day * (2.0 * static_cast<double>(constants::pi)) / seconds_per_day;
  return {};
}

#undef DIPOLE_TLE_TRY

}  // namespace detail::tle_parse

/// Parses a two-line element set. `out` is fully written on success; on error its contents are
/// unspecified. A trailing '\r' on a line is ignored; anything else makes the length wrong.
inline tle_error parse_tle(std::string_view line1, std::string_view line2, tle& out,
                           const tle_parse_options& options = {}) noexcept {
  namespace p = detail::tle_parse;
  line1 = p::without_cr(line1);
  line2 = p::without_cr(line2);
  tle parsed;
  if (const tle_error e = p::check_line(line1, 1, options); !e.ok()) return e;
  if (const tle_error e = p::check_line(line2, 2, options); !e.ok()) return e;
  if (const tle_error e = p::parse_line1(line1, parsed); !e.ok()) return e;
  if (const tle_error e = p::parse_line2(line2, parsed); !e.ok()) return e;
  out = parsed;
  return {};
}

/// Parses a three-line element set: a name line (an optional "0 " prefix and trailing blanks
/// are dropped; at most 24 characters remain) followed by the two data lines.
inline tle_error parse_tle(std::string_view name_line, std::string_view line1,
                           std::string_view line2, tle& out,
                           const tle_parse_options& options = {}) noexcept {
  name_line = detail::tle_parse::without_cr(name_line);
  if (name_line.size() >= 2 && name_line[0] == '0' && name_line[1] == ' ') {
    name_line.remove_prefix(2);
  }
  while (!name_line.empty() && name_line.back() == ' ') name_line.remove_suffix(1);
  if (name_line.size() > 24) return {tle_problem::name_too_long, 0, 25};
  tle parsed;
  if (const tle_error e = parse_tle(line1, line2, parsed, options); !e.ok()) return e;
  for (std::size_t i = 0; i < name_line.size(); ++i) parsed.name[i] = name_line[i];
  parsed.name[name_line.size()] = '\0';
  out = parsed;
  return {};
}

/// Parses the first element set in a block of text: two data lines, or a name line and two data
/// lines (a line is a name line when it does not start with "1 "). Blank lines are skipped.
inline tle_error parse_tle_text(std::string_view text, tle& out,
                                const tle_parse_options& options = {}) noexcept {
  std::string_view lines[3];
  std::size_t count = 0;
  while (!text.empty() && count < 3) {
    const std::size_t end = text.find('\n');
    const std::string_view line = detail::tle_parse::without_cr(
        text.substr(0, end == std::string_view::npos ? text.size() : end));
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    if (line.find_first_not_of(' ') == std::string_view::npos) continue;
    lines[count++] = line;
    if (count == 2 && lines[0].size() >= 2 && lines[0][0] == '1' && lines[0][1] == ' ') break;
  }
  if (count < 2) return {tle_problem::missing_line, static_cast<int>(count) + 1, 0};
  if (lines[0].size() >= 2 && lines[0][0] == '1' && lines[0][1] == ' ') {
    return parse_tle(lines[0], lines[1], out, options);
  }
  if (count < 3) return {tle_problem::missing_line, 2, 0};
  return parse_tle(lines[0], lines[1], lines[2], out, options);
}

/// The catalogue number written in five TLE columns: five digits (leading blanks allowed), or
/// Alpha-5, a letter A-Z without I and O standing for 10..33 followed by four digits
/// (0 .. 339999), by the parser's own rule for columns 3-7 of line 1.
constexpr tle_error decode_catalog_number(std::string_view five, std::uint32_t& out) noexcept {
  if (five.size() != 5) return {tle_problem::line_length, 1, 3};
  char line[8] = {'1', ' ', five[0], five[1], five[2], five[3], five[4], ' '};
  return detail::tle_parse::columns(std::string_view(line, 8), 1).catalog(out);
}

/// The catalogue number n as a TLE writes it in five columns: five digits below 100000, Alpha-5
/// up to 339999 (the inverse of decode_catalog_number); false above.
constexpr bool encode_catalog_number(std::uint32_t n, char (&out)[6]) noexcept {
  if (n > 339999) return false;
  constexpr char letters[] = "ABCDEFGHJKLMNPQRSTUVWXYZ";  // 10..33, without I and O
  std::uint32_t low = n;
  if (n >= 100000) {
    out[0] = letters[n / 10000 - 10];
    low = n % 10000;
  } else {
    out[0] = char('0' + n / 10000);
    low = n % 10000;
  }
  for (int k = 4; k >= 1; --k, low /= 10) out[k] = char('0' + low % 10);
  out[5] = '\0';
  return true;
}

/// The epoch's UTC day and time, exactly. Columns 25-32 hold eight decimals of a day, whole
/// multiples of 864 microseconds: exact in picoseconds (the day counts 86400 s, as SGP4's time
/// does).
inline utc_day_time tle_epoch_utc(const tle& t) noexcept {
  const long mjd = long(std::llround(t.epoch_jd_day - 2400000.5));
  const std::int64_t units = std::llround(t.epoch_day_fraction * 1e8);  // of 1e-8 day
  return {mjd, units * 864000000};                                      // 1e-8 day in ps
}

/// The element set's epoch as an exact instant (epochs from 1972 on).
inline tai_instant tle_epoch_instant(const tle& t) noexcept { return instant_of(tle_epoch_utc(t)); }

namespace detail::tle_parse {

/// A TLE designator "YYNNNP{PP}" (launch year, launch number, piece) as COSPAR writes it,
/// "YYYY-NNNP{PP}", by the epoch's year rule (57-99 -> 19xx, 00-56 -> 20xx); false if the text
/// is not of that shape.
constexpr bool cospar_designator(const char* tle_text, char (&out)[12]) noexcept {
  std::size_t n = 0;
  while (tle_text[n] != '\0') ++n;
  if (n < 6 || n > 8) return false;
  for (std::size_t i = 0; i < 5; ++i)
    if (!is_digit(tle_text[i])) return false;
  for (std::size_t i = 5; i < n; ++i)
    if (tle_text[i] < 'A' || tle_text[i] > 'Z') return false;
  const int yy = (tle_text[0] - '0') * 10 + (tle_text[1] - '0');
  const char* century = yy < 57 ? "20" : "19";
  std::size_t k = 0;
  out[k++] = century[0];
  out[k++] = century[1];
  out[k++] = tle_text[0];
  out[k++] = tle_text[1];
  out[k++] = '-';
  for (std::size_t i = 2; i < n; ++i) out[k++] = tle_text[i];
  out[k] = '\0';
  return true;
}

}  // namespace detail::tle_parse

/// The GP element set a TLE encodes: every field carried over in the same unit, the epoch
/// exactly (tle_epoch_utc), the designator in COSPAR form, the theory SGP4 (a TLE names none;
/// its column 63 ephemeris type is kept, so an SGP4-XP set, type 4, is still refused).
inline gp_elements to_gp_elements(const tle& t) noexcept {
  gp_elements g;
  for (std::size_t i = 0; i < sizeof t.name; ++i) g.object_name[i] = t.name[i];
  if (!detail::tle_parse::cospar_designator(t.international_designator,
                                            g.international_designator)) {
    for (std::size_t i = 0; i < sizeof t.international_designator; ++i)
      g.international_designator[i] = t.international_designator[i];
  }
  g.catalog_number = t.catalog_number;
  g.classification = t.classification;
  g.epoch = tle_epoch_utc(t);
  g.mean_motion_rad_s = t.mean_motion_rad_s;
  g.eccentricity = t.eccentricity;
  g.inclination_rad = t.inclination_rad;
  g.raan_rad = t.raan_rad;
  g.arg_perigee_rad = t.arg_perigee_rad;
  g.mean_anomaly_rad = t.mean_anomaly_rad;
  g.bstar_per_earth_radius = t.bstar_per_earth_radius;
  g.mean_motion_dot_rad_s2 = t.mean_motion_dot_rad_s2;
  g.mean_motion_ddot_rad_s3 = t.mean_motion_ddot_rad_s3;
  g.element_set_number = static_cast<std::uint32_t>(t.element_set_number);
  g.revolution_number = t.revolution_number;
  g.ephemeris_type = t.ephemeris_type;
  g.theory = mean_element_theory::sgp4;
  return g;
}

/// parse_tle into a GP element set: two data lines.
inline tle_error parse_tle(std::string_view line1, std::string_view line2, gp_elements& out,
                           const tle_parse_options& options = {}) noexcept {
  tle t;
  if (const tle_error e = parse_tle(line1, line2, t, options); !e.ok()) return e;
  out = to_gp_elements(t);
  return {};
}

/// parse_tle into a GP element set: a name line and two data lines.
inline tle_error parse_tle(std::string_view name_line, std::string_view line1,
                           std::string_view line2, gp_elements& out,
                           const tle_parse_options& options = {}) noexcept {
  tle t;
  if (const tle_error e = parse_tle(name_line, line1, line2, t, options); !e.ok()) return e;
  out = to_gp_elements(t);
  return {};
}

/// parse_tle_text into a GP element set.
inline tle_error parse_tle_text(std::string_view text, gp_elements& out,
                                const tle_parse_options& options = {}) noexcept {
  tle t;
  if (const tle_error e = parse_tle_text(text, t, options); !e.ok()) return e;
  out = to_gp_elements(t);
  return {};
}

}  // namespace dipole
