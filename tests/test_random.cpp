// include/dipole/random.hpp: Philox4x32-10 against its published known answers, the normal
// transform and the deterministic exp to the bit against an independent Python oracle, their
// accuracy against the standard library, and the distribution of the normals.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

#include "dipole/random.hpp"
#include "support/catch.hpp"
#include "support/numbers.hpp"

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Random123 (https://github.com/DEShawResearch/random123), file tests/kat_vectors, the three
// "philox4x32 10" lines: counter (4 words), key (2 words), expected output (4 words). Published
// data with the reference implementation of Salmon et al. 2011, copied as data
// (tests/data/PROVENANCE.md).
struct philox_kat {
  dipole::philox4x32_block counter;
  std::array<std::uint32_t, 2> key;
  dipole::philox4x32_block expected;
};
constexpr philox_kat philox_kats[] = {
    {{0u, 0u, 0u, 0u}, {0u, 0u}, {0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u}},
    {{0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu},
     {0xffffffffu, 0xffffffffu},
     {0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu}},
    {{0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u},
     {0xa4093822u, 0x299f31d0u},
     {0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u}},
};

// Golden values printed by tests/data/random_golden.py --golden (an independent Python
// re-implementation with integers and exactly emulated fma; not produced by this code).
struct normal_golden {
  std::uint64_t seed;
  std::uint32_t stream;
  std::uint64_t index;
  std::uint32_t lane;
  double z;
};
constexpr normal_golden normal_goldens[] = {
    {1u, 0u, 0u, 0u, -0x1.d1a253882cf85p-4},
    {1u, 0u, 0u, 1u, -0x1.7a56413eb2e33p+0},
    {1u, 0u, 0u, 2u, 0x1.0f42691aa2289p+0},
    {1u, 1u, 0u, 0u, 0x1.00b82c9700e88p+1},
    {1u, 0u, 1u, 0u, -0x1.27859d3b9ebcep-2},
    {1u, 0u, 123456789u, 2u, 0x1.077d3662bb0e2p-2},
    {20260101u, 0u, 99999u, 1u, 0x1.f37d0be0b6eecp+0},
    {18446744073709551615u, 1u, 1099511627776u, 0u, 0x1.a7d3e16655697p-1},
    {42u, 1u, 7u, 2u, 0x1.fbc7d13bd69f4p-1},
    {7u, 0u, 18446744073709551615u, 1u, -0x1.4dd63628034c1p-4},
};
struct words_golden {
  std::uint64_t a, b;
  double z;
};
// Chosen to reach every branch: u1 = 2^-53 (the largest radius) and u1 = 1 (radius 0), the
// angle's four quadrants and both polynomials, exact zeros of the cosine (u1 = 1 gives
// sqrt(-0.0) = -0.0, a zero with its sign, as IEEE sqrt defines it).
constexpr words_golden words_goldens[] = {
    {0x0000000000000000u, 0x0000000000000000u, 0x1.124b2800eda48p+3},
    {0xFFFFFFFFFFFFFFFFu, 0x0000000000000000u, -0x0.0p+0},
    {0xFFFFFFFFFFFFFFFFu, 0xFFFFFFFFFFFFFFFFu, -0x0.0p+0},
    {0x0000000000000000u, 0x8000000000000000u, -0x1.124b2800eda48p+3},
    {0x8000000000000000u, 0x4000000000000000u, 0x0.0p+0},
    {0x0123456789ABCDEFu, 0xFEDCBA9876543210u, 0x1.a51d018acbac5p+1},
    {0x0000000000000800u, 0x6000000000000000u, -0x1.803b9557bec5cp+2},
    {0x000000000181C800u, 0x5000000000000000u, -0x1.6a0d4d1614530p+1},
    {0xDEADBEEFCAFEF00Du, 0x9E3779B97F4A7C15u, -0x1.8ec10e7ac27e0p-2},
    {0x4000000000000000u, 0xE000000000000000u, 0x1.2d6abe44afc42p+0},
};
struct exp_golden {
  double x, e;
};
constexpr exp_golden exp_goldens[] = {
    {-0x1.0c6f7a0b5ed8dp-20, 0x1.ffffde7211d81p-1},
    {-0x1.0624dd2f1a9fcp-10, 0x1.ff7cfe56f1a9ep-1},
    {-0x1.0000000000000p-1, 0x1.368b2fc6f960ap-1},
    {-0x1.0000000000000p+0, 0x1.78b56362cef38p-2},
    {-0x1.4000000000000p+1, 0x1.50385c094f425p-4},
    {-0x1.4000000000000p+3, 0x1.7cd79b5647c9bp-15},
    {-0x1.9000000000000p+6, 0x1.a8c1f14e2af5dp-145},
    {-0x1.5e00000000000p+9, 0x1.14f2b0fb9307fp-1010},
    {-0x1.7200000000000p+9, 0x0.0000000000055p-1022},
    {-0x1.56e1fc2f8f359p-997, 0x1.0p+0},
};

// tests/data/random_golden.py's "{x, expm1(x)}" lines: both branches, their boundary x = -ln2/2,
// and the drift gain's -2 dt / tau down to 2e-12.
constexpr exp_golden expm1_goldens[] = {
    {-0x1.19799812dea11p-39, -0x1.19799812dd6b9p-39},
    {-0x1.12e0be826d695p-29, -0x1.12e0be7dd0d1ep-29},
    {-0x1.0c6f7a0b5ed8dp-19, -0x1.0c6f6873c61c6p-19},
    {-0x1.0624dd2f1a9fcp-9, -0x1.05e1ccc32891cp-9},
    {-0x1.999999999999ap-3, -0x1.733d4a7a67a9bp-3},
    {-0x1.62e42fefa39efp-2, -0x1.2bec333018867p-2},
    {-0x1.6666666666666p-2, -0x1.2e663ed31c11ep-2},
    {-0x1.0000000000000p-1, -0x1.92e9a0720d3ecp-2},
    {-0x1.0000000000000p+0, -0x1.43a54e4e98864p-1},
    {-0x1.4000000000000p+1, -0x1.d5f8f47ed617bp-1},
    {-0x1.4000000000000p+4, -0x1.ffffffee4b79bp-1},
    {-0x1.9000000000000p+9, -0x1.0000000000000p+0},
    {-0x1.56e1fc2f8f359p-997, -0x1.56e1fc2f8f359p-997},
};

// The n-th value of a fixed 64-bit sequence (SplitMix64's finaliser of n), only to spread test
// arguments; its statistical quality does not matter here.
std::uint64_t spread(std::uint64_t n) {
  std::uint64_t z = n * 0x9E3779B97F4A7C15u;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
  return z ^ (z >> 31);
}

}  // namespace

TEST_CASE("Philox4x32-10 reproduces the Random123 known-answer vectors", "[random]") {
  for (const philox_kat& kat : philox_kats) {
    CHECK(dipole::philox4x32_10(kat.counter, kat.key) == kat.expected);
  }
  STATIC_REQUIRE(dipole::philox4x32_10({0u, 0u, 0u, 0u}, {0u, 0u})[0] == 0x6627e8d5u);
}

TEST_CASE("the standard normal is bit-identical to the independent oracle", "[random]") {
  for (const normal_golden& g : normal_goldens) {
    INFO("seed " << g.seed << " stream " << g.stream << " index " << g.index << " lane " << g.lane);
    CHECK(same_bits(dipole::standard_normal(g.seed, g.stream, g.index, g.lane), g.z));
  }
  for (const words_golden& g : words_goldens) {
    INFO("words " << g.a << ", " << g.b);
    CHECK(same_bits(dipole::standard_normal_from_words(g.a, g.b), g.z));
  }
  for (const exp_golden& g : exp_goldens) {
    INFO("x = " << g.x);
    CHECK(same_bits(dipole::deterministic_exp(g.x), g.e));
  }
  for (const exp_golden& g : expm1_goldens) {
    INFO("x = " << g.x);
    CHECK(same_bits(dipole::deterministic_expm1(g.x), g.e));
  }
}

TEST_CASE("the deterministic ln, cos(2 pi x) and exp are accurate", "[random]") {
  using dipole::detail::cos_2pi_of_uniform53;
  using dipole::detail::log_of_uniform53;
  using dipole::test::numbers::eps;
  double worst_log = 0, worst_cos = 0, worst_exp = 0;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    const std::uint64_t w = spread(i);
    const std::uint64_t n = (w >> 11) + 1;
    const double ln_ref = std::log(std::ldexp(static_cast<double>(n), -53));  // u1 is exact
    if (ln_ref != 0) {
      worst_log =
          std::max(worst_log, std::abs(log_of_uniform53(n) - ln_ref) / (eps * std::abs(ln_ref)));
    }
    // The reference in long double: 2 pi t carries 2^-63 relative error, not double's 2^-53.
    const std::uint64_t u = w >> 11;
    const long double t = std::ldexp(static_cast<long double>(u), -53);
    const long double two_pi = 6.283185307179586476925286766559005768L;
    const double cos_ref = static_cast<double>(std::cos(two_pi * t));
    worst_cos = std::max(worst_cos, std::abs(cos_2pi_of_uniform53(u) - cos_ref));
    const double x = -50.0 * std::ldexp(static_cast<double>(w >> 11), -53);
    const double exp_ref = std::exp(x);
    worst_exp =
        std::max(worst_exp, std::abs(dipole::deterministic_exp(x) - exp_ref) / (eps * exp_ref));
  }
  // Each is a short polynomial whose fma steps round once each, against a libm within 1 ulp:
  // 2 eps relative (ln, exp) and 2 eps absolute (cos, |cos| <= 1) hold with margin.
  CHECK(worst_log <= 2.0);
  CHECK(worst_exp <= 2.0);
  CHECK(worst_cos <= 2.0 * eps);
  // u1 = 2^-53 gives the largest radius sqrt(106 ln 2), the tail cut the header states.
  CHECK(std::abs(log_of_uniform53(1) - (-53.0 * std::log(2.0))) <= 2 * eps * 53.0 * std::log(2.0));
}

TEST_CASE("the normals have the tail probabilities of N(0, 1)", "[random]") {
  // P(|z| > c) = erfc(c / sqrt 2). Each count is binomial(N, p): within 4 sqrt(N p (1 - p)) of
  // N p, a false failure probability of 6.3e-5 per bound (two-sided normal tail at 4 sigma).
  const long N = 100000;
  long beyond[3] = {0, 0, 0};
  double sum = 0, sum2 = 0;
  for (long k = 0; k < N; ++k) {
    const double z = dipole::standard_normal(20260101u, 0u, static_cast<std::uint64_t>(k), 0u);
    sum += z;
    sum2 += z * z;
    for (int c = 0; c < 3; ++c) beyond[c] += std::abs(z) > c + 1 ? 1 : 0;
  }
  for (int c = 0; c < 3; ++c) {
    const double p = std::erfc((c + 1) / std::sqrt(2.0));
    INFO("|z| > " << c + 1 << ": " << beyond[c] << " of " << N << ", expected " << N * p);
    CHECK(std::abs(static_cast<double>(beyond[c]) - N * p) <= 4 * std::sqrt(N * p * (1 - p)));
  }
  // Mean within 4 / sqrt N; second moment within 4 sqrt(2 / N) of 1 (var of z^2 is 2).
  CHECK(std::abs(sum / N) <= 4 / std::sqrt(static_cast<double>(N)));
  CHECK(std::abs(sum2 / N - 1) <= 4 * std::sqrt(2.0 / N));
}

TEST_CASE("the deterministic expm1 is accurate, down to tiny arguments", "[random]") {
  using dipole::test::numbers::eps;
  double worst_uniform = 0, worst_tiny = 0;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    const std::uint64_t w = spread(i);
    // Uniform on [-50, 0], and log-uniform on -[1e-16, 1] (where 1 - e^x cancels).
    const double u = std::ldexp(static_cast<double>(w >> 11), -53);
    const double x_uniform = -50.0 * u;
    const double x_tiny = -std::pow(10.0, -16.0 * u);
    // The reference in long double (64-bit significand), rounded once to double.
    const auto ref = [](double x) {
      return static_cast<double>(std::expm1(static_cast<long double>(x)));
    };
    const double r1 = ref(x_uniform), r2 = ref(x_tiny);
    if (r1 != 0) {
      worst_uniform =
          std::max(worst_uniform,
                   std::abs(dipole::deterministic_expm1(x_uniform) - r1) / (eps * std::abs(r1)));
    }
    worst_tiny = std::max(
        worst_tiny, std::abs(dipole::deterministic_expm1(x_tiny) - r2) / (eps * std::abs(r2)));
  }
  std::printf("deterministic_expm1: worst %.3g eps on [-50, 0], %.3g eps on -[1e-16, 1]\n",
              worst_uniform, worst_tiny);
  // The series branch: x times a Horner sum near 1 (14 fma, each rounding once, the sum's error
  // dominated by the first: ~1 eps) and one product (0.5 eps); the exp branch: exp's <= 1 ulp
  // plus the subtraction's rounding, relative to |e^x - 1| >= 0.29: <= 2.5 eps. Bound: 3 eps.
  CHECK(worst_uniform <= 3.0);
  CHECK(worst_tiny <= 3.0);
  CHECK(dipole::deterministic_expm1(0.0) == 0.0);
  CHECK(dipole::deterministic_expm1(-1e-300) == -1e-300);
  CHECK(std::isnan(dipole::deterministic_expm1(std::nan(""))));
}
