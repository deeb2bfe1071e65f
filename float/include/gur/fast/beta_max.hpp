// β_max (10)–(11): the largest deviation of the contact edge's orientation
// allowed by the uncertainty model alone (SPEC §3), before any observation.
//
// Definition. With nominal endpoints V_a, V_b at distance l₀, the actual
// endpoints lie in D(V_a, ε_e) and D(V_b, ε_e) and the actual length in
// [l₀ − 2ε_te, l₀ + 2ε_te]. In the frame of the nominal edge the actual edge
// vector is w = (l₀, 0) + z with |z| ≤ 2ε_e, and every such w with |w| in the
// length range is realized (split z evenly between the endpoints). β_max is
// the largest |angle(w)| over that set. Proof of the closed form
// (docs/float-uncertainty.md, "β_max"): a ray at angle θ meets the disk
// D((l₀, 0), 2ε_e) where |w| ≤ t₂(θ), t₂ decreasing in θ, and the outer
// length limit never binds (the near point of each chord is at most
// √(l₀² − 4ε_e²) ≤ l₀). So β_max is the largest θ with t₂(θ) ≥ l₀ − 2ε_te:
//   * tangent (the first case of (11)): when the tangent point's length
//     √(l₀² − 4ε_e²) is at least l₀ − 2ε_te, i.e. when
//         g := l₀·ε_te − ε_te² − ε_e² ≥ 0       (which implies l₀ > 2ε_e),
//     β_max = arcsin(2ε_e/l₀);
//   * length (the second case): otherwise the circle |w| = l₀ − 2ε_te meets
//     the disk's boundary at cos θ = (L² + l₀² − 4ε_e²)/(2Ll₀), L = l₀ − 2ε_te,
//     i.e. sin²(β_max/2) = (ε_e² − ε_te²)/(l₀(l₀ − 2ε_te));
//   * unbounded: every orientation is reached (β_max = π) exactly when
//         l₀ ≤ ε_e + ε_te
//     (then L ≤ 0, or the second case's sin² ≥ 1).
// The second case bounds the orientation even when l₀ ≤ 2ε_e (for example
// l₀ = 2ε_e, ε_te = 0 gives 60°), so the task validator's warning
// "orientation_unbounded" (l₀ ≤ 2ε_e) is not the same as kind == unbounded.
#pragma once

#include <cstdint>

#include "gur/fast/bounds.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/uncertainty.hpp"

namespace gur::fast {

/// Which case of (11) holds. `uncertain`: a margin below is within its bound
/// of zero, so the float path cannot tell two cases apart; `value` then
/// encloses the results of every case still possible.
enum class BetaMaxCase : std::uint8_t { tangent, length, unbounded, uncertain };

/// "tangent", "length", "unbounded", "uncertain".
const char* to_string(BetaMaxCase c) noexcept;

struct BetaMax {
  InputStatus input = InputStatus::ok;
  BetaMaxCase kind = BetaMaxCase::uncertain;
  /// β_max ∈ [0, π] (radians): |value − β_max| ≤ err. Exactly π_d with
  /// err = 1.3·10⁻¹⁶ when unbounded.
  Bounded value;
  /// g = l₀ε_te − ε_te² − ε_e²: ≥ 0 selects the tangent case.
  Bounded tangent_margin;
  /// l₀ − ε_e − ε_te: ≤ 0 means unbounded.
  Bounded unbounded_margin;
};

/// β_max from the nominal length l₀ (known within l0_err ≥ 0 of the real
/// length), the edge's ε_e and ε_te. Bad inputs (non-finite, negative, ε_te >
/// ε_e, out of range) give input ≠ ok, value 0 and err +∞.
BetaMax beta_max(double l0, double eps_e, double eps_te, double l0_err = 0.0) noexcept;

/// β_max of an edge feature, with l₀ = |b − a| recomputed with its bound.
BetaMax beta_max(const EdgeFeature& e) noexcept;

/// β_max of an observation (its l0 carries its bound).
BetaMax beta_max(const ObservedContact& o) noexcept;

}  // namespace gur::fast
