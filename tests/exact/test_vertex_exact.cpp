// gur::exact contact vertex (12)–(16): hand-made cases with exact answers.
// Every expected value is derived in the comment beside it.
#include <catch2/catch.hpp>
#include <cmath>

#include "features.hpp"
#include "gur/exact/contact_vertex.hpp"
#include "gur/fast/task.hpp"

namespace ex = gur::exact;
namespace fast = gur::fast;

using gur::testing::features;
using gur::testing::peg_bottom;

namespace {

// A unit test edge (1, 0) → (−1, 0) of B (outward normal (0, 1): the free
// side is y > 0) against A's vertex at the reference point, radii 1/16.
fast::ContactFeatures unit_edge(double eps_v = 0.0625, double eps_e = 0.0625) {
  return features(fast::ContactType::B, {0, 0}, eps_v, {1, 0}, {-1, 0}, eps_e, 0.0);
}

bool is_point(const ex::Enclosure& e, double v) { return e.lo == v && e.hi == v; }

}  // namespace

TEST_CASE("exact vertex: peg at phi = 0 on the hole's bottom, centre the vertex exactly") {
  // V = (0, −15) + (5, 0) = (5, −15) lies on the edge: D = 0 ≤ ε_e − ε_v = 0,
  // so the centre is V and r* = ε_v = the double 0.05, exactly.
  const ex::ContactVertex cv = ex::contact_vertex(peg_bottom(), {0, -15, 0});
  REQUIRE(cv.input == ex::InputStatus::ok);
  CHECK(cv.kind == ex::RegionKind::nonempty);
  CHECK(cv.estimate_case == ex::EstimateCase::at_vertex);
  CHECK(cv.estimate_x == "5");
  CHECK(cv.estimate_y == "-15");
  CHECK(cv.radius_exact == ex::rational_string(0.05));
  CHECK(is_point(cv.radius, 0.05));
  CHECK(is_point(cv.distance, 0.0));
  CHECK(is_point(cv.offset, 0.0));
  CHECK(is_point(cv.estimate.x, 5.0));
  CHECK(is_point(cv.estimate.y, -15.0));
  // In {T}: R(0)ᵀ((5, −15) − (0, −15)) = (5, 0): h = 5, γ = 0.
  CHECK(is_point(cv.estimate_T.x, 5.0));
  CHECK(is_point(cv.estimate_T.y, 0.0));
  CHECK(is_point(cv.h, 5.0));
  CHECK(is_point(cv.gamma, 0.0));
  CHECK_FALSE(cv.beyond_end);
  CHECK(cv.certified);
  CHECK(cv.decided_at_phi);
  CHECK(cv.orientation.exact);
}

TEST_CASE("exact vertex: emptiness at the exact threshold D = eps_v + eps_e") {
  // V = (0, 1/8) at distance exactly 1/16 + 1/16 from the edge line y = 0:
  // the region is the single tangency point (0, 1/16), r* = 0.
  const ex::ContactVertex at = ex::contact_vertex(unit_edge(), {0, 0.125, 0});
  CHECK(at.kind == ex::RegionKind::single_point);
  CHECK(at.estimate_case == ex::EstimateCase::between);
  CHECK(at.estimate_x == "0");
  CHECK(at.estimate_y == "1/16");
  CHECK(at.radius_exact == "0");
  CHECK(is_point(at.radius, 0.0));
  CHECK(at.certified);
  // One ulp farther, the region is empty; one ulp nearer, it has a lens.
  const double out_y = std::nextafter(0.125, 1.0);
  const ex::ContactVertex out = ex::contact_vertex(unit_edge(), {0, out_y, 0});
  CHECK(out.kind == ex::RegionKind::empty);
  CHECK(out.radius.negative());
  const double in_y = std::nextafter(0.125, 0.0);
  const ex::ContactVertex in = ex::contact_vertex(unit_edge(), {0, in_y, 0});
  CHECK(in.kind == ex::RegionKind::nonempty);
  CHECK(in.radius.positive());
  CHECK(in.certified);
}

TEST_CASE("exact vertex: the vertex beyond an end of the edge, the stadium's cap") {
  // V = (1 + 1/16, 1/16) projects past V_a = (1, 0): q = V_a, D = √2/16,
  // ε_v = ε_e: centre (V + q)/2 = (1 + 1/32, 1/32), r* = (1/8 − √2/16)/2.
  const ex::ContactVertex cv = ex::contact_vertex(unit_edge(), {1.0625, 0.0625, 0});
  CHECK(cv.kind == ex::RegionKind::nonempty);
  CHECK(cv.beyond_end);
  CHECK(cv.estimate_case == ex::EstimateCase::between);
  CHECK(cv.estimate_x == "33/32");
  CHECK(cv.estimate_y == "1/32");
  CHECK(ex::compare_exact(cv.radius_exact, "1/16 + -1/32*sqrt(2)") == 0);
  CHECK(cv.radius.contains((0.125 - std::sqrt(2.0) / 16) / 2));
  CHECK(cv.certified);
}

TEST_CASE("exact vertex: the three cases of the centre, exactly") {
  // ε_v = 1/4 > ε_e = 1/16, V = (0, 1/8): D = 1/8 ≤ ε_v − ε_e = 3/16: the
  // centre is the nearest point q = (0, 0), r* = ε_e.
  const ex::ContactVertex on_edge = ex::contact_vertex(unit_edge(0.25, 0.0625), {0, 0.125, 0});
  CHECK(on_edge.estimate_case == ex::EstimateCase::on_edge);
  CHECK(on_edge.estimate_x == "0");
  CHECK(on_edge.estimate_y == "0");
  CHECK(on_edge.radius_exact == "1/16");
  CHECK(on_edge.certified);
  // ε_v = 1/16 < ε_e = 1/4, V = (0, 1/8): D = 1/8 ≤ ε_e − ε_v: centre V, r* = ε_v.
  const ex::ContactVertex at_vertex = ex::contact_vertex(unit_edge(0.0625, 0.25), {0, 0.125, 0});
  CHECK(at_vertex.estimate_case == ex::EstimateCase::at_vertex);
  CHECK(at_vertex.estimate_y == "1/8");
  CHECK(at_vertex.radius_exact == "1/16");
  CHECK(at_vertex.certified);
  // ε_v = 1/4, ε_e = 1/8, V = (0, 1/4): D = 1/4 > 1/8: between, centre at
  // (V + q)/2 + (ε_v − ε_e)(q − V)/(2D) = (0, 1/8) + (1/8)(0, −1/4)/(1/2)
  // = (0, 1/16), r* = (3/8 − 1/4)/2 = 1/16.
  const ex::ContactVertex between = ex::contact_vertex(unit_edge(0.25, 0.125), {0, 0.25, 0});
  CHECK(between.estimate_case == ex::EstimateCase::between);
  CHECK(between.estimate_y == "1/16");
  CHECK(between.radius_exact == "1/16");
  CHECK(between.certified);
}

TEST_CASE("exact vertex: zero radii") {
  // ε_v = 0: the region is {V} when V ∈ E(0): single point, r* = 0.
  const ex::ContactVertex v0 = ex::contact_vertex(unit_edge(0.0, 0.0625), {0, 0.03125, 0});
  CHECK(v0.kind == ex::RegionKind::single_point);
  CHECK(v0.estimate_y == "1/32");
  CHECK(v0.radius_exact == "0");
  // ε_e = 0 < ε_v: a chord of the segment; r* = 0 at q.
  const ex::ContactVertex e0 = ex::contact_vertex(unit_edge(0.0625, 0.0), {0, 0.03125, 0});
  CHECK(e0.kind == ex::RegionKind::nonempty);
  CHECK(e0.estimate_case == ex::EstimateCase::on_edge);
  CHECK(e0.estimate_y == "0");
  CHECK(e0.radius_exact == "0");
  CHECK(e0.certified);
}

TEST_CASE("exact vertex: type-A, the hole's corner against the peg's bottom edge") {
  // A:A.e0-B0.v4: A's edge (−5, 0) → (5, 0) placed by c_o = (0.25, −15, 0)
  // runs from (−4.75, −15) to (5.25, −15); B's corner (5.2, −15) lies on it:
  // D = 0, centre the corner, r* = 0.05.
  const fast::Task t = fast::default_task();
  const fast::ContactFeatures f = fast::contact_features(t, {fast::ContactType::A, 4, 0, 0});
  const ex::ContactVertex cv = ex::contact_vertex(f, {0.25, -15, 0});
  CHECK(cv.kind == ex::RegionKind::nonempty);
  CHECK(cv.estimate_case == ex::EstimateCase::at_vertex);
  CHECK(cv.estimate_x == ex::rational_string(5.2));
  CHECK(cv.estimate_y == "-15");
  // In {T}: (5.2 − 0.25, 0) exactly (both are doubles, the difference is
  // taken exactly).
  CHECK(cv.estimate_T.y == ex::Enclosure{0.0, 0.0});
  CHECK(cv.estimate_T.x.contains(5.2 - 0.25));
}

TEST_CASE("exact vertex: at phi != 0 the enclosures carry the orientation gap") {
  // The peg's corner at c_o = (0.01, −15.02, 0.001): V ≈ (5.0099975, −15.0150),
  // D ≈ 0.0150 > 0: the region is the lens, r* ≈ 0.0425.
  const ex::ContactVertex cv = ex::contact_vertex(peg_bottom(), {0.01, -15.02, 0.001});
  CHECK(cv.kind == ex::RegionKind::nonempty);
  CHECK(cv.estimate_case == ex::EstimateCase::between);
  CHECK_FALSE(cv.orientation.exact);
  CHECK(cv.orientation.delta > 0.0);
  CHECK(cv.orientation.delta < 1e-30);
  CHECK(cv.decided_at_phi);
  CHECK(cv.certified);
  const double vy = -15.02 + 5.0 * std::sin(0.001);
  const double d = -15.0 - vy;
  CHECK(cv.distance.contains(cv.distance.lo));
  CHECK(std::fabs(cv.distance.lo - d) < 1e-12);
  CHECK(cv.radius.width() < 1e-15);
  CHECK(std::fabs(cv.radius.lo - (0.1 - d) / 2) < 1e-12);
  // More bits: never wider.
  const ex::ContactVertex tight = ex::contact_vertex(peg_bottom(), {0.01, -15.02, 0.001}, 256);
  CHECK(tight.radius.width() <= cv.radius.width());
  CHECK(tight.estimate.x.width() <= cv.estimate.x.width());
}

TEST_CASE("exact vertex: region membership, exactly") {
  const fast::ContactFeatures f = unit_edge();
  // The single point of the threshold region is inside; a point beside it
  // is not.
  CHECK(ex::region_contains(f, {0, 0.125, 0}, {0, 0.0625}).inside);
  CHECK_FALSE(ex::region_contains(f, {0, 0.125, 0}, {0.001, 0.0625}).inside);
  const ex::RegionMembership m = ex::region_contains(f, {0, 0.0625, 0}, {0, 0.03125});
  CHECK(m.inside);
  CHECK(m.margin.positive());
}

TEST_CASE("exact vertex: bad inputs are refused with their status") {
  CHECK(ex::contact_vertex(unit_edge(-1.0), {0, 0, 0}).input == ex::InputStatus::negative_radius);
  CHECK(ex::contact_vertex(unit_edge(), {NAN, 0, 0}).input == ex::InputStatus::not_finite);
  fast::ContactFeatures f = unit_edge();
  f.edge.eps_t = 1.0;
  CHECK(ex::contact_vertex(f, {0, 0, 0}).input == ex::InputStatus::tolerance_exceeds_radius);
  f = unit_edge();
  f.edge.b = f.edge.a;
  CHECK(ex::contact_vertex(f, {0, 0, 0}).input == ex::InputStatus::degenerate_edge);
}
