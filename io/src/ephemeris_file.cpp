// The definitions of ephemeris_file.hpp's functions, compiled once into dipole::io.
#include "dipole/io/ephemeris_file.hpp"

namespace dipole::io {

std::string utc_text_us(std::int64_t S, double fraction, const dipole::leap_second_table& table) {
  std::int64_t us = std::llround(fraction * 1e6);
  if (us >= 1000000) {
    us -= 1000000;
    ++S;
  }
  const dipole::utc_fields c = dipole::civil_of(dipole::utc_from_tai(S, 0.0, table));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%06lldZ", c.year, c.month, c.day,
                c.hour, c.minute, c.second, static_cast<long long>(us));
  return buf;
}

bool parse_time(std::string_view text, time_scale ts, bool require_z, bool allow_doy,
                tai_instant& out, std::string& why, const dipole::leap_second_table& table) {
  const dipole::instant_error e =
      dipole::parse_instant(text, ts, {require_z, allow_doy}, out, table);
  if (e.ok()) return true;
  const std::string allowed = require_z ? "an ISO 8601 UTC time YYYY-MM-DDThh:mm:ss[.fraction]Z"
                                        : "a CCSDS time YYYY-MM-DDThh:mm:ss[.fraction] or "
                                          "YYYY-DDDThh:mm:ss[.fraction]";
  // The core's words, except where the reader says more.
  std::string detail = dipole::to_string(e.problem);
  if (e.problem == dipole::instant_problem::not_a_leap_second) {
    // The table's last step starts a month: its leap second ends the day before.
    const dipole::leap_second_entry& last = table.entries[table.size - 1];
    const dipole::calendar_date d =
        dipole::date_from_mjd(dipole::mjd_from_date(last.year, last.month, 1) - 1);
    char day[16];
    std::snprintf(day, sizeof day, "%04d-%02d-%02d", d.year, d.month, d.day);
    detail =
        "is not a leap second: 23:59:60 exists only at the end of a day that ends "
        "with one (the last: " +
        std::string(day) + ")";
  } else if (e.problem == dipole::instant_problem::civil)
    detail = std::string("has a ") + dipole::to_string(e.civil_error.field) + " that " +
             dipole::to_string(e.civil_error.problem);
  why = "time '" + printable(text) + "' " + detail + "; allowed: " + allowed;
  return false;
}

}  // namespace dipole::io

namespace dipole::io {

namespace detail {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  if (sep == ' ') {
    std::size_t k = 0;
    while (k < s.size()) {
      while (k < s.size() && (s[k] == ' ' || s[k] == '\t')) ++k;
      const std::size_t b = k;
      while (k < s.size() && s[k] != ' ' && s[k] != '\t') ++k;
      if (k > b) out.push_back(s.substr(b, k - b));
    }
    return out;
  }
  std::size_t b = 0;
  for (std::size_t k = 0; k <= s.size(); ++k)
    if (k == s.size() || s[k] == sep) {
      out.push_back(trim(s.substr(b, k - b)));
      b = k + 1;
    }
  return out;
}

bool add_state(ephemeris& eph, ephemeris_segment& seg, const tai_instant& at, const double (&v)[6],
               std::string& why) {
  if (eph.segments.empty() && seg.epochs.empty()) eph.origin = at;
  if (!seg.epochs.empty() && !(seconds_between(seg.epochs.back(), at) > 0.0)) {
    why = "epoch is not after the previous one; allowed: strictly increasing epochs";
    return false;
  }
  // Interpolation works in double seconds from the first epoch; two epochs apart by less than
  // half a step of that double would be one node twice (a division by zero in Lagrange's basis).
  const double t = seconds_between(eph.origin, at);
  if (!seg.t_s.empty() && !(t > seg.t_s.back())) {
    why = "epoch is " + shortest(seconds_between(seg.epochs.back(), at)) +
          " s after the previous one, which seconds from the first epoch (" + shortest(t) +
          " s) cannot tell apart in a double; allowed: epochs at least " +
          shortest(std::nextafter(t, HUGE_VAL) - t) + " s apart here";
    return false;
  }
  seg.epochs.push_back(at);
  seg.t_s.push_back(t);
  seg.r_m.emplace_back(v[0] * 1000.0, v[1] * 1000.0, v[2] * 1000.0);
  seg.v_m_s.emplace_back(v[3] * 1000.0, v[4] * 1000.0, v[5] * 1000.0);
  return true;
}

}  // namespace detail

}  // namespace dipole::io

namespace dipole::io {

bool read_lines(const std::string& path, std::vector<std::string>& lines, std::string& why) {
  std::ifstream in(path);
  if (!in) {
    why = path + ": cannot open";
    return false;
  }
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  if (in.bad()) {
    why = path + ": read error";
    return false;
  }
  return true;
}

bool read_csv_ephemeris(const std::string& path, dipole::state_frame frame, ephemeris& eph,
                        std::string& why, const dipole::leap_second_table& table) {
  std::vector<std::string> lines;
  if (!read_lines(path, lines, why)) return false;
  eph.path = path;
  eph.leap_seconds = table;
  ephemeris_segment seg;
  seg.frame = frame;
  seg.first_line = 2;
  auto fail = [&](std::size_t line_no, const std::string& what) {
    why = path + ":" + std::to_string(line_no) + ": " + what;
    return false;
  };
  if (lines.empty() || detail::trim(lines[0]) != csv_header_text)
    return fail(1, std::string("the header must be exactly ") + csv_header_text);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::string_view line = detail::trim(lines[k]);
    if (line.empty()) continue;
    const std::vector<std::string_view> f = detail::split(line, ',');
    if (f.size() != 7)
      return fail(k + 1, "has " + std::to_string(f.size()) + " columns; allowed: 7 (" +
                             csv_header_text + ")");
    tai_instant at;
    std::string t_why;
    if (!parse_time(f[0], time_scale::utc, true, false, at, t_why, table))
      return fail(k + 1, t_why);
    double v[6];
    static const char* names[6] = {"x_km", "y_km", "z_km", "vx_km_s", "vy_km_s", "vz_km_s"};
    for (int c = 0; c < 6; ++c)
      if (!parse_finite_double(f[std::size_t(c) + 1], v[c]))
        return fail(k + 1, std::string(names[c]) + " '" + printable(f[std::size_t(c) + 1]) +
                               "' is not a finite number; allowed: a finite decimal number");
    if (!detail::add_state(eph, seg, at, v, t_why)) return fail(k + 1, t_why);
  }
  if (seg.epochs.size() < 2) return fail(lines.size(), "fewer than 2 states; allowed: 2 or more");
  seg.useable_start = seg.epochs.front();
  seg.useable_stop = seg.epochs.back();
  eph.segments.push_back(std::move(seg));
  return true;
}

bool read_oem(const std::string& path, ephemeris& eph, std::string& why,
              const dipole::leap_second_table& table) {
  std::vector<std::string> lines;
  if (!read_lines(path, lines, why)) return false;
  eph.path = path;
  eph.leap_seconds = table;
  std::size_t line_no = 0;
  auto fail = [&](const std::string& what) {
    why = path + ":" + std::to_string(line_no) + ": " + what;
    return false;
  };
  enum class where { header, meta, data, covariance } at = where::header;
  bool version_seen = false;
  ephemeris_segment seg;
  time_scale ts = time_scale::utc;
  std::string start_text, stop_text, ustart_text, ustop_text;
  std::size_t start_line = 0, stop_line = 0, ustart_line = 0, ustop_line = 0;
  bool have_frame = false, have_center = false, have_ts = false;
  tai_instant start{}, stop{};

  auto finish_segment = [&]() -> bool {
    if (seg.epochs.empty()) return true;
    const std::size_t needed =
        seg.interpolation == interpolation_kind::lagrange ? std::size_t(seg.degree) + 1 : 2;
    if (seg.epochs.size() < needed)
      return fail("the segment from line " + std::to_string(seg.first_line) + " has " +
                  std::to_string(seg.epochs.size()) + " states; allowed: at least " +
                  std::to_string(needed) + " for its interpolation");
    // The useable span: USEABLE_START/STOP_TIME if given, else START/STOP_TIME, within the data.
    auto later = [](const tai_instant& a, const tai_instant& b) {
      return seconds_between(a, b) < 0.0 ? a : b;
    };
    auto earlier = [](const tai_instant& a, const tai_instant& b) {
      return seconds_between(a, b) > 0.0 ? a : b;
    };
    seg.useable_start = later(seg.useable_start, seg.epochs.front());
    seg.useable_stop = earlier(seg.useable_stop, seg.epochs.back());
    eph.segments.push_back(std::move(seg));
    seg = ephemeris_segment{};
    return true;
  };

  for (const std::string& raw : lines) {
    ++line_no;
    const std::string_view line = detail::trim(raw);
    if (line.empty() || line.substr(0, 7) == "COMMENT") continue;
    if (at == where::covariance) {
      if (line == "COVARIANCE_STOP") at = where::data;
      continue;
    }
    if (line == "META_START") {
      if (at == where::meta) return fail("META_START inside a META block");
      if (!version_seen) return fail("CCSDS_OEM_VERS must come first; allowed: 2.0 or 3.0");
      if (!finish_segment()) return false;
      at = where::meta;
      have_frame = have_center = have_ts = false;
      start_text = stop_text = ustart_text = ustop_text = "";
      seg.first_line = int(line_no);
      continue;
    }
    if (line == "META_STOP") {
      if (at != where::meta) return fail("META_STOP without META_START");
      if (!have_center) return fail("the META block lacks CENTER_NAME; allowed: EARTH");
      if (!have_frame)
        return fail("the META block lacks REF_FRAME; allowed: GCRF, EME2000, ITRF..., TEME");
      if (!have_ts) return fail("the META block lacks TIME_SYSTEM; allowed: UTC, TAI, TT, GPS");
      if (start_text.empty() || stop_text.empty())
        return fail("the META block lacks START_TIME or STOP_TIME");
      auto parse_meta_time = [&](const std::string& text, std::size_t ln, tai_instant& out) {
        std::string t_why;
        if (parse_time(text, ts, false, true, out, t_why, table)) return true;
        line_no = ln;
        fail(t_why);
        return false;
      };
      if (!parse_meta_time(start_text, start_line, start) ||
          !parse_meta_time(stop_text, stop_line, stop))
        return false;
      seg.useable_start = start;
      seg.useable_stop = stop;
      if (!ustart_text.empty() && !parse_meta_time(ustart_text, ustart_line, seg.useable_start))
        return false;
      if (!ustop_text.empty() && !parse_meta_time(ustop_text, ustop_line, seg.useable_stop))
        return false;
      at = where::data;
      continue;
    }
    if (line == "COVARIANCE_START") {
      if (at != where::data) return fail("COVARIANCE_START outside a segment's data");
      at = where::covariance;
      continue;
    }
    const std::size_t eq = line.find('=');
    if (at == where::data && eq == std::string_view::npos) {
      const std::vector<std::string_view> f = detail::split(line, ' ');
      if (f.size() != 7 && f.size() != 10)
        return fail("a data line has " + std::to_string(f.size()) +
                    " fields; allowed: epoch x y z vx vy vz [ax ay az] (km, km/s, km/s^2)");
      tai_instant when;
      std::string t_why;
      if (!parse_time(f[0], ts, false, true, when, t_why, table)) return fail(t_why);
      double v[6];
      for (int c = 0; c < 6; ++c)
        if (!parse_finite_double(f[std::size_t(c) + 1], v[c]))
          return fail("'" + printable(f[std::size_t(c) + 1]) +
                      "' is not a finite number; allowed: a finite decimal number");
      for (std::size_t c = 7; c < f.size(); ++c) {  // accelerations: checked, not used
        double a = 0;
        if (!parse_finite_double(f[c], a))
          return fail("'" + printable(f[c]) + "' is not a finite number");
      }
      if (seconds_between(start, when) < 0.0 || seconds_between(when, stop) < 0.0)
        return fail("epoch '" + printable(f[0]) +
                    "' is outside the segment's START_TIME..STOP_TIME; allowed: within them");
      if (!detail::add_state(eph, seg, when, v, t_why)) return fail(t_why);
      continue;
    }
    if (eq == std::string_view::npos) return fail("'" + printable(line) + "' is not KEY = value");
    const std::string key(detail::trim(line.substr(0, eq)));
    const std::string value(detail::trim(line.substr(eq + 1)));
    if (at == where::header) {
      if (key == "CCSDS_OEM_VERS") {
        if (value != "2.0" && value != "3.0")
          return fail("CCSDS_OEM_VERS '" + value + "'; allowed: 2.0 or 3.0");
        version_seen = true;
      } else if (key != "CREATION_DATE" && key != "ORIGINATOR" && key != "MESSAGE_ID" &&
                 key != "CLASSIFICATION") {
        return fail("unknown header keyword " + key);
      }
      continue;
    }
    if (at != where::meta) return fail("'" + key + " = ...' outside a META block");
    if (key == "CENTER_NAME") {
      if (value != "EARTH") return fail("CENTER_NAME '" + value + "'; allowed: EARTH");
      have_center = true;
    } else if (key == "REF_FRAME") {
      if (value == "GCRF") {
        seg.frame = dipole::state_frame::gcrf;
      } else if (value == "EME2000") {
        seg.frame = dipole::state_frame::eme2000;
      } else if (value == "TEME") {
        seg.frame = dipole::state_frame::teme;
      } else if (value.rfind("ITRF", 0) == 0) {  // any realisation: ITRF2014, ITRF-93, ...
        seg.frame = dipole::state_frame::itrf;
      } else {
        return fail("REF_FRAME '" + value +
                    "'; allowed: GCRF, EME2000, TEME, ITRF (any realisation, e.g. ITRF2014)");
      }
      have_frame = true;
    } else if (key == "TIME_SYSTEM") {
      if (value == "UTC") {
        ts = time_scale::utc;
      } else if (value == "TAI") {
        ts = time_scale::tai;
      } else if (value == "TT") {
        ts = time_scale::tt;
      } else if (value == "GPS") {
        ts = time_scale::gps;
      } else {
        return fail("TIME_SYSTEM '" + value + "'; allowed: UTC, TAI, TT, GPS");
      }
      have_ts = true;
    } else if (key == "START_TIME") {
      start_text = value, start_line = line_no;
    } else if (key == "STOP_TIME") {
      stop_text = value, stop_line = line_no;
    } else if (key == "USEABLE_START_TIME") {
      ustart_text = value, ustart_line = line_no;
    } else if (key == "USEABLE_STOP_TIME") {
      ustop_text = value, ustop_line = line_no;
    } else if (key == "INTERPOLATION") {
      if (value == "HERMITE") {
        seg.interpolation = interpolation_kind::hermite;
      } else if (value == "LAGRANGE") {
        seg.interpolation = interpolation_kind::lagrange;
      } else {
        return fail("INTERPOLATION '" + value + "'; allowed: LAGRANGE or HERMITE");
      }
    } else if (key == "INTERPOLATION_DEGREE") {
      std::int64_t d = 0;
      if (!parse_integer(value, d) || d < 1 || d > dipole::max_lagrange_degree)
        return fail("INTERPOLATION_DEGREE '" + value + "'; allowed: an integer 1 to " +
                    std::to_string(dipole::max_lagrange_degree));
      seg.degree = int(d);
    } else if (key != "OBJECT_NAME" && key != "OBJECT_ID" && key != "REF_FRAME_EPOCH") {
      return fail("unknown META keyword " + key);
    }
  }
  if (at == where::meta) return fail("the file ends inside a META block");
  if (!finish_segment()) return false;
  if (eph.segments.empty()) return fail("no states; allowed: one or more segments with data");
  for (std::size_t k = 1; k < eph.segments.size(); ++k)
    if (seconds_between(eph.segments[k - 1].epochs.back(), eph.segments[k].epochs.front()) < 0.0) {
      line_no = std::size_t(eph.segments[k].first_line);
      return fail(
          "the segment starts before the previous one ends; allowed: segments in time "
          "order");
    }
  return true;
}

}  // namespace dipole::io
