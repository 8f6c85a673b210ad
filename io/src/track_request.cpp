// The definitions of track_request.hpp's functions, compiled once into dipole::io.
#include "dipole/io/track_request.hpp"

namespace dipole::io {

dipole::earth_orientation_inputs earth_orientation_of(const track_request& r) noexcept {
  dipole::earth_orientation_inputs eo{r.dut1_s, {r.xp_rad, r.yp_rad}};
  eo.allow_past_leap_second_expiry = true;
  return eo;
}

request_error<track_field> track_request::validate() const {
  using f = track_field;
  using ranges = track_ranges;
  request_error<f> e;
  const bool in_ranges = (!step_s || check_range(f::step, *step_s, ranges::step(), e)) &&
                         (!max_degree || check_range(f::max_degree, std::int64_t(*max_degree),
                                                     ranges::max_degree(), e)) &&
                         check_range(f::dut1, dut1_s, ranges::dut1(), e) &&
                         check_range(f::xp, xp_rad, ranges::polar_motion(), e) &&
                         check_range(f::yp, yp_rad, ranges::polar_motion(), e) &&
                         check_range(f::threads, threads, ranges::threads(), e);
  if (!in_ranges) return e;
  if (max_degree) check_model_degree(*max_degree, model, model_file, f::max_degree, f::model, e);
  return e;
}

}  // namespace dipole::io
