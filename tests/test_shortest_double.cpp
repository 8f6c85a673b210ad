// dipole/io/shortest_double.hpp: format_shortest writes every double byte for byte as the plain
// std::to_chars(first, last, double) of libstdc++ does (the oracle: an independent, Ryu-based
// implementation): the same shortest round-trip digits, the same choice of fixed or scientific
// form (the shorter, fixed on a tie), the same spelling of zeros, infinities and NaNs. And what
// it writes reads back (strtod) to the same bits, within its 24 characters.
//
// The values are the ones a shortest-digit algorithm gets wrong: the power-of-two boundaries
// (the asymmetric rounding interval), powers of ten and their neighbours, the subnormals, every
// binade of the exponent range (every row of a power-of-ten table), the fixed/scientific switch
// for every digit count, exact ties between two shortest candidates, and seeded random samples,
// uniform over the bit patterns and over the ranges the apps print. A few hundred thousand
// values in all, for the sanitizer build. bench/check_shortest.cpp runs the same comparison
// over 10^9 random patterns and every float.
#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>

#include "dipole/io/shortest_double.hpp"
#include "support/catch.hpp"

namespace {

double from_bits(std::uint64_t b) noexcept {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

std::uint64_t to_bits(double v) noexcept {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

std::string hex_bits(double v) {
  char s[24];
  std::snprintf(s, sizeof s, "0x%016llx", static_cast<unsigned long long>(to_bits(v)));
  return s;
}

constexpr std::uint64_t sign_bit = std::uint64_t(1) << 63;
constexpr std::uint64_t exponent_bits = std::uint64_t(0x7ff) << 52;
constexpr std::uint64_t significand_bits = (std::uint64_t(1) << 52) - 1;
constexpr std::size_t max_chars = 24;  // the formatter's contract (csv_writer's max_number_chars)
constexpr char sentinel = '\x7f';      // never part of a formatted number

// A formatter with format_shortest's signature, so that the comparison itself can be tested
// against a formatter known to differ.
using formatter = char* (*)(char*, double) noexcept;

// Compares `format` with std::to_chars over many values; keeps counts and reports the first
// few mismatches with the double's bits, so that a failure names the value to reproduce it.
class shortest_check {
 public:
  explicit shortest_check(formatter format = &dipole::io::format_shortest, bool report = true)
      : format_(format), report_(report) {}

  void operator()(double v) {
    ++checked_;
    char oracle[64];
    const auto r = std::to_chars(oracle, oracle + sizeof oracle, v);
    const std::string want(oracle, r.ptr);
    char ours[64];
    std::memset(ours, sentinel, sizeof ours);
    char* const end = format_(ours, v);
    const std::ptrdiff_t n = end - ours;
    const bool in_contract = n > 0 && n <= std::ptrdiff_t(max_chars);
    const std::string got = in_contract ? std::string(ours, end) : std::string();
    bool untouched = true;  // nothing written past the 24 characters the caller reserved
    for (std::size_t i = max_chars; i < sizeof ours; ++i)
      untouched = untouched && ours[i] == sentinel;
    bool reads_back = true;
    if (in_contract && std::isfinite(v)) {
      const std::string text(ours, end);
      reads_back = to_bits(std::strtod(text.c_str(), nullptr)) == to_bits(v);
    }
    if (got == want && untouched && reads_back) return;
    ++mismatches_;
    if (!report_ || mismatches_ > reported_max) return;
    INFO("double bits " << hex_bits(v) << ": std::to_chars \"" << want << "\", format_shortest \""
                        << (in_contract ? got : "<length " + std::to_string(n) + ">") << "\"");
    CHECK(got == want);
    CHECK(untouched);
    CHECK(reads_back);
  }
  // v, -v, and the `k` doubles on either side of v (those that are finite, same sign).
  void around(double v, int k) {
    (*this)(v);
    (*this)(-v);
    const std::uint64_t b = to_bits(v);
    for (std::uint64_t i = 1; i <= std::uint64_t(k); ++i) {
      if ((b & ~sign_bit) >= i) (*this)(from_bits(b - i));
      if (((b + i) & exponent_bits) != exponent_bits) (*this)(from_bits(b + i));
    }
  }

  std::size_t checked() const noexcept { return checked_; }
  std::size_t mismatches() const noexcept { return mismatches_; }

 private:
  static constexpr std::size_t reported_max = 10;
  formatter format_;
  bool report_;
  std::size_t checked_ = 0;
  std::size_t mismatches_ = 0;
};

// The double strtod makes of `digits` (a digit string) as d.ddd...e`exp10`.
double parse_decimal(const std::string& digits, int exp10) {
  std::string s = digits.substr(0, 1);
  if (digits.size() > 1) s += "." + digits.substr(1);
  s += "e" + std::to_string(exp10);
  return std::strtod(s.c_str(), nullptr);
}

// `n` random decimal digits, the first and the last non-zero (so the string has n significant
// digits).
std::string random_digits(std::mt19937_64& rng, int n) {
  std::uniform_int_distribution<int> digit(0, 9), nonzero(1, 9);
  std::string s;
  for (int i = 0; i < n; ++i) {
    const bool end = i == 0 || i == n - 1;
    s += char('0' + (end ? nonzero(rng) : digit(rng)));
  }
  return s;
}

// A formatter that is not shortest: 17 significant digits always (a correct round trip, the
// wrong digits), to prove the comparison sees a difference.
char* seventeen_digits(char* out, double v) noexcept {
  return out + std::snprintf(out, max_chars + 1, "%.17g", v);
}

}  // namespace

TEST_CASE("shortest_double: the comparison catches a formatter that is not the shortest",
          "[shortest_double]") {
  shortest_check wrong(&seventeen_digits, false);  // counts only: its mismatch is expected
  wrong(0.1);                                      // "0.10000000000000001" against "0.1"
  wrong(1.0);                                      // "1" in both
  CHECK(wrong.checked() == 2);
  CHECK(wrong.mismatches() == 1);
}

TEST_CASE("shortest_double: zeros, infinities, NaNs and the ends of the range",
          "[shortest_double]") {
  shortest_check check;
  const double inf = std::numeric_limits<double>::infinity();
  for (double v : {0.0, -0.0, inf, -inf}) check(v);
  // Quiet NaNs of both signs, signalling bit patterns (quiet bit clear), and payloads.
  for (std::uint64_t nan : {std::uint64_t(0x7ff8000000000000), std::uint64_t(0x7ff0000000000001),
                            std::uint64_t(0x7ff4000000000000), std::uint64_t(0x7fffffffffffffff),
                            std::uint64_t(0x7ff8000000000001), std::uint64_t(0x7ffc0000deadbeef),
                            std::uint64_t(0x7ff7ffffffffffff), std::uint64_t(0x7ff0000000000100)}) {
    check(from_bits(nan));
    check(from_bits(nan | sign_bit));
  }
  check(std::numeric_limits<double>::quiet_NaN());
  check(-std::numeric_limits<double>::quiet_NaN());
  check(std::numeric_limits<double>::signaling_NaN());
  // Subnormals: the smallest few, the largest, the boundary with the normals, the top.
  check.around(std::numeric_limits<double>::denorm_min(), 3);
  check.around(from_bits(significand_bits), 3);  // the largest subnormal
  check.around(DBL_MIN, 3);
  check.around(DBL_MAX, 3);
  check.around(std::nextafter(DBL_MAX, 0.0), 1);
  for (double v : {DBL_EPSILON, 1.0, 0.5, 2.0}) check.around(v, 3);
  CHECK(check.checked() > 60);
  CHECK(check.mismatches() == 0);
}

TEST_CASE("shortest_double: every power of two and its neighbours", "[shortest_double]") {
  // At significand 2^52 the interval that rounds to v is asymmetric (the gap below is half the
  // gap above): the classic place for a shortest-digit algorithm to be wrong.
  shortest_check check;
  for (int e = -1074; e <= 1023; ++e) check.around(std::ldexp(1.0, e), 2);
  // And the values just above the normal/subnormal boundary, 2^-1022 (1 + k 2^-52).
  for (std::uint64_t k = 0; k < 2000; ++k) check(from_bits((std::uint64_t(1) << 52) + k));
  // v, -v and 2 on either side of each, but nothing below 0 next to 2^-1074 (just 0 itself).
  CHECK(check.checked() == 2098 * 6 - 1 + 2000);
  CHECK(check.mismatches() == 0);
}

TEST_CASE("shortest_double: powers of ten, integers, 2^53 and 10^k +- 1", "[shortest_double]") {
  shortest_check check;
  // Every power of ten strtod can make, 1e-323 .. 1e308, and 3 doubles on either side.
  for (int k = -323; k <= 308; ++k)
    check.around(std::strtod(("1e" + std::to_string(k)).c_str(), nullptr), 3);
  for (int i = 0; i <= 100000; ++i) check(double(i));
  // 2^53: the last integers a double holds exactly; 2^53 + 1 (9007199254740993) rounds to even.
  const double two53 = 9007199254740992.0;
  for (int k = -1000; k <= 1000; ++k) check(two53 + double(k));
  for (std::uint64_t k = 0; k < 1000; ++k) check(double((std::uint64_t(1) << 53) + 2 * k + 1));
  double p = 1.0;
  for (int k = 0; k <= 22; ++k, p *= 10.0) {  // 10^k exact up to 1e22
    check.around(p - 1.0, 1);
    check.around(p + 1.0, 1);
  }
  CHECK(check.mismatches() == 0);
}

TEST_CASE("shortest_double: the fixed/scientific switch, every digit count", "[shortest_double]") {
  // The plain to_chars writes the shorter of the fixed and the scientific form, fixed when they
  // are as long: which depends on the number of digits n and the decimal exponent. For each n in
  // 1..17 and each exponent across both switches (small numbers, 0.0001 / 1e-05, and large ones,
  // from 1e+05 for one digit to about 1e+21 for seventeen, 123456789012345680000), digit
  // patterns and their neighbours in the last bit.
  std::mt19937_64 rng(0x5eed0001);
  shortest_check check;
  std::size_t fixed = 0, scientific = 0;
  for (int n = 1; n <= 17; ++n) {
    std::string patterns[] = {std::string(std::size_t(n), '9'),
                              std::string("12345678901234567").substr(0, std::size_t(n)),
                              "1" + std::string(std::size_t(n - 1), '0'),
                              random_digits(rng, n),
                              random_digits(rng, n),
                              random_digits(rng, n)};
    if (n >= 2) patterns[2].back() = '1';
    for (int x = -40; x <= 40; ++x) {
      for (const std::string& digits : patterns) {
        const double v = parse_decimal(digits, x);
        check.around(v, 1);
        char s[64];
        const auto r = std::to_chars(s, s + sizeof s, v);
        (std::memchr(s, 'e', std::size_t(r.ptr - s)) ? scientific : fixed) += 1;
      }
    }
  }
  // Both forms were written for the patterns, so the switch was crossed.
  CHECK(fixed > 1000);
  CHECK(scientific > 1000);
  CHECK(check.mismatches() == 0);
}

TEST_CASE("shortest_double: every binade, and 15, 16 and 17 significant digits",
          "[shortest_double]") {
  std::mt19937_64 rng(0x5eed0002);
  shortest_check check;
  // Every biased exponent (every row of a power-of-ten table): random significands, the
  // smallest and the largest.
  for (std::uint64_t e = 0; e < 2047; ++e) {
    check(from_bits(e << 52 | 1));
    check(from_bits(e << 52 | significand_bits));
    for (int i = 0; i < 12; ++i) check(from_bits(e << 52 | (rng() & significand_bits)));
  }
  // Decimal strings of 15, 16 and 17 digits over the whole exponent range: a 15-digit decimal
  // always round-trips, 17 digits are what some doubles need.
  std::uniform_int_distribution<int> exp10(-307, 308);
  for (int n = 15; n <= 17; ++n)
    for (int i = 0; i < 4000; ++i) check(parse_decimal(random_digits(rng, n), exp10(rng)));
  CHECK(check.checked() == 2047 * 14 + 3 * 4000);
  CHECK(check.mismatches() == 0);
}

TEST_CASE("shortest_double: exact ties between two shortest candidates", "[shortest_double]") {
  // A double v = o 2^(q-1), o odd, is exactly halfway between two decimals of step 10^q (its
  // last decimal digit is a 5 at 10^(q-1)). When that step is at most v's ulp 2^e, both are
  // within v's rounding interval, and when no shorter decimal is, the digits must be chosen by
  // round-half-even. Such doubles exist for ulps 2^-76 .. 2^-2 (v from about 2^-24 to 2^51),
  // e.g. 2^50 + 0.25 (ulp 0.25), written 1125899906842624.2, not ...624.3.
  std::mt19937_64 rng(0x5eed0003);
  shortest_check check;
  // 2^50 + 0.25 and + 0.75 (ulp 1/4; ...624.2 and ...624.8), 2^49 + 0.25 (ulp 1/8; ...312.2).
  for (double v : {1125899906842624.25, 1125899906842624.75, 562949953421312.25}) check(v);
  std::size_t ties = 0;
  for (int e = -76; e <= -2; ++e) {
    // Only the steps near the shortest length: 10^q just below the ulp, as the ulp allows.
    const int q_top = int(std::floor(double(e) * std::log10(2.0)));  // 10^q_top < 2^e
    for (int q = std::max(e + 1, q_top - 2); q <= std::min(e + 53, q_top); ++q) {
      // o in [2^(e+53-q), 2^(e+54-q)): v in the binade [2^(e+52), 2^(e+53)) of ulp 2^e.
      const int bits = e + 53 - q;
      for (int i = 0; i < 100; ++i) {
        const std::uint64_t low = std::uint64_t(1) << bits;
        const std::uint64_t o = (low | (rng() & (low - 1))) | 1;
        const double v = std::ldexp(double(o), q - 1);
        check(v);
        check(-v);
        // Is it a tie at the shortest length? glibc's printf writes v's exact decimal value: the
        // digit after the oracle's last one is 5, and nothing follows it.
        char shortest[64];
        const auto r =
            std::to_chars(shortest, shortest + sizeof shortest, v, std::chars_format::scientific);
        const std::string sci(shortest, r.ptr);
        const std::size_t digits = sci.find('e') - (sci.find('.') == std::string::npos ? 0 : 1);
        char exact[160];  // v's exact value has at most 16 + 77 significant digits
        std::snprintf(exact, sizeof exact, "%.*e", 120, v);
        std::string mantissa(exact, std::strchr(exact, 'e'));
        mantissa.erase(1, 1);  // the point
        const std::size_t last = mantissa.find_last_not_of('0');
        if (last == digits && mantissa[last] == '5') ++ties;
      }
    }
  }
  // Half-way cases were among them (the oracle's shortest length was the tie's).
  CHECK(ties > 1000);
  CHECK(check.mismatches() == 0);
}

TEST_CASE("shortest_double: seeded random bit patterns", "[shortest_double]") {
  std::mt19937_64 rng(0x5eed0004);
  shortest_check check;
  for (int i = 0; i < 200000; ++i) check(from_bits(rng()));
  CHECK(check.checked() == 200000);
  CHECK(check.mismatches() == 0);
}

TEST_CASE("shortest_double: random values in the ranges the apps print", "[shortest_double]") {
  std::mt19937_64 rng(0x5eed0005);
  shortest_check check;
  std::uniform_real_distribution<double> log_tesla(-9.0, -3.0), component(-1.0, 1.0);
  std::uniform_int_distribution<std::int64_t> tenth(0, 100000000);
  for (int i = 0; i < 10000; ++i) {
    const double b = std::pow(10.0, log_tesla(rng));  // field components, 1 nT .. 1 mT
    check((rng() & 1) ? b : -b);
    // Unit-vector components, as the apps compute them: a vector over its norm.
    const double x = component(rng), y = component(rng), z = component(rng);
    const double norm = std::sqrt(x * x + y * y + z * z);
    check(x / norm);
    check(y / norm);
    check(z / norm);
    check(double(tenth(rng)) * 0.1);  // times 0 .. 1e7 s in 0.1 s steps
  }
  CHECK(check.checked() == 50000);
  CHECK(check.mismatches() == 0);
}
