// The modified C-edge (34), C-arc (8)–(9) and v_t from estimators
// (CEdgeEstimator, CArcEstimator): nominal before any observation, through
// c_o after observations at a two-contact configuration, and a unit tangent.
#include <catch2/catch.hpp>

#include <cmath>

#include "gur/fast/actual.hpp"
#include "gur/fast/cspace.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/task.hpp"
#include "test_estimator_util.hpp"

using namespace gur::fast;
using namespace estimator_test;

namespace {

// The C-item of the errata's counterexample (docs/paper-errata.md, (8)):
// the peg's corner v1 on the hole's bottom, between its C-edges with the
// right wall (e₁) and with A's right side against w3 (e₂).
constexpr Contact kSecond{ContactType::A, 3, 1, 0};

Config on_item(const Task& t, double phi, double alpha) {
  const ContactGeometry face = contact_geometry(contact_features(t, kBottomV1));
  const ContactGeometry first = contact_geometry(contact_features(t, kRightWall));
  const ContactGeometry second = contact_geometry(contact_features(t, kSecond));
  const CEdge e1 = cedge(face, first, phi);
  const CEdge e2 = cedge(face, second, phi);
  REQUIRE(e1.status == CStatus::ok);
  REQUIRE(e2.status == CStatus::ok);
  const Vec2 p = e1.point + alpha * (e2.point - e1.point);
  return {p.x, p.y, phi};
}

}  // namespace

TEST_CASE("CEdgeEstimator: the nominal C-edge before any observation", "[estimator][cedge]") {
  const Task t = default_task();
  const ContactEstimator wall = make(t, kLeftWall);
  const ContactEstimator side = make(t, kRightSide);
  const CEdgeEstimator ce(wall, side);
  const CEdge got = ce.at(-0.04);
  const CEdge want = cedge(wall.nominal_geometry(), side.nominal_geometry(), -0.04);
  REQUIRE(got.status == CStatus::ok);
  CHECK(got.point == want.point);
  CHECK(got.point_err == want.point_err);  // exact nominal geometry: no extra error
  // The peg's bottom edge against the corner w4 and the peg's corner v1 on
  // the hole's bottom are the same line y = −15 at φ = 0: certainly
  // parallel, because axis-aligned nominal geometry carries no error.
  const ContactEstimator bottom_edge = make(t, Contact{ContactType::A, 4, 0, 0});
  const ContactEstimator corner = make(t, kBottomV1);
  CHECK(CEdgeEstimator(bottom_edge, corner).at(0.0).status == CStatus::parallel);
}

TEST_CASE("CEdgeEstimator (34): two contacts observed at c_o meet at c_o", "[estimator][cedge]") {
  // An actual peg-in-hole, jammed: A.v0 on the left wall and A's right side
  // on the corner w3 at once, at φ = −0.04 (the actual C-edge). Each
  // estimator observes c_o; each modified C-face passes through c_o, so
  // their intersection at φ_o is c_o, within the C-edge's bound.
  const Task t = default_task();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ActualTask a = draw_actual_task(t, seed);
    const CEdge actual = cedge(contact_geometry(contact_features(a.task, kLeftWall)),
                               contact_geometry(contact_features(a.task, kRightSide)), -0.04);
    REQUIRE(actual.status == CStatus::ok);
    const Config c_o{actual.point.x, actual.point.y, -0.04};
    ContactEstimator wall = make(t, kLeftWall);
    ContactEstimator side = make(t, kRightSide);
    REQUIRE(wall.observe(c_o) == EstimatorStatus::ok);
    REQUIRE(side.observe(c_o) == EstimatorStatus::ok);
    const CEdge m = CEdgeEstimator(wall, side).at(-0.04);
    INFO("seed " << seed);
    REQUIRE(m.status == CStatus::ok);
    CHECK(std::fabs(m.point.x - c_o.x) <= m.point_err + 1e-12);
    CHECK(std::fabs(m.point.y - c_o.y) <= m.point_err + 1e-12);
    CHECK(m.point_err < 1e-9);
    // And it moved from the nominal C-edge (the estimates changed something).
    const CEdge nominal = CEdgeEstimator(make(t, kLeftWall), make(t, kRightSide)).at(-0.04);
    CHECK(std::hypot(nominal.point.x - c_o.x, nominal.point.y - c_o.y) > 1e-6);
  }
}

TEST_CASE("CArcEstimator: the nominal C-arc, then the modified one and a unit v_t",
          "[estimator][cedge]") {
  const Task t = default_task();
  ContactEstimator face = make(t, kBottomV1);
  const ContactEstimator first = make(t, kRightWall);
  const ContactEstimator second = make(t, kSecond);
  const Config n_i = on_item(t, -0.05, 0.25);
  const Config n_g = on_item(t, -0.08, 0.75);
  const double L = characteristic_length(t.moving);
  CArcEstimator arc(face, first, second, n_i, n_g, L);
  CHECK(arc.length() == L);
  // Before update() there is no arc.
  CHECK(arc.arc().status == CStatus::invalid_input);
  CHECK(arc.tangent(n_i).status == CStatus::invalid_input);

  // Nominal: exactly cspace's carc / carc_tangent on the nominal C-item.
  REQUIRE(arc.update() == CStatus::ok);
  const CItem nominal{face.nominal_geometry(), first.nominal_geometry(), second.nominal_geometry()};
  const CArcResult want = carc(nominal, n_i, n_g, kInfinity);
  REQUIRE(want.status == CStatus::ok);
  CHECK(arc.arc().arc.alpha_start.value == want.arc.alpha_start.value);
  CHECK(arc.arc().arc.alpha_goal.value == want.arc.alpha_goal.value);
  CHECK(std::fabs(arc.arc().arc.alpha_start.value - 0.25) < 1e-9);
  CHECK(std::fabs(arc.arc().arc.alpha_goal.value - 0.75) < 1e-9);
  const Config current{n_i.x, n_i.y, -0.06};
  const Tangent tn = arc.tangent(current);
  const Tangent tw = carc_tangent(want.arc, current, L);
  REQUIRE(tn.status == CStatus::ok);
  CHECK(tn.x == tw.x);
  CHECK(tn.y == tw.y);
  CHECK(tn.phi == tw.phi);
  CHECK(tn.phi < 0.0);  // from φ_i = −0.05 towards φ_g = −0.08

  // The face contact observed 0.02 above the nominal bottom (the actual
  // bottom is higher, or the peg's corner lower): the modified C-item moves
  // up, the arc is recomputed from it.
  const Config c_o{n_i.x, n_i.y + 0.02, n_i.phi};
  REQUIRE(face.observe(c_o) == EstimatorStatus::ok);
  REQUIRE(arc.update() == CStatus::ok);
  const Tangent tm = arc.tangent(current);
  REQUIRE(tm.status == CStatus::ok);
  const double norm2 = tm.x * tm.x + tm.y * tm.y + (L * tm.phi) * (L * tm.phi);
  CHECK(std::fabs(norm2 - 1.0) < 1e-12);
  // The modified C-item's face passes through c_o; the goal C-edge is the
  // modified C-edge of the face and the second contact.
  const CEdge g1 = arc.goal_cedge(-0.07);
  const CEdge g2 = CEdgeEstimator(face, second).at(-0.07);
  REQUIRE(g1.status == CStatus::ok);
  CHECK(g1.point == g2.point);
  const CEdge g0 = cedge(face.nominal_geometry(), second.nominal_geometry(), -0.07);
  CHECK(g1.point.y > g0.point.y + 0.01);  // moved up with the bottom
  CHECK(arc.item().face == face.geometry());
}
