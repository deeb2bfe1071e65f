#include "gur/fast/contact_vertex.hpp"

#include <algorithm>
#include <cmath>

#include "uncertainty_internal.hpp"

namespace gur::fast {

using unc::eup;
using unc::u;

const char* to_string(RegionKind k) noexcept {
  switch (k) {
    case RegionKind::empty:
      return "empty";
    case RegionKind::single_point:
      return "single_point";
    case RegionKind::nonempty:
      return "nonempty";
    case RegionKind::uncertain:
      return "uncertain";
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
    case EstimateCase::uncertain:
      return "uncertain";
  }
  return "unknown";
}

const char* to_string(Membership m) noexcept {
  switch (m) {
    case Membership::inside:
      return "inside";
    case Membership::outside:
      return "outside";
    case Membership::uncertain:
      return "uncertain";
  }
  return "unknown";
}

namespace {

constexpr double kLam =
    kLibmRelative / (1.0 - kLibmRelative);  // hypot/atan2 relative, on the result
constexpr double kG2 = 2.0 * kUnitRoundoff / (1.0 - 2.0 * kUnitRoundoff);  // γ₂

// The foot of a point on a segment, w = q − p with q the nearest point of
// [a, b] to p, and D = |w|, with their bounds.
struct Foot {
  Vec2 e;          // fl(b − a)
  Vec2 r;          // fl(p − a)
  double len = 0;  // fl(hypot(e))
  Vec2 w;          // fl(σ·e − r): q − p
  double w_err = 0;
  Bounded D;
};

// Bounds of the foot (docs/float-uncertainty.md, "Nearest point"):
// (1) rounding, against the real foot of the rounded vectors r̃, ẽ:
//     τ̃ = fl(fl(r̃·ẽ)/fl(ẽ·ẽ)): the dot products are within γ₂|r̃||ẽ| and
//     γ₂|ẽ|², so |τ̃ − r̃·ẽ/|ẽ|²| ≤ u|τ̃| + 2γ₂/(1 − γ₂)·|r̃|/|ẽ|; clamping to
//     σ ∈ [0, 1] is 1-Lipschitz; w̃ = fl(fl(σ̃ẽ) − r̃) adds u|ẽ| and u|w̃|:
//       |w̃ − w(r̃, ẽ)| ≤ u|τ̃||ẽ| + 2γ₂/(1 − γ₂)|r̃| + u|ẽ| + u|w̃|.
// (2) perturbation: r̃ places p within Pm = p_err + u|r̃| of the real point
//     (relative to a) and ẽ places b within u|ẽ|; with the placement errors
//     every segment endpoint moves by at most Sm = edge_err + u|ẽ|. D is
//     1-Lipschitz in the point and in the segment (Hausdorff), so
//       |D̃ − D| ≤ (1) + λD̃ + Pm + Sm.
//     The vector w = q − p is 1-Lipschitz in p (I − projection onto a convex
//     set is nonexpansive); moving the endpoints by δ moves q by at most
//     δ(1 + 2D/ℓ) at a foot inside the segment (the line turns by at most
//     2δ/ℓ, which moves the foot by D·2δ/ℓ, plus the δ shift) and by δ at an
//     endpoint foot, so along the straight path between the two segments
//       |Δw| ≤ Pm + Sm·(1 + 2·D_max/ℓ_min),
//     D_max = D̃ + err(D) and ℓ_min = |ẽ| − 2Sm the extremes along the path.
Foot foot(Vec2 a, Vec2 b, double edge_err, Vec2 p, double p_err) noexcept {
  Foot f;
  f.e = b - a;
  f.r = p - a;
  f.len = unc::hyp(f.e.x, f.e.y);
  const double nr = unc::hyp(f.r.x, f.r.y);
  const double ne = f.len * (1.0 + kLam);  // ≥ |ẽ|
  double tau = 0.0;
  if (f.len > 0.0) tau = dot(f.r, f.e) / dot(f.e, f.e);
  const double sigma = std::clamp(tau, 0.0, 1.0);
  f.w = sigma * f.e - f.r;
  const double dn = unc::hyp(f.w.x, f.w.y);
  const double round_w = eup(u * std::fabs(tau) * ne + kG2 / (1.0 - kG2) * 2.0 * nr * (1.0 + kLam) +
                             u * ne + u * dn * (1.0 + kLam));
  const double pm = p_err + u * nr * (1.0 + kLam);
  const double sm = edge_err + u * ne;
  f.D = {dn, eup(round_w + kLam * dn + pm + sm)};
  const double d_max = dn + f.D.err;
  const double l_min = f.len * (1.0 - kLam) - 2.0 * sm;
  if (f.len == 0.0) {
    f.w_err = eup(round_w + pm + sm);  // the segment is a point: w = a − p
  } else if (l_min > 0.0) {
    f.w_err = eup(round_w + pm + sm * (1.0 + 2.0 * d_max / l_min));
  } else {
    f.w_err = kInfinity;
  }
  return f;
}

ContactVertex refused(InputStatus s) noexcept {
  ContactVertex cv;
  cv.input = s;
  cv.kind = RegionKind::uncertain;
  cv.estimate_case = EstimateCase::uncertain;
  cv.distance.err = cv.offset.err = cv.estimate.err = cv.radius.err = cv.normal_width.err =
      kInfinity;
  cv.region.vertex_err = cv.region.edge_err = kInfinity;
  return cv;
}

bool finite_region(const VertexRegion& r) noexcept {
  return unc::finite(r.vertex) && unc::finite(r.a) && unc::finite(r.b) &&
         std::isfinite(r.vertex_err) && std::isfinite(r.edge_err) && std::isfinite(r.eps_v) &&
         std::isfinite(r.eps_e);
}

InputStatus check(const VertexRegion& r) noexcept {
  if (!finite_region(r)) return InputStatus::not_finite;
  if (r.eps_v < 0.0 || r.eps_e < 0.0 || r.vertex_err < 0.0 || r.edge_err < 0.0) {
    return InputStatus::negative_radius;
  }
  for (double x : {r.vertex.x, r.vertex.y, r.a.x, r.a.y, r.b.x, r.b.y, r.eps_v, r.eps_e}) {
    if (!in_observation_range(x)) return InputStatus::out_of_range;
  }
  if (r.vertex_err > kObservationMaxMagnitude || r.edge_err > kObservationMaxMagnitude) {
    return InputStatus::out_of_range;
  }
  return InputStatus::ok;
}

}  // namespace

VertexRegion vertex_region(const ObservedContact& o) noexcept {
  VertexRegion r;
  r.vertex = o.v;
  r.vertex_err = o.vertex_err;
  r.eps_v = o.eps_v;
  r.a = o.a;
  r.b = o.b;
  r.edge_err = o.edge_err;
  r.eps_e = o.eps_e;
  return r;
}

Membership contains(const VertexRegion& r, Vec2 p) noexcept {
  if (check(r) != InputStatus::ok || !unc::finite(p)) return Membership::uncertain;
  // |p − V|: one rounding per component of the difference, then hypot.
  const Vec2 d = p - r.vertex;
  const Bounded dv = unc::norm_of(d, r.vertex_err + u * unc::hyp(d.x, d.y));
  const Foot f = foot(r.a, r.b, r.edge_err, p, 0.0);
  if (dv.value - dv.err > r.eps_v || f.D.value - f.D.err > r.eps_e) return Membership::outside;
  if (dv.value + dv.err <= r.eps_v && f.D.value + f.D.err <= r.eps_e) return Membership::inside;
  return Membership::uncertain;
}

namespace {

// (12)–(15) on a checked region (check(rg) == ok), into cv: every field of
// cv is written.
void compute(const VertexRegion& rg, ContactVertex& cv) noexcept {
  cv.input = InputStatus::ok;
  cv.region = rg;
  const double ev = rg.eps_v;
  const double ee = rg.eps_e;
  const Foot f = foot(rg.a, rg.b, rg.edge_err, rg.vertex, rg.vertex_err);
  cv.distance = f.D;
  const double D = f.D.value;

  // Signed offset s = n·(V − a) = −(e × r)/|e| (n = e/|e| turned by −90°).
  // Rounding: |fl(e×r) − ẽ×r̃| ≤ γ₂|ẽ||r̃|, then the quotient by fl(|ẽ|)
  // (relative λ) and its rounding u. Perturbation: s = d×r with d = e/|e|
  // unit, Δs = Δd×r' + d×Δr, |Δd| ≤ 2|Δe|/|e|, with Δr ≤ vertex_err +
  // edge_err + u|r̃| and Δe ≤ 2·edge_err + u|ẽ|.
  {
    const double nr = unc::hyp(f.r.x, f.r.y) * (1.0 + kLam);
    const double s = f.len > 0.0 ? -cross(f.e, f.r) / f.len : 0.0;
    const double round_s = kG2 * nr * (1.0 + kLam) + (kLam + u) * std::fabs(s) * (1.0 + kLam);
    const double dr = rg.vertex_err + rg.edge_err + u * nr;
    const double de = 2.0 * rg.edge_err + u * f.len * (1.0 + kLam);
    const double turn = f.len > 0.0 ? std::min(2.0, 2.0 * de / (f.len * (1.0 - kLam))) : 2.0;
    cv.offset = {s, eup(round_s + dr + (nr + dr) * turn)};
  }

  // Radius r* = min(ε_v, ε_e, (ε_v + ε_e − D)/2): S̃ = fl(ε_v + ε_e) (u·S̃),
  // fl(S̃ − D̃) (u·|·|), the halving is exact; min is 1-Lipschitz.
  {
    const double S = ev + ee;
    const double gap = S - D;
    const double half = 0.5 * gap;
    const double e_half = eup(0.5 * (u * S + f.D.err + u * std::fabs(gap)));
    cv.radius = {std::min({ev, ee, half}), e_half};
  }

  // Emptiness. With both radii positive: the sign of r*. With a zero
  // radius r* ≤ 0 always, and the region is non-empty iff D ≤ ε_v + ε_e
  // (then exact, one of the two being 0).
  if (ev > 0.0 && ee > 0.0) {
    if (cv.radius.value > cv.radius.err) {
      cv.kind = RegionKind::nonempty;
    } else if (cv.radius.value < -cv.radius.err) {
      cv.kind = RegionKind::empty;
    } else {
      cv.kind = RegionKind::uncertain;
    }
  } else {
    const double S = ev + ee;  // exact: one term is 0
    if (D + f.D.err < S) {
      // ε_v = 0: the region is {V}. ε_e = 0 < ε_v: a chord of the segment
      // through the open disk, of positive length.
      cv.kind = ev == 0.0 ? RegionKind::single_point : RegionKind::nonempty;
    } else if (D - f.D.err > S) {
      cv.kind = RegionKind::empty;
    } else {
      cv.kind = RegionKind::uncertain;
    }
  }

  // Estimate case: D against |ε_v − ε_e| (Δ̃ = fl(ε_v − ε_e), error u|Δ̃|).
  const double delta = ev - ee;
  {
    const double margin = std::fabs(delta) - D;
    const double e_m = eup(f.D.err + u * std::fabs(delta) + u * std::fabs(margin));
    if (margin > e_m && delta != 0.0) {
      cv.estimate_case = delta < 0.0 ? EstimateCase::at_vertex : EstimateCase::on_edge;
    } else if (margin < -e_m) {
      cv.estimate_case = EstimateCase::between;
    } else {
      cv.estimate_case = EstimateCase::uncertain;
    }
  }

  // Centre c = V + f(w), f(w) = g(|w|)·w/|w|, g(ρ) = clamp((ρ + Δ)/2, 0, ρ).
  // f is 1-Lipschitz (a radial map with g' ∈ {0, ½, 1} and g(ρ)/ρ ≤ 1), so
  // the error of w passes through unamplified. Evaluating f at w̃ with D̃
  // for |w̃|: |m̃ − g(D̃)| ≤ ½(u|fl(D̃ + Δ̃)| + u|Δ̃|), |g(D̃) − g(|w̃|)| ≤ λD̃,
  // the ratio m̃/D̃ against m̃/|w̃| costs m̃λ, the quotient and the product
  // 2u·m̃/(1 − λ); the final addition u|c̃|.
  {
    Vec2 c = rg.vertex;
    double e_f = 0.0;
    if (D > 0.0) {
      const double sum = D + delta;
      const double m = std::clamp(0.5 * sum, 0.0, D);
      const double lam = m / D;
      c = rg.vertex + lam * f.w;
      e_f = 0.5 * (u * std::fabs(sum) + u * std::fabs(delta)) + kLam * D + kLam * m +
            2.0001 * u * m * (1.0 + kLam);
    }
    const double nc = unc::hyp(c.x, c.y) * (1.0 + kLam);
    cv.estimate = {c, eup(rg.vertex_err + f.w_err + e_f + u * nc)};
  }

  // Normal width max(0, min(s + ε_v, ε_e) − max(s − ε_v, −ε_e)): 1-Lipschitz
  // in s (both inner terms move with s in the same direction), plus the
  // independent roundings of s ± ε_v and of the difference.
  {
    const double s = cv.offset.value;
    const double t1 = s + ev;
    const double t2 = s - ev;
    const double hi = std::min(t1, ee);
    const double lo = std::max(t2, -ee);
    const double w = std::max(0.0, hi - lo);
    cv.normal_width = {w, eup(cv.offset.err + u * (std::fabs(t1) + std::fabs(t2) + w))};
  }
  if (!unc::finite(cv.estimate.p) || !std::isfinite(cv.estimate.err)) {
    cv.estimate.err = kInfinity;
  }
}

}  // namespace

ContactVertex contact_vertex(const ObservedContact& o) noexcept {
  if (o.input != InputStatus::ok) return refused(o.input);
  return contact_vertex(vertex_region(o));
}

ContactVertex contact_vertex(const VertexRegion& rg) noexcept {
  const InputStatus st = check(rg);
  if (st != InputStatus::ok) return refused(st);
  ContactVertex cv;
  compute(rg, cv);
  return cv;
}

namespace detail {

// observe_contact() accepted the features (prepare_contact(): finite, radii
// ≥ 0, every coordinate and radius in the observation range) and c_o, and
// copied the features of the edge's or the vertex's own frame unchanged;
// only the placed points and their bounds are new. check(vertex_region(o))
// tests the copied ones in the same order as the placed ones and they pass,
// so its status is the one of the placed features alone.
void contact_vertex_observed(const ObservedContact& o, ContactVertex& out) noexcept {
  if (o.input != InputStatus::ok) {
    out = refused(o.input);
    return;
  }
  InputStatus st = InputStatus::ok;
  if (o.type == ContactType::B) {
    // The vertex is placed; the edge is B's (edge_err = 0).
    if (!unc::finite(o.v) || !std::isfinite(o.vertex_err)) {
      st = InputStatus::not_finite;
    } else if (o.vertex_err < 0.0) {
      st = InputStatus::negative_radius;
    } else if (!in_observation_range(o.v.x) || !in_observation_range(o.v.y) ||
               o.vertex_err > kObservationMaxMagnitude) {
      st = InputStatus::out_of_range;
    }
  } else {
    // The edge is placed; the vertex is B's (vertex_err = 0).
    if (!unc::finite(o.a) || !unc::finite(o.b) || !std::isfinite(o.edge_err)) {
      st = InputStatus::not_finite;
    } else if (o.edge_err < 0.0) {
      st = InputStatus::negative_radius;
    } else if (!in_observation_range(o.a.x) || !in_observation_range(o.a.y) ||
               !in_observation_range(o.b.x) || !in_observation_range(o.b.y) ||
               o.edge_err > kObservationMaxMagnitude) {
      st = InputStatus::out_of_range;
    }
  }
  if (st != InputStatus::ok) {
    out = refused(st);
    return;
  }
  compute(vertex_region(o), out);
}

}  // namespace detail

PointInT vertex_estimate_in_T(const ContactVertex& cv, const Config& c_o) noexcept {
  if (cv.input != InputStatus::ok) {
    PointInT p;
    p.p.err = p.h.err = p.gamma.err = kInfinity;
    return p;
  }
  return to_frame_T(c_o, cv.estimate);
}

}  // namespace gur::fast
