// The float C-slice on its own (the cross-check against the exact slice is in
// tests/exact/test_slice_float.cpp).
#include <algorithm>
#include <catch2/catch.hpp>
#include <map>

#include "gur/fast/bounds.hpp"
#include "gur/fast/slice.hpp"
#include "gur/fast/task.hpp"

using namespace gur::fast;

namespace {

Polygon with_eps(std::vector<Vec2> v) {
  Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), 0.001);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

// Every vertex used by the pieces starts exactly one piece and ends exactly
// one: C_contact is a union of closed cycles.
bool closed_cycles(const Slice& s) {
  std::map<std::uint32_t, int> out_deg, in_deg;
  for (const auto& p : s.pieces) {
    ++out_deg[p.source];
    ++in_deg[p.target];
  }
  if (out_deg.size() != in_deg.size()) return false;
  for (const auto& [v, n] : out_deg) {
    if (n != 1 || in_deg[v] != 1) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("float slice of a convex pair: one cycle of n_A + n_B pieces, two contacts per C-edge",
          "[slice]") {
  Task task;
  task.moving = with_eps({{0, 0}, {2, 0}, {1, 1}});
  task.statics.push_back(with_eps({{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
  const Slice s = compute_slice(task, 0.3);
  CHECK_FALSE(s.uncertain);
  CHECK(s.pieces.size() == 7);
  CHECK(closed_cycles(s));
  for (const auto& p : s.pieces) {
    CHECK(s.vertices[p.source].contacts.size() == 2);
    CHECK(std::find(s.vertices[p.source].contacts.begin(), s.vertices[p.source].contacts.end(),
                    p.contact) != s.vertices[p.source].contacts.end());
  }
  CHECK(s.point_err > 0);
  CHECK(s.point_err < 1e-13);
}

TEST_CASE("float slice of the peg-in-hole: uncertain at the tie phi = 0, certified at 0.05",
          "[slice]") {
  const Task task = default_task();
  const Slice at0 = compute_slice(task, Rotation{1.0, 0.0}, 0.0);
  CHECK(at0.uncertain);
  const Slice s = compute_slice(task, 0.05);
  CHECK_FALSE(s.uncertain);
  CHECK(s.uncertain_decisions == 0);
  CHECK(s.pieces.size() == 12);
  CHECK(closed_cycles(s));
  // Each contact bounds CB at most once at a generic orientation.
  std::vector<std::string> labels;
  for (const auto& p : s.pieces) labels.push_back(label(p.contact));
  std::sort(labels.begin(), labels.end());
  CHECK(std::adjacent_find(labels.begin(), labels.end()) == labels.end());
  // The φ overload is the Rotation overload with libm's cos and sin.
  const Slice same = compute_slice(task, Rotation::of(0.05), kLibmRelative);
  CHECK(same.pieces.size() == s.pieces.size());
  CHECK(same.point_err == s.point_err);
}

namespace {

// Every cell's sample lies strictly between its bottom and top pieces and
// strictly between its walls; each arc of G_free joins cells whose x-ranges
// meet at the arc's wall.
void check_cells(const Slice& s) {
  const auto y_at = [&](std::int32_t p, double x) {
    const auto& pc = s.pieces[static_cast<std::size_t>(p)];
    const Vec2 a = s.vertices[pc.source].p, b = s.vertices[pc.target].p;
    return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
  };
  for (const FreeCell& c : s.cells) {
    if (!c.left_unbounded) CHECK(c.sample.x > c.x_left);
    if (!c.right_unbounded) CHECK(c.sample.x < c.x_right);
    if (c.bottom >= 0) CHECK(c.sample.y > y_at(c.bottom, c.sample.x));
    if (c.top >= 0) CHECK(c.sample.y < y_at(c.top, c.sample.x));
    if (!c.left_unbounded && !c.right_unbounded) CHECK(c.x_left < c.x_right);
  }
  for (const FreeAdjacency& a : s.free_adjacency) {
    const FreeCell& p = s.cells[a.a];
    const FreeCell& q = s.cells[a.b];
    const double x = s.walls[a.wall].x;
    const bool p_left = !p.right_unbounded && p.x_right == x;
    const bool p_right = !p.left_unbounded && p.x_left == x;
    const bool q_left = !q.right_unbounded && q.x_right == x;
    const bool q_right = !q.left_unbounded && q.x_left == x;
    CHECK(((p_left && q_right) || (p_right && q_left)));
  }
}

}  // namespace

TEST_CASE("float cells of a convex CB: one cell per non-vertical piece, plus one on each side",
          "[slice][cells]") {
  // Around a convex CB the free space is one cell left of it, one right of
  // it, and one cell above (below) each piece of the upper (lower) chain:
  // cells merge across a wall whose vertex is on the other chain. The arcs
  // of G_free form one cycle through all of them.
  const auto check_convex = [](const Task& task, double phi) {
    const Slice s = compute_slice(task, phi);
    REQUIRE_FALSE(s.uncertain);
    CHECK(s.uncertain_cell_decisions == 0);
    std::size_t non_vertical = 0;
    for (const auto& p : s.pieces) {
      non_vertical += s.vertices[p.source].p.x != s.vertices[p.target].p.x;
    }
    CHECK(s.cells.size() == non_vertical + 2);
    CHECK(s.free_adjacency.size() == s.cells.size());
    CHECK(s.free_components == 1);
    CHECK(s.contact_components == 1);
    CHECK(s.contact_adjacency.size() == s.pieces.size());
    check_cells(s);
    std::size_t left = 0, right = 0;
    for (const auto& c : s.cells) {
      left += c.left_unbounded;
      right += c.right_unbounded;
    }
    CHECK(left == 1);
    CHECK(right == 1);
    return s;
  };
  Task task;
  task.moving = with_eps({{0, 0}, {2, 0}, {1, 1}});
  task.statics.push_back(with_eps({{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
  // B's vertical edges give vertical pieces: 7 pieces, 5 walls, 7 cells.
  const Slice s = check_convex(task, 0.3);
  CHECK(s.pieces.size() == 7);
  CHECK(s.walls.size() == 5);
  CHECK(s.cells.size() == 7);
  // A tilted quadrilateral: every abscissa distinct, 7 walls, 9 cells.
  task.statics[0] = with_eps({{0, 0}, {3, 0.5}, {2.5, 2.2}, {-0.3, 1.7}});
  const Slice t = check_convex(task, 0.3);
  CHECK(t.walls.size() == 7);
  CHECK(t.cells.size() == 9);
}

TEST_CASE("float cells of the peg-in-hole at 0.05: vertical walls of the slot shared exactly",
          "[slice][cells]") {
  const Slice s = compute_slice(default_task(), 0.05);
  REQUIRE_FALSE(s.uncertain);
  CHECK(s.free_components == 1);
  CHECK(s.contact_components == 1);
  check_cells(s);
  // The slot's walls are vertical edges of B translated by −R a_i: each is
  // one wall through both of its ends.
  std::size_t shared = 0;
  for (const Wall& w : s.walls) shared += w.vertices.size() >= 2;
  CHECK(shared >= 2);
  CHECK(s.cells.size() == 11);
}

TEST_CASE("float cells: a cavity with a narrow mouth is a second component of G_free",
          "[slice][cells][holes]") {
  Task ring;
  ring.moving = with_eps({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  ring.statics.push_back(with_eps({{0, 0},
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
                                   {0, 10}}));
  const Slice s = compute_slice(ring, 2 * std::atan(0.05));
  REQUIRE_FALSE(s.uncertain);
  CHECK(s.free_components == 2);
  check_cells(s);
  // Four bars around a room, gaps narrower than A: the hole exists only in
  // the union of the objects' C-obstacles.
  Task room;
  room.moving = ring.moving;
  room.statics = {with_eps({{0, 0}, {10, 0}, {10, 1}, {0, 1}}),
                  with_eps({{11, 0}, {12, 0}, {12, 10}, {11, 10}}),
                  with_eps({{2, 11}, {12, 11}, {12, 12}, {2, 12}}),
                  with_eps({{0, 2}, {1, 2}, {1, 12}, {0, 12}})};
  const Slice r = compute_slice(room, 0.3);
  REQUIRE_FALSE(r.uncertain);
  CHECK(r.free_components == 2);
  check_cells(r);
}

TEST_CASE("float cells at a tie: the peg at phi = 0 counts uncertain cell decisions",
          "[slice][cells]") {
  const Slice s = compute_slice(default_task(), Rotation{1.0, 0.0}, 0.0);
  CHECK(s.uncertain);
  // Whatever it decided, the cells are well formed.
  for (const auto& c : s.cells) {
    if (c.bottom >= 0) CHECK(static_cast<std::size_t>(c.bottom) < s.pieces.size());
    if (c.top >= 0) CHECK(static_cast<std::size_t>(c.top) < s.pieces.size());
  }
}
