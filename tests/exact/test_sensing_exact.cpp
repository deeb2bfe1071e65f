// The sensing tolerance in the exact reference (gur/exact/sensing.hpp):
// the enclosure of ε + ρ (SPEC §6) is tight (adjacent doubles), holds the
// float path's grown radius within its excess, is exact for a rational
// |q₀|, and sensed_features() grows type-B's vertex only.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "features.hpp"
#include "gur/exact/contact_edge.hpp"
#include "gur/exact/sensing.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"

namespace ex = gur::exact;
namespace fa = gur::fast;

TEST_CASE(
    "exact sensing: the enclosure of eps + rho is tight and holds the float radius within "
    "its excess",
    "[exact][sensing]") {
  std::mt19937_64 g(5);
  auto u01 = [&] { return static_cast<double>(g() >> 11) * 0x1p-53; };
  for (int i = 0; i < 2000; ++i) {
    const double scale = std::ldexp(1.0, static_cast<int>(g() % 30) - 15);
    const fa::Vec2 q{(2 * u01() - 1) * scale, (2 * u01() - 1) * scale};
    const double eps = u01() * scale * 1e-2;
    const fa::SensingTolerance s{u01() * scale * 1e-3, u01() * 1e-2};
    const ex::Enclosure e = ex::sensed_radius(eps, q, s);
    const fa::SensedRadius f = fa::sensed_radius(eps, q, s);
    INFO(i);
    REQUIRE(e.lo <= e.hi);
    REQUIRE(e.hi <= std::nextafter(e.lo, INFINITY));
    // float radius ≥ the real value ≥ float radius − excess.
    REQUIRE(f.radius >= e.lo);
    REQUIRE(f.radius - f.excess <= e.hi);
  }
  // |q₀| = 5: ε + δ_p + (5 + ε)δ_φ with dyadic inputs is a dyadic double.
  const ex::Enclosure r = ex::sensed_radius(0.25, {3.0, 4.0}, {0.125, 0.5});
  CHECK(r.lo == 0.25 + 0.125 + 5.25 * 0.5);
  CHECK(r.hi == r.lo);
  const ex::Enclosure z = ex::sensed_radius(0.05, {3.0, 4.0}, {});
  CHECK(z.lo == 0.05);
  CHECK(z.hi == 0.05);
}

TEST_CASE("exact sensing: sensed_features grows the type-B contact vertex's disk only",
          "[exact][sensing]") {
  const fa::Task t = fa::default_task();
  const fa::SensingTolerance s{1e-3, 1e-5};
  for (const fa::Contact& c : fa::enumerate_contacts(t)) {
    const fa::ContactFeatures f = fa::contact_features(t, c);
    const fa::ContactFeatures g = ex::sensed_features(f, s);
    CHECK(g.edge.eps == f.edge.eps);
    if (c.type == fa::ContactType::B) {
      CHECK(g.vertex.eps == ex::sensed_radius(f.vertex.eps, f.vertex.p, s).hi);
      CHECK(g.vertex.eps > f.vertex.eps);
    } else {
      CHECK(g.vertex.eps == f.vertex.eps);
    }
    CHECK(ex::sensed_features(f, {}).vertex.eps == f.vertex.eps);
  }
}

namespace {

bool holds(const ex::Enclosure& e, double v, double tol) {
  return e.lo - tol <= v && v <= e.hi + tol;
}

// Type-A: A's edge (−1, 0) → (1, 0) in {T}, ε_e = 1/16, ε_te = 0 (β_max =
// 2 asin(1/32), the length case), B's vertex at (4, 0) in {W} with
// ε_v = 1/16, observed at c_o = 0 (V in {T} = (4, 0), exactly).
fa::ContactFeatures type_a_line() {
  return gur::testing::features(fa::ContactType::A, {4, 0}, 0.0625, {-1, 0}, {1, 0}, 0.0625, 0.0);
}

}  // namespace

TEST_CASE("exact sensing: type-A R_beta under delta, a hand-worked case with the dilation visible",
          "[exact][sensing]") {
  const fa::ContactFeatures f = type_a_line();
  const std::vector<fa::Config> obs{fa::Config{0.0, 0.0, 0.0}};
  // δ = 0: the pairs are [−ξ, ξ] with ξ_a = asin((1/8)/5) < ξ_b = asin((1/8)/3)
  // < β_max: R_β = [−asin(1/40), asin(1/40)], by both methods.
  const ex::BetaRange r0 = ex::beta_range(f, obs);
  REQUIRE(r0.kind == ex::RangeKind::nonempty);
  REQUIRE(r0.intervals.size() == 1);
  CHECK(holds(r0.intervals[0].hi, std::asin(1.0 / 40), 1e-17));
  const ex::BetaRange d0 = ex::dilated_beta_range(f, 0.0625, 0.0625, 0.0, obs);
  REQUIRE(d0.intervals.size() == 1);
  CHECK(d0.decided_at_phi);
  CHECK(holds(d0.intervals[0].lo, -std::asin(1.0 / 40), 1e-17));
  CHECK(holds(d0.intervals[0].hi, std::asin(1.0 / 40), 1e-17));
  CHECK(d0.intervals[0].hi.width() <= 2.0 * std::numeric_limits<double>::epsilon() * 0.03);
  // SensedEdge at δ = 0 is the δ = 0 reference itself.
  const ex::SensedEdge z = ex::sensed_edge(f, {});
  CHECK_FALSE(z.active);
  const ex::BetaRange rz = ex::beta_range(z, obs);
  CHECK(rz.intervals[0].lo.lo == r0.intervals[0].lo.lo);
  CHECK(rz.intervals[0].hi.hi == r0.intervals[0].hi.hi);
  CHECK(rz.verified == r0.verified);

  // δ = (0, 1/64): ρ_a = ρ_b = (1 + 1/16)/64, so ε_a = ε_b = 81/1024 exactly;
  // the pair a's ρ is 81/1024 + 1/16 = 145/1024 and S = [−ξ_a, ξ_a] with
  // ξ_a = asin(145/5120); the dilation adds δ_φ on each side, inside β_max.
  const ex::SensedEdge e = ex::sensed_edge(f, {0.0, 1.0 / 64});
  REQUIRE(e.active);
  CHECK(e.eps_a == 81.0 / 1024);
  CHECK(e.eps_b == 81.0 / 1024);
  const ex::BetaRange r = ex::beta_range(e, obs);
  REQUIRE(r.kind == ex::RangeKind::nonempty);
  REQUIRE(r.intervals.size() == 1);
  CHECK(r.decided_at_phi);
  const double end = std::asin(145.0 / 5120) + 1.0 / 64;
  CHECK(holds(r.intervals[0].lo, -end, 1e-17));
  CHECK(holds(r.intervals[0].hi, end, 1e-17));
  CHECK_FALSE(r.intervals[0].lo_is_window);
  CHECK_FALSE(r.intervals[0].hi_is_window);
  CHECK(holds(r.beta_e, 0.0, 1e-17));
  // The undilated set at the same radii is the narrower [−ξ_a, ξ_a].
  const ex::BetaRange u = ex::dilated_beta_range(f, e.eps_a, e.eps_b, 0.0, obs);
  CHECK(holds(u.intervals[0].hi, std::asin(145.0 / 5120), 1e-17));
  // The pairs with the per-endpoint radii.
  const ex::EdgeObservation eo = ex::edge_observation(e, obs[0]);
  CHECK(holds(eo.a.xi, std::asin(145.0 / 5120), 1e-17));
  CHECK(holds(eo.b.xi, std::asin(145.0 / 3072), 1e-17));

  // A δ_φ large enough that the dilated set covers the window: R_β is
  // [−β_max, β_max], both ends the window.
  const ex::BetaRange w = ex::beta_range(ex::sensed_edge(f, {0.0, 0.05}), obs);
  REQUIRE(w.intervals.size() == 1);
  CHECK(w.intervals[0].lo_is_window);
  CHECK(w.intervals[0].hi_is_window);
  CHECK(holds(w.intervals[0].hi, 2.0 * std::asin(1.0 / 32), 1e-16));
}

TEST_CASE(
    "exact sensing: the dilation method at delta = 0 is the exact R_beta, and dilated sets grow",
    "[exact][sensing]") {
  std::mt19937_64 g(11);
  auto u01 = [&] { return static_cast<double>(g() >> 11) * 0x1p-53; };
  int nonempty = 0;
  for (int i = 0; i < 300; ++i) {
    // A's edge of length ≈ 2 in {T}, B's vertex near the edge's line beyond it.
    const double eps = 0.01 + 0.05 * u01();
    const fa::ContactFeatures f = gur::testing::features(
        fa::ContactType::A, {3 + 2 * u01(), 0.2 * (u01() - 0.5)}, eps, {-1, 0.1 * (u01() - 0.5)},
        {1, 0.1 * (u01() - 0.5)}, eps, eps * u01());
    std::vector<fa::Config> obs;
    const int n = 1 + static_cast<int>(g() % 3);
    for (int k = 0; k < n; ++k) {
      obs.push_back({0.02 * (u01() - 0.5), 0.02 * (u01() - 0.5), 0.02 * (u01() - 0.5)});
    }
    INFO(i);
    const ex::BetaRange x = ex::beta_range(f, obs);
    const ex::BetaRange d = ex::dilated_beta_range(f, eps, eps, 0.0, obs);
    if (!x.decided_at_phi || !d.decided_at_phi) continue;
    REQUIRE(x.kind == d.kind);
    REQUIRE(x.intervals.size() == d.intervals.size());
    for (std::size_t j = 0; j < x.intervals.size(); ++j) {
      const auto& a = x.intervals[j];
      const auto& b = d.intervals[j];
      CHECK(a.lo_is_window == b.lo_is_window);
      CHECK(a.hi_is_window == b.hi_is_window);
      CHECK((a.lo.lo <= b.lo.hi && b.lo.lo <= a.lo.hi));
      CHECK((a.hi.lo <= b.hi.hi && b.hi.lo <= a.hi.hi));
    }
    if (x.kind == ex::RangeKind::nonempty) ++nonempty;
    // The dilated set holds the undilated one at the same radii.
    const fa::SensingTolerance s{1e-3 * u01(), 1e-3 * u01()};
    const ex::SensedEdge e = ex::sensed_edge(f, s);
    const ex::BetaRange big = ex::beta_range(e, obs);
    const ex::BetaRange small = ex::dilated_beta_range(f, e.eps_a, e.eps_b, 0.0, obs);
    if (!big.decided_at_phi || !small.decided_at_phi) continue;
    if (small.kind == ex::RangeKind::empty) continue;
    REQUIRE(big.kind == ex::RangeKind::nonempty);
    for (const auto& iv : small.intervals) {
      bool inside = false;
      for (const auto& o : big.intervals)
        inside = inside || (o.lo.lo <= iv.lo.lo && iv.hi.hi <= o.hi.hi);
      CHECK(inside);
    }
  }
  CHECK(nonempty > 30);
}
