#!/usr/bin/env python3
"""Prints the constant tables of float/src/angle.cpp (docs/float-cspace.md,
"Reduction of an input angle").

  kInvTwoPi[j] = floor(2^(64(j+1)) / (2 pi)) mod 2^64, j = 0 .. WORDS-1:
                 the bits 64j+1 .. 64j+64 after the binary point of 1/(2 pi)
  kTwoPi{hi, lo} = floor(2 pi * 2^125) as two 64-bit words

Usage: python3 scripts/gen-angle-table.py > /tmp/table.txt, then paste.
mpmath computes pi at two precisions and the script refuses to print unless
both give the same words (no carry hides below the last bit). The exact test
suite recomputes the same words from MPFR's pi with directed rounding
(tests/exact/test_angle.cpp), which certifies the committed copy.
"""
import mpmath

WORDS = 24


def words(prec):
    mpmath.mp.prec = prec
    c = 1 / (2 * mpmath.pi)
    n = int(mpmath.floor(c * mpmath.mpf(2) ** (64 * WORDS)))
    out = [(n >> (64 * (WORDS - 1 - j))) & (2**64 - 1) for j in range(WORDS)]
    q = int(mpmath.floor(2 * mpmath.pi * mpmath.mpf(2) ** 125))
    return out, (q >> 64, q & (2**64 - 1))


a = words(64 * WORDS + 256)
b = words(64 * WORDS + 1024)
if a != b:
    raise SystemExit("precision too low: the two computations differ")
table, two_pi = a
print("constexpr std::array<std::uint64_t, %d> kInvTwoPi{{" % WORDS)
for j in range(0, WORDS, 4):
    print("    " + ", ".join("0x%016x" % w for w in table[j:j + 4]) + ",")
print("}};")
print("constexpr std::uint64_t kTwoPiHi = 0x%016x;" % two_pi[0])
print("constexpr std::uint64_t kTwoPiLo = 0x%016x;" % two_pi[1])
