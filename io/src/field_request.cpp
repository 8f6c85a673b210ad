// The definitions of field_request.hpp's functions, compiled once into dipole::io.
#include "dipole/io/field_request.hpp"

namespace dipole::io {

request_error<field_request_field> field_request::validate() const {
  using f = field_request_field;
  request_error<f> e;
  if (!max_degree) return e;
  if (!check_range(f::max_degree, std::int64_t(*max_degree), field_max_degree_range(), e)) return e;
  check_model_degree(*max_degree, model, model_file, f::max_degree, f::model, e);
  return e;
}

}  // namespace dipole::io
