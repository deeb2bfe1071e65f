// The contact edge (17)–(30) in the exact reference: the pair constraints of
// one observation, the accumulated R_β, its emptiness, β_e (28) and the
// estimated edge (29)–(30).
//
// Definition (SPEC §3.2): R_β is the set of β ∈ [−β_max, β_max] such that a
// line with the nominal edge orientation plus β meets D(V_a, ε_e),
// D(V_b, ε_e) and D(V, ε_v); over observations, the intersection. For a
// fixed direction u the lines of direction u meeting a disk D(P, r) have
// offsets (u⊥·x) forming the interval [u⊥·P − r, u⊥·P + r]; by Helly's
// theorem in one dimension the three intervals have a common point iff they
// pairwise intersect: |u × (P_j − P_i)| ≤ r_i + r_j for each pair. Lines are
// undirected, so each pair constraint is π-periodic in β; the window
// [−β_max, β_max] can be up to [−π, π].
//
// How it is computed. For a pair with |w| > ρ (w = P_j − P_i, ρ = r_i + r_j)
// the boundary directions are the unit vectors u = (w√k ± w⊥ρ)/|w|², k =
// |w|² − ρ² (the internal common tangents): exact elements of Q(√k)². The
// window ends have cos β_max exact in Q(√l₀²) (or Q(√(l₀² − 4ε_e²))). All
// breakpoints are sorted by exact sign tests (a + b√k₁ + c√k₂ + d√(k₁k₂),
// by rational arithmetic), each breakpoint's membership is decided exactly,
// and each open gap's membership at a rational direction inside it. R_β is
// the resulting union of closed intervals; its emptiness is exact. Each
// endpoint is enclosed by MPFI (atan2 of its exact direction), widened by
// the endpoint's Lipschitz bound times the vertex displacement η between
// φ_t and φ_o. Finally every endpoint is checked against the definition
// itself: a rational direction just inside it meets the three disks and is
// the direction of a feasible edge (endpoints in the disks, length within
// tolerance: an exact CORE::Expr test), one just outside is not (`verified`).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "gur/exact/beta_max.hpp"
#include "gur/exact/numbers.hpp"
#include "gur/exact/uncertainty.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

/// Whether a pair (V_a, V) or (V_b, V) bounds β: exactly |r| > ε_e + ε_v.
enum class PairKind : std::uint8_t { bounds, no_bound };
const char* to_string(PairKind k) noexcept;

/// The constraint of one pair, from the definition: the directions of the
/// lines meeting both disks are β ∈ [δ − ξ, δ + ξ] + kπ.
struct PairBound {
  PairKind kind = PairKind::no_bound;
  Enclosure r_norm;    ///< |r|, r = V − (the pair's edge end)
  Enclosure delta;     ///< δ: the angle from e to r reduced modulo π into (−π/2, π/2]
  Enclosure xi;        ///< ξ = arcsin((ε_e + ε_v)/|r|) ∈ [0, π/2) (0 when no bound)
  Enclosure beta_min;  ///< δ − ξ
  Enclosure beta_max;  ///< δ + ξ
};

/// The two pair constraints of one observation.
struct EdgeObservation {
  InputStatus input = InputStatus::ok;
  PairBound a;                 ///< the pair (V_a, V)
  PairBound b;                 ///< the pair (V_b, V)
  bool decided_at_phi = true;  ///< the kinds hold at φ_o (margins exceed η)
  Orientation orientation;
};

EdgeObservation edge_observation(const fast::ContactFeatures& f, const fast::Config& c_o,
                                 unsigned bits = kDefaultBits);

/// A closed interval of deviations; each end knows whether it is ±β_max.
struct BetaInterval {
  Enclosure lo;
  Enclosure hi;
  bool lo_is_window = false;
  bool hi_is_window = false;
};

/// Exact twin of gur::fast::RangeKind (no `uncertain`).
enum class RangeKind : std::uint8_t { nonempty, empty };
const char* to_string(RangeKind k) noexcept;

/// R_β after some observations: the exact set, as sorted disjoint closed
/// intervals with enclosed ends.
struct BetaRange {
  InputStatus input = InputStatus::ok;
  RangeKind kind = RangeKind::nonempty;
  std::vector<BetaInterval> intervals;
  std::uint32_t observations = 0;
  /// The hull [β_m, β_M], the width β_M − β_m and β_e = (β_m + β_M)/2 (28);
  /// β_e = 0 exactly before any observation; all three 0 when empty.
  Enclosure beta_m;
  Enclosure beta_M;
  Enclosure beta_e;
  Enclosure width;
  bool connected() const noexcept { return intervals.size() == 1; }
  /// The combinatorial structure decided at the φ_t's (which ends, the
  /// emptiness) holds at the doubles φ_o: every φ_t is exact, or all
  /// breakpoint enclosures, widened for the orientation gap, are disjoint.
  bool decided_at_phi = true;
  /// Every end passed the check against the definition (see above).
  bool verified = false;
};

/// R_β of a sequence of observations of one contact (all of them, in
/// order; an empty sequence gives [−β_max, β_max]).
BetaRange beta_range(const fast::ContactFeatures& f, std::span<const fast::Config> observations,
                     unsigned bits = kDefaultBits);

/// The estimated edge (29)–(30): the line through the estimated vertex with
/// normal orientation ψ + β_e, as n·p = d in {W} (ψ_W + β_e, d_W) and in {T}
/// (ψ_T + β_e, d_T), ψ_W = ψ_T + φ_o + π (2); the vertex is expressed in the
/// frame of each line (for d_T: R(φ_o)ᵀ(V_e − (x_o, y_o))). Angles in
/// (−π, π] (or [−π, π] when an enclosure crosses ±π).
struct EstimatedEdge {
  InputStatus input = InputStatus::ok;
  Enclosure psi_W;
  Enclosure d_W;
  Enclosure psi_T;
  Enclosure d_T;
};

/// The estimated edge of the observation at c_o, from enclosures of β_e and
/// of the vertex estimate in {W} (for instance the reference's own, or a
/// float path's values as point enclosures).
EstimatedEdge estimated_edge(const fast::ContactFeatures& f, const fast::Config& c_o,
                             const Enclosure& beta_e, const EnclosedPoint& vertex_estimate_W,
                             unsigned bits = kDefaultBits);

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
