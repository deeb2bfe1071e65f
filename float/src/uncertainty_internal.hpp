// Private helpers of the uncertainty functions (beta_max, contact_vertex,
// contact_edge): midpoint-radius rules on Bounded values and directed
// rounding. Not installed; the public bound constants are in
// gur/fast/uncertainty.hpp.
//
// A Bounded b stands for a real x with |b.value − x| ≤ b.err. Each rule
// computes one operation on the values and a bound on the distance to the
// same operation on the reals, in the model of gur/fast/bounds.hpp.
//
// Rounding of the bounds themselves: each error expression below is a few
// (≤ 12) additions, multiplications, divisions and square roots of
// non-negative doubles, so its computed value is at least (1 − u)^12 times
// the real expression; eup() multiplies by kUp = 1 + 16u (one more rounding)
// and (1 + 16u)(1 − u)^13 > 1. Subtractions inside an error expression are
// only ever of two stored doubles (a single correctly rounded operation,
// relative error u like any other), never of a rounded intermediate.
//
// Underflow: inside the magnitude range of uncertainty.hpp no product or
// quotient of inputs falls below the normal range, but error terms (u·|v|,
// products of errors) can; every rule adds kEta = 2⁻¹⁰⁷², which covers the
// loss (≤ 2⁻¹⁰⁷⁵ each) of up to eight such roundings.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "gur/fast/bounds.hpp"
#include "gur/fast/geometry.hpp"

namespace gur::fast::unc {

inline constexpr double u = kUnitRoundoff;
inline constexpr double kUp = 1.0 + 16.0 * kUnitRoundoff;
inline constexpr double kEta = 0x1p-1072;
inline constexpr double kPi = 3.141592653589793;  // π_d < π < next_up(π_d)
inline constexpr double kHalfPi = 1.5707963267948966;

/// An error expression rounded up for its own evaluation (see above).
inline double eup(double e) noexcept { return e * kUp + kEta; }

/// A double at least one ulp above / below x (directed rounding of one RN
/// result, whose error is at most half an ulp). Adding |x|·2⁻⁵² ≥ ulp(x)
/// (plus the smallest subnormal, for x = 0) and rounding to nearest gives at
/// least the next double, since x ± ulp(x) is representable and rounding is
/// monotone; this avoids a libm call on the hot path. Infinities and NaN
/// pass through.
inline double next_up(double x) noexcept { return x + (std::fabs(x) * 0x1p-52 + 0x1p-1074); }
inline double next_down(double x) noexcept { return x - (std::fabs(x) * 0x1p-52 + 0x1p-1074); }

inline Bounded exact(double v) noexcept { return {v, 0.0}; }

inline bool finite(const Bounded& a) noexcept {
  return std::isfinite(a.value) && std::isfinite(a.err);
}
inline bool finite(Vec2 p) noexcept { return std::isfinite(p.x) && std::isfinite(p.y); }

/// a ± b. The rounding error of fl(â ± b̂) is computed exactly by Knuth's
/// two-sum (exact for every finite sum, subnormals included), so
/// |fl(â ± b̂) − (x ± y)| ≤ |two-sum error| + a.err + b.err, and an exact sum
/// of exact operands has error 0.
inline double two_sum_error(double a, double b, double s) noexcept {
  const double bv = s - a;
  const double av = s - bv;
  return (a - av) + (b - bv);
}
inline Bounded add(const Bounded& a, const Bounded& b) noexcept {
  const double v = a.value + b.value;
  const double r = std::fabs(two_sum_error(a.value, b.value, v));
  if (a.err == 0.0 && b.err == 0.0) return {v, r};
  return {v, eup(a.err + b.err + r)};
}
inline Bounded sub(const Bounded& a, const Bounded& b) noexcept {
  return add(a, Bounded{-b.value, b.err});
}

/// a·b: â·b̂ − x·y = â·η + y·ξ with |η| ≤ b.err, |ξ| ≤ a.err, |y| ≤ |b̂| + b.err:
/// |fl(â·b̂) − x·y| ≤ u·|fl(â·b̂)| + |â|·b.err + |b̂|·a.err + a.err·b.err.
/// A product with an exact zero is an exact zero.
inline Bounded mul(const Bounded& a, const Bounded& b) noexcept {
  const double v = a.value * b.value;
  if ((a.value == 0.0 && a.err == 0.0) || (b.value == 0.0 && b.err == 0.0)) return {v, 0.0};
  return {v, eup(std::fabs(a.value) * b.err + std::fabs(b.value) * a.err + a.err * b.err +
                 u * std::fabs(v))};
}

/// a/b, for |b̂| > b.err (else +∞): â/b̂ − x/y = ξ/b̂ − (x/y)·η/b̂ and
/// |x/y| ≤ X := (|â| + a.err)/(|b̂| − b.err), so
/// |fl(â/b̂) − x/y| ≤ u·|fl(â/b̂)| + (a.err + X·b.err)/|b̂|.
inline Bounded div(const Bounded& a, const Bounded& b) noexcept {
  const double ab = std::fabs(b.value);
  if (!(ab > b.err)) return {0.0, kInfinity};
  const double v = a.value / b.value;
  const double x_max = (std::fabs(a.value) + a.err) / (ab - b.err);
  return {v, eup((a.err + x_max * b.err) / ab + u * std::fabs(v))};
}

/// √a for a real x ≥ 0 within a.err of â (â may be rounded to either sign):
/// |√â − √x| ≤ a.err/√â (â > 0) and |√max(â,0) − √x| ≤ √a.err always;
/// sqrt itself rounds once (u·v).
inline Bounded sqrt(const Bounded& a) noexcept {
  const double v = std::sqrt(std::max(a.value, 0.0));
  const double via_derivative = v > 0.0 ? a.err / v : kInfinity;
  return {v, eup(std::min(via_derivative, std::sqrt(a.err)) + u * v)};
}

/// The smallest Bounded holding every listed enclosure [v − e, v + e].
inline Bounded hull(double lo, double hi) noexcept {
  const double mid = 0.5 * (lo + hi);
  return {mid, next_up(std::max(mid - lo, hi - mid))};
}

/// min and max are 1-Lipschitz in each argument (sup norm) and exact.
inline Bounded min(const Bounded& a, const Bounded& b) noexcept {
  return {std::min(a.value, b.value), std::max(a.err, b.err)};
}
inline Bounded max(const Bounded& a, const Bounded& b) noexcept {
  return {std::max(a.value, b.value), std::max(a.err, b.err)};
}

/// √(x² + y²) without hypot's overflow/underflow guards, which the
/// magnitude range of uncertainty.hpp makes unnecessary (no square overflows
/// below 2¹⁰⁰², none of a non-zero difference of inputs falls below 2⁻⁹⁰⁴).
/// Relative error: the squares and the sum are within γ₂ of x² + y², the
/// square root halves that and rounds once: ≤ (1 + γ₂)^½(1 + u) − 1 < 2.01u,
/// within the λ = kLibmRelative (4u) that every bound charges for a norm.
/// Outside that range (a sum of squares below 2⁻⁹⁰⁰ or above 2¹⁰⁰⁰) it falls
/// back to std::hypot.
inline double hyp(double x, double y) noexcept {
  const double s = x * x + y * y;
  if (!(s >= 0x1p-900 && s <= 0x1p+1000)) return s == 0.0 ? 0.0 : std::hypot(x, y);
  return std::sqrt(s);
}

/// Euclidean norm of a computed vector ṽ whose real counterpart v is within
/// ρ of it: ||ṽ| − |v|| ≤ ρ, and hypot is within λ = kLibmRelative of |ṽ|,
/// hence |fl(hypot(ṽ)) − |v|| ≤ ρ + λ·|ṽ| ≤ ρ + λ·n/(1 − λ).
inline Bounded norm_of(Vec2 v, double rho) noexcept {
  const double n = hyp(v.x, v.y);
  return {n, eup(rho + kLibmRelative * n / (1.0 - kLibmRelative))};
}

/// A computed difference b̃ − ã of two computed points, with the Euclidean
/// bound: each component is rounded once (|fl(t) − t| ≤ u|fl(t)|), so
/// |fl(b̃ − ã) − (b − a)| ≤ a.err + b.err + u·|fl(b̃ − ã)|.
struct BVec {
  Vec2 v;
  double err = 0.0;
};
inline BVec diff(Vec2 b, double b_err, Vec2 a, double a_err) noexcept {
  const Vec2 d = b - a;
  return {d, eup(a_err + b_err + u * hyp(d.x, d.y))};
}

/// A lower and an upper bound on the libm result f of a monotone function
/// whose computed value is f̃: |f̃ − f| ≤ λ|f| ≤ λ|f̃|/(1 − λ) (+ kEta near 0).
inline double libm_lower(double f) noexcept {
  return next_down(f - (kLibmRelative * std::fabs(f) / (1.0 - kLibmRelative) + kEta));
}
inline double libm_upper(double f) noexcept {
  return next_up(f + (kLibmRelative * std::fabs(f) / (1.0 - kLibmRelative) + kEta));
}

/// asin of a real argument x in [−1, 1] known to lie within a.err of â:
/// asin is increasing, so asin(x) ∈ [asin(lo), asin(hi)] with lo, hi the
/// ends of [â − a.err, â + a.err] ∩ [−1, 1], each rounded outward. The
/// bound is finite (asin is bounded) and honest near ±1, where its
/// derivative is unbounded: there it is of the order of √(2·a.err).
struct Enclosure {
  double lo = 0.0;
  double hi = 0.0;
};
inline Enclosure asin_enclosure(const Bounded& a) noexcept {
  const double lo = std::clamp(next_down(a.value - a.err), -1.0, 1.0);
  const double hi = std::clamp(next_up(a.value + a.err), -1.0, 1.0);
  return {std::max(libm_lower(std::asin(lo)), -kHalfPi - 1e-15),
          std::min(libm_upper(std::asin(hi)), kHalfPi + 1e-15)};
}
inline Bounded asin(const Bounded& a) noexcept {
  const double v = std::asin(std::clamp(a.value, -1.0, 1.0));
  const Enclosure e = asin_enclosure(a);
  return {v, next_up(std::max(v - e.lo, e.hi - v))};
}

/// An upper bound on the angle between a vector of length ≥ L > ρ and any
/// vector within ρ of it: asin(ρ/L) ≤ z/√((1 − z)(1 + z)), z = ρ/L
/// (asin z = ∫₀^z dt/√(1−t²) ≤ z/√(1 − z²)); +∞ when ρ ≥ L.
inline double angle_perturbation(double rho, double len) noexcept {
  if (!(rho < len)) return kInfinity;
  const double z = next_up(rho / len);
  if (!(z < 1.0)) return kInfinity;
  return eup(z / std::sqrt((1.0 - z) * (1.0 + z)));
}

/// atan2(y, x) in (−π, π]: atan2 returns −π_d for (−0, x < 0), which is
/// mapped to π_d (the same angle).
inline double angle_of(double y, double x) noexcept {
  const double a = std::atan2(y, x);
  return a == -kPi ? kPi : a;
}

/// Reduces a bounded angle to (−π, π]: remainder(v, 2π_d) is exact (IEEE
/// remainder), and the k = round(v/2π_d) turns removed are each off from 2π
/// by 2(π − π_d) < 2.45·10⁻¹⁶.
inline Bounded reduce_angle(const Bounded& a) noexcept {
  constexpr double kTwoPi = 2.0 * kPi;
  if (a.value <= kPi && a.value > -kPi) return a;
  double r = std::remainder(a.value, kTwoPi);  // in [−π_d, π_d] ⊂ (−π, π]
  if (r == -kPi) r = kPi;                      // the same angle, kept in (−π, π]
  const double turns = std::fabs(std::nearbyint((a.value - r) / kTwoPi));
  return {r, eup(a.err + (turns + 1.0) * 2.45e-16)};
}

}  // namespace gur::fast::unc
