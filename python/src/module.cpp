// dipole._core: the C++ library for Python. Thin: each function fills the typed request of the
// app it mirrors from its arguments (dipole/io/csv_request.hpp, field_request.hpp,
// track_request.hpp; no command line: no number goes to text and back), validates it with the
// request's own validate(), words every refusal with the Python argument's name (a table
// field -> argument), then runs the apps' per-row code with the GIL released. The public, numpy-facing API is python/dipole/__init__.py.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "dipole/gp_elements.hpp"
#include "dipole/instant.hpp"
#include "dipole/io/csv_request.hpp"
#include "dipole/io/ephemeris_file.hpp"
#include "dipole/io/field_evaluator.hpp"
#include "dipole/io/field_request.hpp"
#include "dipole/io/field_rows.hpp"
#include "dipole/io/gp_reader.hpp"
#include "dipole/io/point_line.hpp"
#include "dipole/io/track_cli.hpp"
#include "dipole/io/track_request.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/time.hpp"
#include "dipole/tle.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_models.hpp"
#include "dipole/version.hpp"

namespace nb = nanobind;

namespace {

using input_vector = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using input_times = nb::ndarray<const std::int64_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using output_matrix = nb::ndarray<nb::numpy, double, nb::ndim<2>>;
using input_states = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;

/// A rows x cols float64 numpy array that owns `data`.
output_matrix to_numpy(std::unique_ptr<double[]> data, std::size_t rows, std::size_t cols) {
  double* raw = data.release();
  nb::capsule owner(raw, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  return output_matrix(raw, {rows, cols}, owner);
}

[[noreturn]] void value_error(const std::string& message) {
  throw nb::value_error(message.c_str());
}

/// A refused request, worded with the Python arguments' names (`names`: field -> argument).
/// (A field that is no argument keeps the request's member name.)
template <class Field, std::size_t N, std::size_t M>
void check(const dipole::io::request_error<Field>& e, const dipole::io::named<Field> (&names)[N],
           const dipole::io::named<Field> (&members)[M]) {
  if (!e.ok()) value_error(dipole::io::message(e, names, members));
}

/// The value a word of `table` names, or the refusal naming `argument`, as the flags word it.
template <class E, std::size_t N>
E word_of(const dipole::io::named<E> (&table)[N], const std::string& word, const char* argument) {
  if (const std::optional<E> v = dipole::io::value_named(table, word)) return *v;
  std::string allowed;
  for (const auto& n : table) allowed += (allowed.empty() ? " " : ", ") + std::string(n.name);
  value_error(std::string(argument) + ": '" + dipole::io::printable(word) +
              "' is not a known choice; allowed: one of" + allowed);
}

/// An argument in the edge's unit (degrees, km), in the request's.
std::optional<double> in_si(const std::optional<double>& v, double (*to_si)(double)) {
  return v ? std::optional<double>(to_si(*v)) : std::nullopt;
}

/// A max_degree argument (a Python int) as the request's int: a value beyond int is refused as
/// out of `range`, as the range's own message words it.
std::optional<int> degree_of(const std::optional<std::int64_t>& v,
                             const dipole::io::integer_range& range) {
  if (!v) return std::nullopt;
  if (*v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max())
    value_error("max_degree: '" + std::to_string(*v) +
                "' is out of range; allowed: " + range.text());
  return int(*v);
}

/// Each field of a track_request as track() names it.
constexpr dipole::io::named<dipole::io::track_field> track_argument_names[] = {
    {"frame_in", dipole::io::track_field::ephemeris_frame},
    {"model", dipole::io::track_field::model},
    {"max_degree", dipole::io::track_field::max_degree},
    {"frame", dipole::io::track_field::frame},
    {"rate", dipole::io::track_field::rate},
    {"dut1_s", dipole::io::track_field::dut1},
    {"xp_arcsec", dipole::io::track_field::xp},
    {"yp_arcsec", dipole::io::track_field::yp},
};

/// Each field of a csv_request as orbit_field() names it: its argument, else the member.
constexpr dipole::io::named<dipole::io::csv_field> csv_argument_names[] = {
    {"n", dipole::io::csv_field::n},
    {"inclination_deg", dipole::io::csv_field::inclination},
    {"r0_km", dipole::io::csv_field::radius},
    {"altitude_km", dipole::io::csv_field::altitude},
    {"tilt_deg", dipole::io::csv_field::tilt},
    {"moment", dipole::io::csv_field::moment},
    {"mu", dipole::io::csv_field::mu},
    {"earth_rate", dipole::io::csv_field::earth_rate},
    {"raan_deg", dipole::io::csv_field::raan},
    {"arg_lat_deg", dipole::io::csv_field::arg_lat},
    {"gmst_deg", dipole::io::csv_field::gmst},
    {"pole_lon_deg", dipole::io::csv_field::pole_lon},
    {"frame", dipole::io::csv_field::frame},
    {"rate", dipole::io::csv_field::rate},
    {"epoch", dipole::io::csv_field::epoch},
};

// ---- orbit_field: dipole-csv's rows ---------------------------------------------------------

nb::object orbit_field(const input_vector& t, std::int64_t n, std::optional<double> inclination_deg,
                       std::optional<double> r0_km, std::optional<double> altitude_km,
                       std::optional<double> tilt_deg, std::optional<double> moment,
                       std::optional<double> mu, std::optional<double> earth_rate, double raan_deg,
                       double arg_lat_deg, double gmst_deg, double pole_lon_deg,
                       const std::string& frame, bool rate) {
  namespace io = dipole::io;
  // The request and the model built from it are kept from the last call with the same
  // arguments: one thread's loop over single points repeats the same call.
  const auto key =
      std::make_tuple(n, inclination_deg, r0_km, altitude_km, tilt_deg, moment, mu, earth_rate,
                      raan_deg, arg_lat_deg, gmst_deg, pole_lon_deg, frame, rate);
  struct checked_csv {
    std::decay_t<decltype(key)> args;
    io::csv_request request;
    dipole::orbit_params<double> p;
  };
  thread_local std::optional<checked_csv> last;
  if (!last || last->args != key) {
    // Arguments -> the request, in its units (the command line's conversions), validated.
    io::csv_request r;
    r.n = n;
    r.inclination_rad = in_si(inclination_deg, io::rad_of_deg);
    r.radius_m = in_si(r0_km, io::m_of_km);
    r.altitude_m = in_si(altitude_km, io::m_of_km);
    r.tilt_rad = in_si(tilt_deg, io::rad_of_deg);
    r.moment_Wbm = moment, r.mu_m3_s2 = mu, r.earth_rate_rad_s = earth_rate;
    r.raan_rad = io::rad_of_deg(raan_deg), r.arg_lat_rad = io::rad_of_deg(arg_lat_deg);
    r.gmst_rad = io::rad_of_deg(gmst_deg), r.pole_lon_rad = io::rad_of_deg(pole_lon_deg);
    r.frame = word_of(io::output_frame_names, frame, "frame");
    r.rate = rate;
    check(r.validate(), csv_argument_names, io::csv_field_names);
    last = checked_csv{key, r, io::orbit_params_of(r)};
  }
  const dipole::orbit_params<double> p = last->p;

  const std::size_t rows = t.shape(0);
  const double* times = t.data();
  for (std::size_t k = 0; k < rows; ++k)
    if (!(std::abs(times[k]) <= io::max_abs_time_s))
      value_error("t_s[" + std::to_string(k) + "] = " + io::shortest(times[k]) +
                  " s is out of range; allowed: |t| <= " + io::shortest(io::max_abs_time_s) + " s");
  auto field_T = std::make_unique<double[]>(rows * 3);
  auto rate_T_s = std::make_unique<double[]>(rate ? rows * 3 : 0);
  {
    nb::gil_scoped_release release;
    const dipole::dipole_rows model(p, last->request.frame, rate);
    double row[10];
    for (std::size_t k = 0; k < rows; ++k) {
      model.fill(times[k], row);
      double* f = field_T.get() + k * 3;
      f[0] = row[1], f[1] = row[2], f[2] = row[3];  // H; row[4..6] is its unit vector
      if (rate) {
        double* r = rate_T_s.get() + k * 3;
        r[0] = row[7], r[1] = row[8], r[2] = row[9];
      }
    }
  }
  if (!rate) return nb::cast(to_numpy(std::move(field_T), rows, 3));
  return nb::make_tuple(to_numpy(std::move(field_T), rows, 3),
                        to_numpy(std::move(rate_T_s), rows, 3));
}

// ---- field: dipole-field's rows -------------------------------------------------------------

/// The pre-folded epochs of a model's set (IGRF-14 or WMM2025) for each degree, built on first
/// use and shared by every call and thread (read-only once built).
std::shared_ptr<const dipole::igrf_series<double>> series_of_degree(dipole::io::model_kind kind,
                                                                    int degree) {
  static std::mutex mutex;
  static std::array<std::shared_ptr<const dipole::igrf_series<double>>, 64> cache[2];
  const std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<const dipole::igrf_series<double>>& slot =
      cache[kind == dipole::io::model_kind::wmm ? 1 : 0][std::size_t(degree)];
  if (!slot) slot = dipole::io::field_evaluator::make_series(degree, dipole::io::set_of(kind));
  return slot;
}

/// Each point checked as dipole-field checks an input line; a bad one is re-parsed as the line
/// it would be (each value in shortest round-trip text) for the app's own message.
void check_points(const double* const (&columns)[4], std::size_t rows, bool geodetic,
                  dipole::io::model_kind kind) {
  namespace io = dipole::io;
  io::point_field_spec specs[4];
  io::point_field_specs(geodetic, specs, io::set_of(kind));
  for (std::size_t k = 0; k < rows; ++k)
    for (int j = 0; j < 4; ++j) {
      const double v = columns[j][k];
      if (v >= specs[j].lo && v <= specs[j].hi) continue;
      std::string line;
      for (int i = 0; i < 4; ++i) line += (i ? "," : "") + io::shortest(columns[i][k]);
      double parsed_values[4];
      std::string why;
      io::parse_point_line(line, specs, parsed_values, why);
      value_error("point " + std::to_string(k) + ": " + why);
    }
}

/// Each field of a field_request as field() and gradient() name it.
constexpr dipole::io::named<dipole::io::field_request_field> field_argument_names[] = {
    {"geodetic", dipole::io::field_request_field::frame},
    {"model", dipole::io::field_request_field::model},
    {"max_degree", dipole::io::field_request_field::max_degree},
};

/// The checked arguments of a dipole-field call (field, gradient): the request filled from
/// them (with the gradient if asked) and validated, and the points, checked as the app checks
/// its input lines.
struct field_call {
  dipole::io::field_request request;
  std::size_t rows;
  const double* columns[4];

  field_call(const std::string& model, const input_vector& year, const input_vector& second_km,
             const input_vector& colat_deg, const input_vector& elon_deg, bool geodetic,
             std::optional<std::int64_t> max_degree, bool gradient) {
    namespace io = dipole::io;
    // As orbit_field: the request of the last call with the same arguments is kept.
    const auto key = std::make_tuple(model, geodetic, max_degree, gradient);
    thread_local std::optional<std::pair<std::decay_t<decltype(key)>, io::field_request>> last;
    if (!last || last->first != key) {
      io::field_request r;
      r.model = word_of(io::model_kind_names, model, "model");
      r.frame = geodetic ? dipole::ned_kind::geodetic : dipole::ned_kind::geocentric;
      r.gradient = gradient;
      r.max_degree = degree_of(max_degree, io::field_max_degree_range());
      check(r.validate(), field_argument_names, io::field_request_field_names);
      last.emplace(key, r);
    }
    request = last->second;
    rows = year.shape(0);
    if (second_km.shape(0) != rows || colat_deg.shape(0) != rows || elon_deg.shape(0) != rows)
      value_error("year, radius_km, colat_deg, elon_deg: lengths differ; allowed: equal lengths");
    columns[0] = year.data(), columns[1] = second_km.data();
    columns[2] = colat_deg.data(), columns[3] = elon_deg.data();
    check_points(columns, rows, geodetic, request.model);
  }
  bool geodetic() const noexcept { return request.frame == dipole::ned_kind::geodetic; }
};

nb::tuple field(const std::string& model, const input_vector& year, const input_vector& second_km,
                const input_vector& colat_deg, const input_vector& elon_deg, bool geodetic,
                std::optional<std::int64_t> max_degree) {
  namespace io = dipole::io;
  const field_call call(model, year, second_km, colat_deg, elon_deg, geodetic, max_degree, false);
  const io::field_request& opt = call.request;
  const io::model_kind kind = opt.model;
  const std::size_t rows = call.rows;
  const double* const(&columns)[4] = call.columns;
  auto out = std::make_unique<double[]>(rows * 4);
  std::size_t refused = rows;  // the first point whose year the model refuses
  std::size_t late = 0;        // points after 2030, where dipole-field warns
  {
    nb::gil_scoped_release release;
    io::field_evaluator eval(
        kind, io::uses_series(kind) ? series_of_degree(kind, io::field_max_degree(opt)) : nullptr,
        call.geodetic());
    const double nT_per_T = static_cast<double>(dipole::constants::nanotesla_per_tesla);
    for (std::size_t k = 0; k < rows && refused == rows; ++k) {
      if (!eval.accepts(columns[0][k])) refused = k;  // cannot happen after the range check
      if (columns[0][k] > io::set_of(kind).warn_after_year) ++late;
    }
    if (refused == rows) {
      // dipole-field's own call: each point at its own year, the same doubles.
      double* dst = out.get();
      eval.field_NED_years(rows, columns[0], columns[1], columns[2], columns[3], dst);
      // The batch wrote 3 values per point from dst: spread them to 4 from the back.
      for (std::size_t j = rows; j-- > 0;) {
        const dipole::Vector3<double> B_nT =
            dipole::Vector3<double>(dst[3 * j], dst[3 * j + 1], dst[3 * j + 2]) * nT_per_T;
        double* row = dst + 4 * j;
        row[0] = B_nT[0], row[1] = B_nT[1], row[2] = B_nT[2], row[3] = B_nT.norm();
      }
    }
  }
  if (refused < rows)
    value_error("point " + std::to_string(refused) + ": decimal_year " +
                io::shortest(columns[0][refused]) + ": the model refuses it");
  return nb::make_tuple(to_numpy(std::move(out), rows, 4), late);
}

// ---- gradient: dipole-field --gradient's columns ------------------------------------------

using output_tensor = nb::ndarray<nb::numpy, double, nb::ndim<3>>;

/// The gradient tensor [nT/km] in the NED basis of each point, (N, 3, 3), as dipole-field
/// --gradient writes its nine columns (row-major dB_i/ds_k), and the number of points after the
/// model's warning year.
nb::tuple gradient(const std::string& model, const input_vector& year,
                   const input_vector& second_km, const input_vector& colat_deg,
                   const input_vector& elon_deg, bool geodetic,
                   std::optional<std::int64_t> max_degree) {
  namespace io = dipole::io;
  const field_call call(model, year, second_km, colat_deg, elon_deg, geodetic, max_degree, true);
  const io::field_request& opt = call.request;
  const io::model_kind kind = opt.model;
  const std::size_t rows = call.rows;
  const double* const(&columns)[4] = call.columns;
  auto out = std::make_unique<double[]>(rows * 9);
  std::size_t late = 0;
  {
    nb::gil_scoped_release release;
    io::field_evaluator eval(
        kind, io::uses_series(kind) ? series_of_degree(kind, io::field_max_degree(opt)) : nullptr,
        call.geodetic());
    eval.want_derivatives(false, true);
    // T/m -> nT/km, as dipole-field: 1e9 nT/T x 1e3 m/km.
    const double nT_km_per_T_m =
        static_cast<double>(dipole::constants::nanotesla_per_tesla) * 1000.0;
    for (std::size_t k = 0; k < rows; ++k) {
      if (!eval.prepare(columns[0][k])) {  // cannot happen after the range check; a guard
        for (std::size_t j = 0; j < 9; ++j) out[k * 9 + j] = std::nan("");
        continue;
      }
      if (columns[0][k] > io::set_of(kind).warn_after_year) ++late;
      const io::ned_derivatives d = eval.derivatives(columns[1][k], columns[2][k], columns[3][k]);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          out[k * 9 + std::size_t(3 * i + j)] = d.G_T_m(i, j) * nT_km_per_T_m;
    }
  }
  double* raw = out.release();
  nb::capsule owner(raw, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  return nb::make_tuple(output_tensor(raw, {rows, 3, 3}, owner), late);
}

// ---- tle_states: SGP4 ----------------------------------------------------------------------

/// The one place that calls the propagator: minutes since the epoch, as the TLE's theory counts.
dipole::sgp4_result propagate_minutes(const dipole::sgp4& s, double minutes) noexcept {
  return s.propagate_minutes(minutes);
}

/// SGP4's TEME states of `elements` at the Unix times `unix_ns` [km, km/s], or ValueError naming
/// the bad time; `refused` prefixes a refusal of the elements themselves.
nb::tuple gp_states_at(const dipole::gp_elements& elements, const input_times& unix_ns,
                       const std::string& refused) {
  // SGP4-XP sets (ephemeris type 4) are refused by name.
  const auto start = dipole::sgp4_elements_of(elements);
  if (!start.ok()) value_error(refused + dipole::message(start.error).text);
  const std::size_t rows = unix_ns.shape(0);
  const std::int64_t* ns = unix_ns.data();
  constexpr std::int64_t nat = INT64_MIN;  // numpy's NaT
  for (std::size_t k = 0; k < rows; ++k)
    if (ns[k] == nat) value_error("utc[" + std::to_string(k) + "] is NaT; allowed: a time");
  auto position_km = std::make_unique<double[]>(rows * 3);
  auto velocity_km_s = std::make_unique<double[]>(rows * 3);
  std::size_t bad = rows;
  dipole::time_error time_fail;
  dipole::sgp4_error sgp4_problem;
  {
    nb::gil_scoped_release release;
    const dipole::sgp4 propagator(start.value);
    for (std::size_t k = 0; k < rows && bad == rows; ++k) {
      // The civil time's checks (UTC from 1972 on); the time since epoch is counted below.
      const auto jd = dipole::utc_julian_date_of_unix_ns(ns[k]);
      if (!jd.ok()) {
        time_fail = jd.error, bad = k;
        break;
      }
      // UTC days of 86400 s from the epoch, as SGP4 counts (Unix time counts them so too).
      const double minutes = dipole::seconds_since_epoch_of_unix_ns(elements, ns[k]) / 60.0;
      const dipole::sgp4_result r = propagate_minutes(propagator, minutes);
      if (!r.ok()) {
        sgp4_problem = r.error, bad = k;
        break;
      }
      for (int i = 0; i < 3; ++i) {
        position_km[k * 3 + std::size_t(i)] = r.value.position_m[i] / 1000.0;
        velocity_km_s[k * 3 + std::size_t(i)] = r.value.velocity_m_s[i] / 1000.0;
      }
    }
  }
  if (bad < rows) {
    const std::string where = "utc[" + std::to_string(bad) + "]: ";
    if (!time_fail.ok())
      value_error(where + dipole::to_string(time_fail.field) + " " +
                  dipole::to_string(time_fail.problem));
    value_error(where + "SGP4 error " + std::to_string(int(sgp4_problem.problem)) + ": " +
                dipole::to_string(sgp4_problem.problem) + " (value " +
                dipole::io::shortest(sgp4_problem.value) + ")");
  }
  return nb::make_tuple(to_numpy(std::move(position_km), rows, 3),
                        to_numpy(std::move(velocity_km_s), rows, 3));
}

nb::tuple tle_states(const std::string& line1, const std::string& line2,
                     const input_times& unix_ns) {
  dipole::gp_elements elements;
  const dipole::tle_error te = dipole::parse_tle(line1, line2, elements);
  if (!te.ok())
    value_error("TLE line " + std::to_string(te.line) + ", column " + std::to_string(te.column) +
                ": " + dipole::to_string(te.problem));
  return gp_states_at(elements, unix_ns, "TLE line 1, column 63: ");
}

nb::tuple gp_states(const dipole::gp_elements& elements, const input_times& unix_ns) {
  return gp_states_at(elements, unix_ns,
                      "elements (object " + std::to_string(elements.catalog_number) + "): ");
}

// ---- read_gp: GP element sets ---------------------------------------------------------------

/// The element sets of a file (`is_path`) or of a text, in their order: dipole-track --gp's
/// reader (dipole/io/gp_reader.hpp), its refusals prefixed with the argument's name.
std::vector<dipole::gp_elements> read_gp(const std::string& path_or_text, bool is_path) {
  std::vector<dipole::io::gp_record> sets;
  std::string why;
  bool ok;
  {
    nb::gil_scoped_release release;
    ok = is_path ? dipole::io::read_gp_file(path_or_text, sets, why)
                 : dipole::io::read_gp_text(path_or_text, "path_or_text", sets, why);
  }
  if (!ok) value_error(is_path ? "path_or_text: " + why : why);
  std::vector<dipole::gp_elements> out;
  out.reserve(sets.size());
  for (const dipole::io::gp_record& r : sets) out.push_back(r.elements);
  return out;
}

/// The epoch as Unix ns (numpy's datetime64[ns]: UTC days of 86400 s, so 23:59:60 reads as the
/// next day's first second); exact for the epochs the formats write (OMM's microseconds, a
/// TLE's 1e-8 day = 864 us).
std::int64_t epoch_unix_ns(const dipole::gp_elements& g) noexcept {
  constexpr std::int64_t ns_per_day = 86'400'000'000'000;
  return std::int64_t(g.epoch.mjd - dipole::unix_origin_mjd) * ns_per_day +
         g.epoch.ps_of_day / 1000;
}

// ---- track: dipole-track's rows ------------------------------------------------------------

/// The same samples as dipole-track would give for an ephemeris of these states at these
/// times, read at its own epochs: (the column names after utc, the (N, columns) values).
nb::tuple track(const input_times& unix_ns, const input_states& r_km, const input_states& v_km_s,
                const std::string& frame_in, const std::string& model, const std::string& frame,
                bool rate, std::optional<std::int64_t> max_degree, double dut1_s, double xp_arcsec,
                double yp_arcsec) {
  namespace io = dipole::io;
  // Arguments -> the request, in its units (the command line's conversions), validated.
  io::track_request opt;
  opt.ephemeris_frame = word_of(io::state_frame_names, frame_in, "frame_in");
  opt.model = word_of(io::track_model_names, model, "model");
  opt.max_degree = degree_of(max_degree, io::track_ranges::max_degree());
  opt.frame = word_of(io::track_frame_names, frame, "frame");
  opt.rate = rate;
  opt.dut1_s = dut1_s;
  opt.xp_rad = io::rad_of_arcsec(xp_arcsec), opt.yp_rad = io::rad_of_arcsec(yp_arcsec);
  check(opt.validate(), track_argument_names, io::track_field_names);
  if (opt.frame == io::track_frame::body)  // dipole-track's body frame needs an attitude
    value_error(
        "frame 'body' needs an attitude, which track() does not take; allowed here: gcrf, "
        "teme, itrf, ned, orbit");
  const std::size_t rows = unix_ns.shape(0);
  if (r_km.shape(0) != rows || v_km_s.shape(0) != rows)
    value_error("utc, r_km, v_km_s: " + std::to_string(rows) + ", " +
                std::to_string(r_km.shape(0)) + " and " + std::to_string(v_km_s.shape(0)) +
                " samples; allowed: one state per time");
  std::vector<dipole::tai_instant> instants(rows);
  constexpr std::int64_t nat = INT64_MIN;  // numpy's NaT
  for (std::size_t k = 0; k < rows; ++k) {
    const std::int64_t ns = unix_ns.data()[k];
    if (ns == nat) value_error("utc[" + std::to_string(k) + "] is NaT; allowed: a time");
    if (!dipole::instant_of_unix_ns(ns, instants[k]))
      value_error("utc[" + std::to_string(k) + "] is before 1972-01-01; allowed: UTC times " +
                  "from 1972 (the leap-second table's start)");
    for (int i = 0; i < 3; ++i) {
      const double r = r_km.data()[k * 3 + std::size_t(i)],
                   v = v_km_s.data()[k * 3 + std::size_t(i)];
      if (!std::isfinite(r) || !std::isfinite(v))
        value_error("sample " + std::to_string(k) + ": the state is not finite (" +
                    io::shortest(r) + ", " + io::shortest(v) + "); allowed: finite numbers");
    }
  }
  const int columns = io::track_row_values(opt.rate);
  auto out = std::make_unique<double[]>(rows * std::size_t(columns));
  std::size_t bad = rows;
  dipole::trajectory_field_sample<double> failed;
  {
    nb::gil_scoped_release release;
    const dipole::earth_orientation_inputs eo = io::earth_orientation_of(opt);
    const dipole::state_frame in = opt.ephemeris_frame;
    const dipole::field_frame out_frame = io::field_frame_of(opt.frame);  // "body" refused above
    auto run = [&](const auto& field_model) {
      for (std::size_t k = 0; k < rows; ++k) {
        const dipole::tai_instant& e = instants[k];
        const dipole::Vector3<double> r(r_km.data()[k * 3] * 1000.0,
                                        r_km.data()[k * 3 + 1] * 1000.0,
                                        r_km.data()[k * 3 + 2] * 1000.0);
        const dipole::Vector3<double> v(v_km_s.data()[k * 3] * 1000.0,
                                        v_km_s.data()[k * 3 + 1] * 1000.0,
                                        v_km_s.data()[k * 3 + 2] * 1000.0);
        const dipole::trajectory_field_sample<double> f = dipole::field_along_trajectory<double>(
            field_model, e, r, v, in, out_frame, opt.rate, eo);  // the exact instant
        if (!f.ok()) {
          bad = k, failed = f;
          return;
        }
        io::fill_track_row(f, dipole::seconds_between(instants[0], e), opt.rate,
                           out.get() + k * std::size_t(columns));
      }
    };
    const int degree = io::track_max_degree(opt);
    if (opt.model == io::model_kind::igrf) {
      run(dipole::trajectory_igrf_model<double>(*series_of_degree(io::model_kind::igrf, degree)));
    } else if (opt.model == io::model_kind::wmm) {
      run(dipole::trajectory_wmm_model<double>(*series_of_degree(io::model_kind::wmm, degree)));
    } else {
      run(dipole::trajectory_dipole_model<double>());
    }
  }
  if (bad < rows) {
    const std::string where = "sample " + std::to_string(bad) + ": ";
    if (failed.error.problem == dipole::trajectory_field_problem::year_not_valid)
      value_error(where + "decimal year " + io::shortest(failed.error.decimal_year) +
                  " is outside the " + std::string(io::name_of(io::track_model_names, opt.model)) +
                  " model's validity, " + io::shortest(failed.error.valid_from_year) + " to " +
                  io::shortest(failed.error.valid_until_year));
    if (failed.error.problem == dipole::trajectory_field_problem::bad_time)
      value_error(where + "the time is refused: " + dipole::to_string(failed.error.time.field) +
                  " " + dipole::to_string(failed.error.time.problem));
    value_error(where + dipole::to_string(failed.error.problem));
  }
  std::vector<std::string> names;
  {
    std::string header = io::track_column_header(opt.frame, opt.rate);
    header.pop_back();  // '\n'
    std::size_t at = 0;
    for (std::size_t comma; (comma = header.find(',', at)) != std::string::npos; at = comma + 1)
      names.push_back(header.substr(at, comma - at));
    names.push_back(header.substr(at));
    names.erase(names.begin());  // utc: the caller's own times
  }
  return nb::make_tuple(names, to_numpy(std::move(out), rows, std::size_t(columns)));
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "The dipole C++ library (include/dipole) for Python; use the dipole package.";
  m.attr("__version__") = dipole::version_string;
  using dipole::gp_elements;
  nb::class_<gp_elements>(
      m, "GPElements",
      "One GP element set, as :func:`read_gp` returns it; read-only attributes, named\n"
      "after the OMM keywords, in SI (the library's units, not OMM's rev/day and degrees):\n"
      "\n"
      "    norad_cat_id (int, 0..999999999), object_name (str, may be empty), object_id (str, the "
      "COSPAR\n"
      "    designator \"YYYY-NNNP\", a TLE's rewritten so), classification_type (str, \"U\", "
      "\"C\", \"S\"),\n"
      "    epoch (numpy.datetime64[ns], UTC; exact for OMM's microseconds and a TLE's 1e-8 day),\n"
      "    epoch_unix_ns (int, the same as ns since 1970-01-01), mean_motion_rad_s (Kozai mean "
      "motion\n"
      "    [rad/s]), eccentricity, inclination_rad, ra_of_asc_node_rad, arg_of_pericenter_rad,\n"
      "    mean_anomaly_rad [rad], bstar_per_earth_radius (B* [1/Earth radius]),\n"
      "    mean_motion_dot_rad_s2 (dn/dt [rad/s^2]: twice OMM's MEAN_MOTION_DOT),\n"
      "    mean_motion_ddot_rad_s3 (d2n/dt2 [rad/s^3]: six times OMM's MEAN_MOTION_DDOT),\n"
      "    element_set_no, rev_at_epoch, ephemeris_type (int).\n"
      "\n"
      "Usable wherever a TLE's two lines are: ``tle_states(elements, utc)``. SGP4 starts from the\n"
      "exact values kept inside (the epoch to the picosecond), not from the attributes.\n"
      "\n")
      .def_prop_ro("norad_cat_id", [](const gp_elements& g) { return g.catalog_number; })
      .def_prop_ro("object_name", [](const gp_elements& g) { return std::string(g.object_name); })
      .def_prop_ro("object_id",
                   [](const gp_elements& g) { return std::string(g.international_designator); })
      .def_prop_ro("classification_type",
                   [](const gp_elements& g) { return std::string(1, g.classification); })
      .def_prop_ro(
          "epoch",
          [](const gp_elements& g) {
            return nb::module_::import_("numpy").attr("datetime64")(epoch_unix_ns(g), "ns");
          },
          nb::for_getter(nb::sig("def epoch(self, /) -> numpy.datetime64")))
      .def_prop_ro("epoch_unix_ns", &epoch_unix_ns)
      .def_prop_ro("mean_motion_rad_s", [](const gp_elements& g) { return g.mean_motion_rad_s; })
      .def_prop_ro("eccentricity", [](const gp_elements& g) { return g.eccentricity; })
      .def_prop_ro("inclination_rad", [](const gp_elements& g) { return g.inclination_rad; })
      .def_prop_ro("ra_of_asc_node_rad", [](const gp_elements& g) { return g.raan_rad; })
      .def_prop_ro("arg_of_pericenter_rad", [](const gp_elements& g) { return g.arg_perigee_rad; })
      .def_prop_ro("mean_anomaly_rad", [](const gp_elements& g) { return g.mean_anomaly_rad; })
      .def_prop_ro("bstar_per_earth_radius",
                   [](const gp_elements& g) { return g.bstar_per_earth_radius; })
      .def_prop_ro("mean_motion_dot_rad_s2",
                   [](const gp_elements& g) { return g.mean_motion_dot_rad_s2; })
      .def_prop_ro("mean_motion_ddot_rad_s3",
                   [](const gp_elements& g) { return g.mean_motion_ddot_rad_s3; })
      .def_prop_ro("element_set_no", [](const gp_elements& g) { return g.element_set_number; })
      .def_prop_ro("rev_at_epoch", [](const gp_elements& g) { return g.revolution_number; })
      .def_prop_ro("ephemeris_type", [](const gp_elements& g) { return g.ephemeris_type; })
      .def("__repr__", [](const gp_elements& g) {
        return "GPElements(norad_cat_id=" + std::to_string(g.catalog_number) + ", object_name='" +
               dipole::io::printable(g.object_name) + "', object_id='" +
               dipole::io::printable(g.international_designator) + "')";
      });
  m.def("orbit_field", &orbit_field, nb::arg("t_s"), nb::arg("n"),
        nb::arg("inclination_deg").none(), nb::arg("r0_km").none(), nb::arg("altitude_km").none(),
        nb::arg("tilt_deg").none(), nb::arg("moment").none(), nb::arg("mu").none(),
        nb::arg("earth_rate").none(), nb::arg("raan_deg"), nb::arg("arg_lat_deg"),
        nb::arg("gmst_deg"), nb::arg("pole_lon_deg"), nb::arg("frame"), nb::arg("rate"),
        "The closed-form field [T], (N, 3), and with rate the tuple (field, rate [T/s]), at "
        "the times t_s [s], as dipole-csv with the same flags. GIL released.");
  m.def("field", &field, nb::arg("model"), nb::arg("year"), nb::arg("radius_km"),
        nb::arg("colat_deg"), nb::arg("elon_deg"), nb::arg("geodetic"),
        nb::arg("max_degree").none(),
        "(X north, Y east, Z down, F [nT] as (N, 4), the number of points after 2030) at "
        "equal-length 1-D float64 inputs, as dipole-field. "
        "GIL released.");
  m.def("gradient", &gradient, nb::arg("model"), nb::arg("year"), nb::arg("radius_km"),
        nb::arg("colat_deg"), nb::arg("elon_deg"), nb::arg("geodetic"),
        nb::arg("max_degree").none(),
        "(the gradient dB_i/ds_k [nT/km] in each point's NED basis as (N, 3, 3), the number of "
        "points after the warning year) at equal-length 1-D float64 inputs, as dipole-field "
        "--gradient. GIL released.");
  m.def("tle_states", &tle_states, nb::arg("line1"), nb::arg("line2"), nb::arg("unix_ns"),
        "(TEME positions [km], velocities [km/s]), each (N, 3), from SGP4 at UTC "
        "times given as int64 ns since 1970-01-01 (datetime64[ns]). GIL released.");
  m.def("gp_states", &gp_states, nb::arg("elements"), nb::arg("unix_ns"),
        "(TEME positions [km], velocities [km/s]), each (N, 3), from SGP4 for a GPElements at "
        "UTC times given as int64 ns since 1970-01-01 (datetime64[ns]). GIL released.");
  m.def("read_gp", &read_gp, nb::arg("path_or_text"), nb::arg("is_path"),
        "The GPElements of a file (is_path) or a text: OMM KVN or XML, JSON, CelesTrak CSV or "
        "TLEs, as "
        "dipole-track --gp reads them. GIL released while reading.");
  m.def("track", &track, nb::arg("unix_ns"), nb::arg("r_km"), nb::arg("v_km_s"),
        nb::arg("frame_in"), nb::arg("model"), nb::arg("frame"), nb::arg("rate"),
        nb::arg("max_degree").none(), nb::arg("dut1_s"), nb::arg("xp_arcsec"), nb::arg("yp_arcsec"),
        "(the column names after utc, the (N, columns) values) of dipole-track for states "
        "(N, 3) [km, km/s] at UTC times given as int64 ns since 1970-01-01. GIL released.");
}
