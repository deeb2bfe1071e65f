// C-items, C-arcs (8)–(9), v_t, and the modified C-arc: hand-worked
// peg-in-hole cases, the errata of (8) and (9), the fixed-orientation case,
// bounds against long double, typed failures.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <rapidcheck/catch.h>

#include "gur/fast/cspace.hpp"
#include "gur/fast/task.hpp"
#include "test_cspace_ref.hpp"

using namespace gur::fast;
using namespace cspace_test;

namespace {

ContactGeometry peg(ContactType type, std::uint32_t vertex, std::uint32_t edge) {
  const Task t = default_task();
  return contact_geometry(contact_features(t, {type, vertex, edge, 0}));
}

// The C-item of the peg tilted clockwise with its corner v1 on the hole's
// bottom (type-B v1/E4), between
//   e₁: v1 also against the right wall (type-B v1/E3): v1 on the corner w4,
//       e₁(φ) = w4 − R(φ)v1 = (5.2 − 5 cos φ, −15 − 5 sin φ);
//   e₂: the peg's right side e1 (n_T = (1, 0), d_T = 5) against the hole's
//       top-right corner w3 = (5.2, 0) (type-A A.e1-B0.v3): with
//       y = −15 − 5 sin φ on the bottom's C-face and the type-A line
//       −cos φ x − sin φ y = 5 − 5.2 cos φ,
//       e₂(φ) = ((5.2 cos φ − 5 − sin φ·y)/cos φ, y).
// Values (mpmath, 30 digits, at the doubles φ):
//   φ = −0.05: e₁ = (0.206248698025169, −14.750104153646608),
//              e₂ = (−0.544376927607913, −14.750104153646608): e₂ − e₁ = (−0.7506256, 0);
//   φ = −0.08: e₁ = (0.215991468486903, −14.600426530154137),
//              e₂ = (−0.986575102134185, −14.600426530154137).
// Physically: sliding left along the bottom from the right wall (α = 0)
// until the tilted right side meets w3 (α = 1).
CItem bottom_item() {
  return {peg(ContactType::B, 1, 4), peg(ContactType::B, 1, 3), peg(ContactType::A, 3, 1)};
}

// n_i = e₁ + 0.25(e₂ − e₁) at φ_i = −0.05 and n_g = e₁ + 0.75(e₂ − e₁) at
// φ_g = −0.08, rounded to doubles (mpmath).
constexpr Config kNi{0.018592291616898477, -14.750104153646609, -0.05};
constexpr Config kNg{-0.685933459478913, -14.600426530154136, -0.08};
constexpr double kE1xAt005 = 0.20624869802516894551;
constexpr double kE2xAt005 = -0.54437692760791292991;
constexpr double kTol = 1e-9;

double peg_length() { return characteristic_length(default_task().moving); }

}  // namespace

TEST_CASE("citem_alpha (8): α is 0 at e₁, 1 at e₂, and the projection in between", "[carc]") {
  const CItem item = bottom_item();
  const double y = -14.750104153646608;
  for (const auto& [x, expect] :
       {std::pair{kE1xAt005, 0.0}, std::pair{kE2xAt005, 1.0}, std::pair{kNi.x, 0.25}}) {
    const Config c{x, y, -0.05};
    const CAlpha a = citem_alpha(item, c, kTol);
    REQUIRE(a.status == CStatus::ok);
    CHECK(within(a.alpha.value, ref_alpha(item, c), a.alpha.err));
    CHECK(std::fabs(a.alpha.value - expect) < 1e-14);
    CHECK(std::fabs(a.residual.value) <= a.residual.err + 1e-15);
  }
}

TEST_CASE("carc (8)–(9): the arc runs from n_i to n_g on the C-face", "[carc]") {
  const CItem item = bottom_item();
  const CArcResult r = carc(item, kNi, kNg, kTol);
  REQUIRE(r.status == CStatus::ok);
  CHECK_FALSE(r.arc.translation);
  CHECK(std::fabs(r.arc.alpha_start.value - 0.25) < 1e-14);
  CHECK(std::fabs(r.arc.alpha_goal.value - 0.75) < 1e-14);
  const CArcPoint p0 = carc_point(r.arc, 0.0), p1 = carc_point(r.arc, 1.0);
  REQUIRE(p0.status == CStatus::ok);
  REQUIRE(p1.status == CStatus::ok);
  CHECK(p0.c.phi == kNi.phi);
  CHECK(p1.c.phi == kNg.phi);
  // Within the bound, plus the 1e-16 by which n_i itself (rounded) is off
  // the exact C-item.
  CHECK(std::fabs(p0.c.x - kNi.x) <= p0.err_xy + 1e-15);
  CHECK(std::fabs(p0.c.y - kNi.y) <= p0.err_xy + 1e-15);
  CHECK(std::fabs(p1.c.x - kNg.x) <= p1.err_xy + 1e-15);
  CHECK(std::fabs(p1.c.y - kNg.y) <= p1.err_xy + 1e-15);
  // Half way: φ = −0.065, α = 0.5; (mpmath) c = (−0.277628943134769, −14.675228805826087).
  const CArcPoint mid = carc_point_at_phi(r.arc, -0.065);
  REQUIRE(mid.status == CStatus::ok);
  CHECK(std::fabs(mid.c.x - (-0.277628943134768509908)) <= mid.err_xy + 1e-15);
  CHECK(std::fabs(mid.c.y - (-14.675228805826086983203)) <= mid.err_xy + 1e-15);
  // Every point of the arc lies on the C-face of the item.
  for (double s = 0.0; s <= 1.0; s += 0.125) {
    const CArcPoint p = carc_point(r.arc, s);
    REQUIRE(p.status == CStatus::ok);
    const Bounded res = cface_residual(cface(item.face, p.c.phi), p.c);
    CHECK(std::fabs(res.value) <= res.err + p.err_xy * 1.5);
  }
}

TEST_CASE("erratum (8): the printed →e₁c = α →e₂e₁ runs α the wrong way", "[carc][errata]") {
  // SPEC: c = e₁ + α(e₂ − e₁), α ∈ [0, 1] on the C-item. The printed (8),
  // →e₁c = α →e₂e₁, says c − e₁ = α(e₁ − e₂), i.e. c = e₁ − α(e₂ − e₁).
  // At φ = −0.05, with α = 0.25 in the printed form:
  //   c = e₁ + 0.25·(0.7506256, 0) = (0.393905104433439, −14.750104153646608),
  // and the peg's corner v1, placed at (c, φ), is at
  //   c + R(−0.05)(5, 0) = (5.387656406408271, −15.0):
  // 0.1877 inside the wall of B (x > 5.2, −20 < y < 0): not a contact
  // configuration, not on the C-item. The configuration at SPEC's α = 0.25
  // (n_i) gives α = −0.25 in the printed convention. The path (8)–(9) itself
  // is the same in both conventions if α_i, α_g are also taken from the
  // printed (8) (both α's change sign), so only the meaning of α differs.
  const CItem item = bottom_item();
  const CEdge e1 = cedge(item.face, item.first, -0.05);
  const CEdge e2 = cedge(item.face, item.second, -0.05);
  REQUIRE(e1.status == CStatus::ok);
  REQUIRE(e2.status == CStatus::ok);
  const Vec2 w = e2.point - e1.point;
  const Vec2 printed = e1.point + 0.25 * (e1.point - e2.point);
  CHECK(printed.x == Approx(0.393905104433439).epsilon(1e-12));
  const Vec2 v1 = place({printed.x, printed.y, -0.05}, {5.0, 0.0});
  CHECK(v1.x == Approx(5.387656406408271).epsilon(1e-12));
  CHECK(v1.x > 5.2);  // inside B's right wall
  CHECK(v1.y > -20.0);
  CHECK(v1.y < 0.0);
  // The same configuration by SPEC's (8): α = 0.25 is n_i, on the C-item.
  const CAlpha a = citem_alpha(item, kNi, kTol);
  REQUIRE(a.status == CStatus::ok);
  CHECK(std::fabs(a.alpha.value - 0.25) < 1e-14);
  const double alpha_printed = dot(kNi.position() - e1.point, e1.point - e2.point) / dot(w, w);
  CHECK(alpha_printed == Approx(-0.25).epsilon(1e-12));
}

TEST_CASE("erratum (9): α_i must come from n_i and α_g from n_g", "[carc][errata]") {
  // The printed text: "α_i and α_g are determined from (8) for c = n_g,
  // φ = φ_g and c = n_i, φ = φ_i, respectively". Then α(φ_i) = α_i = α(n_g)
  // = 0.75 and the arc starts at e₁ + 0.75(e₂ − e₁) at φ_i:
  //   (−0.356720521199642, −14.750104153646608),
  // 0.375312812816541 away from n_i = (0.018592291616898, −14.750104153646609);
  // it ends 0.60 away from n_g likewise. With α_i from n_i (SPEC), c(φ_i) = n_i.
  const CItem item = bottom_item();
  const CArcResult right = carc(item, kNi, kNg, kTol);
  REQUIRE(right.status == CStatus::ok);
  CArc swapped = right.arc;
  std::swap(swapped.alpha_start, swapped.alpha_goal);  // the printed assignment
  const CArcPoint start_printed = carc_point_at_phi(swapped, kNi.phi);
  REQUIRE(start_printed.status == CStatus::ok);
  CHECK(start_printed.c.x == Approx(-0.356720521199642).epsilon(1e-12));
  CHECK(std::hypot(start_printed.c.x - kNi.x, start_printed.c.y - kNi.y) ==
        Approx(0.375312812816541).epsilon(1e-12));
  const CArcPoint start = carc_point_at_phi(right.arc, kNi.phi);
  CHECK(std::hypot(start.c.x - kNi.x, start.c.y - kNi.y) <= start.err_xy * 1.5 + 1e-15);
}

TEST_CASE("(9) at φ_g = φ_i: a translation, α linear in the path parameter", "[carc]") {
  // The printed (9) divides by φ_g − φ_i = 0 here; SPEC: a translation at
  // fixed φ with α(s) = α_i + s(α_g − α_i). From α = 0.25 to 0.75 at
  // φ = −0.05: c(s) = e₁ + (0.25 + 0.5 s)(e₂ − e₁), and v_t = (−1, 0, 0)
  // (e₂ − e₁ points along −x, α increases).
  const CItem item = bottom_item();
  const double y = -14.750104153646608;
  const Config ni{kNi.x, y, -0.05};
  const double x75 = kE1xAt005 + 0.75 * (kE2xAt005 - kE1xAt005);
  const Config ng{x75, y, -0.05};
  const CArcResult r = carc(item, ni, ng, kTol);
  REQUIRE(r.status == CStatus::ok);
  CHECK(r.arc.translation);
  CHECK(carc_point_at_phi(r.arc, -0.05).status == CStatus::invalid_input);
  for (double s : {0.0, 0.5, 1.0}) {
    const CArcPoint p = carc_point(r.arc, s);
    REQUIRE(p.status == CStatus::ok);
    CHECK(p.c.phi == -0.05);
    CHECK(p.err_phi == 0.0);
    const double expect = kE1xAt005 + (0.25 + 0.5 * s) * (kE2xAt005 - kE1xAt005);
    CHECK(std::fabs(p.c.x - expect) <= p.err_xy + 1e-15);
  }
  const Tangent t = carc_tangent(r.arc, ni, peg_length());
  REQUIRE(t.status == CStatus::ok);
  CHECK(std::fabs(t.x + 1.0) <= t.err_xy);
  CHECK(std::fabs(t.y) <= t.err_xy);
  CHECK(t.phi == 0.0);
  // Backwards: the tangent turns round.
  const CArcResult back = carc(item, ng, ni, kTol);
  CHECK(carc_tangent(back.arc, ng, peg_length()).x == Approx(1.0));
  // A zero-length arc has no direction.
  CHECK(carc_tangent(carc(item, ni, ni, kTol).arc, ni, peg_length()).status == CStatus::degenerate);
}

TEST_CASE("v_t: the unit tangent points from n_i to n_g, normalized in (x, y, L·φ)", "[carc]") {
  // L = max |vertex of A| = |(5, 40)| = 40.311288741492748. From the closed
  // forms (mpmath): dc/dφ at φ_i = −0.05 is (16.0200…, −4.9938…), so
  //   v_t = −(dc/dφ, 1)/|(dc/dφ, L)| = (−0.366887906091718, 0.114366784730142,
  //         −0.022901978455538):
  // φ decreases (towards φ_g = −0.08), x decreases (towards e₂), y rises.
  const double length = peg_length();
  CHECK(length == Approx(40.311288741492748));
  const CArcResult r = carc(bottom_item(), kNi, kNg, kTol);
  REQUIRE(r.status == CStatus::ok);
  const Tangent t = carc_tangent(r.arc, kNi, length);
  REQUIRE(t.status == CStatus::ok);
  CHECK(t.length == length);
  CHECK(std::fabs(t.x - (-0.366887906091718394799)) <= t.err_xy + 1e-15);
  CHECK(std::fabs(t.y - 0.114366784730141944502) <= t.err_xy + 1e-15);
  CHECK(std::fabs(t.phi - (-0.0229019784555379043748)) <= t.err_phi + 1e-16);
  CHECK(t.x * t.x + t.y * t.y + length * length * t.phi * t.phi == Approx(1.0).epsilon(1e-14));
  // The Task overload uses the same L.
  const Tangent tt = carc_tangent(r.arc, kNi, default_task());
  CHECK(tt.x == t.x);
  CHECK(tt.phi == t.phi);
  // Half way (φ = −0.065): (−0.500457132733025, 0.106346205174772, −0.021314251540537).
  const Tangent tm = carc_tangent(r.arc, {0.0, 0.0, -0.065}, length);
  CHECK(std::fabs(tm.x - (-0.500457132733025082982)) <= tm.err_xy + 1e-15);
  CHECK(std::fabs(tm.phi - (-0.0213142515405366856937)) <= tm.err_phi + 1e-16);
  // The tangent is the direction of the arc: a central difference agrees.
  const double h = 1e-6;
  const CArcPoint a = carc_point_at_phi(r.arc, -0.05 - h), b = carc_point_at_phi(r.arc, -0.05 + h);
  const double dx = (a.c.x - b.c.x), dy = (a.c.y - b.c.y), dphi = -2 * h;
  const double n = std::sqrt(dx * dx + dy * dy + length * length * dphi * dphi);
  CHECK(t.x == Approx(dx / n).epsilon(1e-6));
  CHECK(t.y == Approx(dy / n).epsilon(1e-6));
  CHECK(t.phi == Approx(dphi / n).epsilon(1e-6));
  // Reversed arc, reversed tangent.
  const Tangent back = carc_tangent(carc(bottom_item(), kNg, kNi, kTol).arc, kNi, length);
  CHECK(back.x == Approx(-t.x).epsilon(1e-12));
  CHECK(back.phi == Approx(-t.phi).epsilon(1e-12));
}

TEST_CASE("citem_alpha: typed failures", "[carc][degenerate][invalid]") {
  const CItem item = bottom_item();
  // 0.1 above the C-face: off_face for a tolerance of 1e-6, ok for 1.
  const Config above{kNi.x, kNi.y + 0.1, kNi.phi};
  CHECK(citem_alpha(item, above, 1e-6).status == CStatus::off_face);
  const CAlpha loose = citem_alpha(item, above, 1.0);
  CHECK(loose.status == CStatus::ok);
  CHECK(std::fabs(loose.residual.value - 0.1) <= loose.residual.err + 1e-15);
  CHECK(citem_alpha(item, above, kInfinity).status == CStatus::ok);
  // A tolerance equal to the residual cannot be decided either way.
  CHECK(citem_alpha(item, above, std::fabs(loose.residual.value)).status == CStatus::uncertain);
  // e₁ = e₂: the same neighbour twice.
  CHECK(citem_alpha({item.face, item.first, item.first}, kNi, kTol).status == CStatus::degenerate);
  // A neighbour parallel to the face: the other corner v0 on the same bottom.
  CHECK(citem_alpha({item.face, peg(ContactType::B, 0, 4), item.second}, kNi, kTol).status ==
        CStatus::parallel);
  // At φ = 0 the C-item collapses: the right wall (e₁) and the peg's right
  // side against w3 (e₂) both put v1 on w4, e₁ = e₂ = (0.2, −15) — a critical
  // orientation. The float path cannot certify that equality: uncertain.
  CHECK(citem_alpha(item, {0.2, -15.0, 0.0}, kTol).status == CStatus::uncertain);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(citem_alpha(item, {nan, 0.0, 0.0}, kTol).status == CStatus::invalid_input);
  CHECK(citem_alpha(item, kNi, -1.0).status == CStatus::invalid_input);
  CHECK(citem_alpha(item, kNi, nan).status == CStatus::invalid_input);
  CHECK(carc(item, kNi, {nan, 0.0, 0.0}, kTol).status == CStatus::invalid_input);
  // v_t inputs.
  const CArc arc = carc(item, kNi, kNg, kTol).arc;
  CHECK(carc_tangent(arc, kNi, 0.0).status == CStatus::invalid_input);
  CHECK(carc_tangent(arc, kNi, -1.0).status == CStatus::invalid_input);
  CHECK(carc_tangent(arc, kNi, nan).status == CStatus::invalid_input);
  CHECK(carc_tangent(arc, {0.0, nan, 0.0}, 1.0).status == CStatus::invalid_input);
  CHECK(carc_point(arc, nan).status == CStatus::invalid_input);
  CHECK(carc_point_at_phi(arc, kInfinity).status == CStatus::invalid_input);
  Polygon empty;
  CHECK(characteristic_length(empty) == 0.0);
}

TEST_CASE("carc bound: α, points and v_t are within their bounds of long double",
          "[carc][bounds]") {
  rc::prop("every ok C-arc quantity is within its bound of the long double reference", [] {
    CItem item{*gen_geometry(), *gen_geometry(), *gen_geometry()};
    // A third of the cases have e₁ ≈ e₂: the second neighbour a slightly
    // turned and shifted copy of the first.
    if (*rc::gen::inRange(0, 3) == 0) {
      item.second = item.first;
      item.second.edge_normal =
          turned(item.first.edge_normal, std::ldexp(*gen_unit(), -*rc::gen::inRange(5, 50)));
      item.second.edge_d += std::ldexp(*gen_unit(), -*rc::gen::inRange(5, 50));
      RC_PRE(is_valid(item.second));
    }
    const double phi_i = *gen_angle();
    const double phi_g = *rc::gen::arbitrary<bool>() ? phi_i : phi_i + 0.5 * *gen_unit();
    auto config_at = [&item](double phi, ld alpha) {
      const LVec p = ref_item_point(item, phi, alpha);
      return Config{static_cast<double>(p.x), static_cast<double>(p.y), phi};
    };
    const Config ni = config_at(phi_i, 2.0L * *gen_unit());
    const Config ng = config_at(phi_g, 2.0L * *gen_unit());
    RC_PRE(std::isfinite(ni.x) && std::isfinite(ni.y) && std::isfinite(ng.x) &&
           std::isfinite(ng.y));
    const CArcResult r = carc(item, ni, ng, kInfinity);
    RC_TAG(std::string(to_string(r.status)));
    RC_ASSERT(r.status != CStatus::invalid_input);
    RC_ASSERT(r.status != CStatus::off_face);
    if (r.status != CStatus::ok) return;
    const ld ai = ref_alpha(item, ni), ag = ref_alpha(item, ng);
    RC_ASSERT(within(r.arc.alpha_start.value, ai, r.arc.alpha_start.err));
    RC_ASSERT(within(r.arc.alpha_goal.value, ag, r.arc.alpha_goal.err));

    const double s = *rc::gen::element(0.0, 1.0, 0.5, 0.25 * *gen_unit() + 0.5);
    const CArcPoint p = carc_point(r.arc, s);
    RC_ASSERT(p.status != CStatus::invalid_input);
    if (p.status == CStatus::ok) {
      ld alpha;
      if (r.arc.translation) {
        RC_ASSERT(p.c.phi == phi_i);
        alpha = ai + s * (ag - ai);
      } else {
        const ld phi_real = phi_i + s * (static_cast<ld>(phi_g) - phi_i);
        RC_ASSERT(within(p.c.phi, phi_real, p.err_phi));
        alpha =
            ai + (ag - ai) * (p.c.phi - static_cast<ld>(phi_i)) / (static_cast<ld>(phi_g) - phi_i);
      }
      const LVec q = ref_item_point(item, p.c.phi, alpha);
      RC_ASSERT(within(p.c.x, q.x, p.err_xy));
      RC_ASSERT(within(p.c.y, q.y, p.err_xy));
    }

    const double length = std::ldexp(1.0, *rc::gen::inRange(-5, 10));
    const Config current{ni.x, ni.y, phi_i + (phi_g - phi_i) * 0.5 * (1.0 + *gen_unit())};
    const Tangent t = carc_tangent(r.arc, current, length);
    RC_ASSERT(t.status != CStatus::invalid_input);
    if (t.status == CStatus::ok) {
      const RefTangent rt = ref_tangent(item, ni, ng, current, length);
      RC_ASSERT(within(t.x, rt.x, t.err_xy));
      RC_ASSERT(within(t.y, rt.y, t.err_xy));
      RC_ASSERT(within(t.phi, rt.phi, t.err_phi));
    }
  });
}

TEST_CASE("modified C-arc (31)–(34): nominal n_i, n_g projected onto the estimated C-item",
          "[carc][modified]") {
  // Suppose the estimator found the hole's bottom 0.03 lower (d_We = −15.03,
  // β_e = 0) and the right wall 0.02 further left (the wall's d_We = −5.18,
  // x = 5.18), the rest nominal. The modified C-item is the same code on the
  // estimated geometries: the C-face y = −15.03 − 5 sin φ, e₁ moved by
  // (−0.02, −0.03). The nominal n_i, n_g are 0.03 off the modified C-face,
  // so a tight face tolerance rejects them (off_face) and the modified arc
  // projects them (tolerance ∞). Every point of the modified arc lies on the
  // modified C-face, and v_t follows the modified arc.
  CItem modified = bottom_item();
  modified.face.edge_d = -15.03;
  modified.first.edge_d = -5.18;
  CHECK(carc(modified, kNi, kNg, kTol).status == CStatus::off_face);
  const CArcResult r = carc(modified, kNi, kNg, kInfinity);
  REQUIRE(r.status == CStatus::ok);
  for (double s : {0.0, 0.5, 1.0}) {
    const CArcPoint p = carc_point(r.arc, s);
    REQUIRE(p.status == CStatus::ok);
    const Bounded res = cface_residual(cface(modified.face, p.c.phi), p.c);
    CHECK(std::fabs(res.value) <= res.err + 1.5 * p.err_xy);
    const Bounded nominal_res = cface_residual(cface(bottom_item().face, p.c.phi), p.c);
    CHECK(nominal_res.value == Approx(-0.03).margin(1e-12));
  }
  // The modified arc starts 0.03 below the nominal n_i.
  const CArcPoint p0 = carc_point(r.arc, 0.0);
  CHECK(p0.c.y - kNi.y == Approx(-0.03).margin(1e-12));
  const Tangent t = carc_tangent(r.arc, p0.c, peg_length());
  const Tangent nominal = carc_tangent(carc(bottom_item(), kNi, kNg, kTol).arc, kNi, peg_length());
  REQUIRE(t.status == CStatus::ok);
  CHECK(t.phi < 0.0);
  CHECK(std::fabs(t.x - nominal.x) > 1e-6);  // the estimate changes v_t
}
