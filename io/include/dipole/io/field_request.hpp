#pragma once
// A dipole-field run as a typed request: the frame of the points (geocentric or geodetic
// north/east/down), the model and its degree, the columns to append, and validate(). The
// command line fills it from its flags (field_cli.hpp), the Python module from its arguments;
// each names the fields its own way (request.hpp). The points themselves are the input, checked
// line by line (point_line.hpp).

#include <optional>
#include <string>

#include "dipole/io/model_sets.hpp"
#include "dipole/io/request.hpp"
#include "dipole/ned_field.hpp"
#include "dipole/sh_model.hpp"

namespace dipole::io {

/// The fields of a field_request, to name them in its errors.
enum class field_request_field {
  frame,
  model,
  model_file,
  max_degree,
  elements,
  sv,
  gradient,
  output
};

struct field_request {
  /// geocentric: points as radius, colatitude, longitude; geodetic: as height above the WGS84
  /// ellipsoid and geodetic colatitude. The output is in that north/east/down frame.
  dipole::ned_kind frame = dipole::ned_kind::geocentric;
  model_kind model = model_kind::igrf;
  /// A coefficient file read at run time (sh_coefficient_file.hpp) instead of `model`, or empty;
  /// max_degree and gradient are checked against it once it is read (model_file_error).
  std::string model_file;
  std::optional<int> max_degree;  ///< unset: the model's full degree
  bool elements = false;          ///< append D, I, H (and with sv their rates)
  bool sv = false;                ///< append the secular variation columns
  bool gradient = false;          ///< append the nine gradient columns
  std::string output;             ///< a path; empty or "-": standard output

  request_error<field_request_field> validate() const;
};

/// The members' names.
inline constexpr named<field_request_field> field_request_field_names[] = {
    {"frame", field_request_field::frame},
    {"model", field_request_field::model},
    {"model_file", field_request_field::model_file},
    {"max_degree", field_request_field::max_degree},
    {"elements", field_request_field::elements},
    {"sv", field_request_field::sv},
    {"gradient", field_request_field::gradient},
    {"output", field_request_field::output},
};

/// The range of max_degree: up to the run-time model's limit (validate() checks a built-in
/// model's degree; a model file's is checked once it is read).
inline integer_range field_max_degree_range() {
  return {1, dipole::sh_max_degree<double>,
          "degree; " + degrees_by_model_text() + ", a model file [1, its degree]"};
}

/// The degree the model is truncated at: max_degree, or the model's full degree.
inline int field_max_degree(const field_request& r) noexcept {
  return r.max_degree ? *r.max_degree : set_of(r.model).max_degree;
}

}  // namespace dipole::io
