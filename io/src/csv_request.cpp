// The definitions of csv_request.hpp's functions, compiled once into dipole::io.
#include "dipole/io/csv_request.hpp"

namespace dipole::io {

bool build_orbit_params(const csv_request& r, orbit_params<double>& p,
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

orbit_params<double> orbit_params_of(const csv_request& r) {
  orbit_params<double> p;
  request_error<csv_field> ignored;
  build_orbit_params(r, p, ignored);
  return p;
}

request_error<csv_field> csv_request::validate() const {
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
