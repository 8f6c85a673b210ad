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

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "dipole/attitude.hpp"
#include "dipole/body_field.hpp"
#include "dipole/gp_elements.hpp"
#include "dipole/instant.hpp"
#include "dipole/io/csv_request.hpp"
#include "dipole/io/eop_reader.hpp"
#include "dipole/io/ephemeris_file.hpp"
#include "dipole/io/field_cli.hpp"
#include "dipole/io/field_evaluator.hpp"
#include "dipole/io/field_request.hpp"
#include "dipole/io/field_rows.hpp"
#include "dipole/io/gp_reader.hpp"
#include "dipole/io/leap_second_reader.hpp"
#include "dipole/io/point_line.hpp"
#include "dipole/io/sensor_columns.hpp"
#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/io/tle_source.hpp"
#include "dipole/io/track_cli.hpp"
#include "dipole/io/track_request.hpp"
#include "dipole/magnetometer.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/sh_model.hpp"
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

/// A model read from a coefficient file (load_model): the table dipole-field --model-file
/// reads, shared by every call that uses it (read-only once read).
struct loaded_model {
  std::shared_ptr<const dipole::sh_coefficient_table> table;
  std::string path;
  const dipole::igrf_coefficient_set& set() const noexcept { return table->set(); }
};

loaded_model load_model(const std::string& path) {
  auto table = std::make_shared<dipole::sh_coefficient_table>();
  std::string why;
  bool ok;
  {
    nb::gil_scoped_release release;
    ok = dipole::io::read_sh_coefficient_file(path, *table, why);
  }
  if (!ok) value_error("path: " + why);
  return loaded_model{std::move(table), path};
}

/// The ranges (lo, hi) of the four point inputs of field() and gradient() (dipole-field's input
/// columns: decimal year, radius or altitude [km], colatitude, east longitude [deg]) for a model
/// (a built-in name, or a loaded model), and the model's warning year.
nb::tuple point_ranges(const std::string& model, const loaded_model* table, bool geodetic) {
  namespace io = dipole::io;
  const dipole::igrf_coefficient_set& set =
      table ? table->set() : io::set_of(word_of(io::model_kind_names, model, "model"));
  io::point_field_spec specs[4];
  io::point_field_specs(geodetic, specs, set);
  nb::list out;
  for (const io::point_field_spec& s : specs) out.append(nb::make_tuple(s.lo, s.hi));
  return nb::make_tuple(out, set.warn_after_year, std::string(set.display_name));
}

/// Each point checked as dipole-field checks an input line (a guard: the package checks each
/// argument's range first, naming it and its index).
void check_points(const double* const (&columns)[4], std::size_t rows, bool geodetic,
                  const dipole::igrf_coefficient_set& set) {
  namespace io = dipole::io;
  io::point_field_spec specs[4];
  io::point_field_specs(geodetic, specs, set);
  for (std::size_t k = 0; k < rows; ++k)
    for (int j = 0; j < 4; ++j) {
      const double v = columns[j][k];
      if (!(v >= specs[j].lo && v <= specs[j].hi))
        value_error("point " + std::to_string(k) + ": " + specs[j].name + " " + io::shortest(v) +
                    " outside " + io::range_text(specs[j]));
    }
}

/// Each field of a field_request as field() and gradient() name it.
constexpr dipole::io::named<dipole::io::field_request_field> field_argument_names[] = {
    {"geodetic", dipole::io::field_request_field::frame},
    {"model", dipole::io::field_request_field::model},
    {"max_degree", dipole::io::field_request_field::max_degree},
    {"model", dipole::io::field_request_field::model_file},
};

/// The checked arguments of a dipole-field call (field, gradient): the request filled from
/// them (with the gradient if asked) and validated, and the points, checked as the app checks
/// its input lines.
struct field_call {
  dipole::io::field_request request;
  const loaded_model* table = nullptr;
  std::size_t rows;
  const double* columns[4];

  field_call(const std::string& model, const loaded_model* loaded, const input_vector& year,
             const input_vector& second_km, const input_vector& colat_deg,
             const input_vector& elon_deg, bool geodetic, std::optional<std::int64_t> max_degree,
             bool gradient)
      : table(loaded) {
    namespace io = dipole::io;
    io::field_request r;
    if (!table) r.model = word_of(io::model_kind_names, model, "model");
    r.frame = geodetic ? dipole::ned_kind::geodetic : dipole::ned_kind::geocentric;
    r.gradient = gradient;
    r.max_degree = degree_of(max_degree, io::field_max_degree_range());
    if (table) r.model_file = table->path;
    check(r.validate(), field_argument_names, io::field_request_field_names);
    if (table) {
      std::string why = io::model_file_error(r, table->set());
      if (!why.empty()) {
        // The app's words, with the arguments' names.
        for (const auto& [flag, arg] :
             {std::pair<std::string, std::string>{"--gradient with --model-file",
                                                  "gradient() with a loaded model"},
              {"--max-degree", "max_degree"}})
          if (const std::size_t at = why.find(flag); at != std::string::npos)
            why.replace(at, flag.size(), arg);
        value_error(why);
      }
    }
    request = r;
    rows = year.shape(0);
    if (second_km.shape(0) != rows || colat_deg.shape(0) != rows || elon_deg.shape(0) != rows)
      value_error("lengths differ; allowed: equal lengths");
    columns[0] = year.data(), columns[1] = second_km.data();
    columns[2] = colat_deg.data(), columns[3] = elon_deg.data();
    check_points(columns, rows, geodetic, set());
  }
  bool geodetic() const noexcept { return request.frame == dipole::ned_kind::geodetic; }
  const dipole::igrf_coefficient_set& set() const noexcept {
    return table ? table->set() : dipole::io::set_of(request.model);
  }
  int degree() const noexcept {
    return request.max_degree ? *request.max_degree : set().max_degree;
  }
  /// dipole-field's evaluator for this call.
  dipole::io::field_evaluator evaluator() const {
    namespace io = dipole::io;
    if (table) return io::field_evaluator(table->table, degree(), geodetic());
    const io::model_kind kind = request.model;
    return io::field_evaluator(
        kind,
        io::uses_series(kind) ? series_of_degree(kind, io::field_max_degree(request)) : nullptr,
        geodetic());
  }
};

/// (X north, Y east, Z down, F [T] as (N, 4), the number of points after the warning year):
/// dipole-field's batch, each point at its own year, its field in tesla (dipole-field writes
/// the same doubles times 1e9).
/// eval.field_NED_years on the points, B_NED_T[3 k + i], with the points of a window of many
/// taken in the order of their whole years (a stable counting sort): the series batch groups
/// the points of a block that share a segment of the model (two epochs) into one kernel call,
/// so that years in random order (a few points a segment per block) cost about twice the same
/// points sorted (bench/python_field_process.py: 220-340 against 124-127 ns a point, 1e6 points
/// over 1900-2030). Each point's value does not depend on its neighbours
/// (igrf_series_field_E_batch: series.field_E's, bit for bit), so the order changes nothing but
/// the time.
void field_NED_by_year(dipole::io::field_evaluator& eval, std::size_t rows,
                       const double* const (&columns)[4], double* B_NED_T) {
  constexpr std::size_t window = 16384;  // 0.9 MB of gathered points and their fields
  constexpr int buckets = 256;           // whole years from the window's first
  const std::size_t w = std::min(rows, window);
  std::vector<double> gathered(w * 7);
  std::vector<std::uint32_t> order(w);
  std::vector<std::uint8_t> key(w);
  for (std::size_t from = 0; from < rows; from += window) {
    const std::size_t n = rows - from < window ? rows - from : window;
    const double* year = columns[0] + from;
    double lo = year[0], hi = year[0];
    for (std::size_t j = 1; j < n; ++j) lo = std::min(lo, year[j]), hi = std::max(hi, year[j]);
    if (!(hi - lo >= 1.0)) {  // one or two whole years: sorting would gain nothing
      eval.field_NED_years(n, year, columns[1] + from, columns[2] + from, columns[3] + from,
                           B_NED_T + 3 * from);
      continue;
    }
    std::size_t start[buckets + 1] = {};
    const double first = std::floor(lo);
    for (std::size_t j = 0; j < n; ++j) {
      const double q = std::floor(year[j]) - first;
      key[j] = std::uint8_t(q < double(buckets - 1) ? q : double(buckets - 1));
      ++start[key[j] + 1];
    }
    for (int b = 0; b < buckets; ++b) start[b + 1] += start[b];
    for (std::size_t j = 0; j < n; ++j) order[start[key[j]]++] = std::uint32_t(j);
    double* sorted[4] = {gathered.data(), gathered.data() + w, gathered.data() + 2 * w,
                         gathered.data() + 3 * w};
    double* sorted_B = gathered.data() + 4 * w;
    for (std::size_t q = 0; q < n; ++q)
      for (int c = 0; c < 4; ++c) sorted[c][q] = columns[c][from + order[q]];
    eval.field_NED_years(n, sorted[0], sorted[1], sorted[2], sorted[3], sorted_B);
    for (std::size_t q = 0; q < n; ++q)
      for (std::size_t i = 0; i < 3; ++i) B_NED_T[3 * (from + order[q]) + i] = sorted_B[3 * q + i];
  }
}

nb::tuple field(const std::string& model, const loaded_model* loaded, const input_vector& year,
                const input_vector& second_km, const input_vector& colat_deg,
                const input_vector& elon_deg, bool geodetic,
                std::optional<std::int64_t> max_degree) {
  const field_call call(model, loaded, year, second_km, colat_deg, elon_deg, geodetic, max_degree,
                        false);
  const std::size_t rows = call.rows;
  const double* const(&columns)[4] = call.columns;
  auto out = std::make_unique<double[]>(rows * 4);
  std::size_t refused = rows;  // the first point whose year the model refuses
  std::size_t late = 0;        // points after the warning year, where dipole-field warns
  {
    nb::gil_scoped_release release;
    dipole::io::field_evaluator eval = call.evaluator();
    const double warn_after = call.set().warn_after_year;
    for (std::size_t k = 0; k < rows && refused == rows; ++k) {
      if (!eval.accepts(columns[0][k])) refused = k;  // cannot happen after the range check
      if (columns[0][k] > warn_after) ++late;
    }
    if (refused == rows) {
      double* dst = out.get();
      field_NED_by_year(eval, rows, columns, dst);
      // The batch wrote 3 values per point from dst: spread them to 4 from the back.
      for (std::size_t j = rows; j-- > 0;) {
        const dipole::Vector3<double> B_T(dst[3 * j], dst[3 * j + 1], dst[3 * j + 2]);
        double* row = dst + 4 * j;
        row[0] = B_T[0], row[1] = B_T[1], row[2] = B_T[2], row[3] = B_T.norm();
      }
    }
  }
  if (refused < rows)
    value_error("point " + std::to_string(refused) + ": decimal year " +
                dipole::io::shortest(columns[0][refused]) + ": the model refuses it");
  return nb::make_tuple(to_numpy(std::move(out), rows, 4), late);
}

/// This thread's CPU time [s] (POSIX CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds() noexcept {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

/// For bench/python_field_process.py: (wall, this thread's CPU) seconds that field()'s batch
/// alone takes on these points (IGRF-14, field_NED_by_year into a buffer, as field()), timed
/// here, so that the binding's own cost per point is field()'s time less this.
nb::tuple kernel_seconds(const input_vector& year, const input_vector& second_km,
                         const input_vector& colat_deg, const input_vector& elon_deg,
                         bool geodetic) {
  const std::size_t rows = year.shape(0);
  std::vector<double> out(rows * 3);
  double wall = 0, cpu = 0;
  {
    nb::gil_scoped_release release;
    const auto begin = std::chrono::steady_clock::now();
    const double cpu0 = thread_cpu_seconds();
    namespace io = dipole::io;
    io::field_evaluator eval(
        io::model_kind::igrf,
        series_of_degree(io::model_kind::igrf, io::set_of(io::model_kind::igrf).max_degree),
        geodetic);
    const double* const columns[4] = {year.data(), second_km.data(), colat_deg.data(),
                                      elon_deg.data()};
    field_NED_by_year(eval, rows, columns, out.data());
    cpu = thread_cpu_seconds() - cpu0;
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  return nb::make_tuple(wall, cpu);
}

// ---- gradient: dipole-field --gradient's columns ------------------------------------------

using output_tensor = nb::ndarray<nb::numpy, double, nb::ndim<3>>;

/// The gradient tensor [T/m] in the NED basis of each point, (N, 3, 3) (dipole-field --gradient
/// writes the same doubles times 1e12, in nT/km), and the number of points after the warning
/// year.
nb::tuple gradient(const std::string& model, const loaded_model* loaded, const input_vector& year,
                   const input_vector& second_km, const input_vector& colat_deg,
                   const input_vector& elon_deg, bool geodetic,
                   std::optional<std::int64_t> max_degree) {
  const field_call call(model, loaded, year, second_km, colat_deg, elon_deg, geodetic, max_degree,
                        true);
  const std::size_t rows = call.rows;
  const double* const(&columns)[4] = call.columns;
  auto out = std::make_unique<double[]>(rows * 9);
  std::size_t late = 0;
  {
    nb::gil_scoped_release release;
    dipole::io::field_evaluator eval = call.evaluator();
    eval.want_derivatives(false, true);
    const double warn_after = call.set().warn_after_year;
    for (std::size_t k = 0; k < rows; ++k) {
      if (!eval.prepare(columns[0][k])) {  // cannot happen after the range check; a guard
        for (std::size_t j = 0; j < 9; ++j) out[k * 9 + j] = std::nan("");
        continue;
      }
      if (columns[0][k] > warn_after) ++late;
      const dipole::io::ned_derivatives d =
          eval.derivatives(columns[1][k], columns[2][k], columns[3][k]);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out[k * 9 + std::size_t(3 * i + j)] = d.G_T_m(i, j);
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
                       const std::string& refused, const std::string& name) {
  // SGP4-XP sets (ephemeris type 4) are refused by name.
  const auto start = dipole::sgp4_elements_of(elements);
  if (!start.ok()) value_error(refused + dipole::message(start.error).text);
  const std::size_t rows = unix_ns.shape(0);
  const std::int64_t* ns = unix_ns.data();
  constexpr std::int64_t nat = INT64_MIN;  // numpy's NaT
  for (std::size_t k = 0; k < rows; ++k)
    if (ns[k] == nat) value_error(name + "[" + std::to_string(k) + "] is NaT; allowed: a time");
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
    const std::string where = name + "[" + std::to_string(bad) + "]: ";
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

nb::tuple gp_states(const dipole::gp_elements& elements, const input_times& unix_ns,
                    const std::string& name) {
  return gp_states_at(elements, unix_ns,
                      "elements (object " + std::to_string(elements.catalog_number) + "): ", name);
}

// ---- read_gp: GP element sets ---------------------------------------------------------------

/// The element sets of a text (`name` names it in a refusal), in their order: dipole-track
/// --gp's reader (dipole/io/gp_reader.hpp).
std::vector<dipole::gp_elements> read_gp(const std::string& text, const std::string& name) {
  std::vector<dipole::io::gp_record> sets;
  std::string why;
  bool ok;
  {
    nb::gil_scoped_release release;
    ok = dipole::io::read_gp_text(text, name, sets, why);
  }
  if (!ok) value_error(why);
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

// ---- load_leap_seconds: a leap-second table ------------------------------------------------

struct loaded_leap_seconds {
  std::shared_ptr<const dipole::io::leap_second_file> file;
  std::string path;
};

loaded_leap_seconds load_leap_seconds(const std::string& path) {
  auto file = std::make_shared<dipole::io::leap_second_file>();
  std::string why;
  bool ok;
  {
    nb::gil_scoped_release release;
    ok = dipole::io::read_leap_seconds_file(path, *file, why);
  }
  if (!ok) value_error("path: " + why);
  return loaded_leap_seconds{std::move(file), path};
}

/// The table of leap_seconds= (dipole-track --leap-seconds), or the built-in one.
dipole::leap_second_table table_of(const loaded_leap_seconds* leap) noexcept {
  return leap ? leap->file->table() : dipole::default_leap_seconds();
}

// ---- decimal_year ---------------------------------------------------------------------------

/// The instant of each Unix time in ns, or ValueError naming `name`[k].
std::vector<dipole::tai_instant> instants_of(const input_times& unix_ns, const std::string& name,
                                             const dipole::leap_second_table& table) {
  const std::size_t rows = unix_ns.shape(0);
  std::vector<dipole::tai_instant> out(rows);
  constexpr std::int64_t nat = INT64_MIN;  // numpy's NaT
  for (std::size_t k = 0; k < rows; ++k) {
    const std::int64_t ns = unix_ns.data()[k];
    if (ns == nat) value_error(name + "[" + std::to_string(k) + "] is NaT; allowed: a time");
    if (!dipole::instant_of_unix_ns(ns, out[k], table))
      value_error(name + "[" + std::to_string(k) +
                  "] is before 1972-01-01; allowed: UTC times from 1972 (the leap-second "
                  "table's start)");
  }
  return out;
}

/// The UTC Julian date of an instant, as dipole-track takes it.
dipole::julian_date utc_jd(const dipole::tai_seconds& when,
                           const dipole::leap_second_table& table) {
  return dipole::utc_julian_date(dipole::utc_from_tai(when.s, when.fraction, table), table);
}

/// The decimal year of each UTC time, as dipole-track gives the model (dipole/time.hpp: days
/// since 1 January over the year's days, a leap-second day's seconds over 86401).
output_matrix decimal_year(const input_times& unix_ns, const std::string& name,
                           const loaded_leap_seconds* leap) {
  const dipole::leap_second_table table = table_of(leap);
  const std::vector<dipole::tai_instant> at = instants_of(unix_ns, name, table);
  auto out = std::make_unique<double[]>(at.size());
  for (std::size_t k = 0; k < at.size(); ++k) {
    dipole::earth_orientation_inputs eo;
    eo.leap_seconds = table;
    eo.allow_past_leap_second_expiry = true;  // a year after the table's expiry: the tracks warn
    const dipole::sample_instant si =
        dipole::instant_from_utc(utc_jd(dipole::split(at[k]), table), eo);
    if (!si.ok())
      value_error(name + "[" + std::to_string(k) + "]: " + dipole::to_string(si.error.field) + " " +
                  dipole::to_string(si.error.problem));
    out[k] = si.decimal_year;
  }
  return to_numpy(std::move(out), at.size(), 1);
}

// ---- load_eop: an Earth-orientation series --------------------------------------------------

struct loaded_eop {
  std::shared_ptr<const dipole::io::eop_table> table;
  std::string path;
};

loaded_eop load_eop(const std::string& path) {
  auto table = std::make_shared<dipole::io::eop_table>();
  std::string why;
  bool ok;
  {
    nb::gil_scoped_release release;
    ok = dipole::io::read_eop_file(path, *table, why);
  }
  if (!ok) value_error("path: " + why);
  return loaded_eop{std::move(table), path};
}

// ---- track: dipole-track's rows ------------------------------------------------------------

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
    {"eop", dipole::io::track_field::eop},
};

/// The magnetometer of Magnetometer(...), its fields in the library's units.
struct magnetometer_args {
  double noise_density = 0.0;
  std::vector<double> bias, matrix, mount;  // 3, 9, 4 values or empty (the default)
  std::optional<double> drift_sigma, drift_tau, lsb, range;
  std::int64_t seed = 1;
};

const char* magnetometer_argument(dipole::magnetometer_field f) {
  using m = dipole::magnetometer_field;
  switch (f) {
    case m::matrix: return "magnetometer.matrix";
    case m::mount: return "magnetometer.mount";
    case m::bias: return "magnetometer.bias";
    case m::noise_density: return "magnetometer.noise_density";
    case m::drift_sigma:
    case m::drift_tau: return "magnetometer.drift";
    case m::lsb: return "magnetometer.lsb";
    case m::range: return "magnetometer.range";
    default: return "magnetometer";
  }
}

/// Where the states of a track come from: given states (an Ephemeris) or an element set's SGP4
/// (a Satellite).
struct state_source {
  const dipole::gp_elements* gp = nullptr;  // a Satellite
  const double* r_km = nullptr;             // an Ephemeris: (N, 3) each
  const double* v_km_s = nullptr;
  dipole::state_frame frame = dipole::state_frame::gcrf;
};

/// The rows of dipole-track for the source at the times `unix_ns`: (the column names after utc,
/// the (N, columns) values, the utc column as datetime64[us] integers). A Satellite's times on a
/// regular grid are the grid of --tle --start (the first) --step (the spacing); other times are
/// each their own instant; an Ephemeris is read at its own epochs (--ephemeris without --step).
nb::tuple track_rows(const state_source& src, const input_times& unix_ns, const std::string& frame,
                     const std::string& model, const loaded_model* loaded, bool rate,
                     std::optional<std::int64_t> max_degree, double dut1_s, double xp_arcsec,
                     double yp_arcsec, const loaded_eop* eop, const loaded_leap_seconds* leap,
                     const std::string& attitude_kind, const input_vector& attitude_q,
                     const input_times& attitude_ns, const input_vector& attitude_quats,
                     const std::optional<magnetometer_args>& mag) {
  namespace io = dipole::io;
  using dipole::tai_seconds;
  // Arguments -> the request, in its units (the command line's conversions), validated.
  io::track_request opt;
  opt.ephemeris_frame = src.frame;
  if (loaded) {
    opt.model_file = loaded->path;  // dipole-track --model-file
  } else {
    opt.model = word_of(io::track_model_names, model, "model");
  }
  opt.max_degree = degree_of(max_degree, io::track_ranges::max_degree());
  opt.frame = word_of(io::track_frame_names, frame, "frame");
  opt.rate = rate;
  opt.dut1_s = dut1_s;
  opt.xp_rad = io::rad_of_arcsec(xp_arcsec), opt.yp_rad = io::rad_of_arcsec(yp_arcsec);
  if (eop) opt.eop = eop->path;
  if (leap) opt.leap_seconds = leap->path;
  check(opt.validate(), track_argument_names, io::track_field_names);
  if (loaded) {
    std::string why = io::track_model_file_error(opt, loaded->set());
    if (!why.empty()) value_error(why.replace(0, std::string("--max-degree").size(), "max_degree"));
  }
  const std::size_t rows = unix_ns.shape(0);
  if (rows == 0) value_error("times: empty; allowed: one time or more");
  // The leap-second table of every UTC time of the run (--leap-seconds).
  const dipole::leap_second_table table = table_of(leap);
  const std::vector<dipole::tai_instant> instants = instants_of(unix_ns, "times", table);

  // The run's origin and each row's time from it, as dipole-track plans them.
  dipole::tai_instant origin = instants[0];
  std::optional<dipole::sgp4> sgp4;
  std::vector<double> t(rows);
  bool grid = false;
  double step = 1.0;
  if (src.gp) {
    const auto elements = dipole::sgp4_elements_of(*src.gp);
    if (!elements.ok())
      value_error(std::string("elements: ") + dipole::message(elements.error).text);
    sgp4.emplace(elements.value);
    origin = dipole::instant_of(src.gp->epoch, table);
    const std::int64_t* ns = unix_ns.data();
    grid = rows >= 2;
    for (std::size_t k = 2; k < rows && grid; ++k) grid = ns[k] - ns[k - 1] == ns[1] - ns[0];
    grid = grid && ns[1] > ns[0];
    // Even in Unix time is even in SI seconds only without a leap second between the first and
    // the last time (TAI - Unix time the same at both).
    auto tai_minus_unix = [&](std::size_t k) {
      constexpr std::int64_t ns_per_s = 1'000'000'000;
      const std::int64_t s = ns[k] / ns_per_s - (ns[k] % ns_per_s < 0 ? 1 : 0);
      return instants[k].s - s;
    };
    grid = grid && tai_minus_unix(0) == tai_minus_unix(rows - 1);
    if (grid) step = double(ns[1] - ns[0]) / 1e9;  // the --step text's double
    const double t0 = dipole::seconds_between(origin, instants[0]);
    for (std::size_t k = 0; k < rows; ++k)
      t[k] = grid ? t0 + double(k) * step : dipole::seconds_between(origin, instants[k]);
  } else {
    for (std::size_t k = 0; k < rows; ++k) {
      t[k] = dipole::seconds_between(origin, instants[k]);
      if (k > 0 && !(t[k] > t[k - 1]))
        value_error("times[" + std::to_string(k) + "]: not after times[" + std::to_string(k - 1) +
                    "]; allowed: increasing times");
      for (int i = 0; i < 3; ++i) {
        const double r = src.r_km[k * 3 + std::size_t(i)], v = src.v_km_s[k * 3 + std::size_t(i)];
        if (!std::isfinite(r))
          value_error("r_km[" + std::to_string(k) + ", " + std::to_string(i) +
                      "]: " + io::shortest(r) + " is not finite; allowed: finite numbers");
        if (!std::isfinite(v))
          value_error("v_km_s[" + std::to_string(k) + ", " + std::to_string(i) +
                      "]: " + io::shortest(v) + " is not finite; allowed: finite numbers");
      }
    }
  }
  auto when_of = [&](std::size_t k) -> tai_seconds {
    return src.gp ? dipole::offset_by(origin, t[k]) : dipole::split(instants[k]);
  };

  // The Earth orientation: the constants, or the series, every sample within it.
  dipole::earth_orientation_inputs eo = io::earth_orientation_of(opt);
  eo.leap_seconds = table;
  if (eop) eo.series = eop->table->series();
  std::vector<std::string> notes;
  bool predicted_any = false;
  for (std::size_t k = 0; k < rows && eop; ++k) {
    const tai_seconds when = when_of(k);
    bool predicted = false;
    std::string e = io::track_eop_time_error(opt, eo, utc_jd(when, table),
                                             io::utc_text_us(when, table), predicted);
    if (!e.empty())
      value_error("times[" + std::to_string(k) + "]: " + e.substr(e.find("the time")));
    predicted_any = predicted_any || predicted;
  }
  if (predicted_any)
    notes.push_back("eop " + eop->path + ": the last samples use predicted values (flag P)");
  // As dipole-track: a last sample after the leap-second table's expiry is warned of.
  if (const std::string w = io::leap_second_expiry_warning(
          dipole::utc_from_tai(when_of(rows - 1).s, 0.0, table).mjd, table);
      !w.empty())
    notes.push_back(w);

  // The attitude and the magnetometer.
  std::optional<dipole::attitude_source<double>> attitude;
  std::vector<dipole::quaternion_sample<double>> samples;
  dipole::attitude_series<double> series;
  if (attitude_kind == "inertial") {
    const double* q = attitude_q.data();
    auto built = dipole::make_inertial_attitude<double>(q[0], q[1], q[2], q[3]);
    if (!built.ok()) value_error(io::detail::quaternion_problem_text("attitude", built.error));
    attitude = built.value;
  } else if (attitude_kind == "orbit") {
    attitude = dipole::attitude_source<double>::orbit_aligned();
  } else if (attitude_kind == "series") {
    const std::vector<dipole::tai_instant> at = instants_of(attitude_ns, "attitude times", table);
    for (std::size_t j = 0; j < at.size(); ++j) {
      const double* q = attitude_quats.data() + 4 * j;
      samples.push_back({dipole::seconds_between(origin, at[j]), q[0], q[1], q[2], q[3]});
    }
    const auto built = dipole::make_attitude_series<double>(samples.data(), samples.size());
    if (!built.ok()) {
      if (built.error.problem == dipole::attitude_problem::too_few_samples)
        value_error("attitude: fewer than 2 samples; allowed: 2 or more");
      if (built.error.problem == dipole::attitude_problem::quaternion_not_unit)
        value_error("attitude quaternions[" + std::to_string(built.error.index) +
                    "]: the quaternion's norm is " + io::shortest(built.error.value) +
                    "; allowed: norm 1 within 1e-6");
      value_error("attitude[" + std::to_string(built.error.index) +
                  "]: " + dipole::to_string(built.error.problem));
    }
    series = built.value;
    attitude = dipole::attitude_source<double>::from_series(series);
    const double lo = samples.front().t_s, hi = samples.back().t_s;
    for (std::size_t k = 0; k < rows; ++k)
      if (!(t[k] >= lo && t[k] <= hi))
        value_error("times[" + std::to_string(k) + "]: " + io::utc_text_us(when_of(k), table) +
                    " is outside the attitude's span, " +
                    io::utc_text_us(dipole::offset_by(origin, lo), table) + " to " +
                    io::utc_text_us(dipole::offset_by(origin, hi), table) +
                    "; allowed: times within it (no extrapolation)");
  }
  const bool body = opt.frame == io::track_frame::body;
  if (body && !attitude)
    value_error(
        "frame 'body' needs an attitude; allowed: with attitude= (a quaternion, "
        "\"orbit\" or (times, quaternions))");
  std::optional<dipole::magnetometer<double>> sensor;
  std::uint64_t first_sample = 0;
  if (mag) {
    if (!attitude)
      value_error(
          "magnetometer needs an attitude (the sensor reads the field in body axes); "
          "allowed: with attitude=");
    dipole::magnetometer_params<double> p;
    p.seed = std::uint64_t(mag->seed);
    p.noise_density_T_rtHz = mag->noise_density;
    p.lsb_T = mag->lsb, p.range_T = mag->range;
    if (!mag->bias.empty())
      p.bias_T = dipole::Vector3<double>(mag->bias[0], mag->bias[1], mag->bias[2]);
    if (mag->drift_sigma) p.drift_sigma_T = *mag->drift_sigma, p.drift_tau_s = *mag->drift_tau;
    if (!mag->matrix.empty())
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) p.matrix(i, j) = mag->matrix[std::size_t(3 * i + j)];
    if (!mag->mount.empty())
      p.mount_qw = mag->mount[0], p.mount_qx = mag->mount[1], p.mount_qy = mag->mount[2],
      p.mount_qz = mag->mount[3];
    if (p.lsb_T && p.range_T && *p.range_T < *p.lsb_T)
      value_error("magnetometer.range " + io::shortest(*p.range_T) + " is below lsb " +
                  io::shortest(*p.lsb_T) + "; allowed: range >= lsb");
    const bool random = p.noise_density_T_rtHz > 0.0 || p.drift_sigma_T > 0.0;
    if (random && !grid)
      value_error(std::string(p.noise_density_T_rtHz > 0.0 ? "magnetometer.noise_density"
                                                           : "magnetometer.drift") +
                  " needs evenly spaced times (the sample rate is 1 / their spacing); allowed: "
                  "a Satellite's track on a regular grid of times");
    const double sensor_step = grid ? step : 1.0;
    p.sample_rate_Hz = 1.0 / sensor_step;
    const dipole::magnetometer_build<double> built = dipole::make_magnetometer<double>(p);
    if (!built.ok())
      value_error(std::string(magnetometer_argument(built.error.field)) + ": " +
                  dipole::message(built.error).text);
    sensor.emplace(built.value);
    first_sample = grid ? std::uint64_t(std::llround(t[0] / sensor_step)) : 0;
  }

  const std::size_t field_values = std::size_t(io::track_row_values(opt.rate));
  const std::size_t columns = field_values + (sensor ? 3 : 0);
  auto out = std::make_unique<double[]>(rows * columns);
  auto utc_us = std::make_unique<std::int64_t[]>(rows);
  std::size_t bad = rows;
  dipole::trajectory_field_sample<double> failed;
  dipole::sgp4_error sgp4_failed{};
  bool sgp4_bad = false;
  std::string build_failed;  // a loaded model that could not be built (allocation)
  {
    nb::gil_scoped_release release;
    const dipole::field_frame out_frame = io::field_frame_of(opt.frame);
    auto run = [&](const auto& field_model) {
      dipole::magnetometer_drift drift{};
      if (sensor) drift = sensor->drift_at(first_sample);
      for (std::size_t k = 0; k < rows; ++k) {
        const tai_seconds when = when_of(k);
        dipole::Vector3<double> r, v;
        dipole::state_frame in = src.frame;
        if (src.gp) {
          const dipole::sgp4_result s = io::tle_state_at(*sgp4, *src.gp, when, table);
          if (!s.ok()) {
            bad = k, sgp4_bad = true, sgp4_failed = s.error;
            return;
          }
          r = s.value.position_m, v = s.value.velocity_m_s;
          in = dipole::state_frame::teme;
        } else {
          for (int i = 0; i < 3; ++i) {
            r[i] = src.r_km[k * 3 + std::size_t(i)] * 1000.0;
            v[i] = src.v_km_s[k * 3 + std::size_t(i)] * 1000.0;
          }
        }
        const dipole::julian_date jd = utc_jd(when, table);
        const dipole::trajectory_field_sample<double> f =
            body ? dipole::field_along_trajectory_B<double>(field_model, jd, t[k], r, v, in,
                                                            *attitude, opt.rate, eo)
                 : dipole::field_along_trajectory<double>(field_model, jd, r, v, in, out_frame,
                                                          opt.rate, eo);
        if (!f.ok()) {
          bad = k, failed = f;
          return;
        }
        double* row = out.get() + k * columns;
        io::fill_track_row(f, t[k] - t[0], opt.rate, row);
        if (sensor) {  // last: what the magnetometer reads
          const dipole::Vector3<double> B_B =
              body ? f.B_T
                   : dipole::field_along_trajectory_B<double>(field_model, jd, t[k], r, v, in,
                                                              *attitude, false, eo)
                         .B_T;
          const dipole::Vector3<double> m = sensor->measure_S(B_B, drift);
          sensor->advance(drift);
          for (std::size_t i = 0; i < 3; ++i) row[field_values + i] = m[int(i)];
        }
        utc_us[k] = dipole::unix_us_of(when.s, when.fraction, table);
      }
    };
    const int degree = io::track_max_degree(opt);
    if (loaded) {
      // As dipole-track --model-file: the series path for a set that fits it (a built-in set's
      // file gives the built-in bytes), else one run-time model per epoch.
      const dipole::igrf_coefficient_set& set = loaded->set();
      const int file_degree = opt.max_degree
                                  ? *opt.max_degree
                                  : std::min(set.max_degree, dipole::sh_max_degree<double>);
      if (io::track_model_file_fits(set)) {
        const auto file_series = std::make_unique<dipole::igrf_series<double>>(file_degree, set);
        run(dipole::trajectory_series_model<double>(*file_series));
      } else {
        std::vector<dipole::sh_model<double>> epochs(static_cast<std::size_t>(set.num_epochs));
        for (int k = 0; k < set.num_epochs; ++k) {
          const double epoch = static_cast<double>(set.first_epoch_year) +
                               static_cast<double>(k) * static_cast<double>(set.epoch_step_years);
          const dipole::igrf_status st =
              epochs[static_cast<std::size_t>(k)].rebuild(epoch, file_degree, set);
          if (!st.ok()) {
            build_failed = "model: " + loaded->path + ": epoch " + io::shortest(epoch) + ": " +
                           dipole::to_string(st.problem);
            break;
          }
        }
        if (build_failed.empty()) run(dipole::trajectory_sh_model<double>(epochs.data(), set));
      }
    } else if (opt.model == io::model_kind::igrf) {
      run(dipole::trajectory_igrf_model<double>(*series_of_degree(io::model_kind::igrf, degree)));
    } else if (opt.model == io::model_kind::wmm) {
      run(dipole::trajectory_wmm_model<double>(*series_of_degree(io::model_kind::wmm, degree)));
    } else {
      run(dipole::trajectory_dipole_model<double>());
    }
  }
  if (!build_failed.empty()) value_error(build_failed);
  if (bad < rows) {
    const std::string where = "times[" + std::to_string(bad) + "]: ";
    if (sgp4_bad)
      value_error(where + "SGP4 fails at " + io::utc_text_us(when_of(bad), table) + ": " +
                  io::sgp4_failure_text(sgp4_failed));
    if (failed.error.problem == dipole::trajectory_field_problem::year_not_valid)
      value_error(where + "decimal year " + io::shortest(failed.error.decimal_year) +
                  " is outside the " +
                  (loaded ? std::string(loaded->set().display_name)
                          : std::string(io::name_of(io::track_model_names, opt.model))) +
                  " model's validity, " + io::shortest(failed.error.valid_from_year) + " to " +
                  io::shortest(failed.error.valid_until_year));
    if (failed.error.problem == dipole::trajectory_field_problem::bad_time)
      value_error(where + "the time is refused: " + dipole::to_string(failed.error.time.field) +
                  " " + dipole::to_string(failed.error.time.problem));
    value_error(where + dipole::to_string(failed.error.problem));
  }
  std::vector<std::string> names;
  {
    std::string header = io::track_column_header(opt.frame, opt.rate, sensor.has_value());
    header.pop_back();  // '\n'
    std::size_t at = 0;
    for (std::size_t comma; (comma = header.find(',', at)) != std::string::npos; at = comma + 1)
      names.push_back(header.substr(at, comma - at));
    names.push_back(header.substr(at));
    names.erase(names.begin());  // utc: given apart
  }
  std::int64_t* raw_us = utc_us.release();
  nb::capsule us_owner(raw_us, [](void* p) noexcept { delete[] static_cast<std::int64_t*>(p); });
  nb::ndarray<nb::numpy, std::int64_t, nb::ndim<1>> us(raw_us, {rows}, us_owner);
  return nb::make_tuple(names, to_numpy(std::move(out), rows, columns), us, notes);
}

nb::tuple track_ephemeris(const input_times& unix_ns, const input_states& r_km,
                          const input_states& v_km_s, const std::string& frame_in,
                          const std::string& frame, const std::string& model,
                          const loaded_model* loaded, bool rate,
                          std::optional<std::int64_t> max_degree, double dut1_s, double xp_arcsec,
                          double yp_arcsec, const loaded_eop* eop, const loaded_leap_seconds* leap,
                          const std::string& attitude_kind, const input_vector& attitude_q,
                          const input_times& attitude_ns, const input_vector& attitude_quats,
                          const std::optional<magnetometer_args>& mag) {
  const std::size_t rows = unix_ns.shape(0);
  if (r_km.shape(0) != rows || v_km_s.shape(0) != rows)
    value_error("times, r_km, v_km_s: " + std::to_string(rows) + ", " +
                std::to_string(r_km.shape(0)) + " and " + std::to_string(v_km_s.shape(0)) +
                " samples; allowed: one state per time");
  state_source src;
  src.r_km = r_km.data(), src.v_km_s = v_km_s.data();
  src.frame = word_of(dipole::io::state_frame_names, frame_in, "frame");
  return track_rows(src, unix_ns, frame, model, loaded, rate, max_degree, dut1_s, xp_arcsec,
                    yp_arcsec, eop, leap, attitude_kind, attitude_q, attitude_ns, attitude_quats,
                    mag);
}

nb::tuple track_gp(const dipole::gp_elements& elements, const input_times& unix_ns,
                   const std::string& frame, const std::string& model, const loaded_model* loaded,
                   bool rate, std::optional<std::int64_t> max_degree, double dut1_s,
                   double xp_arcsec, double yp_arcsec, const loaded_eop* eop,
                   const loaded_leap_seconds* leap, const std::string& attitude_kind,
                   const input_vector& attitude_q, const input_times& attitude_ns,
                   const input_vector& attitude_quats,
                   const std::optional<magnetometer_args>& mag) {
  state_source src;
  src.gp = &elements;
  src.frame = dipole::state_frame::teme;
  return track_rows(src, unix_ns, frame, model, loaded, rate, max_degree, dut1_s, xp_arcsec,
                    yp_arcsec, eop, leap, attitude_kind, attitude_q, attitude_ns, attitude_quats,
                    mag);
}

/// A TLE's two lines as a GP element set (dipole/tle.hpp's parser, checksums verified).
dipole::gp_elements gp_of_tle(const std::string& line1, const std::string& line2) {
  dipole::gp_elements elements;
  const dipole::tle_error te = dipole::parse_tle(line1, line2, elements);
  if (!te.ok())
    value_error("line" + std::to_string(te.line) + ", column " + std::to_string(te.column) + ": " +
                dipole::to_string(te.problem));
  const auto start = dipole::sgp4_elements_of(elements);
  if (!start.ok())
    value_error(std::string("line1, column 63: ") + dipole::message(start.error).text);
  return elements;
}

}  // namespace

void bind_attitude(nb::module_& m);  // bind_attitude.cpp: calibration, Sun, attitude, SGP4 batch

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
  nb::class_<loaded_model>(m, "Model",
                           "A geomagnetic model read from a coefficient file by load_model(): "
                           "NOAA's WMM .COF, IAGA's IGRF table or an SHC file.")
      .def_prop_ro("name", [](const loaded_model& l) { return std::string(l.set().display_name); })
      .def_prop_ro("path", [](const loaded_model& l) { return l.path; })
      .def_prop_ro("max_degree", [](const loaded_model& l) { return l.set().max_degree; })
      .def_prop_ro("first_year", [](const loaded_model& l) { return l.set().first_year(); })
      .def_prop_ro("valid_until_year",
                   [](const loaded_model& l) { return l.set().valid_until_year; })
      .def("__repr__", [](const loaded_model& l) {
        return "Model(name='" + std::string(l.set().display_name) +
               "', max_degree=" + std::to_string(l.set().max_degree) + ")";
      });
  m.def("load_model", &load_model, nb::arg("path"));
  nb::class_<loaded_eop>(m, "EOP",
                         "An Earth-orientation series read by load_eop(): IERS finals2000A, "
                         "EOP 20 C04 or CelesTrak's EOP CSV.")
      .def_prop_ro("path", [](const loaded_eop& e) { return e.path; })
      .def_prop_ro(
          "format",
          [](const loaded_eop& e) { return std::string(dipole::io::to_string(e.table->format)); })
      .def_prop_ro("first_mjd", [](const loaded_eop& e) { return e.table->entries.front().mjd; })
      .def_prop_ro("last_mjd", [](const loaded_eop& e) { return e.table->entries.back().mjd; })
      .def_prop_ro("days", [](const loaded_eop& e) { return e.table->entries.size(); })
      .def("__repr__", [](const loaded_eop& e) {
        return "EOP(path='" + dipole::io::printable(e.path) +
               "', days=" + std::to_string(e.table->entries.size()) + ")";
      });
  m.def("load_eop", &load_eop, nb::arg("path"));
  nb::class_<loaded_leap_seconds>(m, "LeapSeconds",
                                  "A leap-second table read by load_leap_seconds(): IERS "
                                  "Leap_Second.dat or IETF leap-seconds.list.")
      .def_prop_ro("path", [](const loaded_leap_seconds& l) { return l.path; })
      .def_prop_ro("format",
                   [](const loaded_leap_seconds& l) {
                     return std::string(l.file->format == dipole::io::leap_second_format::iers_dat
                                            ? "iers_dat"
                                            : "ietf_list");
                   })
      .def_prop_ro("expires_mjd", [](const loaded_leap_seconds& l) { return l.file->expires_mjd; })
      .def_prop_ro("tai_minus_utc_s",
                   [](const loaded_leap_seconds& l) {
                     return std::int64_t(l.file->entries.back().tai_minus_utc_s);
                   })
      .def_prop_ro("steps", [](const loaded_leap_seconds& l) { return l.file->entries.size(); })
      .def("__repr__", [](const loaded_leap_seconds& l) {
        return "LeapSeconds(path='" + dipole::io::printable(l.path) +
               "', steps=" + std::to_string(l.file->entries.size()) + ")";
      });
  m.def("load_leap_seconds", &load_leap_seconds, nb::arg("path"));
  nb::class_<magnetometer_args>(m, "MagnetometerArgs")
      .def(nb::init<>())
      .def_rw("noise_density", &magnetometer_args::noise_density)
      .def_rw("bias", &magnetometer_args::bias)
      .def_rw("matrix", &magnetometer_args::matrix)
      .def_rw("mount", &magnetometer_args::mount)
      .def_rw("drift_sigma", &magnetometer_args::drift_sigma)
      .def_rw("drift_tau", &magnetometer_args::drift_tau)
      .def_rw("lsb", &magnetometer_args::lsb)
      .def_rw("range", &magnetometer_args::range)
      .def_rw("seed", &magnetometer_args::seed);
  m.def("orbit_field", &orbit_field, nb::arg("t_s"), nb::arg("n"),
        nb::arg("inclination_deg").none(), nb::arg("r0_km").none(), nb::arg("altitude_km").none(),
        nb::arg("tilt_deg").none(), nb::arg("moment").none(), nb::arg("mu").none(),
        nb::arg("earth_rate").none(), nb::arg("raan_deg"), nb::arg("arg_lat_deg"),
        nb::arg("gmst_deg"), nb::arg("pole_lon_deg"), nb::arg("frame"), nb::arg("rate"),
        "The closed-form field [T], (N, 3), and with rate the tuple (field, rate [T/s]), at "
        "the times t_s [s], as dipole-csv with the same flags. GIL released.");
  m.def("point_ranges", &point_ranges, nb::arg("model"), nb::arg("loaded").none(),
        nb::arg("geodetic"));
  m.def("field", &field, nb::arg("model"), nb::arg("loaded").none(), nb::arg("year"),
        nb::arg("radius_km"), nb::arg("colat_deg"), nb::arg("elon_deg"), nb::arg("geodetic"),
        nb::arg("max_degree").none(),
        "(X north, Y east, Z down, F [T] as (N, 4), the number of points after the warning "
        "year) at equal-length 1-D float64 inputs, as dipole-field. GIL released.");
  m.def("gradient", &gradient, nb::arg("model"), nb::arg("loaded").none(), nb::arg("year"),
        nb::arg("radius_km"), nb::arg("colat_deg"), nb::arg("elon_deg"), nb::arg("geodetic"),
        nb::arg("max_degree").none(),
        "(the gradient dB_i/ds_k [T/m] in each point's NED basis as (N, 3, 3), the number of "
        "points after the warning year), as dipole-field --gradient. GIL released.");
  m.def("kernel_seconds", &kernel_seconds, nb::arg("year"), nb::arg("radius_km"),
        nb::arg("colat_deg"), nb::arg("elon_deg"), nb::arg("geodetic"));
  m.def("decimal_year", &decimal_year, nb::arg("unix_ns"), nb::arg("name"),
        nb::arg("leap_seconds").none());
  m.def("gp_of_tle", &gp_of_tle, nb::arg("line1"), nb::arg("line2"));
  m.def("gp_states", &gp_states, nb::arg("elements"), nb::arg("unix_ns"), nb::arg("name"),
        "(TEME positions [km], velocities [km/s]), each (N, 3), from SGP4 for a GPElements at "
        "UTC times given as int64 ns since 1970-01-01 (datetime64[ns]). GIL released.");
  m.def("read_gp", &read_gp, nb::arg("text"), nb::arg("name"),
        "The GPElements of a file (is_path) or a text: OMM KVN or XML, JSON, CelesTrak CSV or "
        "TLEs, as dipole-track --gp reads them. GIL released while reading.");
  m.def("track_ephemeris", &track_ephemeris, nb::arg("unix_ns"), nb::arg("r_km"), nb::arg("v_km_s"),
        nb::arg("frame_in"), nb::arg("frame"), nb::arg("model"), nb::arg("loaded").none(),
        nb::arg("rate"), nb::arg("max_degree").none(), nb::arg("dut1_s"), nb::arg("xp_arcsec"),
        nb::arg("yp_arcsec"), nb::arg("eop").none(), nb::arg("leap_seconds").none(),
        nb::arg("attitude_kind"), nb::arg("attitude_q"), nb::arg("attitude_ns"),
        nb::arg("attitude_quats"), nb::arg("magnetometer").none());
  m.def("track_gp", &track_gp, nb::arg("elements"), nb::arg("unix_ns"), nb::arg("frame"),
        nb::arg("model"), nb::arg("loaded").none(), nb::arg("rate"), nb::arg("max_degree").none(),
        nb::arg("dut1_s"), nb::arg("xp_arcsec"), nb::arg("yp_arcsec"), nb::arg("eop").none(),
        nb::arg("leap_seconds").none(), nb::arg("attitude_kind"), nb::arg("attitude_q"),
        nb::arg("attitude_ns"), nb::arg("attitude_quats"), nb::arg("magnetometer").none());
  bind_attitude(m);
}
