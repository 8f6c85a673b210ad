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

#include "dipole/io/shortest_double_table.hpp"

namespace dipole::io {

namespace detail {

/// x = m 2^a 5^b is an integer (m > 0).
inline bool is_integer_scaled(std::uint64_t m, int a, int b) noexcept {
  if (a < 0 && (a <= -64 || (m & ((std::uint64_t(1) << -a) - 1)) != 0)) return false;
  if (b >= 0) return true;
  if (b < -27) return false;  // 5^28 > 2^64 > m
  std::uint64_t p = 1;
  for (int i = 0; i < -b; ++i) p *= 5;
  return m % p == 0;
}

inline constexpr char digit_pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// Writes the 8 decimal digits of x < 10^8 at out, two at a time from x / 10^6 in 16.48 fixed
/// point: 281474977 = ceil(2^48 / 10^6) makes it too large, by under 10^8 0.29 units of 2^-48,
/// about 1.03e-7, and each step's times 100 keeps the digits it cuts off exact while it scales
/// that excess by 100: after three steps it is under 0.11 of the last digit, so no digit moves
/// (every x is checked by the tests).
inline void write_8_digits(char* out, std::uint32_t x) noexcept {
  constexpr std::uint64_t fraction = (std::uint64_t(1) << 48) - 1;
  std::uint64_t t = std::uint64_t(x) * 281474977;
  std::memcpy(out, digit_pairs + 2 * (t >> 48), 2);
  t = (t & fraction) * 100;
  std::memcpy(out + 2, digit_pairs + 2 * (t >> 48), 2);
  t = (t & fraction) * 100;
  std::memcpy(out + 4, digit_pairs + 2 * (t >> 48), 2);
  t = (t & fraction) * 100;
  std::memcpy(out + 6, digit_pairs + 2 * (t >> 48), 2);
}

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
inline int decimal_length(std::uint64_t d) noexcept {
#if defined(__GNUC__)
  const int bits = 64 - __builtin_clzll(d);
#else
  int bits = 0;
  for (std::uint64_t x = d; x; x >>= 1) ++bits;
#endif
  const int guess = (bits * 1233) >> 12;
  return guess + int(d >= powers_of_10[guess]);
}

/// Writes the digits of 0 < d < 10^17 ending at `end`, from the last one back.
inline void write_digits_backward(char* end, std::uint64_t d) noexcept {
  while (d >= 100000000) {
    end -= 8;
    write_8_digits(end, std::uint32_t(d % 100000000));
    d /= 100000000;
  }
  auto x = std::uint32_t(d);
  while (x >= 100) {
    end -= 2;
    std::memcpy(end, digit_pairs + 2 * (x % 100), 2);
    x /= 100;
  }
  if (x >= 10)
    std::memcpy(end - 2, digit_pairs + 2 * x, 2);
  else
    end[-1] = char('0' + x);
}

/// Writes the digits of 10^15 <= d < 10^17 ending at `end`, without a loop; writes end[-17]
/// too ('0' for 16 digits), which the caller overwrites after.
inline void write_16_or_17_digits(char* end, std::uint64_t d) noexcept {
  const std::uint64_t high = d / 100000000;
  write_8_digits(end - 8, std::uint32_t(d % 100000000));
  write_8_digits(end - 16, std::uint32_t(high % 100000000));
  end[-17] = char('0' + high / 100000000);
}

/// Writes the n = decimal_length(d) digits of d ending at `end`; the 16 or 17 most doubles need
/// without a loop, and for 16 a '0' at end[-17] too, which the caller overwrites after.
inline void write_digits_ending_at(char* end, std::uint64_t d, int n) noexcept {
  if (n >= 16)
    write_16_or_17_digits(end, d);
  else
    write_digits_backward(end, d);
}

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
inline bool shortest_decimal(std::uint64_t c, int q, bool wide_below, std::uint64_t& d,
                             int& e) noexcept {
  const std::uint64_t open = c & 1;  // round half to even: an odd c's bounds round away
  const std::uint64_t cb = c << 2, cbr = cb + 2, cbl = wide_below ? cb - 2 : cb - 1;
  // k = floor(log10 of the interval's width 2^q, or 3/4 2^q below a power of two); the
  // formulas are checked over every q by scripts/gen_shortest_table.py.
  const int k = wide_below ? (q * 315653) >> 20 : (q * 315653 - 131237) >> 20;
  const int h = q + ((-k * 1741647) >> 19) + 3;  // 3 .. 6
  const std::uint64_t* g_halves = shortest_pow10[-k - shortest_pow10_e_min];
  const u128 g = u128(g_halves[0]) << 64 | g_halves[1];
  // Scaled by 4: vb = 4 v 10^-k = cb 2^(q-k) 5^-k, and likewise the bounds. One product:
  // g (cb +- 2) 2^h = g cb 2^h +- g 2^(h+1), exactly (and g 2^h for the narrow lower bound).
  const u192 at_v = multiply(g, cb << h);
  const u192 step = shift_left(g, h + 1);
  const u192 half_step = shift_left(g, h);
  const u192 at_lower = subtract(at_v, wide_below ? step : half_step);
  const u192 at_upper = add(at_v, step);
  bool vb_integer, vbl_integer, vbr_integer;
  const std::uint64_t vb = round_to_odd(at_v.high, vb_integer);
  const std::uint64_t vbl = round_to_odd(at_lower.high, vbl_integer);
  const std::uint64_t vbr = round_to_odd(at_upper.high, vbr_integer);
  if ((vb_integer && !is_integer_scaled(cb, q - k, -k)) ||
      (vbl_integer && !is_integer_scaled(cbl, q - k, -k)) ||
      (vbr_integer && !is_integer_scaled(cbr, q - k, -k)))
    return false;
  // At most one multiple of 10 lies in the interval (its width is below 10); if none, the
  // nearest of s = floor and t = s + 1 that lies in it (one does), the even one on a tie (vb
  // against 4 s + 2, the midpoint). Selected without branches: which way they go is data.
  const std::uint64_t s = vb >> 2, t = s + 1;
  const std::uint64_t s_tenths = s / 10, below10 = s_tenths * 10, above10 = below10 + 10;
  const bool below10_in = vbl + open <= below10 << 2;
  const bool above10_in = (above10 << 2) + open <= vbr;
  const bool s_in = vbl + open <= s << 2;
  const bool t_in = (t << 2) + open <= vbr;
  const std::uint64_t mid = (s + t) << 1;
  const bool s_nearer = vb < mid || (vb == mid && (s & 1) == 0);
  const std::uint64_t nearest = s_in && (!t_in || s_nearer) ? s : t;
  const bool tenfold = below10_in != above10_in;  // then d is given in tens, one digit fewer
  d = tenfold ? s_tenths + std::uint64_t(above10_in) : nearest;
  e = k + int(tenfold);
  return true;
}
#endif  // __SIZEOF_INT128__

}  // namespace detail

/// The most format_shortest writes: "-2.2250738585072014e-308".
inline constexpr std::size_t format_shortest_max_chars = 24;

/// Writes v at `out` exactly as std::to_chars(out, out + 24, v) does (the shortest decimal
/// that reads back as v, fixed or scientific, whichever is shorter); `out` has room for
/// format_shortest_max_chars. Returns the end of what it wrote.
inline char* format_shortest(char* out, double v) noexcept {
#ifndef __SIZEOF_INT128__  // no 128-bit products: the library's own, the same bytes
  return std::to_chars(out, out + format_shortest_max_chars, v).ptr;
#else
  char* const limit = out + format_shortest_max_chars;  // the caller's room, before any sign
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  const std::uint64_t fraction = bits & ((std::uint64_t(1) << 52) - 1);
  const int biased = int((bits >> 52) & 0x7ff);
  if (biased == 0x7ff) return std::to_chars(out, limit, v).ptr;
  if (bits >> 63) *out++ = '-';
  if (biased == 0 && fraction == 0) {
    *out++ = '0';
    return out;
  }
  // v = c 2^q; below a power of two (c = 2^52, not the smallest normal) the interval is narrower.
  const std::uint64_t c = biased ? fraction | (std::uint64_t(1) << 52) : fraction;
  const int q = biased ? biased - 1075 : -1074;
  std::uint64_t d;
  int e;
  if (!detail::shortest_decimal(c, q, fraction != 0 || biased <= 1, d, e))
    return std::to_chars(out, limit, bits >> 63 ? -v : v).ptr;
  if (d % 10 == 0) {  // rare but for short decimals: strip the zeros, the longest runs first
    while (d % 100000000 == 0) d /= 100000000, e += 8;
    if (d % 10000 == 0) d /= 10000, e += 4;
    if (d % 100 == 0) d /= 100, e += 2;
    if (d % 10 == 0) d /= 10, e += 1;
  }

  // The digits are written straight to their places (variable-length copies cost more than
  // the digits); a point, when there is one, is made room for by moving the digits before it.
  const int n = detail::decimal_length(d);
  const int x = n - 1 + e;  // the scientific exponent
  const int scientific_chars = n + (n > 1) + 2 + (x >= 100 || x <= -100 ? 3 : 2);
  const int fixed_chars = e >= 0 ? n + e : x >= 0 ? n + 1 : n + 1 - x;
  if (fixed_chars <= scientific_chars) {
    // An integer of 2^53 or more: std::to_chars writes its exact digits in fixed form, not
    // the shortest ones padded with zeros.
    if (e > 0 && q > 0) return std::to_chars(out, limit, bits >> 63 ? -v : v).ptr;
    if (e >= 0) {  // ddd000: nothing before the digits to overwrite, so never a 17th place
      detail::write_digits_backward(out + n, d);
      for (int i = 0; i < e; ++i) out[n + i] = '0';
      return out + n + e;
    }
    if (x >= 0) {  // dd.ddd
      detail::write_digits_ending_at(out + n + 1, d, n);
      for (int i = 0; i <= x; ++i) out[i] = out[i + 1];
      out[x + 1] = '.';
      return out + n + 1;
    }
    detail::write_digits_ending_at(out + n + 1 - x, d, n);  // 0.000ddd
    out[0] = '0';
    out[1] = '.';
    for (int i = 2; i < 1 - x; ++i) out[i] = '0';
    return out + n + 1 - x;
  }
  detail::write_digits_ending_at(out + 1 + n, d, n);  // d.ddde+xx
  out[0] = out[1];
  if (n > 1) {
    out[1] = '.';
    out += n + 1;
  } else {
    out += 1;
  }
  *out++ = 'e';
  *out++ = x < 0 ? '-' : '+';
  const int ax = x < 0 ? -x : x;
  if (ax >= 100) {
    *out++ = char('0' + ax / 100);
    std::memcpy(out, detail::digit_pairs + 2 * (ax % 100), 2);
  } else {
    std::memcpy(out, detail::digit_pairs + 2 * ax, 2);
  }
  return out + 2;
#endif
}

}  // namespace dipole::io
