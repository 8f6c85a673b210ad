#pragma once
// The dipole-csv command line: a table of flags, each parsed strictly and range-checked, and
// the parameters they give. Separate from main() so tests and the fuzzer can drive it.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/dipole.hpp"
#include "strict_number.hpp"

namespace dipole::app {

/// Everything dipole-csv takes from its command line. Unset optionals take the value that
/// --n implies (the report's case).
struct csv_options {
  std::int64_t n = constants::report_default_n;
  std::optional<double> inclination_deg, r0_km, altitude_km, tilt_deg, moment_Wbm, mu_m3_s2,
      earth_rate_rad_s;
  double dt_s = double(constants::report_dt_s);
  std::int64_t samples = constants::report_samples;
  double t0_s = 0;
  std::int64_t threads = 1;
  std::string output;  ///< empty: standard output
};

enum class parse_status { run, help, version, error };

struct parse_outcome {
  parse_status status = parse_status::run;
  std::string message;  ///< one line, for parse_status::error
};

/// Limits stated in --help and in every range message.
inline constexpr std::int64_t max_samples = 10'000'000'000;  // 1e10 rows, ~700 GB of CSV
inline constexpr double max_abs_time_s = 1e9;  // ~32 years; the phase error grows with |t|
inline constexpr double earth_radius_km = double(constants::report_earth_radius_m / 1000.0L);
inline constexpr double earth_radius_m = double(constants::report_earth_radius_m);

namespace detail {

enum class bound { open, closed };

struct real_flag {
  const char* name;
  const char* unit;
  double lo, hi;
  bound lo_kind, hi_kind;
  double* plain;               // set when the flag has a default
  std::optional<double>* opt;  // set when unset means "from --n"
};

struct int_flag {
  const char* name;
  const char* unit;
  std::int64_t lo, hi;
  std::int64_t* dst;
};

inline std::string range_text(const real_flag& f) {
  return shortest(f.lo) + (f.lo_kind == bound::open ? " < X " : " <= X ") +
         (f.hi_kind == bound::open ? "< " : "<= ") + shortest(f.hi) + " (" + f.unit + ")";
}
inline std::string range_text(const int_flag& f) {
  return "an integer " + std::to_string(f.lo) + " <= N <= " + std::to_string(f.hi) + " (" + f.unit +
         ")";
}
inline bool in_range(const real_flag& f, double v) {
  const bool lo_ok = f.lo_kind == bound::open ? v > f.lo : v >= f.lo;
  const bool hi_ok = f.hi_kind == bound::open ? v < f.hi : v <= f.hi;
  return lo_ok && hi_ok;
}

}  // namespace detail

/// Parses argv into `opt`. Accepts "--flag value" and "--flag=value". Every error is one line
/// that names the flag and what is allowed.
inline parse_outcome parse_csv_args(int argc, const char* const* argv, csv_options& opt) {
  using detail::bound;
  using detail::int_flag;
  using detail::real_flag;
  std::vector<real_flag> reals = {
      {"--inclination-deg", "degrees", 0, 180, bound::closed, bound::closed, nullptr,
       &opt.inclination_deg},
      {"--r0-km", "km from the Earth's centre", earth_radius_km, 1e7, bound::open, bound::closed,
       nullptr, &opt.r0_km},
      {"--altitude-km", "km above 6378.14 km", 0, 1e7, bound::open, bound::closed, nullptr,
       &opt.altitude_km},
      {"--tilt-deg", "degrees", 0, 180, bound::closed, bound::closed, nullptr, &opt.tilt_deg},
      {"--moment", "Wb m", 0, 1e25, bound::open, bound::closed, nullptr, &opt.moment_Wbm},
      {"--mu", "m^3/s^2", 0, 1e25, bound::open, bound::closed, nullptr, &opt.mu_m3_s2},
      {"--earth-rate", "rad/s", -1, 1, bound::closed, bound::closed, nullptr,
       &opt.earth_rate_rad_s},
      {"--dt", "seconds", 0, 1e6, bound::open, bound::closed, &opt.dt_s, nullptr},
      {"--t0", "seconds", -max_abs_time_s, max_abs_time_s, bound::closed, bound::closed, &opt.t0_s,
       nullptr},
  };
  std::vector<int_flag> ints = {
      {"--n", "the report's student number", report_min_n, report_max_n, &opt.n},
      {"--samples", "rows", 1, max_samples, &opt.samples},
      {"--threads", "formatting threads", 1, 64, &opt.threads},
  };
  std::vector<std::string> seen;
  auto error = [](std::string text) { return parse_outcome{parse_status::error, std::move(text)}; };

  for (int k = 1; k < argc; ++k) {
    const std::string_view arg = argv[k] ? argv[k] : "";
    if (arg == "--help" || arg == "-h") return {parse_status::help, {}};
    if (arg == "--version") return {parse_status::version, {}};

    std::string_view name = arg;
    std::optional<std::string_view> value;
    if (arg.size() > 2 && arg.substr(0, 2) == "--") {
      const auto eq = arg.find('=');
      if (eq != std::string_view::npos) {
        name = arg.substr(0, eq);
        value = arg.substr(eq + 1);
      }
    } else if (arg != "-o") {
      return error("unexpected argument '" + printable(arg) + "'; see --help");
    }
    if (name == "-o") name = "--output";

    const real_flag* rf = nullptr;
    const int_flag* itf = nullptr;
    for (const auto& f : reals)
      if (name == f.name) rf = &f;
    for (const auto& f : ints)
      if (name == f.name) itf = &f;
    if (!rf && !itf && name != "--output")
      return error("unknown option '" + printable(name) + "'; see --help");

    const std::string flag(name);
    const std::string allowed = rf    ? detail::range_text(*rf)
                                : itf ? detail::range_text(*itf)
                                      : std::string("a file path, or - for standard output");
    for (const auto& s : seen)
      if (s == flag) return error(flag + " is given twice; allowed: once");
    seen.push_back(flag);
    if (!value) {
      if (k + 1 >= argc || !argv[k + 1]) return error(flag + " needs a value; allowed: " + allowed);
      value = std::string_view(argv[++k]);
    }
    const std::string shown = printable(*value);

    if (rf) {
      double v = 0;
      if (!parse_finite_double(*value, v))
        return error(flag + ": '" + shown + "' is not a finite number; allowed: " + allowed);
      if (!detail::in_range(*rf, v))
        return error(flag + ": " + shown + " is out of range; allowed: " + allowed);
      if (rf->plain)
        *rf->plain = v;
      else
        *rf->opt = v;
    } else if (itf) {
      std::int64_t v = 0;
      if (!parse_integer(*value, v))
        return error(flag + ": '" + shown + "' is not an integer; allowed: " + allowed);
      if (v < itf->lo || v > itf->hi)
        return error(flag + ": " + shown + " is out of range; allowed: " + allowed);
      *itf->dst = v;
    } else {
      if (value->empty()) return error(flag + " needs a non-empty value; allowed: " + allowed);
      opt.output = std::string(*value);
    }
  }
  if (opt.r0_km && opt.altitude_km)
    return error("--r0-km and --altitude-km both set the orbit radius; allowed: one of them");
  const double t_end = opt.t0_s + double(opt.samples - 1) * opt.dt_s;
  if (!(std::abs(t_end) <= max_abs_time_s))
    return error("--t0, --dt, --samples: the last time t0 + (N-1) dt = " + shortest(t_end) +
                 " s is out of range; allowed: |t| <= " + shortest(max_abs_time_s) + " s");
  return {};
}

/// The model parameters the options describe: the report's case n, overridden flag by flag.
/// Returns false with a one-line reason if the combination is invalid.
inline bool build_params(const csv_options& opt, orbit_params<double>& p, std::string& error) {
  p = report_case<double>(int(opt.n));
  if (opt.inclination_deg) p.inclination_rad = deg_to_rad<double>(*opt.inclination_deg);
  if (opt.r0_km) p.radius_m = *opt.r0_km * 1000.0;
  // In metres, so that whole-metre altitudes give exact radii (6378140 + 540000).
  if (opt.altitude_km) p.radius_m = earth_radius_m + *opt.altitude_km * 1000.0;
  if (opt.tilt_deg) p.tilt_rad = deg_to_rad<double>(*opt.tilt_deg);
  if (opt.moment_Wbm) p.moment_Wbm = *opt.moment_Wbm;
  if (opt.mu_m3_s2) p.mu_m3_s2 = *opt.mu_m3_s2;
  if (opt.earth_rate_rad_s) p.earth_rate_rad_s = *opt.earth_rate_rad_s;
  const param_error e = validate(p);
  if (e) {
    error = std::string("the parameters are invalid: ") + to_string(e.field) + " " +
            to_string(e.problem);
    return false;
  }
  return true;
}

}  // namespace dipole::app
