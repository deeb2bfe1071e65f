// C-edges (7) and (34) in the exact reference (cspace.hpp): the exact
// intersection at φ_t (CGAL's exact Line_2), enclosures at the double φ by
// MPFI.
#if !defined(GUR_EXACT_TWIN)
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>
#endif

#include <cmath>
#include <stdexcept>

#include "cspace_internal.hpp"
#include "gur/exact/cspace.hpp"
#include "numeric.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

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

#if !defined(GUR_EXACT_TWIN)
using Kernel = CGAL::Simple_cartesian<Q>;
#endif

void fill_point(CEdge& out, const EdgeIv& e) {
  out.det = to_enclosure(e.det);
  if (e.zero_in_det) return;
  out.point = {to_enclosure(e.x), to_enclosure(e.y)};
  out.dpoint_dphi = {to_enclosure(e.dx), to_enclosure(e.dy)};
}

}  // namespace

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

// The exact C-edge at φ_t (CGAL); false when parallel.
#if defined(GUR_EXACT_TWIN)
// The twin: Cramer's rule on A x + B y = C; the determinant's sign throws
// unless the intervals decide it.
//
// Two lines of one type have det = N_i × N_j (type-B) or
// (c² + s²)·N_i × N_j = N_i × N_j (type-A, c² + s² = 1 exactly at φ_t): its
// sign is taken from the unrotated normals, where parallel edges of a task
// give an exact zero the rotated intervals would not.
bool edge_exact(const LineQ& li, const LineQ& lj, Q2& point) {
  const Q det = li.A * lj.B - lj.A * li.B;
  const int s = li.type == lj.type ? sign(cross(li.n_own, lj.n_own)) : sign(det);
  if (s == 0) return false;
  point = {(li.C * lj.B - lj.C * li.B) / det, (li.A * lj.C - lj.A * li.C) / det};
  return true;
}
#else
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
#endif

}  // namespace detail

using namespace detail;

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

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
