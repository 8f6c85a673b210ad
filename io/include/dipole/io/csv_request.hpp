#pragma once
// A dipole-csv run as a typed request: the orbit, the dipole and the model in SI units (radians,
// metres, seconds), the frame, model and format as enums, each optional where the run takes a
// default, and validate(), which checks every field and the fields together. The command line
// fills it from its flags (csv_cli.hpp), the Python module from its arguments; each names the
// fields its own way in the messages (request.hpp).

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "dipole/dipole.hpp"
#include "dipole/epoch_dipole.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/request.hpp"
#include "dipole/orbit_rows.hpp"
#include "dipole/sh_model.hpp"

namespace dipole::io {

/// The fields of a csv_request, to name them in its errors.
enum class csv_field {
  n,
  inclination,
  radius,
  altitude,
  tilt,
  moment,
  mu,
  earth_rate,
  raan,
  arg_lat,
  gmst,
  pole_lon,
  frame,
  rate,
  model,
  model_file,
  epoch,
  max_degree,
  compare,
  compare_model,
  compare_series,
  dt,
  samples,
  t0,
  first_index,
  threads,
  output,
  format,
  no_header,
  sync
};

/// A dipole-csv run. Unset orbit and dipole fields take the value that `n` implies (the
/// report's case, dipole/params.hpp); the others default to the report's run.
struct csv_request {
  std::int64_t n = constants::report_default_n;  ///< the report's case
  std::optional<double> inclination_rad;
  std::optional<double> radius_m;    ///< from the Earth's centre (not with altitude_m)
  std::optional<double> altitude_m;  ///< above earth_radius_m (not with radius_m)
  std::optional<double> tilt_rad, moment_Wbm, mu_m3_s2, earth_rate_rad_s;
  std::optional<double> raan_rad, arg_lat_rad, gmst_rad, pole_lon_rad;  ///< at t = 0
  orbit_row_frame frame = orbit_row_frame::orbit;
  bool rate = false;  ///< append dH/dt
  model_kind model = model_kind::dipole;
  /// A coefficient file read at run time (sh_coefficient_file.hpp) as the rows' model (or, with
  /// compare, the compared one) instead of `model`, or empty; epoch_year and max_degree are
  /// checked against it once it is read (csv_model_file_error).
  std::string model_file;
  std::optional<double> epoch_year;         ///< decimal year; unset: the set's default epoch
  std::optional<int> max_degree;            ///< unset: the model's full degree
  bool compare = false;                     ///< a table of the dipoles' errors instead of the rows
  std::optional<model_kind> compare_model;  ///< with compare: igrf (unset) or wmm
  std::string compare_series;               ///< with compare: a per-sample CSV; empty: none
  double dt_s = double(constants::report_dt_s);
  std::int64_t samples = constants::report_samples;
  double t0_s = 0;
  std::optional<std::int64_t> first_index;  ///< the global index of the first row (shards)
  std::optional<int> threads;               ///< formatting threads; unset: the machine's
  std::string output;                       ///< a path; empty or "-": standard output
  table_format format = table_format::csv;
  bool no_header = false;  ///< csv without its header line (the shards after the first)
  bool sync = false;       ///< fsync the output file before renaming it into place

  request_error<csv_field> validate() const;
};

/// The members' names: what a csv_request's errors say when the caller names no other.
inline constexpr named<csv_field> csv_field_names[] = {
    {"n", csv_field::n},
    {"inclination_rad", csv_field::inclination},
    {"radius_m", csv_field::radius},
    {"altitude_m", csv_field::altitude},
    {"tilt_rad", csv_field::tilt},
    {"moment_Wbm", csv_field::moment},
    {"mu_m3_s2", csv_field::mu},
    {"earth_rate_rad_s", csv_field::earth_rate},
    {"raan_rad", csv_field::raan},
    {"arg_lat_rad", csv_field::arg_lat},
    {"gmst_rad", csv_field::gmst},
    {"pole_lon_rad", csv_field::pole_lon},
    {"frame", csv_field::frame},
    {"rate", csv_field::rate},
    {"model", csv_field::model},
    {"model_file", csv_field::model_file},
    {"epoch_year", csv_field::epoch},
    {"max_degree", csv_field::max_degree},
    {"compare", csv_field::compare},
    {"compare_model", csv_field::compare_model},
    {"compare_series", csv_field::compare_series},
    {"dt_s", csv_field::dt},
    {"samples", csv_field::samples},
    {"t0_s", csv_field::t0},
    {"first_index", csv_field::first_index},
    {"threads", csv_field::threads},
    {"output", csv_field::output},
    {"format", csv_field::format},
    {"no_header", csv_field::no_header},
    {"sync", csv_field::sync},
};

/// Limits of the run (also stated in --help).
inline constexpr std::int64_t max_samples = 10'000'000'000;  // 1e10 rows, ~700 GB of CSV
/// The largest first index: with max_samples rows after it, k stays far below 2^53, where
/// double(k) is exact (and below 2^63, where k would overflow).
inline constexpr std::int64_t max_first_index = 1'000'000'000'000;  // 1e12
inline constexpr double max_abs_time_s = 1e9;  // ~32 years; the phase error grows with |t|
inline constexpr double earth_radius_km = double(constants::report_earth_radius_m / 1000.0L);
inline constexpr double earth_radius_m = double(constants::report_earth_radius_m);

/// The ranges of the fields, in the request's units. The command line's flags in degrees and
/// km state theirs in those units; these are their images (rad_of_deg, m_of_km).
struct csv_ranges {
  static integer_range n() { return {report_min_n, report_max_n, "the report's student number"}; }
  static real_range inclination() {
    return {rad_of_deg(0), bound::closed, rad_of_deg(180), bound::closed, "rad"};
  }
  static real_range radius() {
    return {m_of_km(earth_radius_km), bound::open, m_of_km(1e7), bound::closed,
            "m from the Earth's centre"};
  }
  static real_range altitude() {
    return {0, bound::open, m_of_km(1e7), bound::closed,
            "m above " + shortest(earth_radius_m) + " m"};
  }
  static real_range tilt() { return inclination(); }
  static real_range moment() { return {0, bound::open, 1e25, bound::closed, "Wb m"}; }
  static real_range mu() { return {0, bound::open, 1e25, bound::closed, "m^3/s^2"}; }
  static real_range earth_rate() { return {-1, bound::closed, 1, bound::closed, "rad/s"}; }
  static real_range angle() {
    return {rad_of_deg(-360), bound::closed, rad_of_deg(360), bound::closed, "rad"};
  }
  static real_range epoch() {
    const igrf_year_range any = years_of_all_models();
    return {any.first_year, bound::closed, any.last_year, bound::closed,
            "decimal year; " + years_by_model_text()};
  }
  static integer_range max_degree() {
    return {1, dipole::sh_max_degree<double>,
            "degree; " + degrees_by_model_text() + ", a model file [1, its degree]"};
  }
  // 1 ns at least: a subnormal step would give every row the same time.
  static real_range dt() { return {1e-9, bound::closed, 1e6, bound::closed, "seconds"}; }
  static integer_range samples() { return {1, max_samples, "rows"}; }
  static real_range t0() {
    return {-max_abs_time_s, bound::closed, max_abs_time_s, bound::closed, "seconds"};
  }
  static integer_range first_index() { return {0, max_first_index, "sample index"}; }
  static integer_range threads() { return {1, 64, "formatting threads"}; }
};

/// The spherical-harmonic set the run synthesises: compare_model with compare, else model
/// (igrf14 for the dipole, whose epoch picks IGRF-14's dipole).
inline const igrf_coefficient_set& csv_model_set(const csv_request& r) noexcept {
  return set_of(r.compare ? r.compare_model.value_or(model_kind::igrf) : r.model);
}

/// The degree the model is truncated at: max_degree, or the set's full degree.
inline int csv_max_degree(const csv_request& r) noexcept {
  return r.max_degree ? *r.max_degree : csv_model_set(r).max_degree;
}

/// The epoch of the run: epoch_year, or the set's default.
inline double csv_epoch(const csv_request& r) noexcept {
  return r.epoch_year.value_or(csv_model_set(r).default_epoch_year);
}

/// The model parameters of the request: the report's case n, overridden field by field; false
/// with `e` set if the core refuses them (dipole/params.hpp, validate).
bool build_orbit_params(const csv_request& r, orbit_params<double>& p, request_error<csv_field>& e);

/// The parameters of a request that passed validate().
orbit_params<double> orbit_params_of(const csv_request& r);

}  // namespace dipole::io
