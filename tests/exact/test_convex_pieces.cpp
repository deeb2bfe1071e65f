// The convex partition of a simple polygon (gur::exact::convex_pieces) and
// the exact rectangle predicate.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <set>
#include <vector>

#include "gur/exact/convex_pieces.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/task.hpp"

using namespace gur;
using exact::PartitionStatus;
using fast::Vec2;

namespace {

// Sum of rationals p/q given as exact::Rational, compared exactly through a
// common polygon: the pieces' areas must add up to the polygon's. Rational
// has no arithmetic, so compare area(polygon) with the area of the pieces
// listed as one polygon sequence each: Σ area(piece) is computed by
// exact_area on the concatenated triangle fans' signed sum.
exact::Rational sum_of_areas(const std::vector<exact::ConvexPiece>& pieces) {
  // The signed area of a closed chain is additive over chains joined through
  // the origin: area(P) = ½ Σ cross(v_i, v_{i+1}); the concatenation of the
  // pieces, each closed by returning to (0, 0), has area Σ area(piece).
  std::vector<Vec2> chain;
  for (const auto& p : pieces) {
    chain.push_back({0.0, 0.0});
    for (const auto& v : p.vertices) chain.push_back(v);
    chain.push_back(p.vertices.front());
  }
  chain.push_back({0.0, 0.0});
  return exact::exact_area(chain);
}

void check_partition(const std::vector<Vec2>& polygon, const exact::ConvexPartition& part) {
  REQUIRE(part.status == PartitionStatus::ok);
  REQUIRE(!part.pieces.empty());
  for (const auto& piece : part.pieces) {
    CHECK(exact::is_convex(piece.vertices));
    REQUIRE(piece.vertices.size() == piece.indices.size());
    for (std::size_t i = 0; i < piece.vertices.size(); ++i) {
      // Every piece vertex is the input vertex, bit for bit.
      CHECK(piece.vertices[i] == polygon[piece.indices[i]]);
    }
  }
  CHECK(sum_of_areas(part.pieces) == exact::exact_area(polygon));
}

}  // namespace

TEST_CASE("convex pieces: the default task's static polygon is three quadrilaterals",
          "[exact][pieces]") {
  const fast::Task task = fast::default_task();  // = examples/peg-in-hole.json
  const auto& hole = task.statics[0].vertices;
  const auto part = exact::convex_pieces(hole);
  check_partition(hole, part);
  // 60·20 − 10.4·15 = 1044, up to 5.2 not being a double: the area is that
  // of the doubles, exactly.
  CHECK(exact::exact_area(hole).value == Approx(1044.0).epsilon(1e-15));
  // Pieces have input vertices only, and the U has no vertex where a
  // rectangle would need one: CGAL's optimum is three quadrilaterals cut
  // along the diagonals from the hole's bottom corners to the outer bottom
  // corners: the right wall (1 2 3 4), the floor, a trapezoid (0 1 4 5),
  // the left wall (0 5 6 7). None is a rectangle.
  std::set<std::set<std::uint32_t>> got;
  for (const auto& p : part.pieces) {
    CHECK(p.vertices.size() == 4);
    CHECK(!exact::as_rectangle(p.vertices));
    got.insert(std::set<std::uint32_t>(p.indices.begin(), p.indices.end()));
  }
  const std::set<std::set<std::uint32_t>> expected{{1, 2, 3, 4}, {0, 1, 4, 5}, {0, 5, 6, 7}};
  CHECK(got == expected);
}

TEST_CASE("convex pieces: a convex polygon is one piece, and the peg is a rectangle",
          "[exact][pieces]") {
  const fast::Task task = fast::default_task();
  const auto& peg = task.moving.vertices;
  const auto part = exact::convex_pieces(peg);
  check_partition(peg, part);
  REQUIRE(part.pieces.size() == 1);
  const auto r = exact::as_rectangle(peg);
  REQUIRE(r);
  CHECK(r->axis_aligned);
  CHECK(r->center == Vec2{0.0, 20.0});
  CHECK(r->half_u == 5.0);
  CHECK(r->half_v == 20.0);
  CHECK(r->cos_theta == 1.0);
  CHECK(r->sin_theta == 0.0);
}

TEST_CASE("convex pieces: rectangles in general, and what is not one", "[exact][pieces]") {
  // A rotated rectangle with exact perpendicular edges: (3,4) and (−4,3).
  const std::vector<Vec2> rot{{0, 0}, {3, 4}, {-1, 7}, {-4, 3}};
  const auto r = exact::as_rectangle(rot);
  REQUIRE(r);
  CHECK(!r->axis_aligned);
  CHECK(r->half_u == 2.5);
  CHECK(r->half_v == 2.5);
  CHECK(r->cos_theta == Approx(0.6).margin(1e-15));
  CHECK(r->sin_theta == Approx(0.8).margin(1e-15));
  CHECK(r->center == Vec2{-0.5, 3.5});
  // Off by one ulp: not a rectangle (decided exactly).
  std::vector<Vec2> off = fast::default_task().moving.vertices;
  off[2].x = std::nextafter(off[2].x, 10.0);
  CHECK(!exact::as_rectangle(off));
  CHECK(!exact::as_rectangle({{0, 0}, {1, 0}, {1, 1}}));
  // Clockwise rectangle: not (the pieces are counter-clockwise).
  CHECK(!exact::as_rectangle({{0, 0}, {0, 1}, {1, 1}, {1, 0}}));
}

TEST_CASE("convex pieces: bad polygons are refused with a typed status", "[exact][pieces]") {
  CHECK(exact::convex_pieces({{0, 0}, {1, 0}}).status == PartitionStatus::too_few_vertices);
  CHECK(exact::convex_pieces({{0, 0}, {1, 0}, {0, std::nan("")}}).status ==
        PartitionStatus::not_finite);
  // A bow tie.
  CHECK(exact::convex_pieces({{0, 0}, {1, 1}, {1, 0}, {0, 1}}).status ==
        PartitionStatus::not_simple);
  // A repeated vertex.
  CHECK(exact::convex_pieces({{0, 0}, {1, 0}, {1, 1}, {1, 0}}).status ==
        PartitionStatus::not_simple);
  // Clockwise.
  const auto cw = exact::convex_pieces({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  CHECK(cw.status == PartitionStatus::not_ccw);
  CHECK(!cw.message.empty());
}

TEST_CASE("convex pieces: actual geometries of the default task partition exactly",
          "[exact][pieces]") {
  const fast::Task nominal = fast::default_task();
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto actual = fast::draw_actual_task(nominal, seed);
    const auto& hole = actual.task.statics[0].vertices;
    const auto part = exact::convex_pieces(hole);
    INFO("seed " << seed);
    check_partition(hole, part);
    CHECK(part.pieces.size() == 3);
    for (const auto& p : part.pieces) CHECK(!exact::is_axis_aligned_rectangle(p.vertices));
    const auto peg = exact::convex_pieces(actual.task.moving.vertices);
    check_partition(actual.task.moving.vertices, peg);
  }
}

TEST_CASE("convex pieces: a comb partitions into convex pieces of equal total area",
          "[exact][pieces]") {
  // A comb with 5 teeth, slightly jittered so that no three vertices are
  // collinear by accident.
  std::mt19937_64 rng(7);
  auto jitter = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53 * 0.01; };
  std::vector<Vec2> comb{{0, 0}, {21, 0}};
  for (int i = 5; i-- > 0;) {
    const double x = 4.0 * i;
    comb.push_back({x + 3 + jitter(), 10 + jitter()});
    comb.push_back({x + 1 + jitter(), 10 + jitter()});
    comb.push_back({x + 1 + jitter(), 2 + jitter()});
    if (i > 0) comb.push_back({x - 1 + jitter(), 2 + jitter()});
  }
  comb.push_back({0, 2});
  comb.erase(comb.begin() + 2);  // the first tooth starts at x = 19 … 21
  const auto part = exact::convex_pieces(comb);
  if (part.status == PartitionStatus::ok) {
    check_partition(comb, part);
    CHECK(part.pieces.size() >= 5);
  } else {
    // The hand-made comb must at least be simple.
    FAIL(part.message);
  }
}
