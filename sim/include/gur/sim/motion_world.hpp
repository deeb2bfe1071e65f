// The MuJoCo world as a gur::motion::World: what gur::motion::execute()
// commands and reads (docs/execution.md, "Closing the loop").
//
// One control period advances the physics by period/timestep steps (at
// least one) with the command held. The reaction the controller reads is
// the mean of the per-step reaction over the last control period
// (World::average_reaction): under sliding friction MuJoCo's contact
// chatters and the per-step wrench swings between 0 and ~3× its mean, while
// the mean over a period is the Coulomb reaction (docs/execution.md, "The
// world") — a force sensor low-passed at the control rate. The penetration
// is the depth of the configuration inside the actual C-obstacle, measured
// with gur's C-space (PenetrationGauge).
#pragma once

#include <memory>

#include "gur/fast/task.hpp"
#include "gur/motion/execution.hpp"
#include "gur/sim/penetration.hpp"
#include "gur/sim/world.hpp"

namespace gur::sim {

class MotionWorld final : public motion::World {
 public:
  /// Takes the world; `actual` is its task (for the penetration gauge).
  MotionWorld(std::unique_ptr<sim::World> world, const fast::Task& actual);

  fast::Config configuration() const override;
  motion::Wrench reaction() const override;
  void command(const fast::Config& velocity) override;
  void advance(double dt) override;
  /// The penetration of the configuration at the end of the last advance()
  /// when its last step had contact (0 otherwise): measured once per
  /// control cycle in contact.
  double penetration() const override { return penetration_; }

  sim::World& world() noexcept { return *world_; }
  /// Physics steps taken.
  std::uint64_t steps() const noexcept { return steps_; }

 private:
  std::unique_ptr<sim::World> world_;
  PenetrationGauge gauge_;
  double penetration_ = 0.0;
  std::uint64_t steps_ = 0;
};

}  // namespace gur::sim
