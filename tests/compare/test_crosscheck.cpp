// The cross-check of gur::fast against gur::exact (crosscheck.hpp): hand
// cases on the peg-in-hole, and properties over random valid tasks (with
// RapidCheck's shrinking), over the campaign's generators, and the
// soundness property over actual geometries. A failing property prints the
// case; a generated case is rerun with `gur certify --seed S --case I`.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "compare_test_util.hpp"
#include "gur/compare/crosscheck.hpp"
#include "gur/compare/generators.hpp"
#include "gur/compare/report_json.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/task.hpp"
#include "task_gen.hpp"

namespace cmp = gur::compare;
namespace fa = gur::fast;
using cmp::Quantity;

namespace {

const cmp::Tally& tally(const cmp::CaseResult& r, Quantity q) {
  return r.tally[static_cast<std::size_t>(q)];
}

std::uint64_t violations(const cmp::CaseResult& r) {
  std::uint64_t n = 0;
  for (const cmp::Tally& t : r.tally) n += t.violations;
  return n;
}

// A failure that is not an unresolved comparison (those are listed, not
// failures: the reference's enclosures are doubles).
bool is_failure(const cmp::Failure& f) { return f.detail.rfind("undecided", 0) != 0; }

std::uint64_t unsound(const cmp::CaseResult& r) {
  std::uint64_t n = 0;
  for (const cmp::Tally& t : r.tally) n += t.soundness_failures;
  return n;
}

// A case on `task`: contact `ci`, observations near it (RapidCheck draws).
rc::Gen<cmp::Case> case_on(fa::Task task) {
  return rc::gen::exec([task] {
    cmp::Case c;
    c.task = task;
    const std::vector<fa::Contact> all = fa::enumerate_contacts(task);
    c.contact = all[*rc::gen::inRange<std::size_t>(0, all.size())];
    const fa::ContactFeatures f = fa::contact_features(task, c.contact);
    const int n = *rc::gen::inRange(1, 4);
    const double phi0 = *rc::gen::element(0.0, 0.05, -0.3, 1.0, std::numbers::pi / 2);
    for (int k = 0; k < n; ++k) {
      const double t = *rc::gen::inRange(-100, 1101) / 1000.0;
      const double w = *rc::gen::inRange(0, 121) / 100.0;
      const double a = *rc::gen::inRange(0, 628) / 100.0;
      const double r = w * (f.vertex.eps + f.edge.eps);
      const fa::Vec2 p =
          f.edge.a + t * (f.edge.b - f.edge.a) + fa::Vec2{r * std::cos(a), r * std::sin(a)};
      c.observations.push_back(cmp::configuration_for(f, phi0 + 0.01 * k, p));
    }
    cmp::CSpaceExtras x;
    x.second = all[*rc::gen::inRange<std::size_t>(0, all.size())];
    x.third = all[*rc::gen::inRange<std::size_t>(0, all.size())];
    x.n_i = c.observations.front();
    x.n_g = c.observations.front();
    x.n_g.phi += 0.1;
    x.arc_phis = {x.n_i.phi + 0.03, x.n_i.phi + 0.07};
    c.cspace = x;
    return c;
  });
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("cross-check: the peg-in-hole at phi = 0, every check certified", "[crosscheck]") {
  // Vertex 0 of the peg, (−5, 0) in {T}, on the hole's bottom edge e4 of B0
  // ((5.2, −15) → (−5.2, −15)) at c = (0, −15, 0): an exact contact on an
  // axis-aligned task, so every float decision is decided, and certified.
  cmp::Case c;
  c.task = fa::default_task();
  c.contact = {fa::ContactType::B, 0, 4, 0};
  c.observations = {{0.0, -15.0, 0.0}, {0.5, -15.0, 0.0}};
  cmp::CSpaceExtras x;
  x.second = {fa::ContactType::B, 1, 4, 0};  // vertex 1 on the same bottom: parallel
  x.third = {fa::ContactType::B, 0, 5, 0};   // vertex 0 on the left wall: a corner
  x.n_i = {0.0, -15.0, 0.0};
  x.n_g = {0.0, -15.0, 0.02};
  x.arc_phis = {0.005, 0.01};
  c.cspace = x;
  const cmp::CaseResult r = cmp::cross_check(c);
  INFO(compare_test::describe(c, r));
  CHECK_FALSE(r.failed());
  CHECK(r.steps_compared == 2);
  CHECK(tally(r, Quantity::status).certified == 2);
  CHECK(tally(r, Quantity::region_kind).certified == 2);
  CHECK(tally(r, Quantity::range_outer).certified == 2);
  // Two vertices of A on one edge of B: certainly parallel, in float and exactly.
  CHECK(tally(r, Quantity::cedge_kind).certified == 2);
  CHECK(tally(r, Quantity::cedge_point).checks == 0);
  CHECK(tally(r, Quantity::reference).violations == 0);
}

TEST_CASE("cross-check: the reproducer of the beta_max hull that missed pi", "[crosscheck]") {
  // A float bug the cross-check found, fixed in float/src/beta_max.cpp
  // (docs/certification.md §9): l0 = 1 = eps_e + eps_te exactly, so
  // beta_max = pi (unbounded) in the reference; the float case is uncertain
  // and its hull must hold the real pi.
  std::string error;
  const auto c = cmp::case_from_query(
      read_file(GUR_TEST_DATA_DIR "/certify/beta-max-hull-misses-pi.json"), error);
  REQUIRE(c.has_value());
  const cmp::CaseResult r = cmp::cross_check(*c);
  INFO(compare_test::describe(*c, r));
  CHECK(tally(r, Quantity::beta_max_case).uncertain == 1);
  CHECK(tally(r, Quantity::beta_max_value).violations == 0);
}

TEST_CASE("cross-check: a task at 1e-112 mm, where CORE's sign filter underflowed, certifies",
          "[crosscheck]") {
  // Case 1079 of seed 1 (the scaled generator). The reference's feasible
  // direction test took CORE::Expr signs of products near 1e-448; with
  // CGAL's assertions on (the asan-ubsan build) CORE's BigFloat asserted a
  // sign taken of an approximation containing 0, and without them that
  // sign was unchecked. The test now scales |v| and the edge length near 1
  // first (exact; the decision is scale-invariant).
  std::string error;
  const auto c = cmp::case_from_query(
      read_file(GUR_TEST_DATA_DIR "/certify/core-filter-tiny-scale.json"), error);
  REQUIRE(c.has_value());
  const cmp::CaseResult r = cmp::cross_check(*c);
  INFO(compare_test::describe(*c, r));
  CHECK(tally(r, Quantity::reference).violations == 0);
  CHECK(tally(r, Quantity::range_outer).checks > 0);
  for (const cmp::Failure& f : r.failures) CHECK(!is_failure(f));
  CHECK(unsound(r) == 0u);
}

TEST_CASE(
    "cross-check: comparisons within an ulp of the float bound are decided with the "
    "reference's tails",
    "[crosscheck]") {
  // Cases of the 1 000 000-case campaign of seed 20261213 left unresolved
  // when the reference's enclosures were plain doubles: the float claim's
  // end v ± err fell strictly between the two doubles enclosing the exact
  // value (edge.psi_T in 124106, edge.psi_W in 148892), or the reference
  // was widened to a few ulps by chaining double enclosures
  // (mcedge.dpoint_dphi in 273125 on an axis-aligned task; carc.tangent in
  // 381174, then computed in double intervals). Every comparison decides
  // now, each certified.
  for (const std::uint64_t index : {124106u, 148892u, 273125u, 381174u}) {
    const cmp::Case c = cmp::generate(20261213u, index);
    const cmp::CaseResult r = cmp::cross_check(c);
    INFO("case " << index << ": " << compare_test::describe(c, r));
    for (std::size_t q = 0; q < cmp::kQuantityCount; ++q) {
      CHECK(r.tally[q].unresolved == 0u);
      CHECK(r.tally[q].violations == 0u);
    }
    CHECK(unsound(r) == 0u);
  }
}

TEST_CASE("cross-check property over random valid tasks", "[crosscheck][property]") {
  rc::prop("every float result on a random valid task is certified or uncertain, never a violation",
           [] {
             const cmp::Case c = *case_on(*gur::testing::valid_task());
             const cmp::CaseResult r = cmp::cross_check(c);
             RC_LOG() << compare_test::describe(c, r);
             for (const cmp::Failure& f : r.failures) {
               RC_ASSERT(!is_failure(f) || compare_test::known_issue(f));
             }
             RC_ASSERT(unsound(r) == 0u);
           });
}

TEST_CASE("cross-check property over the campaign's generators", "[crosscheck][property]") {
  rc::prop("no generated case has a violation", [] {
    const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1u << 30);
    const auto index = *rc::gen::inRange<std::uint64_t>(0, 1u << 20);
    const auto g = static_cast<cmp::Generator>(*rc::gen::inRange<int>(0, cmp::kGeneratorCount));
    const cmp::Case c = cmp::generate(g, seed, index);
    const cmp::CaseResult r = cmp::cross_check(c);
    RC_LOG() << "generator " << cmp::to_string(g) << ": " << compare_test::describe(c, r);
    for (const cmp::Failure& f : r.failures) {
      RC_ASSERT(!is_failure(f) || compare_test::known_issue(f));
    }
  });
}

TEST_CASE("soundness property over actual geometries", "[crosscheck][soundness][property]") {
  rc::prop(
      "with an actual geometry inside the tolerances and contacts realized with it, no "
      "observation is rejected, the actual vertex is in V_v ∩ E(0) and the actual beta in R_beta, "
      "in float and exactly",
      [] {
        const fa::Task nominal = *gur::testing::valid_task();
        const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1u << 30);
        cmp::Case c;
        c.task = nominal;
        const std::vector<fa::Contact> all = fa::enumerate_contacts(nominal);
        c.contact = all[*rc::gen::inRange<std::size_t>(0, all.size())];
        cmp::Physical ph;
        ph.actual = fa::draw_actual_task(nominal, seed).task;
        const int n = *rc::gen::inRange(1, 5);
        for (int k = 0; k < n; ++k) {
          const double phi = *rc::gen::element(0.0, 0.02 * k, -1.0, std::numbers::pi / 2);
          const double t = *rc::gen::inRange(0, 1001) / 1000.0;
          const fa::RealizedContact rc = fa::realize_contact(nominal, ph.actual, c.contact, phi, t);
          RC_PRE(rc.ok);
          c.observations.push_back(rc.c);
          ph.realized.push_back(rc);
        }
        // Zero radii leave no margin for the rounding of a realized contact
        // (fast/actual.hpp): those are the exact dyadic cases of tests/float.
        const fa::ContactFeatures f = fa::contact_features(nominal, c.contact);
        RC_PRE(f.vertex.eps > 0.0 && f.edge.eps > 0.0);
        c.physical = ph;
        const cmp::CaseResult r = cmp::cross_check(c);
        RC_LOG() << compare_test::describe(c, r);
        RC_ASSERT(unsound(r) == 0u);
        RC_ASSERT(tally(r, Quantity::sound_vertex).checks > 0u);
        for (const cmp::Failure& f2 : r.failures) {
          RC_ASSERT(!is_failure(f2) || compare_test::known_issue(f2));
        }
      });
}

TEST_CASE("soundness over the physical generator", "[crosscheck][soundness]") {
  // A fixed sweep: 200 physical cases of seed 11; every realized observation
  // is checked (sound.status, sound.vertex) and every accepted one for β.
  std::uint64_t checked = 0, beta_checked = 0;
  for (std::uint64_t i = 0; i < 200; ++i) {
    const cmp::Case c = cmp::generate(cmp::Generator::physical, 11, i);
    const cmp::CaseResult r = cmp::cross_check(c);
    INFO(compare_test::describe(c, r));
    REQUIRE(unsound(r) == 0u);
    REQUIRE((violations(r) == 0u || compare_test::only_known_issues(r)));
    checked += tally(r, Quantity::sound_vertex).checks;
    beta_checked += tally(r, Quantity::sound_beta).checks;
  }
  CHECK(checked >= 200u);
  CHECK(beta_checked >= 100u);
}
