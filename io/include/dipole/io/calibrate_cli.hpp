#pragma once
// dipole-calibrate's command line: its options and flag table (the orbit as dipole-track
// takes it: --ephemeris, --oem, --tle, --gp with the set's selectors), and the check of the
// inputs given together.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dipole/io/flag_parser.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/tle_source.hpp"
#include "dipole/io/track_request.hpp"

namespace dipole::io {

struct calibrate_options {
  std::string readings;   ///< --readings FILE
  std::string ephemeris;  ///< --ephemeris FILE
  std::string oem;        ///< --oem FILE
  dipole::state_frame ephemeris_frame = dipole::state_frame::gcrf;
  tle_options tle;  ///< --tle, --gp, --norad, --name, --object-id
  model_kind model = model_kind::igrf;
  std::optional<double> noise_sigma_T;  ///< --noise-nT, in T
  bool json = false;
};

inline double tesla_of_nT(double nT) { return nT * 1e-9; }

/// The flags, in --help order, writing into o.
std::vector<flag> calibrate_flags(calibrate_options& o);

/// What is wrong with the inputs given together (empty if nothing): --readings, and exactly
/// one orbit; the selectors only with --tle or --gp; --ephemeris-frame only with --ephemeris.
std::string calibrate_options_error(const std::vector<std::string>& given);

}  // namespace dipole::io
