// The definitions of csv_cli.hpp's functions, compiled once into dipole::io.
#include "dipole/io/csv_cli.hpp"

namespace dipole::io {

std::vector<flag> csv_flags(csv_request& r) {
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

parse_outcome parse_csv_args(int argc, const char* const* argv, csv_request& r) {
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

std::string csv_model_file_error(const csv_request& r, const igrf_coefficient_set& set) {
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
