// One execution of a plan in closed loop (SPEC §7; docs/execution.md): the
// controller commands a world — a simulator, or a user's own — through the
// World interface; readings carry an error drawn within the sensing
// tolerance; the metrics are measured against the actual geometry, which
// the caller knows. Standard library and gur::fast only: gur::sim's MuJoCo
// world implements World.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "gur/fast/geometry.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"
#include "gur/motion/controller.hpp"
#include "gur/motion/metrics.hpp"
#include "gur/motion/plan.hpp"

namespace gur::motion {

/// What the controller commands and reads.
class World {
 public:
  virtual ~World() = default;
  /// A's actual configuration c_a now.
  virtual fast::Config configuration() const = 0;
  /// The reaction wrench on A now, at its reference point, in {W}.
  virtual Wrench reaction() const = 0;
  /// The velocity command held until the next one.
  virtual void command(const fast::Config& velocity) = 0;
  /// Advances the world by dt seconds.
  virtual void advance(double dt) = 0;
  /// How far c_a is inside the actual C-obstacle now (0 when it is not; the
  /// simulation's own error). A world that cannot tell returns 0.
  virtual double penetration() const { return 0.0; }
};

/// Reading errors drawn within δ: the position uniformly in the disk of
/// radius δ_p, the orientation uniformly in [−δ_φ, δ_φ]; with probability
/// `boundary` on the boundary of both (the extremes are where soundness
/// bugs show). The radii are shrunk by the rounding of the sums, so that
/// the rounded reading is within δ of the actual configuration. δ = 0
/// returns the configuration unchanged. Deterministic per seed (the raw
/// output of std::mt19937_64; cos and sin from libm).
class ReadingNoise {
 public:
  ReadingNoise(fast::SensingTolerance delta, std::uint64_t seed, double boundary = 0.0) noexcept;
  fast::Config read(const fast::Config& actual) noexcept;

 private:
  double uniform() noexcept;
  fast::SensingTolerance delta_;
  double boundary_;
  std::mt19937_64 rng_;
};

struct ExecutionOptions {
  /// The control period, s (the world advances by it between cycles).
  double period = 1e-3;
  /// The reading errors' bound: what the readings are drawn within. The
  /// controller's sensing tolerance must cover it plus the world's own
  /// penetration (a reading is within δ of a *contact* configuration only
  /// then); gur execute adds the measured penetration bound.
  fast::SensingTolerance reading;
  /// The seed of the reading errors.
  std::uint64_t seed = 1;
  /// Probability of a reading error on the boundary of δ.
  double boundary = 0.1;
  /// A planned contact counts as active in the world when the actual C-face
  /// passes within this distance of c_a (≥ the penetration, ≪ the
  /// tolerances). 0: 10⁻⁴ of A's size (4 µm on the default task).
  double contact_tolerance = 0.0;
  /// Record the trajectory (for pictures).
  bool trace = false;
};

/// One cycle of a recorded trajectory.
struct TracePoint {
  double t = 0.0;
  fast::Config actual;
  std::uint32_t segment = 0;
  bool loaded = false;
  double force_error = 0.0;  ///< |F_m − F_d| (force part), in contact
  Wrench measured;           ///< F_m
  Wrench desired;            ///< F_d
  fast::Config velocity;     ///< the command
};

struct ExecutionResult {
  RunMetrics metrics;
  std::vector<TracePoint> trace;
};

/// Runs the controller against `world` until a final status (or the
/// controller's time limit). `nominal` is what the controller knows;
/// `actual` is the world's geometry (the same polygons within the
/// tolerances), used only to measure.
ExecutionResult execute(const fast::Task& nominal, const fast::Task& actual, Controller& controller,
                        World& world, const ExecutionOptions& options);

}  // namespace gur::motion
