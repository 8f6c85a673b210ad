// libFuzzer target: dipole-calibrate's readings CSV reader (--readings FILE: a header naming
// utc,mx_S_T,my_S_T,mz_S_T, other columns ignored). Beyond not crashing: a refusal is one
// non-empty line naming the input; an accepted file holds three finite components per reading,
// strictly increasing times and lines, and every reading's line has the header's column count
// (checked by a count of its own here).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/readings_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dipole::io::magnetometer_readings r;
  std::string why;
  if (!dipole::io::parse_magnetometer_readings("in.csv", text, r, why)) {
    if (why.empty() || why.find('\n') != std::string::npos || why.rfind("in.csv:", 0) != 0)
      std::abort();
    return 0;
  }
  if (r.m_S_T.size() != 3 * r.times.size() || r.lines.size() != r.times.size()) std::abort();
  for (double v : r.m_S_T)
    if (!std::isfinite(v)) std::abort();
  for (std::size_t k = 1; k < r.times.size(); ++k) {
    if (!(dipole::seconds_between(r.times[k - 1], r.times[k]) > 0.0)) std::abort();
    if (!(r.lines[k] > r.lines[k - 1])) std::abort();
  }
  // the lines by a count of commas of their own: each reading's as the header's
  std::vector<std::string_view> lines;
  std::string_view rest = text;
  while (true) {
    const std::size_t nl = rest.find('\n');
    lines.push_back(rest.substr(0, nl));
    if (nl == std::string_view::npos) break;
    rest = rest.substr(nl + 1);
  }
  std::size_t header = 0;
  while (header < lines.size() &&
         lines[header].find_first_not_of(" \t\r") == std::string_view::npos)
    ++header;
  if (header >= lines.size()) std::abort();  // accepted without a header
  auto commas = [](std::string_view s) {
    std::size_t n = 0;
    for (char c : s) n += c == ',';
    return n;
  };
  for (std::size_t line : r.lines)
    if (line < 1 || line > lines.size() || commas(lines[line - 1]) != commas(lines[header]))
      std::abort();
  return 0;
}
