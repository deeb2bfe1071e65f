// MuJoCo's step time on the default task, beside the control-cycle benchmark
// (docs/execution.md, "Cost of one cycle"): one World::step() of an actual
// default task (seed 3), A free (no contact), A pressed onto the top surface
// (4 contact points), and A sliding along it with friction; and the
// penetration gauge at a new orientation (a float C-slice) and at a cached
// one. Each runs kRepetitions times (median, max over repetitions).
//
//   taskset -c 1 build/<dir>/benchmarks/bench_sim
#include <benchmark/benchmark.h>

#include <memory>

#include "bench_stats.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/task.hpp"
#include "gur/sim/penetration.hpp"
#include "gur/sim/world.hpp"

namespace {

constexpr int kRepetitions = 10;

const gur::fast::Task& task() {
  static const gur::fast::Task t = gur::fast::draw_actual_task(gur::fast::default_task(), 3).task;
  return t;
}

// A world with A pressed onto the top surface (settled), then given `v`.
std::unique_ptr<gur::sim::World> world(bool contact, gur::fast::Config v) {
  auto w = gur::sim::World::create(task(), {-15.0, contact ? 0.2 : 5.0, 0.0}).world;
  if (contact) {
    w->set_velocity({0.0, -1.0, 0.0});
    for (int k = 0; k < 3000; ++k) w->step();
  }
  w->set_velocity(v);
  return w;
}

void BM_step_free(benchmark::State& state) {
  auto w = world(false, {0.1, 0.0, 0.0});
  for (auto _ : state) {
    w->step();
    benchmark::DoNotOptimize(w->reaction());
  }
}

void BM_step_pressed(benchmark::State& state) {
  auto w = world(true, {0.0, -1.0, 0.0});
  for (auto _ : state) {
    w->step();
    benchmark::DoNotOptimize(w->reaction());
  }
  state.counters["contacts"] = w->contact_count();
}

void BM_step_sliding(benchmark::State& state) {
  auto w = world(true, {1.0, -1.0, 0.0});
  for (auto _ : state) {
    w->step();
    benchmark::DoNotOptimize(w->reaction());
  }
}

void BM_penetration_new_phi(benchmark::State& state) {
  gur::sim::PenetrationGauge g(task());
  double phi = 1e-4;
  for (auto _ : state) {
    phi += 1e-9;
    benchmark::DoNotOptimize(g.measure({-15.0, 0.02, phi}));
  }
}

void BM_penetration_cached_phi(benchmark::State& state) {
  gur::sim::PenetrationGauge g(task());
  double y = 0.02;
  for (auto _ : state) {
    y += 1e-12;
    benchmark::DoNotOptimize(g.measure({-15.0, y, 1e-4}));
  }
}

}  // namespace

#define GUR_BENCH(fn) GUR_BENCH_REPEATED(fn, kRepetitions)
GUR_BENCH(BM_step_free);
GUR_BENCH(BM_step_pressed);
GUR_BENCH(BM_step_sliding);
GUR_BENCH(BM_penetration_new_phi);
GUR_BENCH(BM_penetration_cached_phi);

BENCHMARK_MAIN();
