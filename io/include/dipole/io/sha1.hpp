#pragma once
// SHA-1 (FIPS 180-4, section 6.1), for the hash line of the IETF leap-seconds.list
// (leap_second_reader.hpp), which names its data by their SHA-1. Not for security.
#include <array>
#include <cstdint>
#include <string_view>

namespace dipole::io {

/// The SHA-1 digest of `text`, as five 32-bit words (H0..H4, FIPS 180-4 section 6.1.2).
std::array<std::uint32_t, 5> sha1(std::string_view text);

}  // namespace dipole::io
