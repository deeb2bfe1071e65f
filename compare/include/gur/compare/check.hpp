// How one float result is held against the exact reference (docs/certification.md).
//
// A float value v with its a priori bound err claims |v − x| ≤ err, where x is
// the real value of the same definition on the same double inputs. The exact
// reference gives a certified enclosure [lo, hi] ∋ x. Then
//
//   certified  iff every point of [lo, hi] is within err of v
//              (so x is, whatever it is inside the enclosure);
//   violation  iff no point of [lo, hi] is within err of v
//              (so x is not: the claim is false);
//   undecided  otherwise: the enclosure is too wide to tell, and the caller
//              asks the reference again with more bits;
//   uncertain  when the float path said it does not know (err = +∞, or an
//              `uncertain` status or decision).
//
// Every comparison is exact: differences of doubles are compared with their
// rounding error (two-sum), Euclidean distances fall back to rational
// arithmetic when the floating-point evaluation cannot decide. Angles are
// compared on the circle: the enclosure is moved by the multiple of the
// period (2π or π, as each function documents its bound) that brings it
// nearest v, with the period itself enclosed.
//
// A float *decision* (empty or not, which case, parallel or not) is
// certified when it equals the exact one, uncertain when the float path said
// `uncertain`, a violation when it differs, and undecided when the
// reference could not decide at this precision (decided_at_phi = false).
#pragma once

#include <cstdint>
#include <limits>

#include "gur/exact/numbers.hpp"
#include "gur/fast/bounds.hpp"
#include "gur/fast/uncertainty.hpp"

namespace gur::compare {

/// The outcome of one comparison. `undecided` only ever lives between two
/// precisions: a campaign retries with more bits and reports what is still
/// undecided at the highest precision as `unresolved`.
enum class Outcome : std::uint8_t { certified, uncertain, violation, undecided };

/// "certified", "uncertain", "violation", "undecided".
const char* to_string(Outcome o) noexcept;

/// One comparison: its outcome and the error/bound ratio, an upper bound on
/// |v − x|/err (the distance from v to the farthest point of the enclosure,
/// over err): ≤ 1 when certified; 0 when the enclosure is v itself; +∞ when
/// err = 0 and it is not; NaN for decisions and uncertain values.
struct Check {
  Outcome outcome = Outcome::certified;
  double ratio = std::numeric_limits<double>::quiet_NaN();
};

/// Which period an angle's bound is taken modulo.
enum class Period : std::uint8_t { none, pi, two_pi };

/// v ± err against the enclosure x (the angle case moves x by a multiple of
/// the period first).
Check check_value(double v, double err, const exact::Enclosure& x, Period period = Period::none);
inline Check check_value(const fast::Bounded& b, const exact::Enclosure& x,
                         Period period = Period::none) {
  return check_value(b.value, b.err, x, period);
}

/// v ± err against exactly k·π (the reference knows the value is k·π, for
/// instance β_max = π when unbounded): decided with π to 39 digits, where an
/// enclosure by adjacent doubles could not tell.
Check check_multiple_of_pi(double v, double err, int k);

/// An enclosure whose ends are double-double sums: lo = lo_hi + lo_lo and
/// hi = hi_hi + hi_lo exactly. For references tighter than adjacent doubles
/// can express (a normal within 10⁻³⁰⁰ of (1, 0), say).
struct FineEnclosure {
  double lo_hi = 0.0;
  double lo_lo = 0.0;
  double hi_hi = 0.0;
  double hi_lo = 0.0;
};

/// v ± err against a fine enclosure (decided in rational arithmetic).
Check check_fine(double v, double err, const FineEnclosure& x);

/// Two checks of one float claim against two enclosures of the same real
/// value (the reference's own and a tightened one): certified when either
/// certifies, a violation when either refutes, else undecided.
/// `contradiction` is set when one certifies and the other refutes: the two
/// enclosures are disjoint, so one of them is wrong.
Check either(const Check& a, const Check& b, bool& contradiction);

/// A point with a Euclidean bound (fast::BoundedPoint) against a box: the
/// farthest corner within err (certified), the nearest point of the box
/// farther than err (violation).
Check check_point(fast::Vec2 p, double err, const exact::EnclosedPoint& x);
inline Check check_point(const fast::BoundedPoint& b, const exact::EnclosedPoint& x) {
  return check_point(b.p, b.err, x);
}

/// A point with a per-component bound against a box: both components.
Check check_components(fast::Vec2 p, double err, const exact::EnclosedPoint& x);

/// A decision: `float_uncertain` when the float path said uncertain;
/// `exact_decided` false when the reference could not decide at this
/// precision; `equal` whether the float decision is the exact one.
Check check_decision(bool float_uncertain, bool exact_decided, bool equal);

/// The combination of two checks of one quantity (for instance the two
/// pairs of an observation): the worse outcome (violation > undecided >
/// uncertain > certified) and the larger ratio.
Check worse(const Check& a, const Check& b);

/// An exact comparison of doubles (a, b, c finite): whether a − b ≤ c in real
/// arithmetic.
bool difference_at_most(double a, double b, double c) noexcept;

/// Enclosures of π and 2π by adjacent doubles.
inline constexpr exact::Enclosure kPi{0x1.921fb54442d18p+1, 0x1.921fb54442d19p+1};
inline constexpr exact::Enclosure kTwoPi{0x1.921fb54442d18p+2, 0x1.921fb54442d19p+2};

/// x moved by k periods (k·P with P enclosed), rounded outward.
exact::Enclosure shift(const exact::Enclosure& x, int k, Period period) noexcept;

}  // namespace gur::compare
