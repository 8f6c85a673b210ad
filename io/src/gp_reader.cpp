// The definitions of gp_reader.hpp's functions, compiled once into dipole::io.
#include "dipole/io/gp_reader.hpp"

namespace dipole::io {

namespace detail::gp_read {

bool ignored_keyword(std::string_view k) noexcept {
  static constexpr std::string_view names[] = {
      "CREATION_DATE",   "ORIGINATOR", "MESSAGE_ID", "CLASSIFICATION",
      "REF_FRAME_EPOCH", "GM",         "MASS",       "SOLAR_RAD_AREA",
      "SOLAR_RAD_COEFF", "DRAG_AREA",  "DRAG_COEFF", "COV_REF_FRAME"};
  for (const std::string_view n : names)
    if (k == n) return true;
  if (k.substr(0, 13) == "USER_DEFINED_") return true;
  // Covariance elements CX_X, CY_DOT_X, ... CZ_DOT_Z_DOT (section 4.2.4, table 4-4).
  if (k.size() >= 4 && k[0] == 'C' && (k[1] == 'X' || k[1] == 'Y' || k[1] == 'Z') &&
      k.find_first_not_of("XYZ_DOT", 1) == std::string_view::npos)
    return true;
  return false;
}

}  // namespace detail::gp_read

}  // namespace dipole::io

namespace dipole::io {

bool read_omm_kvn(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                  std::string& why) {
  using namespace detail::gp_read;
  std::size_t messages = 0;
  for (std::size_t at = text.find("CCSDS_OMM_VERS"); at != std::string_view::npos;
       at = text.find("CCSDS_OMM_VERS", at + 1))
    ++messages;
  out.reserve(out.size() + messages);
  raw_set s;
  bool open = false, seen_creation = false, seen_originator = false;
  auto close = [&]() {
    if (!open) return true;
    if (!seen_creation || !seen_originator) {
      why = where(file, s.first_line, s) + (seen_creation ? "ORIGINATOR" : "CREATION_DATE") +
            " is missing; allowed: a header with CCSDS_OMM_VERS, CREATION_DATE, ORIGINATOR";
      return false;
    }
    gp_record r;
    r.line = s.first_line;
    if (!to_elements(s, file, false, r.elements, why)) return false;
    out.push_back(r);
    return true;
  };
  const bool ok = for_each_line(text, [&](std::string_view raw, int n) {
    const std::string_view line = trim(raw);
    if (line.empty()) return true;
    if (line.substr(0, 7) == "COMMENT" && (line.size() == 7 || line[7] == ' ' || line[7] == '\t'))
      return true;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      why = file + " line " + std::to_string(n) + ": '" + printable(line) +
            "' is not KEYWORD = value; allowed: KVN lines, COMMENT lines, blank lines";
      return false;
    }
    const std::string_view key = trim(line.substr(0, eq));
    std::string_view value = trim(line.substr(eq + 1));
    if (key == "CCSDS_OMM_VERS") {
      if (!close()) return false;
      if (value != "2.0" && value != "3.0") {
        why = file + " line " + std::to_string(n) + ": CCSDS_OMM_VERS '" + printable(value) +
              "' is not read; allowed: 2.0, 3.0";
        return false;
      }
      s = raw_set{};
      s.first_line = n;
      open = true;
      seen_creation = seen_originator = false;
      return true;
    }
    if (!open) {
      why = file + " line " + std::to_string(n) + ": " + printable(key) +
            " before CCSDS_OMM_VERS; allowed: a message opening with CCSDS_OMM_VERS = 2.0 or 3.0";
      return false;
    }
    if (key == "CREATION_DATE") seen_creation = true;
    if (key == "ORIGINATOR") seen_originator = true;
    const int f = field_of(key);
    if (f < 0) {
      if (ignored_keyword(key)) return true;
      why = where(file, n, s) + "the keyword " + printable(key) +
            " is not an OMM's; allowed: CCSDS 502.0-B-3 tables 4-1 to 4-4" +
            (key == "SEMI_MAJOR_AXIS" ? " (with SGP4: MEAN_MOTION)"
             : key == "BTERM"         ? " (with SGP4: BSTAR)"
             : key == "AGOM"          ? " (with SGP4: MEAN_MOTION_DDOT)"
                                      : "");
      return false;
    }
    if (s.line[f] != 0) {
      why = where(file, n, s) + std::string(field_names[f]) + " given twice (lines " +
            std::to_string(s.line[f]) + " and " + std::to_string(n) +
            "); allowed: once per message";
      return false;
    }
    // Units in brackets after a numeric value (section 7.7.2); text values keep their brackets.
    std::string_view unit;
    if (f >= epoch && f != classification_type && !value.empty() && value.back() == ']') {
      const std::size_t open_at = value.rfind('[');
      if (open_at != std::string_view::npos) {
        unit = trim(value.substr(open_at + 1, value.size() - open_at - 2));
        value = trim(value.substr(0, open_at));
      }
    }
    s.value[f] = value;
    s.unit[f] = unit;
    s.line[f] = n;
    return true;
  });
  if (!ok) return false;
  return close();
}

bool read_gp_csv(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                 std::string& why) {
  using namespace detail::gp_read;
  std::vector<int> column_field;  // field of each column, -1 ignored
  int header_line = 0;
  std::vector<std::string_view> cells;
  std::vector<std::string> unquoted;  // cells with "" inside, unescaped (rare)
  out.reserve(out.size() + std::size_t(std::count(text.begin(), text.end(), '\n')));
  auto split = [&](std::string_view line, int n) {
    cells.clear();
    unquoted.clear();
    // One string per cell at most, reserved first: `cells` views them, so none may move.
    unquoted.reserve(std::size_t(std::count(line.begin(), line.end(), ',')) + 1);
    std::size_t at = 0;
    while (true) {
      if (at < line.size() && line[at] == '"') {  // RFC 4180 quoting
        std::string cell;
        std::size_t k = at + 1;
        bool closed = false;
        for (; k < line.size(); ++k) {
          if (line[k] != '"') {
            cell.push_back(line[k]);
          } else if (k + 1 < line.size() && line[k + 1] == '"') {
            cell.push_back('"'), ++k;
          } else {
            closed = true;
            break;
          }
        }
        if (!closed || (k + 1 < line.size() && line[k + 1] != ',')) {
          why = file + " line " + std::to_string(n) +
                ": a quoted cell is not closed before the end of the line or a comma; allowed: "
                "\"text\" with \"\" for a quote";
          return false;
        }
        unquoted.push_back(std::move(cell));
        cells.push_back(unquoted.back());
        at = k + 1;
      } else {
        std::size_t end = line.find(',', at);
        if (end == std::string_view::npos) end = line.size();
        cells.push_back(trim(line.substr(at, end - at)));
        at = end;
      }
      if (at >= line.size()) break;
      ++at;  // the comma
      if (at == line.size()) {
        cells.push_back({});
        break;
      }
    }
    return true;
  };
  raw_set s;
  const bool ok = for_each_line(text, [&](std::string_view line, int n) {
    if (trim(line).empty()) return true;
    if (!split(line, n)) return false;
    if (header_line == 0) {
      header_line = n;
      int seen[field_count] = {};
      for (const std::string_view c : cells) {
        const int f = field_of(c);
        if (f >= 0 && seen[f]) {
          why = file + " line " + std::to_string(n) + ": the column " + std::string(c) +
                " is named twice; allowed: once";
          return false;
        }
        if (f >= 0) seen[f] = 1;
        column_field.push_back(f);
      }
      for (int f = 0; f < field_count; ++f) {
        const bool meta =
            f == center_name || f == ref_frame || f == time_system || f == mean_element_theory;
        if (!seen[f] && !meta) {
          why = file + " line " + std::to_string(n) + ": the header has no column " +
                std::string(field_names[f]) +
                "; allowed: CelesTrak's header (OBJECT_NAME,OBJECT_ID,EPOCH,MEAN_MOTION,...)";
          return false;
        }
      }
      return true;
    }
    if (cells.size() != column_field.size()) {
      why = file + " line " + std::to_string(n) + ": " + std::to_string(cells.size()) +
            " cells; allowed: " + std::to_string(column_field.size()) + " as the header (line " +
            std::to_string(header_line) + ")";
      return false;
    }
    s = raw_set{};
    s.first_line = n;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const int f = column_field[c];
      if (f < 0) continue;
      // An empty cell is an absent value: optional fields take their defaults, others fail.
      if (cells[c].empty() && f != object_name && f != object_id) continue;
      s.value[f] = cells[c];
      s.line[f] = n;
    }
    gp_record r;
    r.line = n;
    if (!to_elements(s, file, true, r.elements, why)) return false;
    out.push_back(r);
    return true;
  });
  if (!ok) return false;
  if (header_line == 0) {
    why = file + ": no header; allowed: CelesTrak's CSV header line, then one set per line";
    return false;
  }
  return true;
}

bool read_tle_text(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                   std::string& why) {
  using detail::gp_read::trim;
  std::vector<std::pair<std::string_view, int>> lines;
  lines.reserve(std::size_t(std::count(text.begin(), text.end(), '\n')) + 1);
  detail::gp_read::for_each_line(text, [&](std::string_view l, int n) {
    if (!trim(l).empty()) lines.emplace_back(l, n);
    return true;
  });
  out.reserve(out.size() + lines.size() / 2);
  for (std::size_t k = 0; k < lines.size();) {
    const bool two = lines[k].first.size() >= 2 && lines[k].first.substr(0, 2) == "1 ";
    const std::size_t want = two ? 2 : 3;
    if (k + want > lines.size()) {
      why = file + " line " + std::to_string(lines.back().second) + ": the element set from line " +
            std::to_string(lines[k].second) +
            " ends early; allowed: two data lines (1 ..., 2 ...) after an optional name line";
      return false;
    }
    gp_record r;
    r.line = lines[k].second;
    const dipole::tle_error e =
        two ? dipole::parse_tle(lines[k].first, lines[k + 1].first, r.elements)
            : dipole::parse_tle(lines[k].first, lines[k + 1].first, lines[k + 2].first, r.elements);
    if (!e.ok()) {
      const std::size_t at = k + std::size_t(two ? e.line - 1 : e.line);
      why = file + " line " + std::to_string(lines[at].second) +
            (e.column > 0 ? ", column " + std::to_string(e.column) : std::string()) + ": " +
            dipole::to_string(e.problem);
      return false;
    }
    // The ranges the OMM and CSV readers hold their values to (tle.hpp reads any digits).
    const dipole::gp_elements& g = r.elements;
    const double deg = static_cast<double>(dipole::constants::pi) / 180.0;
    const char* range =
        !(g.mean_motion_rad_s > 0)          ? "MEAN_MOTION: allowed: above 0 rev/day"
        : !(g.inclination_rad <= 180 * deg) ? "INCLINATION: allowed: 0 to 180 deg"
        : !(g.raan_rad < 360 * deg)         ? "RA_OF_ASC_NODE: allowed: 0 <= deg < 360"
        : !(g.arg_perigee_rad < 360 * deg)  ? "ARG_OF_PERICENTER: allowed: 0 <= deg < 360"
        : !(g.mean_anomaly_rad < 360 * deg) ? "MEAN_ANOMALY: allowed: 0 <= deg < 360"
                                            : nullptr;
    if (range != nullptr) {
      why = file + " line " + std::to_string(lines[k + (two ? 1 : 2)].second) + ": object " +
            std::to_string(g.catalog_number) + ": out of range, " + range;
      return false;
    }
    if (r.elements.epoch.mjd < dipole::tai_origin_mjd) {
      why = file + " line " + std::to_string(r.line) +
            ": the epoch is before 1972; allowed: epochs from 1972 on (earlier UTC is not "
            "supported)";
      return false;
    }
    if (const dipole::gp_error ge = dipole::check(r.elements); !ge.ok()) {
      why = file + " line " + std::to_string(r.line) + ": " + dipole::message(ge).text;
      return false;
    }
    out.push_back(r);
    k += want;
  }
  return true;
}

bool detect_gp_format(std::string_view text, const std::string& file, gp_format& out,
                      std::string& why) {
  std::string_view first;
  detail::gp_read::for_each_line(text, [&](std::string_view l, int) {
    first = detail::gp_read::trim(l);
    return first.empty() || (first.substr(0, 7) == "COMMENT");
  });
  if (first.empty()) {
    why = file + ": no element set; allowed: OMM KVN or XML, JSON, CelesTrak CSV, or TLEs";
    return false;
  }
  // XML and JSON may open with a UTF-8 byte-order mark (their parsers skip it).
  std::string_view head = first;
  if (head.substr(0, 3) == "\xEF\xBB\xBF") head.remove_prefix(3);
  if (!head.empty() && head[0] == '<') return out = gp_format::omm_xml, true;
  if (!head.empty() && (head[0] == '[' || head[0] == '{')) return out = gp_format::gp_json, true;
  if (first.substr(0, 14) == "CCSDS_OMM_VERS") return out = gp_format::omm_kvn, true;
  if (first.find(',') != std::string_view::npos &&
      (first.find("NORAD_CAT_ID") != std::string_view::npos ||
       first.find("OBJECT_NAME") != std::string_view::npos))
    return out = gp_format::celestrak_csv, true;
  return out = gp_format::tle, true;
}

bool read_gp_text(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                  std::string& why) {
  gp_format f{};
  if (!detect_gp_format(text, file, f, why)) return false;
  const bool ok = f == gp_format::omm_kvn         ? read_omm_kvn(text, file, out, why)
                  : f == gp_format::celestrak_csv ? read_gp_csv(text, file, out, why)
                  : f == gp_format::omm_xml       ? read_omm_xml(text, file, out, why)
                  : f == gp_format::gp_json       ? read_gp_json(text, file, out, why)
                                                  : read_tle_text(text, file, out, why);
  if (!ok) return false;
  if (out.empty()) {
    why = file + ": no element set; allowed: one or more";
    return false;
  }
  std::vector<std::pair<std::uint32_t, int>> by_number;
  by_number.reserve(out.size());
  for (const gp_record& r : out) by_number.emplace_back(r.elements.catalog_number, r.line);
  std::sort(by_number.begin(), by_number.end());
  for (std::size_t k = 1; k < by_number.size(); ++k)
    if (by_number[k].first == by_number[k - 1].first) {
      why = file + " line " + std::to_string(by_number[k].second) + ": object " +
            std::to_string(by_number[k].first) + ": NORAD_CAT_ID " +
            std::to_string(by_number[k].first) + " also at line " +
            std::to_string(by_number[k - 1].second) + "; allowed: one set per catalogue number";
      return false;
    }
  return true;
}

long select_gp(const std::vector<gp_record>& sets, const gp_selector& sel, const std::string& file,
               std::string& why) {
  if (sel.kind == gp_selector::none) {
    if (sets.size() == 1) return 0;
    why = file + ": " + std::to_string(sets.size()) +
          " element sets; allowed: one, or choose with --norad ID, --name TEXT or --object-id "
          "YYYY-NNNP";
    return -1;
  }
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const dipole::gp_elements& g = sets[k].elements;
    if ((sel.kind == gp_selector::norad && g.catalog_number == sel.number) ||
        (sel.kind == gp_selector::name && sel.text == g.object_name) ||
        (sel.kind == gp_selector::object_id && sel.text == g.international_designator))
      return long(k);
  }
  const char* what = sel.kind == gp_selector::norad  ? "catalogue number "
                     : sel.kind == gp_selector::name ? "OBJECT_NAME "
                                                     : "OBJECT_ID ";
  const std::string value =
      sel.kind == gp_selector::norad ? std::to_string(sel.number) : "'" + printable(sel.text) + "'";
  why = file + ": no element set with " + what + value + " among its " +
        std::to_string(sets.size()) + "; allowed: one the file holds";
  return -1;
}

}  // namespace dipole::io
