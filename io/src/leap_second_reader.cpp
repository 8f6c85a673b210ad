// The definitions of leap_second_reader.hpp's functions, compiled once into dipole::io.
#include "dipole/io/leap_second_reader.hpp"

namespace dipole::io {

namespace leap_detail {

bool fail(std::string& why, const std::string& file, std::size_t line, std::size_t column,
          const std::string& what, const std::string& allowed) {
  why = file + " line " + std::to_string(line) + " column " + std::to_string(column) + ": " + what +
        "; allowed: " + allowed;
  return false;
}

std::vector<token> tokens(std::string_view line) {
  std::vector<token> out;
  std::size_t at = 0;
  while (at < line.size()) {
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
    if (at >= line.size()) break;
    std::size_t end = at;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t') ++end;
    out.push_back({line.substr(at, end - at), at + 1});
    at = end;
  }
  return out;
}

bool finish(leap_second_file& out, const std::string& file, bool expiry_seen,
            const char* expiry_line, std::string& why) {
  if (out.entries.empty()) {
    why = file + ": no TAI-UTC line; allowed: one per step from 1972-01-01";
    return false;
  }
  const dipole::time_error e = dipole::validate(out.table());
  if (!e.ok()) {
    why = file + ": the table " + dipole::to_string(e.problem) + " (entry " +
          std::to_string(std::size_t(e.value) + 1) + ")";
    return false;
  }
  if (!expiry_seen) {
    why = file + ": no expiry; allowed: a " + expiry_line + " line";
    return false;
  }
  return true;
}

bool entry_of_mjd(long mjd, std::int64_t dat, leap_second_file& out) {
  const dipole::calendar_date d = dipole::date_from_mjd(mjd);
  if (d.day != 1) return false;
  out.entries.push_back({d.year, d.month, int(dat)});
  return true;
}

}  // namespace leap_detail

}  // namespace dipole::io

namespace dipole::io {

bool read_iers_leap_second_dat(std::string_view text, const std::string& file,
                               leap_second_file& out, std::string& why) {
  using namespace leap_detail;
  out = leap_second_file{};
  out.format = leap_second_format::iers_dat;
  bool expiry = false;
  const bool ok = for_each_line(text, [&](std::string_view line, std::size_t n) {
    if (!line.empty() && line[0] == '#') {
      const std::size_t at = line.find("File expires on");
      if (at == line.npos) return true;
      static const char* const months[12] = {"January",   "February", "March",    "April",
                                             "May",       "June",     "July",     "August",
                                             "September", "October",  "November", "December"};
      const std::vector<token> t = tokens(line.substr(at + 15));
      std::int64_t day = 0, year = 0;
      int month = 0;
      if (t.size() == 3)
        for (int m = 0; m < 12; ++m)
          if (t[1].text == months[m]) month = m + 1;
      if (t.size() != 3 || !parse_integer(t[0].text, day) || month == 0 ||
          !parse_integer(t[2].text, year) || year < 1972 || year > 9999 || day < 1 ||
          day > dipole::days_in_month(int(year), month))
        return fail(why, file, n, at + 15 + (t.empty() ? 1 : t[0].column),
                    "the expiry '" + printable(line.substr(at + 15)) + "'",
                    "File expires on D Month YYYY");
      out.expires_mjd = dipole::mjd_from_date(int(year), month, int(day));
      expiry = true;
      return true;
    }
    const std::vector<token> t = tokens(line);
    if (t.empty()) return true;  // a blank line
    if (t.size() != 5)
      return fail(why, file, n, t[0].column, std::to_string(t.size()) + " fields",
                  "MJD day month year TAI-UTC");
    double mjd = 0;
    std::int64_t day = 0, month = 0, year = 0, dat = 0;
    if (!parse_finite_double(t[0].text, mjd) || mjd != std::floor(mjd) || mjd < 0 || mjd > 3e6)
      return fail(why, file, n, t[0].column, "MJD '" + printable(t[0].text) + "'",
                  "a whole day, as 41317.0");
    if (!parse_integer(t[1].text, day) || !parse_integer(t[2].text, month) ||
        !parse_integer(t[3].text, year) || month < 1 || month > 12 || year < 1972 || year > 9999 ||
        day != 1 || dipole::mjd_from_date(int(year), int(month), 1) != long(mjd))
      return fail(why, file, n, t[1].column,
                  "the date " + printable(t[1].text) + " " + printable(t[2].text) + " " +
                      printable(t[3].text),
                  "the first of the month of MJD " + shortest(mjd));
    if (!parse_integer(t[4].text, dat) || dat < 0 || dat > 1000)
      return fail(why, file, n, t[4].column, "TAI-UTC '" + printable(t[4].text) + "'",
                  "whole seconds");
    out.entries.push_back({int(year), int(month), int(dat)});
    return true;
  });
  return ok && finish(out, file, expiry, "'#  File expires on D Month YYYY'", why);
}

bool read_ietf_leap_seconds_list(std::string_view text, const std::string& file,
                                 leap_second_file& out, std::string& why) {
  using namespace leap_detail;
  out = leap_second_file{};
  out.format = leap_second_format::ietf_list;
  std::string hashed_update, hashed_expiry, hashed_data;  // what the SHA-1 covers
  std::uint32_t hash[5] = {};
  bool has_hash = false, expiry = false;
  std::size_t hash_line = 0;
  auto ntp_day = [&](std::string_view s, std::size_t n, std::size_t column, const char* what,
                     long& mjd) {
    std::int64_t ntp = 0;
    if (s.empty() || s[0] == '-' || !parse_integer(s, ntp) || ntp % 86400 != 0 ||
        ntp > std::int64_t(3000000) * 86400)
      return fail(why, file, n, column, std::string(what) + " '" + printable(s) + "'",
                  "NTP seconds of a midnight (a multiple of 86400)");
    mjd = long(ntp / 86400) + ntp_origin_mjd;
    return true;
  };
  const bool ok = for_each_line(text, [&](std::string_view line, std::size_t n) {
    if (line.size() >= 2 && line[0] == '#' &&
        (line[1] == '$' || line[1] == '@' || line[1] == 'h')) {
      const std::vector<token> t = tokens(line.substr(2));
      const char kind = line[1];
      if (kind == 'h') {
        if (t.size() != 5 || has_hash)
          return fail(why, file, n, 1, has_hash ? "a second #h line" : "the #h line",
                      "one #h line of five hex words");
        for (int k = 0; k < 5; ++k) {
          const std::string_view w = t[std::size_t(k)].text;
          std::uint64_t v = 0;
          bool hex = !w.empty() && w.size() <= 8;
          for (char c : w) {
            const int d = c >= '0' && c <= '9'   ? c - '0'
                          : c >= 'a' && c <= 'f' ? c - 'a' + 10
                          : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                 : -1;
            if (d < 0) hex = false;
            v = v * 16 + std::uint64_t(d < 0 ? 0 : d);
          }
          if (!hex)
            return fail(why, file, n, t[std::size_t(k)].column + 2,
                        "the hash word '" + printable(w) + "'", "up to 8 hex digits");
          hash[k] = std::uint32_t(v);
        }
        has_hash = true;
        hash_line = n;
        return true;
      }
      if (t.size() != 1)
        return fail(why, file, n, 1, std::string("the #") + kind + " line",
                    "#" + std::string(1, kind) + " and one NTP time");
      long mjd = 0;
      if (!ntp_day(t[0].text, n, t[0].column + 2, kind == '$' ? "the update" : "the expiry", mjd))
        return false;
      if (kind == '$') {
        hashed_update = std::string(t[0].text);
      } else {
        if (expiry) return fail(why, file, n, 1, "a second #@ line", "one expiry");
        hashed_expiry = std::string(t[0].text);
        out.expires_mjd = mjd;
        expiry = true;
      }
      return true;
    }
    const std::string_view data = line.substr(0, line.find('#'));
    const std::vector<token> t = tokens(data);
    if (t.empty()) return true;  // a comment or a blank line
    if (t.size() != 2)
      return fail(why, file, n, t[0].column, std::to_string(t.size()) + " fields",
                  "an NTP time and TAI-UTC, then an optional comment");
    long mjd = 0;
    std::int64_t dat = 0;
    if (!ntp_day(t[0].text, n, t[0].column, "the time", mjd)) return false;
    if (!parse_integer(t[1].text, dat) || dat < 0 || dat > 1000)
      return fail(why, file, n, t[1].column, "TAI-UTC '" + printable(t[1].text) + "'",
                  "whole seconds");
    if (!entry_of_mjd(mjd, dat, out))
      return fail(why, file, n, t[0].column,
                  "the time " + printable(t[0].text) + " (MJD " + std::to_string(mjd) + ")",
                  "the first day of a month");
    hashed_data += std::string(t[0].text) + std::string(t[1].text);
    return true;
  });
  if (!ok || !finish(out, file, expiry, "'#@ NTP'", why)) return false;
  if (has_hash) {
    const std::array<std::uint32_t, 5> h = sha1(hashed_update + hashed_expiry + hashed_data);
    for (int k = 0; k < 5; ++k)
      if (h[std::size_t(k)] != hash[k]) {
        char got[48];
        std::snprintf(got, sizeof got, "%08x %08x %08x %08x %08x", h[0], h[1], h[2], h[3], h[4]);
        return fail(why, file, hash_line, 1,
                    "the #h SHA-1 does not match the data's, " + std::string(got),
                    "the file as published (its #h line is the SHA-1 of its data)");
      }
    out.hash_checked = true;
  }
  return true;
}

bool read_leap_seconds_text(std::string_view text, const std::string& file, leap_second_file& out,
                            std::string& why) {
  const bool ietf = text.rfind("#@", 0) == 0 || text.rfind("#$", 0) == 0 ||
                    text.find("\n#@") != text.npos || text.find("\n#$") != text.npos;
  return ietf ? read_ietf_leap_seconds_list(text, file, out, why)
              : read_iers_leap_second_dat(text, file, out, why);
}

}  // namespace dipole::io
