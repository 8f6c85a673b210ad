// bdot_example: B-dot detumbling of a rigid body on the report's orbit, with the body-frame
// field and its rate taken from the library.
//
// Model (SI units throughout):
//  - Orbit and field: report_case<double>() (n = 20: circular, i = 90 deg, r0 = 6918.14 km),
//    the tilted dipole in the orbit frame, H_O = orbit_field_model::field_O(t), its rate
//    dH_O/dt = rate_O(t), and the orbit frame's attitude dcm_ON(r_N, v_N) from
//    circular_state_N(p, t).
//  - Body: a rigid body with diagonal inertia J = diag(0.030, 0.032, 0.008) kg m^2 (a 3U
//    CubeSat), attitude q_NB (v_N = q_NB v_B), body rate w (of B relative to N, in B
//    components), starting at w = (0.10, -0.08, 0.06) rad/s (8.1 deg/s).
//  - Field in the body: B_B = dcm_BO H_O, dcm_BO = dcm_BN dcm_ON^T.
//  - Magnetometer rate (default, "analytic"): the library's rate plus the body's rotation,
//        dB_B/dt = dcm_BO dH_O/dt - w_BO x B_B,   w_BO = w - dcm_BO omega_ON_O,
//    i.e. the rate of the body-frame components (dipole::rate_in_turning_frame).
//  - With --magnetometer the field is read through a magnetometer (dipole/magnetometer.hpp,
//    sensor axes = body axes, sampled once per step, f_s = 1 / dt): white noise of density
//    --mag-noise [T/sqrt(Hz)] (sigma = D sqrt(f_s / 2) per sample), a fixed hard-iron bias
//    magnetometer_bias_T = (400, -250, 150) nT, quantisation to --mag-lsb [T] (13 nT by
//    default, a PNI RM3100's step at cycle count 200), noise from --seed; and the rate is the
//    backward difference of two successive readings, (m(t_k) - m(t_k-1)) / dt, as flight
//    software gets it (no command on the first step). The bias cancels in the difference; the
//    noise and the quantisation do not: they set a floor on the rate estimate.
//  - Control: m = -k dB_B/dt [A m^2], k = --gain [A m^2 s/T]; if any axis exceeds the
//    magnetorquers' saturation --m-max [A m^2] (0.2 A m^2 by default), the whole command is
//    scaled down so that its largest axis is at the limit (its direction is kept). The command
//    is computed at the start of each step and held over it (zero-order hold).
//  - Dynamics: torque m x B_B [N m]; Euler's equations J dw/dt = m x B_B - w x J w; attitude
//    dq_NB/dt = q_NB (0, w) / 2; both integrated together by classical RK4 with step --dt, the
//    quaternion renormalised after each step.
// Output CSV: t_s, wx_rad_s, wy_rad_s, wz_rad_s, w_norm_rad_s, Bx_T, By_T, Bz_T (the true
// field, body frame), every --every steps and at the last step. A one-line summary goes to
// stderr.
//
// Exit status: 0 ok; 1 output error; 2 bad arguments.

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "dipole/dipole.hpp"
#include "dipole/io/csv_writer.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/output_target.hpp"
#include "dipole/io/usage.hpp"
#include "dipole/magnetometer.hpp"

namespace {

// What --help says around the flag table (bdot_flags()).
dipole::io::app_info bdot_app_info() {
  dipole::io::app_info info;
  info.program = "bdot_example";
  info.synopsis = "[options]";
  info.about =
      R"(B-dot detumbling of a rigid body (J = diag(0.030, 0.032, 0.008) kg m^2) on the report's orbit
(n = 20), from w = (0.10, -0.08, 0.06) rad/s. Magnetorquer dipole m = -k dB_body/dt, saturated;
the body-frame field and its rate come from the dipole library.

With --magnetometer the controller sees the field through a magnetometer (body axes, read
every step: white noise --mag-noise, a bias of (400, -250, 150) nT, an LSB of --mag-lsb) and
differentiates its readings.

Columns: t_s (s), wx_rad_s, wy_rad_s, wz_rad_s, w_norm_rad_s (body rate, rad/s),
Bx_T, By_T, Bz_T (the true field in body axes, tesla).
)";
  info.epilogue = "Exit status: 0 ok; 1 output error; 2 bad arguments.\n";
  info.version = std::string("bdot_example ") + dipole::version_string;
  return info;
}

struct options {
  double orbits = 3;
  double dt_s = 0.5;
  std::int64_t every = 10;
  double gain = 1e5;   // A m^2 s / T
  double m_max = 0.2;  // A m^2
  bool magnetometer = false;
  double mag_noise = 1e-8;  // T/sqrt(Hz)
  double mag_lsb = 1.3e-8;  // T; 0: no quantisation
  std::int64_t seed = 1;
  std::string output;
};

// bdot_example's flags, storing into `opt`: the parser's table and the source of --help.
std::vector<dipole::io::flag> bdot_flags(options& opt) {
  namespace io = dipole::io;
  constexpr auto open = io::bound::open;
  constexpr auto closed = io::bound::closed;
  return io::flag_table({io::section(
      "Options",
      {
          io::real_flag("--orbits", "orbital periods", 0, open, 100, closed, opt.orbits)
              .help("simulated time"),
          io::real_flag("--dt", "seconds", 0, open, 10, closed, opt.dt_s)
              .help("integration and control step"),
          io::integer_flag("--every", "steps", 1, 1'000'000, opt.every)
              .help("write every N-th step (and the last)"),
          io::real_flag("--gain", "A m^2 s/T", 0, closed, 1e9, closed, opt.gain)
              .help("B-dot gain k"),
          io::real_flag("--m-max", "A m^2", 0, open, 1e3, closed, opt.m_max)
              .help("magnetorquer saturation per axis"),
          io::switch_flag("--magnetometer", opt.magnetometer)
              .help("read the field through a magnetometer, rate by backward difference of "
                    "its readings (default: the true field and the library's rate)"),
          io::real_flag("--mag-noise", "T/sqrt(Hz)", 0, closed, 1e-3, closed, opt.mag_noise)
              .help("with --magnetometer: its white-noise density"),
          io::real_flag("--mag-lsb", "T; 0: none", 0, closed, 1e-3, closed, opt.mag_lsb)
              .help("with --magnetometer: its quantisation step"),
          io::integer_flag("--seed", "seed", 0, INT64_MAX, opt.seed)
              .help("with --magnetometer: the noise seed"),
          io::text_flag("--output", "a file path, or - for standard output", opt.output)
              .alias("-o")
              .help("write FILE atomically (a temporary beside it, renamed into place after "
                    "the last row)",
                    "stdout"),
      })});
}

using dipole::Matrix3;
using dipole::Vector3;
using V3 = Vector3<double>;
using M3 = Matrix3<double>;

// The body: inertia and state.
const V3 inertia_kg_m2(0.030, 0.032, 0.008);
const V3 initial_rate_rad_s(0.10, -0.08, 0.06);
// The magnetometer's hard-iron bias with --magnetometer [T].
const V3 magnetometer_bias_T(400e-9, -250e-9, 150e-9);

struct body_state {
  Eigen::Quaterniond q_NB;  // body to inertial
  V3 w;                     // body rate relative to N, body components [rad/s]
};

// The field along the orbit, from the library.
class field_source {
 public:
  explicit field_source(const dipole::orbit_params<double>& p) : p_(p), model_(p) {}

  // dcm_BO and the orbit-frame field (and rate) at t for the body attitude q_NB.
  void at(double t, const Eigen::Quaterniond& q_NB, M3& dcm_BO, V3& H_O, V3& dH_O,
          V3& omega_ON_O) const {
    const dipole::state_N<double> s = dipole::circular_state_N(p_, t);
    const M3 dcm_ON = dipole::dcm_ON(s.r_N, s.v_N);
    const M3 dcm_BN = q_NB.toRotationMatrix().transpose();
    dcm_BO = dcm_BN * dcm_ON.transpose();
    model_.field_and_rate_O(t, H_O, dH_O);
    omega_ON_O = dipole::omega_ON_O(s.r_N, s.v_N);
  }
  V3 field_B(double t, const Eigen::Quaterniond& q_NB) const {
    M3 C;
    V3 H, dH, w;
    at(t, q_NB, C, H, dH, w);
    return C * H;
  }
  double period_s() const { return 2 * double(dipole::constants::pi) / model_.mean_motion_rad_s(); }

 private:
  dipole::orbit_params<double> p_;
  dipole::orbit_field_model<double> model_;
};

// d/dt of (q, w) under a held dipole m [A m^2].
struct derivative {
  Eigen::Vector4d dq;  // quaternion coefficients (x, y, z, w), as Eigen stores them
  V3 dw;
};

derivative rates(const field_source& f, double t, const body_state& s, const V3& m) {
  const V3 B = f.field_B(t, s.q_NB);
  const V3 Jw = inertia_kg_m2.cwiseProduct(s.w);
  const V3 torque = m.cross(B);
  derivative d;
  d.dw = (torque - s.w.cross(Jw)).cwiseQuotient(inertia_kg_m2);  // Euler's equations
  const Eigen::Quaterniond w_quat(0, s.w[0], s.w[1], s.w[2]);
  d.dq = 0.5 * (s.q_NB * w_quat).coeffs();
  return d;
}

body_state advance(const body_state& s, const derivative& d, double h) {
  body_state out;
  out.q_NB.coeffs() = s.q_NB.coeffs() + h * d.dq;
  out.w = s.w + h * d.dw;
  return out;
}

// Classical RK4 with m held over the step.
body_state rk4_step(const field_source& f, double t, const body_state& s, const V3& m, double h) {
  const derivative k1 = rates(f, t, s, m);
  const derivative k2 = rates(f, t + h / 2, advance(s, k1, h / 2), m);
  const derivative k3 = rates(f, t + h / 2, advance(s, k2, h / 2), m);
  const derivative k4 = rates(f, t + h, advance(s, k3, h), m);
  body_state out;
  out.q_NB.coeffs() = s.q_NB.coeffs() + (h / 6) * (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq);
  out.q_NB.normalize();
  out.w = s.w + (h / 6) * (k1.dw + 2 * k2.dw + 2 * k3.dw + k4.dw);
  return out;
}

// m = -k dB/dt, scaled down as a whole if an axis exceeds m_max.
V3 bdot_command(const V3& dB_dt, double gain, double m_max) {
  V3 m = -gain * dB_dt;
  const double largest = m.cwiseAbs().maxCoeff();
  if (largest > m_max) m *= m_max / largest;
  return m;
}

int output_error(dipole::io::output_target& out, int err) {
  return dipole::io::abandon_after_write_error("bdot_example", out, err);
}

}  // namespace

int main(int argc, char** argv) {
  namespace io = dipole::io;
  const io::app_info info = bdot_app_info();
  options opt;
  std::vector<std::string> given;
  {
    const io::parse_outcome parsed = io::parse_flags(argc, argv, bdot_flags(opt), given);
    options defaults;  // --help shows the defaults, whatever came before it
    const int status = io::finish_parse(parsed, info, bdot_flags(defaults));
    if (status >= 0) return status;
    for (const char* name : {"--mag-noise", "--mag-lsb", "--seed"})
      if (io::was_given(given, name) && !opt.magnetometer)
        return io::usage_error(info, std::string(name) +
                                         " applies to the magnetometer; allowed: with "
                                         "--magnetometer");
  }

  const dipole::orbit_params<double> p = dipole::report_case<double>();
  const field_source field(p);
  const double t_end = opt.orbits * field.period_s();
  const auto steps = static_cast<std::int64_t>(std::ceil(t_end / opt.dt_s));

  std::string error;
  io::output_target out;
  if (!out.open(opt.output, error)) {
    std::fprintf(stderr, "bdot_example: %s\n", error.c_str());
    return 1;
  }
  io::csv_writer csv(out.fd());
  csv.text("t_s,wx_rad_s,wy_rad_s,wz_rad_s,w_norm_rad_s,Bx_T,By_T,Bz_T\n");

  // The magnetometer, read once per step (sample k at t = k dt).
  dipole::magnetometer_params<double> mp;
  mp.bias_T = magnetometer_bias_T;
  mp.noise_density_T_rtHz = opt.mag_noise;
  mp.sample_rate_Hz = 1 / opt.dt_s;
  if (opt.mag_lsb > 0) mp.lsb_T = opt.mag_lsb;
  mp.seed = std::uint64_t(opt.seed);
  const dipole::magnetometer_build<double> sensor = dipole::make_magnetometer<double>(mp);
  if (!sensor.ok()) return io::usage_error(info, dipole::message(sensor.error).text);
  dipole::magnetometer_run<double> reading(sensor.value);

  body_state s{Eigen::Quaterniond::Identity(), initial_rate_rad_s};
  V3 m_prev = V3::Zero();
  const double w_start = s.w.norm();
  double saturated_s = 0;  // time spent with the command at the limit
  for (std::int64_t k = 0; k <= steps; ++k) {
    const double t = double(k) * opt.dt_s;  // from k, never accumulated
    M3 dcm_BO;
    V3 H_O, dH_O, omega_ON_O;
    field.at(t, s.q_NB, dcm_BO, H_O, dH_O, omega_ON_O);
    const V3 B = dcm_BO * H_O;
    if (k % opt.every == 0 || k == steps) {
      const double row[] = {t, s.w[0], s.w[1], s.w[2], s.w.norm(), B[0], B[1], B[2]};
      if (!csv.row(row, 8)) return output_error(out, csv.error());
    }
    if (k == steps) break;
    V3 dB_dt;
    if (opt.magnetometer) {
      const V3 m_read = reading.next(B);
      dB_dt = k == 0 ? V3::Zero() : V3((m_read - m_prev) / opt.dt_s);
      m_prev = m_read;
    } else {
      const V3 w_BO = s.w - dcm_BO * omega_ON_O;  // body rate relative to the orbit frame
      dB_dt = dipole::rate_in_turning_frame(dcm_BO, w_BO, B, dH_O);
    }
    const V3 m = bdot_command(dB_dt, opt.gain, opt.m_max);
    if (m.cwiseAbs().maxCoeff() >= opt.m_max) saturated_s += opt.dt_s;
    s = rk4_step(field, t, s, m, opt.dt_s);
  }
  if (!csv.flush()) return output_error(out, csv.error());
  if (!out.commit(error, false)) {
    std::fprintf(stderr, "bdot_example: %s\n", error.c_str());
    return 1;
  }
  const double w_end = s.w.norm();
  char rate_text[96];
  std::snprintf(rate_text, sizeof rate_text, "magnetometer %.3g nT/rtHz, LSB %.3g nT, differenced",
                opt.mag_noise * 1e9, opt.mag_lsb * 1e9);
  std::fprintf(stderr,
               "bdot_example: |w| %.4g -> %.4g rad/s in %.0f s (%.3g orbits, %s rate, "
               "saturated %.0f s): reduced by a factor of %.0f\n",
               w_start, w_end, double(steps) * opt.dt_s, opt.orbits,
               opt.magnetometer ? rate_text : "library", saturated_s, w_start / w_end);
  return 0;
}
