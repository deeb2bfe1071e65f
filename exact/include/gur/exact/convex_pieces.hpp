// A simple polygon split into convex pieces (CGAL's optimal convex
// partition), and exact predicates on the pieces: convexity, area, whether a
// piece is a rectangle. Used by gur::sim to build a MuJoCo model out of
// convex prisms (boxes where a piece is a rectangle). CGAL-free header: the
// partition runs inside exact/src/convex_pieces.cpp.
//
// Exactness: the inputs are doubles, taken as the rationals they are. The
// partition only takes predicates (CGAL's exact predicates on the doubles) and
// never constructs a point, so every piece vertex is an input vertex, bit for
// bit. The rectangle test, convexity and areas are decided exactly.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gur/exact/slice.hpp"
#include "gur/fast/geometry.hpp"

namespace gur::exact {

/// Why a polygon is not partitioned.
enum class PartitionStatus : std::uint8_t {
  ok,
  too_few_vertices,  ///< fewer than 3 vertices
  not_finite,        ///< a coordinate is NaN or infinite
  not_simple,        ///< repeated vertices, or edges that touch or cross (CGAL is_simple)
  not_ccw,           ///< simple, but clockwise (or of zero area)
};

/// "ok", "too_few_vertices", "not_finite", "not_simple", "not_ccw".
const char* to_string(PartitionStatus s) noexcept;

/// A convex piece: its vertices (input vertices, bit for bit),
/// counter-clockwise, and their indices in the input polygon.
struct ConvexPiece {
  std::vector<fast::Vec2> vertices;
  std::vector<std::uint32_t> indices;
};

struct ConvexPartition {
  PartitionStatus status = PartitionStatus::ok;
  std::string message;  ///< empty when ok; otherwise says what is wrong (and where)
  std::vector<ConvexPiece> pieces;
};

/// The polygon (vertices counter-clockwise) split with
/// CGAL::optimal_convex_partition_2: the fewest convex pieces whose vertices
/// are vertices of the input. A convex input gives one piece (itself, with
/// its collinear vertices). Checks first that the polygon is simple and
/// counter-clockwise (CGAL's precondition) and says which it is not.
ConvexPartition convex_pieces(const std::vector<fast::Vec2>& polygon);

/// The exact signed area (positive for counter-clockwise) of a polygon with
/// double vertices, as a rational.
Rational exact_area(const std::vector<fast::Vec2>& polygon);

/// Whether the polygon is convex and counter-clockwise, exactly: every turn
/// is a left turn or straight and the area is positive (collinear vertices
/// allowed; a polygon that winds more than once is not convex).
bool is_convex(const std::vector<fast::Vec2>& polygon);

/// A rectangle: centre, half-lengths along its first edge's direction
/// (axis u = (cos θ, sin θ)) and along the perpendicular (u turned +90°).
/// The doubles are rounded from the exact rectangle: the centre and the
/// half-lengths within 1 ulp; cos θ, sin θ within a few ulps (exact 0/±1
/// when the rectangle is axis-aligned).
struct Rectangle {
  fast::Vec2 center;
  double half_u = 0.0;  ///< half the length of edge 0 (vertex 0 → 1)
  double half_v = 0.0;  ///< half the length of edge 1 (vertex 1 → 2)
  double cos_theta = 1.0;
  double sin_theta = 0.0;
  bool axis_aligned = false;
};

/// The rectangle the polygon is, when it has exactly four vertices,
/// counter-clockwise, with exactly perpendicular consecutive edges of
/// positive length (decided on the rationals); otherwise nullopt.
std::optional<Rectangle> as_rectangle(const std::vector<fast::Vec2>& polygon);

/// Whether the polygon is a rectangle with edges parallel to the axes.
bool is_axis_aligned_rectangle(const std::vector<fast::Vec2>& polygon);

}  // namespace gur::exact
