// gp_json.hpp's reader, compiled once into dipole::io: the only place that includes nlohmann.
#include "dipole/io/gp_json.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "dipole/io/gp_fields.hpp"
#include "dipole/io/strict_number.hpp"

namespace dipole::io {

namespace detail::gp_json {

// The fields CelesTrak writes as JSON numbers.
bool numeric(int f) noexcept {
  return f >= gp_read::mean_motion && f <= gp_read::mean_motion_ddot &&
         f != gp_read::classification_type;
}

// The text read through, each character's place noted as the parser takes it: the SAX events
// carry no position, so a value's is that of the last character read for it.
struct tracking_iterator {
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* at = nullptr;
  const char** last = nullptr;
  reference operator*() const noexcept {
    *last = at;
    return *at;
  }
  tracking_iterator& operator++() noexcept {
    ++at;
    return *this;
  }
  tracking_iterator operator++(int) noexcept {
    tracking_iterator old = *this;
    ++at;
    return old;
  }
  bool operator==(const tracking_iterator& o) const noexcept { return at == o.at; }
  bool operator!=(const tracking_iterator& o) const noexcept { return at != o.at; }
};

enum class kind { string, number, boolean, null };

const char* kind_name(kind k) noexcept {
  return k == kind::string    ? "a string"
         : k == kind::number  ? "a number"
         : k == kind::boolean ? "a boolean"
                              : "null";
}

// The SAX handler: one record at a time into a raw_set, then to_elements.
class reader : public nlohmann::json_sax<nlohmann::json> {
 public:
  reader(std::string_view text, const std::string& file, std::vector<gp_record>& out,
         std::string& why)
      : text_(text), file_(file), out_(out), why_(why) {}

  const char* last_read = nullptr;  // tracking_iterator's

  bool null() override { return value(kind::null, {}); }
  bool boolean(bool) override { return value(kind::boolean, {}); }
  bool number_integer(number_integer_t v) override {
    number_ = std::to_string(v);
    return value(kind::number, number_);
  }
  bool number_unsigned(number_unsigned_t v) override {
    number_ = std::to_string(v);
    return value(kind::number, number_);
  }
  bool number_float(number_float_t, const string_t& s) override { return value(kind::number, s); }
  bool string(string_t& v) override { return value(kind::string, v); }
  bool binary(binary_t&) override { return false; }  // not in JSON text

  bool start_object(std::size_t) override {
    if (depth_ == 0 || (depth_ == 1 && top_array_)) {
      ++depth_;
      begin_record();
      return true;
    }
    return nested("an object");
  }
  bool end_object() override {
    --depth_;
    return end_record();
  }
  bool start_array(std::size_t) override {
    if (depth_ == 0) {
      top_array_ = true;
      ++depth_;
      return true;
    }
    return nested("an array");
  }
  bool end_array() override {
    --depth_;
    return true;
  }
  bool key(string_t& k) override {
    field_ = gp_read::field_of(k);
    // An OMM key twice is found by its bit, another by its text (Space-Track has two dozen).
    bool twice = false;
    if (field_ >= 0) {
      twice = (seen_ >> field_) & 1u;
      seen_ |= 1u << field_;
    } else {
      for (std::size_t i = 0; i < key_count_ && !twice; ++i) twice = keys_[i] == k;
      if (key_count_ == keys_.size()) keys_.emplace_back();
      keys_[key_count_++] = k;
      key_ = k;
    }
    if (twice)
      return fail_record(line_here(), (field_ >= 0 ? "" : "the key ") + printable(k) +
                                          " is given twice; allowed: once");
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    // "[json.exception.parse_error.101] parse error at line 1, column 9: syntax error ..."
    std::string what = e.what();
    const std::size_t colon = what.find(": ");
    if (what.find("parse error at line") != std::string::npos && colon != std::string::npos)
      what = what.substr(colon + 2);
    const std::size_t at = position == 0 ? 0 : position - 1;
    why_ = file_ + " line " + std::to_string(line_of(at)) + " (byte " + std::to_string(at) +
           "): malformed JSON: " + gp_read::one_line(what) +
           "; allowed: an array of GP objects or one";
    return false;
  }

 private:
  std::string_view text_;
  const std::string& file_;
  std::size_t scanned_ = 0;  // the text before this byte is counted in line_
  int line_ = 1;
  std::vector<gp_record>& out_;
  std::string& why_;
  int depth_ = 0;
  bool top_array_ = false;
  int index_ = 0;
  gp_read::raw_set s_;
  std::string values_[gp_read::field_count];  // the record's texts (capacity kept)
  std::vector<std::string> keys_;             // its keys so far (capacity kept)
  std::size_t key_count_ = 0;
  std::uint32_t seen_ = 0;  // the OMM keys given so far, a bit per field
  std::string key_, number_;
  int field_ = -1;       // the current key's field, -1 another key
  int form_field_ = -1;  // the numeric field that set the record's form
  bool typed_ = false;   // CelesTrak's numbers (else Space-Track's strings)

  // The line of a byte at or after the last one asked about: the parser only moves forward,
  // so the text is counted once (a line index's search per value cost more than the parse).
  int line_of(std::size_t offset) {
    if (offset > text_.size()) offset = text_.size();
    while (scanned_ < offset) {
      const void* nl = std::memchr(text_.data() + scanned_, '\n', offset - scanned_);
      if (nl == nullptr) {
        scanned_ = offset;
        break;
      }
      ++line_;
      scanned_ = std::size_t(static_cast<const char*>(nl) - text_.data()) + 1;
    }
    return line_;
  }
  int line_here() {
    return line_of(last_read == nullptr ? 0 : std::size_t(last_read - text_.data()));
  }
  std::string key_name() const {
    return field_ >= 0 ? std::string(gp_read::field_names[field_]) : "the key " + printable(key_);
  }
  bool fail_record(int line, const std::string& text) {
    why_ = gp_read::where(file_, line, s_) + text;
    return false;
  }
  bool not_an_object(const char* what) {
    why_ = file_ + " line " + std::to_string(line_here()) + ": array element " +
           std::to_string(index_ + 1) + " is " + what +
           ", not an object; allowed: an array of GP objects";
    return false;
  }
  bool nested(const char* what) {
    if (depth_ == 1) return not_an_object(what);
    return fail_record(line_here(),
                       key_name() + " is " + what + "; allowed: a string, a number or null");
  }

  void begin_record() {
    s_ = gp_read::raw_set{};
    s_.first_line = line_here();
    s_.index = top_array_ ? ++index_ : 0;
    s_.index_name = "array element";
    key_count_ = 0;
    seen_ = 0;
    form_field_ = -1;
    field_ = -1;
  }
  bool end_record() {
    gp_record r;
    r.line = s_.first_line;
    if (!gp_read::to_elements(s_, file_, true, r.elements, why_)) return false;
    out_.push_back(r);
    return true;
  }

  bool value(kind k, std::string_view text) {
    if (depth_ == 0) {
      why_ = file_ + " line 1: the JSON text is " + kind_name(k) +
             "; allowed: an array of GP objects or one object";
      return false;
    }
    if (depth_ == 1 && top_array_) return not_an_object(kind_name(k));
    const int line = line_here();
    const int f = field_;
    if (f < 0 || k == kind::null) return true;
    const std::string name(gp_read::field_names[f]);
    if (!numeric(f)) {
      if (k != kind::string)
        return fail_record(line, name + " is " + kind_name(k) +
                                     (k == kind::number ? " (" + printable(text) + ")" : "") +
                                     "; allowed: a string");
    } else if (k == kind::boolean) {
      return fail_record(line, name +
                                   " is a boolean; allowed: a number (CelesTrak) or a string of "
                                   "one (Space-Track)");
    } else if (form_field_ < 0) {
      form_field_ = f;
      typed_ = k == kind::number;
    } else if (typed_ != (k == kind::number)) {
      return fail_record(line, name + " is " + kind_name(k) + " where " +
                                   std::string(gp_read::field_names[form_field_]) + " is " +
                                   (typed_ ? "a number" : "a string") +
                                   "; allowed: every number as a JSON number (CelesTrak) or "
                                   "every one as a string (Space-Track), not mixed");
    }
    values_[f].assign(text.data(), text.size());
    s_.value[f] = values_[f];
    s_.line[f] = line;
    return true;
  }
};

}  // namespace detail::gp_json

/// The element sets of a JSON text (CelesTrak's or Space-Track's; an array of objects or one
/// object), appended to `out`; `file` names the text in messages.
bool read_gp_json(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                  std::string& why) {
  using detail::gp_json::tracking_iterator;
  if (!detail::gp_read::no_nul_byte(text, file, "JSON text (RFC 8259 has none)", why)) return false;
  // One object per '{' at most: a reservation, not a count.
  out.reserve(out.size() + std::size_t(std::count(text.begin(), text.end(), '{')));
  detail::gp_json::reader sax(text, file, out, why);
  const tracking_iterator first{text.data(), &sax.last_read};
  const tracking_iterator last{text.data() + text.size(), &sax.last_read};
  // Strict: nothing but white space after the value; a UTF-8 byte-order mark first is skipped.
  if (!nlohmann::json::sax_parse(first, last, &sax, nlohmann::json::input_format_t::json, true)) {
    if (why.empty()) why = file + ": malformed JSON; allowed: an array of GP objects or one";
    return false;
  }
  return true;
}

}  // namespace dipole::io
