#pragma once
// An orbit read as dipole-track reads it (--ephemeris, --oem, --tle, --gp: ephemeris_file.hpp,
// tle_source.hpp), and its state at any instant: an ephemeris interpolated within the useable
// span of a segment (cubic Hermite, or Lagrange of the segment's degree on positions and on
// velocities, the OEM convention), a TLE or GP set propagated with SGP4. For dipole-calibrate,
// which needs the state at each reading's own time.
#include <optional>
#include <string>

#include "dipole/io/ephemeris_file.hpp"
#include "dipole/io/tle_source.hpp"
#include "dipole/sgp4.hpp"
#include "dipole/trajectory_interpolation.hpp"

namespace dipole::io {

struct orbit_source {
  ephemeris eph;                  ///< the states (an ephemeris), or empty with a TLE
  std::optional<tle_source> tle;  ///< --tle or --gp: the element set
  std::optional<dipole::sgp4> sgp4;
  std::string name;  ///< for messages: the path (and the catalogue number)
};

/// The state at `when`: position [m], velocity [m/s] and their frame. False with `why` (one
/// line: the time and the span, or SGP4's error) where there is none.
inline bool orbit_state_at(const orbit_source& o, const tai_instant& when,
                           dipole::Vector3<double>& r, dipole::Vector3<double>& v,
                           dipole::state_frame& frame, std::string& why) {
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
    const dipole::trajectory_view<double> view{seg.t_s.data(), seg.r_m.data(), seg.v_m_s.data(),
                                               seg.t_s.size()};
    dipole::interpolated_state<double> st;
    if (seg.interpolation == interpolation_kind::hermite) {
      st = dipole::interpolate_hermite(view, t);
    } else {
      st = dipole::interpolate_lagrange(view, t, seg.degree);
      const dipole::trajectory_view<double> vel{seg.t_s.data(), seg.v_m_s.data(), nullptr,
                                                seg.t_s.size()};
      st.velocity = dipole::interpolate_lagrange(vel, t, seg.degree).position;
    }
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
