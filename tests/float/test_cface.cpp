// C-faces (1)–(6) and the modified C-faces (31)–(33): hand-worked cases on
// the default peg-in-hole, the printed formulas against the definition, the
// error bounds against a long double reference, and invalid inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <rapidcheck/catch.h>

#include "gur/fast/cspace.hpp"
#include "gur/fast/task.hpp"
#include "test_cspace_ref.hpp"

using namespace gur::fast;
using namespace cspace_test;

namespace {

// The default task (a 10 × 40 peg, a 10.4 wide, 15 deep hole), see
// float/src/default_task.cpp. Features used below:
//   A (in {T}): v0 = (−5, 0), v1 = (5, 0); edge e0 = v0→v1, the peg's bottom,
//     outward normal (0, −1), d_T = 0; e1 = v1→v2, the right side, normal
//     (1, 0), d_T = 5; e3 = v3→v0, the left side, normal (−1, 0), d_T = 5.
//   B (in {W}): w3 = (5.2, 0), w4 = (5.2, −15), w5 = (−5.2, −15),
//     w6 = (−5.2, 0); edge E3 = w3→w4, the hole's right wall, normal (−1, 0),
//     d_W = −5.2; E4 = w4→w5, the hole's bottom, normal (0, 1), d_W = −15.
ContactGeometry peg(ContactType type, std::uint32_t vertex, std::uint32_t edge) {
  const Task t = default_task();
  return contact_geometry(contact_features(t, {type, vertex, edge, 0}));
}

// The double 0.1 and its sine and cosine (from mpmath at 30 digits, the
// double 0.1 = 0.1000000000000000055511151231257827).
constexpr double kSin01 = 0.0998334166468281578301968678586;
constexpr double kCos01 = 0.995004165278025765541375198862;

}  // namespace

TEST_CASE("cface (6), type-B: the peg's corner v1 on the hole's bottom, φ = 0 and 0.1", "[cface]") {
  // Vertex p = v1 = (5, 0) in {T}; edge E4: n_W = (0, 1), d_W = −15.
  // The vertex placed at (x, y, φ) is (x + 5 cos φ, y + 5 sin φ); it is on
  // y = −15 iff y = −15 − 5 sin φ. So ψ_W = π/2 and d_f(φ) = −15 − 5 sin φ,
  // which is (6): h cos(ψ_W + π − γ − φ) + d_W = 5 cos(3π/2 − φ) − 15 with
  // h = 5, γ = 0. dd_f/dφ = −5 cos φ; dψ_W/dφ = 0.
  const ContactGeometry g = peg(ContactType::B, 1, 4);
  const CFace f0 = cface(g, 0.0);
  REQUIRE(f0.status == CStatus::ok);
  CHECK(f0.normal == Vec2{0.0, 1.0});
  CHECK(f0.normal_err == 0.0);
  CHECK(f0.d.value == -15.0);
  CHECK(f0.dd_dphi.value == -5.0);
  CHECK(f0.dpsi_dphi.value == 0.0);
  CHECK(f0.dpsi_dphi.err == 0.0);
  CHECK(std::fabs(f0.psi.value - M_PI / 2) <= f0.psi.err);

  const CFace f1 = cface(g, 0.1);
  REQUIRE(f1.status == CStatus::ok);
  CHECK(std::fabs(f1.d.value - (-15.4991670832341407891509843393)) <= f1.d.err);
  CHECK(std::fabs(f1.dd_dphi.value - (-5.0 * kCos01)) <= f1.dd_dphi.err + 1e-15);
  // The bound is of order 10u·P + 2u·|d| = 10u·5 + 2u·15, a few 1e-15.
  CHECK(f1.d.err < 1e-14);
  CHECK(f1.d.err > 0.0);

  // v0 = (−5, 0): d_f = −15 + 5 sin φ.
  const CFace f2 = cface(peg(ContactType::B, 0, 4), 0.1);
  CHECK(std::fabs(f2.d.value - (-14.5008329167658592108490156607)) <= f2.d.err);
}

TEST_CASE("cface (2), (5), type-A: the peg's bottom edge on the hole's corner w4, φ = 0 and 0.1",
          "[cface]") {
  // Edge e0 of A: n_T = (0, −1) (ψ_T = −π/2), d_T = 0; vertex w4 = (5.2, −15)
  // of B. (2): ψ_W = ψ_T + φ + π = π/2 + φ, n_W = −R(φ)n_T = (−sin φ, cos φ).
  // (5): d_f = n_W·w4 + d_T = −5.2 sin φ − 15 cos φ.
  //   φ = 0:   n_W = (0, 1) exactly, d_f = −15: the peg's reference point
  //            (the middle of its bottom) at the height of the corner.
  //   φ = 0.1: d_f = −0.519133767 − 14.925062479 = −15.444196245733893;
  //            dd_f/dφ = n_W × w4 = 15 sin φ − 5.2 cos φ = −3.676520409743312.
  const ContactGeometry g = peg(ContactType::A, 4, 0);
  const CFace f0 = cface(g, 0.0);
  REQUIRE(f0.status == CStatus::ok);
  CHECK(f0.normal.x == 0.0);
  CHECK(f0.normal.y == 1.0);
  CHECK(f0.normal_err == 0.0);  // (c, s) = (1, 0) exactly at φ = 0
  CHECK(f0.d.value == -15.0);
  CHECK(f0.dpsi_dphi.value == 1.0);

  const CFace f1 = cface(g, 0.1);
  REQUIRE(f1.status == CStatus::ok);
  CHECK(std::fabs(f1.normal.x - (-kSin01)) <= f1.normal_err);
  CHECK(std::fabs(f1.normal.y - kCos01) <= f1.normal_err);
  CHECK(std::fabs(f1.psi.value - 1.67079632679489662478243681477) <= f1.psi.err);
  CHECK(std::fabs(f1.d.value - (-15.4441962457338929215716289419)) <= f1.d.err);
  CHECK(std::fabs(f1.dd_dphi.value - (-3.67652040974331179011044343854)) <= f1.dd_dphi.err);
}

TEST_CASE("(5) and (6) agree with the definition: the placed vertex lies on the edge line",
          "[cface][errata]") {
  // The printed formulas, evaluated literally in long double with angles
  // (ψ_T, ψ_W, h, γ), give a line; a point c on that line places the vertex
  // on the edge's supporting line (to long double rounding), and the float
  // C-face agrees with the printed d_f within its bound. So (1)–(6) are
  // right as printed (with ψ_T the outward normal of A's edge, SPEC §2).
  rc::prop("printed (5)/(6) lines place the vertex on the edge line", [] {
    const ContactGeometry g = *gen_geometry();
    const double phi = *gen_angle();
    const ld psi_e = std::atan2(static_cast<ld>(g.edge_normal.y), static_cast<ld>(g.edge_normal.x));
    const ld xv = g.vertex.x, yv = g.vertex.y;
    ld psi_w, d_f;
    if (g.type == ContactType::A) {
      psi_w = psi_e + phi + kPiL;                                    // (2)
      d_f = xv * std::cos(psi_w) + yv * std::sin(psi_w) + g.edge_d;  // (5)
    } else {
      psi_w = psi_e;
      const ld h = std::hypot(xv, yv), gamma = std::atan2(yv, xv);
      d_f = h * std::cos(psi_w + kPiL - gamma - phi) + g.edge_d;  // (6)
    }
    // A point of line (1): c = d_f·n + t·Jn for any t.
    const ld t = *gen_coord();
    const LVec n{std::cos(psi_w), std::sin(psi_w)};
    const LVec c{d_f * n.x - t * n.y, d_f * n.y + t * n.x};
    // Place the vertex and measure its distance to the edge line.
    ld dist;
    const LVec m = lvec(g.edge_normal);
    if (g.type == ContactType::B) {
      const LVec q = rot(phi, lvec(g.vertex));
      dist = dotl(m, {c.x + q.x, c.y + q.y}) - g.edge_d;
    } else {
      const LVec in_t = rot(-static_cast<ld>(phi), {xv - c.x, yv - c.y});
      dist = dotl(m, in_t) - g.edge_d;
    }
    const ld scale = 1.0L + std::fabs(d_f) + std::fabs(t) + std::fabs(xv) + std::fabs(yv) +
                     std::fabs(static_cast<ld>(g.edge_d));
    RC_ASSERT(std::fabs(dist) <= 1e-15L * scale);
    // The float C-face is the same line.
    const CFace f = cface(g, phi);
    RC_ASSERT(f.status == CStatus::ok);
    RC_ASSERT(std::fabs(static_cast<ld>(f.d.value) - d_f) <= f.d.err + 1e-16L * scale);
    RC_ASSERT(angle_distance(f.psi.value, psi_w) <= f.psi.err + 1e-16L);
  });
}

TEST_CASE("cface: dψ_W/dφ and dd_f/dφ are the derivatives of ψ_W and d_f", "[cface]") {
  // Central differences with step 1e-5 have error ~h²/6·|d'''| ≈ 1e-10·P.
  for (const ContactGeometry& g : {peg(ContactType::B, 1, 4), peg(ContactType::A, 4, 0),
                                   peg(ContactType::A, 6, 3), peg(ContactType::B, 2, 3)}) {
    for (double phi : {0.0, 0.1, -0.3, 2.0}) {
      const double h = 1e-5;
      const CFace f = cface(g, phi), fp = cface(g, phi + h), fm = cface(g, phi - h);
      const double fd = (fp.d.value - fm.d.value) / (2 * h);
      CHECK(std::fabs(f.dd_dphi.value - fd) < 1e-8);
      double dpsi = fp.psi.value - fm.psi.value;
      if (dpsi > M_PI) dpsi -= 2 * M_PI;
      if (dpsi < -M_PI) dpsi += 2 * M_PI;
      CHECK(std::fabs(f.dpsi_dphi.value - dpsi / (2 * h)) < 1e-9);
    }
  }
}

TEST_CASE("cface bound: |float − long double| ≤ bound for the normal, ψ_W, d_f and dd_f/dφ",
          "[cface][bounds]") {
  rc::prop("every C-face component is within its bound of the long double reference", [] {
    const ContactGeometry g = *gen_geometry();
    const double phi = *gen_angle();
    const CFace f = cface(g, phi);
    RC_ASSERT(f.status == CStatus::ok);
    const RefFace r = ref_face(g, phi);
    RC_ASSERT(within(f.normal.x, r.n.x, f.normal_err));
    RC_ASSERT(within(f.normal.y, r.n.y, f.normal_err));
    RC_ASSERT(within(f.d.value, r.d, f.d.err));
    RC_ASSERT(within(f.dd_dphi.value, r.dd, f.dd_dphi.err));
    RC_ASSERT(f.dpsi_dphi.value == static_cast<double>(r.dpsi));
    RC_ASSERT(angle_distance(f.psi.value, std::atan2(r.n.y, r.n.x)) <= f.psi.err * kRefSlack);
  });
}

TEST_CASE("cface bound with input errors: the bound covers every geometry within them",
          "[cface][bounds]") {
  rc::prop("cface(given, φ, e) is within its bound of the true geometry's C-face", [] {
    const ContactGeometry truth = *gen_geometry();
    const double phi = *gen_angle();
    // Perturb every double by at most e (log-uniform sizes), keep the normal
    // unit within the accepted tolerance.
    const double ev = std::ldexp(1.0, -*rc::gen::inRange(10, 50));
    const double en = std::ldexp(1.0, -*rc::gen::inRange(44, 60));
    const double ed = std::ldexp(1.0, -*rc::gen::inRange(10, 50));
    ContactGeometry given = truth;
    given.vertex.x += ev * *gen_unit();
    given.vertex.y += ev * *gen_unit();
    given.edge_normal.x += en * *gen_unit();
    given.edge_normal.y += en * *gen_unit();
    given.edge_d += ed * *gen_unit();
    // The rounding of the perturbed sums adds at most u·|value| to each
    // perturbation: fold it into the declared error.
    const double u = kUnitRoundoff;
    const GeometryError e{ev + 2 * u * (std::fabs(given.vertex.x) + std::fabs(given.vertex.y)),
                          en + 2 * u, ed + 2 * u * std::fabs(given.edge_d)};
    RC_PRE(is_valid(given));
    const CFace f = cface(given, phi, e);
    RC_ASSERT(f.status == CStatus::ok);
    const RefFace r = ref_face(truth, phi);
    RC_ASSERT(within(f.normal.x, r.n.x, f.normal_err));
    RC_ASSERT(within(f.normal.y, r.n.y, f.normal_err));
    RC_ASSERT(within(f.d.value, r.d, f.d.err));
    RC_ASSERT(within(f.dd_dphi.value, r.dd, f.dd_dphi.err));
    RC_ASSERT(angle_distance(f.psi.value, std::atan2(r.n.y, r.n.x)) <= f.psi.err * kRefSlack);
  });
}

TEST_CASE("cface bound: near the thresholds (tiny φ, φ = kπ/2, huge and tiny scales)",
          "[cface][bounds]") {
  // Deterministic sweep of the awkward corners the generators reach only
  // sometimes: every vertex scale 2^k, k ∈ [−60, 60] step 10, both types,
  // angles at and next to 0 and π/2, and a subnormal φ.
  const double angles[] = {0.0,
                           std::numeric_limits<double>::denorm_min(),
                           0x1p-501,
                           0x1p-499,
                           1e-300,
                           M_PI / 2,
                           std::nextafter(M_PI / 2, 0.0),
                           M_PI,
                           -M_PI,
                           1e15};
  for (ContactType type : {ContactType::A, ContactType::B}) {
    for (int k = -60; k <= 60; k += 10) {
      const double sc = std::ldexp(1.0, k);
      const ContactGeometry g{type, {3.0 * sc, -7.0 * sc}, {0.6, 0.8}, 5.0 * sc};
      for (double phi : angles) {
        const CFace f = cface(g, phi);
        REQUIRE(f.status == CStatus::ok);
        const RefFace r = ref_face(g, phi);
        CHECK(within(f.normal.x, r.n.x, f.normal_err));
        CHECK(within(f.normal.y, r.n.y, f.normal_err));
        CHECK(within(f.d.value, r.d, f.d.err));
        CHECK(within(f.dd_dphi.value, r.dd, f.dd_dphi.err));
      }
    }
  }
}

TEST_CASE("contact_geometry_error: the nominal line is within its bound of the exact line",
          "[cface][bounds]") {
  rc::prop("edge_feature's normal and d are within contact_geometry_error of the exact ones", [] {
    // A triangle with integer-and-tenths coordinates, as in task files.
    Polygon poly;
    const Vec2 a{*gen_coord(), *gen_coord()};
    Vec2 b{*gen_coord(), *gen_coord()};
    RC_PRE(!(a == b));
    poly.vertices = {a, b, {a.x - (b.y - a.y), a.y + (b.x - a.x)}};
    poly.eps = {0.1, 0.1, 0.1};
    poly.eps_t = {0.0, 0.0, 0.0};
    ContactFeatures f;
    f.type = ContactType::B;
    f.vertex = vertex_feature(poly, 2);
    f.edge = edge_feature(poly, 0);
    const ContactGeometry g = contact_geometry(f);
    const GeometryError e = contact_geometry_error(f);
    // Exact unit outward normal of b − a and its distance, in long double.
    const ld vx = static_cast<ld>(b.x) - a.x, vy = static_cast<ld>(b.y) - a.y;
    const ld len = std::hypot(vx, vy);
    const LVec n{vy / len, -vx / len};
    RC_ASSERT(within(g.edge_normal.x, n.x, e.normal));
    RC_ASSERT(within(g.edge_normal.y, n.y, e.normal));
    RC_ASSERT(within(g.edge_d, dotl(lvec(a), n), e.d));
    RC_ASSERT(e.vertex == 0.0);
    RC_ASSERT(is_valid(g));
  });
}

TEST_CASE("contact_geometry from an angle: normal (cos ψ, sin ψ) within its bound", "[cface]") {
  rc::prop("the normal from ψ is within contact_geometry_error_from_angle", [] {
    const double psi = *gen_angle();
    const ContactGeometry g = contact_geometry(ContactType::A, {1.0, 2.0}, psi, 3.0);
    const GeometryError e = contact_geometry_error_from_angle();
    RC_ASSERT(within(g.edge_normal.x, std::cos(static_cast<ld>(psi)), e.normal));
    RC_ASSERT(within(g.edge_normal.y, std::sin(static_cast<ld>(psi)), e.normal));
    RC_ASSERT(is_valid(g));
  });
}

TEST_CASE("cface: invalid inputs give invalid_input, and an ok face never holds a NaN",
          "[cface][invalid]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const ContactGeometry good = peg(ContactType::B, 1, 4);
  CHECK(cface(good, nan).status == CStatus::invalid_input);
  CHECK(cface(good, inf).status == CStatus::invalid_input);
  ContactGeometry g = good;
  g.vertex.x = nan;
  CHECK(cface(g, 0.0).status == CStatus::invalid_input);
  g = good;
  g.edge_d = -inf;
  CHECK(cface(g, 0.0).status == CStatus::invalid_input);
  g = good;
  g.edge_normal = {0.0, 2.0};  // not unit
  CHECK(cface(g, 0.0).status == CStatus::invalid_input);
  g.edge_normal = {0.0, 0.0};
  CHECK(cface(g, 0.0).status == CStatus::invalid_input);
  g = good;
  g.vertex.y = 0x1p501;  // beyond kMaxMagnitude
  CHECK(cface(g, 0.0).status == CStatus::invalid_input);
  g = good;
  g.type = static_cast<ContactType>(7);
  CHECK(cface(g, 0.0).status == CStatus::invalid_input);
  CHECK(cface(good, 0.0, {-1.0, 0.0, 0.0}).status == CStatus::invalid_input);
  CHECK(cface(good, 0.0, {0.0, nan, 0.0}).status == CStatus::invalid_input);
  CHECK(cface(good, 0.0, {0.0, 0.0, inf}).status == CStatus::invalid_input);
  CHECK(to_string(CStatus::invalid_input) == "invalid_input");

  rc::prop("an ok C-face has finite fields whatever the inputs", [] {
    const auto any = rc::gen::oneOf(
        gen_coord(), rc::gen::arbitrary<double>(),
        rc::gen::element(std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity(), 0x1p600, -0x1p1000));
    ContactGeometry g{*rc::gen::element(ContactType::A, ContactType::B),
                      {*any, *any},
                      *rc::gen::oneOf(gen_normal(), rc::gen::just(Vec2{*any, *any})),
                      *any};
    const CFace f = cface(g, *rc::gen::oneOf(gen_angle(), any));
    if (f.status == CStatus::ok) {
      RC_ASSERT(std::isfinite(f.normal.x) && std::isfinite(f.normal.y));
      RC_ASSERT(std::isfinite(f.normal_err) && std::isfinite(f.psi.value));
      RC_ASSERT(std::isfinite(f.psi.err) && std::isfinite(f.d.value) && std::isfinite(f.d.err));
      RC_ASSERT(std::isfinite(f.dd_dphi.value) && std::isfinite(f.dd_dphi.err));
    } else {
      RC_ASSERT(f.status == CStatus::invalid_input);
    }
  });
}

TEST_CASE("cface_residual: signed distance from the C-face, positive on the free side", "[cface]") {
  // Type-B v1/E4 at φ = 0: the line y = −15 with normal (0, 1). At (0, −14)
  // the peg's corner is 1 above the hole's bottom: residual +1 (free side);
  // at (0, −15.5) it is 0.5 inside: residual −0.5.
  const CFace f = cface(peg(ContactType::B, 1, 4), 0.0);
  const Bounded above = cface_residual(f, {0.0, -14.0, 0.0});
  CHECK(std::fabs(above.value - 1.0) <= above.err);
  const Bounded below = cface_residual(f, {0.0, -15.5, 0.0});
  CHECK(std::fabs(below.value + 0.5) <= below.err);
  CHECK(cface_residual(cface(peg(ContactType::B, 1, 4), NAN), {0, 0, 0}).err == kInfinity);
}

// --- (31)–(33): modified C-faces ------------------------------------------

namespace {

// An estimated geometry of a contact observed at c_o: a vertex and an edge
// normal drawn at random, and d_e chosen so that the vertex, placed by c_o,
// lies on the edge line (this is what (29)/(30) construct). d_e is computed
// in long double and rounded once: |d_e − exact| ≤ u|d_e| + (long double
// error), declared as the geometry's d error.
struct Observed {
  ContactGeometry g;
  GeometryError err;
};

Observed observed_geometry(ContactType type, Vec2 vertex, double psi_e, const Config& co) {
  Observed o;
  o.g = contact_geometry(type, vertex, psi_e, 0.0);
  const LVec m = lvec(o.g.edge_normal);
  ld d;
  if (type == ContactType::B) {
    // (29): the estimated vertex placed in {W} at c_o, on the estimated edge.
    const LVec q = rot(co.phi, lvec(vertex));
    d = dotl(m, {co.x + q.x, co.y + q.y});
  } else {
    // (30) in {T}: B's estimated vertex seen from {T} at c_o.
    const LVec q = rot(-static_cast<ld>(co.phi),
                       {vertex.x - static_cast<ld>(co.x), vertex.y - static_cast<ld>(co.y)});
    d = dotl(m, q);
  }
  o.g.edge_d = static_cast<double>(d);
  const double mag = std::fabs(vertex.x) + std::fabs(vertex.y) + std::fabs(co.x) + std::fabs(co.y);
  o.err.d = kUnitRoundoff * std::fabs(o.g.edge_d) + 0x1p-60 * mag + 0x1p-1070;
  return o;
}

}  // namespace

TEST_CASE("(31)–(33): the modified C-face of an observed contact passes through c_o",
          "[cface][modified]") {
  rc::prop("the modified C-face's residual at c_o is within its bound of zero", [] {
    const ContactType type = *rc::gen::element(ContactType::A, ContactType::B);
    const Vec2 vertex{*gen_coord(), *gen_coord()};
    const double psi_e = *gen_angle();
    const Config co{*gen_coord(), *gen_coord(), *gen_angle()};
    const Observed o = observed_geometry(type, vertex, psi_e, co);
    const CFace f = cface(o.g, co.phi, o.err);
    RC_ASSERT(f.status == CStatus::ok);
    const Bounded res = cface_residual(f, co);
    RC_ASSERT(std::fabs(res.value) <= res.err);
  });
}

TEST_CASE("(32) needs d_Te in {T}: the printed (30) with {W} coordinates misses c_o",
          "[cface][modified][errata]") {
  // Type-A, the peg's bottom edge e0 against the hole's corner w4 = (5.2, −15),
  // observed at c_o = (0.2, −15, 0) (β_e = 0, vertex estimate = nominal).
  // In {T} the corner is at R(−0)(w4 − (0.2, −15)) = (5, 0), on the edge
  // y_T = 0: d_Te = (5, 0)·(0, −1) = 0, and (32) gives
  // d_fe = (5.2, −15)·(0, 1) + 0 = −15: the line y = −15 through c_o.
  // The printed (30) evaluates x_ve cos(ψ_T + β_e) + y_ve sin(ψ_T + β_e) with the
  // vertex's {W} coordinates: (5.2, −15)·(0, −1) = 15, and (32) then gives
  // d_fe = −15 + 15 = 0: the line y = 0, 15 away from c_o.
  const Config co{0.2, -15.0, 0.0};
  const Vec2 w4{5.2, -15.0};
  const Observed right = observed_geometry(ContactType::A, w4, -M_PI / 2, co);
  CHECK(std::fabs(right.g.edge_d) <= 1e-15);
  const CFace f_right = cface(right.g, co.phi, right.err);
  CHECK(std::fabs(cface_residual(f_right, co).value) <= cface_residual(f_right, co).err);

  const double d_te_printed = w4.x * std::cos(-M_PI / 2) + w4.y * std::sin(-M_PI / 2);
  CHECK(d_te_printed == Approx(15.0));
  const ContactGeometry printed = contact_geometry(ContactType::A, w4, -M_PI / 2, d_te_printed);
  const CFace f_printed = cface(printed, co.phi);
  CHECK(f_printed.d.value == Approx(0.0).margin(1e-12));
  CHECK(std::fabs(cface_residual(f_printed, co).value) == Approx(15.0));
}

TEST_CASE("estimated_geometry (31): the nominal normal turned by β_e, within its bound",
          "[cface][modified]") {
  rc::prop("R(β_e)·n is within estimated_geometry_error(β_e), exactly n at β_e = 0", [] {
    const ContactGeometry nominal = *gen_geometry();
    const double beta = *gen_angle();
    const Vec2 v{*gen_coord(), *gen_coord()};
    const double d = *gen_coord();
    const ContactGeometry e = estimated_geometry(nominal, v, beta, d);
    const GeometryError err = estimated_geometry_error(beta);
    RC_ASSERT(e.type == nominal.type);
    RC_ASSERT(e.vertex == v);
    RC_ASSERT(e.edge_d == d);
    RC_ASSERT(is_valid(e));
    const LVec n = rot(beta, lvec(nominal.edge_normal));
    RC_ASSERT(within(e.edge_normal.x, n.x, err.normal));
    RC_ASSERT(within(e.edge_normal.y, n.y, err.normal));
    if (beta == 0.0) RC_ASSERT(e.edge_normal == nominal.edge_normal);
  });
  // A non-finite β_e gives a geometry that every function refuses.
  const ContactGeometry bad = estimated_geometry(peg(ContactType::B, 1, 4), {5, 0},
                                                 std::numeric_limits<double>::infinity(), -15.0);
  CHECK_FALSE(is_valid(bad));
  CHECK(cface(bad, 0.0).status == CStatus::invalid_input);
}
