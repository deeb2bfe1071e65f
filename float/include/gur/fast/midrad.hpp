// Midpoint-radius ("mid-rad") propagation of forward-error bounds on
// gur::fast::Bounded values, for composite float functions whose bound is
// easier to compose than to expand by hand (C-edges, C-arcs, v_t).
//
// A Bounded b stands for a real number x with |b.value − x| ≤ b.err. Every
// rule below computes the double result of one operation on the values and a
// bound on its distance to the same operation on the real numbers, so a chain
// of rules bounds the distance between a float formula and the same formula in
// real arithmetic. The rules assume the model of gur/fast/bounds.hpp (binary64,
// round to nearest, no FMA, u = 2⁻⁵³). Each rule's derivation is beside it;
// tests/float/test_cspace_bounds.cpp recomputes the constants and checks each
// rule against long double on random and extreme inputs.
//
// Rounding of the bound itself. A rule's error expression is a handful of
// additions, multiplications and divisions of non-negative doubles, each
// rounded to nearest: the computed expression is at least (1 − u)^k times the
// real one, k ≤ 11 for every rule below (counted at each rule). up() multiplies
// by kUp = 1 + 16u, itself one more rounding: (1 + 16u)(1 − u)^12 > 1, so
// up(expression) is never below the real expression.
//
// Underflow. Round to nearest with gradual underflow satisfies
// |fl(t) − t| ≤ u·|fl(t)| + 2⁻¹⁰⁷⁵ for every real t in range (the absolute
// term only when fl(t) is subnormal; sums and differences are exact there). A
// rule adds kEta = 2⁻¹⁰⁷² = 8·2⁻¹⁰⁷⁵, which covers the underflow of its value
// (one term) and of its error expression (at most six products or quotients
// that can underflow, each losing at most 2⁻¹⁰⁷⁵, plus the final scaling).
//
// Overflow is not modelled: a result or a bound that is not finite means no
// bound holds, and every caller of these rules turns it into an "uncertain"
// or "invalid_input" status (never a NaN in an "ok" result).
#pragma once

#include <algorithm>
#include <cmath>

#include "gur/fast/bounds.hpp"

namespace gur::fast::mr {

/// Inflation factor applied once to every error expression: 1 + 16u.
inline constexpr double kUp = 1.0 + 16.0 * kUnitRoundoff;
/// Absolute underflow allowance added by every rule: 2⁻¹⁰⁷².
inline constexpr double kEta = 0x1p-1072;
/// Number of roundings kUp is proven to cover (see the header comment).
inline constexpr int kUpCoversRoundings = 12;

/// e rounded up for the roundings of its own evaluation (see header).
inline double up(double e) noexcept { return e * kUp; }

/// A double taken as the exact real it is.
inline Bounded exact(double v) noexcept { return {v, 0.0}; }

/// Whether both the value and the bound are finite.
inline bool finite(const Bounded& a) noexcept {
  return std::isfinite(a.value) && std::isfinite(a.err);
}

/// −a: negation is exact.
inline Bounded neg(const Bounded& a) noexcept { return {-a.value, a.err}; }

/// a + b. |fl(â+b̂) − (x+y)| ≤ |fl(â+b̂) − (â+b̂)| + |â−x| + |b̂−y|
///                           ≤ u·|fl(â+b̂)| + a.err + b.err.
/// (u·|v| is an exact scaling unless it underflows; kEta covers that.)
/// Error expression: 2 additions + the kEta addition → k = 3.
inline Bounded add(const Bounded& a, const Bounded& b) noexcept {
  const double v = a.value + b.value;
  return {v, up(a.err + b.err + kUnitRoundoff * std::fabs(v) + kEta)};
}

/// a − b, as add(a, −b).
inline Bounded sub(const Bounded& a, const Bounded& b) noexcept {
  const double v = a.value - b.value;
  return {v, up(a.err + b.err + kUnitRoundoff * std::fabs(v) + kEta)};
}

/// a · b. With â = x + ξ, b̂ = y + η:
///   â·b̂ − x·y = â·η + y·ξ, |y| ≤ |b̂| + b.err, so
///   |fl(â·b̂) − x·y| ≤ u·|fl(â·b̂)| + 2⁻¹⁰⁷⁵ + |â|·b.err + |b̂|·a.err + a.err·b.err.
/// Error expression: 3 products, 4 additions (kEta included) → k = 7.
inline Bounded mul(const Bounded& a, const Bounded& b) noexcept {
  const double v = a.value * b.value;
  return {v, up(std::fabs(a.value) * b.err + std::fabs(b.value) * a.err + a.err * b.err +
                kUnitRoundoff * std::fabs(v) + kEta)};
}

/// a · s for an exact double s.
inline Bounded scale(const Bounded& a, double s) noexcept { return mul(a, exact(s)); }

/// Whether b certainly does not contain zero: |b̂| > b.err, the precondition
/// of div(). The comparison itself is exact.
inline bool nonzero(const Bounded& b) noexcept { return std::fabs(b.value) > b.err; }

/// a / b. Precondition nonzero(b) (|b̂| > b.err, so the real y ≠ 0 and
/// |y| ≥ |b̂| − b.err > 0). With â = x + ξ, b̂ = y + η:
///   â/b̂ − x/y = ξ/b̂ − (x/y)·η/b̂,   |x/y| ≤ X := (|â| + a.err)/(|b̂| − b.err),
///   |fl(â/b̂) − x/y| ≤ u·|fl(â/b̂)| + 2⁻¹⁰⁷⁵ + (a.err + X·b.err)/|b̂|.
/// The second term is evaluated as X·ρ with ρ = b.err/|b̂| < 1, so that no
/// underflowed intermediate is later divided by a small |b̂| (which would
/// amplify its loss beyond kEta): an underflow of X costs at most 2⁻¹⁰⁷⁵·ρ,
/// and ρ itself, when not exactly 0, is raised to at least 2⁻¹⁰⁰⁰ (its
/// computed value is below that only if it might have underflowed; the
/// overestimate X·2⁻¹⁰⁰⁰ is negligible beside u·|v| ≈ u·X).
/// Error expression: the addition and the subtraction of X's terms, 3
/// quotients, 1 product, 3 additions → k = 9 (the subtraction |b̂| − b.err
/// rounds a denominator: its relative error u enters as a factor (1 ± u)
/// like any other rounding of a positive quantity).
inline Bounded div(const Bounded& a, const Bounded& b) noexcept {
  const double v = a.value / b.value;
  const double ab = std::fabs(b.value);
  const double x_max = (std::fabs(a.value) + a.err) / (ab - b.err);
  double rho = b.err / ab;
  if (b.err > 0.0) rho = std::max(rho, 0x1p-1000);
  return {v, up(a.err / ab + x_max * rho + kUnitRoundoff * std::fabs(v) + kEta)};
}

/// √a for a real argument x ≥ 0 (a sum of squares, say); â may be a rounded
/// value of either sign. With v = fl(√max(â, 0)):
///   |√â − √x| = |â − x|/(√â + √x) ≤ a.err/√â          (â > 0),
///   |√max(â,0) − √x| ≤ √|max(â,0) − x| ≤ √a.err       (always),
///   |v − √max(â,0)| ≤ u·v.
/// a.err/v is used for a.err/√â: v = √â(1 + δ), the factor is one more
/// rounding in the count. Error expression: a quotient, a square root, the
/// min, 2 additions, and the relative factor of v → k = 6.
inline Bounded sqrt(const Bounded& a) noexcept {
  const double arg = std::max(a.value, 0.0);
  const double v = std::sqrt(arg);
  const double via_derivative = v > 0.0 ? a.err / v : kInfinity;
  const double e = std::min(via_derivative, std::sqrt(a.err));
  return {v, up(e + kUnitRoundoff * v + kEta)};
}

/// The result v of one libm call (cos, sin, atan2, …) on exact arguments,
/// within kLibmUlps ulps of the real value f: |v − f| ≤ λ|f| with
/// λ = kLibmRelative, hence |v − f| ≤ λ|v|/(1 − λ); near zero, where ulps are
/// absolute (subnormal range), 2 ulps ≤ 2⁻¹⁰⁷³ < kEta.
/// Error expression: 1 product, 1 quotient, 1 addition → k = 3.
inline Bounded libm(double v) noexcept {
  return {v, up(kLibmRelative * std::fabs(v) / (1.0 - kLibmRelative) + kEta)};
}

}  // namespace gur::fast::mr
