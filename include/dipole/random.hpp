#pragma once
// Reproducible randomness: a counter-based generator (Philox4x32-10) and a standard normal
// transform built from exactly specified operations only, so that a seed gives the same bytes
// with every compiler, standard library and number of threads (docs/magnetometer.md,
// "Reproducible noise").
//
// Philox4x32-10: J. K. Salmon, M. A. Moraes, R. O. Dror, D. E. Shaw, "Parallel random numbers:
// as easy as 1, 2, 3", Proc. SC11 (2011), section 3.3: four 32-bit counter words, a 64-bit key,
// ten rounds of two 32x32 -> 64-bit multiplications with a key bumped by Weyl constants.
//
// The normal transform is Box-Muller (G. E. P. Box, M. E. Muller, Ann. Math. Stat. 29 (1958)
// 610): z = sqrt(-2 ln u1) cos(2 pi u2), keeping the cosine branch only, so that one counter
// gives one normal and the value of (seed, stream, index, lane) depends on nothing else.
// std::log and std::cos are not correctly rounded and differ between libms (glibc, musl,
// macOS, MSVC) in the last bit, so ln and cos(2 pi x) are evaluated here by fixed polynomials
// on an exactly reduced argument, with only integer operations, IEEE-754 +, -, *, /, sqrt and
// std::fma (each correctly rounded by IEEE 754-2008 and C99 7.12.13.1). Every product that
// feeds a sum is an explicit std::fma, so that a compiler's contraction of a*b+c into an FMA
// (-ffp-contract, the default of GCC on targets with FMA) cannot change a bit. Constants are
// hexadecimal literals (exact). The limit: double must be IEEE binary64 evaluated in its own
// precision (FLT_EVAL_METHOD == 0: every x86-64, AArch64, RISC-V, POWER build; not 32-bit x87
// code), in the default rounding mode. tests/data/random_golden.py re-implements all of this
// with Python integers and exactly emulated fma and gives the golden values tests/test_random.cpp
// checks.

#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>

namespace dipole {

static_assert(std::numeric_limits<double>::is_iec559, "dipole/random.hpp needs IEEE-754 double");

/// True where the transform's bytes are the same as everywhere else: double evaluated in double
/// (FLT_EVAL_METHOD == 0). False e.g. for 32-bit x87 code, where values stay valid normals but
/// may differ in the last bits from other platforms.
inline constexpr bool random_bytes_portable = (FLT_EVAL_METHOD == 0);

/// One Philox4x32 block: four 32-bit words.
using philox4x32_block = std::array<std::uint32_t, 4>;

/// Philox4x32-10 (Salmon et al. 2011, section 3.3) of `counter` under `key` (key[0], key[1]).
/// Round: (c0, c1, c2, c3) -> (hi(M1 c2) ^ c1 ^ k0, lo(M1 c2), hi(M0 c0) ^ c3 ^ k1, lo(M0 c0)),
/// with M0 = 0xD2511F53, M1 = 0xCD9E8D57; the key is bumped by (0x9E3779B9, 0xBB67AE85) before
/// rounds 2 to 10. Checked against the Random123 known-answer vectors (tests/test_random.cpp).
constexpr philox4x32_block philox4x32_10(philox4x32_block counter,
                                         std::array<std::uint32_t, 2> key) noexcept {
  constexpr std::uint64_t m0 = 0xD2511F53u, m1 = 0xCD9E8D57u;
  constexpr std::uint32_t w0 = 0x9E3779B9u, w1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      key[0] = static_cast<std::uint32_t>(key[0] + w0);
      key[1] = static_cast<std::uint32_t>(key[1] + w1);
    }
    const std::uint64_t p0 = m0 * counter[0];
    const std::uint64_t p1 = m1 * counter[2];
    counter = {
        static_cast<std::uint32_t>(p1 >> 32) ^ counter[1] ^ key[0], static_cast<std::uint32_t>(p1),
        static_cast<std::uint32_t>(p0 >> 32) ^ counter[3] ^ key[1], static_cast<std::uint32_t>(p0)};
  }
  return counter;
}

namespace detail {

// Constants, as hexadecimal literals printed by tests/data/random_golden.py --constants.
inline constexpr double ln2_hi = 0x1.62e42fefa39efp-1;   // ln 2 rounded to double
inline constexpr double ln2_lo = 0x1.abc9e3b39803fp-56;  // ln 2 - ln2_hi, rounded
inline constexpr double inv_ln2 = 0x1.71547652b82fep+0;  // 1 / ln 2 (only picks n in exp)
inline constexpr double sqrt2 = 0x1.6a09e667f3bcdp+0;    // sqrt 2 rounded to double

/// p(y) = c[0] + c[1] y + ... + c[N-1] y^(N-1) by Horner's rule, each step one fma.
template <std::size_t N>
double horner(const double (&c)[N], double y) noexcept {
  double p = c[N - 1];
  for (std::size_t j = N - 1; j-- > 0;) p = std::fma(p, y, c[j]);
  return p;
}

/// floor(log2 n) for n >= 1, by integer shifts.
constexpr int floor_log2(std::uint64_t n) noexcept {
  int e = 0;
  for (int step = 32; step > 0; step /= 2) {
    if (n >> step) {
      n >>= step;
      e += step;
    }
  }
  return e;
}

/// ln(n 2^-53) for an integer 1 <= n <= 2^53, i.e. ln of a uniform in (0, 1]. n = 2^e m with m
/// in (sqrt2/2, sqrt2] (exact: n converts exactly, and scaling by 2^-e is exact), then
/// ln m = 2 atanh(s) = 2 s sum_j s^(2j) / (2j+1), s = (m - 1)/(m + 1), |s| <= 3 - 2 sqrt2, the
/// series cut after j = 11 (truncation < s^24 / 25 < 2e-19). Within 1 ulp of ln over 2e4 random
/// n (random_golden.py); tests/test_random.cpp bounds it against std::log.
inline double log_of_uniform53(std::uint64_t n) noexcept {
  static constexpr double c[12] = {
      0x1.0000000000000p+0, 0x1.5555555555555p-2, 0x1.999999999999ap-3, 0x1.2492492492492p-3,
      0x1.c71c71c71c71cp-4, 0x1.745d1745d1746p-4, 0x1.3b13b13b13b14p-4, 0x1.1111111111111p-4,
      0x1.e1e1e1e1e1e1ep-5, 0x1.af286bca1af28p-5, 0x1.8618618618618p-5, 0x1.642c8590b2164p-5};
  int e = floor_log2(n);
  double m = std::ldexp(static_cast<double>(n), -e);
  if (m > sqrt2) {
    m *= 0.5;
    ++e;
  }
  const double s = (m - 1.0) / (m + 1.0);
  const double ln_m = 2.0 * (s * horner(c, s * s));
  const double e53 = static_cast<double>(e - 53);
  return std::fma(e53, ln2_hi, std::fma(e53, ln2_lo, ln_m));
}

/// cos(2 pi u 2^-53) for an integer 0 <= u < 2^53. The argument is reduced in integers (exact)
/// to x in [0, 1/8] by cos(2 pi t) = cos(2 pi (1 - t)) = -cos(2 pi (1/2 - t)) =
/// sin(2 pi (1/4 - t)); then the Taylor series of cos(2 pi x) to x^18 or of sin(2 pi x) to x^17
/// (truncation < (pi/4)^19 / 19! < 1e-19; coefficients rounded once, by random_golden.py).
inline double cos_2pi_of_uniform53(std::uint64_t u) noexcept {
  static constexpr double cos_c[10] = {
      0x1.0000000000000p+0, -0x1.3bd3cc9be45dep+4, 0x1.03c1f081b5ac4p+6, -0x1.55d3c7e3cbffap+6,
      0x1.e1f506891babbp+5, -0x1.a6d1f2a204a8cp+4, 0x1.f9d38a3763cc3p+2, -0x1.b6e24f44b128fp+0,
      0x1.20c62c2f2d7f5p-2, -0x1.2a0c591af8314p-5};
  static constexpr double sin_c[9] = {
      0x1.921fb54442d18p+2,  -0x1.4abbce625be53p+5, 0x1.466bc6775aae2p+6,
      -0x1.32d2cce62bd86p+6, 0x1.50783487ee782p+5,  -0x1.e3074fde8871fp+3,
      0x1.e8f434d018d63p+1,  -0x1.6fadb9f155744p-1, 0x1.aaec32af93359p-4};
  // A whole turn is 2^53; its half, quarter and eighth are exact integers.
  constexpr std::uint64_t turn = std::uint64_t{1} << 53, half = turn >> 1, quarter = turn >> 2,
                          eighth = turn >> 3;
  std::uint64_t v = u <= half ? u : turn - u;
  bool negate = false;
  if (v > quarter) {
    v = half - v;
    negate = true;
  }
  double c;
  if (v <= eighth) {
    const double x = std::ldexp(static_cast<double>(v), -53);
    c = horner(cos_c, x * x);
  } else {
    const std::uint64_t rest = quarter - v;
    const double x = std::ldexp(static_cast<double>(rest), -53);
    c = x * horner(sin_c, x * x);
  }
  return negate ? -c : c;
}

}  // namespace detail

/// exp(x) [-] from exactly specified operations only (the same bytes on every libm), for the
/// Gauss-Markov factor phi = exp(-dt / tau). x = n ln2 + r with n = round(x / ln2) (ties away
/// from zero), r by two fma (Cody-Waite), exp r by its Taylor series to r^13 (truncation
/// < 0.35^14 / 14! < 5e-18), scaled by 2^n exactly. Within 1 ulp of exp on [-50, 0] over 2e4
/// random x (random_golden.py). x < -746 gives 0, NaN gives NaN; meant for x <= 0 (x > 709
/// overflows to inf).
inline double deterministic_exp(double x) noexcept {
  static constexpr double c[14] = {
      0x1.0000000000000p+0,  0x1.0000000000000p+0,  0x1.0000000000000p-1,  0x1.5555555555555p-3,
      0x1.5555555555555p-5,  0x1.1111111111111p-7,  0x1.6c16c16c16c17p-10, 0x1.a01a01a01a01ap-13,
      0x1.a01a01a01a01ap-16, 0x1.71de3a556c734p-19, 0x1.27e4fb7789f5cp-22, 0x1.ae64567f544e4p-26,
      0x1.1eed8eff8d898p-29, 0x1.6124613a86d09p-33};
  if (std::isnan(x)) return x;
  if (x < -746.0) return 0.0;
  if (x > 710.0) return std::numeric_limits<double>::infinity();
  const double n = std::round(x * detail::inv_ln2);
  double r = std::fma(-n, detail::ln2_hi, x);
  r = std::fma(-n, detail::ln2_lo, r);
  return std::ldexp(detail::horner(c, r), static_cast<int>(n));
}

/// exp(x) - 1 [-] from exactly specified operations only (the same bytes on every libm; std::expm1
/// is not correctly rounded and differs between libms), for the Gauss-Markov gain
/// sqrt(1 - phi^2) = sqrt(-expm1(-2 dt / tau)), which 1 - phi^2 loses as dt / tau -> 0 (phi's
/// half-ulp rounding is then a relative error of ~1e-16 tau / dt in 1 - phi^2). For |x| <= ln2 / 2:
/// x times the Taylor series of (e^x - 1) / x = sum_k x^k / (k + 1)! to k = 13 (truncation
/// < 0.35^14 / 15! < 3e-19 relative; coefficients 1 / (k + 1)! rounded once), no cancellation.
/// Beyond: deterministic_exp(x) - 1, where |e^x - 1| >= 0.29 keeps the subtraction's error to
/// about an ulp of e^x. Within 3 ulp of expm1 on [-50, 0] (tests/test_random.cpp, against
/// std::expm1 in long double) and bit-identical to random_golden.py's; meant for x <= 0, as
/// deterministic_exp. NaN gives NaN.
inline double deterministic_expm1(double x) noexcept {
  static constexpr double c[14] = {
      0x1.0000000000000p+0,  0x1.0000000000000p-1,  0x1.5555555555555p-3,  0x1.5555555555555p-5,
      0x1.1111111111111p-7,  0x1.6c16c16c16c17p-10, 0x1.a01a01a01a01ap-13, 0x1.a01a01a01a01ap-16,
      0x1.71de3a556c734p-19, 0x1.27e4fb7789f5cp-22, 0x1.ae64567f544e4p-26, 0x1.1eed8eff8d898p-29,
      0x1.6124613a86d09p-33, 0x1.93974a8c07c9dp-37};
  if (std::isnan(x)) return x;
  if (std::fabs(x) <= 0.5 * detail::ln2_hi) return x * detail::horner(c, x);
  return deterministic_exp(x) - 1.0;
}

/// The standard normal of two 64-bit words (Box-Muller, cosine branch): u1 = (a >> 11) + 1 over
/// 2^53 in (0, 1], u2 = (b >> 11) over 2^53 in [0, 1); z = sqrt(-2 ln u1) cos(2 pi u2).
/// |z| <= sqrt(106 ln 2) = 8.57 (u1 = 2^-53): the tail beyond, of probability 1e-17, is cut.
inline double standard_normal_from_words(std::uint64_t a, std::uint64_t b) noexcept {
  const double ln_u1 = detail::log_of_uniform53((a >> 11) + 1);
  return std::sqrt(-2.0 * ln_u1) * detail::cos_2pi_of_uniform53(b >> 11);
}

/// A standard normal N(0, 1) that depends on (seed, stream, index, lane) only: the Philox4x32-10
/// block of counter (index low 32 bits, index high 32 bits, lane, stream) under key (seed low,
/// seed high); words (w0 | w1 << 32, w2 | w3 << 32) go to standard_normal_from_words. Any two
/// distinct tuples give independent draws (Philox is a bijection of the counter per key).
inline double standard_normal(std::uint64_t seed, std::uint32_t stream, std::uint64_t index,
                              std::uint32_t lane) noexcept {
  const philox4x32_block w = philox4x32_10(
      {static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(index >> 32), lane, stream},
      {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)});
  return standard_normal_from_words(std::uint64_t{w[0]} | (std::uint64_t{w[1]} << 32),
                                    std::uint64_t{w[2]} | (std::uint64_t{w[3]} << 32));
}

}  // namespace dipole
