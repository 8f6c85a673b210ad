// dipole-mag-samples: N consecutive samples of dipole::magnetometer<double> on a constant field,
// written as raw binary64 (native byte order), row-major N x 3 (mx, my, mz per sample) [T], for
// a statistics script (bench/mag_vs_basilisk.py). Not a test and not a timing: a data source.
//
// usage: dipole-mag-samples --samples N --out FILE [--noise-density T_PER_RTHZ] [--rate-Hz F]
//          [--bias-T X,Y,Z] [--drift SIGMA_T,TAU_S] [--lsb-T L] [--range-T R]
//          [--scale S] [--field-T X,Y,Z] [--seed S] [--first-sample K]
// Bad input: one line naming the flag and what is allowed, exit 2, no file written.
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/strict_number.hpp"
#include "dipole/magnetometer.hpp"

namespace {

struct options {
  dipole::magnetometer_params<double> params;
  dipole::Vector3<double> field_T = dipole::Vector3<double>::Zero();
  std::int64_t samples = -1;
  std::int64_t first_sample = 0;
  std::string out;
};

int fail(const std::string& line) {
  std::fprintf(stderr, "dipole-mag-samples: %s\n", line.c_str());
  return 2;
}

// Splits "a,b,c" into exactly n finite doubles.
bool parse_list(std::string_view text, std::size_t n, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t comma = text.find(',');
    const bool last = i + 1 == n;
    if (last != (comma == std::string_view::npos)) return false;
    const std::string_view item = last ? text : text.substr(0, comma);
    if (!dipole::io::parse_finite_double(item, out[i])) return false;
    if (!last) text.remove_prefix(comma + 1);
  }
  return true;
}

// Returns "" or the one-line error.
std::string parse(int argc, char** argv, options& o) {
  using dipole::io::parse_finite_double;
  using dipole::io::parse_integer;
  using dipole::io::printable;
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (i + 1 >= argc) return "flag " + printable(flag) + " needs a value";
    const std::string_view v = argv[++i];
    const std::string bad = "bad value '" + printable(v) + "' for " + std::string(flag) + ": ";
    double d = 0;
    double xyz[3] = {0, 0, 0};
    std::int64_t n = 0;
    if (flag == "--samples") {
      if (!parse_integer(v, n) || n < 1 || n > (std::int64_t{1} << 28))
        return bad + "allowed: an integer 1 <= N <= 2^28";
      o.samples = n;
    } else if (flag == "--first-sample") {
      if (!parse_integer(v, n) || n < 0) return bad + "allowed: an integer >= 0";
      o.first_sample = n;
    } else if (flag == "--seed") {
      if (!parse_integer(v, n) || n < 0) return bad + "allowed: an integer >= 0";
      o.params.seed = static_cast<std::uint64_t>(n);
    } else if (flag == "--out") {
      if (v.empty()) return bad + "allowed: a file name";
      o.out = std::string(v);
    } else if (flag == "--noise-density") {
      if (!parse_finite_double(v, d) || d < 0) return bad + "allowed: D >= 0 (T/sqrt(Hz))";
      o.params.noise_density_T_rtHz = d;
    } else if (flag == "--rate-Hz") {
      if (!parse_finite_double(v, d) || !(d > 0)) return bad + "allowed: f_s > 0 (Hz)";
      o.params.sample_rate_Hz = d;
    } else if (flag == "--lsb-T") {
      if (!parse_finite_double(v, d) || !(d > 0)) return bad + "allowed: LSB > 0 (T)";
      o.params.lsb_T = d;
    } else if (flag == "--range-T") {
      if (!parse_finite_double(v, d) || !(d > 0)) return bad + "allowed: range > 0 (T)";
      o.params.range_T = d;
    } else if (flag == "--scale") {
      if (!parse_finite_double(v, d)) return bad + "allowed: a finite number (M = scale I)";
      o.params.matrix = d * dipole::Matrix3<double>::Identity();
    } else if (flag == "--bias-T") {
      if (!parse_list(v, 3, xyz)) return bad + "allowed: three finite numbers X,Y,Z (T)";
      o.params.bias_T = {xyz[0], xyz[1], xyz[2]};
    } else if (flag == "--field-T") {
      if (!parse_list(v, 3, xyz)) return bad + "allowed: three finite numbers X,Y,Z (T)";
      o.field_T = {xyz[0], xyz[1], xyz[2]};
    } else if (flag == "--drift") {
      if (!parse_list(v, 2, xyz) || xyz[0] < 0 || !(xyz[1] > 0))
        return bad + "allowed: SIGMA_T,TAU_S with SIGMA_T >= 0 (T) and TAU_S > 0 (s)";
      o.params.drift_sigma_T = xyz[0];
      o.params.drift_tau_s = xyz[1];
    } else {
      return "unknown flag '" + printable(flag) + "' (see the usage in bench/mag_samples.cpp)";
    }
  }
  if (o.samples < 0) return "--samples N is required";
  if (o.out.empty()) return "--out FILE is required";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  options o;
  const std::string error = parse(argc, argv, o);
  if (!error.empty()) return fail(error);
  const auto built = dipole::make_magnetometer<double>(o.params);
  if (!built.ok()) {
    return fail(std::string("the sensor's ") + to_string(built.error.field) + " " +
                to_string(built.error.problem));
  }
  const auto n = static_cast<std::size_t>(o.samples);
  std::vector<double> data(3 * n);
  dipole::magnetometer_run<double> run(built.value, static_cast<std::uint64_t>(o.first_sample));
  for (std::size_t k = 0; k < n; ++k) {
    const dipole::Vector3<double> m = run.next(o.field_T);
    for (std::size_t a = 0; a < 3; ++a) data[3 * k + a] = m[static_cast<Eigen::Index>(a)];
  }
  // Written to FILE.part and renamed, so that a failed write leaves no half-written FILE.
  const std::string part = o.out + ".part";
  std::FILE* f = std::fopen(part.c_str(), "wb");
  if (f == nullptr) return fail("cannot open " + part + ": " + std::strerror(errno));
  const bool written = std::fwrite(data.data(), sizeof(double), data.size(), f) == data.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed || std::rename(part.c_str(), o.out.c_str()) != 0) {
    std::remove(part.c_str());
    return fail("cannot write " + o.out);
  }
  return 0;
}
