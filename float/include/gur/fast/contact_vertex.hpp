// The contact vertex (12)–(16): the reduced region V_v ∩ E(0) of one
// observation, its emptiness, the estimate (the centre of a maximum inscribed
// circle, the one nearest the nominal vertex when several), the inscribed
// radius, and for type-B the estimate in {T} (16).
//
// Definitions (SPEC §3): V_v = D(V, ε_v) with V the nominal contact vertex
// placed at c_o; E(0) = the stadium of the points within ε_e of the nominal
// edge segment [V_a, V_b] (all placed at c_o, in {W}).
//
// Closed form (proof in docs/float-uncertainty.md, "The contact vertex"):
// let q be the point of the segment nearest V and D = |V − q|. For every p,
// |p − V| + dist(p, seg) ≥ D, so the largest circle centred at p inside the
// region, of radius min(ε_v − |p − V|, ε_e − dist(p, seg)), has radius at
// most (ε_v + ε_e − D)/2, with equality only on [V, q]. Hence
//   radius  r* = min(ε_v, ε_e, (ε_v + ε_e − D)/2)   (< 0: the region is empty)
//   centre  c  = V + clamp((D + ε_v − ε_e)/2, 0, D) · (q − V)/D   (c = V if D = 0)
// which is V when D ≤ ε_e − ε_v, q when D ≤ ε_v − ε_e (the whole chord of the
// segment within ε_v − ε_e of V gives radius ε_e; q is the one nearest V),
// and the unique point of [V, q] in between. This holds over the band and
// past the ends of the edge alike; the printed (13)–(15) only treat the band
// and are wrong there too (docs/paper-errata.md).
#pragma once

#include <cstdint>

#include "gur/fast/bounds.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/uncertainty.hpp"

namespace gur::fast {

/// Whether V_v ∩ E(0) is empty. `single_point`: exactly one point (ε_v = 0
/// with the vertex inside E(0); with both radii positive the region is a
/// single point only at D = ε_v + ε_e exactly, which the float path reports
/// as uncertain). `nonempty`: more than one point (its inscribed radius is 0
/// when ε_e = 0 < ε_v: a chord of the segment). `uncertain`: the float
/// decision is within its bound of the threshold.
enum class RegionKind : std::uint8_t { empty, single_point, nonempty, uncertain };

/// Where the maximum inscribed circle's centre lies: at the nominal vertex
/// (D ≤ ε_e − ε_v), at the nearest point of the edge (D ≤ ε_v − ε_e), strictly
/// between them, or uncertain (D within its bound of a threshold). The
/// centre is continuous across the cases: the case is information, the
/// value and bound of the estimate do not depend on it.
enum class EstimateCase : std::uint8_t { at_vertex, on_edge, between, uncertain };

const char* to_string(RegionKind k) noexcept;
const char* to_string(EstimateCase k) noexcept;

/// The region V_v ∩ E(0) as a value: the disk D(vertex, eps_v) intersected
/// with the points within eps_e of the segment [a, b], in {W} at c_o. The
/// *_err fields bound the placement error of the points (the region built
/// from the real placement is the one described, each point moved by at
/// most its error).
struct VertexRegion {
  Vec2 vertex;
  double vertex_err = 0.0;
  double eps_v = 0.0;
  Vec2 a;
  Vec2 b;
  double edge_err = 0.0;
  double eps_e = 0.0;
  /// SPEC §6, type-A under a sensing tolerance: A's endpoint disks grow to
  /// different radii, and E(0) is their hull K = conv(D(a, eps_a) ∪
  /// D(b, eps_b)), a tapered stadium, when `tapered` and eps_a ≠ eps_b (then
  /// eps_e must be max(eps_a, eps_b): the stadium that contains K, which
  /// normal_width and the band still use). The real radii lie in
  /// [eps_a − radius_err, eps_a] and [eps_b − radius_err, eps_b]. Not
  /// tapered, or eps_a = eps_b: the stadium of radius eps_e, bit for bit the
  /// §3 path. Region, estimate and bounds of the tapered case:
  /// docs/float-uncertainty.md, "The tapered stadium".
  bool tapered = false;
  double eps_a = 0.0;
  double eps_b = 0.0;
  double radius_err = 0.0;
};

/// The region of an observation (the features placed at c_o).
VertexRegion vertex_region(const ObservedContact& o) noexcept;

/// Membership of a point in a region, decided within the bounds.
enum class Membership : std::uint8_t { inside, outside, uncertain };
const char* to_string(Membership m) noexcept;

/// Whether p (exact) lies in the region: |p − V| ≤ ε_v and dist(p, [a, b]) ≤
/// ε_e (tapered: max_t (r(t) − |p − c(t)|) ≥ 0, c(t) = a + t(b − a),
/// r(t) = eps_a + t(eps_b − eps_a)), each decided only when farther from its
/// threshold than its bound.
Membership contains(const VertexRegion& r, Vec2 p) noexcept;

/// Everything (12)–(15) gives for one observation. All points in {W}.
struct ContactVertex {
  InputStatus input = InputStatus::ok;
  RegionKind kind = RegionKind::uncertain;
  VertexRegion region;
  /// D = dist(V, [V_a, V_b]).
  Bounded distance;
  /// s = n·(V − V_a): signed distance of V from the edge's supporting line,
  /// n the edge's outward unit normal (positive on the free side).
  Bounded offset;
  EstimateCase estimate_case = EstimateCase::uncertain;
  /// The vertex estimate V_e (15): the centre above. Meaningful when kind
  /// is not empty (for an empty region it is the midpoint of the gap).
  BoundedPoint estimate;
  /// r* = min(ε_v, ε_e, (ε_v + ε_e − D)/2): the inscribed radius when the
  /// region is not empty; negative (minus half the gap) when it is empty.
  Bounded radius;
  /// Size of the region for display: the width of V_v ∩ band along the
  /// edge normal, band = the strip |n·p − d| ≤ ε_e ⊇ E(0):
  ///   max(0, min(s + ε_v, ε_e) − max(s − ε_v, −ε_e)).
  /// It is an upper bound on the extent of V_v ∩ E(0) along the normal, and
  /// equals it when the disk V_v projects onto the edge line inside the
  /// segment (the band case). 1-Lipschitz in s.
  Bounded normal_width;
};

/// (12)–(15) for one observation. Bad inputs (o.input ≠ ok) give
/// input ≠ ok, zero values and +∞ bounds.
ContactVertex contact_vertex(const ObservedContact& o) noexcept;

/// The same on a region given directly.
ContactVertex contact_vertex(const VertexRegion& r) noexcept;

/// (16) for type-B: the estimate expressed in {T} at c_o, as a point and as
/// (h, γ), p_T = (h cos γ, h sin γ), γ = atan2(y, x): to_frame_T(c_o, V_e).
/// (For type-A the vertex is B's and stays in {W}.)
PointInT vertex_estimate_in_T(const ContactVertex& cv, const Config& c_o) noexcept;

}  // namespace gur::fast
