// The definitions of eop_reader.hpp's functions, compiled once into dipole::io.
#include "dipole/io/eop_reader.hpp"

namespace dipole::io {

namespace eop_detail {

std::string_view trim(std::string_view s) noexcept {
  const std::size_t a = s.find_first_not_of(' ');
  if (a == s.npos) return {};
  return s.substr(a, s.find_last_not_of(' ') - a + 1);
}

bool fail(std::string& why, const std::string& file, std::size_t line, std::size_t column,
          const std::string& what, const std::string& allowed) {
  why = file + " line " + std::to_string(line) + " column " + std::to_string(column) + ": " + what +
        "; allowed: " + allowed;
  return false;
}

bool append(eop_table& out, const dipole::eop_entry& e, const std::string& file, std::size_t line,
            const value_columns& c, std::string& why) {
  const std::size_t mjd_column = c.mjd, dut1_column = c.dut1;
  if (e.mjd < dipole::tai_origin_mjd) return true;
  if (!out.entries.empty() && !(e.mjd > out.entries.back().mjd))
    return fail(why, file, line, mjd_column,
                "MJD " + std::to_string(e.mjd) + " does not follow MJD " +
                    std::to_string(out.entries.back().mjd),
                "days in increasing order");
  if (!(e.dut1_s < dipole::max_abs_dut1_s && e.dut1_s > -dipole::max_abs_dut1_s))
    return fail(why, file, line, dut1_column, "UT1-UTC " + shortest(e.dut1_s) + " s",
                "|UT1-UTC| < 0.9 s");
  const double limit = max_abs_pole_arcsec * dipole::rad_per_arcsec;
  if (!(std::fabs(e.xp_rad) <= limit))
    return fail(why, file, line, c.xp,
                "x_p " + shortest(e.xp_rad / dipole::rad_per_arcsec) + " arcsec",
                "|x_p| <= 2 arcsec");
  if (!(std::fabs(e.yp_rad) <= limit))
    return fail(why, file, line, c.yp,
                "y_p " + shortest(e.yp_rad / dipole::rad_per_arcsec) + " arcsec",
                "|y_p| <= 2 arcsec");
  out.entries.push_back(e);
  return true;
}

bool finish(eop_table& out, const std::string& file, std::string& why) {
  if (out.entries.empty()) {
    why = file + ": no day on or after 1972-01-01; allowed: one or more";
    return false;
  }
  out.predicted_from = out.entries.size();
  for (std::size_t k = 0; k < out.entries.size(); ++k)
    if (out.entries[k].predicted) {
      out.predicted_from = k;
      break;
    }
  return true;
}

}  // namespace eop_detail

}  // namespace dipole::io

namespace dipole::io {

bool read_iers_finals(std::string_view text, const std::string& file, bool dxdy, eop_table& out,
                      std::string& why) {
  using namespace eop_detail;
  out = eop_table{};
  out.format = eop_format::iers_finals;
  bool tail = false;  // within the date-only lines at the end
  const bool ok = for_each_line(text, [&](std::string_view line, std::size_t n) {
    line_reader r{line, file, n, why};
    std::int64_t yy = 0, mm = 0, dd = 0;
    if (!r.integer(1, 2, "year", yy) || !r.integer(3, 4, "month", mm) ||
        !r.integer(5, 6, "day", dd))
      return false;
    if (!blank(columns(line, 7, 7)))
      return fail(why, file, n, 7, "'" + printable(columns(line, 7, 7)) + "'", "a blank");
    long mjd = 0;
    // The two-digit year: 19yy up to MJD 51543 (1999-12-31), 20yy from 51544 (the ReadMe).
    const double mjd_field = std::strtod(std::string(columns(line, 8, 15)).c_str(), nullptr);
    const int year = int(yy) + (mjd_field <= 51543.0 ? 1900 : 2000);
    if (!r.day(8, 15, year, int(mm), int(dd), mjd)) return false;
    if (blank(columns(line, 16, line.size()))) {
      tail = true;  // a day the IERS has not filled yet
      return true;
    }
    if (tail)
      return fail(why, file, n, 16, "values after the date-only lines",
                  "date-only lines at the end of the file only");
    dipole::eop_entry e;
    e.mjd = mjd;
    char pm_flag = 0, ut1_flag = 0, nut_flag = 0;
    double xa = 0, ya = 0, ua = 0, lod_ms = 0, dxa = 0, dya = 0, xb = 0, yb = 0, ub = 0, dxb = 0,
           dyb = 0;
    if (!r.flag(17, "the polar-motion flag", "IP", pm_flag) ||
        !r.real(19, 27, "x_p (Bulletin A)", false, xa) ||
        !r.real(38, 46, "y_p (Bulletin A)", false, ya) ||
        !r.flag(58, "the UT1-UTC flag", "IP", ut1_flag) ||
        !r.real(59, 68, "UT1-UTC (Bulletin A)", false, ua) ||
        !r.real(80, 86, "LOD (Bulletin A)", true, lod_ms) ||
        !r.flag(96, "the nutation flag", " IP", nut_flag) ||
        !r.real(98, 106, "dX (Bulletin A)", true, dxa) ||
        !r.real(117, 125, "dY (Bulletin A)", true, dya) ||
        !r.real(135, 144, "x_p (Bulletin B)", true, xb) ||
        !r.real(145, 154, "y_p (Bulletin B)", true, yb) ||
        !r.real(155, 165, "UT1-UTC (Bulletin B)", true, ub) ||
        !r.real(166, 175, "dX (Bulletin B)", true, dxb) ||
        !r.real(176, 185, "dY (Bulletin B)", true, dyb))
      return false;
    if (line.size() > 188 && !blank(columns(line, 189, line.size())))
      return fail(why, file, n, 189, "characters after column 188", "nothing there");
    const bool ut1_b = !std::isnan(ub), pm_b = !std::isnan(xb) && !std::isnan(yb);
    const bool nut_b = !std::isnan(dxb) && !std::isnan(dyb);
    e.dut1_s = ut1_b ? ub : ua;
    e.xp_rad = (pm_b ? xb : xa) * dipole::rad_per_arcsec;
    e.yp_rad = (pm_b ? yb : ya) * dipole::rad_per_arcsec;
    e.lod_s = lod_ms * 1e-3;
    if (dxdy) {
      e.dx_rad = (nut_b ? dxb : dxa) * mas;
      e.dy_rad = (nut_b ? dyb : dya) * mas;
    }
    e.predicted = (!ut1_b && ut1_flag == 'P') || (!pm_b && pm_flag == 'P');
    return append(out, e, file, n,
                  {8, pm_b ? std::size_t(135) : 19, pm_b ? std::size_t(145) : 38,
                   ut1_b ? std::size_t(155) : 59},
                  why);
  });
  return ok && finish(out, file, why);
}

bool read_iers_c04(std::string_view text, const std::string& file, eop_table& out,
                   std::string& why) {
  using namespace eop_detail;
  out = eop_table{};
  out.format = eop_format::iers_c04;
  const bool ok = for_each_line(text, [&](std::string_view line, std::size_t n) {
    if (!line.empty() && line[0] == '#') return true;  // the header
    line_reader r{line, file, n, why};
    std::int64_t yr = 0, mo = 0, dy = 0, hh = 0;
    if (!r.integer(1, 4, "year", yr) || !r.integer(5, 8, "month", mo) ||
        !r.integer(9, 12, "day", dy) || !r.integer(13, 16, "hour", hh))
      return false;
    if (hh != 0)
      return fail(why, file, n, 13, "hour " + std::to_string(hh), "0 (the series is at 0 h UTC)");
    if (yr < 1900 || yr > 9999)
      return fail(why, file, n, 1, "year " + std::to_string(yr), "1900 to 9999");
    dipole::eop_entry e;
    double x_as = 0, y_as = 0, dx_as = 0, dy_as = 0, lod = 0, rate = 0;  // arcsec, s
    if (!r.day(17, 26, int(yr), int(mo), int(dy), e.mjd) || !r.real(27, 38, "x_p", false, x_as) ||
        !r.real(39, 50, "y_p", false, y_as) || !r.real(51, 62, "UT1-UTC", false, e.dut1_s) ||
        !r.real(63, 74, "dX", false, dx_as) || !r.real(75, 86, "dY", false, dy_as) ||
        !r.real(87, 98, "x_p rate", false, rate) || !r.real(99, 110, "y_p rate", false, rate) ||
        !r.real(111, 122, "LOD", false, lod))
      return false;
    e.xp_rad = x_as * dipole::rad_per_arcsec;
    e.yp_rad = y_as * dipole::rad_per_arcsec;
    e.dx_rad = dx_as * dipole::rad_per_arcsec;
    e.dy_rad = dy_as * dipole::rad_per_arcsec;
    e.lod_s = lod;
    return append(out, e, file, n, {17, 27, 39, 51}, why);
  });
  return ok && finish(out, file, why);
}

}  // namespace dipole::io

namespace dipole::io {

namespace eop_detail {

std::string_view c04_14_header(std::string_view text) noexcept {
  std::size_t at = 0;
  while (at < text.size() && !(text[at] >= '0' && text[at] <= '9')) {
    const std::size_t nl = text.find('\n', at);
    if (nl == text.npos) return text;
    at = nl + 1;
  }
  return text.substr(0, at);
}

}  // namespace eop_detail

}  // namespace dipole::io

namespace dipole::io {

bool read_iers_c04_14(std::string_view text, const std::string& file, eop_table& out,
                      std::string& why) {
  using namespace eop_detail;
  out = eop_table{};
  out.format = eop_format::iers_c04_14;
  const std::string_view header = c04_14_header(text);
  if (!contains(header, "14 C04"))
    return fail(why, file, 1, 1, "no 'EOP (IERS) 14 C04' header before the first data line",
                "the header of eopc04_14_IAU2000.62-now");
  const bool dxdy = !contains(header, "dPsi");
  bool data = false;
  const bool ok = for_each_line(text, [&](std::string_view line, std::size_t n) {
    if (!data && (line.empty() || !(line[0] >= '0' && line[0] <= '9'))) return true;  // header
    data = true;
    line_reader r{line, file, n, why};
    std::int64_t yr = 0, mo = 0, dy = 0, mjd = 0;
    if (!r.integer(1, 4, "year", yr) || !r.integer(5, 8, "month", mo) ||
        !r.integer(9, 12, "day", dy) || !r.integer(13, 19, "MJD", mjd))
      return false;
    if (yr < 1900 || yr > 9999)
      return fail(why, file, n, 1, "year " + std::to_string(yr), "1900 to 9999");
    if (mo < 1 || mo > 12 || dy < 1 || dy > dipole::days_in_month(int(yr), int(mo)) ||
        dipole::mjd_from_date(int(yr), int(mo), int(dy)) != mjd)
      return fail(why, file, n, 1,
                  "the date " + std::to_string(yr) + "-" + std::to_string(mo) + "-" +
                      std::to_string(dy) + " is not MJD " + std::to_string(mjd),
                  "the calendar date of the line's MJD");
    dipole::eop_entry e;
    e.mjd = long(mjd);
    double x_as = 0, y_as = 0, lod = 0, n0 = 0, n1 = 0, err = 0;  // arcsec, s
    if (!r.real(20, 30, "x_p", false, x_as) || !r.real(31, 41, "y_p", false, y_as) ||
        !r.real(42, 53, "UT1-UTC", false, e.dut1_s) || !r.real(54, 65, "LOD", false, lod) ||
        !r.real(66, 76, dxdy ? "dX" : "dPsi", false, n0) ||
        !r.real(77, 87, dxdy ? "dY" : "dEps", false, n1) ||
        !r.real(88, 98, "x_p error", false, err) || !r.real(99, 109, "y_p error", false, err) ||
        !r.real(110, 120, "UT1-UTC error", false, err) ||
        !r.real(121, 131, "LOD error", false, err) ||
        !r.real(132, 143, dxdy ? "dX error" : "dPsi error", false, err) ||
        !r.real(144, 155, dxdy ? "dY error" : "dEps error", false, err))
      return false;
    if (line.size() > 155 && !blank(columns(line, 156, line.size())))
      return fail(why, file, n, 156, "characters after column 155", "nothing there");
    e.xp_rad = x_as * dipole::rad_per_arcsec;
    e.yp_rad = y_as * dipole::rad_per_arcsec;
    e.lod_s = lod;
    if (dxdy) {
      e.dx_rad = n0 * dipole::rad_per_arcsec;
      e.dy_rad = n1 * dipole::rad_per_arcsec;
    }
    return append(out, e, file, n, {13, 20, 31, 42}, why);
  });
  return ok && finish(out, file, why);
}

bool read_celestrak_eop_csv(std::string_view text, const std::string& file, eop_table& out,
                            std::string& why, const dipole::leap_second_table& table) {
  using namespace eop_detail;
  static constexpr std::string_view header =
      "DATE,MJD,X,Y,UT1-UTC,LOD,DPSI,DEPS,DX,DY,DAT,DATA_TYPE";
  out = eop_table{};
  out.format = eop_format::celestrak_csv;
  const bool ok = for_each_line(text, [&](std::string_view line, std::size_t n) {
    if (n == 1) {
      if (line != header)
        return fail(why, file, n, 1, "the header '" + printable(line) + "'",
                    "exactly " + std::string(header));
      return true;
    }
    std::string_view field[12];
    std::size_t column[12];
    std::size_t count = 0, at = 0;
    while (true) {
      const std::size_t comma = line.find(',', at);
      const std::size_t end = comma == line.npos ? line.size() : comma;
      if (count == 12)
        return fail(why, file, n, at + 1, "more than 12 fields", "the 12 fields of the header");
      field[count] = line.substr(at, end - at);
      column[count++] = at + 1;
      if (comma == line.npos) break;
      at = comma + 1;
    }
    if (count != 12)
      return fail(why, file, n, line.size() + 1, std::to_string(count) + " fields",
                  "the 12 fields of the header");
    auto real = [&](int k, const char* name, bool optional, double& v) {
      if (field[k].empty() && optional) {
        v = std::numeric_limits<double>::quiet_NaN();
        return true;
      }
      if (!parse_finite_double(field[k], v))
        return fail(why, file, n, column[k],
                    std::string(name) + " '" + printable(field[k]) + "' is not a number",
                    "a number");
      return true;
    };
    // DATE: YYYY-MM-DD.
    const std::string_view d = field[0];
    std::int64_t y = 0, m = 0, dd = 0;
    if (d.size() != 10 || d[4] != '-' || d[7] != '-' || !parse_integer(d.substr(0, 4), y) ||
        !parse_integer(d.substr(5, 2), m) || !parse_integer(d.substr(8, 2), dd) || y < 1900 ||
        m < 1 || m > 12 || dd < 1 || dd > dipole::days_in_month(int(y), int(m)))
      return fail(why, file, n, 1, "DATE '" + printable(d) + "'", "a date YYYY-MM-DD");
    std::int64_t mjd = 0, dat = 0;
    if (!parse_integer(field[1], mjd) || mjd != dipole::mjd_from_date(int(y), int(m), int(dd)))
      return fail(
          why, file, n, column[1], "MJD '" + printable(field[1]) + "'",
          "the MJD of DATE, " + std::to_string(dipole::mjd_from_date(int(y), int(m), int(dd))));
    dipole::eop_entry e;
    e.mjd = long(mjd);
    double x = 0, yp = 0, lod = 0, dpsi = 0, deps = 0, dx = 0, dy = 0;
    if (!real(2, "X", false, x) || !real(3, "Y", false, yp) ||
        !real(4, "UT1-UTC", false, e.dut1_s) || !real(5, "LOD", true, lod) ||
        !real(6, "DPSI", true, dpsi) || !real(7, "DEPS", true, deps) || !real(8, "DX", true, dx) ||
        !real(9, "DY", true, dy))
      return false;
    if (!parse_integer(field[10], dat))
      return fail(why, file, n, column[10], "DAT '" + printable(field[10]) + "'",
                  "TAI-UTC in whole seconds");
    if (mjd >= dipole::tai_origin_mjd && dat != dipole::tai_minus_utc_on(long(mjd), table))
      return fail(why, file, n, column[10],
                  "DAT " + std::to_string(dat) + " s, where the leap-second table has " +
                      std::to_string(dipole::tai_minus_utc_on(long(mjd), table)) + " s",
                  "the TAI-UTC of the leap-second table (a newer table for a newer leap second)");
    if (field[11] != "O" && field[11] != "P")
      return fail(why, file, n, column[11], "DATA_TYPE '" + printable(field[11]) + "'",
                  "O (observed) or P (predicted)");
    e.xp_rad = x * dipole::rad_per_arcsec;
    e.yp_rad = yp * dipole::rad_per_arcsec;
    e.lod_s = lod;
    e.dx_rad = dx * dipole::rad_per_arcsec;
    e.dy_rad = dy * dipole::rad_per_arcsec;
    e.predicted = field[11] == "P";
    return append(out, e, file, n, {column[1], column[2], column[3], column[4]}, why);
  });
  return ok && finish(out, file, why);
}

bool detect_eop_format(std::string_view text, const std::string& file, eop_format& out,
                       std::string& why) {
  using namespace eop_detail;
  const std::string_view first = text.substr(0, text.find('\n'));
  if (first.substr(0, 9) == "DATE,MJD,") {
    out = eop_format::celestrak_csv;
    return true;
  }
  if (!first.empty() && first[0] == '#') {
    // The header: the '#' lines at the start.
    std::size_t end = 0;
    while (end < text.size() && text[end] == '#') {
      const std::size_t nl = text.find('\n', end);
      end = nl == text.npos ? text.size() : nl + 1;
    }
    if (contains(text.substr(0, end), "20 C04")) {
      out = eop_format::iers_c04;
      return true;
    }
  }
  if (contains(c04_14_header(text), "14 C04")) {
    out = eop_format::iers_c04_14;
    return true;
  }
  if (first.size() >= 15 && first[6] == ' ' && first[12] == '.') {
    out = eop_format::iers_finals;
    return true;
  }
  why = file +
        ": not an Earth-orientation file this reader knows; allowed: IERS finals "
        "(finals2000A.all, .data, .daily, finals.all), IERS EOP 20 C04 (eopc04.1962-now), IERS "
        "EOP 14 C04 (eopc04_14_IAU2000.62-now), CelesTrak EOP-All.csv";
  return false;
}

bool read_eop_text(std::string_view text, const std::string& file, eop_table& out, std::string& why,
                   const dipole::leap_second_table& table) {
  eop_format f{};
  if (!detect_eop_format(text, file, f, why)) return false;
  switch (f) {
    case eop_format::iers_finals: {
      const std::size_t slash = file.find_last_of('/');
      const std::string base = slash == file.npos ? file : file.substr(slash + 1);
      return read_iers_finals(text, file, eop_detail::contains(base, "2000A"), out, why);
    }
    case eop_format::iers_c04: return read_iers_c04(text, file, out, why);
    case eop_format::iers_c04_14: return read_iers_c04_14(text, file, out, why);
    case eop_format::celestrak_csv: return read_celestrak_eop_csv(text, file, out, why, table);
  }
  return false;
}

}  // namespace dipole::io
