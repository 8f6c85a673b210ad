// The pieces under dipole/io/shortest_double.hpp that its byte-for-byte comparison with std::to_chars
// (test_shortest_double) reaches only by sampling: the 8-digit writer, for every input; the
// digit count at every power of ten; and the exactness test that decides when the 128-bit
// arithmetic is passed over.
#include <cstdint>
#include <cstring>
#include <string>

#include "dipole/io/shortest_double.hpp"
#include "support/catch.hpp"

namespace detail = dipole::io::detail;

TEST_CASE("write_8_digits writes every x < 10^8 as its 8 decimal digits", "[shortest]") {
  // The reference is an odometer: "00000000" counted up one by one, carries by hand.
  char expected[8];
  std::memset(expected, '0', sizeof expected);
  char got[8];
  std::uint32_t first_wrong = 100000000;
  for (std::uint32_t x = 0; x < 100000000; ++x) {
    detail::write_8_digits(got, x);
    if (std::memcmp(got, expected, sizeof got) != 0) {
      first_wrong = x;
      break;
    }
    for (int i = 7; i >= 0 && ++expected[i] > '9'; --i) expected[i] = '0';
  }
  CAPTURE(std::string(got, sizeof got), std::string(expected, sizeof expected));
  CHECK(first_wrong == 100000000);
}

TEST_CASE("decimal_length and the 16-17 digit writer at every power of ten", "[shortest]") {
  std::uint64_t p = 1;
  for (int digits = 1; digits <= 17; ++digits, p *= 10) {
    // p = 10^(digits - 1) has `digits` digits; p - 1 one fewer.
    CHECK(detail::decimal_length(p) == digits);
    if (p > 1) CHECK(detail::decimal_length(p - 1) == digits - 1);
    CHECK(detail::decimal_length(p * 10 - 1) == digits);
  }
  for (const std::uint64_t d :
       {std::uint64_t(1000000000000000), std::uint64_t(1234567890123456),
        std::uint64_t(9999999999999999), std::uint64_t(10000000000000000),
        std::uint64_t(12345678901234567), std::uint64_t(99999999999999999)}) {
    char buf[17];
    detail::write_16_or_17_digits(buf + 17, d);
    const std::string want = std::to_string(d);
    CAPTURE(d);
    // 16 digits leave a '0' in the 17th place, which the caller overwrites.
    CHECK(std::string(buf + 17 - want.size(), want.size()) == want);
    if (want.size() == 16) CHECK(buf[0] == '0');
  }
}

TEST_CASE("is_integer_scaled: m 2^a 5^b is an integer exactly when it says", "[shortest]") {
  // m = 3 2^4 5^2 = 1200.
  CHECK(detail::is_integer_scaled(1200, -4, 0));
  CHECK_FALSE(detail::is_integer_scaled(1200, -5, 0));
  CHECK(detail::is_integer_scaled(1200, -4, -2));
  CHECK_FALSE(detail::is_integer_scaled(1200, -4, -3));
  CHECK_FALSE(detail::is_integer_scaled(1200, 3, -3));
  CHECK(detail::is_integer_scaled(1200, 7, 9));
  // 5^27 divides itself, and 5^27 < 2^63; any larger power of five exceeds every m.
  std::uint64_t p27 = 1;
  for (int i = 0; i < 27; ++i) p27 *= 5;
  CHECK(detail::is_integer_scaled(p27, 0, -27));
  CHECK_FALSE(detail::is_integer_scaled(p27 + 1, 0, -27));
  CHECK_FALSE(detail::is_integer_scaled(p27, 0, -28));
  // A shift of 64 or more is never taken: m < 2^64 has no 64 factors of two.
  CHECK_FALSE(detail::is_integer_scaled(std::uint64_t(1) << 63, -64, 0));
  CHECK(detail::is_integer_scaled(std::uint64_t(1) << 63, -63, 0));
}
