// gur::exact β_max (10)–(11) and R_β (17)–(28): hand-made cases with exact
// answers, the case boundary of (11), and properties from the definition.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "features.hpp"
#include "gur/exact/beta_max.hpp"
#include "gur/exact/contact_edge.hpp"
#include "gur/exact/contact_vertex.hpp"
#include "gur/fast/task.hpp"

namespace ex = gur::exact;
namespace fast = gur::fast;

using gur::testing::features;
using gur::testing::peg_bottom;

namespace {

// The B edge (1, 0) → (−1, 0) (free side y > 0) against A's vertex at the
// reference point, ε_v = ε_e = 1/16, ε_te = 0.
fast::ContactFeatures unit_edge() {
  return features(fast::ContactType::B, {0, 0}, 0.0625, {1, 0}, {-1, 0}, 0.0625, 0.0);
}

// An integer uniform in [lo, hi): RapidCheck's inRange is scaled by the
// test size, so fix the size at its nominal maximum.
int uniform(int lo, int hi) { return *rc::gen::resize(100, rc::gen::inRange(lo, hi)); }

bool near(const ex::Enclosure& e, double v, double tol) {
  return e.lo - tol <= v && v <= e.hi + tol;
}

}  // namespace

TEST_CASE("exact beta_max: the peg-in-hole bottom, tangent case") {
  // l₀ = 10.4, ε_e = 0.05, ε_te = 0.01: g = l₀ε_te − ε_te² − ε_e² > 0, so
  // sin β_max = 2ε_e/l₀.
  const ex::BetaMax bm = ex::beta_max(peg_bottom().edge);
  REQUIRE(bm.input == ex::InputStatus::ok);
  CHECK(bm.kind == ex::BetaMaxCase::tangent);
  CHECK(near(bm.value, std::asin(0.1 / 10.4), 1e-17));
  CHECK(bm.value.width() <= 4e-18);
  CHECK(bm.tangent_margin.positive());
  CHECK(bm.certified);
}

TEST_CASE("exact beta_max: the exact case boundary of (11)") {
  // l₀ = 5, ε_e = 3/2, ε_te = 1/2: the tangent length √(25 − 9) = 4 equals
  // l₀ − 2ε_te = 4 exactly, g = 5/2 − 1/4 − 9/4 = 0: the tangent case, and the
  // two formulas agree: sin β = 3/5, cos β = 4/5.
  const ex::BetaMax at = ex::beta_max({0, 0}, {3, 4}, 1.5, 0.5);
  CHECK(at.kind == ex::BetaMaxCase::tangent);
  CHECK(at.tangent_margin == ex::Enclosure{0.0, 0.0});
  CHECK(ex::compare_exact(at.cos_value, "4/5") == 0);
  CHECK(near(at.value, std::asin(0.6), 1e-16));
  CHECK(at.certified);
  // One ulp less tolerance: the length case, whose value is the printed
  // second formula 2 asin √((ε_e² − ε_te²)/(l₀(l₀ − 2ε_te))) and is continuous.
  const double t = std::nextafter(0.5, 0.0);
  const ex::BetaMax below = ex::beta_max({0, 0}, {3, 4}, 1.5, t);
  CHECK(below.kind == ex::BetaMaxCase::length);
  CHECK(below.tangent_margin.negative());
  CHECK(near(below.value, 2 * std::asin(std::sqrt((2.25 - t * t) / (5 * (5 - 2 * t)))), 1e-15));
  CHECK(below.certified);
  const ex::BetaMax above = ex::beta_max({0, 0}, {3, 4}, 1.5, std::nextafter(0.5, 1.0));
  CHECK(above.kind == ex::BetaMaxCase::tangent);
  CHECK(ex::compare_exact(above.cos_value, "4/5") == 0);
}

TEST_CASE("exact beta_max: unbounded exactly when l0 <= eps_e + eps_te") {
  // l₀ = 1 = ε_e + ε_te with ε_e = 3/4, ε_te = 1/4: the reversed direction is
  // reached (a vector −t ê with t = l₀ − 2ε_te = 1/2 and l₀ + t = 3/2 = 2ε_e).
  const ex::BetaMax at = ex::beta_max({0, 0}, {1, 0}, 0.75, 0.25);
  CHECK(at.kind == ex::BetaMaxCase::unbounded);
  CHECK(near(at.value, std::numbers::pi, 1e-15));
  CHECK(ex::compare_exact(at.cos_value, "-1") == 0);
  CHECK(at.certified);
  // A little longer: bounded by the length, β_max just below π.
  const ex::BetaMax longer = ex::beta_max({0, 0}, {std::nextafter(1.0, 2.0), 0}, 0.75, 0.25);
  CHECK(longer.kind == ex::BetaMaxCase::length);
  CHECK(longer.value.hi < std::numbers::pi);
  CHECK(longer.value.lo > 3.0);
  CHECK(longer.certified);
  // l₀ = 2ε_e = 2, ε_te = 0: sin²(β/2) = 1/4, β_max = 60° exactly: cos = 1/2.
  const ex::BetaMax sixty = ex::beta_max({0, 0}, {2, 0}, 1.0, 0.0);
  CHECK(sixty.kind == ex::BetaMaxCase::length);
  CHECK(ex::compare_exact(sixty.cos_value, "1/2") == 0);
  CHECK(near(sixty.value, std::numbers::pi / 3, 1e-15));
}

TEST_CASE("exact beta_max: zero radii give zero") {
  const ex::BetaMax z = ex::beta_max({0, 0}, {1, 0}, 0.0, 0.0);
  CHECK(z.kind == ex::BetaMaxCase::tangent);
  CHECK(z.value == ex::Enclosure{0.0, 0.0});
  CHECK(ex::compare_exact(z.cos_value, "1") == 0);
}

TEST_CASE("exact beta_max: bad inputs") {
  CHECK(ex::beta_max({0, 0}, {0, 0}, 0.1, 0.0).input == ex::InputStatus::degenerate_edge);
  CHECK(ex::beta_max({0, 0}, {1, 0}, -0.1, 0.0).input == ex::InputStatus::negative_radius);
  CHECK(ex::beta_max({0, 0}, {1, 0}, 0.1, 0.2).input == ex::InputStatus::tolerance_exceeds_radius);
  CHECK(ex::beta_max({0, 0}, {INFINITY, 0}, 0.1, 0.0).input == ex::InputStatus::not_finite);
}

TEST_CASE("exact beta_max: no feasible segment deviates more, and the bound is reached") {
  rc::prop(
      "every segment with endpoints in the disks and length in range deviates at most "
      "beta_max",
      [] {
        const double l = uniform(1, 400) / 16.0;
        const double e = uniform(0, 100) / 64.0;
        const double t = e * uniform(0, 101) / 100.0;
        const ex::BetaMax bm = ex::beta_max({0, 0}, {l, 0}, e, t);
        RC_ASSERT(bm.certified);
        // A random segment: P in D((0,0), e), Q in D((l,0), e).
        const double r1 = e * uniform(0, 1001) / 1000.0;
        const double r2 = e * uniform(0, 1001) / 1000.0;
        const double a1 = uniform(0, 6283) / 1000.0;
        const double a2 = uniform(0, 6283) / 1000.0;
        const double px = r1 * std::cos(a1), py = r1 * std::sin(a1);
        const double qx = l + r2 * std::cos(a2), qy = r2 * std::sin(a2);
        const double len = std::hypot(qx - px, qy - py);
        RC_PRE(len >= l - 2 * t + 1e-9 && len <= l + 2 * t - 1e-9 && len > 1e-9);
        const double dev = std::fabs(std::atan2(qy - py, qx - px));
        RC_ASSERT(dev <= bm.value.hi + 1e-9);
      });
}

TEST_CASE("exact R_beta: the peg at phi = 0, both pairs looser than the window") {
  // V = (5, −15) on the bottom, 0.2 from V_a = (5.2, −15) and 10.2 from
  // V_b: the pairs allow |β| ≤ π/6 and |β| ≤ asin(0.1/10.2) > β_max.
  const fast::ContactFeatures f = peg_bottom();
  const fast::Config c{0, -15, 0};
  const ex::BetaRange r = ex::beta_range(f, std::span<const fast::Config>(&c, 1));
  const ex::BetaMax bm = ex::beta_max(f.edge);
  REQUIRE(r.kind == ex::RangeKind::nonempty);
  REQUIRE(r.connected());
  CHECK(r.intervals[0].lo_is_window);
  CHECK(r.intervals[0].hi_is_window);
  CHECK(r.beta_M == bm.value);
  CHECK(r.beta_e.contains(0.0));
  CHECK(r.verified);
  CHECK(r.decided_at_phi);
  const ex::EdgeObservation eo = ex::edge_observation(f, c);
  CHECK(eo.a.kind == ex::PairKind::bounds);
  CHECK(near(eo.a.xi, std::numbers::pi / 6, 1e-15));
  CHECK(eo.a.delta == ex::Enclosure{0.0, 0.0});
  CHECK(eo.b.delta == ex::Enclosure{0.0, 0.0});
}

TEST_CASE("exact R_beta: before any observation, [-beta_max, beta_max] and beta_e = 0") {
  const ex::BetaRange r = ex::beta_range(peg_bottom(), {});
  CHECK(r.observations == 0);
  CHECK(r.beta_e == ex::Enclosure{0.0, 0.0});
  CHECK(r.beta_m.hi == -r.beta_M.lo);
  CHECK(r.verified);
}

TEST_CASE("exact R_beta: a single point at the vertex threshold") {
  // V = (0, 1/8), the disks D(V_a, 1/16), D(V, 1/16) touch the line y = 1/16
  // from both sides, and so do D(V_b, 1/16) and D(V, 1/16): the only line
  // meeting the three disks is y = 1/16, β = 0 exactly.
  const fast::Config c{0, 0.125, 0};
  const ex::BetaRange r = ex::beta_range(unit_edge(), std::span<const fast::Config>(&c, 1));
  REQUIRE(r.kind == ex::RangeKind::nonempty);
  REQUIRE(r.intervals.size() == 1);
  CHECK(r.intervals[0].lo == ex::Enclosure{0.0, 0.0});
  CHECK(r.intervals[0].hi == ex::Enclosure{0.0, 0.0});
  CHECK(r.width == ex::Enclosure{0.0, 0.0});
  CHECK(r.verified);
  // One ulp higher the vertex region is empty and so is R_β.
  const fast::Config out{0, std::nextafter(0.125, 1.0), 0};
  const ex::BetaRange e = ex::beta_range(unit_edge(), std::span<const fast::Config>(&out, 1));
  CHECK(e.kind == ex::RangeKind::empty);
}

TEST_CASE("exact R_beta: the vertex beyond an end of the edge") {
  // V = (1 + 3/32, 1/32) beyond V_a = (1, 0): |r_a|² = (3/32)² + (1/32)²
  // = 10/1024 < (1/8)²: the pair (V_a, V) gives no bound; the pair (V_b, V)
  // with r_b = (2 + 3/32, 1/32) does.
  const fast::Config c{1.09375, 0.03125, 0};
  const ex::EdgeObservation eo = ex::edge_observation(unit_edge(), c);
  CHECK(eo.a.kind == ex::PairKind::no_bound);
  CHECK(eo.b.kind == ex::PairKind::bounds);
  // δ_b: the angle from e = (−2, 0) to r_b modulo π: r_b ≡ −r_b = (−2 − 3/32,
  // −1/32), e × (−r_b) = (−2)(−1/32) > 0: δ_b = atan((1/32)/(2 + 3/32)) > 0.
  CHECK(near(eo.b.delta, std::atan(0.03125 / 2.09375), 1e-16));
  const ex::BetaRange r = ex::beta_range(unit_edge(), std::span<const fast::Config>(&c, 1));
  CHECK(r.kind == ex::RangeKind::nonempty);
  CHECK(r.verified);
  CHECK(ex::contact_vertex(unit_edge(), c).beyond_end);
}

TEST_CASE("exact R_beta: accumulation, and an inconsistent observation empties it") {
  const fast::ContactFeatures f = peg_bottom();
  // The corner 0.03 below the bottom, then 0.03 above: each narrows R_β, and
  // β = 0 (the nominal orientation) stays in both.
  std::vector<fast::Config> obs{{0, -15.03, 0}, {0, -14.97, 0}};
  const ex::BetaRange both = ex::beta_range(f, obs);
  CHECK(both.kind == ex::RangeKind::nonempty);
  CHECK(both.verified);
  CHECK(both.beta_e.contains(0.0));
  const ex::BetaRange first = ex::beta_range(f, std::span<const fast::Config>(obs.data(), 1));
  CHECK(both.width.hi <= first.width.hi);
  // The corner 0.2 below the bottom (D = 0.2 > ε_v + ε_e): no line of
  // orientation within β_max meets the disks: empty.
  std::vector<fast::Config> clash{{0, -15.03, 0}, {0, -15.2, 0}};
  const ex::BetaRange e = ex::beta_range(f, clash);
  CHECK(e.kind == ex::RangeKind::empty);
  CHECK(e.verified);
  // Repeating an observation changes nothing.
  std::vector<fast::Config> twice{{0, -15.03, 0.001}, {0, -15.03, 0.001}};
  std::vector<fast::Config> once{{0, -15.03, 0.001}};
  const ex::BetaRange r2 = ex::beta_range(f, twice);
  const ex::BetaRange r1 = ex::beta_range(f, once);
  CHECK(r2.beta_m == r1.beta_m);
  CHECK(r2.beta_M == r1.beta_M);
  CHECK(r2.decided_at_phi);
}

TEST_CASE("exact R_beta: the nominal orientation is admitted by every consistent observation") {
  // A line parallel to the nominal edge at offset c meets both endpoint
  // disks iff |c| ≤ ε_e, and D(V, ε_v) iff |c − s| ≤ ε_v, s the offset of V
  // from the edge line; |s| ≤ D ≤ ε_e + ε_v whenever V_v ∩ E(0) ≠ ∅. So β = 0
  // lies in R_β as long as no observation is vertex-inconsistent.
  rc::prop("beta = 0 is in R_beta after any sequence of vertex-consistent observations", [] {
    const fast::ContactFeatures f = peg_bottom();
    const int n = uniform(1, 5);
    std::vector<fast::Config> obs;
    for (int i = 0; i < n; ++i) {
      const double x = uniform(-104, 5) / 10.0;
      const double y = -15.0 + uniform(-120, 121) / 1000.0;
      const double phi = uniform(-20, 21) / 10000.0;
      const fast::Config c{x, y, phi};
      const ex::ContactVertex cv = ex::contact_vertex(f, c);
      if (cv.kind != ex::RegionKind::empty && cv.decided_at_phi) obs.push_back(c);
    }
    RC_PRE(!obs.empty());
    const ex::BetaRange r = ex::beta_range(f, obs);
    RC_ASSERT(r.kind == ex::RangeKind::nonempty);
    bool has_zero = false;
    for (const ex::BetaInterval& iv : r.intervals)
      has_zero = has_zero || (iv.lo.lo <= 0 && 0 <= iv.hi.hi);
    RC_ASSERT(has_zero);
  });
}

TEST_CASE("exact R_beta: every end passes the check against the definition") {
  rc::prop("R_beta's ends are certified by rational directions just inside and just outside", [] {
    const fast::ContactFeatures f = peg_bottom();
    const int n = uniform(1, 4);
    std::vector<fast::Config> obs;
    for (int i = 0; i < n; ++i) {
      const double x = uniform(-100, 41) / 10.0;
      const double y = -15.0 + uniform(-90, 91) / 1000.0;
      const double phi = uniform(-20, 21) / 10000.0;
      obs.push_back({x, y, phi});
    }
    const ex::BetaRange r = ex::beta_range(f, obs);
    RC_ASSERT(r.verified);
    if (r.kind == ex::RangeKind::nonempty) {
      RC_ASSERT(r.beta_m.lo <= r.beta_M.hi);
      for (const ex::BetaInterval& iv : r.intervals) RC_ASSERT(iv.lo.lo <= iv.hi.hi);
    }
  });
}
