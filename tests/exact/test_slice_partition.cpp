// The C-items over all orientations (gur::exact::compute_partition).
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "gur/exact/slice.hpp"
#include "gur/exact/slice_partition.hpp"
#include "gur/fast/task.hpp"
#include "task_gen.hpp"

using namespace gur;
using exact::HalfAngle;

namespace {

fast::Polygon poly(std::vector<fast::Vec2> v) {
  fast::Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), 0.001);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

fast::Task triangle_in_square() {
  fast::Task t;
  t.moving = poly({{0, 0}, {2, 0}, {1, 1}});
  t.statics.push_back(poly({{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
  return t;
}

// Whether the orientation φ (a double, away from the ends) lies in the item's
// interval, which runs counter-clockwise from `from` to `to`.
bool covers(const exact::PartitionItem& item, double phi) {
  if (item.full_circle) return true;
  const double a = item.from.phi, b = item.to.phi;
  if (a == b) return false;  // a single orientation
  if (a < b) return a < phi && phi < b;
  return phi > a || phi < b;  // wraps through π
}

double distance_to_ends(const exact::Partition& p, double phi) {
  double d = INFINITY;
  for (const auto& c : p.critical) {
    const double e = std::remainder(phi - c.t.phi, 2 * std::numbers::pi);
    d = std::min(d, std::fabs(e));
  }
  return d;
}

// The pieces of the slice at t, as "signature" strings, against the items
// whose interval contains φ(t): the same multiset.
void check_items_match_slice(const fast::Task& task, const exact::Partition& p,
                             const HalfAngle& t) {
  const exact::Slice s = exact::compute_slice(task, t);
  std::map<std::string, int> from_slice, from_items;
  for (const auto& piece : s.pieces) {
    ++from_slice[std::string(piece.kind == exact::PieceKind::boundary ? "boundary " : "channel ") +
                 exact::cedge_label(piece.contacts) + " " +
                 exact::cedge_label(s.vertices[piece.source].contacts) + " " +
                 exact::cedge_label(s.vertices[piece.target].contacts)];
  }
  for (const auto& item : p.items) {
    if (!covers(item, t.phi())) continue;
    ++from_items[std::string(item.kind == exact::PieceKind::boundary ? "boundary " : "channel ") +
                 exact::cedge_label(item.face) + " " + exact::cedge_label(item.edge_from) + " " +
                 exact::cedge_label(item.edge_to)];
  }
  RC_ASSERT(from_slice == from_items);
}

}  // namespace

TEST_CASE("convex-convex: the critical orientations are the parallel-edge ones", "[partition]") {
  const exact::Partition p = exact::compute_partition(triangle_in_square());
  // Edge directions of the triangle: 0, 3π/4, −3π/4; of the square: 0, ±π/2, π.
  // Parallel when φ ∈ {0, ±π/4, ±π/2, ±3π/4, π}.
  REQUIRE(p.critical.size() == 8);
  std::vector<double> phis;
  for (const auto& c : p.critical) phis.push_back(c.t.phi);
  std::sort(phis.begin(), phis.end());
  for (std::size_t i = 0; i < 8; ++i) {
    CHECK(phis[i] == Approx(-3 * std::numbers::pi / 4 + i * std::numbers::pi / 4).margin(1e-12));
  }
  // t = ∞ first, then increasing t; tan(π/8) = √2 − 1 is a root of t² + 2t − 1.
  CHECK(p.critical.front().t.infinite);
  int irrational = 0;
  for (const auto& c : p.critical) {
    const bool parallel = std::find(c.events.begin(), c.events.end(),
                                    exact::EventKind::parallel_edges) != c.events.end();
    CHECK((parallel || c.t.infinite));
    if (!c.t.infinite && !c.t.rational) {
      ++irrational;
      REQUIRE(c.t.polynomial.size() == 3);
      CHECK(c.t.polynomial[2] == "1");
      CHECK((c.t.polynomial[0] == "-1"));
      CHECK((c.t.polynomial[1] == "2" || c.t.polynomial[1] == "-2"));
      CHECK(c.t.lo.value <= c.t.t);
      CHECK(c.t.t <= c.t.hi.value);
    }
  }
  CHECK(irrational == 4);
  CHECK(p.samples.size() == 8);
  // Between critical orientations the sum is a convex 7-gon (3 + 4 edges);
  // at each parallel orientation one edge pair merges: items cover each
  // open interval with 7 boundary pieces.
  for (const HalfAngle& s : p.samples) {
    int n = 0;
    for (const auto& item : p.items) n += covers(item, s.phi());
    CHECK(n == 7);
  }
  // At φ = 0 exactly (rational), the bottom edges coincide: a C-item at that
  // orientation only, realizing two contacts at once.
  const auto at_zero =
      std::count_if(p.items.begin(), p.items.end(), [](const exact::PartitionItem& c) {
        return c.from_closed && c.to_closed && c.from.rational && c.from.value.str() == "0" &&
               c.face.size() == 2;
      });
  CHECK(at_zero >= 1);
  const std::string table = exact::citem_table(p);
  CHECK(table.rfind("kind\tface\tedge_from\tedge_to\tfrom\tto\tphi_from\tphi_to\n", 0) == 0);
  CHECK(std::count(table.begin(), table.end(), '\n') == static_cast<long>(p.items.size()) + 1);
}

TEST_CASE("peg-in-hole: critical orientations, the double contacts at 0, items match slices",
          "[partition][peg]") {
  const fast::Task task = fast::default_task();
  const exact::Partition p = exact::compute_partition(task);
  INFO(exact::citem_table(p));
  // φ = 0 and ±π/2 are critical (edges parallel), and so is φ = π.
  for (const char* t : {"0", "1", "-1"}) {
    CHECK(std::any_of(
        p.critical.begin(), p.critical.end(),
        [&](const exact::CriticalOrientation& c) { return c.t.rational && c.t.value.str() == t; }));
  }
  CHECK(std::any_of(p.critical.begin(), p.critical.end(),
                    [](const exact::CriticalOrientation& c) { return c.t.infinite; }));
  // The right wall of the slot at φ = 0: an item of the two contacts at once.
  CHECK(std::any_of(p.items.begin(), p.items.end(), [](const exact::PartitionItem& c) {
    return c.from.rational && c.from.value.str() == "0" && c.from_closed && c.to_closed &&
           exact::cedge_label(c.face) == "{A:A.e1-B0.v3,B:A.v1-B0.e3}";
  }));
  // Symmetric task: critical orientations come in pairs ±φ.
  for (const auto& c : p.critical) {
    if (c.t.infinite) continue;
    CHECK(
        std::any_of(p.critical.begin(), p.critical.end(), [&](const exact::CriticalOrientation& d) {
          return !d.t.infinite && std::fabs(d.t.phi + c.t.phi) < 1e-12;
        }));
  }
  // At orientations away from the critical ones the items present are
  // exactly the slice's pieces.
  for (const HalfAngle& t : {HalfAngle::near(0.05, 1e-9), HalfAngle::of("1/3"),
                             HalfAngle::of("-7/2"), HalfAngle::of("12")}) {
    INFO("t = " << t.str());
    REQUIRE(distance_to_ends(p, t.phi()) > 1e-6);
    check_items_match_slice(task, p, t);
  }
  CHECK(p.stats.slices >= p.samples.size());
}

TEST_CASE("random small tasks: the C-items at any orientation are the slice's pieces",
          "[partition][random]") {
  rc::prop(
      "for a random task of small polygons and a random rational t away from the "
      "critical orientations, the items covering phi(t) equal the pieces of the exact "
      "slice at t",
      [] {
        fast::Task task;
        const bool snap = *rc::gen::arbitrary<bool>();
        task.moving = *gur::testing::star_polygon({0.0, 0.0}, 1.0, 3, 4, snap);
        task.statics.push_back(*gur::testing::star_polygon({0.5, -2.0}, 1.0, 3, 4, snap));
        const exact::Partition p = exact::compute_partition(task);
        RC_LOG() << exact::citem_table(p);
        const int num = *rc::gen::inRange(-60, 61);
        const int den = *rc::gen::inRange(1, 13);
        const HalfAngle t = HalfAngle::of(std::to_string(num) + "/" + std::to_string(den));
        RC_PRE(distance_to_ends(p, t.phi()) > 1e-9);
        check_items_match_slice(task, p, t);
      });
}

// ---------------------------------------------------------------------------
// Extreme scales (docs/cell-partition.md §12.1): the task scaled by 1e±100…1e±300 has the same
// slices (up to the scale) and the same partition. Before, the exact sweep
// crashed at 1e200 (interval filters overflowing).

namespace {

fast::Task scaled(const fast::Task& t, double f) {
  fast::Task s = t;
  const auto sc = [&](fast::Polygon& p) {
    for (auto& v : p.vertices) v = {v.x * f, v.y * f};
    for (double& e : p.eps) e *= f;
    for (double& e : p.eps_t) e *= f;
  };
  sc(s.moving);
  for (auto& b : s.statics) sc(b);
  return s;
}

}  // namespace

TEST_CASE("exact slice at extreme scales: the same pieces and contacts as the peg's",
          "[slice][scale]") {
  const fast::Task peg = fast::default_task();
  const exact::HalfAngle t = exact::HalfAngle::near(0.05);
  const exact::Slice ref = exact::compute_slice(peg, t);
  for (const double f : {1e200, 1e300, 0x1p600, 1e-300}) {
    CAPTURE(f);
    const exact::Slice s = exact::compute_slice(scaled(peg, f), t);
    REQUIRE(s.pieces.size() == ref.pieces.size());
    for (std::size_t i = 0; i < s.pieces.size(); ++i) {
      CHECK(exact::piece_signature(s, s.pieces[i]) == exact::piece_signature(ref, ref.pieces[i]));
    }
    CHECK(s.cells.size() == ref.cells.size());
    CHECK(s.free_components == ref.free_components);
    // The vertices are the peg's, times f (exactly when f is a power of 2).
    if (f == 0x1p600) {
      for (std::size_t i = 0; i < s.vertices.size(); ++i) {
        CHECK(s.vertices[i].p.x.value == std::ldexp(ref.vertices[i].p.x.value, 600));
      }
    }
    for (const auto& v : s.vertices) {
      CHECK(std::isfinite(v.p.x.value));
      CHECK(std::isfinite(v.p.y.value));
    }
  }
}

TEST_CASE("exact partition at extreme scales: the peg's critical orientations and items",
          "[partition][scale]") {
  const fast::Task peg = fast::default_task();
  const exact::Partition ref = exact::compute_partition(peg);
  // Powers of two: the same task exactly, up to the scale, so the same event
  // polynomials (homogeneous in the coordinates, made primitive) and the
  // same table, digit for digit.
  for (const double f : {0x1p1000, 0x1p-1000}) {
    CAPTURE(f);
    const exact::Partition p = exact::compute_partition(scaled(peg, f));
    CHECK(exact::citem_table(p) == exact::citem_table(ref));
    CHECK(p.stats.candidate_roots == ref.stats.candidate_roots);
  }
  // Decimal factors round the coordinates (5.2·1e300 is not exactly 5.2
  // times 1e300): nearly the same task, the same structure.
  for (const double f : {1e300, 1e-300}) {
    CAPTURE(f);
    const exact::Partition p = exact::compute_partition(scaled(peg, f));
    REQUIRE(p.critical.size() == ref.critical.size());
    for (std::size_t i = 0; i < p.critical.size(); ++i) {
      CHECK(std::fabs(p.critical[i].t.phi - ref.critical[i].t.phi) < 1e-9);
      CHECK(p.critical[i].events == ref.critical[i].events);
    }
    REQUIRE(p.items.size() == ref.items.size());
    for (std::size_t i = 0; i < p.items.size(); ++i) {
      CHECK(p.items[i].face == ref.items[i].face);
      CHECK(p.items[i].edge_from == ref.items[i].edge_from);
      CHECK(p.items[i].edge_to == ref.items[i].edge_to);
      CHECK(p.items[i].from_closed == ref.items[i].from_closed);
    }
    CHECK(p.stats.candidate_roots == ref.stats.candidate_roots);
  }
}

TEST_CASE("exact partition under a budget: a deadline in the past stops it, typed",
          "[partition][budget]") {
  fast::Budget b;
  b.deadline = fast::Budget::Clock::now() - std::chrono::seconds(1);
  try {
    (void)exact::compute_partition(fast::default_task(), b);
    FAIL("no BudgetExceeded");
  } catch (const fast::BudgetExceeded& e) {
    CHECK(std::string(e.what()).find("deadline") != std::string::npos);
    CHECK(std::string(e.where().stage) == "parallel-edge events");
  }
  // A hook that stops at the first check of the slices stage.
  fast::Budget h;
  std::size_t calls = 0;
  h.progress = [&](const fast::Progress& p) {
    ++calls;
    return std::string(p.stage) != "exact slices";
  };
  try {
    (void)exact::compute_partition(fast::default_task(), h);
    FAIL("no BudgetExceeded");
  } catch (const fast::BudgetExceeded& e) {
    CHECK(std::string(e.where().stage) == "exact slices");
    CHECK(e.where().total == 24);
  }
  CHECK(calls > 9000);  // at least one per event polynomial
  // A generous budget changes nothing.
  fast::Budget g;
  g.deadline = fast::Budget::Clock::now() + std::chrono::hours(1);
  CHECK(exact::citem_table(exact::compute_partition(fast::default_task(), g)) ==
        exact::citem_table(exact::compute_partition(fast::default_task())));
}
