// One control cycle of the compliant-motion controller (docs/execution.md,
// "Cost of one cycle"):
// Controller::step() on the default task's top-surface slide with the
// sensing tolerance on — identification of the contacts the plan makes
// possible next, the estimators fed, the modified C-arc's v_t, F_d with
// friction, the PID — with estimation on and off. Target: ≤ 2 µs median,
// worst ≤ 3× the median. MuJoCo's step time is bench_sim's (when gur::sim is
// built). Inputs are prepared outside the timed loop: readings of the slide
// with errors within δ, and the reaction they would measure.
//
//   taskset -c 1 build/<dir>/benchmarks/bench_control
#include <benchmark/benchmark.h>

#include <vector>

#include "bench_stats.hpp"
#include "gur/fast/task.hpp"
#include "gur/motion/controller.hpp"
#include "gur/motion/execution.hpp"

namespace {

using namespace gur;

constexpr int kRepetitions = 10;

motion::Plan slide_plan() {
  motion::Plan p;
  motion::Segment slide;
  slide.kind = motion::SegmentKind::carc;
  slide.contacts = {*fast::parse_label("A:A.e0-B0.v6"), *fast::parse_label("B:A.v0-B0.e6")};
  slide.edge_from = {*fast::parse_label("B:A.v1-B0.e6")};
  slide.edge_to = {*fast::parse_label("B:A.v0-B0.e5"), *fast::parse_label("A:A.e3-B0.v6")};
  slide.n_i = {-10.2, 0.0, 0.0};
  slide.n_g = {-0.2, 0.0, 0.0};
  motion::Segment down;
  down.kind = motion::SegmentKind::carc;
  down.contacts = slide.edge_to;
  down.edge_to = {*fast::parse_label("B:A.v0-B0.e4"), *fast::parse_label("B:A.v1-B0.e4")};
  down.n_i = slide.n_g;
  down.n_g = {-0.2, -15.0, 0.0};
  p.segments = {slide, down};
  return p;
}

void control_cycle(benchmark::State& state, bool estimation) {
  motion::ControllerOptions o;
  o.estimation = estimation;
  o.sensing = {2e-3, 1e-5};
  o.time_limit = 1e12;
  // The most expensive path: the slide's two contacts observed by the
  // centre-of-pressure rule (off by default, docs/execution.md).
  o.observe_shared_faces = true;
  auto c = std::move(motion::Controller::create(fast::default_task(), slide_plan(), o).controller);
  // Readings along the slide (x from −9 to −1), the peg's bottom 10 µm above
  // nominal, and the reaction sliding +x: f_d up, μ·f_d back.
  motion::ReadingNoise noise(o.sensing, 11, 0.1);
  // The load at the hole's corner B0.v6 = (−5.2, 0): τ = (v6 − (x, y)) × F.
  std::vector<fast::Config> readings;
  std::vector<motion::Wrench> wrenches;
  for (int i = 0; i < 4096; ++i) {
    const fast::Config c{-9.0 + 8.0 * i / 4096.0, 0.01, 0.0};
    readings.push_back(noise.read(c));
    const double fx = -0.6, fy = 2.0, rx = -5.2 - c.x, ry = -c.y;
    wrenches.push_back({fx, fy, rx * fy - ry * fx});
  }
  std::size_t i = 0;
  double t = 0.0;
  std::uint64_t observed = 0;
  for (auto _ : state) {
    const motion::Command cmd = c->step(readings[i], wrenches[i], t);
    benchmark::DoNotOptimize(cmd);
    observed += cmd.observed;
    t += 1e-3;
    if (++i == readings.size()) {
      i = 0;
      c->reset();
    }
  }
  state.counters["observed"] =
      benchmark::Counter(static_cast<double>(observed), benchmark::Counter::kAvgIterations);
}

void BM_control_cycle_estimation_on(benchmark::State& state) { control_cycle(state, true); }
void BM_control_cycle_estimation_off(benchmark::State& state) { control_cycle(state, false); }

}  // namespace

GUR_BENCH_REPEATED(BM_control_cycle_estimation_on, kRepetitions);
GUR_BENCH_REPEATED(BM_control_cycle_estimation_off, kRepetitions);

BENCHMARK_MAIN();
