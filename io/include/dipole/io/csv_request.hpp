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
inline bool build_orbit_params(const csv_request& r, orbit_params<double>& p,
                               request_error<csv_field>& e) {
  p = report_case<double>(int(r.n));
  // The epoch with the dipole model: IGRF-14's own dipole of that year replaces the report's
  // 1970s moment, tilt and pole longitude; explicit fields below still override it.
  if (r.epoch_year && r.model == model_kind::dipole && !r.compare && r.model_file.empty()) {
    const epoch_dipole_result<double> d = make_epoch_dipole<double>(*r.epoch_year);
    if (!d.ok()) {
      e = refuse(request_problem::parameters, {csv_field::epoch},
                 std::string("{0}: ") + to_string(d.status().problem));
      return false;
    }
    p = d.value.apply_to(p);
  }
  if (r.inclination_rad) p.inclination_rad = *r.inclination_rad;
  if (r.radius_m) p.radius_m = *r.radius_m;
  // Metres added to metres, so that whole-metre altitudes give exact radii (6378140 + 540000).
  if (r.altitude_m) p.radius_m = earth_radius_m + *r.altitude_m;
  if (r.tilt_rad) p.tilt_rad = *r.tilt_rad;
  if (r.moment_Wbm) p.moment_Wbm = *r.moment_Wbm;
  if (r.mu_m3_s2) p.mu_m3_s2 = *r.mu_m3_s2;
  if (r.earth_rate_rad_s) p.earth_rate_rad_s = *r.earth_rate_rad_s;
  if (r.raan_rad) p.raan_rad = *r.raan_rad;
  if (r.arg_lat_rad) p.arg_lat0_rad = *r.arg_lat_rad;
  if (r.gmst_rad) p.gmst0_rad = *r.gmst_rad;
  if (r.pole_lon_rad) p.pole_lon_rad = *r.pole_lon_rad;
  const param_error pe = validate(p);
  if (pe.ok()) return true;
  // Name the fields that set the parameter (the ranges already exclude the rest).
  std::vector<csv_field> fields;
  std::string who;
  switch (pe.field) {
    case param_field::moment:
      fields = {csv_field::moment, csv_field::epoch}, who = "{0} (or {1})";
      break;
    case param_field::mu: fields = {csv_field::mu}, who = "{0}"; break;
    case param_field::radius:
      fields = {csv_field::radius, csv_field::altitude, csv_field::n}, who = "{0}, {1} or {2}";
      break;
    case param_field::inclination:
      fields = {csv_field::inclination, csv_field::n}, who = "{0} or {1}";
      break;
    case param_field::tilt: fields = {csv_field::tilt}, who = "{0}"; break;
    default: who = "the orbit and dipole flags"; break;
  }
  e = request_error<csv_field>{request_problem::parameters, std::move(fields),
                               who + ": the model's " + to_string(pe.field) + " " +
                                   to_string(pe.problem) +
                                   "; allowed: values for which K and w0 are normal doubles"};
  return false;
}

/// The parameters of a request that passed validate().
inline orbit_params<double> orbit_params_of(const csv_request& r) {
  orbit_params<double> p;
  request_error<csv_field> ignored;
  build_orbit_params(r, p, ignored);
  return p;
}

inline request_error<csv_field> csv_request::validate() const {
  using f = csv_field;
  using ranges = csv_ranges;
  request_error<csv_field> e;
  // Each field in its range.
  const bool in_ranges =
      check_range(f::n, n, ranges::n(), e) &&
      (!inclination_rad ||
       check_range(f::inclination, *inclination_rad, ranges::inclination(), e)) &&
      (!radius_m || check_range(f::radius, *radius_m, ranges::radius(), e)) &&
      (!altitude_m || check_range(f::altitude, *altitude_m, ranges::altitude(), e)) &&
      (!tilt_rad || check_range(f::tilt, *tilt_rad, ranges::tilt(), e)) &&
      (!moment_Wbm || check_range(f::moment, *moment_Wbm, ranges::moment(), e)) &&
      (!mu_m3_s2 || check_range(f::mu, *mu_m3_s2, ranges::mu(), e)) &&
      (!earth_rate_rad_s ||
       check_range(f::earth_rate, *earth_rate_rad_s, ranges::earth_rate(), e)) &&
      (!raan_rad || check_range(f::raan, *raan_rad, ranges::angle(), e)) &&
      (!arg_lat_rad || check_range(f::arg_lat, *arg_lat_rad, ranges::angle(), e)) &&
      (!gmst_rad || check_range(f::gmst, *gmst_rad, ranges::angle(), e)) &&
      (!pole_lon_rad || check_range(f::pole_lon, *pole_lon_rad, ranges::angle(), e)) &&
      (!epoch_year || check_range(f::epoch, *epoch_year, ranges::epoch(), e)) &&
      (!max_degree ||
       check_range(f::max_degree, std::int64_t(*max_degree), ranges::max_degree(), e)) &&
      check_range(f::dt, dt_s, ranges::dt(), e) &&
      check_range(f::samples, samples, ranges::samples(), e) &&
      check_range(f::t0, t0_s, ranges::t0(), e) &&
      (!first_index || check_range(f::first_index, *first_index, ranges::first_index(), e)) &&
      (!threads || check_range(f::threads, std::int64_t(*threads), ranges::threads(), e));
  if (!in_ranges) return e;
  if (compare_model && *compare_model == model_kind::dipole)
    return refuse(request_problem::combination, {f::compare_model},
                  "{0}: 'dipole' is not a known choice; allowed: one of igrf, wmm");
  // The fields together.
  constexpr auto combination = request_problem::combination;
  if (radius_m && altitude_m)
    return refuse(combination, {f::radius, f::altitude},
                  "{0} and {1} both set the orbit radius; allowed: one of them");
  if (!model_file.empty() && compare_model)
    return refuse(combination, {f::compare_model, f::model_file},
                  "{0} and {1}: allowed: one of them (with {1} the file is the compared model)");
  if (max_degree && model == model_kind::dipole && !compare && model_file.empty())
    return refuse(combination, {f::max_degree, f::model, f::compare},
                  "{0} applies to igrf and wmm; allowed: with {1} igrf, {1} wmm or {2}");
  if (compare_model && !compare)
    return refuse(combination, {f::compare_model, f::compare},
                  "{0} goes with {1}; allowed: {1} {0} WORD");
  // The chosen model's own ranges (the ranges above are the widest of all models); a model
  // file's are checked once it is read (csv_model_file_error).
  if (epoch_year && model_file.empty()) {
    std::string why = model_year_error("{0}", *epoch_year, csv_model_set(*this));
    if (!why.empty()) return refuse(request_problem::model_range, {f::epoch}, std::move(why));
  }
  if (max_degree && model_file.empty()) {
    std::string why = model_degree_error("{0}", *max_degree, csv_model_set(*this));
    if (!why.empty()) return refuse(request_problem::model_range, {f::max_degree}, std::move(why));
  }
  if (compare && (model != model_kind::dipole || rate || frame != orbit_row_frame::orbit))
    return refuse(combination, {f::compare, f::model, f::rate, f::frame},
                  "{0} compares the dipole with the IGRF in the orbit frame; allowed: without "
                  "{1}, {2} and {3}");
  if (!compare_series.empty() && !compare)
    return refuse(combination, {f::compare_series, f::compare},
                  "{0} goes with {1}; allowed: {1} {0} FILE");
  if (no_header && format == table_format::npy)
    return refuse(combination, {f::no_header, f::format},
                  "{0} with {1} npy: a .npy file cannot be read without its header; allowed: "
                  "{0} with {1} csv (each npy shard is a complete file)");
  if (compare && (first_index || no_header))
    return refuse(combination, {f::first_index, f::no_header, f::compare},
                  "{0} and {1} shard the rows; {2} writes one table of the whole run; allowed: "
                  "{2} without them");
  // Both bounded (max_first_index + max_samples): the sum cannot overflow.
  const std::int64_t first = first_index.value_or(0);
  const std::int64_t last_index = first + samples - 1;
  const double t_end = t0_s + double(last_index) * dt_s;
  if (!(std::abs(t_end) <= max_abs_time_s)) {
    const std::string bound_text =
        " s is out of range; allowed: |t| <= " + shortest(max_abs_time_s) + " s";
    if (first == 0)
      return refuse(request_problem::out_of_range, {f::t0, f::dt, f::samples},
                    "{0}, {1}, {2}: the last time t0 + (N-1) dt = " + shortest(t_end) + bound_text);
    return refuse(
        request_problem::out_of_range, {f::t0, f::dt, f::first_index, f::samples},
        "{0}, {1}, {2}, {3}: the last time t0 + (K+N-1) dt = " + shortest(t_end) + bound_text);
  }
  orbit_params<double> p;
  if (!build_orbit_params(*this, p, e)) return e;
  if (compare && format != table_format::csv)
    return refuse(combination, {f::format, f::compare},
                  "{0} npy: {1} writes a text table; allowed: {0} csv");
  return {};
}

}  // namespace dipole::io
