// dipole_orbit_field(t, opts): dipole-csv's rows for MATLAB and Octave. The options struct's
// fields are dipole-csv's flags (--r0-km -> opts.r0_km) in the flags' units; they fill the
// typed request (dipole/io/csv_request.hpp) with the command line's conversions, its own
// validate() checks them, and each refusal names the field (opts.r0_km). The rows are the
// app's per-row code (dipole/orbit_rows.hpp): the same doubles as dipole-csv's output.
// Help: dipole_orbit_field.m.
#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>

#include "dipole/io/csv_request.hpp"
#include "dipole/io/field_rows.hpp"
#include "dipole/orbit_rows.hpp"
#include "dipole_mex.hpp"

namespace {

namespace io = dipole::io;
namespace mx = dipole::mex;

/// Each field of a csv_request as opts names it.
constexpr io::named<io::csv_field> csv_option_names[] = {
    {"opts.n", io::csv_field::n},
    {"opts.inclination_deg", io::csv_field::inclination},
    {"opts.r0_km", io::csv_field::radius},
    {"opts.altitude_km", io::csv_field::altitude},
    {"opts.tilt_deg", io::csv_field::tilt},
    {"opts.moment", io::csv_field::moment},
    {"opts.mu", io::csv_field::mu},
    {"opts.earth_rate", io::csv_field::earth_rate},
    {"opts.raan_deg", io::csv_field::raan},
    {"opts.arg_lat_deg", io::csv_field::arg_lat},
    {"opts.gmst_deg", io::csv_field::gmst},
    {"opts.pole_lon_deg", io::csv_field::pole_lon},
    {"opts.frame", io::csv_field::frame},
    {"opts.rate", io::csv_field::rate},
    {"opts.model", io::csv_field::model},
    {"opts.epoch", io::csv_field::epoch},
    {"opts.max_degree", io::csv_field::max_degree},
    {"opts.dt", io::csv_field::dt},
    {"opts.samples", io::csv_field::samples},
    {"opts.t0", io::csv_field::t0},
};

constexpr const char* known_options =
    "n, inclination_deg, r0_km, altitude_km, tilt_deg, moment, mu, earth_rate, raan_deg, "
    "arg_lat_deg, gmst_deg, pole_lon_deg, frame, rate, model, epoch, max_degree, dt, samples, t0";

/// opts -> the request, in its units (the command line's conversions). `grid` is set when
/// opts gives dt, samples or t0.
io::csv_request request_of(const mxArray* opts, bool& grid) {
  io::csv_request r;
  grid = false;
  mx::for_each_option(opts, "opts", known_options, [&](const std::string& f, const mxArray* v) {
    const std::string name = "opts." + f;
    auto real = [&] { return mx::scalar_of(v, name); };
    if (f == "n") {
      r.n = mx::integer_of(v, name, INT32_MIN, INT32_MAX);
    } else if (f == "inclination_deg") {
      r.inclination_rad = io::rad_of_deg(real());
    } else if (f == "r0_km") {
      r.radius_m = io::m_of_km(real());
    } else if (f == "altitude_km") {
      r.altitude_m = io::m_of_km(real());
    } else if (f == "tilt_deg") {
      r.tilt_rad = io::rad_of_deg(real());
    } else if (f == "moment") {
      r.moment_Wbm = real();
    } else if (f == "mu") {
      r.mu_m3_s2 = real();
    } else if (f == "earth_rate") {
      r.earth_rate_rad_s = real();
    } else if (f == "raan_deg") {
      r.raan_rad = io::rad_of_deg(real());
    } else if (f == "arg_lat_deg") {
      r.arg_lat_rad = io::rad_of_deg(real());
    } else if (f == "gmst_deg") {
      r.gmst_rad = io::rad_of_deg(real());
    } else if (f == "pole_lon_deg") {
      r.pole_lon_rad = io::rad_of_deg(real());
    } else if (f == "frame") {
      r.frame = mx::word_of(io::output_frame_names, v, name);
    } else if (f == "rate") {
      r.rate = mx::flag_of(v, name);
    } else if (f == "model") {
      r.model = mx::word_of(io::model_kind_names, v, name);
    } else if (f == "epoch") {
      r.epoch_year = real();
    } else if (f == "max_degree") {
      r.max_degree = int(mx::integer_of(v, name, INT32_MIN, INT32_MAX));
    } else if (f == "dt") {
      r.dt_s = real(), grid = true;
    } else if (f == "samples") {
      r.samples = mx::integer_of(v, name, INT64_MIN / 2, INT64_MAX / 2), grid = true;
    } else if (f == "t0") {
      r.t0_s = real(), grid = true;
    } else {
      return false;
    }
    return true;
  });
  return r;
}

/// A rows x 3 double matrix.
mxArray* columns3(std::size_t rows) { return mxCreateDoubleMatrix(mwSize(rows), 3, mxREAL); }

void orbit_field(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 1 || nrhs > 2)
    mx::fail(mx::bad_argument,
             "dipole_orbit_field: 1 or 2 arguments (t, opts); allowed: dipole_orbit_field(t), "
             "dipole_orbit_field(t, opts), dipole_orbit_field([], opts)");
  bool grid = false;
  io::csv_request r = request_of(nrhs > 1 ? prhs[1] : nullptr, grid);
  mx::check(r.validate(), csv_option_names, io::csv_field_names);
  if (nlhs > 3 || (nlhs == 3 && !r.rate))
    mx::fail(mx::bad_argument, "dipole_orbit_field: " + std::to_string(nlhs) +
                                   " outputs; allowed: [H, H0] or, with opts.rate, [H, H0, dH_dt]");
  const mxArray* t = prhs[0];
  if (!mx::is_real_double(t)) mx::fail(mx::bad_argument, "t: must be a real double array");
  // [] (0 x 0) asks for the grid; any other empty t is no time.
  const bool given_times = !(mxGetNumberOfDimensions(t) == 2 && mxGetM(t) == 0 && mxGetN(t) == 0);
  if (given_times && grid)
    mx::fail(mx::bad_argument,
             "t and opts.dt, opts.samples, opts.t0 both give the times; allowed: t, or [] and the "
             "grid t0 + k dt, k = 0 .. samples - 1");
  // The times: t's (any shape, read in column order), or the request's grid, as dipole-csv.
  const std::size_t rows = given_times ? mxGetNumberOfElements(t) : std::size_t(r.samples);
  const double* times = given_times ? mxGetPr(t) : nullptr;
  if (given_times)
    for (std::size_t k = 0; k < rows; ++k)
      if (!(std::abs(times[k]) <= io::max_abs_time_s))
        mx::fail(mx::bad_argument, mx::element_name("t", k) + " = " + io::shortest(times[k]) +
                                       " s is out of range; allowed: |t| <= " +
                                       io::shortest(io::max_abs_time_s) + " s");

  const dipole::orbit_params<double> p = io::orbit_params_of(r);
  const bool use_igrf = r.model != io::model_kind::dipole;
  auto igrf = std::make_unique<dipole::igrf_derivative_model<double>>();
  if (use_igrf) {
    const dipole::igrf_status st = igrf->rebuild(io::csv_epoch(r), io::csv_max_degree(r),
                                                 io::csv_model_set(r), {false, r.rate});
    if (!st.ok()) mx::fail(mx::bad_argument, std::string("opts.epoch: ") + to_string(st.problem));
  }
  const dipole::dipole_rows dipole_rows(p, r.frame, r.rate);
  const dipole::igrf_rows igrf_rows(p, *igrf, r.frame, r.rate);
  mxArray* H = columns3(rows);
  mxArray* H0 = nlhs > 1 ? columns3(rows) : nullptr;
  mxArray* dH = r.rate && nlhs > 2 ? columns3(rows) : nullptr;
  double* h = mxGetPr(H);
  double* h0 = H0 ? mxGetPr(H0) : nullptr;
  double* dh = dH ? mxGetPr(dH) : nullptr;
  constexpr std::size_t block = dipole::igrf_rows::max_block;
  constexpr std::size_t stride = 10;  // t, H, H0, dH/dt
  double values[block * stride];
  double t_block[block];
  for (std::size_t k0 = 0; k0 < rows; k0 += block) {
    const std::size_t n = std::min(block, rows - k0);
    for (std::size_t j = 0; j < n; ++j)  // dipole-csv's t0 + k dt (run_rows)
      t_block[j] = given_times ? times[k0 + j] : r.t0_s + double(std::int64_t(k0 + j)) * r.dt_s;
    if (use_igrf) {
      igrf_rows.fill_block(t_block, n, values, stride);
    } else {
      for (std::size_t j = 0; j < n; ++j) dipole_rows.fill(t_block[j], values + j * stride);
    }
    for (std::size_t j = 0; j < n; ++j) {  // column-major N x 3
      const double* row = values + j * stride;
      for (std::size_t c = 0; c < 3; ++c) {
        h[c * rows + k0 + j] = row[1 + c];
        if (h0) h0[c * rows + k0 + j] = row[4 + c];
        if (dh) dh[c * rows + k0 + j] = row[7 + c];
      }
    }
  }
  plhs[0] = H;
  if (H0) plhs[1] = H0;
  if (dH) plhs[2] = dH;
}

}  // namespace

void mexFunction(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  mx::run_gateway([&] { orbit_field(nlhs, plhs, nrhs, prhs); });
}
