// Orientation predicate on double inputs, in two named tiers (after
// s2predicates): a float triage that may answer "uncertain", and an exact
// stage on floating-point expansions. Standard library only, no allocation.
#pragma once

#include <cstdint>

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

/// For r collinear with p and q: whether r lies on the closed segment
/// [p, q]. Exact: only comparisons of the input doubles.
bool on_collinear_segment(Vec2 p, Vec2 q, Vec2 r) noexcept;

/// orient2d that records an uncertain answer and then reads it as zero, for
/// a chain of exact decisions: the chain's conclusion holds only if
/// `uncertain` is still false at its end.
struct OrientRecorder {
  bool uncertain = false;
  Sign operator()(Vec2 a, Vec2 b, Vec2 c) noexcept;
};

/// How closed segments meet: `cross` when their relative interiors cross at
/// a single point, `touch` for every other contact (an endpoint on the other
/// segment, or a collinear overlap), `disjoint` when they share no point.
enum class SegmentMeet : std::uint8_t { disjoint, cross, touch };

/// How closed segments [p, q] and [r, s] meet, decided exactly from the four
/// orientations orient(p, q, r), orient(p, q, s), orient(r, s, p),
/// orient(r, s, q) and exact collinear-overlap tests; valid when
/// `orient.uncertain` is false afterwards.
SegmentMeet segments_meet(Vec2 p, Vec2 q, Vec2 r, Vec2 s, OrientRecorder& orient) noexcept;

/// Whether closed segments [p, q] and [r, s] share at least one point,
/// decided exactly (orient2d plus exact collinear-overlap tests).
/// Returns false only when they are certainly disjoint; `uncertain` inputs
/// (outside orient2d_exact's range) count as intersecting.
bool segments_intersect(Vec2 p, Vec2 q, Vec2 r, Vec2 s) noexcept;

}  // namespace gur::fast
