// Properties of the exact C-slice on random tasks: agreement with CGAL's
// Minkowski sums, exact classification of what it reports, and the
// degenerate orientations of rectilinear tasks (parallel edges everywhere).
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "gur/exact/slice.hpp"
#include "gur/exact/slice_minkowski.hpp"
#include "gur/fast/task.hpp"
#include "task_gen.hpp"

using namespace gur;
using exact::HalfAngle;
using exact::MinkowskiStrategy;

namespace {

// A random orientation: a small-denominator rational t, sometimes one of the
// axis-aligned ones (0, ±1, ∞).
rc::Gen<HalfAngle> half_angle() {
  return rc::gen::exec([] {
    const int kind = *rc::gen::inRange(0, 5);
    if (kind == 0) {
      return *rc::gen::element(HalfAngle::of("0"), HalfAngle::of("1"), HalfAngle::of("-1"),
                               HalfAngle::at_infinity());
    }
    const int num = *rc::gen::inRange(-40, 41);
    const int den = *rc::gen::inRange(1, 17);
    return HalfAngle::of(std::to_string(num) + "/" + std::to_string(den));
  });
}

fast::Polygon with_eps(std::vector<fast::Vec2> v) {
  fast::Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), 0.01);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

// A histogram polygon: columns of width 1 from x0 with integer heights
// (rectilinear, simple, counter-clockwise; equal neighbours give straight
// vertices).
rc::Gen<fast::Polygon> histogram(double x0, double y0, int max_cols, int max_h) {
  return rc::gen::exec([=] {
    const int n = *rc::gen::inRange(1, max_cols + 1);
    std::vector<int> h;
    for (int i = 0; i < n; ++i) h.push_back(*rc::gen::inRange(1, max_h + 1));
    std::vector<fast::Vec2> v = {{x0, y0}, {x0 + n, y0}};
    for (int i = n - 1; i >= 0; --i) {
      v.push_back({x0 + i + 1, y0 + h[i]});
      if (i == 0 || h[i - 1] != h[i]) v.push_back({x0 + i, y0 + h[i]});
    }
    // The last vertex is (x0, y0 + h[0]); the polygon closes down to (x0, y0).
    return with_eps(std::move(v));
  });
}

// A valid task like gur::testing::valid_task() but smaller (3–8 vertices,
// one or two static objects), to keep the CGAL second opinion affordable.
rc::Gen<fast::Task> small_task() {
  return rc::gen::exec([] {
    fast::Task t;
    const bool snap = *rc::gen::arbitrary<bool>();
    const double radius = snap ? 8.0 : 1.0;
    t.moving = *gur::testing::star_polygon({0.0, 0.5}, radius, 3, 8, snap);
    const int statics = *rc::gen::inRange(1, 3);
    for (int k = 0; k < statics; ++k) {
      const fast::Vec2 c{2.5 * radius * k, *rc::gen::inRange(-3, 4) * 0.25 * radius};
      t.statics.push_back(*gur::testing::star_polygon(c, radius, 3, 8, snap));
    }
    return t;
  });
}

std::string describe(const fast::Task& t, const HalfAngle& h) {
  std::ostringstream os;
  os.precision(17);
  os << "t " << h.str() << "\nmoving";
  for (const auto& v : t.moving.vertices) os << " " << v.x << " " << v.y;
  for (const auto& b : t.statics) {
    os << "\nstatic";
    for (const auto& v : b.vertices) os << " " << v.x << " " << v.y;
  }
  return os.str();
}

// The slice's claims, checked independently with the exact placement test,
// and its boundary against every CGAL strategy.
void check_slice(const fast::Task& task, const HalfAngle& t) {
  RC_LOG() << describe(task, t) << "\n";
  const exact::Slice s = exact::compute_slice(task, t);
  for (const auto& c : s.cells) RC_ASSERT(!exact::placement_overlaps(task, t, c.sample));
  for (const auto& f : s.faces) {
    if (!f.unbounded) RC_ASSERT(exact::placement_overlaps(task, t, f.sample) == f.forbidden);
  }
  for (const auto& v : s.vertices) RC_ASSERT(!exact::placement_overlaps(task, t, v.p));
  for (const auto& p : s.pieces) {
    RC_ASSERT(!p.contacts.empty());
    for (const auto& c : p.contacts) {
      RC_ASSERT(std::any_of(s.candidates.begin(), s.candidates.end(),
                            [&](const exact::CFaceSegment& f) { return f.contact == c; }));
    }
  }
  for (const auto& a : s.free_adjacency) {
    RC_ASSERT(a.a < a.b);
    RC_ASSERT(s.cells[a.a].component == s.cells[a.b].component);
  }
  // GUR_SLICE_TRACE=1 prints every case before CGAL runs on it: a case that
  // crashes a process (as CGAL's full convolution can) leaves no RC_LOG, and
  // this is how the corpus's crash case was found.
  if (std::getenv("GUR_SLICE_TRACE")) std::cerr << describe(task, t) << std::endl;
  const exact::MinkowskiCheck m = exact::check_minkowski(task, s);
  RC_LOG() << m.summary();
  // The decompositions must agree. CGAL 5.5.1's reduced convolution may drop a
  // hole (issue 5830) and its full convolution may crash on non-convex
  // inputs; both are reported, never excused as a wrong boundary.
  std::size_t cgal_holes = 0;
  for (const auto& r : m.strategies) {
    if (!r.applicable) continue;
    if (r.strategy == MinkowskiStrategy::vertical_decomposition) cgal_holes = r.holes;
    if (r.strategy == MinkowskiStrategy::full_convolution && r.failed) {
      RC_LOG() << "full convolution failed: " << r.failure << "\n";
      continue;
    }
    if (r.strategy == MinkowskiStrategy::reduced_convolution && !r.agrees) {
      RC_ASSERT(!r.failed);
      RC_ASSERT(r.extra.empty());
      RC_ASSERT(r.holes < m.slice_holes);
      RC_LOG() << "reduced convolution dropped a hole (CGAL issue 5830)\n";
      continue;
    }
    RC_ASSERT(!r.failed);
    RC_ASSERT(r.agrees);
  }
  RC_ASSERT(m.slice_holes == cgal_holes);
}

}  // namespace

TEST_CASE("random small valid tasks: the exact slice is confirmed by placements and by CGAL",
          "[slice][random]") {
  rc::prop(
      "at random rational t, every cell sample is free, every face is classified "
      "right, every contact vertex touches, and the boundary of CB equals CGAL's "
      "Minkowski sums",
      [] {
        const fast::Task task = *small_task();
        check_slice(task, *half_angle());
      });
}

TEST_CASE("rectilinear tasks at axis-aligned orientations: parallel edges everywhere",
          "[slice][random][degenerate]") {
  rc::prop(
      "at t in {0, 1, -1, inf} with edges parallel, the slice is confirmed by "
      "placements and by CGAL, and coincident edges give pieces with two or more "
      "contacts",
      [] {
        fast::Task task;
        task.moving = *histogram(-1, 0, 3, 3);
        const int objects = *rc::gen::inRange(1, 3);
        for (int k = 0; k < objects; ++k) task.statics.push_back(*histogram(6.0 * k, -4, 5, 4));
        const HalfAngle t = *rc::gen::element(HalfAngle::of("0"), HalfAngle::of("1"),
                                              HalfAngle::of("-1"), HalfAngle::at_infinity());
        check_slice(task, t);
        const exact::Slice s = exact::compute_slice(task, t);
        // The bottom edge of A lies along the top of some column: a double contact.
        RC_ASSERT(std::any_of(s.pieces.begin(), s.pieces.end(),
                              [](const exact::ContactPiece& p) { return p.contacts.size() >= 2; }));
      });
}
