// The exact C-slice (gur::exact::compute_slice) on hand-checked cases.
#include <algorithm>
#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "gur/exact/slice.hpp"
#include "gur/fast/task.hpp"

using namespace gur;
using exact::HalfAngle;
using exact::PieceKind;

namespace {

fast::Polygon poly(std::vector<fast::Vec2> v) {
  fast::Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), 0.01);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

fast::Contact parse(const char* label) {
  const auto c = fast::parse_label(label);
  REQUIRE(c);
  return *c;
}

std::vector<fast::Contact> contacts(std::initializer_list<const char*> labels) {
  std::vector<fast::Contact> out;
  for (const char* l : labels) out.push_back(parse(l));
  std::sort(out.begin(), out.end(), exact::contact_less);
  return out;
}

// The boundary pieces whose endpoints (as doubles) are a and b, in either order.
std::vector<const exact::ContactPiece*> pieces_between(const exact::Slice& s, fast::Vec2 a,
                                                       fast::Vec2 b) {
  std::vector<const exact::ContactPiece*> out;
  for (const auto& p : s.pieces) {
    const fast::Vec2 u = s.vertices[p.source].p.approx();
    const fast::Vec2 v = s.vertices[p.target].p.approx();
    if ((u == a && v == b) || (u == b && v == a)) out.push_back(&p);
  }
  return out;
}

double boundary_length(const exact::Slice& s) {
  double total = 0;
  for (const auto& p : s.pieces) {
    if (p.kind != PieceKind::boundary) continue;
    total += fast::norm(s.vertices[p.target].p.approx() - s.vertices[p.source].p.approx());
  }
  return total;
}

}  // namespace

TEST_CASE("exact rationals parse, print and convert exactly", "[slice][numbers]") {
  CHECK(exact::parse_rational("6/4").str() == "3/2");
  CHECK(exact::parse_rational("-0.125").str() == "-1/8");
  CHECK(exact::parse_rational("1.5e-2").str() == "3/200");
  CHECK(exact::parse_rational("+7").str() == "7");
  CHECK(exact::rational_from_double(0.1).str() == "3602879701896397/36028797018963968");
  const auto r = exact::parse_rational("1/3");
  CHECK(r.lo <= r.value);
  CHECK(r.value <= r.hi);
  CHECK(r.lo < r.hi);  // 1/3 is not a double: the enclosure is not a point
  CHECK_THROWS_WITH(exact::parse_rational("1/0"), Catch::Contains("zero denominator"));
  CHECK_THROWS_WITH(exact::parse_rational("abc"), Catch::Contains("\"abc\""));
  CHECK_THROWS_AS(exact::rational_from_double(std::nan("")), std::invalid_argument);
}

TEST_CASE("half-angle orientations: exact cos and sin, the nearest simple t, and t = inf",
          "[slice][numbers]") {
  const HalfAngle h = HalfAngle::of("1/2");
  CHECK(h.cos().str() == "3/5");
  CHECK(h.sin().str() == "4/5");
  const HalfAngle pi = HalfAngle::at_infinity();
  CHECK(pi.cos().str() == "-1");
  CHECK(pi.sin().str() == "0");
  CHECK(pi.phi() == Approx(3.141592653589793));
  CHECK(HalfAngle::near(0.0).str() == "0");
  CHECK(HalfAngle::near(3.141592653589793).infinite);
  CHECK(HalfAngle::near(-3.141592653589793).infinite);
  const HalfAngle a = HalfAngle::near(0.05, 1e-9);
  CHECK(std::fabs(a.phi() - 0.05) < 1e-8);
  CHECK(a.t.den.size() < 12);  // a short continued fraction, not the double's 2^k denominator
  CHECK(HalfAngle::parse("inf").infinite);
  CHECK(HalfAngle::parse("3/7").t.str() == "3/7");
}

TEST_CASE("exact interior overlap: touching is not overlapping", "[slice][overlap]") {
  const auto pt = [](const char* x, const char* y) {
    return exact::Point{exact::parse_rational(x), exact::parse_rational(y)};
  };
  const std::vector<exact::Point> sq = {pt("0", "0"), pt("1", "0"), pt("1", "1"), pt("0", "1")};
  // Sharing an edge, sharing a vertex, sharing part of an edge: touching only.
  CHECK_FALSE(
      exact::interiors_overlap(sq, {pt("1", "0"), pt("2", "0"), pt("2", "1"), pt("1", "1")}));
  CHECK_FALSE(
      exact::interiors_overlap(sq, {pt("1", "1"), pt("2", "1"), pt("2", "2"), pt("1", "2")}));
  CHECK_FALSE(
      exact::interiors_overlap(sq, {pt("1", "1/2"), pt("3", "1/2"), pt("3", "3"), pt("1", "3")}));
  // A sliver overlap of 1e-30 is an overlap; containment is an overlap.
  CHECK(exact::interiors_overlap(
      sq, {pt("999999999999999999999999999999/1000000000000000000000000000000", "0"), pt("2", "0"),
           pt("2", "1"), pt("1", "1")}));
  CHECK(exact::interiors_overlap(sq, {pt("1/4", "1/4"), pt("1/2", "1/4"), pt("1/2", "1/2")}));
  CHECK(exact::interiors_overlap({pt("1/4", "1/4"), pt("1/2", "1/4"), pt("1/2", "1/2")}, sq));
  // Crossing without any vertex inside the other (a plus sign).
  CHECK(
      exact::interiors_overlap({pt("-1", "1/4"), pt("2", "1/4"), pt("2", "3/4"), pt("-1", "3/4")},
                               {pt("1/4", "-1"), pt("3/4", "-1"), pt("3/4", "2"), pt("1/4", "2")}));
}

TEST_CASE("peg-in-hole at phi = 0: the slot, its walls as double contacts", "[slice][peg]") {
  const fast::Task task = fast::default_task();
  const exact::Slice s = exact::compute_slice(task, HalfAngle::of("0"));
  CHECK(s.cos.str() == "1");
  CHECK(s.sin.str() == "0");
  // CB(0) = B ⊕ (−A) is the 8-gon (−35,−60) (35,−60) (35,0) (0.2,0) (0.2,−15) (−0.2,−15)
  // (−0.2,0) (−35,0) (up to the doubles 5.2 − 5 and −5.2 + 5).
  const double w = 5.2 - 5.0;
  const double perimeter = 70 + 60 + (35 - w) + 15 + 2 * w + 15 + (35 - w) + 60;
  CHECK(boundary_length(s) == Approx(perimeter).epsilon(1e-12));
  CHECK(s.free_components == 1);
  CHECK(s.contact_components == 1);

  // The right wall of the slot: vertex 1 of A on edge 3 of B and edge 1 of A
  // on vertex 3 of B at once, for the whole wall.
  const auto wall = pieces_between(s, {w, -15.0}, {w, 0.0});
  REQUIRE(wall.size() == 1);
  CHECK(wall[0]->kind == PieceKind::boundary);
  CHECK(wall[0]->contacts == contacts({"A:A.e1-B0.v3", "B:A.v1-B0.e3"}));
  // CB lies on its left: the wall runs downwards (from (w, 0) to (w, −15)).
  CHECK(s.vertices[wall[0]->source].p.approx().y == 0.0);
  const auto left_wall = pieces_between(s, {-w, 0.0}, {-w, -15.0});
  REQUIRE(left_wall.size() == 1);
  CHECK(left_wall[0]->contacts == contacts({"A:A.e3-B0.v6", "B:A.v0-B0.e5"}));
  // The bottom of the slot: both bottom vertices of the peg on the hole's floor.
  const auto floor = pieces_between(s, {-w, -15.0}, {w, -15.0});
  REQUIRE(floor.size() == 1);
  CHECK(floor[0]->contacts == contacts({"B:A.v0-B0.e4", "B:A.v1-B0.e4"}));
  // The C-edge at the bottom right corner of the slot holds the contacts of
  // both pieces.
  for (const auto& v : s.vertices) {
    if (v.p.approx() == fast::Vec2{w, -15.0}) {
      for (const auto& c :
           contacts({"A:A.e1-B0.v3", "B:A.v1-B0.e3", "B:A.v0-B0.e4", "B:A.v1-B0.e4"})) {
        CHECK(std::find(v.contacts.begin(), v.contacts.end(), c) != v.contacts.end());
      }
    }
  }
  // Every vertex of C_contact is a C-edge (two or more contacts hold there).
  for (const auto& v : s.vertices) CHECK(v.contacts.size() >= 2);
  // Pieces are classified: no channel at φ = 0, and the slot is free.
  for (const auto& p : s.pieces) CHECK(p.kind == PieceKind::boundary);
}

TEST_CASE("peg-in-hole at phi ~ 0.05: the tilted peg enters the hole only partly", "[slice][peg]") {
  const fast::Task task = fast::default_task();
  const HalfAngle t = HalfAngle::near(0.05, 1e-9);
  const exact::Slice s = exact::compute_slice(task, t);
  CHECK(s.free_components == 1);
  // The lowest free position over the slot is well above the floor at −15:
  // the tilted peg, 10 cos φ + 40 sin φ ≈ 12 wide, jams in the 10.4 hole.
  double lowest = 0;
  for (const auto& v : s.vertices) {
    const fast::Vec2 p = v.p.approx();
    if (std::fabs(p.x) < 3.0) lowest = std::min(lowest, p.y);
  }
  CHECK(lowest > -15.0);
  CHECK(lowest < 0.0);
  // No double contacts away from the critical orientation 0: one contact per piece.
  for (const auto& p : s.pieces) CHECK(p.contacts.size() == 1);
  // Every boundary vertex is a C-edge of exactly two contacts.
  for (const auto& v : s.vertices) CHECK(v.contacts.size() == 2);
}

TEST_CASE("convex-convex: CB is the convex hull of the vertex differences", "[slice][convex]") {
  fast::Task task;
  task.moving = poly({{0, 0}, {2, 0}, {1, 1}});
  task.statics.push_back(poly({{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
  const exact::Slice s = exact::compute_slice(task, HalfAngle::of("1/3"));
  // A convex sum: one free component (outside), no bounded free face, and
  // C_contact a single cycle in which every vertex is a vertex-vertex contact
  // or a crossing.
  CHECK(s.free_components == 1);
  CHECK(s.contact_components == 1);
  CHECK(s.pieces.size() == s.vertices.size());
  for (const auto& f : s.faces) CHECK((f.unbounded || f.forbidden));
}

TEST_CASE("the slice rejects invalid tasks with the offending path", "[slice][errors]") {
  fast::Task task = fast::default_task();
  std::reverse(task.moving.vertices.begin(), task.moving.vertices.end());
  CHECK_THROWS_WITH(exact::compute_slice(task, HalfAngle::of("0")),
                    Catch::Contains("moving") && Catch::Contains("clockwise"));
  task = fast::default_task();
  task.statics[0].vertices[1] = {-30, 10};  // a bow tie
  CHECK_THROWS_WITH(exact::compute_slice(task, HalfAngle::of("0")), Catch::Contains("static[0]"));
}
