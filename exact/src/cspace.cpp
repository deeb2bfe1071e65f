// C-faces, C-edges and C-arc points in the exact reference (cspace.hpp):
// exact lines at φ_t with rational coefficients (CGAL's exact Line_2 for the
// intersections), enclosures at the double φ by MPFI.
#include "gur/exact/cspace.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

#include <cmath>
#include <stdexcept>

#include "numeric.hpp"
#include "observation.hpp"

namespace gur::exact {
inline namespace online {

const char* to_string(CEdgeKind k) noexcept {
  switch (k) {
    case CEdgeKind::point:
      return "point";
    case CEdgeKind::parallel:
      return "parallel";
    case CEdgeKind::undetermined:
      return "undetermined";
  }
  return "unknown";
}

namespace detail {
namespace {

using Kernel = CGAL::Simple_cartesian<Q>;

bool finite(fast::Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// The task coordinates of a contact.
struct Feat {
  InputStatus input = InputStatus::ok;
  fast::ContactType type = fast::ContactType::B;
  Q2 vertex;  ///< own frame of the vertex ({T} for type-B, {W} for type-A)
  Q2 a;       ///< the edge, own frame
  Q2 b;
};

Feat feat(const fast::ContactFeatures& f) {
  Feat r;
  r.type = f.type;
  if ((f.type != fast::ContactType::A && f.type != fast::ContactType::B) || !finite(f.vertex.p) ||
      !finite(f.edge.a) || !finite(f.edge.b)) {
    r.input = InputStatus::not_finite;
    return r;
  }
  if (f.edge.a == f.edge.b) {
    r.input = InputStatus::degenerate_edge;
    return r;
  }
  r.vertex = {to_q(f.vertex.p.x), to_q(f.vertex.p.y)};
  r.a = {to_q(f.edge.a.x), to_q(f.edge.a.y)};
  r.b = {to_q(f.edge.b.x), to_q(f.edge.b.y)};
  return r;
}

// The exact C-face line A x + B y = C at φ_t, (A, B) = |e|(cos ψ_W, sin ψ_W).
struct LineQ {
  Q A, B, C;
  Q n2;  ///< A² + B² = |e|²
};

LineQ line_exact(const Feat& f, const Rot& r) {
  const Q2 N = perp_cw(f.b - f.a);
  LineQ l;
  l.n2 = norm2(N);
  if (f.type == fast::ContactType::B) {
    l.A = N.x;
    l.B = N.y;
    l.C = dot(N, f.a) - dot(N, rotate(r, f.vertex));
  } else {
    const Q2 nw = -rotate(r, N);
    l.A = nw.x;
    l.B = nw.y;
    l.C = dot(nw, f.vertex) + dot(N, f.a);
  }
  return l;
}

// A C-face at the double φ, as intervals.
struct FaceIv {
  Ival nx, ny, psi, d, dpsi, dd;
  explicit FaceIv(mpfr_prec_t p) : nx(p), ny(p), psi(p), d(p), dpsi(p), dd(p) {}
};

Ival cross_iv(const Ival& ax, const Ival& ay, const Ival& bx, const Ival& by) {
  return ax * by - ay * bx;
}

FaceIv face_nominal(const Feat& f, const Rot& r, mpfr_prec_t p) {
  FaceIv out(p);
  const Q2 N = perp_cw(f.b - f.a);
  const Ival len = sqrt(Ival(norm2(N), p));
  const Ival Nx(N.x, p), Ny(N.y, p);
  const Ival& c = r.cos_phi;
  const Ival& s = r.sin_phi;
  if (f.type == fast::ContactType::B) {
    out.nx = Nx / len;
    out.ny = Ny / len;
    out.psi = atan2(Ny, Nx);
    const Ival px(f.vertex.x, p), py(f.vertex.y, p);
    const Ival rx = c * px - s * py;
    const Ival ry = s * px + c * py;
    out.d = Ival(dot(N, f.a), p) / len - (out.nx * rx + out.ny * ry);
    out.dpsi = Ival(Q(0), p);
    out.dd = cross_iv(out.nx, out.ny, rx, ry);
  } else {
    // n_W = −R(φ)N/|N|, ψ_W = ψ_T + φ + π.
    out.nx = -(c * Nx - s * Ny) / len;
    out.ny = -(s * Nx + c * Ny) / len;
    out.psi = reduce_angle(atan2(Ny, Nx) + Ival::of_double(r.phi, p) + pi(p));
    const Ival vx(f.vertex.x, p), vy(f.vertex.y, p);
    out.d = out.nx * vx + out.ny * vy + Ival(dot(N, f.a), p) / len;
    out.dpsi = Ival(Q(1), p);
    out.dd = cross_iv(out.nx, out.ny, vx, vy);
  }
  return out;
}

FaceIv face_enclosed(const EnclosedGeometry& g, const Rot& r, mpfr_prec_t p) {
  FaceIv out(p);
  const Ival psi = of_enclosure(g.edge_psi, p);
  const Ival de = of_enclosure(g.edge_d, p);
  const Ival vx = of_enclosure(g.vertex.x, p), vy = of_enclosure(g.vertex.y, p);
  const Ival& c = r.cos_phi;
  const Ival& s = r.sin_phi;
  const Ival ex = cos(psi), ey = sin(psi);
  if (g.type == fast::ContactType::B) {
    out.nx = ex;
    out.ny = ey;
    out.psi = psi;
    const Ival rx = c * vx - s * vy;
    const Ival ry = s * vx + c * vy;
    out.d = de - (ex * rx + ey * ry);
    out.dpsi = Ival(Q(0), p);
    out.dd = cross_iv(ex, ey, rx, ry);
  } else {
    out.nx = -(c * ex - s * ey);
    out.ny = -(s * ex + c * ey);
    out.psi = reduce_angle(psi + Ival::of_double(r.phi, p) + pi(p));
    out.d = out.nx * vx + out.ny * vy + de;
    out.dpsi = Ival(Q(1), p);
    out.dd = cross_iv(out.nx, out.ny, vx, vy);
  }
  return out;
}

CFace to_public(const FaceIv& f, fast::ContactType type, double phi, unsigned bits) {
  CFace out;
  out.type = type;
  out.phi = phi;
  out.orientation = orientation(phi, bits);
  out.normal = {to_enclosure(f.nx), to_enclosure(f.ny)};
  out.psi = to_enclosure(f.psi);
  out.d = to_enclosure(f.d);
  out.dpsi_dphi = to_enclosure(f.dpsi);
  out.dd_dphi = to_enclosure(f.dd);
  return out;
}

// The intersection of two C-faces at φ and its derivative along φ.
struct EdgeIv {
  bool zero_in_det = false;
  Ival x, y, dx, dy, det;
  explicit EdgeIv(mpfr_prec_t p) : x(p), y(p), dx(p), dy(p), det(p) {}
};

EdgeIv edge_iv(const FaceIv& i, const FaceIv& j, mpfr_prec_t p) {
  EdgeIv out(p);
  out.det = cross_iv(i.nx, i.ny, j.nx, j.ny);
  if (out.det.has_zero()) {
    out.zero_in_det = true;
    return out;
  }
  // n_i·e = d_i, n_j·e = d_j (Cramer).
  out.x = (i.d * j.ny - j.d * i.ny) / out.det;
  out.y = (i.nx * j.d - j.nx * i.d) / out.det;
  // e' = N⁻¹(d' − N'e), the rows of N' being ψ'_k·(−n_ky, n_kx).
  const Ival ri = i.dd - i.dpsi * (-i.ny * out.x + i.nx * out.y);
  const Ival rj = j.dd - j.dpsi * (-j.ny * out.x + j.nx * out.y);
  out.dx = (ri * j.ny - rj * i.ny) / out.det;
  out.dy = (i.nx * rj - j.nx * ri) / out.det;
  return out;
}

void fill_point(CEdge& out, const EdgeIv& e) {
  out.det = to_enclosure(e.det);
  if (e.zero_in_det) return;
  out.point = {to_enclosure(e.x), to_enclosure(e.y)};
  out.dpoint_dphi = {to_enclosure(e.dx), to_enclosure(e.dy)};
}

// The exact C-edge at φ_t (CGAL); false when parallel.
bool edge_exact(const LineQ& li, const LineQ& lj, Q2& point) {
  const Kernel::Line_2 a(li.A, li.B, -li.C);
  const Kernel::Line_2 b(lj.A, lj.B, -lj.C);
  if (CGAL::parallel(a, b)) return false;
  const auto hit = CGAL::intersection(a, b);
  const Kernel::Point_2* q = hit ? boost::get<Kernel::Point_2>(&*hit) : nullptr;
  if (q == nullptr) throw std::logic_error("gur::exact: non-parallel lines without a point");
  point = {q->x(), q->y()};
  return true;
}

}  // namespace
}  // namespace detail

using namespace detail;

EnclosedGeometry enclosed_geometry(const fast::ContactFeatures& f, unsigned bits) {
  const Feat g = feat(f);
  if (g.input != InputStatus::ok) throw std::invalid_argument("gur::exact: bad contact features");
  const mpfr_prec_t p = working_prec(bits);
  const Q2 N = perp_cw(g.b - g.a);
  EnclosedGeometry out;
  out.type = f.type;
  out.vertex = {to_enclosure(Ival(g.vertex.x, p)), to_enclosure(Ival(g.vertex.y, p))};
  out.edge_psi = to_enclosure(atan2(Ival(N.y, p), Ival(N.x, p)));
  out.edge_d = to_enclosure(Ival(dot(N, g.a), p) / sqrt(Ival(norm2(N), p)));
  return out;
}

CFace cface(const fast::ContactFeatures& f, double phi, unsigned bits) {
  const Feat g = feat(f);
  CFace out;
  if (g.input != InputStatus::ok || !std::isfinite(phi)) {
    out.input = g.input != InputStatus::ok ? g.input : InputStatus::not_finite;
    return out;
  }
  const mpfr_prec_t p = working_prec(bits);
  const Rot r = rotation(phi, bits);
  out = to_public(face_nominal(g, r, p), g.type, phi, bits);
  const LineQ l = line_exact(g, r);
  out.exact_line = true;
  out.A = str(l.A);
  out.B = str(l.B);
  out.C = str(l.C);
  return out;
}

CFace cface(const EnclosedGeometry& g, double phi, unsigned bits) {
  CFace out;
  if (!std::isfinite(phi)) {
    out.input = InputStatus::not_finite;
    return out;
  }
  const mpfr_prec_t p = working_prec(bits);
  const Rot r = rotation(phi, bits);
  return to_public(face_enclosed(g, r, p), g.type, phi, bits);
}

CFaceResidual cface_residual(const fast::ContactFeatures& f, const fast::Config& c, unsigned bits) {
  const Feat g = feat(f);
  CFaceResidual out;
  if (g.input != InputStatus::ok || !std::isfinite(c.x) || !std::isfinite(c.y) ||
      !std::isfinite(c.phi)) {
    out.input = g.input != InputStatus::ok ? g.input : InputStatus::not_finite;
    return out;
  }
  const mpfr_prec_t p = working_prec(bits);
  const Rot r = rotation(c.phi, bits);
  const LineQ l = line_exact(g, r);
  const Q res = l.A * to_q(c.x) + l.B * to_q(c.y) - l.C;  // |e|·(residual)
  out.exact_sign = sign(res);
  out.exact = str(qs(Q(0), res / l.n2, l.n2));
  const FaceIv fi = face_nominal(g, r, p);
  out.value = to_enclosure(fi.nx * Ival(to_q(c.x), p) + fi.ny * Ival(to_q(c.y), p) - fi.d);
  return out;
}

Enclosure cface_residual(const EnclosedGeometry& g, const fast::Config& c, unsigned bits) {
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.phi)) {
    return {-HUGE_VAL, HUGE_VAL};
  }
  const mpfr_prec_t p = working_prec(bits);
  const Rot r = rotation(c.phi, bits);
  const FaceIv fi = face_enclosed(g, r, p);
  return to_enclosure(fi.nx * Ival(to_q(c.x), p) + fi.ny * Ival(to_q(c.y), p) - fi.d);
}

CEdge cedge(const fast::ContactFeatures& fi, const fast::ContactFeatures& fj, double phi,
            unsigned bits) {
  const Feat gi = feat(fi);
  const Feat gj = feat(fj);
  CEdge out;
  if (gi.input != InputStatus::ok || gj.input != InputStatus::ok || !std::isfinite(phi)) {
    out.input = gi.input != InputStatus::ok   ? gi.input
                : gj.input != InputStatus::ok ? gj.input
                                              : InputStatus::not_finite;
    return out;
  }
  const mpfr_prec_t p = working_prec(bits);
  const Rot r = rotation(phi, bits);
  Q2 point;
  const bool meets = edge_exact(line_exact(gi, r), line_exact(gj, r), point);
  out.kind = meets ? CEdgeKind::point : CEdgeKind::parallel;
  if (meets) {
    out.x = str(point.x);
    out.y = str(point.y);
  }
  const EdgeIv e = edge_iv(face_nominal(gi, r, p), face_nominal(gj, r, p), p);
  fill_point(out, e);
  // Same type: the normals turn together (type-A) or not at all (type-B),
  // so det does not depend on φ and the decision at φ_t holds at φ.
  out.decided_at_phi = r.exact || gi.type == gj.type || (meets && !e.zero_in_det);
  if (!meets && out.decided_at_phi) {
    out.point = {};
    out.dpoint_dphi = {};
  }
  return out;
}

CEdge cedge(const EnclosedGeometry& gi, const EnclosedGeometry& gj, double phi, unsigned bits) {
  CEdge out;
  if (!std::isfinite(phi)) {
    out.input = InputStatus::not_finite;
    return out;
  }
  const mpfr_prec_t p = working_prec(bits);
  const Rot r = rotation(phi, bits);
  const EdgeIv e = edge_iv(face_enclosed(gi, r, p), face_enclosed(gj, r, p), p);
  out.kind = e.zero_in_det ? CEdgeKind::undetermined : CEdgeKind::point;
  out.decided_at_phi = !e.zero_in_det;
  fill_point(out, e);
  return out;
}

namespace {

// α and the C-edges of an item at the double φ (intervals), plus the exact
// α at φ_t.
struct AlphaIv {
  bool degenerate = false;
  Q exact;
  Ival alpha;
  Ival e1x, e1y, dx, dy;      // e₁ and e₂ − e₁
  Ival e1dx, e1dy, ddx, ddy;  // their derivatives in φ
  explicit AlphaIv(mpfr_prec_t p)
      : alpha(p), e1x(p), e1y(p), dx(p), dy(p), e1dx(p), e1dy(p), ddx(p), ddy(p) {}
};

AlphaIv alpha_at(const Feat& face, const Feat& first, const Feat& second, const Q2& c, double phi,
                 unsigned bits, mpfr_prec_t p) {
  AlphaIv out(p);
  const Rot r = rotation(phi, bits);
  const LineQ lf = line_exact(face, r);
  Q2 e1, e2;
  if (!edge_exact(lf, line_exact(first, r), e1) || !edge_exact(lf, line_exact(second, r), e2) ||
      e1 == e2) {
    out.degenerate = true;
  } else {
    const Q2 d = e2 - e1;
    out.exact = dot(c - e1, d) / norm2(d);
  }
  const FaceIv ff = face_nominal(face, r, p);
  const EdgeIv a = edge_iv(ff, face_nominal(first, r, p), p);
  const EdgeIv b = edge_iv(ff, face_nominal(second, r, p), p);
  if (a.zero_in_det || b.zero_in_det) {
    out.degenerate = true;
    return out;
  }
  out.e1x = a.x;
  out.e1y = a.y;
  out.dx = b.x - a.x;
  out.dy = b.y - a.y;
  out.e1dx = a.dx;
  out.e1dy = a.dy;
  out.ddx = b.dx - a.dx;
  out.ddy = b.dy - a.dy;
  const Ival n2 = sqr(out.dx) + sqr(out.dy);
  if (n2.has_zero()) {
    out.degenerate = true;
    return out;
  }
  out.alpha = ((Ival(c.x, p) - a.x) * out.dx + (Ival(c.y, p) - a.y) * out.dy) / n2;
  return out;
}

bool finite(const fast::Config& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.phi);
}

}  // namespace

CAlpha citem_alpha(const CItem& item, const fast::Config& c, unsigned bits) {
  CAlpha out;
  const Feat face = feat(item.face), first = feat(item.first), second = feat(item.second);
  for (const Feat* g : {&face, &first, &second}) {
    if (g->input != InputStatus::ok) {
      out.input = g->input;
      return out;
    }
  }
  if (!finite(c)) {
    out.input = InputStatus::not_finite;
    return out;
  }
  const mpfr_prec_t p = working_prec(bits);
  const AlphaIv a = alpha_at(face, first, second, {to_q(c.x), to_q(c.y)}, c.phi, bits, p);
  out.degenerate = a.degenerate;
  if (!a.degenerate) {
    out.exact = str(a.exact);
    out.alpha = to_enclosure(a.alpha);
  }
  out.residual = cface_residual(item.face, c, bits).value;
  return out;
}

CArcPoint carc_point_at_phi(const CItem& item, const fast::Config& n_i, const fast::Config& n_g,
                            double phi, unsigned bits, double length) {
  CArcPoint out;
  const Feat face = feat(item.face), first = feat(item.first), second = feat(item.second);
  for (const Feat* g : {&face, &first, &second}) {
    if (g->input != InputStatus::ok) {
      out.input = g->input;
      return out;
    }
  }
  if (!finite(n_i) || !finite(n_g) || !std::isfinite(phi)) {
    out.input = InputStatus::not_finite;
    return out;
  }
  if (n_i.phi == n_g.phi) {
    out.degenerate = true;  // a translation: α is linear in the path parameter, not in φ
    return out;
  }
  const mpfr_prec_t p = working_prec(bits);
  const AlphaIv ai = alpha_at(face, first, second, {to_q(n_i.x), to_q(n_i.y)}, n_i.phi, bits, p);
  const AlphaIv ag = alpha_at(face, first, second, {to_q(n_g.x), to_q(n_g.y)}, n_g.phi, bits, p);
  const AlphaIv at = alpha_at(face, first, second, {Q(0), Q(0)}, phi, bits, p);
  if (ai.degenerate || ag.degenerate || at.degenerate) {
    out.degenerate = true;
    return out;
  }
  const Ival fi = Ival::of_double(n_i.phi, p);
  const Ival fg = Ival::of_double(n_g.phi, p);
  const Ival f = Ival::of_double(phi, p);
  const Ival alpha_d = (ag.alpha - ai.alpha) / (fg - fi);
  const Ival alpha = ai.alpha + alpha_d * (f - fi);
  out.alpha = to_enclosure(alpha);
  out.position = {to_enclosure(at.e1x + alpha * at.dx), to_enclosure(at.e1y + alpha * at.dy)};
  if (std::isfinite(length) && length > 0.0) {
    // c' = e₁' + α'(e₂ − e₁) + α(e₂' − e₁'), v_t = s·(c'_x, c'_y, 1)/√(|c'|² + L²).
    const Ival cx = at.e1dx + alpha_d * at.dx + alpha * at.ddx;
    const Ival cy = at.e1dy + alpha_d * at.dy + alpha * at.ddy;
    const Ival norm = sqrt(sqr(cx) + sqr(cy) + sqr(Ival::of_double(length, p)));
    const Ival s = Ival::of_double(n_g.phi > n_i.phi ? 1.0 : -1.0, p);
    out.tangent_x = to_enclosure(s * cx / norm);
    out.tangent_y = to_enclosure(s * cy / norm);
    out.tangent_phi = to_enclosure(s / norm);
    out.has_tangent = true;
  }
  return out;
}

}  // namespace online
}  // namespace gur::exact
