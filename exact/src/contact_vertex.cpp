// The contact vertex (12)–(16) in the exact reference, from the definitions
// of SPEC §3 (the derivation is in the public header contact_vertex.hpp and
// in docs/exact-reference.md); then type-A's reduced region under a sensing
// tolerance (SPEC §6): V_v ∩ conv(D(V_a, ε_a) ∪ D(V_b, ε_b)), its emptiness and
// its maximum inscribed circle, as MPFI enclosures (sensing.hpp has the
// method; docs/float-uncertainty.md, "The tapered stadium", the proofs).
#include "gur/exact/contact_vertex.hpp"

#include <cmath>

#include "contact_vertex_internal.hpp"
#include "gur/exact/sensing.hpp"
#include "numeric.hpp"
#include "uncertainty_internal.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

const char* to_string(RegionKind k) noexcept {
  switch (k) {
    case RegionKind::empty:
      return "empty";
    case RegionKind::single_point:
      return "single_point";
    case RegionKind::nonempty:
      return "nonempty";
  }
  return "unknown";
}

const char* to_string(EstimateCase k) noexcept {
  switch (k) {
    case EstimateCase::at_vertex:
      return "at_vertex";
    case EstimateCase::on_edge:
      return "on_edge";
    case EstimateCase::between:
      return "between";
  }
  return "unknown";
}

using namespace detail;

// ---------------------------------------------------------------------------
// The contact vertex
// ---------------------------------------------------------------------------

namespace detail {
namespace {

// The point of the segment [a, b] nearest p (p ∈ Q(√k)²), exactly.
QS2 nearest_on_segment(const Q2& a, const Q2& b, const QS2& p) {
  const Q2 e = b - a;
  const Q ee = norm2(e);
  const QS lambda = clamp01((Q(1) / ee) * dot(p - a, e));
  return {qs(a.x) + e.x * lambda, qs(a.y) + e.y * lambda};
}

QS2 sub(const QS2& u, const QS2& v) { return {u.x - v.x, u.y - v.y}; }

QS min_qs(const QS& x, const QS& y) { return min_of(x, y); }

// The estimate's centre and radius (own frame) and its case, from the
// nearest point q of the segment and k = D² = |V − q|².
struct Estimate {
  QS2 centre;
  QS radius;
};

Estimate estimate_of(const Obs& o, const Q2& q, const Q& k, ContactVertex& out) {
  const Q& ev = o.eps_v;
  const Q& ee_ = o.eps_e;
  const Q sum = ev + ee_;
  const Q diff = ev - ee_;
  Estimate est;
  if (sign(diff) <= 0 && k <= diff * diff) {
    out.estimate_case = EstimateCase::at_vertex;
    est.centre = to_qs2(o.v);
    est.radius = qs(ev);
  } else if (sign(diff) >= 0 && k <= diff * diff) {
    out.estimate_case = EstimateCase::on_edge;
    est.centre = to_qs2(q);
    est.radius = qs(ee_);
  } else {
    // D > |ε_v − ε_e| ≥ 0: centre (V + q)/2 + (ε_v − ε_e)(q − V)/(2D).
    out.estimate_case = EstimateCase::between;
    const Q2 mid = ratio(1, 2) * (o.v + q);
    const Q2 dir = q - o.v;
    const Q f_ = diff / (Q(2) * k);  // (ε_v − ε_e)/(2D) = f_·√k·… with 1/D = √k/k
    est.centre = {qs(mid.x, f_ * dir.x, k), qs(mid.y, f_ * dir.y, k)};
    est.radius = qs(sum / Q(2), ratio(-1, 2), k);
  }
  return est;
}

// The certificate, exactly (only meaningful when the region is not empty):
// the disk lies in both the vertex disk and the edge stadium, and its radius
// meets the dual bound.
bool certificate(const Obs& o, const Estimate& est, const Q& k, ContactVertex& out) {
  const Q& ev = o.eps_v;
  const Q& ee_ = o.eps_e;
  const Q sum = ev + ee_;
  const Q diff = ev - ee_;
  const QS D = qs(Q(0), Q(1), k);
  const QS2 v = to_qs2(o.v);
  const QS ev_r = qs(ev) - est.radius;
  const QS ee_r = qs(ee_) - est.radius;
  const bool nonneg = cert_nonneg(est.radius) && cert_nonneg(ev_r) && cert_nonneg(ee_r);
  const QS2 cv = sub(est.centre, v);
  const bool in_disk = cert_le(norm2(cv), ev_r * ev_r);
  const QS2 near = nearest_on_segment(o.a, o.b, est.centre);
  const QS2 cn = sub(est.centre, near);
  const bool in_stadium = cert_le(norm2(cn), ee_r * ee_r);
  const QS dual = min_qs(min_qs(qs(ev), qs(ee_)), qs(sum / Q(2)) - qs(ratio(1, 2)) * D);
  const bool optimal = cert_equal(est.radius, dual);
  const bool nearest = out.estimate_case != EstimateCase::on_edge ||
                       cert_le(qs(k), qs(diff * diff));  // q ∈ the chord
  return nonneg && in_disk && in_stadium && optimal && nearest;
}

// The centre's displacement bound w_c at φ_o (the derivation is in
// vertex_exact(), "Enclosures at φ_o"); Dv encloses D, adiff = |ε_v − ε_e|.
Ival centre_width(const Obs& o, const Ival& Dv, const Q& adiff) {
  const mpfr_prec_t p = o.prec;
  const Ival& eta = o.eta;
  Ival wc = eta;
  if (!o.rot.exact) {
    const Ival two_eta = Ival(Q(2), p) * eta;
    if ((Dv - two_eta).positive()) {
      wc = eta + upper(Ival(adiff, p) * eta / Dv);
    } else if ((Ival(adiff, p) - Ival(Q(3), p) * eta).negative() ||
               (Ival(adiff, p) - Ival(Q(3), p) * eta).has_zero()) {
      wc = eta + Ival(adiff, p);
    }
  }
  return wc;
}

// The estimate's enclosures in {W} and {T}, widened by w_c and, in the
// frame that turns, by the rotation's |centre_T|·δ.
void estimate_boxes(const Obs& o, const QS2& centre, const Ival& wc, ContactVertex& out) {
  const mpfr_prec_t p = o.prec;
  const Ival delta = o.rot.delta;
  const QS2 centre_W = own_to_W(o, centre);
  const QS2 centre_T = own_to_T(o, centre);
  // In the other frame the rotation adds |centre_T|·δ (|centre_W − c| = |centre_T|).
  const Ival extra = upper(sqrt(Ival(norm2(centre_T), p)) * delta);
  const Ival w_W = o.type == fast::ContactType::B ? wc : upper(wc + extra);
  const Ival w_T = o.type == fast::ContactType::A ? wc : upper(wc + extra);
  out.estimate = box(centre_W, w_W, p);
  const IvalPoint t = ival_box(centre_T, w_T, p);
  out.estimate_T = {to_enclosure(t.x), to_enclosure(t.y)};
  const Ival h = sqrt(sqr(t.x) + sqr(t.y));
  out.h = to_enclosure(h);
  if (h.positive()) {
    out.gamma = to_enclosure(atan2(t.y, t.x));
  } else {
    out.gamma = to_enclosure(join(-pi(p), pi(p)));
  }
  out.estimate_x = str(centre_W.x);
  out.estimate_y = str(centre_W.y);
}

// Whether the decisions hold at φ_o: each margin beyond η.
bool decided_at_phi(const Obs& o, const Q2& e, const Q& k, const Ival& Dv, const Q& adiff) {
  if (o.rot.exact) return true;
  const mpfr_prec_t p = o.prec;
  const Ival& eta = o.eta;
  const Q sum = o.eps_v + o.eps_e;
  auto clear = [&](const Ival& margin) { return (abs(margin) - eta).positive(); };
  bool ok = clear(Dv - Ival(sum, p));
  if (sign(o.eps_v) != 0) ok = ok && true;
  ok = ok && (k == Q(0) ? sign(adiff) != 0 && clear(Ival(adiff, p)) : clear(Dv - Ival(adiff, p)));
  // beyond_end: the projection's distance from the normals through the ends.
  const Ival l_iv = sqrt(Ival(norm2(e), p));
  const Ival proj = Ival(dot(o.v - o.a, e), p) / l_iv;  // along ê from a
  ok = ok && clear(proj) && clear(proj - l_iv);
  return ok;
}

}  // namespace

VertexExact vertex_exact(const Obs& o, unsigned bits) {
  VertexExact result;
  ContactVertex& out = result.out;
  out.input = o.input;
  if (o.input != InputStatus::ok) return result;
  const fast::Config& c_o = o.c_o;
  const mpfr_prec_t p = o.prec;
  out.orientation = orientation(c_o.phi, bits);
  const Q2 e = o.b - o.a;
  const Q ee = norm2(e);
  const Q lambda = dot(o.v - o.a, e) / ee;
  const Q lc = lambda < Q(0) ? Q(0) : (lambda > Q(1) ? Q(1) : lambda);
  const Q2 q = o.a + lc * e;   // nearest point of the segment, rational
  const Q k = norm2(o.v - q);  // D²
  const Q& ev = o.eps_v;
  const Q& ee_ = o.eps_e;
  const Q sum = ev + ee_;
  const Q diff = ev - ee_;
  out.beyond_end = lambda < Q(0) || lambda > Q(1);

  if (k > sum * sum) {
    out.kind = RegionKind::empty;
  } else if (k == sum * sum || sign(ev) == 0) {
    out.kind = RegionKind::single_point;
  } else {
    out.kind = RegionKind::nonempty;
  }

  const Estimate est = estimate_of(o, q, k, out);
  if (out.kind != RegionKind::empty) out.certified = certificate(o, est, k, out);

  // Enclosures at φ_o. Let η bound V's displacement (own frame).
  //  D, s and r* are 1-Lipschitz in V (r*: a disk of radius r in the region
  //  for V gives one of radius r − η for V', see contact_vertex.hpp).
  //  The centre: V and q are 1-Lipschitz; between, the centre is
  //  (V + q)/2 + ((ε_v − ε_e)/2)·û, û = (q − V)/D, and |dû| ≤ |d(q − V)|/D ≤
  //  |dV|/D. Along the path from V(φ_t) to V(φ_o) D ≥ D_t − η, so the centre
  //  moves by at most η + |ε_v − ε_e|·η/D_t when D_t > 2η; otherwise by at
  //  most η + |ε_v − ε_e| when |ε_v − ε_e| < 3η (û turns at most by 2) and η
  //  when |ε_v − ε_e| ≥ 3η (then D stays ≤ |ε_v − ε_e| on the whole path: the
  //  centre is V or q there). The pieces join continuously.
  const Ival& eta = o.eta;
  const Ival Dv = sqrt(Ival(k, p));
  out.distance = to_enclosure(widen(Dv, eta));
  const Q cr = cross(e, o.v - o.a);  // e × (V − a) = −n·(V − a)·|e| with n = perp_cw(ê)
  const Ival s_iv = widen(-Ival(cr, p) / sqrt(Ival(ee, p)), eta);
  out.offset = to_enclosure(s_iv);
  out.radius = to_enclosure(widen(Ival(est.radius, p), eta));
  {
    const Ival evi(ev, p), eei(ee_, p), zero(Q(0), p);
    const Ival w = min(s_iv + evi, eei) - max(s_iv - evi, -eei);
    out.normal_width = to_enclosure(max(zero, w));
  }
  const Q adiff = diff < Q(0) ? -diff : diff;
  estimate_boxes(o, est.centre, centre_width(o, Dv, adiff), out);
  out.radius_exact = str(est.radius);
  out.decided_at_phi = decided_at_phi(o, e, k, Dv, adiff);
  result.centre_own = est.centre;
  result.radius = est.radius;
  return result;
}

}  // namespace detail

ContactVertex contact_vertex(const fast::ContactFeatures& f, const fast::Config& c_o,
                             unsigned bits) {
  return vertex_exact(place(f, c_o, bits), bits).out;
}

RegionMembership region_contains(const fast::ContactFeatures& f, const fast::Config& c_o,
                                 fast::Vec2 pt, unsigned bits) {
  RegionMembership out;
  const Obs o = place(f, c_o, bits);
  out.input = o.input;
  if (o.input != InputStatus::ok) return out;
  if (!std::isfinite(pt.x) || !std::isfinite(pt.y)) {
    out.input = InputStatus::not_finite;
    return out;
  }
  const mpfr_prec_t p = o.prec;
  const Q2 pw{to_q(pt.x), to_q(pt.y)};
  const Q2 po = o.type == fast::ContactType::B ? pw : rotate_inverse(o.rot, pw - o.c);
  const Q2 e = o.b - o.a;
  const Q ee = norm2(e);
  Q lambda = dot(po - o.a, e) / ee;
  if (lambda < Q(0)) lambda = Q(0);
  if (lambda > Q(1)) lambda = Q(1);
  const Q dist2 = norm2(po - (o.a + lambda * e));
  const Q vd2 = norm2(po - o.v);
  out.inside = vd2 <= o.eps_v * o.eps_v && dist2 <= o.eps_e * o.eps_e;
  const Ival m1 = Ival(o.eps_v, p) - sqrt(Ival(vd2, p));
  const Ival m2 = Ival(o.eps_e, p) - sqrt(Ival(dist2, p));
  // At φ_o: V moves by η; for type-A p's own-frame image moves by |p − c|·δ.
  Ival w = o.eta;
  if (o.type == fast::ContactType::A) {
    w = upper(w + sqrt(Ival(norm2(pw - o.c), p)) * o.rot.delta);
  }
  const Ival margin = widen(min(m1, m2), w);
  out.margin = to_enclosure(margin);
  out.decided_at_phi = o.rot.exact || margin.positive() || margin.negative();
  return out;
}

// ---------------------------------------------------------------------------
// Under a sensing tolerance: type-A's tapered region
// ---------------------------------------------------------------------------

namespace {

struct IP {
  Ival x, y;
};

Ival norm(const IP& p) { return sqrt(sqr(p.x) + sqr(p.y)); }

// Three-way decision of the sign of an interval: −1, +1, or 0 (undecided).
int sgn(const Ival& x) { return x.positive() ? 1 : (x.negative() ? -1 : 0); }

struct Attempt {
  RegionKind kind = RegionKind::empty;
  EstimateCase estimate_case = EstimateCase::between;
  bool decided = true;
  bool consistent = true;
  IP centre_T{Ival(64), Ival(64)};
  Ival radius{64};
};

// One attempt at precision p (see sensing.hpp). The own frame is {T}: the
// edge is A's, exact; V is B's vertex at φ_t, widened by η.
Attempt attempt(const Obs& o, const Q& eps_a, const Q& eps_b, mpfr_prec_t p) {
  Attempt out;
  const bool swap = eps_a > eps_b;
  const Q2 a = swap ? o.b : o.a;
  const Q2 b = swap ? o.a : o.b;
  const Q ra = swap ? eps_b : eps_a;
  const Q dr = (swap ? eps_a : eps_b) - ra;  // ≥ 0
  const Ival eta = o.eta;
  const IP V{widen(Ival(o.v.x, p), eta), widen(Ival(o.v.y, p), eta)};
  const Ival ev(o.eps_v, p);
  const Ival zero(Q(0), p), one(Q(1), p), half(ratio(1, 2), p);
  const Q2 e = b - a;
  const Q L2 = norm2(e);
  const Ival L = sqrt(Ival(L2, p));
  const IP w{V.x - Ival(a.x, p), V.y - Ival(a.y, p)};
  const Ival ex(e.x, p), ey(e.y, p);
  const Ival t0 = (w.x * ex + w.y * ey) / Ival(L2, p);
  const Ival eta_l = abs(ex * w.y - ey * w.x) / L;  // distance of V from the line
  const Ival ra_i(ra, p), dr_i(dr, p);
  auto c_at = [&](const Ival& t) { return IP{Ival(a.x, p) + t * ex, Ival(a.y, p) + t * ey}; };
  auto r_at = [&](const Ival& t) { return ra_i + t * dr_i; };
  auto D_at = [&](const IP& c) { return norm(IP{V.x - c.x, V.y - c.y}); };

  // t_h and max h. K is the larger disk when ε_b − ε_a ≥ ℓ (exact test).
  const bool disk = dr * dr >= L2;
  Ival th = one;
  Ival kap(64), q(64);
  Ival hmax(64);
  bool interior = false;
  if (!disk) {
    kap = dr_i / L;
    q = sqrt(Ival(L2 - dr * dr, p)) / L;  // √(1 − κ²)
    const Ival ts = t0 + kap * eta_l / (q * L);
    th = clamp(ts, zero, one);
    interior = ts.positive() && (one - ts).positive();
  }
  const IP ch = c_at(th);
  const Ival rh = r_at(th);
  const Ival Dh = D_at(ch);
  // h(t_h): interior, the tangent-line form r(t₀) − η√(1 − κ²) (no
  // dependency on t_h's width); otherwise the interval extension at t_h.
  hmax = interior ? r_at(t0) - eta_l * q : rh - Dh;

  // Emptiness: r* < 0 iff ε_v + max h < 0 (ε_v > 0); ε_v = 0: {V} ∩ K.
  const int s_empty = sgn(ev + hmax);
  if (sign(o.eps_v) == 0) {
    const int s = sgn(hmax);
    out.kind = s < 0 ? RegionKind::empty : RegionKind::single_point;
    out.decided = s != 0 || hmax.nonnegative();
  } else {
    out.kind = s_empty < 0 ? RegionKind::empty
                           : (s_empty > 0 ? RegionKind::nonempty : RegionKind::single_point);
    out.decided = s_empty != 0;
  }

  // The three candidates; an undecided choice joins the enclosures.
  const int sA = sgn(hmax - ev);     // ≥ 0: at_vertex
  const int sC = sgn(Dh + rh - ev);  // ≤ 0: the r-cap binds
  IP centre{V.x, V.y};
  Ival radius = ev;
  Ival t_at = th;
  auto between = [&](IP& c, Ival& r) {
    const Ival m = half * (Dh + ev - rh);
    const Ival f = m / Dh;
    c = IP{V.x + f * (ch.x - V.x), V.y + f * (ch.y - V.y)};
    r = half * (ev + rh - Dh);
  };
  auto on_edge = [&](IP& c, Ival& r, Ival& t) {
    if (disk) {
      t = one;
    } else {
      const Ival R = ev - r_at(t0);
      const Ival disc = max(zero, sqr(R) - sqr(q) * sqr(eta_l));
      const Ival sc = (R - eta_l) * (R + eta_l) / (R * kap + sqrt(disc));
      t = clamp(t0 + sc / L, zero, one);
      t = max(t, th);
    }
    c = c_at(t);
    r = r_at(t);
  };
  if (sA > 0 || (hmax - ev).nonnegative()) {
    out.estimate_case = EstimateCase::at_vertex;
  } else if (sA < 0 && sC < 0) {
    out.estimate_case = EstimateCase::on_edge;
    on_edge(centre, radius, t_at);
  } else if (sA < 0 && sC > 0) {
    out.estimate_case = EstimateCase::between;
    between(centre, radius);
  } else {
    out.decided = false;
    IP c1{V.x, V.y}, c2{V.x, V.y};
    Ival r1 = ev, r2 = ev, t2 = th;
    if (sA <= 0) between(c1, r1);
    if (sC <= 0) on_edge(c2, r2, t2);
    if (sA == 0) {  // at_vertex or one of the others
      centre = IP{join(V.x, join(c1.x, c2.x)), join(V.y, join(c1.y, c2.y))};
      radius = join(ev, join(r1, r2));
    } else {
      centre = IP{join(c1.x, c2.x), join(c1.y, c2.y)};
      radius = join(r1, r2);
    }
    t_at = join(th, t2);
    out.estimate_case = EstimateCase::between;
  }
  // A decided degenerate D_h = 0 (V on the axis) in `between`: the centre
  // is V (m = 0 there); the division above gave an unbounded interval.
  if (!centre.x.finite() || !centre.y.finite()) {
    out.consistent = false;
  }
  // The certificate on the enclosures: D(centre, r*) ⊂ V_v and ⊂ D(c(t), r(t)).
  if (out.kind != RegionKind::empty && out.decided) {
    const Ival m1 = ev - norm(IP{centre.x - V.x, centre.y - V.y}) - radius;
    const IP ct = c_at(t_at);
    const Ival m2 = r_at(t_at) - norm(IP{centre.x - ct.x, centre.y - ct.y}) - radius;
    out.consistent = out.consistent && !m1.negative() && !m2.negative();
  }
  out.centre_T = centre;
  out.radius = radius;
  return out;
}

}  // namespace

SensedVertex sensed_contact_vertex(const SensedEdge& e, const fast::Config& c_o, unsigned bits) {
  SensedVertex out;
  if (!e.active) {
    const ContactVertex cv = contact_vertex(e.f, c_o, bits);
    out.input = cv.input;
    out.kind = cv.kind;
    out.estimate_case = cv.estimate_case;
    out.decided = cv.decided_at_phi;
    out.consistent = cv.certified || cv.kind == RegionKind::empty;
    out.estimate = cv.estimate;
    out.radius = cv.radius;
    return out;
  }
  const Obs o = place(e.f, c_o, bits);
  out.input = o.input;
  if (o.input != InputStatus::ok) return out;
  const Q ea = to_q(e.eps_a), eb = to_q(e.eps_b);
  mpfr_prec_t p = o.prec;
  Attempt at = attempt(o, ea, eb, p);
  for (int k = 0; k < 2 && !at.decided; ++k) {
    raising_precision();
    p *= 2;
    at = attempt(o, ea, eb, p);
  }
  out.kind = at.kind;
  out.estimate_case = at.estimate_case;
  out.decided = at.decided;
  out.consistent = at.consistent;
  out.radius = to_enclosure(at.radius);
  // {T} → {W}: c + R(φ_t)·p_T, and R(φ_o) differs from R(φ_t) by at most
  // |p_T|·δ on p_T.
  const Rot& r = o.rot;
  const Ival cx(r.c, p), sx(r.s, p);
  const IP& pt = at.centre_T;
  const Ival extra = upper(norm(pt) * r.delta);
  const Ival wx = Ival(o.c.x, p) + cx * pt.x - sx * pt.y;
  const Ival wy = Ival(o.c.y, p) + sx * pt.x + cx * pt.y;
  out.estimate = {to_enclosure(widen(wx, extra)), to_enclosure(widen(wy, extra))};
  if (out.decided && out.estimate_case == EstimateCase::at_vertex) {
    // The centre is B's vertex itself, static in {W}: exactly the input.
    out.estimate = {to_enclosure(Ival::of_double(e.f.vertex.p.x, p)),
                    to_enclosure(Ival::of_double(e.f.vertex.p.y, p))};
  }
  return out;
}

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
