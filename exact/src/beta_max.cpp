// β_max (10)–(11) in the exact reference, from the definition of SPEC §3 (the
// derivation is in the public header beta_max.hpp and in
// docs/exact-reference.md).
#include "gur/exact/beta_max.hpp"

#include <cmath>

#include "beta_max_internal.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

const char* to_string(BetaMaxCase c) noexcept {
  switch (c) {
    case BetaMaxCase::tangent:
      return "tangent";
    case BetaMaxCase::length:
      return "length";
    case BetaMaxCase::unbounded:
      return "unbounded";
  }
  return "unknown";
}

namespace detail {

BetaMaxData::BetaMaxData() : value(64), tangent_margin(64), unbounded_margin(64) {}

BetaMaxData beta_max_data(const Q2& a, const Q2& b, const Q& E, const Q& T, mpfr_prec_t p) {
  BetaMaxData d;
  d.e = b - a;
  d.m = norm2(d.e);
  const Q& m = d.m;
  const QS l = qs(Q(0), Q(1), m);           // l₀ = √m
  const QS L = qs(-Q(2) * T, Q(1), m);      // L = l₀ − 2ε_te
  const QS g = qs(-(T * T) - E * E, T, m);  // l₀ε_te − ε_te² − ε_e²
  const QS ub = qs(-(E + T), Q(1), m);      // l₀ − ε_e − ε_te
  d.tangent_margin = Ival(g, p);
  d.unbounded_margin = Ival(ub, p);
  const Q four_e2 = Q(4) * E * E;
  if (sign(g) >= 0) {
    // Tangent: the tangent point of D(e, 2ε_e) seen from the origin, at
    // length s = √(m − 4ε_e²) ≥ L, is feasible; sin β_max = 2ε_e/l₀.
    d.kind = BetaMaxCase::tangent;
    const Q k1 = m - four_e2;  // ≥ 0: g ≥ 0 implies l₀ ≥ 2ε_e
    d.C = qs(Q(0), Q(1), k1);
    d.S2 = qs(four_e2);
    d.cosv = qs(Q(0), Q(1), k1 / m);
    d.zero = sign(E) == 0;
    d.value = asin(Ival(Q(2) * E, p) / sqrt(Ival(m, p)));
    // Certificate: v* = (k1·e + 2ε_e·√k1·e⊥)/m is the tangent point: it lies
    // on the disk's boundary, the line through 0 along v* is at distance
    // exactly 2ε_e from e (so the disk lies on one side of it: no vector of
    // the disk turns further), |v*| = √k1 is within [L, l₀ + 2ε_te], and its
    // angle to e has the cosine cosv.
    const Q2 ep = perp_ccw(d.e);
    const QS2 v{qs(k1 * d.e.x / m, Q(2) * E * ep.x / m, k1),
                qs(k1 * d.e.y / m, Q(2) * E * ep.y / m, k1)};
    const QS2 v_minus_e = v - d.e;
    const bool on_boundary = cert_equal(norm2(v_minus_e), qs(four_e2));
    const QS cr = cross(v, d.e);
    const bool tangent = cert_equal(cr * cr, qs(four_e2) * norm2(v));
    const bool long_enough = cert_le(L, qs(Q(0))) || cert_le(L * L, qs(k1));
    const bool short_enough = cert_le(qs(k1), (l + qs(Q(2) * T)) * (l + qs(Q(2) * T)));
    const bool angle = cert_equal(dot(v, d.e), qs(k1));  // v*·e = k1 = |v*|·l₀·cos
    d.certified = on_boundary && tangent && long_enough && short_enough && angle;
  } else if (sign(ub) <= 0) {
    // Unbounded: the reversed direction −e is reached: a vector −t·ê with
    // t ≥ max(L, 0) (t > 0) inside D(e, 2ε_e) needs l₀ + t ≤ 2ε_e.
    d.kind = BetaMaxCase::unbounded;
    d.C = qs(Q(0), Q(-1), m);
    d.S2 = qs(Q(0));
    d.cosv = qs(Q(-1));
    d.pi = true;
    d.value = pi(p);
    const bool reach = sign(L) > 0 ? sign(qs(-(E + T), Q(1), m)) <= 0  // l₀ + L ≤ 2ε_e
                                   : m < four_e2;                      // some t > 0 fits
    d.certified = reach;
  } else {
    // Length: the best radius is L > 0: cos β_max = g(L) = (L² + m − 4ε_e²)/(2Ll₀).
    d.kind = BetaMaxCase::length;
    const QS num = L * L + qs(m - four_e2);
    const QS C = num / (qs(Q(2)) * L);  // l₀·cos β_max
    d.C = C;
    d.S2 = qs(m) - C * C;
    d.cosv = C / l;
    d.zero = false;
    // β = 2·asin(√((1 − cos β)/2)), exact argument: no cancellation.
    const QS half = qs(ratio(1, 2)) - qs(ratio(1, 2)) * d.cosv;
    d.value = Ival(Q(2), p) * asin(sqrt(Ival(half, p)));
    // Certificate: L > 0; the circle |w| = L meets the disk's boundary at the
    // angle whose cosine is cosv (law of cosines: L² + m − 2L·C = 4ε_e²);
    // |cosv| ≤ 1; and L ≥ s (or s² < 0), so that g is increasing on
    // [L, ∞) and L is the best radius.
    const bool positive = sign(L) > 0;
    const bool cosines = cert_equal(L * L + qs(m) - qs(Q(2)) * L * C, qs(four_e2));
    const bool in_range = cert_le(d.cosv, qs(Q(1))) && cert_le(qs(Q(-1)), d.cosv);
    const Q s2 = m - four_e2;
    const bool monotone = !cert_nonneg(qs(s2)) || cert_le(qs(s2), L * L);
    d.certified = positive && cosines && in_range && monotone;
  }
  return d;
}

}  // namespace detail

using namespace detail;

// ---------------------------------------------------------------------------
// β_max
// ---------------------------------------------------------------------------

BetaMax beta_max(fast::Vec2 a, fast::Vec2 b, double eps_e, double eps_te, unsigned bits) {
  BetaMax out;
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y) ||
      !std::isfinite(eps_e) || !std::isfinite(eps_te)) {
    out.input = InputStatus::not_finite;
    return out;
  }
  if (eps_e < 0.0 || eps_te < 0.0) {
    out.input = InputStatus::negative_radius;
    return out;
  }
  if (eps_te > eps_e) {
    out.input = InputStatus::tolerance_exceeds_radius;
    return out;
  }
  if (a == b) {
    out.input = InputStatus::degenerate_edge;
    return out;
  }
  const BetaMaxData d = beta_max_data({to_q(a.x), to_q(a.y)}, {to_q(b.x), to_q(b.y)}, to_q(eps_e),
                                      to_q(eps_te), working_prec(bits));
  out.kind = d.kind;
  out.value = to_enclosure(d.value);
  out.cos_value = str(d.cosv);
  out.tangent_margin = to_enclosure(d.tangent_margin);
  out.unbounded_margin = to_enclosure(d.unbounded_margin);
  out.certified = d.certified;
  return out;
}

BetaMax beta_max(const fast::EdgeFeature& e, unsigned bits) {
  return beta_max(e.a, e.b, e.eps, e.eps_t, bits);
}

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
