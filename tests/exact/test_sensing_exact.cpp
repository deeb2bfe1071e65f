// The sensing tolerance in the exact reference (gur/exact/sensing.hpp):
// the enclosure of ε + ρ (SPEC §6) is tight (adjacent doubles), holds the
// float path's grown radius within its excess, is exact for a rational
// |q₀|, and sensed_features() grows type-B's vertex only.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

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
