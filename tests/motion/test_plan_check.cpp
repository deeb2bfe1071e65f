// gur::motion::check_plan on the default task: the default insertion plan
// fits, and each kind of misfit is reported at its JSON path.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "gur/fast/task.hpp"
#include "gur/motion/plan_check.hpp"

using gur::fast::Config;
using gur::fast::Contact;
using gur::motion::contact_holds;
using gur::motion::overlaps_obstacle;
using gur::motion::Plan;
using gur::motion::PlanIssue;
using gur::motion::Segment;
using gur::motion::SegmentKind;

namespace {

Contact c(const char* label) {
  const auto x = gur::fast::parse_label(label);
  REQUIRE(x);
  return *x;
}

Segment carc(std::vector<const char*> face, std::vector<const char*> from,
             std::vector<const char*> to, Config a, Config b) {
  Segment s;
  s.kind = SegmentKind::carc;
  for (const char* l : face) s.contacts.push_back(c(l));
  for (const char* l : from) s.edge_from.push_back(c(l));
  for (const char* l : to) s.edge_to.push_back(c(l));
  s.n_i = a;
  s.n_g = b;
  return s;
}

Segment free_motion(Config a, Config b) {
  Segment s;
  s.n_i = a;
  s.n_g = b;
  return s;
}

// The default task's insertion, as gur plan finds it.
Plan insertion() {
  const double w = -0.20000000000000018;  // -5.2 + 5 in doubles, exactly
  Plan p;
  p.task = "peg-in-hole";
  p.length = 40.311288741492746;
  p.segments = {
      free_motion({-15, 10, 0}, {-15, 0, 0}),
      carc({"B:A.v0-B0.e6", "B:A.v1-B0.e6"}, {"A:A.e0-B0.v7"}, {"A:A.e0-B0.v6"}, {-15, 0, 0},
           {-10.2, 0, 0}),
      carc({"A:A.e0-B0.v6", "B:A.v0-B0.e6"}, {"B:A.v1-B0.e6"}, {"A:A.e3-B0.v6", "B:A.v0-B0.e5"},
           {-10.2, 0, 0}, {w, 0, 0}),
      carc({"A:A.e3-B0.v6", "B:A.v0-B0.e5"}, {"A:A.e0-B0.v6", "B:A.v0-B0.e6"},
           {"B:A.v0-B0.e4", "B:A.v1-B0.e4"}, {w, 0, 0}, {w, -15, 0}),
      carc({"B:A.v0-B0.e4", "B:A.v1-B0.e4"}, {"A:A.e3-B0.v6", "B:A.v0-B0.e5"},
           {"A:A.e1-B0.v3", "B:A.v1-B0.e3"}, {w, -15, 0}, {0, -15, 0}),
  };
  return p;
}

std::string list(const std::vector<PlanIssue>& is) {
  std::string s;
  for (const auto& i : is) s += "  " + i.path + ": " + i.message + "\n";
  return s;
}

}  // namespace

TEST_CASE("check_plan: the default insertion fits the default task", "[plan_check]") {
  const auto issues = check_plan(insertion(), gur::fast::default_task());
  INFO(list(issues));
  CHECK(issues.empty());
}

TEST_CASE("check_plan: an unknown contact is named at its path", "[plan_check]") {
  Plan p = insertion();
  p.segments[3].contacts[1] = c("B:A.v9-B0.e5");
  const auto issues = check_plan(p, gur::fast::default_task());
  INFO(list(issues));
  REQUIRE(issues.size() == 1);
  CHECK(issues[0].path == "segments[3].contacts[1]");
  CHECK_THAT(issues[0].message, Catch::Matchers::Contains("does not exist") &&
                                    Catch::Matchers::Contains("A has 4 vertices"));
}

TEST_CASE("check_plan: a contact that does not hold at n_i", "[plan_check]") {
  Plan p = insertion();
  p.segments[1].contacts = {c("B:A.v0-B0.e4")};
  const auto issues = check_plan(p, gur::fast::default_task());
  INFO(list(issues));
  REQUIRE_FALSE(issues.empty());
  CHECK(issues[0].path == "segments[1].n_i");
  CHECK_THAT(issues[0].message, Catch::Matchers::Contains("does not hold"));
}

TEST_CASE("check_plan: a C-arc inside the C-obstacle is no C-item", "[plan_check]") {
  // v0 on the hole's bottom edge with the peg pushed into the right wall.
  Plan p;
  p.task = "peg-in-hole";
  p.length = 40;
  p.segments = {carc({"B:A.v0-B0.e4"}, {}, {}, {5, -15, 0}, {6, -15, 0})};
  const auto issues = check_plan(p, gur::fast::default_task());
  INFO(list(issues));
  REQUIRE_FALSE(issues.empty());
  CHECK(issues[0].path == "segments[0].n_i");
  CHECK_THAT(issues[0].message, Catch::Matchers::Contains("inside the nominal C-obstacle"));
}

TEST_CASE("check_plan: a C-arc over two C-items, or missing a contact of its item",
          "[plan_check]") {
  const auto task = gur::fast::default_task();
  SECTION("across the C-edge at x = -10.2") {
    Plan p;
    p.task = "peg-in-hole";
    p.segments = {carc({"B:A.v0-B0.e6"}, {}, {}, {-15, 0, 0}, {-5, 0, 0})};
    const auto issues = check_plan(p, task);
    INFO(list(issues));
    REQUIRE_FALSE(issues.empty());
    CHECK(issues[0].path == "segments[0].contacts");
    CHECK_THAT(issues[0].message, Catch::Matchers::Contains("holds too"));
  }
  SECTION("the arc leaves the edge of one of its contacts") {
    Plan p;
    p.task = "peg-in-hole";
    p.segments = {carc({"B:A.v0-B0.e6", "B:A.v1-B0.e6"}, {}, {}, {-15, 0, 0}, {-5, 0, 0})};
    const auto issues = check_plan(p, task);
    INFO(list(issues));
    REQUIRE_FALSE(issues.empty());
    CHECK(issues[0].path == "segments[0].n_g");
  }
}

TEST_CASE("check_plan: a free motion through the C-obstacle", "[plan_check]") {
  Plan p = insertion();
  // Straight from above the left surface to the bottom of the hole.
  p.segments = {free_motion({-15, 10, 0}, {0, -15, 0})};
  const auto issues = check_plan(p, gur::fast::default_task());
  INFO(list(issues));
  REQUIRE(issues.size() == 1);
  CHECK(issues[0].path == "segments[0]");
  CHECK_THAT(issues[0].message, Catch::Matchers::Contains("passes through the nominal C-obstacle"));
}

TEST_CASE("check_plan: plan-level findings", "[plan_check]") {
  Plan p = insertion();
  p.task = "other";
  p.length = -1;
  p.segments[2].n_i.x = -10.3;
  const auto issues = check_plan(p, gur::fast::default_task());
  INFO(list(issues));
  REQUIRE(issues.size() >= 3);
  CHECK(issues[0].path == "task");
  CHECK(issues[1].path == "length");
  CHECK(issues[2].path == "segments[2].n_i");
  CHECK(check_plan(Plan{}, gur::fast::default_task(), {.check_task_name = false}) ==
        std::vector<PlanIssue>{{"segments", "a plan has at least one segment"}});
}

TEST_CASE("check_plan: contact_holds and overlaps_obstacle", "[plan_check]") {
  const auto task = gur::fast::default_task();
  const double tol = gur::motion::plan_tolerance(task);
  CHECK(tol == 1e-9 * 40);  // the peg is 40 long
  CHECK(contact_holds(task, c("B:A.v0-B0.e5"), {-0.2, -7, 0}, tol).holds);
  CHECK_FALSE(contact_holds(task, c("B:A.v0-B0.e5"), {-0.2, 1, 0}, tol).holds);  // beyond the edge
  CHECK_FALSE(contact_holds(task, c("B:A.v0-B0.e5"), {-0.1, -7, 0}, tol).holds);
  CHECK_FALSE(overlaps_obstacle(task, {-0.2, -7, 0}, tol));  // against the wall: touching
  CHECK_FALSE(overlaps_obstacle(task, {0, 5, 0}, tol));      // free
  CHECK(overlaps_obstacle(task, {0, -16, 0}, tol));          // into the bottom
  CHECK(overlaps_obstacle(task, {-0.3, -7, 0}, tol));        // into the wall
  CHECK(overlaps_obstacle(task, {-15, -1, 0}, tol));         // into the top surface
}
