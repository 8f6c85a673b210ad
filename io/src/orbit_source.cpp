// The definitions of orbit_source.hpp's functions, compiled once into dipole::io.
#include "dipole/io/orbit_source.hpp"

namespace dipole::io {

dipole::interpolated_state<double> segment_state_at(const ephemeris_segment& seg, double t) {
  const dipole::trajectory_view<double> view{seg.t_s.data(), seg.r_m.data(), seg.v_m_s.data(),
                                             seg.t_s.size()};
  if (seg.interpolation == interpolation_kind::hermite) return dipole::interpolate_hermite(view, t);
  dipole::interpolated_state<double> st = dipole::interpolate_lagrange(view, t, seg.degree);
  const dipole::trajectory_view<double> vel{seg.t_s.data(), seg.v_m_s.data(), nullptr,
                                            seg.t_s.size()};
  st.velocity = dipole::interpolate_lagrange(vel, t, seg.degree).position;
  return st;
}

bool orbit_state_at(const orbit_source& o, const tai_instant& when, dipole::Vector3<double>& r,
                    dipole::Vector3<double>& v, dipole::state_frame& frame, std::string& why) {
  const dipole::tai_seconds at = dipole::split(when);
  if (o.sgp4) {
    const dipole::sgp4_result s = tle_state_at(*o.sgp4, o.tle->gp, at);
    if (!s.ok()) {
      why = o.name + ": SGP4 fails at " + utc_text_us(at) + ": " + sgp4_failure_text(s.error);
      return false;
    }
    r = s.value.position_m;
    v = s.value.velocity_m_s;
    frame = dipole::state_frame::teme;
    return true;
  }
  const double t = dipole::seconds_between(o.eph.origin, when);
  for (const ephemeris_segment& seg : o.eph.segments) {
    if (!(t >= dipole::seconds_between(o.eph.origin, seg.useable_start) &&
          t <= dipole::seconds_between(o.eph.origin, seg.useable_stop)))
      continue;
    const dipole::interpolated_state<double> st = segment_state_at(seg, t);
    if (!st.ok()) break;
    r = st.position;
    v = st.velocity;
    frame = seg.frame;
    return true;
  }
  std::string spans;
  for (std::size_t s = 0; s < o.eph.segments.size(); ++s)
    spans += (s ? ", " : "") + utc_text_us(dipole::split(o.eph.segments[s].useable_start)) +
             " to " + utc_text_us(dipole::split(o.eph.segments[s].useable_stop));
  why = "the time " + utc_text_us(at) + " is outside the span of " + o.name + ": " + spans;
  return false;
}

}  // namespace dipole::io
