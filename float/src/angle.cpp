// Exact reduction of a double modulo 2π (Payne–Hanek with integer limbs).
// The derivation of the bound is in docs/float-cspace.md, "Reduction of an
// input angle"; the steps below refer to it.
#include "gur/fast/angle.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace gur::fast {

namespace {

using u64 = std::uint64_t;
__extension__ using u128 = unsigned __int128;  // GCC and Clang

// Made by scripts/gen-angle-table.py (mpmath at two precisions);
// tests/exact/test_angle.cpp recomputes every word from MPFR's π.
// kInvTwoPi[j] = floor(2^(64(j+1)) / 2π) mod 2^64.
constexpr std::array<u64, 24> kInvTwoPi{{
    0x28be60db9391054a, 0x7f09d5f47d4d3770, 0x36d8a5664f10e410, 0x7f9458eaf7aef158,
    0x6dc91b8e909374b8, 0x01924bba82746487, 0x3f877ac72c4a69cf, 0xba208d7d4baed121,
    0x3a671c09ad17df90, 0x4e64758e60d4ce7d, 0x272117e2ef7e4a0e, 0xc7fe25fff7816603,
    0xfbcbc462d6829b47, 0xdb4d9fb3c9f2c26d, 0xd3d18fd9a797fa8b, 0x5d49eeb1faf97c5e,
    0xcf41ce7de294a4ba, 0x9afed7ec47e35742, 0x1580cc11bf1edaea, 0xfc33ef0826bd0d87,
    0x6a78e45857b986c2, 0x19666157c5281a10, 0x237ff620135cc9cc, 0x41818555b29cea32,
}};
// floor(2π·2^125).
constexpr std::array<u64, 2> kTwoPi{{0xc90fdaa22168c234, 0xc4c6628b80dc1cd1}};

// The table behind one word of zeros, so that the window of a φ in (π, 4)
// (exponent e ≥ −51, first bit needed at position e + 1 ≥ −50) reads zeros
// for the positions before the binary point.
constexpr std::array<u64, kInvTwoPi.size() + 1> kPadded = [] {
  std::array<u64, kInvTwoPi.size() + 1> a{};
  for (std::size_t j = 0; j < kInvTwoPi.size(); ++j) a[j + 1] = kInvTwoPi[j];
  return a;
}();

constexpr double kPiD = 3.141592653589793;  // π_d < π

constexpr u64 kHiddenBit = u64{1} << 52;
constexpr u64 kMantissaMask = kHiddenBit - 1;

inline u64 lo64(u128 x) noexcept { return static_cast<u64>(x); }
inline u64 hi64(u128 x) noexcept { return static_cast<u64>(x >> 64); }

}  // namespace

Bounded reduce_two_pi(double phi) noexcept {
  if (!std::isfinite(phi)) return {std::numeric_limits<double>::quiet_NaN(), kInfinity};
  const double a = std::fabs(phi);
  if (a <= kPiD) return {phi, 0.0};

  // 1. |φ| = m·2^e, 2^52 ≤ m < 2^53, −51 ≤ e ≤ 971 (|φ| > π_d is normal).
  const u64 bits = std::bit_cast<u64>(a);
  const u64 m = (bits & kMantissaMask) | kHiddenBit;
  const int e = static_cast<int>(bits >> 52) - 1075;

  // 2. The window: bits e+1 … e+192 of 1/(2π) (bit i worth 2^−i), the bits
  // before it only add integers to m·2^e/(2π). C = the window as a 192-bit
  // integer, so that the window's part of 1/(2π) is C·2^(−192−e).
  const int q = e + 64;  // position of bit e+1 in kPadded, from its top
  const int w = q / 64;
  const int o = q % 64;
  u64 c[3];
  for (int j = 0; j < 3; ++j) {
    const u64 hi = kPadded[static_cast<std::size_t>(w + j)];
    const u64 lo = kPadded[static_cast<std::size_t>(w + j + 1)];
    c[j] = o == 0 ? hi : (hi << o) | (lo >> (64 - o));
  }

  // 3. F = m·C mod 2^192 as (f0, f1, f2)·2^−192: frac(|φ|/2π) less the
  // dropped tail, which is below m·2^−192 < 2^−139.
  const u128 p2 = static_cast<u128>(m) * c[2];
  const u128 p1 = static_cast<u128>(m) * c[1] + hi64(p2);
  u64 f0 = m * c[0] + hi64(p1);  // mod 2^64
  u64 f1 = lo64(p1);
  u64 f2 = lo64(p2);

  // 4. The nearest integer removed: F' = F − 1 when F ≥ 1/2, in magnitude.
  const bool negative = (f0 >> 63) != 0;
  if (negative) {  // 2^192 − F
    f0 = ~f0;
    f1 = ~f1;
    f2 = ~f2;
    if (++f2 == 0 && ++f1 == 0) ++f0;
  }
  if ((f0 | f1 | f2) == 0) return {0.0, 0x1p-135};  // not reachable: 2π is irrational

  // 5. Normalise: the top 128 bits N of F'·2^(192+z), N ≥ 2^127, dropping
  // less than 2^(−128−z) ≤ 2^−127·F'.
  const int z = f0 != 0 ? std::countl_zero(f0)
                        : (f1 != 0 ? 64 + std::countl_zero(f1) : 128 + std::countl_zero(f2));
  u64 s[3] = {f0, f1, f2};
  for (int shift = z; shift > 0;) {
    if (shift >= 64) {
      s[0] = s[1];
      s[1] = s[2];
      s[2] = 0;
      shift -= 64;
    } else {
      s[0] = (s[0] << shift) | (s[1] >> (64 - shift));
      s[1] = (s[1] << shift) | (s[2] >> (64 - shift));
      s[2] <<= shift;
      shift = 0;
    }
  }
  const u64 n1 = s[0], n0 = s[1];

  // 6. W = N·floor(2π·2^125), all 256 bits: |r| ≈ W·2^(−253−z).
  const u128 pp00 = static_cast<u128>(n0) * kTwoPi[1];
  const u128 pp01 = static_cast<u128>(n0) * kTwoPi[0];
  const u128 pp10 = static_cast<u128>(n1) * kTwoPi[1];
  const u128 pp11 = static_cast<u128>(n1) * kTwoPi[0];
  const u64 w0 = lo64(pp00);
  const u128 mid = static_cast<u128>(hi64(pp00)) + lo64(pp01) + lo64(pp10);
  const u64 w1 = lo64(mid);
  const u128 top = pp11 + hi64(pp01) + hi64(pp10) + hi64(mid);
  const u64 w2 = lo64(top);
  const u64 w3 = hi64(top);

  // 7. Round W to 53 bits, to nearest with ties to even (W ≥ 2^254).
  const bool at255 = (w3 >> 63) != 0;
  const u64 t = at255 ? w3 : (w3 << 1) | (w2 >> 63);
  const bool sticky = (at255 ? (w2 | w1 | w0) : ((w2 << 1) | w1 | w0)) != 0;
  u64 mant = t >> 11;
  const u64 rem = t & 0x7ff;
  if (rem > 0x400 || (rem == 0x400 && (sticky || (mant & 1) != 0))) ++mant;
  int scale = (at255 ? 255 : 254) - 305 - z;  // |r| = mant·2^scale
  if (mant == kHiddenBit << 1) {
    mant = kHiddenBit;
    ++scale;
  }
  // A normal double (scale + 52 ≥ −254): built from its bits, exactly.
  double r =
      std::bit_cast<double>((static_cast<u64>(scale + 52 + 1023) << 52) | (mant - kHiddenBit));

  // 8. The bound: ½ulp(r) = 2^(scale−1) for the rounding, 2^−125·|r| + 2^−136
  // for the truncations (below ½ulp(r)·2^−71 + 2^−136); the next double up
  // from their rounded sum covers both.
  const double half_ulp = std::bit_cast<double>(static_cast<u64>(scale - 1 + 1023) << 52);
  const double err = std::bit_cast<double>(std::bit_cast<u64>(half_ulp + 0x1p-136) + 1);
  if (negative) r = -r;
  return {phi < 0.0 ? -r : r, err};
}

namespace detail {

std::span<const std::uint64_t> inv_two_pi_words() noexcept { return kInvTwoPi; }

std::span<const std::uint64_t> two_pi_words() noexcept { return kTwoPi; }

}  // namespace detail

}  // namespace gur::fast
