// gur::exact::plan_path on the default task: the insertion (approach, the
// slide along the top surface, the two-point contact down the wall, the
// bottom), every C-arc one C-item of the exact partition at phi = 0, and
// the refusals.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "gur/exact/plan.hpp"
#include "gur/exact/slice_partition.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/motion/plan_check.hpp"

using gur::exact::PlanRequest;
using gur::exact::PlanStatus;
using gur::fast::Contact;
using gur::motion::SegmentKind;

namespace {

std::vector<std::string> labels(const std::vector<Contact>& cs) {
  std::vector<std::string> out;
  for (const Contact& c : cs) out.push_back(gur::fast::label(c));
  return out;
}

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

PlanRequest request(gur::fast::Config from, gur::fast::Config to) {
  PlanRequest r;
  r.from = from;
  r.to = to;
  return r;
}

}  // namespace

TEST_CASE("plan_path: the default task's insertion", "[plan]") {
  const auto task = gur::fast::default_task();
  const auto r = plan_path(task, request({-15, 10, 0}, {0, -15, 0}));
  INFO(r.message);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK(r.start == gur::exact::Place::free);
  CHECK(r.goal == gur::exact::Place::contact);
  const auto& s = r.plan.segments;
  REQUIRE(s.size() == 5);
  CHECK(r.plan.task == "peg-in-hole");
  CHECK(r.plan.length == gur::fast::characteristic_length(task.moving));
  // The approach: straight down onto the top surface.
  CHECK(s[0].kind == SegmentKind::free);
  CHECK(s[0].n_i == gur::fast::Config{-15, 10, 0});
  CHECK(s[0].n_g == gur::fast::Config{-15, 0, 0});
  // The slide along the top surface: both bottom corners on it, then the
  // bottom edge on the hole's corner B0.v6.
  CHECK(s[1].kind == SegmentKind::carc);
  CHECK(labels(s[1].contacts) == std::vector<std::string>{"B:A.v0-B0.e6", "B:A.v1-B0.e6"});
  CHECK(s[1].n_g.x == -10.2);
  CHECK(labels(s[2].contacts) == std::vector<std::string>{"A:A.e0-B0.v6", "B:A.v0-B0.e6"});
  // The two-point contact down the left wall: the peg's side against the
  // corner B0.v6, its corner v0 against the wall B0.e5.
  CHECK(labels(s[3].contacts) == std::vector<std::string>{"A:A.e3-B0.v6", "B:A.v0-B0.e5"});
  CHECK(s[3].n_i.y == 0.0);
  CHECK(s[3].n_g.y == -15.0);
  // Along the bottom to the goal.
  CHECK(labels(s[4].contacts) == std::vector<std::string>{"B:A.v0-B0.e4", "B:A.v1-B0.e4"});
  CHECK(s[4].n_g == gur::fast::Config{0, -15, 0});
  CHECK(r.cost == Approx(10 + 14.8 + 15 + 0.2));
  // The edge lists: the contact making the C-edge with contacts[0] first.
  CHECK(labels(s[3].edge_to) == std::vector<std::string>{"B:A.v0-B0.e4", "B:A.v1-B0.e4"});
  CHECK(labels(s[2].edge_from) == std::vector<std::string>{"B:A.v1-B0.e6"});
  // It passes the check gur execute applies.
  CHECK(gur::motion::check_plan(r.plan, task).empty());

  // Every C-arc is one C-item of the exact partition at phi = 0 (its face,
  // and its C-edges as the full contact sets at the ends).
  const auto part = gur::exact::compute_partition(task);
  for (std::size_t k = 1; k < s.size(); ++k) {
    INFO("segment " << k);
    auto face = sorted(labels(s[k].contacts));
    auto from = labels(s[k].edge_from), to = labels(s[k].edge_to);
    from.insert(from.end(), face.begin(), face.end());
    to.insert(to.end(), face.begin(), face.end());
    from = sorted(from);
    to = sorted(to);
    const bool found = std::any_of(part.items.begin(), part.items.end(), [&](const auto& it) {
      if (sorted(labels(it.face)) != face) return false;
      const auto a = sorted(labels(it.edge_from)), b = sorted(labels(it.edge_to));
      const bool edges = (a == from && b == to) || (a == to && b == from);
      const bool at_zero = !it.full_circle && it.from.rational && it.to.rational &&
                           it.from.t == 0.0 && it.to.t == 0.0 && it.from_closed && it.to_closed;
      return edges && (at_zero || it.full_circle);
    });
    CHECK(found);
  }
}

TEST_CASE("plan_path: starts and goals in contact, free goals", "[plan]") {
  const auto task = gur::fast::default_task();
  SECTION("from the wall to the bottom: C-arcs only") {
    const auto r = plan_path(task, request({-0.2, -7, 0}, {0, -15, 0}));
    REQUIRE(r.status == PlanStatus::ok);
    REQUIRE(r.plan.segments.size() == 2);
    CHECK(r.plan.segments[0].kind == SegmentKind::carc);
    CHECK(r.plan.segments[0].n_i == gur::fast::Config{-0.2, -7, 0});
  }
  SECTION("a free goal is left by the departure") {
    const auto r = plan_path(task, request({-15, 10, 0}, {15, 10, 0}));
    REQUIRE(r.status == PlanStatus::ok);
    CHECK(r.plan.segments.front().kind == SegmentKind::free);
    CHECK(r.plan.segments.back().kind == SegmentKind::free);
    CHECK(r.plan.segments.back().n_i == gur::fast::Config{15, 0, 0});
    CHECK(gur::motion::check_plan(r.plan, task).empty());
  }
}

TEST_CASE("plan_path: refusals", "[plan]") {
  const auto task = gur::fast::default_task();
  CHECK(plan_path(task, request({-15, 10, 0}, {0, -30, 0})).status == PlanStatus::goal_inside);
  CHECK(plan_path(task, request({5, -5, 0}, {0, -15, 0})).status == PlanStatus::start_inside);
  CHECK(plan_path(task, request({-15, 10, 0}, {0, -15, 0.5})).status ==
        PlanStatus::orientations_differ);
  CHECK(plan_path(task, request({-15, 10, 0}, {-15, 10, 0})).status ==
        PlanStatus::same_configuration);
  // Two blocks far apart: C_free is connected, C_contact is not, and gur
  // plans no free transfer between contact configurations.
  gur::fast::Task box = task;
  box.statics = {{{{-10, -10}, {10, -10}, {10, 0}, {-10, 0}},
                  std::vector<double>(4, 0.05),
                  std::vector<double>(4, 0.01)},
                 {{{50, -10}, {70, -10}, {70, 0}, {50, 0}},
                  std::vector<double>(4, 0.05),
                  std::vector<double>(4, 0.01)}};
  const auto r = plan_path(box, request({0, 0, 0}, {60, 0, 0}));
  INFO(r.message);
  CHECK(r.status == PlanStatus::not_connected);
}
