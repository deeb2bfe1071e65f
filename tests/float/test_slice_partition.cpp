// The float C-item list on its own (its cross-check against the exact
// partition is in tests/compare/test_slice_check.cpp).
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "gur/fast/slice.hpp"
#include "gur/fast/slice_partition.hpp"
#include "gur/fast/task.hpp"
#include "task_gen.hpp"

using namespace gur::fast;
using std::numbers::pi;

namespace {

Polygon with_eps(std::vector<Vec2> v) {
  Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), 0.001);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

std::string sig(const std::vector<Contact>& face, const std::vector<Contact>& from,
                const std::vector<Contact>& to) {
  std::string s;
  for (const auto* cs : {&face, &from, &to}) {
    s += '|';
    for (const Contact& c : *cs) s += label(c) + ' ';
  }
  return s;
}

// Whether φ lies in the open interval from a to b counter-clockwise.
bool in_open(double phi, double a, double b) {
  const auto norm = [](double x) {
    while (x < 0) x += 2 * pi;
    while (x >= 2 * pi) x -= 2 * pi;
    return x;
  };
  const double span = norm(b - a), off = norm(phi - a);
  return span == 0 ? off != 0 : (off > 0 && off < span);
}

// The signatures of the items present at φ (φ inside an interval).
std::multiset<std::string> items_at(const Partition& p, double phi) {
  std::multiset<std::string> out;
  for (const auto& it : p.items) {
    if (it.full_circle || in_open(phi, p.breakpoints[it.from].phi, p.breakpoints[it.to].phi)) {
      out.insert(sig(it.face, it.edge_from, it.edge_to));
    }
  }
  return out;
}

std::multiset<std::string> slice_at(const Slice& s) {
  std::multiset<std::string> out;
  for (const auto& p : s.pieces) {
    out.insert(sig({p.contact}, s.vertices[p.source].contacts, s.vertices[p.target].contacts));
  }
  return out;
}

// The samples of the partition's intervals, and a few more orientations
// away from every breakpoint.
std::vector<double> probes(const Partition& p) {
  std::vector<double> out = p.samples;
  const std::size_t n = p.breakpoints.size();
  for (std::size_t k = 0; k < n; ++k) {
    double a = p.breakpoints[k].hi, b = p.breakpoints[(k + 1) % n].lo;
    if (b <= a) b += 2 * pi;
    for (const double f : {0.1, 0.9}) out.push_back(a + f * (b - a));
  }
  return out;
}

}  // namespace

TEST_CASE("float partition of the peg-in-hole: the 12 critical orientations, all certified",
          "[partition][float][peg]") {
  const Partition p = compute_partition(default_task());
  CHECK_FALSE(p.uncertain);
  const std::vector<std::uint32_t> crit = p.critical();
  REQUIRE(crit.size() == 12);
  // The axis-aligned ones are proved exact; the others are simple roots.
  std::map<AxisAngle, int> exact;
  std::vector<double> phis;
  for (std::uint32_t k : crit) {
    const Breakpoint& b = p.breakpoints[k];
    CHECK_FALSE(b.multiple);
    CHECK_FALSE(b.uncertain);
    CHECK(b.lo <= b.phi);
    CHECK(b.phi <= b.hi);
    CHECK(b.hi - b.lo < 1e-12);
    ++exact[b.exact];
    phis.push_back(b.phi);
  }
  CHECK(exact[AxisAngle::zero] == 1);
  CHECK(exact[AxisAngle::half_pi] == 1);
  CHECK(exact[AxisAngle::minus_half_pi] == 1);
  CHECK(exact[AxisAngle::pi] == 1);
  CHECK(exact[AxisAngle::none] == 8);
  // The first breakpoint is the half turn; the others increase from there.
  CHECK(p.breakpoints.front().exact == AxisAngle::pi);
  // Mirror symmetry of the task: critical orientations come in ±φ pairs.
  for (double phi : phis) {
    const bool mirrored = std::any_of(phis.begin(), phis.end(), [&](double q) {
      return std::fabs(q + phi) < 1e-12 || std::fabs(std::fabs(q) - pi) < 1e-12;
    });
    CHECK(mirrored);
  }
  // The irrational ones, as the exact partition isolates them (cell-partition.md §6).
  for (const double ref :
       {0.026901389110664168, 0.27824682273479723, 2.863345830854996, 3.114691264479129}) {
    for (const double s : {1.0, -1.0}) {
      const bool found = std::any_of(crit.begin(), crit.end(), [&](std::uint32_t k) {
        return std::fabs(p.breakpoints[k].phi - s * ref) < 1e-12;
      });
      CHECK(found);
    }
  }
  CHECK(p.items.size() == 68);
  for (const auto& it : p.items) CHECK_FALSE(it.uncertain);
}

TEST_CASE(
    "float partition: at any orientation inside an interval, the items present are "
    "the float slice's pieces",
    "[partition][float]") {
  const Task peg = default_task();
  Task convex;
  convex.moving = with_eps({{0, 0}, {2, 0}, {1, 1}});
  convex.statics.push_back(with_eps({{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
  for (const Task* task : {&peg, static_cast<const Task*>(&convex)}) {
    const Partition p = compute_partition(*task);
    for (const double phi : probes(p)) {
      const Slice s = compute_slice(*task, phi);
      if (s.uncertain) continue;
      INFO("phi = " << phi);
      CHECK(items_at(p, phi) == slice_at(s));
    }
  }
}

TEST_CASE("float partition of a triangle in a square: the 8 parallel-edge orientations",
          "[partition][float][convex]") {
  Task task;
  task.moving = with_eps({{0, 0}, {2, 0}, {1, 1}});
  task.statics.push_back(with_eps({{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
  const Partition p = compute_partition(task);
  CHECK_FALSE(p.uncertain);
  const auto crit = p.critical();
  REQUIRE(crit.size() == 8);
  for (std::uint32_t k : crit) {
    const double q = p.breakpoints[k].phi / (pi / 4);
    CHECK(std::fabs(q - std::round(q)) < 1e-12);
    const auto& ev = p.breakpoints[k].events;
    CHECK(std::find(ev.begin(), ev.end(), EventKind::parallel_edges) != ev.end());
  }
  // CB is a convex 7-gon in every interval: 7 items cover each sample.
  for (double phi : p.samples) CHECK(items_at(p, phi).size() == 7);
}

TEST_CASE("float partition: a task with no orientation-dependent event keeps the half turn",
          "[partition][float]") {
  // Whatever the task, φ = π is the first breakpoint and exact.
  Task task;
  task.moving = with_eps({{0, 0}, {1, 0.2}, {0.3, 1}});
  task.statics.push_back(with_eps({{5, 5}, {7, 5.5}, {6, 8}}));
  const Partition p = compute_partition(task);
  REQUIRE_FALSE(p.breakpoints.empty());
  CHECK(p.breakpoints.front().exact == AxisAngle::pi);
  CHECK(p.breakpoints.front().phi == pi);
  CHECK(p.samples.size() == p.breakpoints.size());
  CHECK(p.stats.slices >= p.samples.size());
  const auto table = citem_table(p);
  CHECK(table.rfind("face\tedge_from\tedge_to\tphi_from", 0) == 0);
  CHECK(std::count(table.begin(), table.end(), '\n') ==
        static_cast<std::ptrdiff_t>(p.items.size() + 1));
}

TEST_CASE("float partition on random tasks", "[partition][float][random]") {
  rc::prop(
      "a float partition's items at a sampled orientation are the pieces of the float "
      "slice there whenever that slice is certified",
      [] {
        Task task;
        const bool snap = *rc::gen::arbitrary<bool>();
        task.moving = *gur::testing::star_polygon({0.0, 0.5}, 1.0, 3, 5, snap);
        task.statics.push_back(*gur::testing::star_polygon({0.3, -1.2}, 1.0, 3, 5, snap));
        const Partition p = compute_partition(task);
        RC_CLASSIFY(p.uncertain, "uncertain");
        RC_ASSERT(!p.breakpoints.empty());
        RC_ASSERT(p.breakpoints.front().exact == AxisAngle::pi);
        for (std::size_t k = 0; k < p.samples.size(); ++k) {
          if (p.sample_uncertain[k]) continue;
          const Slice s = compute_slice(task, p.samples[k]);
          RC_ASSERT(items_at(p, p.samples[k]) == slice_at(s));
        }
      });
}

// ---------------------------------------------------------------------------
// Extreme scales (docs/cell-partition.md §12.1): the float partition of the peg scaled by
// 1e±100…1e±300 is the peg's, certified (before, tiny scales never ended: no
// root isolated, the subdivision split monotone stretches down to 2^-40).

namespace {

Task scaled(const Task& t, double f) {
  Task s = t;
  const auto sc = [&](Polygon& p) {
    for (auto& v : p.vertices) v = {v.x * f, v.y * f};
    for (double& e : p.eps) e *= f;
    for (double& e : p.eps_t) e *= f;
  };
  sc(s.moving);
  for (auto& b : s.statics) sc(b);
  return s;
}

}  // namespace

TEST_CASE("float partition at extreme scales: the peg's, certified", "[partition][float][scale]") {
  const Partition ref = compute_partition(default_task());
  for (const double f : {1e100, 1e200, 1e300, 1e-100, 1e-200, 1e-300}) {
    CAPTURE(f);
    const Partition p = compute_partition(scaled(default_task(), f));
    CHECK_FALSE(p.uncertain);
    const auto crit = p.critical(), rc = ref.critical();
    REQUIRE(crit.size() == rc.size());
    for (std::size_t i = 0; i < crit.size(); ++i) {
      CHECK(std::fabs(p.breakpoints[crit[i]].phi - ref.breakpoints[rc[i]].phi) < 1e-9);
      CHECK(p.breakpoints[crit[i]].exact == ref.breakpoints[rc[i]].exact);
    }
    REQUIRE(p.items.size() == ref.items.size());
    for (std::size_t i = 0; i < p.items.size(); ++i) {
      CHECK(sig(p.items[i].face, p.items[i].edge_from, p.items[i].edge_to) ==
            sig(ref.items[i].face, ref.items[i].edge_from, ref.items[i].edge_to));
      CHECK_FALSE(p.items[i].uncertain);
    }
  }
}

TEST_CASE("float partition at a scale that does not normalize exactly: ends, uncertain at worst",
          "[partition][float][scale]") {
  // 1e300 beside a subnormal: no power of two brings the largest magnitude
  // to 1 without losing the subnormal's bits, so the task is solved as given.
  Task t = scaled(default_task(), 1e300);
  t.moving.eps[0] = 4.9e-324;
  t.moving.eps_t[0] = 0.0;
  const auto start = std::chrono::steady_clock::now();
  const Partition p = compute_partition(t);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
  CHECK_FALSE(p.breakpoints.empty());
}

TEST_CASE("float partition under a budget: a deadline in the past stops it, typed",
          "[partition][float][budget]") {
  Budget b;
  b.deadline = Budget::Clock::now() - std::chrono::seconds(1);
  try {
    (void)compute_partition(default_task(), b);
    FAIL("no BudgetExceeded");
  } catch (const BudgetExceeded& e) {
    CHECK(std::string(e.what()).find("deadline") != std::string::npos);
    CHECK(std::string(e.where().stage) == "parallel-edge events");
  }
  Budget h;
  std::size_t calls = 0;
  h.progress = [&](const Progress& p) {
    ++calls;
    return std::string(p.stage) != "slices" || p.done < 3;
  };
  try {
    (void)compute_partition(default_task(), h);
    FAIL("no BudgetExceeded");
  } catch (const BudgetExceeded& e) {
    CHECK(std::string(e.where().stage) == "slices");
    CHECK(e.where().done == 3);
    CHECK(e.where().total == 20);
  }
  CHECK(calls > 100);
  Budget g;
  g.deadline = Budget::Clock::now() + std::chrono::hours(1);
  CHECK(citem_table(compute_partition(default_task(), g)) ==
        citem_table(compute_partition(default_task())));
}
