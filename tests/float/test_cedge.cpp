// C-edges (7) and modified C-edges (34): hand-worked peg-in-hole cases, the
// printed (7) against the definition, parallel and nearly parallel lines,
// the error bounds against long double, invalid inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include <rapidcheck/catch.h>

#include "gur/fast/cspace.hpp"
#include "gur/fast/task.hpp"
#include "test_cspace_ref.hpp"

using namespace gur::fast;
using namespace cspace_test;

namespace {

// Features of the default peg-in-hole: see the comment in test_cface.cpp.
// Also used here: B's edge E5 = w5→w6, the hole's left wall, normal (1, 0),
// d_W = −5.2; A's edge e1 (right side, normal (1, 0), d_T = 5) and
// B's vertex w3 = (5.2, 0), w6 = (−5.2, 0).
ContactGeometry peg(ContactType type, std::uint32_t vertex, std::uint32_t edge) {
  const Task t = default_task();
  return contact_geometry(contact_features(t, {type, vertex, edge, 0}));
}

bool point_within(const CEdge& e, ld x, ld y) {
  return within(e.point.x, x, e.point_err) && within(e.point.y, y, e.point_err);
}

bool derivative_within(const CEdge& e, ld x, ld y) {
  return within(e.dpoint_dphi.x, x, e.dpoint_err) && within(e.dpoint_dphi.y, y, e.dpoint_err);
}

}  // namespace

TEST_CASE("cedge (7): the peg's corner v1 in the hole's bottom-right corner, φ = 0 and 0.1",
          "[cedge]") {
  // Type-B v1/E3 (right wall): n = (−1, 0), d_f = −5.2 − (−1, 0)·R(φ)(5, 0)
  //   = −5.2 + 5 cos φ, i.e. x = 5.2 − 5 cos φ.
  // Type-B v1/E4 (bottom): y = −15 − 5 sin φ.
  // The C-edge: (5.2 − 5 cos φ, −15 − 5 sin φ) = w4 − R(φ)v1, v1 placed on w4.
  //   φ = 0:   (0.2, −15) (5.2 − 5 = 0.2000000000000002 in doubles), d/dφ = (0, −5);
  //   φ = 0.1: (0.224979173609871350, −15.499167083234141),
  //            d/dφ = (5 sin φ, −5 cos φ) = (0.499167083234141, −4.975020826390129).
  // det = n_i × n_j = (−1)(1) − 0·0 = −1.
  const ContactGeometry wall = peg(ContactType::B, 1, 3);
  const ContactGeometry bottom = peg(ContactType::B, 1, 4);
  const CEdge e0 = cedge(wall, bottom, 0.0);
  REQUIRE(e0.status == CStatus::ok);
  CHECK(e0.det.value == -1.0);
  CHECK(point_within(e0, 5.2L - 5.0L, -15.0L));
  CHECK(std::fabs(e0.point.x - 0.2) < 1e-15);
  CHECK(derivative_within(e0, 0.0L, -5.0L));

  const CEdge e1 = cedge(wall, bottom, 0.1);
  REQUIRE(e1.status == CStatus::ok);
  CHECK(point_within(e1, 0.224979173609871349928807945713L, -15.4991670832341407891509843393L));
  CHECK(
      derivative_within(e1, 0.499167083234140789150984339293L, -4.97502082639012882770687599431L));
  CHECK(e1.point_err < 1e-13);
}

TEST_CASE("cedge (7), type-A with type-B: the peg wedged between w6 and the right wall",
          "[cedge]") {
  // Type-A e3/w6: the peg's left side (n_T = (−1, 0), d_T = 5) against the
  // hole's top-left corner w6 = (−5.2, 0): n_W = −R(φ)n_T = (cos φ, sin φ),
  // d_f = n_W·w6 + 5 = 5 − 5.2 cos φ.
  // Type-B v1/E3: x = 5.2 − 5 cos φ.
  // So y = (5 − 5.2 cos φ − cos φ (5.2 − 5 cos φ))/sin φ
  //      = (5 − 10.4 cos φ + 5 cos²φ)/sin φ.
  // At φ = 0.1: (0.224979173609871, −3.985407768782451), the peg ≈ 4 deep,
  // tilted, touching w6 with its left side; d/dφ (by differentiating the
  // closed form, mpmath) = (0.499167083234141, 40.171100460369401).
  const CEdge e = cedge(peg(ContactType::A, 6, 3), peg(ContactType::B, 1, 3), 0.1);
  REQUIRE(e.status == CStatus::ok);
  CHECK(point_within(e, 0.224979173609871349928807945713L, -3.98540776878245133419831168687L));
  CHECK(derivative_within(e, 0.499167083234140789150984339293L, 40.1711004603694011507651289376L));
}

TEST_CASE("(7) agrees with the definition: both vertices placed at the C-edge lie on their edges",
          "[cedge][errata]") {
  // The printed (7), literally, in long double with the angles ψ_W of (2)
  // and the d_f of (5)/(6); the point places both contact vertices on their
  // edge lines, and the float C-edge agrees within its bound.
  rc::prop("printed (7) is the intersection of the two C-faces", [] {
    const ContactGeometry gi = *gen_geometry(), gj = *gen_geometry();
    const double phi = *gen_angle();
    auto psi_of = [phi](const ContactGeometry& g) {
      const ld psi = std::atan2(static_cast<ld>(g.edge_normal.y), static_cast<ld>(g.edge_normal.x));
      return g.type == ContactType::A ? psi + phi + kPiL : psi;
    };
    const ld pi = psi_of(gi), pj = psi_of(gj);
    const ld di = ref_face(gi, phi).d, dj = ref_face(gj, phi).d;
    const ld s = std::sin(pj - pi);
    RC_PRE(std::fabs(s) > 1e-3L);
    const ld x = (di * std::sin(pj) - dj * std::sin(pi)) / s;   // (7)
    const ld y = -(di * std::cos(pj) - dj * std::cos(pi)) / s;  // (7)
    auto on_edge = [&](const ContactGeometry& g) {
      const LVec m = lvec(g.edge_normal);
      if (g.type == ContactType::B) {
        const LVec q = rot(phi, lvec(g.vertex));
        return dotl(m, {x + q.x, y + q.y}) - g.edge_d;
      }
      const LVec t = rot(-static_cast<ld>(phi), {g.vertex.x - x, g.vertex.y - y});
      return dotl(m, t) - g.edge_d;
    };
    const ld scale = 1.0L + std::fabs(x) + std::fabs(y) + std::fabs(di) + std::fabs(dj) +
                     std::fabs(gi.vertex.x) + std::fabs(gi.vertex.y) + std::fabs(gj.vertex.x) +
                     std::fabs(gj.vertex.y);
    RC_ASSERT(std::fabs(on_edge(gi)) <= 1e-14L * scale);
    RC_ASSERT(std::fabs(on_edge(gj)) <= 1e-14L * scale);
    const CEdge e = cedge(gi, gj, phi);
    RC_ASSERT(e.status == CStatus::ok);
    RC_ASSERT(std::fabs(e.point.x - x) <= e.point_err + 1e-13L * scale);
    RC_ASSERT(std::fabs(e.point.y - y) <= e.point_err + 1e-13L * scale);
  });
}

TEST_CASE("cedge: parallel C-faces on the axis-aligned peg-in-hole are certainly parallel",
          "[cedge][degenerate]") {
  // φ = 0 exactly: the peg's bottom edge e0 against the corner w4 (type-A,
  // n_W = −R(0)(0, −1) = (0, 1) exactly) and the peg's corner v1 against the
  // bottom E4 (type-B, n_W = (0, 1)): both C-faces are the line y = −15 (an
  // edge of A lies along an edge of B). No C-edge: parallel, not a division.
  const ContactGeometry edge_on_corner = peg(ContactType::A, 4, 0);
  const ContactGeometry corner_on_bottom = peg(ContactType::B, 1, 4);
  const CEdge e = cedge(edge_on_corner, corner_on_bottom, 0.0);
  CHECK(e.status == CStatus::parallel);
  CHECK(e.det.value == 0.0);
  CHECK(e.det.err == 0.0);
  // At the C-face level, too: both normals are exact (normal_err = 0).
  CHECK(cedge(cface(edge_on_corner, 0.0), cface(corner_on_bottom, 0.0)).status ==
        CStatus::parallel);
  // Both corners of the peg on the bottom: the same edge of B, any φ.
  for (double phi : {0.0, 0.1, -2.5}) {
    CHECK(cedge(peg(ContactType::B, 0, 4), corner_on_bottom, phi).status == CStatus::parallel);
  }
  // The two walls of the hole (opposite normals) against the same vertex.
  CHECK(cedge(peg(ContactType::B, 1, 3), peg(ContactType::B, 1, 5), 0.3).status ==
        CStatus::parallel);
}

TEST_CASE("cedge: one edge of A against two vertices of B is parallel for every φ",
          "[cedge][degenerate]") {
  // Type-A e0 against w4 and against w5: n_W = −R(φ)(0, −1) for both, the
  // same function of the same input, so det = 0 for every real φ. The
  // geometry-level cedge knows that; from the two C-faces alone (normals
  // rounded, normal_err > 0 at φ ≠ 0) the float path can only say uncertain.
  const ContactGeometry a = peg(ContactType::A, 4, 0), b = peg(ContactType::A, 5, 0);
  for (double phi : {0.0, 0.1, 1.0, -3.0}) {
    CHECK(cedge(a, b, phi).status == CStatus::parallel);
  }
  const CEdge from_faces = cedge(cface(a, 0.1), cface(b, 0.1));
  CHECK(from_faces.status == CStatus::uncertain);
  CHECK(std::fabs(from_faces.det.value) <= from_faces.det.err);
  // The peg's two sides (opposite normals) against two corners.
  CHECK(cedge(peg(ContactType::A, 3, 1), peg(ContactType::A, 6, 3), 0.2).status ==
        CStatus::parallel);
}

TEST_CASE("cedge: nearly parallel lines are uncertain, or ok with an honest bound",
          "[cedge][degenerate]") {
  // The same pair as the parallel case, at tiny φ: det = n_A × n_B =
  // (−sin φ, cos φ) × (0, 1) = −sin φ, while det.err is a few u. The C-edge
  // is v1 on w4: (5.2 − 5 cos φ, −15 − 5 sin φ).
  const ContactGeometry ga = peg(ContactType::A, 4, 0), gb = peg(ContactType::B, 1, 4);
  const CEdge tiny = cedge(ga, gb, 1e-17);
  CHECK(tiny.status == CStatus::uncertain);
  CHECK(tiny.det.err < 1e-14);
  // φ = 2⁻⁴⁰: det ≈ −9.1e-13, far above its bound, but the point's bound is
  // of order u·15/|det| ≈ 1e-3: ok, and honest.
  const CEdge small = cedge(ga, gb, 0x1p-40);
  REQUIRE(small.status == CStatus::ok);
  CHECK(point_within(small, 0.200000000000000177635686007977L, -15.0000000000045474735088646412L));
  CHECK(small.point_err > 1e-6);
  CHECK(small.point_err < 1.0);
  const CEdge mid = cedge(ga, gb, 0.001);
  REQUIRE(mid.status == CStatus::ok);
  CHECK(point_within(mid, 0.200002499999791844309399134404L, -15.0049999991666667084374156978L));
  CHECK(mid.point_err < 1e-10);
  // The determinant's bound does not grow with the size of the angles: at
  // φ = 1000 + 2⁻²⁰ it is as small as at φ ≈ 0 (a difference of angles would
  // carry an error of several u·1000).
  CHECK(cedge(ga, gb, 1000.0 + 0x1p-20).det.err < 40 * kUnitRoundoff);
}

TEST_CASE("cedge bound: |float − long double| ≤ bound, decisions never wrong", "[cedge][bounds]") {
  rc::prop("an ok C-edge is within its bound; parallel is exact; uncertain is near parallel", [] {
    const ContactGeometry gi = *gen_geometry();
    ContactGeometry gj = *gen_geometry();
    const double phi = *gen_angle();
    // Half the cases nearly parallel: turn gi's normal (as seen in {W}) by
    // 2^−k for gj, the same type so the turn holds at every φ.
    if (*rc::gen::arbitrary<bool>()) {
      gj.type = gi.type;
      const int k = *rc::gen::inRange(1, 64);
      gj.edge_normal = turned(gi.edge_normal, std::ldexp(*gen_unit(), -k));
      RC_PRE(is_valid(gj));
    }
    const CEdge e = cedge(gi, gj, phi);
    const RefEdge r = ref_edge(gi, gj, phi);
    RC_TAG(std::string(to_string(e.status)));
    RC_ASSERT(e.status != CStatus::invalid_input);
    RC_ASSERT(within(e.det.value, r.det, e.det.err));
    if (e.status == CStatus::parallel) {
      RC_ASSERT(r.det == 0.0L);
    } else if (e.status == CStatus::uncertain) {
      RC_ASSERT(std::fabs(r.det) <= 2.0L * e.det.err * kRefSlack);
    } else {
      RC_ASSERT(e.status == CStatus::ok);
      RC_ASSERT(r.det != 0.0L);
      RC_ASSERT(point_within(e, r.point.x, r.point.y));
      RC_ASSERT(derivative_within(e, r.dpoint.x, r.dpoint.y));
    }
  });
}

TEST_CASE("cedge bound with input errors: covers every geometry within them", "[cedge][bounds]") {
  rc::prop("cedge(given, e) is within its bound of the true C-edge", [] {
    const ContactGeometry ti = *gen_geometry(), tj = *gen_geometry();
    const double phi = *gen_angle();
    const double ev = std::ldexp(1.0, -*rc::gen::inRange(10, 50));
    const double en = std::ldexp(1.0, -*rc::gen::inRange(44, 60));
    const double ed = std::ldexp(1.0, -*rc::gen::inRange(10, 50));
    auto perturb = [&](ContactGeometry g) {
      g.vertex.x += ev * *gen_unit();
      g.vertex.y += ev * *gen_unit();
      g.edge_normal.x += en * *gen_unit();
      g.edge_normal.y += en * *gen_unit();
      g.edge_d += ed * *gen_unit();
      return g;
    };
    const ContactGeometry gi = perturb(ti), gj = perturb(tj);
    RC_PRE(is_valid(gi) && is_valid(gj));
    auto err_of = [&](const ContactGeometry& g) {
      const double u = kUnitRoundoff;
      return GeometryError{ev + 2 * u * (std::fabs(g.vertex.x) + std::fabs(g.vertex.y)), en + 2 * u,
                           ed + 2 * u * std::fabs(g.edge_d)};
    };
    const CEdge e = cedge(gi, gj, phi, err_of(gi), err_of(gj));
    const RefEdge r = ref_edge(ti, tj, phi);
    RC_ASSERT(within(e.det.value, r.det, e.det.err));
    if (e.status == CStatus::ok) {
      RC_ASSERT(point_within(e, r.point.x, r.point.y));
      RC_ASSERT(derivative_within(e, r.dpoint.x, r.dpoint.y));
    } else {
      RC_ASSERT(e.status == CStatus::uncertain);
    }
  });
}

TEST_CASE("cedge: the derivative matches central differences of the point", "[cedge]") {
  const ContactGeometry pairs[][2] = {
      {peg(ContactType::B, 1, 3), peg(ContactType::B, 1, 4)},
      {peg(ContactType::A, 6, 3), peg(ContactType::B, 1, 3)},
      {peg(ContactType::A, 3, 1), peg(ContactType::B, 1, 4)},
  };
  for (const auto& p : pairs) {
    for (double phi : {0.1, -0.2, 0.7}) {
      const double h = 1e-6;
      const CEdge e = cedge(p[0], p[1], phi);
      const CEdge ep = cedge(p[0], p[1], phi + h), em = cedge(p[0], p[1], phi - h);
      REQUIRE(e.status == CStatus::ok);
      CHECK(e.dpoint_dphi.x == Approx((ep.point.x - em.point.x) / (2 * h)).epsilon(1e-6));
      CHECK(e.dpoint_dphi.y == Approx((ep.point.y - em.point.y) / (2 * h)).epsilon(1e-6));
    }
  }
}

TEST_CASE("cedge: invalid inputs give invalid_input, never a NaN", "[cedge][invalid]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ContactGeometry a = peg(ContactType::B, 1, 3), b = peg(ContactType::B, 1, 4);
  CHECK(cedge(a, b, nan).status == CStatus::invalid_input);
  ContactGeometry bad = b;
  bad.edge_normal = {1.0, 1.0};
  CHECK(cedge(a, bad, 0.0).status == CStatus::invalid_input);
  CHECK(cedge(a, b, 0.0, {}, {0.0, -1.0, 0.0}).status == CStatus::invalid_input);
  // Faces of two different slices.
  CHECK(cedge(cface(a, 0.0), cface(b, 0.1)).status == CStatus::invalid_input);
  CHECK(cedge(CFace{}, cface(b, 0.1)).status == CStatus::invalid_input);

  rc::prop("an ok C-edge has finite fields whatever the inputs", [] {
    const auto any = rc::gen::oneOf(gen_coord(), rc::gen::arbitrary<double>());
    ContactGeometry gi = *gen_geometry(), gj = *gen_geometry();
    gi.vertex.x = *any;
    gj.edge_d = *any;
    const CEdge e = cedge(gi, gj, *rc::gen::oneOf(gen_angle(), any));
    if (e.status == CStatus::ok) {
      RC_ASSERT(std::isfinite(e.point.x) && std::isfinite(e.point.y));
      RC_ASSERT(std::isfinite(e.point_err) && std::isfinite(e.dpoint_err));
      RC_ASSERT(std::isfinite(e.dpoint_dphi.x) && std::isfinite(e.dpoint_dphi.y));
    }
  });
}

TEST_CASE("(34): the modified C-edge of two contacts observed at c_o is c_o", "[cedge][modified]") {
  // Two basic contacts hold at once at the observed c_o; their estimated
  // geometries pass through c_o by construction (29)/(30), so the modified
  // C-edge (34) — cedge on the estimated geometries — is (x_o, y_o) within
  // its bound whenever it exists.
  rc::prop("the modified C-edge at φ_o is within its bound of (x_o, y_o)", [] {
    const Config co{*gen_coord(), *gen_coord(), *gen_angle()};
    auto observed = [&co](ContactType type) {
      const Vec2 v{*gen_coord(), *gen_coord()};
      ContactGeometry g = contact_geometry(type, v, *gen_angle(), 0.0);
      const LVec m = lvec(g.edge_normal);
      ld d;
      if (type == ContactType::B) {
        const LVec q = rot(co.phi, lvec(v));
        d = dotl(m, {co.x + q.x, co.y + q.y});
      } else {
        d = dotl(m, rot(-static_cast<ld>(co.phi),
                        {v.x - static_cast<ld>(co.x), v.y - static_cast<ld>(co.y)}));
      }
      g.edge_d = static_cast<double>(d);
      const double mag = std::fabs(v.x) + std::fabs(v.y) + std::fabs(co.x) + std::fabs(co.y);
      const GeometryError e{0.0, 0.0,
                            kUnitRoundoff * std::fabs(g.edge_d) + 0x1p-60 * mag + 0x1p-1070};
      return std::pair{g, e};
    };
    const auto [gi, ei] = observed(*rc::gen::element(ContactType::A, ContactType::B));
    const auto [gj, ej] = observed(*rc::gen::element(ContactType::A, ContactType::B));
    const CEdge e = cedge(gi, gj, co.phi, ei, ej);
    RC_ASSERT(e.status != CStatus::invalid_input);
    if (e.status == CStatus::ok) {
      RC_ASSERT(std::fabs(e.point.x - co.x) <= e.point_err);
      RC_ASSERT(std::fabs(e.point.y - co.y) <= e.point_err);
    }
  });
}

TEST_CASE("zero ε: an estimate equal to the nominal geometry keeps the nominal C-space bit for bit",
          "[cedge][modified][degenerate]") {
  // With ε = 0 the estimator's β_e is 0 and its estimates are the nominal
  // vertex and distance: estimated_geometry() then returns the nominal
  // geometry exactly (R(0)n = n), so the modified C-faces and C-edges are
  // the nominal ones, and the certain parallelism at φ = 0 on the
  // axis-aligned peg-in-hole survives. (Building the estimate from the angle
  // instead, (cos(−π/2), sin(−π/2)) = (6.1e-17, −1), loses it: uncertain.)
  const ContactGeometry a = peg(ContactType::A, 4, 0), b = peg(ContactType::B, 1, 4);
  const ContactGeometry ea = estimated_geometry(a, a.vertex, 0.0, a.edge_d);
  const ContactGeometry eb = estimated_geometry(b, b.vertex, 0.0, b.edge_d);
  CHECK(ea == a);
  CHECK(eb == b);
  CHECK(estimated_geometry_error(0.0).normal == 0.0);
  CHECK(cedge(ea, eb, 0.0, estimated_geometry_error(0.0), estimated_geometry_error(0.0)).status ==
        CStatus::parallel);
  const CEdge e = cedge(ea, peg(ContactType::B, 1, 3), 0.1);
  const CEdge n = cedge(a, peg(ContactType::B, 1, 3), 0.1);
  CHECK(e.point == n.point);
  CHECK(e.point_err == n.point_err);
  const double psi_a = std::atan2(a.edge_normal.y, a.edge_normal.x);
  const ContactGeometry from_angle = contact_geometry(ContactType::A, a.vertex, psi_a, a.edge_d);
  CHECK(cedge(from_angle, eb, 0.0, contact_geometry_error_from_angle(), {}).status ==
        CStatus::uncertain);
}
