#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <rapidcheck/catch.h>

#include "gur/fast/predicates.hpp"

using gur::fast::orient2d;
using gur::fast::orient2d_exact;
using gur::fast::orient2d_triage;
using gur::fast::segments_intersect;
using gur::fast::Sign;
using gur::fast::Vec2;

TEST_CASE("orient2d: counter-clockwise, clockwise and collinear triples", "[predicates]") {
  CHECK(orient2d({0, 0}, {1, 0}, {0, 1}) == Sign::positive);
  CHECK(orient2d({0, 0}, {0, 1}, {1, 0}) == Sign::negative);
  CHECK(orient2d({0, 0}, {1, 1}, {2, 2}) == Sign::zero);
  CHECK(orient2d_exact({0, 0}, {1, 1}, {3, 3}) == Sign::zero);
}

TEST_CASE("orient2d: the triage gives up near a tie and the exact stage decides", "[predicates]") {
  // c is one ulp above the line y = x through a and b: the determinant is
  // tiny compared with the products, so the float stage must not decide.
  const double x = 0.1;
  const Vec2 a{0.5, 0.5};
  const Vec2 b{12.0, 12.0};
  const Vec2 c{x, std::nextafter(x, 1.0)};
  CHECK(orient2d_triage(a, b, c) == Sign::uncertain);
  CHECK(orient2d_exact(a, b, c) == Sign::positive);
  CHECK(orient2d(a, b, c) == Sign::positive);
  const Vec2 below{x, std::nextafter(x, 0.0)};
  CHECK(orient2d(a, b, below) == Sign::negative);
}

TEST_CASE("orient2d_exact: outside its exact range it says uncertain", "[predicates]") {
  // A subnormal coordinate beside unit-scale ones: the error-free
  // transformations would lose bits, so the exact stage refuses.
  CHECK(orient2d_exact({0, 0}, {1, 0}, {0, 0x1p-1074}) == Sign::uncertain);
  // The same shape at a common tiny scale is fine (scaling is exact).
  CHECK(orient2d_exact({0, 0}, {0x1p-1000, 0}, {0, 0x1p-1000}) == Sign::positive);
}

TEST_CASE("orient2d_exact: non-finite inputs are uncertain, never a sign", "[predicates]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(orient2d_exact({nan, 0}, {1, 0}, {0, 1}) == Sign::uncertain);
  CHECK(orient2d_exact({inf, 0}, {1, 0}, {0, 1}) == Sign::uncertain);
  CHECK(orient2d_triage({inf, 0}, {1, 0}, {0, 1}) == Sign::uncertain);
}

TEST_CASE("orient2d_exact: tiny and huge scales give the same sign as unit scale", "[predicates]") {
  const Vec2 a{0.25, 0.5}, b{3.0, -1.0}, c{1.0, 2.0};
  const Sign ref = orient2d_exact(a, b, c);
  REQUIRE(ref == Sign::positive);
  for (int e : {-400, -200, -50, 50, 200, 400}) {
    auto s = [e](Vec2 p) { return Vec2{std::ldexp(p.x, e), std::ldexp(p.y, e)}; };
    CHECK(orient2d_exact(s(a), s(b), s(c)) == ref);
  }
}

TEST_CASE("orient2d: a decided triage always equals the exact sign", "[predicates][property]") {
  rc::prop("triage never contradicts exact", [](int ax, int ay, int bx, int by, int k) {
    // Points near a line through a and b, perturbed by a few ulps.
    const Vec2 a{ax / 7.0, ay / 3.0};
    const Vec2 b{bx / 5.0 + 1.0, by / 11.0};
    const double t = (k % 1000) / 997.0;
    Vec2 c = a + t * (b - a);
    c.y = std::nextafter(c.y, (k & 1) ? 1e300 : -1e300);
    // orient2d_exact's documented range: no subnormal next to unit scale.
    RC_PRE(std::fabs(c.y) >= 0x1p-400 || c.y == 0.0);
    const Sign tri = orient2d_triage(a, b, c);
    const Sign ex = orient2d_exact(a, b, c);
    RC_ASSERT(ex != Sign::uncertain);
    if (tri != Sign::uncertain) RC_ASSERT(tri == ex);
  });
}

TEST_CASE("orient2d: swapping two points flips the exact sign", "[predicates][property]") {
  rc::prop("antisymmetry under exchange",
           [](double ax, double ay, double bx, double by, double cx, double cy) {
             const Vec2 a{ax, ay}, b{bx, by}, c{cx, cy};
             const Sign s1 = orient2d(a, b, c);
             const Sign s2 = orient2d(b, a, c);
             RC_PRE(s1 != Sign::uncertain && s2 != Sign::uncertain);
             RC_ASSERT(static_cast<int>(s1) == -static_cast<int>(s2));
           });
}

TEST_CASE("segments_intersect: crossing, touching, collinear overlap and disjoint",
          "[predicates]") {
  CHECK(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));        // proper crossing
  CHECK(segments_intersect({0, 0}, {2, 0}, {1, 0}, {1, 5}));        // T-junction
  CHECK(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));        // collinear overlap
  CHECK(segments_intersect({0, 0}, {2, 0}, {2, 0}, {3, 1}));        // shared endpoint
  CHECK_FALSE(segments_intersect({0, 0}, {2, 0}, {3, 0}, {4, 0}));  // collinear, disjoint
  CHECK_FALSE(segments_intersect({0, 0}, {2, 0}, {0, 1}, {2, 1}));  // parallel
  CHECK_FALSE(segments_intersect({0, 0}, {1, 1}, {2, 0}, {1.6, 0.5}));
}

TEST_CASE("segments_meet: cross, touch and disjoint, and an uncertain orientation is recorded",
          "[predicates]") {
  using gur::fast::OrientRecorder;
  using gur::fast::SegmentMeet;
  using gur::fast::segments_meet;
  OrientRecorder o;
  CHECK(segments_meet({0, 0}, {2, 2}, {0, 2}, {2, 0}, o) == SegmentMeet::cross);
  CHECK(segments_meet({0, 0}, {2, 0}, {1, 0}, {1, 5}, o) == SegmentMeet::touch);  // T-junction
  CHECK(segments_meet({0, 0}, {2, 0}, {1, 0}, {3, 0}, o) == SegmentMeet::touch);  // overlap
  CHECK(segments_meet({0, 0}, {2, 0}, {3, 0}, {4, 0}, o) == SegmentMeet::disjoint);
  CHECK_FALSE(o.uncertain);
  // A tie whose coordinates are 2^600 apart in magnitude: outside
  // orient2d_exact's range, so orient(p, q, r) is uncertain.
  const Vec2 p{0, 0}, q{1, 1}, r{0x1p-600, 0x1p-600}, s{2, 0};
  REQUIRE(orient2d(p, q, r) == Sign::uncertain);
  OrientRecorder far;
  (void)segments_meet(p, q, r, s, far);
  CHECK(far.uncertain);
  CHECK(segments_intersect(p, q, r, s));
}
