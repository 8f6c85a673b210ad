#pragma once
// The dipole-csv command line: a table of flags, each parsed strictly and range-checked, that
// fill a csv_request (csv_request.hpp) in its units, and the name of each field as a flag.
// Separate from main() so tests and the fuzzer can drive it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dipole/dipole.hpp"
#include "dipole/io/csv_request.hpp"
#include "dipole/io/field_rows.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/request.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/sh_model.hpp"

namespace dipole::io {

/// Each field of the request as the command line names it (its flag).
inline constexpr named<csv_field> csv_flag_names[] = {
    {"--n", csv_field::n},
    {"--inclination-deg", csv_field::inclination},
    {"--r0-km", csv_field::radius},
    {"--altitude-km", csv_field::altitude},
    {"--tilt-deg", csv_field::tilt},
    {"--moment", csv_field::moment},
    {"--mu", csv_field::mu},
    {"--earth-rate", csv_field::earth_rate},
    {"--raan-deg", csv_field::raan},
    {"--arg-lat-deg", csv_field::arg_lat},
    {"--gmst-deg", csv_field::gmst},
    {"--pole-lon-deg", csv_field::pole_lon},
    {"--frame", csv_field::frame},
    {"--rate", csv_field::rate},
    {"--model", csv_field::model},
    {"--model-file", csv_field::model_file},
    {"--epoch", csv_field::epoch},
    {"--max-degree", csv_field::max_degree},
    {"--compare", csv_field::compare},
    {"--compare-model", csv_field::compare_model},
    {"--compare-series", csv_field::compare_series},
    {"--dt", csv_field::dt},
    {"--samples", csv_field::samples},
    {"--t0", csv_field::t0},
    {"--first-index", csv_field::first_index},
    {"--threads", csv_field::threads},
    {"--output", csv_field::output},
    {"--format", csv_field::format},
    {"--no-header", csv_field::no_header},
    {"--sync", csv_field::sync},
};

/// dipole-csv's --model and --compare-model words, in --help order.
inline constexpr named<model_kind> csv_model_names[] = {{"dipole", model_kind::dipole},
                                                        {"igrf", model_kind::igrf},
                                                        {"wmm", model_kind::wmm},
#if defined(DIPOLE_HAS_WMMHR2025)
                                                        {"wmmhr", model_kind::wmmhr}
#endif
};
/// --compare-model's words: the spherical-harmonic models (not the dipole: it is what is compared).
inline constexpr named<model_kind> compare_model_names[] = {{"igrf", model_kind::igrf},
                                                            {"wmm", model_kind::wmm},
#if defined(DIPOLE_HAS_WMMHR2025)
                                                            {"wmmhr", model_kind::wmmhr}
#endif
};

/// The IGRF epoch when --epoch is not given: the set's own.
inline constexpr double default_epoch_year = igrf14.default_epoch_year;

/// The report's value of a parameter, as --help shows it.
inline std::string report_default(long double v) { return shortest(double(v)); }

/// dipole-csv's flags, storing into `opt`: the parser's table and the source of --help.
/// dipole-csv's flags, storing into `r`: the parser's table and the source of --help. The
/// flags in degrees and km convert to the request's radians and metres (rad_of_deg, m_of_km);
/// the others take the field's own range (csv_ranges).
inline std::vector<flag> csv_flags(csv_request& r) {
  using ranges = csv_ranges;
  constexpr auto open = bound::open;
  constexpr auto closed = bound::closed;
  const std::string radius_km = shortest(earth_radius_km) + " km";
  const std::string from_n = "from --n";
  // The models' ranges come from their coefficient sets, not from literals here; the flags
  // accept the widest, and validate() checks the chosen model's own.
  const dipole::igrf_coefficient_set& igrf = dipole::igrf14;
  return flag_table({
      section(
          "Orbit and dipole (each overrides the value --n implies)",
          {
              integer_flag("--n", ranges::n(), r.n)
                  .help("the report's case n: inclination " +
                        report_default(constants::report_base_inclination_deg) + " + " +
                        report_default(constants::report_inclination_per_n_deg) +
                        " n deg, radius " +
                        report_default(
                            (constants::report_earth_radius_m + constants::report_base_altitude_m) /
                            1000.0L) +
                        " + " + report_default(constants::report_altitude_per_n_m / 1000.0L) +
                        " n km"),
              real_flag("--inclination-deg", "degrees", 0, closed, 180, closed, r.inclination_rad,
                        rad_of_deg)
                  .help("orbit inclination", from_n),
              real_flag("--r0-km", "km from the Earth's centre", earth_radius_km, open, 1e7, closed,
                        r.radius_m, m_of_km)
                  .help("orbit radius (not with --altitude-km)", from_n),
              real_flag("--altitude-km", "km above " + radius_km, 0, open, 1e7, closed,
                        r.altitude_m, m_of_km)
                  .help("orbit altitude (not with --r0-km)", from_n),
              real_flag("--tilt-deg", "degrees", 0, closed, 180, closed, r.tilt_rad, rad_of_deg)
                  .help("dipole tilt from the spin axis",
                        report_default(constants::report_tilt_deg)),
              real_flag("--moment", ranges::moment(), r.moment_Wbm)
                  .help("dipole moment Me", report_default(constants::report_moment_Wbm)),
              real_flag("--mu", ranges::mu(), r.mu_m3_s2)
                  .help("gravitational parameter", report_default(constants::report_mu_m3_s2)),
              real_flag("--earth-rate", ranges::earth_rate(), r.earth_rate_rad_s)
                  .help("Earth rotation rate", report_default(constants::report_earth_rate_rad_s)),
          }),
      section(
          "Geometry (the defaults are the report's phase)",
          {
              real_flag("--raan-deg", "degrees", -360, closed, 360, closed, r.raan_rad, rad_of_deg)
                  .help("right ascension of the ascending node", "0"),
              real_flag("--arg-lat-deg", "degrees", -360, closed, 360, closed, r.arg_lat_rad,
                        rad_of_deg)
                  .help("argument of latitude at t = 0", "0"),
              real_flag("--gmst-deg", "degrees", -360, closed, 360, closed, r.gmst_rad, rad_of_deg)
                  .help("Earth rotation angle at t = 0", "0"),
              real_flag("--pole-lon-deg", "degrees", -360, closed, 360, closed, r.pole_lon_rad,
                        rad_of_deg)
                  .help("east longitude of the boreal geomagnetic pole",
                        report_default(constants::report_pole_lon_deg)),
          }),
      section("Frame and rate",
              {
                  choice_flag("--frame", output_frame_names, r.frame)
                      .help("the components of columns 2-7"),
                  switch_flag("--rate", r.rate)
                      .help("append dH/dt of columns 2-4 in T/s: orbit: of the orbit-frame "
                            "components; eci: as an inertial observer sees it; ecef: as an "
                            "observer fixed to the Earth sees it"),
              }),
      section(
          "Model",
          {
              choice_flag("--model", csv_model_names, r.model)
                  .help(std::string("the closed-form dipole, or ") + igrf.display_name + " or " +
                        wmm2025.display_name + (wmmhr_built_in ? " or WMMHR2025 (wmmhr)" : "") +
                        " along the same orbit"),
              text_flag("--model-file", "a WMM .COF file, an IAGA IGRF table or an SHC file",
                        r.model_file)
                  .help("the rows' model (with --compare the compared one) read from FILE at "
                        "run time instead of a built-in one (not with --model or "
                        "--compare-model): any degree up to " +
                        std::to_string(sh_max_degree<double>) +
                        ", its own epochs, time rule and span"),
              real_flag("--epoch", ranges::epoch(), r.epoch_year)
                  .value("YEAR")
                  .help("for igrf and wmm the model epoch; for dipole, IGRF-14's dipole of "
                        "that year replaces the report's moment, tilt and pole longitude "
                        "(explicit flags still win); with --compare the compared model's "
                        "epoch. For igrf a warning after " +
                            shortest(double(igrf.warn_after_year)),
                        shortest(default_epoch_year)),
              integer_flag("--max-degree", ranges::max_degree(), r.max_degree)
                  .help("truncate the model at degree N", "the model's full degree"),
              switch_flag("--compare", r.compare)
                  .help("instead of the CSV: a table of the direction and magnitude errors of "
                        "the flags' dipole and of the model's own dipole against the model of "
                        "--compare-model, along the orbit and times given"),
              choice_flag("--compare-model", compare_model_names, r.compare_model)
                  .help("with --compare: the field the dipoles are compared with", "igrf"),
              text_flag("--compare-series", "a file path", r.compare_series)
                  .help("with --compare: also the per-sample errors as CSV"),
          }),
      section("Time",
              {
                  real_flag("--dt", ranges::dt(), r.dt_s).help("time step"),
                  integer_flag("--samples", ranges::samples(), r.samples).help("number of rows"),
                  real_flag("--t0", ranges::t0(), r.t0_s).help("first time; row k is at t0 + k dt"),
                  integer_flag("--first-index", ranges::first_index(), r.first_index)
                      .help("the global index of the first row: rows k = N, N+1, ... at t0 + k dt; "
                            "shards from N = 0, n1, n1+n2, ... (--no-header after the first) "
                            "concatenate to the single run's output, byte for byte",
                            "0"),
              }),
      section("Output",
              {
                  integer_flag("--threads", ranges::threads(), r.threads)
                      .help("format on N threads; the bytes are the same for any N",
                            "the number of cores, at most 8"),
                  text_flag("--output", "a file path, or - for standard output", r.output)
                      .alias("-o")
                      .help("write FILE atomically (a temporary beside it, renamed into place "
                            "after the last row)",
                            "stdout"),
                  choice_flag("--format", table_format_names, r.format)
                      .help("csv: text, every number shortest round-trip; npy: NumPy .npy 1.0, "
                            "a record per row with the CSV's column names as float64 fields"),
                  switch_flag("--no-header", r.no_header)
                      .help("csv: leave out the header line (for the shards after the first); "
                            "not with npy, whose header is part of the format"),
                  switch_flag("--sync", r.sync)
                      .help("fsync FILE before the rename, for durability across a power loss"),
              }),
  });
}

/// Parses argv into `r` and validates it. Every error is one line that names the flag and what
/// is allowed.
inline parse_outcome parse_csv_args(int argc, const char* const* argv, csv_request& r) {
  const std::vector<flag> flags = csv_flags(r);
  std::vector<std::string> given;
  parse_outcome outcome = parse_flags(argc, argv, flags, given);
  if (outcome.status != parse_status::run) return outcome;
  // The request holds a model word whether or not --model was given: the flag is what conflicts.
  if (!r.model_file.empty() && was_given(given, "--model"))
    return {parse_status::error,
            "--model-file and --model: allowed: one of them (the file is the model)"};
  const request_error<csv_field> e = r.validate();
  if (!e.ok()) return {parse_status::error, message(e, csv_flag_names)};
  return {};
}

/// Whether a set read at run time takes the built-in models' path (igrf_derivative_model: the
/// batch, --compare; bit for bit the built-in numbers for a built-in set's file): degree <= 13
/// and at most IGRF-14's epochs. Otherwise dipole::sh_model (the rate from its gradient, and
/// --compare's field: compare_report.hpp takes either model).
inline bool csv_model_file_fits(const igrf_coefficient_set& set) noexcept {
  return set.max_degree <= dipole::detail::igrf_storage_degree &&
         set.num_epochs <= igrf14.num_epochs;
}

/// --epoch and --max-degree against a model read from a file (or WMMHR2025's built-in set, run
/// the same way): empty, or the one-line reason naming the flag. --rate and --compare work at
/// any degree.
inline std::string csv_model_file_error(const csv_request& r, const igrf_coefficient_set& set) {
  if (r.epoch_year) {
    std::string why = model_year_error("--epoch", *r.epoch_year, set);
    if (!why.empty()) return why;
  }
  if (r.max_degree) {
    std::string why = model_degree_error("--max-degree", *r.max_degree, set);
    if (!why.empty()) return why;
  }
  return {};
}

}  // namespace dipole::io
