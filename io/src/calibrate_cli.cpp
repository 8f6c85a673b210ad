// The definitions of calibrate_cli.hpp's functions, compiled once into dipole::io.
#include "dipole/io/calibrate_cli.hpp"

namespace dipole::io {

std::vector<flag> calibrate_flags(calibrate_options& o) {
  flag name = text_flag("--name", "an OBJECT_NAME", o.tle.name)
                  .help("the --gp set of this OBJECT_NAME (exact)");
  name.value_name = "TEXT";
  flag id = text_flag("--object-id", "a COSPAR designator, e.g. 2026-123A", o.tle.object_id)
                .help("the --gp set of this OBJECT_ID (exact)");
  id.value_name = "ID";
  return flag_table(
      {section("Input",
               {
                   text_flag("--readings", "a CSV file path", o.readings)
                       .help("the magnetometer readings: a header naming utc,mx_S_T,my_S_T,"
                             "mz_S_T (see above)"),
                   text_flag("--ephemeris", "a CSV file path", o.ephemeris)
                       .help("the orbit as dipole-track's --ephemeris"),
                   text_flag("--oem", "a CCSDS OEM (KVN) file path", o.oem)
                       .help("the orbit as a CCSDS OEM"),
                   choice_flag("--ephemeris-frame", state_frame_names, o.ephemeris_frame)
                       .help("the frame of the --ephemeris states (an OEM names its own)"),
                   text_flag("--tle", "a TLE file path", o.tle.path)
                       .help("the orbit as element sets propagated with SGP4"),
                   text_flag("--gp", "a file of GP element sets", o.tle.gp_path)
                       .help("OMM KVN or XML, JSON, CSV or TLEs, as dipole-track's --gp"),
                   norad_flag(o.tle.norad, o.tle.norad_given)
                       .help("the --tle or --gp set with this catalogue number",
                             "--tle: the first set; --gp: the only one"),
                   std::move(name),
                   std::move(id),
               }),
       section("Model and estimate",
               {
                   choice_flag("--model", track_model_names, o.model)
                       .help(std::string("the reference field's model, as dipole-track's "
                                         "(igrf: ") +
                             dipole::igrf14.display_name + ")"),
                   real_flag("--noise-nT", "nT", 0.0, bound::open, 1e6, bound::closed,
                             o.noise_sigma_T, tesla_of_nT)
                       .help("the white noise's sigma per axis per reading (dipole-track's "
                             "--mag-noise density times sqrt(f_s / 2))",
                             "estimated from the residuals"),
               }),
       section("Output", {
                             switch_flag("--json", o.json).help("JSON instead of text"),
                         })});
}

std::string calibrate_options_error(const std::vector<std::string>& given) {
  if (!was_given(given, "--readings")) return "give --readings FILE (the magnetometer readings)";
  std::vector<std::string> inputs;
  for (const char* n : {"--ephemeris", "--oem", "--tle", "--gp"})
    if (was_given(given, n)) inputs.push_back(n);
  if (inputs.empty())
    return "give the orbit: one of --ephemeris FILE, --oem FILE, --tle FILE or --gp FILE";
  if (inputs.size() > 1)
    return inputs[0] + " and " + inputs[1] + " are exclusive; allowed: one orbit";
  const bool elements = inputs[0] == "--tle" || inputs[0] == "--gp";
  if (was_given(given, "--norad") && !elements)
    return "--norad selects a --tle or --gp set; allowed: with --tle or --gp";
  for (const char* n : {"--name", "--object-id"})
    if (was_given(given, n) && inputs[0] != "--gp")
      return std::string(n) + " selects a --gp set; allowed: with --gp";
  if (was_given(given, "--ephemeris-frame") && inputs[0] != "--ephemeris")
    return "--ephemeris-frame applies to --ephemeris; allowed: with --ephemeris";
  return {};
}

}  // namespace dipole::io
