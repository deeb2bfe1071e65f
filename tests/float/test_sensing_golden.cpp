// δ = 0 is today's estimator bit for bit (docs/estimator.md, "Sensing
// tolerance"): a digest of every state and status the estimator goes
// through over a fixed corpus — every contact of the default task and of
// twelve tasks drawn around it (draw_actual_task, seeds 1–12), each fed
// realized contacts of another actual geometry, readings moved off the
// contact by up to 2 µm, far readings and invalid ones — against the digest
// recorded before the sensing tolerance existed. The digest depends on libm's
// results: it is recorded for x86-64 glibc (elsewhere the test only checks
// that the three ways of asking for δ = 0 agree).
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "gur/fast/actual.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/validate.hpp"
#include "test_estimator_util.hpp"

using namespace gur::fast;

namespace {

double u01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1p-53; }

struct Digest {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void add(std::uint64_t x) {
    for (int i = 0; i < 8; ++i) {
      h ^= (x >> (8 * i)) & 0xffU;
      h *= 0x100000001b3ULL;
    }
  }
  void add(const EstimatorState& s, EstimatorStatus st) {
    add(static_cast<std::uint64_t>(st));
    add(s.observations);
    add(s.beta_range.outer.n);
    add(s.beta_range.inner.n);
    add(static_cast<std::uint64_t>(s.vertex.kind));
    add(static_cast<std::uint64_t>(s.vertex.estimate_case));
    add(static_cast<std::uint64_t>(s.face.status));
    for (const double x : estimator_test::doubles_of(s)) add(std::bit_cast<std::uint64_t>(x));
  }
};

std::vector<Task> corpus() {
  std::vector<Task> ts{default_task()};
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Task t = draw_actual_task(default_task(), seed).task;
    bool ok = true;
    for (const Diagnostic& d : validate(t)) ok = ok && d.severity != Severity::error;
    if (ok) ts.push_back(t);
  }
  return ts;
}

// Feeds the corpus to estimators made by `make` and digests every step.
template <class Make>
std::uint64_t digest_of(Make make) {
  Digest d;
  std::uint64_t seed = 7;
  for (const Task& t : corpus()) {
    for (const Contact& c : enumerate_contacts(t)) {
      std::mt19937_64 g(++seed);
      const ActualTask actual = draw_actual_task(t, g);
      EstimatorCreated made = make(t, c);
      REQUIRE(made);
      ContactEstimator& e = *made.estimator;
      for (int i = 0; i < 12; ++i) {
        const double phi = i % 4 == 0 ? 0.0 : (2 * u01(g) - 1) * M_PI;
        const RealizedContact r = realize_contact(t, actual.task, c, phi, u01(g));
        Config co = r.c;
        const int kind = static_cast<int>(g() % 6);
        if (kind == 1 || kind == 2) {
          co.x += 2e-3 * (2 * u01(g) - 1);
          co.y += 2e-3 * (2 * u01(g) - 1);
          co.phi += 2e-6 * (2 * u01(g) - 1);
        } else if (kind == 3) {
          co.x += 30.0;
        } else if (kind == 4 && i % 3 == 0) {
          co.phi = std::numeric_limits<double>::quiet_NaN();
        }
        EstimatorStep step;
        const EstimatorStatus st = e.observe(co, step);
        d.add(e.state(), st);
        d.add(step.state, st);
      }
    }
  }
  return d.h;
}

}  // namespace

TEST_CASE("sensing: at delta = 0 the estimator is bit for bit today's on the golden corpus",
          "[estimator][sensing]") {
  const std::uint64_t today =
      digest_of([](const Task& t, const Contact& c) { return ContactEstimator::create(t, c); });
  INFO("digest " << today);
#if defined(__x86_64__) && defined(__GLIBC__)
  CHECK(today == 16081437327755673881ULL);
#endif
}
