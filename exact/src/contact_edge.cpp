// R_β (17)–(28) from the definition: the exact set of deviations β such that
// a line of orientation (nominal + β) meets the three disks of every
// observation, with |β| ≤ β_max (see contact_edge.hpp for the method); the
// estimated edge (29)–(30); then type-A's R_β under a sensing tolerance
// (SPEC §6, sensing.hpp).
#include "contact_edge_internal.hpp"

#if !defined(GUR_EXACT_TWIN)
#include <CGAL/CORE_Expr.h>
#endif

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "gur/exact/sensing.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

const char* to_string(PairKind k) noexcept {
  return k == PairKind::bounds ? "bounds" : k == PairKind::no_bound ? "no_bound" : "unknown";
}

const char* to_string(RangeKind k) noexcept {
  return k == RangeKind::nonempty ? "nonempty" : k == RangeKind::empty ? "empty" : "unknown";
}

namespace detail {

Pair::Pair() : eta(64) {}
Breakpoint::Breakpoint() : angle(64), widening(64) {}

namespace {

// An enclosure of an exact value whose sign is right: a non-zero value is
// never enclosed by an interval containing 0 (the precision is raised).
Ival sure(const QS& x, mpfr_prec_t p) {
  Ival r(x, p);
  if (sign(x) == 0) return r;
  while (r.has_zero()) {
    raising_precision();
    p *= 2;
    if (p > (1 << 22)) throw std::runtime_error("gur::exact: cannot separate a value from 0");
    r = Ival(x, p);
  }
  return r;
}

// sign(√z·B − T) for z ≥ 0 (any Q(√k)), B rational, T in any Q(√k').
#if defined(GUR_EXACT_TWIN)
int sign_sqrt_times(const QS& z, const Q& B, const QS& T) {
  if (z.v.sup() < 0.0) throw std::logic_error("gur::exact: √ of a negative number");
  const Q root(CGAL::sqrt(Q::I(std::max(0.0, z.v.inf()), z.v.sup())));
  return sign(root * B - T.v);
}
#else
int sign_sqrt_times(const QS& z, const Q& B, const QS& T) {
  const int sl = sign(z) > 0 ? sign(B) : 0;
  const int st = sign(T);
  if (sl == 0) return -st;
  if (st == 0) return sl;
  if (sl != st) return sl;
  const int s = compare((B * B) * z, T * T);  // |√z·B|² against |T|²
  if (s > 0) return sl;
  if (s < 0) return -sl;
  return 0;
}
#endif

#if defined(GUR_EXACT_TWIN)
// The twin's intervals are their own filter: CGAL::sqrt rounds outward, and
// a comparison they do not decide throws.
const Q& expr(const Q& q) { return q; }
Q sqrt_of(const Q& q) { return Q(CGAL::sqrt(q.iv())); }
int sign_of(const Q& q) { return sign(q); }
int cmp_of(const Q& x, const Q& y) { return sign(x - y); }

// ⌊log₂|q|⌋ within one, for q ≠ 0 (any power of two scales exactly).
long log2_of(const Q& q) { return std::ilogb(q.sup()); }
#else
CORE::Expr expr(const Q& q) { return CORE::Expr(CORE::BigRat(q.mpq())); }
CORE::Expr sqrt_of(const CORE::Expr& x) { return CORE::sqrt(x); }
int sign_of(const CORE::Expr& x) { return x.sign(); }
int cmp_of(const CORE::Expr& x, const CORE::Expr& y) { return x.cmp(y); }

// ⌊log₂|q|⌋ within one, for q ≠ 0 (bit lengths of numerator and denominator).
long log2_of(const Q& q) {
  return static_cast<long>(mpz_sizeinbase(mpq_numref(q.mpq()), 2)) -
         static_cast<long>(mpz_sizeinbase(mpq_denref(q.mpq()), 2));
}
#endif

// 2^k exactly.
Q pow2(long k) {
  Q r(1);
  Q f(k >= 0 ? Q(2) : ratio(1, 2));
  for (unsigned long n = static_cast<unsigned long>(k >= 0 ? k : -k); n != 0; n >>= 1) {
    if ((n & 1U) != 0) r = r * f;
    f = f * f;
  }
  return r;
}

// The free compare of Q(√k) numbers (RangeState::compare hides the name).
int qs_compare(const QS& x, const QS& y) { return compare(x, y); }

}  // namespace

RangeState::RangeState(const Q2& a, const Q2& b, const Q& eps_e, const Q& eps_te, mpfr_prec_t prec)
    : a_(a),
      b_(b),
      e_(b - a),
      m_(norm2(b - a)),
      eps_e_(eps_e),
      eps_te_(eps_te),
      prec_(prec),
      bm_(beta_max_data(a, b, eps_e, eps_te, prec)) {
  ends_.push_back(window(Breakpoint::window_lo));
  ends_.push_back(window(Breakpoint::window_hi));
}

Breakpoint RangeState::window(Breakpoint::Kind k) const {
  Breakpoint x;
  x.kind = k;
  x.angle = k == Breakpoint::window_lo ? -bm_.value : bm_.value;
  x.widening = Ival(Q(0), prec_);
  return x;
}

// 0: β ∈ (−π, 0); 1: β ∈ [0, π); 2: β = π.
int RangeState::half(const Dir& d) const {
  const int sc = -sign(cross(d.v, e_));  // sign of e × d
  if (sc < 0) return 0;
  if (sc > 0) return 1;
  return sign(dot(d.v, e_)) > 0 ? 1 : 2;
}

// sign(e·d − C·|d|), C = l₀ cos β_max: > 0 iff |β(d)| < β_max.
int RangeState::cos_cmp(const Dir& d) const {
  const QS& C = bm_.C;
  if (d.unit) return qs_compare(dot(d.v, e_), C);
  return sign_minus_times_sqrt(rational_part(dot(d.v, e_)), C, d.n2);
}

bool RangeState::in_window(const Dir& d) const { return bm_.pi || cos_cmp(d) >= 0; }

bool RangeState::in_pair(const Dir& d, const Pair& p) const {
  if (!p.bounds) return true;
  const QS c = cross(d.v, p.w);
  if (d.unit) return qs_compare(c * c, qs(p.rho * p.rho)) <= 0;
  const Q ca = rational_part(c);
  return ca * ca <= p.rho * p.rho * d.n2;
}

// The window end R(side·β_max)ê meets the pair iff |C·X − side·√S2·Y| ≤ ρ·m
// with X = e × w, Y = e·w (l₀²·(u × w) for u = (C·e + side·√S2·e⊥)/m).
bool RangeState::window_in_pair(int side, const Pair& p) const {
  if (!p.bounds) return true;
#if defined(GUR_EXACT_TWIN)
  // |β| ≤ β_max implies |sin β| ≤ 2ε_e/l₀ (pairs_of); in the tangent case the
  // window's ends lie on this pair's boundary, an exact tie the twin's
  // intervals could not decide. The reference checks it.
  if (p.own_edge) return true;
#endif
  const Q X = cross(e_, p.w);
  const Q Y = dot(e_, p.w);
  const QS cx = X * bm_.C;
  const QS t1 = cx - qs(p.rho * m_);
  const QS t2 = cx + qs(p.rho * m_);
  const Q B = side > 0 ? Y : -Y;
  return sign_sqrt_times(bm_.S2, B, t1) >= 0 && sign_sqrt_times(bm_.S2, B, t2) <= 0;
}

bool RangeState::point_in(const Breakpoint& x, const std::vector<Pair>& pairs, int own) const {
  if (x.kind == Breakpoint::dir) {
    if (!in_window(x.d)) return false;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      // The twin takes x on its own pair's boundary (so in it) as built; the
      // reference checks it.
      if (kTwin && static_cast<int>(i) == own) continue;
      if (!in_pair(x.d, pairs[i])) return false;
    }
    return true;
  }
  const int side = x.kind == Breakpoint::window_hi ? 1 : -1;
  for (const Pair& p : pairs) {
    if (!window_in_pair(side, p)) return false;
  }
  return true;
}

int RangeState::compare(const Breakpoint& x, const Breakpoint& y) const {
  // One breakpoint against itself (std::sort does that): equal. The twin's
  // intervals could not tell (u × u encloses 0 without being 0).
  if (kTwin && x.kind == Breakpoint::dir && y.kind == Breakpoint::dir && x.pair >= 0 &&
      x.pair == y.pair && x.variant == y.variant) {
    return 0;
  }
  if (x.kind != Breakpoint::dir && y.kind != Breakpoint::dir) {
    if (x.kind == y.kind || bm_.zero) return 0;
    return x.kind == Breakpoint::window_lo ? -1 : 1;
  }
  if (x.kind == Breakpoint::dir && y.kind == Breakpoint::dir) {
    const int hx = half(x.d);
    const int hy = half(y.d);
    if (hx != hy) return hx < hy ? -1 : 1;
    if (hx == 2) return 0;
    return -cross_sign(x.d.v, y.d.v);  // x × y > 0: y is counter-clockwise of x
  }
  const bool flip = x.kind != Breakpoint::dir;
  const Dir& d = flip ? y.d : x.d;
  const Breakpoint::Kind w = flip ? x.kind : y.kind;
  int sb = -sign(cross(d.v, e_));  // sign of β(d), with β = π counted positive
  if (sb == 0 && sign(dot(d.v, e_)) < 0) sb = 1;
  const int cc = cos_cmp(d);
  int r;
  if (w == Breakpoint::window_hi) {
    if (sb < 0)
      r = -1;
    else if (sb == 0)
      r = bm_.zero ? 0 : -1;
    else
      r = cc > 0 ? -1 : (cc == 0 ? 0 : 1);
  } else {
    if (sb > 0)
      r = 1;
    else if (sb == 0)
      r = bm_.zero ? 0 : 1;
    else
      r = cc > 0 ? 1 : (cc == 0 ? 0 : -1);
  }
  return flip ? -r : r;
}

bool RangeState::in_current(const Breakpoint& x) const {
  for (std::size_t i = 0; i + 1 < ends_.size(); i += 2) {
    if (compare(ends_[i], x) <= 0 && compare(x, ends_[i + 1]) <= 0) return true;
  }
  return false;
}

bool RangeState::contains(const Dir& d) const {
  Breakpoint x;
  x.kind = Breakpoint::dir;
  x.d = d;
  return in_current(x);
}

Ival RangeState::angle_of(const Dir& d, mpfr_prec_t p) const {
  const QS X = dot(d.v, e_);
  const QS Y = -cross(d.v, e_);
  const int sx = sign(X);
  const int sy = sign(Y);
  const Ival half_pi = pi(p) / Ival(Q(2), p);
  if (sx == 0) return sy > 0 ? half_pi : -half_pi;
  if (sx > 0) return atan2(sure(Y, p), sure(X, p));
  if (sy == 0) return pi(p);
  const Ival base = atan2(-sure(Y, p), -sure(X, p));
  return sy > 0 ? base + pi(p) : base - pi(p);
}

std::vector<Pair> RangeState::pairs_of(const Obs& o) const {
  std::vector<Pair> out;
  const Q rho_v = o.eps_e + o.eps_v;
  auto make = [&](const Q2& w, const Q& rho, const Ival& eta, bool implied) {
    Pair p;
    p.implied = implied;
    p.w = w;
    p.rho = rho;
    const Q w2 = norm2(w);
    p.bounds = w2 > rho * rho;
    p.k = w2 - rho * rho;
    p.eta = eta;
    out.push_back(p);
  };
  // (V_a, V_b): |sin β| ≤ 2ε_e/l₀, implied by |β| ≤ β_max in every case of
  // (11) (β_max ≤ asin(2ε_e/l₀) when l₀ > 2ε_e; no bound otherwise): kept
  // for the membership tests and the definition check, but it adds no
  // breakpoint.
  make(o.b - o.a, Q(2) * o.eps_e, Ival(Q(0), prec_), true);
  out.back().own_edge = o.a == a_ && o.b == b_ && o.eps_e == eps_e_;
  make(o.v - o.a, rho_v, o.eta, false);
  make(o.v - o.b, rho_v, o.eta, false);
  return out;
}

Q2 RangeState::sample_at_angle(const Ival& lo_excl, const Ival& hi_excl, int toward) const {
  // θ strictly inside (hi(lo_excl), lo(hi_excl)); then τ = tan(θ/2) as a
  // rational and the rational direction R(2·atan τ)·e, whose angle is
  // checked (by MPFI) to lie strictly inside the gap.
  const Q l = hi_q(lo_excl);
  const Q h = lo_q(hi_excl);
  if (!(l < h)) throw std::logic_error("gur::exact: empty gap for a sample");
  const Q gap = h - l;
  Q theta;
  const Q near = to_q(0x1p-40);
  if (toward > 0) {
    theta = h - std::min(gap / Q(2), near);
  } else if (toward < 0) {
    theta = l + std::min(gap / Q(2), near);
  } else if (kTwin) {
    // Any point of the open gap serves (membership is constant on it). The
    // twin keeps off the midpoint: a symmetric gap's midpoint is the edge's
    // own direction, where a sign of β would be an exact zero.
    theta = l + gap * ratio(3, 8);
  } else {
    theta = (l + h) / Q(2);
  }
  for (mpfr_prec_t p = prec_;; p *= 2) {
    if (p > (1 << 22)) throw std::runtime_error("gur::exact: cannot place a sample direction");
    if (p != prec_) raising_precision();
    Ival half(theta, p);
    mpfi_div_2ui(half.get(), half.get(), 1);
    const Q tau = mid_q(tan(half));
    const Ival ang = Ival(Q(2), p) * atan(Ival(tau, p));
    if ((ang - Ival(l, p)).positive() && (Ival(h, p) - ang).positive()) {
      return rotate_by_tan(tau, e_);
    }
  }
}

Q2 RangeState::sample_between(const Breakpoint& x, const Breakpoint& y, int toward) const {
  for (mpfr_prec_t p = prec_;; p *= 2) {
    if (p > (1 << 22)) throw std::runtime_error("gur::exact: cannot separate two breakpoints");
    if (p != prec_) raising_precision();
    auto angle_at = [&](const Breakpoint& z) -> Ival {
      if (z.kind == Breakpoint::dir) return angle_of(z.d, p);
      if (p == prec_) return z.angle;
      const BetaMaxData d = beta_max_data(a_, b_, eps_e_, eps_te_, p);
      return z.kind == Breakpoint::window_lo ? -d.value : d.value;
    };
    const Ival ax = angle_at(x);
    const Ival ay = angle_at(y);
    if (hi_q(ax) < lo_q(ay)) return sample_at_angle(ax, ay, toward);
  }
}

bool RangeState::feasible_direction(const Q2& v_in) const {
  // A segment with endpoints in D(V_a, ε_e), D(V_b, ε_e) and length in
  // [L, L₂] has the difference vector λv (λ > 0) iff λv ∈ D(e, 2ε_e) and
  // L ≤ λ|v| ≤ L₂: N λ² − 2(v·e)λ + m − 4ε_e² ≤ 0 with λ in range.
  //
  // CORE decides signs with a floating-point filter first, which underflows
  // on tasks at tiny or huge scales (a task at 1e-112 mm has m ≈ 1e-224 and
  // products of 1e-448: CORE's BigFloat asserted that a sign was taken of
  // an approximation containing 0). The decision does not change when v is
  // multiplied by 2^a (the same direction) or every length by 2^b (the
  // conditions are homogeneous), and both scalings are exact, so |v| and
  // the edge's length are brought near 1 first.
  const Q sv = pow2(-log2_of(norm2(v_in)) / 2);
  const Q sl = pow2(-log2_of(m_) / 2);
  const Q2 v = sv * v_in;
  const Q2 e = sl * e_;
  const Q m = (sl * sl) * m_;
  const Q eps_e = sl * eps_e_;
  const Q eps_te = sl * eps_te_;
  const Q N = norm2(v);
  const Q d0 = dot(v, e);
  const Q c0 = m - Q(4) * eps_e * eps_e;
  const Q disc = d0 * d0 - N * c0;
  if (sign(disc) < 0) return false;
  const auto sd = sqrt_of(expr(disc));
  const auto l = sqrt_of(expr(m));
  const auto sn = sqrt_of(expr(N));
  const auto L = l - expr(Q(2) * eps_te);
  const auto L2 = l + expr(Q(2) * eps_te);
  const auto lp = (expr(d0) + sd) / expr(N);
  const auto lm = (expr(d0) - sd) / expr(N);
  return sign_of(lp) > 0 && cmp_of(lp * sn, L) >= 0 && cmp_of(lm * sn, L2) <= 0;
}

int RangeState::member_by_definition(const Q2& v) const {
#if defined(GUR_EXACT_TWIN)
  // The definition check of R_β's ends samples 2⁻⁴⁰ from them, where the
  // length condition can be tangent: the twin leaves what its intervals do
  // not decide to the reference (−1: undecided, never refuting).
  try {
    return member_exactly(v) ? 1 : 0;
  } catch (const Undecided&) {
    return -1;
  }
}

bool RangeState::member_exactly(const Q2& v) const {
#endif
  Dir d;
  d.v = to_qs2(v);
  d.unit = false;
  d.n2 = norm2(v);
  for (const Pair& p : pairs_) {
    if (!in_pair(d, p)) return false;  // |v × w| ≤ ρ|v|: both disks met (Helly, pairwise)
  }
  return feasible_direction(v);
}

// Λ: how far a boundary direction of p can turn between φ_t and φ_o:
// |Δω| ≤ asin(η/|w|), |Δξ| ≤ ξ(|w| − η) − ξ(|w|) (ξ = asin(ρ/|w|)
// decreasing and convex in |w|).
Ival RangeState::pair_widening(const Pair& p) const {
  Ival lambda(Q(0), prec_);
  if (hi_q(p.eta) == Q(0)) return lambda;
  const Ival wn = sqrt(Ival(norm2(p.w), prec_));
  const Ival rho(p.rho, prec_);
  const Ival one(Q(1), prec_);
  if ((wn - upper(p.eta) - rho).positive()) {
    const Ival turn = asin(min(one, upper(p.eta) / wn));
    const Ival grow = asin(rho / (wn - upper(p.eta))) - asin(rho / wn);
    return upper(turn + grow);
  }
  return upper(Ival(Q(7), prec_));  // more than 2π: no structure survives
}

RangeState RangeState::with(const Obs& o) const {
  RangeState r = *this;
  ++r.observations_;
  for (const fast::Config& c : seen_) {
    if (c.x == o.c_o.x && c.y == o.c_o.y && c.phi == o.c_o.phi) return r;  // the same constraints
  }
  r.seen_.push_back(o.c_o);
  if (empty()) return r;
  const std::vector<Pair> fresh = pairs_of(o);
  const int base = static_cast<int>(r.pairs_.size());
  r.pairs_.insert(r.pairs_.end(), fresh.begin(), fresh.end());

  // Candidates: the current ends and every boundary direction of the new
  // pairs inside the window.
  std::vector<Breakpoint> cand = ends_;
  [[maybe_unused]] bool twin_tie = false;
  for (std::size_t j = 0; j < fresh.size(); ++j) {
    const Pair& p = fresh[j];
    [[maybe_unused]] bool twin_built = false;
    if (!p.bounds || p.implied) continue;
    const Q w2 = norm2(p.w);
    const Q2 wp = perp_ccw(p.w);
    const Ival lambda = pair_widening(p);
    for (int s : {1, -1}) {
      // ρ = 0: both boundary directions are ±w/|w|, the same for s = ±1. The
      // reference merges the two as a tie below; the twin, whose intervals
      // cannot see them equal, builds them once and records the tie.
      if (kTwin && s < 0 && sign(p.rho) == 0) {
        twin_tie = twin_tie || twin_built;
        continue;
      }
      Dir d;
      d.unit = true;
      d.v = {qs(Q(s) * wp.x * p.rho / w2, p.w.x / w2, p.k),
             qs(Q(s) * wp.y * p.rho / w2, p.w.y / w2, p.k)};
      for (int flip : {1, -1}) {
        Dir dd = d;
        if (flip < 0) dd.v = -d.v;
        if (!in_window(dd)) continue;
        Breakpoint x;
        x.kind = Breakpoint::dir;
        x.d = dd;
        x.pair = base + static_cast<int>(j);
        x.variant = (s > 0 ? 0 : 2) + (flip > 0 ? 0 : 1);
        x.angle = angle_of(dd, prec_);
        x.widening = lambda;
        cand.push_back(x);
        twin_built = true;
      }
    }
  }
  std::sort(cand.begin(), cand.end(),
            [this](const Breakpoint& x, const Breakpoint& y) { return compare(x, y) < 0; });
  // Merge exact duplicates (keeping the larger widening).
  std::vector<Breakpoint> pts;
  bool tie = twin_tie;
  for (Breakpoint& x : cand) {
    if (!pts.empty() && compare(pts.back(), x) == 0) {
      tie = true;
      if (hi_q(x.widening) > hi_q(pts.back().widening)) pts.back().widening = x.widening;
      if (pts.back().kind == Breakpoint::dir && x.kind != Breakpoint::dir) {
        const Ival w = pts.back().widening;
        pts.back() = x;
        pts.back().widening = w;
      }
      continue;
    }
    pts.push_back(x);
  }

  // Membership of each candidate and of each open gap between two.
  const std::size_t n = pts.size();
  std::vector<char> at(n), gap(n > 0 ? n - 1 : 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int own = pts[i].kind == Breakpoint::dir ? pts[i].pair - base : -1;
    at[i] = in_current(pts[i]) && point_in(pts[i], fresh, own);
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Q2 s = sample_between(pts[i], pts[i + 1], 0);
    Breakpoint x;
    x.kind = Breakpoint::dir;
    x.d.v = to_qs2(s);
    x.d.unit = false;
    x.d.n2 = norm2(s);
    gap[i] = in_current(x) && point_in(x, fresh);
  }
  r.ends_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (!at[i]) continue;
    const bool open_left = i > 0 && gap[i - 1];
    const bool open_right = i + 1 < n && gap[i];
    if (!open_left) r.ends_.push_back(pts[i]);
    if (!open_right) r.ends_.push_back(pts[i]);
  }
  if (r.ends_.size() % 2 != 0) throw std::logic_error("gur::exact: R_β lost an end");

  // Decided at φ_o: all widenings zero, or no two breakpoints whose widened
  // enclosures meet (and no exact tie between different sources).
  bool all_exact = true;
  for (const Breakpoint& x : pts) {
    if (hi_q(x.widening) != Q(0)) all_exact = false;
  }
  if (!all_exact) {
    bool ok = !tie;
    for (std::size_t i = 0; ok && i + 1 < n; ++i) {
      const Ival a = widen(pts[i].angle, pts[i].widening);
      const Ival b = widen(pts[i + 1].angle, pts[i + 1].widening);
      ok = hi_q(a) < lo_q(b);
    }
    r.decided_ = r.decided_ && ok;
  }
  return r;
}

BetaRange RangeState::result(bool verify) const {
  BetaRange out;
  out.observations = observations_;
  out.decided_at_phi = decided_;
  if (ends_.empty()) {
    out.kind = RangeKind::empty;
    out.verified = true;
    return out;
  }
  out.kind = RangeKind::nonempty;
  std::vector<Ival> w;
  for (const Breakpoint& x : ends_) w.push_back(widen(x.angle, x.widening));
  for (std::size_t i = 0; i + 1 < ends_.size(); i += 2) {
    BetaInterval iv;
    iv.lo = to_enclosure(w[i]);
    iv.hi = to_enclosure(w[i + 1]);
    iv.lo_is_window = ends_[i].kind != Breakpoint::dir;
    iv.hi_is_window = ends_[i + 1].kind != Breakpoint::dir;
    out.intervals.push_back(iv);
  }
  const Ival& bm = w.front();
  const Ival& bM = w.back();
  out.beta_m = to_enclosure(bm);
  out.beta_M = to_enclosure(bM);
  if (observations_ == 0) {
    out.beta_e = {0.0, 0.0};
  } else {
    out.beta_e = to_enclosure((bm + bM) / Ival(Q(2), prec_));
  }
  out.width = to_enclosure(max(Ival(Q(0), prec_), bM - bm));
  if (!verify) return out;

  // Every end against the definition: just inside it, a rational direction
  // meets the disks of every observation and is a feasible edge direction;
  // just outside it, it is not.
  bool ok = true;
  const Ival pi_iv = pi(prec_);
  const std::size_t pieces = ends_.size() / 2;
  for (std::size_t i = 0; i < pieces && ok; ++i) {
    const Breakpoint& lo = ends_[2 * i];
    const Breakpoint& hi = ends_[2 * i + 1];
    if (compare(lo, hi) < 0) {
      ok = ok && member_by_definition(sample_between(lo, hi, -1)) != 0;
      ok = ok && member_by_definition(sample_between(lo, hi, 1)) != 0;
    }
    if (i + 1 < pieces) {
      // The gap to the next piece holds no member: near both of its sides.
      const Breakpoint& next = ends_[2 * i + 2];
      ok = ok && member_by_definition(sample_between(hi, next, -1)) != 1;
      ok = ok && member_by_definition(sample_between(hi, next, 1)) != 1;
    }
  }
  // Below the first piece and above the last, down to −π and up to π
  // (nothing to check when the window itself reaches ±π).
  const Breakpoint& first = ends_.front();
  const Breakpoint& last = ends_.back();
  if (ok && !(first.kind == Breakpoint::window_lo && bm_.pi) && hi_q(-pi_iv) < lo_q(first.angle)) {
    ok = member_by_definition(sample_at_angle(-pi_iv, first.angle, 1)) != 1;
  }
  if (ok && !(last.kind == Breakpoint::window_hi && bm_.pi) && hi_q(last.angle) < lo_q(pi_iv)) {
    ok = member_by_definition(sample_at_angle(last.angle, pi_iv, -1)) != 1;
  }
  out.verified = ok;
  return out;
}

}  // namespace detail

using namespace detail;

// ---------------------------------------------------------------------------
// Public functions
// ---------------------------------------------------------------------------

namespace detail {

PairBound pair_bound(const Obs& o, const Q2& end, const Q& rho, mpfr_prec_t p) {
  PairBound out;
  const Q2 e = o.b - o.a;
  const Q2 r = o.v - end;
  const Q r2 = norm2(r);
  const Ival& eta = o.eta;
  const Ival rn = widen(sqrt(Ival(r2, p)), eta);
  out.r_norm = to_enclosure(rn);
  out.kind = r2 > rho * rho ? PairKind::bounds : PairKind::no_bound;
  // δ: the angle from e to r modulo π, in (−π/2, π/2].
  const Q X = dot(e, r);
  const Q Y = cross(e, r);
  Ival delta(p);
  const Ival half_pi = pi(p) / Ival(Q(2), p);
  if (sign(X) == 0) {
    delta = sign(Y) == 0 ? Ival(Q(0), p) : half_pi;
  } else if (sign(X) > 0) {
    delta = atan2(Ival(Y, p), Ival(X, p));
  } else {
    delta = atan2(Ival(-Y, p), Ival(-X, p));
  }
  // V moves by η: r turns by at most asin(η/|r|).
  if (!o.rot.exact) {
    const Ival rt = sqrt(Ival(r2, p));
    if ((rt - upper(eta)).positive()) {
      delta = widen(delta, asin(min(Ival(Q(1), p), upper(eta) / rt)));
    } else {
      delta = join(-half_pi, half_pi);
    }
  }
  out.delta = to_enclosure(delta);
  if (out.kind == PairKind::bounds) {
    const Ival xi = asin(Ival(rho, p) / rn);
    out.xi = to_enclosure(xi);
    out.beta_min = to_enclosure(delta - xi);
    out.beta_max = to_enclosure(delta + xi);
  } else {
    out.xi = {0.0, 0.0};
    out.beta_min = out.delta;
    out.beta_max = out.delta;
  }
  return out;
}

}  // namespace detail

EdgeObservation edge_observation(const fast::ContactFeatures& f, const fast::Config& c_o,
                                 unsigned bits) {
  EdgeObservation out;
  const Obs o = place(f, c_o, bits);
  out.input = o.input;
  if (o.input != InputStatus::ok) return out;
  out.orientation = orientation(c_o.phi, bits);
  const Q rho = o.eps_e + o.eps_v;
  out.a = pair_bound(o, o.a, rho, o.prec);
  out.b = pair_bound(o, o.b, rho, o.prec);
  if (!o.rot.exact) {
    auto clear = [&](const Q2& end) {
      const Ival m = sqrt(Ival(norm2(o.v - end), o.prec)) - Ival(rho, o.prec);
      return (abs(m) - o.eta).positive();
    };
    out.decided_at_phi = clear(o.a) && clear(o.b);
  }
  return out;
}

namespace {

bool same_bits(double x, double y) {
  return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
}
bool same_bits(fast::Vec2 x, fast::Vec2 y) { return same_bits(x.x, y.x) && same_bits(x.y, y.y); }
bool same_bits(const fast::Config& x, const fast::Config& y) {
  return same_bits(x.x, y.x) && same_bits(x.y, y.y) && same_bits(x.phi, y.phi);
}
// Every field of the features, bit for bit.
bool same_bits(const fast::ContactFeatures& x, const fast::ContactFeatures& y) {
  const fast::VertexFeature &u = x.vertex, &v = y.vertex;
  const fast::EdgeFeature &d = x.edge, &e = y.edge;
  return x.type == y.type && u.index == v.index && same_bits(u.p, v.p) && same_bits(u.eps, v.eps) &&
         same_bits(u.eps_t, v.eps_t) && same_bits(u.h, v.h) && same_bits(u.gamma, v.gamma) &&
         d.index == e.index && same_bits(d.a, e.a) && same_bits(d.b, e.b) &&
         same_bits(d.direction, e.direction) && same_bits(d.normal, e.normal) &&
         same_bits(d.psi, e.psi) && same_bits(d.d, e.d) && same_bits(d.length, e.length) &&
         same_bits(d.eps, e.eps) && same_bits(d.eps_t, e.eps_t) &&
         d.orientation_bounded == e.orientation_bounded;
}

// R_β along a list of observations is the fold of RangeState::with over
// them, a pure function of (features, the list's prefix, bits). The
// cross-check asks for the accepted observations plus one, then plus the
// next one: the states after the last few lists (and after each one's
// prefix without its last observation) of this thread are kept, and a
// request starts from the longest kept prefix of its list, so the states,
// and so the results, are those of the fold from the start.
struct RangeMemo {
  bool valid = false;
  fast::ContactFeatures f;
  unsigned bits = 0;
  std::vector<fast::Config> obs;
  std::optional<RangeState> state;
};

constexpr std::size_t kRangeMemos = 4;

std::array<RangeMemo, kRangeMemos>& range_memos() {
  thread_local std::array<RangeMemo, kRangeMemos> memos;
  return memos;
}

void remember(const fast::ContactFeatures& f, unsigned bits,
              std::span<const fast::Config> observations, const RangeState& state) {
  thread_local std::size_t next = 0;
  auto& memos = range_memos();
  for (RangeMemo& m : memos) {
    if (m.valid && m.bits == bits && m.obs.size() == observations.size() && same_bits(m.f, f) &&
        std::equal(m.obs.begin(), m.obs.end(), observations.begin(),
                   [](const fast::Config& x, const fast::Config& y) { return same_bits(x, y); })) {
      return;  // already kept
    }
  }
  RangeMemo& m = memos[next];
  next = (next + 1) % kRangeMemos;
  m.valid = false;
  m.f = f;
  m.bits = bits;
  m.obs.assign(observations.begin(), observations.end());
  m.state = state;
  m.valid = true;
}

}  // namespace

BetaRange beta_range(const fast::ContactFeatures& f, std::span<const fast::Config> observations,
                     unsigned bits) {
  const mpfr_prec_t p = working_prec(bits);
  // The longest kept prefix of the list.
  const RangeMemo* start = nullptr;
  for (const RangeMemo& m : range_memos()) {
    if (!m.valid || m.bits != bits || m.obs.size() > observations.size() ||
        (start != nullptr && m.obs.size() <= start->obs.size()) || !same_bits(m.f, f) ||
        !std::equal(m.obs.begin(), m.obs.end(), observations.begin(),
                    [](const fast::Config& x, const fast::Config& y) { return same_bits(x, y); })) {
      continue;
    }
    start = &m;
  }
  std::optional<RangeState> state;
  std::size_t done = 0;
  if (start != nullptr) {
    state = start->state;
    done = start->obs.size();
  } else {
    // The edge and its radii are the same for every observation; check them
    // with a neutral configuration first.
    const Obs first = place(f, fast::Config{}, bits);
    if (first.input != InputStatus::ok) {
      BetaRange out;
      out.input = first.input;
      return out;
    }
    state.emplace(first.a, first.b, first.eps_e, first.eps_te, p);
  }
  for (std::size_t k = done; k < observations.size(); ++k) {
    const Obs o = place(f, observations[k], bits);
    if (o.input != InputStatus::ok) {
      BetaRange out;
      out.input = o.input;
      return out;
    }
    if (k + 1 == observations.size() && k > done) remember(f, bits, observations.first(k), *state);
    state = state->with(o);
  }
  remember(f, bits, observations, *state);
  return state->result(true);
}

// ---------------------------------------------------------------------------
// The estimated edge (29)–(30) by interval arithmetic
// ---------------------------------------------------------------------------

namespace detail {

EstimatedEdgeIv estimated_edge_iv(const Obs& o, const Ival& beta_e, const Ival& vx,
                                  const Ival& vy) {
  const mpfr_prec_t p = o.prec;
  EstimatedEdgeIv out(p);
  const Q2 N = perp_cw(o.b - o.a);
  const Ival psi_own = atan2(Ival(N.y, p), Ival(N.x, p));
  const Ival shift = Ival::of_double(o.c_o.phi, p) + pi(p);
  Ival psi_W(p), psi_T(p);
  if (o.type == fast::ContactType::B) {
    psi_W = psi_own;
    psi_T = psi_own - shift;  // (2) ψ_W = ψ_T + φ_o + π
  } else {
    psi_T = psi_own;
    psi_W = psi_own + shift;
  }
  out.psi_W = reduce_angle(psi_W + beta_e);
  out.psi_T = reduce_angle(psi_T + beta_e);
  // The vertex estimate in {T}: R(φ_o)ᵀ(V_e − (x_o, y_o)) at the double φ_o.
  const Ival& c = o.rot.cos_phi;
  const Ival& s = o.rot.sin_phi;
  const Ival dx = vx - Ival(o.c.x, p);
  const Ival dy = vy - Ival(o.c.y, p);
  const Ival tx = c * dx + s * dy;
  const Ival ty = -(s * dx) + c * dy;
  out.d_W = cos(out.psi_W) * vx + sin(out.psi_W) * vy;  // (29)
  out.d_T = cos(out.psi_T) * tx + sin(out.psi_T) * ty;  // (30), the vertex in {T}
  return out;
}

}  // namespace detail

EstimatedEdge estimated_edge(const fast::ContactFeatures& f, const fast::Config& c_o,
                             const Enclosure& beta_e, const EnclosedPoint& vertex_estimate_W,
                             unsigned bits) {
  EstimatedEdge out;
  const Obs o = place(f, c_o, bits);
  out.input = o.input;
  if (o.input != InputStatus::ok) return out;
  const mpfr_prec_t p = o.prec;
  const EstimatedEdgeIv e =
      estimated_edge_iv(o, of_enclosure(beta_e, p), of_enclosure(vertex_estimate_W.x, p),
                        of_enclosure(vertex_estimate_W.y, p));
  out.psi_W = to_enclosure(e.psi_W);
  out.d_W = to_enclosure(e.d_W);
  out.psi_T = to_enclosure(e.psi_T);
  out.d_T = to_enclosure(e.d_T);
  return out;
}

// ---------------------------------------------------------------------------
// Under a sensing tolerance: type-A's R_β
// ---------------------------------------------------------------------------

// Type-A's R_β under the sensing tolerance (SPEC §6), from the definition:
// per observation the set S of deviations β' whose line meets the disks
// D(V_a, ε_a), D(V_b, ε_b), D(V, ε_v), dilated by δ_φ, intersected with
// [−β_max, β_max] and with the other observations' sets (sensing.hpp).
//
// Method. For a fixed direction the lines meeting two disks are those of the
// pair's offset interval (Helly in one dimension, contact_edge.hpp), so S is
// the intersection of the pair sets [c_j − ξ_j, c_j + ξ_j] + kπ (c_j the
// angle from e to r_j = V − end_j modulo π, ξ_j = arcsin(ρ_j/|r_j|),
// ρ_j = ε_j + ε_v; a pair with |r_j| ≤ ρ_j admits every β'). Only β' within
// δ_φ of [−β_max, β_max] can matter, and there the pair (V_a, V_b) is
// implied: |sin β'| ≤ sin β_max + δ_φ ≤ (2ε_e + (|a| + |b|)·δ_φ)/l₀ ≤
// (ε_a + ε_b)/l₀ (β_max ≤ asin(2ε_e/l₀) < π/2 when l₀ > 2ε_e, no bound
// otherwise; ε_j ≥ ε_e + |end_j|·δ_φ). So S is computed inside
// W' = [−β_max − δ_φ, β_max + δ_φ]. Every end is an MPFI interval valid at
// φ_o: the pair's angle and radius are widened for the vertex displacement η
// between φ_t and φ_o as in edge_observation. Each decision (which of two
// ends is larger, whether an interval is empty, whether two dilated
// intervals overlap) needs separated enclosures; an exact tie is possible
// only between the window ends ±β_max themselves, which carry a tag.

namespace {

// An end of an interval: its value, and whether it is exactly −β_max (−1)
// or β_max (+1).
struct End {
  Ival v;
  int tag = 0;
};

struct Piece {
  End lo;
  End hi;
};

using Set = std::vector<Piece>;

class Dilated {
 public:
  explicit Dilated(const BetaMaxData& bm) : bm_(bm) {}

  bool undecided = false;

  // -1: x < y; +1: x > y; 0: x = y exactly; 2: not separated.
  int cmp(const End& x, const End& y) const {
    if (x.tag != 0 && y.tag != 0) {
      if (x.tag == y.tag || bm_.zero) return 0;
      return x.tag < y.tag ? -1 : 1;
    }
    if (hi_q(x.v) < lo_q(y.v)) return -1;
    if (lo_q(x.v) > hi_q(y.v)) return 1;
    return 2;
  }

  End larger(const End& x, const End& y) {
    const int c = cmp(x, y);
    if (c == 0 || c == 1) return x;
    if (c == -1) return y;
    undecided = true;
    return End{max(x.v, y.v), 0};
  }
  End smaller(const End& x, const End& y) {
    const int c = cmp(x, y);
    if (c == 0 || c == -1) return x;
    if (c == 1) return y;
    undecided = true;
    return End{min(x.v, y.v), 0};
  }

  // A ∩ B for sorted disjoint A and B: sorted and disjoint, in (i, j) order.
  Set intersect(const Set& a, const Set& b) {
    Set out;
    for (const Piece& x : a) {
      for (const Piece& y : b) {
        Piece z{larger(x.lo, y.lo), smaller(x.hi, y.hi)};
        const int c = cmp(z.lo, z.hi);
        if (c == 1) continue;
        if (c == 2) undecided = true;
        out.push_back(z);
      }
    }
    return out;
  }

  // {β : [β − δ, β + δ] meets S}: every piece widened by δ, overlaps merged.
  Set dilate(const Set& s, const Ival& delta, bool zero) {
    Set out;
    for (const Piece& x : s) {
      Piece z = x;
      if (!zero) {
        z.lo = End{x.lo.v - delta, 0};
        z.hi = End{x.hi.v + delta, 0};
      }
      if (!out.empty()) {
        const int c = cmp(out.back().hi, z.lo);
        if (c != -1) {
          if (c == 2) undecided = true;
          out.back().hi = z.hi;
          continue;
        }
      }
      out.push_back(z);
    }
    return out;
  }

 private:
  const BetaMaxData& bm_;
};

// The set of one pair, {[c − ξ, c + ξ] + kπ}, within |β'| < 3π; empty
// optional-like flag `all` when the pair admits every β'.
struct PairSet {
  bool all = false;
  bool decided = true;
  Set pieces;
};

PairSet pair_set(const Obs& o, const Q2& end, const Q& rho, mpfr_prec_t p) {
  PairSet out;
  const Q2 e = o.b - o.a;
  const Q2 r = o.v - end;
  const Q r2 = norm2(r);
  const Ival rt = sqrt(Ival(r2, p));
  const Ival rn = widen(rt, o.eta);
  const Ival rho_iv(rho, p);
  if (!o.rot.exact && !(abs(rt - rho_iv) - o.eta).positive()) out.decided = false;
  if (!(r2 > rho * rho)) {
    out.all = true;
    return out;
  }
  const Q X = dot(e, r);
  const Q Y = cross(e, r);
  const Ival pi_iv = pi(p);
  const Ival half_pi = pi_iv / Ival(Q(2), p);
  Ival c(p);
  if (sign(X) == 0) {
    c = half_pi;
  } else if (sign(X) > 0) {
    c = atan2(Ival(Y, p), Ival(X, p));
  } else {
    c = atan2(Ival(-Y, p), Ival(-X, p));
  }
  if (!o.rot.exact) {
    if ((rt - upper(o.eta)).positive()) {
      c = widen(c, asin(min(Ival(Q(1), p), upper(o.eta) / rt)));
    } else {
      c = join(-half_pi, half_pi);
      out.decided = false;
    }
  }
  const Ival xi = asin(min(Ival(Q(1), p), rho_iv / rn));
  // Consecutive copies are disjoint iff 2ξ < π (c's width aside).
  if (!(pi_iv - (Ival(Q(2), p) * xi) - (c - c)).positive()) out.decided = false;
  for (int k = -3; k <= 3; ++k) {
    const Ival shift = Ival(Q(k), p) * pi_iv;
    out.pieces.push_back(Piece{End{c - xi + shift, 0}, End{c + xi + shift, 0}});
  }
  return out;
}

struct Attempt {
  BetaRange range;
  bool decided = true;
};

Attempt attempt(const fast::ContactFeatures& f, const Q& eps_a, const Q& eps_b, double delta_phi,
                std::span<const fast::Config> observations, unsigned bits) {
  Attempt out;
  const mpfr_prec_t p = working_prec(bits);
  const Obs first = place(f, fast::Config{}, bits);
  if (first.input != InputStatus::ok) {
    out.range.input = first.input;
    return out;
  }
  const BetaMaxData bm = beta_max_data(first.a, first.b, first.eps_e, first.eps_te, p);
  const bool zero = delta_phi == 0.0;
  const Ival delta = Ival::of_double(delta_phi, p);
  Dilated d(bm);
  const Ival bmv = bm.pi ? pi(p) : bm.value;
  Set range{Piece{End{-bmv, -1}, End{bmv, 1}}};
  // W': the window widened by δ_φ (the window itself when δ_φ = 0).
  const Set wide{Piece{End{-bmv - delta, zero ? -1 : 0}, End{bmv + delta, zero ? 1 : 0}}};
  std::vector<fast::Config> seen;
  std::uint32_t count = 0;
  for (const fast::Config& c : observations) {
    const Obs o = place(f, c, bits);
    if (o.input != InputStatus::ok) {
      out.range = BetaRange{};
      out.range.input = o.input;
      return out;
    }
    ++count;
    bool repeated = false;
    for (const fast::Config& s : seen) {
      repeated = repeated || (s.x == c.x && s.y == c.y && s.phi == c.phi);
    }
    if (repeated || range.empty()) continue;
    seen.push_back(c);
    Set s = wide;
    for (int j = 0; j < 2; ++j) {
      const PairSet ps = pair_set(o, j == 0 ? o.a : o.b, (j == 0 ? eps_a : eps_b) + o.eps_v, p);
      if (!ps.decided) d.undecided = true;
      if (!ps.all) s = d.intersect(s, ps.pieces);
    }
    range = d.intersect(range, d.dilate(s, delta, zero));
  }
  BetaRange& r = out.range;
  r.observations = count;
  r.verified = false;
  if (range.empty()) {
    r.kind = RangeKind::empty;
  } else {
    r.kind = RangeKind::nonempty;
    for (const Piece& x : range) {
      BetaInterval iv;
      iv.lo = to_enclosure(x.lo.v);
      iv.hi = to_enclosure(x.hi.v);
      iv.lo_is_window = x.lo.tag == -1;
      iv.hi_is_window = x.hi.tag == 1;
      r.intervals.push_back(iv);
    }
    const Ival& lo = range.front().lo.v;
    const Ival& hi = range.back().hi.v;
    r.beta_m = to_enclosure(lo);
    r.beta_M = to_enclosure(hi);
    r.beta_e = count == 0 ? Enclosure{0.0, 0.0} : to_enclosure((lo + hi) / Ival(Q(2), p));
    r.width = to_enclosure(max(Ival(Q(0), p), hi - lo));
  }
  out.decided = !d.undecided;
  r.decided_at_phi = out.decided;
  return out;
}

}  // namespace

EdgeObservation edge_observation(const SensedEdge& e, const fast::Config& c_o, unsigned bits) {
  if (!e.active) return edge_observation(e.f, c_o, bits);
  EdgeObservation out;
  const Obs o = place(e.f, c_o, bits);
  out.input = o.input;
  if (o.input != InputStatus::ok) return out;
  out.orientation = orientation(c_o.phi, bits);
  const Q rho_a = to_q(e.eps_a) + o.eps_v;
  const Q rho_b = to_q(e.eps_b) + o.eps_v;
  out.a = pair_bound(o, o.a, rho_a, o.prec);
  out.b = pair_bound(o, o.b, rho_b, o.prec);
  if (!o.rot.exact) {
    auto clear = [&](const Q2& end, const Q& rho) {
      const Ival m = sqrt(Ival(norm2(o.v - end), o.prec)) - Ival(rho, o.prec);
      return (abs(m) - o.eta).positive();
    };
    out.decided_at_phi = clear(o.a, rho_a) && clear(o.b, rho_b);
  }
  return out;
}

BetaRange dilated_beta_range(const fast::ContactFeatures& f, double eps_a, double eps_b,
                             double delta_phi, std::span<const fast::Config> observations,
                             unsigned bits) {
  Attempt a;
  for (unsigned k = 0; k < 4; ++k) {
    a = attempt(f, to_q(eps_a), to_q(eps_b), delta_phi, observations, bits << k);
    if (a.decided || a.range.input != InputStatus::ok) break;
  }
  return a.range;
}

BetaRange beta_range(const SensedEdge& e, std::span<const fast::Config> observations,
                     unsigned bits) {
  if (!e.active) return beta_range(e.f, observations, bits);
  return dilated_beta_range(e.f, e.eps_a, e.eps_b, e.delta_phi, observations, bits);
}

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
