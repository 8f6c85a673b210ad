#pragma once
// dipole-track's command line and row layout: its flags, the column header and the numbers of
// one row from a trajectory sample. Shared by the tool and the Python package (python/), so
// that both read the same options with the same messages and give the same bits.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "dipole/constants.hpp"
#include "dipole/io/eop_reader.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/named.hpp"
#include "dipole/io/sensor_columns.hpp"
#include "dipole/trajectory_field.hpp"

namespace dipole::io {

/// What dipole-track was asked for (the flags of track_flags()).
struct track_options {
  std::string ephemeris, oem, ephemeris_frame = "gcrf", start, stop;
  std::optional<double> step_s;
  std::string model = "igrf";
  std::int64_t max_degree = 0;  ///< 0: not given, the model's full degree
  std::string frame = "itrf";
  bool rate = false;
  double dut1_s = 0.0, xp_arcsec = 0.0, yp_arcsec = 0.0;
  std::string eop;  ///< --eop: an Earth-orientation file (dipole/io/eop_reader.hpp)
  std::string output;
  std::int64_t threads = 0;
  std::string format = "csv";
  sensor_options sensor;  ///< attitude and magnetometer (dipole/io/sensor_columns.hpp)
};

/// The --ephemeris-frame words, in --help order, with the frame of the states each names.
inline constexpr named<dipole::state_frame> state_frame_names[] = {
    {"gcrf", dipole::state_frame::gcrf},
    {"eme2000", dipole::state_frame::eme2000},
    {"teme", dipole::state_frame::teme},
    {"itrf", dipole::state_frame::itrf}};
/// The --frame words, in --help order, with the frame of the field each names.
inline constexpr named<dipole::field_frame> field_frame_names[] = {
    {"gcrf", dipole::field_frame::gcrf},
    {"teme", dipole::field_frame::teme},
    {"itrf", dipole::field_frame::itrf},
    {"ned", dipole::field_frame::ned},
    {"orbit", dipole::field_frame::orbit}};
/// The --frame words: the field frames, then "body" (the attitude's body axes).
inline std::vector<std::string> track_frame_words() {
  std::vector<std::string> words = names_of(field_frame_names);
  words.emplace_back("body");
  return words;
}
/// The frame the field is computed in for the --frame word: for "body", GCRF, which the
/// attitude rotates into body axes (sensor_columns.hpp); nothing for a word it does not know.
inline std::optional<dipole::field_frame> track_field_frame(const std::string& word) {
  if (word == "body") return dipole::field_frame::gcrf;
  return value_named(field_frame_names, word);
}

/// dipole-track's flags, in --help order, writing into o.
inline std::vector<flag> track_flags(track_options& o) {
  return flag_table(
      {section("Input",
               {
                   text_flag("--ephemeris", "a CSV file path", o.ephemeris)
                       .help("the states as CSV (see above)"),
                   text_flag("--oem", "a CCSDS OEM (KVN) file path", o.oem)
                       .help("the states as a CCSDS OEM (see above)"),
                   choice_flag("--ephemeris-frame", names_of(state_frame_names), o.ephemeris_frame)
                       .argument_name("frame_in")
                       .help("the frame of the --ephemeris states (an OEM names its own)"),
               }),
       section("Sampling",
               {
                   text_flag("--start", "a UTC time YYYY-MM-DDThh:mm:ss[.fraction]Z", o.start)
                       .value("UTC")
                       .help("first sample", "the first state; the epoch for --tle"),
                   text_flag("--stop", "a UTC time YYYY-MM-DDThh:mm:ss[.fraction]Z", o.stop)
                       .value("UTC")
                       .help("last sample, inclusive where it falls on the grid",
                             "the last state; --start + 1 day for --tle"),
                   real_flag("--step", "s", 0.0, bound::open, 1e7, bound::closed, o.step_s)
                       .value("SECONDS")
                       .help("a regular grid from --start, interpolated",
                             "the file's own epochs; 10 for --tle"),
               }),
       section("Model and frame",
               {
                   choice_flag("--model", {"dipole", "igrf", "wmm"}, o.model)
                       .help(std::string("igrf: ") + dipole::igrf14.display_name +
                             "; dipole: " + dipole::igrf14.display_name +
                             "'s centred dipole of each sample's year; wmm: " +
                             dipole::wmm2025.display_name + ", samples in " +
                             years_text(dipole::wmm2025)),
                   integer_flag("--max-degree", "degree; " + degrees_by_model_text(), 1,
                                max_degree_of_all_models(), o.max_degree)
                       .help("truncate the model at degree N (not with --model dipole)",
                             "the model's full degree"),
                   choice_flag("--frame", track_frame_words(), o.frame)
                       .help("the frame of the field components"),
                   switch_flag("--rate", o.rate).help("add dB/dt seen in that frame [T/s]"),
                   real_flag("--dut1", "s", -0.9, bound::open, 0.9, bound::open, o.dut1_s)
                       .argument_name("dut1_s")
                       .value("SECONDS")
                       .help("UT1 - UTC (IERS Bulletin A)"),
                   real_flag("--xp-arcsec", "arcsec", -2.0, bound::closed, 2.0, bound::closed,
                             o.xp_arcsec)
                       .help("polar motion x (IERS Bulletin A)"),
                   real_flag("--yp-arcsec", "arcsec", -2.0, bound::closed, 2.0, bound::closed,
                             o.yp_arcsec)
                       .help("polar motion y (IERS Bulletin A)"),
                   text_flag("--eop", "an IERS finals2000A, EOP 20 C04 or CelesTrak EOP CSV path",
                             o.eop)
                       .help("UT1 - UTC, polar motion and dX, dY from FILE, interpolated at "
                             "each sample (instead of the three constants)",
                             "the constants"),
               }),
       section("Output",
               {
                   text_flag("--output", "a file path, or - for standard output", o.output)
                       .alias("-o")
                       .help("write FILE atomically (a temporary beside it, renamed at the end)",
                             "stdout"),
                   integer_flag("--threads", "threads", 0, 64, o.threads)
                       .help("threads formatting rows; 0: the machine's cores, up to 8"),
                   choice_flag("--format", {"csv", "npy"}, o.format)
                       .help("csv: text, every number shortest round-trip; npy: NumPy .npy 1.0, a "
                             "record per row with the CSV's column names as fields (utc as "
                             "datetime64[us], the others float64)"),
               }),
       sensor_flags(o.sensor)});
}

/// The CSV header line of the rows (with its '\n'): the columns are fixed, scripts read them
/// by name. With `sensor`, the magnetometer's columns come last.
inline std::string track_column_header(const std::string& frame, bool rate, bool sensor = false) {
  std::string h = "utc,t_s,x_itrf_km,y_itrf_km,z_itrf_km,lat_deg,lon_deg,alt_km,";
  std::string c[3];
  if (frame == "ned") {
    c[0] = "N", c[1] = "E", c[2] = "D";
  } else {
    const std::string tag = frame == "orbit"  ? "O"
                            : frame == "body" ? "B"
                            : frame == "gcrf" ? "GCRF"
                            : frame == "teme" ? "TEME"
                                              : "ITRF";
    for (int k = 0; k < 3; ++k) c[k] = std::string(1, char('x' + k)) + "_" + tag;
  }
  for (int k = 0; k < 3; ++k) h += "B" + c[k] + "_T,";
  h += "B_T";
  if (rate)
    for (int k = 0; k < 3; ++k) h += ",dB" + c[k] + "_dt_T_s";
  if (sensor) h += ",mx_S_T,my_S_T,mz_S_T";
  return h + "\n";
}

/// What is wrong with the model and frame options together (empty if nothing): the checks that
/// need no input file.
inline std::string track_model_options_error(const track_options& opt,
                                             const std::vector<std::string>& given) {
  if (was_given(given, "--eop"))
    for (const char* name : {"--dut1", "--xp-arcsec", "--yp-arcsec"})
      if (was_given(given, name))
        return std::string("--eop and ") + name +
               " are exclusive; allowed: the file's values or the constants";
  return max_degree_for_model_error(opt.model, was_given(given, "--max-degree"), opt.max_degree);
}

/// The Earth-orientation inputs of the options: the constants, or with --eop the series of the
/// file, read into `table` (which the inputs view: it must outlive them). False and why for a
/// file that cannot be read.
inline bool track_earth_orientation(const track_options& opt, eop_table& table,
                                    dipole::earth_orientation_inputs& eo, std::string& why) {
  eo = {opt.dut1_s,
        {opt.xp_arcsec * dipole::rad_per_arcsec, opt.yp_arcsec * dipole::rad_per_arcsec},
        {}};
  if (opt.eop.empty()) return true;
  if (!read_eop_file(opt.eop, table, why)) return false;
  eo.series = table.series();
  return true;
}

/// Why the sample at the UTC date `utc` (written `utc_text`) has no Earth orientation in
/// --eop's series (empty if it has, or without --eop); `predicted` is set where its values are
/// predictions.
inline std::string track_eop_time_error(const track_options& opt,
                                        const dipole::earth_orientation_inputs& eo,
                                        const dipole::julian_date& utc, const std::string& utc_text,
                                        bool& predicted) {
  predicted = false;
  if (eo.series.size == 0) return {};
  const dipole::eop_result<dipole::eop_values> v = dipole::eop_values_at(eo.series, utc);
  predicted = v.ok() && v.value.predicted;
  if (v.ok() || v.error.problem != dipole::eop_problem::outside) return {};
  const dipole::calendar_date a = dipole::date_from_mjd(v.error.first_mjd);
  const dipole::calendar_date b = dipole::date_from_mjd(v.error.last_mjd);
  char span[96];
  std::snprintf(span, sizeof span, "MJD %ld to %ld (%04d-%02d-%02d to %04d-%02d-%02d)",
                v.error.first_mjd, v.error.last_mjd, a.year, a.month, a.day, b.year, b.month,
                b.day);
  return "--eop " + opt.eop + ": the time " + utc_text +
         " is outside its Earth-orientation series, " + span +
         "; allowed: times within the file's days";
}

/// The warning for a UTC day on or after the expiry of the leap-second table (empty before it).
inline std::string leap_second_expiry_warning(
    long utc_mjd, const dipole::leap_second_table& table = dipole::default_leap_seconds()) {
  if (!dipole::past_expiry(utc_mjd, table)) return {};
  const dipole::calendar_date d = dipole::date_from_mjd(utc_mjd);
  const dipole::calendar_date x = dipole::date_from_mjd(table.expires_mjd);
  char text[200];
  std::snprintf(text, sizeof text,
                "%04d-%02d-%02d is on or after %04d-%02d-%02d, the expiry of the leap-second "
                "table: a leap second announced since is not applied",
                d.year, d.month, d.day, x.year, x.month, x.day);
  return text;
}

/// The degree the spherical-harmonic model is truncated at: --max-degree, or the model's own.
inline int track_max_degree(const track_options& opt) noexcept {
  return opt.max_degree > 0 ? int(opt.max_degree) : set_of_model(opt.model).max_degree;
}

/// The number of values fill_track_row() writes (after the utc column).
constexpr int track_row_values(bool rate) noexcept { return rate ? 14 : 11; }

/// The values of one row after its utc column: t_s, the ITRF position [km], geodetic latitude
/// and longitude [deg] and height [km], the field [T] in the output frame, |B|, and with rate
/// the field's rate [T/s]: track_row_values(rate) values. t_s: seconds since the first sample.
inline void fill_track_row(const dipole::trajectory_field_sample<double>& f, double t_s, bool rate,
                           double* row) noexcept {
  constexpr double rad_to_deg = double(180.0L / dipole::constants::pi);
  row[0] = t_s;
  for (int i = 0; i < 3; ++i) row[1 + i] = f.r_itrf_m[i] / 1000.0;
  row[4] = f.geodetic.lat_rad * rad_to_deg;
  row[5] = f.geodetic.lon_rad * rad_to_deg;
  row[6] = f.geodetic.height_m / 1000.0;
  for (int i = 0; i < 3; ++i) row[7 + i] = f.B_T[i];
  row[10] = f.B_T.norm();
  if (rate)
    for (int i = 0; i < 3; ++i) row[11 + i] = f.dB_dt_T_s[i];
}

}  // namespace dipole::io
