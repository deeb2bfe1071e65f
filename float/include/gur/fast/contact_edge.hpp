// The contact edge (17)–(30): the per-observation bounds on the orientation
// deviation β, the accumulated range R_β, its emptiness, β_e (28) and the
// estimated edge line (29)–(30).
//
// Definition (SPEC §3.2): R_β is the set of β with |β| ≤ β_max such that a
// line of orientation (nominal edge direction + β) meets D(V_a, ε_e),
// D(V_b, ε_e) and D(V, ε_v); over several observations, the intersection.
//
// Closed form (proof in docs/float-uncertainty.md, "R_β"). A line of unit
// normal n meets D(P₁, r₁) and D(P₂, r₂) iff |n·(P₂ − P₁)| ≤ r₁ + r₂, and by
// Helly's theorem in one dimension (the offsets of the lines meeting each
// disk form an interval) it meets all three disks iff it meets each pair:
//   * (V_a, V_b): |sin β| ≤ 2ε_e/l₀ — implied by |β| ≤ β_max in every case of
//     (11), so it adds nothing;
//   * (V_a, V) and (V_b, V), with r = V − V_a (resp. V − V_b) and e = V_b − V_a:
//     no bound when |r| ≤ ε_e + ε_v; otherwise
//         β ∈ [δ − ξ, δ + ξ] + kπ  (k ∈ ℤ: lines are undirected),
//     ξ = arcsin((ε_e + ε_v)/|r|) ∈ (0, π/2), δ = the angle from e to r reduced
//     modulo π into (−π/2, π/2], i.e. atan(e×r / e·r).
// The printed (24) arcsin(e×r/(|e||r|)) equals δ only when e·r ≥ 0, and (20)
// writes [−β_m, β_M] for [β_m, β_M] (docs/paper-errata.md).
//
// Representation. Within [−β_max, β_max] ⊂ [−π, π] the constraint of one
// pair is up to five intervals (the copies k = −2…2), and the intersection of
// several can be more than one interval when β_max is large (short edges).
// R_β is therefore a small sorted set of disjoint closed intervals, kept as
// two sets: `outer` ⊇ the real R_β and `inner` ⊆ the real R_β, each endpoint
// rounded outward (resp. inward) by its a priori bound. When more than
// kBetaCapacity intervals arise, `outer` merges the two closest intervals
// (a superset: soundness is kept) and `inner` drops the shortest (a subset).
// The paper's [β_m, β_M] is the hull of `outer`.
#pragma once

#include <array>
#include <cstdint>

#include "gur/fast/beta_max.hpp"
#include "gur/fast/bounds.hpp"
#include "gur/fast/uncertainty.hpp"

namespace gur::fast {

/// Whether a pair (V_a, V) or (V_b, V) bounds β: `bounds` when |r| > ε_e + ε_v,
/// `no_bound` when |r| ≤ ε_e + ε_v, `uncertain` when |r| is within its bound
/// of ε_e + ε_v.
enum class PairKind : std::uint8_t { bounds, no_bound, uncertain };
const char* to_string(PairKind k) noexcept;

/// The constraint of one pair, (24)–(27) with the definition's δ.
struct PairBound {
  PairKind kind = PairKind::no_bound;
  Bounded r_norm;    ///< |r|
  Bounded delta;     ///< δ ∈ (−π/2, π/2]; its bound is modulo π
  Bounded xi;        ///< ξ = arcsin((ε_e + ε_v)/|r|) ∈ [0, π/2] (0 when no bound)
  Bounded beta_min;  ///< δ − ξ (26)/(27): the principal copy's lower end, bound modulo π
  Bounded beta_max;  ///< δ + ξ: the principal copy's upper end, bound modulo π
  /// The principal copy as used by R_β: [lo, hi] outer (⊇ the real one)
  /// and inner (⊆ it; empty when lo > hi). `outer_all`/`inner_all`: the
  /// pair is (or may be) unconstraining, the set is every β.
  double outer_lo = 0.0, outer_hi = 0.0;
  double inner_lo = 0.0, inner_hi = 0.0;
  bool outer_all = true;
  bool inner_all = true;
};

/// The two pair constraints of one observation.
struct EdgeObservation {
  InputStatus input = InputStatus::ok;
  PairBound a;  ///< the pair (V_a, V)
  PairBound b;  ///< the pair (V_b, V)
};

/// (24)–(27) for the pair of the disk D(end, ε_e) and D(v, ε_v), the edge
/// vector being e = edge_b − edge_a. Errors: vertex_err and edge_err bound
/// the placement of v and of the edge's endpoints.
PairBound pair_bound(Vec2 edge_a, Vec2 edge_b, Vec2 end, double edge_err, Vec2 v, double vertex_err,
                     double eps_e, double eps_v) noexcept;

/// Both pairs of one observation.
EdgeObservation edge_observation(const ObservedContact& o) noexcept;

/// Both pairs of one observation with disks of their own radii (SPEC §6's
/// grown disks): D(V_a, eps_a) and D(V_b, eps_b) in place of o.eps_e, o.eps_v
/// as in o, each radius known within radius_err ≥ 0 of the real one (the
/// bound of S = ε_end + ε_v carries it). With eps_a == eps_b == o.eps_e and
/// radius_err == 0 it is edge_observation(o) bit for bit.
EdgeObservation edge_observation(const ObservedContact& o, double eps_a, double eps_b,
                                 double radius_err) noexcept;

/// A closed interval of deviations (radians).
struct BetaInterval {
  double lo = 0.0;
  double hi = 0.0;
  friend constexpr bool operator==(const BetaInterval&, const BetaInterval&) = default;
};

inline constexpr std::size_t kBetaCapacity = 8;

/// At most kBetaCapacity sorted, disjoint closed intervals.
struct BetaSet {
  std::array<BetaInterval, kBetaCapacity> iv{};
  std::uint8_t n = 0;

  bool empty() const noexcept { return n == 0; }
  /// Lowest and highest point (precondition: !empty()).
  double lo() const noexcept { return iv[0].lo; }
  double hi() const noexcept { return iv[n - 1].hi; }
  bool contains(double beta) const noexcept;
  friend bool operator==(const BetaSet&, const BetaSet&) = default;
};

/// Whether R_β is empty: `nonempty` (inner not empty: certainly), `empty`
/// (outer empty: certainly), `uncertain` (outer not empty, inner empty).
enum class RangeKind : std::uint8_t { nonempty, empty, uncertain };
const char* to_string(RangeKind k) noexcept;

/// The accumulated R_β (20)–(23), as outer and inner enclosures.
struct BetaRange {
  BetaSet outer;  ///< ⊇ the real R_β
  BetaSet inner;  ///< ⊆ the real R_β
  std::uint32_t observations = 0;

  /// (10): [−β_max, β_max] before any observation (outer with β_max's upper
  /// bound, inner with its lower bound, both within [−π, π]). An invalid
  /// β_max gives the whole [−π, π] outer and an empty inner.
  static BetaRange initial(const BetaMax& bm) noexcept;

  RangeKind kind() const noexcept;
  /// The paper's β_m and β_M: the hull of `outer`, each within err of the
  /// real one (err: the gap to the inner hull; +∞ when inner is empty or the
  /// range is empty). 0 ± ∞ when outer is empty.
  Bounded beta_m() const noexcept;
  Bounded beta_M() const noexcept;
  /// β_e (28): 0 exactly before any observation; then the midpoint of the
  /// outer hull, within err of the real midpoint whenever the real R_β is
  /// not empty.
  Bounded beta_e() const noexcept;
  /// β_M − β_m of the outer hull (0 when empty), within err of the real one.
  Bounded width() const noexcept;
  /// Whether the outer set is a single interval.
  bool connected() const noexcept { return outer.n == 1; }
  friend bool operator==(const BetaRange&, const BetaRange&) = default;
};

/// The result of adding one observation: the new range, and what it is.
/// `range` is always a sound outer enclosure; the caller commits it or not
/// (the old range is never modified).
struct RangeUpdate {
  InputStatus input = InputStatus::ok;
  RangeKind kind = RangeKind::nonempty;
  BetaRange range;
};

/// (21)–(23): old ∩ (the pair constraints of obs). Pure. An observation
/// with input ≠ ok gives input ≠ ok and range = old.
RangeUpdate update(const BetaRange& old, const EdgeObservation& obs) noexcept;

/// The estimated edge (29)–(30) at c_o: the line through the estimated
/// contact vertex with normal orientation ψ + β_e, as n·p = d in {W}
/// (ψ_W + β_e, d_W) and in {T} (ψ_T + β_e, d_T). Angles in (−π, π], bounds
/// modulo 2π. For type-A the vertex (B's) is in {W}; d_T uses it expressed in
/// {T}, R(φ_o)ᵀ(V_e − (x_o, y_o)); for type-B likewise (the edge in {T} at c_o).
struct EstimatedEdge {
  InputStatus input = InputStatus::ok;
  Bounded psi_W;
  Bounded d_W;
  Bounded psi_T;
  Bounded d_T;
};
EstimatedEdge estimated_edge(const ObservedContact& o, const Bounded& beta_e,
                             const BoundedPoint& vertex_estimate_W) noexcept;

}  // namespace gur::fast
