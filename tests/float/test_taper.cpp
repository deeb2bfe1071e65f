// The tapered stadium of SPEC §6 (type-A under a sensing tolerance): the
// region V_v ∩ conv(D(a, r_a) ∪ D(b, r_b)), its emptiness, maximum inscribed
// circle and membership (contact_vertex.hpp, VertexRegion::tapered), against
// a long-double reference from the definition: r* = max_t g(t), g concave,
// found by ternary search, the centre the lens centre at the maximizer.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>

#include "gur/fast/contact_vertex.hpp"

using namespace gur::fast;

namespace {

using ld = long double;

struct Ref {
  ld r = 0;         // r*
  ld x = 0, y = 0;  // centre
  ld t = 0;
};

struct LdTaper {
  ld ax, ay, bx, by, vx, vy, ev, ra, rb;
  ld g(ld t) const {
    const ld cx = ax + t * (bx - ax), cy = ay + t * (by - ay);
    const ld r = ra + t * (rb - ra);
    const ld D = std::hypot(vx - cx, vy - cy);
    return std::min({ev, r, (ev + r - D) / 2});
  }
  Ref solve() const {
    ld lo = 0, hi = 1;
    for (int i = 0; i < 400; ++i) {
      const ld m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      if (g(m1) < g(m2)) {
        lo = m1;
      } else {
        hi = m2;
      }
    }
    Ref out;
    out.t = (lo + hi) / 2;
    // A flat top at ε_v has centre V; a flat top at r(t) only with r_a = r_b.
    const ld cx = ax + out.t * (bx - ax), cy = ay + out.t * (by - ay);
    const ld r = ra + out.t * (rb - ra);
    const ld D = std::hypot(vx - cx, vy - cy);
    out.r = g(out.t);
    const ld m = std::clamp((D + ev - r) / 2, ld(0), D);
    out.x = vx;
    out.y = vy;
    if (D > 0) {
      out.x = vx + m / D * (cx - vx);
      out.y = vy + m / D * (cy - vy);
    }
    return out;
  }
};

VertexRegion region(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double L = std::ldexp(1.0, static_cast<int>(g() % 12) - 4);
  VertexRegion r;
  r.a = {L * u(g), L * u(g)};
  r.b = {r.a.x + L * u(g), r.a.y + L * u(g)};
  const double len = std::hypot(r.b.x - r.a.x, r.b.y - r.a.y);
  const double e0 = len * std::ldexp(1.0, -static_cast<int>(g() % 12) - 1);
  // Radii differing by a relative 10⁻¹⁰ to 1 (the δ_φ·(|a_T| − |b_T|) of SPEC §6).
  const double spread = std::ldexp(1.0, -static_cast<int>(g() % 34));
  r.eps_a = e0 * (1.0 + 0.5 * (u(g) + 1.0));
  r.eps_b = r.eps_a * (1.0 + spread * (0.5 * u(g) + 0.5 + 1e-3));
  if (g() % 2) std::swap(r.eps_a, r.eps_b);
  r.eps_e = std::max(r.eps_a, r.eps_b);
  r.tapered = true;
  r.radius_err = 0.0;
  r.eps_v = e0 * std::ldexp(1.0, static_cast<int>(g() % 7) - 3) * (0.5 + 0.5 * (u(g) + 1.0));
  // V near the hull: within a few radii of a point of the segment.
  const double t = 1.4 * (0.5 * (u(g) + 1.0)) - 0.2;
  const double reach = (r.eps_v + r.eps_e) * 1.3;
  r.vertex = {r.a.x + t * (r.b.x - r.a.x) + reach * u(g),
              r.a.y + t * (r.b.y - r.a.y) + reach * u(g)};
  return r;
}

LdTaper ld_of(const VertexRegion& r) {
  return {r.a.x, r.a.y, r.b.x, r.b.y, r.vertex.x, r.vertex.y, r.eps_v, r.eps_a, r.eps_b};
}

// The long-double reference's own error: the ternary search's t within
// ~√(ε_ld) where the maximum is smooth, the centre 2ℓ-Lipschitz in t.
ld slack(const VertexRegion& r) {
  return 1e-8L * (std::fabs(r.a.x) + std::fabs(r.a.y) + std::fabs(r.b.x) + std::fabs(r.b.y) +
                  r.eps_v + r.eps_e);
}

}  // namespace

TEST_CASE("taper: the tapered region's estimate and radius are within their bounds",
          "[vertex][sensing][taper]") {
  rc::prop("type-A sensed estimate and radius lie within their bounds of the definition's", [] {
    std::mt19937_64 g(*rc::gen::arbitrary<std::uint64_t>());
    const VertexRegion r = region(g);
    const ContactVertex cv = contact_vertex(r);
    RC_ASSERT(cv.input == InputStatus::ok);
    const Ref x = ld_of(r).solve();
    const ld s = slack(r);
    RC_ASSERT(std::fabs(static_cast<ld>(cv.radius.value) - x.r) <=
              static_cast<ld>(cv.radius.err) + s);
    if (cv.kind == RegionKind::empty) RC_ASSERT(x.r < s);
    if (cv.kind == RegionKind::nonempty) RC_ASSERT(x.r > -s);
    const ld d =
        std::hypot(static_cast<ld>(cv.estimate.p.x) - x.x, static_cast<ld>(cv.estimate.p.y) - x.y);
    RC_ASSERT(d <= static_cast<ld>(cv.estimate.err) + s);
  });
}

TEST_CASE("taper: the tapered region contains what the definition puts in it",
          "[vertex][sensing][taper]") {
  rc::prop("type-A sensed region contains the actual vertex", [] {
    std::mt19937_64 g(*rc::gen::arbitrary<std::uint64_t>());
    const VertexRegion r = region(g);
    // A point of V_v ∩ D(c(t), r(t)) for a random t: in V_v ∩ K.
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const LdTaper k = ld_of(r);
    for (int i = 0; i < 20; ++i) {
      const ld t = u(g), ang = 2 * M_PI * u(g), rad = std::sqrt(u(g));
      const ld cx = k.ax + t * (k.bx - k.ax), cy = k.ay + t * (k.by - k.ay);
      const ld rt = k.ra + t * (k.rb - k.ra);
      const Vec2 p{static_cast<double>(cx + rt * rad * std::cos(ang)),
                   static_cast<double>(cy + rt * rad * std::sin(ang))};
      const ld dv = std::hypot(p.x - k.vx, p.y - k.vy);
      const ld dk = std::hypot(p.x - cx, p.y - cy);
      if (dv > k.ev * (1 - 1e-12L) || dk > rt * (1 - 1e-12L)) continue;
      RC_ASSERT(contains(r, p) != Membership::outside);
    }
    // A point outside K by a margin is not inside.
    const ContactVertex cv = contact_vertex(r);
    if (cv.kind == RegionKind::nonempty && cv.radius.value - cv.radius.err > cv.estimate.err) {
      RC_ASSERT(contains(r, cv.estimate.p) != Membership::outside);
    }
  });
}

TEST_CASE("taper: equal endpoint radii are the stadium bit for bit", "[vertex][sensing][taper]") {
  std::mt19937_64 g(17);
  for (int i = 0; i < 500; ++i) {
    VertexRegion r = region(g);
    r.eps_b = r.eps_a;
    r.eps_e = r.eps_a;
    VertexRegion s = r;
    s.tapered = false;
    const ContactVertex a = contact_vertex(r), b = contact_vertex(s);
    CHECK(a.kind == b.kind);
    CHECK(a.estimate_case == b.estimate_case);
    CHECK(std::bit_cast<std::uint64_t>(a.estimate.p.x) ==
          std::bit_cast<std::uint64_t>(b.estimate.p.x));
    CHECK(std::bit_cast<std::uint64_t>(a.estimate.err) ==
          std::bit_cast<std::uint64_t>(b.estimate.err));
    CHECK(std::bit_cast<std::uint64_t>(a.radius.value) ==
          std::bit_cast<std::uint64_t>(b.radius.value));
    CHECK(contains(r, r.vertex) == contains(s, r.vertex));
  }
}

TEST_CASE("taper: a point outside the hull but inside the larger stadium is outside",
          "[vertex][sensing][taper]") {
  // a = (0, 0), r_a = 1; b = (10, 0), r_b = 2: above a at height 1.5 the
  // stadium of radius 2 holds the point, the hull does not (its upper
  // tangent passes at height ≈ 1.005 over a).
  VertexRegion r;
  r.a = {0.0, 0.0};
  r.b = {10.0, 0.0};
  r.eps_a = 1.0;
  r.eps_b = 2.0;
  r.eps_e = 2.0;
  r.tapered = true;
  r.vertex = {5.0, 0.0};
  r.eps_v = 20.0;
  CHECK(contains(r, {0.0, 1.5}) == Membership::outside);
  CHECK(contains(r, {0.0, 0.9}) == Membership::inside);
  CHECK(contains(r, {10.0, 1.9}) == Membership::inside);
  r.tapered = false;
  CHECK(contains(r, {0.0, 1.5}) == Membership::inside);
}

TEST_CASE("taper: an interior tangent maximum is certified to order u with either end the smaller",
          "[vertex][sensing][taper]") {
  // a = (0, 0), b = (1, 0), V = (0.4, 0.3), ε_v = 0.2, radii 0.1 and 0.15:
  // t* ≈ 0.415 (or ≈ 0.585 mirrored) inside (0, 1), μ = (ε_v + σ)/2 ≈ 0.19 <
  // D(t*) ≈ 0.3, so between, by the tangent line, whichever end has the
  // smaller radius. Moved rigidly and scaled: the certificate's bounds are of
  // order u·scale (the concavity certificate's would be of order √u), and the
  // estimate and radius agree with the definition's.
  std::mt19937_64 g(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double sc = std::ldexp(1.0, static_cast<int>(g() % 16) - 8);
    const double ang = M_PI * u(g);
    const Vec2 o{sc * u(g), sc * u(g)};
    const auto place = [&](double x, double y) {
      return Vec2{o.x + sc * (std::cos(ang) * x - std::sin(ang) * y),
                  o.y + sc * (std::sin(ang) * x + std::cos(ang) * y)};
    };
    VertexRegion r;
    r.a = place(0.0, 0.0);
    r.b = place(1.0, 0.0);
    r.vertex = place(0.4, (i % 4 < 2 ? 0.3 : -0.3));
    r.eps_v = 0.2 * sc;
    r.eps_a = (i % 2 ? 0.15 : 0.1) * sc;
    r.eps_b = (i % 2 ? 0.1 : 0.15) * sc;
    r.eps_e = 0.15 * sc;
    r.tapered = true;
    const ContactVertex cv = contact_vertex(r);
    CHECK(cv.estimate_case == EstimateCase::between);
    CHECK(cv.kind == RegionKind::nonempty);
    CHECK(cv.estimate.err < 1e-13 * sc);
    CHECK(cv.radius.err < 1e-13 * sc);
    const Ref x = ld_of(r).solve();
    const ld s = slack(r);
    CHECK(std::fabs(static_cast<ld>(cv.radius.value) - x.r) <= static_cast<ld>(cv.radius.err) + s);
    CHECK(std::hypot(static_cast<ld>(cv.estimate.p.x) - x.x,
                     static_cast<ld>(cv.estimate.p.y) - x.y) <=
          static_cast<ld>(cv.estimate.err) + s);
  }
}
