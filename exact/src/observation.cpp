// Placing an observation exactly; β_max (10)–(11); the contact vertex
// (12)–(16). Everything from the definitions of SPEC §3 (the derivations are
// in the public headers beta_max.hpp and contact_vertex.hpp and in
// docs/exact-reference.md).
#include <cmath>
#include <stdexcept>

#include "gur/exact/beta_max.hpp"
#include "gur/exact/contact_vertex.hpp"
#include "gur/exact/uncertainty.hpp"
#include "observation.hpp"

namespace gur::exact {
inline namespace online {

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

namespace detail {

Obs::Obs() : eta(64) {}

BetaMaxData::BetaMaxData() : value(64), tangent_margin(64), unbounded_margin(64) {}

namespace {

bool finite(fast::Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

Q2 q2(fast::Vec2 p) { return {to_q(p.x), to_q(p.y)}; }

InputStatus check(const fast::ContactFeatures& f, const fast::Config& c_o) {
  if (f.type != fast::ContactType::A && f.type != fast::ContactType::B) {
    return InputStatus::not_finite;
  }
  if (!finite(f.vertex.p) || !finite(f.edge.a) || !finite(f.edge.b) ||
      !std::isfinite(f.vertex.eps) || !std::isfinite(f.edge.eps) || !std::isfinite(f.edge.eps_t) ||
      !std::isfinite(c_o.x) || !std::isfinite(c_o.y) || !std::isfinite(c_o.phi)) {
    return InputStatus::not_finite;
  }
  if (f.vertex.eps < 0.0 || f.edge.eps < 0.0 || f.edge.eps_t < 0.0) {
    return InputStatus::negative_radius;
  }
  if (f.edge.eps_t > f.edge.eps) return InputStatus::tolerance_exceeds_radius;
  if (f.edge.a == f.edge.b) return InputStatus::degenerate_edge;
  return InputStatus::ok;
}

}  // namespace

Obs place(const fast::ContactFeatures& f, const fast::Config& c_o, unsigned bits) {
  Obs o;
  o.type = f.type;
  o.c_o = c_o;
  o.input = check(f, c_o);
  o.prec = working_prec(bits);
  if (o.input != InputStatus::ok) return o;
  o.rot = rotation(c_o.phi, bits);
  o.c = {to_q(c_o.x), to_q(c_o.y)};
  o.a = q2(f.edge.a);
  o.b = q2(f.edge.b);
  o.vertex_raw = q2(f.vertex.p);
  o.eps_e = to_q(f.edge.eps);
  o.eps_te = to_q(f.edge.eps_t);
  o.eps_v = to_q(f.vertex.eps);
  Q h2;
  if (f.type == fast::ContactType::B) {
    // A's vertex placed in {W}: c + R(φ_t) p_T. Between φ_t and φ_o it moves
    // along a circle of radius |p_T| about c: chord ≤ arc = |p_T|·|φ_t − φ_o|.
    o.v = o.c + rotate(o.rot, o.vertex_raw);
    h2 = norm2(o.vertex_raw);
  } else {
    // B's vertex in {T}: R(φ_t)ᵀ(V − c). It moves on a circle of radius
    // |V − c| as φ changes.
    o.v = rotate_inverse(o.rot, o.vertex_raw - o.c);
    h2 = norm2(o.vertex_raw - o.c);
  }
  o.eta = upper(sqrt(Ival(h2, o.prec)) * o.rot.delta);
  return o;
}

QS2 to_qs2(const Q2& p) { return {qs(p.x), qs(p.y)}; }

QS2 own_to_W(const Obs& o, const QS2& p) {
  if (o.type == fast::ContactType::B) return p;
  const Rot& r = o.rot;
  return {r.c * p.x - r.s * p.y + qs(o.c.x), r.s * p.x + r.c * p.y + qs(o.c.y)};
}

QS2 own_to_T(const Obs& o, const QS2& p) {
  if (o.type == fast::ContactType::A) return p;
  const Rot& r = o.rot;
  const QS dx = p.x - qs(o.c.x);
  const QS dy = p.y - qs(o.c.y);
  return {r.c * dx + r.s * dy, -(r.s * dx) + r.c * dy};
}

IvalPoint ival_box(const QS2& p, const Ival& radius, mpfr_prec_t prec) {
  return {widen(Ival(p.x, prec), radius), widen(Ival(p.y, prec), radius)};
}

EnclosedPoint box(const QS2& p, const Ival& radius, mpfr_prec_t prec) {
  const IvalPoint b = ival_box(p, radius, prec);
  return {to_enclosure(b.x), to_enclosure(b.y)};
}

Ival reduce_angle(const Ival& x) {
  const mpfr_prec_t p = x.prec();
  const Ival two_pi = Ival(Q(2), p) * pi(p);
  // k = round(mid(x)/2π), exact as a rational, and x − 2πk. The result's
  // midpoint is in [−π, π]; an end may pass ±π by the width: the angle is in
  // the enclosure modulo 2π (as the float path's bounds are).
  const Q mid = mid_q(x / two_pi);
  mpz_t k;
  mpz_init(k);
  {
    // round to nearest integer: floor(mid + 1/2)
    Q half = mid + Q(1, 2);
    mpz_fdiv_q(k, mpq_numref(half.mpq()), mpq_denref(half.mpq()));
  }
  Q kq;
  mpq_set_z(kq.mpq(), k);
  mpz_clear(k);
  Ival r = x - Ival(kq, p) * two_pi;
  return r;
}

// ---------------------------------------------------------------------------
// β_max
// ---------------------------------------------------------------------------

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
    const bool on_boundary = compare(norm2(v_minus_e), qs(four_e2)) == 0;
    const QS cr = cross(v, d.e);
    const bool tangent = compare(cr * cr, qs(four_e2) * norm2(v)) == 0;
    const bool long_enough = sign(L) <= 0 || compare(L * L, qs(k1)) <= 0;
    const bool short_enough = compare(qs(k1), (l + qs(Q(2) * T)) * (l + qs(Q(2) * T))) <= 0;
    const bool angle = compare(dot(v, d.e), qs(k1)) == 0;  // v*·e = k1 = |v*|·l₀·cos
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
    const QS half = qs(Q(1, 2)) - qs(Q(1, 2)) * d.cosv;
    d.value = Ival(Q(2), p) * asin(sqrt(Ival(half, p)));
    // Certificate: L > 0; the circle |w| = L meets the disk's boundary at the
    // angle whose cosine is cosv (law of cosines: L² + m − 2L·C = 4ε_e²);
    // |cosv| ≤ 1; and L ≥ s (or s² < 0), so that g is increasing on
    // [L, ∞) and L is the best radius.
    const bool positive = sign(L) > 0;
    const bool cosines = compare(L * L + qs(m) - qs(Q(2)) * L * C, qs(four_e2)) == 0;
    const bool in_range = compare(d.cosv, qs(Q(1))) <= 0 && compare(d.cosv, qs(Q(-1))) >= 0;
    const Q s2 = m - four_e2;
    const bool monotone = sign(s2) < 0 || compare(L * L, qs(s2)) >= 0;
    d.certified = positive && cosines && in_range && monotone;
  }
  return d;
}

}  // namespace detail

using namespace detail;

// ---------------------------------------------------------------------------
// observe_contact
// ---------------------------------------------------------------------------

ObservedContact observe_contact(const fast::ContactFeatures& f, const fast::Config& c_o,
                                unsigned bits) {
  const Obs o = place(f, c_o, bits);
  ObservedContact out;
  out.input = o.input;
  out.type = f.type;
  out.c_o = c_o;
  if (o.input != InputStatus::ok) return out;
  const mpfr_prec_t p = o.prec;
  out.orientation = orientation(c_o.phi, bits);
  out.a_own = f.edge.a;
  out.b_own = f.edge.b;
  out.eps_e = f.edge.eps;
  out.eps_te = f.edge.eps_t;
  out.eps_v = f.vertex.eps;
  // Placement at the double φ_o, by MPFI on cos φ_o and sin φ_o.
  const Ival& cs = o.rot.cos_phi;
  const Ival& sn = o.rot.sin_phi;
  auto place_at_phi = [&](const Q2& pt) -> EnclosedPoint {
    const Ival x(pt.x, p), y(pt.y, p);
    return {to_enclosure(Ival(o.c.x, p) + cs * x - sn * y),
            to_enclosure(Ival(o.c.y, p) + sn * x + cs * y)};
  };
  auto raw = [&](const Q2& pt) -> EnclosedPoint {
    return {to_enclosure(Ival(pt.x, p)), to_enclosure(Ival(pt.y, p))};
  };
  const Q2 e = o.b - o.a;
  const Q2 n = perp_cw(e);
  const Ival psi_own = atan2(Ival(n.y, p), Ival(n.x, p));
  const Ival shift = Ival::of_double(c_o.phi, p) + pi(p);
  if (f.type == fast::ContactType::B) {
    out.a = raw(o.a);
    out.b = raw(o.b);
    out.v = place_at_phi(o.vertex_raw);
    out.psi_W = to_enclosure(psi_own);
    out.psi_T = to_enclosure(reduce_angle(psi_own - shift));
  } else {
    out.a = place_at_phi(o.a);
    out.b = place_at_phi(o.b);
    out.v = raw(o.vertex_raw);
    out.psi_T = to_enclosure(psi_own);
    out.psi_W = to_enclosure(reduce_angle(psi_own + shift));
  }
  out.l0 = to_enclosure(sqrt(Ival(norm2(e), p)));
  out.v_own_x = str(o.v.x);
  out.v_own_y = str(o.v.y);
  out.eta = to_enclosure(o.eta).hi;
  return out;
}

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

// ---------------------------------------------------------------------------
// The contact vertex
// ---------------------------------------------------------------------------

namespace detail {
namespace {

// The point of the segment [a, b] nearest p (p ∈ Q(√k)²), exactly.
QS2 nearest_on_segment(const Q2& a, const Q2& b, const QS2& p) {
  const Q2 e = b - a;
  const Q ee = norm2(e);
  QS lambda = (Q(1) / ee) * dot(p - a, e);
  if (sign(lambda) < 0) lambda = qs(Q(0));
  if (compare(lambda, qs(Q(1))) > 0) lambda = qs(Q(1));
  return {qs(a.x) + e.x * lambda, qs(a.y) + e.y * lambda};
}

QS2 sub(const QS2& u, const QS2& v) { return {u.x - v.x, u.y - v.y}; }

const QS& min_qs(const QS& x, const QS& y) { return compare(x, y) <= 0 ? x : y; }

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

  const QS D = qs(Q(0), Q(1), k);
  QS2 centre;
  QS radius;
  const QS2 v = to_qs2(o.v);
  const QS2 qq = to_qs2(q);
  if (sign(diff) <= 0 && k <= diff * diff) {
    out.estimate_case = EstimateCase::at_vertex;
    centre = v;
    radius = qs(ev);
  } else if (sign(diff) >= 0 && k <= diff * diff) {
    out.estimate_case = EstimateCase::on_edge;
    centre = qq;
    radius = qs(ee_);
  } else {
    // D > |ε_v − ε_e| ≥ 0: centre (V + q)/2 + (ε_v − ε_e)(q − V)/(2D).
    out.estimate_case = EstimateCase::between;
    const Q2 mid = Q(1, 2) * (o.v + q);
    const Q2 dir = q - o.v;
    const Q f_ = diff / (Q(2) * k);  // (ε_v − ε_e)/(2D) = f_·√k·… with 1/D = √k/k
    centre = {qs(mid.x, f_ * dir.x, k), qs(mid.y, f_ * dir.y, k)};
    radius = qs(sum / Q(2), Q(-1, 2), k);
  }

  // The certificate, exactly (only meaningful when the region is not empty).
  if (out.kind != RegionKind::empty) {
    const QS ev_r = qs(ev) - radius;
    const QS ee_r = qs(ee_) - radius;
    const bool nonneg = sign(radius) >= 0 && sign(ev_r) >= 0 && sign(ee_r) >= 0;
    const QS2 cv = sub(centre, v);
    const bool in_disk = compare(norm2(cv), ev_r * ev_r) <= 0;
    const QS2 near = nearest_on_segment(o.a, o.b, centre);
    const QS2 cn = sub(centre, near);
    const bool in_stadium = compare(norm2(cn), ee_r * ee_r) <= 0;
    const QS dual = min_qs(min_qs(qs(ev), qs(ee_)), qs(sum / Q(2)) - qs(Q(1, 2)) * D);
    const bool optimal = compare(radius, dual) == 0;
    const bool nearest =
        out.estimate_case != EstimateCase::on_edge || k <= diff * diff;  // q ∈ the chord
    out.certified = nonneg && in_disk && in_stadium && optimal && nearest;
  }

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
  out.radius = to_enclosure(widen(Ival(radius, p), eta));
  {
    const Ival evi(ev, p), eei(ee_, p), zero(Q(0), p);
    const Ival w = min(s_iv + evi, eei) - max(s_iv - evi, -eei);
    out.normal_width = to_enclosure(max(zero, w));
  }
  const Q adiff = diff < Q(0) ? -diff : diff;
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
  out.radius_exact = str(radius);

  // Whether the decisions hold at φ_o: each margin beyond η.
  if (o.rot.exact) {
    out.decided_at_phi = true;
  } else {
    auto clear = [&](const Ival& margin) { return (abs(margin) - eta).positive(); };
    bool ok = clear(Dv - Ival(sum, p));
    if (sign(ev) != 0) ok = ok && true;
    ok = ok && (k == Q(0) ? sign(adiff) != 0 && clear(Ival(adiff, p)) : clear(Dv - Ival(adiff, p)));
    // beyond_end: the projection's distance from the normals through the ends.
    const Ival l_iv = sqrt(Ival(ee, p));
    const Ival proj = Ival(dot(o.v - o.a, e), p) / l_iv;  // along ê from a
    ok = ok && clear(proj) && clear(proj - l_iv);
    out.decided_at_phi = ok;
  }
  result.centre_own = centre;
  result.radius = radius;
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

}  // namespace online
}  // namespace gur::exact
