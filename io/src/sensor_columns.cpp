// The definitions of sensor_columns.hpp's functions, compiled once into dipole::io.
#include "dipole/io/sensor_columns.hpp"

namespace dipole::io {

std::vector<flag> sensor_flags(sensor_options& o) {
  const std::string quaternion = "qw,qx,qy,qz: four finite numbers, norm 1 within 1e-6";
  return section(
      "Attitude and magnetometer",
      {
          text_flag("--attitude", "a CSV file path (utc,qw,qx,qy,qz)", o.attitude_file)
              .help("C_BN from N = GCRF to the body, as quaternions (SLERP between them)"),
          text_flag("--attitude-inertial", quaternion, o.attitude_inertial)
              .value("Q")
              .help("a fixed C_BN as qw,qx,qy,qz"),
          switch_flag("--attitude-orbit", o.attitude_orbit)
              .help("body axes = the orbit frame's (see --frame orbit)"),
          real_flag("--mag-noise", "T/sqrt(Hz)", 0.0, bound::closed, 1e-3, bound::closed,
                    o.noise_T_rtHz)
              .value("D")
              .help("white-noise density; sigma per sample D sqrt(f_s / 2), f_s = 1 / step", "0"),
          text_flag("--mag-bias", "X,Y,Z: three finite numbers (T)", o.bias)
              .value("X,Y,Z")
              .help("constant bias, sensor axes [T]", "0,0,0"),
          text_flag("--mag-drift", "SIGMA_T,TAU_S: sigma >= 0 (T), tau > 0 (s)", o.drift)
              .value("SIGMA,TAU")
              .help("Gauss-Markov bias drift: steady-state sigma [T], correlation time [s]",
                    "none"),
          text_flag("--mag-matrix", "m11,m12,m13,m21,...,m33: nine finite numbers, row by row",
                    o.matrix)
              .value("M")
              .help("scale, misalignment, soft iron M (m_S = M C_SB B_B + ...)", "identity"),
          text_flag("--mag-mount", quaternion, o.mount)
              .value("Q")
              .help("the mounting C_SB as qw,qx,qy,qz", "1,0,0,0"),
          real_flag("--mag-lsb", "T", 0.0, bound::open, 1.0, bound::closed, o.lsb_T)
              .value("T")
              .help("quantisation step (round to nearest)", "none"),
          real_flag("--mag-range", "T", 0.0, bound::open, 1.0, bound::closed, o.range_T)
              .value("T")
              .help("saturation at +-T (the top whole LSB with --mag-lsb)", "none"),
          integer_flag("--seed", "seed", 0, INT64_MAX, o.seed)
              .help("the noise seed: (seed, k, axis) fixes every random number"),
          real_flag("--sun-sensor", "rad", 0.0, bound::closed, 1.0, bound::closed, o.sun_noise_rad)
              .value("NOISE_RAD")
              .help("a Sun sensor of this noise per axis: sx_B,sy_B,sz_B (NaN in the umbra), "
                    "sun_lit (the disc's lit fraction)",
                    "none"),
      });
}

}  // namespace dipole::io

namespace dipole::io {

namespace detail {

bool parse_list(const std::string& flag_name, const std::string& text, std::size_t n,
                const std::string& allowed, double* out, std::string& why) {
  const std::vector<std::string_view> f = split(text, ',');
  if (f.size() != n) {
    why = flag_name + " '" + printable(text) + "' has " + std::to_string(f.size()) +
          " numbers; allowed: " + allowed;
    return false;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!parse_finite_double(f[i], out[i])) {
      why = flag_name + ": '" + printable(f[i]) + "' is not a finite number; allowed: " + allowed;
      return false;
    }
  return true;
}

std::string quaternion_problem_text(const std::string& where, const attitude_error& e) {
  std::string text = where + ": ";
  if (e.problem == attitude_problem::quaternion_not_unit)
    text += "the quaternion's norm is " + shortest(e.value) + "; allowed: norm 1 within 1e-6";
  else
    text += std::string(to_string(e.problem)) + " (value " + shortest(e.value) + ")";
  return text;
}

}  // namespace detail
}  // namespace dipole::io
