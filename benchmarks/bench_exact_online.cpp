// The on-line path in the exact reference (gur::exact), on the same inputs as
// bench_online.cpp (online_inputs.hpp), so that one run gives the float and
// exact times side by side: benchmarks/report.py pairs BM_exact_<name> here
// with BM_<name> there and prints the ratio float/exact. And the
// certification campaign's throughput (gur::compare: generate() + cross_check()
// of one case, cases per second).
//
//   taskset -c 1 build/<dir>/benchmarks/bench_exact_online
//
// Fixed seeds; inputs prepared outside the timed loop; results kept alive.
// Each benchmark runs kRepetitions times and reports the mean, median,
// stddev, cv, and the max ("worst") and min over the repetitions.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "bench_stats.hpp"
#include "gur/compare/crosscheck.hpp"
#include "gur/compare/generators.hpp"
#include "gur/exact/cspace.hpp"
#include "gur/exact/estimator.hpp"
#include "online_inputs.hpp"

namespace {

using namespace gur::bench;
namespace ex = gur::exact;

constexpr int kRepetitions = 5;

ex::ContactEstimator exact_estimator(const Contact& c) {
  return ex::ContactEstimator(inputs().task, c);
}

// observe() over a prepared list, resetting when it wraps around (as the
// float benchmark does).
void observe_loop(benchmark::State& state, ex::ContactEstimator e, const std::vector<Config>& obs) {
  std::size_t i = 0;
  int ok = 0;
  for (auto _ : state) {
    const ex::EstimatorStatus s = e.observe(obs[i]);
    benchmark::DoNotOptimize(s);
    ok += s == ex::EstimatorStatus::ok;
    if (++i == obs.size()) {
      i = 0;
      e.reset();
    }
  }
  state.counters["accepted"] = benchmark::Counter(ok, benchmark::Counter::kAvgIterations);
}

void BM_exact_observe_typeB_default(benchmark::State& state) {
  observe_loop(state, exact_estimator(kLeftWall), inputs().wall);
}
void BM_exact_observe_typeA_default(benchmark::State& state) {
  observe_loop(state, exact_estimator(kRightSide), inputs().side);
}

// The insertion sequence of online_inputs.hpp; reported per sequence,
// items = observations.
void BM_exact_insertion_sequence(benchmark::State& state) {
  std::vector<ex::ContactEstimator> est;
  for (const Contact& c : insertion_contacts()) est.push_back(exact_estimator(c));
  const std::vector<InsertionStep> seq = insertion_sequence();
  int ok = 0;
  for (auto _ : state) {
    for (ex::ContactEstimator& e : est) e.reset();
    for (const InsertionStep& s : seq) {
      const ex::EstimatorStatus r = est[s.estimator].observe(s.c);
      benchmark::DoNotOptimize(r);
      ok += r == ex::EstimatorStatus::ok;
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(seq.size()));
  state.counters["accepted"] = benchmark::Counter(ok, benchmark::Counter::kAvgIterations);
}

// The modified C-edge (34) of the errata's C-item (A.v1 on the bottom, after
// the same observation as the float benchmark, with A's right side on w3),
// at the same 256 orientations.
void BM_exact_modified_cedge(benchmark::State& state) {
  const ArcInputs in;
  ex::ContactEstimator face = exact_estimator(kBottomV1);
  const ex::ContactEstimator second = exact_estimator(kRightSide);
  face.observe(in.face.last_observation());
  std::size_t i = 0;
  for (auto _ : state) {
    const ex::CEdge e = ex::cedge(face.geometry(), second.geometry(), in.current[i].phi);
    benchmark::DoNotOptimize(e);
    i = (i + 1) & 255;
  }
  state.counters["face_observations"] = face.observations();
}

// A point of the nominal C-arc (8)–(9) of that C-item at the 256
// orientations (the exact reference has no v_t; the float twin is
// BM_carc_point in bench_online).
void BM_exact_carc_point(benchmark::State& state) {
  const ArcInputs in;
  const Task& t = inputs().task;
  const ex::CItem item{contact_features(t, kBottomV1), contact_features(t, kRightWall),
                       contact_features(t, kRightSide)};
  std::size_t i = 0;
  for (auto _ : state) {
    const ex::CArcPoint p = ex::carc_point_at_phi(item, in.n_i, in.n_g, in.current[i].phi);
    benchmark::DoNotOptimize(p);
    i = (i + 1) & 255;
  }
}

// The certification campaign's throughput: case i of seed 1 generated and
// cross-checked (every float on-line result against the exact reference),
// i cycling over the first 200 cases (all generators). items/s = cases/s.
// BM_certify_case is `gur certify`'s default, the filter tier (the
// reference at 64 bits) first (docs/certification.md §10);
// BM_certify_case_interval_twin is `gur certify --interval-twin`, the
// reference's interval twin before it (§10.1); BM_certify_case_exact_only is
// `gur certify --exact-only`. "filtered" is the share of the cases the
// filter tier decided, "interval" the share the interval twin decided.
void certify_loop(benchmark::State& state, const gur::compare::CrossCheckOptions& opt) {
  std::uint64_t i = 0;
  std::int64_t filtered = 0, interval = 0;
  for (auto _ : state) {
    const gur::compare::Case c = gur::compare::generate(1, i);
    const gur::compare::CaseResult r = gur::compare::cross_check(c, opt);
    benchmark::DoNotOptimize(r);
    filtered += r.filtered ? 1 : 0;
    interval += r.interval ? 1 : 0;
    i = (i + 1) % 200;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["filtered"] =
      benchmark::Counter(static_cast<double>(filtered), benchmark::Counter::kAvgIterations);
  state.counters["interval"] =
      benchmark::Counter(static_cast<double>(interval), benchmark::Counter::kAvgIterations);
}
void BM_certify_case(benchmark::State& state) { certify_loop(state, {}); }
void BM_certify_case_interval_twin(benchmark::State& state) {
  gur::compare::CrossCheckOptions opt;
  opt.interval_twin = true;
  certify_loop(state, opt);
}
void BM_certify_case_exact_only(benchmark::State& state) {
  gur::compare::CrossCheckOptions opt;
  opt.exact_only = true;
  certify_loop(state, opt);
}

#define GUR_BENCH(fn) GUR_BENCH_REPEATED(fn, kRepetitions)

GUR_BENCH(BM_exact_observe_typeB_default)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_exact_observe_typeA_default)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_exact_insertion_sequence)->Unit(benchmark::kMillisecond);
GUR_BENCH(BM_exact_modified_cedge)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_exact_carc_point)->Unit(benchmark::kMicrosecond);
GUR_BENCH(BM_certify_case)->Unit(benchmark::kMillisecond);
GUR_BENCH(BM_certify_case_interval_twin)->Unit(benchmark::kMillisecond);
GUR_BENCH(BM_certify_case_exact_only)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
