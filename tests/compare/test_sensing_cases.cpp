// The sensing tolerance in the certification cases (generators.hpp,
// crosscheck.hpp; docs/certification.md §5–§6): every generator draws δ
// (zero, tiny, typical, large) from a stream of its own; a physical case
// with δ ≠ 0 reads each realized contact anywhere within δ (the boundary
// included) and is checked for soundness by the float estimator built with
// δ, never failing; a type-A case under δ certified against the exact
// reference of SPEC §6 besides its δ = 0 pass.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "gur/compare/crosscheck.hpp"
#include "gur/compare/generators.hpp"
#include "gur/exact/sensing.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/sensing.hpp"

namespace cmp = gur::compare;
namespace ex = gur::exact;
namespace fa = gur::fast;

TEST_CASE(
    "sensing cases: every generator draws delta, physical readings stay within delta of "
    "the actual contact, and soundness under noise holds",
    "[crosscheck][sensing]") {
  std::array<int, cmp::kGeneratorCount> sensed{};
  int zero = 0, large = 0, physical_sensed = 0;
  std::uint64_t sound_checks = 0;
  int certified_b = 0;
  for (std::uint64_t i = 0; i < 600; ++i) {
    const cmp::Case c = cmp::generate(7, i);
    REQUIRE(fa::validate(c.sensing) == fa::SensingStatus::ok);
    const std::size_t g = static_cast<std::size_t>(cmp::generator_of(i));
    if (fa::is_zero(c.sensing)) {
      ++zero;
      continue;
    }
    ++sensed[g];
    large += c.sensing.delta_phi >= 0.2 ? 1 : 0;
    if (!c.physical) continue;
    ++physical_sensed;
    for (std::size_t k = 0; k < c.observations.size(); ++k) {
      const fa::Config& o = c.observations[k];
      const fa::Config& a = c.physical->realized[k].c;
      // Within δ up to the rounding of the reading to doubles.
      const double round_p = 0x1p-51 * (std::fabs(a.x) + std::fabs(a.y));
      CHECK(std::hypot(o.x - a.x, o.y - a.y) <= c.sensing.delta_p + round_p);
      CHECK(std::fabs(o.phi - a.phi) <= c.sensing.delta_phi + 0x1p-52 * std::fabs(a.phi));
    }
    if (physical_sensed > 40) continue;  // the cross-check is slow; a sample
    const cmp::CaseResult r = cmp::cross_check(c);
    INFO("case " << i);
    CHECK_FALSE(r.failed());
    // A type-B contact is certified at the grown radius: its region and
    // pair bounds were compared with the exact reference's.
    if (c.contact.type == fa::ContactType::B) {
      const fa::ContactFeatures f = fa::contact_features(c.task, c.contact);
      const fa::EstimatorCreated e =
          fa::ContactEstimator::create(c.task, c.contact, fa::EstimatorOptions{c.sensing});
      REQUIRE(e);
      // The certified path's condition: ε_hi ≤ the float radius.
      CHECK(ex::sensed_features(f, c.sensing).vertex.eps <= e.estimator->sensed_radii().eps_v);
      certified_b += r.tally[static_cast<std::size_t>(cmp::Quantity::vertex_estimate)].checks > 0;
    }
    for (const cmp::Quantity q :
         {cmp::Quantity::sound_status, cmp::Quantity::sound_vertex, cmp::Quantity::sound_beta}) {
      sound_checks += r.tally[static_cast<std::size_t>(q)].checks;
    }
  }
  for (std::size_t g = 0; g < cmp::kGeneratorCount; ++g) {
    INFO(cmp::to_string(static_cast<cmp::Generator>(g)));
    CHECK(sensed[g] > 0);
  }
  CHECK(zero > 150);
  CHECK(large > 20);
  CHECK(physical_sensed > 40);
  CHECK(sound_checks > 100);
  CHECK(certified_b > 5);
}

TEST_CASE("sensing cases: the same case index gives the same delta and readings", "[sensing]") {
  for (std::uint64_t i = 0; i < 40; ++i) {
    const cmp::Case a = cmp::generate(11, i);
    const cmp::Case b = cmp::generate(11, i);
    CHECK(a.sensing == b.sensing);
    CHECK(a.observations.size() == b.observations.size());
    for (std::size_t k = 0; k < a.observations.size(); ++k) {
      CHECK(a.observations[k].x == b.observations[k].x);
      CHECK(a.observations[k].phi == b.observations[k].phi);
    }
  }
}

TEST_CASE(
    "sensing cases: a type-A contact under delta has its pairs and R_beta certified against "
    "the exact reference of SPEC §6 and its region against the larger radius's stadium, "
    "besides the delta = 0 pass",
    "[crosscheck][sensing]") {
  auto checks = [](const cmp::CaseResult& r, cmp::Quantity q) {
    return r.tally[static_cast<std::size_t>(q)].checks;
  };
  int cases = 0, more = 0;
  std::uint64_t extra_outer = 0, extra_pairs = 0, extra_vertex = 0, extra_edge = 0;
  for (std::uint64_t i = 0; i < 3000 && cases < 30; ++i) {
    const cmp::Case c = cmp::generate(7, i);
    if (fa::is_zero(c.sensing) || c.contact.type != fa::ContactType::A) continue;
    ++cases;
    cmp::Case c0 = c;
    c0.sensing = {};
    c0.physical.reset();
    cmp::Case c1 = c;
    c1.physical.reset();
    const cmp::CaseResult r = cmp::cross_check(c1);
    const cmp::CaseResult r0 = cmp::cross_check(c0);
    INFO("case " << i);
    CHECK_FALSE(r.failed());
    CHECK(checks(r, cmp::Quantity::range_outer) >= checks(r0, cmp::Quantity::range_outer));
    more += checks(r, cmp::Quantity::range_outer) > checks(r0, cmp::Quantity::range_outer);
    extra_outer += checks(r, cmp::Quantity::range_outer) - checks(r0, cmp::Quantity::range_outer);
    extra_pairs += checks(r, cmp::Quantity::pair_xi) - checks(r0, cmp::Quantity::pair_xi);
    extra_vertex +=
        checks(r, cmp::Quantity::vertex_estimate) - checks(r0, cmp::Quantity::vertex_estimate);
    extra_edge += checks(r, cmp::Quantity::edge_psi_T) - checks(r0, cmp::Quantity::edge_psi_T);
  }
  CHECK(cases == 30);
  CHECK(more > 20);
  CHECK(extra_outer > 30);
  CHECK(extra_pairs > 30);
  CHECK(extra_vertex > 30);
  CHECK(extra_edge > 20);
}
