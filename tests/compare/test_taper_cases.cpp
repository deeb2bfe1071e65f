// Type-A under a sensing tolerance, in the campaign: the region and the
// vertex estimate are certified against SPEC 6's tapered stadium
// (ex::sensed_contact_vertex), and the actual vertex of a physical case,
// read anywhere within δ, lies in the float region.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cstdint>

#include "gur/compare/crosscheck.hpp"
#include "gur/compare/generators.hpp"
#include "gur/exact/sensing.hpp"
#include "gur/fast/estimator.hpp"

namespace cmp = gur::compare;
namespace ex = gur::exact;
namespace fa = gur::fast;

namespace {

// A type-A case of `g` with δ_φ > 0 (the endpoint radii then differ unless
// |a_T| = |b_T|), from a random index.
// One draw, then a scan of the case indices from it (a draw per attempt
// would stall: RapidCheck's small sizes repeat small values).
cmp::Case typea_case(cmp::Generator g) {
  std::uint64_t i = *rc::gen::arbitrary<std::uint64_t>() * 0x9E3779B97F4A7C15ULL >> 34;
  for (int k = 0; k < 100000; ++k, ++i) {
    const cmp::Case c = cmp::generate(g, 7, i);
    if (c.contact.type == fa::ContactType::A && c.sensing.delta_phi > 0.0) return c;
  }
  RC_FAIL("no type-A case with delta_phi > 0 in 100000 indices");
}

}  // namespace

TEST_CASE("taper cases: type-A's region under delta is certified against the tapered stadium",
          "[crosscheck][sensing][taper]") {
  rc::prop("type-A sensed region and estimate are certified against SPEC 6's hull", [] {
    const cmp::Case c = typea_case(cmp::Generator::random);
    const cmp::CaseResult r = cmp::cross_check(c);
    RC_ASSERT(!r.failed());
  });
}

TEST_CASE("taper cases: the actual vertex read within delta is in the type-A region",
          "[crosscheck][sensing][taper]") {
  rc::prop("type-A sensed region contains the actual vertex", [] {
    const cmp::Case c = typea_case(cmp::Generator::physical);
    const cmp::CaseResult r = cmp::cross_check(c);
    RC_ASSERT(r.tally[static_cast<std::size_t>(cmp::Quantity::sound_vertex)].soundness_failures ==
              0u);
    RC_ASSERT(!r.failed());
  });
}
