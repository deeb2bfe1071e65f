// A control cycle allocates nothing (docs/execution.md, "The controller"): step() through every
// branch — free motion, the switch, the C-arc with estimation on and off, a
// final status — counted by tests/support/counting_allocator.cpp.
#include <catch2/catch.hpp>

#include <cmath>

#include "counting_allocator.hpp"
#include "gur/fast/task.hpp"
#include "gur/motion/controller.hpp"

using namespace gur;

TEST_CASE("controller: step() makes no heap allocation", "[alloc]") {
  motion::Plan p;
  motion::Segment approach;
  approach.n_i = {-15.0, 5.0, 0.0};
  approach.n_g = {-15.0, 0.0, 0.0};
  motion::Segment slide;
  slide.kind = motion::SegmentKind::carc;
  slide.contacts = {*fast::parse_label("A:A.e0-B0.v6"), *fast::parse_label("B:A.v0-B0.e6")};
  slide.edge_from = {*fast::parse_label("B:A.v1-B0.e6")};
  slide.edge_to = {*fast::parse_label("B:A.v0-B0.e5"), *fast::parse_label("A:A.e3-B0.v6")};
  slide.n_i = approach.n_g;
  slide.n_g = {-0.2, 0.0, 0.0};
  p.segments = {approach, slide};
  for (bool estimation : {false, true}) {
    motion::ControllerOptions o;
    o.estimation = estimation;
    o.sensing = {1e-3, 1e-5};
    o.observe_shared_faces = true;  // the observe() path too
    auto c = std::move(motion::Controller::create(fast::default_task(), p, o).controller);
    REQUIRE(c);
    double sink = 0.0;
    std::uint32_t observed = 0;
    const std::size_t before = gur_test::allocations();
    for (int round = 0; round < 2; ++round) {
      c->reset();
      sink += c->step({-15.0, 5.0, 0.0}, {}, 0.0).velocity.y;
      sink += c->step({-15.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 0.001).velocity.x;  // the switch
      for (int i = 2; i < 50; ++i) {
        // The load at the hole's corner B0.v6 (−5.2, 0): the centre of
        // pressure there, so that contact is observed.
        const double x = -9.0 + 0.002 * i;
        const motion::Command cmd =
            c->step({x, -0.0001, 0.0}, {-0.3, 1.0, (-5.2 - x) * 1.0 + 0.0001 * 0.3}, 0.001 * i);
        sink += cmd.velocity.x;
        observed += cmd.observed;
      }
      sink += c->step({NAN, 0.0, 0.0}, {}, 1.0).velocity.x;  // a final status
    }
    const std::size_t after = gur_test::allocations();
    CHECK(after == before);
    CHECK(std::isfinite(sink));
    CHECK((observed > 0) == estimation);
  }
}
