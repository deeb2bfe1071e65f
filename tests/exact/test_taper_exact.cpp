// Type-A's reduced region under δ in the exact reference
// (ex::sensed_contact_vertex, SPEC §6: V_v ∩ conv(D(V_a, ε_a) ∪ D(V_b, ε_b))):
// a hand-worked case of each estimate case, the float path within its
// bounds of the enclosures, and the stadium when the radii are equal.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "features.hpp"
#include "gur/exact/contact_vertex.hpp"
#include "gur/exact/sensing.hpp"
#include "gur/fast/contact_vertex.hpp"

namespace ex = gur::exact;
namespace fa = gur::fast;

namespace {

ex::SensedEdge edge(fa::Vec2 v, double ev, fa::Vec2 a, fa::Vec2 b, double ra, double rb) {
  ex::SensedEdge e;
  e.f = gur::testing::features(fa::ContactType::A, v, ev, a, b, std::max(ra, rb), 0.0);
  e.eps_a = ra;
  e.eps_b = rb;
  e.active = true;
  return e;
}

bool holds(const ex::Enclosure& e, double x, double slack) {
  return e.lo - slack <= x && x <= e.hi + slack;
}

fa::VertexRegion region(fa::Vec2 v, double ev, fa::Vec2 a, fa::Vec2 b, double ra, double rb) {
  fa::VertexRegion r;
  r.vertex = v;
  r.eps_v = ev;
  r.a = a;
  r.b = b;
  r.eps_a = ra;
  r.eps_b = rb;
  r.eps_e = std::max(ra, rb);
  r.tapered = true;
  return r;
}

}  // namespace

TEST_CASE("exact taper: the hand-worked cases of the tapered stadium", "[exact][sensing][taper]") {
  const fa::Config c0{0.0, 0.0, 0.0};
  const fa::Vec2 a{0, 0}, b{10, 0};
  // between, t* inside: κ = 0.1, the tangent line's normal m = (−κ, √(1 − κ²)),
  // σ = (V − a)·m − r_a, centre V − ((ε_v + σ)/2)m, r* = (ε_v − σ)/2.
  {
    const fa::Vec2 v{5, 2};
    const long double q = std::sqrt(0.99L), sigma = -0.5L + 2 * q - 1;
    const long double mu = (1 + sigma) / 2;
    const ex::SensedVertex x = ex::sensed_contact_vertex(edge(v, 1.0, a, b, 1.0, 2.0), c0);
    REQUIRE(x.decided);
    CHECK(x.kind == ex::RegionKind::nonempty);
    CHECK(x.estimate_case == ex::EstimateCase::between);
    CHECK(x.consistent);
    CHECK(holds(x.estimate.x, static_cast<double>(5 + mu * 0.1L), 1e-15));
    CHECK(holds(x.estimate.y, static_cast<double>(2 - mu * q), 1e-15));
    CHECK(holds(x.radius, static_cast<double>((1 - sigma) / 2), 1e-15));
    const fa::ContactVertex f = fa::contact_vertex(region(v, 1.0, a, b, 1.0, 2.0));
    CHECK(f.estimate_case == fa::EstimateCase::between);
    CHECK(f.kind == fa::RegionKind::nonempty);
    CHECK(std::fabs(f.estimate.p.x - static_cast<double>(5 + mu * 0.1L)) <= f.estimate.err);
    CHECK(f.estimate.err < 1e-13);
  }
  // on_edge: V_v holds the disk of b: centre b, r* = r_b.
  {
    const fa::Vec2 v{9, 0};
    const ex::SensedVertex x = ex::sensed_contact_vertex(edge(v, 4.0, a, b, 1.0, 2.0), c0);
    REQUIRE(x.decided);
    CHECK(x.estimate_case == ex::EstimateCase::on_edge);
    CHECK(holds(x.estimate.x, 10.0, 0.0));
    CHECK(holds(x.radius, 2.0, 0.0));
    const fa::ContactVertex f = fa::contact_vertex(region(v, 4.0, a, b, 1.0, 2.0));
    CHECK(f.estimate_case == fa::EstimateCase::on_edge);
    CHECK(std::fabs(f.estimate.p.x - 10.0) <= f.estimate.err);
  }
  // on_edge inside the edge: the right end t_c of D(t) + r(t) ≤ ε_v, V on
  // the axis at x = 3, ε_v = 3: |3 − 10t| + 1 + 10t·0.1 = 3 → t_c = 5/11.
  {
    const fa::Vec2 v{3, 0};
    const ex::SensedVertex x = ex::sensed_contact_vertex(edge(v, 3.0, a, b, 1.0, 2.0), c0);
    REQUIRE(x.decided);
    CHECK(x.estimate_case == ex::EstimateCase::on_edge);
    CHECK(holds(x.estimate.x, 50.0 / 11.0, 1e-15));
    CHECK(holds(x.radius, 1.0 + 5.0 / 11.0, 1e-15));
    const fa::ContactVertex f = fa::contact_vertex(region(v, 3.0, a, b, 1.0, 2.0));
    CHECK(std::fabs(f.estimate.p.x - 50.0 / 11.0) <= f.estimate.err);
    CHECK(std::fabs(f.radius.value - (1.0 + 5.0 / 11.0)) <= f.radius.err);
  }
  // at_vertex and empty.
  {
    const ex::SensedVertex x = ex::sensed_contact_vertex(edge({5, 0.5}, 0.5, a, b, 1.0, 2.0), c0);
    CHECK(x.estimate_case == ex::EstimateCase::at_vertex);
    CHECK(holds(x.radius, 0.5, 0.0));
    const ex::SensedVertex y = ex::sensed_contact_vertex(edge({5, 4}, 1.0, a, b, 1.0, 2.0), c0);
    REQUIRE(y.decided);
    CHECK(y.kind == ex::RegionKind::empty);
    CHECK(fa::contact_vertex(region({5, 4}, 1.0, a, b, 1.0, 2.0)).kind == fa::RegionKind::empty);
  }
}

TEST_CASE("exact taper: the float tapered region is within its bounds of the reference",
          "[exact][sensing][taper]") {
  std::mt19937_64 g(11);
  auto u = [&] { return 2.0 * static_cast<double>(g() >> 11) * 0x1p-53 - 1.0; };
  int decided = 0;
  for (int i = 0; i < 400; ++i) {
    const fa::Vec2 a{u(), u()}, b{a.x + 4 * u(), a.y + 4 * u()};
    const double ra = 0.05 + 0.1 * (u() + 1),
                 rb = ra * (1 + std::ldexp(1.0, -static_cast<int>(g() % 30)));
    const double ev = 0.3 * (u() + 1.05);
    const double t = 0.7 * (u() + 1) - 0.2;
    const fa::Vec2 v{a.x + t * (b.x - a.x) + 0.4 * u(), a.y + t * (b.y - a.y) + 0.4 * u()};
    const ex::SensedVertex x = ex::sensed_contact_vertex(edge(v, ev, a, b, ra, rb), {0, 0, 0});
    const fa::ContactVertex f = fa::contact_vertex(region(v, ev, a, b, ra, rb));
    auto near = [](const ex::Enclosure& e, double val, double err) {
      return e.lo - err <= val && val <= e.hi + err;
    };
    CHECK(near(x.radius, f.radius.value, f.radius.err));
    CHECK(near(x.estimate.x, f.estimate.p.x, f.estimate.err));
    CHECK(near(x.estimate.y, f.estimate.p.y, f.estimate.err));
    if (!x.decided) continue;
    ++decided;
    CHECK(x.consistent);
    if (f.kind != fa::RegionKind::uncertain)
      CHECK(ex::to_string(x.kind) == std::string(fa::to_string(f.kind)));
    if (f.estimate_case != fa::EstimateCase::uncertain) {
      CHECK(ex::to_string(x.estimate_case) == std::string(fa::to_string(f.estimate_case)));
    }
  }
  CHECK(decided > 350);
}

TEST_CASE("exact taper: equal radii are the stadium's reference", "[exact][sensing][taper]") {
  const ex::SensedEdge e = edge({5, 0.7}, 0.5, {0, 0}, {10, 0}, 1.0, 1.0);
  const ex::SensedVertex x = ex::sensed_contact_vertex(e, {0, 0, 0});
  const ex::ContactVertex s = ex::contact_vertex(e.f, {0, 0, 0});
  CHECK(x.estimate_case == ex::EstimateCase::between);
  CHECK(s.estimate_case == ex::EstimateCase::between);
  CHECK(x.radius.lo <= s.radius.hi);
  CHECK(s.radius.lo <= x.radius.hi);
}
