// The second opinion: the boundary of CB(φ) from the exact slice equals the
// boundary of CGAL's own Minkowski sums, by every strategy.
#include <catch2/catch.hpp>

#include "gur/exact/slice.hpp"
#include "gur/exact/slice_minkowski.hpp"
#include "gur/fast/task.hpp"

using namespace gur;
using exact::HalfAngle;
using exact::MinkowskiStrategy;

namespace {

fast::Polygon poly(std::vector<fast::Vec2> v) {
  fast::Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), 0.01);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

// A square ring with a slot of width 1 at the top: for a 2 × 2 A the cavity
// is a hole of CB.
fast::Polygon slotted_ring() {
  return poly({{0, 0},
               {10, 0},
               {10, 10},
               {5.5, 10},
               {5.5, 8},
               {8, 8},
               {8, 2},
               {2, 2},
               {2, 8},
               {4.5, 8},
               {4.5, 10},
               {0, 10}});
}

const exact::StrategyResult& result(const exact::MinkowskiCheck& c, MinkowskiStrategy s) {
  for (const auto& r : c.strategies) {
    if (r.strategy == s) return r;
  }
  FAIL("strategy not run");
  throw;
}

void require_agreement(const exact::MinkowskiCheck& c) {
  INFO(c.summary());
  for (const auto& r : c.strategies) {
    if (!r.applicable) continue;
    CHECK(r.agrees);
  }
}

}  // namespace

TEST_CASE("canonical boundaries merge collinear runs and keep gaps", "[minkowski]") {
  const auto pt = [](const char* x, const char* y) {
    return exact::Point{exact::parse_rational(x), exact::parse_rational(y)};
  };
  const auto c = exact::canonical_boundary({{pt("0", "0"), pt("1", "0")},
                                            {pt("2", "0"), pt("1", "0")},
                                            {pt("3", "0"), pt("4", "0")},
                                            {pt("0", "5"), pt("0", "1")}});
  REQUIRE(c.size() == 3);
  // [0, 2] and [3, 4] on y = 0 (line key (0, 1, 0)), then the vertical run
  // on x = 0 (line key (1, 0, 0)), from its lower end.
  CHECK(c[0] == exact::BoundarySegment{pt("0", "0"), pt("2", "0")});
  CHECK(c[1] == exact::BoundarySegment{pt("3", "0"), pt("4", "0")});
  CHECK(c[2] == exact::BoundarySegment{pt("0", "1"), pt("0", "5")});
}

TEST_CASE("peg-in-hole: the slice agrees with every CGAL strategy at 0, 0.05 and pi",
          "[minkowski][peg]") {
  const fast::Task task = fast::default_task();
  for (const HalfAngle& t : {HalfAngle::of("0"), HalfAngle::near(0.05, 1e-9), HalfAngle::of("1"),
                             HalfAngle::at_infinity()}) {
    INFO("t = " << t.str());
    const auto c = exact::check_minkowski(task, t);
    require_agreement(c);
    CHECK_FALSE(result(c, MinkowskiStrategy::convex_hull).applicable);
    CHECK(c.slice_holes == 0);
  }
}

TEST_CASE("convex-convex: slice, every strategy and the hull of vertex differences agree",
          "[minkowski][convex]") {
  fast::Task task;
  task.moving = poly({{0, 0}, {2, 0}, {1, 1}});
  task.statics.push_back(poly({{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
  for (const char* t : {"0", "1/3", "-2", "7/5"}) {
    INFO("t = " << t);
    const auto c = exact::check_minkowski(task, HalfAngle::of(t));
    require_agreement(c);
    CHECK(result(c, MinkowskiStrategy::convex_hull).applicable);
    CHECK(result(c, MinkowskiStrategy::convex_hull).agrees);
  }
}

TEST_CASE("a non-convex object whose C-obstacle has a hole", "[minkowski][holes]") {
  fast::Task task;
  task.moving = poly({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  task.statics.push_back(slotted_ring());
  const exact::Slice s = exact::compute_slice(task, HalfAngle::of("0"));
  CHECK(s.free_components == 2);  // outside, and the cavity
  const auto c = exact::check_minkowski(task, s);
  CHECK(c.slice_holes == 1);
  require_agreement(c);
  CHECK(result(c, MinkowskiStrategy::full_convolution).holes == 1);
  // Rotated by a little, the 2 × 2 square still cannot leave through the slot.
  const auto c2 = exact::check_minkowski(task, HalfAngle::of("1/20"));
  CHECK(c2.slice_holes == 1);
  require_agreement(c2);
}

TEST_CASE("several static objects: CB is the union, holes between objects included",
          "[minkowski][objects]") {
  fast::Task task;
  task.moving = poly({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  // Four bars enclosing a square room, with gaps narrower than A between them.
  task.statics.push_back(poly({{0, 0}, {10, 0}, {10, 1}, {0, 1}}));
  task.statics.push_back(poly({{11, 0}, {12, 0}, {12, 10}, {11, 10}}));
  task.statics.push_back(poly({{2, 11}, {12, 11}, {12, 12}, {2, 12}}));
  task.statics.push_back(poly({{0, 2}, {1, 2}, {1, 12}, {0, 12}}));
  for (const char* t : {"0", "1/7", "inf"}) {
    INFO("t = " << t);
    const auto c = exact::check_minkowski(task, HalfAngle::parse(t));
    CHECK(c.slice_holes == 1);
    require_agreement(c);
    CHECK(result(c, MinkowskiStrategy::reduced_convolution).polygons == 1);
  }
}
