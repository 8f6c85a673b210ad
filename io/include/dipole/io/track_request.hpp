#pragma once
// A dipole-track run as a typed request: the input, the sampling (times as exact instants,
// the step in seconds), the model, the output frame and the Earth-orientation inputs in SI
// (seconds, radians), the output format, and validate(). The command line fills it from its
// flags (track_cli.hpp), the Python module (track()) from its arguments; each names the fields
// its own way (request.hpp). The TLE/GP selection (tle_source.hpp) and the attitude and
// magnetometer (sensor_columns.hpp) keep their own option structs, checked where they are read.

#include <cstdint>
#include <optional>
#include <string>

#include "dipole/instant.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/request.hpp"
#include "dipole/io/sensor_columns.hpp"
#include "dipole/sh_model.hpp"
#include "dipole/trajectory_field.hpp"

namespace dipole::io {

/// The frame of the output field: the library's field frames, and the body axes of an attitude.
enum class track_frame : unsigned char { gcrf, teme, itrf, ned, orbit, body };

/// The frame the field is computed in: for body, GCRF, which the attitude turns into body axes
/// (sensor_columns.hpp).
constexpr dipole::field_frame field_frame_of(track_frame f) noexcept {
  switch (f) {
    case track_frame::gcrf: return dipole::field_frame::gcrf;
    case track_frame::teme: return dipole::field_frame::teme;
    case track_frame::itrf: return dipole::field_frame::itrf;
    case track_frame::ned: return dipole::field_frame::ned;
    case track_frame::orbit: return dipole::field_frame::orbit;
    case track_frame::body: return dipole::field_frame::gcrf;
  }
  return dipole::field_frame::gcrf;
}

/// The --frame words, in --help order.
inline constexpr named<track_frame> track_frame_names[] = {
    {"gcrf", track_frame::gcrf}, {"teme", track_frame::teme},   {"itrf", track_frame::itrf},
    {"ned", track_frame::ned},   {"orbit", track_frame::orbit}, {"body", track_frame::body}};
/// The --ephemeris-frame words, in --help order, with the frame of the states each names.
inline constexpr named<dipole::state_frame> state_frame_names[] = {
    {"gcrf", dipole::state_frame::gcrf},
    {"eme2000", dipole::state_frame::eme2000},
    {"teme", dipole::state_frame::teme},
    {"itrf", dipole::state_frame::itrf}};
/// The model words Python's track() takes (no wmmhr yet: see model_kind_names).
inline constexpr named<model_kind> track_model_names[] = {
    {"dipole", model_kind::dipole}, {"igrf", model_kind::igrf}, {"wmm", model_kind::wmm}};
/// dipole-track's --model words, in --help order: track_model_names and wmmhr where built in.
inline constexpr named<model_kind> track_cli_model_names[] = {{"dipole", model_kind::dipole},
                                                              {"igrf", model_kind::igrf},
                                                              {"wmm", model_kind::wmm},
#if defined(DIPOLE_HAS_WMMHR2025)
                                                              {"wmmhr", model_kind::wmmhr}
#endif
};

/// The fields of a track_request, to name them in its errors.
enum class track_field {
  ephemeris,
  oem,
  ephemeris_frame,
  start,
  stop,
  step,
  model,
  model_file,
  max_degree,
  frame,
  rate,
  dut1,
  xp,
  yp,
  eop,
  leap_seconds,
  output,
  threads,
  format
};

struct track_request {
  std::string ephemeris;  ///< the states as CSV (a path), or
  std::string oem;        ///< as a CCSDS OEM (a path)
  dipole::state_frame ephemeris_frame = dipole::state_frame::gcrf;  ///< of the CSV's states
  std::optional<tai_instant> start, stop;                           ///< unset: the input's own span
  std::optional<double> step_s;  ///< a regular grid; unset: the input's epochs
  model_kind model = model_kind::igrf;
  /// A coefficient file read at run time (sh_coefficient_file.hpp) instead of `model`, or empty;
  /// max_degree is checked against it once it is read (track_model_file_error).
  std::string model_file;
  std::optional<int> max_degree;  ///< unset: the model's full degree
  track_frame frame = track_frame::itrf;
  bool rate = false;  ///< add dB/dt seen in that frame
  double dut1_s = 0;  ///< UT1 - UTC
  double xp_rad = 0;  ///< polar motion x
  double yp_rad = 0;  ///< polar motion y
  /// An Earth-orientation file (eop_reader.hpp) whose series replaces dut1_s, xp_rad and yp_rad
  /// (track_cli.hpp, track_earth_orientation), or empty.
  std::string eop;
  /// A leap-second table file (leap_second_reader.hpp) for every UTC time of the run (track_cli.hpp,
  /// track_leap_seconds), or empty: the built-in table.
  std::string leap_seconds;
  std::string output;        ///< a path; empty or "-": standard output
  std::int64_t threads = 0;  ///< formatting threads; 0: the machine's cores, up to 8
  table_format format = table_format::csv;
  sensor_options sensor;  ///< attitude and magnetometer (checked by sensor_setup::configure)

  request_error<track_field> validate() const;
};

/// The members' names.
inline constexpr named<track_field> track_field_names[] = {
    {"ephemeris", track_field::ephemeris},
    {"oem", track_field::oem},
    {"ephemeris_frame", track_field::ephemeris_frame},
    {"start", track_field::start},
    {"stop", track_field::stop},
    {"step_s", track_field::step},
    {"model", track_field::model},
    {"model_file", track_field::model_file},
    {"max_degree", track_field::max_degree},
    {"frame", track_field::frame},
    {"rate", track_field::rate},
    {"dut1_s", track_field::dut1},
    {"xp_rad", track_field::xp},
    {"yp_rad", track_field::yp},
    {"eop", track_field::eop},
    {"leap_seconds", track_field::leap_seconds},
    {"output", track_field::output},
    {"threads", track_field::threads},
    {"format", track_field::format},
};

/// Polar motion at the edge: arcseconds to radians (one rounding).
inline double rad_of_arcsec(double arcsec) noexcept { return arcsec * dipole::rad_per_arcsec; }

/// The ranges of the fields, in the request's units (the arcsecond flags' images).
struct track_ranges {
  static real_range step() { return {0.0, bound::open, 1e7, bound::closed, "s"}; }
  static integer_range max_degree() {
    return {1, dipole::sh_max_degree<double>,
            "degree; " + degrees_by_model_text() + ", a model file [1, its degree]"};
  }
  static real_range dut1() { return {-0.9, bound::open, 0.9, bound::open, "s"}; }
  static real_range polar_motion() {
    return {rad_of_arcsec(-2.0), bound::closed, rad_of_arcsec(2.0), bound::closed, "rad"};
  }
  static integer_range threads() { return {0, 64, "threads"}; }
};

/// The degree the spherical-harmonic model is truncated at: max_degree, or the model's own.
inline int track_max_degree(const track_request& r) noexcept {
  return r.max_degree ? *r.max_degree : set_of(r.model).max_degree;
}

/// The Earth-orientation inputs of the run, with the built-in leap-second table (the file's
/// replaces it: track_cli.hpp, track_earth_orientation). A time after the table's expiry is
/// allowed: a run warns instead (leap_second_expiry_warning).
dipole::earth_orientation_inputs earth_orientation_of(const track_request& r) noexcept;

}  // namespace dipole::io
