#pragma once
// GP element sets from JSON: CelesTrak's (FORMAT=json: the OMM keywords as keys, numbers as
// JSON numbers) and Space-Track's (the same keys and more, every value a string); an array of
// objects or one object. Parsed with simdjson's On-Demand API (the README's dependency note
// says why); the fields go through the same conversion and checks as the KVN's (gp_fields.hpp).
//
// The rule for numbers: each record is either CelesTrak-typed (every numeric field a JSON
// number) or Space-Track-stringly (every numeric field a string holding a number); the first
// numeric field of the record sets which, and a record mixing the two is refused. A text field
// (OBJECT_NAME, OBJECT_ID, EPOCH, CLASSIFICATION_TYPE, the metadata) is a string in both; null
// is an absent value. Keys other than the OMM's are ignored (TLE_LINE1, DECAY_DATE, GP_ID, ...)
// if their values are scalars; a key twice in one object is refused.
#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <simdjson.h>

#include "dipole/io/gp_fields.hpp"
#include "dipole/io/strict_number.hpp"

namespace dipole::io {

namespace detail::gp_json {

namespace od = simdjson::ondemand;

// The fields CelesTrak writes as JSON numbers.
inline bool numeric(int f) noexcept {
  return f >= gp_read::mean_motion && f <= gp_read::mean_motion_ddot &&
         f != gp_read::classification_type;
}

// A number token as RFC 8259 section 6 writes it: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
inline bool json_number(std::string_view t) noexcept {
  std::size_t k = 0;
  auto digits = [&]() {
    const std::size_t from = k;
    while (k < t.size() && t[k] >= '0' && t[k] <= '9') ++k;
    return k > from;
  };
  if (k < t.size() && t[k] == '-') ++k;
  if (k < t.size() && t[k] == '0')
    ++k;
  else if (!digits())
    return false;
  if (k < t.size() && t[k] == '.' && (++k, !digits())) return false;
  if (k < t.size() && (t[k] == 'e' || t[k] == 'E')) {
    ++k;
    if (k < t.size() && (t[k] == '+' || t[k] == '-')) ++k;
    if (!digits()) return false;
  }
  return k == t.size();
}

inline std::string_view trim_json_space(std::string_view s) noexcept {
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\n' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

inline const char* type_name(od::json_type t) noexcept {
  switch (t) {
    case od::json_type::array: return "an array";
    case od::json_type::object: return "an object";
    case od::json_type::number: return "a number";
    case od::json_type::string: return "a string";
    case od::json_type::boolean: return "a boolean";
    case od::json_type::null: return "null";
  }
  return "a value";
}

struct reader {
  const std::string& file;
  const char* base;   // the padded copy's first byte
  std::size_t size;   // its length
  std::size_t shift;  // the bytes before it in the text (a byte-order mark)
  const gp_read::line_index& lines;
  std::string& why;
  std::vector<std::string_view> keys;  // the current object's, for duplicates

  std::size_t offset_of(const char* p) const noexcept {
    return shift + (p < base ? 0 : std::size_t(p - base) > size ? size : std::size_t(p - base));
  }
  int line_of(const char* p) const { return lines.line_of(offset_of(p)); }

  bool syntax(simdjson::error_code e, const char* at) {
    // An unclosed array or object is found before any token is read: it is at the end.
    const std::size_t o = offset_of(e == simdjson::INCOMPLETE_ARRAY_OR_OBJECT ? base + size : at);
    why = file + " line " + std::to_string(lines.line_of(o)) + " (byte " + std::to_string(o) +
          "): malformed JSON: " + simdjson::error_message(e) +
          "; allowed: an array of GP objects or one";
    return false;
  }
  // Where the parser stands, for its errors (the end of the text when it ran off it).
  const char* here(od::document& doc) const noexcept {
    const char* p = nullptr;
    if (doc.current_location().get(p) != simdjson::SUCCESS) return base + size;
    return p;
  }

  bool object(od::document& doc, od::object obj, const char* start, int index,
              std::vector<gp_record>& out) {
    gp_read::raw_set s;
    s.first_line = line_of(start);
    s.index = index;
    s.index_name = "array element";
    keys.clear();
    int form_field = -1;  // the numeric field that set the record's form
    bool typed = false;   // CelesTrak's numbers (else Space-Track's strings)
    auto fail = [&](int line, const std::string& text) {
      why = gp_read::where(file, line, s) + text;
      return false;
    };
    for (auto member : obj) {
      od::field fld;
      if (const auto e = std::move(member).get(fld)) return syntax(e, here(doc));
      std::string_view key;
      if (const auto e = fld.unescaped_key().get(key)) return syntax(e, here(doc));
      od::value v = fld.value();
      const std::string_view token = v.raw_json_token();
      const int line = line_of(token.data());
      for (const std::string_view k : keys)
        if (k == key)
          return fail(line, "the key " + printable(key) + " is given twice; allowed: once");
      keys.push_back(key);
      od::json_type t{};
      if (const auto e = v.type().get(t)) return syntax(e, token.data());
      const int f = gp_read::field_of(key);
      std::string_view text;
      if (t == od::json_type::string) {
        if (const auto e = v.get_string().get(text)) return syntax(e, token.data());
      } else if (t == od::json_type::number) {
        text = trim_json_space(token);
        if (!json_number(text))
          return fail(
              line, (f >= 0 ? std::string(gp_read::field_names[f]) : "the key " + printable(key)) +
                        " '" + printable(text) +
                        "' is not a JSON number; allowed: RFC 8259 numbers");
      } else if (t == od::json_type::boolean) {
        bool b = false;
        if (const auto e = v.get_bool().get(b)) return syntax(e, token.data());
      } else if (t == od::json_type::null) {
        bool null = false;
        if (const auto e = v.is_null().get(null); e || !null)
          return syntax(e ? e : simdjson::N_ATOM_ERROR, token.data());
      } else {
        return fail(line,
                    (f >= 0 ? std::string(gp_read::field_names[f]) : "the key " + printable(key)) +
                        " is " + type_name(t) + "; allowed: a string, a number or null");
      }
      if (f < 0 || t == od::json_type::null) continue;
      const std::string name(gp_read::field_names[f]);
      if (!numeric(f)) {
        if (t != od::json_type::string)
          return fail(line, name + " is " + type_name(t) +
                                (t == od::json_type::number ? " (" + printable(text) + ")" : "") +
                                "; allowed: a string");
      } else if (t != od::json_type::string && t != od::json_type::number) {
        return fail(line, name + " is " + type_name(t) +
                              "; allowed: a number (CelesTrak) or a string of one (Space-Track)");
      } else if (form_field < 0) {
        form_field = f;
        typed = t == od::json_type::number;
      } else if (typed != (t == od::json_type::number)) {
        return fail(line, name + " is " + type_name(t) + " where " +
                              std::string(gp_read::field_names[form_field]) + " is " +
                              (typed ? "a number" : "a string") +
                              "; allowed: every number as a JSON number (CelesTrak) or every "
                              "one as a string (Space-Track), not mixed");
      }
      s.value[f] = text;
      s.line[f] = line;
    }
    gp_record r;
    r.line = s.first_line;
    if (!gp_read::to_elements(s, file, true, r.elements, why)) return false;
    out.push_back(r);
    return true;
  }
};

}  // namespace detail::gp_json

/// The element sets of a JSON text (CelesTrak's or Space-Track's; an array of objects or one
/// object), appended to `out`; `file` names the text in messages.
inline bool read_gp_json(std::string_view text, const std::string& file,
                         std::vector<gp_record>& out, std::string& why) {
  namespace od = simdjson::ondemand;
  const detail::gp_read::line_index lines(text);
  // A UTF-8 byte-order mark before the value is skipped (RFC 8259 section 8.1 allows that).
  const std::size_t bom = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  const simdjson::padded_string padded(text.data() + bom, text.size() - bom);
  od::parser parser;
  detail::gp_json::reader rd{file, padded.data(), padded.size(), bom, lines, why, {}};
  od::document doc;
  if (const auto e = parser.iterate(padded).get(doc)) return rd.syntax(e, padded.data());
  od::json_type t{};
  if (const auto e = doc.type().get(t)) return rd.syntax(e, rd.here(doc));
  if (t == od::json_type::object) {
    od::object obj;
    const char* start = rd.here(doc);
    if (const auto e = doc.get_object().get(obj)) return rd.syntax(e, rd.here(doc));
    if (!rd.object(doc, obj, start, 0, out)) return false;
  } else if (t == od::json_type::array) {
    od::array arr;
    if (const auto e = doc.get_array().get(arr)) return rd.syntax(e, rd.here(doc));
    // One object per '{' at most: a reservation, not a count.
    out.reserve(out.size() + std::size_t(std::count(text.begin(), text.end(), '{')));
    int index = 0;
    for (auto element : arr) {
      od::value v;
      if (const auto e = std::move(element).get(v)) return rd.syntax(e, rd.here(doc));
      const std::string_view token = v.raw_json_token();
      ++index;
      od::object obj;
      if (const auto e = v.get_object().get(obj)) {
        if (e != simdjson::INCORRECT_TYPE) return rd.syntax(e, token.data());
        why = file + " line " + std::to_string(rd.line_of(token.data())) + ": array element " +
              std::to_string(index) + " is not an object; allowed: an array of GP objects";
        return false;
      }
      if (!rd.object(doc, obj, token.data(), index, out)) return false;
    }
  } else {
    why = file + " line 1: the JSON text is " + detail::gp_json::type_name(t) +
          "; allowed: an array of GP objects or one object";
    return false;
  }
  // Nothing after the value (On-Demand has a location only while there are tokens left).
  const char* rest = nullptr;
  if (doc.current_location().get(rest) == simdjson::SUCCESS)
    return rd.syntax(simdjson::TRAILING_CONTENT, rest);
  return true;
}

}  // namespace dipole::io
