// dipole-calibrate: the magnetometer's bias and matrix from its readings and the model field
// along the orbit, attitude-independent (TWOSTEP, dipole/magnetometer_calibration.hpp). Thin:
// read the readings and the orbit, the model's |B| at each reading's time, calibrate, print.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dipole/io/calibrate_cli.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/orbit_source.hpp"
#include "dipole/io/readings_file.hpp"
#include "dipole/io/shortest_double.hpp"
#include "dipole/io/usage.hpp"
#include "dipole/magnetometer_calibration.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_models.hpp"
#include "dipole/version.hpp"

namespace {

constexpr const char* program = "dipole-calibrate";

/// Below this reciprocal condition of the information the geometry is called poorly observable
/// (a warning; below the library's sqrt(eps) it is refused).
constexpr double poor_observability = 1e-4;

dipole::io::app_info calibrate_app_info() {
  dipole::io::app_info info;
  info.program = program;
  info.synopsis = "--readings FILE (--ephemeris F | --oem F | --tle F | --gp F) [options]";
  info.about =
      "The magnetometer's bias and scale/misalignment matrix from its readings against the\n"
      "model field along the orbit, before any attitude is known (TWOSTEP: Alonso and Shuster\n"
      "2002). Model: m = (I + D)^-1 U B + b_S + n, D symmetric, U a rotation (not estimated);\n"
      "the corrected reading (I + D)(m - b_S) has the model's |B|.\n"
      "\n"
      "--readings FILE: CSV with a header naming utc,mx_S_T,my_S_T,mz_S_T (what dipole-track\n"
      "writes with a magnetometer flag; other columns ignored), utc as\n"
      "YYYY-MM-DDThh:mm:ss[.fraction]Z, strictly increasing, the reading in tesla, sensor axes.\n"
      "The orbit as dipole-track takes it; every reading's time must be within an ephemeris's\n"
      "span, or where SGP4 propagates. |B| is the model's at each reading's time (UT1 = UTC, no\n"
      "polar motion: below 0.1 nT in |B|).\n"
      "\n"
      "Output (standard output, at the end): the number of readings, the noise sigma, b_S [nT]\n"
      "and D [ppm] with their standard deviations (the Fisher information's), the residuals\n"
      "|m| - |B| and |(I + D)(m - b_S)| - |B| [nT] (mean, rms, largest), and the information's\n"
      "reciprocal condition; a warning on standard error where it is below 1e-4 (the field\n"
      "turns little in sensor axes).\n";
  info.epilogue =
      "Exit status: 0 success; 1 a write error; 2 a bad option or bad input (fewer than 10\n"
      "readings, an unobservable geometry, a reading's time outside the orbit: one line on\n"
      "standard error, nothing on standard output).\n";
  info.version = std::string(program) + " " + dipole::version_string;
  return info;
}

struct residual_stats {
  double mean = 0, rms = 0, largest = 0;
};

template <class F>
residual_stats stats_of(std::size_t n, F residual) {
  residual_stats s;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = residual(k);
    s.mean += r / double(n);
    s.rms += r * r / double(n);
    if (std::abs(r) > std::abs(s.largest)) s.largest = r;
  }
  s.rms = std::sqrt(s.rms);
  return s;
}

std::string num(double v) { return dipole::io::shortest(v); }
std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  namespace io = dipole::io;
  ::signal(SIGPIPE, SIG_IGN);
  const io::app_info info = calibrate_app_info();
  io::calibrate_options opt;
  std::vector<std::string> given;
  {
    const std::vector<io::flag> flags = io::calibrate_flags(opt);
    const io::parse_outcome parsed = io::parse_flags(argc, argv, flags, given);
    io::calibrate_options defaults;
    const int status = io::finish_parse(parsed, info, io::calibrate_flags(defaults));
    if (status >= 0) return status;
  }
  if (const std::string why = io::calibrate_options_error(given); !why.empty())
    return io::usage_error(info, why);

  std::string why;
  io::magnetometer_readings readings;
  if (!io::read_magnetometer_readings(opt.readings, readings, why))
    return io::usage_error(info, why);
  const std::size_t n = readings.times.size();
  if (n < dipole::calibration_unknowns + 1)
    return io::usage_error(info, opt.readings + ": " + std::to_string(n) +
                                     " readings; allowed: at least " +
                                     std::to_string(dipole::calibration_unknowns + 1) +
                                     " (9 unknowns, and the centring takes one)");

  io::orbit_source orbit;
  bool read_ok = true;
  if (!opt.tle.gp_path.empty() || !opt.tle.path.empty()) {
    io::tle_source tle;
    read_ok = opt.tle.gp_path.empty()
                  ? io::read_tle_file(opt.tle.path, opt.tle.norad_given, opt.tle.norad, tle, why)
                  : io::read_gp_source(opt.tle.gp_path, opt.tle, tle, why);
    if (read_ok) {
      orbit.name = tle.path + " (catalogue number " + io::catalog_text(tle.gp.catalog_number) + ")";
      orbit.sgp4.emplace(io::tle_propagator(tle));
      orbit.tle = std::move(tle);
    }
  } else {
    read_ok = opt.oem.empty()
                  ? io::read_csv_ephemeris(opt.ephemeris, opt.ephemeris_frame, orbit.eph, why)
                  : io::read_oem(opt.oem, orbit.eph, why);
    orbit.name = orbit.eph.path;
  }
  if (!read_ok) return io::usage_error(info, why);

  // The model's |B| at every reading's time, each checked before any output.
  std::unique_ptr<dipole::igrf_series<double>> series;
  std::optional<dipole::trajectory_igrf_model<double>> igrf;
  std::optional<dipole::trajectory_wmm_model<double>> wmm;
  const dipole::trajectory_dipole_model<double> dipole_model;
  if (io::uses_series(opt.model)) {
    series = std::make_unique<dipole::igrf_series<double>>(io::set_of(opt.model).max_degree,
                                                           io::set_of(opt.model));
    if (opt.model == io::model_kind::igrf) igrf.emplace(*series);
    if (opt.model == io::model_kind::wmm) wmm.emplace(*series);
  }
  std::vector<double> B(n);
  for (std::size_t k = 0; k < n; ++k) {
    dipole::Vector3<double> r, v;
    dipole::state_frame frame{};
    const std::string where = opt.readings + ":" + std::to_string(readings.lines[k]) + ": ";
    if (!io::orbit_state_at(orbit, readings.times[k], r, v, frame, why))
      return io::usage_error(info, where + why + "; allowed: readings within the orbit");
    const dipole::tai_seconds at = dipole::split(readings.times[k]);
    const dipole::tai_instant& jd = readings.times[k];
    const dipole::earth_orientation_inputs eo{};
    const dipole::trajectory_field_sample<double> f =
        igrf  ? dipole::field_along_trajectory<double>(*igrf, jd, r, v, frame,
                                                      dipole::field_frame::gcrf, false, eo)
        : wmm ? dipole::field_along_trajectory<double>(*wmm, jd, r, v, frame,
                                                       dipole::field_frame::gcrf, false, eo)
              : dipole::field_along_trajectory<double>(dipole_model, jd, r, v, frame,
                                                       dipole::field_frame::gcrf, false, eo);
    if (!f.ok())
      return io::usage_error(info, where + "no model field at " + io::utc_text_us(at) + " (" +
                                       io::name_of(io::track_model_names, opt.model) +
                                       "): " + dipole::to_string(f.error.problem) +
                                       "; allowed: times within the model's validity");
    B[k] = f.B_T.norm();
  }

  dipole::twostep_options<double> topt;
  topt.noise_sigma_T = opt.noise_sigma_T;
  const dipole::calibration_result<double> cal = dipole::calibrate_twostep(
      dipole::calibration_readings<double>{readings.m_S_T.data(), B.data(), n}, topt);
  if (!cal.ok())
    return io::usage_error(info, opt.readings + ": " + dipole::message(cal.error).text +
                                     "; allowed: readings over which the field turns through "
                                     "enough directions in sensor axes");
  const dipole::magnetometer_calibration<double>& c = cal.value;
  auto m_of = [&](std::size_t k) {
    return dipole::Vector3<double>(readings.m_S_T[3 * k], readings.m_S_T[3 * k + 1],
                                   readings.m_S_T[3 * k + 2]);
  };
  const residual_stats before =
      stats_of(n, [&](std::size_t k) { return (m_of(k).norm() - B[k]) * 1e9; });
  const residual_stats after =
      stats_of(n, [&](std::size_t k) { return (c.corrected_T(m_of(k)).norm() - B[k]) * 1e9; });
  const Eigen::Matrix<double, 9, 1> sd = c.standard_deviations();
  const bool poor = c.reciprocal_condition < poor_observability;
  const char* axes[3] = {"x", "y", "z"};
  const int D_index[3][3] = {{3, 6, 7}, {6, 4, 8}, {7, 8, 5}};

  std::string out;
  if (opt.json) {
    out += "{\"readings\": " + std::to_string(n) + ", \"model\": \"" +
           io::name_of(io::track_model_names, opt.model) +
           "\", \"noise_sigma_T\": " + num(c.noise_sigma_T) +
           ", \"noise_estimated\": " + (opt.noise_sigma_T ? "false" : "true") +
           ",\n \"bias_S_T\": [" + num(c.bias_T[0]) + ", " + num(c.bias_T[1]) + ", " +
           num(c.bias_T[2]) + "], \"bias_S_sd_T\": [" + num(sd[0]) + ", " + num(sd[1]) + ", " +
           num(sd[2]) + "],\n \"D\": [";
    for (int i = 0; i < 3; ++i)
      out += std::string(i ? ", " : "") + "[" + num(c.D(i, 0)) + ", " + num(c.D(i, 1)) + ", " +
             num(c.D(i, 2)) + "]";
    out += "], \"D_sd\": [";
    for (int i = 0; i < 3; ++i)
      out += std::string(i ? ", " : "") + "[" + num(sd[D_index[i][0]]) + ", " +
             num(sd[D_index[i][1]]) + ", " + num(sd[D_index[i][2]]) + "]";
    auto stats = [](const residual_stats& s) {
      return "{\"mean\": " + num(s.mean) + ", \"rms\": " + num(s.rms) +
             ", \"largest\": " + num(s.largest) + "}";
    };
    out += "],\n \"residual_nT_before\": " + stats(before) +
           ", \"residual_nT_after\": " + stats(after) +
           ",\n \"reciprocal_condition\": " + num(c.reciprocal_condition) +
           ", \"poorly_observable\": " + (poor ? "true" : "false") + ", \"chi2\": " + num(c.chi2) +
           ", \"iterations\": " + std::to_string(c.iterations) + "}\n";
  } else {
    out += "readings: " + std::to_string(n) + " (model " +
           io::name_of(io::track_model_names, opt.model) + ")\n";
    out += "noise sigma: " + fixed(c.noise_sigma_T * 1e9, 3) + " nT per axis" +
           (opt.noise_sigma_T ? " (given)" : " (estimated from the residuals)") + "\n";
    out += "bias b_S [nT]:";
    for (int i = 0; i < 3; ++i)
      out += std::string("  ") + axes[i] + " " + fixed(c.bias_T[i] * 1e9, 3) + " +- " +
             fixed(sd[i] * 1e9, 3);
    out += "\nD [ppm] (+- sd):\n";
    for (int i = 0; i < 3; ++i) {
      out += " ";
      for (int j = 0; j < 3; ++j)
        out += "  " + fixed(c.D(i, j) * 1e6, 1) + " +- " + fixed(sd[D_index[i][j]] * 1e6, 1);
      out += "\n";
    }
    auto line = [](const char* what, const residual_stats& s) {
      return std::string(what) + ": mean " + fixed(s.mean, 3) + ", rms " + fixed(s.rms, 3) +
             ", largest " + fixed(s.largest, 3) + "\n";
    };
    out += line("|m| - |B| [nT], before", before);
    out += line("|(I + D)(m - b_S)| - |B| [nT], after", after);
    out += "reciprocal condition of the information: " + num(c.reciprocal_condition) + "\n";
  }
  if (poor)
    std::fprintf(stderr,
                 "%s: warning: the geometry is poorly observable (reciprocal condition %s of the "
                 "information, below 1e-4): the field turns little in sensor axes; the standard "
                 "deviations say which parameters it leaves loose\n",
                 program, num(c.reciprocal_condition).c_str());
  if (std::fputs(out.c_str(), stdout) < 0 || std::fflush(stdout) != 0) {
    std::fprintf(stderr, "%s: cannot write the output\n", program);
    return 1;
  }
  return 0;
}
