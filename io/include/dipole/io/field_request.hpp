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

namespace dipole::io {

/// The fields of a field_request, to name them in its errors.
enum class field_request_field { frame, model, max_degree, elements, sv, gradient, output };

struct field_request {
  /// geocentric: points as radius, colatitude, longitude; geodetic: as height above the WGS84
  /// ellipsoid and geodetic colatitude. The output is in that north/east/down frame.
  dipole::ned_kind frame = dipole::ned_kind::geocentric;
  model_kind model = model_kind::igrf;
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
    {"max_degree", field_request_field::max_degree},
    {"elements", field_request_field::elements},
    {"sv", field_request_field::sv},
    {"gradient", field_request_field::gradient},
    {"output", field_request_field::output},
};

/// The range of max_degree: the highest degree of all models (validate() checks the model's).
inline integer_range field_max_degree_range() {
  return {1, max_degree_of_all_models(), "degree; " + degrees_by_model_text()};
}

/// The degree the model is truncated at: max_degree, or the model's full degree.
inline int field_max_degree(const field_request& r) noexcept {
  return r.max_degree ? *r.max_degree : set_of(r.model).max_degree;
}

inline request_error<field_request_field> field_request::validate() const {
  using f = field_request_field;
  request_error<f> e;
  if (!max_degree) return e;
  if (!check_range(f::max_degree, std::int64_t(*max_degree), field_max_degree_range(), e)) return e;
  // The epoch dipole has no degree to truncate; a series takes its own set's degrees.
  if (model == model_kind::dipole)
    return refuse(request_problem::combination, {f::max_degree, f::model},
                  "{0} applies to igrf and wmm; allowed: with {1} igrf or {1} wmm");
  std::string why = model_degree_error("{0}", *max_degree, set_of(model));
  if (!why.empty()) return refuse(request_problem::model_range, {f::max_degree}, std::move(why));
  return e;
}

}  // namespace dipole::io
