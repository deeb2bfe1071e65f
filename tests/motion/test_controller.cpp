// The compliant-motion controller (motion/include/gur/motion/controller.hpp):
// hand-worked cycles (v_t, F_d with friction, v_f), the statuses, and a
// closed loop against a kinematic world (a generalized damper pressed on a
// stiff, tilted surface) that the default task's top-surface slide sees.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "gur/fast/cspace.hpp"
#include "gur/fast/task.hpp"
#include "gur/motion/controller.hpp"

namespace {

using namespace gur;
using fast::Config;
using motion::ControlStatus;
using motion::Wrench;

fast::Contact contact(const char* label) { return *fast::parse_label(label); }

/// Approach from above, then the slide along the left top surface to the
/// hole's corner (the first two segments of the default task's insertion).
motion::Plan slide_plan() {
  motion::Plan p;
  p.task = "peg-in-hole";
  motion::Segment approach;
  approach.kind = motion::SegmentKind::free;
  approach.n_i = {-15.0, 5.0, 0.0};
  approach.n_g = {-15.0, 0.0, 0.0};
  motion::Segment slide;
  slide.kind = motion::SegmentKind::carc;
  slide.contacts = {contact("A:A.e0-B0.v6"), contact("B:A.v0-B0.e6")};
  slide.edge_to = {contact("B:A.v0-B0.e5"), contact("A:A.e3-B0.v6")};
  slide.n_i = approach.n_g;
  slide.n_g = {-0.2, 0.0, 0.0};
  p.segments = {approach, slide};
  return p;
}

motion::ControllerOptions hand_options() {
  motion::ControllerOptions o;
  o.estimation = false;
  o.speed = 2.0;
  o.force = 2.0;
  o.mu = 0.3;
  o.kp = 1.0;
  o.ki = 10.0;
  o.kd = 0.0;
  o.kx = o.ky = o.kphi = 0.5;
  return o;
}

std::unique_ptr<motion::Controller> make(const motion::Plan& plan,
                                         const motion::ControllerOptions& o) {
  auto created = motion::Controller::create(fast::default_task(), plan, o);
  INFO(created.message);
  REQUIRE(created);
  return std::move(created.controller);
}

}  // namespace

TEST_CASE(
    "desired_wrench: the normal tilted against the sliding by the friction angle, at the contact "
    "point") {
  // A vertex at (-5, 0) from A's origin, on a surface with normal +y, A
  // moving +x: friction on A points −x.
  const Wrench w =
      motion::desired_wrench({0.0, 1.0}, {-5.0, 0.0}, {0.0, 0.0}, {1.0, 0.0, 0.0}, 2.0, 0.3);
  CHECK(w.fx == Approx(-0.6));
  CHECK(w.fy == Approx(2.0));
  CHECK(w.tau == Approx(-10.0));  // (−5, 0) × (−0.6, 2)
  // Moving −x: friction +x.
  const Wrench back =
      motion::desired_wrench({0.0, 1.0}, {-5.0, 0.0}, {0.0, 0.0}, {-1.0, 0.0, 0.0}, 2.0, 0.3);
  CHECK(back.fx == Approx(0.6));
  // No sliding (motion along the normal): no tilt.
  const Wrench press =
      motion::desired_wrench({0.0, 1.0}, {0.0, 0.0}, {0.0, 0.0}, {0.0, -1.0, 0.0}, 2.0, 0.3);
  CHECK(press.fx == 0.0);
  CHECK(press.fy == 2.0);
  // A rotation slides a contact point off the origin: φ̇ = 1 at r = (0, -1)
  // moves the point +x on a surface with normal +y.
  const Wrench turn =
      motion::desired_wrench({0.0, 1.0}, {0.0, -1.0}, {0.0, 0.0}, {0.0, 0.0, 1.0}, 1.0, 0.5);
  CHECK(turn.fx == Approx(-0.5));
}

TEST_CASE(
    "controller: hand-worked cycles of the approach and of the slide (v_t, F_d with friction, "
    "v_f)") {
  auto c = make(slide_plan(), hand_options());
  // Cycle 1, in free space, unloaded: v = s·v_t, v_t = (0, −1, 0), no v_f.
  motion::Command a = c->step({-15.0, 5.0, 0.0}, {}, 0.0);
  CHECK(a.status == ControlStatus::running);
  CHECK(a.segment == 0);
  CHECK(a.velocity.x == 0.0);
  CHECK(a.velocity.y == -2.0);
  CHECK(a.velocity.phi == 0.0);
  // Cycle 2, touching the top surface with a reaction of 1 upwards: the
  // slide's contacts are compatible, so the controller switches and commands
  // the slide: v_t = (1, 0, 0) (the C-face direction towards n_g); F_d =
  // f_d/2 per contact along (0, 1) tilted by μ against +x: (−0.3, 1) each,
  // F_d = (−0.6, 2) with the torque not prescribed (edge on edge: the
  // measured 0 is inside the range [−10, 19.6] of f_d on one contact);
  // e = F_d − F_m = (−0.6, 1, 0); PID after the switch: kp·e + ki·e·dt =
  // 1.01·e; v_f = −0.5·1.01·e.
  motion::Command b = c->step({-15.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 0.001);
  CHECK(b.status == ControlStatus::switched);
  CHECK(b.segment == 1);
  CHECK(b.loaded);
  CHECK(b.tangential.x == Approx(2.0));
  CHECK(b.tangential.y == Approx(0.0).margin(1e-15));
  CHECK(b.desired.fx == Approx(-0.6));
  CHECK(b.desired.fy == Approx(2.0));
  CHECK(b.desired.tau == 0.0);
  CHECK(b.compliant.x == Approx(0.303));
  CHECK(b.compliant.y == Approx(-0.505));
  CHECK(b.compliant.phi == Approx(0.0).margin(1e-15));
  CHECK(b.velocity.x == Approx(2.303));
  CHECK(b.velocity.y == Approx(-0.505));
  // Cycle 3: the same error again, dt = 0.001: the integral doubles:
  // u = e + 10·(2·0.001·e) = 1.02·e.
  motion::Command d = c->step({-15.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 0.002);
  CHECK(d.status == ControlStatus::running);
  CHECK(d.compliant.y == Approx(-0.5 * 1.02));
  // A measured torque outside the contacts' range is clamped.
  motion::Command e = c->step({-15.0, 0.0, 0.0}, {0.0, 2.0, 40.0}, 0.003);
  CHECK(e.desired.tau == Approx(19.6));
}

TEST_CASE("controller: the statuses that end an execution") {
  SECTION("a non-finite reading") {
    auto c = make(slide_plan(), hand_options());
    CHECK(c->step({NAN, 0.0, 0.0}, {}, 0.0).status == ControlStatus::invalid_input);
    CHECK(c->status() == ControlStatus::invalid_input);
    CHECK(c->step({-15.0, 5.0, 0.0}, {}, 0.1).velocity.y == 0.0);  // stays stopped
  }
  SECTION("time going back") {
    auto c = make(slide_plan(), hand_options());
    c->step({-15.0, 5.0, 0.0}, {}, 1.0);
    CHECK(c->step({-15.0, 5.0, 0.0}, {}, 0.5).status == ControlStatus::invalid_input);
  }
  SECTION("a force above F_max") {
    auto c = make(slide_plan(), hand_options());
    CHECK(c->step({-15.0, 0.0, 0.0}, {0.0, 51.0, 0.0}, 0.0).status ==
          ControlStatus::force_exceeded);
  }
  SECTION("the time limit") {
    auto o = hand_options();
    o.time_limit = 1.0;
    auto c = make(slide_plan(), o);
    c->step({-15.0, 5.0, 0.0}, {}, 0.0);
    CHECK(c->step({-15.0, 5.0, 0.0}, {}, 1.5).status == ControlStatus::timeout);
  }
  SECTION("a contact the plan does not make possible") {
    auto c = make(slide_plan(), hand_options());
    // Loaded far from the top surface: no planned contact is compatible.
    CHECK(c->step({-15.0, 5.0, 0.0}, {1.0, 0.0, 0.0}, 0.0).status ==
          ControlStatus::unplanned_contact);
  }
  SECTION("a free motion that runs past its n_g without the contact") {
    auto c = make(slide_plan(), hand_options());
    CHECK(c->step({-15.0, -1.5, 0.0}, {}, 0.0).status == ControlStatus::missed_transition);
  }
  SECTION("reset() starts over") {
    auto c = make(slide_plan(), hand_options());
    c->step({NAN, 0.0, 0.0}, {}, 0.0);
    c->reset();
    CHECK(c->status() == ControlStatus::running);
    CHECK(c->step({-15.0, 5.0, 0.0}, {}, 0.0).status == ControlStatus::running);
  }
}

TEST_CASE("controller: refuses bad options and bad plans with a message") {
  const fast::Task task = fast::default_task();
  auto o = hand_options();
  o.speed = -1.0;
  auto r = motion::Controller::create(task, slide_plan(), o);
  CHECK_FALSE(r);
  CHECK(r.error == motion::ControllerError::invalid_options);
  CHECK(r.message.find("speed") != std::string::npos);

  motion::Plan empty;
  CHECK(motion::Controller::create(task, empty, hand_options()).error ==
        motion::ControllerError::invalid_plan);

  motion::Plan outside = slide_plan();
  outside.segments[1].contacts.push_back(contact("B:A.v9-B0.e6"));
  auto bad = motion::Controller::create(task, outside, hand_options());
  CHECK(bad.error == motion::ControllerError::invalid_plan);
  CHECK(bad.message.find("B:A.v9-B0.e6") != std::string::npos);

  motion::Plan no_contacts = slide_plan();
  no_contacts.segments[1].contacts.clear();
  CHECK(motion::Controller::create(task, no_contacts, hand_options()).error ==
        motion::ControllerError::invalid_plan);
}

namespace {

/// A kinematic world for the slide: A is a generalized damper (its velocity
/// is the command plus F/kv) over a stiff top surface y = tilt·(x − x₀)
/// (the peg's bottom edge pressed on it), with Coulomb friction μ.
struct SurfaceWorld {
  double tilt = 0.0;
  double stiffness = 2000.0;
  double kv = 50.0;
  double mu = 0.3;
  Config c{-15.0, 5.0, 0.0};
  Wrench reaction;

  double surface(double x) const { return tilt * (x + 15.0); }
  void advance(const Config& v, double dt) {
    c.x += v.x * dt;
    c.y += v.y * dt;
    const double pen = surface(c.x) - c.y;
    reaction = {};
    if (pen > 0.0) {
      const double fn = stiffness * pen;
      reaction.fy = fn;
      reaction.fx = v.x > 0.0 ? -mu * fn : (v.x < 0.0 ? mu * fn : 0.0);
      c.y += pen * 0.5;  // the damper yields half the penetration per step
    }
  }
};

struct Run {
  ControlStatus status = ControlStatus::running;
  double force_error_rms = 0.0;
  int cycles = 0;
};

Run run_slide(bool estimation, double tilt) {
  auto o = hand_options();
  o.estimation = estimation;
  o.sensing = {1e-3, 1e-5};
  auto c = make(slide_plan(), o);
  SurfaceWorld w;
  w.tilt = tilt;
  Run r;
  double sum = 0.0;
  int n = 0;
  const double dt = 1e-3;
  for (int i = 0; i < 20000 && !motion::is_final(r.status); ++i) {
    const motion::Command cmd = c->step(w.c, w.reaction, i * dt);
    r.status = cmd.status;
    if (cmd.segment == 1 && cmd.loaded) {
      const double ex = cmd.desired.fx - w.reaction.fx, ey = cmd.desired.fy - w.reaction.fy;
      sum += ex * ex + ey * ey;
      ++n;
    }
    w.advance(cmd.velocity, dt);
    r.cycles = i + 1;
  }
  r.force_error_rms = n > 0 ? std::sqrt(sum / n) : 0.0;
  return r;
}

}  // namespace

TEST_CASE(
    "controller: closed loop on a kinematic surface world — contact, slide, and determinism per "
    "input") {
  const Run a = run_slide(false, 0.0);
  // The slide is the plan's last segment: the goal is its n_g, 14.8 away at
  // 2 per second after a 2.5 s approach.
  CHECK(a.status == ControlStatus::goal_reached);
  CHECK(a.cycles > 9000);
  CHECK(a.cycles < 11000);
  CHECK(a.force_error_rms < 1.0);
  const Run b = run_slide(false, 0.0);
  CHECK(b.cycles == a.cycles);
  CHECK(b.force_error_rms == a.force_error_rms);
}

TEST_CASE("controller: on a surface tilted within the tolerances both modes reach the goal") {
  for (bool estimation : {false, true}) {
    const Run r = run_slide(estimation, 0.003);
    INFO("estimation " << estimation << ": force error rms " << r.force_error_rms << ", cycles "
                       << r.cycles);
    CHECK(r.status == ControlStatus::goal_reached);
    WARN("estimation " << estimation << ": force error rms " << r.force_error_rms);
  }
}
