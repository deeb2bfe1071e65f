// The contact vertex (12)–(16) in the exact reference: the reduced region
// V_v ∩ E(0) of one observation, its emptiness, the maximum inscribed circle
// (centre nearest the nominal vertex, SPEC §3.1) and the estimate in {T}.
//
// V_v = D(V, ε_v); E(0) = the stadium of the points within ε_e of the segment
// [V_a, V_b] (conv of the two endpoint disks). The region is described by
// exact predicates (a point p is in it iff |p − V|² ≤ ε_v² and
// dist(p, [V_a, V_b])² ≤ ε_e², both rational for rational p): its straight
// sides are offset lines with the irrational constant ε_e·|e|, which no
// rational-coefficient CGAL curve represents.
//
// The inscribed circle, from the definition. Let q be the point of the
// segment nearest V (rational) and D = |V − q| (D² rational). A circle of
// radius r centred at p lies in the region iff |p − V| + r ≤ ε_v and
// dist(p, seg) + r ≤ ε_e. Dual certificate: for every p,
// |p − V| + dist(p, seg) ≥ D, so 2r ≤ ε_v + ε_e − D, and r ≤ ε_v, r ≤ ε_e:
//   r* ≤ min(ε_v, ε_e, (ε_v + ε_e − D)/2),
// and the circle below attains it (its containment is checked exactly):
//   at_vertex (D ≤ ε_e − ε_v): centre V, r* = ε_v (unique);
//   on_edge   (D ≤ ε_v − ε_e): centre q, r* = ε_e; every centre of the chord
//             seg ∩ D(V, ε_v − ε_e) attains it and q is the nearest to V;
//   between:  centre (V + q)/2 + (ε_v − ε_e)(q − V)/(2D), r* = (ε_v + ε_e − D)/2,
//             unique (equality in the certificate forces p ∈ [V, q]).
// Centre and radius are exact elements of Q(√D²), returned as strings and as
// enclosures. The region is empty iff D² > (ε_v + ε_e)², decided exactly.
#pragma once

#include <cstdint>
#include <string>

#include "gur/exact/numbers.hpp"
#include "gur/exact/uncertainty.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

/// Exact twins of gur::fast::RegionKind / EstimateCase (no `uncertain`).
/// single_point: D = ε_v + ε_e exactly, or ε_v = 0 with V in E(0).
enum class RegionKind : std::uint8_t { empty, single_point, nonempty };
enum class EstimateCase : std::uint8_t { at_vertex, on_edge, between };
const char* to_string(RegionKind k) noexcept;
const char* to_string(EstimateCase k) noexcept;

/// Everything (12)–(16) gives for one observation; enclosures at φ_o.
struct ContactVertex {
  InputStatus input = InputStatus::ok;
  RegionKind kind = RegionKind::empty;
  /// D = dist(V, [V_a, V_b]).
  Enclosure distance;
  /// s = n·(V − V_a), n the edge's outward unit normal (positive on the free
  /// side).
  Enclosure offset;
  /// The nearest point of the segment is an endpoint and V is not on the
  /// segment's normal through it: V lies beyond an end (the stadium's cap is
  /// what bounds the region, not the band (13)–(14) assume).
  bool beyond_end = false;
  EstimateCase estimate_case = EstimateCase::between;
  /// The vertex estimate V_e (15) in {W}. For an empty region, the same
  /// formula (the midpoint of the gap), as the float path does.
  EnclosedPoint estimate;
  /// r* = min(ε_v, ε_e, (ε_v + ε_e − D)/2) (negative when empty).
  Enclosure radius;
  /// max(0, min(s + ε_v, ε_e) − max(s − ε_v, −ε_e)): the float path's
  /// display width of V_v ∩ band.
  Enclosure normal_width;
  /// (16): the estimate in {T} at c_o, R(φ_o)ᵀ(V_e − (x_o, y_o)), as a point
  /// and as (h, γ), γ = atan2(y, x) ∈ (−π, π] ([−π, π] when the box crosses
  /// the cut, h's enclosure containing 0 leaves γ = [−π, π]). Filled for both
  /// types (for type-A it is B's vertex seen from {T}).
  EnclosedPoint estimate_T;
  Enclosure h;
  Enclosure gamma;
  /// Exact values at φ_t: V_e in {W} and r*, "a + b*sqrt(k)".
  std::string estimate_x;
  std::string estimate_y;
  std::string radius_exact;
  /// The exact decisions (kind, estimate_case, beyond_end) made at φ_t hold
  /// at φ_o as well: φ_t = φ_o, or every margin exceeds its widening η.
  bool decided_at_phi = true;
  /// The exact certificate passed: the circle lies in the region, its radius
  /// equals the dual bound, and (on_edge) its centre is the nearest point.
  bool certified = false;
  Orientation orientation;
};

/// (12)–(16) for one observation (features placed at c_o).
ContactVertex contact_vertex(const fast::ContactFeatures& f, const fast::Config& c_o,
                             unsigned bits = kDefaultBits);

/// Membership of an exact point (in {W}) in V_v ∩ E(0) at φ_t: decided
/// exactly. `margin` encloses min(ε_v − |p − V|, ε_e − dist(p, seg)) at φ_o.
struct RegionMembership {
  InputStatus input = InputStatus::ok;
  bool inside = false;
  Enclosure margin;
  bool decided_at_phi = true;
};
RegionMembership region_contains(const fast::ContactFeatures& f, const fast::Config& c_o,
                                 fast::Vec2 p, unsigned bits = kDefaultBits);

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
