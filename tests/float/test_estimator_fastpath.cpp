// The estimator's shortcuts against the building blocks they stand in for
// (docs/estimator.md, "Skipping pairs that cannot cut R_β"):
//   * R_β: observe() skips the pair bounds when both pairs certainly admit
//     the whole committed range. Its outer set is then bit for bit what
//     update() gives, and its inner set contains update()'s (it is kept
//     whole where update() rounds it inward once more);
//   * the estimated edge: the distance in the frame where ψ + β_e changes
//     with φ_o comes from the rotation of φ_o instead of a second sincos;
//     it estimates the same real quantity as estimated_edge(), so the two
//     differ by at most the sum of their bounds, and the angles are equal;
//   * V_v ∩ E(0): computed without re-checking what observe_contact()
//     checked, it is contact_vertex(o) bit for bit.
// Over realized sequences on the default task and on random valid tasks.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <rapidcheck/catch.h>

#include "gur/fast/actual.hpp"
#include "gur/fast/contact_edge.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/uncertainty.hpp"
#include "task_gen.hpp"
#include "test_estimator_util.hpp"

using namespace gur::fast;

namespace {

double u01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1p-53; }

// Every interval of `inner` lies inside one interval of `outer`.
bool covers(const BetaSet& outer, const BetaSet& inner) {
  for (std::uint8_t i = 0; i < inner.n; ++i) {
    bool in = false;
    for (std::uint8_t j = 0; j < outer.n; ++j) {
      in = in || (outer.iv[j].lo <= inner.iv[i].lo && inner.iv[i].hi <= outer.iv[j].hi);
    }
    if (!in) return false;
  }
  return true;
}

bool near(const Bounded& a, const Bounded& b) {
  return std::fabs(a.value - b.value) <= a.err + b.err;
}

struct Tally {
  int accepted = 0;
  int kept = 0;      // outer unchanged by an accepted observation
  int narrowed = 0;  // outer changed
};

// Feeds a realized sequence of contact c of t (actual geometry of `seed`)
// to an estimator and, in parallel, to update() observation by observation;
// checks both shortcuts after every accepted observation. Returns the tally.
Tally run(const Task& t, const Contact& c, std::uint64_t seed, int n) {
  Tally tally;
  const ActualTask actual = draw_actual_task(t, seed);
  std::mt19937_64 g(seed);
  EstimatorCreated made = ContactEstimator::create(t, c);
  REQUIRE(made);
  ContactEstimator& e = *made.estimator;
  BetaRange reference = e.beta_range();
  const double phi0 = -0.5 + u01(g);
  for (int i = 0; i < n; ++i) {
    const RealizedContact r =
        realize_contact(t, actual.task, c, phi0 + 0.02 * (u01(g) - 0.5), u01(g));
    if (!r.ok) continue;
    const BetaSet before = e.beta_range().outer;
    if (e.observe(r.c) != EstimatorStatus::ok) continue;
    ++tally.accepted;
    const ObservedContact o = observe_contact(detail::prepared(e), r.c);
    const RangeUpdate ru = update(reference, edge_observation(o));
    reference = ru.range;
    INFO("seed " << seed << " contact " << label(c) << " observation " << i);
    REQUIRE(e.beta_range().outer == reference.outer);
    REQUIRE(covers(e.beta_range().inner, reference.inner));
    REQUIRE(e.beta_range().observations == reference.observations);
    REQUIRE(estimator_test::vertex_bits(e.vertex()) ==
            estimator_test::vertex_bits(contact_vertex(o)));
    if (e.beta_range().outer == before) {
      ++tally.kept;
    } else {
      ++tally.narrowed;
    }
    const EstimatedEdge pub = estimated_edge(o, e.beta_e(), e.vertex_estimate());
    const EstimatedEdge& est = e.edge();
    REQUIRE(est.input == pub.input);
    CHECK(est.psi_W.value == pub.psi_W.value);
    CHECK(est.psi_T.value == pub.psi_T.value);
    CHECK(near(est.d_W, pub.d_W));
    CHECK(near(est.d_T, pub.d_T));
    CHECK(std::isfinite(est.d_W.err));
    CHECK(std::isfinite(est.d_T.err));
  }
  return tally;
}

}  // namespace

TEST_CASE("estimator shortcuts on the default task: R_beta and the estimated edge",
          "[estimator][fastpath]") {
  const Task t = default_task();
  Tally all;
  for (const Contact& c : {Contact{ContactType::B, 0, 5, 0}, Contact{ContactType::B, 1, 4, 0},
                           Contact{ContactType::A, 3, 1, 0}, Contact{ContactType::B, 1, 3, 0}}) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const Tally k = run(t, c, seed, 60);
      all.accepted += k.accepted;
      all.kept += k.kept;
      all.narrowed += k.narrowed;
    }
  }
  // Both R_β paths are exercised.
  CHECK(all.accepted > 1000);
  CHECK(all.kept > 0);
  CHECK(all.narrowed > 0);
}

TEST_CASE("estimator shortcuts on random tasks", "[estimator][fastpath]") {
  rc::prop(
      "the estimator's outer R_beta equals update()'s, its inner contains update()'s, its "
      "contact vertex is contact_vertex()'s bit for bit, and its estimated edge agrees with "
      "estimated_edge() within both bounds",
      [](std::uint64_t seed) {
        const Task t = *gur::testing::valid_task();
        const std::vector<Contact> all = enumerate_contacts(t);
        RC_PRE(!all.empty());
        const Contact c = all[seed % all.size()];
        const Tally k = run(t, c, seed, 20);
        RC_TAG(k.kept > 0 ? "kept" : "never kept");
      });
}
