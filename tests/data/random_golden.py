#!/usr/bin/env python3
"""Independent oracle for include/dipole/random.hpp (run outside the C++ build).

Re-implements, from the same written specification (docs/magnetometer.md, "Reproducible noise"),
with Python integers and Python floats (IEEE binary64 +, -, *, /, sqrt; fma emulated exactly
with fractions.Fraction and one correctly rounded conversion):
  - Philox4x32-10 (Salmon, Moraes, Dror, Shaw 2011, "Parallel random numbers: as easy as 1, 2, 3",
    SC11), checked here against the Random123 known-answer vectors;
  - the constants of the deterministic log, exp and cos(2 pi x) polynomials (printed as C++17
    hexadecimal literals with --constants);
  - golden values of the standard normal transform and of exp, pasted into
    tests/test_random.cpp (printed with --golden).

Usage: python3 tests/data/random_golden.py [--constants | --golden]
"""
import math
import sys
from fractions import Fraction

MASK32 = 0xFFFFFFFF
PHILOX_M0, PHILOX_M1 = 0xD2511F53, 0xCD9E8D57  # SC11, section 3.3 (Philox-4x32 multipliers)
PHILOX_W0, PHILOX_W1 = 0x9E3779B9, 0xBB67AE85  # Weyl key increments (golden ratio, sqrt(3)-1)


def philox4x32_10(ctr, key):
    c = list(ctr)
    k = list(key)
    for r in range(10):
        if r:
            k = [(k[0] + PHILOX_W0) & MASK32, (k[1] + PHILOX_W1) & MASK32]
        p0 = PHILOX_M0 * c[0]
        p1 = PHILOX_M1 * c[2]
        c = [(p1 >> 32) ^ c[1] ^ k[0], p1 & MASK32, (p0 >> 32) ^ c[3] ^ k[1], p0 & MASK32]
    return c


# Random123 tests/kat_vectors, the three "philox4x32 10" lines: counter, key, expected.
KAT = [
    ([0, 0, 0, 0], [0, 0], [0x6627E8D5, 0xE169C58D, 0xBC57AC4C, 0x9B00DBD8]),
    ([MASK32] * 4, [MASK32] * 2, [0x408F276D, 0x41C83B0E, 0xA20BC7C6, 0x6D5451FD]),
    ([0x243F6A88, 0x85A308D3, 0x13198A2E, 0x03707344], [0xA4093822, 0x299F31D0],
     [0xD16CFE09, 0x94FDCCEB, 0x5001E420, 0x24126EA1]),
]
for ctr, key, want in KAT:
    assert philox4x32_10(ctr, key) == want, "Philox transcription disagrees with the KAT"


def fma(a, b, c):
    return float(Fraction(a) * Fraction(b) + Fraction(c))


# --- high-precision constants: pi by Machin's formula, ln 2 by its series, as Fractions ---
def arctan_inv(n, terms):
    s, p = Fraction(0), Fraction(1, n)
    for j in range(terms):
        s += (-1) ** j * p / (2 * j + 1)
        p /= n * n
    return s


PI = 16 * arctan_inv(5, 60) - 4 * arctan_inv(239, 30)  # error < 1e-80
LN2 = sum(Fraction(1, k * 2**k) for k in range(1, 280))  # error < 2^-279
TWO_PI = 2 * PI

LN2_HI = float(LN2)
LN2_LO = float(LN2 - Fraction(LN2_HI))
INV_LN2 = float(1 / LN2)
SQRT2 = math.sqrt(2.0)  # correctly rounded
# log: ln m = 2 atanh(s) = 2 s sum_j s^(2j) / (2j + 1), j = 0..11 (|s| <= 3 - 2 sqrt 2)
LOG_C = [float(Fraction(1, 2 * j + 1)) for j in range(12)]
# exp: sum_j r^j / j!, j = 0..13 (|r| <= ln2 / 2 + rounding)
EXP_C = [float(Fraction(1, math.factorial(j))) for j in range(14)]
# expm1: x sum_k x^k / (k + 1)!, k = 0..13 (|x| <= ln2 / 2)
EXPM1_C = [float(Fraction(1, math.factorial(k + 1))) for k in range(14)]
# cos(2 pi x) = sum_j (-1)^j (2 pi)^(2j) / (2j)! x^(2j), j = 0..9;  x in [0, 1/8]
COS_C = [float((-1) ** j * TWO_PI ** (2 * j) / math.factorial(2 * j)) for j in range(10)]
# sin(2 pi x) = x sum_j (-1)^j (2 pi)^(2j+1) / (2j+1)! x^(2j), j = 0..8
SIN_C = [float((-1) ** j * TWO_PI ** (2 * j + 1) / math.factorial(2 * j + 1)) for j in range(9)]


def horner(coeffs, y):
    p = coeffs[-1]
    for c in reversed(coeffs[:-1]):
        p = fma(p, y, c)
    return p


def det_log_of_int(n):
    """ln(n) for an integer 1 <= n <= 2^53, as random.hpp computes it."""
    e = n.bit_length() - 1
    m = math.ldexp(float(n), -e)
    if m > SQRT2:
        m = m * 0.5
        e += 1
    s = (m - 1.0) / (m + 1.0)
    p = horner(LOG_C, s * s)
    ln_m = 2.0 * (s * p)
    return e, ln_m


def det_exp(x):
    if x < -746.0:
        return 0.0
    n = float(round_half_away(x * INV_LN2))
    r = fma(-n, LN2_HI, x)
    r = fma(-n, LN2_LO, r)
    return math.ldexp(horner(EXP_C, r), int(n))


def det_expm1(x):
    """exp(x) - 1 as random.hpp's deterministic_expm1 computes it."""
    if abs(x) <= 0.5 * LN2_HI:
        return x * horner(EXPM1_C, x)
    return det_exp(x) - 1.0


def round_half_away(v):
    f = math.floor(v)
    d = v - f
    if d > 0.5 or (d == 0.5 and v > 0):
        return f + 1
    if d == 0.5 and v < 0:
        return f
    return f


def det_cos_2pi(u):
    """cos(2 pi u 2^-53) for an integer 0 <= u < 2^53."""
    T = 1 << 53
    v = u if u <= T // 2 else T - u
    negate = False
    if v > T // 4:
        v = T // 2 - v
        negate = True
    if v <= T // 8:
        x = math.ldexp(float(v), -53)
        c = horner(COS_C, x * x)
    else:
        x = math.ldexp(float(T // 4 - v), -53)
        c = x * horner(SIN_C, x * x)
    return -c if negate else c


def normal_from_words(a, b):
    n = (a >> 11) + 1
    e, ln_m = det_log_of_int(n)
    ln_u = fma(float(e - 53), LN2_HI, fma(float(e - 53), LN2_LO, ln_m))
    r = math.sqrt(-2.0 * ln_u)
    return r * det_cos_2pi(b >> 11)


def standard_normal(seed, stream, index, lane):
    w = philox4x32_10([index & MASK32, index >> 32, lane, stream], [seed & MASK32, seed >> 32])
    a = w[0] | (w[1] << 32)
    b = w[2] | (w[3] << 32)
    return normal_from_words(a, b)


def hexlit(x):
    return x.hex()  # keeps the sign of zero: u1 = 1 gives sqrt(-0.0) = -0.0


def print_constants():
    print("LN2_HI", hexlit(LN2_HI), "LN2_LO", hexlit(LN2_LO), "INV_LN2", hexlit(INV_LN2))
    print("SQRT2", hexlit(SQRT2))
    for name, cs in (("log", LOG_C), ("exp", EXP_C), ("expm1", EXPM1_C), ("cos", COS_C),
                     ("sin", SIN_C)):
        print(name, ", ".join(hexlit(c) for c in cs))


NORMAL_CASES = [(1, 0, 0, 0), (1, 0, 0, 1), (1, 0, 0, 2), (1, 1, 0, 0), (1, 0, 1, 0),
                (1, 0, 123456789, 2), (20260101, 0, 99999, 1), (0xFFFFFFFFFFFFFFFF, 1, 1 << 40, 0),
                (42, 1, 7, 2), (7, 0, 2**64 - 1, 1)]
WORD_CASES = [(0, 0), (2**64 - 1, 0), (2**64 - 1, 2**64 - 1), (0, 1 << 63), (1 << 63, 1 << 62),
              (0x0123456789ABCDEF, 0xFEDCBA9876543210), (2**11, 3 << 61), (12345 << 11, 5 << 60),
              (0xDEADBEEFCAFEF00D, 0x9E3779B97F4A7C15), (1 << 62, 7 << 61)]
EXP_CASES = [-1e-6, -0.001, -0.5, -1.0, -2.5, -10.0, -100.0, -700.0, -740.0, -1e-300]
# Both branches of expm1, its boundary, and the drift gain's -2 dt / tau for tiny dt / tau.
EXPM1_CASES = [-2e-12, -2e-9, -2e-6, -0.002, -0.2, -0.34657359027997264, -0.35, -0.5, -1.0, -2.5,
               -20.0, -800.0, -1e-300]


def print_golden():
    print("// {seed, stream, index, lane, z}")
    for s, st, k, lane in NORMAL_CASES:
        print("{%du, %du, %du, %du, %s}," % (s, st, k, lane, hexlit(standard_normal(s, st, k, lane))))
    print("// {a, b, z}")
    for a, b in WORD_CASES:
        print("{0x%016Xu, 0x%016Xu, %s}," % (a, b, hexlit(normal_from_words(a, b))))
    print("// {x, exp(x)}")
    for x in EXP_CASES:
        print("{%s, %s}," % (hexlit(x), hexlit(det_exp(x))))
    print("// {x, expm1(x)}")
    for x in EXPM1_CASES:
        print("{%s, %s}," % (hexlit(x), hexlit(det_expm1(x))))


if __name__ == "__main__":
    arg = sys.argv[1] if len(sys.argv) > 1 else "--golden"
    if arg == "--constants":
        print_constants()
    else:
        print_golden()
