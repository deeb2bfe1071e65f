// The exact C-slice of a task at one orientation (SPEC §2; docs/cell-partition.md).
//
// At a rational t = tan(φ/2) (or t = ∞, φ = π) every C-face segment has
// rational endpoints, so the slice is computed with exact rational
// arithmetic throughout (CGAL Epeck, inside exact/src/slice.cpp). This header
// is CGAL-free: every exact number is a Rational (decimal numerator and
// denominator strings) carrying double approximations, so that printing a
// slice, drawing it, or comparing it with the float path needs nothing from
// CGAL.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gur/fast/budget.hpp"
#include "gur/fast/geometry.hpp"
#include "gur/fast/task.hpp"

namespace gur::exact {

/// An exact rational number num/den in lowest terms, den > 0, both written
/// in decimal ("-3", "7"). `value` is a double approximation (within one ulp,
/// or ±∞ beyond the double range); [lo, hi] is an enclosure rounded outward:
/// lo ≤ num/den ≤ hi, both doubles.
struct Rational {
  std::string num = "0";
  std::string den = "1";
  double value = 0.0;
  double lo = 0.0;
  double hi = 0.0;

  /// "num/den", or "num" when den is 1.
  std::string str() const;
  /// Exact equality (the representation is canonical).
  friend bool operator==(const Rational& a, const Rational& b) {
    return a.num == b.num && a.den == b.den;
  }
};

/// Parses "p", "p/q" or a finite decimal "-1.25e-3" (exactly). Throws
/// std::invalid_argument with a message that quotes the text on bad input
/// (including a zero denominator).
Rational parse_rational(std::string_view text);
/// The rational a finite double is, exactly. Throws std::invalid_argument on
/// NaN or ±∞.
Rational rational_from_double(double x);

/// An exact point of the plane, with `approx()` for printing and drawing.
struct Point {
  Rational x;
  Rational y;

  fast::Vec2 approx() const noexcept { return {x.value, y.value}; }
  friend bool operator==(const Point&, const Point&) = default;
};

/// An orientation φ given by its half-angle tangent t = tan(φ/2): a rational
/// t, or t = ∞ (φ = π, where R(π) = −I). At rational t, cos φ = (1−t²)/(1+t²)
/// and sin φ = 2t/(1+t²) are rational.
struct HalfAngle {
  Rational t;
  bool infinite = false;

  static HalfAngle of(const Rational& t) { return {t, false}; }
  static HalfAngle of(std::string_view t) { return {parse_rational(t), false}; }
  static HalfAngle at_infinity() { return {Rational{}, true}; }
  /// The rational t of smallest denominator with |t − tan(φ/2)| ≤ tol·max(1, |tan(φ/2)|),
  /// found by continued fractions on the exact value of the double tan(φ/2).
  /// φ is reduced modulo 2π exactly first (gur::fast::reduce_two_pi, within
  /// half an ulp at any magnitude); a reduced ±π_d gives t = ∞.
  /// Throws std::invalid_argument for a non-finite φ or tol ≤ 0.
  static HalfAngle near(double phi, double tol = 1e-12);

  /// 2·atan(t) in (−π, π], π for t = ∞ (a double approximation).
  double phi() const noexcept;
  /// cos φ and sin φ, exactly.
  Rational cos() const;
  Rational sin() const;
  /// "inf" or the rational t.
  std::string str() const;
  /// Parses "inf" / "infinity" or a rational (see parse_rational).
  static HalfAngle parse(std::string_view text);

  friend bool operator==(const HalfAngle& a, const HalfAngle& b) {
    return a.infinite == b.infinite && (a.infinite || a.t == b.t);
  }
};

/// Orders contacts as fast::enumerate_contacts lists them (type-A first, then
/// edge/vertex of A, object, feature of B).
bool contact_less(const fast::Contact& a, const fast::Contact& b) noexcept;

/// A candidate C-face segment at the slice's orientation: the positions
/// (x, y) at which `contact` holds, i.e. the vertex, placed, lies on the
/// edge. It is a candidate when the vertex is convex (or straight) and the
/// edge's outward normal, reversed, lies in the vertex's closed normal cone
/// (docs/cell-partition.md §1): only those contacts can bound CB.
///   type-B, vertex i of A, edge j of B_k: source = b_j − R a_i, target = b_{j+1} − R a_i;
///   type-A, edge i of A, vertex j of B_k: source = b_j − R a_i, target = b_j − R a_{i+1}.
/// CB lies locally on the left of source → target.
struct CFaceSegment {
  fast::Contact contact;
  Point source;
  Point target;
};

/// A face of the arrangement of all candidate segments, classified exactly.
struct SliceFace {
  bool unbounded = false;
  bool forbidden = false;  ///< inside CB(φ) (the interiors of A and some B_k overlap)
  Point sample;            ///< an exact point of the face's interior (unbounded: any)
  std::vector<std::uint32_t> overlapping_objects;  ///< the k with A∘ ∩ B_k∘ ≠ ∅ at `sample`
};

/// A vertex of C_contact at φ: an arrangement vertex on the boundary of CB.
/// `contacts` are all basic contacts that hold there (every candidate
/// segment through the point), sorted by contact_less. Where two or more
/// hold, the vertex is a C-edge; the C-edge label is that set (two contacts
/// in general position, more at degenerate orientations).
struct SliceVertex {
  Point p;
  std::vector<fast::Contact> contacts;
  /// No contact piece ends here: an isolated point of C_free surrounded by CB.
  bool isolated = false;
};

enum class PieceKind : std::uint8_t {
  boundary,  ///< free on its right, CB on its left
  channel,   ///< CB on both sides; the piece itself is contact, not in CB
};

/// A maximal piece of C_contact between two C-edges: an arrangement edge on
/// the boundary of CB. A `boundary` piece runs with CB on its left (the
/// direction of its candidate segments); a `channel` piece runs from its
/// lexicographically smaller end. `contacts`: the basic contacts realized
/// along it (one, or several where candidate segments coincide, e.g. an edge
/// of A lying along an edge of B), sorted by contact_less.
struct ContactPiece {
  std::uint32_t source = 0;  ///< index into Slice::vertices
  std::uint32_t target = 0;
  std::vector<fast::Contact> contacts;
  PieceKind kind = PieceKind::boundary;
};

/// A trapezoid of the vertical decomposition of the interior of C_free: the
/// open region x_left < x < x_right between the boundary pieces `bottom` and
/// `top` (indices into Slice::pieces, −1 when unbounded). Walls are vertical
/// lines through the vertices of C_contact.
struct FreeCell {
  bool left_unbounded = false;
  bool right_unbounded = false;
  Rational x_left;   ///< meaningful when !left_unbounded
  Rational x_right;  ///< meaningful when !right_unbounded
  std::int32_t bottom = -1;
  std::int32_t top = -1;
  Point sample;  ///< an exact interior point
  /// y of the bottom/top piece at x_left and x_right (doubles, for drawing;
  /// NaN where unbounded).
  double y_bottom_left = 0.0, y_bottom_right = 0.0, y_top_left = 0.0, y_top_right = 0.0;
  std::uint32_t component = 0;  ///< connected component of G_free
};

/// Two free cells sharing a stretch of vertical wall of positive length at x.
struct FreeAdjacency {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  Rational x;
};

/// Two contact pieces meeting at a C-edge vertex.
struct ContactAdjacency {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  std::uint32_t vertex = 0;
};

/// Sizes of the candidate arrangement, for diagnostics and costs.
struct SliceStats {
  std::size_t arrangement_vertices = 0;
  std::size_t arrangement_edges = 0;
  std::size_t arrangement_faces = 0;
  std::size_t forbidden_faces = 0;
  std::size_t free_faces = 0;          ///< bounded free faces + the unbounded face
  std::size_t interior_edges = 0;      ///< arrangement edges inside CB
  std::size_t full_overlap_tests = 0;  ///< exact interior-overlap tests on contact points
};

/// The exact C-slice at one orientation.
///   G_free: nodes = cells, arcs = free_adjacency.
///   G_contact: nodes = pieces, arcs = contact_adjacency.
struct Slice {
  HalfAngle t;
  Rational cos;
  Rational sin;
  std::vector<CFaceSegment> candidates;
  std::vector<SliceFace> faces;
  std::vector<SliceVertex> vertices;
  std::vector<ContactPiece> pieces;
  std::vector<FreeCell> cells;
  std::vector<FreeAdjacency> free_adjacency;
  std::vector<ContactAdjacency> contact_adjacency;
  std::size_t free_components = 0;     ///< connected components of G_free
  std::size_t contact_components = 0;  ///< connected components of G_contact
  SliceStats stats;
};

/// Computes the exact C-slice of `task` at orientation `t`. The task must be
/// valid (fast::validate without errors); throws std::invalid_argument
/// otherwise, with the first error's message.
Slice compute_slice(const fast::Task& task, const HalfAngle& t);
/// The same under a budget, checked between the stages ("candidates",
/// "arrangement", then per arrangement face "faces", per edge "pieces", and
/// "free cells"; the CGAL sweep itself is not interrupted): throws
/// fast::BudgetExceeded.
Slice compute_slice(const fast::Task& task, const HalfAngle& t, const fast::Budget& budget);

/// A C-edge label: the sorted set of contacts, written "{L1,L2}".
std::string cedge_label(const std::vector<fast::Contact>& contacts);

/// The signature of a piece, stable across orientations where the piece's
/// combinatorics do not change: "<kind> <contacts> <C-edge at source> <C-edge at target>".
std::string piece_signature(const Slice& slice, const ContactPiece& piece);

/// Whether the placement (x, y) at orientation t is in CB(φ): the interiors
/// of A placed there and of some B_k overlap (exact; a contact placement,
/// touching only, is not in CB). Throws std::invalid_argument on an invalid task.
bool placement_overlaps(const fast::Task& task, const HalfAngle& t, const Point& position);

/// Whether the closed polygons P and Q (simple, counter-clockwise, exact)
/// have intersecting interiors: the exact predicate behind every
/// classification of the slice, exposed for tests. Points are given as exact
/// rationals.
bool interiors_overlap(const std::vector<Point>& p, const std::vector<Point>& q);

}  // namespace gur::exact
