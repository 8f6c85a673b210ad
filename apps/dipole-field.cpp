// dipole-field: the geomagnetic field at given points, like GeographicLib's MagneticField tool,
// for scripts and for tests against published values.
//
// Reads lines "decimal_year radius_km colatitude_deg east_longitude_deg" (comma- or
// blank-separated) from standard input and writes one CSV line X_north_nT,Y_east_nT,Z_down_nT,F_nT
// (with --elements also D_deg,I_deg,H_nT) per input line, to standard output or (-o FILE) to a file replaced atomically. Thin: parse,
// call the library, write. No iostream; output through one buffer and write(2), numbers with
// the shortest round trip (csv_writer.hpp).
#include <algorithm>
#include <array>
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
#include "dipole/igrf.hpp"
#include "dipole/io/csv_writer.hpp"
#include "dipole/io/field_cli.hpp"
#include "dipole/io/field_evaluator.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/output_target.hpp"
#include "dipole/io/point_line.hpp"
#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/io/usage.hpp"
#include "dipole/magnetic_elements.hpp"
#include "dipole/version.hpp"

namespace {

constexpr const char* program = "dipole-field";

// What --help says around the flag table; the input fields' ranges come from point_line.hpp
// and the model's years from its coefficient set, as the parser and the model use them.
dipole::io::app_info field_app_info() {
  using dipole::io::range_text;
  dipole::io::point_field_spec geocentric[4];
  dipole::io::point_field_specs(false, geocentric);
  const dipole::igrf_coefficient_set& set = dipole::igrf14;
  const std::string warn_year = dipole::io::shortest(double(set.warn_after_year));
  dipole::io::app_info info;
  info.program = "dipole-field";
  info.synopsis = "[options] < points";
  info.about =
      "The geomagnetic field of IGRF-14 (or of its epoch dipole, or of WMM2025" +
      std::string(dipole::io::wmmhr_built_in ? " or WMMHR2025" : "") +
      ": the models\n"
      "built in; or of a coefficient file, --model-file) at the points read from standard\n"
      "input, one point per line:\n"
      "\n"
      "  decimal_year radius_km colatitude_deg east_longitude_deg\n"
      "\n"
      "Fields are separated by a comma or by blanks. Blank lines and lines starting with '#'\n"
      "are skipped. Allowed values:\n"
      "  decimal_year        " +
      range_text(geocentric[0]) + "; after " + warn_year +
      " the secular variation is extrapolated\n"
      "                      (a warning is printed at the end); with --model wmm " +
      dipole::io::years_text(dipole::wmm2025) +
      ",\n"
      "                      no extrapolation\n"
      "  radius_km           geocentric radius, " +
      range_text(geocentric[1]) +
      "\n"
      "  colatitude_deg      geocentric colatitude, " +
      range_text(geocentric[2]) +
      "\n"
      "  east_longitude_deg  " +
      range_text(geocentric[3]) +
      "\n"
      "\n"
      "Output: the header X_north_nT,Y_east_nT,Z_down_nT,F_nT, then one line per point: the\n"
      "field in the local north/east/down frame and its magnitude, in nT, each number the\n"
      "shortest text that reads back to the same double. At a pole (colatitude 0 or 180) north\n"
      "and east are the limits along the given meridian. --elements (D_deg,I_deg,H_nT), --sv\n"
      "(and with --elements dD_deg_yr,dI_deg_yr,dH_nT_yr after it), then --gradient, append\n"
      "their columns in that order, in the same north/east/down basis.\n";
  info.epilogue =
      "Model: IGRF-14 (IAGA V-MOD, doi:10.5281/zenodo.14012302), Schmidt semi-normalised,\n"
      "reference radius 6371.2 km, linear in time between the 5-year epochs " +
      std::to_string(set.first_epoch_year) + "-" +
      dipole::io::shortest(double(set.last_epoch_year())) +
      ".\n"
      "WMM2025 (NOAA NCEI and BGS): one epoch, " +
      dipole::io::shortest(double(dipole::wmm2025.last_epoch_year())) + ", degree " +
      std::to_string(dipole::wmm2025.max_degree) +
      ",\n"
      "linear secular variation, the same synthesis.\n"
      "\n"
      "Exit status: 0 success; 1 a read or write error (e.g. a full disk); 2 a bad option,\n"
      "or at least one bad input line (reported on standard error with its line number; the\n"
      "good lines are still written to standard output, but -o FILE is not written).\n";
  info.version =
      std::string("dipole-field ") + dipole::version_string + " (coefficients: " + set.name + ")";
  return info;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dipole::io;
  const app_info info = field_app_info();
  // Flags -> the request, validated (each message names the flag).
  field_request opt;
  {
    const parse_outcome parsed = parse_field_args(argc, argv, opt);
    field_request defaults;  // --help shows the defaults, whatever came before it
    const int status = finish_parse(parsed, info, field_flags(defaults));
    if (status >= 0) return status;
  }
  const model_kind model = opt.model;
  const bool geodetic = opt.frame == dipole::ned_kind::geodetic;
  // --model-file: the model is the file's (read whole, checked, before any output).
  // --model wmmhr: the built-in set of degree 133 takes the same run-time path.
  std::shared_ptr<dipole::sh_coefficient_table> table;
  if (!opt.model_file.empty() || model == model_kind::wmmhr) {
    table = std::make_shared<dipole::sh_coefficient_table>();
    std::string why;
    if (opt.model_file.empty()) {
      dipole::sh_table_result t = dipole::make_sh_coefficient_table(set_of(model));
      if (!t.ok())
        return usage_error(info, std::string("--model wmmhr: ") + to_string(t.error.problem));
      *table = std::move(t.value);
    } else if (!read_sh_coefficient_file(opt.model_file, *table, why)) {
      return usage_error(info, why);
    }
    const std::string source = opt.model_file.empty() ? "--model wmmhr" : "--model-file";
    if (const std::string e = model_file_error(opt, table->set(), source); !e.empty())
      return usage_error(info, e);
  }
  const dipole::igrf_coefficient_set& set = table ? table->set() : set_of(model);

  std::string error;
  output_target target;
  if (!target.open(opt.output, error)) {
    std::fprintf(stderr, "%s: %s\n", program, error.c_str());
    return 1;
  }
  csv_writer out(target.fd(), std::size_t(1) << 16);
  out.reserve(64);
  // Column order: the field and F, the elements (--elements), the SV (--sv) and with both the
  // elements' rates, then the gradient (--gradient).
  std::string header = "X_north_nT,Y_east_nT,Z_down_nT,F_nT";
  if (opt.elements) header += ",D_deg,I_deg,H_nT";
  if (opt.sv) header += ",dX_nT_yr,dY_nT_yr,dZ_nT_yr,dF_nT_yr";
  if (opt.sv && opt.elements) header += ",dD_deg_yr,dI_deg_yr,dH_nT_yr";
  if (opt.gradient)
    for (const char* b : {"X", "Y", "Z"})
      for (const char* s : {"N", "E", "D"}) header += std::string(",d") + b + "_d" + s + "_nT_km";
  out.text(header + "\n");
  bool write_failed = false;

  point_field_spec specs[4];
  point_field_specs(geodetic, specs, set);

  field_evaluator eval =
      table ? field_evaluator(table,
                              opt.max_degree
                                  ? *opt.max_degree
                                  : std::min(set.max_degree, dipole::sh_max_degree<double>),
                              geodetic)
            : field_evaluator(model, field_max_degree(opt), geodetic);
  eval.want_derivatives(opt.sv, opt.gradient);
  long long line_no = 0, bad_lines = 0, late_lines = 0;
  constexpr long long max_messages = 100;
  auto bad = [&](const std::string& what) {
    ++bad_lines;
    if (bad_lines <= max_messages)
      std::fprintf(stderr, "%s: line %lld: %s\n", program, line_no, what.c_str());
  };
  // Good points wait in blocks: the field of a block is one batch synthesis, each point at
  // its own year (field_evaluator::field_NED_years); then the rows, in input order.
  constexpr std::size_t block_points = 512;
  std::array<std::vector<double>, 4> pending;  // year, r or h [km], colatitude, longitude [deg]
  for (std::vector<double>& column : pending) column.reserve(block_points);
  std::vector<double> block_B(3 * block_points);
  auto write_pending = [&] {
    const std::size_t count = pending[0].size();
    eval.field_NED_years(count, pending[0].data(), pending[1].data(), pending[2].data(),
                         pending[3].data(), block_B.data());
    for (std::size_t p = 0; p < count && !write_failed; ++p) {
      const double v[4] = {pending[0][p], pending[1][p], pending[2][p], pending[3][p]};
      const dipole::Vector3<double> B_nT =
          dipole::Vector3<double>(block_B[3 * p], block_B[3 * p + 1], block_B[3 * p + 2]) *
          static_cast<double>(dipole::constants::nanotesla_per_tesla);
      const double deg = 180.0 / double(dipole::constants::pi);
      double row[4 + 3 + 4 + 3 + 9] = {B_nT[0], B_nT[1], B_nT[2], B_nT.norm()};
      std::size_t n = 4;
      if (opt.elements) {
        const dipole::magnetic_elements<double> e =
            dipole::magnetic_elements_from_NED<double>(B_nT);
        row[n++] = e.declination_rad * deg, row[n++] = e.inclination_rad * deg;
        row[n++] = e.horizontal;
      }
      if (opt.sv || opt.gradient) {
        ned_derivatives d{dipole::Vector3<double>::Constant(std::nan("")),
                          dipole::Matrix3<double>::Constant(std::nan(""))};
        if (eval.prepare(v[0])) d = eval.block_derivatives(p, v[1], v[2], v[3]);  // accepted
        if (opt.sv) {
          const dipole::Vector3<double> sv_nT =
              d.sv_T_per_yr * static_cast<double>(dipole::constants::nanotesla_per_tesla);
          row[n++] = sv_nT[0], row[n++] = sv_nT[1], row[n++] = sv_nT[2];
          row[n++] = B_nT.dot(sv_nT) / row[3];  // dF/dt = B . dB/dt / F
          if (opt.elements) {
            const dipole::magnetic_element_rates<double> r =
                dipole::magnetic_element_rates_from_NED<double>(B_nT, sv_nT);
            row[n++] = r.declination_rad * deg, row[n++] = r.inclination_rad * deg;
            row[n++] = r.horizontal;
          }
        }
        if (opt.gradient) {
          // T/m -> nT/km: 1e9 nT/T x 1e3 m/km.
          const double nT_km_per_T_m =
              static_cast<double>(dipole::constants::nanotesla_per_tesla) * 1000.0;
          for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k) row[n++] = d.G_T_m(i, k) * nT_km_per_T_m;
        }
      }
      if (!out.row(row, n)) write_failed = true;
    }
    for (std::vector<double>& column : pending) column.clear();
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
    if (!eval.accepts(v[0])) {  // cannot happen after the range check; kept as a guard
      bad("decimal_year " + shortest(v[0]) + ": the model refuses it");
      return;
    }
    if (v[0] > set.warn_after_year) ++late_lines;
    for (int c = 0; c < 4; ++c) pending[std::size_t(c)].push_back(v[c]);
    if (pending[0].size() == block_points) write_pending();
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
  if (!write_failed && !pending[0].empty()) write_pending();
  if (!write_failed && !out.flush()) write_failed = true;

  if (write_failed) {
    std::fprintf(stderr, "%s: error writing %s: %s\n", program, target.display_name().c_str(),
                 std::strerror(out.error()));
    target.abandon();
    return 1;
  }
  if (read_error) {
    std::fprintf(stderr, "%s: error reading standard input\n", program);
    target.abandon();
    return 1;
  }
  if (late_lines > 0)
    std::fprintf(stderr,
                 "%s: warning: %lld line(s) after %s: %s's secular variation is extrapolated "
                 "beyond its span\n",
                 program, late_lines, shortest(set.warn_after_year).c_str(), set.display_name);
  if (bad_lines > 0) {
    if (bad_lines > max_messages)
      std::fprintf(stderr, "%s: ... %lld bad lines in all\n", program, bad_lines);
    std::fprintf(stderr, "%s: %lld bad line(s) skipped\n", program, bad_lines);
    target.abandon();  // a file is all good lines or nothing; standard output has them already
    return 2;
  }
  if (!target.commit(error, false)) {
    std::fprintf(stderr, "%s: %s\n", program, error.c_str());
    return 1;
  }
  return 0;
}
