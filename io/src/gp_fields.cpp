// The definitions of gp_fields.hpp's functions, compiled once into dipole::io.
#include "dipole/io/gp_fields.hpp"

namespace dipole::io {

namespace detail::gp_read {

int field_of(std::string_view key) noexcept {
  for (int k = 0; k < field_count; ++k)
    if (field_names[k] == key) return k;
  return -1;
}

std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

bool unit_matches(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char x = a[i] >= 'A' && a[i] <= 'Z' ? char(a[i] - 'A' + 'a') : a[i];
    const char y = b[i] >= 'A' && b[i] <= 'Z' ? char(b[i] - 'A' + 'a') : b[i];
    if (x != y) return false;
  }
  return true;
}

bool number(std::string_view t, double& v) noexcept {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (!t.empty() && (t[0] == '+' || t[0] == '-') && t.size() > 1 && (t[1] == '+' || t[1] == '-'))
    return false;
  return parse_finite_double(t, v);
}

bool integer(std::string_view t, std::int64_t& v) noexcept {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (!t.empty() && t[0] == '+') return false;
  return parse_integer(t, v);
}

std::string one_line(std::string_view text) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out.push_back(ch);
    } else {
      out += "\\x";
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  return out;
}

std::string where(const std::string& file, int line, const raw_set& s) {
  std::string w = file + " line " + std::to_string(line) + ": object ";
  if (!s.value[norad_cat_id].empty())
    w += printable(s.value[norad_cat_id]);
  else if (!s.value[object_name].empty())
    w += "'" + printable(s.value[object_name]) + "'";
  else
    w += "(unnamed)";
  if (s.index > 0) w += std::string(" (") + s.index_name + " " + std::to_string(s.index) + ")";
  return w + ": ";
}

bool to_elements(const raw_set& s, const std::string& file, bool metadata_defaults,
                 dipole::gp_elements& g, std::string& why) {
  auto fail = [&](int f, const std::string& text) {
    why = where(file, s.line[f] ? s.line[f] : s.first_line, s) + std::string(field_names[f]) + " " +
          text;
    return false;
  };
  // Mandatory (502.0-B-3 tables 4-2, 4-3); EPHEMERIS_TYPE (0), CLASSIFICATION_TYPE (U) have
  // the standard's defaults; ELEMENT_SET_NO and REV_AT_EPOCH, optional there without a
  // default, read 0 as a TLE's blank columns do (SGP4 does not use them). NORAD_CAT_ID is
  // required here: selection and the duplicate check go by it.
  for (int f = 0; f < field_count; ++f) {
    const bool meta =
        f == center_name || f == ref_frame || f == time_system || f == mean_element_theory;
    const bool optional = f == ephemeris_type || f == classification_type || f == element_set_no ||
                          f == rev_at_epoch || (meta && metadata_defaults);
    if (s.line[f] == 0 && !optional)
      return fail(f,
                  "is missing; allowed: a set with every mandatory field (CCSDS 502.0-B-3 tables "
                  "4-2, 4-3)");
    if (s.line[f] != 0 && !field_units[f].empty() && !s.unit[f].empty() &&
        !unit_matches(s.unit[f], field_units[f]))
      return fail(f, "has the unit [" + printable(s.unit[f]) + "]; allowed: [" +
                         std::string(field_units[f]) + "]");
    if (s.line[f] != 0 && field_units[f].empty() && !s.unit[f].empty())
      return fail(f, "has a unit [" + printable(s.unit[f]) + "]; allowed: none");
  }
  dipole::gp_metadata m;
  if (s.line[center_name]) m.center_name = s.value[center_name];
  if (s.line[ref_frame]) m.ref_frame = s.value[ref_frame];
  if (s.line[time_system]) m.time_system = s.value[time_system];
  if (s.line[mean_element_theory]) m.mean_element_theory = s.value[mean_element_theory];
  if (const dipole::gp_error e = dipole::check(m); !e.ok()) {
    const int f = e.problem == dipole::gp_problem::center_not_earth      ? center_name
                  : e.problem == dipole::gp_problem::ref_frame_not_teme  ? ref_frame
                  : e.problem == dipole::gp_problem::time_system_not_utc ? time_system
                                                                         : mean_element_theory;
    why = where(file, s.line[f] ? s.line[f] : s.first_line, s) + one_line(dipole::message(e).text);
    return false;
  }
  g = dipole::gp_elements{};
  g.theory = dipole::mean_element_theory_of(m.mean_element_theory);
  const std::string_view name = s.value[object_name];
  if (name.size() > dipole::gp_name_capacity)
    return fail(object_name, "has " + std::to_string(name.size()) + " characters; allowed: up to " +
                                 std::to_string(dipole::gp_name_capacity));
  std::copy(name.begin(), name.end(), g.object_name);
  const std::string_view id = s.value[object_id];
  if (id.size() >= sizeof g.international_designator)
    return fail(object_id, "'" + printable(id) + "' is too long; allowed: YYYY-NNNP{PP}");
  std::copy(id.begin(), id.end(), g.international_designator);

  const dipole::instant_syntax syntax{false, true};
  dipole::tai_instant t{};
  const dipole::instant_error te =
      dipole::parse_instant(s.value[epoch], dipole::time_scale::utc, syntax, t);
  if (!te.ok())
    return fail(epoch, "'" + printable(s.value[epoch]) + "' " + dipole::to_string(te.problem) +
                           "; allowed: YYYY-MM-DDThh:mm:ss[.d...] or YYYY-DDDThh:mm:ss[.d...] UTC");
  g.epoch = dipole::utc_day_time_of(t);

  auto real = [&](int f, double lo, double hi, bool hi_open, const char* range, double& v) {
    if (!number(s.value[f], v))
      return fail(f, "'" + printable(s.value[f]) + "' is not a number; allowed: a decimal number");
    if (!(v >= lo && (hi_open ? v < hi : v <= hi)))
      return fail(f, printable(s.value[f]) + " is out of range; allowed: " + range);
    return true;
  };
  auto whole = [&](int f, std::int64_t hi, std::int64_t fallback, std::int64_t& v) {
    if (s.line[f] == 0) return v = fallback, true;
    if (!integer(s.value[f], v))
      return fail(f, "'" + printable(s.value[f]) + "' is not an integer; allowed: digits");
    if (v < 0 || v > hi)
      return fail(f,
                  printable(s.value[f]) + " is out of range; allowed: 0 to " + std::to_string(hi));
    return true;
  };
  const double rev = 2.0 * static_cast<double>(dipole::constants::pi);
  const double deg = static_cast<double>(dipole::constants::pi) / 180.0;
  const double day = dipole::seconds_per_day;
  double n = 0, e = 0, i = 0, raan = 0, argp = 0, ma = 0, b = 0, ndot = 0, nddot = 0;
  if (!real(mean_motion, 0, HUGE_VAL, true, "above 0 rev/day", n)) return false;
  if (!(n > 0))
    return fail(mean_motion,
                printable(s.value[mean_motion]) + " is out of range; allowed: above 0 rev/day");
  if (!real(eccentricity, 0, 1, true, "0 <= e < 1", e)) return false;
  if (!real(inclination, 0, 180, false, "0 to 180 deg", i)) return false;
  if (!real(ra_of_asc_node, 0, 360, true, "0 <= deg < 360", raan)) return false;
  if (!real(arg_of_pericenter, 0, 360, true, "0 <= deg < 360", argp)) return false;
  if (!real(mean_anomaly, 0, 360, true, "0 <= deg < 360", ma)) return false;
  if (!real(bstar, -HUGE_VAL, HUGE_VAL, false, "a finite number", b)) return false;
  if (!real(mean_motion_dot, -HUGE_VAL, HUGE_VAL, false, "a finite number", ndot)) return false;
  if (!real(mean_motion_ddot, -HUGE_VAL, HUGE_VAL, false, "a finite number", nddot)) return false;
  // The same expressions as tle.hpp's, so that a TLE and its OMM give the same doubles.
  g.mean_motion_rad_s = n * rev / day;
  g.eccentricity = e;
  g.inclination_rad = i * deg;
  g.raan_rad = raan * deg;
  g.arg_perigee_rad = argp * deg;
  g.mean_anomaly_rad = ma * deg;
  g.bstar_per_earth_radius = b;
  g.mean_motion_dot_rad_s2 = 2.0 * ndot * rev / (day * day);          // OMM holds half of dn/dt
  g.mean_motion_ddot_rad_s3 = 6.0 * nddot * rev / (day * day * day);  // and a sixth of d2n/dt2

  std::int64_t v = 0;
  if (!whole(norad_cat_id, dipole::gp_max_catalog_number, 0, v)) return false;
  g.catalog_number = std::uint32_t(v);
  if (!whole(element_set_no, 999'999'999, 0, v)) return false;
  g.element_set_number = std::uint32_t(v);
  if (!whole(rev_at_epoch, 999'999'999, 0, v)) return false;
  g.revolution_number = std::uint32_t(v);
  if (!whole(ephemeris_type, 9, 0, v)) return false;
  g.ephemeris_type = int(v);
  if (s.line[classification_type]) {
    const std::string_view c = s.value[classification_type];
    if (c != "U" && c != "C" && c != "S")
      return fail(classification_type, "'" + printable(c) + "' is not a class; allowed: U, C, S");
    g.classification = c[0];
  }
  if (const dipole::gp_error ge = dipole::check(g); !ge.ok()) {
    const int f = ge.problem == dipole::gp_problem::catalog_number_range ? norad_cat_id
                  : ge.problem == dipole::gp_problem::ephemeris_type_xp ||
                          ge.problem == dipole::gp_problem::ephemeris_type_range
                      ? ephemeris_type
                      : mean_element_theory;
    why = where(file, s.line[f] ? s.line[f] : s.first_line, s) + dipole::message(ge).text;
    return false;
  }
  return true;
}

bool no_nul_byte(std::string_view text, const std::string& file, const char* allowed,
                 std::string& why) {
  const std::size_t at = text.find('\0');
  if (at == std::string_view::npos) return true;
  const auto line = 1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n');
  why = file + " line " + std::to_string(line) + " (byte " + std::to_string(at) +
        "): a NUL byte; allowed: " + allowed;
  return false;
}

}  // namespace detail::gp_read
}  // namespace dipole::io
