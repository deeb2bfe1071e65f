// β_max (10)–(11) in the exact reference: the largest deviation of the
// contact edge's orientation allowed by the uncertainty model alone.
//
// From the definition (SPEC §3). In the frame of the nominal edge e = V_b −
// V_a (length l₀), the actual edge vector is Q − P with P ∈ D(V_a, ε_e), Q ∈
// D(V_b, ε_e): the set of such vectors is exactly the disk D(e, 2ε_e) (the
// Minkowski difference of the two disks), intersected with the length annulus
// L ≤ |w| ≤ l₀ + 2ε_te, L = l₀ − 2ε_te. β_max is the largest angle between e
// and a vector of that set, in [0, π]. With m = l₀² (rational), s² = m − 4ε_e²:
//   * at radius ρ the disk holds the directions with cos θ ≥ g(ρ) =
//     (ρ² + s²)/(2ρl₀) (law of cosines), g decreasing up to ρ = s, increasing
//     beyond; the outer limit never binds (s < l₀ < l₀ + 2ε_te).
//   * tangent: when s is real and L ≤ s, the tangent from the origin is
//     feasible: sin β_max = 2ε_e/l₀. Exactly: l₀ε_te − ε_te² − ε_e² ≥ 0.
//   * length: otherwise the best radius is L: cos β_max = g(L) ∈ Q(√m).
//   * unbounded: the reversed direction is reached, β_max = π, exactly when
//     l₀ ≤ ε_e + ε_te (g(L) ≤ −1 or L ≤ 0 with l₀ < 2ε_e).
// The case is decided exactly (rational and Q(√m) signs); cos β_max is
// returned exactly; the value is an MPFI enclosure; and a certificate is
// checked exactly (the optimal difference vector is feasible and lies on the
// boundary the proof says it does: docs/exact-reference.md, "β_max").
#pragma once

#include <cstdint>
#include <string>

#include "gur/exact/numbers.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

/// Which case of (11) holds, decided exactly. (No `uncertain`.)
enum class BetaMaxCase : std::uint8_t { tangent, length, unbounded };
const char* to_string(BetaMaxCase c) noexcept;

struct BetaMax {
  InputStatus input = InputStatus::ok;
  BetaMaxCase kind = BetaMaxCase::tangent;
  /// β_max ∈ [0, π] (π when unbounded).
  Enclosure value;
  /// cos β_max exactly, "a + b*sqrt(k)".
  std::string cos_value;
  /// g = l₀ε_te − ε_te² − ε_e²: ≥ 0 exactly selects the tangent case.
  Enclosure tangent_margin;
  /// l₀ − ε_e − ε_te: ≤ 0 exactly (and g < 0) means unbounded.
  Enclosure unbounded_margin;
  /// The exact certificate of the case and of the value passed.
  bool certified = false;
};

/// β_max of the edge from a to b (the task's coordinates, exact) with radius
/// ε_e and tolerance ε_te. Bad inputs give input ≠ ok.
BetaMax beta_max(fast::Vec2 a, fast::Vec2 b, double eps_e, double eps_te,
                 unsigned bits = kDefaultBits);

/// β_max of an edge feature: its a, b, eps and eps_t (the float-derived
/// fields are ignored).
BetaMax beta_max(const fast::EdgeFeature& e, unsigned bits = kDefaultBits);

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
