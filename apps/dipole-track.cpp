// dipole-track: the geomagnetic field along an ephemeris from any propagator (CSV or CCSDS OEM),
// at the samples' own times, in the frame asked for. Thin: read, check every requested time,
// then stream the rows through the library (dipole/trajectory_field.hpp).
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "csv_writer.hpp"
#include "dipole/trajectory_field.hpp"
#include "dipole/trajectory_interpolation.hpp"
#include "dipole/trajectory_models.hpp"
#include "dipole/version.hpp"
#include "ephemeris_file.hpp"
#include "flag_parser.hpp"
#include "model_sets.hpp"
#include "output_target.hpp"
#include "row_stream.hpp"
#include "usage.hpp"

namespace {

constexpr const char* program = "dipole-track";

dipole::app::app_info track_app_info() {
  dipole::app::app_info info;
  info.program = program;
  info.synopsis = "(--ephemeris FILE | --oem FILE) [options]";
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
      "Output: the header, then one row per sample:\n"
      "utc,t_s,x_itrf_km,y_itrf_km,z_itrf_km,lat_deg,lon_deg,alt_km, the field [T] in the frame\n"
      "(Bx_GCRF_T,By_GCRF_T,Bz_GCRF_T; _TEME_, _ITRF_, _O_ likewise; BN_T,BE_T,BD_T for ned),\n"
      "B_T, and with --rate its time derivative seen in that frame (dBx_GCRF_dt_T_s, ...).\n"
      "utc with microseconds; t_s since the first sample (SI seconds); lat/lon/alt WGS84\n"
      "geodetic. Frames: gcrf (IAU 2006/2000B, frame bias), teme (SGP4's), itrf (with\n"
      "--xp-arcsec/--yp-arcsec), ned (local geodetic north/east/down), orbit (x along the\n"
      "transverse velocity, z to the Earth's centre, y = z x x, from the GCRF state).\n";
  info.epilogue =
      "Exit status: 0 success; 1 a read or write error; 2 a bad option or bad input (one line\n"
      "on standard error naming the file and line, or the flag; no output file is written).\n"
      "Closed pipe (| head): 141, quietly.\n";
  info.version = std::string(program) + " " + dipole::version_string;
  return info;
}

struct options {
  std::string ephemeris, oem, ephemeris_frame = "gcrf", start, stop;
  std::optional<double> step_s;
  std::string model = "igrf";
  std::int64_t max_degree = 0;  ///< 0: not given, the model's full degree
  std::string frame = "itrf";
  bool rate = false;
  double dut1_s = 0.0, xp_arcsec = 0.0, yp_arcsec = 0.0;
  std::string output;
  std::int64_t threads = 0;
};

std::vector<dipole::app::flag> track_flags(options& o) {
  namespace app = dipole::app;
  using app::bound;
  return app::flag_table(
      {app::section("Input",
                    {
                        app::text_flag("--ephemeris", "a CSV file path", o.ephemeris)
                            .help("the states as CSV (see above)"),
                        app::text_flag("--oem", "a CCSDS OEM (KVN) file path", o.oem)
                            .help("the states as a CCSDS OEM (see above)"),
                        app::choice_flag("--ephemeris-frame", {"gcrf", "eme2000", "teme", "itrf"},
                                         o.ephemeris_frame)
                            .help("the frame of the --ephemeris states (an OEM names its own)"),
                    }),
       app::section(
           "Sampling",
           {
               app::text_flag("--start", "a UTC time YYYY-MM-DDThh:mm:ss[.fraction]Z", o.start)
                   .value("UTC")
                   .help("first sample", "the first state"),
               app::text_flag("--stop", "a UTC time YYYY-MM-DDThh:mm:ss[.fraction]Z", o.stop)
                   .value("UTC")
                   .help("last sample, inclusive where it falls on the grid", "the last state"),
               app::real_flag("--step", "s", 0.0, bound::open, 1e7, bound::closed, o.step_s)
                   .value("SECONDS")
                   .help("a regular grid from --start, interpolated", "the file's own epochs"),
           }),
       app::section(
           "Model and frame",
           {
               app::choice_flag("--model", {"dipole", "igrf", "wmm"}, o.model)
                   .help(std::string("igrf: ") + dipole::igrf14.display_name +
                         "; dipole: " + dipole::igrf14.display_name +
                         "'s centred dipole of each sample's year; wmm: " +
                         dipole::wmm2025.display_name + ", samples in " +
                         app::years_text(dipole::wmm2025)),
               app::integer_flag("--max-degree", "degree; " + app::degrees_by_model_text(), 1,
                                 app::max_degree_of_all_models(), o.max_degree)
                   .help("truncate the model at degree N (not with --model dipole)",
                         "the model's full degree"),
               app::choice_flag("--frame", {"gcrf", "teme", "itrf", "ned", "orbit"}, o.frame)
                   .help("the frame of the field components"),
               app::switch_flag("--rate", o.rate).help("add dB/dt seen in that frame [T/s]"),
               app::real_flag("--dut1", "s", -0.9, bound::open, 0.9, bound::open, o.dut1_s)
                   .value("SECONDS")
                   .help("UT1 - UTC (IERS Bulletin A)"),
               app::real_flag("--xp-arcsec", "arcsec", -2.0, bound::closed, 2.0, bound::closed,
                              o.xp_arcsec)
                   .help("polar motion x (IERS Bulletin A)"),
               app::real_flag("--yp-arcsec", "arcsec", -2.0, bound::closed, 2.0, bound::closed,
                              o.yp_arcsec)
                   .help("polar motion y (IERS Bulletin A)"),
           }),
       app::section(
           "Output",
           {
               app::text_flag("--output", "a file path, or - for standard output", o.output)
                   .alias("-o")
                   .help("write FILE atomically (a temporary beside it, renamed at the end)",
                         "stdout"),
               app::integer_flag("--threads", "threads", 0, 64, o.threads)
                   .help("threads formatting rows; 0: the machine's cores, up to 8"),
           })});
}

std::string column_header(const std::string& frame, bool rate) {
  std::string h = "utc,t_s,x_itrf_km,y_itrf_km,z_itrf_km,lat_deg,lon_deg,alt_km,";
  std::string c[3];
  if (frame == "ned") {
    c[0] = "N", c[1] = "E", c[2] = "D";
  } else {
    const std::string tag = frame == "orbit"  ? "O"
                            : frame == "gcrf" ? "GCRF"
                            : frame == "teme" ? "TEME"
                                              : "ITRF";
    for (int k = 0; k < 3; ++k) c[k] = std::string(1, char('x' + k)) + "_" + tag;
  }
  for (int k = 0; k < 3; ++k) h += "B" + c[k] + "_T,";
  h += "B_T";
  if (rate)
    for (int k = 0; k < 3; ++k) h += ",dB" + c[k] + "_dt_T_s";
  return h + "\n";
}

dipole::state_frame state_frame_from(const std::string& s) {
  if (s == "eme2000") return dipole::state_frame::eme2000;
  if (s == "teme") return dipole::state_frame::teme;
  if (s == "itrf") return dipole::state_frame::itrf;
  return dipole::state_frame::gcrf;
}
dipole::field_frame field_frame_from(const std::string& s) {
  if (s == "gcrf") return dipole::field_frame::gcrf;
  if (s == "teme") return dipole::field_frame::teme;
  if (s == "ned") return dipole::field_frame::ned;
  if (s == "orbit") return dipole::field_frame::orbit;
  return dipole::field_frame::itrf;
}

using dipole::app::ephemeris;
using dipole::app::tai_instant;

/// A TAI instant as whole seconds plus a fraction in [0, 1).
struct split_instant {
  std::int64_t s;
  double fraction;
};
split_instant instant_at(const ephemeris& eph, double t) {
  const double total = double(eph.origin.ps) * 1e-12 + t;
  const double whole = std::floor(total);
  return {eph.origin.s + std::int64_t(whole), total - whole};
}
split_instant instant_of(const tai_instant& e) { return {e.s, double(e.ps) * 1e-12}; }
std::string text_of(const split_instant& i) { return dipole::app::utc_text_us(i.s, i.fraction); }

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
  return dipole::app::seconds_between(eph.origin, eph.segments[s].useable_start);
}
double useable_stop(const ephemeris& eph, std::size_t s) {
  return dipole::app::seconds_between(eph.origin, eph.segments[s].useable_stop);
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
    out += text_of(instant_of(eph.segments[s].useable_start)) + " to " +
           text_of(instant_of(eph.segments[s].useable_stop));
  }
  return out;
}

int report_output_error(dipole::app::output_target& out, int err) {
  out.abandon();
  if (err == EPIPE) return 128 + SIGPIPE;
  std::fprintf(stderr, "%s: cannot write %s: %s\n", program, out.display_name().c_str(),
               std::strerror(err));
  return 1;
}

struct run_context {
  const ephemeris& eph;
  const sample_plan& plan;
  dipole::field_frame frame;
  bool rate;
  dipole::earth_orientation_inputs eo;
};

/// The state of the ephemeris at t (exact at its own epochs, else interpolated).
bool state_at(const run_context& c, std::int64_t k, dipole::Vector3<double>& r,
              dipole::Vector3<double>& v, dipole::state_frame& frame, split_instant& when) {
  const double t = c.plan.time(c.eph, k);
  if (!c.plan.grid) {
    const sample_plan::ref& ref = c.plan.refs[std::size_t(k)];
    const auto& seg = c.eph.segments[ref.segment];
    r = seg.r_m[ref.index];
    v = seg.v_m_s[ref.index];
    frame = seg.frame;
    when = instant_of(seg.epochs[ref.index]);
    return true;
  }
  const int s = segment_of(c.eph, t);
  if (s < 0) return false;
  const auto& seg = c.eph.segments[std::size_t(s)];
  const dipole::trajectory_view<double> view{seg.t_s.data(), seg.r_m.data(), seg.v_m_s.data(),
                                             seg.t_s.size()};
  dipole::interpolated_state<double> st;
  if (seg.interpolation == dipole::app::interpolation_kind::hermite) {
    st = dipole::interpolate_hermite(view, t);
  } else {
    st = dipole::interpolate_lagrange(view, t, seg.degree);
    // Velocities interpolated as their own series (the OEM convention), not differentiated.
    const dipole::trajectory_view<double> vel{seg.t_s.data(), seg.v_m_s.data(), nullptr,
                                              seg.t_s.size()};
    st.velocity = dipole::interpolate_lagrange(vel, t, seg.degree).position;
  }
  if (!st.ok()) return false;
  r = st.position;
  v = st.velocity;
  frame = seg.frame;
  when = instant_at(c.eph, t);
  return true;
}

template <class Model>
int write_rows(const Model& model, const run_context& c, dipole::app::output_target& out,
               int threads) {
  namespace app = dipole::app;
  const double t_first = c.plan.time(c.eph, 0);
  constexpr double rad_to_deg = double(180.0L / dipole::constants::pi);
  const std::size_t max_row_bytes = 40 + 15 * (app::csv_writer::max_number_chars + 1);
  auto encode_row = [&](std::int64_t k, char* at) {
    dipole::Vector3<double> r, v;
    dipole::state_frame frame{};
    split_instant when{};
    double row[14];
    std::fill(std::begin(row), std::end(row), std::nan(""));
    if (state_at(c, k, r, v, frame, when)) {
      const dipole::app::utc_split u = dipole::app::utc_from_tai(when.s, when.fraction);
      const dipole::trajectory_field_sample<double> f = dipole::field_along_trajectory<double>(
          model, dipole::app::utc_julian_date(u), r, v, frame, c.frame, c.rate, c.eo);
      row[0] = c.plan.time(c.eph, k) - t_first;
      for (int i = 0; i < 3; ++i) row[1 + i] = f.r_itrf_m[i] / 1000.0;
      row[4] = f.geodetic.lat_rad * rad_to_deg;
      row[5] = f.geodetic.lon_rad * rad_to_deg;
      row[6] = f.geodetic.height_m / 1000.0;
      for (int i = 0; i < 3; ++i) row[7 + i] = f.B_T[i];
      row[10] = f.B_T.norm();
      for (int i = 0; i < 3; ++i) row[11 + i] = f.dB_dt_T_s[i];
    }
    const std::string utc = text_of(when);
    at = std::copy(utc.begin(), utc.end(), at);
    *at++ = ',';
    return app::csv_writer::format_row(at, row, c.rate ? 14 : 11);
  };
  return app::stream_encoded_rows(out.fd(), c.plan.count, max_row_bytes, threads, encode_row,
                                  [](std::int64_t) {});
}

}  // namespace

int main(int argc, char** argv) {
  namespace app = dipole::app;
  ::signal(SIGPIPE, SIG_IGN);  // EPIPE is handled where it happens
  const app::app_info info = track_app_info();
  options opt;
  std::vector<std::string> given;
  {
    const std::vector<app::flag> flags = track_flags(opt);
    const app::parse_outcome parsed = app::parse_flags(argc, argv, flags, given);
    options defaults;
    const int status = app::finish_parse(parsed, info, track_flags(defaults));
    if (status >= 0) return status;
  }
  if (opt.ephemeris.empty() == opt.oem.empty())
    return app::usage_error(info, "give one of --ephemeris FILE or --oem FILE");
  if (app::was_given(given, "--ephemeris-frame") && !opt.oem.empty())
    return app::usage_error(info,
                            "--ephemeris-frame applies to --ephemeris; an OEM names its "
                            "REF_FRAME");
  if (app::was_given(given, "--max-degree") && opt.model == "dipole")
    return app::usage_error(
        info, "--max-degree applies to igrf and wmm; allowed: with --model igrf or --model wmm");
  if (app::was_given(given, "--max-degree")) {
    const std::string why =
        app::model_degree_error("--max-degree", opt.max_degree, app::set_of_model(opt.model));
    if (!why.empty()) return app::usage_error(info, why);
  }
  const int max_degree =
      opt.max_degree > 0 ? int(opt.max_degree) : app::set_of_model(opt.model).max_degree;

  ephemeris eph;
  std::string why;
  const bool read_ok =
      opt.oem.empty()
          ? app::read_csv_ephemeris(opt.ephemeris, state_frame_from(opt.ephemeris_frame), eph, why)
          : app::read_oem(opt.oem, eph, why);
  if (!read_ok) {
    std::fprintf(stderr, "%s: %s\n", program, why.c_str());
    return 2;
  }
  const std::string& path = eph.path;

  // The requested span.
  double span_lo = useable_start(eph, 0), span_hi = useable_stop(eph, eph.segments.size() - 1);
  double lo = span_lo, hi = span_hi;
  for (const char* name : {"--start", "--stop"}) {
    const std::string& text = std::string(name) == "--start" ? opt.start : opt.stop;
    if (text.empty()) continue;
    tai_instant at;
    if (!app::parse_time(text, app::time_system::utc, true, false, at, why))
      return app::usage_error(info, std::string(name) + ": " + why);
    const double t = app::seconds_between(eph.origin, at);
    if (t < span_lo || t > span_hi)
      return app::usage_error(info, std::string(name) + " " + text + " is outside the span of " +
                                        path + ": " + spans_text(eph));
    (std::string(name) == "--start" ? lo : hi) = t;
  }
  if (hi < lo) return app::usage_error(info, "--stop is before --start; allowed: stop >= start");

  sample_plan plan;
  if (opt.step_s) {
    plan.grid = true;
    plan.t0 = lo;
    plan.step = *opt.step_s;
    // Inclusive of hi where it falls on the grid (to a relative 1e-9 of a step).
    plan.count = std::int64_t(std::floor((hi - lo) / plan.step + 1e-9)) + 1;
    for (std::int64_t k = 0; k < plan.count; ++k) {  // every time checked before any output
      const double t = plan.time(eph, k);
      if (segment_of(eph, t) < 0)
        return app::usage_error(info, "--step: the time " + text_of(instant_at(eph, t)) +
                                          " falls in a gap between the segments of " + path + " (" +
                                          spans_text(eph) +
                                          "); allowed: times within a segment's useable span");
    }
  } else {
    double last = -INFINITY;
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
    return app::usage_error(info, "no sample between --start and --stop in " + path);

  const dipole::earth_orientation_inputs eo{
      opt.dut1_s, {opt.xp_arcsec * dipole::rad_per_arcsec, opt.yp_arcsec * dipole::rad_per_arcsec}};
  const run_context ctx{eph, plan, field_frame_from(opt.frame), opt.rate, eo};

  // The model, and its validity at the first and the last sample (decimal years increase).
  std::unique_ptr<dipole::igrf_series<double>> series;
  std::optional<dipole::trajectory_igrf_model<double>> igrf;
  std::optional<dipole::trajectory_wmm_model<double>> wmm;
  const dipole::trajectory_dipole_model<double> dipole_model;
  if (opt.model != "dipole")
    series =
        std::make_unique<dipole::igrf_series<double>>(max_degree, app::set_of_model(opt.model));
  if (opt.model == "igrf") igrf.emplace(*series);
  if (opt.model == "wmm") wmm.emplace(*series);
  for (std::int64_t k : {std::int64_t(0), plan.count - 1}) {
    const split_instant when = instant_at(eph, plan.time(eph, k));
    const dipole::app::utc_split u = dipole::app::utc_from_tai(when.s, when.fraction);
    const dipole::sample_instant si = dipole::instant_from_utc(dipole::app::utc_julian_date(u), eo);
    const dipole::field_model_check check = igrf  ? igrf->check(si.decimal_year)
                                            : wmm ? wmm->check(si.decimal_year)
                                                  : dipole_model.check(si.decimal_year);
    if (!si.ok() || !check.ok())
      return app::usage_error(info, path + ": the time " + text_of(when) + " (decimal year " +
                                        app::shortest(si.decimal_year) + ") is outside the " +
                                        opt.model + " model's validity, " +
                                        app::shortest(check.valid_from_year) + " to " +
                                        app::shortest(check.valid_until_year));
  }

  app::output_target out;
  if (!out.open(opt.output, why)) {
    std::fprintf(stderr, "%s: %s\n", program, why.c_str());
    return 1;
  }
  {
    app::csv_writer header(out.fd(), 1024);
    header.text(column_header(opt.frame, opt.rate));
    if (!header.flush()) return report_output_error(out, header.error());
  }
  const int threads = opt.threads > 0
                          ? int(opt.threads)
                          : int(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
  const int err = igrf  ? write_rows(*igrf, ctx, out, threads)
                  : wmm ? write_rows(*wmm, ctx, out, threads)
                        : write_rows(dipole_model, ctx, out, threads);
  if (err) return report_output_error(out, err);
  if (!out.commit(why, false)) {
    std::fprintf(stderr, "%s: %s\n", program, why.c_str());
    return 1;
  }
  return 0;
}
