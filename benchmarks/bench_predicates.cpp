// The orientation predicate's tiers: float triage alone, exact stage alone,
// and the composed predicate on decided and on near-tie inputs.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "gur/fast/predicates.hpp"

namespace {

using gur::fast::Vec2;

struct Triple {
  Vec2 a, b, c;
};

// Fixed seed: the same inputs on every run.
std::vector<Triple> make_inputs(bool near_tie) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  std::vector<Triple> v(1024);
  for (Triple& t : v) {
    t.a = {u(rng), u(rng)};
    t.b = {u(rng), u(rng)};
    if (near_tie) {
      const double s = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      t.c = t.a + s * (t.b - t.a);
      t.c.y = std::nextafter(t.c.y, 1e300);
    } else {
      t.c = {u(rng), u(rng)};
    }
  }
  return v;
}

template <gur::fast::Sign (*F)(Vec2, Vec2, Vec2)>
void run(benchmark::State& state, bool near_tie) {
  const std::vector<Triple> in = make_inputs(near_tie);
  std::size_t i = 0;
  for (auto _ : state) {
    const Triple& t = in[i++ & 1023];
    benchmark::DoNotOptimize(F(t.a, t.b, t.c));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_Orient2dTriage(benchmark::State& s) { run<gur::fast::orient2d_triage>(s, false); }
void BM_Orient2dExact(benchmark::State& s) { run<gur::fast::orient2d_exact>(s, false); }
void BM_Orient2dNearTie(benchmark::State& s) { run<gur::fast::orient2d>(s, true); }

}  // namespace

BENCHMARK(BM_Orient2dTriage);
BENCHMARK(BM_Orient2dExact);
BENCHMARK(BM_Orient2dNearTie);
BENCHMARK_MAIN();
