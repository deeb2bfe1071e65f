// C-edges (7): the intersection of two C-face lines, and its derivative
// along φ, with error bounds composed by the mid-rad rules of
// gur/fast/midrad.hpp.
//
// The system. Rows n_i, n_j (unit normals), right-hand side d_i, d_j:
//   n_ix x + n_iy y = d_i,   n_jx x + n_jy y = d_j.
// Cramer's rule gives (7) with det = n_ix n_jy − n_iy n_jx; writing
// n = (cos ψ, sin ψ), det = sin ψ_j cos ψ_i − cos ψ_j sin ψ_i = sin(ψ_j − ψ_i),
// x = (d_i sin ψ_j − d_j sin ψ_i)/det, y = −(d_i cos ψ_j − d_j cos ψ_i)/det:
// the printed (7) is Cramer's rule, and agrees with the definition (the test
// "(7) agrees with the definition" places both vertices).
//
// Why the cross product and not sin(ψ_j − ψ_i). For nearly parallel lines the
// determinant is small and everything hinges on its absolute error. From the
// normals, with per-component errors e_i, e_j:
//   |fl(det) − det| ≤ e_i(|n̂_jx| + |n̂_jy|) + e_j(|n̂_ix| + |n̂_iy|) + 2e_i e_j
//                     + u(|n̂_ix n̂_jy| + |n̂_iy n̂_jx| + |fl(det)|) + 3·2⁻¹⁰⁷²,
// the composition of mul, mul, sub below: of order (e_i + e_j)√2 + 2u, with no
// dependence on the size of the angles. From angles one would round
// ψ_j − ψ_i (an error of u|ψ_j − ψ_i|, fine) but ψ itself comes from atan2 of
// the normal or from ψ_T + φ + π, with an absolute error of several u·|ψ|
// each, and sin adds 2 ulps: no better, and it needs two more libm calls.
// So the determinant is the cross product of the normals C-faces already
// computed once.
//
// Decision. det.err bounds |fl(det) − det| for the real det. If
// |fl(det)| > det.err the real det is non-zero and has fl(det)'s sign: the
// C-edge exists and div() bounds the quotients. Otherwise the lines may be
// parallel: `parallel` only when that is certain (below), else `uncertain`.
// Never a division by a determinant that might be zero.
//
// Certain parallelism. (a) Both normals exact (normal_err = 0: type-B
// without input error, type-A at φ = 0 exactly) and bitwise equal or
// opposite: the real normals are, so det = 0. (b) The two contacts have the
// same type and bitwise equal or opposite edge normals with no input normal
// error: then n_W(φ) is the same function of the same (or negated) input for
// both, equal or opposite for every φ (type-A: −R(φ)m; type-B: m), det = 0.
//
// Derivative. Differentiating N(φ)e(φ) = d(φ): N e' = d' − N'e, with rows
// N'_k = dn_k/dφ = ψ'_k·J n_k = ψ'_k(−n_ky, n_kx). So
//   rhs_k = d'_k − ψ'_k(n_kx e_y − n_ky e_x),  e' = Cramer(N, rhs),
// the same determinant. ψ'_k is exactly 0 or 1, e the bounded point above.
#include <algorithm>
#include <cmath>

#include "cspace_internal.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/midrad.hpp"

namespace gur::fast {
namespace {

struct Row {
  Bounded x;
  Bounded y;
};

Row normal_of(const CFace& f) noexcept {
  return {{f.normal.x, f.normal_err}, {f.normal.y, f.normal_err}};
}

// a × b of two bounded vectors: a.x b.y − a.y b.x.
Bounded cross_b(const Row& a, const Row& b) noexcept {
  return mr::sub(mr::mul(a.x, b.y), mr::mul(a.y, b.x));
}

// Cramer's solution of N z = (ri, rj) with rows ni, nj and determinant det
// (precondition mr::nonzero(det)).
Row solve(const Row& ni, const Row& nj, const Bounded& det, const Bounded& ri,
          const Bounded& rj) noexcept {
  const Bounded zx = mr::div(mr::sub(mr::mul(ri, nj.y), mr::mul(rj, ni.y)), det);
  const Bounded zy = mr::div(mr::sub(mr::mul(ni.x, rj), mr::mul(nj.x, ri)), det);
  return {zx, zy};
}

// d'_k − ψ'_k (n_k × e).
Bounded rhs_derivative(const CFace& f, const Row& n, const Row& e) noexcept {
  if (f.dpsi_dphi.value == 0.0) return f.dd_dphi;
  const Bounded turn = mr::sub(mr::mul(n.x, e.y), mr::mul(n.y, e.x));
  return mr::sub(f.dd_dphi, mr::mul(f.dpsi_dphi, turn));
}

bool same_or_opposite(Vec2 a, Vec2 b) noexcept { return a == b || a == -b; }

}  // namespace

CEdge cedge(const CFace& fi, const CFace& fj) noexcept {
  CEdge e;
  if (fi.status != CStatus::ok || fj.status != CStatus::ok) {
    e.status = (fi.status == CStatus::invalid_input || fj.status == CStatus::invalid_input)
                   ? CStatus::invalid_input
                   : CStatus::uncertain;
    return e;
  }
  if (fi.phi != fj.phi) return e;  // invalid_input: faces of different slices

  if (fi.normal_err == 0.0 && fj.normal_err == 0.0 && same_or_opposite(fi.normal, fj.normal)) {
    e.det = {0.0, 0.0};
    e.status = CStatus::parallel;
    return e;
  }

  const Row ni = normal_of(fi);
  const Row nj = normal_of(fj);
  e.det = cross_b(ni, nj);
  if (!mr::finite(e.det) || !mr::nonzero(e.det)) {
    e.status = CStatus::uncertain;
    return e;
  }

  const Row p = solve(ni, nj, e.det, fi.d, fj.d);
  const Row dp = solve(ni, nj, e.det, rhs_derivative(fi, ni, p), rhs_derivative(fj, nj, p));
  if (!mr::finite(p.x) || !mr::finite(p.y) || !mr::finite(dp.x) || !mr::finite(dp.y)) {
    e.status = CStatus::uncertain;
    return e;
  }
  e.point = {p.x.value, p.y.value};
  e.point_err = std::max(p.x.err, p.y.err);
  e.dpoint_dphi = {dp.x.value, dp.y.value};
  e.dpoint_err = std::max(dp.x.err, dp.y.err);
  e.status = CStatus::ok;
  return e;
}

namespace detail {

CEdge cedge_of(const ContactGeometry& gi, const CFace& fi, const GeometryError& ei,
               const ContactGeometry& gj, const CFace& fj, const GeometryError& ej) noexcept {
  if (fi.status == CStatus::ok && fj.status == CStatus::ok && gi.type == gj.type &&
      ei.normal == 0.0 && ej.normal == 0.0 && same_or_opposite(gi.edge_normal, gj.edge_normal)) {
    CEdge e;
    e.det = {0.0, 0.0};
    e.status = CStatus::parallel;
    return e;
  }
  return cedge(fi, fj);
}

}  // namespace detail

CEdge cedge(const ContactGeometry& gi, const ContactGeometry& gj, double phi,
            const GeometryError& ei, const GeometryError& ej) noexcept {
  // One rotation for both faces; ψ_W is not needed by the C-edge.
  const Rotation r = detail::face_rotation_of(phi);
  return detail::cedge_of(gi, detail::cface_without_psi(gi, phi, r, ei), ei, gj,
                          detail::cface_without_psi(gj, phi, r, ej), ej);
}

}  // namespace gur::fast
