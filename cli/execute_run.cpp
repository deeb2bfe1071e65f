#include "execute_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <ostream>
#include <thread>

#include "cores.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/io/query.hpp"
#include "gur/sim/motion_world.hpp"

namespace gur::cli {

using motion::RunMetrics;

std::uint64_t run_seed(std::uint64_t s, std::uint64_t i) {
  std::uint64_t z = s * 0x9e3779b97f4a7c15ULL + (i + 1) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {

/// One execution in one mode.
std::optional<motion::ExecutionResult> execute_mode(const ExecuteSetup& s, const fast::Task& actual,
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

RunResult run_one(const ExecuteSetup& s, std::uint64_t seed) {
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

}  // namespace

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

std::string make_setup(const ExecuteRequest& r, ExecuteSetup& s) {
  const double L = fast::characteristic_length(s.nominal.moving);
  const double scale = L / 40.311288741492746;  // the default peg's L
  motion::ControllerOptions& c = s.controller;
  c.length = s.plan.length > 0.0 ? s.plan.length : L;
  c.speed = 2.0 * scale;
  c.mu = r.mu;
  c.goal_tolerance = 0.15 * scale;
  c.overshoot = 1.0 * scale;
  c.sensing = {2e-3 * scale, 1e-5};
  s.execution.reading = {1e-3 * scale, 5e-6};
  struct Pair {
    const char* name;
    const std::optional<fast::SensingTolerance>& given;
    fast::SensingTolerance& into;
  };
  for (const Pair& p :
       {Pair{"sensing", r.sensing, c.sensing}, Pair{"reading", r.reading, s.execution.reading}}) {
    if (!p.given) continue;
    p.into = *p.given;
    std::string key;
    if (const std::string why = io::sensing_refusal(p.into, key); !why.empty()) {
      std::string refusal = p.name;
      refusal += ": ";
      refusal += key;
      refusal += ": ";
      refusal += why;
      return refusal;
    }
  }
  c.time_limit = 3.0 * plan_length(s.plan) / c.speed + 5.0;
  s.execution.period = 1e-3;
  // The world: a light part on a soft damper (docs/execution.md, "Closing
  // the loop"), friction μ, no noslip.
  s.world.kv = 5.0;
  s.world.mass = 1e-3;
  s.world.noslip_iterations = 0;
  s.world.mu = r.mu;
  s.world.thickness = 10.0 * scale;
  s.with = r.with;
  s.without = r.without;
  s.trace = r.trace;
  return {};
}

std::vector<RunResult> run_all(const ExecuteRequest& r, const ExecuteSetup& s) {
  const std::size_t n = static_cast<std::size_t>(r.runs);
  std::vector<RunResult> results(n);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex print;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      results[i] = run_one(s, run_seed(r.seed, i));
      const std::size_t d = ++done;
      if (r.progress) {
        const std::lock_guard<std::mutex> lock(print);
        std::ostream& os = *r.progress;
        const RunResult& x = results[i];
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        os << "execute: run " << d << "/" << n << " (run " << i << ")";
        if (x.with)
          os << "  with: " << motion::to_string(x.with->status) << " " << std::setprecision(4)
             << x.with->time_to_goal << " s";
        if (x.without)
          os << "  without: " << motion::to_string(x.without->status) << " " << std::setprecision(4)
             << x.without->time_to_goal << " s";
        if (!x.error.empty()) os << "  error: " << x.error;
        os << "  [" << std::setprecision(3) << secs << " s]\n";
      }
    }
  };
  const std::size_t jobs =
      std::max<std::size_t>(1, std::min<std::size_t>(n, r.jobs > 0 ? r.jobs : available_cores()));
  std::vector<std::thread> pool;
  for (std::size_t j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return results;
}

ExecuteOutcome outcome_of(const ExecuteSetup& s, const std::vector<RunResult>& results) {
  std::vector<RunMetrics> with, without;
  double penetration = 0.0;
  for (const RunResult& r : results) {
    if (r.with)
      with.push_back(*r.with), penetration = std::max(penetration, r.with->penetration_max);
    if (r.without)
      without.push_back(*r.without),
          penetration = std::max(penetration, r.without->penetration_max);
  }
  ExecuteOutcome out;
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

OJson execute_json(const ExecuteRequest& r, const ExecuteSetup& s,
                   const std::vector<RunResult>& results, const ExecuteOutcome& out) {
  OJson j;
  j["task"] = s.nominal.name;
  OJson runs = OJson::array();
  for (const RunResult& x : results) {
    OJson run;
    run["seed"] = x.seed;
    if (x.with) run["with"] = metrics_json(*x.with);
    if (x.without) run["without"] = metrics_json(*x.without);
    runs.push_back(run);
  }
  j["runs"] = runs;
  OJson summary;
  if (s.with) summary["with"] = summary_json(out.with);
  if (s.without) summary["without"] = summary_json(out.without);
  if (out.both) summary["difference"] = summary_json(out.diff);
  j["summary"] = summary;
  j["penetration_max"] = out.penetration;
  OJson settings;
  settings["seed"] = r.seed;
  settings["mu"] = r.mu;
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
  return j;
}

}  // namespace gur::cli
