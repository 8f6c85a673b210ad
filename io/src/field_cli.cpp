// The definitions of field_cli.hpp's functions, compiled once into dipole::io.
#include "dipole/io/field_cli.hpp"

namespace dipole::io {

std::vector<flag> field_flags(field_request& r) {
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

parse_outcome parse_field_args(int argc, const char* const* argv, field_request& r) {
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

std::string model_file_error(const field_request& r, const igrf_coefficient_set& set,
                             const std::string& source) {
  (void)source;  // the one check left names --max-degree
  if (!r.max_degree) return {};
  return model_degree_error("--max-degree", *r.max_degree, set);
}

}  // namespace dipole::io
