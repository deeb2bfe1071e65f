// gur execute: the plan executed in closed loop in the MuJoCo world, N actual
// geometries, each with and without estimation from the same start, and
// the paper's claim measured (docs/execution.md).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "execute_svg.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/io/format.hpp"
#include "gur/io/plan_io.hpp"
#include "gur/io/query.hpp"
#include "gur/motion/controller.hpp"
#include "gur/motion/execution.hpp"
#include "gur/motion/metrics.hpp"
#include "gur/motion/plan_check.hpp"
#include "gur/sim/motion_world.hpp"
#include "options.hpp"
#include "output.hpp"

namespace gur::cli {

using io::strf;

/// The text of examples/peg-in-hole.plan.json, embedded at build time.
extern const std::string_view kDefaultPlanJson;

namespace {

using motion::ControlStatus;
using motion::RunMetrics;

struct ExecuteOptions {
  std::string task_file;
  std::string plan_file;
  std::uint64_t runs = 8;
  std::uint64_t seed = 1;
  std::string estimation = "both";
  double mu = 0.3;
  std::string sensing;
  std::string reading;
  std::uint64_t jobs = 0;
  std::string svg_dir;
  bool json = false;
  bool quiet = false;
};

/// Everything one run needs that does not change between runs.
struct Setup {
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
  std::optional<RunMetrics> with;
  std::optional<RunMetrics> without;
  std::vector<motion::TracePoint> trace_with;
  std::vector<motion::TracePoint> trace_without;
  fast::Task actual;
  std::string error;  ///< a world that could not be built
};

/// The seed of run i: splitmix64 of (S, i), so that runs are independent
/// and any one can be rerun alone.
std::uint64_t run_seed(std::uint64_t s, std::uint64_t i) {
  std::uint64_t z = s * 0x9e3779b97f4a7c15ULL + (i + 1) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// One execution in one mode.
std::optional<motion::ExecutionResult> execute_mode(const Setup& s, const fast::Task& actual,
                                                    std::uint64_t seed, bool estimation,
                                                    std::string& error) {
  motion::ControllerOptions co = s.controller;
  co.estimation = estimation;
  auto made = motion::Controller::create(s.nominal, s.plan, co);
  if (!made) {
    error = made.message;
    return std::nullopt;
  }
  auto w = sim::World::create(actual, s.plan.segments.front().n_i, s.world);
  if (!w.world) {
    error = w.message;
    return std::nullopt;
  }
  sim::MotionWorld world(std::move(w.world), actual);
  motion::ExecutionOptions eo = s.execution;
  eo.seed = seed;
  eo.trace = s.trace;
  return motion::execute(s.nominal, actual, *made.controller, world, eo);
}

RunResult run_one(const Setup& s, std::uint64_t seed) {
  RunResult r;
  r.seed = seed;
  r.actual = fast::draw_actual_task(s.nominal, seed).task;
  for (bool estimation : {true, false}) {
    if ((estimation && !s.with) || (!estimation && !s.without)) continue;
    auto e = execute_mode(s, r.actual, seed, estimation, r.error);
    if (!e) return r;
    (estimation ? r.with : r.without) = e->metrics;
    (estimation ? r.trace_with : r.trace_without) = std::move(e->trace);
  }
  return r;
}

OJson metrics_json(const RunMetrics& m) {
  OJson j;
  j["success"] = m.success;
  j["time_to_goal"] = m.time_to_goal;
  j["force_error_rms"] = m.force_error_rms;
  j["force_error_max"] = m.force_error_max;
  j["contact_losses"] = m.contact_losses;
  j["tracking_error"] = m.tracking_error;
  j["soundness_failures"] = m.soundness_failures;
  j["status"] = motion::to_string(m.status);
  j["cycles"] = m.cycles;
  j["observations"] = m.observations;
  j["penetration_max"] = m.penetration_max;
  j["final_segment"] = m.final_segment;
  j["final_configuration"] = {m.final_configuration.x, m.final_configuration.y,
                              m.final_configuration.phi};
  if (!m.first_unsound.empty()) j["first_unsound"] = m.first_unsound;
  return j;
}

OJson estimate_json(const motion::Estimate& e) {
  OJson j;
  j["n"] = e.n;
  j["mean"] = e.mean;
  j["ci95"] = {e.lo, e.hi};
  return j;
}

/// The summary of a mode: success_rate and the means (the contract), and
/// beside them each metric's mean with its 95 % interval.
OJson summary_json(const motion::ModeSummary& s) {
  OJson j;
  j["success_rate"] = s.success_rate.mean;
  j["time_to_goal"] = s.time_to_goal.mean;
  j["force_error_rms"] = s.force_error_rms.mean;
  j["force_error_max"] = s.force_error_max.mean;
  j["contact_losses"] = s.contact_losses.mean;
  j["tracking_error"] = s.tracking_error.mean;
  j["soundness_failures"] = s.soundness_failures.mean;
  OJson ci;
  ci["success_rate"] = estimate_json(s.success_rate);
  ci["time_to_goal"] = estimate_json(s.time_to_goal);
  ci["force_error_rms"] = estimate_json(s.force_error_rms);
  ci["force_error_max"] = estimate_json(s.force_error_max);
  ci["contact_losses"] = estimate_json(s.contact_losses);
  ci["tracking_error"] = estimate_json(s.tracking_error);
  ci["soundness_failures"] = estimate_json(s.soundness_failures);
  j["estimates"] = ci;
  return j;
}

std::string format_estimate(const motion::Estimate& e, int precision) {
  std::ostringstream os;
  os << std::setprecision(precision) << std::defaultfloat << e.mean;
  if (e.n >= 2) os << " [" << e.lo << ", " << e.hi << "]";
  return os.str();
}

void print_table(std::ostream& os, const motion::ModeSummary* with,
                 const motion::ModeSummary* without, const motion::ModeSummary* diff) {
  struct Row {
    const char* name;
    motion::Estimate motion::ModeSummary::*field;
  };
  const Row rows[] = {
      {"success_rate", &motion::ModeSummary::success_rate},
      {"time_to_goal (s)", &motion::ModeSummary::time_to_goal},
      {"force_error_rms", &motion::ModeSummary::force_error_rms},
      {"force_error_max", &motion::ModeSummary::force_error_max},
      {"contact_losses (cycles)", &motion::ModeSummary::contact_losses},
      {"tracking_error", &motion::ModeSummary::tracking_error},
      {"soundness_failures", &motion::ModeSummary::soundness_failures},
  };
  os << std::left << std::setw(26) << "metric (mean [95% CI])";
  if (with) os << std::setw(34) << "with estimation";
  if (without) os << std::setw(34) << "without";
  if (diff) os << "with - without";
  os << '\n';
  for (const Row& r : rows) {
    os << std::left << std::setw(26) << r.name;
    if (with) os << std::setw(34) << format_estimate(with->*r.field, 4);
    if (without) os << std::setw(34) << format_estimate(without->*r.field, 4);
    if (diff) os << format_estimate(diff->*r.field, 3);
    os << '\n';
  }
}

/// The plan: --plan's file, or the built-in default plan for the built-in
/// task. Prints the diagnostics on failure.
std::optional<motion::Plan> load_plan(const ExecuteOptions& o, const LoadedTask& task) {
  io::PlanParse parsed;
  std::string source;
  if (!o.plan_file.empty()) {
    parsed = io::read_plan_file(o.plan_file);
    source = o.plan_file;
  } else if (o.task_file.empty()) {
    parsed = io::parse_plan(kDefaultPlanJson);
    source = "<built-in peg-in-hole plan>";
  } else {
    std::cerr << "gur execute: --plan is needed for a task other than the built-in one ("
              << task.source << "); `gur plan` finds one\n";
    return std::nullopt;
  }
  if (!parsed.ok()) {
    print_diagnostics(std::cerr, source, parsed.diagnostics);
    return std::nullopt;
  }
  const auto issues = motion::check_plan(*parsed.plan, task.task);
  if (!issues.empty()) {
    for (const auto& i : issues) std::cerr << source << ": " << i.path << ": " << i.message << '\n';
    return std::nullopt;
  }
  return parsed.plan;
}

/// The path length of a plan in (x, y, L·φ).
double plan_length(const motion::Plan& p) {
  double sum = 0.0;
  for (const auto& s : p.segments) {
    sum += std::sqrt((s.n_g.x - s.n_i.x) * (s.n_g.x - s.n_i.x) +
                     (s.n_g.y - s.n_i.y) * (s.n_g.y - s.n_i.y) +
                     p.length * p.length * (s.n_g.phi - s.n_i.phi) * (s.n_g.phi - s.n_i.phi));
  }
  return sum;
}

/// The options of one task: the defaults are stated for the default task
/// (millimetres) and scale with A's size L for other tasks.
bool make_setup(const ExecuteOptions& o, Setup& s) {
  const double L = fast::characteristic_length(s.nominal.moving);
  const double scale = L / 40.311288741492746;  // the default peg's L
  motion::ControllerOptions& c = s.controller;
  c.length = s.plan.length > 0.0 ? s.plan.length : L;
  c.speed = 2.0 * scale;
  c.mu = o.mu;
  c.goal_tolerance = 0.15 * scale;
  c.overshoot = 1.0 * scale;
  c.sensing = {2e-3 * scale, 1e-5};
  s.execution.reading = {1e-3 * scale, 5e-6};
  struct Pair {
    const char* option;
    const std::string& text;
    fast::SensingTolerance& into;
  };
  for (const Pair& p : {Pair{"--sensing", o.sensing, c.sensing},
                        Pair{"--reading", o.reading, s.execution.reading}}) {
    if (p.text.empty()) continue;
    std::vector<double> d;
    if (!parse_number_list(p.text, 2, d)) {
      std::cerr << "gur execute: " << p.option << " expects DELTA_P,DELTA_PHI, got \"" << p.text
                << "\"\n";
      return false;
    }
    p.into = {d[0], d[1]};
    std::string key;
    if (const std::string why = io::sensing_refusal(p.into, key); !why.empty()) {
      std::cerr << "gur execute: " << p.option << ": " << key << ": " << why << '\n';
      return false;
    }
  }
  c.time_limit = 3.0 * plan_length(s.plan) / c.speed + 5.0;
  s.execution.period = 1e-3;
  // The world: a light part on a soft damper (docs/execution.md, "Closing
  // the loop"), friction μ, no noslip.
  s.world.kv = 5.0;
  s.world.mass = 1e-3;
  s.world.noslip_iterations = 0;
  s.world.mu = o.mu;
  s.world.thickness = 10.0 * scale;
  s.with = o.estimation != "off";
  s.without = o.estimation != "on";
  s.trace = !o.svg_dir.empty();
  return true;
}

/// The N runs, over the jobs' threads, each reported on standard error as
/// it ends unless quiet.
std::vector<RunResult> run_all(const ExecuteOptions& o, const Setup& s) {
  const std::size_t n = static_cast<std::size_t>(o.runs);
  std::vector<RunResult> results(n);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex print;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      results[i] = run_one(s, run_seed(o.seed, i));
      const std::size_t d = ++done;
      if (!o.quiet) {
        const std::lock_guard<std::mutex> lock(print);
        const RunResult& r = results[i];
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cerr << "execute: run " << d << "/" << n << " (run " << i << ")";
        if (r.with)
          std::cerr << "  with: " << motion::to_string(r.with->status) << " "
                    << std::setprecision(4) << r.with->time_to_goal << " s";
        if (r.without)
          std::cerr << "  without: " << motion::to_string(r.without->status) << " "
                    << std::setprecision(4) << r.without->time_to_goal << " s";
        if (!r.error.empty()) std::cerr << "  error: " << r.error;
        std::cerr << "  [" << std::setprecision(3) << secs << " s]\n";
      }
    }
  };
  const std::size_t jobs =
      std::max<std::size_t>(1, std::min<std::size_t>(n, o.jobs > 0 ? o.jobs : available_cores()));
  std::vector<std::thread> pool;
  for (std::size_t j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return results;
}

/// What the report states of the runs: the summary per mode, their
/// difference, and the largest penetration of either mode.
struct Outcome {
  motion::ModeSummary with, without, diff;
  bool both = false;
  double penetration = 0.0;
  bool covered = false;  ///< the sensing tolerance covers the reading error and the penetration
};

Outcome outcome_of(const Setup& s, const std::vector<RunResult>& results) {
  std::vector<RunMetrics> with, without;
  double penetration = 0.0;
  for (const RunResult& r : results) {
    if (r.with)
      with.push_back(*r.with), penetration = std::max(penetration, r.with->penetration_max);
    if (r.without)
      without.push_back(*r.without),
          penetration = std::max(penetration, r.without->penetration_max);
  }
  Outcome out;
  out.with = motion::summarize(with);
  out.without = motion::summarize(without);
  out.both = s.with && s.without;
  out.diff = motion::difference(with, without);
  out.penetration = penetration;
  // Necessary for soundness: δ covers the reading error plus the penetration.
  out.covered = penetration + s.execution.reading.delta_p <= s.controller.sensing.delta_p &&
                s.execution.reading.delta_phi <= s.controller.sensing.delta_phi;
  return out;
}

/// DIR/run-I.svg per run; false, with the message written, if one cannot be.
bool write_svgs(const ExecuteOptions& o, const Setup& s, const std::vector<RunResult>& results) {
  for (std::size_t i = 0; i < results.size(); ++i) {
    const RunResult& r = results[i];
    ExecutionPicture pic{s.nominal, r.actual,          s.plan, r.trace_with, r.trace_without,
                         r.seed,    s.controller.force};
    const std::string path = o.svg_dir + "/run-" + std::to_string(i) + ".svg";
    if (const std::string why = write_file_atomic(path, execution_svg(pic)); !why.empty()) {
      std::cerr << "gur execute: " << why << '\n';
      return false;
    }
  }
  return true;
}

void print_json(const ExecuteOptions& o, const Setup& s, const std::vector<RunResult>& results,
                const Outcome& out) {
  OJson j;
  j["task"] = s.nominal.name;
  OJson runs = OJson::array();
  for (const RunResult& r : results) {
    OJson x;
    x["seed"] = r.seed;
    if (r.with) x["with"] = metrics_json(*r.with);
    if (r.without) x["without"] = metrics_json(*r.without);
    runs.push_back(x);
  }
  j["runs"] = runs;
  OJson summary;
  if (s.with) summary["with"] = summary_json(out.with);
  if (s.without) summary["without"] = summary_json(out.without);
  if (out.both) summary["difference"] = summary_json(out.diff);
  j["summary"] = summary;
  j["penetration_max"] = out.penetration;
  OJson settings;
  settings["seed"] = o.seed;
  settings["mu"] = o.mu;
  settings["sensing"] = {{"delta_p", s.controller.sensing.delta_p},
                         {"delta_phi", s.controller.sensing.delta_phi}};
  settings["reading"] = {{"delta_p", s.execution.reading.delta_p},
                         {"delta_phi", s.execution.reading.delta_phi}};
  settings["speed"] = s.controller.speed;
  settings["force"] = s.controller.force;
  settings["period"] = s.execution.period;
  settings["timestep"] = s.world.timestep;
  settings["sensing_covers_penetration"] = out.covered;
  j["settings"] = settings;
  std::cout << j.dump(2) << '\n';
}

void print_text(const ExecuteOptions& o, const Setup& s, std::size_t n, const Outcome& out) {
  const double delta_p = s.controller.sensing.delta_p;
  std::cout << "gur execute: " << s.nominal.name << " (" << s.task_source << "), "
            << s.plan.segments.size() << " segments, " << n << " actual geometries (seed " << o.seed
            << "), mu " << o.mu << ", sensing (" << delta_p << ", "
            << s.controller.sensing.delta_phi << ")\n\n";
  print_table(std::cout, s.with ? &out.with : nullptr, s.without ? &out.without : nullptr,
              out.both ? &out.diff : nullptr);
  std::cout << "\npenetration_max " << out.penetration << " (readings err by at most "
            << s.execution.reading.delta_p << "; the sensing tolerance's delta_p " << delta_p
            << (out.covered ? " covers both)"
                            : " does NOT cover both: soundness is not guaranteed)")
            << '\n';
}

int run_execute(const ExecuteOptions& o) {
  auto task = load_task(o.task_file, std::cerr);
  if (!task) return kExitBadInput;
  auto plan = load_plan(o, *task);
  if (!plan) return kExitBadInput;
  if (!o.svg_dir.empty()) {
    if (const std::string why = check_output_dir(o.svg_dir); !why.empty()) {
      std::cerr << "gur execute: --svg: " << why << '\n';
      return kExitBadInput;
    }
  }
  Setup s;
  s.nominal = task->task;
  s.task_source = task->source;
  s.plan = *plan;
  if (!make_setup(o, s)) return kExitBadInput;

  const std::vector<RunResult> results = run_all(o, s);
  for (const RunResult& r : results) {
    if (!r.error.empty()) {
      std::cerr << "gur execute: run with seed " << r.seed << ": " << r.error << '\n';
      return kExitFailed;
    }
  }
  const Outcome out = outcome_of(s, results);
  if (!o.svg_dir.empty() && !write_svgs(o, s, results)) return kExitFailed;
  if (o.json) {
    print_json(o, s, results, out);
  } else {
    print_text(o, s, results.size(), out);
  }
  return finish_stdout(kExitOk);
}

}  // namespace

Command add_execute(CLI::App& parent) {
  auto o = std::make_shared<ExecuteOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "execute",
      "Execute a plan in closed loop in the MuJoCo world: N actual geometries drawn inside the "
      "tolerances, each executed from the plan's start with and without on-line estimation, the "
      "execution metrics of docs/spec.md section 7 per run, and the difference with its 95 % "
      "confidence interval (docs/execution.md). With no options: the built-in peg-in-hole and its "
      "plan.");
  cmd->add_option("FILE", o->task_file, "Task file (default: the built-in peg-in-hole)");
  cmd->add_option("--plan", o->plan_file,
                  "Plan file gur-plan/1 (default: the built-in task's plan)");
  cmd->add_option("--runs", o->runs, "Number of actual geometries (N)")
      ->check(count_within(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the actual geometries and readings (S)")
      ->capture_default_str();
  cmd->add_option("--estimation", o->estimation, "on, off or both")
      ->check(CLI::IsMember({"on", "off", "both"}))
      ->capture_default_str();
  cmd->add_option("--mu", o->mu, "Friction coefficient of the world and of F_d")
      ->check(number_within(0.0, 2.0))
      ->capture_default_str();
  cmd->add_option(
      "--sensing", o->sensing,
      "The controller's sensing tolerance DELTA_P,DELTA_PHI (docs/spec.md section 6; default "
      "2e-3 and 1e-5 rad at the default task's size, scaled with A's size): it must cover the "
      "reading error, the simulation's penetration and where the simulator puts a contact's "
      "force (docs/execution.md)");
  cmd->add_option(
      "--reading", o->reading,
      "The reading error's bound DELTA_P,DELTA_PHI the readings are drawn within (default 1e-3 "
      "and 5e-6 rad at the default task's size)");
  cmd->add_option("--jobs,-j", o->jobs,
                  "Runs executed in parallel (default: one per core of the affinity mask)")
      ->check(count_within(1, 1024));
  cmd->add_option(
      "--svg", o->svg_dir,
      "Write per run DIR/run-I.svg: the trajectories over the actual C-slice with the nominal "
      "plan, and the force error against time, with and without estimation");
  cmd->add_flag("--quiet", o->quiet, "No progress lines on standard error");
  add_json_flag(*cmd, o->json);
  return {cmd, [o] { return run_execute(*o); }};
}

}  // namespace gur::cli
