#include "gur/fast/contact_edge.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "contact_edge_internal.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/midrad.hpp"
#include "uncertainty_internal.hpp"

namespace gur::fast {

using unc::eup;
using unc::next_down;
using unc::next_up;
using unc::u;

const char* to_string(PairKind k) noexcept {
  switch (k) {
    case PairKind::bounds:
      return "bounds";
    case PairKind::no_bound:
      return "no_bound";
    case PairKind::uncertain:
      return "uncertain";
  }
  return "unknown";
}

const char* to_string(RangeKind k) noexcept {
  switch (k) {
    case RangeKind::nonempty:
      return "nonempty";
    case RangeKind::empty:
      return "empty";
    case RangeKind::uncertain:
      return "uncertain";
  }
  return "unknown";
}

namespace {

constexpr double kLam = kLibmRelative / (1.0 - kLibmRelative);
constexpr double kG2 = 2.0 * kUnitRoundoff / (1.0 - 2.0 * kUnitRoundoff);
const double kPiUp = std::nextafter(unc::kPi, 4.0);  // π_d < π < kPiUp

bool finite_all(std::initializer_list<double> xs) noexcept {
  for (double x : xs) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

}  // namespace

// Bounds of one pair (docs/float-uncertainty.md, "R_β, one pair"):
//   |r| : r̃ = fl(v − end) is within ρ = vertex_err + edge_err + u|r̃| of r;
//         hypot adds λ|r̃|.
//   kind: the margin |r| − fl(ε_e + ε_v) against its bound.
//   δ   : the angle of (e·r, e×r) is the angle from e to r. Computed from
//         the rounded ẽ, r̃ each component is within γ₂|ẽ||r̃| (the vector's
//         length is |ẽ||r̃|), which turns it by at most
//         angle_perturbation(√2γ₂|ẽ||r̃|, |ẽ||r̃|); ẽ and r̃ themselves are
//         within 2·edge_err + u|ẽ| and ρ of e and r, turning each by
//         angle_perturbation(·, |·|); atan2 adds λ|δ|. Negating both
//         components when e·r < 0 adds exactly π to the angle, so δ is
//         reduced modulo π with no rounding (and a wrong sign of a tiny e·r
//         only picks the other representative modulo π).
//   ξ   : arcsin of the enclosure of (ε_e + ε_v)/|r|, evaluated at both ends
//         (monotone; honest near 1).
//   The principal copy [δ − ξ, δ + ξ] is then rounded outward for `outer`
//   and inward for `inner` with next_down/next_up after each operation.
namespace {

// What both pairs of one observation share: the checked inputs, the edge
// vector, its norm, S = ε_e + ε_v and the turn of ẽ against e.
struct PairShared {
  bool ok = false;
  Vec2 e;
  double ne = 0.0;
  Bounded S;
  double e_turn = 0.0;
};

PairShared pair_shared(Vec2 edge_a, Vec2 edge_b, double edge_err, Vec2 v, double vertex_err,
                       double eps_e, double eps_v) noexcept {
  PairShared sh;
  sh.ok = finite_all({edge_a.x, edge_a.y, edge_b.x, edge_b.y, v.x, v.y, edge_err, vertex_err, eps_e,
                      eps_v}) &&
          eps_e >= 0.0 && eps_v >= 0.0 && edge_err >= 0.0 && vertex_err >= 0.0;
  if (!sh.ok) return sh;
  sh.e = edge_b - edge_a;
  sh.ne = unc::hyp(sh.e.x, sh.e.y) * (1.0 + kLam);
  sh.S = unc::add(unc::exact(eps_e), unc::exact(eps_v));
  sh.e_turn = unc::angle_perturbation(2.0 * edge_err + u * sh.ne, sh.ne * (1.0 - 2.0 * kLam));
  return sh;
}

PairBound pair_bound_of(const PairShared& sh, Vec2 end, double edge_err, Vec2 v,
                        double vertex_err) noexcept {
  PairBound p;
  if (!sh.ok) {
    p.kind = PairKind::uncertain;
    p.r_norm.err = p.delta.err = p.xi.err = p.beta_min.err = p.beta_max.err = kInfinity;
    p.outer_all = true;
    p.inner_all = false;
    p.inner_lo = 1.0;
    p.inner_hi = 0.0;
    return p;
  }
  using namespace unc;
  const Vec2 e = sh.e;
  const Vec2 r = v - end;
  const double ne = sh.ne;
  const double nr_raw = unc::hyp(r.x, r.y);
  const double rho = vertex_err + edge_err + u * nr_raw * (1.0 + kLam);
  p.r_norm = norm_of(r, rho);
  const Bounded S = sh.S;
  const Bounded m = sub(p.r_norm, S);
  if (m.value > m.err) {
    p.kind = PairKind::bounds;
  } else if (m.value <= -m.err) {
    p.kind = PairKind::no_bound;
  } else {
    p.kind = PairKind::uncertain;
  }

  // δ modulo π.
  const double dt = dot(e, r);
  const double cr = cross(e, r);
  const double sg = dt < 0.0 ? -1.0 : 1.0;
  const double delta = std::atan2(sg * cr, sg * dt);
  const double prod = ne * nr_raw * (1.0 - kLam);  // ≤ |ẽ||r̃|
  const double e_delta =
      eup(angle_perturbation(1.4142135624 * kG2 * ne * nr_raw * (1.0 + kLam), prod) + sh.e_turn +
          angle_perturbation(rho, nr_raw * (1.0 - kLam)) + kLam * std::fabs(delta));
  p.delta = {delta, e_delta};
  if (p.kind == PairKind::no_bound) {
    p.xi = {0.0, 0.0};
    p.beta_min = p.beta_max = {delta, e_delta};
    p.outer_all = p.inner_all = true;
    return p;
  }
  // ξ enclosure.
  const Bounded x = div(S, p.r_norm);
  Enclosure xe{0.0, kHalfPi};
  if (finite(x)) xe = asin_enclosure(x);
  xe.lo = std::max(xe.lo, 0.0);
  xe.hi = std::min(xe.hi, next_up(kHalfPi));
  const double xi = std::asin(std::clamp(x.value, 0.0, 1.0));
  p.xi = {xi, next_up(std::max(xi - xe.lo, xe.hi - xi))};
  p.beta_min = sub(p.delta, p.xi);
  p.beta_max = add(p.delta, p.xi);

  const bool delta_known = std::isfinite(e_delta) && e_delta < kHalfPi;
  // Outer: [δ_lo − ξ_hi, δ_hi + ξ_hi]; everything when δ is unknown, when
  // the pair may not bound β at all, or when the copy spans a period.
  if (!delta_known || p.kind == PairKind::uncertain) {
    p.outer_all = true;
  } else {
    p.outer_lo = next_down(next_down(delta - e_delta) - xe.hi);
    p.outer_hi = next_up(next_up(delta + e_delta) + xe.hi);
    p.outer_all = !(p.outer_hi - p.outer_lo < unc::kPi);
  }
  // Inner: [δ_hi − ξ_lo, δ_lo + ξ_lo] (a subset whichever way the pair
  // decision goes: if it does not bound β, every β is in).
  p.inner_all = false;
  if (delta_known) {
    p.inner_lo = next_up(next_up(delta + e_delta) - xe.lo);
    p.inner_hi = next_down(next_down(delta - e_delta) + xe.lo);
  } else {
    p.inner_lo = 1.0;
    p.inner_hi = 0.0;
  }
  return p;
}

}  // namespace

PairBound pair_bound(Vec2 edge_a, Vec2 edge_b, Vec2 end, double edge_err, Vec2 v, double vertex_err,
                     double eps_e, double eps_v) noexcept {
  PairShared sh = pair_shared(edge_a, edge_b, edge_err, v, vertex_err, eps_e, eps_v);
  sh.ok = sh.ok && std::isfinite(end.x) && std::isfinite(end.y);
  return pair_bound_of(sh, end, edge_err, v, vertex_err);
}

// Both pairs share the edge vector and its bounds: computed once, with the
// same operations as pair_bound() (identical results).
EdgeObservation edge_observation(const ObservedContact& o) noexcept {
  if (o.input != InputStatus::ok) {
    EdgeObservation obs;
    obs.input = o.input;
    return obs;
  }
  const PairShared sh = pair_shared(o.a, o.b, o.edge_err, o.v, o.vertex_err, o.eps_e, o.eps_v);
  return {o.input, pair_bound_of(sh, o.a, o.edge_err, o.v, o.vertex_err),
          pair_bound_of(sh, o.b, o.edge_err, o.v, o.vertex_err)};
}

// The radii's error enters S = ε_end + ε_v as its bound: every use of S
// (the pair's kind through |r| − S, ξ through S/|r|) then carries it.
EdgeObservation edge_observation(const ObservedContact& o, double eps_a, double eps_b,
                                 double radius_err) noexcept {
  if (o.input != InputStatus::ok) {
    EdgeObservation obs;
    obs.input = o.input;
    return obs;
  }
  PairShared sa = pair_shared(o.a, o.b, o.edge_err, o.v, o.vertex_err, eps_a, o.eps_v);
  PairShared sb = pair_shared(o.a, o.b, o.edge_err, o.v, o.vertex_err, eps_b, o.eps_v);
  const bool err_ok = radius_err >= 0.0 && std::isfinite(radius_err);
  sa.ok = sa.ok && err_ok;
  sb.ok = sb.ok && err_ok;
  if (radius_err > 0.0) {
    sa.S.err = mr::up(sa.S.err + radius_err);
    sb.S.err = mr::up(sb.S.err + radius_err);
  }
  return {o.input, pair_bound_of(sa, o.a, o.edge_err, o.v, o.vertex_err),
          pair_bound_of(sb, o.b, o.edge_err, o.v, o.vertex_err)};
}

bool BetaSet::contains(double beta) const noexcept {
  for (std::uint8_t i = 0; i < n; ++i) {
    if (iv[i].lo <= beta && beta <= iv[i].hi) return true;
  }
  return false;
}

namespace {

// A scratch list of intervals, larger than a BetaSet (left uninitialized:
// only the first n entries are ever read). Passed by reference: it is never
// copied on the hot path.
struct RawInterval {
  double lo;
  double hi;
};
struct Scratch {
  static constexpr std::size_t capacity = 2 * kBetaCapacity + 8;
  RawInterval iv[capacity];
  std::size_t n = 0;
  void push(RawInterval b) noexcept {
    if (n < capacity) iv[n++] = b;
  }
};

// The copies k = −2…2 of a principal interval, shifted by kπ and rounded
// outward (outer) or inward (inner). kπ lies in [kπ_d, kπ_up] for k > 0 and
// [kπ_up, kπ_d] for k < 0 (k·π_d and k·π_up are exact for |k| ≤ 2).
// Only the copies that can meet [lo_set, hi_set] are generated: the k with
// hi + kπ ≥ lo_set and lo + kπ ≤ hi_set, i.e. k from ⌈(lo_set − hi)/π⌉ to
// ⌊(hi_set − lo)/π⌋, within −2…2. The quotients are computed as products
// with fl(1/π_d): two roundings and the relative error of fl(1/π_d) against
// 1/π (< 2u) keep them within 4u·8 < 2⁻⁴⁸ of the real ones (|quotient| ≤ 8
// after clamping; beyond, the clamp only widens), far less than 2⁻³⁰, so
// widening them by 2⁻³⁰ before rounding can only add a copy, never drop one
// that meets the set (the intersection discards the extra).
// At most five copies: `copies` has room for them.
constexpr double kInvPi = 1.0 / unc::kPi;
int ceil_small(double x) noexcept {
  const int t = static_cast<int>(x);  // toward zero; |x| ≤ 9 here
  return t < x ? t + 1 : t;
}
int floor_small(double x) noexcept {
  const int t = static_cast<int>(x);
  return t > x ? t - 1 : t;
}
std::size_t periodic(double lo, double hi, bool outer, double lo_set, double hi_set,
                     RawInterval (&copies)[5]) noexcept {
  std::size_t n = 0;
  const double q_lo = std::clamp((lo_set - hi) * kInvPi, -8.0, 8.0) - 0x1p-30;
  const double q_hi = std::clamp((hi_set - lo) * kInvPi, -8.0, 8.0) + 0x1p-30;
  // (A NaN quotient, impossible for finite sets and copies, takes every copy.)
  const bool finite_q = std::isfinite(q_lo) && std::isfinite(q_hi);
  const int k_lo = finite_q ? std::max(-2, ceil_small(q_lo)) : -2;
  const int k_hi = finite_q ? std::min(2, floor_small(q_hi)) : 2;
  for (int k = k_lo; k <= k_hi; ++k) {
    const double kd = k * unc::kPi;
    const double ku = k * kPiUp;
    const double shift_low = k >= 0 ? kd : ku;   // ≤ kπ
    const double shift_high = k >= 0 ? ku : kd;  // ≥ kπ
    RawInterval b;
    if (outer) {
      b = {next_down(lo + shift_low), next_up(hi + shift_high)};
    } else {
      b = {next_up(lo + shift_high), next_down(hi + shift_low)};
    }
    if (b.lo <= b.hi && b.hi >= -4.0 && b.lo <= 4.0) {
      if (n > 0 && copies[n - 1].hi >= b.lo) {
        copies[n - 1].hi = std::max(copies[n - 1].hi, b.hi);  // overlapping copies
      } else {
        copies[n++] = b;
      }
    }
  }
  return n;
}

// Intersection of a set with a sorted disjoint list of m intervals.
void intersect(const BetaSet& a, const RawInterval* b, std::size_t m, Scratch& out) noexcept {
  out.n = 0;
  std::size_t i = 0, j = 0;
  while (i < a.n && j < m) {
    const double lo = std::max(a.iv[i].lo, b[j].lo);
    const double hi = std::min(a.iv[i].hi, b[j].hi);
    if (lo <= hi) out.push({lo, hi});
    if (a.iv[i].hi < b[j].hi) {
      ++i;
    } else {
      ++j;
    }
  }
}

// Back to at most kBetaCapacity intervals, written to `out` (its entries
// past n are zero): outer merges the closest neighbours (a superset), inner
// drops the shortest (a subset).
void reduce(Scratch& s, bool outer, BetaSet& out) noexcept {
  while (s.n > kBetaCapacity) {
    if (outer) {
      std::size_t best = 0;
      for (std::size_t k = 1; k + 1 < s.n; ++k) {
        if (s.iv[k + 1].lo - s.iv[k].hi < s.iv[best + 1].lo - s.iv[best].hi) best = k;
      }
      s.iv[best].hi = s.iv[best + 1].hi;
      for (std::size_t k = best + 1; k + 1 < s.n; ++k) s.iv[k] = s.iv[k + 1];
    } else {
      std::size_t best = 0;
      for (std::size_t k = 1; k < s.n; ++k) {
        if (s.iv[k].hi - s.iv[k].lo < s.iv[best].hi - s.iv[best].lo) best = k;
      }
      for (std::size_t k = best; k + 1 < s.n; ++k) s.iv[k] = s.iv[k + 1];
    }
    --s.n;
  }
  out.iv = {};
  for (std::size_t k = 0; k < s.n; ++k) out.iv[k] = {s.iv[k].lo, s.iv[k].hi};
  out.n = static_cast<std::uint8_t>(s.n);
}

// out = set ∩ (the copies of the pair's principal interval). `out` may not
// alias `set`.
void constrain(const BetaSet& set, const PairBound& p, bool outer, BetaSet& out) noexcept {
  const bool all = outer ? p.outer_all : p.inner_all;
  if (all) {
    out = set;
    return;
  }
  const double lo = outer ? p.outer_lo : p.inner_lo;
  const double hi = outer ? p.outer_hi : p.inner_hi;
  if (!(lo <= hi) || set.empty()) {  // an empty inner copy, or nothing left
    out = BetaSet{};
    return;
  }
  // The principal copy (k = 0) rounded as periodic() rounds it: when it
  // holds the whole set, so does the union of the copies, and the
  // intersection is the set itself (what the general path computes too).
  const double lo0 = outer ? next_down(lo + 0.0) : next_up(lo + 0.0);
  const double hi0 = outer ? next_up(hi + 0.0) : next_down(hi + 0.0);
  if (lo0 <= set.lo() && set.hi() <= hi0) {
    out = set;
    return;
  }
  RawInterval copies[5];
  const std::size_t m = periodic(lo, hi, outer, set.lo(), set.hi(), copies);
  Scratch s;
  intersect(set, copies, m, s);
  reduce(s, outer, out);
}

}  // namespace

BetaRange BetaRange::initial(const BetaMax& bm) noexcept {
  BetaRange r;
  r.outer.n = 1;
  if (bm.input != InputStatus::ok || !std::isfinite(bm.value.value)) {
    r.outer.iv[0] = {-kPiUp, kPiUp};
    return r;
  }
  const double hi = std::min(kPiUp, next_up(bm.value.value + bm.value.err));
  const double lo_in = std::max(0.0, std::min(unc::kPi, next_down(bm.value.value - bm.value.err)));
  r.outer.iv[0] = {-hi, hi};
  r.inner.n = 1;
  r.inner.iv[0] = {-lo_in, lo_in};
  return r;
}

RangeKind BetaRange::kind() const noexcept {
  if (outer.empty()) return RangeKind::empty;
  if (inner.empty()) return RangeKind::uncertain;
  return RangeKind::nonempty;
}

Bounded BetaRange::beta_m() const noexcept {
  if (outer.empty()) return {0.0, kInfinity};
  if (inner.empty()) return {outer.lo(), kInfinity};
  return {outer.lo(), next_up(inner.lo() - outer.lo())};
}

Bounded BetaRange::beta_M() const noexcept {
  if (outer.empty()) return {0.0, kInfinity};
  if (inner.empty()) return {outer.hi(), kInfinity};
  return {outer.hi(), next_up(outer.hi() - inner.hi())};
}

// β_e = (β_m + β_M)/2 with β_m ∈ [O.lo, I.lo], β_M ∈ [I.hi, O.hi]: the real
// midpoint is within ½·max(I.lo − O.lo, O.hi − I.hi) of the outer one; the
// sum rounds once (the halving is exact). With an empty inner, the real
// hull (if any) is inside the outer one: ½(O.hi − O.lo).
Bounded BetaRange::beta_e() const noexcept {
  if (observations == 0) return {0.0, 0.0};
  return detail::beta_e_observed(*this);
}

Bounded detail::beta_e_observed(const BetaRange& r) noexcept {
  const BetaSet& outer = r.outer;
  const BetaSet& inner = r.inner;
  if (outer.empty()) return {0.0, kInfinity};
  const double sum = outer.lo() + outer.hi();
  const double v = 0.5 * sum;
  const double spread = inner.empty()
                            ? 0.5 * (outer.hi() - outer.lo())
                            : 0.5 * std::max(inner.lo() - outer.lo(), outer.hi() - inner.hi());
  return {v, eup(spread + 0.5 * u * std::fabs(sum))};
}

Bounded BetaRange::width() const noexcept {
  if (outer.empty()) return {0.0, kInfinity};
  const double w = outer.hi() - outer.lo();
  const double w_in = inner.empty() ? 0.0 : inner.hi() - inner.lo();
  return {w, eup(w - w_in + u * w)};
}

namespace detail {

RangeKind update_into(const BetaRange& old, const EdgeObservation& obs, BetaRange& out) noexcept {
  if (obs.input != InputStatus::ok) {
    out = old;
    return old.kind();
  }
  BetaSet tmp;
  constrain(old.outer, obs.a, true, tmp);
  constrain(tmp, obs.b, true, out.outer);
  constrain(old.inner, obs.a, false, tmp);
  constrain(tmp, obs.b, false, out.inner);
  out.observations = old.observations + 1;
  return out.kind();
}

// The dilated update. Let W = [lo − δ_φ, hi + δ_φ] around the hull [lo, hi]
// of old's outer set: a β of old is in D(S) iff some β' ∈ S ∩ W lies within
// δ_φ of it, so old ∩ D(S) = old ∩ D(S ∩ W).
//   outer: T ⊇ S ∩ W' (W' ⊇ W, rounded outward), each interval of T dilated
//          outward (next_down/next_up after each rounded operation) and
//          overlapping ones merged: ⊇ D(S ∩ W); then ∩ old.outer;
//   inner: T ⊆ S (constrain() on any set gives a subset of S), each interval
//          dilated inward: ⊆ D(T) ⊆ D(S); then ∩ old.inner.
// Both then go through reduce() as in constrain() (a superset, a subset).
namespace {
void dilate_into(const BetaSet& t, double dphi, bool outer, const BetaSet& old,
                 BetaSet& out) noexcept {
  RawInterval grown[kBetaCapacity];
  std::size_t m = 0;
  for (std::uint8_t k = 0; k < t.n; ++k) {
    RawInterval b;
    if (outer) {
      b = {next_down(t.iv[k].lo - dphi), next_up(t.iv[k].hi + dphi)};
    } else {
      b = {next_up(t.iv[k].lo - dphi), next_down(t.iv[k].hi + dphi)};
    }
    if (!(b.lo <= b.hi)) continue;
    if (m > 0 && grown[m - 1].hi >= b.lo) {
      grown[m - 1].hi = std::max(grown[m - 1].hi, b.hi);
    } else {
      grown[m++] = b;
    }
  }
  Scratch s;
  intersect(old, grown, m, s);
  reduce(s, outer, out);
}
}  // namespace

RangeKind update_into_dilated(const BetaRange& old, const EdgeObservation& obs, double dphi,
                              BetaRange& out) noexcept {
  if (obs.input != InputStatus::ok) {
    out = old;
    return old.kind();
  }
  out.observations = old.observations + 1;
  if (old.outer.empty()) {
    out.outer = BetaSet{};
    out.inner = BetaSet{};
    return out.kind();
  }
  BetaSet window;
  window.n = 1;
  window.iv[0] = {next_down(old.outer.lo() - dphi), next_up(old.outer.hi() + dphi)};
  BetaSet tmp;
  BetaSet t;
  // periodic() only generates the copies within [−4, 4]; a wider window
  // (β_max + δ_φ > 4 − 2⁻⁴⁰, short edges and a large δ_φ) keeps the outer
  // set as it is (a superset).
  if (window.iv[0].lo < -4.0 || window.iv[0].hi > 4.0) {
    out.outer = old.outer;
  } else {
    constrain(window, obs.a, true, tmp);
    constrain(tmp, obs.b, true, t);
    dilate_into(t, dphi, true, old.outer, out.outer);
  }
  constrain(window, obs.a, false, tmp);
  constrain(tmp, obs.b, false, t);
  dilate_into(t, dphi, false, old.inner, out.inner);
  return out.kind();
}

}  // namespace detail

RangeUpdate update(const BetaRange& old, const EdgeObservation& obs) noexcept {
  RangeUpdate out;
  out.input = obs.input;
  out.kind = detail::update_into(old, obs, out.range);
  return out;
}

// d = n(ψ)·V: n is 1-Lipschitz in ψ and |n| = 1, so the errors of ψ and V
// cost err_ψ·|V| + err_V; evaluating fl(fl(cos ψ̃·x) + fl(sin ψ̃·y)) costs γ₅
// on each product (libm 4u and the product u) and u on the sum:
//   |d̃ − d| ≤ err_ψ(|Ṽ| + err_V) + err_V + γ₅|Ṽ| + u|d̃|.
namespace {
Bounded line_distance(const Bounded& psi, const BoundedPoint& v, detail::AngleTrig& t) noexcept {
  if (!t.valid || std::bit_cast<std::uint64_t>(t.psi) != std::bit_cast<std::uint64_t>(psi.value)) {
    t = {true, psi.value, std::cos(psi.value), std::sin(psi.value)};
  }
  const double c = t.c;
  const double s = t.s;
  const double d = c * v.p.x + s * v.p.y;
  const double nv = unc::hyp(v.p.x, v.p.y) * (1.0 + kLam);
  const double g5 = 5.0 * u / (1.0 - 5.0 * u);
  return {d, eup(psi.err * (nv + v.err) + v.err + g5 * nv + u * std::fabs(d))};
}
// The input checks and the angles ψ_W, ψ_T = ψ + β_e that both variants of
// estimated_edge() share: false, with `out` refused (zero values, +∞
// bounds), when o or the estimates are not accepted.
inline bool edge_angles(const ObservedContact& o, const Bounded& beta_e,
                        const BoundedPoint& vertex_estimate_W, EstimatedEdge& out) noexcept {
  InputStatus status = o.input;
  if (status == InputStatus::ok &&
      (!finite_all({beta_e.value, vertex_estimate_W.p.x, vertex_estimate_W.p.y}) ||
       std::isnan(beta_e.err) || std::isnan(vertex_estimate_W.err))) {
    status = InputStatus::not_finite;
  }
  if (status != InputStatus::ok) {
    out = EstimatedEdge{};
    out.input = status;
    out.psi_W.err = out.d_W.err = out.psi_T.err = out.d_T.err = kInfinity;
    return false;
  }
  out.input = InputStatus::ok;
  out.psi_W = unc::reduce_angle(unc::add(o.psi_W, beta_e));
  out.psi_T = unc::reduce_angle(unc::add(o.psi_T, beta_e));
  return true;
}
}  // namespace

namespace detail {

EstimatedEdge estimated_edge(const ObservedContact& o, const Bounded& beta_e,
                             const BoundedPoint& vertex_estimate_W,
                             const BoundedPoint& vertex_estimate_T, AngleTrig& trig_W,
                             AngleTrig& trig_T) noexcept {
  EstimatedEdge out;
  if (!edge_angles(o, beta_e, vertex_estimate_W, out)) return out;
  out.d_W = line_distance(out.psi_W, vertex_estimate_W, trig_W);
  out.d_T = line_distance(out.psi_T, vertex_estimate_T, trig_T);
  return out;
}

// The estimator's variant (contact_edge_internal.hpp). ψ and d in the
// edge's own frame ({W} for type-B, {T} for type-A) exactly as above, with
// the remembered cos/sin of that frame's angle; the other frame's distance
// from the rotation of φ_o instead of a second sincos:
//
// Type-B, d_T. With ψ = ψ_W + β_e (real), ψ_T + β_e = ψ − φ − π (2), so the
// real n_T = −R(φ)ᵀ n(ψ) and, for the real V (V_e in {W}) and c = (x, y) of
// c_o, d_T = n_T·R(φ)ᵀ(V − c) = −n(ψ)·(V − c). Computed
// d̃_T = −fl(ñ·D̃), ñ = (c̃, s̃) the libm cos/sin of ψ̃ = psi_W.value, D̃ =
// fl(Ṽ − c):
//   |ñ − n(ψ)| ≤ |ñ − n(ψ̃)| + |n(ψ̃) − n(ψ)| ≤ λ + e_ψ   (libm per component
//       within λ of a unit vector's components; a chord is at most its angle),
//   |D̃ − (V − c)| ≤ e_V + u|D̃| =: e_D   (one rounding per component),
//   |fl(ñ·D̃) − ñ·D̃| ≤ γ₂|ñ||D̃| ≤ γ₂(1 + λ)|D̃|,
// so |d̃_T − d_T| ≤ (λ + e_ψ + γ₂(1 + λ))|D̃| + e_D, e_ψ = psi_W.err.
//
// Type-A, d_W. ψ = ψ_T + β_e, n_W = −R(φ)n(ψ), d_W = n_W·V. Computed
// ñ_W = −fl(R̃(φ)ñ), ñ = (c̃, s̃) of ψ̃ = psi_T.value, R̃ the libm rotation:
// per component ((1 + λ)(1 + u)² − 1)(|ñ|) ≤ kNormalA·kNormMax as for the
// type-A C-face normal (cface.cpp), so
//   |ñ_W − n_W| ≤ λ + e_ψ + √2·kNormalA·kNormMax =: E,
//   |d̃_W − d_W| ≤ |ñ_W − n_W||Ṽ| + |n_W|e_V + γ₂|ñ_W||Ṽ| ≤ (E + γ₂(1 + E))|Ṽ| + e_V.
// Each bound is a handful of roundings of non-negative terms (eup covers
// them); |D̃| and |Ṽ| are the computed norms times (1 + λ).
void estimated_edge(const ObservedContact& o, const Bounded& beta_e,
                    const BoundedPoint& vertex_estimate_W, const BoundedPoint& vertex_estimate_T,
                    const Rotation& rot, AngleTrig& trig_own, EstimatedEdge& out) noexcept {
  if (!edge_angles(o, beta_e, vertex_estimate_W, out)) return;
  constexpr double kG2u = 2.0 * u / (1.0 - 2.0 * u);
  const Vec2 v = vertex_estimate_W.p;
  const double e_v = vertex_estimate_W.err;
  if (o.type == ContactType::B) {
    out.d_W = line_distance(out.psi_W, vertex_estimate_W, trig_own);
    const Vec2 n{trig_own.c, trig_own.s};
    const Vec2 d = v - o.c_o.position();
    const double nd = unc::hyp(d.x, d.y) * (1.0 + kLam);
    const double e_d = e_v + u * nd;
    out.d_T = {-dot(n, d), eup((kLam + out.psi_W.err + kG2u * (1.0 + kLam)) * nd + e_d)};
  } else {
    out.d_T = line_distance(out.psi_T, vertex_estimate_T, trig_own);
    const Vec2 n = -rot.apply(Vec2{trig_own.c, trig_own.s});
    const double big_e =
        eup(kLam + out.psi_T.err +
            1.4142135623730952 * cspace_bounds::kNormalA * cspace_bounds::kNormMax);
    const double nv = unc::hyp(v.x, v.y) * (1.0 + kLam);
    out.d_W = {dot(n, v), eup((big_e + kG2u * (1.0 + big_e)) * nv + e_v)};
  }
}

}  // namespace detail

EstimatedEdge estimated_edge(const ObservedContact& o, const Bounded& beta_e,
                             const BoundedPoint& vertex_estimate_W) noexcept {
  // V_e in {T} at c_o (only read when o and the estimate are accepted).
  const PointInT vt = to_frame_T(o.c_o, vertex_estimate_W);
  detail::AngleTrig tw, tt;
  return detail::estimated_edge(o, beta_e, vertex_estimate_W, vt.p, tw, tt);
}

}  // namespace gur::fast
