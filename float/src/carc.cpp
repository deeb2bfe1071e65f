// C-items, C-arcs (8)–(9) and the tangent v_t, with error bounds composed by
// the mid-rad rules of gur/fast/midrad.hpp from the C-face and C-edge bounds.
//
// (8), as SPEC §2 defines the C-item: c = e₁ + α(e₂ − e₁), α ∈ [0, 1] on the
// C-item. For a configuration c (not exactly on the face, in general) α is
// the projection of (c.x, c.y) onto the line through e₁, e₂:
//   α = (c − e₁)·(e₂ − e₁) / |e₂ − e₁|².
// (9): α(φ) = α_i + (α_g − α_i)(φ − φ_i)/(φ_g − φ_i), α_i from n_i, α_g from n_g.
// Where φ_g = φ_i: α(s) = α_i + s(α_g − α_i) at the fixed φ_i, s ∈ [0, 1].
//
// v_t. A rotation arc is c(φ) = (e₁ + α(e₂ − e₁), φ), so
//   dc/dφ = (e₁' + α'(e₂ − e₁) + α(e₂' − e₁'), 1),  α' = (α_g − α_i)/(φ_g − φ_i).
// In the scaled coordinates (x, y, L·φ) this is w = (dx/dφ, dy/dφ, L); the
// unit tangent pointing from n_i to n_g is sign(φ_g − φ_i)·w/|w|, and in
// (x, y, φ) its components are (w_x, w_y, 1)·sign/|w| (the third is
// (L/|w|)/L). A translation's tangent is sign(α_g − α_i)(e₂ − e₁)/|e₂ − e₁|.
//
// Every sign taken here is certain: sign(φ_g − φ_i) is the sign of
// fl(φ_g − φ_i) (rounding never changes a sign and φ_g ≠ φ_i as doubles);
// sign(α_g − α_i) is used only when |fl(α_g − α_i)| exceeds its bound.
#include <algorithm>
#include <cmath>

#include "cspace_internal.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/midrad.hpp"

namespace gur::fast {
namespace {

struct BVec {
  Bounded x;
  Bounded y;
};

BVec point_of(const CEdge& e) noexcept {
  return {{e.point.x, e.point_err}, {e.point.y, e.point_err}};
}

BVec derivative_of(const CEdge& e) noexcept {
  return {{e.dpoint_dphi.x, e.dpoint_err}, {e.dpoint_dphi.y, e.dpoint_err}};
}

BVec sub(const BVec& a, const BVec& b) noexcept { return {mr::sub(a.x, b.x), mr::sub(a.y, b.y)}; }

Bounded dot_b(const BVec& a, const BVec& b) noexcept {
  return mr::add(mr::mul(a.x, b.x), mr::mul(a.y, b.y));
}

// The C-item's face and its two C-edges at one orientation.
struct Slice {
  CStatus status = CStatus::invalid_input;
  CFace face;
  CEdge e1;
  CEdge e2;
};

Slice slice_at(const CItem& item, double phi) noexcept {
  Slice s;
  // One rotation for the three faces; ψ_W is not needed (the C-edges and
  // the residual use the normals and d_f only).
  const Rotation r = detail::face_rotation_of(phi);
  s.face = detail::cface_without_psi(item.face, phi, r, item.face_err);
  const CFace first = detail::cface_without_psi(item.first, phi, r, item.first_err);
  const CFace second = detail::cface_without_psi(item.second, phi, r, item.second_err);
  s.e1 = detail::cedge_of(item.face, s.face, item.face_err, item.first, first, item.first_err);
  s.e2 = detail::cedge_of(item.face, s.face, item.face_err, item.second, second, item.second_err);
  if (s.e1.status != CStatus::ok) {
    s.status = s.e1.status;
  } else if (s.e2.status != CStatus::ok) {
    s.status = s.e2.status;
  } else {
    s.status = CStatus::ok;
  }
  return s;
}

bool same_inputs(const CItem& item) noexcept {
  return item.first == item.second && item.first_err.vertex == item.second_err.vertex &&
         item.first_err.normal == item.second_err.normal && item.first_err.d == item.second_err.d;
}

bool valid_config(const Config& c) noexcept {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.phi);
}

// e₁ + α(e₂ − e₁) at φ, for the bounded α.
CArcPoint point_on_item(const CItem& item, double phi, const Bounded& alpha) noexcept {
  CArcPoint out;
  out.c.phi = phi;
  const Slice s = slice_at(item, phi);
  if (s.status != CStatus::ok) {
    out.status = s.status;
    return out;
  }
  const BVec e1 = point_of(s.e1);
  const BVec w = sub(point_of(s.e2), e1);
  const Bounded x = mr::add(e1.x, mr::mul(alpha, w.x));
  const Bounded y = mr::add(e1.y, mr::mul(alpha, w.y));
  if (!mr::finite(x) || !mr::finite(y)) {
    out.status = CStatus::uncertain;
    return out;
  }
  out.c.x = x.value;
  out.c.y = y.value;
  out.err_xy = std::max(x.err, y.err);
  out.status = CStatus::ok;
  return out;
}

// (φ − φ_i)/(φ_g − φ_i) for the exact doubles; precondition φ_g ≠ φ_i.
Bounded fraction(const CArc& arc, double phi, bool& ok) noexcept {
  const Bounded den = mr::sub(mr::exact(arc.goal.phi), mr::exact(arc.start.phi));
  ok = mr::nonzero(den);
  if (!ok) return {0.0, kInfinity};
  return mr::div(mr::sub(mr::exact(phi), mr::exact(arc.start.phi)), den);
}

}  // namespace

CAlpha citem_alpha(const CItem& item, const Config& c, double face_tolerance) noexcept {
  CAlpha out;
  out.alpha = {0.0, kInfinity};
  out.residual = {0.0, kInfinity};
  if (!valid_config(c) || !(face_tolerance >= 0.0)) return out;  // invalid_input (NaN fails too)
  const Slice s = slice_at(item, c.phi);
  if (s.status != CStatus::ok) {
    out.status = s.status;
    return out;
  }
  out.residual = cface_residual(s.face, c);

  const BVec e1 = point_of(s.e1);
  const BVec w = sub(point_of(s.e2), e1);
  const BVec t = sub({mr::exact(c.x), mr::exact(c.y)}, e1);
  const Bounded den = dot_b(w, w);
  if (!mr::finite(den) || !mr::nonzero(den)) {
    // e₁ = e₂ is certain only when both C-edges are the same formula on the
    // same inputs; otherwise the float path cannot tell.
    out.status = same_inputs(item) ? CStatus::degenerate : CStatus::uncertain;
    return out;
  }
  out.alpha = mr::div(dot_b(t, w), den);
  if (!mr::finite(out.alpha) || !mr::finite(out.residual)) {
    out.status = CStatus::uncertain;
    return out;
  }

  // |real residual| ≤ |v| + err ≤ up(|v| + err): certainly within tolerance;
  // |real residual| ≥ |v| − err > tolerance when |v| > up(tolerance + err).
  const double v = std::fabs(out.residual.value);
  if (mr::up(v + out.residual.err) <= face_tolerance) {
    out.status = CStatus::ok;
  } else if (v > mr::up(face_tolerance + out.residual.err)) {
    out.status = CStatus::off_face;
  } else {
    out.status = CStatus::uncertain;
  }
  return out;
}

CArcResult carc(const CItem& item, const Config& n_i, const Config& n_g,
                double face_tolerance) noexcept {
  CArcResult out;
  out.arc.item = item;
  out.arc.start = n_i;
  out.arc.goal = n_g;
  const CAlpha ai = citem_alpha(item, n_i, face_tolerance);
  const CAlpha ag = citem_alpha(item, n_g, face_tolerance);
  out.arc.alpha_start = ai.alpha;
  out.arc.alpha_goal = ag.alpha;
  out.arc.translation = n_i.phi == n_g.phi;
  out.status = ai.status != CStatus::ok ? ai.status : ag.status;
  return out;
}

CArcPoint carc_point_at_phi(const CArc& arc, double phi) noexcept {
  CArcPoint out;
  if (arc.translation || !std::isfinite(phi) || !mr::finite(arc.alpha_start) ||
      !mr::finite(arc.alpha_goal)) {
    return out;  // invalid_input
  }
  bool ok = false;
  const Bounded frac = fraction(arc, phi, ok);
  if (!ok) {
    out.status = CStatus::uncertain;
    return out;
  }
  const Bounded alpha =
      mr::add(arc.alpha_start, mr::mul(mr::sub(arc.alpha_goal, arc.alpha_start), frac));
  return point_on_item(arc.item, phi, alpha);
}

CArcPoint carc_point(const CArc& arc, double s) noexcept {
  CArcPoint out;
  if (!std::isfinite(s) || !mr::finite(arc.alpha_start) || !mr::finite(arc.alpha_goal)) {
    return out;
  }
  if (arc.translation) {
    const Bounded alpha =
        mr::add(arc.alpha_start, mr::mul(mr::sub(arc.alpha_goal, arc.alpha_start), mr::exact(s)));
    return point_on_item(arc.item, arc.start.phi, alpha);
  }
  const Bounded phi =
      mr::add(mr::exact(arc.start.phi),
              mr::mul(mr::exact(s), mr::sub(mr::exact(arc.goal.phi), mr::exact(arc.start.phi))));
  if (!mr::finite(phi)) {
    out.status = CStatus::uncertain;
    return out;
  }
  out = carc_point_at_phi(arc, phi.value);
  out.err_phi = phi.err;
  return out;
}

Tangent carc_tangent(const CArc& arc, const Config& current, double length) noexcept {
  Tangent out;
  out.length = length;
  if (!valid_config(current) || !std::isfinite(length) || !(length > 0.0) ||
      !mr::finite(arc.alpha_start) || !mr::finite(arc.alpha_goal)) {
    return out;  // invalid_input
  }
  const Bounded dalpha = mr::sub(arc.alpha_goal, arc.alpha_start);

  if (arc.translation) {
    if (arc.start == arc.goal) {
      out.status = CStatus::degenerate;  // a zero-length arc has no direction
      return out;
    }
    if (!mr::nonzero(dalpha)) {
      out.status = CStatus::uncertain;
      return out;
    }
    const Slice s = slice_at(arc.item, arc.start.phi);
    if (s.status != CStatus::ok) {
      out.status = s.status;
      return out;
    }
    const BVec w = sub(point_of(s.e2), point_of(s.e1));
    const Bounded norm = mr::sqrt(dot_b(w, w));
    if (!mr::finite(norm) || !mr::nonzero(norm)) {
      out.status = same_inputs(arc.item) ? CStatus::degenerate : CStatus::uncertain;
      return out;
    }
    const double sign = dalpha.value > 0.0 ? 1.0 : -1.0;
    const Bounded tx = mr::div(w.x, norm);
    const Bounded ty = mr::div(w.y, norm);
    if (!mr::finite(tx) || !mr::finite(ty)) {
      out.status = CStatus::uncertain;
      return out;
    }
    out.x = sign * tx.value;
    out.y = sign * ty.value;
    out.phi = 0.0;
    out.err_xy = std::max(tx.err, ty.err);
    out.err_phi = 0.0;
    out.status = CStatus::ok;
    return out;
  }

  const double phi = current.phi;
  bool ok = false;
  const Bounded frac = fraction(arc, phi, ok);
  if (!ok) {
    out.status = CStatus::uncertain;
    return out;
  }
  const Bounded dphi = mr::sub(mr::exact(arc.goal.phi), mr::exact(arc.start.phi));
  const Bounded alpha = mr::add(arc.alpha_start, mr::mul(dalpha, frac));
  const Bounded dalpha_dphi = mr::div(dalpha, dphi);
  const Slice s = slice_at(arc.item, phi);
  if (s.status != CStatus::ok) {
    out.status = s.status;
    return out;
  }
  const BVec w = sub(point_of(s.e2), point_of(s.e1));
  const BVec d1 = derivative_of(s.e1);
  const BVec dw = sub(derivative_of(s.e2), d1);
  const Bounded cx = mr::add(mr::add(d1.x, mr::mul(dalpha_dphi, w.x)), mr::mul(alpha, dw.x));
  const Bounded cy = mr::add(mr::add(d1.y, mr::mul(dalpha_dphi, w.y)), mr::mul(alpha, dw.y));
  const Bounded ell = mr::exact(length);
  const Bounded norm =
      mr::sqrt(mr::add(mr::add(mr::mul(cx, cx), mr::mul(cy, cy)), mr::mul(ell, ell)));
  if (!mr::finite(norm) || !mr::nonzero(norm)) {
    out.status = CStatus::uncertain;
    return out;
  }
  const double sign = dphi.value > 0.0 ? 1.0 : -1.0;
  const Bounded tx = mr::div(cx, norm);
  const Bounded ty = mr::div(cy, norm);
  const Bounded tphi = mr::div(mr::exact(1.0), norm);
  if (!mr::finite(tx) || !mr::finite(ty) || !mr::finite(tphi)) {
    out.status = CStatus::uncertain;
    return out;
  }
  out.x = sign * tx.value;
  out.y = sign * ty.value;
  out.phi = sign * tphi.value;
  out.err_xy = std::max(tx.err, ty.err);
  out.err_phi = tphi.err;
  out.status = CStatus::ok;
  return out;
}

Tangent carc_tangent(const CArc& arc, const Config& current, const Task& task) noexcept {
  return carc_tangent(arc, current, characteristic_length(task.moving));
}

double characteristic_length(const Polygon& moving) noexcept {
  double l = 0.0;
  for (const Vec2& v : moving.vertices) {
    const double n = norm(v);
    if (std::isnan(n)) return n;  // carc_tangent then reports invalid_input
    l = std::max(l, n);
  }
  return l;
}

}  // namespace gur::fast
