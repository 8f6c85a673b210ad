#pragma once
// The dipole-csv command line: a table of flags, each parsed strictly and range-checked, and
// the parameters they give. Separate from main() so tests and the fuzzer can drive it.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/dipole.hpp"
#include "dipole/epoch_dipole.hpp"
#include "dipole/io/field_rows.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/strict_number.hpp"

namespace dipole::io {

/// Everything dipole-csv takes from its command line. Unset optionals take the value that
/// --n implies (the report's case).
struct csv_options {
  std::int64_t n = constants::report_default_n;
  std::optional<double> inclination_deg, r0_km, altitude_km, tilt_deg, moment_Wbm, mu_m3_s2,
      earth_rate_rad_s;
  double dt_s = double(constants::report_dt_s);
  std::int64_t samples = constants::report_samples;
  double t0_s = 0;
  std::int64_t first_index = 0;  ///< the global sample index of the first row (sharded runs)
  bool no_header = false;        ///< csv without its header line (the shards after the first)
  std::optional<double> raan_deg, arg_lat_deg, gmst_deg, pole_lon_deg;
  std::string frame = "orbit";
  bool rate = false;
  std::string model = "dipole";
  std::optional<double> epoch_year;
  std::int64_t max_degree = 0;  ///< 0: not given, the model's full degree
  bool compare = false;
  std::string compare_model = "igrf";  ///< with --compare: the field the dipoles are held against
  std::string compare_series;          ///< with --compare: a per-sample CSV of the errors
  std::int64_t threads = 0;            ///< 0: not given, use the machine's cores (at most 8)
  bool sync = false;                   ///< fsync the output file before renaming it into place
  std::string output;                  ///< empty: standard output
  std::string format = "csv";          ///< csv, or npy (NumPy .npy 1.0)
};

/// Limits stated in --help and in every range message.
inline constexpr std::int64_t max_samples = 10'000'000'000;  // 1e10 rows, ~700 GB of CSV
/// The largest --first-index: with max_samples rows after it, k stays far below 2^53, where
/// double(k) is exact (and below 2^63, where k would overflow).
inline constexpr std::int64_t max_first_index = 1'000'000'000'000;  // 1e12
inline constexpr double max_abs_time_s = 1e9;  // ~32 years; the phase error grows with |t|
inline constexpr double earth_radius_km = double(constants::report_earth_radius_m / 1000.0L);
inline constexpr double earth_radius_m = double(constants::report_earth_radius_m);
/// The IGRF epoch when --epoch is not given: the set's own.
inline constexpr double default_epoch_year = igrf14.default_epoch_year;

/// The spherical-harmonic set the run synthesises: --compare-model with --compare, else --model
/// (igrf14 for the dipole, whose --epoch picks IGRF-14's dipole).
inline const igrf_coefficient_set& csv_model_set(const csv_options& opt) {
  return set_of_model(opt.compare ? opt.compare_model : opt.model);
}

/// The degree the model is truncated at: --max-degree, or the set's full degree.
inline int csv_max_degree(const csv_options& opt) {
  return opt.max_degree > 0 ? int(opt.max_degree) : csv_model_set(opt).max_degree;
}

/// The epoch of the run: --epoch, or the set's default.
inline double csv_epoch(const csv_options& opt) {
  return opt.epoch_year.value_or(csv_model_set(opt).default_epoch_year);
}

/// The report's value of a parameter, as --help shows it.
inline std::string report_default(long double v) { return shortest(double(v)); }

/// dipole-csv's flags, storing into `opt`: the parser's table and the source of --help.
inline std::vector<flag> csv_flags(csv_options& opt) {
  constexpr auto open = bound::open;
  constexpr auto closed = bound::closed;
  const std::string radius_km = shortest(earth_radius_km) + " km";
  const std::string from_n = "from --n";
  // The models' ranges come from their coefficient sets, not from literals here; the flags
  // accept the widest, and parse_csv_args checks the chosen model's own.
  const igrf_year_range any_year = years_of_all_models();
  const dipole::igrf_coefficient_set& igrf = dipole::igrf14;
  return flag_table({
      section(
          "Orbit and dipole (each overrides the value --n implies)",
          {
              integer_flag("--n", "the report's student number", report_min_n, report_max_n, opt.n)
                  .help("the report's case n: inclination " +
                        report_default(constants::report_base_inclination_deg) + " + " +
                        report_default(constants::report_inclination_per_n_deg) +
                        " n deg, radius " +
                        report_default(
                            (constants::report_earth_radius_m + constants::report_base_altitude_m) /
                            1000.0L) +
                        " + " + report_default(constants::report_altitude_per_n_m / 1000.0L) +
                        " n km"),
              real_flag("--inclination-deg", "degrees", 0, closed, 180, closed, opt.inclination_deg)
                  .help("orbit inclination", from_n),
              real_flag("--r0-km", "km from the Earth's centre", earth_radius_km, open, 1e7, closed,
                        opt.r0_km)
                  .help("orbit radius (not with --altitude-km)", from_n),
              real_flag("--altitude-km", "km above " + radius_km, 0, open, 1e7, closed,
                        opt.altitude_km)
                  .help("orbit altitude (not with --r0-km)", from_n),
              real_flag("--tilt-deg", "degrees", 0, closed, 180, closed, opt.tilt_deg)
                  .help("dipole tilt from the spin axis",
                        report_default(constants::report_tilt_deg)),
              real_flag("--moment", "Wb m", 0, open, 1e25, closed, opt.moment_Wbm)
                  .help("dipole moment Me", report_default(constants::report_moment_Wbm)),
              real_flag("--mu", "m^3/s^2", 0, open, 1e25, closed, opt.mu_m3_s2)
                  .help("gravitational parameter", report_default(constants::report_mu_m3_s2)),
              real_flag("--earth-rate", "rad/s", -1, closed, 1, closed, opt.earth_rate_rad_s)
                  .help("Earth rotation rate", report_default(constants::report_earth_rate_rad_s)),
          }),
      section(
          "Geometry (the defaults are the report's phase)",
          {
              real_flag("--raan-deg", "degrees", -360, closed, 360, closed, opt.raan_deg)
                  .help("right ascension of the ascending node", "0"),
              real_flag("--arg-lat-deg", "degrees", -360, closed, 360, closed, opt.arg_lat_deg)
                  .help("argument of latitude at t = 0", "0"),
              real_flag("--gmst-deg", "degrees", -360, closed, 360, closed, opt.gmst_deg)
                  .help("Earth rotation angle at t = 0", "0"),
              real_flag("--pole-lon-deg", "degrees", -360, closed, 360, closed, opt.pole_lon_deg)
                  .help("east longitude of the boreal geomagnetic pole",
                        report_default(constants::report_pole_lon_deg)),
          }),
      section("Frame and rate",
              {
                  choice_flag("--frame", names_of(output_frame_names), opt.frame)
                      .help("the components of columns 2-7"),
                  switch_flag("--rate", opt.rate)
                      .help("append dH/dt of columns 2-4 in T/s: orbit: of the orbit-frame "
                            "components; eci: as an inertial observer sees it; ecef: as an "
                            "observer fixed to the Earth sees it"),
              }),
      section("Model",
              {
                  choice_flag("--model", {"dipole", "igrf", "wmm"}, opt.model)
                      .help(std::string("the closed-form dipole, or ") + igrf.display_name +
                            " or " + wmm2025.display_name + " along the same orbit"),
                  real_flag("--epoch", "decimal year; " + years_by_model_text(),
                            any_year.first_year, closed, any_year.last_year, closed, opt.epoch_year)
                      .value("YEAR")
                      .help("for igrf and wmm the model epoch; for dipole, IGRF-14's dipole of "
                            "that year replaces the report's moment, tilt and pole longitude "
                            "(explicit flags still win); with --compare the compared model's "
                            "epoch. For igrf a warning after " +
                                shortest(double(igrf.warn_after_year)),
                            shortest(default_epoch_year)),
                  integer_flag("--max-degree", "degree; " + degrees_by_model_text(), 1,
                               max_degree_of_all_models(), opt.max_degree)
                      .help("truncate the model at degree N", "the model's full degree"),
                  switch_flag("--compare", opt.compare)
                      .help("instead of the CSV: a table of the direction and magnitude errors of "
                            "the flags' dipole and of the model's own dipole against the model of "
                            "--compare-model, along the orbit and times given"),
                  choice_flag("--compare-model", {"igrf", "wmm"}, opt.compare_model)
                      .help("with --compare: the field the dipoles are compared with"),
                  text_flag("--compare-series", "a file path", opt.compare_series)
                      .help("with --compare: also the per-sample errors as CSV"),
              }),
      section(
          "Time",
          {
              // 1 ns at least: a subnormal step would give every row the same time.
              real_flag("--dt", "seconds", 1e-9, closed, 1e6, closed, opt.dt_s).help("time step"),
              integer_flag("--samples", "rows", 1, max_samples, opt.samples).help("number of rows"),
              real_flag("--t0", "seconds", -max_abs_time_s, closed, max_abs_time_s, closed,
                        opt.t0_s)
                  .help("first time; row k is at t0 + k dt"),
              integer_flag("--first-index", "sample index", 0, max_first_index, opt.first_index)
                  .help("the global index of the first row: rows k = N, N+1, ... at t0 + k dt; "
                        "shards from N = 0, n1, n1+n2, ... (--no-header after the first) "
                        "concatenate to the single run's output, byte for byte",
                        "0"),
          }),
      section("Output",
              {
                  integer_flag("--threads", "formatting threads", 1, 64, opt.threads)
                      .help("format on N threads; the bytes are the same for any N",
                            "the number of cores, at most 8"),
                  text_flag("--output", "a file path, or - for standard output", opt.output)
                      .alias("-o")
                      .help("write FILE atomically (a temporary beside it, renamed into place "
                            "after the last row)",
                            "stdout"),
                  choice_flag("--format", {"csv", "npy"}, opt.format)
                      .help("csv: text, every number shortest round-trip; npy: NumPy .npy 1.0, "
                            "a record per row with the CSV's column names as float64 fields"),
                  switch_flag("--no-header", opt.no_header)
                      .help("csv: leave out the header line (for the shards after the first); "
                            "not with npy, whose header is part of the format"),
                  switch_flag("--sync", opt.sync)
                      .help("fsync FILE before the rename, for durability across a power loss"),
              }),
  });
}

/// The checks across options, after each value passed its own (from the command line, or
/// check_values for the Python module): an empty string, or the one line that names the flags
/// and what is allowed. `given`: the flags that were set.
inline std::string csv_options_error(const csv_options& opt,
                                     const std::vector<std::string>& given) {
  if (opt.r0_km && opt.altitude_km)
    return "--r0-km and --altitude-km both set the orbit radius; allowed: one of them";
  if (was_given(given, "--max-degree") && opt.model == "dipole" && !opt.compare)
    return "--max-degree applies to igrf and wmm; allowed: with --model igrf, --model wmm or "
           "--compare";
  if (was_given(given, "--compare-model") && !opt.compare)
    return "--compare-model goes with --compare; allowed: --compare --compare-model WORD";
  // The chosen model's own ranges (the flags accepted the widest of all models).
  if (opt.epoch_year) {
    std::string why = model_year_error("--epoch", *opt.epoch_year, csv_model_set(opt));
    if (!why.empty()) return why;
  }
  if (was_given(given, "--max-degree")) {
    std::string why = model_degree_error("--max-degree", opt.max_degree, csv_model_set(opt));
    if (!why.empty()) return why;
  }
  if (opt.compare && (opt.model != "dipole" || opt.rate || opt.frame != "orbit"))
    return "--compare compares the dipole with the IGRF in the orbit frame; allowed: without "
           "--model, --rate and --frame";
  if (!opt.compare_series.empty() && !opt.compare)
    return "--compare-series goes with --compare; allowed: --compare --compare-series FILE";
  if (opt.no_header && opt.format == "npy")
    return "--no-header with --format npy: a .npy file cannot be read without its header; allowed: "
           "--no-header with --format csv (each npy shard is a complete file)";
  if (opt.compare && (was_given(given, "--first-index") || opt.no_header))
    return "--first-index and --no-header shard the rows; --compare writes one table of the whole "
           "run; allowed: --compare without them";
  // Both bounded (max_first_index + max_samples): the sum cannot overflow.
  const std::int64_t last_index = opt.first_index + opt.samples - 1;
  const double t_end = opt.t0_s + double(last_index) * opt.dt_s;
  if (!(std::abs(t_end) <= max_abs_time_s)) {
    if (opt.first_index == 0)
      return "--t0, --dt, --samples: the last time t0 + (N-1) dt = " + shortest(t_end) +
             " s is out of range; allowed: |t| <= " + shortest(max_abs_time_s) + " s";
    return "--t0, --dt, --first-index, --samples: the last time t0 + (K+N-1) dt = " +
           shortest(t_end) + " s is out of range; allowed: |t| <= " + shortest(max_abs_time_s) +
           " s";
  }
  return {};
}

/// Parses argv into `opt`. Every error is one line that names the flag and what is allowed.
inline parse_outcome parse_csv_args(int argc, const char* const* argv, csv_options& opt) {
  const std::vector<flag> flags = csv_flags(opt);
  std::vector<std::string> given;
  parse_outcome outcome = parse_flags(argc, argv, flags, given);
  if (outcome.status != parse_status::run) return outcome;
  std::string why = csv_options_error(opt, given);
  if (!why.empty()) return {parse_status::error, std::move(why)};
  return {};
}

/// The model parameters the options describe: the report's case n, overridden flag by flag.
/// Returns false with a one-line reason if the combination is invalid.
inline bool build_params(const csv_options& opt, orbit_params<double>& p, std::string& error) {
  p = report_case<double>(int(opt.n));
  // --epoch with the dipole model: IGRF-14's own dipole of that year replaces the report's
  // 1970s moment, tilt and pole longitude; explicit flags below still override it.
  if (opt.epoch_year && opt.model == "dipole" && !opt.compare) {
    const epoch_dipole_result<double> d = make_epoch_dipole<double>(*opt.epoch_year);
    if (!d.ok()) {
      error = std::string("--epoch: ") + to_string(d.status().problem);
      return false;
    }
    p = d.value.apply_to(p);
  }
  if (opt.inclination_deg) p.inclination_rad = deg_to_rad<double>(*opt.inclination_deg);
  if (opt.r0_km) p.radius_m = *opt.r0_km * 1000.0;
  // In metres, so that whole-metre altitudes give exact radii (6378140 + 540000).
  if (opt.altitude_km) p.radius_m = earth_radius_m + *opt.altitude_km * 1000.0;
  if (opt.tilt_deg) p.tilt_rad = deg_to_rad<double>(*opt.tilt_deg);
  if (opt.moment_Wbm) p.moment_Wbm = *opt.moment_Wbm;
  if (opt.mu_m3_s2) p.mu_m3_s2 = *opt.mu_m3_s2;
  if (opt.earth_rate_rad_s) p.earth_rate_rad_s = *opt.earth_rate_rad_s;
  if (opt.raan_deg) p.raan_rad = deg_to_rad<double>(*opt.raan_deg);
  if (opt.arg_lat_deg) p.arg_lat0_rad = deg_to_rad<double>(*opt.arg_lat_deg);
  if (opt.gmst_deg) p.gmst0_rad = deg_to_rad<double>(*opt.gmst_deg);
  if (opt.pole_lon_deg) p.pole_lon_rad = deg_to_rad<double>(*opt.pole_lon_deg);
  const param_error e = validate(p);
  if (!e.ok()) {
    // Name the flags that set the field (the flag ranges already exclude the rest).
    const char* flags = "";
    switch (e.field) {
      case param_field::moment: flags = "--moment (or --epoch)"; break;
      case param_field::mu: flags = "--mu"; break;
      case param_field::radius: flags = "--r0-km, --altitude-km or --n"; break;
      case param_field::inclination: flags = "--inclination-deg or --n"; break;
      case param_field::tilt: flags = "--tilt-deg"; break;
      default: flags = "the orbit and dipole flags"; break;
    }
    error = std::string(flags) + ": the model's " + to_string(e.field) + " " +
            to_string(e.problem) + "; allowed: values for which K and w0 are normal doubles";
    return false;
  }
  return true;
}

}  // namespace dipole::io
