// dipole_track(source, ..., opts): dipole-track's rows for MATLAB and Octave, as a struct of
// columns named as the app's CSV header (a MATLAB table where struct2table exists). Three
// sources: a TLE's two lines and a GP file (SGP4 on the app's grid: --start, the epoch by
// default, to --stop every --step), or an ephemeris given as times and states. The options
// fill the typed request (dipole/io/track_request.hpp), checked by its validate(), each refusal
// naming the option (opts.frame); the rows are the app's own calls (tle_state_at,
// field_along_trajectory, fill_track_row), the same doubles. Help: dipole_track.m.
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dipole/io/ephemeris_file.hpp"
#include "dipole/io/field_evaluator.hpp"
#include "dipole/io/tle_source.hpp"
#include "dipole/io/track_cli.hpp"
#include "dipole/io/track_request.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/tle.hpp"
#include "dipole/trajectory_models.hpp"
#include "dipole_mex.hpp"

namespace {

namespace io = dipole::io;
namespace mx = dipole::mex;

/// Each field of a track_request as opts names it.
constexpr io::named<io::track_field> track_option_names[] = {
    {"opts.frame_in", io::track_field::ephemeris_frame},
    {"opts.start", io::track_field::start},
    {"opts.stop", io::track_field::stop},
    {"opts.step", io::track_field::step},
    {"opts.model", io::track_field::model},
    {"opts.max_degree", io::track_field::max_degree},
    {"opts.frame", io::track_field::frame},
    {"opts.rate", io::track_field::rate},
    {"opts.dut1", io::track_field::dut1},
    {"opts.xp_arcsec", io::track_field::xp},
    {"opts.yp_arcsec", io::track_field::yp},
};

constexpr const char* known_options =
    "frame_in (ephemeris), start, stop, step, norad, name, object_id (tle, gp), model, "
    "max_degree, frame, rate, dut1, xp_arcsec, yp_arcsec, table";

/// A time given as UTC text (the app's YYYY-MM-DDThh:mm:ss[.fraction]Z) or as a datenum.
dipole::tai_instant instant_of_time(const mxArray* a, const std::string& name) {
  if (mxIsChar(a)) {
    dipole::tai_instant at;
    std::string why;
    if (!io::parse_time(mx::text_of(a, name), dipole::time_scale::utc, true, false, at, why))
      mx::fail(mx::bad_argument, name + ": " + why);
    return at;
  }
  const double d = mx::scalar_of(a, name + " (UTC text or a datenum)");
  if (!(d >= mx::datenum_threshold && d < 3e6))
    mx::fail(mx::bad_argument,
             name + ": " + io::shortest(d) + " is not a datenum; allowed: UTC text or a datenum");
  return mx::instant_of_unix(mx::unix_ns_of_datenum(d), name);
}

struct track_options {
  io::track_request request;
  io::tle_options tle;  ///< norad, name, object_id
  bool table = true;    ///< a MATLAB table where struct2table exists
  std::vector<std::string> given;
};

track_options options_of(const mxArray* opts) {
  track_options o;
  io::track_request& r = o.request;
  mx::for_each_option(opts, "opts", known_options, [&](const std::string& f, const mxArray* v) {
    const std::string name = "opts." + f;
    o.given.push_back(f);
    if (f == "frame_in") {
      r.ephemeris_frame = mx::word_of(io::state_frame_names, v, name);
    } else if (f == "start") {
      r.start = instant_of_time(v, name);
    } else if (f == "stop") {
      r.stop = instant_of_time(v, name);
    } else if (f == "step") {
      r.step_s = mx::scalar_of(v, name);
    } else if (f == "norad") {
      o.tle.norad = std::uint32_t(mx::integer_of(v, name, 0, io::max_catalog_number));
      o.tle.norad_given = true;
    } else if (f == "name") {
      o.tle.name = mx::text_of(v, name);
    } else if (f == "object_id") {
      o.tle.object_id = mx::text_of(v, name);
    } else if (f == "model") {
      r.model = mx::word_of(io::track_model_names, v, name);
    } else if (f == "max_degree") {
      r.max_degree = int(mx::integer_of(v, name, INT32_MIN, INT32_MAX));
    } else if (f == "frame") {
      r.frame = mx::word_of(io::track_frame_names, v, name);
    } else if (f == "rate") {
      r.rate = mx::flag_of(v, name);
    } else if (f == "dut1") {
      r.dut1_s = mx::scalar_of(v, name);
    } else if (f == "xp_arcsec") {
      r.xp_rad = io::rad_of_arcsec(mx::scalar_of(v, name));
    } else if (f == "yp_arcsec") {
      r.yp_rad = io::rad_of_arcsec(mx::scalar_of(v, name));
    } else if (f == "table") {
      o.table = mx::flag_of(v, name);
    } else {
      return false;
    }
    return true;
  });
  mx::check(r.validate(), track_option_names, io::track_field_names);
  if (r.frame == io::track_frame::body)
    mx::fail(mx::bad_argument,
             "opts.frame: 'body' needs an attitude, which dipole_track does not take; allowed: "
             "gcrf, teme, itrf, ned, orbit");
  return o;
}

bool was_given(const track_options& o, const char* name) {
  for (const std::string& g : o.given)
    if (g == name) return true;
  return false;
}

/// Options that only some sources take.
void refuse_options(const track_options& o, std::initializer_list<const char*> names,
                    const char* source) {
  for (const char* n : names)
    if (was_given(o, n))
      mx::fail(mx::bad_argument,
               std::string("opts.") + n + ": not an option of the '" + source + "' source");
}

/// The pre-folded epochs of a model's set for each degree, built on first use.
const dipole::igrf_series<double>& series_of_degree(io::model_kind kind, int degree) {
  static std::shared_ptr<const dipole::igrf_series<double>> cache[2][64];
  std::shared_ptr<const dipole::igrf_series<double>>& slot =
      cache[kind == io::model_kind::wmm ? 1 : 0][std::size_t(degree)];
  if (!slot) slot = io::field_evaluator::make_series(degree, io::set_of(kind));
  return *slot;
}

/// The rows: their utc text and their values (track_row_values per row).
struct track_rows {
  std::vector<std::string> utc;
  std::vector<double> values;
};

/// The field at one sample, or the refusal naming it.
template <class Model, class When>
void add_row(const Model& model, const When& when, const std::string& utc,
             const dipole::Vector3<double>& r_m, const dipole::Vector3<double>& v_m_s,
             dipole::state_frame in, double t_s, const io::track_request& opt,
             const dipole::earth_orientation_inputs& eo, track_rows& out) {
  const dipole::trajectory_field_sample<double> f = dipole::field_along_trajectory<double>(
      model, when, r_m, v_m_s, in, io::field_frame_of(opt.frame), opt.rate, eo);
  if (!f.ok()) {
    const std::string where = "the sample at " + utc + ": ";
    if (f.error.problem == dipole::trajectory_field_problem::year_not_valid)
      mx::fail(mx::out_of_model, where + "decimal year " + io::shortest(f.error.decimal_year) +
                                     " is outside the " +
                                     io::name_of(io::track_model_names, opt.model) +
                                     " model's validity, " + io::shortest(f.error.valid_from_year) +
                                     " to " + io::shortest(f.error.valid_until_year));
    if (f.error.problem == dipole::trajectory_field_problem::bad_time)
      mx::fail(mx::bad_argument,
               where + "the time is refused: " + dipole::to_string(f.error.time.field) + " " +
                   dipole::to_string(f.error.time.problem));
    mx::fail(mx::bad_argument, where + dipole::to_string(f.error.problem));
  }
  const std::size_t at = out.values.size();
  out.values.resize(at + std::size_t(io::track_row_values(opt.rate)));
  io::fill_track_row(f, t_s, opt.rate, out.values.data() + at);
  out.utc.push_back(utc);
}

/// Runs `body` with the model the request names (a trajectory model of dipole/trajectory_models.hpp).
template <class Body>
void with_model(const io::track_request& opt, Body body) {
  const int degree = io::track_max_degree(opt);
  if (opt.model == io::model_kind::igrf) {
    body(dipole::trajectory_igrf_model<double>(series_of_degree(io::model_kind::igrf, degree)));
  } else if (opt.model == io::model_kind::wmm) {
    body(dipole::trajectory_wmm_model<double>(series_of_degree(io::model_kind::wmm, degree)));
  } else {
    body(dipole::trajectory_dipole_model<double>());
  }
}

/// SGP4 on dipole-track --tle's grid: from --start (the epoch) to --stop (a day later) every
/// --step (10 s), each time from the element set's epoch, TEME states.
track_rows rows_of_elements(const io::tle_source& tle, const track_options& o) {
  const io::track_request& opt = o.request;
  const dipole::sgp4 sat = io::tle_propagator(tle);
  double lo = 0.0, hi = 86400.0;
  if (opt.start) lo = dipole::seconds_between(tle.epoch, *opt.start);
  hi = opt.stop ? dipole::seconds_between(tle.epoch, *opt.stop) : lo + 86400.0;
  if (hi < lo) mx::fail(mx::bad_argument, "opts.stop is before opts.start; allowed: stop >= start");
  const double step = opt.step_s.value_or(10.0);
  // Inclusive of hi where it falls on the grid (to a relative 1e-9 of a step), as the app.
  const double count_d = std::floor((hi - lo) / step + 1e-9) + 1;
  if (!(count_d <= 1e8))
    mx::fail(mx::bad_argument, "opts.start, opts.stop, opts.step: " + io::shortest(count_d) +
                                   " samples; allowed: at most 1e8");
  const auto count = std::size_t(count_d);
  std::vector<dipole::tai_seconds> when(count);
  std::vector<dipole::Vector3<double>> r(count), v(count);
  for (std::size_t k = 0; k < count; ++k) {                // every time propagated before any field
    const double t = lo + double(std::int64_t(k)) * step;  // from k, never accumulated
    when[k] = dipole::offset_by(tle.epoch, t);
    const dipole::sgp4_result s = io::tle_state_at(sat, tle.gp, when[k]);
    if (!s.ok())
      mx::fail(mx::sgp4_failed, "SGP4 fails at " + io::utc_text_us(when[k]) + " (" +
                                    io::shortest(t) +
                                    " s from the epoch): " + io::sgp4_failure_text(s.error) +
                                    "; allowed: times where the elements propagate");
    r[k] = s.value.position_m, v[k] = s.value.velocity_m_s;
  }
  track_rows out;
  out.utc.reserve(count);
  const dipole::earth_orientation_inputs eo = io::earth_orientation_of(opt);
  with_model(opt, [&](const auto& model) {
    for (std::size_t k = 0; k < count; ++k) {
      const dipole::julian_date jd =
          dipole::utc_julian_date(dipole::utc_from_tai(when[k].s, when[k].fraction));
      const double t_s = double(std::int64_t(k)) * step;  // the app's t(k) - t(0), below
      add_row(model, jd, io::utc_text_us(when[k]), r[k], v[k], dipole::state_frame::teme,
              (lo + t_s) - lo, opt, eo, out);
    }
  });
  return out;
}

/// A TLE's two lines as dipole-track --tle reads a set (tle_source.hpp, read_tle_file).
io::tle_source tle_of_lines(const mxArray* line1, const mxArray* line2) {
  io::tle_source out;
  const std::string l1 = mx::text_of(line1, "line1"), l2 = mx::text_of(line2, "line2");
  const dipole::tle_error e = dipole::parse_tle(l1, l2, out.elements);
  if (!e.ok())
    mx::fail(mx::bad_input, "line" + std::to_string(e.line) +
                                (e.column > 0 ? ", column " + std::to_string(e.column) : "") +
                                ": " + dipole::to_string(e.problem));
  if (out.elements.epoch_year < 1972)
    mx::fail(mx::bad_input, "line1: the epoch year " + std::to_string(out.elements.epoch_year) +
                                " is before 1972; allowed: epochs from 1972 on");
  out.gp = dipole::to_gp_elements(out.elements);
  if (const dipole::gp_error g = dipole::check(out.gp); !g.ok())
    mx::fail(mx::bad_input, std::string("line1: ") + dipole::message(g).text);
  out.epoch = dipole::tle_epoch_instant(out.elements);
  return out;
}

/// The exact instants of an ephemeris's times: UTC text (a cellstr), datenums or datetimes.
std::vector<dipole::tai_instant> instants_of(const mxArray* utc) {
  const std::size_t n = mxGetNumberOfElements(utc);
  std::vector<dipole::tai_instant> out(n);
  if (mxIsCell(utc)) {
    for (std::size_t k = 0; k < n; ++k) {
      const mxArray* c = mxGetCell(utc, mwIndex(k));
      const std::string name = "utc{" + std::to_string(k + 1) + "}";
      if (!c) mx::fail(mx::bad_argument, name + ": must be UTC text");
      std::string why;
      if (!io::parse_time(mx::text_of(c, name), dipole::time_scale::utc, true, false, out[k], why))
        mx::fail(mx::bad_argument, name + ": " + why);
    }
    return out;
  }
  mxArray* posix = mxIsClass(utc, "datetime") ? mx::posix_seconds_of_datetime(utc, "utc") : nullptr;
  const mxArray* a = posix ? posix : utc;
  if (!mx::is_real_double(a))
    mx::fail(mx::bad_argument, "utc: must be a cell array of UTC text, datenums or datetimes");
  const double* d = mxGetPr(a);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string name = mx::element_name("utc", k);
    if (!posix && !(d[k] >= mx::datenum_threshold && d[k] < 3e6))
      mx::fail(mx::bad_argument, name + " = " + io::shortest(d[k]) + " is not a datenum");
    const double ns = posix ? d[k] * 1e9 : double(mx::unix_ns_of_datenum(d[k]));
    if (!(std::abs(ns) < 9e18)) mx::fail(mx::bad_argument, name + " is not a time in range");
    out[k] = mx::instant_of_unix(std::llround(ns), name);
  }
  if (posix) mxDestroyArray(posix);
  return out;
}

/// An N x 3 real double matrix of `name`, as its rows.
std::vector<dipole::Vector3<double>> states_of(const mxArray* a, const char* name, std::size_t rows,
                                               double to_si) {
  if (!mx::is_real_double(a) || mxGetNumberOfDimensions(a) != 2 || mxGetN(a) != 3 ||
      mxGetM(a) != rows)
    mx::fail(mx::bad_argument, std::string(name) + ": must be a real " + std::to_string(rows) +
                                   " x 3 matrix (one state per time)");
  const double* p = mxGetPr(a);
  std::vector<dipole::Vector3<double>> out(rows);
  for (std::size_t k = 0; k < rows; ++k) {
    for (int i = 0; i < 3; ++i) {
      const double x = p[std::size_t(i) * rows + k];
      if (!std::isfinite(x))
        mx::fail(mx::bad_argument, std::string(name) + "(" + std::to_string(k + 1) + ", " +
                                       std::to_string(i + 1) + ") = " + io::shortest(x) +
                                       " is not finite; allowed: finite numbers");
      out[k][i] = x * to_si;
    }
  }
  return out;
}

/// The states at their own epochs, as dipole-track --ephemeris without --step.
track_rows rows_of_ephemeris(const mxArray* utc, const mxArray* r_km, const mxArray* v_km_s,
                             const track_options& o) {
  const io::track_request& opt = o.request;
  const std::vector<dipole::tai_instant> at = instants_of(utc);
  const std::size_t rows = at.size();
  if (rows == 0) mx::fail(mx::bad_argument, "utc: no sample; allowed: at least one time");
  const std::vector<dipole::Vector3<double>> r = states_of(r_km, "r_km", rows, 1000.0);
  const std::vector<dipole::Vector3<double>> v = states_of(v_km_s, "v_km_s", rows, 1000.0);
  track_rows out;
  out.utc.reserve(rows);
  const dipole::earth_orientation_inputs eo = io::earth_orientation_of(opt);
  with_model(opt, [&](const auto& model) {
    for (std::size_t k = 0; k < rows; ++k)
      add_row(model, at[k], io::utc_text_us(dipole::split(at[k])), r[k], v[k], opt.ephemeris_frame,
              dipole::seconds_between(at[0], at[k]), opt, eo, out);
  });
  return out;
}

/// The struct of columns (a table where struct2table exists and opts.table is not false).
mxArray* columns_of(const track_rows& rows, const io::track_request& opt, bool table) {
  std::string header = io::track_column_header(opt.frame, opt.rate);
  header.pop_back();  // '\n'
  std::vector<std::string> names;
  std::size_t from = 0;
  for (std::size_t comma; (comma = header.find(',', from)) != std::string::npos; from = comma + 1)
    names.push_back(header.substr(from, comma - from));
  names.push_back(header.substr(from));
  std::vector<const char*> fields;
  for (const std::string& n : names) fields.push_back(n.c_str());
  mxArray* s = mxCreateStructMatrix(1, 1, int(fields.size()), fields.data());
  const std::size_t n = rows.utc.size();
  mxArray* utc = mxCreateCellMatrix(mwSize(n), 1);
  for (std::size_t k = 0; k < n; ++k)
    mxSetCell(utc, mwIndex(k), mxCreateString(rows.utc[k].c_str()));
  mxSetFieldByNumber(s, 0, 0, utc);
  const std::size_t values = std::size_t(io::track_row_values(opt.rate));
  for (std::size_t c = 0; c < values; ++c) {
    mxArray* col = mxCreateDoubleMatrix(mwSize(n), 1, mxREAL);
    double* p = mxGetPr(col);
    for (std::size_t k = 0; k < n; ++k) p[k] = rows.values[k * values + c];
    mxSetFieldByNumber(s, 0, int(1 + c), col);
  }
  if (!table) return s;
  mxArray* name = mxCreateString("struct2table");
  mxArray* exists = nullptr;
  const bool have =
      mexCallMATLAB(1, &exists, 1, &name, "exist") == 0 && exists && mxGetScalar(exists) != 0;
  if (!have) return s;
  mxArray* t = nullptr;
  return mexCallMATLAB(1, &t, 1, &s, "struct2table") == 0 && t ? t : s;
}

void track(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  constexpr const char* forms =
      "dipole_track('tle', line1, line2, opts), dipole_track('gp', path, opts), "
      "dipole_track('ephemeris', utc, r_km, v_km_s, opts)";
  if (nrhs < 1)
    mx::fail(mx::bad_argument, std::string("dipole_track: no source; allowed: ") + forms);
  if (nlhs > 1) mx::fail(mx::bad_argument, "dipole_track: one output (the columns)");
  const std::string source = mx::text_of(prhs[0], "source");
  auto arguments = [&](int n) {
    if (nrhs != n && nrhs != n + 1)
      mx::fail(mx::bad_argument, "dipole_track('" + source + "', ...): " + std::to_string(nrhs) +
                                     " arguments; allowed: " + forms);
    return options_of(nrhs == n + 1 ? prhs[n] : nullptr);
  };
  track_rows rows;
  track_options o;
  if (source == "tle") {
    o = arguments(3);
    refuse_options(o, {"frame_in", "norad", "name", "object_id"}, "tle");
    rows = rows_of_elements(tle_of_lines(prhs[1], prhs[2]), o);
  } else if (source == "gp") {
    o = arguments(2);
    refuse_options(o, {"frame_in"}, "gp");
    io::tle_source tle;
    std::string why;
    if (!io::read_gp_source(mx::text_of(prhs[1], "path"), o.tle, tle, why))
      mx::fail(mx::bad_input, why);
    rows = rows_of_elements(tle, o);
  } else if (source == "ephemeris") {
    o = arguments(4);
    refuse_options(o, {"start", "stop", "step", "norad", "name", "object_id"}, "ephemeris");
    rows = rows_of_ephemeris(prhs[1], prhs[2], prhs[3], o);
  } else {
    mx::fail(mx::bad_argument, "source: '" + io::printable(source) +
                                   "' is not a known choice; allowed: one of tle, gp, ephemeris");
  }
  plhs[0] = columns_of(rows, o.request, o.table);
}

}  // namespace

void mexFunction(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  mx::run_gateway([&] { track(nlhs, plhs, nrhs, prhs); });
}
