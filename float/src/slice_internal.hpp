// Shared internals of the float C-slice (float/src/slice*.cpp): the
// three-valued decisions, the bounded orientation test, and the structural
// identity of a vertex's abscissa used by the vertical decomposition.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "gur/fast/bounds.hpp"
#include "gur/fast/slice.hpp"

namespace gur::fast::slice_detail {

inline constexpr double u = kUnitRoundoff;

// Every bound below is computed in floating point itself; multiplying it by
// kSafety (1 + 2⁻⁴⁰) absorbs the rounding of its own evaluation, which is a
// few u relative.
inline constexpr double kSafety = 1.0 + 0x1p-40;

enum class Tri : unsigned char { no, yes, maybe };

// The orientation det[b − a, c − a] of three computed points, each
// coordinate within E of the exact point's.
//   Rounding of the evaluation on the float inputs (Shewchuk 1997,
//   ccwerrboundA): (3u + 16u²)(|dx1·dy2| + |dy1·dx2|).
//   Perturbation of the inputs: every difference moves by at most 2E, so the
//   determinant moves by at most 2E(|dx1| + |dy1| + |dx2| + |dy2|) + 8E².
struct Orient {
  double value = 0.0;
  double bound = 0.0;
  bool certain() const { return std::fabs(value) > bound; }
  int sign() const { return value > 0 ? 1 : (value < 0 ? -1 : 0); }
};

inline Orient orient(Vec2 a, Vec2 b, Vec2 c, double E) {
  const double dx1 = b.x - a.x, dy1 = b.y - a.y, dx2 = c.x - a.x, dy2 = c.y - a.y;
  const double det = dx1 * dy2 - dy1 * dx2;
  const double perm = std::fabs(dx1 * dy2) + std::fabs(dy1 * dx2);
  const double sum = std::fabs(dx1) + std::fabs(dy1) + std::fabs(dx2) + std::fabs(dy2);
  const double bound = kSafety * ((3 * u + 16 * u * u) * perm + 2 * E * sum + 8 * E * E);
  return {det, bound};
}

// Whether the exact a' < b' for reals a', b' within ea of a and eb of b:
// b − a > ea + eb, with the rounding of the subtraction (relative u) and of
// the sum absorbed by kSafety and the u·(|a| + |b|) term.
inline bool certainly_less(double a, double ea, double b, double eb) {
  return b - a > kSafety * (ea + eb + u * (std::fabs(a) + std::fabs(b)));
}

// The structural identity of a vertex's abscissa. A vertex at the end
// b_j − R a_i of a candidate, or on an exactly vertical type-B candidate
// (vertex i of A against a vertical edge of B, b_j.x == b_{j+1}.x), has
// x = b.x − (R a_i).x computed by the same double operations for every
// vertex with the same (a_vertex, bx), whose exact abscissae are then equal
// too. Vertices without such a key (crossings of two non-vertical
// candidates) have a key of their own.
struct XKey {
  bool structural = false;
  std::uint32_t a_vertex = 0;
  double bx = 0.0;
  std::uint32_t id = 0;  ///< the vertex itself when !structural

  friend bool operator==(const XKey& p, const XKey& q) {
    if (p.structural != q.structural) return false;
    return p.structural ? (p.a_vertex == q.a_vertex && p.bx == q.bx) : p.id == q.id;
  }
};

// The vertical decomposition of the free interior from the slice's pieces
// and vertices (float/src/slice_cells.cpp): fills walls, cells,
// free_adjacency, contact_adjacency and the component counts, and adds its
// uncertain decisions to the slice's counters. With `cells` false, only
// G_contact (contact_adjacency, contact_components).
void decompose_free(Slice& s, const std::vector<XKey>& keys, bool cells);

}  // namespace gur::fast::slice_detail
