#pragma once
// GP element sets from text: the CCSDS Orbit Mean-Elements Message in KVN (CCSDS 502.0-B-3,
// section 4; versions 2.0 and 3.0) and in XML (omm_xml.hpp), CelesTrak's and Space-Track's JSON
// (gp_json.hpp), CelesTrak's CSV rendering of the same fields, and two- or three-line TLEs,
// told apart by the content. Every set becomes a dipole::gp_elements (SI);
// refusals are one line naming the file, the line, the object and the field, with what is
// allowed. Values are string_views into the text, which is read once (no per-line allocation).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dipole/constants.hpp"
#include "dipole/gp_elements.hpp"
#include "dipole/instant.hpp"
#include "dipole/io/gp_fields.hpp"
#include "dipole/io/gp_json.hpp"
#include "dipole/io/omm_xml.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/io/text_file.hpp"
#include "dipole/time.hpp"
#include "dipole/tle.hpp"

namespace dipole::io {

/// The formats read_gp_text tells apart.
enum class gp_format { omm_kvn, celestrak_csv, tle, omm_xml, gp_json };

namespace detail::gp_read {

// The keywords of an OMM KVN that are read and ignored: the header's and metadata's others,
// GM, the spacecraft parameters, and the covariance (502.0-B-3 tables 4-1 to 4-4).
bool ignored_keyword(std::string_view k) noexcept;

}  // namespace detail::gp_read

/// The element sets of an OMM KVN text (one message or several concatenated), appended to
/// `out`; `file` names the text in messages. Each message's header must open with
/// CCSDS_OMM_VERS 2.0 or 3.0 (502.0-B-3 section 4.2.2).
bool read_omm_kvn(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                  std::string& why);

/// The element sets of CelesTrak's CSV: a header naming the columns (any order, the OMM
/// keywords; others ignored), then one set per line, in OMM's units (rev/day, deg).
bool read_gp_csv(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                 std::string& why);

/// The element sets of a text of two- or three-line TLEs (blank lines skipped), as gp_elements.
bool read_tle_text(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                   std::string& why);

/// The format of a text: OMM XML if it opens with '<' (<?xml, <ndm, <omm, a comment), JSON if
/// with '[' or '{', OMM KVN if its first keyword line is CCSDS_OMM_VERS, CSV if its first line
/// names OMM columns with commas, else TLE.
bool detect_gp_format(std::string_view text, const std::string& file, gp_format& out,
                      std::string& why);

/// A text's element sets, its format detected; then no catalogue number twice.
bool read_gp_text(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                  std::string& why);

/// The same from a file.
inline bool read_gp_file(const std::string& path, std::vector<gp_record>& out, std::string& why) {
  std::string text;
  return read_text_file(path, text, why) && read_gp_text(text, path, out, why);
}

/// How one set is chosen from a file (--norad, --name, --object-id; none: the only one).
struct gp_selector {
  enum kind_t { none, norad, name, object_id } kind = none;
  std::uint32_t number = 0;
  std::string text;
};

/// The index of the set `sel` chooses among `sets` (read_gp_text's, non-empty), or -1 and why.
long select_gp(const std::vector<gp_record>& sets, const gp_selector& sel, const std::string& file,
               std::string& why);

}  // namespace dipole::io
