// The definitions of track_cli.hpp's functions, compiled once into dipole::io.
#include "dipole/io/track_cli.hpp"

namespace dipole::io {

std::string iso_date_of_mjd(long mjd) {
  const dipole::calendar_date d = dipole::date_from_mjd(mjd);
  char text[16];
  std::snprintf(text, sizeof text, "%04d-%02d-%02d", d.year, d.month, d.day);
  return text;
}

std::string built_in_leap_seconds_text() {
  const dipole::leap_second_table t = dipole::default_leap_seconds();
  const dipole::leap_second_entry& last = t.entries[t.size - 1];
  return "the built-in table (TAI - UTC " + std::to_string(last.tai_minus_utc_s) + " s from " +
         iso_date_of_mjd(dipole::mjd_from_date(last.year, last.month, 1)) + ", expires " +
         iso_date_of_mjd(t.expires_mjd) + ")";
}

std::string track_model_file_error(const track_request& r, const igrf_coefficient_set& set) {
  if (r.max_degree) {
    std::string why = model_degree_error("--max-degree", *r.max_degree, set);
    if (!why.empty()) return why;
  }
  return {};
}

std::vector<flag> track_flags(track_request& o, track_time_text& times) {
  return flag_table(
      {section("Input",
               {
                   text_flag("--ephemeris", "a CSV file path", o.ephemeris)
                       .help("the states as CSV (see above)"),
                   text_flag("--oem", "a CCSDS OEM (KVN) file path", o.oem)
                       .help("the states as a CCSDS OEM (see above)"),
                   choice_flag("--ephemeris-frame", state_frame_names, o.ephemeris_frame)
                       .help("the frame of the --ephemeris states (an OEM names its own)"),
                   text_flag("--leap-seconds", "a Leap_Second.dat or leap-seconds.list path",
                             o.leap_seconds)
                       .help("TAI - UTC from FILE for every UTC time of the run: the input's, "
                             "--start, --stop and the rows' (23:59:60 in its leap seconds), "
                             "the decimal year; a time on or after its expiry warns",
                             built_in_leap_seconds_text()),
               }),
       section("Sampling",
               {
                   text_flag("--start", "a UTC time YYYY-MM-DDThh:mm:ss[.fraction]Z", times.start)
                       .value("UTC")
                       .help("first sample", "the first state; the epoch for --tle"),
                   text_flag("--stop", "a UTC time YYYY-MM-DDThh:mm:ss[.fraction]Z", times.stop)
                       .value("UTC")
                       .help("last sample, inclusive where it falls on the grid",
                             "the last state; --start + 1 day for --tle"),
                   real_flag("--step", track_ranges::step(), o.step_s)
                       .value("SECONDS")
                       .help("a regular grid from --start, interpolated",
                             "the file's own epochs; 10 for --tle"),
               }),
       section("Model and frame",
               {
                   choice_flag("--model", track_cli_model_names, o.model)
                       .help(std::string("igrf: ") + dipole::igrf14.display_name +
                             "; dipole: " + dipole::igrf14.display_name +
                             "'s centred dipole of each sample's year; wmm: " +
                             dipole::wmm2025.display_name + ", samples in " +
                             years_text(dipole::wmm2025) + wmmhr_help()),
                   text_flag("--model-file", "a WMM .COF file, an IAGA IGRF table or an SHC file",
                             o.model_file)
                       .help("the model read from FILE at run time instead of a built-in one "
                             "(not with --model): any degree up to " +
                             std::to_string(sh_max_degree<double>) +
                             ", its own epochs, time rule and span"),
                   integer_flag("--max-degree", track_ranges::max_degree(), o.max_degree)
                       .help("truncate the model at degree N (not with --model dipole)",
                             "the model's full degree"),
                   choice_flag("--frame", track_frame_names, o.frame)
                       .help("the frame of the field components"),
                   switch_flag("--rate", o.rate).help("add dB/dt seen in that frame [T/s]"),
                   real_flag("--dut1", track_ranges::dut1(), o.dut1_s)
                       .value("SECONDS")
                       .help("UT1 - UTC (IERS Bulletin A)"),
                   real_flag("--xp-arcsec", "arcsec", -2.0, bound::closed, 2.0, bound::closed,
                             o.xp_rad, rad_of_arcsec)
                       .help("polar motion x (IERS Bulletin A)", "0"),
                   real_flag("--yp-arcsec", "arcsec", -2.0, bound::closed, 2.0, bound::closed,
                             o.yp_rad, rad_of_arcsec)
                       .help("polar motion y (IERS Bulletin A)", "0"),
                   text_flag("--eop", "an IERS finals, EOP 20 or 14 C04 or CelesTrak EOP CSV path",
                             o.eop)
                       .help("UT1 - UTC, polar motion and dX, dY from FILE, interpolated at "
                             "each sample (instead of the three constants)",
                             "the constants"),
               }),
       section("Output",
               {
                   text_flag("--output", "a file path, or - for standard output", o.output)
                       .alias("-o")
                       .help("write FILE atomically (a temporary beside it, renamed at the end)",
                             "stdout"),
                   integer_flag("--threads", track_ranges::threads(), o.threads)
                       .help("threads formatting rows; 0: the machine's cores, up to 8"),
                   choice_flag("--format", table_format_names, o.format)
                       .help("csv: text, every number shortest round-trip; npy: NumPy .npy 1.0, a "
                             "record per row with the CSV's column names as fields (utc as "
                             "datetime64[us], the others float64)"),
               }),
       sensor_flags(o.sensor)});
}

std::string track_column_header(track_frame frame, bool rate, bool sensor, bool sun_sensor) {
  std::string h = "utc,t_s,x_itrf_km,y_itrf_km,z_itrf_km,lat_deg,lon_deg,alt_km,";
  std::string c[3];
  if (frame == track_frame::ned) {
    c[0] = "N", c[1] = "E", c[2] = "D";
  } else {
    const std::string tag = frame == track_frame::orbit  ? "O"
                            : frame == track_frame::body ? "B"
                            : frame == track_frame::gcrf ? "GCRF"
                            : frame == track_frame::teme ? "TEME"
                                                         : "ITRF";
    for (int k = 0; k < 3; ++k) c[k] = std::string(1, char('x' + k)) + "_" + tag;
  }
  for (int k = 0; k < 3; ++k) h += "B" + c[k] + "_T,";
  h += "B_T";
  if (rate)
    for (int k = 0; k < 3; ++k) h += ",dB" + c[k] + "_dt_T_s";
  if (sensor) h += ",mx_S_T,my_S_T,mz_S_T";
  if (sun_sensor) h += ",sx_B,sy_B,sz_B,sun_lit";
  return h + "\n";
}

std::string track_eop_options_error(const std::vector<std::string>& given) {
  if (was_given(given, "--eop"))
    for (const char* name : {"--dut1", "--xp-arcsec", "--yp-arcsec"})
      if (was_given(given, name))
        return std::string("--eop and ") + name +
               " are exclusive; allowed: the file's values or the constants";
  return {};
}

bool track_leap_seconds(const track_request& opt, leap_second_file& file,
                        dipole::leap_second_table& table, std::string& why) {
  table = dipole::default_leap_seconds();
  if (opt.leap_seconds.empty()) return true;
  if (!read_leap_seconds_file(opt.leap_seconds, file, why)) return false;
  table = file.table();
  return true;
}

bool track_earth_orientation(const track_request& opt, eop_table& table,
                             dipole::earth_orientation_inputs& eo, std::string& why,
                             const dipole::leap_second_table& leap) {
  eo = earth_orientation_of(opt);
  eo.leap_seconds = leap;
  if (opt.eop.empty()) return true;
  if (!read_eop_file(opt.eop, table, why, leap)) return false;
  eo.series = table.series();
  return true;
}

std::string track_eop_time_error(const track_request& opt,
                                 const dipole::earth_orientation_inputs& eo,
                                 const dipole::julian_date& utc, const std::string& utc_text,
                                 bool& predicted) {
  predicted = false;
  if (eo.series.size == 0) return {};
  const dipole::eop_result<dipole::eop_values> v =
      dipole::eop_values_at(eo.series, utc, eo.leap_seconds);
  predicted = v.ok() && v.value.predicted;
  if (v.ok() || v.error.problem != dipole::eop_problem::outside) return {};
  const dipole::calendar_date a = dipole::date_from_mjd(v.error.first_mjd);
  const dipole::calendar_date b = dipole::date_from_mjd(v.error.last_mjd);
  char span[96];
  std::snprintf(span, sizeof span, "MJD %ld to %ld (%04d-%02d-%02d to %04d-%02d-%02d)",
                v.error.first_mjd, v.error.last_mjd, a.year, a.month, a.day, b.year, b.month,
                b.day);
  return "--eop " + opt.eop + ": the time " + utc_text +
         " is outside its Earth-orientation series, " + span +
         "; allowed: times within the file's days";
}

std::string leap_second_expiry_warning(long utc_mjd, const dipole::leap_second_table& table) {
  if (!dipole::past_expiry(utc_mjd, table)) return {};
  const dipole::calendar_date d = dipole::date_from_mjd(utc_mjd);
  const dipole::calendar_date x = dipole::date_from_mjd(table.expires_mjd);
  char text[200];
  std::snprintf(text, sizeof text,
                "%04d-%02d-%02d is on or after %04d-%02d-%02d, the expiry of the leap-second "
                "table: a leap second announced since is not applied",
                d.year, d.month, d.day, x.year, x.month, x.day);
  return text;
}

void fill_track_row(const dipole::trajectory_field_sample<double>& f, double t_s, bool rate,
                    double* row) noexcept {
  constexpr double rad_to_deg = double(180.0L / dipole::constants::pi);
  row[0] = t_s;
  for (int i = 0; i < 3; ++i) row[1 + i] = f.r_itrf_m[i] / 1000.0;
  row[4] = f.geodetic.lat_rad * rad_to_deg;
  row[5] = f.geodetic.lon_rad * rad_to_deg;
  row[6] = f.geodetic.height_m / 1000.0;
  for (int i = 0; i < 3; ++i) row[7 + i] = f.B_T[i];
  row[10] = f.B_T.norm();
  if (rate)
    for (int i = 0; i < 3; ++i) row[11 + i] = f.dB_dt_T_s[i];
}

}  // namespace dipole::io
