#include "gur/fast/beta_max.hpp"

#include <algorithm>
#include <cmath>

#include "uncertainty_internal.hpp"

namespace gur::fast {

const char* to_string(BetaMaxCase c) noexcept {
  switch (c) {
    case BetaMaxCase::tangent:
      return "tangent";
    case BetaMaxCase::length:
      return "length";
    case BetaMaxCase::unbounded:
      return "unbounded";
    case BetaMaxCase::uncertain:
      return "uncertain";
  }
  return "unknown";
}

namespace {

// π as a Bounded: π_d with |π − π_d| < 1.23·10⁻¹⁶.
constexpr Bounded kPiBounded{unc::kPi, 1.3e-16};

BetaMax refused(InputStatus s) noexcept {
  BetaMax r;
  r.input = s;
  r.value = {0.0, kInfinity};
  r.tangent_margin = {0.0, kInfinity};
  r.unbounded_margin = {0.0, kInfinity};
  return r;
}

}  // namespace

// Bounds. Every quantity is composed from the midpoint-radius rules unc::
// (mr::sharp of gur/fast/midrad.hpp, each rule's bound derived beside it), starting
// from l₀ ± l0_err and the exact radii:
//   unbounded margin m = l₀ − fl(ε_e + ε_te): two roundings,
//     |m̃ − m| ≤ l0_err + u|ε_e + ε_te| + u|m̃| (+ the rules' slack);
//   tangent margin g = ε_te·(l₀ − ε_te) − ε_e² (the form without the
//     cancellation-prone l₀ε_te − ε_te²): four roundings;
//   tangent value arcsin(2ε_e/l₀): a quotient, then arcsin evaluated at both
//     ends of the argument's enclosure (monotone; finite and honest near 1,
//     where the derivative is unbounded);
//   length value 2·arcsin(√((ε_e − ε_te)(ε_e + ε_te) / (l₀(l₀ − 2ε_te)))):
//     products, a quotient, the square root rule, the arcsin enclosure.
// Decisions: a case is taken only when its margin is farther from zero than
// its bound; otherwise kind = uncertain and value is the hull of the
// enclosures of the cases still possible (so the real β_max, whichever case
// holds, is always within value ± err).
BetaMax beta_max(double l0, double eps_e, double eps_te, double l0_err) noexcept {
  if (!std::isfinite(l0) || !std::isfinite(eps_e) || !std::isfinite(eps_te) ||
      !std::isfinite(l0_err)) {
    return refused(InputStatus::not_finite);
  }
  if (l0 < 0.0 || eps_e < 0.0 || eps_te < 0.0 || l0_err < 0.0) {
    return refused(InputStatus::negative_radius);
  }
  if (eps_te > eps_e) return refused(InputStatus::tolerance_exceeds_radius);
  if (!in_observation_range(l0) || !in_observation_range(eps_e) || !in_observation_range(eps_te) ||
      l0_err > kObservationMaxMagnitude) {
    return refused(InputStatus::out_of_range);
  }

  using namespace unc;
  BetaMax r;
  const Bounded L{l0, l0_err};
  const Bounded ee = exact(eps_e);
  const Bounded et = exact(eps_te);
  r.unbounded_margin = sub(L, add(ee, et));
  r.tangent_margin = sub(mul(et, sub(L, et)), mul(ee, ee));

  const Bounded& m = r.unbounded_margin;
  const Bounded& g = r.tangent_margin;
  const bool surely_unbounded = m.value <= -m.err;
  const bool surely_bounded = m.value > m.err;
  const bool surely_tangent = g.value >= g.err;
  const bool surely_length = g.value < -g.err;

  if (surely_unbounded) {
    r.kind = BetaMaxCase::unbounded;
    r.value = kPiBounded;
    return r;
  }
  // Tangent case: arcsin(2ε_e/l₀) (2ε_e is exact).
  auto tangent_value = [&]() noexcept { return asin(div(exact(2.0 * eps_e), L)); };
  // Length case: 2·arcsin(√y), y = (ε_e − ε_te)(ε_e + ε_te)/(l₀(l₀ − 2ε_te)).
  auto length_value = [&]() noexcept {
    const Bounded num = mul(sub(ee, et), add(ee, et));
    const Bounded den = mul(L, sub(L, exact(2.0 * eps_te)));
    const Bounded y = div(num, den);
    if (!finite(y)) return Bounded{kHalfPi, kInfinity};
    const Bounded half = asin(sqrt(y));
    return Bounded{2.0 * half.value, 2.0 * half.err};  // scaling by 2 is exact
  };
  if (surely_bounded && surely_tangent) {
    r.kind = BetaMaxCase::tangent;
    r.value = tangent_value();
    return r;
  }
  if (surely_bounded && surely_length) {
    r.kind = BetaMaxCase::length;
    r.value = length_value();
    return r;
  }
  r.kind = BetaMaxCase::uncertain;
  double lo = kInfinity;
  double hi = -kInfinity;
  auto include = [&](const Bounded& b) noexcept {
    lo = std::min(lo, next_down(b.value - b.err));
    hi = std::max(hi, next_up(b.value + b.err));
  };
  if (!surely_bounded) include(kPiBounded);
  if (!surely_length) include(tangent_value());
  if (!surely_tangent) include(length_value());
  // β_max ≤ π: the hull is clamped to the double above π_d (π_d < π <
  // next_up(π_d)); fl(π_d + 1.3·10⁻¹⁶) would round back to π_d < π and
  // leave the real π = β_max of an unbounded edge outside the hull.
  lo = std::max(lo, 0.0);
  hi = std::min(hi, next_up(kPiBounded.value + kPiBounded.err));
  r.value = hull(lo, hi);
  return r;
}

BetaMax beta_max(const EdgeFeature& e) noexcept {
  if (!unc::finite(e.a) || !unc::finite(e.b)) return refused(InputStatus::not_finite);
  if (e.a == e.b) return refused(InputStatus::degenerate_edge);
  const Bounded l0 = edge_length(e.a, e.b);
  return beta_max(l0.value, e.eps, e.eps_t, l0.err);
}

BetaMax beta_max(const ObservedContact& o) noexcept {
  if (o.input != InputStatus::ok) return refused(o.input);
  return beta_max(o.l0.value, o.eps_e, o.eps_te, o.l0.err);
}

}  // namespace gur::fast
