// The definitions of field_request.hpp's functions, compiled once into dipole::io.
#include "dipole/io/field_request.hpp"

namespace dipole::io {

request_error<field_request_field> field_request::validate() const {
  using f = field_request_field;
  request_error<f> e;
  if (!max_degree) return e;
  if (!check_range(f::max_degree, std::int64_t(*max_degree), field_max_degree_range(), e)) return e;
  if (!model_file.empty()) return e;  // the file's degree is known once it is read
  // The epoch dipole has no degree to truncate; a series takes its own set's degrees.
  if (model == model_kind::dipole)
    return refuse(request_problem::combination, {f::max_degree, f::model},
                  "{0} applies to igrf and wmm; allowed: with {1} igrf or {1} wmm");
  std::string why = model_degree_error("{0}", *max_degree, set_of(model));
  if (!why.empty()) return refuse(request_problem::model_range, {f::max_degree}, std::move(why));
  return e;
}

}  // namespace dipole::io
