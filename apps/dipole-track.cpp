// dipole-track: the geomagnetic field along an ephemeris from any propagator (CSV or CCSDS OEM)
// or along a TLE propagated with SGP4 (dipole/io/tle_source.hpp), at the samples' own times, in the
// frame asked for. Thin: read, check every requested time, then stream the rows through the
// library (dipole/trajectory_field.hpp).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "dipole/io/csv_writer.hpp"
#include "dipole/io/ephemeris_file.hpp"
#include "dipole/io/flag_parser.hpp"
#include "dipole/io/model_sets.hpp"
#include "dipole/io/npy_writer.hpp"
#include "dipole/io/orbit_source.hpp"
#include "dipole/io/output_target.hpp"
#include "dipole/io/row_stream.hpp"
#include "dipole/io/sensor_columns.hpp"
#include "dipole/io/sh_coefficient_file.hpp"
#include "dipole/io/tle_source.hpp"
#include "dipole/io/track_cli.hpp"
#include "dipole/io/usage.hpp"
#include "dipole/io/worker_threads.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_interpolation.hpp"
#include "dipole/trajectory_models.hpp"
#include "dipole/version.hpp"

namespace {

constexpr const char* program = "dipole-track";

dipole::io::app_info track_app_info() {
  dipole::io::app_info info;
  info.program = program;
  info.synopsis = "(--ephemeris FILE | --oem FILE | --tle FILE | --gp FILE) [options]";
  info.about =
      "The geomagnetic field along a satellite's ephemeris, at each sample's own UTC time (the\n"
      "model's decimal year follows the samples), in the frame asked for.\n"
      "\n"
      "--ephemeris FILE: CSV with the header utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s, utc as\n"
      "YYYY-MM-DDThh:mm:ss[.fraction]Z (23:59:60 only in a leap second); cubic Hermite between\n"
      "the states. --oem FILE: a CCSDS OEM 2.0 (or 3.0) KVN message, one or more segments;\n"
      "CENTER_NAME EARTH; REF_FRAME GCRF, EME2000, TEME or ITRF (any realisation); TIME_SYSTEM\n"
      "UTC, TAI, TT or GPS; INTERPOLATION LAGRANGE (of INTERPOLATION_DEGREE, on positions and on\n"
      "velocities) or HERMITE (cubic, whatever the degree); COVARIANCE sections are skipped.\n"
      "The ephemeris is read into memory; the output is streamed.\n"
      "\n"
      "--tle FILE: two- or three-line element sets, several allowed (the first is used, or\n"
      "the one --norad names), propagated with SGP4 (WGS-72, improved mode) to TEME states on\n"
      "the grid --start (the epoch) to --stop (a day later) every --step (10 s); TEME -> ITRF\n"
      "through GMST82. Every time is propagated before any output: one where SGP4 fails\n"
      "(decay) is an error naming it. --states-only writes the states instead of the field:\n"
      "utc,t_s,x_teme_km,y_teme_km,z_teme_km,vx_teme_km_s,vy_teme_km_s,vz_teme_km_s (km,\n"
      "km/s; the model and frame options are then refused).\n"
      "--gp FILE: GP element sets as a CCSDS OMM in KVN or XML (502.0-B-3, v2.0/3.0; TEME, UTC,\n"
      "SGP4), CelesTrak's or Space-Track's JSON, CelesTrak's CSV or TLEs, told from the content,\n"
      "catalogue numbers up to 999999999; one set, or the one --norad, --name (OBJECT_NAME) or\n"
      "--object-id (OBJECT_ID) names; a catalogue number twice in the file is an error.\n"
      "Otherwise as --tle.\n"
      "--gp FILE --all: every set of the file on one grid, --start to --stop (both required)\n"
      "every --step (10 s); the rows object after object (the file's order), then by time, with\n"
      "a first column norad_cat_id (int64 in npy). Each set is timed from its own epoch, as a\n"
      "--norad run of it is: its rows are that run's. Every time of every set is propagated\n"
      "before any output; a failure is an error naming the set (catalogue number, name), the\n"
      "time and SGP4's error. --skip-failed leaves such sets out, one line each on standard\n"
      "error (exit 0; 2 if no set is left). The attitude and magnetometer flags are refused.\n"
      "\n"
      "Output: the header, then one row per sample:\n"
      "utc,t_s,x_itrf_km,y_itrf_km,z_itrf_km,lat_deg,lon_deg,alt_km, the field [T] in the frame\n"
      "(Bx_GCRF_T,By_GCRF_T,Bz_GCRF_T; _TEME_, _ITRF_, _O_ likewise; BN_T,BE_T,BD_T for ned),\n"
      "B_T, and with --rate its time derivative seen in that frame (dBx_GCRF_dt_T_s, ...);\n"
      "with a magnetometer flag, what it reads: mx_S_T,my_S_T,mz_S_T (sensor axes); with\n"
      "--sun-sensor, last, the Sun's direction from the spacecraft in body axes with noise,\n"
      "sx_B,sy_B,sz_B (NaN in the umbra), and sun_lit, the lit fraction of its disc (conical\n"
      "Earth shadow; Meeus's apparent Sun, 0.01 deg).\n"
      "utc with microseconds; t_s since the first sample (SI seconds); lat/lon/alt WGS84\n"
      "geodetic. Frames: gcrf (IAU 2006/2000B, frame bias), teme (SGP4's), itrf (with\n"
      "--xp-arcsec/--yp-arcsec or --eop), ned (local geodetic north/east/down), orbit (x\n"
      "along the transverse velocity, z to the Earth's centre, y = z x x, from the GCRF state),\n"
      "body (Bx_B_T, ...: the attitude's axes; its rate is dB_B/dt = C_BN dB_N/dt - w_BN x\n"
      "B_B).\n"
      "\n"
      "Attitude: C_BN (v_B = C_BN v_N, N = GCRF) = Eigen::Quaterniond(qw,qx,qy,qz)\n"
      ".toRotationMatrix(); a quaternion's norm must be 1 within 1e-6 (it is then normalised).\n"
      "--attitude FILE: CSV utc,qw,qx,qy,qz, SLERP between the samples, every output sample\n"
      "within them. Magnetometer: m_S = sat(Q(M C_SB B_B + b + drift + noise)), read at every\n"
      "sample; it needs an attitude. Its sample index k = round(t / step), t since the\n"
      "ephemeris's first epoch, fixes the noise (seed, k, axis): an instant reads the same noise\n"
      "whatever --start and --threads; the drift runs from k = 0. Noise and drift need --step\n"
      "(f_s = 1 / step); without them the file's epochs may be used.\n"
      "\n"
      "Built-in models: " +
      dipole::io::built_in_models_text() +
      "\nand IGRF-14's epoch dipole (dipole); any other from a coefficient file (--model-file: a\n"
      "WMM .COF, an IAGA IGRF table or an SHC file).\n";
  info.epilogue =
      "Exit status: 0 success; 1 a read or write error; 2 a bad option or bad input (one line\n"
      "on standard error naming the file and line, or the flag; no output file is written).\n"
      "Closed pipe (| head): 141, quietly.\n";
  info.version = std::string(program) + " " + dipole::version_string;
  return info;
}

using dipole::io::track_frame;
using dipole::io::track_request;

using dipole::io::ephemeris;

using dipole::tai_seconds;
tai_seconds instant_at(const ephemeris& eph, double t) { return dipole::offset_by(eph.origin, t); }
std::string text_of(const tai_seconds& i, const dipole::leap_second_table& table) {
  return dipole::io::utc_text_us(i, table);
}

/// The requested samples: the file's epochs (refs) or a regular grid.
struct sample_plan {
  struct ref {
    std::uint32_t segment, index;
  };
  std::vector<ref> refs;  ///< without --step
  bool grid = false;
  double t0 = 0.0, step = 0.0;
  std::int64_t count = 0;

  double time(const ephemeris& eph, std::int64_t k) const {
    if (grid) return t0 + double(k) * step;  // from k, never accumulated
    const ref& r = refs[std::size_t(k)];
    return eph.segments[r.segment].t_s[r.index];
  }
};

double useable_start(const ephemeris& eph, std::size_t s) {
  return dipole::seconds_between(eph.origin, eph.segments[s].useable_start);
}
double useable_stop(const ephemeris& eph, std::size_t s) {
  return dipole::seconds_between(eph.origin, eph.segments[s].useable_stop);
}

/// The segment whose useable span holds t (the first one, where two touch), or -1.
int segment_of(const ephemeris& eph, double t) {
  for (std::size_t s = 0; s < eph.segments.size(); ++s)
    if (t >= useable_start(eph, s) && t <= useable_stop(eph, s)) return int(s);
  return -1;
}

std::string spans_text(const ephemeris& eph) {
  std::string out;
  for (std::size_t s = 0; s < eph.segments.size(); ++s) {
    if (s) out += ", ";
    out += text_of(dipole::split(eph.segments[s].useable_start), eph.leap_seconds) + " to " +
           text_of(dipole::split(eph.segments[s].useable_stop), eph.leap_seconds);
  }
  return out;
}

int report_output_error(dipole::io::output_target& out, int err) {
  return dipole::io::abandon_after_write_error(program, out, err);
}

/// --all: one element set of the --gp file, timed as a single --gp run of it would be (from its
/// own epoch), so that its rows are that run's to the bit.
struct gp_object {
  const dipole::gp_elements* gp;
  dipole::sgp4 sgp4;
  dipole::tai_instant origin;  ///< the set's epoch
  double t0 = 0.0;             ///< --start, in seconds from the epoch
  /// The TEME states of the check, r [m] then v [m/s] per time, or null: propagate again.
  const double* cached = nullptr;
};

struct run_context {
  const ephemeris& eph;
  const sample_plan& plan;
  dipole::field_frame frame;
  bool rate;
  dipole::earth_orientation_inputs eo;
  bool npy;                                       ///< --format npy, else CSV
  std::vector<dipole::io::npy_field> npy_fields;  ///< with npy: utc, then the values
  const dipole::io::tle_source* tle = nullptr;    ///< with --tle: the states are SGP4's
  const dipole::sgp4* sgp4 = nullptr;
  bool states_only = false;  ///< --tle --states-only: the TEME states, no field
  bool body = false;         ///< --frame body
  const dipole::io::sensor_setup* sensor = nullptr;  ///< attitude and magnetometer, if any
  /// --all: the sets, each plan.count rows, object after object; the rows start with the
  /// catalogue number. Null otherwise.
  const std::vector<gp_object>* objects = nullptr;
  /// Lines for standard error once every check has passed (--eop's predictions).
  std::string notes{};

  std::int64_t rows() const {
    return objects ? plan.count * std::int64_t(objects->size()) : plan.count;
  }
  const gp_object& object_of(std::int64_t k) const {
    return (*objects)[std::size_t(k / plan.count)];
  }
  /// Row k's time in seconds from its origin (the ephemeris's, or the set's epoch).
  double time(std::int64_t k) const {
    if (!objects) return plan.time(eph, k);
    return object_of(k).t0 + double(k % plan.count) * plan.step;  // from k, never accumulated
  }
  /// Row k's t_s: seconds since its first sample.
  double t_s(std::int64_t k) const {
    return time(k) - (objects ? object_of(k).t0 : plan.time(eph, 0));
  }
};

dipole::julian_date utc_jd(const tai_seconds& when, const dipole::leap_second_table& table) {
  return dipole::utc_julian_date(dipole::utc_from_tai(when.s, when.fraction, table), table);
}

/// The state of the ephemeris at t (exact at its own epochs, else interpolated).
bool state_at(const run_context& c, std::int64_t k, dipole::Vector3<double>& r,
              dipole::Vector3<double>& v, dipole::state_frame& frame, tai_seconds& when) {
  const double t = c.time(k);
  if (c.objects) {  // --all: the object's SGP4, from its epoch
    const gp_object& o = c.object_of(k);
    when = dipole::offset_by(o.origin, t);
    frame = dipole::state_frame::teme;
    if (o.cached) {  // the very doubles the check had
      const double* x = o.cached + std::size_t(k % c.plan.count) * 6;
      r = dipole::Vector3<double>(x[0], x[1], x[2]);
      v = dipole::Vector3<double>(x[3], x[4], x[5]);
      return true;
    }
    const dipole::sgp4_result s = dipole::io::tle_state_at(o.sgp4, *o.gp, when, c.eo.leap_seconds);
    r = s.value.position_m;
    v = s.value.velocity_m_s;
    return s.ok();
  }
  if (c.sgp4) {  // --tle: SGP4 at the grid time, TEME
    when = instant_at(c.eph, t);
    const dipole::sgp4_result s =
        dipole::io::tle_state_at(*c.sgp4, c.tle->gp, when, c.eo.leap_seconds);
    r = s.value.position_m;
    v = s.value.velocity_m_s;
    frame = dipole::state_frame::teme;
    return s.ok();
  }
  if (!c.plan.grid) {
    const sample_plan::ref& ref = c.plan.refs[std::size_t(k)];
    const auto& seg = c.eph.segments[ref.segment];
    r = seg.r_m[ref.index];
    v = seg.v_m_s[ref.index];
    frame = seg.frame;
    when = dipole::split(seg.epochs[ref.index]);
    return true;
  }
  const int s = segment_of(c.eph, t);
  if (s < 0) return false;
  const auto& seg = c.eph.segments[std::size_t(s)];
  const dipole::interpolated_state<double> st = dipole::io::segment_state_at(seg, t);
  if (!st.ok()) return false;
  r = st.position;
  v = st.velocity;
  frame = seg.frame;
  when = instant_at(c.eph, t);
  return true;
}

template <class Model>
int write_rows(const Model& model, const run_context& c, dipole::io::output_target& out,
               int threads) {
  namespace io = dipole::io;
  const io::sensor_setup& sensor = *c.sensor;
  const std::size_t field_values = std::size_t(io::track_row_values(c.rate));
  const std::size_t mag_values = sensor.has_sensor() ? 3 : 0;
  const std::size_t values = c.states_only
                                 ? io::tle_state_values
                                 : field_values + mag_values + (sensor.has_sun_sensor() ? 4 : 0);
  constexpr std::size_t max_values = 21;
  // --all: the states of a chunk's rows, those of the sets not cached through the SGP4 batch
  // at once (the same doubles as state_at's, dipole/sgp4_batch.hpp).
  constexpr std::size_t chunk = 32;
  struct chunk_states {
    dipole::Vector3<double> r[chunk], v[chunk];
    tai_seconds when[chunk];
    bool ok[chunk];
  };
  auto gp_states = [&](std::int64_t k0, std::size_t n, chunk_states& got) {
    const dipole::sgp4* sat[chunk];
    const dipole::gp_elements* gp[chunk];
    tai_seconds when[chunk];
    std::size_t row_of[chunk];
    std::size_t g = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const std::int64_t k = k0 + std::int64_t(j);
      const gp_object& o = c.object_of(k);
      if (o.cached) {
        dipole::state_frame frame{};
        got.ok[j] = state_at(c, k, got.r[j], got.v[j], frame, got.when[j]);
        continue;
      }
      got.when[j] = when[g] = dipole::offset_by(o.origin, c.time(k));
      sat[g] = &o.sgp4;
      gp[g] = o.gp;
      row_of[g++] = j;
    }
    double r[3][chunk], v[3][chunk];
    dipole::sgp4_error error[chunk];
    dipole::io::tle_states_at(g, sat, gp, when, {r[0], r[1], r[2], v[0], v[1], v[2], error},
                              c.eo.leap_seconds);
    for (std::size_t q = 0; q < g; ++q) {
      const std::size_t j = row_of[q];
      got.ok[j] = error[q].ok();
      got.r[j] = dipole::Vector3<double>(r[0][q], r[1][q], r[2][q]);
      got.v[j] = dipole::Vector3<double>(v[0][q], v[1][q], v[2][q]);
    }
  };
  // Row k's state: the chunk's, with --all, else state_at's.
  auto row_state = [&](const chunk_states* pre, std::int64_t k, std::size_t j,
                       dipole::Vector3<double>& r, dipole::Vector3<double>& v,
                       dipole::state_frame& frame, tai_seconds& when) {
    if (!pre) return state_at(c, k, r, v, frame, when);
    r = pre->r[j], v = pre->v[j], when = pre->when[j];
    frame = dipole::state_frame::teme;
    return pre->ok[j];
  };
  // Row k's instant and values (NaN where the state cannot be had: checked before, a guard).
  auto sample = [&](const chunk_states* pre, std::int64_t k, std::size_t j, tai_seconds& when,
                    double* row) {
    dipole::Vector3<double> r, v;
    dipole::state_frame frame{};
    std::fill(row, row + values, std::nan(""));
    if (row_state(pre, k, j, r, v, frame, when)) {
      if (c.states_only) return io::fill_tle_state_row(c.t_s(k), r, v, row);
      const dipole::julian_date jd = utc_jd(when, c.eo.leap_seconds);
      const double t = c.time(k);
      const dipole::trajectory_field_sample<double> f =
          c.body ? sensor.body_field(model, jd, t, r, v, frame, c.rate, c.eo)
                 : dipole::field_along_trajectory<double>(model, jd, r, v, frame, c.frame, c.rate,
                                                          c.eo);
      dipole::io::fill_track_row(f, c.t_s(k), c.rate, row);
      if (sensor.has_sensor()) {  // last: what the magnetometer reads
        const dipole::Vector3<double> B_B =
            c.body ? f.B_T : sensor.body_field(model, jd, t, r, v, frame, false, c.eo).B_T;
        const dipole::Vector3<double> m = sensor.measure(k, B_B);
        for (std::size_t i = 0; i < 3; ++i) row[field_values + i] = m[int(i)];
      }
      if (sensor.has_sun_sensor()) {  // after the magnetometer: what the Sun sensor reads
        const dipole::sun_sensor_reading<double> s = sensor.read_sun(k, f, jd, t, c.eo);
        for (std::size_t i = 0; i < 3; ++i) row[field_values + mag_values + i] = s.u_B[int(i)];
        row[field_values + mag_values + 3] = s.lit_fraction;
      }
    }
  };
  // Rows in chunks. The plain field (no rate, no sensor, not the body frame) of a chunk goes
  // through field_along_trajectory_batch: the series' synthesis many samples at a time, the
  // same values as field_along_trajectory's.
  const bool batched =
      !c.states_only && !c.body && !sensor.has_sensor() && !sensor.has_sun_sensor() && !c.rate;
  auto fill_chunk = [&](std::int64_t k0, std::size_t n, tai_seconds* when, double* rows) {
    std::fill(when, when + n, tai_seconds{});  // a row whose state is not had: a zero instant
    chunk_states states;
    const chunk_states* pre = nullptr;
    if (c.objects) {
      gp_states(k0, n, states);
      pre = &states;
    }
    if (!batched) {
      for (std::size_t j = 0; j < n; ++j)
        sample(pre, k0 + std::int64_t(j), j, when[j], rows + j * max_values);
      return;
    }
    dipole::julian_date jd[chunk];
    dipole::Vector3<double> r[chunk], v[chunk];
    dipole::state_frame frame[chunk];
    std::size_t row_of[chunk];
    std::size_t g = 0;  // the rows whose state is had
    for (std::size_t j = 0; j < n; ++j) {
      std::fill(rows + j * max_values, rows + j * max_values + values, std::nan(""));
      if (!row_state(pre, k0 + std::int64_t(j), j, r[g], v[g], frame[g], when[j])) continue;
      jd[g] = utc_jd(when[j], c.eo.leap_seconds);
      row_of[g++] = j;
    }
    dipole::trajectory_field_sample<double> f[chunk];
    dipole::field_along_trajectory_batch<double>(model, g, jd, r, v, frame, c.frame, c.eo, f);
    for (std::size_t q = 0; q < g; ++q) {
      const std::size_t j = row_of[q];
      dipole::io::fill_track_row(f[q], c.t_s(k0 + std::int64_t(j)), false, rows + j * max_values);
    }
  };
  // encode(k, when, row, at) writes row k at `at` and returns its end.
  auto encode_ranges_with = [&](auto encode) {
    return [&, encode](std::int64_t k_begin, std::int64_t k_end, char* at) {
      tai_seconds when[chunk];
      double rows[chunk * max_values];
      for (std::int64_t k0 = k_begin; k0 < k_end; k0 += std::int64_t(chunk)) {
        const auto n = std::size_t(std::min<std::int64_t>(std::int64_t(chunk), k_end - k0));
        fill_chunk(k0, n, when, rows);
        for (std::size_t j = 0; j < n; ++j)
          at = encode(k0 + std::int64_t(j), when[j], rows + j * max_values, at);
      }
      return at;
    };
  };
  if (c.npy) {
    io::npy_writer npy(out.fd(), c.npy_fields, std::uint64_t(c.rows()));
    if (const int err = npy.begin()) return err;
    auto encode_record = [&](std::int64_t k, const tai_seconds& when, const double* row, char* at) {
      if (c.objects) at = io::npy_put_int64(at, std::int64_t(c.object_of(k).gp->catalog_number));
      at = io::npy_put_datetime64_us(at,
                                     dipole::unix_us_of(when.s, when.fraction, c.eo.leap_seconds));
      for (std::size_t i = 0; i < values; ++i) at = io::npy_put_float64(at, row[i]);
      return at;
    };
    if (const int err = io::stream_encoded_ranges(
            out.fd(), c.rows(), npy.row_bytes(), threads, encode_ranges_with(encode_record),
            [](std::int64_t) {}, out.writeback_policy()))
      return err;
    npy.add_rows_written(std::uint64_t(c.rows()));
    return npy.finish();
  }
  const std::size_t max_row_bytes =
      40 + (c.objects ? 10 : 0) + (max_values + 1) * (io::csv_writer::max_number_chars + 1);
  auto encode_row = [&](std::int64_t k, const tai_seconds& when, const double* row, char* at) {
    if (c.objects) {  // the catalogue number's digits (up to nine), then a comma
      char digits[10];
      int n = 0;
      for (std::uint32_t v = c.object_of(k).gp->catalog_number; n == 0 || v != 0; v /= 10)
        digits[n++] = char('0' + v % 10);
      while (n > 0) *at++ = digits[--n];
      *at++ = ',';
    }
    const std::string utc = text_of(when, c.eo.leap_seconds);
    at = std::copy(utc.begin(), utc.end(), at);
    *at++ = ',';
    return io::csv_writer::format_row(at, row, values);
  };
  return io::stream_encoded_ranges(
      out.fd(), c.rows(), max_row_bytes, threads, encode_ranges_with(encode_row),
      [](std::int64_t) {}, out.writeback_policy());
}

/// The model, its validity at the rows `checked` (each object's first and last: decimal years
/// increase along a grid), then the output: the header and the rows, committed at the end.
/// The warning for a last sample on or after the leap-second table's expiry (empty before).
std::string leap_expiry_note(const tai_seconds& last, const dipole::leap_second_table& table) {
  const std::string w =
      dipole::io::leap_second_expiry_warning(dipole::utc_from_tai(last.s, 0.0, table).mjd, table);
  return w.empty() ? w : std::string(program) + ": warning: " + w + "\n";
}

/// The note for --eop values that are predictions (the IERS files end with them).
std::string eop_predicted_note(const track_request& opt) {
  return std::string(program) + ": note: --eop " + opt.eop +
         ": the last samples use predicted values (flag P)\n";
}

int write_output(const dipole::io::app_info& info, const track_request& opt, const run_context& ctx,
                 const std::string& header, const std::vector<std::int64_t>& checked,
                 const std::string& path, int max_degree,
                 const dipole::sh_coefficient_table& model_table) {
  namespace io = dipole::io;
  std::unique_ptr<dipole::igrf_series<double>> series;
  std::optional<dipole::trajectory_igrf_model<double>> igrf;
  std::optional<dipole::trajectory_wmm_model<double>> wmm;
  std::optional<dipole::trajectory_series_model<double>> file_series;
  std::vector<dipole::sh_model<double>> file_epochs;  // a file's model at each epoch
  std::optional<dipole::trajectory_sh_model<double>> file_sh;
  const dipole::trajectory_dipole_model<double> dipole_model;
  const bool from_file = model_table.ok();  // --model-file, or the built-in wmmhr
  if (from_file && !ctx.states_only) {
    const dipole::igrf_coefficient_set& set = model_table.set();
    if (io::track_model_file_fits(set)) {
      series = std::make_unique<dipole::igrf_series<double>>(max_degree, set);
      file_series.emplace(*series);
    } else {
      file_epochs.resize(static_cast<std::size_t>(set.num_epochs));
      for (int k = 0; k < set.num_epochs; ++k) {
        const double epoch = static_cast<double>(set.first_epoch_year) +
                             static_cast<double>(k) * static_cast<double>(set.epoch_step_years);
        const dipole::igrf_status st =
            file_epochs[static_cast<std::size_t>(k)].rebuild(epoch, max_degree, set);
        if (!st.ok())
          return io::usage_error(info, "--model-file " + opt.model_file + ": epoch " +
                                           io::shortest(epoch) + ": " + to_string(st.problem));
      }
      file_sh.emplace(file_epochs.data(), set);
    }
  } else if (io::uses_series(opt.model) && !ctx.states_only) {
    series = std::make_unique<dipole::igrf_series<double>>(max_degree, io::set_of(opt.model));
    if (opt.model == io::model_kind::igrf) igrf.emplace(*series);
    if (opt.model == io::model_kind::wmm) wmm.emplace(*series);
  }
  const dipole::leap_second_table& leap = ctx.eo.leap_seconds;
  const std::string model_name =
      !opt.model_file.empty() ? opt.model_file : io::name_of(io::track_cli_model_names, opt.model);
  for (std::int64_t k : checked) {
    if (ctx.states_only) break;  // no model
    const tai_seconds when = ctx.objects ? dipole::offset_by(ctx.object_of(k).origin, ctx.time(k))
                                         : instant_at(ctx.eph, ctx.time(k));
    const dipole::sample_instant si = dipole::instant_from_utc(utc_jd(when, leap), ctx.eo);
    const dipole::field_model_check check = igrf          ? igrf->check(si.decimal_year)
                                            : wmm         ? wmm->check(si.decimal_year)
                                            : file_series ? file_series->check(si.decimal_year)
                                            : file_sh     ? file_sh->check(si.decimal_year)
                                                          : dipole_model.check(si.decimal_year);
    if (!si.ok() || !check.ok())
      return io::usage_error(info, path + ": the time " + text_of(when, leap) + " (decimal year " +
                                       io::shortest(si.decimal_year) + ") is outside the " +
                                       model_name + " model's validity, " +
                                       io::shortest(check.valid_from_year) + " to " +
                                       io::shortest(check.valid_until_year));
  }

  if (!ctx.notes.empty()) std::fputs(ctx.notes.c_str(), stderr);
  io::output_target out;
  std::string why;
  if (!out.open(opt.output, why)) {
    std::fprintf(stderr, "%s: %s\n", program, why.c_str());
    return 1;
  }
  if (!ctx.npy) {
    io::csv_writer head(out.fd(), header.size());
    head.text(header);
    if (!head.flush()) return report_output_error(out, head.error());
  }
  const int threads = opt.threads > 0 ? int(opt.threads) : dipole::io::default_thread_count();
  const int err = igrf          ? write_rows(*igrf, ctx, out, threads)
                  : wmm         ? write_rows(*wmm, ctx, out, threads)
                  : file_series ? write_rows(*file_series, ctx, out, threads)
                  : file_sh     ? write_rows(*file_sh, ctx, out, threads)
                                : write_rows(dipole_model, ctx, out, threads);
  if (err) return report_output_error(out, err);
  if (!out.commit(why, false)) {
    std::fprintf(stderr, "%s: %s\n", program, why.c_str());
    return 1;
  }
  return 0;
}

/// Where SGP4 first fails for one --all set on the grid, if it does.
struct gp_failure {
  bool failed = false;
  double t = 0.0;  ///< seconds from the set's epoch
  tai_seconds when{};
  dipole::sgp4_error error{};
};

/// "FILE: object 987654321 (NAME): SGP4 fails at ... (... s from the epoch): ...".
std::string gp_failure_text(const std::string& path, const gp_object& o, const gp_failure& f,
                            const dipole::leap_second_table& table) {
  return path + ": object " + std::to_string(o.gp->catalog_number) + " (" +
         dipole::io::printable(o.gp->object_name) + "): SGP4 fails at " + text_of(f.when, table) +
         " (" + dipole::io::shortest(f.t) +
         " s from the epoch): " + dipole::io::sgp4_failure_text(f.error);
}

/// dipole-track --gp FILE --all: every set of the file on the grid --start .. --stop every
/// --step, its rows after the previous set's (file order), each starting with the catalogue
/// number. Each set is timed from its own epoch as a single --gp run of it is (its rows are
/// that run's to the bit). Every time of every set is propagated first, on the worker
/// threads: a failure is an error naming the set, or with --skip-failed a line on standard
/// error and the set left out (exit 2 if none is left).
int run_gp_all(const dipole::io::app_info& info, const track_request& opt,
               const dipole::io::track_time_text& times, const dipole::io::tle_options& tle_opt,
               int max_degree, const dipole::leap_second_table& leap,
               const dipole::sh_coefficient_table& model_table) {
  namespace io = dipole::io;
  const std::string& path = tle_opt.gp_path;
  if (opt.frame == track_frame::body)
    return io::usage_error(info,
                           "--frame body needs an attitude, which --all does not take; allowed: "
                           "gcrf, teme, itrf, ned, orbit");
  std::string why;
  std::vector<io::gp_record> sets;
  if (!io::read_gp_file(path, sets, why)) {
    std::fprintf(stderr, "%s: %s\n", program, why.c_str());
    return 2;
  }
  dipole::tai_instant start, stop;  // both given (input_options_error)
  if (!io::parse_time(times.start, dipole::time_scale::utc, true, false, start, why, leap))
    return io::usage_error(info, "--start: " + why);
  if (!io::parse_time(times.stop, dipole::time_scale::utc, true, false, stop, why, leap))
    return io::usage_error(info, "--stop: " + why);
  if (dipole::seconds_between(start, stop) < 0)
    return io::usage_error(info, "--stop is before --start; allowed: stop >= start");
  io::eop_table eop_table;
  dipole::earth_orientation_inputs eo;
  if (!io::track_earth_orientation(opt, eop_table, eo, why, leap)) {
    std::fprintf(stderr, "%s: %s\n", program, why.c_str());
    return 2;
  }

  sample_plan plan;
  plan.grid = true;
  plan.step = opt.step_s.value_or(10.0);
  std::vector<gp_object> objects;
  objects.reserve(sets.size());
  for (const io::gp_record& rec : sets) {
    const auto elements = dipole::sgp4_elements_of(rec.elements);
    if (!elements.ok())  // the readers check() every set: a guard
      return io::usage_error(info, path + " line " + std::to_string(rec.line) + ": " +
                                       dipole::message(elements.error).text);
    gp_object o{&rec.elements, dipole::sgp4(elements.value),
                dipole::instant_of(rec.elements.epoch, leap), 0.0};
    // As a single run: the span in seconds from the epoch, inclusive of --stop where it falls
    // on the grid (to a relative 1e-9 of a step).
    o.t0 = dipole::seconds_between(o.origin, start);
    const double hi = dipole::seconds_between(o.origin, stop);
    const std::int64_t count = std::int64_t(std::floor((hi - o.t0) / plan.step + 1e-9)) + 1;
    if (objects.empty()) plan.count = count;
    if (count != plan.count)  // only if --stop is within a rounding of a grid point
      return io::usage_error(info, "--stop " + times.stop +
                                       " is within a rounding of a grid point: the sets' grids "
                                       "would differ in length; allowed: a --stop on the grid "
                                       "or clear of it");
    objects.push_back(o);
  }
  // The Earth orientation: the constants, or --eop's series at each set's own first and last
  // rows (times increase; the rows are --start to the last grid time at or before --stop, each
  // timed from its set's epoch as run_context::time does).
  bool eop_predicted = false;
  tai_seconds last_row{};  // the latest row of any set, for the leap-second table's expiry
  for (const gp_object& o : objects) {
    for (std::int64_t j : {std::int64_t(0), plan.count - 1}) {
      const tai_seconds when = dipole::offset_by(o.origin, o.t0 + double(j) * plan.step);
      if (when.s > last_row.s || (when.s == last_row.s && when.fraction > last_row.fraction))
        last_row = when;
      bool predicted = false;
      if (const std::string e =
              io::track_eop_time_error(opt, eo, utc_jd(when, leap), text_of(when, leap), predicted);
          !e.empty())
        return io::usage_error(info, path + ": object " + std::to_string(o.gp->catalog_number) +
                                         " (" + io::printable(o.gp->object_name) + "), its " +
                                         (j == 0 ? "first" : "last") + " row: " + e);
      eop_predicted = eop_predicted || predicted;
    }
  }

  // Every time of every set, before any output; the first failure of each set, whatever the
  // thread count. The states of the sets that fit in --state-cache-mib are kept for the rows.
  const std::size_t state_values = std::size_t(plan.count) * 6;
  const std::size_t cached_sets =
      std::min(objects.size(), std::size_t(tle_opt.state_cache_mib) * (std::size_t(1) << 20) /
                                   std::max<std::size_t>(1, state_values * sizeof(double)));
  std::vector<double> cache(cached_sets * state_values);
  std::vector<gp_failure> failures(objects.size());
  std::atomic<std::size_t> next{0};
  auto check_sets = [&] {
    // The set's times a block at a time through the SGP4 batch (lanes across the times).
    constexpr std::size_t block = 64;
    tai_seconds when[block];
    double r[3][block], v[3][block];
    dipole::sgp4_error error[block];
    const dipole::sgp4* sat[block];
    const dipole::gp_elements* gp[block];
    const dipole::sgp4_batch_output states{r[0], r[1], r[2], v[0], v[1], v[2], error};
    for (std::size_t i; (i = next.fetch_add(1)) < objects.size();) {
      const gp_object& o = objects[i];
      std::fill(sat, sat + block, &o.sgp4);
      std::fill(gp, gp + block, o.gp);
      for (std::int64_t j0 = 0; j0 < plan.count && !failures[i].failed; j0 += std::int64_t(block)) {
        const auto n = std::size_t(std::min<std::int64_t>(std::int64_t(block), plan.count - j0));
        for (std::size_t q = 0; q < n; ++q)  // as run_context::time
          when[q] = dipole::offset_by(o.origin, o.t0 + double(j0 + std::int64_t(q)) * plan.step);
        io::tle_states_at(n, sat, gp, when, states, leap);
        for (std::size_t q = 0; q < n; ++q) {
          const auto j = std::size_t(j0) + q;
          if (!error[q].ok()) {
            failures[i] = {true, o.t0 + double(j) * plan.step, when[q], error[q]};
            break;
          }
          if (i < cached_sets) {
            double* x = cache.data() + i * state_values + j * 6;
            for (std::size_t a = 0; a < 3; ++a) x[a] = r[a][q], x[3 + a] = v[a][q];
          }
        }
      }
    }
  };
  const int threads = opt.threads > 0 ? int(opt.threads) : io::default_thread_count();
  {
    io::worker_threads<decltype(check_sets)> pool(
        int(std::min<std::size_t>(std::size_t(threads), objects.size())) - 1, check_sets);
    check_sets();
  }
  std::vector<gp_object> kept;
  kept.reserve(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (!failures[i].failed) {
      if (i < cached_sets) objects[i].cached = cache.data() + i * state_values;
      kept.push_back(objects[i]);
      continue;
    }
    const std::string text = gp_failure_text(path, objects[i], failures[i], leap);
    if (!tle_opt.skip_failed)
      return io::usage_error(info, text +
                                       "; allowed: times where the elements propagate, or "
                                       "--skip-failed to leave the set out");
    std::fprintf(stderr, "%s: skipped %s\n", program, text.c_str());
  }
  if (kept.empty())
    return io::usage_error(info, path + ": SGP4 fails for all " + std::to_string(sets.size()) +
                                     " element sets on the grid (each listed above); nothing "
                                     "to write");

  const std::string header =
      "norad_cat_id," + (tle_opt.states_only ? std::string(io::tle_states_header())
                                             : io::track_column_header(opt.frame, opt.rate));
  std::vector<io::npy_field> npy_fields;
  if (opt.format == io::table_format::npy) {
    npy_fields = io::npy_fields_of_csv_header(header);
    npy_fields[0].type = io::npy_type::int64;          // norad_cat_id
    npy_fields[1].type = io::npy_type::datetime64_us;  // utc
  }
  ephemeris eph;  // no states: each set's SGP4 gives them
  eph.path = path;
  eph.leap_seconds = leap;
  const io::sensor_setup no_sensor;
  run_context ctx{eph,
                  plan,
                  io::field_frame_of(opt.frame),
                  opt.rate,
                  eo,
                  opt.format == io::table_format::npy,
                  npy_fields,
                  nullptr,
                  nullptr,
                  tle_opt.states_only,
                  false,
                  &no_sensor};
  ctx.objects = &kept;
  if (eop_predicted) ctx.notes = eop_predicted_note(opt);
  ctx.notes += leap_expiry_note(last_row, leap);
  std::vector<std::int64_t> checked;  // each set's first and last rows
  for (std::size_t i = 0; i < kept.size(); ++i)
    checked.insert(checked.end(),
                   {std::int64_t(i) * plan.count, std::int64_t(i + 1) * plan.count - 1});
  return write_output(info, opt, ctx, header, checked, path, max_degree, model_table);
}

}  // namespace

int main(int argc, char** argv) {
  namespace io = dipole::io;
  ::signal(SIGPIPE, SIG_IGN);  // EPIPE is handled where it happens
  const io::app_info info = track_app_info();
  // Flags -> the request (--start and --stop as text until the input's span is known).
  track_request opt;
  io::track_time_text times;
  io::tle_options tle_opt;
  std::vector<std::string> given;
  {
    const std::vector<io::flag> flags = io::with_tle_flags(io::track_flags(opt, times), tle_opt);
    const io::parse_outcome parsed = io::parse_flags(argc, argv, flags, given);
    track_request defaults;
    io::track_time_text default_times;
    io::tle_options tle_defaults;
    const int status = io::finish_parse(
        parsed, info, io::with_tle_flags(io::track_flags(defaults, default_times), tle_defaults));
    if (status >= 0) return status;
  }
  const bool from_gp = !tle_opt.gp_path.empty();
  const bool from_tle = !tle_opt.path.empty() || from_gp;
  if (const std::string why = io::input_options_error(given); !why.empty())
    return io::usage_error(info, why);
  if (const std::string why = io::track_eop_options_error(given); !why.empty())
    return io::usage_error(info, why);
  if (const io::request_error<io::track_field> e = opt.validate(); !e.ok())
    return io::usage_error(info, io::message(e, io::track_flag_names));
  // The leap-second table of every UTC time of the run, read first.
  std::string why;
  io::leap_second_file leap_file;
  dipole::leap_second_table leap;
  if (!io::track_leap_seconds(opt, leap_file, leap, why)) {
    std::fprintf(stderr, "%s: %s\n", program, why.c_str());
    return 2;
  }
  // --model-file: the model is the file's (read whole, checked, before any output).
  // --model wmmhr: the built-in set of degree 133 takes the same run-time path.
  dipole::sh_coefficient_table model_table;
  const bool wmmhr = opt.model_file.empty() && opt.model == io::model_kind::wmmhr;
  if (!opt.model_file.empty() || wmmhr) {
    if (!wmmhr && io::was_given(given, "--model"))
      return io::usage_error(
          info, "--model-file and --model: allowed: one of them (the file is the model)");
    if (wmmhr) {
      dipole::sh_table_result t = dipole::make_sh_coefficient_table(io::set_of(opt.model));
      if (!t.ok())
        return io::usage_error(info,
                               std::string("--model wmmhr: ") + dipole::to_string(t.error.problem));
      model_table = std::move(t.value);
    } else if (!io::read_sh_coefficient_file(opt.model_file, model_table, why)) {
      return io::usage_error(info, why);
    }
    if (const std::string e = io::track_model_file_error(opt, model_table.set()); !e.empty())
      return io::usage_error(info, e);
  }
  const bool from_table = !opt.model_file.empty() || wmmhr;
  const int max_degree =
      !from_table      ? io::track_max_degree(opt)
      : opt.max_degree ? *opt.max_degree
                       : std::min(model_table.set().max_degree, dipole::sh_max_degree<double>);
  if (tle_opt.all) return run_gp_all(info, opt, times, tle_opt, max_degree, leap, model_table);

  ephemeris eph;
  io::tle_source tle;
  const bool read_ok =
      from_gp ? io::read_gp_source(tle_opt.gp_path, tle_opt, tle, why, leap)
      : from_tle
          ? io::read_tle_file(tle_opt.path, tle_opt.norad_given, tle_opt.norad, tle, why, leap)
      : opt.oem.empty() ? io::read_csv_ephemeris(opt.ephemeris, opt.ephemeris_frame, eph, why, leap)
                        : io::read_oem(opt.oem, eph, why, leap);
  if (!read_ok) {
    std::fprintf(stderr, "%s: %s\n", program, why.c_str());
    return 2;
  }
  std::optional<dipole::sgp4> sgp4;
  if (from_tle) {  // no states: the times are seconds from the TLE epoch, any span
    eph.path = tle.path + " (catalogue number " + io::catalog_text(tle.gp.catalog_number) + ")";
    eph.origin = tle.epoch;
    eph.leap_seconds = leap;
    sgp4.emplace(io::tle_propagator(tle));
  }
  const std::string& path = eph.path;

  // The requested span (a TLE's: unbounded, from its epoch to a day later by default).
  const double span_lo = from_tle ? -HUGE_VAL : useable_start(eph, 0);
  const double span_hi = from_tle ? HUGE_VAL : useable_stop(eph, eph.segments.size() - 1);
  double lo = from_tle ? 0.0 : span_lo, hi = from_tle ? 86400.0 : span_hi;
  for (const char* name : {"--start", "--stop"}) {
    const bool is_start = std::string(name) == "--start";
    const std::string& text = is_start ? times.start : times.stop;
    if (text.empty()) continue;
    dipole::tai_instant at;
    if (!io::parse_time(text, dipole::time_scale::utc, true, false, at, why, leap))
      return io::usage_error(info, std::string(name) + ": " + why);
    (is_start ? opt.start : opt.stop) = at;
    const double t = dipole::seconds_between(eph.origin, at);
    if (t < span_lo || t > span_hi)
      return io::usage_error(info, std::string(name) + " " + text + " is outside the span of " +
                                       path + ": " + spans_text(eph));
    (std::string(name) == "--start" ? lo : hi) = t;
  }
  if (from_tle && !opt.stop) hi = lo + 86400.0;
  if (hi < lo) return io::usage_error(info, "--stop is before --start; allowed: stop >= start");

  sample_plan plan;
  if (opt.step_s || from_tle) {
    plan.grid = true;
    plan.t0 = lo;
    plan.step = opt.step_s.value_or(10.0);
    // Inclusive of hi where it falls on the grid (to a relative 1e-9 of a step).
    plan.count = std::int64_t(std::floor((hi - lo) / plan.step + 1e-9)) + 1;
    for (std::int64_t k = 0; k < plan.count; ++k) {  // every time checked before any output
      const double t = plan.time(eph, k);
      if (from_tle) {
        const tai_seconds when = instant_at(eph, t);
        const dipole::sgp4_result s = io::tle_state_at(*sgp4, tle.gp, when, leap);
        if (!s.ok())
          return io::usage_error(info, path + ": SGP4 fails at " + text_of(when, leap) + " (" +
                                           io::shortest(t) +
                                           " s from the epoch): " + io::sgp4_failure_text(s.error) +
                                           "; allowed: times where the elements propagate");
        continue;
      }
      if (segment_of(eph, t) < 0)
        return io::usage_error(info, "--step: the time " + text_of(instant_at(eph, t), leap) +
                                         " falls in a gap between the segments of " + path + " (" +
                                         spans_text(eph) +
                                         "); allowed: times within a segment's useable span");
    }
  } else {
    double last = -std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < eph.segments.size(); ++s) {
      const auto& seg = eph.segments[s];
      for (std::size_t i = 0; i < seg.t_s.size(); ++i) {
        const double t = seg.t_s[i];
        if (t < lo || t > hi || t < useable_start(eph, s) || t > useable_stop(eph, s) ||
            !(t > last))
          continue;
        plan.refs.push_back({std::uint32_t(s), std::uint32_t(i)});
        last = t;
      }
    }
    plan.count = std::int64_t(plan.refs.size());
  }
  if (plan.count == 0)
    return io::usage_error(info, "no sample between --start and --stop in " + path);

  // The Earth orientation: the constants, or --eop's series, every sample within it.
  io::eop_table eop_table;
  dipole::earth_orientation_inputs eo;
  if (!io::track_earth_orientation(opt, eop_table, eo, why, leap)) {
    std::fprintf(stderr, "%s: %s\n", program, why.c_str());
    return 2;
  }
  bool eop_predicted = false;
  for (std::int64_t k : {std::int64_t(0), plan.count - 1}) {  // times increase: the two ends
    const tai_seconds when = instant_at(eph, plan.time(eph, k));
    bool predicted = false;
    if (const std::string e =
            io::track_eop_time_error(opt, eo, utc_jd(when, leap), text_of(when, leap), predicted);
        !e.empty())
      return io::usage_error(info, e);
    eop_predicted = eop_predicted || predicted;
  }
  // The attitude and the magnetometer: every sample within the attitude's span.
  io::sensor_setup sensor;
  if (!sensor.configure(opt.sensor, given, opt.step_s, eph, why)) return io::usage_error(info, why);
  const bool body = opt.frame == track_frame::body;
  if (body && !sensor.has_attitude())
    return io::usage_error(info,
                           "--frame body needs an attitude; allowed: with --attitude FILE, "
                           "--attitude-inertial Q or --attitude-orbit");
  if (tle_opt.states_only && (sensor.has_attitude() || sensor.has_sensor()))
    return io::usage_error(info,
                           "the attitude and magnetometer flags apply to the field; "
                           "--states-only writes TEME states only; allowed: without them");
  if (!sensor.check_span(
          plan.count, [&](std::int64_t k) { return plan.time(eph, k); }, eph, why))
    return io::usage_error(info, why);
  sensor.prepare(plan.count, plan.grid, plan.t0);

  const std::string header = tle_opt.states_only
                                 ? io::tle_states_header()
                                 : io::track_column_header(opt.frame, opt.rate, sensor.has_sensor(),
                                                           sensor.has_sun_sensor());
  std::vector<io::npy_field> npy_fields;
  if (opt.format == io::table_format::npy) {
    npy_fields = io::npy_fields_of_csv_header(header);
    npy_fields[0].type = io::npy_type::datetime64_us;  // utc
  }
  run_context ctx{eph,
                  plan,
                  io::field_frame_of(opt.frame),
                  opt.rate,
                  eo,
                  opt.format == io::table_format::npy,
                  npy_fields,
                  from_tle ? &tle : nullptr,
                  sgp4 ? &*sgp4 : nullptr,
                  tle_opt.states_only,
                  body,
                  &sensor};
  if (eop_predicted) ctx.notes = eop_predicted_note(opt);
  // The last sample on or after the leap-second table's expiry: a warning (times increase).
  ctx.notes += leap_expiry_note(instant_at(eph, plan.time(eph, plan.count - 1)), leap);

  return write_output(info, opt, ctx, header, {0, plan.count - 1}, path, max_degree, model_table);
}
