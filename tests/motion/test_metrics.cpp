// Execution metrics and their statistics (motion/include/gur/motion/metrics.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "gur/motion/metrics.hpp"

using namespace gur::motion;

TEST_CASE("student_t_975 matches the tables") {
  CHECK(student_t_975(1) == Approx(12.7062).epsilon(1e-5));
  CHECK(student_t_975(2) == Approx(4.30265).epsilon(1e-5));
  CHECK(student_t_975(10) == Approx(2.22814).epsilon(1e-5));
  CHECK(student_t_975(199) == Approx(1.97196).epsilon(1e-5));
  CHECK(student_t_975(1e7) == Approx(1.95996).epsilon(1e-5));
}

TEST_CASE("estimate: mean and the 95 % interval of the mean") {
  const Estimate e = estimate({1.0, 2.0, 3.0, 4.0, 5.0});
  CHECK(e.n == 5);
  CHECK(e.mean == 3.0);
  // sd = sqrt(2.5), t(4) = 2.776445
  CHECK(e.hi - e.mean == Approx(2.776445 * std::sqrt(2.5) / std::sqrt(5.0)).epsilon(1e-5));
  CHECK(e.mean - e.lo == Approx(e.hi - e.mean));
  const Estimate one = estimate({7.0});
  CHECK(one.lo == 7.0);
  CHECK(one.hi == 7.0);
  CHECK(estimate({}).n == 0);
}

TEST_CASE("MetricsRecorder: RMS, max, losses and the time of an unsuccessful run") {
  MetricsRecorder m;
  m.force_error(3.0);
  m.force_error(4.0);
  m.arc_cycle(true, 0.0);
  m.arc_cycle(false, 2.0);
  m.penetration(1e-4);
  const RunMetrics ok = m.finish(ControlStatus::goal_reached, 5.5, 30.0);
  CHECK(ok.success);
  CHECK(ok.time_to_goal == 5.5);
  CHECK(ok.force_error_rms == Approx(std::sqrt(12.5)));
  CHECK(ok.force_error_max == 4.0);
  CHECK(ok.contact_losses == 1);
  CHECK(ok.tracking_error == Approx(std::sqrt(2.0)));
  CHECK(ok.penetration_max == 1e-4);
  const RunMetrics bad = m.finish(ControlStatus::timeout, 30.0, 30.0);
  CHECK_FALSE(bad.success);
  CHECK(bad.time_to_goal == 30.0);
}

TEST_CASE("difference pairs the runs, time to goal only where both succeeded") {
  RunMetrics a, b, c, d;
  a.success = true, a.time_to_goal = 5.0, a.force_error_rms = 1.0;
  b.success = true, b.time_to_goal = 6.0, b.force_error_rms = 2.0;
  c.success = false, c.time_to_goal = 30.0, c.force_error_rms = 1.0;
  d.success = true, d.time_to_goal = 7.0, d.force_error_rms = 3.0;
  const ModeSummary diff = difference({a, c}, {b, d});
  CHECK(diff.time_to_goal.n == 1);
  CHECK(diff.time_to_goal.mean == -1.0);
  CHECK(diff.force_error_rms.mean == -1.5);
  CHECK(diff.success_rate.mean == -0.5);
  const ModeSummary s = summarize({a, b, c});
  CHECK(s.success_rate.mean == Approx(2.0 / 3.0));
  CHECK(s.time_to_goal.n == 2);
}
