// The definitions of sh_coefficient_file.hpp's functions, compiled once into dipole::io.
#include "dipole/io/sh_coefficient_file.hpp"

namespace dipole::io {

namespace sh_file_detail {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r')) ++k;
    const std::size_t start = k;
    while (k < line.size() && line[k] != ' ' && line[k] != '\t' && line[k] != '\r') ++k;
    if (k > start) out.push_back(line.substr(start, k - start));
  }
  return out;
}

bool plain_decimal(std::string_view t) noexcept {
  std::size_t k = 0;
  if (k < t.size() && t[k] == '-') ++k;
  const std::size_t int_start = k;
  while (k < t.size() && std::isdigit(static_cast<unsigned char>(t[k]))) ++k;
  if (k == int_start) return false;
  if (k < t.size() && t[k] == '.') {
    ++k;
    const std::size_t frac_start = k;
    while (k < t.size() && std::isdigit(static_cast<unsigned char>(t[k]))) ++k;
    if (k == frac_start) return false;
  }
  return k == t.size() && t.size() <= 40;
}

bool decimal_value(std::string_view t, long double& out) {
  if (!plain_decimal(t)) return false;
  const std::string s(t);
  out = std::strtold(s.c_str(), nullptr);
  return true;
}

bool small_integer(std::string_view t, int& out) noexcept {
  if (t.empty() || t.size() > 3) return false;
  int v = 0;
  for (const char c : t) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    v = 10 * v + (c - '0');
  }
  out = v;
  return true;
}

bool first_reading(std::vector<char>& seen, int n, int m, bool is_h) {
  const std::size_t i = 2 * static_cast<std::size_t>(dipole::detail::tri(n, m)) + (is_h ? 1U : 0U);
  if (seen.size() <= i) seen.resize(2 * static_cast<std::size_t>(dipole::detail::tri(n + 1, 0)), 0);
  if (seen[i]) return false;
  seen[i] = 1;
  return true;
}

bool append_values(const std::vector<std::string_view>& f, std::size_t first, int count,
                   const std::string& where, rows& r, std::string& why) {
  for (std::size_t c = first; c < first + static_cast<std::size_t>(count); ++c) {
    long double v = 0;
    if (!decimal_value(f[c], v)) {
      why = where + "column " + std::to_string(c + 1) + " '" + printable(f[c]) +
            "' is not a number; allowed: a decimal such as -29350.0";
      return false;
    }
    r.values.push_back(v);
  }
  return true;
}

void add_row(rows& r, char kind, int n, int m, int line) {
  r.kind.push_back(kind);
  r.degree.push_back(static_cast<unsigned char>(n));
  r.order.push_back(static_cast<unsigned char>(m));
  r.line_of.push_back(line);
}

bool complete(const rows& r, int N, const std::string& file, int last_line, std::string& why) {
  std::vector<char> seen(2 * static_cast<std::size_t>(dipole::detail::tri(N + 1, 0)), 0);
  for (std::size_t k = 0; k < r.kind.size(); ++k)
    seen[2 * static_cast<std::size_t>(dipole::detail::tri(r.degree[k], r.order[k])) +
         (r.kind[k] == 'h' ? 1U : 0U)] = 1;
  for (int n = 1; n <= N; ++n)
    for (int m = 0; m <= n; ++m)
      for (const char kind : {'g', 'h'}) {
        if (kind == 'h' && m == 0) continue;
        if (!seen[2 * static_cast<std::size_t>(dipole::detail::tri(n, m)) +
                  (kind == 'h' ? 1U : 0U)]) {
          why = at(file, last_line) + "no " + std::string(1, kind) + " coefficient for n " +
                std::to_string(n) + ", m " + std::to_string(m) +
                "; allowed: every (n, m) up to the highest degree " + std::to_string(N);
          return false;
        }
      }
  return true;
}

bool make_table(const rows& r, igrf_coefficient_set set, const std::string& file,
                sh_coefficient_table& out, std::string& why) {
  set.num_rows = static_cast<int>(r.kind.size());
  set.kind = r.kind.data();
  set.degree = r.degree.data();
  set.order = r.order.data();
  set.values_nT = r.values.data();
  sh_table_result t = make_sh_coefficient_table(set);
  if (!t.ok()) {  // the reader's own checks come first; this is the core's last word
    why = file +
          (t.error.row >= 0
               ? " line " + std::to_string(r.line_of[static_cast<std::size_t>(t.error.row)])
               : std::string()) +
          ": " + to_string(t.error.problem);
    return false;
  }
  out = std::move(t.value);
  return true;
}

std::string set_name_of(std::string_view display) {
  std::string out;
  for (const char c : display)
    if (std::isalnum(static_cast<unsigned char>(c)))
      out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  return out.empty() ? std::string("model") : out;
}

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (k < text.size()) {
    const std::size_t e = text.find('\n', k);
    const std::size_t end = e == std::string_view::npos ? text.size() : e;
    out.push_back(text.substr(k, end - k));
    k = end + 1;
  }
  return out;
}

bool nines(std::string_view line) {
  const auto f = split(line);
  if (f.size() != 1) return false;
  for (const char c : f[0])
    if (c != '9') return false;
  return f[0].size() >= 4;
}

}  // namespace sh_file_detail

}  // namespace dipole::io

namespace dipole::io {

bool read_wmm_cof_text(std::string_view text, const std::string& file, sh_coefficient_table& out,
                       std::string& why) {
  namespace d = sh_file_detail;
  const std::vector<std::string_view> lines = d::lines_of(text);
  std::size_t k = 0;
  while (k < lines.size() && d::blank(lines[k])) ++k;
  if (k == lines.size()) {
    why = file +
          ": empty; allowed: a WMM coefficient file (header `epoch name date`, rows "
          "`n m g h dg dh`, lines of 9s)";
    return false;
  }
  const int header_line = static_cast<int>(k) + 1;
  const auto header = d::split(lines[k]);
  long double epoch = 0;
  if (header.size() < 2 || !d::decimal_value(header[0], epoch)) {
    why = d::at(file, header_line) + "header '" + printable(lines[k]) +
          "'; allowed: `epoch model-name release-date`, e.g. `2025.0 WMM-2025 11/13/2024`";
    return false;
  }
  if (!(epoch >= 1000.0L && epoch <= 3000.0L) ||
      epoch != static_cast<long double>(static_cast<int>(epoch))) {
    why = d::at(file, header_line) + "epoch '" + printable(header[0]) +
          "'; allowed: a whole year in [1000, 3000]";
    return false;
  }
  // NOAA's reports name the model "WMM2025", its file "WMM-2025": the report's name, so that
  // a built-in set's file states the built-in name ("WMMHR-2025" -> "WMMHR2025").
  std::string display;
  for (std::size_t c = 0; c < header[1].size(); ++c)
    if (!(header[1][c] == '-' && c > 0 && c + 1 < header[1].size() &&
          std::isalpha(static_cast<unsigned char>(header[1][c - 1])) &&
          std::isdigit(static_cast<unsigned char>(header[1][c + 1]))))
      display.push_back(header[1][c]);
  const std::string name = d::set_name_of(display);
  d::rows r;
  std::vector<char> seen;  // first_reading's marks
  int N = 0;
  bool ended = false;
  int last_line = header_line;
  for (++k; k < lines.size(); ++k) {
    const int line = static_cast<int>(k) + 1;
    if (d::blank(lines[k])) continue;
    if (d::nines(lines[k])) {
      ended = true;
      last_line = line;
      continue;
    }
    if (ended) {
      why = d::at(file, line) + "'" + printable(lines[k]) +
            "' after the end lines of 9s; allowed: nothing more";
      return false;
    }
    const auto f = d::split(lines[k]);
    if (f.size() != 6) {
      why = d::at(file, line) + std::to_string(f.size()) + " fields in '" + printable(lines[k]) +
            "'; allowed: 6, `n m g h dg/dt dh/dt`";
      return false;
    }
    int n = 0, m = 0;
    if (!d::small_integer(f[0], n) || n < 1 || n > sh_max_degree<double>) {
      why = d::at(file, line) + "degree n '" + printable(f[0]) + "'; allowed: 1 to " +
            std::to_string(sh_max_degree<double>);
      return false;
    }
    if (!d::small_integer(f[1], m) || m > n) {
      why = d::at(file, line) + "order m '" + printable(f[1]) +
            "'; allowed: 0 to n = " + std::to_string(n);
      return false;
    }
    if (!d::first_reading(seen, n, m, false)) {  // a row holds both g and h of (n, m)
      why = d::at(file, line) + "n " + std::to_string(n) + ", m " + std::to_string(m) +
            " a second time; allowed: each (n, m) once";
      return false;
    }
    long double v[4];
    static const char* const what[4] = {"g", "h", "dg/dt", "dh/dt"};
    for (int c = 0; c < 4; ++c)
      if (!d::decimal_value(f[std::size_t(2) + static_cast<std::size_t>(c)], v[c])) {
        why = d::at(file, line) + what[c] + " '" +
              printable(f[std::size_t(2) + static_cast<std::size_t>(c)]) +
              "' is not a number; allowed: a decimal such as -29351.8";
        return false;
      }
    if (m == 0 && (v[1] != 0.0L || v[3] != 0.0L)) {
      why = d::at(file, line) + "h or dh/dt nonzero for m = 0; allowed: 0 (h_n0 does not exist)";
      return false;
    }
    if (n > N) N = n;
    const auto add = [&](char kind, long double value, long double rate) {
      r.values.push_back(value);
      r.values.push_back(rate);
      d::add_row(r, kind, n, m, line);
    };
    add('g', v[0], v[2]);
    if (m > 0) add('h', v[1], v[3]);
    last_line = line;
  }
  if (r.kind.empty()) {
    why = file + ": no coefficient rows; allowed: rows `n m g h dg/dt dh/dt`";
    return false;
  }
  if (!ended) {
    why = d::at(file, last_line) +
          "the file ends without its end line of 9s; allowed: a "
          "truncated file is refused";
    return false;
  }
  if (!d::complete(r, N, file, last_line, why)) return false;
  const int year = static_cast<int>(epoch);
  igrf_coefficient_set set{};
  set.name = name.c_str();
  set.display_name = display.c_str();
  set.max_degree = N;
  set.num_epochs = 1;
  set.first_epoch_year = year;
  set.epoch_step_years = 0;
  set.reference_radius_m = 6371200.0L;  // the WMM's a (NOAA's report; the file does not say)
  set.valid_until_year = static_cast<double>(year + 5);
  set.warn_after_year = static_cast<double>(year + 5);
  set.default_epoch_year = static_cast<double>(year);
  return d::make_table(r, set, file, out, why);
}

bool read_igrf_table_text(std::string_view text, const std::string& file, sh_coefficient_table& out,
                          std::string& why) {
  namespace d = sh_file_detail;
  const std::vector<std::string_view> lines = d::lines_of(text);
  std::string display = "IGRF";
  std::size_t k = 0;
  for (; k < lines.size(); ++k) {
    const std::string_view l = lines[k];
    if (d::blank(l)) continue;
    if (l[0] == '#') {
      // "# 14th Generation International Geomagnetic Reference Field ...": the set's name.
      const auto f = d::split(l.substr(1));
      if (f.size() >= 2 && f[1] == "Generation" && display == "IGRF") {
        std::string digits;
        for (const char c : f[0])
          if (std::isdigit(static_cast<unsigned char>(c))) digits.push_back(c);
        if (!digits.empty() && digits.size() <= 3) display = "IGRF-" + digits;
      }
      continue;
    }
    if (d::split(l).front() == "c/s") continue;
    break;
  }
  if (k == lines.size() || d::split(lines[k]).front() != "g/h") {
    why = (k == lines.size() ? file + ": no epoch line"
                             : d::at(file, static_cast<int>(k) + 1) + "'" + printable(lines[k]) +
                                   "' is not the epoch line") +
          "; allowed: `g/h n m 1900.0 ... 2025.0 2025-30` after the comments";
    return false;
  }
  const int epoch_line = static_cast<int>(k) + 1;
  const auto head = d::split(lines[k]);
  if (head.size() < 5 || head[1] != "n" || head[2] != "m") {
    why = d::at(file, epoch_line) + "epoch line '" + printable(lines[k]) +
          "'; allowed: `g/h n m` then the epochs and the SV column";
    return false;
  }
  const int num_epochs = static_cast<int>(head.size()) - 4;
  std::vector<int> years;
  for (int e = 0; e < num_epochs; ++e) {
    long double y = 0;
    const std::string_view t = head[std::size_t(3) + static_cast<std::size_t>(e)];
    if (!d::decimal_value(t, y) || !(y >= 1000.0L && y <= 3000.0L) ||
        y != static_cast<long double>(static_cast<int>(y))) {
      why = d::at(file, epoch_line) + "epoch '" + printable(t) +
            "'; allowed: a whole year in [1000, 3000] such as 1900.0";
      return false;
    }
    years.push_back(static_cast<int>(y));
  }
  const int step = num_epochs > 1 ? years[1] - years[0] : 0;
  for (int e = 1; e < num_epochs; ++e)
    if (step <= 0 ||
        years[static_cast<std::size_t>(e)] - years[static_cast<std::size_t>(e - 1)] != step) {
      why = d::at(file, epoch_line) + "epoch " +
            std::to_string(years[static_cast<std::size_t>(e)]) +
            " breaks the spacing; allowed: equally spaced, increasing epochs";
      return false;
    }
  const std::string_view sv_label = head.back();
  const std::string last = std::to_string(years.back());
  if (sv_label.substr(0, last.size()) != last || sv_label.size() <= last.size() ||
      sv_label[last.size()] != '-') {
    why = d::at(file, epoch_line) + "SV column '" + printable(sv_label) + "'; allowed: " + last +
          "-YY, the secular variation after the last epoch";
    return false;
  }
  const int columns = num_epochs + 1;
  d::rows r;
  std::vector<char> seen;
  int N = 0, last_line = epoch_line;
  for (++k; k < lines.size(); ++k) {
    const int line = static_cast<int>(k) + 1;
    if (d::blank(lines[k])) continue;
    const auto f = d::split(lines[k]);
    if (static_cast<int>(f.size()) != 3 + columns) {
      why = d::at(file, line) + std::to_string(f.size()) +
            " fields; allowed: " + std::to_string(3 + columns) + " (`g|h n m`, " +
            std::to_string(num_epochs) + " epochs, the SV)";
      return false;
    }
    if (f[0] != "g" && f[0] != "h") {
      why = d::at(file, line) + "kind '" + printable(f[0]) + "'; allowed: g or h";
      return false;
    }
    const char kind = f[0][0];
    int n = 0, m = 0;
    if (!d::small_integer(f[1], n) || n < 1 || n > sh_max_degree<double>) {
      why = d::at(file, line) + "degree n '" + printable(f[1]) + "'; allowed: 1 to " +
            std::to_string(sh_max_degree<double>);
      return false;
    }
    if (!d::small_integer(f[2], m) || m > n || (kind == 'h' && m == 0)) {
      why = d::at(file, line) + "order m '" + printable(f[2]) +
            "'; allowed: " + (kind == 'h' ? "1" : "0") + " to n = " + std::to_string(n);
      return false;
    }
    if (!d::first_reading(seen, n, m, kind == 'h')) {
      why = d::at(file, line) + kind + " n " + std::to_string(n) + ", m " + std::to_string(m) +
            " a second time; allowed: each coefficient once";
      return false;
    }
    if (!d::append_values(f, 3, columns, d::at(file, line), r, why)) return false;
    d::add_row(r, kind, n, m, line);
    if (n > N) N = n;
    last_line = line;
  }
  if (r.kind.empty()) {
    why = file + ": no coefficient rows; allowed: rows `g|h n m` and the values";
    return false;
  }
  if (!d::complete(r, N, file, last_line, why)) return false;
  const std::string name = d::set_name_of(display);
  igrf_coefficient_set set{};
  set.name = name.c_str();
  set.display_name = display.c_str();
  set.max_degree = N;
  set.num_epochs = num_epochs;
  set.first_epoch_year = years.front();
  set.epoch_step_years = step;
  set.reference_radius_m = 6371200.0L;  // IGRF's a (Alken et al. 2021; the table does not say)
  set.valid_until_year = static_cast<double>(years.back() + 10);
  set.warn_after_year = static_cast<double>(years.back() + 5);
  set.default_epoch_year = static_cast<double>(years.back());
  return d::make_table(r, set, file, out, why);
}

bool read_shc_text(std::string_view text, const std::string& file, sh_coefficient_table& out,
                   std::string& why) {
  namespace d = sh_file_detail;
  const std::vector<std::string_view> lines = d::lines_of(text);
  std::string display;
  std::size_t k = 0;
  for (; k < lines.size(); ++k) {
    if (d::blank(lines[k])) continue;
    if (d::split(lines[k]).front()[0] != '#') break;
    // "# 14th Generation International Geomagnetic Reference Field ...": the set's name.
    const auto f = d::split(lines[k].substr(lines[k].find('#') + 1));
    if (f.size() >= 2 && f[1] == "Generation" && display.empty()) {
      std::string digits;
      for (const char c : f[0])
        if (std::isdigit(static_cast<unsigned char>(c))) digits.push_back(c);
      if (!digits.empty() && digits.size() <= 3) display = "IGRF-" + digits;
    }
  }
  if (k == lines.size()) {
    why = file +
          ": no header line; allowed: `N_min N_max N_times spline_order N_step` after "
          "the comments";
    return false;
  }
  if (display.empty()) {  // the file's own name, without directories and extension
    const std::size_t slash = file.find_last_of('/');
    display = file.substr(slash == std::string::npos ? 0 : slash + 1);
    display = display.substr(0, std::min(display.find('.'), std::size_t(48)));
    if (display.empty()) display = "SHC";
  }
  const int header_line = static_cast<int>(k) + 1;
  const auto head = d::split(lines[k]);
  int h[5] = {};
  bool header_ok = head.size() == 5 || head.size() == 7;
  for (std::size_t c = 0; header_ok && c < 5; ++c) header_ok = d::small_integer(head[c], h[c]);
  long double validity[2] = {0, 0};
  for (std::size_t c = 5; header_ok && c < head.size(); ++c)
    header_ok = d::decimal_value(head[c], validity[c - 5]);
  if (!header_ok) {
    why = d::at(file, header_line) + "header '" + printable(lines[k]) +
          "'; allowed: `N_min N_max N_times spline_order N_step` (integers), optionally then "
          "the validity's start and end years";
    return false;
  }
  const int n_min = h[0], n_max = h[1], n_times = h[2], order = h[3];
  if (n_min != 1) {
    why = d::at(file, header_line) + "N_min " + std::to_string(n_min) +
          "; allowed: 1 (a model of every degree from 1)";
    return false;
  }
  if (n_max < 1 || n_max > sh_max_degree<double>) {
    why = d::at(file, header_line) + "N_max " + std::to_string(n_max) + "; allowed: 1 to " +
          std::to_string(sh_max_degree<double>);
    return false;
  }
  if (n_times < 1) {
    why = d::at(file, header_line) + "N_times 0; allowed: at least 1";
    return false;
  }
  if (order != (n_times == 1 ? 1 : 2)) {
    why = d::at(file, header_line) + "spline order " + std::to_string(order) + " with " +
          std::to_string(n_times) + " times; allowed: " + (n_times == 1 ? "1" : "2") +
          " (one time, or piecewise linear between the times; B-splines of higher order are "
          "not read)";
    return false;
  }
  // The times line.
  for (++k; k < lines.size() && d::blank(lines[k]); ++k) {
  }
  if (k == lines.size()) {
    why = file + ": no times line; allowed: the " + std::to_string(n_times) +
          " times after the header";
    return false;
  }
  const int times_line = static_cast<int>(k) + 1;
  const auto tf = d::split(lines[k]);
  if (static_cast<int>(tf.size()) != n_times) {
    why = d::at(file, times_line) + std::to_string(tf.size()) +
          " times; allowed: N_times = " + std::to_string(n_times);
    return false;
  }
  std::vector<int> years;
  for (const std::string_view t : tf) {
    long double y = 0;
    if (!d::decimal_value(t, y) || !(y >= 1000.0L && y <= 3000.0L) ||
        y != static_cast<long double>(static_cast<int>(y))) {
      why = d::at(file, times_line) + "time '" + printable(t) +
            "'; allowed: a whole year in [1000, 3000] such as 2025.0";
      return false;
    }
    years.push_back(static_cast<int>(y));
  }
  const int step = n_times > 1 ? years[1] - years[0] : 0;
  for (std::size_t e = 1; e < years.size(); ++e)
    if (step <= 0 || years[e] - years[e - 1] != step) {
      why = d::at(file, times_line) + "time " + std::to_string(years[e]) +
            " breaks the spacing; allowed: equally spaced, increasing times";
      return false;
    }
  // The rows: n, m, then one value per time.
  d::rows r;
  std::vector<char> seen;
  int N = 0, last_line = times_line;
  for (++k; k < lines.size(); ++k) {
    const int line = static_cast<int>(k) + 1;
    if (d::blank(lines[k])) continue;
    const auto f = d::split(lines[k]);
    if (static_cast<int>(f.size()) != 2 + n_times) {
      why = d::at(file, line) + std::to_string(f.size()) +
            " fields; allowed: " + std::to_string(2 + n_times) + " (`n m`, then a value per time)";
      return false;
    }
    int n = 0, m = 0;
    if (!d::small_integer(f[0], n) || n < 1 || n > n_max) {
      why = d::at(file, line) + "degree n '" + printable(f[0]) +
            "'; allowed: 1 to N_max = " + std::to_string(n_max);
      return false;
    }
    const bool is_h = !f[1].empty() && f[1][0] == '-';
    if (!d::small_integer(is_h ? f[1].substr(1) : f[1], m) || m > n || (is_h && m == 0)) {
      why = d::at(file, line) + "order m '" + printable(f[1]) +
            "'; allowed: -n to n = " + std::to_string(n) +
            " (m < 0: the h coefficient of order |m|)";
      return false;
    }
    const char kind = is_h ? 'h' : 'g';
    if (!d::first_reading(seen, n, m, is_h)) {
      why = d::at(file, line) + "n " + std::to_string(n) + ", m " + printable(f[1]) +
            " a second time; allowed: each coefficient once";
      return false;
    }
    if (!d::append_values(f, 2, n_times, d::at(file, line), r, why)) return false;
    // The rate after the last time: the last segment's slope (none for one time).
    const std::size_t last = r.values.size() - 1;
    r.values.push_back(n_times > 1
                           ? (r.values[last] - r.values[last - 1]) / static_cast<long double>(step)
                           : 0.0L);
    d::add_row(r, kind, n, m, line);
    if (n > N) N = n;
    last_line = line;
  }
  if (r.kind.empty()) {
    why = file + ": no coefficient rows; allowed: rows `n m` and a value per time";
    return false;
  }
  if (N != n_max) {
    why = d::at(file, last_line) + "the highest degree is " + std::to_string(N) +
          "; allowed: N_max = " + std::to_string(n_max) + " as the header says";
    return false;
  }
  if (!d::complete(r, N, file, last_line, why)) return false;
  double valid_until = static_cast<double>(years.back());
  if (head.size() == 7 && validity[1] > static_cast<long double>(years.back()))
    valid_until = static_cast<double>(validity[1]);
  const std::string name = d::set_name_of(display);
  igrf_coefficient_set set{};
  set.name = name.c_str();
  set.display_name = display.c_str();
  set.max_degree = N;
  set.num_epochs = n_times;
  set.first_epoch_year = years.front();
  set.epoch_step_years = step;
  set.reference_radius_m = 6371200.0L;  // IGRF's and CHAOS's a (the format does not say)
  set.valid_until_year = valid_until;
  set.warn_after_year = valid_until;
  set.default_epoch_year = static_cast<double>(years.back());
  return d::make_table(r, set, file, out, why);
}

bool is_shc_header(std::string_view line) {
  const auto f = sh_file_detail::split(line);
  if (f.size() != 5 && f.size() != 7) return false;
  int v = 0;
  for (std::size_t c = 0; c < 5; ++c)
    if (!sh_file_detail::small_integer(f[c], v)) return false;
  return true;
}

bool read_sh_coefficient_text(std::string_view text, const std::string& file,
                              sh_coefficient_table& out, std::string& why) {
  bool comments = false;
  for (const std::string_view l : sh_file_detail::lines_of(text)) {
    const auto f = sh_file_detail::split(l);
    if (f.empty()) continue;
    if (f[0][0] == '#') {
      comments = true;
      continue;
    }
    if (f[0] == "c/s" || f[0] == "g/h") return read_igrf_table_text(text, file, out, why);
    if (is_shc_header(l)) return read_shc_text(text, file, out, why);
    break;
  }
  return comments ? read_igrf_table_text(text, file, out, why)
                  : read_wmm_cof_text(text, file, out, why);
}

}  // namespace dipole::io
