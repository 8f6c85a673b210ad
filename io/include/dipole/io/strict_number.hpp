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
bool parse_finite_double(std::string_view text, double& out) noexcept;

/// Parses all of `text` as a decimal integer (optional '-', digits only).
bool parse_integer(std::string_view text, std::int64_t& out) noexcept;

/// `text` for a one-line message: control and non-ASCII bytes escaped as \xNN, and at most
/// 40 bytes shown, so that no input can break the message's single line.
std::string printable(std::string_view text);

/// Shortest round-trip text of a double, for messages.
std::string shortest(double v);

}  // namespace dipole::io
