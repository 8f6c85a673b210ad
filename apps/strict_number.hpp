#pragma once
// Strict parsing of command-line numbers: the whole token, finite, in a stated range.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

namespace dipole::app {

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

/// Shortest round-trip text of a double, for messages.
inline std::string shortest(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace dipole::app
