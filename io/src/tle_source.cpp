// The definitions of tle_source.hpp's functions, compiled once into dipole::io.
#include "dipole/io/tle_source.hpp"

namespace dipole::io {

bool parse_catalog_number(std::string_view text, std::uint32_t& out) {
  if (text.empty() || text.size() > 9) return false;
  const bool alpha5 = text.size() == 5 && text[0] >= 'A' && text[0] <= 'Z';
  if (alpha5) return dipole::decode_catalog_number(text, out).ok();
  std::uint32_t v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
    v = v * 10u + std::uint32_t(c - '0');
  }
  if (v > max_catalog_number) return false;
  out = v;
  return true;
}

std::string catalog_text(std::uint32_t n) {
  char five[6];
  if (dipole::encode_catalog_number(n, five)) return five;
  return std::to_string(n);  // beyond a TLE's columns: its digits
}

flag norad_flag(std::uint32_t& dst, bool& given) {
  flag f = make_flag("--norad", true, "a catalogue number, 0 to 999999999 or Alpha-5 (A0000-Z9999)",
                     [&dst, &given](std::string_view text) {
                       if (!parse_catalog_number(text, dst))
                         return std::string("is not a catalogue number");
                       given = true;
                       return std::string();
                     });
  f.value_name = "ID";
  return f;
}

std::vector<flag> with_tle_flags(std::vector<flag> flags, tle_options& o) {
  auto append_to = [&flags](const std::string& section, flag f) {
    std::size_t at = flags.size();
    for (std::size_t k = 0; k < flags.size(); ++k)
      if (flags[k].section == section) at = k + 1;
    f.section = section;
    flags.insert(flags.begin() + std::ptrdiff_t(at), std::move(f));
  };
  append_to("Input", text_flag("--tle", "a TLE file path", o.path)
                         .help("element sets propagated with SGP4 (see above)"));
  append_to("Input",
            text_flag("--gp", "a file of GP element sets", o.gp_path)
                .help("OMM KVN or XML, JSON, CSV or TLEs, told from the content (see above)"));
  append_to("Input", norad_flag(o.norad, o.norad_given)
                         .help("the --tle or --gp set with this catalogue number",
                               "--tle: the first set; --gp: the only one"));
  flag name = text_flag("--name", "an OBJECT_NAME", o.name)
                  .help("the --gp set of this OBJECT_NAME (exact)");
  name.value_name = "TEXT";
  append_to("Input", std::move(name));
  flag id = text_flag("--object-id", "a COSPAR designator, e.g. 2026-123A", o.object_id)
                .help("the --gp set of this OBJECT_ID (exact)");
  id.value_name = "ID";
  append_to("Input", std::move(id));
  append_to("Input", switch_flag("--all", o.all)
                         .help("with --gp: every set of the file, on one grid (see above)"));
  append_to("Input",
            switch_flag("--skip-failed", o.skip_failed)
                .help("with --all: leave out the sets SGP4 fails on, each named on stderr"));
  flag cache = integer_flag("--state-cache-mib", "MiB", 0, 1 << 20, o.state_cache_mib)
                   .help(
                       "with --all: memory for the states of the check, written from there "
                       "(48 bytes a state); 0: each propagated again for its row");
  cache.value_name = "MIB";
  append_to("Output", std::move(cache));
  append_to("Output", switch_flag("--states-only", o.states_only)
                          .help("with --tle or --gp: the TEME states, no field (see above)"));
  return flags;
}

std::string input_options_error(const std::vector<std::string>& given) {
  std::vector<std::string> inputs;
  for (const char* name : {"--ephemeris", "--oem", "--tle", "--gp"})
    if (was_given(given, name)) inputs.push_back(name);
  if (inputs.empty()) return "give one of --ephemeris FILE, --oem FILE, --tle FILE or --gp FILE";
  if (inputs.size() > 1)
    return inputs[0] + " and " + inputs[1] + " are exclusive; allowed: one input file";
  const bool gp = inputs[0] == "--gp";
  const bool tle = inputs[0] == "--tle" || gp;
  for (const char* name : {"--norad", "--states-only"})
    if (was_given(given, name) && !tle)
      return std::string(name) + " applies to --tle or --gp; allowed: with --tle or --gp";
  for (const char* name : {"--name", "--object-id"})
    if (was_given(given, name) && !gp)
      return std::string(name) + " applies to --gp; allowed: with --gp";
  std::vector<std::string> selectors;
  for (const char* name : {"--norad", "--name", "--object-id"})
    if (was_given(given, name)) selectors.push_back(name);
  if (selectors.size() > 1)
    return selectors[0] + " and " + selectors[1] +
           " are exclusive; allowed: one of --norad, --name, --object-id";
  if (was_given(given, "--all")) {
    if (!gp) return "--all applies to --gp; allowed: with --gp";
    if (!selectors.empty())
      return "--all and " + selectors[0] +
             " are exclusive; allowed: --all for every set, or one selector";
    sensor_options names;
    for (const flag& f : sensor_flags(names))
      if (was_given(given, f.name))
        return f.name +
               " is not taken with --all (the attitude and magnetometer flags describe one "
               "spacecraft); allowed: without it, or one set chosen with --norad";
    for (const char* name : {"--start", "--stop"})
      if (!was_given(given, name))
        return std::string("--all needs ") + name +
               " (one grid for every set; their epochs differ); allowed: --start UTC --stop UTC";
  }
  for (const char* name : {"--skip-failed", "--state-cache-mib"})
    if (was_given(given, name) && !was_given(given, "--all"))
      return std::string(name) + " applies to --all; allowed: with --gp FILE --all";
  if (was_given(given, "--states-only"))
    for (const char* name : {"--model", "--model-file", "--max-degree", "--frame", "--rate",
                             "--dut1", "--xp-arcsec", "--yp-arcsec", "--eop"})
      if (was_given(given, name))
        return std::string(name) +
               " applies to the field; --states-only writes TEME states only; allowed: without it";
  if (was_given(given, "--ephemeris-frame") && inputs[0] != "--ephemeris")
    return tle ? "--ephemeris-frame applies to --ephemeris; SGP4 states are TEME"
               : "--ephemeris-frame applies to --ephemeris; an OEM names its REF_FRAME";
  return {};
}

bool read_tle_file(const std::string& path, bool by_norad, std::uint32_t norad, tle_source& out,
                   std::string& why, const dipole::leap_second_table& table) {
  std::ifstream in(path);
  if (!in) {
    why = path + ": cannot open";
    return false;
  }
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  auto blank = [](const std::string& l) {
    return l.find_first_not_of(" \t\r") == std::string::npos;
  };
  auto data_line = [](const std::string& l) { return l.size() >= 2 && l[0] == '1' && l[1] == ' '; };
  out.path = path;
  out.in_file.clear();
  bool found = false;
  std::size_t k = 0;
  while (k < lines.size()) {
    if (blank(lines[k])) {
      ++k;
      continue;
    }
    // The set's lines: an optional name line, then two data lines (blank lines between skipped).
    std::size_t at[3];
    int want = data_line(lines[k]) ? 2 : 3;
    int got = 0;
    for (std::size_t j = k; j < lines.size() && got < want; ++j)
      if (!blank(lines[j])) at[got++] = j;
    if (got < want) {
      why = path + " line " + std::to_string(lines.size()) + ": the element set from line " +
            std::to_string(k + 1) + " ends early; allowed: two data lines (1 ..., 2 ...) after " +
            "an optional name line";
      return false;
    }
    dipole::tle t;
    const dipole::tle_error e =
        want == 2 ? dipole::parse_tle(lines[at[0]], lines[at[1]], t)
                  : dipole::parse_tle(lines[at[0]], lines[at[1]], lines[at[2]], t);
    if (!e.ok()) {
      // The parser's line: 0 the name line, 1 and 2 the data lines.
      const std::size_t file_line = at[want == 2 ? e.line - 1 : e.line] + 1;
      why = path + " line " + std::to_string(file_line) +
            (e.column > 0 ? ", column " + std::to_string(e.column) : std::string()) + ": " +
            dipole::to_string(e.problem);
      return false;
    }
    out.in_file.push_back(t.catalog_number);
    if (!found && (!by_norad || t.catalog_number == norad)) {
      found = true;
      out.elements = t;
      out.first_line = int(at[want - 2]) + 1;
    }
    k = at[want - 1] + 1;
  }
  if (out.in_file.empty()) {
    why = path + ": no element set; allowed: two data lines (1 ..., 2 ...) after an optional " +
          "name line";
    return false;
  }
  if (!found) {
    std::string present;
    const std::size_t shown = std::min<std::size_t>(out.in_file.size(), 10);
    for (std::size_t i = 0; i < shown; ++i)
      present += (i ? ", " : "") + catalog_text(out.in_file[i]);
    if (shown < out.in_file.size()) present += ", ...";
    why = path + ": no element set with catalogue number " + catalog_text(norad) + "; the file " +
          "holds " + std::to_string(out.in_file.size()) + " (" + present + ")";
    return false;
  }
  if (out.elements.epoch_year < 1972) {
    why = path + " line " + std::to_string(out.first_line) + ": the epoch year " +
          std::to_string(out.elements.epoch_year) +
          " is before 1972; allowed: epochs from 1972 on (earlier UTC is not supported)";
    return false;
  }
  out.gp = dipole::to_gp_elements(out.elements);
  if (const dipole::gp_error e = dipole::check(out.gp); !e.ok()) {
    why = path + " line " + std::to_string(out.first_line) + ": " + dipole::message(e).text;
    return false;
  }
  out.epoch = dipole::instant_of(dipole::tle_epoch_utc(out.elements), table);
  return true;
}

bool read_gp_source(const std::string& path, const tle_options& o, tle_source& out,
                    std::string& why, const dipole::leap_second_table& table) {
  std::vector<gp_record> sets;
  if (!read_gp_file(path, sets, why)) return false;
  gp_selector sel;
  if (o.norad_given) sel.kind = gp_selector::norad, sel.number = o.norad;
  if (!o.name.empty()) sel.kind = gp_selector::name, sel.text = o.name;
  if (!o.object_id.empty()) sel.kind = gp_selector::object_id, sel.text = o.object_id;
  const long k = select_gp(sets, sel, path, why);
  if (k < 0) return false;
  out.path = path;
  out.elements = dipole::tle{};
  out.gp = sets[std::size_t(k)].elements;
  out.first_line = sets[std::size_t(k)].line;
  out.epoch = dipole::instant_of(out.gp.epoch, table);
  out.in_file.clear();
  out.in_file.reserve(sets.size());
  for (const gp_record& r : sets) out.in_file.push_back(r.elements.catalog_number);
  return true;
}

void tle_states_at(std::size_t count, const dipole::sgp4* const* sat,
                   const dipole::gp_elements* const* g, const dipole::tai_seconds* when,
                   const dipole::sgp4_batch_output& out, const dipole::leap_second_table& table) {
  constexpr std::size_t block = 64;
  double seconds[block];
  for (std::size_t k0 = 0; k0 < count; k0 += block) {
    const std::size_t n = std::min(block, count - k0);
    for (std::size_t j = 0; j < n; ++j)
      seconds[j] = dipole::seconds_since_epoch(
          *g[k0 + j], dipole::utc_from_tai(when[k0 + j].s, when[k0 + j].fraction, table));
    const dipole::sgp4_batch_output at{out.x_m + k0,    out.y_m + k0,    out.z_m + k0,
                                       out.vx_m_s + k0, out.vy_m_s + k0, out.vz_m_s + k0,
                                       out.error + k0};
    dipole::sgp4_propagate_batch(n, sat + k0, seconds, at);
  }
}

std::string sgp4_failure_text(const dipole::sgp4_error& e) {
  char value[64];
  switch (e.problem) {
    case dipole::sgp4_error_code::semi_latus_rectum:
      std::snprintf(value, sizeof value, "semi-latus rectum %.6g km", e.value / 1000.0);
      break;
    case dipole::sgp4_error_code::decayed:
      std::snprintf(value, sizeof value, "radius %.6f km", e.value / 1000.0);
      break;
    case dipole::sgp4_error_code::mean_motion:
      std::snprintf(value, sizeof value, "mean motion %.6g rad/s", e.value);
      break;
    case dipole::sgp4_error_code::out_of_range:
      std::snprintf(value, sizeof value, "inclination %.6g rad", e.value);
      break;
    default: std::snprintf(value, sizeof value, "value %.6g", e.value); break;
  }
  std::string text = std::string(dipole::to_string(e.problem)) + " (SGP4 error " +
                     std::to_string(int(e.problem)) + ", " + value;
  if (e.element && *e.element) text += std::string(", element ") + e.element;
  return text + ")";
}

}  // namespace dipole::io
