// The definitions of shortest_double.hpp's functions, compiled once into dipole::io.
#include "dipole/io/shortest_double.hpp"

#include "dipole/io/shortest_double_table.hpp"

namespace dipole::io {

namespace detail {

bool is_integer_scaled(std::uint64_t m, int a, int b) noexcept {
  if (a < 0 && (a <= -64 || (m & ((std::uint64_t(1) << -a) - 1)) != 0)) return false;
  if (b >= 0) return true;
  if (b < -27) return false;  // 5^28 > 2^64 > m
  std::uint64_t p = 1;
  for (int i = 0; i < -b; ++i) p *= 5;
  return m % p == 0;
}

void write_8_digits(char* out, std::uint32_t x) noexcept {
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

int decimal_length(std::uint64_t d) noexcept {
#if defined(__GNUC__)
  const int bits = 64 - __builtin_clzll(d);
#else
  int bits = 0;
  for (std::uint64_t x = d; x; x >>= 1) ++bits;
#endif
  const int guess = (bits * 1233) >> 12;
  return guess + int(d >= powers_of_10[guess]);
}

void write_digits_backward(char* end, std::uint64_t d) noexcept {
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

void write_16_or_17_digits(char* end, std::uint64_t d) noexcept {
  const std::uint64_t high = d / 100000000;
  write_8_digits(end - 8, std::uint32_t(d % 100000000));
  write_8_digits(end - 16, std::uint32_t(high % 100000000));
  end[-17] = char('0' + high / 100000000);
}

void write_digits_ending_at(char* end, std::uint64_t d, int n) noexcept {
  if (n >= 16)
    write_16_or_17_digits(end, d);
  else
    write_digits_backward(end, d);
}

bool shortest_decimal(std::uint64_t c, int q, bool wide_below, std::uint64_t& d, int& e) noexcept {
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

}  // namespace detail

}  // namespace dipole::io

namespace dipole::io {

char* format_shortest(char* out, double v) noexcept {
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
