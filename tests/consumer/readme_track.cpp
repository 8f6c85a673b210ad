// The README's "a TLE or an ephemeris to the field at a UTC time", built by a downstream project
// and run: the block between the markers is the README's, line for line (tests/test_app_help.cpp
// checks it), so the README's code compiles against the installed headers.
#include <dipole/dipole.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string_view>

namespace {

// The ISS element set of Vallado's SGP4 verification (tests/data/tle_track_sets.tle), epoch
// 2008-09-20 12:25:40 UTC.
constexpr std::string_view line1 =
    "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927";
constexpr std::string_view line2 =
    "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537";

// |B| at 300-500 km lies within 15-65 uT everywhere: the surface field's 22-67 uT times
// (a / r)^3 for r - a in [300, 500] km is 15.7-58.6 uT.
bool plausible(const Eigen::Vector3d& B_T) { return B_T.norm() > 15e-6 && B_T.norm() < 65e-6; }

int run() {
  // An ephemeris's state in GCRF [m, m/s]: a 500 km circular orbit inclined 51.6 degrees.
  const double r0 = 6878137.0, speed = std::sqrt(3.986004418e14 / r0), inc = 0.9006;
  const Eigen::Vector3d r_N(r0, 0.0, 0.0);
  const Eigen::Vector3d v_N(0.0, speed * std::cos(inc), speed * std::sin(inc));

  // README begin
  dipole::tle t;
  if (!dipole::parse_tle(line1, line2, t).ok()) return 2;  // the error names line and column
  const dipole::sgp4 sat(t);                               // SGP4/SDP4, WGS-72: TEME states, SI
  const auto utc = dipole::utc_to_julian_date({2008, 9, 20, 13, 0, 0.0});  // check utc.ok()
  const dipole::sgp4_result s = sat.propagate_s(dipole::seconds_since_epoch(t, utc.value));
  const auto series = std::make_unique<dipole::igrf_series<double>>(13);  // IGRF-14, 250 KB, once
  const dipole::trajectory_igrf_model<double> igrf(*series);
  const auto f = dipole::field_along_trajectory(igrf, utc.value, s.value.position_m,
                                                s.value.velocity_m_s, dipole::state_frame::teme,
                                                dipole::field_frame::ned, false);  // f.B_T [T]
  // An ephemeris instead: its state r_N [m], v_N [m/s] in GCRF (or EME2000, TEME, ITRF):
  const auto g =
      dipole::field_along_trajectory(igrf, utc.value, r_N, v_N, dipole::state_frame::gcrf,
                                     dipole::field_frame::orbit, true);  // and dB/dt
  // README end

  if (!utc.ok() || !s.ok() || !f.ok() || !g.ok()) return 1;
  std::printf("ISS, NED [T]: %.9g %.9g %.9g\n", f.B_T[0], f.B_T[1], f.B_T[2]);
  std::printf("GCRF state, orbit frame [T]: %.9g %.9g %.9g\n", g.B_T[0], g.B_T[1], g.B_T[2]);
  // A LEO field, and a LEO rate: in the orbit frame |dB/dt| <= |grad B| |v| + the frame's turn
  // w0 |B| + the Earth's we |B|, with |grad B| ~ 3 |B| / r and |v| / r = w0 = 1.11e-3 /s at
  // 500 km: (4 w0 + we) |B| < (4.43e-3 + 0.07e-3) /s * 58.6 uT = 0.26 uT/s.
  return plausible(f.B_T) && plausible(g.B_T) && g.dB_dt_T_s.norm() > 0 && g.dB_dt_T_s.norm() < 3e-7
             ? 0
             : 1;
}

}  // namespace

int main() { return run(); }
