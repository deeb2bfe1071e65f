// The errata of docs/paper-errata.md settled by the exact reference: each
// test evaluates the PRINTED formula on a counterexample and shows that it
// disagrees with the reference, which is built from the definitions.
//
// Arithmetic. Where the printed formula is rational, the counterexample uses
// dyadic numbers with few bits, so that the double arithmetic written in the
// test is exact (every sum, difference and product below is representable);
// the comments say so. Where it is transcendental, the printed value is
// expressed through an exact identity in terms of the reference's certified
// enclosures (for instance arcsin(sin θ) = π − θ), never through libm.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "features.hpp"
#include "gur/exact/contact_edge.hpp"
#include "gur/exact/contact_vertex.hpp"
#include "gur/exact/cspace.hpp"
#include "gur/exact/estimator.hpp"
#include "gur/fast/task.hpp"

namespace ex = gur::exact;
namespace fast = gur::fast;

using gur::testing::features;

namespace {

fast::ContactFeatures peg(fast::ContactType t, std::uint32_t vertex, std::uint32_t edge) {
  return fast::contact_features(fast::default_task(), {t, vertex, edge, 0});
}

// B's edge (0, 0) → (8, 0) (outward normal n = (0, −1), ψ = −π/2) against
// A's vertex at the reference point: the vertex in {W} is (x_o, y_o).
fast::ContactFeatures flat(double eps_v, double eps_e) {
  return features(fast::ContactType::B, {0, 0}, eps_v, {0, 0}, {8, 0}, eps_e, 0.0);
}

// The printed (13)–(15) for that edge: s = (x_v − x_e) cos ψ + (y_v − y_e) sin ψ
// = −y_v; d₁ = min{s − ε_e, −ε_v}, d₂ = max{s − ε_e, ε_v}, d₃ = (d₁ + d₂)/2;
// V_e = (x_v + d₃ cos ψ, y_v + d₃ sin ψ) = (x_v, y_v − d₃). Exact on dyadics.
fast::Vec2 printed_estimate(fast::Vec2 v, double eps_v, double eps_e) {
  const double s = -v.y;
  const double d1 = std::min(s - eps_e, -eps_v);
  const double d2 = std::max(s - eps_e, eps_v);
  const double d3 = (d1 + d2) / 2;
  return {v.x, v.y - d3};
}

}  // namespace

TEST_CASE("erratum (13)-(14): the printed d1, d2 put the estimate off the inscribed centre") {
  // V = (4, 0) on the edge, ε_v = 1/64 < ε_e = 1/16: D = 0 ≤ ε_e − ε_v, the
  // maximum inscribed circle is centred at V (radius ε_v). Printed: s = 0,
  // d₁ = −1/16, d₂ = 1/64, d₃ = −3/128: V_e = (4, 3/128).
  {
    const ex::ContactVertex cv = ex::contact_vertex(flat(1.0 / 64, 1.0 / 16), {4, 0, 0});
    REQUIRE(cv.estimate_case == ex::EstimateCase::at_vertex);
    CHECK(cv.estimate_x == "4");
    CHECK(cv.estimate_y == "0");
    const fast::Vec2 p = printed_estimate({4, 0}, 1.0 / 64, 1.0 / 16);
    CHECK(p.y == 3.0 / 128);
    CHECK(ex::compare_exact(cv.estimate_y, ex::rational_string(p.y)) != 0);
  }
  // V = (4, 1/32), ε_v = ε_e = 1/16: D = 1/32, the centre is the midpoint of V
  // and q = (4, 0): (4, 1/64), radius 3/64. Printed: s = −1/32, d₁ = −3/32,
  // d₂ = 1/16, d₃ = −1/64: V_e = (4, 3/64).
  {
    const ex::ContactVertex cv = ex::contact_vertex(flat(1.0 / 16, 1.0 / 16), {4, 0.03125, 0});
    CHECK(cv.estimate_y == "1/64");
    CHECK(cv.radius_exact == "3/64");
    const fast::Vec2 p = printed_estimate({4, 0.03125}, 1.0 / 16, 1.0 / 16);
    CHECK(p.y == 3.0 / 64);
    CHECK(ex::compare_exact(cv.estimate_y, ex::rational_string(p.y)) != 0);
    // The printed centre is 1/64 from the upper border of V_v: a circle of
    // radius 3/64 around it leaves the region.
    CHECK_FALSE(
        ex::region_contains(flat(1.0 / 16, 1.0 / 16), {4, 0.03125, 0}, {4, p.y + 3.0 / 64}).inside);
  }
}

TEST_CASE("erratum (15): past the end of the edge the estimate is not along the normal") {
  // V = (8 + 1/16, 0), past V_b = (8, 0), ε_v = ε_e = 1/16: q = V_b, D = 1/16,
  // centre (8 + 1/32, 0), radius 1/32. Along the normal (s = 0, so d₃ = 0 with
  // the printed or the corrected d's) the estimate stays at V, where only a
  // circle of radius 0 fits.
  const fast::ContactFeatures f = flat(1.0 / 16, 1.0 / 16);
  const ex::ContactVertex cv = ex::contact_vertex(f, {8.0625, 0, 0});
  REQUIRE(cv.beyond_end);
  CHECK(cv.estimate_x == "257/32");
  CHECK(cv.radius_exact == "1/32");
  const fast::Vec2 p = printed_estimate({8.0625, 0}, 1.0 / 16, 1.0 / 16);
  CHECK(p.x == 8.0625);
  CHECK(p.y == 0.0);
  CHECK(ex::compare_exact(cv.estimate_x, ex::rational_string(p.x)) != 0);
  // At the printed point the region's margin is 0: no positive circle fits.
  const ex::RegionMembership m = ex::region_contains(f, {8.0625, 0, 0}, p);
  CHECK(m.inside);
  CHECK(m.margin == ex::Enclosure{0.0, 0.0});
}

TEST_CASE("erratum (16): h and gamma of the W-frame coordinates are not the vertex in {T}") {
  // The peg's corner v1 = (5, 0) on the right wall x = 5.2 at c_o = (5.2 − 5,
  // −5, 0) (5.2 − 5 is an exact double, so V = (5.2, −5) lies on the wall):
  // D = 0, the estimate is V; in {T} it is (5, 0): h = 5, γ = 0.
  const fast::ContactFeatures f = peg(fast::ContactType::B, 1, 3);
  const ex::ContactVertex cv = ex::contact_vertex(f, {5.2 - 5.0, -5, 0});
  REQUIRE(cv.estimate_case == ex::EstimateCase::at_vertex);
  CHECK(cv.h == ex::Enclosure{5.0, 5.0});
  CHECK(cv.gamma == ex::Enclosure{0.0, 0.0});
  // Printed (16) on the {W} coordinates (x_ve, y_ve) = (5.2, −5):
  // h² = 5.2² + 25 > 25 (exact: 5.2² > 0), and γ = arctan(5.2/−5) < 0.
  const double xw = 5.2, yw = -5.0;
  CHECK(xw * xw > 0.0);  // so h_printed² = 25 + 5.2² ≠ 25 = h²
  CHECK(xw / yw < 0.0);  // so arctan(x/y) < 0 ≠ γ = 0
  // Even on the {T} coordinates (5, 0), arctan(x/y) = arctan(5/0) is π/2 (or
  // undefined), not γ = 0: x/y is not the tangent of γ.
  CHECK(cv.estimate_T.y == ex::Enclosure{0.0, 0.0});
  CHECK(cv.estimate_T.x == ex::Enclosure{5.0, 5.0});
}

TEST_CASE("erratum (20): R_beta = [-beta_m, beta_M] excludes the nominal orientation") {
  // The corner v1 in the middle of the right wall (V = (5.2, −7.5)): both pairs
  // are looser than β_max, so R_β = [−β_max, β_max] and β_m = −β_max.
  const fast::ContactFeatures f = peg(fast::ContactType::B, 1, 3);
  const fast::Config c{5.2 - 5.0, -7.5, 0};
  const ex::BetaRange r = ex::beta_range(f, std::span<const fast::Config>(&c, 1));
  REQUIRE(r.kind == ex::RangeKind::nonempty);
  REQUIRE(r.connected());
  REQUIRE(r.intervals[0].lo_is_window);
  CHECK(r.verified);
  CHECK(r.intervals[0].lo.hi < 0.0);  // 0 ∈ R_β
  CHECK(r.intervals[0].hi.lo > 0.0);
  // Printed: [−β_m, β_M] = [β_max, β_max]; its lower end −β_m is > 0: it
  // excludes β = 0, the orientation of the nominal geometry itself.
  const ex::Enclosure minus_beta_m{-r.beta_m.hi, -r.beta_m.lo};
  CHECK(minus_beta_m.positive());
  CHECK(minus_beta_m.lo >= r.beta_M.lo - 1e-18);
}

TEST_CASE("erratum (24): arcsin of the normalized cross product is delta only when e.r >= 0") {
  // Edge (0, 0) → (8, 0), V = (2, 1/16), ε_e = ε_v = 1/16: r_B = V − V_b =
  // (−6, 1/16), e·r_B = −48 < 0. By the definition the lines meeting D(V_b)
  // and D(V) have orientations δ_B ± ξ_B modulo π with δ_B the angle from e to
  // r_B modulo π: r_B turns by π − atan(1/96) from e, δ_B = −atan(1/96) < 0.
  // Printed: δ_B = arcsin(e×r_B/(|e||r_B|)) = arcsin(sin(π − atan(1/96)))
  // = +atan(1/96) = −δ_B: the opposite sign (e×r_B = 8/16 > 0, exact).
  const fast::ContactFeatures f =
      features(fast::ContactType::B, {0, 0}, 1.0 / 16, {0, 0}, {8, 0}, 1.0 / 16, 0.0);
  const fast::Config c{2, 0.0625, 0};
  const ex::EdgeObservation eo = ex::edge_observation(f, c);
  REQUIRE(eo.b.kind == ex::PairKind::bounds);
  CHECK(eo.b.delta.negative());
  const ex::Enclosure printed_delta{-eo.b.delta.hi, -eo.b.delta.lo};
  CHECK(printed_delta.positive());
  // The printed pair range [−δ_B − ξ_B, −δ_B + ξ_B] against R_β: the
  // reference's lower end lies below the printed lower end, so the printed
  // R_β loses orientations whose lines meet all three disks (R_β is verified
  // against the definition by rational directions).
  const ex::BetaRange r = ex::beta_range(f, std::span<const fast::Config>(&c, 1));
  REQUIRE(r.kind == ex::RangeKind::nonempty);
  CHECK(r.verified);
  const ex::Enclosure printed_lo{printed_delta.lo - eo.b.xi.hi, printed_delta.hi - eo.b.xi.lo};
  CHECK(r.beta_m.hi < printed_lo.lo);
  // For a vertex behind V_a (e·r_A < 0) the printed δ_A flips likewise:
  // V = (−8, 4): δ_A = atan((4)/(−8)) modulo π = −atan(1/2) < 0, printed
  // arcsin(8·4/(8·|r|)) > 0.
  const ex::EdgeObservation behind = ex::edge_observation(f, {-8, 4, 0});
  REQUIRE(behind.a.kind == ex::PairKind::bounds);
  CHECK(behind.a.delta.negative());
  CHECK(std::fabs(behind.a.delta.lo + std::atan(0.5)) < 1e-15);
}

TEST_CASE("erratum (21)-(22): without the modulo-pi copies a short edge loses orientations") {
  // Edge (0, 0) → (0.06, 0), ε_e = ε_v = 0.05, ε_te = 0 (β_max = 1.9702, the
  // length case), V = 0.101·(cos 80°, sin 80°) (D ≤ 0.1: consistent).
  const double vx = 0.101 * std::cos(80.0 * std::numbers::pi / 180);
  const double vy = 0.101 * std::sin(80.0 * std::numbers::pi / 180);
  const fast::ContactFeatures f =
      features(fast::ContactType::B, {0, 0}, 0.05, {0, 0}, {0.06, 0}, 0.05, 0.0);
  const fast::Config c{vx, vy, 0};
  REQUIRE(ex::contact_vertex(f, c).kind != ex::RegionKind::empty);
  const ex::BetaRange r = ex::beta_range(f, std::span<const fast::Config>(&c, 1));
  REQUIRE(r.kind == ex::RangeKind::nonempty);
  CHECK(r.verified);
  CHECK(r.intervals.size() == 3);
  auto in_r = [&](double beta) {
    for (const ex::BetaInterval& iv : r.intervals) {
      if (iv.lo.hi < beta && beta < iv.hi.lo) return true;
    }
    return false;
  };
  CHECK(in_r(1.0));
  CHECK(in_r(-1.0));
  // Printed (21)–(22) on the principal pair ranges (even with the
  // definition's δ): one interval [max of the lower ends, min of the upper].
  const ex::EdgeObservation eo = ex::edge_observation(f, c);
  const ex::BetaMax bm = ex::beta_max(f.edge);
  double lo = -bm.value.lo, hi = bm.value.hi;  // outer ends: generous to the printed form
  for (const ex::PairBound* p : {&eo.a, &eo.b}) {
    if (p->kind != ex::PairKind::bounds) continue;
    lo = std::max(lo, p->beta_min.lo);
    hi = std::min(hi, p->beta_max.hi);
  }
  CHECK(hi < 1.0);   // β = 1.0 is outside the printed range
  CHECK(lo > -1.0);  // and so is β = −1.0
}

TEST_CASE("erratum (30): d_T must use the estimated vertex expressed in {T}") {
  // A:A.e1-B0.v3, the peg's right side against the corner (5.2, 0), at
  // c_o = (5.2 − 5, −10, 0) (exact): the corner lies on the side, D = 0, the
  // estimate is the corner (5.2, 0) in {W}, (5, 10) in {T}; β_e = 0.
  const fast::ContactFeatures f = peg(fast::ContactType::A, 3, 1);
  const fast::Config c{5.2 - 5.0, -10, 0};
  const ex::ContactVertex cv = ex::contact_vertex(f, c);
  REQUIRE(cv.estimate_case == ex::EstimateCase::at_vertex);
  const ex::EstimatedEdge e = ex::estimated_edge(f, c, {0, 0}, cv.estimate);
  // ψ_T = 0 (the side's outward normal (1, 0)): d_T = (1, 0)·(5, 10) = 5, exactly.
  CHECK(e.d_T == ex::Enclosure{5.0, 5.0});
  // Printed (30): x_ve cos(ψ_T + β_e) + y_ve sin(ψ_T + β_e) with the {W}
  // coordinates: 5.2·1 + 0·0 = 5.2 ≠ 5.
  const double printed = 5.2 * 1.0 + 0.0 * 0.0;
  CHECK_FALSE(e.d_T.contains(printed));
}

TEST_CASE("erratum (32): with the printed (30) the modified C-face misses c_o") {
  // Same contact and observation. (32): d_fe = x_ve cos ψ_We + y_ve sin ψ_We +
  // d_Te, ψ_We = ψ_T + β_e + φ_o + π = π: d_fe = −5.2 + d_Te. With the
  // printed d_Te = 5.2 the C-face is −x = 0, at distance |x_o| = 5.2 − 5 ≠ 0
  // from c_o; with the reference's d_T = 5 it is −x = −(5.2 − 5), through c_o.
  const fast::Contact contact{fast::ContactType::A, 3, 1, 0};
  ex::ContactEstimator est(fast::default_task(), contact);
  const fast::Config c{5.2 - 5.0, -10, 0};
  REQUIRE(est.observe(c) == ex::EstimatorStatus::ok);
  CHECK(est.state().face_through_c_o);
  CHECK(est.state().face_residual.contains(0.0));
  const double d_fe_printed = -5.2 + 5.2;  // exact: 0
  const double residual_printed = -1.0 * c.x + 0.0 * c.y - d_fe_printed;
  CHECK(residual_printed == -(5.2 - 5.0));
  CHECK(residual_printed != 0.0);
}

TEST_CASE("erratum (8): the printed e1c = alpha e2e1 leaves the C-item") {
  // The C-item of B:A.v1-B0.e4 (the corner v1 on the hole's bottom) at φ = 0
  // between e₁ = its C-edge with B:A.v1-B0.e3 (v1 on the right wall) and e₂ =
  // its C-edge with B:A.v0-B0.e5 (v0 on the left wall): e₁ = (5.2 − 5, −15),
  // e₂ = (5 − 5.2, −15), exactly (the reference computes them).
  const fast::ContactFeatures face = peg(fast::ContactType::B, 1, 4);
  const fast::ContactFeatures right = peg(fast::ContactType::B, 1, 3);
  const fast::ContactFeatures left = peg(fast::ContactType::B, 0, 5);
  const ex::CEdge e1 = ex::cedge(face, right, 0.0);
  const ex::CEdge e2 = ex::cedge(face, left, 0.0);
  const double x1 = 5.2 - 5.0;
  REQUIRE(e1.x == ex::rational_string(x1));
  REQUIRE(e2.x == ex::rational_string(-x1));
  // Printed (8) with α = 1/4: c = e₁ + α(e₁ − e₂) = (x1 + x1/2, −15) (exact).
  const fast::Config printed{x1 + x1 / 2, -15, 0};
  const ex::CItem item{face, right, left};
  const ex::CAlpha a = ex::citem_alpha(item, printed);
  CHECK(a.exact == "-1/4");  // by the definition c = e₁ + α(e₂ − e₁): α = −1/4, off [0, 1]
  // And it is not a contact configuration: v1 placed there is inside the
  // right wall (the C-face residual of the right wall is negative).
  CHECK(ex::cface_residual(right, printed).exact_sign == -1);
  // The definition's α = 1/4 is on the item and on both C-faces' free sides.
  const fast::Config def{x1 - x1 / 2, -15, 0};
  CHECK(ex::citem_alpha(item, def).exact == "1/4");
  CHECK(ex::cface_residual(right, def).exact_sign == 1);
}

TEST_CASE("erratum (9): alpha_i must come from n_i and alpha_g from n_g") {
  // The same C-item; n_i at α = 1/4 at φ_i = 0 and n_g at α = 3/4 at φ_g = 1/64.
  const fast::ContactFeatures face = peg(fast::ContactType::B, 1, 4);
  const fast::ContactFeatures right = peg(fast::ContactType::B, 1, 3);
  const fast::ContactFeatures left = peg(fast::ContactType::B, 0, 5);
  const ex::CItem item{face, right, left};
  const double x1 = 5.2 - 5.0;
  const fast::Config n_i{x1 / 2, -15, 0};  // e₁ + (e₂ − e₁)/4, exact
  const double phi_g = 1.0 / 64;
  const ex::CEdge g1 = ex::cedge(face, right, phi_g);
  const ex::CEdge g2 = ex::cedge(face, left, phi_g);
  const fast::Config n_g{g1.point.x.lo + 0.75 * (g2.point.x.lo - g1.point.x.lo),
                         g1.point.y.lo + 0.75 * (g2.point.y.lo - g1.point.y.lo), phi_g};
  const ex::CAlpha ai = ex::citem_alpha(item, n_i);
  const ex::CAlpha ag = ex::citem_alpha(item, n_g);
  CHECK(ai.exact == "1/4");
  CHECK(std::fabs(ag.alpha.lo - 0.75) < 1e-12);
  // Definition: the arc starts at n_i.
  const ex::CArcPoint start = ex::carc_point_at_phi(item, n_i, n_g, 0.0);
  CHECK(start.position.x.lo <= n_i.x);
  CHECK(n_i.x <= start.position.x.hi);
  // Printed: α_i from n_g, so at φ_i the arc is at e₁ + α_g(e₂ − e₁) =
  // (x1 − 1.5·x1, −15) = (−x1/2, −15) (α_g = 3/4 up to 1e-12): x1 = 0.2 away.
  const double printed_x = x1 + ag.alpha.lo * (-2 * x1);
  CHECK(std::fabs(printed_x - n_i.x) > 0.19);
  CHECK_FALSE(start.position.x.contains(printed_x));
}
