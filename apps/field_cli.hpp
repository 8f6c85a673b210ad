#pragma once
// The dipole-field command line: its flags and the checks across them. Separate from main() so
// that the Python module (python/src/module.cpp) takes the same options with the same messages.

#include <cstdint>
#include <string>
#include <vector>

#include "dipole/igrf.hpp"
#include "flag_parser.hpp"
#include "point_line.hpp"

namespace dipole::app {

struct field_options {
  bool geodetic = false;
  std::string model = "igrf";
  std::int64_t max_degree = igrf14.max_degree;
  bool sv = false;        ///< append the secular variation columns
  bool gradient = false;  ///< append the nine gradient columns
  std::string output;     ///< empty: standard output
};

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
          choice_flag("--model", {"igrf", "dipole"}, opt.model)
              .help("igrf: the full IGRF-14 field; dipole: the epoch's centred dipole only "
                    "(degree 1 of IGRF-14)"),
          integer_flag("--max-degree", "IGRF-14 degree", 1, igrf14.max_degree, opt.max_degree)
              .help("truncate IGRF-14 at degree N (not with --model dipole)"),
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
  if (was_given(given, "--max-degree") && opt.model == "dipole")
    return "--max-degree applies to the IGRF; allowed: with --model igrf";
  return {};
}

}  // namespace dipole::app
