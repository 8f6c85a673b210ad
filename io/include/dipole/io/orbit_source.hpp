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

/// The state at `t` (seconds from the ephemeris' origin) within `seg`, interpolated as the
/// segment says: cubic Hermite, or Lagrange of its degree on the positions and, as their own
/// series, on the velocities (the OEM convention; not the positions' derivative).
dipole::interpolated_state<double> segment_state_at(const ephemeris_segment& seg, double t);

/// The state at `when`: position [m], velocity [m/s] and their frame. False with `why` (one
/// line: the time and the span, or SGP4's error) where there is none.
bool orbit_state_at(const orbit_source& o, const tai_instant& when, dipole::Vector3<double>& r,
                    dipole::Vector3<double>& v, dipole::state_frame& frame, std::string& why);

}  // namespace dipole::io
