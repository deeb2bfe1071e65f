// Time per update (docs/peers.md, "Speed"): gur's ContactEstimator::observe()
// against one update of Orocos BFL's EKF, iterated EKF (5 iterations) and
// bootstrap particle filter (1000 particles) over the Leuven model
// (leuven.hpp), on the streams of streams.hpp: 16 streams of the default
// task's insertion and 16 of random tasks, exact readings and readings
// within δ; and the same EKF update written out on fixed-size arrays
// (PlainEkf, timed with its rebuild, like gur's reset). Each BFL filter is rebuilt (timing paused)
// when its stream of 50 readings ends; gur's estimator is reset (timed, as in bench_online.cpp).
// Same repetitions and aggregates as the other gur benchmarks
// (bench_stats.hpp).
//
//   taskset -c 1 build/<dir>/benchmarks/peers/bench_peers
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "../bench_stats.hpp"
#include "gur/fast/estimator.hpp"
#include "leuven.hpp"
#include "streams.hpp"

namespace {

using namespace gur;
using namespace gur::peers;

constexpr int kRepetitions = 10;
constexpr std::uint64_t kSeed = 20261222;
constexpr std::size_t kStreams = 16;

const std::vector<Stream>& streams(Family f) {
  static const std::vector<Stream> def = [] {
    std::vector<Stream> v;
    for (std::size_t k = 0; k < kStreams; ++k)
      v.push_back(make_stream(Family::default_task, kSeed, k));
    return v;
  }();
  static const std::vector<Stream> rnd = [] {
    std::vector<Stream> v;
    for (std::size_t k = 0; k < kStreams; ++k)
      v.push_back(make_stream(Family::random_task, kSeed, k));
    return v;
  }();
  return f == Family::default_task ? def : rnd;
}

const std::vector<Config>& readings(const Stream& s, bool sensed) {
  return sensed ? s.sensed : s.exact;
}

void gur_observe(benchmark::State& state, Family f, bool sensed) {
  std::vector<fast::ContactEstimator> est;
  for (const Stream& s : streams(f))
    est.push_back(
        *fast::ContactEstimator::create(
             s.task, s.contact, fast::EstimatorOptions{sensed ? s.delta : fast::SensingTolerance{}})
             .estimator);
  std::size_t k = 0, i = 0;
  for (auto _ : state) {
    const fast::EstimatorStatus st = est[k].observe(readings(streams(f)[k], sensed)[i]);
    benchmark::DoNotOptimize(st);
    if (++i == readings(streams(f)[k], sensed).size()) {
      est[k].reset();
      i = 0;
      k = (k + 1) % est.size();
    }
  }
}

void peer_update(benchmark::State& state, PeerKind kind, Family f, bool sensed) {
  const std::vector<Stream>& ss = streams(f);
  std::size_t k = 0, i = 0;
  PeerFilter filter(kind, ss[0].model, peer_options(ss[0], sensed), kSeed);
  for (auto _ : state) {
    const bool ok = filter.update(readings(ss[k], sensed)[i]);
    benchmark::DoNotOptimize(ok);
    if (++i == readings(ss[k], sensed).size()) {
      state.PauseTiming();
      i = 0;
      k = (k + 1) % ss.size();
      filter = PeerFilter(kind, ss[k].model, peer_options(ss[k], sensed), kSeed + k);
      state.ResumeTiming();
    }
  }
}

// The same EKF update on fixed-size arrays (PlainEkf): no library overhead.
void plain_update(benchmark::State& state, Family f, bool sensed) {
  const std::vector<Stream>& ss = streams(f);
  std::size_t k = 0, i = 0;
  PlainEkf filter(ss[0].model, peer_options(ss[0], sensed));
  for (auto _ : state) {
    filter.update(readings(ss[k], sensed)[i]);
    benchmark::DoNotOptimize(filter.x);
    if (++i == readings(ss[k], sensed).size()) {
      i = 0;
      k = (k + 1) % ss.size();
      filter = PlainEkf(ss[k].model, peer_options(ss[k], sensed));
    }
  }
}

void BM_gur_default_exact(benchmark::State& s) { gur_observe(s, Family::default_task, false); }
void BM_gur_default_sensed(benchmark::State& s) { gur_observe(s, Family::default_task, true); }
void BM_gur_random_exact(benchmark::State& s) { gur_observe(s, Family::random_task, false); }
void BM_ekf_default_exact(benchmark::State& s) {
  peer_update(s, PeerKind::ekf, Family::default_task, false);
}
void BM_ekf_default_sensed(benchmark::State& s) {
  peer_update(s, PeerKind::ekf, Family::default_task, true);
}
void BM_ekf_random_exact(benchmark::State& s) {
  peer_update(s, PeerKind::ekf, Family::random_task, false);
}
void BM_plain_ekf_default_exact(benchmark::State& s) {
  plain_update(s, Family::default_task, false);
}
void BM_plain_ekf_random_exact(benchmark::State& s) { plain_update(s, Family::random_task, false); }
void BM_iekf_default_exact(benchmark::State& s) {
  peer_update(s, PeerKind::iekf, Family::default_task, false);
}
void BM_iekf_random_exact(benchmark::State& s) {
  peer_update(s, PeerKind::iekf, Family::random_task, false);
}
void BM_pf_default_exact(benchmark::State& s) {
  peer_update(s, PeerKind::pf, Family::default_task, false);
}
void BM_pf_default_sensed(benchmark::State& s) {
  peer_update(s, PeerKind::pf, Family::default_task, true);
}
void BM_pf_random_exact(benchmark::State& s) {
  peer_update(s, PeerKind::pf, Family::random_task, false);
}

GUR_BENCH_REPEATED(BM_gur_default_exact, kRepetitions);
GUR_BENCH_REPEATED(BM_gur_default_sensed, kRepetitions);
GUR_BENCH_REPEATED(BM_gur_random_exact, kRepetitions);
GUR_BENCH_REPEATED(BM_ekf_default_exact, kRepetitions);
GUR_BENCH_REPEATED(BM_ekf_default_sensed, kRepetitions);
GUR_BENCH_REPEATED(BM_ekf_random_exact, kRepetitions);
GUR_BENCH_REPEATED(BM_plain_ekf_default_exact, kRepetitions);
GUR_BENCH_REPEATED(BM_plain_ekf_random_exact, kRepetitions);
GUR_BENCH_REPEATED(BM_iekf_default_exact, kRepetitions);
GUR_BENCH_REPEATED(BM_iekf_random_exact, kRepetitions);
GUR_BENCH_REPEATED(BM_pf_default_exact, kRepetitions)->Unit(benchmark::kMicrosecond);
GUR_BENCH_REPEATED(BM_pf_default_sensed, kRepetitions)->Unit(benchmark::kMicrosecond);
GUR_BENCH_REPEATED(BM_pf_random_exact, kRepetitions)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
