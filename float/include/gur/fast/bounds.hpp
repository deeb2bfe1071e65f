// The floating-point model every error bound of gur::fast is derived in.
//
// Every float function of gur::fast documents an a priori bound on its
// forward error, derived in a comment beside the code in units of the unit
// roundoff u and of the magnitudes of its inputs, and exposes that bound at
// run time so that compare/ can hold the result against the exact reference.
// The bounds assume:
//   * IEEE 754 binary64, round to nearest, no FMA contraction (gur builds
//     float/ with -ffp-contract=off, never -ffast-math);
//   * +, −, ×, ÷ and sqrt correctly rounded: fl(a ∘ b) = (a ∘ b)(1 + δ),
//     |δ| ≤ u, away from underflow and overflow;
//   * the libm functions used (sin, cos, atan2, atan, asin, acos, hypot)
//     within kLibmUlps units in the last place of the exact result; one ulp
//     is at most 2u relative, so their relative error is at most
//     kLibmRelative. The exact test suite checks this assumption against
//     MPFR on random and extreme arguments.
// A decision whose margin is not larger than its bound is reported as
// "uncertain", never guessed.
#pragma once

#include <cmath>
#include <limits>

namespace gur::fast {

/// Unit roundoff of binary64 with round to nearest: 2⁻⁵³.
inline constexpr double kUnitRoundoff = 0x1p-53;

/// Assumed accuracy of the libm functions, in ulps (glibc documents ≤ 1 ulp
/// for these on x86_64; we take twice that).
inline constexpr double kLibmUlps = 2.0;

/// Relative error bound of one libm call: kLibmUlps · 2u.
inline constexpr double kLibmRelative = kLibmUlps * 2.0 * kUnitRoundoff;

/// γ_n = n·u / (1 − n·u) (Higham, Accuracy and Stability of Numerical
/// Algorithms, §3.1): the relative error bound of n chained roundings.
constexpr double gamma(int n) noexcept { return n * kUnitRoundoff / (1.0 - n * kUnitRoundoff); }

/// A computed value together with an a priori bound on its absolute error:
/// |value − exact| ≤ err, where exact is the value the same formula gives in
/// real arithmetic on the same (double) inputs. err is +∞ when no bound
/// holds (for example an argument outside the domain where the bound was
/// derived).
struct Bounded {
  double value = 0.0;
  double err = 0.0;
};

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace gur::fast
