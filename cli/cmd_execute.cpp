// gur execute: the plan executed in closed loop in the MuJoCo world, N actual
// geometries, each with and without estimation from the same start, and
// the paper's claim measured (docs/execution.md).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "execute_run.hpp"
#include "execute_svg.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/io/format.hpp"
#include "gur/io/plan_io.hpp"
#include "gur/io/query.hpp"
#include "gur/motion/controller.hpp"
#include "gur/motion/execution.hpp"
#include "gur/motion/metrics.hpp"
#include "gur/motion/plan_check.hpp"
#include "options.hpp"
#include "output.hpp"

namespace gur::cli {

namespace {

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

/// DIR/run-I.svg per run; false, with the message written, if one cannot be.
bool write_svgs(const ExecuteOptions& o, const ExecuteSetup& s,
                const std::vector<RunResult>& results) {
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

void print_text(const ExecuteOptions& o, const ExecuteSetup& s, std::size_t n,
                const ExecuteOutcome& out) {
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
  ExecuteRequest r;
  r.runs = o.runs;
  r.seed = o.seed;
  r.with = o.estimation != "off";
  r.without = o.estimation != "on";
  r.mu = o.mu;
  r.jobs = o.jobs;
  r.trace = !o.svg_dir.empty();
  r.progress = o.quiet ? nullptr : &std::cerr;
  struct Pair {
    const char* option;
    const std::string& text;
    std::optional<fast::SensingTolerance>& into;
  };
  for (const Pair& p :
       {Pair{"--sensing", o.sensing, r.sensing}, Pair{"--reading", o.reading, r.reading}}) {
    if (p.text.empty()) continue;
    std::vector<double> d;
    if (!parse_number_list(p.text, 2, d)) {
      std::cerr << "gur execute: " << p.option << " expects DELTA_P,DELTA_PHI, got \"" << p.text
                << "\"\n";
      return kExitBadInput;
    }
    p.into = fast::SensingTolerance{d[0], d[1]};
  }
  ExecuteSetup s;
  s.nominal = task->task;
  s.task_source = task->source;
  s.plan = *plan;
  if (const std::string why = make_setup(r, s); !why.empty()) {
    std::cerr << "gur execute: --" << why << '\n';
    return kExitBadInput;
  }

  const std::vector<RunResult> results = run_all(r, s);
  for (const RunResult& x : results) {
    if (!x.error.empty()) {
      std::cerr << "gur execute: run with seed " << x.seed << ": " << x.error << '\n';
      return kExitFailed;
    }
  }
  const ExecuteOutcome out = outcome_of(s, results);
  if (!o.svg_dir.empty() && !write_svgs(o, s, results)) return kExitFailed;
  if (o.json) {
    std::cout << execute_json(r, s, results, out).dump(2) << '\n';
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
