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
std::vector<flag> field_flags(field_request& r);

/// Parses argv into `r` and validates it; every error one line naming the flag.
parse_outcome parse_field_args(int argc, const char* const* argv, field_request& r);

/// --max-degree against a model read from a file: empty, or the reason. (--gradient is offered
/// for every file: the built-in path's for one that fits it, the run-time model's otherwise.)
/// `source` names where the model came from: "--model-file", or "--model wmmhr".
std::string model_file_error(const field_request& r, const igrf_coefficient_set& set,
                             const std::string& source = "--model-file");

}  // namespace dipole::io
