// The comparison rules of gur::compare (check.hpp): hand-made float claims
// against hand-made enclosures, each outcome derived in its comment.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "gur/compare/check.hpp"
#include "gur/exact/numbers.hpp"

using gur::compare::Check;
using gur::compare::check_components;
using gur::compare::check_decision;
using gur::compare::check_fine;
using gur::compare::check_multiple_of_pi;
using gur::compare::check_point;
using gur::compare::check_value;
using gur::compare::difference_at_most;
using gur::compare::either;
using gur::compare::FineEnclosure;
using gur::compare::Outcome;
using gur::compare::Period;
using gur::exact::Enclosure;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPiD = 3.141592653589793;  // fl(π) < π
double next_up(double x) { return std::nextafter(x, kInf); }
double next_down(double x) { return std::nextafter(x, -kInf); }
}  // namespace

TEST_CASE("check_value: inside, outside and straddling the bound", "[check]") {
  // 1 ± 0.5 against [1.25, 1.5]: every point within 0.5 of 1.
  Check c = check_value(1.0, 0.5, {1.25, 1.5});
  CHECK(c.outcome == Outcome::certified);
  CHECK(c.ratio == 0.5 / 0.5);
  // 1 ± 0.5 against [1.75, 2]: no point within 0.5.
  CHECK(check_value(1.0, 0.5, {1.75, 2.0}).outcome == Outcome::violation);
  // 1 ± 0.5 against [1.25, 1.75]: some points within, some not.
  CHECK(check_value(1.0, 0.5, {1.25, 1.75}).outcome == Outcome::undecided);
  // The ends count as inside: [0.5, 1.5] is exactly the claim.
  CHECK(check_value(1.0, 0.5, {0.5, 1.5}).outcome == Outcome::certified);
  // An infinite bound is the float path saying it does not know.
  CHECK(check_value(1.0, kInf, {7.0, 8.0}).outcome == Outcome::uncertain);
  // A NaN value with a finite bound can hold nothing.
  CHECK(check_value(std::nan(""), 1.0, {0.0, 0.0}).outcome == Outcome::violation);
  // An exact match with a zero bound: ratio 0.
  c = check_value(0.25, 0.0, {0.25, 0.25});
  CHECK(c.outcome == Outcome::certified);
  CHECK(c.ratio == 0.0);
  CHECK(check_value(0.25, 0.0, {0.25, next_up(0.25)}).outcome == Outcome::undecided);
}

TEST_CASE(
    "check_value and check_point decide with the enclosure's tails a bound that ends inside one "
    "ulp",
    "[check]") {
  // x = [1, 1 + 2⁻⁵²] refined by tails ±2⁻⁶⁰ to [1 + 2⁻⁶⁰, 1 + 2⁻⁵² − 2⁻⁶⁰].
  const Enclosure x{1.0, 1.0 + 0x1p-52, 0x1p-60, -0x1p-60};
  const Enclosure coarse{x.lo, x.hi};
  // 1 ± (2⁻⁵² − 2⁻⁶¹): the refined hi − 1 = 2⁻⁵² − 2⁻⁶⁰ is within the bound,
  // the coarse hi − 1 = 2⁻⁵² is not, and the coarse lo is the value itself.
  const double err_in = 0x1p-52 - 0x1p-61;
  CHECK(check_value(1.0, err_in, x).outcome == Outcome::certified);
  CHECK(check_value(1.0, err_in, coarse).outcome == Outcome::undecided);
  // 1 ± 2⁻⁶¹: the refined lo − 1 = 2⁻⁶⁰ exceeds the bound (no point of x is
  // within it); the coarse lo = 1 is.
  CHECK(check_value(1.0, 0x1p-61, x).outcome == Outcome::violation);
  CHECK(check_value(1.0, 0x1p-61, coarse).outcome == Outcome::undecided);
  // The same in a box (y exact): the farthest corner is 2⁻⁵² − 2⁻⁶⁰ away.
  CHECK(check_point({1.0, 0.0}, err_in, {x, {0.0, 0.0}}).outcome == Outcome::certified);
  CHECK(check_point({1.0, 0.0}, err_in, {coarse, {0.0, 0.0}}).outcome == Outcome::undecided);
  CHECK(check_point({1.0, 0.0}, 0x1p-61, {x, {0.0, 0.0}}).outcome == Outcome::violation);
  // Modulo 2π (one turn away: the rational path with bounds on 2π and the
  // refined ends): fl(1 + fl(2π)) is within 10⁻¹⁵ of every point of x + 2π.
  CHECK(check_value(1.0 + 2.0 * kPiD, 1e-15, x, Period::two_pi).outcome == Outcome::certified);
}

TEST_CASE("the reference's enclosures carry tails: 1/3 decides a float claim within an ulp",
          "[check]") {
  // enclose("1/3") at 256 bits: [fl↓(1/3), fl↑(1/3)] one ulp wide, with
  // tails that put its refined ends within 2⁻²⁵⁰ of 1/3.
  const Enclosure third = gur::exact::enclose("1/3", 256);
  CHECK(third.lo < third.hi);
  CHECK(third.lo_tail > 0.0);
  CHECK(third.hi_tail < 0.0);
  CHECK(third.lo_tail < 0x1p-54);
  CHECK(third.hi_tail > -0x1p-54);
  // v = fl(1/3) = (2⁵⁴ − 1)/(3·2⁵⁴) is 1/(3·2⁵⁴) ≈ 1.8504e-17 below 1/3.
  const double v = 1.0 / 3.0;
  CHECK(check_value(v, 1.8505e-17, third).outcome == Outcome::certified);
  CHECK(check_value(v, 1.8503e-17, third).outcome == Outcome::violation);
  // Without the tails, one ulp (5.55e-17) cannot decide either claim.
  CHECK(check_value(v, 1.8505e-17, {third.lo, third.hi}).outcome == Outcome::undecided);
  CHECK(check_value(v, 1.8503e-17, {third.lo, third.hi}).outcome == Outcome::undecided);
}

TEST_CASE("check_value: differences are compared exactly, not rounded", "[check]") {
  // v = 1 against [1, 1 + 2⁻⁵²]: hi − v = 2⁻⁵² exceeds err = 2⁻⁵³ (some
  // points are farther than err, some not) and equals err = 2⁻⁵².
  CHECK(check_value(1.0, 0x1p-53, {1.0, 1.0 + 0x1p-52}).outcome == Outcome::undecided);
  CHECK(check_value(1.0, 0x1p-52, {1.0, 1.0 + 0x1p-52}).outcome == Outcome::certified);
  // a − b ≤ c with a − b rounding to c but exactly above it: 1 − (−2⁻⁶⁰) =
  // 1 + 2⁻⁶⁰ rounds to 1, so fl(a − b) ≤ 1 would wrongly hold.
  CHECK_FALSE(difference_at_most(1.0, -0x1p-60, 1.0));
  CHECK(difference_at_most(1.0, 0x1p-60, 1.0));
}

TEST_CASE("check_value: angles modulo 2π and π", "[check]") {
  // π_d ± 1e-15 against an enclosure of −π (the same angle on the circle).
  const Enclosure minus_pi{-next_up(kPiD), -kPiD};
  CHECK(check_value(kPiD, 1e-15, minus_pi, Period::two_pi).outcome == Outcome::certified);
  CHECK(check_value(kPiD, 1e-15, minus_pi, Period::none).outcome == Outcome::violation);
  // A line orientation near π/2 against one near −π/2 (modulo π).
  const double h = 1.5707963267948966;
  CHECK(check_value(h, 1e-15, {-next_up(h), -h}, Period::pi).outcome == Outcome::certified);
  CHECK(check_value(h, 1e-15, {-next_up(h), -h}, Period::two_pi).outcome == Outcome::violation);
  // An enclosure as wide as the period says nothing.
  CHECK(check_value(0.0, 1.0, {-4.0, 4.0}, Period::two_pi).outcome == Outcome::undecided);
}

TEST_CASE("check_multiple_of_pi: the real π, not its double", "[check]") {
  // π − π_d ≈ 1.2246e-16: π_d ± 1.3e-16 holds π, π_d ± 1.2e-16 does not.
  CHECK(check_multiple_of_pi(kPiD, 1.3e-16, 1).outcome == Outcome::certified);
  CHECK(check_multiple_of_pi(kPiD, 1.2e-16, 1).outcome == Outcome::violation);
  // An enclosure by adjacent doubles could not tell either apart.
  CHECK(check_value(kPiD, 1.3e-16, {kPiD, next_up(kPiD)}).outcome == Outcome::undecided);
  CHECK(check_multiple_of_pi(-2 * kPiD, 2.5e-16, -2).outcome == Outcome::certified);
  CHECK(check_multiple_of_pi(0.0, 0.0, 0).outcome == Outcome::certified);
}

TEST_CASE("check_fine: enclosures finer than adjacent doubles", "[check]") {
  // The real value is within [1 − 2⁻³⁰⁰, 1]: 1 ± 2⁻¹⁰⁰ holds it although
  // the nearest double enclosure [1 − 2⁻⁵³, 1] does not fit in the bound.
  const FineEnclosure x{1.0, -0x1p-300, 1.0, 0.0};
  CHECK(check_fine(1.0, 0x1p-100, x).outcome == Outcome::certified);
  CHECK(check_value(1.0, 0x1p-100, {next_down(1.0), 1.0}).outcome == Outcome::undecided);
  // 1 + 2⁻⁵² ± 2⁻¹⁰⁰ misses it.
  CHECK(check_fine(1.0 + 0x1p-52, 0x1p-100, x).outcome == Outcome::violation);
}

TEST_CASE("check_point: Euclidean bounds on boxes, with a rational tie-break", "[check]") {
  // (0, 0) ± 5 against the box [3, 3] × [4, 4]: the point (3, 4) at distance 5.
  CHECK(check_point({0.0, 0.0}, 5.0, {{3.0, 3.0}, {4.0, 4.0}}).outcome == Outcome::certified);
  CHECK(check_point({0.0, 0.0}, next_down(5.0), {{3.0, 3.0}, {4.0, 4.0}}).outcome ==
        Outcome::violation);
  // A box straddling the circle of radius 5.
  CHECK(check_point({0.0, 0.0}, 5.0, {{3.0, 4.0}, {3.0, 4.0}}).outcome == Outcome::undecided);
  // Per-component bounds: 0.5 in x and y, the box's corner at (0.5, 0.5).
  CHECK(check_components({0.0, 0.0}, 0.5, {{0.0, 0.5}, {-0.5, 0.0}}).outcome == Outcome::certified);
  CHECK(check_point({0.0, 0.0}, 0.5, {{0.0, 0.5}, {-0.5, 0.0}}).outcome == Outcome::undecided);
}

TEST_CASE("check_decision and either", "[check]") {
  CHECK(check_decision(true, true, false).outcome == Outcome::uncertain);
  CHECK(check_decision(false, true, true).outcome == Outcome::certified);
  CHECK(check_decision(false, true, false).outcome == Outcome::violation);
  CHECK(check_decision(false, false, false).outcome == Outcome::undecided);
  bool contradiction = false;
  const Check cert{Outcome::certified, 0.5}, undec{Outcome::undecided, 2.0},
      viol{Outcome::violation, 3.0};
  CHECK(either(undec, cert, contradiction).outcome == Outcome::certified);
  CHECK_FALSE(contradiction);
  CHECK(either(undec, viol, contradiction).outcome == Outcome::violation);
  CHECK_FALSE(contradiction);
  either(cert, viol, contradiction);
  CHECK(contradiction);
}
