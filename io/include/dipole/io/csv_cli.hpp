#pragma once
// The dipole-csv command line: a table of flags, each parsed strictly and range-checked, that
// fill a csv_request (csv_request.hpp) in its units, and the name of each field as a flag.
// Separate from main() so tests and the fuzzer can drive it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dipole/dipole.hpp"
#include "dipole/io/csv_request.hpp"
#include "dipole/io/field_rows.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/request.hpp"
#include "dipole/io/strict_number.hpp"
#include "dipole/sh_model.hpp"

namespace dipole::io {

/// Each field of the request as the command line names it (its flag).
inline constexpr named<csv_field> csv_flag_names[] = {
    {"--n", csv_field::n},
    {"--inclination-deg", csv_field::inclination},
    {"--r0-km", csv_field::radius},
    {"--altitude-km", csv_field::altitude},
    {"--tilt-deg", csv_field::tilt},
    {"--moment", csv_field::moment},
    {"--mu", csv_field::mu},
    {"--earth-rate", csv_field::earth_rate},
    {"--raan-deg", csv_field::raan},
    {"--arg-lat-deg", csv_field::arg_lat},
    {"--gmst-deg", csv_field::gmst},
    {"--pole-lon-deg", csv_field::pole_lon},
    {"--frame", csv_field::frame},
    {"--rate", csv_field::rate},
    {"--model", csv_field::model},
    {"--model-file", csv_field::model_file},
    {"--epoch", csv_field::epoch},
    {"--max-degree", csv_field::max_degree},
    {"--compare", csv_field::compare},
    {"--compare-model", csv_field::compare_model},
    {"--compare-series", csv_field::compare_series},
    {"--dt", csv_field::dt},
    {"--samples", csv_field::samples},
    {"--t0", csv_field::t0},
    {"--first-index", csv_field::first_index},
    {"--threads", csv_field::threads},
    {"--output", csv_field::output},
    {"--format", csv_field::format},
    {"--no-header", csv_field::no_header},
    {"--sync", csv_field::sync},
};

/// dipole-csv's --model and --compare-model words, in --help order.
inline constexpr named<model_kind> csv_model_names[] = {{"dipole", model_kind::dipole},
                                                        {"igrf", model_kind::igrf},
                                                        {"wmm", model_kind::wmm},
#if defined(DIPOLE_HAS_WMMHR2025)
                                                        {"wmmhr", model_kind::wmmhr}
#endif
};
/// --compare-model's words: the spherical-harmonic models (not the dipole: it is what is compared).
inline constexpr named<model_kind> compare_model_names[] = {{"igrf", model_kind::igrf},
                                                            {"wmm", model_kind::wmm},
#if defined(DIPOLE_HAS_WMMHR2025)
                                                            {"wmmhr", model_kind::wmmhr}
#endif
};

/// The IGRF epoch when --epoch is not given: the set's own.
inline constexpr double default_epoch_year = igrf14.default_epoch_year;

/// The report's value of a parameter, as --help shows it.
inline std::string report_default(long double v) { return shortest(double(v)); }

/// dipole-csv's flags, storing into `opt`: the parser's table and the source of --help.
/// dipole-csv's flags, storing into `r`: the parser's table and the source of --help. The
/// flags in degrees and km convert to the request's radians and metres (rad_of_deg, m_of_km);
/// the others take the field's own range (csv_ranges).
std::vector<flag> csv_flags(csv_request& r);

/// Parses argv into `r` and validates it. Every error is one line that names the flag and what
/// is allowed.
parse_outcome parse_csv_args(int argc, const char* const* argv, csv_request& r);

/// Whether a set read at run time takes the built-in models' path (igrf_derivative_model: the
/// batch, --compare; bit for bit the built-in numbers for a built-in set's file): degree <= 13
/// and at most IGRF-14's epochs. Otherwise dipole::sh_model (the rate from its gradient, and
/// --compare's field: compare_report.hpp takes either model).
inline bool csv_model_file_fits(const igrf_coefficient_set& set) noexcept {
  return set.max_degree <= dipole::detail::igrf_storage_degree &&
         set.num_epochs <= igrf14.num_epochs;
}

/// --epoch and --max-degree against a model read from a file (or WMMHR2025's built-in set, run
/// the same way): empty, or the one-line reason naming the flag. --rate and --compare work at
/// any degree.
std::string csv_model_file_error(const csv_request& r, const igrf_coefficient_set& set);

}  // namespace dipole::io
