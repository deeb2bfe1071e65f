// The C-slice at one orientation in double precision: the float twin of
// gur::exact::compute_slice (docs/cell-partition.md §8). Standard library
// only.
//
// Every decision the float path takes — whether a contact is a candidate,
// on which side of a C-face line a point lies, whether two C-faces cross and
// in which order along a face, whether a placement overlaps B — is compared
// with an a priori error bound derived beside the code. A decision within its
// bound of a tie is not guessed: the slice says `uncertain` (and which
// candidates or pieces it concerns). Ties are exactly the degenerate
// configurations (an edge of A along an edge of B, three C-faces through one
// point, a vertex–vertex contact on a C-face), so at generic orientations the
// float slice is certified and equals the exact one; at the critical
// orientations it says uncertain.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gur/fast/budget.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::fast {

/// A candidate C-face segment (same definition and orientation as in
/// gur::exact: CB lies locally on its left). `uncertain`: the candidacy test
/// (normal in the closed normal cone) was within its bound of a tie; such
/// contacts are kept as candidates.
struct CFaceSegment {
  Contact contact;
  Vec2 source;
  Vec2 target;
  bool uncertain = false;
};

/// A vertex of C_contact: the contacts holding there (every candidate
/// through it), sorted as fast::enumerate_contacts lists them, and a bound
/// on the distance of `p` from the exact vertex (per coordinate).
struct SliceVertex {
  Vec2 p;
  double err = 0.0;
  std::vector<Contact> contacts;
};

/// A piece of C_contact: part of one candidate between two vertices, with
/// free space on its right and CB on its left. `uncertain`: some decision
/// about this piece (its ends, its free side) was within its bound.
struct ContactPiece {
  std::uint32_t source = 0;  ///< index into Slice::vertices
  std::uint32_t target = 0;
  Contact contact;
  bool uncertain = false;
};

/// A trapezoid of the vertical decomposition of the interior of C_free (the
/// float twin of gur::exact::FreeCell): the open region x_left < x < x_right
/// between the pieces `bottom` and `top` (indices into Slice::pieces, −1 when
/// unbounded). Walls are the vertical lines through the vertices of
/// C_contact. `x_left`/`x_right` are within `x_err` of the exact walls;
/// `left_wall`/`right_wall` index Slice::walls.
struct FreeCell {
  bool left_unbounded = false;
  bool right_unbounded = false;
  double x_left = 0.0;   ///< meaningful when !left_unbounded
  double x_right = 0.0;  ///< meaningful when !right_unbounded
  double x_err = 0.0;    ///< bound on the distance of x_left, x_right from the exact walls
  std::int32_t left_wall = -1;
  std::int32_t right_wall = -1;
  std::int32_t bottom = -1;
  std::int32_t top = -1;
  Vec2 sample;  ///< a point inside the cell (float: not certified to be free)
  /// y of the bottom/top piece at x_left and x_right (for drawing; NaN where unbounded).
  double y_bottom_left = 0.0, y_bottom_right = 0.0, y_top_left = 0.0, y_top_right = 0.0;
  std::uint32_t component = 0;  ///< connected component of G_free
};

/// A wall of the decomposition: the vertical line x through the listed
/// vertices (indices into Slice::vertices), x within `err` of the exact
/// abscissa. Vertices share a wall only when their abscissae are equal by
/// construction (the same double computation of an exactly equal quantity,
/// e.g. the two ends of a vertical edge of B translated by −R a_i); any other
/// pair closer than their bounds is an uncertain decision.
struct Wall {
  double x = 0.0;
  double err = 0.0;
  std::vector<std::uint32_t> vertices;
};

/// Two free cells sharing a stretch of wall of positive length (an arc of
/// G_free), at Slice::walls[wall].
struct FreeAdjacency {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  std::uint32_t wall = 0;
};

/// Two contact pieces meeting at a vertex (an arc of G_contact).
struct ContactAdjacency {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  std::uint32_t vertex = 0;
};

/// The float C-slice. When `uncertain` is false, every decision was certified
/// and the slice has the exact slice's boundary pieces, contacts and C-edge
/// labels (exact channels, which need an exact tie, never occur then), and
/// the exact slice's vertical decomposition of C_free: the same cells
/// (bottom and top pieces, walls within x_err), the same G_free and G_contact.
///   G_free: nodes = cells, arcs = free_adjacency.
///   G_contact: nodes = pieces, arcs = contact_adjacency.
struct Slice {
  Rotation rotation;
  double rotation_err = 0.0;  ///< bound on |c − cos φ|, |s − sin φ| of the intended φ
  double point_err = 0.0;     ///< bound on every candidate end's coordinates
  std::vector<CFaceSegment> candidates;
  std::vector<SliceVertex> vertices;
  std::vector<ContactPiece> pieces;
  std::vector<Wall> walls;  ///< left to right
  std::vector<FreeCell> cells;
  std::vector<FreeAdjacency> free_adjacency;
  std::vector<ContactAdjacency> contact_adjacency;
  std::size_t free_components = 0;     ///< connected components of G_free
  std::size_t contact_components = 0;  ///< connected components of G_contact
  bool uncertain = false;
  std::size_t uncertain_decisions = 0;
  /// Of those, the decisions of the vertical decomposition (the order of
  /// abscissae, of pieces along a wall, of vertices against pieces).
  std::size_t uncertain_cell_decisions = 0;
};

/// What compute_slice computes beyond C_contact (candidates, vertices,
/// pieces, G_contact: always).
struct SliceOptions {
  /// The vertical decomposition of C_free: walls, cells, free_adjacency
  /// (G_free) and free_components. When false these stay empty (0), no
  /// decision of the decomposition is taken, and uncertain_cell_decisions is
  /// 0; everything else is exactly what the full slice has, except that
  /// `uncertain` and uncertain_decisions then count the boundary's decisions
  /// only (the full slice's uncertain_decisions − uncertain_cell_decisions).
  bool decompose_free = true;
  /// A work budget (not owned; null: none), checked every 64 candidates of
  /// the pair and piece stages and before the free cells: throws
  /// BudgetExceeded (stages "candidate pairs", "pieces", "free cells").
  const Budget* budget = nullptr;
};

/// The slice at orientation φ (cos and sin from libm, within kLibmRelative).
/// Precondition: a valid task (fast::validate without errors).
Slice compute_slice(const Task& task, double phi, const SliceOptions& options = {});
/// The slice at the rotation (c, s), where |c − cos φ|, |s − sin φ| ≤
/// rotation_err for the intended φ (e.g. the rounded exact cosine and sine of
/// a rational t = tan(φ/2)).
Slice compute_slice(const Task& task, Rotation r, double rotation_err,
                    const SliceOptions& options = {});

}  // namespace gur::fast
