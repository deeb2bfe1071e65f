// Placing an observation exactly (uncertainty_internal.hpp) and the observed
// contact (uncertainty.hpp), from the definitions of SPEC §3
// (docs/exact-reference.md).
#include <cmath>
#include <stdexcept>

#include "gur/exact/uncertainty.hpp"
#include "uncertainty_internal.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

namespace detail {

Obs::Obs() : eta(64) {}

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
  const Q kq = nearest_integer(mid_q(x / two_pi));
  Ival r = x - Ival(kq, p) * two_pi;
  return r;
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

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
