#pragma once
// Reading ephemerides for dipole-track: the CSV form (utc,x_km,...,vz_km_s) and CCSDS OEM
// version 2 KVN (CCSDS 502.0-B-3). The whole ephemeris is read into memory (the states, 56
// bytes each); the output is streamed.
//
// Times are held exactly: whole TAI seconds since 1972-01-01T00:00:00 TAI plus picoseconds,
// integers, so that the same instants given in UTC, TAI, TT or GPS give the same numbers (and
// the tool the same bytes). Fractions beyond 12 digits (below a picosecond) are dropped.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/instant.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/scalar.hpp"
#include "dipole/time.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_interpolation.hpp"

namespace dipole::io {

// The instant and its scales are the library's (dipole/instant.hpp); the reader only words
// its refusals.
using dipole::tai_instant;
using dipole::time_scale;

/// "YYYY-MM-DDThh:mm:ss.ffffffZ" (microseconds, rounded) of a TAI instant given as whole
/// seconds S plus a fraction in [0, 1), in the UTC of `table` (23:59:60 in its leap seconds).
std::string utc_text_us(std::int64_t S, double fraction,
                        const dipole::leap_second_table& table = dipole::default_leap_seconds());
inline std::string utc_text_us(
    const dipole::tai_seconds& t,
    const dipole::leap_second_table& table = dipole::default_leap_seconds()) {
  return utc_text_us(t.s, t.fraction, table);
}

/// Parses "YYYY-MM-DDThh:mm:ss[.fraction]" (or "YYYY-DDDThh:mm:ss[.fraction]" when allow_doy)
/// with a final "Z" required (require_z) or optional, in time scale ts, into a TAI instant
/// (dipole::parse_instant), UTC with the leap seconds of `table`. On failure, `why` says what is
/// wrong and what is allowed.
bool parse_time(std::string_view text, time_scale ts, bool require_z, bool allow_doy,
                tai_instant& out, std::string& why,
                const dipole::leap_second_table& table = dipole::default_leap_seconds());

enum class interpolation_kind { hermite, lagrange };

/// One segment: states in one frame, with their own interpolation and useable span.
struct ephemeris_segment {
  dipole::state_frame frame = dipole::state_frame::gcrf;
  interpolation_kind interpolation = interpolation_kind::hermite;
  int degree = 3;
  std::vector<tai_instant> epochs;
  std::vector<double> t_s;  ///< seconds since the file's first epoch
  std::vector<dipole::Vector3<double>> r_m, v_m_s;
  tai_instant useable_start{}, useable_stop{};
  int first_line = 0;
};

struct ephemeris {
  std::string path;
  tai_instant origin{};  ///< the first epoch of the file
  std::vector<ephemeris_segment> segments;
  /// The leap-second table its UTC times were read with (and are written with): it views the
  /// caller's entries (dipole-track --leap-seconds), which must outlive it.
  dipole::leap_second_table leap_seconds = dipole::default_leap_seconds();
};

namespace detail {
std::string_view trim(std::string_view s);
std::vector<std::string_view> split(std::string_view s, char sep);

/// Appends a state; false (with `why`) for a non-increasing epoch.
bool add_state(ephemeris& eph, ephemeris_segment& seg, const tai_instant& at, const double (&v)[6],
               std::string& why);
}  // namespace detail

/// Reads a whole text file; false if it cannot be read.
bool read_lines(const std::string& path, std::vector<std::string>& lines, std::string& why);

inline const char* csv_header_text = "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s";

/// The CSV form: one segment in `frame`, cubic Hermite on positions and velocities.
/// UTC times with the leap seconds of `table`.
bool read_csv_ephemeris(const std::string& path, dipole::state_frame frame, ephemeris& eph,
                        std::string& why,
                        const dipole::leap_second_table& table = dipole::default_leap_seconds());

/// The OEM (KVN) form: segments with their META blocks; COVARIANCE sections skipped. UTC times
/// with the leap seconds of `table`.
bool read_oem(const std::string& path, ephemeris& eph, std::string& why,
              const dipole::leap_second_table& table = dipole::default_leap_seconds());

}  // namespace dipole::io
