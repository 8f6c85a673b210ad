#pragma once
// Strict parsing of command-line numbers: the whole token, finite, in a stated range.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

namespace dipole::io {

/// Parses all of `text` as a finite double. Rejects empty text, a leading '+' or space,
/// trailing characters, "nan", "inf" and values that overflow.
inline bool parse_finite_double(std::string_view text, double& out) noexcept {
  if (text.empty()) return false;
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

/// Parses all of `text` as a decimal integer (optional '-', digits only).
inline bool parse_integer(std::string_view text, std::int64_t& out) noexcept {
  if (text.empty()) return false;
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  out = v;
  return true;
}

/// `text` for a one-line message: control and non-ASCII bytes escaped as \xNN, and at most
/// 40 bytes shown, so that no input can break the message's single line.
inline std::string printable(std::string_view text) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  const std::size_t shown = text.size() > 40 ? 40 : text.size();
  for (std::size_t k = 0; k < shown; ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(char(c));
    } else {
      out += "\\x";
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  if (shown < text.size()) out += "...";
  return out;
}

/// Shortest round-trip text of a double, for messages.
inline std::string shortest(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace dipole::io
