// The MuJoCo world as a gur::motion::World (motion_world.hpp).
#include "gur/sim/motion_world.hpp"

#include <algorithm>
#include <cmath>

namespace gur::sim {

MotionWorld::MotionWorld(std::unique_ptr<sim::World> world, const fast::Task& actual)
    : world_(std::move(world)), gauge_(actual) {}

fast::Config MotionWorld::configuration() const { return world_->configuration(); }

motion::Wrench MotionWorld::reaction() const {
  return world_->average_steps() > 0 ? world_->average_reaction() : world_->reaction();
}

void MotionWorld::command(const fast::Config& velocity) { world_->set_velocity(velocity); }

void MotionWorld::advance(double dt) {
  const double h = world_->options().timestep;
  const long n = std::max(1L, std::lround(dt / h));
  world_->reset_average();
  penetration_ = 0.0;
  for (long i = 0; i < n; ++i) {
    world_->step();
    ++steps_;
  }
  // Once per control cycle in contact (SPEC 7: "at every contact cycle").
  if (world_->contact_count() > 0) {
    penetration_ = gauge_.measure(world_->configuration()).depth;
  }
}

}  // namespace gur::sim
