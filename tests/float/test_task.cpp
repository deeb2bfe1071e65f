#include <catch2/catch.hpp>

#include <cmath>

#include "gur/fast/task.hpp"

using namespace gur::fast;

TEST_CASE("edge_feature: direction, outward normal, distance and edge radii", "[task]") {
  const Task t = default_task();
  // Edge 0 of the peg runs from (-5,0) to (5,0): direction +x, outward
  // normal = direction turned by -90 degrees = -y, psi = -pi/2, d = 0.
  const EdgeFeature e = edge_feature(t.moving, 0);
  CHECK(e.direction == Vec2{1, 0});
  CHECK(e.normal.x == 0.0);
  CHECK(e.normal.y == -1.0);
  CHECK(e.psi == Approx(-M_PI / 2));
  CHECK(e.d == 0.0);
  CHECK(e.length == 10.0);
  CHECK(e.orientation_bounded);
  // Edge 3 of the hole, (5.2,-15) -> (-5.2,-15): the hole's bottom, whose
  // outward normal points up into the hole (+y), d = -15.
  const EdgeFeature bottom = edge_feature(t.statics[0], 4);
  CHECK(bottom.normal.y == 1.0);
  CHECK(bottom.d == -15.0);
  CHECK(bottom.length == Approx(10.4));
}

TEST_CASE("edge_feature: an edge takes the larger radius of its two endpoints", "[task]") {
  Polygon p;
  p.vertices = {{0, 0}, {1, 0}, {0, 1}};
  p.eps = {0.01, 0.03, 0.02};
  p.eps_t = {0.005, 0.001, 0.02};
  const EdgeFeature e0 = edge_feature(p, 0);
  CHECK(e0.eps == 0.03);
  CHECK(e0.eps_t == 0.005);
  const EdgeFeature e2 = edge_feature(p, 2);  // vertex 2 -> vertex 0
  CHECK(e2.eps == 0.02);
  CHECK(e2.eps_t == 0.02);
}

TEST_CASE("edge_feature: an edge not longer than 2 eps has no orientation bound", "[task]") {
  Polygon p;
  p.vertices = {{0, 0}, {0.1, 0}, {0, 1}};
  p.eps = {0.05, 0.05, 0.05};
  p.eps_t = {0.0, 0.0, 0.0};
  CHECK_FALSE(edge_feature(p, 0).orientation_bounded);  // length 0.1 == 2 * 0.05
  CHECK(edge_feature(p, 1).orientation_bounded);
}

TEST_CASE("labels: stable text and parse_label round trip", "[task]") {
  CHECK(label({ContactType::B, 0, 3, 0}) == "B:A.v0-B0.e3");
  CHECK(label({ContactType::A, 5, 2, 1}) == "A:A.e2-B1.v5");
  for (const Contact& c : enumerate_contacts(default_task())) {
    const auto back = parse_label(label(c));
    REQUIRE(back.has_value());
    CHECK(*back == c);
  }
  CHECK_FALSE(parse_label("B:A.v0-B0.e"));
  CHECK_FALSE(parse_label("B:A.v-1-B0.e3"));
  CHECK_FALSE(parse_label("C:A.v0-B0.e3"));
  CHECK_FALSE(parse_label("B:A.v0-B0.e3 "));
}

TEST_CASE("enumerate_contacts: every vertex-edge pair once, type-A first", "[task]") {
  const Task t = default_task();
  const auto cs = enumerate_contacts(t);
  // A has 4 vertices and 4 edges, B0 has 8 of each: 4*8 type-A + 4*8 type-B.
  REQUIRE(cs.size() == 64);
  CHECK(cs.front() == Contact{ContactType::A, 0, 0, 0});
  CHECK(cs[32] == Contact{ContactType::B, 0, 0, 0});
  CHECK(cs.back() == Contact{ContactType::B, 3, 7, 0});
  for (const Contact& c : cs) CHECK(in_range(t, c));
  CHECK_FALSE(in_range(t, {ContactType::B, 4, 0, 0}));
  CHECK_FALSE(in_range(t, {ContactType::A, 0, 4, 0}));
  CHECK_FALSE(in_range(t, {ContactType::B, 0, 0, 1}));
}

TEST_CASE("contact_features: type-B takes A's vertex and B's edge", "[task]") {
  const Task t = default_task();
  const ContactFeatures f = contact_features(t, {ContactType::B, 1, 4, 0});
  CHECK(f.vertex.p == Vec2{5, 0});
  CHECK(f.vertex.h == 5.0);
  CHECK(f.vertex.gamma == 0.0);
  CHECK(f.edge.a == Vec2{5.2, -15});
  const ContactFeatures g = contact_features(t, {ContactType::A, 3, 0, 0});
  CHECK(g.vertex.p == Vec2{5.2, 0});
  CHECK(g.edge.a == Vec2{-5, 0});
}

TEST_CASE("features: angles are above -pi and at most pi, and no signed zero leaks out", "[task]") {
  const Task t = default_task();
  // Edge 3 of the peg runs straight down, (-5,40) -> (-5,0): its outward
  // normal is (-1, 0), whose angle is +pi, not -pi.
  const EdgeFeature e = edge_feature(t.moving, 3);
  CHECK(e.psi == M_PI);
  CHECK_FALSE(std::signbit(e.normal.y));
  // Edge 0 lies on y = 0: d = 0 exactly, and +0.
  CHECK_FALSE(std::signbit(edge_feature(t.moving, 0).d));
  Polygon p;
  p.vertices = {{-1, -0.0}, {0, -1}, {1, 1}};
  p.eps = {0, 0, 0};
  p.eps_t = {0, 0, 0};
  CHECK(vertex_feature(p, 0).gamma == M_PI);
}
