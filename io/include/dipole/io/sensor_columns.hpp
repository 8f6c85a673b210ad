#pragma once
// dipole-track's attitude, magnetometer and Sun sensor: the flags, their checks, and per row the
// field in body axes (--frame body), what the magnetometer reads (docs/magnetometer.md) and what
// the Sun sensor reads (--sun-sensor: dipole/sun_sensor.hpp, its sample index k as the
// magnetometer's).
//
// The attitude is of the body B relative to N = GCRF (dipole/attitude.hpp's convention,
// v_B = C_BN v_N, C_BN = Eigen::Quaterniond(qw, qx, qy, qz).toRotationMatrix()): a quaternion
// series (--attitude FILE, SLERP between its samples), a fixed one (--attitude-inertial), or
// the orbit frame's (--attitude-orbit).
//
// The sensor's sample index k, which fixes its noise (magnetometer.hpp: (seed, k, axis)), is the
// sample's place on the grid of --step that starts at the ephemeris's first epoch (t = 0):
// k = round(t / step). A run that starts later on the same grid gives each instant the noise a
// run from the first epoch gives it (a --start off that grid takes the nearest grid index).
// The sample rate f_s is 1 / step, so noise and drift need --step; without them (bias, matrix,
// mounting, LSB, range only) the file's own epochs are fine, and k is the row number.
// The drift is the recursion of magnetometer.hpp from k = 0 (the first epoch), in its
// stationary distribution there. It is sequential, so a pre-pass runs it once, before any row
// is written, and keeps its state every drift_checkpoint_every rows; a thread formatting rows
// steps on from the checkpoint below its first row, the same operations in the same order as one
// sequential run: the same bytes for any --threads.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/attitude.hpp"
#include "dipole/body_field.hpp"
#include "dipole/io/ephemeris_file.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/magnetometer.hpp"
#include "dipole/sun_sensor.hpp"
#include "dipole/trajectory_field.hpp"

namespace dipole::io {

struct sensor_options {
  std::string attitude_file, attitude_inertial;
  bool attitude_orbit = false;
  std::optional<double> noise_T_rtHz, lsb_T, range_T;
  std::optional<double> sun_noise_rad;
  std::string bias, drift, matrix, mount;
  std::int64_t seed = 1;
};

std::vector<flag> sensor_flags(sensor_options& o);

/// The sensor flags that turn the magnetometer columns on.
inline const char* const sensor_flag_names[] = {"--mag-noise",  "--mag-bias",  "--mag-drift",
                                                "--mag-matrix", "--mag-mount", "--mag-lsb",
                                                "--mag-range",  "--seed"};

namespace detail {

/// Parses exactly n comma-separated finite numbers; false with `why` naming the flag.
bool parse_list(const std::string& flag_name, const std::string& text, std::size_t n,
                const std::string& allowed, double* out, std::string& why);

std::string quaternion_problem_text(const std::string& where, const attitude_error& e);

}  // namespace detail

/// The attitude and the sensor of a run, checked; not copyable (the attitude views its
/// samples).
class sensor_setup {
 public:
  sensor_setup() = default;
  sensor_setup(const sensor_setup&) = delete;
  sensor_setup& operator=(const sensor_setup&) = delete;

  static constexpr std::int64_t drift_checkpoint_every = 4096;

  bool has_attitude() const { return attitude_.has_value(); }
  bool has_sensor() const { return sensor_.has_value(); }
  bool has_sun_sensor() const { return sun_noise_rad_.has_value(); }

  /// Reads and checks the flags. `given` says which were given; `step_s` is --step (absent:
  /// the file's epochs). False with a one-line `why` naming the flag or file line.
  bool configure(const sensor_options& o, const std::vector<std::string>& given,
                 const std::optional<double>& step_s, const ephemeris& eph, std::string& why) {
    const int attitudes =
        int(!o.attitude_file.empty()) + int(!o.attitude_inertial.empty()) + int(o.attitude_orbit);
    if (attitudes > 1) {
      why = "give at most one of --attitude, --attitude-inertial, --attitude-orbit";
      return false;
    }
    if (!o.attitude_file.empty() && !read_attitude(o.attitude_file, eph, why)) return false;
    if (!o.attitude_inertial.empty()) {
      double q[4];
      if (!detail::parse_list("--attitude-inertial", o.attitude_inertial, 4,
                              "qw,qx,qy,qz, four finite numbers", q, why))
        return false;
      auto built = make_inertial_attitude<double>(q[0], q[1], q[2], q[3]);
      if (!built.ok()) {
        why = detail::quaternion_problem_text("--attitude-inertial " + o.attitude_inertial,
                                              built.error);
        return false;
      }
      attitude_ = built.value;
    }
    if (o.attitude_orbit) attitude_ = attitude_source<double>::orbit_aligned();
    if (o.sun_noise_rad) {
      if (!attitude_) {
        why =
            "--sun-sensor needs an attitude (the sensor reads the Sun in body axes); allowed: "
            "with --attitude FILE, --attitude-inertial Q or --attitude-orbit";
        return false;
      }
      sun_noise_rad_ = o.sun_noise_rad;
      sun_seed_ = std::uint64_t(o.seed);
      step_s_ = step_s.value_or(1.0);
    }

    const char* first_sensor_flag = nullptr;
    for (const char* name : sensor_flag_names)
      if (was_given(given, name)) {
        first_sensor_flag = name;
        break;
      }
    if (!first_sensor_flag) return true;
    if (!attitude_) {
      why = std::string(first_sensor_flag) +
            " needs an attitude (the sensor reads the field in body axes); allowed: with "
            "--attitude FILE, --attitude-inertial Q or --attitude-orbit";
      return false;
    }
    magnetometer_params<double> p;
    p.seed = std::uint64_t(o.seed);
    p.noise_density_T_rtHz = o.noise_T_rtHz.value_or(0.0);
    p.lsb_T = o.lsb_T;
    p.range_T = o.range_T;
    double v[9];
    if (!o.bias.empty()) {
      if (!detail::parse_list("--mag-bias", o.bias, 3, "X,Y,Z, three finite numbers (T)", v, why))
        return false;
      p.bias_T = Vector3<double>(v[0], v[1], v[2]);
    }
    if (!o.drift.empty()) {
      const std::string allowed = "SIGMA_T,TAU_S with sigma >= 0 (T) and tau > 0 (s)";
      if (!detail::parse_list("--mag-drift", o.drift, 2, allowed, v, why)) return false;
      if (!(v[0] >= 0.0) || !(v[1] > 0.0)) {
        why = "--mag-drift '" + printable(o.drift) + "': allowed: " + allowed;
        return false;
      }
      p.drift_sigma_T = v[0];
      p.drift_tau_s = v[1];
    }
    if (!o.matrix.empty()) {
      if (!detail::parse_list("--mag-matrix", o.matrix, 9,
                              "m11,m12,m13,m21,m22,m23,m31,m32,m33, nine finite numbers", v, why))
        return false;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) p.matrix(i, j) = v[3 * i + j];
    }
    if (!o.mount.empty()) {
      if (!detail::parse_list("--mag-mount", o.mount, 4, "qw,qx,qy,qz, four finite numbers", v,
                              why))
        return false;
      p.mount_qw = v[0], p.mount_qx = v[1], p.mount_qy = v[2], p.mount_qz = v[3];
    }
    if (p.lsb_T && p.range_T && *p.range_T < *p.lsb_T) {
      why = "--mag-range " + shortest(*p.range_T) + " is below --mag-lsb " + shortest(*p.lsb_T) +
            "; allowed: range >= LSB";
      return false;
    }
    const bool random = p.noise_density_T_rtHz > 0.0 || p.drift_sigma_T > 0.0;
    if (random && !step_s) {
      why = std::string(p.noise_density_T_rtHz > 0.0 ? "--mag-noise" : "--mag-drift") +
            " needs --step (the sample rate is 1 / step); allowed: with --step SECONDS";
      return false;
    }
    step_s_ = step_s.value_or(1.0);
    p.sample_rate_Hz = 1.0 / step_s_;
    const magnetometer_build<double> built = make_magnetometer<double>(p);
    if (!built.ok()) {
      const magnetometer_field f = built.error.field;
      const char* flag_name =
          f == magnetometer_field::mount ? "--mag-mount"
          : f == magnetometer_field::drift_tau || f == magnetometer_field::drift_sigma
              ? "--mag-drift"
              : "the magnetometer";
      why = std::string(flag_name) + ": " + message(built.error).text;
      return false;
    }
    sensor_.emplace(built.value);
    return true;
  }

  /// Checks every requested time against the attitude series' span ("" if all are within).
  /// time(j) gives row j's time [s since the first epoch].
  template <class Time>
  bool check_span(std::int64_t rows, const Time& time, const ephemeris& eph,
                  std::string& why) const {
    if (!attitude_ || attitude_->type() != attitude_source<double>::kind::series) return true;
    const double lo = samples_.front().t_s, hi = samples_.back().t_s;
    for (std::int64_t j = 0; j < rows; ++j) {
      const double t = time(j);
      if (t >= lo && t <= hi) continue;
      why = "--attitude " + attitude_path_ + ": the sample at " + text_at(eph, t) +
            " is outside its span, " + text_at(eph, lo) + " to " + text_at(eph, hi) +
            "; allowed: samples within the attitude's span (no extrapolation)";
      return false;
    }
    return true;
  }

  /// Prepares the sensor's sample indices and drift for the rows: grid runs start at sample
  /// round(t0 / step) (see the header comment); file-epoch runs at 0.
  void prepare(std::int64_t rows, bool grid, double t0_s) {
    sun_first_sample_ = grid ? std::uint64_t(std::llround(t0_s / step_s_)) : 0;
    if (!sensor_) return;
    first_sample_ = grid ? std::uint64_t(std::llround(t0_s / step_s_)) : 0;
    checkpoints_.clear();
    magnetometer_drift d = sensor_->drift_at(first_sample_);
    for (std::int64_t j = 0; j < rows; ++j) {
      if (j % drift_checkpoint_every == 0) checkpoints_.push_back(d);
      sensor_->advance(d);
    }
  }

  /// The field of `model` at the state in the attitude's body axes, with its body-frame rate
  /// if asked (dipole/body_field.hpp). t_s: the time since the first epoch.
  template <class Model>
  trajectory_field_sample<double> body_field(const Model& model, const julian_date& utc, double t_s,
                                             const Vector3<double>& r, const Vector3<double>& v,
                                             state_frame in_frame, bool rate,
                                             const earth_orientation_inputs& eo) const {
    return field_along_trajectory_B<double>(model, utc, t_s, r, v, in_frame, *attitude_, rate, eo);
  }

  /// What the Sun sensor reads at row j: f is the row's sample (its ITRF state), utc its time, t_s
  /// the time since the first epoch (the attitude's axis). The sample index is the
  /// magnetometer's (the --step grid's, see the header comment).
  sun_sensor_reading<double> read_sun(std::int64_t j, const trajectory_field_sample<double>& f,
                                      const julian_date& utc, double t_s,
                                      const earth_orientation_inputs& eo) const {
    return sun_sensor_along_trajectory<double>(f, utc, t_s, *attitude_, eo, *sun_noise_rad_,
                                               sun_seed_, sun_first_sample_ + std::uint64_t(j));
  }

  /// What the magnetometer reads [T] at row j for the true field B_B [T].
  Vector3<double> measure(std::int64_t j, const Vector3<double>& B_B) const {
    return sensor_->measure_S(B_B, drift_of(j));
  }

 private:
  struct drift_cache {
    const sensor_setup* owner = nullptr;
    std::int64_t row = -1;
    magnetometer_drift drift;
  };

  /// The drift at row j: stepped on from the previous row this thread asked for, or from the
  /// checkpoint below j (the recursion's own steps either way).
  magnetometer_drift drift_of(std::int64_t j) const {
    thread_local drift_cache cache;
    if (cache.owner != this || cache.row < 0 || cache.row >= j ||
        j / drift_checkpoint_every != cache.row / drift_checkpoint_every) {
      cache.owner = this;
      cache.row = j - j % drift_checkpoint_every;
      cache.drift = checkpoints_[std::size_t(j / drift_checkpoint_every)];
    }
    while (cache.row < j) {
      sensor_->advance(cache.drift);
      ++cache.row;
    }
    return cache.drift;
  }

  static std::string text_at(const ephemeris& eph, double t) {
    return utc_text_us(dipole::offset_by(eph.origin, t), eph.leap_seconds);
  }

  bool read_attitude(const std::string& path, const ephemeris& eph, std::string& why) {
    attitude_path_ = path;
    std::vector<std::string> lines;
    if (!read_lines(path, lines, why)) return false;
    std::size_t line_no = 0;
    auto fail = [&](const std::string& what) {
      why = "--attitude " + path + ":" + std::to_string(line_no) + ": " + what;
      return false;
    };
    const char* header = "utc,qw,qx,qy,qz";
    line_no = 1;
    if (lines.empty() || detail::trim(lines[0]) != header)
      return fail(std::string("the header must be ") + header);
    std::vector<std::size_t> sample_line;
    for (std::size_t k = 1; k < lines.size(); ++k) {
      line_no = k + 1;
      const std::string_view line = detail::trim(lines[k]);
      if (line.empty()) continue;
      const std::vector<std::string_view> f = detail::split(line, ',');
      if (f.size() != 5)
        return fail("has " + std::to_string(f.size()) + " columns; allowed: 5 (" + header + ")");
      tai_instant at;
      std::string t_why;
      if (!parse_time(f[0], time_scale::utc, true, false, at, t_why, eph.leap_seconds))
        return fail(t_why);
      double q[4];
      for (std::size_t c = 0; c < 4; ++c)
        if (!parse_finite_double(f[c + 1], q[c]))
          return fail("'" + printable(f[c + 1]) +
                      "' is not a finite number; allowed: a finite decimal number");
      samples_.push_back({seconds_between(eph.origin, at), q[0], q[1], q[2], q[3]});
      sample_line.push_back(line_no);
    }
    const auto built = make_attitude_series<double>(samples_.data(), samples_.size());
    if (!built.ok()) {
      if (built.error.problem == attitude_problem::too_few_samples) {
        line_no = lines.size();
        return fail("fewer than 2 samples; allowed: 2 or more");
      }
      line_no = sample_line[built.error.index];
      if (built.error.problem == attitude_problem::quaternion_not_unit)
        return fail("the quaternion's norm is " + shortest(built.error.value) +
                    "; allowed: norm 1 within 1e-6");
      return fail(to_string(built.error.problem));
    }
    series_ = built.value;
    attitude_ = attitude_source<double>::from_series(series_);
    return true;
  }

  std::string attitude_path_;
  std::vector<quaternion_sample<double>> samples_;
  attitude_series<double> series_;
  std::optional<attitude_source<double>> attitude_;
  std::optional<magnetometer<double>> sensor_;
  double step_s_ = 1.0;
  std::uint64_t first_sample_ = 0;
  std::optional<double> sun_noise_rad_;
  std::uint64_t sun_seed_ = 1, sun_first_sample_ = 0;
  std::vector<magnetometer_drift> checkpoints_;
};

}  // namespace dipole::io
