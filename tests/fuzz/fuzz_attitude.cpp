// libFuzzer target: dipole-track's attitude CSV reader (--attitude FILE: utc,qw,qx,qy,qz), fed
// the input as a file through sensor_setup::configure, as the tool calls it. Beyond not
// crashing: a refusal is one non-empty line; an accepted file is checked against its contract
// by a parse of its own here (strtod, not the reader's parser): the exact header, every row
// five fields, times strictly increasing, every quaternion finite with norm 1 within 1e-6;
// and the span the reader then enforces is the first to the last sample's time, no more.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/sensor_columns.hpp"
#include "ephemeris_text.hpp"

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

double number_of(std::string_view text) {
  const std::string s(trim(text));
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) std::abort();
  return v;
}

/// The accepted file's sample times [s since the origin], checked against the contract.
std::vector<double> sample_times(const std::string& text, const dipole::io::tai_instant& origin) {
  std::vector<std::string_view> lines;
  std::string_view rest = text;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    lines.push_back(rest.substr(0, nl));
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
  }
  if (lines.empty() || trim(lines[0]) != "utc,qw,qx,qy,qz") std::abort();
  std::vector<double> times;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::string_view line = trim(lines[k]);
    if (line.empty()) continue;
    std::vector<std::string_view> f;
    std::size_t b = 0;
    for (std::size_t i = 0; i <= line.size(); ++i)
      if (i == line.size() || line[i] == ',') f.push_back(line.substr(b, i - b)), b = i + 1;
    if (f.size() != 5) std::abort();
    dipole::io::tai_instant at;
    std::string why;
    if (!dipole::io::parse_time(trim(f[0]), dipole::io::time_scale::utc, true, false, at, why))
      std::abort();
    const double q[4] = {number_of(f[1]), number_of(f[2]), number_of(f[3]), number_of(f[4])};
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    // The reader's norm (Eigen's, scaled) and this one differ by a few ulps: 1e-6 + 1e-12.
    if (!(std::fabs(norm - 1.0) <= 1e-6 + 1e-12)) std::abort();
    const double t = dipole::seconds_between(origin, at);
    if (!times.empty() && !(t > times.back())) std::abort();
    times.push_back(t);
  }
  if (times.size() < 2) std::abort();
  return times;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/dipole-fuzz-attitude-" + std::to_string(getpid());
  dipole::fuzz::write_file(path, data, size);
  dipole::io::ephemeris eph;  // the times count from its origin, 2025-03-01T00:00:00 UTC
  std::string why;
  if (!dipole::io::parse_time("2025-03-01T00:00:00Z", dipole::io::time_scale::utc, true, false,
                              eph.origin, why))
    std::abort();
  dipole::io::sensor_options o;
  o.attitude_file = path;
  dipole::io::sensor_setup setup;
  const bool ok = setup.configure(o, {"--attitude"}, std::nullopt, eph, why);
  if (!ok) {
    if (why.empty() || why.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  if (!setup.has_attitude()) std::abort();
  const std::vector<double> t =
      sample_times(std::string(reinterpret_cast<const char*>(data), size), eph.origin);
  auto inside = [&](double at) {
    std::string span_why;
    const bool in = setup.check_span(
        1, [&](std::int64_t) { return at; }, eph, span_why);
    if (!in && (span_why.empty() || span_why.find('\n') != std::string::npos)) std::abort();
    return in;
  };
  const double lo = t.front(), hi = t.back();
  if (!inside(lo) || !inside(hi) || !inside(lo + 0.5 * (hi - lo))) std::abort();
  const double below = lo - std::fmax(1e-6, std::fabs(lo) * 1e-12);
  const double above = hi + std::fmax(1e-6, std::fabs(hi) * 1e-12);
  if (inside(below) || inside(above)) std::abort();
  return 0;
}
