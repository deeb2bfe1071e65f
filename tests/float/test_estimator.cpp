// The on-line estimator (estimator.hpp): hand-worked sequences on the
// default peg-in-hole (type-B and type-A) with the expected statuses and
// values derived in the comments, every bad input's typed result, the
// factories' typed errors, and the status table.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "features.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/uncertainty.hpp"
#include "test_estimator_util.hpp"

using namespace gur::fast;
using namespace estimator_test;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using Bytes = std::array<unsigned char, sizeof(ContactEstimator)>;
Bytes bytes_of(const ContactEstimator& e) {
  Bytes b;
  std::memcpy(b.data(), &e, sizeof e);
  return b;
}

// |value − expected| ≤ tol, and the bound is honest and small.
void check_near(const Bounded& b, double expected, double tol = 1e-12) {
  INFO("value " << b.value << " ± " << b.err << ", expected " << expected);
  CHECK(std::fabs(b.value - expected) <= tol);
  CHECK(b.err <= tol);
}

}  // namespace

TEST_CASE("estimator, type-B: A.v0 against the hole's left wall, a hand-worked sequence",
          "[estimator]") {
  // The wall is B's edge 5, V_a = w5 = (−5.2, −15) → V_b = w6 = (−5.2, 0):
  // e = (0, 15), outward normal (1, 0) (ψ_W = 0), l₀ = 15, ε_e = ε_v = 0.05,
  // ε_te = 0.01. β_max (11): g = l₀ε_te − ε_te² − ε_e² = 0.1474 ≥ 0, the
  // tangent case, β_max = asin(2ε_e/l₀) = asin(0.1/15).
  ContactEstimator e = make(kLeftWall);
  const double beta_max = std::asin(0.1 / 15.0);
  CHECK(e.beta_max().kind == BetaMaxCase::tangent);
  check_near(e.beta_max().value, beta_max, 1e-13);
  CHECK(e.observations() == 0);
  CHECK_FALSE(e.has_estimate());
  CHECK(e.beta_e().value == 0.0);
  CHECK(e.beta_e().err == 0.0);
  // The nominal geometry of an axis-aligned edge is exact.
  CHECK(e.geometry() == contact_geometry(contact_features(default_task(), kLeftWall)));
  CHECK(e.geometry_error().normal == 0.0);
  CHECK(e.geometry_error().d == 0.0);

  SECTION("the sequence") {
    // 1. c_o = (−0.17, −10, 0): V = c_o + (−5, 0) = (−5.17, −10), 0.03 inside
    //    the hole: D = 0.03 > |ε_v − ε_e| = 0, so the centre is between V
    //    and its foot q = (−5.2, −10): V + (D/2)(q − V)/D = (−5.185, −10),
    //    radius (ε_v + ε_e − D)/2 = 0.035. R_β: the pair (V_a, V), r =
    //    (0.03, 5), allows [δ − ξ, δ + ξ] with δ = atan2(−15·0.03, 15·5) ≈
    //    −0.006, ξ = asin(0.1/|r|) ≈ 0.02: ⊇ [−β_max, β_max]; the pair
    //    (V_b, V), r = (0.03, −10), e·r < 0, δ = atan2(0.45, 150) ≈ 0.003,
    //    ξ ≈ 0.01: also ⊇. R_β stays [−β_max, β_max], β_e = 0 exactly.
    //    Estimated edge: normal ψ_W + 0 = 0, d_W = (1, 0)·V_e = −5.185;
    //    V_e in {T} = V_e − (x_o, y_o) = (−5.015, 0); the modified C-face at
    //    φ = 0: d_f = d_W − n·R(0)p_T = −5.185 + 5.015 = −0.17 = x_o.
    EstimatorStep step;
    REQUIRE(e.observe({-0.17, -10.0, 0.0}, step) == EstimatorStatus::ok);
    CHECK(step.region == RegionKind::nonempty);
    CHECK(step.range == RangeKind::nonempty);
    CHECK(e.observations() == 1);
    CHECK(e.vertex().estimate_case == EstimateCase::between);
    CHECK(std::fabs(e.vertex_estimate().p.x - (-5.185)) <= 1e-12);
    CHECK(e.vertex_estimate().p.y == -10.0);
    CHECK(e.vertex_estimate().err < 1e-12);
    check_near(e.vertex_radius(), 0.035);
    CHECK(e.beta_range().connected());
    CHECK(std::fabs(e.beta_m().value + beta_max) <= 1e-13);
    CHECK(std::fabs(e.beta_M().value - beta_max) <= 1e-13);
    CHECK(e.beta_e().value == 0.0);
    CHECK(e.beta_e().err < 1e-13);
    CHECK(std::fabs(e.edge_psi().value) <= e.edge_psi().err);
    check_near(e.edge_d(), -5.185);
    CHECK(std::fabs(e.vertex_estimate_T().p.p.x - (-5.015)) <= 1e-12);
    CHECK(std::fabs(e.vertex_estimate_T().p.p.y) <= 1e-12);
    check_near(e.vertex_estimate_T().h, 5.015);
    CHECK(e.modified_cface().status == CStatus::ok);
    check_near(e.d_f(), -0.17);
    CHECK(std::fabs(e.state().face_residual.value) <= e.state().face_residual.err);

    // 2. c_o = (−0.11, −1, 0): V = (−5.11, −1), D = 0.09 near the wall's top
    //    end: V_e = V + 0.045·(−1, 0) = (−5.155, −1), radius 0.005. The pair
    //    (V_a, V), r_a = (0.09, 14): δ_a = atan2(−15·0.09, 15·14), ξ_a =
    //    asin(0.1/|r_a|), and δ_a + ξ_a ≈ 0.000714 < β_max cuts R_β from
    //    above; the pair (V_b, V), r_b = (0.09, −1), e·r_b < 0: δ_b =
    //    atan2(1.35, 15), ξ_b = asin(0.1/|r_b|), δ_b − ξ_b ≈ −0.0100 <
    //    −β_max adds nothing. R_β = [−β_max, δ_a + ξ_a], β_e its midpoint.
    REQUIRE(e.observe({-0.11, -1.0, 0.0}, step) == EstimatorStatus::ok);
    const double upper = std::atan2(-1.35, 210.0) + std::asin(0.1 / std::hypot(0.09, 14.0));
    const double beta_e = 0.5 * (upper - beta_max);
    CHECK(e.observations() == 2);
    CHECK(std::fabs(e.beta_m().value + beta_max) <= 1e-13);
    CHECK(std::fabs(e.beta_M().value - upper) <= 1e-13);
    check_near(e.beta_e(), beta_e, 1e-13);
    CHECK(std::fabs(e.vertex_estimate().p.x - (-5.155)) <= 1e-12);
    CHECK(e.vertex_estimate().p.y == -1.0);
    check_near(e.vertex_radius(), 0.005);
    // Estimated edge (29): normal angle ψ_W + β_e = β_e through V_e.
    check_near(e.edge_psi(), beta_e, 1e-13);
    check_near(e.edge_d(), std::cos(beta_e) * -5.155 + std::sin(beta_e) * -1.0);
    // The estimated geometry: B's normal turned by β_e; the modified C-face
    // (33) passes through c_o: x_o cos β_e + y_o sin β_e = d_f(0).
    CHECK(std::fabs(e.geometry().edge_normal.x - std::cos(beta_e)) <= 1e-13);
    CHECK(std::fabs(e.geometry().edge_normal.y - std::sin(beta_e)) <= 1e-13);
    check_near(e.d_f(), -0.11 * std::cos(beta_e) - 1.0 * std::sin(beta_e));
    CHECK(std::fabs(e.state().face_residual.value) <= e.state().face_residual.err);

    // 3. c_o = (−0.5, −5, 0): V = (−5.5, −5) is D = 0.3 > ε_v + ε_e = 0.1 from
    //    the wall: V_v ∩ E(0) is empty. Rejected, state unchanged.
    const EstimatorState before = e.state();
    const Bytes bytes = bytes_of(e);
    REQUIRE(e.observe({-0.5, -5.0, 0.0}, step) == EstimatorStatus::inconsistent_vertex);
    CHECK(step.region == RegionKind::empty);
    CHECK(std::fabs(step.state.vertex.distance.value - 0.3) <= 1e-12);
    CHECK(bytes_of(e) == bytes);
    CHECK(same_bits(e.state(), before));

    // 4. c_o = (−0.1, −5, 0): V = (−5.1, −5) is D = 0.1 = ε_v + ε_e from the
    //    wall, up to rounding: the region is a single point in real
    //    arithmetic, and the float decision is within its bound: uncertain,
    //    rejected, state unchanged.
    REQUIRE(e.observe({-0.1, -5.0, 0.0}, step) == EstimatorStatus::uncertain);
    CHECK(step.region == RegionKind::uncertain);
    CHECK(bytes_of(e) == bytes);

    // 5. A non-finite configuration: invalid_input, state unchanged.
    REQUIRE(e.observe({kNaN, -5.0, 0.0}, step) == EstimatorStatus::invalid_input);
    CHECK(step.input == InputStatus::not_finite);
    CHECK(bytes_of(e) == bytes);

    // 6. c_o = (−0.2, −7.5, 0): V = (−5.2, −7.5) exactly on the wall, D = 0:
    //    the estimate is V itself, radius min(ε_v, ε_e) = 0.05; the pairs
    //    (r = (0, ±7.5), δ = 0, ξ = asin(0.1/7.5) > β_max) add nothing, so
    //    R_β and β_e are those of step 2.
    REQUIRE(e.observe({-0.2, -7.5, 0.0}, step) == EstimatorStatus::ok);
    CHECK(e.observations() == 3);
    CHECK(e.vertex_estimate().p == Vec2{-5.2, -7.5});
    check_near(e.vertex_radius(), 0.05);
    CHECK(e.beta_range().outer == before.beta_range.outer);
    CHECK(e.beta_range().inner == before.beta_range.inner);
    CHECK(std::fabs(e.beta_M().value - upper) <= 1e-13);
    check_near(e.beta_e(), beta_e, 1e-13);

    // reset() returns to the state after construction, bit for bit.
    e.reset();
    CHECK(same_bits(e.state(), make(kLeftWall).state()));
    CHECK(e.observations() == 0);
  }
}

TEST_CASE("estimator, type-A: the peg's right side against the hole's corner w3", "[estimator]") {
  // A's edge 1, v1 = (5, 0) → v2 = (5, 40) in {T}: normal (1, 0) (ψ_T = 0),
  // d_T = 5, l₀ = 40: tangent case, β_max = asin(0.1/40). B's vertex w3 =
  // (5.2, 0) in {W}.
  ContactEstimator e = make(kRightSide);
  const double beta_max = std::asin(0.1 / 40.0);
  check_near(e.beta_max().value, beta_max, 1e-13);

  // 1. c_o = (0.15, −2, 0): the edge placed at x = 5.15 from y = −2 to 38,
  //    D = 0.05 (foot (5.15, 0)): V_e = w3 + 0.025·(−1, 0) = (5.175, 0),
  //    radius 0.025. Pairs, e = (0, 40): (V_a, V), r_a = (0.05, 2), δ_a =
  //    atan2(−2, 80), ξ_a = asin(0.1/|r_a|) ≈ 0.05: ⊇ [−β_max, β_max];
  //    (V_b, V), r_b = (0.05, −38), e·r_b < 0: δ_b = atan2(2, 1520), ξ_b =
  //    asin(0.1/|r_b|), δ_b − ξ_b ≈ −0.00132 cuts from below, δ_b + ξ_b ≈
  //    0.0039 > β_max. R_β = [δ_b − ξ_b, β_max].
  //    Estimated edge in {T} (30) with V_e in {T} = (5.175 − 0.15, 0 + 2) =
  //    (5.025, 2): ψ_T + β_e = β_e, d_T = 5.025 cos β_e + 2 sin β_e. In {W}:
  //    ψ_W = ψ_T + φ + π + β_e, reduced: β_e − π; d_W = −5.175 cos β_e.
  //    The modified C-face (32) at φ = 0: n_W = −(cos β_e, sin β_e),
  //    d_f = n_W·V_e + d_T = −0.15 cos β_e + 2 sin β_e = n_W·(x_o, y_o).
  EstimatorStep step;
  REQUIRE(e.observe({0.15, -2.0, 0.0}, step) == EstimatorStatus::ok);
  const double lower = std::atan2(2.0, 1520.0) - std::asin(0.1 / std::hypot(0.05, 38.0));
  const double beta_e = 0.5 * (lower + beta_max);
  CHECK(std::fabs(e.vertex_estimate().p.x - 5.175) <= 1e-12);
  CHECK(e.vertex_estimate().p.y == 0.0);
  check_near(e.vertex_radius(), 0.025);
  CHECK(std::fabs(e.beta_m().value - lower) <= 1e-13);
  CHECK(std::fabs(e.beta_M().value - beta_max) <= 1e-13);
  check_near(e.beta_e(), beta_e, 1e-13);
  check_near(e.edge_psi(), beta_e, 1e-13);  // in {T} for type-A
  check_near(e.edge_d(), 5.025 * std::cos(beta_e) + 2.0 * std::sin(beta_e));
  check_near(e.edge().psi_W, beta_e - M_PI, 1e-13);
  check_near(e.edge().d_W, -5.175 * std::cos(beta_e));
  // (16) is for type-B only.
  CHECK(e.vertex_estimate_T().p.err == kInf);
  // The estimated geometry: B's vertex estimate in {W}, A's normal turned.
  CHECK(std::fabs(e.geometry().vertex.x - 5.175) <= 1e-12);
  CHECK(std::fabs(e.geometry().edge_normal.x - std::cos(beta_e)) <= 1e-13);
  CHECK(std::fabs(e.geometry().edge_normal.y - std::sin(beta_e)) <= 1e-13);
  check_near(e.d_f(), -0.15 * std::cos(beta_e) + 2.0 * std::sin(beta_e));
  CHECK(std::fabs(e.state().face_residual.value) <= e.state().face_residual.err);
  // The C-face at another φ is the modified one there (the estimates are
  // fixed in their own frames): it is cface() of the estimated geometry.
  const CFace f = e.cface_at(0.1);
  REQUIRE(f.status == CStatus::ok);
  CHECK(f.d.value == cface(e.geometry(), 0.1, e.geometry_error()).d.value);

  // 2. c_o = (0, −2, 0): the edge at x = 5, w3 is D = 0.2 from it: rejected.
  const Bytes bytes = bytes_of(e);
  REQUIRE(e.observe({0.0, -2.0, 0.0}, step) == EstimatorStatus::inconsistent_vertex);
  CHECK(bytes_of(e) == bytes);

  // 3. c_o = (0.12, 3, 0): the edge runs from V_a = (5.12, 3) up, so w3 is
  //    beyond its start: D = |w3 − V_a| = hypot(0.08, 3) ≈ 3.001 > 0.1.
  REQUIRE(e.observe({0.12, 3.0, 0.0}, step) == EstimatorStatus::inconsistent_vertex);
  CHECK(bytes_of(e) == bytes);
  // 4. c_o = (0.12, −3, 0): edge at x = 5.12, D = 0.08 (foot (5.12, 0)):
  //    V_e = w3 + 0.04·(−1, 0) = (5.16, 0); the pair (V_b, V), r_b =
  //    (0.08, −37): δ_b − ξ_b = atan2(3.2, 1480) − asin(0.1/|r_b|) ≈
  //    −0.000541 > the first lower end: R_β shrinks from below.
  REQUIRE(e.observe({0.12, -3.0, 0.0}, step) == EstimatorStatus::ok);
  const double lower2 = std::atan2(3.2, 1480.0) - std::asin(0.1 / std::hypot(0.08, 37.0));
  CHECK(lower2 > lower);
  CHECK(std::fabs(e.beta_m().value - lower2) <= 1e-13);
  CHECK(std::fabs(e.beta_M().value - beta_max) <= 1e-13);
  check_near(e.beta_e(), 0.5 * (lower2 + beta_max), 1e-13);
  CHECK(std::fabs(e.vertex_estimate().p.x - 5.16) <= 1e-12);
  CHECK(e.observations() == 2);
}

TEST_CASE("estimator: every bad configuration gets invalid_input with its reason, never a NaN",
          "[estimator]") {
  struct Bad {
    Config c;
    InputStatus why;
  };
  const Bad bad[] = {
      {{kNaN, -5.0, 0.0}, InputStatus::not_finite},
      {{-0.2, kNaN, 0.0}, InputStatus::not_finite},
      {{-0.2, -5.0, kNaN}, InputStatus::not_finite},
      {{kInf, -5.0, 0.0}, InputStatus::not_finite},
      {{-0.2, -kInf, 0.0}, InputStatus::not_finite},
      {{-0.2, -5.0, kInf}, InputStatus::not_finite},
      {{0x1p501, -5.0, 0.0}, InputStatus::out_of_range},
      {{-0.2, -0x1p600, 0.0}, InputStatus::out_of_range},
      {{-0.2, -5.0, 1e-300}, InputStatus::out_of_range},
      {{4.9e-324, -5.0, 0.0}, InputStatus::out_of_range},
      {{-0.2, -5.0, 0x1p520}, InputStatus::out_of_range},
  };
  for (const Contact& c : {kLeftWall, kRightSide}) {
    ContactEstimator e = make(c);
    REQUIRE(e.observe(c.type == ContactType::B ? Config{-0.17, -10.0, 0.0}
                                               : Config{0.15, -2.0, 0.0}) == EstimatorStatus::ok);
    const Bytes bytes = bytes_of(e);
    for (const Bad& b : bad) {
      INFO(label(c) << " at (" << b.c.x << ", " << b.c.y << ", " << b.c.phi << ")");
      EstimatorStep step;
      CHECK(e.observe(b.c, step) == EstimatorStatus::invalid_input);
      CHECK(step.status == EstimatorStatus::invalid_input);
      CHECK(step.input == b.why);
      CHECK_FALSE(has_nan(step.state));
      CHECK(bytes_of(e) == bytes);
      CHECK(e.evaluate(b.c).status == EstimatorStatus::invalid_input);
    }
    CHECK_FALSE(has_nan(e.state()));
  }
}

TEST_CASE("estimator: rejected and accepted steps hold no NaN, before and after observations",
          "[estimator]") {
  ContactEstimator e = make(kLeftWall);
  // Before any observation: zeros and +∞ bounds, no NaN.
  CHECK_FALSE(has_nan(e.state()));
  for (const Config& c :
       {Config{-0.17, -10.0, 0.0}, Config{-0.5, -5.0, 0.0}, Config{-0.1, -5.0, 0.0},
        Config{-0.11, -1.0, 0.3}, Config{1e9, -1e9, 1e100}}) {
    const EstimatorStep s = e.evaluate(c);
    CHECK_FALSE(has_nan(s.state));
    e.observe(c);
    CHECK_FALSE(has_nan(e.state()));
  }
}

// V_e in {T} is stored as a point; its polar form (h, γ) is computed by the
// accessor. It must be what to_frame_T() gives for the committed c_o and V_e
// (type-B), and the refused value (zeros, +∞ bounds) for type-A and before
// any observation, bit for bit.
TEST_CASE("estimator: vertex_estimate_T() equals to_frame_T(c_o, V_e) bit for bit", "[estimator]") {
  const auto bits = [](const PointInT& p) {
    std::vector<std::uint64_t> b;
    for (double x : {p.p.p.x, p.p.p.y, p.p.err, p.h.value, p.h.err, p.gamma.value, p.gamma.err}) {
      b.push_back(std::bit_cast<std::uint64_t>(x));
    }
    return b;
  };
  PointInT refused;
  refused.p.err = refused.h.err = refused.gamma.err = std::numeric_limits<double>::infinity();
  for (const Contact& k : {kLeftWall, kRightWall, kBottomV1, kRightSide}) {
    ContactEstimator e = make(k);
    CHECK(bits(e.vertex_estimate_T()) == bits(refused));
    int accepted = 0;
    for (const Config& c :
         {Config{-0.17, -10.0, 0.0}, Config{-0.11, -1.0, 0.0}, Config{-0.11, -1.0, 0.003},
          Config{0.17, -10.0, -0.002}, Config{0.0, -14.9, 0.001}, Config{0.1, -14.95, 0.0},
          Config{1e9, -1e9, 1e100}}) {
      if (e.observe(c) != EstimatorStatus::ok) continue;
      ++accepted;
      const PointInT expected = k.type == ContactType::B
                                    ? to_frame_T(e.last_observation(), e.vertex_estimate())
                                    : refused;
      CHECK(bits(e.vertex_estimate_T()) == bits(expected));
      CHECK(bits(e.vertex_estimate_T()) ==
            bits(k.type == ContactType::B ? vertex_estimate_in_T(e.vertex(), e.last_observation())
                                          : refused));
    }
    CHECK(accepted > 0);
  }
}

// The estimator computes V_v ∩ E(0) through a private entry that checks
// only what observe_contact() placed (the rest was checked when the contact
// was prepared). Its ContactVertex must be contact_vertex(observe_contact(f,
// c_o)) bit for bit, for accepted regions and for placed points out of the
// observation range alike (features near 2⁵⁰⁰, where the placement leaves
// the range although every input is in it).
TEST_CASE("estimator: its contact vertex is contact_vertex(observe_contact(c_o)) bit for bit",
          "[estimator]") {
  const double big = 0x1p499;
  const ContactFeatures far_b =
      gur::testing::features_b({big, 0.0}, 0.05, {big, -1.0}, {big, 10.0}, 0.05, 0.01);
  const ContactFeatures far_a = gur::testing::features(ContactType::A, {big, 0.0}, 0.05,
                                                       {big, -1.0}, {big, 10.0}, 0.05, 0.01);
  std::vector<ContactFeatures> fs{far_b, far_a};
  for (const Contact& k : {kLeftWall, kRightWall, kBottomV1, kRightSide}) {
    fs.push_back(contact_features(default_task(), k));
  }
  std::vector<Config> cs{{-0.17, -10.0, 0.0}, {-0.11, -1.0, 0.003}, {0.17, -10.0, -0.002},
                         {0.1, -14.95, 0.0},  {0.0, 0.0, 0.0},      {big, 0.0, 0.0},
                         {0x1p500, 0.0, 0.0}, {0.0, 0.0, 3.0},      {-0x1p500, 3.0, 1.0},
                         {-big, -big, -0.5},  {1e9, -1e9, 1e100}};
  std::mt19937_64 g(20261214);
  // Near the hole's walls and bottom, where the default contacts can hold.
  std::uniform_real_distribution<double> dx(-0.25, 0.25), y(-15.0, 0.0), phi(-0.01, 0.01);
  for (int i = 0; i < 200; ++i) cs.push_back({dx(g), y(g), phi(g)});
  int refused_placed = 0, nonempty = 0, accepted = 0;
  for (const ContactFeatures& f : fs) {
    EstimatorCreated made = ContactEstimator::from_features(f);
    REQUIRE(made);
    ContactEstimator& e = *made.estimator;
    for (const Config& c : cs) {
      const ObservedContact o = observe_contact(f, c);
      if (o.input != InputStatus::ok) continue;  // the vertex stage is not reached
      INFO("features type " << (f.type == ContactType::B ? "B" : "A") << " at (" << c.x << ", "
                            << c.y << ", " << c.phi << ")");
      const ContactVertex expected = contact_vertex(o);
      if (expected.input != InputStatus::ok) ++refused_placed;
      if (expected.kind == RegionKind::nonempty) ++nonempty;
      CHECK(vertex_bits(e.evaluate(c).state.vertex) == vertex_bits(expected));
      if (e.observe(c) == EstimatorStatus::ok) {
        ++accepted;
        CHECK(vertex_bits(e.vertex()) == vertex_bits(expected));
      }
    }
  }
  CHECK(refused_placed == 2);  // both far contacts at (2⁵⁰⁰, 0, 0) leave the range
  CHECK(nonempty > 20);
  CHECK(accepted > 10);
}

TEST_CASE("estimator factories: typed errors that name what is wrong", "[estimator]") {
  const Task t = default_task();
  SECTION("contacts out of range") {
    struct Case {
      Contact c;
      const char* says;
    };
    const Case cases[] = {
        {{ContactType::B, 9, 5, 0},
         "vertex 9 of the moving object does not exist (it has 4 vertices)"},
        {{ContactType::B, 0, 8, 0}, "edge 8 of static object 0 does not exist (it has 8 edges)"},
        {{ContactType::B, 0, 5, 3},
         "static object 3 does not exist (the task has 1 static object)"},
        {{ContactType::A, 0, 4, 0}, "edge 4 of the moving object does not exist (it has 4 edges)"},
        {{ContactType::A, 42, 0, 0},
         "vertex 42 of static object 0 does not exist (it has 8 vertices)"},
    };
    for (const Case& k : cases) {
      const EstimatorCreated made = ContactEstimator::create(t, k.c);
      CHECK_FALSE(made);
      CHECK(made.error == EstimatorError::contact_out_of_range);
      CHECK_THAT(made.message, Catch::Contains(k.says));
      CHECK_THAT(made.message, Catch::Contains(label(k.c)));
    }
  }
  SECTION("an invalid task") {
    Task bad = t;
    std::reverse(bad.moving.vertices.begin(), bad.moving.vertices.end());  // clockwise
    const EstimatorCreated made = ContactEstimator::create(bad, kLeftWall);
    CHECK(made.error == EstimatorError::invalid_task);
    CHECK_THAT(made.message, Catch::StartsWith("invalid task: moving"));
    Task neg = t;
    neg.statics[0].eps[3] = -1.0;
    CHECK(ContactEstimator::create(neg, kLeftWall).error == EstimatorError::invalid_task);
  }
  SECTION("labels") {
    const EstimatorCreated ok = ContactEstimator::create(t, "B:A.v0-B0.e5");
    REQUIRE(ok);
    CHECK(ok.estimator->contact() == kLeftWall);
    const EstimatorCreated bad = ContactEstimator::create(t, "B:A.v0-B0");
    CHECK(bad.error == EstimatorError::invalid_label);
    CHECK_THAT(bad.message, Catch::Contains("\"B:A.v0-B0\" does not parse"));
    CHECK(ContactEstimator::create(t, "B:A.v0-B7.e5").error ==
          EstimatorError::contact_out_of_range);
  }
  SECTION("refused features") {
    ContactFeatures f = contact_features(t, kLeftWall);
    f.edge.b = f.edge.a;
    const EstimatorCreated made = ContactEstimator::from_features(f, kLeftWall);
    CHECK(made.error == EstimatorError::invalid_features);
    CHECK_THAT(made.message, Catch::Contains("degenerate_edge"));
    f = contact_features(t, kLeftWall);
    f.vertex.eps = kNaN;
    CHECK(ContactEstimator::from_features(f).error == EstimatorError::invalid_features);
    f = contact_features(t, kLeftWall);
    const EstimatorCreated good = ContactEstimator::from_features(f, kLeftWall);
    REQUIRE(good);
    CHECK(same_bits(good.estimator->state(), make(kLeftWall).state()));
  }
  CHECK(std::string(to_string(EstimatorError::invalid_label)) == "invalid_label");
}

TEST_CASE("estimator status names and precedence", "[estimator]") {
  CHECK(std::string(to_string(EstimatorStatus::ok)) == "ok");
  CHECK(std::string(to_string(EstimatorStatus::inconsistent_vertex)) == "inconsistent_vertex");
  CHECK(std::string(to_string(EstimatorStatus::inconsistent_beta)) == "inconsistent_beta");
  CHECK(std::string(to_string(EstimatorStatus::invalid_input)) == "invalid_input");
  CHECK(std::string(to_string(EstimatorStatus::uncertain)) == "uncertain");
  using I = InputStatus;
  using G = RegionKind;
  using R = RangeKind;
  using F = CStatus;
  CHECK(detail::observation_status(I::ok, G::nonempty, R::nonempty, F::ok) == EstimatorStatus::ok);
  CHECK(detail::observation_status(I::ok, G::single_point, R::nonempty, F::ok) ==
        EstimatorStatus::ok);
  CHECK(detail::observation_status(I::not_finite, G::empty, R::empty, F::ok) ==
        EstimatorStatus::invalid_input);
  CHECK(detail::observation_status(I::ok, G::nonempty, R::nonempty, F::invalid_input) ==
        EstimatorStatus::invalid_input);
  CHECK(detail::observation_status(I::ok, G::empty, R::empty, F::ok) ==
        EstimatorStatus::inconsistent_vertex);
  // Certain findings before uncertain ones.
  CHECK(detail::observation_status(I::ok, G::uncertain, R::empty, F::ok) ==
        EstimatorStatus::inconsistent_beta);
  CHECK(detail::observation_status(I::ok, G::empty, R::uncertain, F::ok) ==
        EstimatorStatus::inconsistent_vertex);
  CHECK(detail::observation_status(I::ok, G::uncertain, R::nonempty, F::ok) ==
        EstimatorStatus::uncertain);
  CHECK(detail::observation_status(I::ok, G::nonempty, R::uncertain, F::ok) ==
        EstimatorStatus::uncertain);
  CHECK(detail::observation_status(I::ok, G::nonempty, R::nonempty, F::uncertain) ==
        EstimatorStatus::uncertain);
}

TEST_CASE("estimator: evaluate() is pure and observe() commits exactly its state", "[estimator]") {
  ContactEstimator e = make(kLeftWall);
  const Config c{-0.11, -1.0, 0.0};
  const Bytes before = bytes_of(e);
  const EstimatorStep s1 = e.evaluate(c);
  const EstimatorStep s2 = e.evaluate(c);
  CHECK(bytes_of(e) == before);
  CHECK(same_bits(s1.state, s2.state));
  REQUIRE(e.observe(c) == EstimatorStatus::ok);
  CHECK(same_bits(e.state(), s1.state));
  CHECK(e.state().beta_range.observations == e.observations());
}

TEST_CASE("estimator: copies are independent values", "[estimator]") {
  ContactEstimator a = make(kLeftWall);
  ContactEstimator b = a;
  REQUIRE(a.observe({-0.11, -1.0, 0.0}) == EstimatorStatus::ok);
  CHECK(b.observations() == 0);
  CHECK(a.observations() == 1);
  b = a;
  CHECK(same_bits(a.state(), b.state()));
}
