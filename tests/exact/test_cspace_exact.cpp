// gur::exact C-faces (1)–(6), C-edges (7), C-arc points (8)–(9) and the
// modified C-faces (31)–(33): exact lines at φ = 0 on the axis-aligned
// peg-in-hole, exact parallelism, and the definition at other φ.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "gur/exact/cspace.hpp"
#include "gur/fast/task.hpp"

namespace ex = gur::exact;
namespace fast = gur::fast;

namespace {

int uniform(int lo, int hi) { return *rc::gen::resize(100, rc::gen::inRange(lo, hi)); }

fast::ContactFeatures peg(fast::ContactType t, std::uint32_t vertex, std::uint32_t edge) {
  const fast::Task task = fast::default_task();
  return fast::contact_features(task, {t, vertex, edge, 0});
}

// B:A.v1-B0.e4: the peg's corner (5, 0) on the hole's bottom (5.2, −15) → (−5.2, −15).
fast::ContactFeatures bottom() { return peg(fast::ContactType::B, 1, 4); }
// B:A.v1-B0.e3: the same corner on the hole's right wall (5.2, 0) → (5.2, −15).
fast::ContactFeatures right_wall() { return peg(fast::ContactType::B, 1, 3); }
// A:A.e0-B0.v4: the peg's bottom edge (−5, 0) → (5, 0) against the corner (5.2, −15).
fast::ContactFeatures bottom_edge_corner() { return peg(fast::ContactType::A, 4, 0); }
// A:A.e1-B0.v3: the peg's right side (5, 0) → (5, 40) against the corner (5.2, 0).
fast::ContactFeatures side_corner() { return peg(fast::ContactType::A, 3, 1); }

bool is_point(const ex::Enclosure& e, double v) { return e.lo == v && e.hi == v; }

}  // namespace

TEST_CASE("exact cface: the peg's corner on the hole's bottom at phi = 0, exactly") {
  // e = (−10.4, 0), N = perp_cw(e) = (0, 10.4): N·(x, y) = N·a − N·p_T =
  // 10.4·(−15) − 0: the line 10.4 y = −156, i.e. y = −15; ψ_W = π/2, d_f = −15.
  const ex::CFace f = ex::cface(bottom(), 0.0);
  REQUIRE(f.input == ex::InputStatus::ok);
  REQUIRE(f.exact_line);
  const double ten4 = 2 * 5.2;  // exact: the difference of ±5.2
  CHECK(f.A == "0");
  CHECK(f.B == ex::rational_string(ten4));
  // C = −15·10.4 exactly (not the double −156): enclosed tightly around it.
  CHECK(ex::compare_exact(f.C, "-156") != 0);
  CHECK(ex::enclose(f.C).contains(-15 * ten4));
  CHECK(ex::enclose(f.C).width() <= 3e-14);
  CHECK(is_point(f.d, -15.0));
  CHECK(is_point(f.normal.x, 0.0));
  CHECK(is_point(f.normal.y, 1.0));
  CHECK(f.psi.contains(std::numbers::pi / 2));
  CHECK(is_point(f.dpsi_dphi, 0.0));
  // dd_f/dφ = n_W × R(0)p_T = (0, 1) × (5, 0) = −5.
  CHECK(is_point(f.dd_dphi, -5.0));
}

TEST_CASE("exact cface: type-A, the peg's bottom edge against the corner, the same line") {
  // N = perp_cw((10, 0)) = (0, −10); n_W = −R(0)N = (0, 10); the line
  // 10 y = n_W·V + N·a = 10·(−15) + 0: y = −15 again; ψ_W = ψ_T + π = π/2.
  const ex::CFace f = ex::cface(bottom_edge_corner(), 0.0);
  CHECK(f.A == "0");
  CHECK(f.B == "10");
  CHECK(f.C == "-150");
  CHECK(is_point(f.d, -15.0));
  CHECK(is_point(f.dpsi_dphi, 1.0));
  CHECK(f.psi.contains(std::numbers::pi / 2));
}

TEST_CASE("exact cedge: parallel C-faces on the axis-aligned peg-in-hole at phi = 0") {
  const ex::CEdge e = ex::cedge(bottom(), bottom_edge_corner(), 0.0);
  CHECK(e.kind == ex::CEdgeKind::parallel);
  CHECK(e.decided_at_phi);
  CHECK(e.det.contains(0.0));
  // At φ ≠ 0 the two normals turn apart: a point, and the decision holds.
  const ex::CEdge t = ex::cedge(bottom(), bottom_edge_corner(), 0.01);
  CHECK(t.kind == ex::CEdgeKind::point);
  CHECK(t.decided_at_phi);
  // Two type-B contacts on parallel edges are parallel at every φ.
  const ex::CEdge walls = ex::cedge(right_wall(), peg(fast::ContactType::B, 0, 5), 0.3);
  CHECK(walls.kind == ex::CEdgeKind::parallel);
  CHECK(walls.decided_at_phi);
}

TEST_CASE("exact cedge: the corner in the hole's corner, exactly") {
  // Right wall: N = perp_cw((0, −15)) = (−15, 0), −15x = −15·5.2 + 15·5:
  // x = 5.2 − 5 (an exact double); with the bottom y = −15.
  const ex::CEdge e = ex::cedge(bottom(), right_wall(), 0.0);
  REQUIRE(e.kind == ex::CEdgeKind::point);
  CHECK(e.x == ex::rational_string(5.2 - 5.0));
  CHECK(e.y == "-15");
  CHECK(is_point(e.point.x, 5.2 - 5.0));
  CHECK(is_point(e.point.y, -15.0));
  // d(x, y)/dφ: the corner turns about the reference point: (x, y) = (5.2, −15)
  // − R(φ)(5, 0), so d/dφ = −(−5 sin φ, 5 cos φ) = (0, −5) at φ = 0.
  CHECK(is_point(e.dpoint_dphi.x, 0.0));
  CHECK(is_point(e.dpoint_dphi.y, -5.0));
}

TEST_CASE("exact cedge: at any phi both vertices placed at the C-edge lie on their edges") {
  rc::prop("the C-edge's enclosure contains the configuration of both contacts", [] {
    const double phi = uniform(-300, 301) / 1000.0;
    const ex::CEdge e = ex::cedge(bottom(), right_wall(), phi);
    RC_ASSERT(e.kind == ex::CEdgeKind::point);
    // Definition: (x, y) + R(φ)(5, 0) = (5.2, −15) (the hole's corner).
    const double x = 5.2 - 5 * std::cos(phi);
    const double y = -15 - 5 * std::sin(phi);
    RC_ASSERT(std::fabs(e.point.x.lo - x) < 1e-13);
    RC_ASSERT(std::fabs(e.point.y.lo - y) < 1e-13);
    RC_ASSERT(e.point.x.width() < 1e-14);
    // The residuals of the exact point on both C-faces are zero at φ_t.
    const ex::CFaceResidual r1 = ex::cface_residual(bottom(), {x, y, phi});
    RC_ASSERT(std::fabs(r1.value.lo) < 1e-13);
  });
}

TEST_CASE("exact cface: residual signs, exactly at phi = 0") {
  // 0.1 above the bottom is on the free side (positive), 0.1 below negative.
  CHECK(ex::cface_residual(bottom(), {0, -14.9, 0}).exact_sign == 1);
  CHECK(ex::cface_residual(bottom(), {0, -15.1, 0}).exact_sign == -1);
  CHECK(ex::cface_residual(bottom(), {3, -15, 0}).exact_sign == 0);
}

TEST_CASE("exact citem: alpha 0 and 1 at the C-edges, and the C-arc ends at n_i and n_g") {
  // The C-item of the bottom between the right wall (e₁) and the side
  // against the corner (5.2, 0)... which is parallel to the bottom's line at
  // φ = 0; use φ = −0.05, where both C-edges exist.
  const ex::CItem item{bottom(), right_wall(), side_corner()};
  const double phi = -0.05;
  const ex::CEdge e1 = ex::cedge(bottom(), right_wall(), phi);
  const ex::CEdge e2 = ex::cedge(bottom(), side_corner(), phi);
  REQUIRE(e1.kind == ex::CEdgeKind::point);
  REQUIRE(e2.kind == ex::CEdgeKind::point);
  const ex::CAlpha a1 = ex::citem_alpha(item, {e1.point.x.lo, e1.point.y.lo, phi});
  CHECK(std::fabs(a1.alpha.lo) < 1e-12);
  const ex::CAlpha a2 = ex::citem_alpha(item, {e2.point.x.lo, e2.point.y.lo, phi});
  CHECK(std::fabs(a2.alpha.lo - 1) < 1e-12);
  // The arc from α = 1/4 at φ_i = −0.05 to α = 3/4 at φ_g = −0.08: at φ_i it
  // is n_i.
  const double x1 = e1.point.x.lo, y1 = e1.point.y.lo;
  const fast::Config n_i{x1 + 0.25 * (e2.point.x.lo - x1), y1 + 0.25 * (e2.point.y.lo - y1), phi};
  const ex::CEdge f1 = ex::cedge(bottom(), right_wall(), -0.08);
  const ex::CEdge f2 = ex::cedge(bottom(), side_corner(), -0.08);
  const double gx = f1.point.x.lo, gy = f1.point.y.lo;
  const fast::Config n_g{gx + 0.75 * (f2.point.x.lo - gx), gy + 0.75 * (f2.point.y.lo - gy), -0.08};
  const ex::CArcPoint start = ex::carc_point_at_phi(item, n_i, n_g, phi);
  CHECK(std::fabs(start.position.x.lo - n_i.x) < 1e-12);
  CHECK(std::fabs(start.position.y.lo - n_i.y) < 1e-12);
  CHECK(std::fabs(start.alpha.lo - 0.25) < 1e-12);
  const ex::CArcPoint goal = ex::carc_point_at_phi(item, n_i, n_g, -0.08);
  CHECK(std::fabs(goal.position.x.lo - n_g.x) < 1e-12);
  CHECK(std::fabs(goal.alpha.lo - 0.75) < 1e-12);
  CHECK_FALSE(goal.has_tangent);  // no length scale given

  // v_t with L = 10 at φ = −0.065, between the ends: a unit vector in the
  // (x, y, L·φ) metric, φ decreasing (φ_g < φ_i), and (t_x, t_y)/t_φ the
  // derivative dc/dφ of the arc's position (central difference, h = 10⁻⁵:
  // the arc is smooth, the difference is good to about h²).
  const double length = 10.0, mid = -0.065, h = 1e-5;
  const ex::CArcPoint at = ex::carc_point_at_phi(item, n_i, n_g, mid, 256, length);
  REQUIRE(at.has_tangent);
  CHECK(at.tangent_phi.hi < 0.0);
  CHECK(at.tangent_x.width() < 1e-15);
  CHECK(at.tangent_phi.width() < 1e-15);
  const double tx = at.tangent_x.lo, ty = at.tangent_y.lo, tp = at.tangent_phi.lo;
  CHECK(std::fabs(tx * tx + ty * ty + length * length * tp * tp - 1.0) < 1e-14);
  const ex::CArcPoint before = ex::carc_point_at_phi(item, n_i, n_g, mid - h);
  const ex::CArcPoint after = ex::carc_point_at_phi(item, n_i, n_g, mid + h);
  const double dx = (after.position.x.lo - before.position.x.lo) / (2 * h);
  const double dy = (after.position.y.lo - before.position.y.lo) / (2 * h);
  CHECK(std::fabs(tx / tp - dx) < 1e-6 * (1 + std::fabs(dx)));
  CHECK(std::fabs(ty / tp - dy) < 1e-6 * (1 + std::fabs(dy)));
}

TEST_CASE("exact cface: the modified C-face of the nominal geometry is the nominal one") {
  const ex::EnclosedGeometry g = ex::enclosed_geometry(bottom());
  for (double phi : {0.0, 0.02, -0.3}) {
    const ex::CFace nominal = ex::cface(bottom(), phi);
    const ex::CFace modified = ex::cface(g, phi);
    CHECK(modified.d.lo <= nominal.d.hi);
    CHECK(nominal.d.lo <= modified.d.hi);
    CHECK(modified.d.width() < 1e-13);
  }
  const ex::EnclosedGeometry ga = ex::enclosed_geometry(side_corner());
  const ex::CFace na = ex::cface(side_corner(), 0.1);
  const ex::CFace ma = ex::cface(ga, 0.1);
  CHECK(ma.d.lo <= na.d.hi);
  CHECK(na.d.lo <= ma.d.hi);
  // The modified C-edge of two nominal geometries encloses the nominal one.
  const ex::CEdge ne = ex::cedge(bottom(), right_wall(), 0.1);
  const ex::CEdge me =
      ex::cedge(ex::enclosed_geometry(bottom()), ex::enclosed_geometry(right_wall()), 0.1);
  REQUIRE(me.kind == ex::CEdgeKind::point);
  CHECK(me.point.x.lo <= ne.point.x.hi);
  CHECK(ne.point.x.lo <= me.point.x.hi);
  // Parallel estimated faces cannot be told apart from intervals.
  CHECK(ex::cedge(ex::enclosed_geometry(bottom()), ex::enclosed_geometry(bottom_edge_corner()), 0.0)
            .kind == ex::CEdgeKind::undetermined);
}
