// A kinematic World for the motion tests: A is a generalized damper (its
// velocity is the command plus F/kv) whose bottom edge (the default peg's,
// y = 0 in {T}, x in [−5, 5]) presses on the actual left top surface of the
// default task (the segment from B0.v7 to B0.v6), a stiff penalty contact
// with Coulomb friction μ. Rotation is blocked (φ stays as it started; the
// world reports the contact torque but does not turn under it).
#pragma once

#include <algorithm>
#include <cmath>

#include "gur/fast/task.hpp"
#include "gur/motion/execution.hpp"

namespace motion_test {

class SurfaceWorld : public gur::motion::World {
 public:
  SurfaceWorld(const gur::fast::Task& actual, gur::fast::Config start) : c_(start) {
    left_ = actual.statics[0].vertices[7];
    right_ = actual.statics[0].vertices[6];
    update_reaction(0.0);
  }
  gur::fast::Config configuration() const override { return c_; }
  gur::motion::Wrench reaction() const override { return reaction_; }
  void command(const gur::fast::Config& v) override { v_ = v; }
  void advance(double dt) override {
    c_.x += (v_.x + reaction_.fx / kv) * dt;
    c_.y += (v_.y + reaction_.fy / kv) * dt;
    update_reaction(v_.x);
  }
  double penetration() const override { return std::max(0.0, height() - c_.y); }

  double stiffness = 2000.0;
  double kv = 50.0;
  double mu = 0.3;

 private:
  /// The highest point of the surface under the peg's bottom edge (its x
  /// in `where`).
  double height(double* where = nullptr) const {
    const double lo = std::max(c_.x - 5.0, left_.x), hi = std::min(c_.x + 5.0, right_.x);
    if (lo > hi) return -1e9;
    auto at = [&](double x) {
      return left_.y + (right_.y - left_.y) * (x - left_.x) / (right_.x - left_.x);
    };
    if (where != nullptr) *where = at(lo) >= at(hi) ? lo : hi;
    return std::max(at(lo), at(hi));
  }
  void update_reaction(double vx) {
    double x = 0.0;
    const double pen = height(&x) - c_.y;
    reaction_ = {};
    if (pen > 0.0) {
      const double fn = stiffness * pen;
      reaction_.fy = fn;
      reaction_.fx = vx > 0.0 ? -mu * fn : (vx < 0.0 ? mu * fn : 0.0);
      // The torque about A's reference point of the force at (x, c.y).
      reaction_.tau = (x - c_.x) * reaction_.fy;
    }
  }
  gur::fast::Config c_;
  gur::fast::Config v_;
  gur::fast::Vec2 left_, right_;
  gur::motion::Wrench reaction_;
};

}  // namespace motion_test
