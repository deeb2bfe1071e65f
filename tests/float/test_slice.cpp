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
