// The controller in closed loop with the MuJoCo world (sim/motion_world.hpp):
// a short run on the default task reaches the goal with and without
// estimation, deterministically per seed, with the penetration far below
// the tolerances and covered by the sensing tolerance.
#include <catch2/catch.hpp>

#include "gur/fast/actual.hpp"
#include "gur/fast/task.hpp"
#include "gur/motion/controller.hpp"
#include "gur/motion/execution.hpp"
#include "gur/sim/motion_world.hpp"

using namespace gur;

namespace {

fast::Contact contact(const char* label) { return *fast::parse_label(label); }

/// A short approach and slide along the left top surface.
motion::Plan short_plan() {
  motion::Plan p;
  motion::Segment approach;
  approach.n_i = {-7.0, 0.5, 0.0};
  approach.n_g = {-7.0, 0.0, 0.0};
  motion::Segment slide;
  slide.kind = motion::SegmentKind::carc;
  slide.contacts = {contact("A:A.e0-B0.v6"), contact("B:A.v0-B0.e6")};
  slide.n_i = approach.n_g;
  slide.n_g = {-5.0, 0.0, 0.0};
  p.segments = {approach, slide};
  return p;
}

motion::ExecutionResult run(bool estimation, std::uint64_t seed) {
  const fast::Task nominal = fast::default_task();
  const fast::Task actual = fast::draw_actual_task(nominal, seed).task;
  motion::ControllerOptions o;
  o.estimation = estimation;
  o.sensing = {2e-3, 1e-5};
  auto c = std::move(motion::Controller::create(nominal, short_plan(), o).controller);
  REQUIRE(c);
  // The closed-loop settings of gur execute (docs/execution.md, "Closing
  // the loop"): a light part on a soft damper, no noslip.
  sim::WorldOptions wo;
  wo.kv = 5.0;
  wo.mass = 1e-3;
  wo.noslip_iterations = 0;
  auto w = sim::World::create(actual, short_plan().segments[0].n_i, wo);
  INFO(w.message);
  REQUIRE(w.world);
  sim::MotionWorld world(std::move(w.world), actual);
  motion::ExecutionOptions eo;
  eo.reading = {1e-3, 5e-6};
  eo.seed = seed;
  eo.trace = true;
  return motion::execute(nominal, actual, *c, world, eo);
}

}  // namespace

TEST_CASE("closed loop: a short run on the default task reaches the goal in both modes",
          "[sim][closed-loop]") {
  for (bool estimation : {false, true}) {
    const motion::ExecutionResult r = run(estimation, 3);
    INFO("estimation " << estimation << ": " << motion::to_string(r.metrics.status) << " after "
                       << r.metrics.cycles << " cycles");
    CHECK(r.metrics.success);
    CHECK(r.metrics.soundness_failures == 0);
    CHECK(r.metrics.penetration_max < 1e-3);  // the sensing tolerance's δ_p − the readings' error
    CHECK(r.metrics.force_error_rms < 2.0);   // f_d = 2
    // The slide's C-item is an edge on an edge: not observed by default
    // (observe_shared_faces), so estimation has nothing to observe here.
    CHECK(r.metrics.observations == 0);
  }
}

TEST_CASE(
    "closed loop: with nothing observable, estimation on and off give the same run bit for bit",
    "[sim][closed-loop]") {
  const motion::ExecutionResult a = run(true, 7), b = run(false, 7);
  REQUIRE(a.trace.size() == b.trace.size());
  bool same = true;
  for (std::size_t i = 0; i < a.trace.size(); ++i)
    same = same && a.trace[i].actual == b.trace[i].actual;
  CHECK(same);
}

TEST_CASE("closed loop: the same seed gives the same run bit for bit", "[sim][closed-loop]") {
  const motion::ExecutionResult a = run(true, 5), b = run(true, 5);
  REQUIRE(a.trace.size() == b.trace.size());
  bool same = true;
  for (std::size_t i = 0; i < a.trace.size(); ++i)
    same = same && a.trace[i].actual == b.trace[i].actual;
  CHECK(same);
  CHECK(a.metrics.force_error_rms == b.metrics.force_error_rms);
}
