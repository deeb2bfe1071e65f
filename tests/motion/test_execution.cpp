// One execution in closed loop (motion/include/gur/motion/execution.hpp)
// against the kinematic world of kinematic_world.hpp: the metrics, their
// determinism, and the reading noise's bound.
#include <catch2/catch.hpp>

#include <cmath>

#include "gur/fast/task.hpp"
#include "gur/motion/execution.hpp"
#include "kinematic_world.hpp"

using namespace gur;

namespace {

motion::Plan slide_plan() {
  motion::Plan p;
  motion::Segment approach;
  approach.n_i = {-8.0, 3.0, 0.0};
  approach.n_g = {-8.0, 0.0, 0.0};
  motion::Segment slide;
  slide.kind = motion::SegmentKind::carc;
  slide.contacts = {*fast::parse_label("A:A.e0-B0.v6"), *fast::parse_label("B:A.v0-B0.e6")};
  slide.n_i = approach.n_g;
  slide.n_g = {-3.0, 0.0, 0.0};
  p.segments = {approach, slide};
  return p;
}

/// The default task with its left top surface tilted by `tilt` about x = −15
/// (within the tolerances for |tilt| ≤ 0.003): it rises towards the hole, so
/// the peg's bottom touches the hole's corner B0.v6 only.
fast::Task tilted(double tilt) {
  fast::Task t = fast::default_task();
  for (int v : {6, 7}) t.statics[0].vertices[v].y = tilt * (t.statics[0].vertices[v].x + 15.0);
  return t;
}

motion::ExecutionResult run(bool estimation, double tilt, std::uint64_t seed) {
  motion::ControllerOptions o;
  o.estimation = estimation;
  o.sensing = {2e-3, 1e-5};
  o.observe_shared_faces = true;  // the kinematic world's torque is exact
  const fast::Task nominal = fast::default_task();
  auto c = std::move(motion::Controller::create(nominal, slide_plan(), o).controller);
  REQUIRE(c);
  const fast::Task actual = tilted(tilt);
  motion_test::SurfaceWorld world(actual, slide_plan().segments[0].n_i);
  motion::ExecutionOptions eo;
  eo.reading = {1e-3, 5e-6};
  eo.seed = seed;
  eo.trace = true;
  return motion::execute(nominal, actual, *c, world, eo);
}

}  // namespace

TEST_CASE("execute: the slide over a tilted surface reaches the goal in both modes, soundly") {
  for (bool estimation : {false, true}) {
    const motion::ExecutionResult r = run(estimation, 0.003, 7);
    INFO("estimation " << estimation << " status " << motion::to_string(r.metrics.status));
    CHECK(r.metrics.success);
    CHECK(r.metrics.status == motion::ControlStatus::goal_reached);
    // 3 to go down at 2/s, 5 along at 2/s.
    CHECK(r.metrics.time_to_goal > 3.5);
    CHECK(r.metrics.time_to_goal < 5.0);
    CHECK(r.metrics.force_error_rms > 0.0);
    CHECK(r.metrics.force_error_max >= r.metrics.force_error_rms);
    CHECK(r.metrics.soundness_failures == 0);
    CHECK(r.metrics.cycles == r.trace.size());
    CHECK((r.metrics.observations > 0) == estimation);
  }
}

TEST_CASE("execute: the same seed gives the same run bit for bit, another seed another") {
  const motion::ExecutionResult a = run(true, 0.002, 3), b = run(true, 0.002, 3),
                                c = run(true, 0.002, 4);
  REQUIRE(a.trace.size() == b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    REQUIRE(a.trace[i].actual == b.trace[i].actual);
  }
  CHECK(a.metrics.force_error_rms == b.metrics.force_error_rms);
  CHECK(c.metrics.force_error_rms != a.metrics.force_error_rms);
}

TEST_CASE("ReadingNoise: every reading within δ, some on its boundary, none at δ = 0") {
  motion::ReadingNoise noise({0.01, 0.001}, 5, 0.5);
  const fast::Config c{1.0, 2.0, 0.5};
  int boundary = 0;
  for (int i = 0; i < 1000; ++i) {
    const fast::Config r = noise.read(c);
    const double d = std::hypot(r.x - c.x, r.y - c.y);
    REQUIRE(d <= 0.01);
    REQUIRE(std::abs(r.phi - c.phi) <= 0.001);
    boundary += d > 0.01 * (1 - 1e-12);
  }
  CHECK(boundary > 300);
  motion::ReadingNoise none({0.0, 0.0}, 5, 0.5);
  CHECK(none.read(c) == c);
}

TEST_CASE(
    "ReadingNoise: the rounded reading stays within δ at large coordinates, deterministic per "
    "seed") {
  const fast::SensingTolerance d{1e-4, 1e-5};
  motion::ReadingNoise n1(d, 42, 0.25), n2(d, 42, 0.25);
  int boundary = 0;
  for (int k = 0; k < 2000; ++k) {
    const fast::Config c{-15.0 + 1e-3 * k, 1e6, 1e-3};
    const fast::Config r1 = n1.read(c);
    CHECK(r1 == n2.read(c));
    const long double dx = static_cast<long double>(r1.x) - c.x;
    const long double dy = static_cast<long double>(r1.y) - c.y;
    const long double dist = std::sqrt(dx * dx + dy * dy);
    CHECK(dist <= d.delta_p);
    CHECK(std::fabs(static_cast<long double>(r1.phi) - c.phi) <= d.delta_phi);
    boundary += dist > 0.999L * d.delta_p;
  }
  CHECK(boundary > 300);
}
