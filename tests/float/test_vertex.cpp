// The contact vertex (12)–(16): hand-worked cases of the region, the
// estimate and its radius over the band, at and past the ends of the edge,
// degenerate radii, bad inputs, and the errata of (13)–(16).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "features.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/uncertainty.hpp"

using namespace gur::fast;
using gur::testing::features_b;

namespace {

// At c_o = identity the placed vertex is vT itself.
ContactVertex at_identity(Vec2 v, double eps_v, double eps_e) {
  return contact_vertex(observe_contact(features_b(v, eps_v, {0, 0}, {10, 0}, eps_e), Config{}));
}

void check_point(const BoundedPoint& p, Vec2 expected, double max_err = 1e-13) {
  INFO("(" << p.p.x << ", " << p.p.y << ") ± " << p.err << ", expected (" << expected.x << ", "
           << expected.y << ")");
  CHECK(std::hypot(p.p.x - expected.x, p.p.y - expected.y) <= p.err);
  CHECK(p.err <= max_err);
}

void check_value(const Bounded& b, double expected, double max_err = 1e-13) {
  INFO(b.value << " ± " << b.err << ", expected " << expected);
  CHECK(std::fabs(b.value - expected) <= b.err);
  CHECK(b.err <= max_err);
}

// The printed (13)–(15): d₁ = min{s − ε_e, −ε_v}, d₂ = max{s − ε_e, ε_v},
// d₃ = (d₁ + d₂)/2, V_e = V + d₃(cos ψ, sin ψ), with s = (V − V_e0)·n.
Vec2 printed_estimate(Vec2 v, Vec2 n, double s, double eps_v, double eps_e) {
  const double d1 = std::min(s - eps_e, -eps_v);
  const double d2 = std::max(s - eps_e, eps_v);
  const double d3 = 0.5 * (d1 + d2);
  return v + d3 * n;
}

}  // namespace

TEST_CASE("contact vertex (12)-(15): peg-in-hole at phi = 0, vertex on the wall", "[vertex]") {
  // Type-B: A's vertex 1 = (5, 0) in {T} against the hole's right wall, edge
  // 3: (5.2, 0) → (5.2, −15), at c_o = (0.2, −5, 0) exactly. Placed vertex
  // V = (5.2, −5) lies on the segment: D = 0. ε_v = ε_e = 0.05, so
  // r* = min(0.05, 0.05, (0.1 − 0)/2) = 0.05 and the centre is V itself.
  // Normal width: s = 0, min(0.05, 0.05) − max(−0.05, −0.05) = 0.1.
  const Task t = default_task();
  const ContactFeatures f = contact_features(t, {ContactType::B, 1, 3, 0});
  const ObservedContact o = observe_contact(f, {0.2, -5.0, 0.0});
  REQUIRE(o.input == InputStatus::ok);
  const ContactVertex cv = contact_vertex(o);
  CHECK(cv.kind == RegionKind::nonempty);
  check_value(cv.distance, 0.0);
  check_point(cv.estimate, {5.2, -5.0});
  check_value(cv.radius, 0.05);
  check_value(cv.normal_width, 0.1);
  // ε_v = ε_e and D = 0: V and q coincide, the case is a tie.
  CHECK(cv.estimate_case == EstimateCase::uncertain);
}

TEST_CASE("contact vertex (16): the estimate in {T} as (h, gamma)", "[vertex]") {
  // Same contact: the estimate (5.2, −5) in {W} is R(0)ᵀ((5.2, −5) − (0.2, −5))
  // = (5, 0) in {T}: h = 5, γ = atan2(0, 5) = 0 — A's nominal vertex 1.
  const Task t = default_task();
  const Config c_o{0.2, -5.0, 0.0};
  const ObservedContact o = observe_contact(contact_features(t, {ContactType::B, 1, 3, 0}), c_o);
  const PointInT p = vertex_estimate_in_T(contact_vertex(o), c_o);
  check_point(p.p, {5.0, 0.0});
  check_value(p.h, 5.0);
  check_value(p.gamma, 0.0);
  // A rotated observation: c_o = (1, 2, π/2), vertex (5, 0) in {T} placed at
  // (1, 2) + R(π/2)(5, 0) = (1, 7). Edge through it: (−10, 7) → (10, 7).
  // The estimate (D = 0) is (1, 7) and back in {T}: (5, 0), γ = 0.
  const Config c2{1.0, 2.0, M_PI / 2};
  const ObservedContact o2 = observe_contact(features_b({5, 0}, 0.05, {-10, 7}, {10, 7}, 0.05), c2);
  const PointInT p2 = vertex_estimate_in_T(contact_vertex(o2), c2);
  check_point(p2.p, {5.0, 0.0});
  check_value(p2.gamma, 0.0);
}

TEST_CASE("erratum (16): h and gamma of the W-frame coordinates are not the vertex in {T}",
          "[vertex][errata]") {
  // (16) writes h_ve = √(x_ve² + y_ve²), γ_ve = arctan(x_ve/y_ve) with
  // (x_ve, y_ve) from (15), which are {W} coordinates. On the peg-in-hole
  // contact above: h = √(5.2² + 5²) = 7.2138755…, γ = arctan(5.2/−5) =
  // −0.8050035… (and arctan(x/y) measures from the y axis besides), whereas
  // the vertex in {T} is (5, 0): h = 5, γ = 0 (SPEC §1: (h cos γ, h sin γ)).
  const Task t = default_task();
  const Config c_o{0.2, -5.0, 0.0};
  const ObservedContact o = observe_contact(contact_features(t, {ContactType::B, 1, 3, 0}), c_o);
  const ContactVertex cv = contact_vertex(o);
  const PointInT p = vertex_estimate_in_T(cv, c_o);
  const double h_printed = std::hypot(cv.estimate.p.x, cv.estimate.p.y);
  const double g_printed = std::atan(cv.estimate.p.x / cv.estimate.p.y);
  CHECK(std::fabs(h_printed - 7.2138755187485) < 1e-9);
  CHECK(std::fabs(g_printed + 0.8050034943) < 1e-9);
  CHECK(std::fabs(h_printed - p.h.value) > 2.0);
  CHECK(std::fabs(g_printed - p.gamma.value) > 0.8);
  // Even in {T}, arctan(x/y) is not γ: for (5, 0) it is arctan(∞) = π/2.
  CHECK(std::fabs(std::atan(p.p.p.x / p.p.p.y) - M_PI / 2) < 1e-12);
}

TEST_CASE("contact vertex: the band case, vertex off the edge line", "[vertex]") {
  // Edge (0,0) → (10,0) (outward normal n = (0, −1)), V = (5, 0.03),
  // ε_v = ε_e = 0.05. q = (5, 0), D = 0.03, |ε_v − ε_e| = 0 < D ≤ 0.1: the
  // centre is V + ((D + 0)/2)(q − V)/D = (5, 0.015), r* = (0.1 − 0.03)/2 =
  // 0.035. Offset s = n·V = −0.03; normal width min(0.02, 0.05) −
  // max(−0.08, −0.05) = 0.07.
  const ContactVertex cv = at_identity({5, 0.03}, 0.05, 0.05);
  CHECK(cv.kind == RegionKind::nonempty);
  CHECK(cv.estimate_case == EstimateCase::between);
  check_point(cv.estimate, {5.0, 0.015});
  check_value(cv.radius, 0.035);
  check_value(cv.offset, -0.03);
  check_value(cv.normal_width, 0.07);
}

TEST_CASE("erratum (13)-(14): the printed d1, d2 put the estimate off the inscribed centre",
          "[vertex][errata]") {
  // s = 0 and ε_e > ε_v: V = (5, 0) on the edge line, ε_v = 0.02, ε_e = 0.05.
  // By symmetry (and D = 0 ≤ ε_e − ε_v) the maximum inscribed circle is
  // D(V, ε_v): the estimate is V. The printed d₁ = min{0 − 0.05, −0.02} =
  // −0.05, d₂ = max{−0.05, 0.02} = 0.02, d₃ = −0.015: V_e = V − 0.015·n,
  // 0.015 off the vertex.
  const Vec2 n{0.0, -1.0};
  {
    const ContactVertex cv = at_identity({5, 0}, 0.02, 0.05);
    CHECK(cv.estimate_case == EstimateCase::at_vertex);
    check_point(cv.estimate, {5, 0});
    check_value(cv.radius, 0.02);
    const Vec2 pr = printed_estimate({5, 0}, n, 0.0, 0.02, 0.05);
    CHECK(std::fabs(pr.y - 0.015) < 1e-15);
    CHECK(std::hypot(pr.x - cv.estimate.p.x, pr.y - cv.estimate.p.y) > 0.01);
  }
  // Where the printed form agrees: s = 0 and ε_e ≤ ε_v. V = (5, 0), ε_v =
  // 0.05, ε_e = 0.02: d₁ = min{−0.02, −0.05} = −0.05, d₂ = max{−0.02, 0.05} =
  // 0.05, d₃ = 0: V, which is the centre (D = 0 ≤ ε_v − ε_e: q = V).
  {
    const ContactVertex cv = at_identity({5, 0}, 0.05, 0.02);
    const Vec2 pr = printed_estimate({5, 0}, n, 0.0, 0.05, 0.02);
    CHECK(std::hypot(pr.x - cv.estimate.p.x, pr.y - cv.estimate.p.y) <= cv.estimate.err);
  }
  // s ≠ 0: V = (5, 0.03), ε_v = ε_e = 0.05 (the band case above, estimate
  // (5, 0.015)). With s = n·(V − V_a) = −0.03: d₁ = min{−0.08, −0.05} =
  // −0.08, d₂ = max{−0.08, 0.05} = 0.05, d₃ = −0.015, V_e = (5, 0.045): moved
  // away from the edge. With the opposite sign convention s = +0.03:
  // d₁ = min{−0.02, −0.05} = −0.05, d₂ = max{−0.02, 0.05} = 0.05, d₃ = 0,
  // V_e = V = (5, 0.03). Neither is the inscribed centre (5, 0.015). The
  // extent of V_v ∩ band along n from V, d₁ = max{−s − ε_e, −ε_v} = −0.02,
  // d₂ = min{−s + ε_e, ε_v} = 0.05 (s = −0.03), gives d₃ = 0.015 and
  // V + d₃·n = (5, 0.015): the corrected (13)–(15) agree in the band.
  {
    const ContactVertex cv = at_identity({5, 0.03}, 0.05, 0.05);
    const Vec2 p1 = printed_estimate({5, 0.03}, n, -0.03, 0.05, 0.05);
    const Vec2 p2 = printed_estimate({5, 0.03}, n, 0.03, 0.05, 0.05);
    CHECK(std::fabs(p1.y - 0.045) < 1e-15);
    CHECK(std::fabs(p2.y - 0.03) < 1e-15);
    CHECK(std::fabs(p1.y - cv.estimate.p.y) > 0.01);
    CHECK(std::fabs(p2.y - cv.estimate.p.y) > 0.01);
    const double s = cv.offset.value;
    const double d1 = std::max(-s - 0.05, -0.05);
    const double d2 = std::min(-s + 0.05, 0.05);
    const Vec2 fixed = Vec2{5, 0.03} + (0.5 * (d1 + d2)) * n;
    CHECK(std::fabs(0.5 * (d1 + d2) - 0.015) < 1e-15);
    CHECK(std::hypot(fixed.x - cv.estimate.p.x, fixed.y - cv.estimate.p.y) <= cv.estimate.err);
  }
}

TEST_CASE("erratum (15): past the end of the edge the estimate is not along the normal",
          "[vertex][errata]") {
  // V = (10.06, 0), beyond V_b = (10, 0), ε_v = ε_e = 0.05. q = V_b, D = 0.06:
  // the centre is V + 0.03·(−1, 0) = (10.03, 0), r* = (0.1 − 0.06)/2 = 0.02.
  // (15) moves V along the normal only; here s = 0, so any d₃ of the band
  // form (printed or corrected: both 0 for s = 0, ε_v = ε_e) leaves V =
  // (10.06, 0), which is not even in E(0) (0.06 from V_b).
  const ContactVertex cv = at_identity({10.06, 0}, 0.05, 0.05);
  CHECK(cv.kind == RegionKind::nonempty);
  CHECK(cv.estimate_case == EstimateCase::between);
  check_point(cv.estimate, {10.03, 0.0});
  check_value(cv.radius, 0.02);
  const Vec2 pr = printed_estimate({10.06, 0}, {0, -1}, 0.0, 0.05, 0.05);
  CHECK(pr.x == 10.06);
  CHECK(contains(cv.region, pr) == Membership::outside);
  CHECK(contains(cv.region, cv.estimate.p) == Membership::inside);
  // The normal width (a band quantity) overstates the region here: it is an
  // upper bound, 0.1, while the region is only 0.04 deep along the edge.
  check_value(cv.normal_width, 0.1);
}

TEST_CASE("contact vertex: the three cases of the centre", "[vertex]") {
  // ε_e = 0.05 > ε_v = 0.02, V = (5, 0.01): D = 0.01 ≤ 0.03, centre V, r* = 0.02.
  {
    const ContactVertex cv = at_identity({5, 0.01}, 0.02, 0.05);
    CHECK(cv.estimate_case == EstimateCase::at_vertex);
    check_point(cv.estimate, {5, 0.01});
    check_value(cv.radius, 0.02);
  }
  // ε_v = 0.05 > ε_e = 0.02, V = (5, 0.01): D ≤ 0.03, every point of the
  // segment within 0.03 of V gives radius 0.02; the nearest to V is q = (5, 0).
  {
    const ContactVertex cv = at_identity({5, 0.01}, 0.05, 0.02);
    CHECK(cv.estimate_case == EstimateCase::on_edge);
    check_point(cv.estimate, {5, 0});
    check_value(cv.radius, 0.02);
  }
  // ε_v = 0.05, ε_e = 0.02, V = (5, 0.04): D = 0.04 > 0.03: between,
  // centre V + ((0.04 + 0.03)/2)(0, −1) = (5, 0.005), r* = (0.07 − 0.04)/2 = 0.015.
  {
    const ContactVertex cv = at_identity({5, 0.04}, 0.05, 0.02);
    CHECK(cv.estimate_case == EstimateCase::between);
    check_point(cv.estimate, {5, 0.005});
    check_value(cv.radius, 0.015);
  }
}

TEST_CASE("contact vertex: empty region and the single-point threshold", "[vertex]") {
  // V = (5, 0.2): D = 0.2 > 0.1: empty, r* = (0.1 − 0.2)/2 = −0.05.
  const ContactVertex e = at_identity({5, 0.2}, 0.05, 0.05);
  CHECK(e.kind == RegionKind::empty);
  check_value(e.radius, -0.05);
  // D = ε_v + ε_e (0.0625 + 0.0625 = 0.125, all dyadic, D exact): the region
  // is the single point (5, 0.0625); the float bound straddles the tie.
  const ContactVertex s = at_identity({5, 0.125}, 0.0625, 0.0625);
  CHECK(s.kind == RegionKind::uncertain);
  check_point(s.estimate, {5, 0.0625});
}

TEST_CASE("contact vertex: vertex on the end of the edge, and beyond the end", "[vertex]") {
  // V = V_b = (10, 0): D = 0, the estimate is V.
  const ContactVertex on_end = at_identity({10, 0}, 0.05, 0.05);
  CHECK(on_end.kind == RegionKind::nonempty);
  check_point(on_end.estimate, {10, 0});
  // V = (10.03, 0.04): q = V_b, D = 0.05, centre V + 0.025·(−0.6, −0.8) =
  // (10.015, 0.02), r* = 0.025.
  const ContactVertex past = at_identity({10.03, 0.04}, 0.05, 0.05);
  check_point(past.estimate, {10.015, 0.02});
  check_value(past.radius, 0.025);
  // V = (−0.08, 0): beyond V_a, D = 0.08: centre (−0.04, 0), r* = 0.01.
  const ContactVertex before = at_identity({-0.08, 0}, 0.05, 0.05);
  check_point(before.estimate, {-0.04, 0.0});
  check_value(before.radius, 0.01);
}

TEST_CASE("contact vertex: zero radii", "[vertex]") {
  // ε_v = 0: the region is {V} when V is within ε_e of the edge.
  const ContactVertex a = at_identity({5, 0.01}, 0.0, 0.05);
  CHECK(a.kind == RegionKind::single_point);
  check_point(a.estimate, {5, 0.01});
  CHECK(std::fabs(a.radius.value) <= a.radius.err);
  // ε_e = 0 < ε_v: the chord of the segment in the disk, radius 0; the
  // centre is q (D ≤ ε_v − ε_e).
  const ContactVertex b = at_identity({5, 0.01}, 0.05, 0.0);
  CHECK(b.kind == RegionKind::nonempty);
  CHECK(b.estimate_case == EstimateCase::on_edge);
  check_point(b.estimate, {5, 0});
  // Both zero and V exactly on the edge: the float path cannot certify
  // D = 0 exactly (its bound is positive), so it says uncertain, never empty.
  const ContactVertex c = at_identity({5, 0}, 0.0, 0.0);
  CHECK(c.kind == RegionKind::uncertain);
  // Both zero and V off the edge: certainly empty.
  CHECK(at_identity({5, 0.001}, 0.0, 0.0).kind == RegionKind::empty);
}

TEST_CASE("contact vertex: type-A uses A's placed edge and B's vertex", "[vertex]") {
  // Peg-in-hole type-A: A's edge 1, (5, 0) → (5, 40) in {T}, against B's
  // vertex 3 = (5.2, 0) in {W}, at c_o = (0.2, −10, 0): the edge is placed at
  // (5.2, −10) → (5.2, 30) and the vertex lies on it (D = 0): estimate (5.2, 0).
  const Task t = default_task();
  const ContactFeatures f = contact_features(t, {ContactType::A, 3, 1, 0});
  const ObservedContact o = observe_contact(f, {0.2, -10.0, 0.0});
  REQUIRE(o.input == InputStatus::ok);
  const ContactVertex cv = contact_vertex(o);
  CHECK(cv.kind == RegionKind::nonempty);
  check_point(cv.estimate, {5.2, 0.0});
  check_value(cv.radius, 0.05);
}

TEST_CASE("contact vertex: bad inputs get a typed result and never a NaN", "[vertex]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto obs = [](ContactFeatures f, Config c) { return contact_vertex(observe_contact(f, c)); };
  const ContactFeatures good = features_b({5, 0}, 0.05, {0, 0}, {10, 0}, 0.05);
  ContactFeatures bad = good;
  bad.vertex.p.x = nan;
  CHECK(obs(bad, {}).input == InputStatus::not_finite);
  CHECK(obs(good, {inf, 0, 0}).input == InputStatus::not_finite);
  CHECK(obs(good, {0, 0, nan}).input == InputStatus::not_finite);
  bad = good;
  bad.vertex.eps = -0.01;
  CHECK(obs(bad, {}).input == InputStatus::negative_radius);
  bad = good;
  bad.edge.eps_t = 0.06;
  CHECK(obs(bad, {}).input == InputStatus::tolerance_exceeds_radius);
  bad = good;
  bad.edge.b = bad.edge.a;
  CHECK(obs(bad, {}).input == InputStatus::degenerate_edge);
  bad = good;
  bad.edge.b.x = 0x1p600;
  CHECK(obs(bad, {}).input == InputStatus::out_of_range);
  for (const ContactVertex& cv : {obs(bad, {}), obs(good, {nan, 0, 0})}) {
    CHECK_FALSE(std::isnan(cv.estimate.p.x));
    CHECK_FALSE(std::isnan(cv.radius.value));
    CHECK(std::isinf(cv.estimate.err));
  }
  VertexRegion r;
  r.vertex = {nan, 0};
  CHECK(contact_vertex(r).input == InputStatus::not_finite);
  CHECK(contains(r, {0, 0}) == Membership::uncertain);
  CHECK(std::string(to_string(RegionKind::single_point)) == "single_point");
}
