#pragma once
// dipole-track's TLE input: reading a file of two- or three-line element sets, choosing one by
// catalogue number, its epoch as an exact instant, and the SGP4 states (TEME) at UTC instants.
// Parsing and propagation are the library's (dipole/tle.hpp, dipole/sgp4.hpp); this header only
// splits the file into sets, maps the parser's error to the file's line, and words the messages.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/gp_elements.hpp"
#include "dipole/io/ephemeris_file.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/gp_reader.hpp"
#include "dipole/io/sensor_columns.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/sgp4_batch.hpp"
#include "dipole/tle.hpp"

namespace dipole::io {

/// The catalogue numbers --norad takes: nine digits (OMM, CSV; a TLE's end at Alpha-5 Z9999).
inline constexpr std::uint32_t max_catalog_number = dipole::gp_max_catalog_number;

/// A catalogue number as given on the command line: digits (0..999999999), or Alpha-5 (a
/// letter A-Z without I and O, then four digits), decoded by the TLE parser's own rule.
bool parse_catalog_number(std::string_view text, std::uint32_t& out);

/// A catalogue number as a TLE writes it: five digits, or Alpha-5 from 100000 on.
std::string catalog_text(std::uint32_t n);

/// --norad ID: a catalogue number, stored as given (0 and empty mean "not given").
flag norad_flag(std::uint32_t& dst, bool& given);

/// dipole-track's TLE options (the flags of with_tle_flags()).
struct tle_options {
  std::string path;     ///< --tle FILE
  std::string gp_path;  ///< --gp FILE
  std::uint32_t norad = 0;
  bool norad_given = false;
  std::string name;       ///< --name TEXT (OBJECT_NAME)
  std::string object_id;  ///< --object-id ID (OBJECT_ID)
  bool states_only = false;
  bool all = false;          ///< --all: every set of the --gp file, on one grid
  bool skip_failed = false;  ///< --skip-failed: with --all, the sets SGP4 fails on left out
  /// --state-cache-mib: with --all, the memory [MiB] for the states of the check before any
  /// output, written from there instead of propagated again (the sets that fit, in file order)
  std::int64_t state_cache_mib = 256;
};

/// `flags` with the TLE ones added: --tle and --norad at the end of the "Input" section,
/// --states-only at the end of "Output" (kept out of track_flags(), which the Python package
/// shares and which has no TLE input).
std::vector<flag> with_tle_flags(std::vector<flag> flags, tle_options& o);

/// What is wrong with dipole-track's input options together (empty if nothing): exactly one of
/// --ephemeris, --oem, --tle and --gp; --norad and --states-only only with --tle or --gp,
/// --name and --object-id only with --gp, one selector; --all only with --gp, without a
/// selector or an attitude or magnetometer flag, with --start and --stop; --skip-failed and
/// --state-cache-mib only with --all; with --states-only no option of the field; --ephemeris-frame only with --ephemeris.
std::string input_options_error(const std::vector<std::string>& given);

/// One element set read from a file.
struct tle_source {
  std::string path;
  dipole::tle elements;                ///< the set's TLE fields
  dipole::gp_elements gp;              ///< the same as a GP element set: what SGP4 starts from
  int first_line = 0;                  ///< the file's line of the set's first data line
  tai_instant epoch;                   ///< the element set's epoch, exactly
  std::vector<std::uint32_t> in_file;  ///< the catalogue numbers of every set in the file
};

/// Reads the element sets of `path` (two- or three-line, blank lines skipped, every set checked)
/// and keeps the first one, or the one numbered `norad` when `by_norad`. On failure `why` is one
/// line naming the file, the line and column, and what is allowed there. The epoch as an
/// instant with the leap seconds of `table`.
bool read_tle_file(const std::string& path, bool by_norad, std::uint32_t norad, tle_source& out,
                   std::string& why,
                   const dipole::leap_second_table& table = dipole::default_leap_seconds());

/// dipole-track --gp: the element sets of `path` (OMM KVN, CelesTrak CSV or TLEs, told from the
/// content; gp_reader.hpp), the one `o`'s selector names or the only one, into `out` (its
/// `elements` stay empty: there may be no TLE). On failure `why` is one line.
bool read_gp_source(const std::string& path, const tle_options& o, tle_source& out,
                    std::string& why,
                    const dipole::leap_second_table& table = dipole::default_leap_seconds());

/// The propagator of an element set read_tle_file accepted (check() passed there).
inline dipole::sgp4 tle_propagator(const tle_source& t) {
  return dipole::sgp4(dipole::sgp4_elements_of(t.gp).value);
}

/// The SGP4 state at the instant `when`: the time since epoch in UTC days of 86400 s, as SGP4
/// counts it (a leap second between the epoch and `when` adds nothing; docs/sgp4.md).
/// UTC with the leap seconds of `table`.
inline dipole::sgp4_result tle_state_at(
    const dipole::sgp4& sat, const dipole::gp_elements& g, const dipole::tai_seconds& when,
    const dipole::leap_second_table& table = dipole::default_leap_seconds()) {
  return sat.propagate_s(
      dipole::seconds_since_epoch(g, dipole::utc_from_tai(when.s, when.fraction, table)));
}

/// tle_state_at for count (set, instant) pairs at once, through the SGP4 batch
/// (dipole/sgp4_batch.hpp): entry k is bit for bit tle_state_at(*sat[k], *g[k], when[k], table).
void tle_states_at(std::size_t count, const dipole::sgp4* const* sat,
                   const dipole::gp_elements* const* g, const dipole::tai_seconds* when,
                   const dipole::sgp4_batch_output& out,
                   const dipole::leap_second_table& table = dipole::default_leap_seconds());

/// "satellite has decayed (...) (SGP4 error 6, radius 6370.123 km)": the error and its value.
std::string sgp4_failure_text(const dipole::sgp4_error& e);

/// The header of --states-only.
inline const char* tle_states_header() {
  return "utc,t_s,x_teme_km,y_teme_km,z_teme_km,vx_teme_km_s,vy_teme_km_s,vz_teme_km_s\n";
}

/// The number of values of a --states-only row after its utc column.
inline constexpr std::size_t tle_state_values = 7;

/// A --states-only row after its utc column: t_s, the TEME position [km] and velocity [km/s].
inline void fill_tle_state_row(double t_s, const dipole::Vector3<double>& r_m,
                               const dipole::Vector3<double>& v_m_s, double* row) noexcept {
  row[0] = t_s;
  for (int i = 0; i < 3; ++i) row[1 + i] = r_m[i] / 1000.0, row[4 + i] = v_m_s[i] / 1000.0;
}

}  // namespace dipole::io
