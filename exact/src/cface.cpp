// C-faces (1)–(6) in the exact reference (cspace.hpp): the exact line at φ_t
// with rational coefficients, enclosures at the double φ by MPFI.
#include <cmath>
#include <stdexcept>

#include "cspace_internal.hpp"
#include "gur/exact/cspace.hpp"
#include "numeric.hpp"
#include "uncertainty_internal.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

namespace detail {
namespace {

bool finite(fast::Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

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

LineQ line_exact(const Feat& f, const Rot& r) {
  const Q2 N = perp_cw(f.b - f.a);
  LineQ l;
  l.n2 = norm2(N);
  l.n_own = N;
  l.type = f.type;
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

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
