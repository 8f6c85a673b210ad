#pragma once
// The dipole-field command line: its flags, which fill a field_request (field_request.hpp), and
// the name of each field as a flag. Separate from main() so tests can drive it.

#include <cstdint>
#include <string>
#include <vector>

#include "dipole/igrf.hpp"
#include "dipole/io/field_evaluator.hpp"
#include "dipole/io/field_request.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/point_line.hpp"
#include "dipole/sh_model.hpp"

namespace dipole::io {

/// Each field of the request as the command line names it (its flag).
inline constexpr named<field_request_field> field_flag_names[] = {
    {"--geodetic", field_request_field::frame},
    {"--model", field_request_field::model},
    {"--model-file", field_request_field::model_file},
    {"--max-degree", field_request_field::max_degree},
    {"--elements", field_request_field::elements},
    {"--sv", field_request_field::sv},
    {"--gradient", field_request_field::gradient},
    {"--output", field_request_field::output},
};

// dipole-field's flags, storing into `opt`: the parser's table and the source of --help.
inline std::vector<flag> field_flags(field_request& r) {
  point_field_spec geodetic[4];
  point_field_specs(true, geodetic);
  return flag_table({section(
      "Options",
      {
          switch_flag("--geodetic", r.frame, dipole::ned_kind::geodetic)
              .help("the second field is the altitude above the WGS84 ellipsoid in km, " +
                    range_text(geodetic[1]) +
                    ", and the third the geodetic colatitude; the output is in the geodetic "
                    "north/east/down frame. WGS84: a = 6378137 m, 1/f = 298.257223563 (exact, "
                    "not the official program's rounded a^2, b^2)"),
          choice_flag("--model", field_model_names, r.model)
              .help(std::string("igrf: the full ") + igrf14.display_name +
                    " field; dipole: the epoch's centred dipole only (degree 1 of " +
                    igrf14.display_name + "); wmm: " + wmm2025.display_name + ", decimal_year in " +
                    years_text(wmm2025) + wmmhr_help()),
          text_flag("--model-file", "a WMM .COF file, an IAGA IGRF table or an SHC file",
                    r.model_file)
              .help("the model read from FILE at run time instead of a built-in one (not with "
                    "--model): any degree up to " +
                    std::to_string(sh_max_degree<double>) +
                    ", its own epochs, time rule and span (a .COF: its epoch to 5 years on; an "
                    "IGRF table: as IGRF-14's); --gradient up to degree 13"),
          integer_flag("--max-degree", field_max_degree_range(), r.max_degree)
              .help("truncate the model at degree N (not with --model dipole)",
                    "the model's full degree"),
          switch_flag("--elements", r.elements)
              .help("append the magnetic elements D_deg,I_deg,H_nT: declination (east of the "
                    "frame's north), inclination (positive down), horizontal intensity; D is "
                    "nan where H = 0, and at a pole it is measured from the given meridian"),
          switch_flag("--sv", r.sv)
              .help("append the secular variation dX_nT_yr,dY_nT_yr,dZ_nT_yr,dF_nT_yr: the "
                    "field's rate of change at the fixed point under the model's time rule "
                    "(at an epoch, the rate of the 5 years that start there)"),
          switch_flag("--gradient", r.gradient)
              .help("append the gradient tensor dX_dN_nT_km,...,dZ_dD_nT_km, row-major: the "
                    "rate of change of each output component along the output's north, east "
                    "and down, in that basis held fixed, in nT/km (symmetric, trace zero)"),
          text_flag("--output", "a file path, or - for standard output", r.output)
              .alias("-o")
              .help("write FILE atomically (a temporary beside it, renamed into place after "
                    "the last line); after a bad input line FILE is not written and an "
                    "existing one is kept",
                    "stdout"),
      })});
}

/// Parses argv into `r` and validates it; every error one line naming the flag.
inline parse_outcome parse_field_args(int argc, const char* const* argv, field_request& r) {
  std::vector<std::string> given;
  parse_outcome outcome = parse_flags(argc, argv, field_flags(r), given);
  if (outcome.status != parse_status::run) return outcome;
  // The request holds a model word whether or not --model was given: the flag is what conflicts.
  if (!r.model_file.empty() && was_given(given, "--model"))
    return {parse_status::error,
            "--model-file and --model: allowed: one of them (the file is the model)"};
  const request_error<field_request_field> e = r.validate();
  if (!e.ok()) return {parse_status::error, message(e, field_flag_names)};
  return {};
}

/// --max-degree against a model read from a file: empty, or the reason. (--gradient is offered
/// for every file: the built-in path's for one that fits it, the run-time model's otherwise.)
/// `source` names where the model came from: "--model-file", or "--model wmmhr".
inline std::string model_file_error(const field_request& r, const igrf_coefficient_set& set,
                                    const std::string& source = "--model-file") {
  (void)source;  // the one check left names --max-degree
  if (!r.max_degree) return {};
  return model_degree_error("--max-degree", *r.max_degree, set);
}

}  // namespace dipole::io
