// Orientation predicate on double inputs, in two named tiers (after
// s2predicates): a float triage that may answer "uncertain", and an exact
// stage on floating-point expansions. Standard library only, no allocation.
#pragma once

#include "gur/fast/geometry.hpp"

namespace gur::fast {

/// The sign of a predicate, or `uncertain` when a float stage cannot decide.
enum class Sign : signed char { negative = -1, zero = 0, positive = 1, uncertain = 2 };

/// Sign of the orientation determinant det[b−a, c−a] from double arithmetic
/// alone. Returns `Sign::uncertain` when |det| is within the a priori bound
///   |det − fl(det)| ≤ (3u + 16u²)·(|(bx−ax)(cy−ay)| + |(by−ay)(cx−ax)|)
/// (Shewchuk 1997, ccwerrboundA; u = 2⁻⁵³), or when an input or an
/// intermediate is not finite, or when the magnitude is so small that
/// underflow could void the bound.
Sign orient2d_triage(Vec2 a, Vec2 b, Vec2 c) noexcept;

/// Exact sign of det[b−a, c−a], from error-free transformations (two-sum,
/// Dekker two-product) summed into a non-overlapping expansion. Exact for all
/// finite inputs whose pairwise products neither overflow nor underflow
/// (|coordinates| in [2⁻⁴⁸⁰, 2⁵⁰⁰] or zero); returns `Sign::uncertain`
/// outside that range and for non-finite inputs.
Sign orient2d_exact(Vec2 a, Vec2 b, Vec2 c) noexcept;

/// orient2d_triage, falling back to orient2d_exact when the triage is unsure.
/// positive: a, b, c turn counter-clockwise; negative: clockwise; zero:
/// collinear.
Sign orient2d(Vec2 a, Vec2 b, Vec2 c) noexcept;

/// Whether closed segments [p, q] and [r, s] share at least one point,
/// decided exactly (orient2d plus exact collinear-overlap tests).
/// Returns false only when they are certainly disjoint; `uncertain` inputs
/// (outside orient2d_exact's range) count as intersecting.
bool segments_intersect(Vec2 p, Vec2 q, Vec2 r, Vec2 s) noexcept;

}  // namespace gur::fast
