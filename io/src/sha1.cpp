// The definitions of sha1.hpp's functions, compiled once into dipole::io.
#include "dipole/io/sha1.hpp"

namespace dipole::io {

std::array<std::uint32_t, 5> sha1(std::string_view text) {
  std::array<std::uint32_t, 5> h = {0x67452301u, 0xEFCDAB89u, 0x98BADCFEu, 0x10325476u,
                                    0xC3D2E1F0u};
  auto rotl = [](std::uint32_t x, int n) { return (x << n) | (x >> (32 - n)); };
  auto block = [&](const unsigned char* p) {
    std::uint32_t w[80];
    for (int t = 0; t < 16; ++t)
      w[t] = std::uint32_t(p[4 * t]) << 24 | std::uint32_t(p[4 * t + 1]) << 16 |
             std::uint32_t(p[4 * t + 2]) << 8 | std::uint32_t(p[4 * t + 3]);
    for (int t = 16; t < 80; ++t) w[t] = rotl(w[t - 3] ^ w[t - 8] ^ w[t - 14] ^ w[t - 16], 1);
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4];
    for (int t = 0; t < 80; ++t) {
      const std::uint32_t f = t < 20   ? (b & c) | (~b & d)
                              : t < 40 ? b ^ c ^ d
                              : t < 60 ? (b & c) | (b & d) | (c & d)
                                       : b ^ c ^ d;
      const std::uint32_t k = t < 20   ? 0x5A827999u
                              : t < 40 ? 0x6ED9EBA1u
                              : t < 60 ? 0x8F1BBCDCu
                                       : 0xCA62C1D6u;
      const std::uint32_t temp = rotl(a, 5) + f + e + k + w[t];
      e = d, d = c, c = rotl(b, 30), b = a, a = temp;
    }
    h[0] += a, h[1] += b, h[2] += c, h[3] += d, h[4] += e;
  };
  const std::size_t n = text.size();
  std::size_t at = 0;
  for (; at + 64 <= n; at += 64) block(reinterpret_cast<const unsigned char*>(text.data() + at));
  // The padding (section 5.1.1): 0x80, zeros, the length in bits as 64-bit big-endian.
  unsigned char last[128] = {};
  const std::size_t rest = n % 64;  // = n - at, below 64
  for (std::size_t k = 0; k < rest; ++k) last[k] = static_cast<unsigned char>(text[at + k]);
  last[rest] = 0x80;
  const std::size_t total = rest + 1 + 8 <= 64 ? 64 : 128;
  const std::uint64_t bits = std::uint64_t(n) * 8;
  for (std::size_t k = 0; k < 8; ++k)
    last[total - 1 - k] = static_cast<unsigned char>(bits >> (8 * k));
  block(last);
  if (total == 128) block(last + 64);
  return h;
}

}  // namespace dipole::io
