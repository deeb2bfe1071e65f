// The cross-check of the float C-slice and C-item list against the exact
// ones (gur::compare::check_slice, check_partition, slice_campaign).
//
// Under a sanitizer build the campaign is cut: GUR_SLICE_TEST_SCALE (an
// environment variable, default 1; e.g. 0.25) scales its case counts.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <string>

#include "gur/compare/slice_check.hpp"
#include "gur/exact/slice.hpp"
#include "gur/exact/slice_partition.hpp"
#include "gur/fast/slice.hpp"
#include "gur/fast/slice_partition.hpp"
#include "gur/fast/task.hpp"

using namespace gur;
using compare::SliceQuantity;

namespace {

double scale() {
  const char* s = std::getenv("GUR_SLICE_TEST_SCALE");
  if (!s) return 1.0;
  const double v = std::atof(s);
  return v > 0 ? v : 1.0;
}

std::string why(const compare::SliceReport& r) {
  std::string s;
  for (const auto& v : r.violations) s += v + "\n";
  return s;
}

fast::Polygon with_eps(std::vector<fast::Vec2> v) {
  fast::Polygon p;
  p.vertices = std::move(v);
  p.eps.assign(p.vertices.size(), 0.001);
  p.eps_t.assign(p.vertices.size(), 0.0);
  return p;
}

}  // namespace

TEST_CASE("the exact and float partitions of the default peg-in-hole agree",
          "[slice_check][partition][peg]") {
  const fast::Task task = fast::default_task();
  const exact::Partition ex = exact::compute_partition(task);
  const fast::Partition fl = fast::compute_partition(task);
  const compare::SliceReport r = compare::check_partition(task, ex, fl, "peg-in-hole");
  INFO(why(r));
  CHECK(r.ok());
  // Every float critical orientation and every exact one whose sides
  // differ (all 12 here) is certified; nothing is left uncertain.
  const auto& crit = r[SliceQuantity::partition_critical];
  CHECK(crit.checks == 24);
  CHECK(crit.certified == 24);
  const auto& items = r[SliceQuantity::partition_items];
  CHECK(items.checks == fl.items.size());
  CHECK(items.certified == fl.items.size());
  CHECK(items.uncertain == 0);
  // The float slices at the exact samples agree with the exact ones.
  CHECK(r[SliceQuantity::slice_pieces].checks == ex.samples.size());
  CHECK(r[SliceQuantity::slice_pieces].certified == ex.samples.size());
  CHECK(r[SliceQuantity::slice_cells].violations == 0);
  CHECK(r[SliceQuantity::slice_cells].certified > 0);
}

TEST_CASE("peg-in-hole slices: certified away from the ties, uncertain at phi = 0",
          "[slice_check][peg]") {
  const fast::Task task = fast::default_task();
  const auto at = compare::check_slice(task, exact::HalfAngle::near(0.05, 1e-9), true, "peg");
  INFO(why(at));
  CHECK(at.ok());
  CHECK(at[SliceQuantity::slice_pieces].certified == 1);
  CHECK(at[SliceQuantity::slice_cells].certified == 11);
  CHECK(at[SliceQuantity::slice_free_graph].certified == 1);
  CHECK(at[SliceQuantity::slice_contact_graph].certified == 1);
  CHECK(at[SliceQuantity::slice_minkowski].certified == 1);
  const auto zero = compare::check_slice(task, exact::HalfAngle::of("0"), true, "peg");
  CHECK(zero.ok());
  CHECK(zero[SliceQuantity::slice_pieces].uncertain == 1);
  CHECK(zero[SliceQuantity::slice_minkowski].certified == 1);
}

TEST_CASE("the slice check finds a wrong float slice", "[slice_check]") {
  const fast::Task task = fast::default_task();
  const exact::Slice ex = exact::compute_slice(task, exact::HalfAngle::near(0.05, 1e-9));
  const compare::FloatRotation fr = compare::float_rotation(ex);
  const fast::Slice good = fast::compute_slice(task, fr.r, fr.err);
  REQUIRE(compare::check_slice(ex, good).ok());
  {
    fast::Slice bad = good;  // a vertex moved by ten times its bound
    const std::uint32_t v = bad.pieces.front().source;
    bad.vertices[v].p.x += 10 * bad.vertices[v].err + 1e-12;
    const auto r = compare::check_slice(ex, bad);
    CHECK(r[SliceQuantity::slice_vertices].violations == 1);
  }
  {
    fast::Slice bad = good;  // a piece missing
    bad.pieces.pop_back();
    const auto r = compare::check_slice(ex, bad);
    CHECK(r[SliceQuantity::slice_pieces].violations == 1);
  }
  {
    fast::Slice bad = good;  // two cells swapped bottom and top
    REQUIRE(bad.cells.size() > 2);
    std::swap(bad.cells[1].bottom, bad.cells[1].top);
    const auto r = compare::check_slice(ex, bad);
    CHECK(r[SliceQuantity::slice_cells].violations >= 1);
  }
  {
    fast::Slice bad = good;  // an arc of G_free missing
    bad.free_adjacency.pop_back();
    const auto r = compare::check_slice(ex, bad);
    CHECK(r[SliceQuantity::slice_free_graph].violations == 1);
  }
}

TEST_CASE("the partition check finds a wrong float partition", "[slice_check][partition]") {
  fast::Task task;
  task.moving = with_eps({{0, 0}, {2, 0}, {1, 1}});
  task.statics.push_back(with_eps({{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
  const exact::Partition ex = exact::compute_partition(task);
  const fast::Partition good = fast::compute_partition(task);
  const auto ok = compare::check_partition(task, ex, good, "triangle in a square");
  INFO(why(ok));
  REQUIRE(ok.ok());
  CHECK(ok[SliceQuantity::partition_critical].certified == 16);
  {
    fast::Partition bad = good;  // a critical orientation moved off
    for (auto& b : bad.breakpoints) {
      if (b.critical && b.exact == fast::AxisAngle::none) {
        b.lo += 1e-3;
        b.hi += 1e-3;
        b.phi += 1e-3;
        break;
      }
    }
    CHECK(compare::check_partition(task, ex, bad)[SliceQuantity::partition_critical].violations >=
          1);
  }
  {
    fast::Partition bad = good;  // a C-item missing
    bad.items.pop_back();
    CHECK(compare::check_partition(task, ex, bad)[SliceQuantity::partition_items].violations == 1);
  }
}

TEST_CASE("slice campaign: no violation on any family", "[slice_check][campaign]") {
  compare::SliceCampaignOptions o;
  o.seed = 20240611;
  o.slices_per_family = static_cast<std::uint64_t>(std::max(2.0, 12 * scale()));
  o.partitions_per_family = scale() < 1 ? 0 : 1;
  o.minkowski = true;
  o.minkowski_every = 4;
  const compare::SliceCampaignReport r = compare::slice_campaign(o);
  INFO(compare::format_slice_report(r));
  CHECK(r.total.ok());
  // Generic families are certified nearly always.
  for (const auto f : {compare::SliceFamily::convex_convex, compare::SliceFamily::random_simple,
                       compare::SliceFamily::several_objects, compare::SliceFamily::holes}) {
    const auto& p = r.families[static_cast<std::size_t>(f)][SliceQuantity::slice_pieces];
    CHECK(p.checks >= o.slices_per_family);
    CHECK(p.certified * 10 >= p.checks * 8);
  }
  // The degenerate family exercises the ties: some slices are uncertain.
  CHECK(r.families[static_cast<std::size_t>(compare::SliceFamily::degenerate)]
                  [SliceQuantity::slice_pieces]
                      .uncertain > 0);
}
