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
  Vec2 e;            // fl(b − a)
  Vec2 r;            // fl(p − a)
  double len = 0;    // fl(hypot(e))
  double nr = 0;     // fl(hypot(r))
  double re = 0;     // fl(r·e)
  Vec2 w;            // fl(σ·e − r): q − p
  double w_err = 0;  // kWErr only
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
// (w_err only with kWErr: the tapered path has no use for it.)
template <bool kWErr = true>
Foot foot(Vec2 a, Vec2 b, double edge_err, Vec2 p, double p_err) noexcept {
  Foot f;
  f.e = b - a;
  f.r = p - a;
  f.len = unc::hyp(f.e.x, f.e.y);
  f.nr = unc::hyp(f.r.x, f.r.y);
  const double nr = f.nr;
  const double ne = f.len * (1.0 + kLam);  // ≥ |ẽ|
  double tau = 0.0;
  if (f.len > 0.0) {
    f.re = dot(f.r, f.e);
    tau = f.re / dot(f.e, f.e);
  }
  const double sigma = std::clamp(tau, 0.0, 1.0);
  f.w = sigma * f.e - f.r;
  const double dn = unc::hyp(f.w.x, f.w.y);
  const double round_w = eup(u * std::fabs(tau) * ne + kG2 / (1.0 - kG2) * 2.0 * nr * (1.0 + kLam) +
                             u * ne + u * dn * (1.0 + kLam));
  const double pm = p_err + u * nr * (1.0 + kLam);
  const double sm = edge_err + u * ne;
  f.D = {dn, eup(round_w + kLam * dn + pm + sm)};
  if constexpr (kWErr) {
    const double d_max = dn + f.D.err;
    const double l_min = f.len * (1.0 - kLam) - 2.0 * sm;
    if (f.len == 0.0) {
      f.w_err = eup(round_w + pm + sm);  // the segment is a point: w = a − p
    } else if (l_min > 0.0) {
      f.w_err = eup(round_w + pm + sm * (1.0 + 2.0 * d_max / l_min));
    } else {
      f.w_err = kInfinity;
    }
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
  if (r.tapered) {
    // The endpoint radii of a tapered region (SPEC §6): eps_e is their max.
    if (!std::isfinite(r.eps_a) || !std::isfinite(r.eps_b) || !std::isfinite(r.radius_err)) {
      return InputStatus::not_finite;
    }
    if (r.eps_a < 0.0 || r.eps_b < 0.0 || r.radius_err < 0.0) return InputStatus::negative_radius;
    if (r.eps_e != std::max(r.eps_a, r.eps_b) || r.radius_err > kObservationMaxMagnitude) {
      return InputStatus::out_of_range;
    }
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

namespace {

bool is_tapered(const VertexRegion& r) noexcept { return r.tapered && r.eps_a != r.eps_b; }

// Radius r* = min(ε_v, ε_e, (ε_v + ε_e − D)/2): S̃ = fl(ε_v + ε_e) (u·S̃),
// fl(S̃ − D̃) (u·|·|), the halving is exact; min is 1-Lipschitz.
Bounded stadium_radius(double ev, double ee, const Bounded& D) noexcept {
  const double S = ev + ee;
  const double gap = S - D.value;
  const double half = 0.5 * gap;
  const double e_half = eup(0.5 * (u * S + D.err + u * std::fabs(gap)));
  return {std::min({ev, ee, half}), e_half};
}

bool tangent(const VertexRegion& rg, const Foot& f, double s, ContactVertex& cv) noexcept;
void taper(const VertexRegion& rg, ContactVertex& cv) noexcept;

// (12)–(15) on a checked region (check(rg) == ok), into cv: every field of
// cv is written. A tapered region (kStadium false) shares D, s and the
// normal width with its containing stadium (eps_e = max); its emptiness,
// estimate case, centre and radius are tangent()'s from the foot's values,
// or, when that certificate fails, taper()'s (whose fallback bounds r* by
// the stadium's radius, computed only then).
template <bool kStadium = true>
void compute(const VertexRegion& rg, ContactVertex& cv) noexcept {
  constexpr bool stadium = kStadium;
  cv.input = InputStatus::ok;
  cv.region = rg;
  const double ev = rg.eps_v;
  const double ee = rg.eps_e;
  const Foot f = foot<stadium>(rg.a, rg.b, rg.edge_err, rg.vertex, rg.vertex_err);
  cv.distance = f.D;
  const double D = f.D.value;

  // Signed offset s = n·(V − a) = −(e × r)/|e| (n = e/|e| turned by −90°).
  // Rounding: |fl(e×r) − ẽ×r̃| ≤ γ₂|ẽ||r̃|, then the quotient by fl(|ẽ|)
  // (relative λ) and its rounding u. Perturbation: s = d×r with d = e/|e|
  // unit, Δs = Δd×r' + d×Δr, |Δd| ≤ 2|Δe|/|e|, with Δr ≤ vertex_err +
  // edge_err + u|r̃| and Δe ≤ 2·edge_err + u|ẽ|.
  {
    const double nr = f.nr * (1.0 + kLam);
    const double s = f.len > 0.0 ? -cross(f.e, f.r) / f.len : 0.0;
    const double round_s = kG2 * nr * (1.0 + kLam) + (kLam + u) * std::fabs(s) * (1.0 + kLam);
    const double dr = rg.vertex_err + rg.edge_err + u * nr;
    const double de = 2.0 * rg.edge_err + u * f.len * (1.0 + kLam);
    const double turn = f.len > 0.0 ? std::min(2.0, 2.0 * de / (f.len * (1.0 - kLam))) : 2.0;
    cv.offset = {s, eup(round_s + dr + (nr + dr) * turn)};
  }

  if constexpr (stadium) cv.radius = stadium_radius(ev, ee, f.D);

  // Emptiness. With both radii positive: the sign of r*. With a zero
  // radius r* ≤ 0 always, and the region is non-empty iff D ≤ ε_v + ε_e
  // (then exact, one of the two being 0).
  if constexpr (!stadium) {
    // taper() decides.
  } else if (ev > 0.0 && ee > 0.0) {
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
  if constexpr (stadium) {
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
  if constexpr (stadium) {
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
  if constexpr (stadium) {
    if (!unc::finite(cv.estimate.p) || !std::isfinite(cv.estimate.err)) cv.estimate.err = kInfinity;
  } else if (!tangent(rg, f, cv.offset.value, cv)) {
    cv.radius = stadium_radius(ev, ee, f.D);
    taper(rg, cv);
  }
}

}  // namespace

// ---------------------------------------------------------------------------
// The tapered stadium (SPEC §6, type-A under δ; docs/float-uncertainty.md,
// "The tapered stadium"). K = conv(D(a, r_a) ∪ D(b, r_b)) = ∪_t D(c(t), r(t)),
// c(t) = a + t(b − a), r(t) = r_a + t(r_b − r_a), t ∈ [0, 1]; oriented here
// so that r_a < r_b. For every p, depth_K(p) = max_t (r(t) − |p − c(t)|)
// (signed: −dist(p, K) outside), so the largest circle centred at p inside
// V_v ∩ K has radius min(ε_v − |p − V|, max_t (r(t) − |p − c(t)|)) and
//   r* = max_t g(t),  g(t) = min(ε_v, r(t), (ε_v + r(t) − D(t))/2),
// D(t) = |V − c(t)|, g concave; the centre is the two-disk lens centre of
// the maximizing t, V + clamp((D + ε_v − r)/2, 0, D)·(c − V)/D, unique when
// r_a ≠ r_b.
//
// How the float path computes it. The first of four certificates that
// holds, each proving its case for every input within its bounds
// (docs/float-uncertainty.md, "The float path"); 2–4 start from a candidate
// from the closed forms (t* = t₀ + κη/(√(1 − κ²)ℓ) clamped, ℓ = |b − a|;
// the right root of D(t) + r(t) = ε_v when the r-cap binds), with no claim
// of accuracy:
//   1. tangent(): between with t* inside (0, 1), from the tangent line of K
//      on V's side, with a forward bound of order u, from the containing
//      stadium's foot and offset (compute<false>() tries it first);
//   2. at_end(): between at an end, h' pointing out of [0, 1] there;
//   3. on_edge(): the r-cap, from F = D + r − ε_v (convex) and its root;
//   4. the concavity certificate: g evaluated with error bounds E at t̃ and
//      t̃ ± τ; when g(t̃) − E exceeds both neighbours + E, every maximizer is
//      in (t̃ − τ, t̃ + τ); the centre then moves from the computed lens
//      centre at t̃ by at most its own error plus 2ℓ·τ (the lens centre is
//      2ℓ-Lipschitz in t), and r* lies between g(t̃) − E and the concave
//      extrapolation of the three values. Failing that (flat or
//      ill-conditioned maxima, radii within their errors of each other)
//      after six tries with τ ×8, the generic bounds: r* ∈ [g(t̃) − E,
//      r*_stadium(max radius)] (K lies in that stadium) and
//      |centre − V| ≤ ε_v − r* (a circle of radius r* inside V_v).
namespace {

struct Taper {
  Vec2 a, e, v;  // start (smaller radius), fl(b − a), the vertex
  double ev = 0, ra = 0, dr = 0;
  double vertex_err = 0, edge_err = 0, radius_err = 0;
};

// The quantities at one t with their bounds against the real functions at
// the same t (real inputs anywhere within their bounds):
//   c̃ = fl(a + fl(t·ẽ)): |c̃ − c(t)| ≤ edge_err (c(t) is a convex combination
//     of the endpoints) + t|ẽ − e| + two roundings ≤ edge_err + 3u(|ẽ|₁ + |c̃|₁);
//   r̃ = fl(r_a + fl(t·fl(r_b − r_a))): ≤ radius_err + 3u(dr + r̃);
//   D̃ = hyp(fl(V − c̃)): ≤ vertex_err + E_c + u|d̃|₁ + λD̃ (hyp relative λ);
//   g̃ = min(ε_v, r̃, fl(fl(fl(ε_v + r̃) − D̃)/2)): min is 1-Lipschitz, so
//     E_g = E_r + E_D/2 + u(ε_v + r̃ + D̃); h = r − D and F = D + r − ε_v alike.
// Every bound is a sum of non-negative terms, rounded up by eup().
struct At {
  double t = 0, r = 0, D = 0, g = 0, h = 0, F = 0;
  Vec2 c, d;  // c(t), V − c(t)
  double e_c = 0, e_r = 0, e_D = 0, e_g = 0, e_h = 0, e_F = 0;
};

At at(const Taper& k, double t) noexcept {
  At x;
  x.t = t;
  x.c = {k.a.x + t * k.e.x, k.a.y + t * k.e.y};
  x.r = k.ra + t * k.dr;
  x.d = k.v - x.c;
  x.D = unc::hyp(x.d.x, x.d.y);
  const double g3 = 0.5 * ((k.ev + x.r) - x.D);
  x.g = std::min({k.ev, x.r, g3});
  x.h = x.r - x.D;
  x.F = (x.D + x.r) - k.ev;
  x.e_c =
      eup(k.edge_err +
          3.0 * u * (std::fabs(k.e.x) + std::fabs(k.e.y) + std::fabs(x.c.x) + std::fabs(x.c.y)));
  x.e_r = eup(k.radius_err + 3.0 * u * (k.dr + x.r));
  x.e_D = eup(k.vertex_err + x.e_c + u * (std::fabs(x.d.x) + std::fabs(x.d.y)) + kLam * x.D);
  x.e_g = eup(x.e_r + 0.5 * x.e_D + u * (k.ev + x.r + x.D));
  x.e_h = eup(x.e_r + x.e_D + u * std::fabs(x.h));
  x.e_F = eup(x.e_r + x.e_D + 2.0 * u * (x.D + x.r + k.ev));
  return x;
}

// The lens centre of D(V, ε_v) ∩ D(c, r) at x and its bound against the real
// lens centre at the same t: the map of the stadium's centre (compute():
// V + f(w), f 1-Lipschitz in w = c − V, ½-Lipschitz in r) with w's error
// vertex_err + E_c + u|d̃|₁, r's E_r/2, the evaluation of f at w̃ (λ for the
// norm) and the final addition.
BoundedPoint lens(const Taper& k, const At& x) noexcept {
  Vec2 p = k.v;
  double e_f = 0.0;
  if (x.D > 0.0) {
    const double delta = k.ev - x.r;
    const double sum = x.D + delta;
    const double m = std::clamp(0.5 * sum, 0.0, x.D);
    const double lam = m / x.D;
    p = k.v - lam * x.d;
    e_f = 0.5 * (u * std::fabs(sum) + u * std::fabs(delta)) + kLam * x.D + kLam * m +
          2.0001 * u * m * (1.0 + kLam);
  }
  const double e_w = k.vertex_err + x.e_c + u * (std::fabs(x.d.x) + std::fabs(x.d.y));
  return {p, eup(k.vertex_err + e_w + 0.5 * x.e_r + e_f + u * (std::fabs(p.x) + std::fabs(p.y)))};
}

// The region's tapered part, oriented (r_a < r_b), with the candidate t̃_h.
struct Oriented {
  Taper k;
  double len = 0;     // fl(|ẽ|)
  double len_hi = 0;  // ≥ the real |b − a| for every input within its bounds
  double kap = 0, t0 = 0, eta = 0;
  double th = 0;  // candidate argmax of h = r − D, clamped
};

Oriented orient(const VertexRegion& rg, Vec2 v, double vertex_err) noexcept {
  Oriented o;
  const bool swap = rg.eps_a > rg.eps_b;
  Taper& k = o.k;
  k.a = swap ? rg.b : rg.a;
  const Vec2 b = swap ? rg.a : rg.b;
  k.e = b - k.a;
  k.v = v;
  k.ev = rg.eps_v;
  k.ra = std::min(rg.eps_a, rg.eps_b);
  k.dr = std::max(rg.eps_a, rg.eps_b) - k.ra;
  k.vertex_err = vertex_err;
  k.edge_err = rg.edge_err;
  k.radius_err = rg.radius_err;
  o.len = unc::hyp(k.e.x, k.e.y);
  o.len_hi = eup(o.len * (1.0 + kLam) + 3.0 * u * (std::fabs(k.e.x) + std::fabs(k.e.y)) +
                 2.0 * k.edge_err);
  if (o.len > 0.0) {
    const Vec2 w = v - k.a;
    o.t0 = dot(w, k.e) / (o.len * o.len);
    o.eta = std::fabs(cross(k.e, w)) / o.len;
    o.kap = k.dr / o.len;
  }
  double ts = 1.0;
  if (o.len > 0.0 && o.kap < 1.0) {
    const double q = std::sqrt((1.0 - o.kap) * (1.0 + o.kap));
    ts = o.t0 + o.kap * o.eta / (q * o.len);
  }
  o.th = ts >= 0.0 ? std::min(ts, 1.0) : 0.0;  // a NaN gives 0: only a candidate
  return o;
}

// A first step for the certificate: g changes by about dr·τ where the r-cap
// binds and by ℓ(1 − κ)τ/2 at a kink; at a smooth maximum of (ε_v + h)/2
// (curvature ℓ²η²/(2D³)) by ℓ²η²τ²/(4D³). Only a guess: the certificate
// decides.
double first_step(const Oriented& o, const At& x, double e, bool rcap) noexcept {
  double tau = 8.0 * e / (o.len * (1.0 - std::min(o.kap, 0.5)));
  if (rcap && o.k.dr > 0.0) tau = std::max(tau, 4.0 * e / o.k.dr);
  if (!rcap && o.eta > 0.0) {
    tau = std::max(tau, std::min(0.125, 4.0 * std::sqrt(e * x.D * x.D * x.D) / (o.len * o.eta)));
  }
  return std::isfinite(tau) && tau > 0.0 ? tau : 0x1p-30;
}

struct Bracket {
  bool ok = false;
  double t1 = 0, t3 = 0;
  double hi = 0;  // upper bound of r* from concavity (or Lipschitz at an end)
  At left;
};

Bracket bracket(const Oriented& o, const At& x2, double tau) noexcept {
  Bracket br;
  const double lip = eup((o.len_hi + o.k.dr) + 2.0 * o.k.radius_err);  // |g'| ≤ max(dr, ℓ)
  const double g2lo = x2.g - x2.e_g;
  const double g2hi = x2.g + x2.e_g;
  for (int i = 0; i < 6 && tau <= 1.0; ++i, tau *= 8.0) {
    const double t1 = std::max(0.0, x2.t - tau);
    const double t3 = std::min(1.0, x2.t + tau);
    At x1, x3;
    bool pass = true;
    if (t1 < x2.t) {
      x1 = at(o.k, t1);
      pass = g2lo > x1.g + x1.e_g;
    }
    if (pass && t3 > x2.t) {
      x3 = at(o.k, t3);
      pass = g2lo > x3.g + x3.e_g;
    }
    if (!pass) continue;
    br.ok = true;
    br.t1 = t1;
    br.t3 = t3;
    br.left = t1 < x2.t ? x1 : x2;
    // On [t₂, t₃] concavity bounds g by the chord slope of [t₁, t₂], on
    // [t₁, t₂] by that of [t₂, t₃]; an end side (t₁ = t₂ or t₂ = t₃) has
    // no outer chord: the Lipschitz bound.
    double inc = 0.0;
    if (t1 < x2.t && t3 > x2.t) {
      const double right = (g2hi - (x1.g - x1.e_g)) * ((t3 - x2.t) / (x2.t - t1));
      const double left = (g2hi - (x3.g - x3.e_g)) * ((x2.t - t1) / (t3 - x2.t));
      inc = std::max(left, right);
    } else {
      inc = lip * std::max(t3 - x2.t, x2.t - t1);
    }
    br.hi = eup(g2hi + inc * (1.0 + 8.0 * u));
    return br;
  }
  return br;
}

// The r-cap case (on_edge) certified directly, where the g-certificate is
// weak (g = r(t) left of t_c has the small slope r_b − r_a): by F = D + r −
// ε_v, convex, whose right root is t_c.
// * t̃_c = 1 and F(1) < 0 certainly: D(b, r_b) ⊂ V_v, so r* = r_b (g ≤ r ≤
//   r_b, g(1) = r_b) and, when r_b > r_a certainly, the centre is b.
// * t̃_c < 1: F(t₁) < 0 < F(t₃) certainly around t̃_c puts the right root
//   in (t₁, t₃); h(t̃_h) > h(t₁) certainly puts t₁ right of t_h, so F(t_h)
//   ≤ F(t₁) < 0: the r-cap binds (docs/float-uncertainty.md), t_g = t_c, the
//   centre c(t_c) within ℓτ of c(t̃_c), r* = r(t_c) within (r_b − r_a)τ.
// False when neither certificate holds (the caller goes on).
bool on_edge(const Oriented& o, const At& xh, const At& x2, ContactVertex& cv) noexcept {
  const Taper& k = o.k;
  const double dr_lo = k.dr - (2.0 * k.radius_err + 3.0 * u * k.dr);  // ≤ the real r_b − r_a
  const double dr_hi = eup(k.dr + 2.0 * k.radius_err + 3.0 * u * k.dr);
  if (x2.t == 1.0) {
    if (!(x2.F + x2.e_F < 0.0)) return false;
    cv.radius = {x2.r, x2.e_r};
    cv.kind = x2.r - x2.e_r > 0.0 ? RegionKind::nonempty : RegionKind::uncertain;
    if (dr_lo > 0.0) {
      cv.estimate = {x2.c, x2.e_c};
      cv.estimate_case = EstimateCase::on_edge;
    } else {
      // Radii within their errors of each other: only |p* − V| ≤ ε_v − r*.
      const double far = std::fabs(x2.c.x - k.v.x) + std::fabs(x2.c.y - k.v.y);
      cv.estimate = {x2.c, eup(x2.e_c + far + (k.ev - (x2.r - x2.e_r)) + k.vertex_err)};
      cv.estimate_case = EstimateCase::uncertain;
    }
    return true;
  }
  if (!(dr_lo > 0.0)) return false;
  // F's slope at the root is about ℓ·cos + (r_b − r_a); start from ℓ/4.
  double tau = 16.0 * x2.e_F / o.len;
  if (!(tau > 0.0) || !std::isfinite(tau)) return false;
  for (int i = 0; i < 6 && tau <= 0.25; ++i, tau *= 8.0) {
    const double t1 = x2.t - tau;
    const double t3 = std::min(1.0, x2.t + tau);
    if (t1 <= xh.t) return false;
    const At x1 = at(k, t1);
    if (!(x1.F + x1.e_F < 0.0)) continue;
    const At x3 = at(k, t3);
    if (!(x3.F - x3.e_F > 0.0)) {
      if (t3 == 1.0) return false;
      continue;
    }
    if (!(xh.h - xh.e_h > x1.h + x1.e_h)) return false;
    const double dt = std::max(t3 - x2.t, x2.t - t1);
    cv.estimate = {x2.c, eup(x2.e_c + o.len_hi * dt)};
    cv.radius = {x2.r, eup(x2.e_r + dr_hi * dt)};
    cv.kind = cv.radius.value - cv.radius.err > 0.0 ? RegionKind::nonempty : RegionKind::uncertain;
    cv.estimate_case = EstimateCase::on_edge;
    return true;
  }
  return false;
}

// The kind and the radius from r* ∈ [lo, hi] (ε_v > 0 in the callers).
void set_kind(ContactVertex& cv) noexcept {
  const double lo = cv.radius.value - cv.radius.err;
  const double hi = cv.radius.value + cv.radius.err;
  cv.kind =
      lo > 0.0 ? RegionKind::nonempty : (hi < 0.0 ? RegionKind::empty : RegionKind::uncertain);
  if (cv.region.eps_v == 0.0 && cv.kind != RegionKind::empty) cv.kind = RegionKind::uncertain;
}

// between with t* inside (0, 1), from the tangent line on V's side, in the
// region's own orientation (from a to b; κ = (r_b − r_a)/ℓ of either sign:
// the formulas hold for both, and the bounds use k = |κ̃|), from what the
// foot and the offset hold: ẽ = fl(b − a), w̃ = fl(V − a), ℓ̃ = hyp(ẽ),
// fl(w̃·ẽ) and η̃ = |s̃| = fl(|ẽ × w̃|/ℓ̃). The tangent line has the outward
// normal m = −κu + qn (u = e/ℓ, n the unit normal of ab towards V,
// q = √(1 − κ²)): σ = (V − a)·m − r_a = qη − κτ − r_a (τ = (V − a)·u,
// η = |(V − a)·n|) is the signed distance of V from it, max_t h = −σ, so
// r* = (ε_v − σ)/2 and the centre is V − μm, μ = (ε_v + σ)/2, valid when
// t* = (τ + κη/q)/ℓ ∈ (0, 1) and 0 < μ < D(t*) = η/q (neither cap binds),
// each certified below. Bounds (docs/float-uncertainty.md), W = |w̃|₁,
// N = |ẽ|₁, g = edge_err + uN, P = vertex_err + edge_err + u(W + N):
//   σ: −max_t h moves by at most vertex_err + edge_err + radius_err under
//     the inputs' errors (h(t) does, uniformly), and by u(W + N) for the
//     roundings of w̃, ẽ taken as moves of V and b; on w̃, ẽ: η̃, τ̃ within
//     2uW + 6u(·) (a γ₂ product, a quotient by hyp, λ = 4u), κ̃ within 6uk,
//     q̃ = √((1 − κ̃)(1 + κ̃)) within 6uk²/q + 3u, the products and
//     differences 2u each:
//       E_σ = P + radius_err + u(4W + 12η + 12|τ| + 6ηk²/q + 2|σ| + 2r_a);
//   m: u, n turn by ≤ Δ_u = 2g/ℓ_lo + 2(λ + u) (ũ = ẽ/ℓ̃), κ moves by
//     ≤ Δκ = (2·radius_err + 3u|Δr| + 2kg)/ℓ_lo + 6uk, q by kΔκ/q:
//       E_m = (1 + k/q)Δκ + (k + q)Δ_u + 6u(k + q + 1);
//   t*ℓ = τ + κη/q: with P_m = P + WΔ_u the moves of V and a (and of the
//     direction, |w|Δ_u), (1 + k/q)P_m + Δκ(η/q)(1 + k²/q²) +
//     12u(|τ| + kη/q) + 4uW;  η/q: (P_m + WΔ_u)/q + ηkΔκ/q³ + 6uη/q;
//   centre: vertex_err + E_μ(1 + E_m) + μE_m + 2u(μ|m̃|₁ + |p̃|₁).
// Majorized, with k < 1/2 (checked): q̃ > 0.866 (1/q̃ < 1.15471, k/q̃ <
// 0.57736, k²/q̃² < 0.33335, 1/q̃³ < 1.5397), k̃² + q̃² ≤ 1 + 5u (so k + q̃ <
// 1.41422), and on the rounded vectors η̃ ≤ (1 + 6u)W, η̃ + |τ̃| ≤
// (1 + 6u)·|ẽ|₁W/|ẽ| ≤ 1.41422W, √(τ̃² + η̃²) ≤ (1 + 6u)|w̃| (the γ₂ errors
// of the cross and dot products are ≤ γ₂|ẽ||w̃| each, (ẽ×w̃)² + (ẽ·w̃)² =
// |ẽ|²|w̃|²), |m̃|₁ ≤ 2(1 + 9u):
//   E_σ ≤ P + radius_err + u(23W + 2|σ| + 2r_a)
//     (4W + 12·1.41422W + 6·0.25·1.15471(1 + 6u)W = 22.70W);
//   Δκ ≤ (2·radius_err + 3u|Δr| + 2kg)/ℓ_lo + 3u (6uk < 3u);
//   E_m ≤ (1 + k/q)Δκ + (k + q)Δ_u + 14.49u (6u·2.41422) and 2u|m̃|₁ ≤
//     4.0001u, so with E'_m = (1 + k/q)Δκ + (k + q)Δ_u + 20u the centre's
//     bound is ≤ vertex_err + E_μ + (μ + E_μ)E'_m + 2u|p̃|₁ (μ > 0);
//   t*ℓ: 1.57736(P + WΔ_u) + 1.5397WΔκ + 12u·1.15471(1 + 6u)W + 4uW, and
//   η/q: 1.15471(P + 2WΔ_u) + 0.76985WΔκ + 6.93uW, both ≤
//     E_t = 1.6P + W(2.32Δ_u + 1.55Δκ + 18u)
//     (|τ̃| + 0.57736η̃ ≤ √(1 + 0.33335)·√(τ̃² + η̃²) ≤ 1.15471(1 + 6u)W).
// Every bound is a sum of non-negative terms, at most 12 roundings deep,
// rounded up by eup() (E'_m inside E_p's).
bool tangent(const VertexRegion& rg, const Foot& f, double s, ContactVertex& cv) noexcept {
  const double L = f.len;
  if (!(L > 0.0)) return false;
  const double dr = rg.eps_b - rg.eps_a;
  const double kap = dr / L;
  const double ka = std::fabs(kap);
  if (!(ka < 0.5)) return false;
  const Vec2 w = f.r;
  const Vec2 uu{f.e.x / L, f.e.y / L};
  const Vec2 nv = s <= 0.0 ? Vec2{-uu.y, uu.x} : Vec2{uu.y, -uu.x};  // towards V
  const double tau = f.re / L;
  const double eta = std::fabs(s);
  const double ra = rg.eps_a;
  const double q = std::sqrt((1.0 - ka) * (1.0 + ka));
  const double sigma = (q * eta - kap * tau) - ra;
  const double nw = std::fabs(w.x) + std::fabs(w.y);
  const double ne = std::fabs(f.e.x) + std::fabs(f.e.y);
  const double g = rg.edge_err + u * ne;
  const double l_lo = L * (1.0 - kLam) - 2.0 * g;
  if (!(l_lo > 0.0)) return false;
  const double P = rg.vertex_err + rg.edge_err + u * (nw + ne);
  const double e_sigma =
      eup(P + rg.radius_err + u * (23.0 * nw + 2.0 * std::fabs(sigma) + 2.0 * ra));
  const double d_u = eup(2.0 * g / l_lo + 10.0 * u);
  const double d_kap =
      eup((2.0 * rg.radius_err + 3.0 * u * std::fabs(dr) + 2.0 * ka * g) / l_lo + 3.0 * u);
  const double kq = ka / q;
  const double e_m = (1.0 + kq) * d_kap + (ka + q) * d_u + 20.0 * u;
  const double e_t = eup(1.6 * P + nw * (2.32 * d_u + 1.55 * d_kap + 18.0 * u));
  const double dstar = eta / q;
  const double ts = tau + kap * dstar;
  if (!(ts - e_t > 0.0 && ts + e_t < l_lo)) return false;
  const double ev = rg.eps_v;
  const double sum = ev + sigma;
  const double mu = 0.5 * sum;
  const double e_mu = eup(0.5 * (e_sigma + u * std::fabs(sum)));
  if (!(mu - e_mu > 0.0 && mu + e_mu < dstar - e_t)) return false;
  const Vec2 m{-kap * uu.x + q * nv.x, -kap * uu.y + q * nv.y};
  const Vec2 p{rg.vertex.x - mu * m.x, rg.vertex.y - mu * m.y};
  const double e_p =
      eup(rg.vertex_err + e_mu + (mu + e_mu) * e_m + 2.0 * u * (std::fabs(p.x) + std::fabs(p.y)));
  cv.estimate = {p, e_p};
  cv.radius = {0.5 * (ev - sigma), eup(0.5 * (e_sigma + u * std::fabs(ev - sigma)))};
  cv.estimate_case = EstimateCase::between;
  set_kind(cv);
  return true;
}

// between at an end (t_h = 0 or 1): g's maximizer is the end exactly when
// h'(end) points out of [0, 1]: h'(0) = Δr + (V − a)·e/D(0) ≤ 0, h'(1) =
// Δr + (V − b)·e/D(1) ≥ 0 (times D: the sign of w·e + Δr·D), and neither
// cap binds there (h < ε_v, F > 0). Then the centre and radius are the lens
// of the end disk, with their evaluation bounds. The sign's bound: the dot
// product (γ₂) and its inputs' moves ((vertex_err + edge_err)|e| and
// 2·edge_err·|w|), Δr's (2·radius_err) and D's (E_D).
bool at_end(const Oriented& o, const At& x, ContactVertex& cv) noexcept {
  const Taper& k = o.k;
  const double ev = k.ev;
  if (!(x.h + x.e_h < ev && x.F - x.e_F > 0.0)) return false;
  const Vec2 w = x.d;  // V − c(end)
  const double ne = std::fabs(k.e.x) + std::fabs(k.e.y);
  const double nw = std::fabs(w.x) + std::fabs(w.y);
  const double s = dot(w, k.e) + k.dr * x.D;
  const double e_s =
      eup(2.0 * u * (std::fabs(w.x * k.e.x) + std::fabs(w.y * k.e.y)) +
          (k.vertex_err + x.e_c + u * nw) * (ne + 2.0 * k.edge_err + u * ne) +
          nw * (2.0 * k.edge_err + u * ne) + (2.0 * k.radius_err + 3.0 * u * k.dr) * (x.D + x.e_D) +
          k.dr * x.e_D + 2.0 * u * (std::fabs(s) + k.dr * x.D));
  const bool ok = x.t == 0.0 ? s + e_s < 0.0 : s - e_s > 0.0;
  if (!ok) return false;
  cv.estimate = lens(k, x);
  cv.radius = {x.g, x.e_g};
  cv.estimate_case = EstimateCase::between;
  set_kind(cv);
  return true;
}

// The tapered region's kind, case, estimate and radius into cv; the other
// fields (D, s, normal width) are those of the containing stadium
// (compute() on rg, eps_e = max), which also gives the fallback's upper
// bound of r*.
void taper(const VertexRegion& rg, ContactVertex& cv) noexcept {
  // (The common case, between with t* inside (0, 1), is tangent()'s, tried
  // by the caller first.)
  const Oriented o = orient(rg, rg.vertex, rg.vertex_err);
  const Taper& k = o.k;
  const double ev = k.ev;
  const At xh = at(k, o.th);
  // A: max_t h ≥ ε_v (D(V, ε_v) ⊂ some D(c(t), r(t))): centre V, r* = ε_v.
  if (xh.h - xh.e_h >= ev) {
    cv.kind = ev > 0.0 ? RegionKind::nonempty : RegionKind::single_point;
    cv.estimate_case = EstimateCase::at_vertex;
    cv.estimate = {rg.vertex, rg.vertex_err};
    cv.radius = {ev, 0.0};
    return;
  }
  // Candidate maximizer of g: t̃_h, or where the r-cap binds (D + r ≤ ε_v at
  // t̃_h) the right root of D(t) + r(t) = ε_v: with s = ℓ(t − t₀),
  // R = ε_v − r(t₀), (1 − κ²)s² + 2Rκs + η² − R² = 0, the larger root
  // s = (R² − η²)/(Rκ + √(R² − (1 − κ²)η²)), clamped to [t̃_h, 1].
  const bool rcap = xh.F <= 0.0;
  double tg = o.th;
  if (rcap && o.len > 0.0) {
    const double R = ev - (k.ra + o.t0 * k.dr);
    const double disc = std::max(0.0, R * R - (1.0 - o.kap) * (1.0 + o.kap) * o.eta * o.eta);
    const double den = R * o.kap + std::sqrt(disc);
    double tc = 1.0;
    if (den > 0.0) tc = o.t0 + ((R - o.eta) * (R + o.eta) / den) / o.len;
    tg = tc >= o.th ? std::min(tc, 1.0) : o.th;  // NaN: t̃_h
  }
  const At x2 = tg == o.th ? xh : at(k, tg);
  if (rcap && on_edge(o, xh, x2, cv)) return;
  if (!rcap && (o.th == 0.0 || o.th == 1.0) && at_end(o, x2, cv)) return;
  const BoundedPoint p = lens(k, x2);
  const double lo = x2.g - x2.e_g;
  const Bracket br = bracket(o, x2, first_step(o, x2, x2.e_g, rcap));
  double hi = 0.0;
  EstimateCase ec = EstimateCase::uncertain;
  if (br.ok) {
    hi = br.hi;
    const double dt = std::max(br.t3 - tg, tg - br.t1);
    cv.estimate = {p.p, eup(p.err + 2.0 * o.len_hi * dt)};
    // between: r* < ε_v and r* < r(t_g) (r(t_g) ≥ r(t₁), r increasing).
    if (hi < ev && hi < br.left.r - br.left.e_r) {
      ec = EstimateCase::between;
    } else if (rcap) {
      // on_edge (centre c(t_g), D(c(t_g), r(t_g)) ⊂ V_v): F(t_h) < 0. A
      // point t' ≥ t_h has F(t_h) ≤ F(t') (h(t_h) ≥ h(t'), r(t_h) ≤ r(t')),
      // and t' = 1 or h(t̃_h) > h(t') certify t' ≥ t_h (h concave).
      const At x1 = tg == 1.0 ? x2 : at(k, 1.0);
      bool c_ok = x1.F + x1.e_F < 0.0;
      if (!c_ok) {
        const double tp = std::min(1.0, o.th + first_step(o, xh, xh.e_h, false));
        const At xp = at(k, tp);
        c_ok = xp.F + xp.e_F < 0.0 && xh.h - xh.e_h > xp.h + xp.e_h;
      }
      if (c_ok) ec = EstimateCase::on_edge;
    }
  } else {
    // The generic bounds: K ⊂ the stadium of the larger radius, and a circle
    // of radius r* inside V_v has its centre within ε_v − r* of V.
    hi = eup(cv.radius.value + cv.radius.err);
    const double far = std::fabs(p.p.x - rg.vertex.x) + std::fabs(p.p.y - rg.vertex.y);
    cv.estimate = {p.p, eup(p.err + far + (ev - lo) + rg.vertex_err)};
  }
  cv.estimate_case = ec;
  cv.radius = {x2.g, eup(std::max(x2.e_g, hi - x2.g))};
  if (ev > 0.0) {
    cv.kind =
        lo > 0.0 ? RegionKind::nonempty : (hi < 0.0 ? RegionKind::empty : RegionKind::uncertain);
  } else {
    cv.kind = hi < 0.0 ? RegionKind::empty : RegionKind::uncertain;
  }
  if (!unc::finite(cv.estimate.p) || !std::isfinite(cv.estimate.err)) cv.estimate.err = kInfinity;
  if (!std::isfinite(cv.radius.err)) cv.radius.err = kInfinity;
}

// Membership in K: max_t (r(t) − |p − c(t)|) ≥ 0, its lower bound at the
// candidate maximizer, its upper bound from the certificate as above (h is
// concave), else from the containing stadium (decided by the caller).
Membership in_taper(const VertexRegion& rg, Vec2 p) noexcept {
  VertexRegion r = rg;
  r.eps_v = 0.0;
  const Oriented o = orient(r, p, 0.0);
  const At x = at(o.k, o.th);
  if (x.h - x.e_h >= 0.0) return Membership::inside;
  // g with ε_v = 0 is min(0, r, h/2): its certificate bounds h/2 where h < 0.
  const Bracket br = bracket(o, x, first_step(o, x, x.e_g, false));
  if (br.ok && br.hi < 0.0) return Membership::outside;
  return Membership::uncertain;
}

}  // namespace

Membership contains(const VertexRegion& r, Vec2 p) noexcept {
  if (check(r) != InputStatus::ok || !unc::finite(p)) return Membership::uncertain;
  // |p − V|: one rounding per component of the difference, then hypot.
  const Vec2 d = p - r.vertex;
  const Bounded dv = unc::norm_of(d, r.vertex_err + u * unc::hyp(d.x, d.y));
  const Foot f = foot(r.a, r.b, r.edge_err, p, 0.0);
  if (dv.value - dv.err > r.eps_v || f.D.value - f.D.err > r.eps_e) return Membership::outside;
  if (is_tapered(r)) {
    // K ⊂ the stadium of radius eps_e = max(eps_a, eps_b) (tested above).
    const Membership k = in_taper(r, p);
    if (k == Membership::outside) return k;
    return dv.value + dv.err <= r.eps_v && k == Membership::inside ? k : Membership::uncertain;
  }
  if (dv.value + dv.err <= r.eps_v && f.D.value + f.D.err <= r.eps_e) return Membership::inside;
  return Membership::uncertain;
}

ContactVertex contact_vertex(const ObservedContact& o) noexcept {
  if (o.input != InputStatus::ok) return refused(o.input);
  return contact_vertex(vertex_region(o));
}

ContactVertex contact_vertex(const VertexRegion& rg) noexcept {
  const InputStatus st = check(rg);
  if (st != InputStatus::ok) return refused(st);
  ContactVertex cv;
  if (is_tapered(rg)) {
    compute<false>(rg, cv);
  } else {
    compute(rg, cv);
  }
  return cv;
}

namespace detail {

// observe_contact() accepted the features (prepare_contact(): finite, radii
// ≥ 0, every coordinate and radius in the observation range) and c_o, and
// copied the features of the edge's or the vertex's own frame unchanged;
// only the placed points and their bounds are new. check(vertex_region(o))
// tests the copied ones in the same order as the placed ones and they pass,
// so its status is the one of the placed features alone.
void contact_vertex_observed(const ObservedContact& o, ContactVertex& out, double eps_a,
                             double eps_b, double radius_err) noexcept {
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
  if (eps_a == eps_b) {
    compute(vertex_region(o), out);
    return;
  }
  // Type-A under δ with different endpoint radii (SPEC §6): the tapered
  // stadium; o.eps_e is their max (detail::grow()).
  VertexRegion rg = vertex_region(o);
  rg.tapered = true;
  rg.eps_a = eps_a;
  rg.eps_b = eps_b;
  rg.radius_err = radius_err;
  compute<false>(rg, out);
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
