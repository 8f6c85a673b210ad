#pragma once
// The fields of a GP element set as the text formats write them (the OMM keywords, CCSDS
// 502.0-B-3 tables 4-1 to 4-3), and their conversion into a dipole::gp_elements (SI) with the
// checks and the one-line messages every reader shares (gp_reader.hpp, omm_xml.hpp,
// gp_json.hpp). Values are string_views into the text or the parser's buffers.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/constants.hpp"
#include "dipole/gp_elements.hpp"
#include "dipole/instant.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/time.hpp"

namespace dipole::io {

/// One element set read, and the line of the text where it starts (1-based).
struct gp_record {
  dipole::gp_elements elements;
  int line = 0;
};

namespace detail::gp_read {

// The fields a GP element set is made of (OMM keywords; CCSDS 502.0-B-3 tables 4-2 and 4-3).
enum field : unsigned char {
  object_name,
  object_id,
  center_name,
  ref_frame,
  time_system,
  mean_element_theory,
  epoch,
  mean_motion,
  eccentricity,
  inclination,
  ra_of_asc_node,
  arg_of_pericenter,
  mean_anomaly,
  ephemeris_type,
  classification_type,
  norad_cat_id,
  element_set_no,
  rev_at_epoch,
  bstar,
  mean_motion_dot,
  mean_motion_ddot,
  field_count
};

inline constexpr std::string_view field_names[field_count] = {
    "OBJECT_NAME",  "OBJECT_ID",       "CENTER_NAME",
    "REF_FRAME",    "TIME_SYSTEM",     "MEAN_ELEMENT_THEORY",
    "EPOCH",        "MEAN_MOTION",     "ECCENTRICITY",
    "INCLINATION",  "RA_OF_ASC_NODE",  "ARG_OF_PERICENTER",
    "MEAN_ANOMALY", "EPHEMERIS_TYPE",  "CLASSIFICATION_TYPE",
    "NORAD_CAT_ID", "ELEMENT_SET_NO",  "REV_AT_EPOCH",
    "BSTAR",        "MEAN_MOTION_DOT", "MEAN_MOTION_DDOT"};

// The unit each may carry in brackets (502.0-B-3 section 7.7.2: units in square brackets after
// the value, as the tables write them); empty: none allowed.
inline constexpr std::string_view field_units[field_count] = {
    "",    "",    "", "", "", "", "", "rev/day", "",           "deg",       "deg",
    "deg", "deg", "", "", "", "", "", "1/ER",    "rev/day**2", "rev/day**3"};

inline int field_of(std::string_view key) noexcept {
  for (int k = 0; k < field_count; ++k)
    if (field_names[k] == key) return k;
  return -1;
}

// One set's values as written (views into the text), and the line of each (0: absent).
struct raw_set {
  std::string_view value[field_count];
  std::string_view unit[field_count];
  int line[field_count] = {};
  int first_line = 0;
  // Where the set stands among its file's (1-based, 0: not said), and as what ("array
  // element", "omm"): for the formats whose sets span lines without one per line.
  int index = 0;
  const char* index_name = "";
};

inline std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

inline bool unit_matches(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char x = a[i] >= 'A' && a[i] <= 'Z' ? char(a[i] - 'A' + 'a') : a[i];
    const char y = b[i] >= 'A' && b[i] <= 'Z' ? char(b[i] - 'A' + 'a') : b[i];
    if (x != y) return false;
  }
  return true;
}

// A number as KVN and CSV write it: an optional sign, then what from_chars takes.
inline bool number(std::string_view t, double& v) noexcept {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (!t.empty() && (t[0] == '+' || t[0] == '-') && t.size() > 1 && (t[1] == '+' || t[1] == '-'))
    return false;
  return parse_finite_double(t, v);
}
inline bool integer(std::string_view t, std::int64_t& v) noexcept {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (!t.empty() && t[0] == '+') return false;
  return parse_integer(t, v);
}

// `text` with its control bytes escaped as \xNN (not shortened, unlike printable): a message
// quoting a value, which XML and JSON may write across lines, stays one line.
inline std::string one_line(std::string_view text) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out.push_back(ch);
    } else {
      out += "\\x";
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  return out;
}

// "FILE line N: object 25544: " -- the place of a message about the set.
inline std::string where(const std::string& file, int line, const raw_set& s) {
  std::string w = file + " line " + std::to_string(line) + ": object ";
  if (!s.value[norad_cat_id].empty())
    w += printable(s.value[norad_cat_id]);
  else if (!s.value[object_name].empty())
    w += "'" + printable(s.value[object_name]) + "'";
  else
    w += "(unnamed)";
  if (s.index > 0) w += std::string(" (") + s.index_name + " " + std::to_string(s.index) + ")";
  return w + ": ";
}

// The set's fields into SI (gp_elements.hpp), or false and `why`. `defaults`: CSV has no
// metadata columns, so CENTER_NAME, REF_FRAME, TIME_SYSTEM and MEAN_ELEMENT_THEORY take
// gp_metadata's values (CelesTrak's CSV is SGP4, TEME, UTC, EARTH) when absent.
inline bool to_elements(const raw_set& s, const std::string& file, bool metadata_defaults,
                        dipole::gp_elements& g, std::string& why) {
  auto fail = [&](int f, const std::string& text) {
    why = where(file, s.line[f] ? s.line[f] : s.first_line, s) + std::string(field_names[f]) + " " +
          text;
    return false;
  };
  // Mandatory (502.0-B-3 tables 4-2, 4-3); EPHEMERIS_TYPE (0), CLASSIFICATION_TYPE (U) have
  // the standard's defaults; ELEMENT_SET_NO and REV_AT_EPOCH, optional there without a
  // default, read 0 as a TLE's blank columns do (SGP4 does not use them). NORAD_CAT_ID is
  // required here: selection and the duplicate check go by it.
  for (int f = 0; f < field_count; ++f) {
    const bool meta =
        f == center_name || f == ref_frame || f == time_system || f == mean_element_theory;
    const bool optional = f == ephemeris_type || f == classification_type || f == element_set_no ||
                          f == rev_at_epoch || (meta && metadata_defaults);
    if (s.line[f] == 0 && !optional)
      return fail(f,
                  "is missing; allowed: a set with every mandatory field (CCSDS 502.0-B-3 tables "
                  "4-2, 4-3)");
    if (s.line[f] != 0 && !field_units[f].empty() && !s.unit[f].empty() &&
        !unit_matches(s.unit[f], field_units[f]))
      return fail(f, "has the unit [" + printable(s.unit[f]) + "]; allowed: [" +
                         std::string(field_units[f]) + "]");
    if (s.line[f] != 0 && field_units[f].empty() && !s.unit[f].empty())
      return fail(f, "has a unit [" + printable(s.unit[f]) + "]; allowed: none");
  }
  dipole::gp_metadata m;
  if (s.line[center_name]) m.center_name = s.value[center_name];
  if (s.line[ref_frame]) m.ref_frame = s.value[ref_frame];
  if (s.line[time_system]) m.time_system = s.value[time_system];
  if (s.line[mean_element_theory]) m.mean_element_theory = s.value[mean_element_theory];
  if (const dipole::gp_error e = dipole::check(m); !e.ok()) {
    const int f = e.problem == dipole::gp_problem::center_not_earth      ? center_name
                  : e.problem == dipole::gp_problem::ref_frame_not_teme  ? ref_frame
                  : e.problem == dipole::gp_problem::time_system_not_utc ? time_system
                                                                         : mean_element_theory;
    why = where(file, s.line[f] ? s.line[f] : s.first_line, s) + one_line(dipole::message(e).text);
    return false;
  }
  g = dipole::gp_elements{};
  g.theory = dipole::mean_element_theory_of(m.mean_element_theory);
  const std::string_view name = s.value[object_name];
  if (name.size() > dipole::gp_name_capacity)
    return fail(object_name, "has " + std::to_string(name.size()) + " characters; allowed: up to " +
                                 std::to_string(dipole::gp_name_capacity));
  std::copy(name.begin(), name.end(), g.object_name);
  const std::string_view id = s.value[object_id];
  if (id.size() >= sizeof g.international_designator)
    return fail(object_id, "'" + printable(id) + "' is too long; allowed: YYYY-NNNP{PP}");
  std::copy(id.begin(), id.end(), g.international_designator);

  const dipole::instant_syntax syntax{false, true};
  dipole::tai_instant t{};
  const dipole::instant_error te =
      dipole::parse_instant(s.value[epoch], dipole::time_scale::utc, syntax, t);
  if (!te.ok())
    return fail(epoch, "'" + printable(s.value[epoch]) + "' " + dipole::to_string(te.problem) +
                           "; allowed: YYYY-MM-DDThh:mm:ss[.d...] or YYYY-DDDThh:mm:ss[.d...] UTC");
  g.epoch = dipole::utc_day_time_of(t);

  auto real = [&](int f, double lo, double hi, bool hi_open, const char* range, double& v) {
    if (!number(s.value[f], v))
      return fail(f, "'" + printable(s.value[f]) + "' is not a number; allowed: a decimal number");
    if (!(v >= lo && (hi_open ? v < hi : v <= hi)))
      return fail(f, printable(s.value[f]) + " is out of range; allowed: " + range);
    return true;
  };
  auto whole = [&](int f, std::int64_t hi, std::int64_t fallback, std::int64_t& v) {
    if (s.line[f] == 0) return v = fallback, true;
    if (!integer(s.value[f], v))
      return fail(f, "'" + printable(s.value[f]) + "' is not an integer; allowed: digits");
    if (v < 0 || v > hi)
      return fail(f,
                  printable(s.value[f]) + " is out of range; allowed: 0 to " + std::to_string(hi));
    return true;
  };
  const double rev = 2.0 * static_cast<double>(dipole::constants::pi);
  const double deg = static_cast<double>(dipole::constants::pi) / 180.0;
  const double day = dipole::seconds_per_day;
  double n = 0, e = 0, i = 0, raan = 0, argp = 0, ma = 0, b = 0, ndot = 0, nddot = 0;
  if (!real(mean_motion, 0, HUGE_VAL, true, "above 0 rev/day", n)) return false;
  if (!(n > 0))
    return fail(mean_motion,
                printable(s.value[mean_motion]) + " is out of range; allowed: above 0 rev/day");
  if (!real(eccentricity, 0, 1, true, "0 <= e < 1", e)) return false;
  if (!real(inclination, 0, 180, false, "0 to 180 deg", i)) return false;
  if (!real(ra_of_asc_node, 0, 360, true, "0 <= deg < 360", raan)) return false;
  if (!real(arg_of_pericenter, 0, 360, true, "0 <= deg < 360", argp)) return false;
  if (!real(mean_anomaly, 0, 360, true, "0 <= deg < 360", ma)) return false;
  if (!real(bstar, -HUGE_VAL, HUGE_VAL, false, "a finite number", b)) return false;
  if (!real(mean_motion_dot, -HUGE_VAL, HUGE_VAL, false, "a finite number", ndot)) return false;
  if (!real(mean_motion_ddot, -HUGE_VAL, HUGE_VAL, false, "a finite number", nddot)) return false;
  // The same expressions as tle.hpp's, so that a TLE and its OMM give the same doubles.
  g.mean_motion_rad_s = n * rev / day;
  g.eccentricity = e;
  g.inclination_rad = i * deg;
  g.raan_rad = raan * deg;
  g.arg_perigee_rad = argp * deg;
  g.mean_anomaly_rad = ma * deg;
  g.bstar_per_earth_radius = b;
  g.mean_motion_dot_rad_s2 = 2.0 * ndot * rev / (day * day);          // OMM holds half of dn/dt
  g.mean_motion_ddot_rad_s3 = 6.0 * nddot * rev / (day * day * day);  // and a sixth of d2n/dt2

  std::int64_t v = 0;
  if (!whole(norad_cat_id, dipole::gp_max_catalog_number, 0, v)) return false;
  g.catalog_number = std::uint32_t(v);
  if (!whole(element_set_no, 999'999'999, 0, v)) return false;
  g.element_set_number = std::uint32_t(v);
  if (!whole(rev_at_epoch, 999'999'999, 0, v)) return false;
  g.revolution_number = std::uint32_t(v);
  if (!whole(ephemeris_type, 9, 0, v)) return false;
  g.ephemeris_type = int(v);
  if (s.line[classification_type]) {
    const std::string_view c = s.value[classification_type];
    if (c != "U" && c != "C" && c != "S")
      return fail(classification_type, "'" + printable(c) + "' is not a class; allowed: U, C, S");
    g.classification = c[0];
  }
  if (const dipole::gp_error ge = dipole::check(g); !ge.ok()) {
    const int f = ge.problem == dipole::gp_problem::catalog_number_range ? norad_cat_id
                  : ge.problem == dipole::gp_problem::ephemeris_type_xp ||
                          ge.problem == dipole::gp_problem::ephemeris_type_range
                      ? ephemeris_type
                      : mean_element_theory;
    why = where(file, s.line[f] ? s.line[f] : s.first_line, s) + dipole::message(ge).text;
    return false;
  }
  return true;
}

// Splits `text` into lines (no copy), calling f(line, number) for each; false stops.
template <class F>
bool for_each_line(std::string_view text, F&& f) {
  int number = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!f(line, ++number)) return false;
    at = end + 1;
  }
  return true;
}

// False, and why, if `text` holds a NUL byte: neither XML (1.0 section 2.2, Char) nor JSON
// (RFC 8259 section 7, outside strings and unescaped inside) allows one, and both parsers
// would take it for the end of the text, reading what comes before it alone.
inline bool no_nul_byte(std::string_view text, const std::string& file, const char* allowed,
                        std::string& why) {
  const std::size_t at = text.find('\0');
  if (at == std::string_view::npos) return true;
  const auto line = 1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n');
  why = file + " line " + std::to_string(line) + " (byte " + std::to_string(at) +
        "): a NUL byte; allowed: " + allowed;
  return false;
}

// The line (1-based) of each byte offset of a text, for the parsers that report offsets.
class line_index {
 public:
  explicit line_index(std::string_view text) {
    for (std::size_t at = text.find('\n'); at != std::string_view::npos;
         at = text.find('\n', at + 1))
      newline_.push_back(at);
  }
  int line_of(std::size_t offset) const noexcept {
    return 1 + int(std::lower_bound(newline_.begin(), newline_.end(), offset) - newline_.begin());
  }

 private:
  std::vector<std::size_t> newline_;
};

}  // namespace detail::gp_read

}  // namespace dipole::io
