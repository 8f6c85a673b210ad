// omm_xml.hpp's reader, compiled once into dipole::io: the only place that includes pugixml.
#include "dipole/io/omm_xml.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "dipole/io/gp_fields.hpp"
#include "dipole/io/strict_number.hpp"

namespace dipole::io {

namespace detail::omm_xml {

// The element holding each field (505.0-B-2's omm schema): metadata the first six, then
// meanElements up to MEAN_ANOMALY, then tleParameters.
enum block : unsigned char { metadata, mean_elements, tle_parameters };
block block_of(int f) noexcept {
  return f <= gp_read::mean_element_theory ? metadata
         : f <= gp_read::mean_anomaly      ? mean_elements
                                           : tle_parameters;
}

// The elements of a block read and ignored (505.0-B-2: COMMENT everywhere, REF_FRAME_EPOCH,
// GM); others are refused, as KVN refuses an unknown keyword.
bool ignored(block b, std::string_view name) noexcept {
  return name == "COMMENT" || (b == metadata && name == "REF_FRAME_EPOCH") ||
         (b == mean_elements && name == "GM");
}

std::string_view trim_space(std::string_view s) noexcept {
  while (!s.empty() &&
         (s.front() == ' ' || s.front() == '\t' || s.front() == '\n' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\n' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

struct reader {
  const std::string& file;
  const gp_read::line_index& lines;
  std::string& why;

  int line_of(const pugi::xml_node& n) const {
    const std::ptrdiff_t at = n.offset_debug();
    return at < 0 ? 0 : lines.line_of(std::size_t(at));
  }
  bool fail_at(const pugi::xml_node& n, const std::string& text) {
    why = file + " line " + std::to_string(line_of(n)) + ": " + text;
    return false;
  }
  bool fail_in(const pugi::xml_node& n, const gp_read::raw_set& s, const std::string& text) {
    why = gp_read::where(file, line_of(n), s) + text;
    return false;
  }

  // The element children of `parent`, each to f(child); text between them refused (the
  // schema has none there).
  template <class F>
  bool for_each_element(const pugi::xml_node& parent, const gp_read::raw_set* s, F&& f) {
    for (pugi::xml_node c = parent.first_child(); c; c = c.next_sibling()) {
      if (c.type() == pugi::node_element) {
        if (!f(c)) return false;
      } else if ((c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) &&
                 !trim_space(c.value()).empty()) {
        const std::string text = "text '" + printable(trim_space(c.value())) + "' inside <" +
                                 parent.name() + ">; allowed: elements only";
        return s ? fail_in(c, *s, text) : fail_at(c, text);
      }
    }
    return true;
  }

  // The one child named `name` of `parent`, or a refusal naming what is missing.
  bool only_child(const pugi::xml_node& parent, const char* name, const gp_read::raw_set* s,
                  pugi::xml_node& out) {
    out = pugi::xml_node();
    int count = 0;
    for (pugi::xml_node c = parent.child(name); c; c = c.next_sibling(name)) {
      if (++count == 2) {
        const std::string text = std::string("<") + name + "> twice in <" + parent.name() +
                                 ">; allowed: one (CCSDS 505.0-B-2)";
        return s ? fail_in(c, *s, text) : fail_at(c, text);
      }
      out = c;
    }
    if (count == 0) {
      const std::string text = std::string("<") + parent.name() + "> has no <" + name +
                               ">; allowed: the OMM schema's (CCSDS 505.0-B-2)";
      return s ? fail_in(parent, *s, text) : fail_at(parent, text);
    }
    return true;
  }

  // A field's value: its text alone (no child elements), trimmed; `units` into s.unit.
  bool field_value(const pugi::xml_node& e, int f, gp_read::raw_set& s) {
    std::string_view value;
    for (pugi::xml_node c = e.first_child(); c; c = c.next_sibling()) {
      if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
        if (!value.empty())
          return fail_in(
              c, s,
              std::string(gp_read::field_names[f]) + " is written in pieces; allowed: one text");
        value = trim_space(c.value());
      } else if (c.type() == pugi::node_element) {
        return fail_in(c, s,
                       std::string(gp_read::field_names[f]) + " holds the element <" + c.name() +
                           ">; allowed: text only");
      }
    }
    const int line = line_of(e);
    if (s.line[f] != 0)
      return fail_in(e, s,
                     std::string(gp_read::field_names[f]) + " given twice (lines " +
                         std::to_string(s.line[f]) + " and " + std::to_string(line) +
                         "); allowed: once per message");
    s.value[f] = value;
    s.unit[f] = e.attribute("units").value();
    s.line[f] = line ? line : 1;
    return true;
  }

  // The fields of one block (metadata, meanElements or tleParameters).
  bool block_fields(const pugi::xml_node& parent, block b, gp_read::raw_set& s) {
    return for_each_element(parent, &s, [&](const pugi::xml_node& e) {
      const std::string_view name = e.name();
      const int f = gp_read::field_of(name);
      if (f >= 0 && block_of(f) == b) return field_value(e, f, s);
      if (ignored(b, name)) return true;
      return fail_in(e, s,
                     "the element <" + printable(name) + "> is not read in <" + parent.name() +
                         ">; allowed: CCSDS 505.0-B-2's OMM elements" +
                         (name == "SEMI_MAJOR_AXIS" ? " (with SGP4: MEAN_MOTION)"
                          : name == "BTERM"         ? " (with SGP4: BSTAR)"
                          : name == "AGOM"          ? " (with SGP4: MEAN_MOTION_DDOT)"
                                                    : ""));
    });
  }

  // One <omm>: header (CREATION_DATE and ORIGINATOR, as KVN's), body, segment, metadata, data.
  bool omm(const pugi::xml_node& m, int index, std::vector<gp_record>& out) {
    gp_read::raw_set s;
    s.first_line = line_of(m) ? line_of(m) : 1;
    s.index = index;
    s.index_name = "omm";
    const std::string_view version = m.attribute("version").value();
    if (version != "2.0" && version != "3.0")
      return fail_in(m, s,
                     "<omm version=\"" + printable(version) + "\"> is not read; allowed: 2.0, 3.0");
    pugi::xml_node header, body, segment, meta, data;
    if (!for_each_element(m, &s, [&](const pugi::xml_node& c) {
          const std::string_view n = c.name();
          if (n == "header" || n == "body") return true;
          return fail_in(
              c, s,
              "the element <" + printable(n) + "> is not read in <omm>; allowed: header, body");
        }))
      return false;
    if (!only_child(m, "header", &s, header) || !only_child(m, "body", &s, body)) return false;
    pugi::xml_node seen;
    if (!only_child(header, "CREATION_DATE", &s, seen) ||
        !only_child(header, "ORIGINATOR", &s, seen))
      return false;
    if (!for_each_element(body, &s, [&](const pugi::xml_node& c) {
          if (std::string_view(c.name()) == "segment") return true;
          return fail_in(c, s,
                         "the element <" + printable(c.name()) +
                             "> is not read in <body>; allowed: one segment");
        }))
      return false;
    if (!only_child(body, "segment", &s, segment)) return false;
    if (!for_each_element(segment, &s, [&](const pugi::xml_node& c) {
          const std::string_view n = c.name();
          if (n == "metadata" || n == "data") return true;
          return fail_in(c, s,
                         "the element <" + printable(n) +
                             "> is not read in <segment>; allowed: metadata, data");
        }))
      return false;
    if (!only_child(segment, "metadata", &s, meta) || !only_child(segment, "data", &s, data))
      return false;
    if (!block_fields(meta, metadata, s)) return false;
    pugi::xml_node mean, tle;
    if (!only_child(data, "meanElements", &s, mean)) return false;
    if (!block_fields(mean, mean_elements, s)) return false;
    // tleParameters is optional in the schema, but SGP4 needs its BSTAR and the rest: without
    // it, to_elements names the first missing field.
    if (data.child("tleParameters") && !only_child(data, "tleParameters", &s, tle)) return false;
    if (tle && !block_fields(tle, tle_parameters, s)) return false;
    if (!for_each_element(data, &s, [&](const pugi::xml_node& c) {
          const std::string_view n = c.name();
          if (n == "COMMENT" || n == "meanElements" || n == "tleParameters" ||
              n == "spacecraftParameters" || n == "covarianceMatrix" ||
              n == "userDefinedParameters")
            return true;
          return fail_in(c, s,
                         "the element <" + printable(n) +
                             "> is not read in <data>; allowed: CCSDS 505.0-B-2's");
        }))
      return false;
    gp_record r;
    r.line = s.first_line;
    if (!gp_read::to_elements(s, file, false, r.elements, why)) return false;
    out.push_back(r);
    return true;
  }
};

}  // namespace detail::omm_xml

/// The element sets of an OMM XML text (a root <omm>, or a root <ndm> holding <omm>s), appended
/// to `out`; `file` names the text in messages.
bool read_omm_xml(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                  std::string& why) {
  if (!detail::gp_read::no_nul_byte(text, file, "XML text (XML 1.0 excludes U+0000)", why))
    return false;
  const detail::gp_read::line_index lines(text);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed =
      doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!parsed) {
    const std::size_t at = parsed.offset < 0 ? 0 : std::size_t(parsed.offset);
    why = file + " line " + std::to_string(lines.line_of(at)) + " (byte " + std::to_string(at) +
          "): malformed XML: " + parsed.description() + "; allowed: a well-formed OMM XML";
    return false;
  }
  detail::omm_xml::reader rd{file, lines, why};
  pugi::xml_node root;
  for (pugi::xml_node c = doc.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (root) return rd.fail_at(c, "a second root element; allowed: one <omm> or <ndm>");
    root = c;
  }
  if (!root) {
    why = file + ": no root element; allowed: <omm> or <ndm>";
    return false;
  }
  const std::string_view name = root.name();
  if (name == "omm") return rd.omm(root, 0, out);
  if (name != "ndm")
    return rd.fail_at(root,
                      "the root <" + printable(name) + "> is not read; allowed: <omm>, <ndm>");
  std::size_t count = 0;
  for (pugi::xml_node m = root.child("omm"); m; m = m.next_sibling("omm")) ++count;
  out.reserve(out.size() + count);
  int index = 0;
  return rd.for_each_element(root, nullptr, [&](const pugi::xml_node& c) {
    const std::string_view n = c.name();
    if (n == "omm") return rd.omm(c, ++index, out);
    if (n == "COMMENT" || n == "MESSAGE_ID") return true;
    return rd.fail_at(c, "the message <" + printable(n) + "> is not read; allowed: <omm>");
  });
}

}  // namespace dipole::io
