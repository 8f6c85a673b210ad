#pragma once
// For the ephemeris fuzzers: an ephemeris written back as text (CSV in UTC; OEM in TT, UTC or
// TAI) with every value exact (times to the picosecond, numbers round-trip), and the comparison
// of two readings. A file that reads must read again, from its own writing, to the same values.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dipole/io/ephemeris_file.hpp"

namespace dipole::fuzz {

inline void write_file(const std::string& path, const void* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size != 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();
}

inline std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

enum class system { utc, tt, tai };

/// The calendar day (MJD) and second of day of an instant in a time system (UTC: 86400 in a
/// leap second; TT = TAI + 32.184 s).
inline void day_and_second(io::tai_instant at, system sys, long& mjd, std::int64_t& sec) {
  if (sys == system::utc) {
    const utc_split u = utc_from_tai(at.s, 0.0);
    mjd = u.mjd, sec = u.second_of_day;
    return;
  }
  if (sys == system::tt) {
    at.s += 32, at.ps += 184000000000;
    if (at.ps >= 1000000000000) at.ps -= 1000000000000, ++at.s;
  }
  const std::int64_t days = at.s >= 0 ? at.s / 86400 : -((-at.s + 86399) / 86400);
  mjd = tai_origin_mjd + long(days), sec = at.s - days * 86400;
}

/// Whether the readers can take the instant written in `sys`: a year 1972 to 9999.
inline bool writable(const io::tai_instant& at, system sys) {
  if (sys == system::utc && at.s < 10) return false;  // UTC begins at 1972-01-01T00:00:10 TAI
  long mjd = 0;
  std::int64_t sec = 0;
  day_and_second(at, sys, mjd, sec);
  const int year = date_from_mjd(mjd).year;
  return year >= 1972 && year <= 9999;
}

/// A time as the readers take it: "YYYY-MM-DDThh:mm:ss.pppppppppppp" (12 digits), in `sys`
/// (UTC: 23:59:60 in a leap second).
inline std::string time_text(const io::tai_instant& at, system sys) {
  long mjd = 0;
  std::int64_t sec = 0;
  day_and_second(at, sys, mjd, sec);
  const std::int64_t ps = sys == system::tt ? (at.ps + 184000000000) % 1000000000000 : at.ps;
  const calendar_date d = date_from_mjd(mjd);
  int hour = int(sec / 3600), minute = int((sec % 3600) / 60), second = int(sec % 60);
  if (sec >= 86400) hour = 23, minute = 59, second = 60;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%012lld", d.year, d.month, d.day,
                hour, minute, second, static_cast<long long>(ps));
  return buf;
}

inline void append_state(std::string& s, const io::ephemeris_segment& seg, std::size_t k,
                         char sep) {
  for (int i = 0; i < 3; ++i) s += sep + number(seg.r_m[k][i] / 1000.0);
  for (int i = 0; i < 3; ++i) s += sep + number(seg.v_m_s[k][i] / 1000.0);
  s += '\n';
}

inline std::string csv_text(const io::ephemeris& eph) {
  std::string s = std::string(io::csv_header_text) + "\n";
  for (const auto& seg : eph.segments)
    for (std::size_t k = 0; k < seg.epochs.size(); ++k) {
      s += time_text(seg.epochs[k], system::utc) + "Z";
      append_state(s, seg, k, ',');
    }
  return s;
}

inline const char* frame_name(state_frame f) {
  switch (f) {
    case state_frame::gcrf: return "GCRF";
    case state_frame::eme2000: return "EME2000";
    case state_frame::teme: return "TEME";
    case state_frame::itrf: return "ITRF2014";
  }
  std::abort();
}

/// The OEM form, each segment in the first of TT, UTC and TAI that can write all its times
/// (the reader takes a year from 1972 to 9999 in each; whichever system a segment came in, one
/// of them can write it).
inline std::string oem_text(const io::ephemeris& eph) {
  std::string s = "CCSDS_OEM_VERS = 2.0\n";
  for (const auto& seg : eph.segments) {
    system sys = system::tt;
    for (system c : {system::tt, system::utc, system::tai}) {
      bool all = writable(seg.useable_start, c) && writable(seg.useable_stop, c);
      for (const auto& e : seg.epochs) all = all && writable(e, c);
      if (all) {
        sys = c;
        break;
      }
    }
    const char* name = sys == system::tt ? "TT" : sys == system::utc ? "UTC" : "TAI";
    s += "META_START\nCENTER_NAME = EARTH\nREF_FRAME = " + std::string(frame_name(seg.frame)) +
         "\nTIME_SYSTEM = " + name + "\nSTART_TIME = " + time_text(seg.epochs.front(), sys) +
         "\nSTOP_TIME = " + time_text(seg.epochs.back(), sys) +
         "\nUSEABLE_START_TIME = " + time_text(seg.useable_start, sys) +
         "\nUSEABLE_STOP_TIME = " + time_text(seg.useable_stop, sys) + "\nINTERPOLATION = " +
         (seg.interpolation == io::interpolation_kind::lagrange ? "LAGRANGE" : "HERMITE") +
         "\nINTERPOLATION_DEGREE = " + std::to_string(seg.degree) + "\nMETA_STOP\n";
    for (std::size_t k = 0; k < seg.epochs.size(); ++k) {
      s += time_text(seg.epochs[k], sys);
      append_state(s, seg, k, ' ');
    }
  }
  return s;
}

inline bool same_instant(const io::tai_instant& a, const io::tai_instant& b) {
  return a.s == b.s && a.ps == b.ps;
}

/// A coordinate read back from its km text: km = m / 1000 and m = km * 1000, two roundings of
/// half an ulp each, so within 2 ulps of the first reading.
inline bool close(double a, double b) {
  return std::fabs(a - b) <= 4 * 2.220446049250313e-16 * std::fabs(a);
}

inline bool same_values(const io::ephemeris& a, const io::ephemeris& b, bool meta) {
  if (a.segments.size() != b.segments.size() || !same_instant(a.origin, b.origin)) return false;
  for (std::size_t s = 0; s < a.segments.size(); ++s) {
    const auto& x = a.segments[s];
    const auto& y = b.segments[s];
    if (x.epochs.size() != y.epochs.size()) return false;
    if (meta && (x.frame != y.frame || x.interpolation != y.interpolation || x.degree != y.degree ||
                 !same_instant(x.useable_start, y.useable_start) ||
                 !same_instant(x.useable_stop, y.useable_stop)))
      return false;
    for (std::size_t k = 0; k < x.epochs.size(); ++k) {
      if (!same_instant(x.epochs[k], y.epochs[k]) || x.t_s[k] != y.t_s[k]) return false;
      for (int i = 0; i < 3; ++i)
        if (!close(x.r_m[k][i], y.r_m[k][i]) || !close(x.v_m_s[k][i], y.v_m_s[k][i])) return false;
    }
  }
  return true;
}

/// The promises of every reading: a refusal is one non-empty line; an accepted file has
/// segments with states, times strictly increasing, a useable span inside the data.
inline void check_reading(bool ok, const io::ephemeris& eph, const std::string& why) {
  if (!ok) {
    if (why.empty() || why.find('\n') != std::string::npos) std::abort();
    return;
  }
  if (eph.segments.empty()) std::abort();
  for (const auto& seg : eph.segments) {
    if (seg.t_s.empty() || seg.t_s.size() != seg.r_m.size() || seg.t_s.size() != seg.v_m_s.size() ||
        seg.t_s.size() != seg.epochs.size())
      std::abort();
    for (std::size_t k = 1; k < seg.t_s.size(); ++k)
      if (!(seg.t_s[k] > seg.t_s[k - 1])) std::abort();
    if (seconds_between(seg.epochs.front(), seg.useable_start) < 0.0 ||
        seconds_between(seg.useable_stop, seg.epochs.back()) < 0.0)
      std::abort();
    for (const auto& v : seg.r_m)
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) std::abort();
  }
}

}  // namespace dipole::fuzz
