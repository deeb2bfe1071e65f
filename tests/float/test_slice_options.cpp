// SliceOptions: the float slice without the vertical decomposition of C_free
// is the full slice's C_contact (candidates, vertices, pieces, G_contact)
// exactly, with the decomposition's outputs empty and only the boundary's
// uncertain decisions counted.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "gur/fast/slice.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"

using namespace gur::fast;

namespace {

Polygon with_eps(std::vector<Vec2> v) {
  Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), 0.001);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

// A star-shaped n-gon around c: angles 2π(i + jitter_i)/n, radii r·rad_i.
Polygon star(Vec2 c, double r, const std::vector<double>& jitter, const std::vector<double>& rad) {
  std::vector<Vec2> v;
  const std::size_t n = jitter.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double th =
        2 * std::numbers::pi * (static_cast<double>(i) + jitter[i]) / static_cast<double>(n);
    v.push_back({c.x + r * rad[i] * std::cos(th), c.y + r * rad[i] * std::sin(th)});
  }
  return with_eps(v);
}

// The first difference between the full slice's C_contact and `boundary`'s
// (every field bit for bit), or a non-empty decomposition output in
// `boundary`; empty when there is none.
std::string boundary_mismatch(const Slice& full, const Slice& boundary) {
  if (boundary.rotation.c != full.rotation.c || boundary.rotation.s != full.rotation.s ||
      boundary.rotation_err != full.rotation_err || boundary.point_err != full.point_err) {
    return "rotation or point_err";
  }
  if (boundary.candidates.size() != full.candidates.size()) return "candidate count";
  for (std::size_t i = 0; i < full.candidates.size(); ++i) {
    const CFaceSegment &f = full.candidates[i], &b = boundary.candidates[i];
    if (!(b.contact == f.contact) || !(b.source == f.source) || !(b.target == f.target) ||
        b.uncertain != f.uncertain) {
      return "candidate " + std::to_string(i);
    }
  }
  if (boundary.vertices.size() != full.vertices.size()) return "vertex count";
  for (std::size_t i = 0; i < full.vertices.size(); ++i) {
    const SliceVertex &f = full.vertices[i], &b = boundary.vertices[i];
    if (!(b.p == f.p) || b.err != f.err || b.contacts != f.contacts) {
      return "vertex " + std::to_string(i);
    }
  }
  if (boundary.pieces.size() != full.pieces.size()) return "piece count";
  for (std::size_t i = 0; i < full.pieces.size(); ++i) {
    const ContactPiece &f = full.pieces[i], &b = boundary.pieces[i];
    if (b.source != f.source || b.target != f.target || !(b.contact == f.contact) ||
        b.uncertain != f.uncertain) {
      return "piece " + std::to_string(i);
    }
  }
  if (boundary.contact_adjacency.size() != full.contact_adjacency.size()) return "G_contact size";
  for (std::size_t i = 0; i < full.contact_adjacency.size(); ++i) {
    const ContactAdjacency &f = full.contact_adjacency[i], &b = boundary.contact_adjacency[i];
    if (b.a != f.a || b.b != f.b || b.vertex != f.vertex)
      return "G_contact arc " + std::to_string(i);
  }
  if (boundary.contact_components != full.contact_components) return "contact_components";
  if (!boundary.walls.empty() || !boundary.cells.empty() || !boundary.free_adjacency.empty() ||
      boundary.free_components != 0 || boundary.uncertain_cell_decisions != 0) {
    return "a decomposition output is not empty";
  }
  if (boundary.uncertain_decisions != full.uncertain_decisions - full.uncertain_cell_decisions) {
    return "uncertain_decisions is not the boundary's";
  }
  if (boundary.uncertain != (boundary.uncertain_decisions > 0)) return "uncertain flag";
  return {};
}

constexpr SliceOptions kBoundaryOnly{.decompose_free = false};

}  // namespace

TEST_CASE("float slice without the decomposition: the peg-in-hole's C_contact is the full slice's",
          "[slice]") {
  const Task task = default_task();
  // φ = 0.05 is certified; φ = 0 is the tie (edges along edges), uncertain,
  // with uncertain decisions in the decomposition too.
  const Slice full005 = compute_slice(task, 0.05);
  REQUIRE_FALSE(full005.uncertain);
  REQUIRE_FALSE(full005.cells.empty());
  REQUIRE(boundary_mismatch(full005, compute_slice(task, 0.05, kBoundaryOnly)).empty());

  const Slice full0 = compute_slice(task, Rotation{1.0, 0.0}, 0.0);
  REQUIRE(full0.uncertain);
  REQUIRE(full0.uncertain_cell_decisions > 0);
  const Slice b0 = compute_slice(task, Rotation{1.0, 0.0}, 0.0, kBoundaryOnly);
  REQUIRE(boundary_mismatch(full0, b0).empty());
  REQUIRE(b0.uncertain);  // the boundary's own ties remain
}

TEST_CASE("float slice without the decomposition: the default options decompose", "[slice]") {
  const Task task = default_task();
  const Slice a = compute_slice(task, 0.3);
  const Slice b = compute_slice(task, 0.3, SliceOptions{});
  REQUIRE_FALSE(a.cells.empty());
  REQUIRE(a.cells.size() == b.cells.size());
  REQUIRE(a.walls.size() == b.walls.size());
  REQUIRE(a.free_components == b.free_components);
  REQUIRE(a.free_components >= 1);
}

TEST_CASE("float slice without the decomposition: random star-shaped tasks", "[slice][property]") {
  rc::prop("the slice without the decomposition has exactly the full slice's C_contact", [] {
    const auto na = *rc::gen::inRange<std::size_t>(3, 9);
    const auto nb = *rc::gen::inRange<std::size_t>(3, 11);
    const auto unit = [](std::size_t n) {
      return *rc::gen::container<std::vector<double>>(
          n, rc::gen::map(rc::gen::inRange(0, 1000), [](int k) { return k / 1000.0; }));
    };
    std::vector<double> ra = unit(na), rb = unit(nb);
    for (double& r : ra) r = 0.4 + 0.6 * r;
    for (double& r : rb) r = 0.4 + 0.6 * r;
    std::vector<double> ja = unit(na), jb = unit(nb);
    for (double& j : ja) j *= 0.45;
    for (double& j : jb) j *= 0.45;
    Task task;
    task.moving = star({0.0, 0.5}, 1.0, ja, ra);
    task.statics.push_back(star({0.3, -1.5}, 1.5, jb, rb));
    RC_PRE(!has_errors(validate(task)));
    const double phi = *rc::gen::inRange(-3141, 3142) / 1000.0;
    const std::string diff =
        boundary_mismatch(compute_slice(task, phi), compute_slice(task, phi, kBoundaryOnly));
    RC_LOG() << diff;
    RC_ASSERT(diff.empty());
  });
}
