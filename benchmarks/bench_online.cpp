// The on-line path in real time (issue 3 "Done when", issue 6): observe()
// per observation (type-A and type-B, on the default task and on random
// tasks), a whole insertion sequence, the modified C-edge plus v_t, the
// modified C-arc update, contact identification over all 64 basic contacts
// of the default task, and the stages observe() is made of.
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

#include "gur/fast/actual.hpp"
#include "gur/fast/contact_edge.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/identify.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/uncertainty.hpp"
#include "gur/fast/validate.hpp"

namespace {

using namespace gur::fast;

constexpr std::uint64_t kSeed = 20261213;
constexpr int kRepetitions = 10;
constexpr std::size_t kObservations = 1024;

// The default task's contacts (Contact{type, vertex, edge, object}).
constexpr Contact kLeftWall{ContactType::B, 0, 5, 0};   // A.v0 on the left wall
constexpr Contact kBottomV1{ContactType::B, 1, 4, 0};   // A.v1 on the bottom
constexpr Contact kRightWall{ContactType::B, 1, 3, 0};  // A.v1 on the right wall
constexpr Contact kRightSide{ContactType::A, 3, 1, 0};  // A's right side on w3

double u01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1p-53; }

ContactEstimator estimator(const Task& t, const Contact& c) {
  return *ContactEstimator::create(t, c).estimator;
}

// Observations of contact c realized with an actual geometry: orientation in
// [φ_lo, φ_hi], contact point anywhere on the edge.
std::vector<Config> realized(const Task& t, const Task& actual, const Contact& c, double phi_lo,
                             double phi_hi, std::size_t n, std::mt19937_64& g) {
  std::vector<Config> v;
  v.reserve(n);
  while (v.size() < n) {
    const double phi = phi_lo + (phi_hi - phi_lo) * u01(g);
    const RealizedContact r = realize_contact(t, actual, c, phi, u01(g));
    if (r.ok) v.push_back(r.c);
  }
  return v;
}

// A random valid task: a star-shaped moving polygon and one static polygon,
// radii a few percent of the size (validate() must accept it).
Task random_task(std::mt19937_64& g) {
  auto star = [&g](double cx, double cy, double radius) {
    Polygon p;
    const int n = 3 + static_cast<int>(g() % 8);
    const double turn = u01(g);
    for (int i = 0; i < n; ++i) {
      const double th = 2 * M_PI * (i + turn + 0.45 * u01(g)) / n;
      const double r = radius * (0.4 + 0.6 * u01(g));
      p.vertices.push_back({cx + r * std::cos(th), cy + r * std::sin(th)});
    }
    double shortest = INFINITY;
    for (int i = 0; i < n; ++i) {
      const Vec2 d = p.vertices[(i + 1) % n] - p.vertices[i];
      shortest = std::min(shortest, std::hypot(d.x, d.y));
    }
    const double eps = shortest * (0.005 + 0.04 * u01(g));
    p.eps.assign(n, eps);
    p.eps_t.assign(n, eps * u01(g));
    return p;
  };
  for (;;) {
    Task t;
    t.name = "random";
    t.moving = star(0.0, 0.0, 1.0);
    t.statics.push_back(star(3.0, 0.0, 1.0));
    if (!has_errors(validate(t))) return t;
  }
}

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

struct DefaultInputs {
  Task task = default_task();
  ActualTask actual = draw_actual_task(task, kSeed);
  std::vector<Config> wall;  // type-B: A.v0 on the left wall, φ ∈ [−0.05, 0]
  std::vector<Config> side;  // type-A: A's right side on w3, φ ∈ [−0.05, 0]
  DefaultInputs() {
    std::mt19937_64 g(kSeed);
    wall = realized(task, actual.task, kLeftWall, -0.05, 0.0, kObservations, g);
    side = realized(task, actual.task, kRightSide, -0.05, 0.0, kObservations, g);
  }
};
const DefaultInputs& inputs() {
  static const DefaultInputs in;
  return in;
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

// Random tasks: 64 tasks, one random contact each, 16 realized observations
// per task, interleaved.
void BM_observe_random_tasks(benchmark::State& state) {
  std::mt19937_64 g(kSeed + 1);
  std::vector<ContactEstimator> est;
  std::vector<std::vector<Config>> obs;
  for (int k = 0; k < 64; ++k) {
    const Task t = random_task(g);
    const ActualTask a = draw_actual_task(t, g);
    const std::vector<Contact> all = enumerate_contacts(t);
    const Contact c = all[g() % all.size()];
    est.push_back(estimator(t, c));
    obs.push_back(realized(t, a.task, c, -M_PI, M_PI, 16, g));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i % 64;
    const EstimatorStatus s = est[k].observe(obs[k][(i / 64) % 16]);
    benchmark::DoNotOptimize(s);
    if (++i == 64 * 16) {
      i = 0;
      for (ContactEstimator& e : est) e.reset();
    }
  }
  benchmark::DoNotOptimize(est.data());
}

// A whole insertion on the default task, with an actual geometry: the peg
// tilted clockwise slides down the left wall on A.v0 (24 observations),
// jams against the corner w3 with its right side (both contacts observed,
// 8 + 8), straightens (A.v1 on the right wall, 8) and lands on the bottom
// (A.v1 on the bottom, 8): 56 observations, each with its contact's
// estimator. Reported per sequence; items = observations.
void BM_insertion_sequence(benchmark::State& state) {
  const Task& t = inputs().task;
  const Task& actual = inputs().actual.task;
  std::vector<ContactEstimator> est = {estimator(t, kLeftWall), estimator(t, kRightSide),
                                       estimator(t, kRightWall), estimator(t, kBottomV1)};
  struct Step {
    std::size_t estimator;
    Config c;
  };
  std::vector<Step> seq;
  for (int i = 0; i < 24; ++i) {
    const double phi = -0.04 + 0.001 * i;
    seq.push_back({0, realize_contact(t, actual, kLeftWall, phi, 0.9 - 0.03 * i).c});
  }
  for (int i = 0; i < 8; ++i) {
    const double phi = -0.02 + 0.0025 * i;
    seq.push_back({0, realize_contact(t, actual, kLeftWall, phi, 0.2).c});
    seq.push_back({1, realize_contact(t, actual, kRightSide, phi, 0.1 + 0.02 * i).c});
  }
  for (int i = 0; i < 8; ++i) {
    seq.push_back({2, realize_contact(t, actual, kRightWall, -0.002 * i, 0.5 + 0.05 * i).c});
  }
  for (int i = 0; i < 8; ++i) {
    seq.push_back({3, realize_contact(t, actual, kBottomV1, 0.0001 * i, 0.1 + 0.05 * i).c});
  }
  int ok = 0;
  for (auto _ : state) {
    for (ContactEstimator& e : est) e.reset();
    for (const Step& s : seq) {
      const EstimatorStatus r = est[s.estimator].observe(s.c);
      benchmark::DoNotOptimize(r);
      ok += r == EstimatorStatus::ok;
    }
    benchmark::DoNotOptimize(est.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(seq.size()));
  state.counters["accepted"] = benchmark::Counter(ok, benchmark::Counter::kAvgIterations);
}

// The errata's C-item: v1 on the bottom between the right wall and A's right
// side against w3; the face estimator has observed the actual contact.
struct ArcInputs {
  ContactEstimator face = estimator(inputs().task, kBottomV1);
  ContactEstimator first = estimator(inputs().task, kRightWall);
  ContactEstimator second = estimator(inputs().task, kRightSide);
  Config n_i, n_g;
  std::vector<Config> current;
  ArcInputs() {
    const Task& t = inputs().task;
    auto on_item = [&](double phi, double alpha) {
      const CEdge e1 = cedge(face.nominal_geometry(), first.nominal_geometry(), phi);
      const CEdge e2 = cedge(face.nominal_geometry(), second.nominal_geometry(), phi);
      const Vec2 p = e1.point + alpha * (e2.point - e1.point);
      return Config{p.x, p.y, phi};
    };
    n_i = on_item(-0.05, 0.25);
    n_g = on_item(-0.08, 0.75);
    face.observe(realize_contact_near(t, inputs().actual.task, kBottomV1, n_i).c);
    std::mt19937_64 g(kSeed + 2);
    for (int i = 0; i < 256; ++i) {
      const double s = u01(g);
      Config c = on_item(-0.05 - 0.03 * s, 0.25 + 0.5 * s);
      current.push_back(c);
    }
  }
};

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
  PreparedContact p = e.prepared();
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

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

#define GUR_BENCH(fn)                    \
  BENCHMARK(fn)                          \
      ->Repetitions(kRepetitions)        \
      ->ReportAggregatesOnly(true)       \
      ->ComputeStatistics("max", max_of) \
      ->ComputeStatistics("min", min_of)

GUR_BENCH(BM_observe_typeB_default);
GUR_BENCH(BM_observe_typeA_default);
GUR_BENCH(BM_observe_rejected);
GUR_BENCH(BM_observe_random_tasks);
GUR_BENCH(BM_insertion_sequence);
GUR_BENCH(BM_modified_cedge_and_vt);
GUR_BENCH(BM_modified_cedge);
GUR_BENCH(BM_modified_carc_update_and_vt);
GUR_BENCH(BM_identify_default);
GUR_BENCH(BM_stage_observe_contact);
GUR_BENCH(BM_stage_contact_vertex);
GUR_BENCH(BM_stage_edge_observation);
GUR_BENCH(BM_stage_beta_update);
GUR_BENCH(BM_stage_estimated_edge);
GUR_BENCH(BM_stage_modified_cface);
BENCHMARK(BM_observe_typeB_latency)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_observe_typeA_latency)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
