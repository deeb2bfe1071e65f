// The on-line path in real time (docs/estimator.md, "Speed"): observe()
// per observation (type-A and type-B, on the default task and on random
// tasks), a whole insertion sequence, the modified C-edge plus v_t, the
// modified C-arc update, a point of the nominal C-arc, contact
// identification over all 64 basic contacts of the default task, and the
// stages observe() is made of. bench_exact_online.cpp times the same
// operations in the exact reference on the same inputs (online_inputs.hpp);
// benchmarks/report.py prints both side by side with the ratio.
//
// Fixed seeds; every input is prepared outside the timed loop and every
// result kept alive with benchmark::DoNotOptimize. Each benchmark runs
// kRepetitions times and reports the mean, median, stddev, cv and the
// max ("worst") and min over the repetitions. The *_latency benchmarks time
// every call with steady_clock and report the per-call median, 99th
// percentile and maximum as counters (p50_ns, p99_ns, max_ns); on a shared
// machine the maximum includes preemptions.
//
//   taskset -c 1 build/<dir>/benchmarks/bench_online
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "bench_stats.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/contact_edge.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/identify.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/uncertainty.hpp"
#include "online_inputs.hpp"

namespace {

using namespace gur::bench;

constexpr int kRepetitions = 10;

// Runs observe() over a prepared list, resetting when it wraps around.
void observe_loop(benchmark::State& state, ContactEstimator e, const std::vector<Config>& obs) {
  std::size_t i = 0;
  int ok = 0;
  for (auto _ : state) {
    const EstimatorStatus s = e.observe(obs[i]);
    benchmark::DoNotOptimize(s);
    ok += s == EstimatorStatus::ok;
    if (++i == obs.size()) {
      i = 0;
      e.reset();
    }
  }
  benchmark::DoNotOptimize(e);
  state.counters["accepted"] = benchmark::Counter(ok, benchmark::Counter::kAvgIterations);
}

// Per-call latency counters over a prepared list.
void observe_latency(benchmark::State& state, ContactEstimator e, const std::vector<Config>& obs) {
  std::vector<double> ns;
  ns.reserve(1 << 20);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const EstimatorStatus s = e.observe(obs[i]);
    benchmark::DoNotOptimize(s);
    const auto t1 = std::chrono::steady_clock::now();
    if (ns.size() < ns.capacity())
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    if (++i == obs.size()) {
      i = 0;
      e.reset();
    }
  }
  std::sort(ns.begin(), ns.end());
  if (!ns.empty()) {
    state.counters["p50_ns"] = ns[ns.size() / 2];
    state.counters["p99_ns"] = ns[ns.size() * 99 / 100];
    state.counters["max_ns"] = ns.back();
  }
}

void BM_observe_typeB_default(benchmark::State& state) {
  observe_loop(state, estimator(inputs().task, kLeftWall), inputs().wall);
}
void BM_observe_typeA_default(benchmark::State& state) {
  observe_loop(state, estimator(inputs().task, kRightSide), inputs().side);
}
void BM_observe_typeB_latency(benchmark::State& state) {
  observe_latency(state, estimator(inputs().task, kLeftWall), inputs().wall);
}
void BM_observe_typeA_latency(benchmark::State& state) {
  observe_latency(state, estimator(inputs().task, kRightSide), inputs().side);
}

// A rejected observation (V_v ∩ E(0) empty): the early exit.
void BM_observe_rejected(benchmark::State& state) {
  std::vector<Config> far = inputs().wall;
  for (Config& c : far) c.x -= 1.0;
  observe_loop(state, estimator(inputs().task, kLeftWall), far);
}

// Random tasks (online_inputs.hpp): 64 tasks, one random contact each, 16
// realized observations per task, interleaved.
void BM_observe_random_tasks(benchmark::State& state) {
  const RandomInputs in;
  std::vector<ContactEstimator> est;
  for (std::size_t k = 0; k < in.tasks.size(); ++k) {
    est.push_back(estimator(in.tasks[k], in.contacts[k]));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i % 64;
    const EstimatorStatus s = est[k].observe(in.obs[k][(i / 64) % 16]);
    benchmark::DoNotOptimize(s);
    if (++i == 64 * 16) {
      i = 0;
      for (ContactEstimator& e : est) e.reset();
    }
  }
  benchmark::DoNotOptimize(est.data());
}

// The insertion sequence of online_inputs.hpp (56 observations over four
// estimators). Reported per sequence; items = observations.
void BM_insertion_sequence(benchmark::State& state) {
  std::vector<ContactEstimator> est;
  for (const Contact& c : insertion_contacts()) est.push_back(estimator(inputs().task, c));
  const std::vector<InsertionStep> seq = insertion_sequence();
  int ok = 0;
  for (auto _ : state) {
    for (ContactEstimator& e : est) e.reset();
    for (const InsertionStep& s : seq) {
      const EstimatorStatus r = est[s.estimator].observe(s.c);
      benchmark::DoNotOptimize(r);
      ok += r == EstimatorStatus::ok;
    }
    benchmark::DoNotOptimize(est.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(seq.size()));
  state.counters["accepted"] = benchmark::Counter(ok, benchmark::Counter::kAvgIterations);
}

// The errata's C-item (online_inputs.hpp, ArcInputs): the modified C-edge of
// A.v1 on the bottom (observed) with A's right side on w3, and v_t on the
// modified C-arc of that face between the right wall and w3.
void BM_modified_cedge_and_vt(benchmark::State& state) {
  ArcInputs in;
  CArcEstimator arc(in.face, in.first, in.second, in.n_i, in.n_g,
                    characteristic_length(inputs().task.moving));
  arc.update();
  const CEdgeEstimator ce(in.face, in.second);
  std::size_t i = 0;
  for (auto _ : state) {
    const Config& c = in.current[i];
    const CEdge e = ce.at(c.phi);
    const Tangent v = arc.tangent(c);
    benchmark::DoNotOptimize(e);
    benchmark::DoNotOptimize(v);
    i = (i + 1) & 255;
  }
}

void BM_modified_cedge(benchmark::State& state) {
  ArcInputs in;
  const CEdgeEstimator ce(in.face, in.second);
  std::size_t i = 0;
  for (auto _ : state) {
    const CEdge e = ce.at(in.current[i].phi);
    benchmark::DoNotOptimize(e);
    i = (i + 1) & 255;
  }
}

// After each accepted observation the C-arc must be recomputed from the new
// estimates: update() and then v_t.
void BM_modified_carc_update_and_vt(benchmark::State& state) {
  ArcInputs in;
  CArcEstimator arc(in.face, in.first, in.second, in.n_i, in.n_g,
                    characteristic_length(inputs().task.moving));
  std::size_t i = 0;
  for (auto _ : state) {
    const CStatus s = arc.update();
    const Tangent v = arc.tangent(in.current[i]);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(v);
    i = (i + 1) & 255;
  }
}

// A point of the nominal C-arc (8)–(9) of that C-item at the 256
// orientations: the float twin of bench_exact_online's BM_exact_carc_point.
void BM_carc_point(benchmark::State& state) {
  const ArcInputs in;
  const CItem item{in.face.nominal_geometry(),        in.first.nominal_geometry(),
                   in.second.nominal_geometry(),      in.face.nominal_geometry_error(),
                   in.first.nominal_geometry_error(), in.second.nominal_geometry_error()};
  const CArcResult arc = carc(item, in.n_i, in.n_g, kInfinity);
  std::size_t i = 0;
  for (auto _ : state) {
    const CArcPoint p = carc_point_at_phi(arc.arc, in.current[i].phi);
    benchmark::DoNotOptimize(p);
    i = (i + 1) & 255;
  }
}

// Identification of all 64 basic contacts of the default task at realized
// configurations (A.v0 on the left wall and A's right side on w3).
void BM_identify_default(benchmark::State& state) {
  const ContactIdentifier id = *ContactIdentifier::create(inputs().task).identifier;
  std::vector<ContactVerdict> out(id.size());
  std::vector<Config> cs(inputs().wall.begin(), inputs().wall.begin() + 128);
  cs.insert(cs.end(), inputs().side.begin(), inputs().side.begin() + 128);
  std::size_t i = 0;
  for (auto _ : state) {
    const IdentifySummary s = id.identify(cs[i], out);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(out.data());
    i = (i + 1) & 255;
  }
  state.counters["contacts"] = static_cast<double>(id.size());
}

// The stages of one type-B observe(), each alone (inputs precomputed), to
// show where the time goes.
struct StageInputs {
  ContactEstimator e = estimator(inputs().task, kLeftWall);
  PreparedContact p = gur::fast::detail::prepared(e);
  std::vector<ObservedContact> o;
  std::vector<ContactVertex> cv;
  std::vector<EdgeObservation> eo;
  StageInputs() {
    for (std::size_t i = 0; i < 256; ++i) {
      o.push_back(observe_contact(p, inputs().wall[i]));
      cv.push_back(contact_vertex(o.back()));
      eo.push_back(edge_observation(o.back()));
    }
  }
};

void BM_stage_observe_contact(benchmark::State& state) {
  StageInputs in;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(observe_contact(in.p, inputs().wall[i]));
    i = (i + 1) & 255;
  }
}
void BM_stage_contact_vertex(benchmark::State& state) {
  StageInputs in;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(contact_vertex(in.o[i]));
    i = (i + 1) & 255;
  }
}
void BM_stage_edge_observation(benchmark::State& state) {
  StageInputs in;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(edge_observation(in.o[i]));
    i = (i + 1) & 255;
  }
}
void BM_stage_beta_update(benchmark::State& state) {
  StageInputs in;
  const BetaRange r0 = in.e.beta_range();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(update(r0, in.eo[i]));
    i = (i + 1) & 255;
  }
}
void BM_stage_estimated_edge(benchmark::State& state) {
  StageInputs in;
  const Bounded beta_e{-0.001, 1e-16};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(estimated_edge(in.o[i], beta_e, in.cv[i].estimate));
    benchmark::DoNotOptimize(vertex_estimate_in_T(in.cv[i], inputs().wall[i]));
    i = (i + 1) & 255;
  }
}
void BM_stage_modified_cface(benchmark::State& state) {
  StageInputs in;
  in.e.observe(inputs().wall[0]);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cface(in.e.geometry(), inputs().wall[i].phi, in.e.geometry_error()));
    i = (i + 1) & 255;
  }
}

#define GUR_BENCH(fn) GUR_BENCH_REPEATED(fn, kRepetitions)

GUR_BENCH(BM_observe_typeB_default);
GUR_BENCH(BM_observe_typeA_default);
GUR_BENCH(BM_observe_rejected);
GUR_BENCH(BM_observe_random_tasks);
GUR_BENCH(BM_insertion_sequence);
GUR_BENCH(BM_modified_cedge_and_vt);
GUR_BENCH(BM_modified_cedge);
GUR_BENCH(BM_modified_carc_update_and_vt);
GUR_BENCH(BM_carc_point);
GUR_BENCH(BM_identify_default);
GUR_BENCH(BM_stage_observe_contact);
GUR_BENCH(BM_stage_contact_vertex);
GUR_BENCH(BM_stage_edge_observation);
GUR_BENCH(BM_stage_beta_update);
GUR_BENCH(BM_stage_estimated_edge);
GUR_BENCH(BM_stage_modified_cface);
BENCHMARK(BM_observe_typeB_latency)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->ComputeStatistics("max", gur_bench::max_of);
BENCHMARK(BM_observe_typeA_latency)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->ComputeStatistics("max", gur_bench::max_of);

}  // namespace

BENCHMARK_MAIN();
