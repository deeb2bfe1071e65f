// Type-A's reduced region under a sensing tolerance (SPEC §6) in the exact
// reference: V_v ∩ conv(D(V_a, ε_a) ∪ D(V_b, ε_b)), its emptiness and its
// maximum inscribed circle, as MPFI enclosures (sensing.hpp has the method;
// docs/float-uncertainty.md, "The tapered stadium", the proofs).
#include "gur/exact/sensing.hpp"
#include "numeric.hpp"
#include "uncertainty_internal.hpp"

namespace gur::exact {
inline namespace online {

using namespace detail;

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
  const Ival zero(Q(0), p), one(Q(1), p), half(Q(1, 2), p);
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

}  // namespace online
}  // namespace gur::exact
