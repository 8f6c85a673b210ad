#pragma once
// dipole-track's command line and row layout: its flags, which fill a track_request
// (track_request.hpp), the name of each field as a flag, the column header and the numbers of
// one row from a trajectory sample. The header and the rows are shared with the Python package
// (python/), so that both give the same bits.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "dipole/constants.hpp"
#include "dipole/io/eop_reader.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/leap_second_reader.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/named.hpp"
#include "dipole/io/request.hpp"
#include "dipole/io/sensor_columns.hpp"
#include "dipole/io/track_request.hpp"
#include "dipole/sh_model.hpp"
#include "dipole/trajectory_field.hpp"

namespace dipole::io {

/// --start and --stop as given: UTC text, read into the request's instants by the caller (in
/// dipole-track, after the input, whose span the messages state).
struct track_time_text {
  std::string start, stop;
};

/// Each field of the request as the command line names it (its flag).
inline constexpr named<track_field> track_flag_names[] = {
    {"--ephemeris", track_field::ephemeris},
    {"--oem", track_field::oem},
    {"--ephemeris-frame", track_field::ephemeris_frame},
    {"--start", track_field::start},
    {"--stop", track_field::stop},
    {"--step", track_field::step},
    {"--model", track_field::model},
    {"--model-file", track_field::model_file},
    {"--max-degree", track_field::max_degree},
    {"--frame", track_field::frame},
    {"--rate", track_field::rate},
    {"--dut1", track_field::dut1},
    {"--xp-arcsec", track_field::xp},
    {"--yp-arcsec", track_field::yp},
    {"--eop", track_field::eop},
    {"--leap-seconds", track_field::leap_seconds},
    {"--output", track_field::output},
    {"--threads", track_field::threads},
    {"--format", track_field::format},
};

/// "YYYY-MM-DD" of a UTC day.
std::string iso_date_of_mjd(long mjd);

/// The built-in leap-second table in words, read from it: its last step and its expiry.
std::string built_in_leap_seconds_text();

/// Whether a set read at run time takes the built-in models' path (an igrf_series: the batch;
/// bit for bit the built-in numbers for a built-in set's file): degree <= 13 and at most
/// IGRF-14's epochs. Otherwise one dipole::sh_model per epoch (trajectory_sh_model, the rate
/// from its gradient at any degree).
inline bool track_model_file_fits(const igrf_coefficient_set& set) noexcept {
  return set.max_degree <= dipole::detail::igrf_storage_degree &&
         set.num_epochs <= igrf14.num_epochs;
}

/// --max-degree against the model read from the file: empty, or the one-line reason naming the
/// flag. (--rate works at any degree: trajectory_sh_model has the gradient.)
std::string track_model_file_error(const track_request& r, const igrf_coefficient_set& set);

/// dipole-track's flags, in --help order, writing into o.
std::vector<flag> track_flags(track_request& o, track_time_text& times);

/// The CSV header line of the rows (with its '\n'): the columns are fixed, scripts read them
/// by name. With `sensor`, the magnetometer's columns come last.
std::string track_column_header(track_frame frame, bool rate, bool sensor = false,
                                bool sun_sensor = false);

/// What is wrong with --eop and the constants together (empty if nothing): the request holds
/// constants whether or not they were given, so the flags are what conflict.
std::string track_eop_options_error(const std::vector<std::string>& given);

/// The leap-second table of the request: --leap-seconds' file read into `file` (which the
/// table views: it must outlive it), or the built-in table. False and why (one line naming the
/// file, line and column) for a file that cannot be read.
bool track_leap_seconds(const track_request& opt, leap_second_file& file,
                        dipole::leap_second_table& table, std::string& why);

/// The Earth-orientation inputs of the request with the leap-second table `leap` (a time after
/// its expiry allowed: the run warns): the constants, or with eop the series of the file, read
/// into `table` (which the inputs view: it must outlive them; CelesTrak's TAI-UTC column is
/// checked against `leap`). False and why for a file that cannot be read.
bool track_earth_orientation(
    const track_request& opt, eop_table& table, dipole::earth_orientation_inputs& eo,
    std::string& why, const dipole::leap_second_table& leap = dipole::default_leap_seconds());

/// Why the sample at the UTC date `utc` (written `utc_text`) has no Earth orientation in
/// --eop's series (empty if it has, or without --eop); `predicted` is set where its values are
/// predictions.
std::string track_eop_time_error(const track_request& opt,
                                 const dipole::earth_orientation_inputs& eo,
                                 const dipole::julian_date& utc, const std::string& utc_text,
                                 bool& predicted);

/// The warning for a UTC day on or after the expiry of the leap-second table (empty before it).
std::string leap_second_expiry_warning(
    long utc_mjd, const dipole::leap_second_table& table = dipole::default_leap_seconds());

/// The number of values fill_track_row() writes (after the utc column).
constexpr int track_row_values(bool rate) noexcept { return rate ? 14 : 11; }

/// The values of one row after its utc column: t_s, the ITRF position [km], geodetic latitude
/// and longitude [deg] and height [km], the field [T] in the output frame, |B|, and with rate
/// the field's rate [T/s]: track_row_values(rate) values. t_s: seconds since the first sample.
void fill_track_row(const dipole::trajectory_field_sample<double>& f, double t_s, bool rate,
                    double* row) noexcept;

}  // namespace dipole::io
