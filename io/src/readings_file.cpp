// The definitions of readings_file.hpp's functions, compiled once into dipole::io.
#include "dipole/io/readings_file.hpp"

namespace dipole::io {

bool parse_magnetometer_readings(const std::string& path, std::string_view text,
                                 magnetometer_readings& out, std::string& why) {
  out = magnetometer_readings{};
  out.path = path;
  auto fail = [&](std::size_t line_no, const std::string& what) {
    why = path + ":" + std::to_string(line_no) + ": " + what;
    return false;
  };
  std::size_t column[4] = {0, 0, 0, 0};
  std::size_t columns = 0;
  std::size_t line_no = 0;
  bool header = true;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view raw = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++line_no;
    const std::string_view line = detail::trim(raw);
    if (line.empty()) continue;
    const std::vector<std::string_view> f = detail::split(line, ',');
    if (header) {
      header = false;
      columns = f.size();
      for (int c = 0; c < 4; ++c) {
        std::size_t found = columns;
        for (std::size_t k = 0; k < columns; ++k) {
          if (f[k] != readings_columns[c]) continue;
          if (found != columns)
            return fail(line_no, std::string("the column ") + readings_columns[c] +
                                     " appears twice; allowed: once");
          found = k;
        }
        if (found == columns)
          return fail(line_no, std::string("the header has no column ") + readings_columns[c] +
                                   "; allowed: a header naming utc,mx_S_T,my_S_T,mz_S_T (other "
                                   "columns ignored)");
        column[c] = found;
      }
      continue;
    }
    if (f.size() != columns)
      return fail(line_no, "has " + std::to_string(f.size()) +
                               " columns; allowed: " + std::to_string(columns) + ", as the header");
    tai_instant at;
    std::string t_why;
    if (!parse_time(f[column[0]], time_scale::utc, true, false, at, t_why))
      return fail(line_no, "utc: " + t_why);
    if (!out.times.empty() && !(seconds_between(out.times.back(), at) > 0.0))
      return fail(line_no, "utc " + printable(f[column[0]]) +
                               " is not after the previous reading's; allowed: strictly "
                               "increasing times");
    double v[3];
    for (int c = 0; c < 3; ++c)
      if (!parse_finite_double(f[column[c + 1]], v[c]))
        return fail(line_no, std::string(readings_columns[c + 1]) + " '" +
                                 printable(f[column[c + 1]]) +
                                 "' is not a finite number; allowed: a finite decimal number");
    out.times.push_back(at);
    out.m_S_T.insert(out.m_S_T.end(), {v[0], v[1], v[2]});
    out.lines.push_back(line_no);
  }
  if (header) return fail(1, "is empty; allowed: a header naming utc,mx_S_T,my_S_T,mz_S_T");
  return true;
}

bool read_magnetometer_readings(const std::string& path, magnetometer_readings& out,
                                std::string& why) {
  std::string text;
  if (!read_text_file(path, text, why)) return false;
  return parse_magnetometer_readings(path, text, out, why);
}

}  // namespace dipole::io
