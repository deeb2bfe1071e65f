// The engine of `gur execute` (docs/execution.md): N actual geometries,
// each executed with and without estimation from the plan's start, their
// metrics and summaries, and the JSON of `gur execute --json`. Shared by
// the command (cmd_execute.cpp) and the Python module's gur.execute()
// (python/), so that both write the same JSON from the same code. Builds
// with gur::sim only.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"
#include "gur/motion/controller.hpp"
#include "gur/motion/execution.hpp"
#include "gur/motion/metrics.hpp"
#include "gur/motion/plan.hpp"
#include "gur/sim/world.hpp"

namespace gur::cli {

/// The text of examples/peg-in-hole.plan.json, embedded at build time.
extern const std::string_view kDefaultPlanJson;

/// What to execute: the choices of `gur execute`'s options.
struct ExecuteRequest {
  std::uint64_t runs = 8;
  std::uint64_t seed = 1;
  bool with = true;     ///< execute with estimation
  bool without = true;  ///< and without
  double mu = 0.3;
  /// The controller's sensing tolerance and the readings' error bound;
  /// nullopt: the defaults (2e-3, 1e-5) and (1e-3, 5e-6) at the default
  /// task's size, scaled with A's size.
  std::optional<fast::SensingTolerance> sensing;
  std::optional<fast::SensingTolerance> reading;
  std::uint64_t jobs = 0;  ///< threads; 0: one per core of the affinity mask
  bool trace = false;      ///< record the trajectories (for --svg)
  /// Where each run's progress line goes as it ends; nullptr: nowhere.
  std::ostream* progress = nullptr;
};

/// Everything one run needs that does not change between runs.
struct ExecuteSetup {
  fast::Task nominal;
  std::string task_source;
  motion::Plan plan;
  motion::ControllerOptions controller;
  sim::WorldOptions world;
  motion::ExecutionOptions execution;
  bool with = true;
  bool without = true;
  bool trace = false;
};

struct RunResult {
  std::uint64_t seed = 0;
  std::optional<motion::RunMetrics> with;
  std::optional<motion::RunMetrics> without;
  std::vector<motion::TracePoint> trace_with;
  std::vector<motion::TracePoint> trace_without;
  fast::Task actual;
  std::string error;  ///< a world that could not be built
};

/// What the report states of the runs: the summary per mode, their
/// difference, and the largest penetration of either mode.
struct ExecuteOutcome {
  motion::ModeSummary with, without, diff;
  bool both = false;
  double penetration = 0.0;
  bool covered = false;  ///< the sensing tolerance covers the reading error and the penetration
};

/// The options of one task into `s` (whose nominal task and plan are set):
/// the defaults are stated for the default task (millimetres) and scale
/// with A's size L. Returns "" or the refusal of a tolerance, naming it and
/// its key ("sensing: delta_p: …").
std::string make_setup(const ExecuteRequest& r, ExecuteSetup& s);

/// The seed of run i: splitmix64 of (S, i), so that runs are independent
/// and any one can be rerun alone.
std::uint64_t run_seed(std::uint64_t s, std::uint64_t i);

/// The runs, over r.jobs threads.
std::vector<RunResult> run_all(const ExecuteRequest& r, const ExecuteSetup& s);

ExecuteOutcome outcome_of(const ExecuteSetup& s, const std::vector<RunResult>& results);

/// The per-run metrics as `gur execute --json` writes them.
OJson metrics_json(const motion::RunMetrics& m);

/// The document of `gur execute --json`: task, runs, summary,
/// penetration_max, settings.
OJson execute_json(const ExecuteRequest& r, const ExecuteSetup& s,
                   const std::vector<RunResult>& results, const ExecuteOutcome& out);

}  // namespace gur::cli
