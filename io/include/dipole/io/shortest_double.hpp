#pragma once
// The shortest decimal that reads back as a given double, written exactly as the plain
// std::to_chars(first, last, double) writes it, in about three quarters of its time.
//
// The digits come from Schubfach (R. Giulietti, "The Schubfach way to render doubles", 2020):
// v's rounding interval, scaled by 10^-k so that its width lies in [1, 10), holds at most one
// multiple of 10 and at least one integer; that multiple, if any, is the shortest choice,
// otherwise the integer nearest v is (ties to even). Each scaled bound is computed from a
// 126-bit power of ten (shortest_double_table.hpp) and rounded to odd, which keeps every
// comparison with an even integer exact (section 9). The product is exact and the power of ten
// too large by under 2^-125 of itself, so a scaled value (< 2^59) is off by under 2^-66; the one
// case that bound cannot settle, a value within 2^-64 of an integer but not one, is passed to
// std::to_chars. The layout (fixed or scientific, whichever is shorter, fixed on a tie; at least
// two exponent digits) is [charconv.to.chars]'s.

#include <charconv>
#include <cstdint>
#include <cstring>

namespace dipole::io {

namespace detail {

/// x = m 2^a 5^b is an integer (m > 0).
bool is_integer_scaled(std::uint64_t m, int a, int b) noexcept;

inline constexpr char digit_pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// Writes the 8 decimal digits of x < 10^8 at out, two at a time from x / 10^6 in 16.48 fixed
/// point: 281474977 = ceil(2^48 / 10^6) makes it too large, by under 10^8 0.29 units of 2^-48,
/// about 1.03e-7, and each step's times 100 keeps the digits it cuts off exact while it scales
/// that excess by 100: after three steps it is under 0.11 of the last digit, so no digit moves
/// (every x is checked by the tests).
void write_8_digits(char* out, std::uint32_t x) noexcept;

inline constexpr std::uint64_t powers_of_10[18] = {1,
                                                   10,
                                                   100,
                                                   1000,
                                                   10000,
                                                   100000,
                                                   1000000,
                                                   10000000,
                                                   100000000,
                                                   1000000000,
                                                   10000000000,
                                                   100000000000,
                                                   1000000000000,
                                                   10000000000000,
                                                   100000000000000,
                                                   1000000000000000,
                                                   10000000000000000,
                                                   100000000000000000};

/// The number of decimal digits of 0 < d < 10^17: from its bit length b, floor(b 1233 / 4096)
/// is floor(b log10 2) for every b <= 57 (1233 / 4096 is below log10 2 by 4.6e-6, and the
/// nearest b log10 2 comes to an integer from above is 0.0103, at b = 10), the count or one
/// less; one comparison settles it.
int decimal_length(std::uint64_t d) noexcept;

/// Writes the digits of 0 < d < 10^17 ending at `end`, from the last one back.
void write_digits_backward(char* end, std::uint64_t d) noexcept;

/// Writes the digits of 10^15 <= d < 10^17 ending at `end`, without a loop; writes end[-17]
/// too ('0' for 16 digits), which the caller overwrites after.
void write_16_or_17_digits(char* end, std::uint64_t d) noexcept;

/// Writes the n = decimal_length(d) digits of d ending at `end`; the 16 or 17 most doubles need
/// without a loop, and for 16 a '0' at end[-17] too, which the caller overwrites after.
void write_digits_ending_at(char* end, std::uint64_t d, int n) noexcept;

#ifdef __SIZEOF_INT128__
__extension__ using u128 = unsigned __int128;

/// A 192-bit integer: its top 128 bits and its bottom 64.
struct u192 {
  u128 high;
  std::uint64_t low;
};

inline u192 add(u192 a, u192 b) noexcept {
  const std::uint64_t low = a.low + b.low;
  return {a.high + b.high + (low < a.low), low};
}

inline u192 subtract(u192 a, u192 b) noexcept {
  return {a.high - b.high - (a.low < b.low), a.low - b.low};
}

/// g cp exactly, for g <= 2^126 and cp < 2^61.
inline u192 multiply(u128 g, std::uint64_t cp) noexcept {
  const u128 low = u128(std::uint64_t(g)) * cp;
  return {u128(std::uint64_t(g >> 64)) * cp + (low >> 64), std::uint64_t(low)};
}

/// g 2^s exactly, for g <= 2^126 and 1 <= s <= 63.
inline u192 shift_left(u128 g, int s) noexcept { return {g >> (64 - s), std::uint64_t(g) << s}; }

/// The top 128 bits of a 192-bit integer, read as a scaled value rounded to odd:
/// floor(P / 2^128), with its lowest bit set when bits 64..127 are not all zero. Bits 0..63
/// are never read: the error, under 2^62 of their units, cannot reach bit 64 but by a carry.
/// `looks_integer`: bits 64..127 are zero, which is exact for an integer and wrong for a value
/// within 2^-64 above one or, with that carry, 2^-66 below one (the caller checks both).
inline std::uint64_t round_to_odd(u128 high, bool& looks_integer) noexcept {
  looks_integer = std::uint64_t(high) == 0;
  return std::uint64_t(high >> 64) | std::uint64_t(!looks_integer);
}

/// The shortest decimal d 10^e in the rounding interval of c 2^q (c > 0), nearest to it on a
/// tie of length; false if the arithmetic could not settle it.
bool shortest_decimal(std::uint64_t c, int q, bool wide_below, std::uint64_t& d, int& e) noexcept;
#endif  // __SIZEOF_INT128__

}  // namespace detail

/// The most format_shortest writes: "-2.2250738585072014e-308".
inline constexpr std::size_t format_shortest_max_chars = 24;

/// Writes v at `out` exactly as std::to_chars(out, out + 24, v) does (the shortest decimal
/// that reads back as v, fixed or scientific, whichever is shorter); `out` has room for
/// format_shortest_max_chars. Returns the end of what it wrote.
char* format_shortest(char* out, double v) noexcept;

}  // namespace dipole::io
