#pragma once
// The dipole-field command line: its flags and the checks across them. Separate from main() so
// that the Python module (python/src/module.cpp) takes the same options with the same messages.

#include <cstdint>
#include <string>
#include <vector>

#include "dipole/igrf.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/point_line.hpp"
#include "dipole/sh_model.hpp"

namespace dipole::io {

struct field_options {
  bool geodetic = false;
  std::string model = "igrf";
  std::int64_t max_degree = 0;  ///< 0: not given, the model's full degree
  bool elements = false;        ///< append D, I, H (and with --sv their rates)
  bool sv = false;              ///< append the secular variation columns
  bool gradient = false;        ///< append the nine gradient columns
  std::string output;           ///< empty: standard output
  std::string model_file;       ///< --model-file: a coefficient file read at run time, or empty
};

/// The degree the model is truncated at: --max-degree, or the model's full degree.
inline int field_max_degree(const field_options& opt) {
  return opt.max_degree > 0 ? int(opt.max_degree) : set_of_model(opt.model).max_degree;
}

// dipole-field's flags, storing into `opt`: the parser's table and the source of --help.
inline std::vector<flag> field_flags(field_options& opt) {
  point_field_spec geodetic[4];
  point_field_specs(true, geodetic);
  return flag_table({section(
      "Options",
      {
          switch_flag("--geodetic", opt.geodetic)
              .help("the second field is the altitude above the WGS84 ellipsoid in km, " +
                    range_text(geodetic[1]) +
                    ", and the third the geodetic colatitude; the output is in the geodetic "
                    "north/east/down frame. WGS84: a = 6378137 m, 1/f = 298.257223563 (exact, "
                    "not the official program's rounded a^2, b^2)"),
          choice_flag("--model", {"igrf", "dipole", "wmm"}, opt.model)
              .help(std::string("igrf: the full ") + igrf14.display_name +
                    " field; dipole: the epoch's centred dipole only (degree 1 of " +
                    igrf14.display_name + "); wmm: " + wmm2025.display_name + ", decimal_year in " +
                    years_text(wmm2025)),
          text_flag("--model-file", "a WMM .COF file or an IAGA IGRF table", opt.model_file)
              .help("the model read from FILE at run time instead of a built-in one (not with "
                    "--model): any degree up to " +
                    std::to_string(sh_max_degree<double>) +
                    ", its own epochs, time rule and span (a .COF: its epoch to 5 years on; an "
                    "IGRF table: as IGRF-14's); --gradient up to degree 13"),
          integer_flag("--max-degree",
                       "degree; " + degrees_by_model_text() + ", --model-file [1, its degree]", 1,
                       sh_max_degree<double>, opt.max_degree)
              .help("truncate the model at degree N (not with --model dipole)",
                    "the model's full degree"),
          switch_flag("--elements", opt.elements)
              .help("append the magnetic elements D_deg,I_deg,H_nT: declination (east of the "
                    "frame's north), inclination (positive down), horizontal intensity; D is "
                    "nan where H = 0, and at a pole it is measured from the given meridian"),
          switch_flag("--sv", opt.sv)
              .help("append the secular variation dX_nT_yr,dY_nT_yr,dZ_nT_yr,dF_nT_yr: the "
                    "field's rate of change at the fixed point under the model's time rule "
                    "(at an epoch, the rate of the 5 years that start there)"),
          switch_flag("--gradient", opt.gradient)
              .help("append the gradient tensor dX_dN_nT_km,...,dZ_dD_nT_km, row-major: the "
                    "rate of change of each output component along the output's north, east "
                    "and down, in that basis held fixed, in nT/km (symmetric, trace zero)"),
          text_flag("--output", "a file path, or - for standard output", opt.output)
              .alias("-o")
              .help("write FILE atomically (a temporary beside it, renamed into place after "
                    "the last line); after a bad input line FILE is not written and an "
                    "existing one is kept",
                    "stdout"),
      })});
}

/// The checks across flags after parsing: an empty string, or the one-line reason.
inline std::string field_options_error(const field_options& opt,
                                       const std::vector<std::string>& given) {
  if (!opt.model_file.empty()) {
    if (was_given(given, "--model"))
      return "--model-file and --model: allowed: one of them (the file is the model)";
    return {};  // --max-degree and --gradient are checked once the file is read
  }
  return max_degree_for_model_error(opt.model, was_given(given, "--max-degree"), opt.max_degree);
}

/// --max-degree and --gradient against a model read from a file: empty, or the reason. The
/// gradient is offered up to degree 13 (the built-in path, field_evaluator::fits_series).
inline std::string model_file_error(const field_options& opt, const std::vector<std::string>& given,
                                    const igrf_coefficient_set& set) {
  if (opt.gradient && set.max_degree > dipole::detail::igrf_storage_degree)
    return std::string("--gradient with --model-file of degree ") + std::to_string(set.max_degree) +
           " (" + set.display_name + "): allowed: a model file of degree 13 or less";
  if (!was_given(given, "--max-degree")) return {};
  return model_degree_error("--max-degree", opt.max_degree, set);
}

}  // namespace dipole::io
