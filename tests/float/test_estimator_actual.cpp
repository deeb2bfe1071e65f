// The actual-geometry facility (actual.hpp): drawn tasks stay inside the
// tolerances and reach their extremes, draws are reproducible, realized
// contacts hold, and the free-side flag agrees with hand-worked cases.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <rapidcheck/catch.h>

#include "gur/fast/actual.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"
#include "task_gen.hpp"
#include "test_estimator_util.hpp"

using namespace gur::fast;
using namespace estimator_test;

TEST_CASE("actual: drawn default tasks are inside the tolerances and reach their extremes",
          "[actual]") {
  const Task t = default_task();
  double max_vertex = 0.0, max_length = 0.0;
  std::uint32_t fallbacks = 0;
  bool moved_every_vertex = true;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const ActualTask a = draw_actual_task(t, seed);
    const ToleranceCheck ch = check_tolerances(t, a.task);
    INFO("seed " << seed << ": " << ch.worst);
    REQUIRE(ch.inside);
    CHECK(ch.vertex_ratio <= 1.0 - 0x1p-22);  // the margin holds
    max_vertex = std::max(max_vertex, ch.vertex_ratio);
    max_length = std::max(max_length, ch.length_ratio);
    fallbacks += a.fallbacks;
    CHECK(a.task.name == t.name);
    CHECK(a.task.moving.eps == t.moving.eps);
    CHECK(a.task.statics[0].eps_t == t.statics[0].eps_t);
    for (std::size_t i = 0; i < t.moving.size(); ++i) {
      moved_every_vertex = moved_every_vertex && a.task.moving.vertices[i] != t.moving.vertices[i];
    }
  }
  CHECK(fallbacks == 0);
  CHECK(moved_every_vertex);
  // Vertices on their disk boundaries and edges at their length limits occur.
  CHECK(max_vertex > 0.999);
  CHECK(max_length > 0.99);
}

TEST_CASE("actual: the same seed gives the same task, another seed another", "[actual]") {
  const Task t = default_task();
  CHECK(draw_actual_task(t, 7).task == draw_actual_task(t, 7).task);
  CHECK_FALSE(draw_actual_task(t, 7).task == draw_actual_task(t, 8).task);
  std::mt19937_64 g1(99), g2(99);
  CHECK(draw_actual_task(t, g1).task == draw_actual_task(t, g2).task);
  CHECK(g1() == g2());
}

TEST_CASE("actual: zero tolerances", "[actual]") {
  Task t = default_task();
  SECTION("eps_t = 0: lengths kept, vertices still move") {
    for (auto& e : t.moving.eps_t) e = 0.0;
    for (auto& e : t.statics[0].eps_t) e = 0.0;
    double moved = 0.0;
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      const ActualTask a = draw_actual_task(t, seed);
      const ToleranceCheck ch = check_tolerances(t, a.task);
      INFO("seed " << seed << ": " << ch.worst);
      CHECK(ch.inside);
      moved = std::max(moved, ch.vertex_ratio);
    }
    CHECK(moved > 0.5);
  }
  SECTION("eps = 0: the actual polygon is the nominal one") {
    for (auto& e : t.moving.eps) e = 0.0;
    for (auto& e : t.moving.eps_t) e = 0.0;
    const ActualTask a = draw_actual_task(t, 3);
    CHECK(a.task.moving == t.moving);
    CHECK_FALSE(a.task.statics[0] == t.statics[0]);
  }
}

TEST_CASE("actual: check_tolerances names a violation", "[actual]") {
  const Task t = default_task();
  Task bad = t;
  for (Vec2& v : bad.statics[0].vertices) v.x += 0.075;  // a shift by 1.5 ε
  ToleranceCheck ch = check_tolerances(t, bad);
  CHECK_FALSE(ch.inside);
  CHECK(ch.vertex_ratio == Approx(1.5));
  CHECK(ch.length_ratio == 0.0);
  CHECK_THAT(ch.worst, Catch::StartsWith("static[0].vertices["));
  bad = t;
  bad.moving.vertices[2].y += 0.03;  // edge 1: 40 → 40.03, 1.5 times 2ε_t
  ch = check_tolerances(t, bad);
  CHECK_FALSE(ch.inside);
  CHECK(ch.length_ratio == Approx(1.5));
  CHECK(ch.vertex_ratio == Approx(0.6));
  CHECK(ch.worst == "moving.edges[1] (length)");
  CHECK(check_tolerances(t, t).inside);
}

TEST_CASE("actual: drawn random tasks are inside the tolerances", "[actual]") {
  rc::prop("every drawn actual task satisfies its constraint set", [](std::uint64_t seed) {
    const Task t = *gur::testing::valid_task();
    const ActualTask a = draw_actual_task(t, seed);
    const ToleranceCheck ch = check_tolerances(t, a.task);
    RC_LOG() << "seed " << seed << " worst " << ch.worst << " vertex " << ch.vertex_ratio
             << " length " << ch.length_ratio;
    RC_ASSERT(ch.inside);
  });
}

TEST_CASE("actual: realized contacts hold at the requested point", "[actual]") {
  const Task t = default_task();
  const ActualTask a = draw_actual_task(t, 2026);
  for (const Contact& c : {kLeftWall, kRightSide, kBottomV1}) {
    for (const double phi : {0.0, -0.01, 0.3}) {
      for (const double tt : {0.0, 0.4, 1.0}) {
        INFO(label(c) << " phi " << phi << " t " << tt);
        const RealizedContact r = realize_contact(t, a.task, c, phi, tt);
        REQUIRE(r.ok);
        CHECK(r.c.phi == phi);
        CHECK(std::fabs(r.residual) < 1e-13);
        CHECK(r.t == tt);
        CHECK(r.beta == actual_beta(t, a.task, c));
        // The contact point: the vertex placed by c is a + t(b − a) (in the
        // frame of the edge: {W} for type-B; for type-A, B's vertex placed in
        // {T}).
        const Vec2 q = r.edge_a + tt * (r.edge_b - r.edge_a);
        if (c.type == ContactType::B) {
          CHECK(std::fabs(r.vertex_W.x - q.x) < 1e-12);
          CHECK(std::fabs(r.vertex_W.y - q.y) < 1e-12);
        } else {
          CHECK(r.vertex_W == a.task.statics[0].vertices[c.vertex]);
          const Vec2 qw = place(r.c, q);
          CHECK(std::fabs(qw.x - r.vertex_W.x) < 1e-12);
          CHECK(std::fabs(qw.y - r.vertex_W.y) < 1e-12);
        }
        // Near the realized configuration, realize_contact_near finds it back.
        const RealizedContact back = realize_contact_near(t, a.task, c, r.c);
        CHECK(std::fabs(back.c.x - r.c.x) < 1e-12);
        CHECK(std::fabs(back.c.y - r.c.y) < 1e-12);
        CHECK(std::fabs(back.t - tt) < 1e-12);
      }
    }
  }
}

TEST_CASE("actual: contacts that do not exist are not realized", "[actual]") {
  const Task t = default_task();
  CHECK_FALSE(realize_contact(t, t, Contact{ContactType::B, 9, 0, 0}, 0.0, 0.5).ok);
  CHECK_FALSE(realize_contact(t, t, Contact{ContactType::A, 0, 0, 4}, 0.0, 0.5).ok);
  CHECK_FALSE(realize_contact(t, t, kLeftWall, NAN, 0.5).ok);
  CHECK_FALSE(realize_contact(t, t, kLeftWall, 0.0, INFINITY).ok);
  CHECK_FALSE(realize_contact_near(t, t, kLeftWall, {NAN, 0.0, 0.0}).ok);
  Task fewer = t;
  fewer.statics[0].vertices.pop_back();
  CHECK_FALSE(realize_contact(t, fewer, kLeftWall, 0.0, 0.5).ok);
}

TEST_CASE("actual: realize_contact_near moves along the C-face normal", "[actual]") {
  const Task t = default_task();
  // On the nominal task, A.v0 against the left wall x = −5.2 at φ = 0: from
  // (0.3, −4, 0) the vertex (−4.7, −4) moves by 0.5 in −x: c = (−0.2, −4, 0),
  // t = (−4 + 15)/15.
  RealizedContact r = realize_contact_near(t, t, kLeftWall, {0.3, -4.0, 0.0});
  REQUIRE(r.ok);
  CHECK(r.c.x == Approx(-0.2).epsilon(1e-14));
  CHECK(r.c.y == -4.0);
  CHECK(r.t == Approx(11.0 / 15.0));
  CHECK(r.beta == 0.0);
  // Type-A: A's right side x_T = 5 against w3 = (5.2, 0) at φ = 0, from
  // (0, −2, 0): the side at x = 5 moves by 0.2 in +x: c = (0.2, −2, 0).
  r = realize_contact_near(t, t, kRightSide, {0.0, -2.0, 0.0});
  REQUIRE(r.ok);
  CHECK(r.c.x == Approx(0.2));
  CHECK(r.c.y == -2.0);
  CHECK(r.t == Approx(2.0 / 40.0));
}

TEST_CASE("actual: the free-side flag on the nominal peg-in-hole", "[actual]") {
  const Task t = default_task();
  // A.v0 against the left wall: A's wedge at v0 has rays (1, 0) and (0, 1)
  // in {T}; the wall's outward normal is (1, 0). At φ = −0.01 the rays are
  // (cos, −sin φ…) = (0.99995, 0.01) and (0.01, 0.99995): both on the free
  // side. At φ = +0.05 the ray up A's left side, (−0.05, 0.999), enters the
  // wall.
  CHECK(realize_contact(t, t, kLeftWall, -0.01, 0.5).free_side);
  CHECK_FALSE(realize_contact(t, t, kLeftWall, 0.05, 0.5).free_side);
  CHECK_FALSE(realize_contact(t, t, kLeftWall, -0.01, 0.0).free_side);  // at the wall's end
  // A's right side against w3: B's wedge at w3 has rays (0, −1) and (1, 0);
  // A's outward normal in {W} is (cos φ, sin φ): free for φ < 0.
  CHECK(realize_contact(t, t, kRightSide, -0.01, 0.3).free_side);
  CHECK_FALSE(realize_contact(t, t, kRightSide, 0.01, 0.3).free_side);
}
