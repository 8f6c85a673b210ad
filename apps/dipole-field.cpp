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

#include "csv_writer.hpp"
#include "dipole/epoch_dipole.hpp"
#include "dipole/geodetic.hpp"
#include "dipole/igrf.hpp"
#include "dipole/ned.hpp"
#include "dipole/params.hpp"
#include "dipole/vector_dipole.hpp"
#include "dipole/version.hpp"
#include "flag_parser.hpp"
#include "point_line.hpp"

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
  int max_degree = dipole::igrf14.max_degree;
  bool max_degree_given = false;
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
      dip_ = built.dipole.vector();  // the library's one vector dipole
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
      r_E = dipole::geocentric_from_geodetic_trig<double>(ct, st, sp, cp, second_km * 1000.0).r_E;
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
  dipole::vector_dipole<double> dip_{0.0, dipole::Vector3<double>::Zero()};
};

// One line: the message names the option and what is allowed; --help has the rest.
int usage_error(const std::string& message) {
  std::fprintf(stderr, "%s: %s (see --help)\n", program, message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dipole::app;
  options opt;
  std::string model = "igrf";
  std::int64_t max_degree = dipole::igrf14.max_degree;
  const std::vector<flag> flags = {
      switch_flag("--geodetic", opt.geodetic),
      choice_flag("--model", {"igrf", "dipole"}, model),
      integer_flag("--max-degree", "IGRF-14 degree",
                   dipole::allowed_degrees(dipole::igrf14).min_degree,
                   dipole::allowed_degrees(dipole::igrf14).max_degree, max_degree),
  };
  std::vector<std::string> given;
  const parse_outcome parsed = parse_flags(argc, argv, flags, {}, given);
  if (parsed.status == parse_status::help) {
    std::fputs(usage_text, stdout);
    std::fputs(help_text, stdout);
    return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
  }
  if (parsed.status == parse_status::version) {
    std::printf("%s %s (coefficients: %s)\n", program, dipole::version_string, dipole::igrf14.name);
    return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
  }
  if (parsed.status == parse_status::error) return usage_error(parsed.message);
  opt.model = model == "dipole" ? model_kind::dipole : model_kind::igrf;
  opt.max_degree = int(max_degree);
  if (was_given(given, "--max-degree") && opt.model == model_kind::dipole)
    return usage_error("--max-degree applies to the IGRF; allowed: with --model igrf");

  csv_writer out(STDOUT_FILENO, std::size_t(1) << 16);
  out.reserve(64);
  out.text("X_north_nT,Y_east_nT,Z_down_nT,F_nT\n");
  bool write_failed = false;

  point_field_spec specs[4];
  point_field_specs(opt.geodetic, specs);

  evaluator eval(opt);
  long long line_no = 0, bad_lines = 0, late_lines = 0;
  constexpr long long max_messages = 100;
  auto bad = [&](const std::string& what) {
    ++bad_lines;
    if (bad_lines <= max_messages)
      std::fprintf(stderr, "%s: line %lld: %s\n", program, line_no, what.c_str());
  };
  // Longer lines are reported, not held: memory stays bounded whatever the input.
  constexpr std::size_t max_line_bytes = 4096;
  auto process_line = [&](std::string_view line) {
    ++line_no;
    if (line.size() > max_line_bytes) {
      bad("longer than " + std::to_string(max_line_bytes) + " bytes; allowed: a shorter line");
      return;
    }
    double v[4];
    std::string why;
    switch (parse_point_line(line, specs, v, why)) {
      case line_kind::skip: return;
      case line_kind::bad: bad(why); return;
      case line_kind::point: break;
    }
    if (!eval.prepare(v[0])) {  // cannot happen after the range check; kept as a guard
      bad("decimal_year " + shortest(v[0]) + ": the model refuses it");
      return;
    }
    if (v[0] > dipole::igrf14.warn_after_year) ++late_lines;
    const dipole::Vector3<double> B_nT =
        eval.field_NED(v[1], v[2], v[3]) *
        static_cast<double>(dipole::constants::nanotesla_per_tesla);
    const double row[4] = {B_nT[0], B_nT[1], B_nT[2], B_nT.norm()};
    if (!out.row(row, 4)) write_failed = true;
  };

  // A line split across blocks is kept up to one byte past the limit: enough to report it.
  auto append_capped = [&](std::string& dst, const char* p, std::size_t n) {
    const std::size_t room = max_line_bytes + 1 > dst.size() ? max_line_bytes + 1 - dst.size() : 0;
    dst.append(p, n < room ? n : room);
  };
  // Read standard input in large blocks and cut it into lines.
  std::vector<char> in(1 << 16);
  std::string carry;  // a line split across blocks
  bool read_error = false;
  while (!write_failed) {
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
        append_capped(carry, in.data() + start, k - start);
        process_line(carry);
        carry.clear();
      }
      start = k + 1;
    }
    append_capped(carry, in.data() + start, got - start);
  }
  if (!carry.empty() && !write_failed) process_line(carry);  // last line without a newline
  if (!write_failed && !out.flush()) write_failed = true;

  if (write_failed) {
    std::fprintf(stderr, "%s: error writing standard output: %s\n", program,
                 std::strerror(out.error()));
    return 1;
  }
  if (read_error) {
    std::fprintf(stderr, "%s: error reading standard input\n", program);
    return 1;
  }
  if (late_lines > 0)
    std::fprintf(stderr,
                 "%s: warning: %lld line(s) after %s: %s's secular variation is extrapolated "
                 "beyond its span\n",
                 program, late_lines, shortest(dipole::igrf14.warn_after_year).c_str(),
                 dipole::igrf14.display_name);
  if (bad_lines > 0) {
    if (bad_lines > max_messages)
      std::fprintf(stderr, "%s: ... %lld bad lines in all\n", program, bad_lines);
    std::fprintf(stderr, "%s: %lld bad line(s) skipped\n", program, bad_lines);
    return 2;
  }
  return 0;
}
