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

int field_of(std::string_view key) noexcept;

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

std::string_view trim(std::string_view s) noexcept;

bool unit_matches(std::string_view a, std::string_view b) noexcept;

// A number as KVN and CSV write it: an optional sign, then what from_chars takes.
bool number(std::string_view t, double& v) noexcept;
bool integer(std::string_view t, std::int64_t& v) noexcept;

// `text` with its control bytes escaped as \xNN (not shortened, unlike printable): a message
// quoting a value, which XML and JSON may write across lines, stays one line.
std::string one_line(std::string_view text);

// "FILE line N: object 25544: " -- the place of a message about the set.
std::string where(const std::string& file, int line, const raw_set& s);

// The set's fields into SI (gp_elements.hpp), or false and `why`. `defaults`: CSV has no
// metadata columns, so CENTER_NAME, REF_FRAME, TIME_SYSTEM and MEAN_ELEMENT_THEORY take
// gp_metadata's values (CelesTrak's CSV is SGP4, TEME, UTC, EARTH) when absent.
bool to_elements(const raw_set& s, const std::string& file, bool metadata_defaults,
                 dipole::gp_elements& g, std::string& why);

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
bool no_nul_byte(std::string_view text, const std::string& file, const char* allowed,
                 std::string& why);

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
