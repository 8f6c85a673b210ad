// dipole_field(model, time, lat_deg, lon_deg, alt_km, ...): dipole-field's field for MATLAB
// and Octave, in tesla, at arrays of points of any shape. The model and max_degree fill the
// typed request (dipole/io/field_request.hpp), validated by its validate(); each point is
// checked against dipole-field's ranges (dipole/io/point_line.hpp), and the field is the app's
// own call (field_evaluator::field_NED_years), so the values are dipole-field's nT / 1e9 as
// doubles: B_T * 1e9 is the app's nT, bit for bit. Help: dipole_field.m.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "dipole/io/field_evaluator.hpp"
#include "dipole/io/field_request.hpp"
#include "dipole/io/point_line.hpp"
#include "dipole_mex.hpp"

namespace {

namespace io = dipole::io;
namespace mx = dipole::mex;

/// Each field of a field_request as dipole_field names it.
constexpr io::named<io::field_request_field> field_argument_names[] = {
    {"'geocentric'", io::field_request_field::frame},
    {"model", io::field_request_field::model},
    {"'max_degree'", io::field_request_field::max_degree},
};

/// The pre-folded epochs of a model's set for each degree, built on first use (250 KB at
/// degree 13) and kept while the MEX file is loaded.
std::shared_ptr<const dipole::igrf_series<double>> series_of_degree(io::model_kind kind,
                                                                    int degree) {
  static std::shared_ptr<const dipole::igrf_series<double>> cache[2][64];
  std::shared_ptr<const dipole::igrf_series<double>>& slot =
      cache[kind == io::model_kind::wmm ? 1 : 0][std::size_t(degree)];
  if (!slot) slot = io::field_evaluator::make_series(degree, io::set_of(kind));
  return slot;
}

/// One of the point arguments: its values and its shape (a scalar applies to every point).
struct point_argument {
  const char* name;
  const double* values = nullptr;
  std::size_t count = 0;
  const mxArray* array = nullptr;

  double at(std::size_t k) const { return values[count == 1 ? 0 : k]; }
};

point_argument point_of(const mxArray* a, const char* name) {
  if (!mx::is_real_double(a))
    mx::fail(mx::bad_argument, std::string(name) + ": must be a real double array");
  return {name, mxGetPr(a), mxGetNumberOfElements(a), a};
}

bool same_shape(const mxArray* a, const mxArray* b) {
  const mwSize n = mxGetNumberOfDimensions(a);
  if (n != mxGetNumberOfDimensions(b)) return false;
  const mwSize* da = mxGetDimensions(a);
  const mwSize* db = mxGetDimensions(b);
  for (mwSize k = 0; k < n; ++k)
    if (da[k] != db[k]) return false;
  return true;
}

/// The decimal years of the times: a decimal year as it is, a datenum (>= 1e5) or a MATLAB
/// datetime through its UTC instant (leap years and leap seconds counted, as dipole-track).
std::vector<double> years_of(const mxArray* time) {
  mxArray* posix = nullptr;
  const bool datetime = mxIsClass(time, "datetime");
  if (datetime) posix = mx::posix_seconds_of_datetime(time, "time");
  const mxArray* a = posix ? posix : time;
  if (!mx::is_real_double(a))
    mx::fail(mx::bad_argument,
             "time: must be a real double array (decimal years, or datenums) or a datetime");
  const std::size_t n = mxGetNumberOfElements(a);
  const double* v = mxGetPr(a);
  std::vector<double> years(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!datetime && !(v[k] >= mx::datenum_threshold)) {
      years[k] = v[k];  // a decimal year (a NaN too: refused with the points below)
      continue;
    }
    const std::string where = mx::element_name("time", k);
    const double ns = datetime ? v[k] * 1e9 : double(mx::unix_ns_of_datenum(v[k]));
    if (!(std::abs(ns) < 9e18))
      mx::fail(mx::bad_argument, where + " = " + io::shortest(v[k]) + " is not a time in range");
    years[k] = mx::decimal_year_of(mx::instant_of_unix(std::llround(ns), where), where);
  }
  if (posix) mxDestroyArray(posix);
  return years;
}

void field(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 5)
    mx::fail(mx::bad_argument,
             "dipole_field: " + std::to_string(nrhs) +
                 " arguments; allowed: dipole_field(model, time, lat_deg, lon_deg, alt_km) and "
                 "the options 'geocentric', 'max_degree', N");
  if (nlhs != 0 && nlhs != 1 && nlhs != 3)
    mx::fail(mx::bad_argument, "dipole_field: " + std::to_string(nlhs) +
                                   " outputs; allowed: B (N x 3) or [B_north, B_east, B_down]");
  io::field_request r;
  r.model = mx::word_of(io::model_kind_names, prhs[0], "model");
  bool geocentric = false;  // geodetic unless 'geocentric' is given
  for (int k = 5; k < nrhs; ++k) {
    const std::string option = mx::text_of(prhs[k], "option " + std::to_string(k + 1));
    if (option == "geocentric" || option == "geodetic") {
      geocentric = option == "geocentric";
    } else if (option == "max_degree" && k + 1 < nrhs) {
      r.max_degree = int(mx::integer_of(prhs[++k], "'max_degree'", INT32_MIN, INT32_MAX));
    } else {
      mx::fail(mx::bad_argument, "option " + std::to_string(k + 1) + ": '" + io::printable(option) +
                                     "' is not an option; allowed: 'geocentric', 'geodetic', "
                                     "'max_degree', N");
    }
  }
  r.frame = geocentric ? dipole::ned_kind::geocentric : dipole::ned_kind::geodetic;
  mx::check(r.validate(), field_argument_names, io::field_request_field_names);

  const char* second_name = geocentric ? "radius_km" : "alt_km";
  const std::vector<double> years = years_of(prhs[1]);
  point_argument args[4] = {{"time", years.data(), years.size(), prhs[1]},
                            point_of(prhs[2], "lat_deg"),
                            point_of(prhs[3], "lon_deg"),
                            point_of(prhs[4], second_name)};
  // The shape of the points: that of the non-scalar arguments, which must agree.
  const mxArray* shape = nullptr;
  std::size_t rows = 1;
  for (const point_argument& a : args) {
    if (a.count == 1) continue;
    if (shape && !same_shape(shape, a.array))
      mx::fail(mx::bad_argument, "time, lat_deg, lon_deg, " + std::string(second_name) +
                                     ": shapes differ (" + a.name +
                                     "); allowed: arrays of one shape, or scalars");
    if (!shape) shape = a.array, rows = a.count;
  }
  if (!shape) shape = args[2].array;
  // dipole-field's columns: year, the radius or height, the colatitude, the longitude.
  std::vector<double> columns[4];
  for (std::vector<double>& c : columns) c.resize(rows);
  io::point_field_spec specs[4];
  io::point_field_specs(!geocentric, specs, io::set_of(r.model));
  const double lat_lo = 90.0 - specs[2].hi, lat_hi = 90.0 - specs[2].lo;
  for (std::size_t k = 0; k < rows; ++k) {
    const double year = args[0].at(k), lat = args[1].at(k), lon = args[2].at(k),
                 second = args[3].at(k);
    auto refuse = [&](const point_argument& a, double v, double lo, double hi) {
      mx::fail(mx::bad_argument, mx::element_name(a.name, a.count == 1 ? 0 : k) + " = " +
                                     io::shortest(v) +
                                     (a.name == args[0].name ? " (decimal year)" : "") +
                                     " is out of range; allowed: [" + io::shortest(lo) + ", " +
                                     io::shortest(hi) + "]");
    };
    if (!(year >= specs[0].lo && year <= specs[0].hi))
      refuse(args[0], year, specs[0].lo, specs[0].hi);
    if (!(lat >= lat_lo && lat <= lat_hi)) refuse(args[1], lat, lat_lo, lat_hi);
    if (!(lon >= specs[3].lo && lon <= specs[3].hi)) refuse(args[2], lon, specs[3].lo, specs[3].hi);
    if (!(second >= specs[1].lo && second <= specs[1].hi))
      refuse(args[3], second, specs[1].lo, specs[1].hi);
    columns[0][k] = year, columns[1][k] = second;
    columns[2][k] = 90.0 - lat, columns[3][k] = lon;
  }
  io::field_evaluator eval(
      r.model,
      io::uses_series(r.model) ? series_of_degree(r.model, io::field_max_degree(r)) : nullptr,
      !geocentric);
  std::size_t late = 0;  // points after the model's warning year, where dipole-field warns
  for (std::size_t k = 0; k < rows; ++k) {
    if (!eval.accepts(columns[0][k]))  // the range check above makes this a guard
      mx::fail(mx::out_of_model, mx::element_name("time", k) + ": decimal year " +
                                     io::shortest(columns[0][k]) + ": the model refuses it");
    if (columns[0][k] > io::set_of(r.model).warn_after_year) ++late;
  }
  std::vector<double> B(3 * rows);
  eval.field_NED_years(rows, columns[0].data(), columns[1].data(), columns[2].data(),
                       columns[3].data(), B.data());
  if (late)
    mexWarnMsgIdAndTxt("dipole:extrapolated",
                       "%zu point(s) after %s: the secular variation is extrapolated", late,
                       io::shortest(io::set_of(r.model).warn_after_year).c_str());
  if (nlhs == 3) {  // three arrays of the points' shape
    for (int c = 0; c < 3; ++c) {
      mxArray* out = mxCreateNumericArray(mxGetNumberOfDimensions(shape), mxGetDimensions(shape),
                                          mxDOUBLE_CLASS, mxREAL);
      double* o = mxGetPr(out);
      for (std::size_t k = 0; k < rows; ++k) o[k] = B[3 * k + std::size_t(c)];
      plhs[c] = out;
    }
    return;
  }
  mxArray* out = mxCreateDoubleMatrix(mwSize(rows), 3, mxREAL);  // N x 3, points in column order
  double* o = mxGetPr(out);
  for (std::size_t k = 0; k < rows; ++k)
    for (std::size_t c = 0; c < 3; ++c) o[c * rows + k] = B[3 * k + c];
  plhs[0] = out;
}

}  // namespace

void mexFunction(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  mx::run_gateway([&] { field(nlhs, plhs, nrhs, prhs); });
}
