// The execution metrics of SPEC §7 and their statistics over runs
// (docs/execution.md, "Metrics"). The metric names are a contract
// (`gur execute --json`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gur/fast/geometry.hpp"
#include "gur/motion/controller.hpp"

namespace gur::motion {

/// One execution's metrics, measured against the actual geometry.
struct RunMetrics {
  /// The goal reached within its tolerance before the time limit, |F_m|
  /// never above F_max.
  bool success = false;
  /// Seconds from the first cycle to goal_reached (the time limit when not
  /// reached).
  double time_to_goal = 0.0;
  /// |F_m − F_d| (force part) over the cycles in contact: RMS and max.
  double force_error_rms = 0.0;
  double force_error_max = 0.0;
  /// Cycles of a C-arc segment in which none of its planned contacts is
  /// active in the world.
  std::uint64_t contact_losses = 0;
  /// The RMS over the C-arc cycles of the distance from c_a to the actual
  /// C-arc: to the nearest of the actual C-faces of the segment's contacts
  /// at φ (with an edge against an edge the actual edges are not parallel).
  double tracking_error = 0.0;
  /// With estimation: observations after which the actual contact vertex
  /// was outside the reduced region or the actual β outside R_β.
  std::uint64_t soundness_failures = 0;
  /// Not metrics of §7, reported beside them.
  ControlStatus status = ControlStatus::running;
  std::uint64_t cycles = 0;
  std::uint64_t observations = 0;
  double penetration_max = 0.0;
  /// The segment the execution ended in, and A's actual configuration then.
  std::uint32_t final_segment = 0;
  fast::Config final_configuration;
  /// The first soundness failure, described (empty when none).
  std::string first_unsound;
};

/// Accumulates one run's metrics cycle by cycle.
class MetricsRecorder {
 public:
  /// A cycle in contact (|F_m| ≥ the contact threshold): the force error.
  void force_error(double e) noexcept;
  /// A C-arc cycle: whether a planned contact was active, and the distance
  /// to the actual C-arc.
  void arc_cycle(bool planned_contact_active, double tracking) noexcept;
  void soundness_failure() noexcept { ++m_.soundness_failures; }
  void observation() noexcept { ++m_.observations; }
  void penetration(double p) noexcept;
  void cycle() noexcept { ++m_.cycles; }
  /// Ends the run with the controller's final status at time t (s from the
  /// first cycle); `time_limit` is what time_to_goal is when the goal was not
  /// reached.
  RunMetrics finish(ControlStatus status, double t, double time_limit) const noexcept;

 private:
  RunMetrics m_;
  double force_sq_ = 0.0;
  std::uint64_t force_n_ = 0;
  double track_sq_ = 0.0;
  std::uint64_t track_n_ = 0;
};

/// Mean, and a 95 % confidence interval (Student's t over n − 1 degrees of
/// freedom; [mean, mean] when n < 2).
struct Estimate {
  std::size_t n = 0;
  double mean = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};
Estimate estimate(const std::vector<double>& values);

/// The two-sided 97.5 % quantile of Student's t with `dof` degrees of
/// freedom (dof ≥ 1), by bisection on its CDF (the regularized incomplete
/// beta function); 1.95996… as dof → ∞.
double student_t_975(double dof);

/// The summary of one mode (with or without estimation) over the runs.
struct ModeSummary {
  Estimate success_rate;  ///< success as 0/1
  Estimate time_to_goal;  ///< over the successful runs only
  Estimate force_error_rms;
  Estimate force_error_max;
  Estimate contact_losses;
  Estimate tracking_error;
  Estimate soundness_failures;
};
ModeSummary summarize(const std::vector<RunMetrics>& runs);

/// with − without, paired by run (the same actual geometry and start), for
/// each metric, with its 95 % confidence interval; time_to_goal over the
/// runs where both succeeded.
ModeSummary difference(const std::vector<RunMetrics>& with, const std::vector<RunMetrics>& without);

}  // namespace gur::motion
