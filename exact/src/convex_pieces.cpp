// The convex partition of a simple polygon (CGAL::optimal_convex_partition_2)
// and exact predicates on polygons with double vertices.
#include "gur/exact/convex_pieces.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <list>
#include <map>
#include <utility>

#include "slice_kernel.hpp"

namespace gur::exact {

namespace {

using slice_detail::Q;

// Predicates only: the partition never constructs a point, so the inexact
// constructions of Epick are never used and every piece vertex is an input
// vertex.
using PK = CGAL::Exact_predicates_inexact_constructions_kernel;
using Traits = CGAL::Partition_traits_2<PK>;
using PPoint = Traits::Point_2;
using PPolygon = Traits::Polygon_2;

struct Q2 {
  Q x;
  Q y;
};

Q2 q2(fast::Vec2 v) { return {Q(v.x), Q(v.y)}; }
Q cross(const Q2& o, const Q2& a, const Q2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

Q twice_area(const std::vector<fast::Vec2>& p) {
  Q s(0);
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Q2 a = q2(p[i]);
    const Q2 b = q2(p[(i + 1) % n]);
    s += a.x * b.y - a.y * b.x;
  }
  return s;
}

std::string at_vertex(std::size_t i, fast::Vec2 v) {
  return "vertex " + std::to_string(i) + " (" + std::to_string(v.x) + ", " + std::to_string(v.y) +
         ")";
}

}  // namespace

const char* to_string(PartitionStatus s) noexcept {
  switch (s) {
    case PartitionStatus::ok:
      return "ok";
    case PartitionStatus::too_few_vertices:
      return "too_few_vertices";
    case PartitionStatus::not_finite:
      return "not_finite";
    case PartitionStatus::not_simple:
      return "not_simple";
    case PartitionStatus::not_ccw:
      return "not_ccw";
  }
  return "unknown";
}

Rational exact_area(const std::vector<fast::Vec2>& polygon) {
  return slice_detail::from_q(twice_area(polygon) / Q(2));
}

bool is_convex(const std::vector<fast::Vec2>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Q2 a = q2(polygon[i]);
    const Q2 b = q2(polygon[(i + 1) % n]);
    const Q2 c = q2(polygon[(i + 2) % n]);
    const Q turn = cross(a, b, c);
    if (turn < Q(0)) return false;
    // A straight vertex must go on, not back (a spike).
    if (turn == Q(0) && (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y) <= Q(0)) return false;
  }
  // Left turns everywhere and a positive area: convex unless it winds more
  // than once, which the sum of the exterior angles would show; with all
  // turns ≥ 0 a polygon that winds twice has its edge directions wrap past
  // 2π. Check that directions turn through less than a full turn: the number
  // of edges whose direction crosses the +x direction (upward) is one.
  if (twice_area(polygon) <= Q(0)) return false;
  int crossings = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const fast::Vec2 a = polygon[i];
    const fast::Vec2 b = polygon[(i + 1) % n];
    const fast::Vec2 c = polygon[(i + 2) % n];
    const Q dy1 = Q(b.y) - Q(a.y);
    const Q dy2 = Q(c.y) - Q(b.y);
    // The direction passes from below the x axis (dy < 0) to dy ≥ 0 (turning
    // left through angle 0): count it.
    if (dy1 < Q(0) && dy2 >= Q(0)) ++crossings;
  }
  return crossings <= 1;
}

ConvexPartition convex_pieces(const std::vector<fast::Vec2>& polygon) {
  ConvexPartition out;
  const std::size_t n = polygon.size();
  if (n < 3) {
    out.status = PartitionStatus::too_few_vertices;
    out.message = "a polygon needs at least 3 vertices, got " + std::to_string(n);
    return out;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(polygon[i].x) || !std::isfinite(polygon[i].y)) {
      out.status = PartitionStatus::not_finite;
      out.message = "vertex " + std::to_string(i) + " is not finite";
      return out;
    }
  }
  std::map<std::pair<double, double>, std::uint32_t> index;
  for (std::size_t i = 0; i < n; ++i) {
    const auto [it, fresh] =
        index.emplace(std::pair{polygon[i].x, polygon[i].y}, static_cast<std::uint32_t>(i));
    if (!fresh) {
      out.status = PartitionStatus::not_simple;
      out.message = at_vertex(i, polygon[i]) + " repeats vertex " + std::to_string(it->second);
      return out;
    }
  }
  PPolygon poly;
  for (const auto& v : polygon) poly.push_back(PPoint(v.x, v.y));
  if (!poly.is_simple()) {
    out.status = PartitionStatus::not_simple;
    out.message = "the polygon is not simple (two edges touch or cross)";
    return out;
  }
  if (twice_area(polygon) <= Q(0)) {
    out.status = PartitionStatus::not_ccw;
    out.message = "the polygon is clockwise (its signed area is not positive)";
    return out;
  }
  std::list<PPolygon> parts;
  if (is_convex(polygon)) {
    parts.push_back(poly);
  } else {
    CGAL::optimal_convex_partition_2(poly.vertices_begin(), poly.vertices_end(),
                                     std::back_inserter(parts), Traits());
  }
  for (const auto& part : parts) {
    ConvexPiece piece;
    for (auto v = part.vertices_begin(); v != part.vertices_end(); ++v) {
      const auto it = index.find({v->x(), v->y()});
      // Every piece vertex is an input vertex (no constructions).
      if (it == index.end()) {
        out.status = PartitionStatus::not_simple;
        out.message = "internal: a piece vertex is not an input vertex";
        out.pieces.clear();
        return out;
      }
      piece.vertices.push_back(polygon[it->second]);
      piece.indices.push_back(it->second);
    }
    if (twice_area(piece.vertices) < Q(0)) {
      std::reverse(piece.vertices.begin(), piece.vertices.end());
      std::reverse(piece.indices.begin(), piece.indices.end());
    }
    out.pieces.push_back(std::move(piece));
  }
  return out;
}

std::optional<Rectangle> as_rectangle(const std::vector<fast::Vec2>& p) {
  if (p.size() != 4) return std::nullopt;
  for (const auto& v : p) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) return std::nullopt;
  }
  Q2 e[4];
  for (std::size_t i = 0; i < 4; ++i) {
    const Q2 a = q2(p[i]);
    const Q2 b = q2(p[(i + 1) % 4]);
    e[i] = {b.x - a.x, b.y - a.y};
    if (e[i].x == Q(0) && e[i].y == Q(0)) return std::nullopt;
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const Q2& a = e[i];
    const Q2& b = e[(i + 1) % 4];
    if (a.x * b.x + a.y * b.y != Q(0)) return std::nullopt;  // not perpendicular
    if (a.x * b.y - a.y * b.x <= Q(0)) return std::nullopt;  // not a left turn
  }
  Rectangle r;
  const Q2 v0 = q2(p[0]);
  const Q2 v2 = q2(p[2]);
  r.center = {CGAL::to_double((v0.x + v2.x) / Q(2)), CGAL::to_double((v0.y + v2.y) / Q(2))};
  const double lu = std::sqrt(CGAL::to_double(e[0].x * e[0].x + e[0].y * e[0].y));
  const double lv = std::sqrt(CGAL::to_double(e[1].x * e[1].x + e[1].y * e[1].y));
  r.half_u = 0.5 * lu;
  r.half_v = 0.5 * lv;
  r.axis_aligned = e[0].x == Q(0) || e[0].y == Q(0);
  if (e[0].y == Q(0)) {
    r.cos_theta = e[0].x > Q(0) ? 1.0 : -1.0;
    r.sin_theta = 0.0;
  } else if (e[0].x == Q(0)) {
    r.cos_theta = 0.0;
    r.sin_theta = e[0].y > Q(0) ? 1.0 : -1.0;
  } else {
    const double ux = CGAL::to_double(e[0].x);
    const double uy = CGAL::to_double(e[0].y);
    const double h = std::hypot(ux, uy);
    r.cos_theta = ux / h;
    r.sin_theta = uy / h;
  }
  return r;
}

bool is_axis_aligned_rectangle(const std::vector<fast::Vec2>& polygon) {
  const auto r = as_rectangle(polygon);
  return r && r->axis_aligned;
}

}  // namespace gur::exact
