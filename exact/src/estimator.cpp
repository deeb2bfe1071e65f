// The estimated edge (29)–(30) and the exact estimator (estimator.hpp), with
// the exact check (CORE::Expr, at φ_t) that the modified C-face of an
// observed contact passes through the observed position.
#include "gur/exact/estimator.hpp"

#include <CGAL/CORE_Expr.h>

#include <stdexcept>

#include "beta_range.hpp"
#include "numeric.hpp"
#include "observation.hpp"

namespace gur::exact::inline online {

const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::ok:
      return "ok";
    case Status::inconsistent_vertex:
      return "inconsistent_vertex";
    case Status::inconsistent_beta:
      return "inconsistent_beta";
    case Status::invalid_input:
      return "invalid_input";
  }
  return "invalid_input";
}

namespace detail {
namespace {

// ---------------------------------------------------------------------------
// (29)–(30) by interval arithmetic
// ---------------------------------------------------------------------------

struct EdgeIv {
  Ival psi_W, d_W, psi_T, d_T;
  explicit EdgeIv(mpfr_prec_t p) : psi_W(p), d_W(p), psi_T(p), d_T(p) {}
};

EdgeIv estimated_edge_iv(const Obs& o, const Ival& beta_e, const Ival& vx, const Ival& vy) {
  const mpfr_prec_t p = o.prec;
  EdgeIv out(p);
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

// ---------------------------------------------------------------------------
// The exact check, with CORE::Expr
// ---------------------------------------------------------------------------

using CORE::Expr;

Expr ex(const Q& q) { return Expr(CORE::BigRat(q.mpq())); }
Expr ex(const QS& x) {
  if (sign(x.b) == 0 || sign(x.k) == 0) return ex(x.a);
  return ex(x.a) + ex(x.b) * CORE::sqrt(ex(x.k));
}

struct E2 {
  Expr x, y;
};
E2 ex(const QS2& v) { return {ex(v.x), ex(v.y)}; }
E2 operator+(const E2& a, const E2& b) { return {a.x + b.x, a.y + b.y}; }
E2 operator-(const E2& a, const E2& b) { return {a.x - b.x, a.y - b.y}; }
E2 operator-(const E2& a) { return {-a.x, -a.y}; }
Expr dot(const E2& a, const E2& b) { return a.x * b.x + a.y * b.y; }
Expr cross(const E2& a, const E2& b) { return a.x * b.y - a.y * b.x; }
E2 rot(const Rot& r, const E2& v) {
  return {ex(r.c) * v.x - ex(r.s) * v.y, ex(r.s) * v.x + ex(r.c) * v.y};
}
E2 rot_inv(const Rot& r, const E2& v) {
  return {ex(r.c) * v.x + ex(r.s) * v.y, -ex(r.s) * v.x + ex(r.c) * v.y};
}

// The exact unit direction of an end of R_β.
E2 end_direction(const RangeState& range, const Breakpoint& x) {
  if (x.kind == Breakpoint::dir) return ex(x.d.v);
  const BetaMaxData& bm = range.beta_max();
  const Q2& e = range.edge();
  const Q2 ep = perp_ccw(e);
  const Expr side = x.kind == Breakpoint::window_hi ? Expr(1) : Expr(-1);
  const Expr C = ex(bm.C);
  const Expr S = CORE::sqrt(ex(bm.S2));
  const Expr m = ex(bm.m);
  return {(C * ex(e.x) + side * S * ex(ep.x)) / m, (C * ex(e.y) + side * S * ex(ep.y)) / m};
}

// The modified C-face at φ_t through the estimates, evaluated at (x_o, y_o):
// exactly zero by the definition of the estimates.
bool passes_through(const Obs& o, const QS2& centre_own, const RangeState& range) {
  const std::vector<Breakpoint>& ends = range.ends();
  const E2 um = end_direction(range, ends.front());
  const E2 uM = end_direction(range, ends.back());
  // The direction at the midpoint angle of [β_m, β_M] (the width is < 2π).
  E2 ue;
  const int turn = cross(um, uM).sign();
  if (turn > 0) {
    ue = um + uM;
  } else if (turn < 0) {
    ue = -(um + uM);
  } else if (dot(um, uM).sign() > 0) {
    ue = um;
  } else {
    ue = {-um.y, um.x};
  }
  const E2 ne{ue.y, -ue.x};  // the estimated edge's outward normal, own frame
  const E2 c{ex(o.c.x), ex(o.c.y)};
  const E2 ve = ex(centre_own);
  if (o.type == fast::ContactType::B) {
    // Edge line in {W}: n_e·p = n_e·V_e. Vertex in {T}: p_T = R(φ_t)ᵀ(V_e − c).
    // C-face: n_e·(x, y) = n_e·V_e − n_e·R(φ_t)p_T.
    const E2 pt = rot_inv(o.rot, ve - c);
    const Expr residual = dot(ne, c) - (dot(ne, ve) - dot(ne, rot(o.rot, pt)));
    return residual.sign() == 0;
  }
  // Type-A: edge line in {T}: n_e·p = d_T with the vertex in {T}; the vertex
  // in {W}: V_W = c + R(φ_t)V_T; C-face normal n_W = −R(φ_t)n_e,
  // d_f = n_W·V_W + d_T (32).
  const Expr dT = dot(ne, ve);
  const E2 vw = c + rot(o.rot, ve);
  const E2 nw = -rot(o.rot, ne);
  const Expr residual = dot(nw, c) - (dot(nw, vw) + dT);
  return residual.sign() == 0;
}

}  // namespace
}  // namespace detail

using namespace detail;

EstimatedEdge estimated_edge(const fast::ContactFeatures& f, const fast::Config& c_o,
                             const Enclosure& beta_e, const EnclosedPoint& vertex_estimate_W,
                             unsigned bits) {
  EstimatedEdge out;
  const Obs o = place(f, c_o, bits);
  out.input = o.input;
  if (o.input != InputStatus::ok) return out;
  const mpfr_prec_t p = o.prec;
  const EdgeIv e =
      estimated_edge_iv(o, of_enclosure(beta_e, p), of_enclosure(vertex_estimate_W.x, p),
                        of_enclosure(vertex_estimate_W.y, p));
  out.psi_W = to_enclosure(e.psi_W);
  out.d_W = to_enclosure(e.d_W);
  out.psi_T = to_enclosure(e.psi_T);
  out.d_T = to_enclosure(e.d_T);
  return out;
}

// ---------------------------------------------------------------------------
// Estimator
// ---------------------------------------------------------------------------

struct Estimator::Impl {
  fast::ContactFeatures f;
  unsigned bits;
  mpfr_prec_t prec;
  BetaMax bm;
  RangeState range;
  EnclosedGeometry estimated;
  std::uint32_t accepted = 0;

  Impl(const fast::ContactFeatures& features, unsigned b, const Obs& first)
      : f(features),
        bits(b),
        prec(working_prec(b)),
        bm(exact::beta_max(features.edge, b)),
        range(first.a, first.b, first.eps_e, first.eps_te, working_prec(b)),
        estimated(enclosed_geometry(features, b)) {}
};

namespace {

Obs checked(const fast::ContactFeatures& f, unsigned bits) {
  Obs o = place(f, fast::Config{}, bits);
  if (o.input != InputStatus::ok) {
    throw std::invalid_argument(std::string("gur::exact::Estimator: the contact's features are "
                                            "refused: ") +
                                to_string(o.input));
  }
  return o;
}

fast::ContactFeatures features_of(const fast::Task& task, const fast::Contact& c) {
  if (!fast::in_range(task, c)) {
    throw std::invalid_argument("gur::exact::Estimator: contact " + fast::label(c) +
                                " is out of range for the task");
  }
  return fast::contact_features(task, c);
}

}  // namespace

Estimator::Estimator(const fast::ContactFeatures& f, unsigned bits)
    : impl_(std::make_unique<Impl>(f, bits, checked(f, bits))) {}

Estimator::Estimator(const fast::Task& task, const fast::Contact& c, unsigned bits)
    : Estimator(features_of(task, c), bits) {}

Estimator::~Estimator() = default;
Estimator::Estimator(Estimator&&) noexcept = default;
Estimator& Estimator::operator=(Estimator&&) noexcept = default;
Estimator::Estimator(const Estimator& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
Estimator& Estimator::operator=(const Estimator& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}

const BetaMax& Estimator::beta_max() const { return impl_->bm; }
BetaRange Estimator::beta_range() const { return impl_->range.result(true); }
std::uint32_t Estimator::observations() const { return impl_->accepted; }
EnclosedGeometry Estimator::estimated() const { return impl_->estimated; }

Step Estimator::observe(const fast::Config& c_o) {
  Impl& s = *impl_;
  Step step;
  const Obs o = place(s.f, c_o, s.bits);
  step.input = o.input;
  if (o.input != InputStatus::ok) {
    step.status = Status::invalid_input;
    step.beta_range = s.range.result(false);
    return step;
  }
  const VertexExact ve = vertex_exact(o, s.bits);
  step.vertex = ve.out;
  if (ve.out.kind == RegionKind::empty) {
    step.status = Status::inconsistent_vertex;
    step.beta_range = s.range.result(false);
    return step;
  }
  RangeState next = s.range.with(o);
  if (next.empty()) {
    step.status = Status::inconsistent_beta;
    step.beta_range = next.result(true);
    return step;
  }
  // Commit.
  s.range = std::move(next);
  ++s.accepted;
  step.status = Status::ok;
  step.beta_range = s.range.result(true);
  const mpfr_prec_t p = s.prec;
  const Ival beta_e = of_enclosure(step.beta_range.beta_e, p);
  const Ival vx = of_enclosure(ve.out.estimate.x, p);
  const Ival vy = of_enclosure(ve.out.estimate.y, p);
  const EdgeIv e = estimated_edge_iv(o, beta_e, vx, vy);
  step.edge.psi_W = to_enclosure(e.psi_W);
  step.edge.d_W = to_enclosure(e.d_W);
  step.edge.psi_T = to_enclosure(e.psi_T);
  step.edge.d_T = to_enclosure(e.d_T);
  EnclosedGeometry g;
  g.type = s.f.type;
  if (s.f.type == fast::ContactType::B) {
    g.vertex = ve.out.estimate_T;  // A's vertex, in {T}
    g.edge_psi = step.edge.psi_W;  // B's edge, in {W}
    g.edge_d = step.edge.d_W;
  } else {
    g.vertex = ve.out.estimate;    // B's vertex, in {W}
    g.edge_psi = step.edge.psi_T;  // A's edge, in {T}
    g.edge_d = step.edge.d_T;
  }
  s.estimated = g;
  step.estimated = g;
  step.modified_cface = cface(g, c_o.phi, s.bits);
  step.modified_residual = cface_residual(g, c_o, s.bits);
  step.passes_through_observed = passes_through(o, ve.centre_own, s.range);
  return step;
}

}  // namespace gur::exact::inline online
