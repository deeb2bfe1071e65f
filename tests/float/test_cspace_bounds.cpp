// The constants of the C-space error bounds, recomputed the way the comments
// in float/src/cface.cpp and gur/fast/midrad.hpp derive them (after CGAL's
// compute_epsilon()): each shipped constant must be at least as large as its
// derivation. And the mid-rad rules checked one by one against long double.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <rapidcheck/catch.h>

#include "gur/fast/cspace.hpp"
#include "gur/fast/midrad.hpp"
#include "test_cspace_ref.hpp"

using namespace gur::fast;
using namespace gur::fast::cspace_bounds;
using cspace_test::gen_unit;
using ld = long double;

namespace {

// Every derivation is evaluated in long double (64-bit significand): the
// quantities are 1 + O(u) or O(u), and their long double rounding (2⁻⁶⁴
// relative) is far below the slack being tested.
constexpr ld kU = 0x1p-53L;
constexpr ld kLambda = static_cast<ld>(kLibmRelative);
constexpr ld kMu = 1.0L + 0x1p-40L;

ld pow1p(ld x, int n) {
  ld r = 1.0L;
  for (int i = 0; i < n; ++i) r *= 1.0L + x;
  return r;
}

// (1 + λ)(1 + u)^r − 1: one libm factor and r roundings on a monomial's path.
ld monomial(int r) { return (1.0L + kLambda) * pow1p(kU, r) - 1.0L; }

}  // namespace

TEST_CASE("cspace_bounds: the shipped constants are at least their derivations",
          "[bounds][cface]") {
  CHECK(kLambda == 4.0L * kU);  // the model of bounds.hpp: 2 ulps ≤ 4u relative
  // |n|² ≤ 1 + 2⁻⁴⁰ + 3u (the tolerance plus the rounding of fl(n·n)).
  CHECK(static_cast<ld>(kNormMax) >= std::sqrt(1.0L + kNormalUnitTolerance + 3.0L * kU));
  // d_f: u|d| (the final rounding), 5 roundings and one libm factor per
  // monomial, Σ|monomials| ≤ μP.
  CHECK(static_cast<ld>(kDistanceD) >= kU);
  CHECK(static_cast<ld>(kDistanceP) >= monomial(5) * kMu);
  // dd_f/dφ: 4 roundings per monomial.
  CHECK(static_cast<ld>(kSlopeP) >= monomial(4) * kMu);
  // Type-A normal: 2 roundings per monomial, |c m.x| + |s m.y| ≤ μ.
  CHECK(static_cast<ld>(kNormalA) >= monomial(2) * kMu);
  // ψ_W: the angle between n and n̂ (|n̂ − n| ≤ √2·e, |n| ≥ 1 − 2⁻⁴⁰) is at most
  // asin(√2·e/|n|); asin(x)/x grows with x, so the worst ratio is at
  // e = kPsiNormalMax.
  const ld n_min = 1.0L - 0x1p-40L;
  const ld x = std::sqrt(2.0L) * kPsiNormalMax / n_min;
  CHECK(static_cast<ld>(kPsiNormal) >= std::asin(x) / kPsiNormalMax);
  CHECK(static_cast<ld>(kPsiLibm) >= kLambda * cspace_test::kPiL / (1.0L - kLambda));
  // Input-error propagation: √2·μ for |Δm||p| + |m||Δp|, √2 for R(φ)Δm.
  CHECK(static_cast<ld>(kPropagate) >= std::sqrt(2.0L) * kMu);
  CHECK(static_cast<ld>(kPropagateNormalA) >= std::sqrt(2.0L));
  // The nominal normal from edge_feature(): (1 + u)³/((1 − u)(1 − λ)) − 1
  // relative per component; the distance adds the dot product's γ₂(1 + r).
  const ld r = pow1p(kU, 3) / ((1.0L - kU) * (1.0L - kLambda)) - 1.0L;
  CHECK(static_cast<ld>(kNominalNormal) >= r);
  const ld gamma2 = 2.0L * kU / (1.0L - 2.0L * kU);
  CHECK(static_cast<ld>(kNominalD) >= r + gamma2 * (1.0L + r));
  // Underflow: at most 6 products in a C-face formula, each ≤ 2⁻¹⁰⁷⁵, plus
  // the bound's own evaluation: kUnderflow ≥ 8·2⁻¹⁰⁷⁵.
  CHECK(static_cast<ld>(kUnderflow) >= 8.0L * 0x1p-1075L);
  // Tiny angles: (1, φ) is within relative φ²/2 of (cos φ, sin φ).
  CHECK(static_cast<ld>(kTinyAngle) * kTinyAngle / 2.0L <= kLambda);
  // Each term of a C-face bound passes through at most 8 roundings, which
  // mr::up covers; the constants' slack over their derivations (at least
  // 64u; the smallest, kPropagate over √2μ, is 4·10⁻³) comes on top.
  CHECK(static_cast<ld>(kPropagate) / (std::sqrt(2.0L) * kMu) - 1.0L >= 64.0L * kU);
  CHECK(static_cast<ld>(kDistanceP) / (monomial(5) * kMu) - 1.0L >= 64.0L * kU);
  CHECK(static_cast<ld>(kSlopeP) / (monomial(4) * kMu) - 1.0L >= 64.0L * kU);
  CHECK(static_cast<ld>(kNormalA) / (monomial(2) * kMu) - 1.0L >= 64.0L * kU);
}

TEST_CASE("midrad: kUp covers the roundings of every rule's error expression", "[bounds][midrad]") {
  // Roundings counted at each rule: add/sub 3, mul 7, div 9, sqrt 6, libm 3,
  // plus the multiplication by kUp itself.
  const int worst = 9 + 1;
  CHECK(mr::kUpCoversRoundings >= worst);
  CHECK(static_cast<ld>(mr::kUp) * pow1p(-kU, mr::kUpCoversRoundings) >= 1.0L);
  // kEta: the value's underflow (≤ 2⁻¹⁰⁷⁵) and up to six more in the error
  // expression and its scaling.
  CHECK(static_cast<ld>(mr::kEta) >= 7.0L * 0x1p-1075L);
}

namespace {

// A Bounded with a random value (log-uniform magnitude, sometimes 0 or
// subnormal) and a random error (0, tiny relative, or large relative).
rc::Gen<Bounded> gen_bounded() {
  return rc::gen::exec([] {
    const int kind = *rc::gen::inRange(0, 8);
    double v;
    if (kind == 0) {
      v = 0.0;
    } else if (kind == 1) {
      v = std::ldexp(*gen_unit(), -1070);
    } else {
      v = std::ldexp(*gen_unit(), *rc::gen::inRange(-300, 300));
    }
    double e;
    switch (*rc::gen::inRange(0, 3)) {
      case 0:
        e = 0.0;
        break;
      case 1:
        e = std::fabs(v) * std::ldexp(std::fabs(*gen_unit()), -*rc::gen::inRange(10, 60));
        break;
      default:
        e = std::fabs(v) * std::fabs(*gen_unit()) + std::ldexp(1.0, -*rc::gen::inRange(0, 1074));
    }
    return Bounded{v, e};
  });
}

// A real number within a's bound, in long double: value + t·err, t ∈ [−1, 1].
ld pick(const Bounded& a) {
  const ld t = *rc::gen::element(-1.0, 0.0, 1.0, *gen_unit());
  return static_cast<ld>(a.value) + t * static_cast<ld>(a.err);
}

bool covers(const Bounded& r, ld exact) {
  if (!mr::finite(r)) return true;  // no bound claimed (callers turn this into uncertain)
  return std::fabs(static_cast<ld>(r.value) - exact) <= static_cast<ld>(r.err);
}

}  // namespace

TEST_CASE("midrad: each rule's result covers the operation on every real within its inputs",
          "[bounds][midrad]") {
  rc::prop("add, sub, mul, div, sqrt and libm are sound against long double", [] {
    const Bounded a = *gen_bounded(), b = *gen_bounded();
    const ld x = pick(a), y = pick(b);
    RC_ASSERT(covers(mr::add(a, b), x + y));
    RC_ASSERT(covers(mr::sub(a, b), x - y));
    RC_ASSERT(covers(mr::mul(a, b), x * y));
    if (mr::nonzero(b)) RC_ASSERT(covers(mr::div(a, b), x / y));
    const Bounded s{std::fabs(a.value), a.err};
    const ld xs = std::max(0.0L, pick(s));
    RC_ASSERT(covers(mr::sqrt(s), std::sqrt(xs)));
    const double arg = std::ldexp(*gen_unit(), *rc::gen::inRange(-1074, 40));
    RC_ASSERT(covers(mr::libm(std::cos(arg)), std::cos(static_cast<ld>(arg))));
    RC_ASSERT(covers(mr::libm(std::sin(arg)), std::sin(static_cast<ld>(arg))));
  });
}

TEST_CASE("midrad: a zero error stays zero only where the operation is exact", "[midrad]") {
  // The rules never claim exactness: even exact inputs get u|v| + kEta.
  const Bounded one = mr::exact(1.0), third = mr::exact(3.0);
  const Bounded q = mr::div(one, third);
  CHECK(q.err > 0.0);
  CHECK(std::fabs(static_cast<ld>(q.value) - 1.0L / 3.0L) <= q.err);
  CHECK(mr::neg(q).err == q.err);
  CHECK_FALSE(mr::nonzero({1e-300, 1e-300}));
  CHECK(mr::nonzero({1e-300, 0.0}));
}
