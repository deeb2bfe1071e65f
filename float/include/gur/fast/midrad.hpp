// The interval module of gur::fast: midpoint-radius ("mid-rad") propagation
// of forward-error bounds on gur::fast::Bounded values, for composite float
// functions whose bound is easier to compose than to expand by hand, and the
// directed rounding and inf-sup intervals beside it. Three rule sets, each
// sound for its users as derived beside it; they differ in their rounding
// rules, and merging them would move every bound they produce by a few ulps
// (and the golden results and decisions taken on those bounds with them):
//   mr::        the a priori rules (this comment, below): C-faces, C-edges,
//               C-arcs, v_t, the float C-item list's coefficients;
//   mr::sharp:: the rules of the uncertainty functions (beta_max,
//               contact_vertex, contact_edge; private spelling unc::): sums
//               carry their exact rounding error (two-sum), exact operands
//               stay exact; see the comment at namespace sharp;
//   mr::Interval: inf-sup intervals rounded outward by one ulp per
//               operation, for the float C-item list's filters; see there.
// Shared: kUp, kEta, exact(), finite() and the directed steps
// next_up/next_down (cheap, ≥ 1 ulp) and step_up/step_down (exactly one ulp,
// std::nextafter; also used by sensed_radius and compare/'s checks).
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
#include <limits>
#include <optional>

#include "gur/fast/bounds.hpp"
#include "gur/fast/detail/expansion.hpp"
#include "gur/fast/geometry.hpp"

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
/// Whether both coordinates are finite.
inline bool finite(Vec2 p) noexcept { return std::isfinite(p.x) && std::isfinite(p.y); }

/// A double at least one ulp above / below x (directed rounding of one RN
/// result, whose error is at most half an ulp). Adding |x|·2⁻⁵² ≥ ulp(x)
/// (plus the smallest subnormal, for x = 0) and rounding to nearest gives at
/// least the next double, since x ± ulp(x) is representable and rounding is
/// monotone; this avoids a libm call on the hot path (it may step two ulps).
/// Infinities and NaN pass through.
inline double next_up(double x) noexcept { return x + (std::fabs(x) * 0x1p-52 + 0x1p-1074); }
inline double next_down(double x) noexcept { return x - (std::fabs(x) * 0x1p-52 + 0x1p-1074); }

/// The adjacent double above / below x (std::nextafter): fl(t) rounded to
/// nearest, then one step up (down), is at least (most) the real t, whatever
/// the binade (no double lies strictly between fl(t) and t on the side of the
/// step), subnormals included. Exactly one ulp: the tightest directed step.
inline double step_up(double x) noexcept {
  return std::nextafter(x, std::numeric_limits<double>::infinity());
}
inline double step_down(double x) noexcept {
  return std::nextafter(x, -std::numeric_limits<double>::infinity());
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

// ---------------------------------------------------------------------------
// Inf-sup intervals rounded outward, for the filters of the float C-item
// list (float/src/slice_partition_events.cpp: whether a point is certainly off a
// segment at a critical orientation). [lo, hi] stands for every real in it.
// Each end of a result is the rounded-to-nearest end of the exact operation
// moved one step outward (step_down / step_up), which contains the exact
// end: the four-product min/max of * and / is monotone in each product and
// rounding is monotone. An overflowed end is infinite; callers test
// finite() before trusting a result. Kept inf-sup (not mid-rad): the
// filters' decisions, and with them the critical orientations they keep,
// are a function of these exact ends.

struct Interval {
  double lo = 0.0, hi = 0.0;
};
inline Interval operator+(Interval a, Interval b) noexcept {
  return {step_down(a.lo + b.lo), step_up(a.hi + b.hi)};
}
inline Interval operator-(Interval a, Interval b) noexcept {
  return {step_down(a.lo - b.hi), step_up(a.hi - b.lo)};
}
inline Interval operator*(Interval a, Interval b) noexcept {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {step_down(*std::min_element(p, p + 4)), step_up(*std::max_element(p, p + 4))};
}
/// Whether 0 ∈ [lo, hi] (or an end is NaN).
inline bool has_zero(Interval a) noexcept { return !(a.lo > 0.0 || a.hi < 0.0); }
/// a / b, or nothing when b may contain zero.
inline std::optional<Interval> operator/(Interval a, Interval b) noexcept {
  if (has_zero(b)) return std::nullopt;
  const double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return Interval{step_down(*std::min_element(p, p + 4)), step_up(*std::max_element(p, p + 4))};
}
inline bool finite(Interval a) noexcept { return std::isfinite(a.lo) && std::isfinite(a.hi); }

// ---------------------------------------------------------------------------
// The sharp rules: those of the uncertainty functions (beta_max,
// contact_vertex, contact_edge, whose private header uncertainty_internal.hpp
// spells this namespace unc::). The same model as above; they differ from
// the a priori rules in three ways, each kept because the decisions of
// those functions depend on it:
//  - a sum carries its exact rounding error (two-sum) instead of u·|v|, so
//    an exact sum of exact operands is exact, and decisions on exactly
//    representable margins are exact;
//  - a product with an exact zero is an exact zero; a quotient by a divisor
//    that may vanish is unbounded (+∞) instead of a precondition;
//  - the underflow allowance kEta is added after the rounding-up factor,
//    eup(e) = e·kUp + kEta, instead of inside it (up(… + kEta)).
//
// Rounding of the bounds themselves: each error expression below is a few
// (≤ 12) additions, multiplications, divisions and square roots of
// non-negative doubles, so its computed value is at least (1 − u)^12 times
// the real expression; eup() multiplies by kUp = 1 + 16u (one more rounding)
// and (1 + 16u)(1 − u)^13 > 1; the final addition of kEta rounds up to at
// least e·kUp (adding a positive number to a non-negative double never
// rounds below it). Subtractions inside an error expression are only ever
// of two stored doubles (a single correctly rounded operation, relative
// error u like any other), never of a rounded intermediate.
//
// Underflow: inside the magnitude range of uncertainty.hpp no product or
// quotient of inputs falls below the normal range, but error terms (u·|v|,
// products of errors) can; every rule adds kEta = 2⁻¹⁰⁷², which covers the
// loss (≤ 2⁻¹⁰⁷⁵ each) of up to eight such roundings.
namespace sharp {

using mr::exact;
using mr::finite;
using mr::kEta;
using mr::kUp;
using mr::next_down;
using mr::next_up;

inline constexpr double u = kUnitRoundoff;
inline constexpr double kPi = 3.141592653589793;  // π_d < π < next_up(π_d)
inline constexpr double kHalfPi = 1.5707963267948966;

/// An error expression rounded up for its own evaluation, plus the underflow
/// allowance (see above).
inline double eup(double e) noexcept { return e * kUp + kEta; }

/// a ± b. The rounding error of fl(â ± b̂) is computed exactly by Knuth's
/// two-sum (exact for every finite sum, subnormals included), so
/// |fl(â ± b̂) − (x ± y)| ≤ |two-sum error| + a.err + b.err, and an exact sum
/// of exact operands has error 0.
inline Bounded add(const Bounded& a, const Bounded& b) noexcept {
  const eft::Pair s = eft::two_sum(a.value, b.value);
  const double r = std::fabs(s.lo);
  if (a.err == 0.0 && b.err == 0.0) return {s.hi, r};
  return {s.hi, eup(a.err + b.err + r)};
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

}  // namespace sharp

}  // namespace gur::fast::mr
