// dipole-field: the geomagnetic field at given points, like GeographicLib's MagneticField tool,
// for scripts and for tests against published values.
//
// Reads lines "decimal_year radius_km colatitude_deg east_longitude_deg" (comma- or
// blank-separated) from standard input and writes one CSV line X_north_nT,Y_east_nT,Z_down_nT,F_nT
// per input line. Thin: parse, call the library, write. No iostream; output through one buffer
// and fwrite, numbers with std::to_chars (shortest round trip).
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "dipole/epoch_dipole.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf.hpp"
#include "dipole/ned.hpp"
#include "dipole/params.hpp"
#include "dipole/version.hpp"

namespace {

constexpr const char* program = "dipole-field";

constexpr const char* usage_text =
    "usage: dipole-field [--geodetic] [--model igrf|dipole] [--max-degree N] < points\n"
    "       dipole-field --help | --version\n";

constexpr const char* help_text =
    "\n"
    "The geomagnetic field of IGRF-14 (or of its epoch dipole) at the points read from\n"
    "standard input, one point per line:\n"
    "\n"
    "  decimal_year radius_km colatitude_deg east_longitude_deg\n"
    "\n"
    "Fields are separated by a comma or by blanks. Blank lines and lines starting with '#'\n"
    "are skipped. Allowed values:\n"
    "  decimal_year        [1900, 2035]; after 2030 the 2025-2030 secular variation is\n"
    "                      extrapolated (a warning is printed at the end)\n"
    "  radius_km           geocentric radius, [3485, 100000]\n"
    "  colatitude_deg      geocentric colatitude, [0, 180]\n"
    "  east_longitude_deg  [-360, 360]\n"
    "\n"
    "Output: the header X_north_nT,Y_east_nT,Z_down_nT,F_nT, then one line per point: the\n"
    "field in the local north/east/down frame and its magnitude, in nT, each number the\n"
    "shortest text that reads back to the same double. At a pole (colatitude 0 or 180) north\n"
    "and east are the limits along the given meridian.\n"
    "\n"
    "Options:\n"
    "  --geodetic        the second field is the altitude above the WGS84 ellipsoid in km,\n"
    "                    [-2500, 100000], and the third the geodetic colatitude; the output\n"
    "                    is in the geodetic north/east/down frame. WGS84: a = 6378137 m,\n"
    "                    1/f = 298.257223563 (exact, not the official program's rounded a^2, b^2)\n"
    "  --model igrf      the full IGRF-14 field (default)\n"
    "  --model dipole    the epoch's centred dipole only (degree 1 of IGRF-14)\n"
    "  --max-degree N    truncate IGRF-14 at degree N, 1..13 (default 13)\n"
    "  --help            this text\n"
    "  --version         the version\n"
    "\n"
    "Model: IGRF-14 (IAGA V-MOD, doi:10.5281/zenodo.14012302), Schmidt semi-normalised,\n"
    "reference radius 6371.2 km, linear in time between the 5-year epochs 1900-2025.\n"
    "\n"
    "Exit status: 0 success; 1 a read or write error (e.g. a full disk); 2 a bad option,\n"
    "or at least one bad input line (reported on standard error with its line number; the\n"
    "good lines are still written).\n";

enum class model_kind { igrf, dipole };

struct options {
  bool geodetic = false;
  model_kind model = model_kind::igrf;
  int max_degree = 13;
  bool max_degree_given = false;
};

// ---- output: one buffer, flushed with fwrite to an unbuffered stdout ----------------------

class output {
 public:
  output() { buf_.resize(1 << 16); }
  bool failed() const { return failed_; }
  int error_number() const { return errno_; }
  void put(std::string_view s) {
    if (size_ + s.size() > buf_.size()) flush();
    if (s.size() > buf_.size()) {
      write_out(s.data(), s.size());
      return;
    }
    std::memcpy(buf_.data() + size_, s.data(), s.size());
    size_ += s.size();
  }
  void put_number(double v, char sep) {
    if (size_ + 40 > buf_.size()) flush();
    char* p = buf_.data() + size_;
    const auto res = std::to_chars(p, p + 32, v);
    *res.ptr = sep;
    size_ = static_cast<std::size_t>(res.ptr + 1 - buf_.data());
  }
  void flush() {
    if (size_ > 0) write_out(buf_.data(), size_);
    size_ = 0;
  }

 private:
  void write_out(const char* p, std::size_t n) {
    if (failed_) return;
    if (std::fwrite(p, 1, n, stdout) != n || std::fflush(stdout) != 0) {
      failed_ = true;
      errno_ = errno;
    }
  }
  std::vector<char> buf_;
  std::size_t size_ = 0;
  bool failed_ = false;
  int errno_ = 0;
};

// ---- strict parsing ----------------------------------------------------------------------

/// `text` for a one-line message: control and non-ASCII bytes as \xNN, at most 40 bytes.
std::string printable(std::string_view text) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  const std::size_t shown = text.size() > 40 ? 40 : text.size();
  for (std::size_t k = 0; k < shown; ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      out += "\\x";
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  if (shown < text.size()) out += "...";
  return out;
}

/// The whole token as a finite double (no leading '+', no blanks, no nan/inf).
bool parse_finite(std::string_view text, double& out) {
  if (text.empty()) return false;
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parse_int(std::string_view text, int& out) {
  if (text.empty()) return false;
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  out = v;
  return true;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// Splits a line into fields separated by one comma (blanks around it allowed) or by blanks.
/// Returns the number of fields found (up to max), or -1 for an empty field (",," or a
/// leading/trailing comma). Fields beyond `max` are counted, not stored.
int split_fields(std::string_view line, std::string_view* fields, int max) {
  std::size_t i = 0;
  const std::size_t n = line.size();
  int count = 0;
  while (i < n && is_blank(line[i])) ++i;
  if (i == n) return 0;
  while (true) {
    const std::size_t start = i;
    while (i < n && !is_blank(line[i]) && line[i] != ',') ++i;
    if (i == start) return -1;  // empty field
    if (count < max) fields[count] = line.substr(start, i - start);
    ++count;
    while (i < n && is_blank(line[i])) ++i;
    if (i == n) return count;
    if (line[i] == ',') {
      ++i;
      while (i < n && is_blank(line[i])) ++i;
      if (i == n) return -1;  // trailing comma
    }
  }
}

struct field_spec {
  const char* name;
  double lo, hi;
};

// ---- the evaluator -----------------------------------------------------------------------

class evaluator {
 public:
  explicit evaluator(const options& opt)
      : opt_(opt),
        series_(opt.model == model_kind::igrf
                    ? std::make_unique<dipole::igrf_series<double>>(opt.max_degree)
                    : nullptr) {}

  /// Builds (or reuses) the model for `year`; false if the library refuses it.
  bool prepare(double year) {
    if (has_model_ && year == year_) return true;
    if (opt_.model == model_kind::igrf) {
      // The year may change on every line: interpolate the pre-folded epochs (igrf_series).
      if (!series_->model_at(year, igrf_).ok()) return false;
    } else {
      auto built = dipole::make_epoch_dipole<double>(year);
      if (!built.ok()) return false;
      dip_ = built.dipole;
    }
    year_ = year;
    has_model_ = true;
    return true;
  }

  /// B [T] in the output NED frame (geocentric, or geodetic with --geodetic).
  dipole::Vector3<double> field_NED(double second_km, double colat_deg, double lon_deg) const {
    const double colat = dipole::deg_to_rad<double>(static_cast<long double>(colat_deg));
    const double lon = dipole::deg_to_rad<double>(static_cast<long double>(lon_deg));
    const double st = std::sin(colat), ct = std::cos(colat);
    const double sp = std::sin(lon), cp = std::cos(lon);
    dipole::Vector3<double> r_E;
    if (opt_.geodetic) {
      // Geodetic latitude = 90 deg - colatitude: sin(lat) = cos(colat), cos(lat) = sin(colat).
      r_E = dipole::geocentric_from_geodetic_trig<double>(ct, st, sp, cp, second_km * 1000.0).r_E_m;
    } else {
      const double r = second_km * 1000.0;
      r_E = dipole::Vector3<double>(r * st * cp, r * st * sp, r * ct);
    }
    const dipole::Vector3<double> B_E =
        opt_.model == model_kind::igrf ? igrf_.field_E(r_E) : dip_.field_E(r_E);
    // NED at the (geocentric or geodetic) colatitude given: dipole/ned.hpp.
    return dipole::dcm_NED_E_from_trig<double>(st, ct, sp, cp) * B_E;
  }

 private:
  options opt_;
  std::unique_ptr<const dipole::igrf_series<double>> series_;  // 250 KB: on the heap
  bool has_model_ = false;
  double year_ = 0;
  dipole::igrf_model<double> igrf_;
  dipole::epoch_dipole<double> dip_{};
};

int usage_error(const std::string& message) {
  std::fprintf(stderr, "%s: %s\n%s", program, message.c_str(), usage_text);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  options opt;
  for (int k = 1; k < argc; ++k) {
    const std::string_view arg = argv[k];
    auto value_of = [&](std::string_view name, std::string_view& value) {
      // "--name value" or "--name=value"
      if (arg == name) {
        if (k + 1 >= argc) return false;
        value = argv[++k];
        return true;
      }
      value = arg.substr(name.size() + 1);
      return true;
    };
    auto matches = [&](std::string_view name) {
      return arg == name || (arg.size() > name.size() && arg.substr(0, name.size()) == name &&
                             arg[name.size()] == '=');
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(usage_text, stdout);
      std::fputs(help_text, stdout);
      return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
    }
    if (arg == "--version") {
      std::printf("%s %s (coefficients: %s)\n", program, dipole::version_string,
                  dipole::igrf14.name);
      return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
    }
    if (arg == "--geodetic") {
      opt.geodetic = true;
    } else if (matches("--model")) {
      std::string_view v;
      if (!value_of("--model", v)) return usage_error("--model needs a value: igrf or dipole");
      if (v == "igrf") {
        opt.model = model_kind::igrf;
      } else if (v == "dipole") {
        opt.model = model_kind::dipole;
      } else {
        return usage_error("--model '" + printable(v) + "': allowed are igrf and dipole");
      }
    } else if (matches("--max-degree")) {
      std::string_view v;
      int n = 0;
      if (!value_of("--max-degree", v) || !parse_int(v, n) || n < 1 || n > 13)
        return usage_error("--max-degree needs an integer in [1, 13]");
      opt.max_degree = n;
      opt.max_degree_given = true;
    } else {
      return usage_error("unknown argument '" + printable(arg) + "'");
    }
  }
  if (opt.max_degree_given && opt.model == model_kind::dipole)
    return usage_error("--max-degree applies to --model igrf only");

  // Our own buffer does the buffering; unbuffered stdout reports a failed write at once.
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  output out;
  out.put("X_north_nT,Y_east_nT,Z_down_nT,F_nT\n");

  const field_spec specs[4] = {
      {"decimal_year", 1900.0, 2035.0},
      opt.geodetic ? field_spec{"altitude_km", -2500.0, 100000.0}
                   : field_spec{"radius_km", 3485.0, 100000.0},
      {"colatitude_deg", 0.0, 180.0},
      {"east_longitude_deg", -360.0, 360.0},
  };

  evaluator eval(opt);
  long long line_no = 0, bad_lines = 0, late_lines = 0;
  constexpr long long max_messages = 100;
  auto bad = [&](const std::string& what) {
    ++bad_lines;
    if (bad_lines <= max_messages)
      std::fprintf(stderr, "%s: line %lld: %s\n", program, line_no, what.c_str());
  };
  auto process_line = [&](std::string_view line) {
    ++line_no;
    std::size_t first = 0;
    while (first < line.size() && is_blank(line[first])) ++first;
    if (first == line.size() || line[first] == '#') return;
    std::string_view fields[4];
    const int n = split_fields(line, fields, 4);
    if (n != 4) {
      bad(n < 0 ? std::string("empty field; expected 4 fields separated by a comma or blanks")
                : "found " + std::to_string(n) + " fields; expected 4: decimal_year, " +
                      specs[1].name + ", colatitude_deg, east_longitude_deg");
      return;
    }
    double v[4];
    for (int k = 0; k < 4; ++k) {
      const field_spec& s = specs[k];
      if (!parse_finite(fields[k], v[k]) || !(v[k] >= s.lo && v[k] <= s.hi)) {
        char range[96];
        std::snprintf(range, sizeof range, "a finite number in [%g, %g]", s.lo, s.hi);
        bad("field " + std::to_string(k + 1) + " (" + s.name + ") '" + printable(fields[k]) +
            "': expected " + range);
        return;
      }
    }
    if (!eval.prepare(v[0])) {  // cannot happen after the range check; kept as a guard
      bad("decimal_year '" + printable(fields[0]) + "': the model refuses it");
      return;
    }
    if (v[0] > 2030.0) ++late_lines;
    const dipole::Vector3<double> B_nT =
        eval.field_NED(v[1], v[2], v[3]) *
        static_cast<double>(dipole::constants::nanotesla_per_tesla);
    out.put_number(B_nT[0], ',');
    out.put_number(B_nT[1], ',');
    out.put_number(B_nT[2], ',');
    out.put_number(B_nT.norm(), '\n');
  };

  // Read standard input in large blocks and cut it into lines.
  std::vector<char> in(1 << 16);
  std::string carry;  // a line split across blocks
  bool read_error = false;
  while (!out.failed()) {
    const std::size_t got = std::fread(in.data(), 1, in.size(), stdin);
    if (got == 0) {
      read_error = std::ferror(stdin) != 0;
      break;
    }
    std::size_t start = 0;
    for (std::size_t k = 0; k < got; ++k) {
      if (in[k] != '\n') continue;
      if (carry.empty()) {
        process_line(std::string_view(in.data() + start, k - start));
      } else {
        carry.append(in.data() + start, k - start);
        process_line(carry);
        carry.clear();
      }
      start = k + 1;
    }
    carry.append(in.data() + start, got - start);
  }
  if (!carry.empty() && !out.failed()) process_line(carry);  // last line without a newline
  out.flush();

  if (out.failed()) {
    std::fprintf(stderr, "%s: error writing standard output: %s\n", program,
                 std::strerror(out.error_number()));
    return 1;
  }
  if (read_error) {
    std::fprintf(stderr, "%s: error reading standard input\n", program);
    return 1;
  }
  if (late_lines > 0)
    std::fprintf(stderr,
                 "%s: warning: %lld line(s) after 2030.0: the 2025-2030 secular variation is "
                 "extrapolated beyond its span\n",
                 program, late_lines);
  if (bad_lines > 0) {
    if (bad_lines > max_messages)
      std::fprintf(stderr, "%s: ... %lld bad lines in all\n", program, bad_lines);
    std::fprintf(stderr, "%s: %lld bad line(s) skipped\n", program, bad_lines);
    return 2;
  }
  return 0;
}
