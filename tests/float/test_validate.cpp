// validate(): one test per class of finding (path, code and message), the
// degenerate-case decisions of docs/task-format.md, and properties checking
// the sweep and the overlap test against brute force.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <rapidcheck/catch.h>

#include "gur/fast/predicates.hpp"
#include "gur/fast/validate.hpp"
#include "task_gen.hpp"

using namespace gur::fast;
using Catch::Matchers::Contains;

namespace {

Polygon poly(std::vector<Vec2> v, double eps = 0.01, double eps_t = 0.0) {
  Polygon p;
  p.eps.assign(v.size(), eps);
  p.eps_t.assign(v.size(), eps_t);
  p.vertices = std::move(v);
  return p;
}

Polygon square(double x0, double y0, double side) {
  return poly({{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}});
}

Task task_with(Polygon moving, std::vector<Polygon> statics) {
  Task t;
  t.name = "t";
  t.moving = std::move(moving);
  t.statics = std::move(statics);
  return t;
}

Task task_moving(Polygon moving) { return task_with(std::move(moving), {square(0, 0, 1)}); }

std::vector<Diagnostic> with_code(const std::vector<Diagnostic>& ds, const std::string& code) {
  std::vector<Diagnostic> out;
  for (const Diagnostic& d : ds) {
    if (d.code == code) out.push_back(d);
  }
  return out;
}

// The one finding of `code`; fails the test when there is not exactly one.
Diagnostic only(const std::vector<Diagnostic>& ds, const std::string& code) {
  const auto found = with_code(ds, code);
  INFO("findings:");
  for (const Diagnostic& d : ds) INFO(d.code + " " + to_string(d));
  REQUIRE(found.size() == 1);
  return found[0];
}

std::vector<Diagnostic> check_moving(std::vector<Vec2> v) {
  return validate(task_moving(poly(std::move(v))));
}

// A regular n-gon of radius r, counter-clockwise.
std::vector<Vec2> circle(std::size_t n, double r) {
  std::vector<Vec2> v;
  v.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    v.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return v;
}

}  // namespace

TEST_CASE("validate: the default task has no findings", "[validate]") {
  CHECK(validate(default_task()).empty());
}

TEST_CASE("validate: to_string prefixes the path and marks warnings", "[validate]") {
  CHECK(to_string({Severity::error, "moving.eps", "negative_eps", "is negative"}) ==
        "moving.eps: is negative");
  CHECK(to_string({Severity::warning, "static[0].vertices[2]", "collinear_vertex", "x"}) ==
        "warning: static[0].vertices[2]: x");
  CHECK(to_string({Severity::error, "", "syntax", "line 3, column 7: syntax error"}) ==
        "line 3, column 7: syntax error");
}

TEST_CASE("validate: too_few_vertices", "[validate]") {
  const auto d = only(check_moving({{0, 0}, {1, 0}}), "too_few_vertices");
  CHECK(d.path == "moving.vertices");
  CHECK(d.message == "a polygon needs at least 3 vertices, got 2");
}

TEST_CASE("validate: non_finite coordinates and radii", "[validate]") {
  Polygon p = poly({{0, 0}, {NAN, 0}, {0, 1}});
  p.eps[2] = INFINITY;
  p.eps[0] = 0.5;  // not uniform: per-vertex paths
  const auto ds = validate(task_moving(p));
  const auto nf = with_code(ds, "non_finite");
  REQUIRE(nf.size() == 2);
  CHECK(nf[0].path == "moving.vertices[1]");
  CHECK_THAT(nf[0].message, Contains("vertex 1") && Contains("not finite"));
  CHECK(nf[1].path == "moving.eps[2]");
  CHECK(nf[1].message == "eps[2] is not finite (inf)");
}

TEST_CASE("validate: magnitude_too_large above 2^1020, accepted up to it", "[validate][scale]") {
  Polygon p = poly({{0, 0}, {2e307, 0}, {0, 1e300}});
  p.eps[2] = 0x1p1021;
  p.eps[0] = 0.5;  // not uniform: per-vertex paths
  const auto ds = validate(task_moving(p));
  const auto big = with_code(ds, "magnitude_too_large");
  REQUIRE(big.size() == 2);
  CHECK(big[0].path == "moving.vertices[1]");
  CHECK_THAT(big[0].message,
             Contains("vertex 1") && Contains("exceeds 2^1020") && Contains("rescale"));
  CHECK(big[1].path == "moving.eps[2]");
  // At the limit, and far below 1: valid.
  for (const double f : {kMaxTaskMagnitude, 1e-300}) {
    Polygon q = poly({{0, 0}, {f, 0}, {0, f}});
    q.eps.assign(3, f / 100);
    q.eps_t.assign(3, 0.0);
    CHECK(with_code(validate(task_moving(q)), "magnitude_too_large").empty());
  }
}

TEST_CASE("validate: wrong_length when eps does not have one entry per vertex", "[validate]") {
  Polygon p = square(0, 0, 1);
  p.eps.pop_back();
  const auto d = only(validate(task_moving(p)), "wrong_length");
  CHECK(d.path == "moving.eps");
  CHECK(d.message == "has 3 entries, expected 4 (one per vertex)");
}

TEST_CASE("validate: duplicate_vertex for repeated consecutive vertices", "[validate]") {
  const auto d = only(check_moving({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), "duplicate_vertex");
  CHECK(d.path == "moving.vertices[2]");
  CHECK(d.message == "vertex 2 repeats vertex 1 (1, 0); remove it");
}

TEST_CASE("validate: duplicate_vertex when the last vertex repeats the first", "[validate]") {
  const auto d = only(check_moving({{0, 0}, {1, 0}, {0, 1}, {0, 0}}), "duplicate_vertex");
  CHECK(d.path == "moving.vertices[3]");
  CHECK_THAT(d.message, Contains("repeats the first (0, 0)") && Contains("do not close"));
  // -0.0 and 0.0 are the same point.
  CHECK(with_code(check_moving({{0, 0}, {1, 0}, {0, 1}, {-0.0, 0}}), "duplicate_vertex").size() ==
        1);
}

TEST_CASE("validate: self_intersection names the crossing edges and the point", "[validate]") {
  const auto d = only(check_moving({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), "self_intersection");
  CHECK(d.path == "moving.vertices");
  CHECK(d.message ==
        "the polygon is not simple: edge 0 (vertex 0 -> vertex 1) and edge 2 (vertex 2 -> vertex "
        "3) cross at about (1, 1)");
  // No orientation verdict on a polygon that is not simple.
  CHECK(with_code(check_moving({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), "clockwise").empty());
}

TEST_CASE("validate: a vertex on a non-adjacent edge is not simple (touching)", "[validate]") {
  // Vertex 3 (1, 0) lies on edge 0 from (0, 0) to (2, 0).
  const auto d = only(check_moving({{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}), "self_intersection");
  CHECK(d.path == "moving.vertices");
  CHECK(d.message ==
        "the polygon is not simple: vertex 3 (1, 0) lies on edge 0 (vertex 0 -> vertex 1)");
}

TEST_CASE("validate: two non-adjacent vertices at one point are not simple", "[validate]") {
  // A figure eight through (1, 1): vertices 1 and 4 coincide.
  const auto d =
      only(check_moving({{0, 0}, {1, 1}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}), "self_intersection");
  CHECK(d.message ==
        "the polygon is not simple: vertex 4 coincides with vertex 1 at (1, 1) (the boundary "
        "touches itself there)");
}

TEST_CASE("validate: a spike folding back along its neighbour is not simple", "[validate]") {
  // Edge 1 runs (2, 0) -> (3, 0), edge 2 back to (2.5, 0), which lies on
  // edge 1: the sweep meets that contact first.
  const auto d =
      only(check_moving({{0, 0}, {2, 0}, {3, 0}, {2.5, 0}, {1, 1}}), "self_intersection");
  CHECK(d.message ==
        "the polygon is not simple: vertex 3 (2.5, 0) lies on edge 1 (vertex 1 -> vertex 2)");
  // In a triangle every pair of edges is consecutive: a flat triangle is
  // caught as a fold.
  const auto t = only(check_moving({{0, 0}, {2, 0}, {1, 0}}), "self_intersection");
  CHECK_THAT(t.message, Contains("folds back on itself at vertex") && Contains("(a spike)"));
}

TEST_CASE("validate: collinear overlapping non-adjacent edges are not simple", "[validate]") {
  // Edges 0 and 4 both lie on y = 0 and overlap between x = 1 and x = 2.
  const std::vector<Vec2> v{{0, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 0}, {1, 0}, {1, -1}, {0, -1}};
  const auto ds = check_moving(v);
  const auto d = only(ds, "self_intersection");
  CHECK(d.path == "moving.vertices");
  CHECK_FALSE(gur::testing::simple_by_all_pairs(v));
}

TEST_CASE("validate: clockwise order is an error that says to reverse it", "[validate]") {
  const auto d = only(check_moving({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), "clockwise");
  CHECK(d.path == "moving.vertices");
  CHECK_THAT(d.message, Contains("clockwise order") && Contains("reverse the order"));
}

TEST_CASE("validate: a straight-angle vertex is a collinear_vertex warning", "[validate]") {
  const auto ds = check_moving({{0, 0}, {1, 0}, {2, 0}, {2, 2}});
  REQUIRE_FALSE(has_errors(ds));
  const auto d = only(ds, "collinear_vertex");
  CHECK(d.severity == Severity::warning);
  CHECK(d.path == "moving.vertices[1]");
  CHECK_THAT(d.message, Contains("vertex 1 (1, 0)") && Contains("straight angle") &&
                            Contains("edges 0 and 1"));
}

TEST_CASE("validate: an edge not longer than 2 eps is an orientation_unbounded warning",
          "[validate]") {
  Polygon p = poly({{0, 0}, {0.1, 0}, {0, 1}}, 0.05);
  const auto ds = validate(task_moving(p));
  REQUIRE_FALSE(has_errors(ds));
  const auto d = only(ds, "orientation_unbounded");
  CHECK(d.severity == Severity::warning);
  CHECK(d.path == "moving.vertices[0]");
  CHECK_THAT(d.message, Contains("edge 0 (vertex 0 -> vertex 1) has length 0.1") &&
                            Contains("not longer than 2·eps = 0.1") && Contains("--strict"));
  // The edge uses the larger radius of its endpoints: 0.1 <= 2·0.06.
  p.eps = {0.01, 0.06, 0.01};
  const auto d2 = only(validate(task_moving(p)), "orientation_unbounded");
  CHECK(d2.path == "moving.vertices[0]");
  CHECK_THAT(d2.message, Contains("not longer than 2·eps = 0.12"));
}

TEST_CASE("validate: negative eps and eps_t, one number or per vertex", "[validate]") {
  SECTION("one number: the path is moving.eps") {
    const auto ds = validate(task_moving(poly({{0, 0}, {1, 0}, {0, 1}}, -0.5)));
    const auto d = only(ds, "negative_eps");
    CHECK(d.path == "moving.eps");
    CHECK(d.message == "eps = -0.5 is negative; an uncertainty radius must be >= 0");
  }
  SECTION("per vertex: the path names the entry") {
    Polygon p = poly({{0, 0}, {1, 0}, {0, 1}}, 0.01, 0.0);
    p.eps_t = {0.0, -0.001, 0.0};
    const auto d = only(validate(task_moving(p)), "negative_eps_t");
    CHECK(d.path == "moving.eps_t[1]");
    CHECK(d.message == "eps_t[1] = -0.001 is negative; a manufacturing tolerance must be >= 0");
  }
}

TEST_CASE("validate: eps_t_exceeds_eps", "[validate]") {
  SECTION("both one number") {
    const auto d = only(validate(task_moving(poly({{0, 0}, {1, 0}, {0, 1}}, 0.01, 0.02))),
                        "eps_t_exceeds_eps");
    CHECK(d.path == "moving.eps_t");
    CHECK(d.message ==
          "eps_t = 0.02 exceeds eps = 0.01 (a manufacturing tolerance cannot exceed the "
          "uncertainty radius)");
  }
  SECTION("per vertex") {
    Polygon p = poly({{0, 0}, {1, 0}, {0, 1}}, 0.01, 0.0);
    p.eps = {0.01, 0.02, 0.03};
    p.eps_t = {0.0, 0.025, 0.0};
    const auto d =
        only(validate(task_with(square(5, 5, 1), {square(0, 0, 1), p})), "eps_t_exceeds_eps");
    CHECK(d.path == "static[1].eps_t[1]");
    CHECK_THAT(d.message, Contains("eps_t[1] = 0.025 exceeds eps[1] = 0.02"));
  }
}

TEST_CASE("validate: no_static_objects", "[validate]") {
  const auto d = only(validate(task_with(square(0, 0, 1), {})), "no_static_objects");
  CHECK(d.path == "static");
}

TEST_CASE("validate: too_many_vertices is refused before any other check", "[validate]") {
  Task t = task_moving(poly(circle(60'000, 1.0)));
  t.statics.push_back(poly(circle(40'001, 1.0)));  // 100 005 in all
  const auto ds = validate(t);
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].code == "too_many_vertices");
  CHECK(ds[0].path == "static[1].vertices");
  CHECK_THAT(ds[0].message, Contains("more than 100000 vertices"));
}

TEST_CASE("validate: predicate_uncertain when the exact predicate cannot decide", "[validate]") {
  // Three nearly collinear points whose magnitudes are 2^600 apart: outside
  // orient2d_exact's range, so neither a verdict nor a guess.
  // (1e-200, 1e-200), (1, 1), (2, 2) are collinear: the float stage cannot
  // decide and the exact stage refuses the magnitudes.
  const auto d =
      only(check_moving({{1e-200, 1e-200}, {1, 1}, {2, 2}, {0, 3}}), "predicate_uncertain");
  CHECK(d.path.rfind("moving.vertices", 0) == 0);
  CHECK_THAT(d.message, Contains("cannot decide exactly") && Contains("exact predicates"));
}

TEST_CASE("validate: findings come in document order", "[validate]") {
  Task t = task_with(poly({{0, 0}, {0, 1}, {1, 0}}, -1.0), {poly({{0, 0}, {1, 0}})});
  const auto ds = validate(t);
  REQUIRE(ds.size() == 4);
  CHECK(ds[0].code == "clockwise");
  CHECK(ds[0].path == "moving.vertices");
  CHECK(ds[1].path == "moving.eps");
  CHECK(ds[2].path == "moving.eps_t");  // eps_t = 0 > eps = -1
  CHECK(ds[3].path == "static[0].vertices");
  CHECK(path_before("moving", "moving.vertices"));
  CHECK(path_before("moving.vertices[2]", "moving.vertices[10]"));
  CHECK(path_before("moving.vertices[9]", "moving.eps"));
  CHECK(path_before("moving.eps", "moving.eps_t"));
  CHECK(path_before("format", "name"));
  CHECK(path_before("static[1]", "static[1].vertices[0][1]"));
  CHECK_FALSE(path_before("static[1]", "static[0].eps"));
  CHECK(path_before("static", "zzz"));
}

// --- static objects ---------------------------------------------------------

TEST_CASE("validate: objects_overlap when edges of two static objects cross", "[validate]") {
  const auto d = only(validate(task_with(square(0, 0, 1), {square(0, 0, 2), square(1, 1, 2)})),
                      "objects_overlap");
  CHECK(d.path == "static[1]");
  CHECK_THAT(d.message,
             Contains("overlaps static[0]") && Contains("crosses edge") && Contains("at about"));
}

TEST_CASE("validate: objects_overlap when one static object lies inside another", "[validate]") {
  const auto d = only(validate(task_with(square(0, 0, 1), {square(0, 0, 10), square(2, 2, 1)})),
                      "objects_overlap");
  CHECK(d.path == "static[1]");
  CHECK_THAT(d.message, Contains("it lies inside static[0]"));
  const auto e = only(validate(task_with(square(0, 0, 1), {square(2, 2, 1), square(0, 0, 10)})),
                      "objects_overlap");
  CHECK_THAT(e.message, Contains("static[0] lies inside it"));
}

TEST_CASE("validate: equal static objects overlap", "[validate]") {
  const auto d = only(validate(task_with(square(0, 0, 1), {square(0, 0, 1), square(0, 0, 1)})),
                      "objects_overlap");
  CHECK_THAT(d.message, Contains("where their boundaries touch"));
}

TEST_CASE("validate: a vertex poking through an edge of another object overlaps", "[validate]") {
  // A triangle whose apex (1, 0.5) pokes up through the square's bottom edge.
  const Polygon tri = poly({{0, -1}, {2, -1}, {1, 0.5}});
  const auto d =
      only(validate(task_with(square(9, 9, 1), {square(0, 0, 2), tri})), "objects_overlap");
  CHECK(d.path == "static[1]");
  // A diamond whose side vertices are the square's bottom corners and whose
  // top half lies inside it: the boundaries touch only at those corners, and
  // the interiors meet through the wedges there.
  const Polygon diamond = poly({{1, -1}, {2, 0}, {1, 1}, {0, 0}});
  CHECK(
      with_code(validate(task_with(square(9, 9, 1), {square(0, 0, 2), diamond})), "objects_overlap")
          .size() == 1);
}

TEST_CASE("validate: static objects may touch along their boundaries", "[validate]") {
  SECTION("sharing an edge") {
    CHECK(validate(task_with(square(9, 9, 1), {square(0, 0, 1), square(1, 0, 1)})).empty());
  }
  SECTION("sharing part of an edge") {
    CHECK(validate(task_with(square(9, 9, 1), {square(0, 0, 2), square(2, 1, 2)})).empty());
  }
  SECTION("sharing a corner") {
    CHECK(validate(task_with(square(9, 9, 1), {square(0, 0, 1), square(1, 1, 1)})).empty());
  }
  SECTION("a vertex on the other's edge, from outside") {
    CHECK(validate(task_with(square(9, 9, 1), {square(0, 0, 2), poly({{1, 2}, {2, 3}, {0, 3}})}))
              .empty());
  }
  SECTION("a block resting in a U-shaped hole, touching its floor and walls") {
    const Polygon u = poly({{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {1, 1}, {1, 3}, {0, 3}});
    CHECK(validate(task_with(square(9, 9, 1), {u, square(1, 1, 3)})).empty());
    // One unit wider, it overlaps the walls.
    CHECK(with_code(
              validate(task_with(square(9, 9, 1), {u, poly({{1, 1}, {4.5, 1}, {4.5, 2}, {1, 2}})})),
              "objects_overlap")
              .size() == 1);
  }
}

TEST_CASE("validate: a 100 000-vertex polygon validates, and a crossing in it is found",
          "[validate]") {
  // A jagged star: many edges share every vertical line, the hard case for a
  // sweep that would test all pairs of x-overlapping edges.
  const std::size_t n = kMaxTotalVertices - 8;
  std::vector<Vec2> v;
  v.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    const double r = (i % 2 == 0) ? 1.0 : 0.5 + 0.4 * static_cast<double>(i % 7) / 7.0;
    v.push_back({r * std::cos(t), r * std::sin(t)});
  }
  Task t = task_moving(poly(v, 1e-9));
  const auto ds = validate(t);
  CHECK_FALSE(has_errors(ds));
  // Swap two neighbours on a convex circle: a bowtie between edges i-1 and i+1.
  std::vector<Vec2> c = circle(n, 1.0);
  std::swap(c[n / 2], c[n / 2 + 1]);
  const auto d = only(check_moving(c), "self_intersection");
  CHECK_THAT(d.message, Contains("edge " + std::to_string(n / 2 - 1) + " ") &&
                            Contains("edge " + std::to_string(n / 2 + 1) + " ") &&
                            Contains("cross"));
}

// --- properties -------------------------------------------------------------

namespace {

// A grid coordinate in [0, 5), uniform whatever RapidCheck's size.
rc::Gen<double> grid() {
  return rc::gen::resize(
      100, rc::gen::map(rc::gen::inRange(0, 5), [](int i) { return static_cast<double>(i); }));
}

// Random polygons on a 5×5 integer grid: full of collinear and touching
// cases. Consecutive repeats are removed.
rc::Gen<std::vector<Vec2>> grid_polygon() {
  return rc::gen::exec([] {
    const int n = *rc::gen::inRange(3, 9);
    std::vector<Vec2> v;
    for (int i = 0; i < n; ++i) {
      const Vec2 p{*grid(), *grid()};
      if (v.empty() || !(v.back() == p)) v.push_back(p);
    }
    while (v.size() > 1 && v.back() == v.front()) v.pop_back();
    return v;
  });
}

// Star polygons rounded to an integer grid: mostly simple, with collinear
// vertices, vertices on edges and spikes where the rounding merges or folds.
rc::Gen<std::vector<Vec2>> snapped_star() {
  return rc::gen::resize(100, rc::gen::exec([] {
                           const int n = *rc::gen::inRange(3, 17);
                           std::vector<Vec2> v;
                           for (int i = 0; i < n; ++i) {
                             const double t = 2.0 * std::numbers::pi *
                                              (i + 0.9 * *rc::gen::inRange(0, 100) / 100.0) / n;
                             const double r = *rc::gen::inRange(1, 6);
                             const Vec2 p{std::round(r * std::cos(t)), std::round(r * std::sin(t))};
                             if (v.empty() || !(v.back() == p)) v.push_back(p);
                           }
                           while (v.size() > 1 && v.back() == v.front()) v.pop_back();
                           return v;
                         }));
}

// Strictly convex hull, counter-clockwise (Andrew's monotone chain).
std::vector<Vec2> hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && orient2d(h[k - 2], h[k - 1], pts[i]) != Sign::positive) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && orient2d(h[k - 2], h[k - 1], pts[i]) != Sign::positive) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

// Separating-axis test for convex polygons: the interiors are disjoint iff
// some edge of one has every vertex of the other on its closed outer side.
bool convex_interiors_meet(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  auto separates = [](const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    for (std::size_t j = 0; j < a.size(); ++j) {
      const Vec2 s = a[j];
      const Vec2 e = a[(j + 1) % a.size()];
      if (std::all_of(b.begin(), b.end(),
                      [&](Vec2 x) { return orient2d(s, e, x) != Sign::positive; })) {
        return true;
      }
    }
    return false;
  };
  return !separates(p, q) && !separates(q, p);
}

}  // namespace

TEST_CASE("validate: properties", "[validate][property]") {
  rc::prop("the sweep finds a self-intersection exactly when some pair of edges meets", [] {
    const std::vector<Vec2> v = *rc::gen::oneOf(grid_polygon(), snapped_star());
    RC_PRE(v.size() >= 3);
    RC_CLASSIFY(gur::testing::simple_by_all_pairs(v), "simple");
    const auto ds = validate_polygon(poly(v), "moving", {});
    const bool reported = !with_code(ds, "self_intersection").empty();
    RC_ASSERT(reported == !gur::testing::simple_by_all_pairs(v));
    RC_ASSERT(with_code(ds, "predicate_uncertain").empty());
  });

  rc::prop("static objects overlap exactly when no edge separates them (convex objects)", [] {
    auto convex = [] {
      std::vector<Vec2> pts;
      const int n = *rc::gen::inRange(3, 8);
      for (int i = 0; i < n; ++i) {
        pts.push_back({*grid(), *grid()});
      }
      return hull(pts);
    };
    const std::vector<Vec2> p = convex();
    const std::vector<Vec2> q = convex();
    RC_PRE(p.size() >= 3 && q.size() >= 3);
    const std::vector<Polygon> statics{poly(p), poly(q)};
    const auto ds = validate_static_layout(statics);
    RC_ASSERT(ds.size() <= 1);
    RC_ASSERT((ds.size() == 1) == convex_interiors_meet(p, q));
    if (!ds.empty()) {
      RC_ASSERT(ds[0].code == std::string("objects_overlap"));
      RC_ASSERT(ds[0].path == std::string("static[1]"));
    }
  });

  rc::prop("reversing a valid polygon makes it clockwise and nothing else", [] {
    Polygon p = *gur::testing::star_polygon({0, 0}, 1.0, 3, 30);
    RC_ASSERT(!has_errors(validate_polygon(p, "moving", radii_form(p))));
    std::reverse(p.vertices.begin(), p.vertices.end());
    std::reverse(p.eps.begin(), p.eps.end());
    std::reverse(p.eps_t.begin(), p.eps_t.end());
    const auto ds = validate_polygon(p, "moving", radii_form(p));
    std::vector<Diagnostic> errors;
    for (const Diagnostic& d : ds) {
      if (d.severity == Severity::error) errors.push_back(d);
    }
    RC_ASSERT(errors.size() == 1U);
    RC_ASSERT(errors[0].code == std::string("clockwise"));
  });

  rc::prop("random valid tasks from task_gen.hpp have no errors", [] {
    const Task t = *gur::testing::valid_task();
    const auto ds = validate(t);
    for (const Diagnostic& d : ds) RC_LOG() << to_string(d) << "\n";
    RC_ASSERT(!has_errors(ds));
  });
}
