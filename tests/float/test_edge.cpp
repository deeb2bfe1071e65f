// The contact edge (17)–(30): per-observation pair bounds, the accumulated
// R_β, its emptiness, β_e and the estimated edge, with the errata of (20),
// (21)–(22), (24) and (30).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "features.hpp"
#include "gur/fast/beta_max.hpp"
#include "gur/fast/contact_edge.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/task.hpp"
#include "gur/fast/uncertainty.hpp"

using namespace gur::fast;
using gur::testing::features_b;

namespace {

void check_value(const Bounded& b, double expected, double max_err = 1e-13) {
  INFO(b.value << " ± " << b.err << ", expected " << expected);
  CHECK(std::fabs(b.value - expected) <= b.err);
  CHECK(b.err <= max_err);
}

// Whether some line of direction angle θ meets the three disks: by Helly in
// one dimension, iff every pair satisfies |n·(P_j − P_i)| ≤ r_i + r_j.
bool line_meets_disks(double theta, Vec2 p1, double r1, Vec2 p2, double r2, Vec2 p3, double r3) {
  const Vec2 n{-std::sin(theta), std::cos(theta)};
  auto ok = [&n](Vec2 a, double ra, Vec2 b, double rb) {
    return std::fabs(dot(n, b - a)) <= ra + rb;
  };
  return ok(p1, r1, p2, r2) && ok(p1, r1, p3, r3) && ok(p2, r2, p3, r3);
}

// The range after observations of a type-B contact at the identity.
RangeUpdate observe_once(const BetaRange& r, Vec2 v, double eps_v, Vec2 a, Vec2 b, double eps_e,
                         double eps_te) {
  const ObservedContact o = observe_contact(features_b(v, eps_v, a, b, eps_e, eps_te), Config{});
  return update(r, edge_observation(o));
}

}  // namespace

TEST_CASE("contact edge (20)-(23): peg-in-hole, vertex in the middle of the wall", "[edge]") {
  // A's vertex 1 at c_o = (0.2, −7.5, 0) touches the wall (5.2, 0) → (5.2, −15)
  // at its midpoint. Pair A: r = (0, −7.5) along e = (0, −15): δ = 0,
  // ξ = arcsin(0.1/7.5) = 0.0133337283; pair B: r = (0, 7.5), δ = 0 (mod π),
  // the same ξ. Both are looser than β_max = arcsin(1/150) = 0.0066667161,
  // so R_β = [−β_max, β_max] and β_e = 0.
  const Task t = default_task();
  const ObservedContact o =
      observe_contact(contact_features(t, {ContactType::B, 1, 3, 0}), {0.2, -7.5, 0.0});
  const BetaMax bm = beta_max(o);
  const EdgeObservation obs = edge_observation(o);
  CHECK(obs.a.kind == PairKind::bounds);
  CHECK(obs.b.kind == PairKind::bounds);
  check_value(obs.a.delta, 0.0);
  check_value(obs.b.delta, 0.0);
  check_value(obs.a.xi, std::asin(0.1 / 7.5));
  const RangeUpdate up = update(BetaRange::initial(bm), obs);
  CHECK(up.kind == RangeKind::nonempty);
  CHECK(up.range.connected());
  check_value(up.range.beta_m(), -0.0066667160503704);
  check_value(up.range.beta_M(), 0.0066667160503704);
  check_value(up.range.beta_e(), 0.0);
  CHECK(up.range.observations == 1);
}

TEST_CASE("erratum (20): R_beta = [-beta_m, beta_M] excludes the nominal orientation",
          "[edge][errata]") {
  // (21) defines β_m = max(−β_max, β_min^A, β_min^B), already the lower end;
  // (20) then writes R_β = [−β_m, β_M]. On the observation above β_m =
  // −β_max, so the printed range is [β_max, β_max] = {0.0066667}: it
  // excludes β = 0, which is the actual β when the actual geometry is the
  // nominal one (a realization inside every tolerance). The definition
  // gives [β_m, β_M] ∋ 0, and (28) β_e = (β_M + β_m)/2 agrees with it.
  const Task t = default_task();
  const ObservedContact o =
      observe_contact(contact_features(t, {ContactType::B, 1, 3, 0}), {0.2, -7.5, 0.0});
  const RangeUpdate up = update(BetaRange::initial(beta_max(o)), edge_observation(o));
  const double bm = up.range.beta_m().value;
  const double bM = up.range.beta_M().value;
  const double printed_lo = -bm;
  CHECK(printed_lo > 0.0);
  CHECK_FALSE((printed_lo <= 0.0 && 0.0 <= bM));
  CHECK(up.range.outer.contains(0.0));
  check_value(up.range.beta_e(), 0.5 * (bm + bM));
}

TEST_CASE("contact edge: an off-centre vertex tightens R_beta", "[edge]") {
  // Edge (0,0) → (10,0), ε_e = ε_v = 0.05, ε_te = 0.01: β_max = arcsin(0.01)
  // = 0.010000166674 (g = 0.1 − 0.0001 − 0.0025 > 0). V = (2, 0.08).
  // Pair A: r = (2, 0.08), e×r = 0.8, e·r = 20: δ_A = atan(0.04) =
  // 0.039978687, ξ_A = arcsin(0.1/2.0015994) = 0.049980820.
  // Pair B: r = (−8, 0.08), e×r = 0.8, e·r = −80: δ_B = atan(−0.01) =
  // −0.0099996667, ξ_B = arcsin(0.1/8.0004) = 0.012499698.
  // R_β = [max(−0.0100002, δ_A − ξ_A, δ_B − ξ_B), min(0.0100002, δ_A + ξ_A,
  // δ_B + ξ_B)] = [−0.010000167, 0.0025000313].
  const ObservedContact o =
      observe_contact(features_b({2, 0.08}, 0.05, {0, 0}, {10, 0}, 0.05, 0.01), Config{});
  const EdgeObservation obs = edge_observation(o);
  check_value(obs.a.delta, 0.039978687123290);
  check_value(obs.a.xi, std::asin(0.1 / std::hypot(2.0, 0.08)));
  check_value(obs.b.delta, -0.0099996666866652);
  check_value(obs.b.xi, std::asin(0.1 / std::hypot(8.0, 0.08)));
  const RangeUpdate up = update(BetaRange::initial(beta_max(o)), obs);
  CHECK(up.kind == RangeKind::nonempty);
  check_value(up.range.beta_m(), -std::asin(0.01));
  check_value(up.range.beta_M(), -0.0099996666866652 + std::asin(0.1 / std::hypot(8.0, 0.08)));
  check_value(up.range.beta_e(), 0.5 * (up.range.beta_m().value + up.range.beta_M().value));
}

TEST_CASE("erratum (24): arcsin of the normalized cross product is delta only when e.r >= 0",
          "[edge][errata]") {
  // The B pair of the case above, read literally (e = V_b − V_a as defined,
  // r = V − V_b): arcsin(e×r/(|e||r|)) = arcsin(0.8/80.004) = +0.0099997,
  // the opposite of δ_B = −0.0099997 (e·r = −80 < 0). The printed range
  // (21)–(22) then becomes [−0.0025, 0.0100002] and excludes β = −0.008,
  // although a line at β = −0.008 meets all three disks (checked pairwise,
  // Helly) and lies within β_max. Reading "in an analogous way" with the
  // reversed edge vector V_a − V_b gives arcsin(−0.8/80.004) = δ_B: that
  // reading agrees (for a vertex that projects before V_b's end).
  const Vec2 e{10, 0};
  const Vec2 rb{-8, 0.08};
  const double literal = std::asin(cross(e, rb) / (std::hypot(e.x, e.y) * std::hypot(rb.x, rb.y)));
  const double reversed =
      std::asin(cross(-1.0 * e, rb) / (std::hypot(e.x, e.y) * std::hypot(rb.x, rb.y)));
  const ObservedContact o =
      observe_contact(features_b({2, 0.08}, 0.05, {0, 0}, {10, 0}, 0.05, 0.01), Config{});
  const EdgeObservation obs = edge_observation(o);
  CHECK(literal > 0.0);
  CHECK(std::fabs(literal + obs.b.delta.value) < 1e-15);
  CHECK(std::fabs(reversed - obs.b.delta.value) <= obs.b.delta.err + 1e-16);
  const double xi_b = obs.b.xi.value;
  const double printed_lo = std::max({-std::asin(0.01), obs.a.beta_min.value, literal - xi_b});
  const double beta = -0.008;
  CHECK(beta < printed_lo);
  CHECK(line_meets_disks(beta, {0, 0}, 0.05, {10, 0}, 0.05, {2, 0.08}, 0.05));
  const RangeUpdate up = update(BetaRange::initial(beta_max(o)), obs);
  CHECK(up.range.inner.contains(beta));
  // The A pair with the vertex behind V_a: e = (10, 0), V = (−1, 0.5),
  // e·r = −10 < 0: δ_A = atan(5/−10) = −0.46364761, the printed arcsin gives
  // +0.46364761. (The line through V_a and V has orientation −0.4636 mod π.)
  // There |r| = 1.118 > ε_e + ε_v = 0.1 forces D = |r| > ε_e + ε_v: the vertex
  // region is empty, so on observations consistent with the vertex model
  // the printed A pair is right; it is the B pair that needs the reversal.
  const ObservedContact behind =
      observe_contact(features_b({-1, 0.5}, 0.05, {0, 0}, {10, 0}, 0.05), Config{});
  const EdgeObservation ob2 = edge_observation(behind);
  check_value(ob2.a.delta, -0.46364760900080615);
  CHECK(std::asin(5.0 / (10.0 * std::hypot(1.0, 0.5))) > 0.46);
  CHECK(contact_vertex(behind).kind == RegionKind::empty);
}

TEST_CASE("erratum (21)-(22): without the modulo-pi copies a short edge loses orientations",
          "[edge][errata]") {
  // Short edge (0,0) → (0.06, 0), ε_e = ε_v = 0.05, ε_te = 0: the length case,
  // sin²(β_max/2) = 0.0025/0.0036, β_max = 2·arcsin(0.8333) = 1.9702 (113°).
  // V = 0.101·(cos 80°, sin 80°) = (0.017539, 0.099466): D = 0.099466 ≤ 0.1,
  // the vertex region is not empty.
  // Pair A: |r| = 0.101, δ_A = 80° = 1.39626, ξ_A = arcsin(0.1/0.101) = 1.42996:
  //   principal [−0.03370, 2.82622], copy k = −1: [−3.17529, −0.31537].
  // Pair B: r = (−0.042462, 0.099466), |r| = 0.108150, δ_B = atan(0.0059679/
  //   −0.0025477) = −1.16732, ξ_B = arcsin(0.1/0.108150) = 1.18010:
  //   principal [−2.34742, 0.01278], copy k = +1: [0.79417, 3.15437].
  // Within [−β_max, β_max]: R_β = [−1.97022, −0.31537] ∪ [−0.03370, 0.01278]
  // ∪ [0.79417, 1.97022]. The printed max/min of the principal ends gives
  // only [−0.03370, 0.01278], excluding β = ±1.0, whose lines meet all
  // three disks.
  const double ang = 80.0 * M_PI / 180.0;
  const Vec2 v{0.101 * std::cos(ang), 0.101 * std::sin(ang)};
  const ObservedContact o =
      observe_contact(features_b(v, 0.05, {0, 0}, {0.06, 0}, 0.05, 0.0), Config{});
  REQUIRE(contact_vertex(o).kind == RegionKind::nonempty);
  const BetaMax bm = beta_max(o);
  CHECK(bm.kind == BetaMaxCase::length);
  check_value(bm.value, 2.0 * std::asin(std::sqrt(0.0025 / 0.0036)));
  const EdgeObservation obs = edge_observation(o);
  const RangeUpdate up = update(BetaRange::initial(bm), obs);
  CHECK(up.kind == RangeKind::nonempty);
  CHECK(up.range.outer.n == 3);
  CHECK_FALSE(up.range.connected());
  const double printed_lo = std::max({-bm.value.value, obs.a.beta_min.value, obs.b.beta_min.value});
  const double printed_hi = std::min({bm.value.value, obs.a.beta_max.value, obs.b.beta_max.value});
  CHECK(std::fabs(printed_lo + 0.03370) < 1e-5);
  CHECK(std::fabs(printed_hi - 0.01278) < 1e-5);
  for (double beta : {-1.0, 1.0}) {
    CHECK(line_meets_disks(beta, {0, 0}, 0.05, {0.06, 0}, 0.05, v, 0.05));
    CHECK_FALSE((printed_lo <= beta && beta <= printed_hi));
    CHECK(up.range.inner.contains(beta));
  }
  // And a β outside R_β really has no line through the three disks.
  CHECK_FALSE(line_meets_disks(-0.2, {0, 0}, 0.05, {0.06, 0}, 0.05, v, 0.05));
  CHECK_FALSE(up.range.outer.contains(-0.2));
}

TEST_CASE("contact edge: no bound from a pair when |r| <= eps_e + eps_v", "[edge]") {
  // V = (0.03, 0.04): |r_A| = 0.05 ≤ 0.1: no bound from (V_a, V).
  const ObservedContact o =
      observe_contact(features_b({0.03, 0.04}, 0.05, {0, 0}, {10, 0}, 0.05), Config{});
  const EdgeObservation obs = edge_observation(o);
  CHECK(obs.a.kind == PairKind::no_bound);
  CHECK(obs.a.outer_all);
  CHECK(obs.a.inner_all);
  CHECK(obs.b.kind == PairKind::bounds);
  // |r| = ε_e + ε_v up to rounding: V = (0.06, 0.08), |r| = 0.1: uncertain;
  // the outer set is then unconstrained by that pair (sound either way).
  const EdgeObservation tie = edge_observation(
      observe_contact(features_b({0.06, 0.08}, 0.05, {0, 0}, {10, 0}, 0.05), Config{}));
  CHECK(tie.a.kind == PairKind::uncertain);
  CHECK(tie.a.outer_all);
  // The vertex exactly on V_a: r = 0, no bound.
  const EdgeObservation at_a =
      edge_observation(observe_contact(features_b({0, 0}, 0.05, {0, 0}, {10, 0}, 0.05), Config{}));
  CHECK(at_a.a.kind == PairKind::no_bound);
}

TEST_CASE("contact edge: several observations accumulate, and an inconsistent one empties R_beta",
          "[edge]") {
  const BetaRange r0 = BetaRange::initial(beta_max(10.0, 0.05, 0.01));
  CHECK(r0.observations == 0);
  check_value(r0.beta_e(), 0.0, 0.0);  // exactly 0 before any observation
  const RangeUpdate u1 = observe_once(r0, {2, 0.08}, 0.05, {0, 0}, {10, 0}, 0.05, 0.01);
  // Mirror image V = (8, 0.08): R = [−0.0025000313, 0.010000167].
  const RangeUpdate u2 = observe_once(u1.range, {8, 0.08}, 0.05, {0, 0}, {10, 0}, 0.05, 0.01);
  CHECK(u2.kind == RangeKind::nonempty);
  CHECK(u2.range.observations == 2);
  const double half = -0.0099996666866652 + std::asin(0.1 / std::hypot(8.0, 0.08));
  check_value(u2.range.beta_m(), -half);
  check_value(u2.range.beta_M(), half);
  check_value(u2.range.beta_e(), 0.0);
  CHECK(u2.range.width().value < u1.range.width().value);
  // V = (5, 0.6): δ_A = atan(6/50) = 0.1194, ξ_A = 0.0199: the pair allows
  // only [0.0996, 0.1393], disjoint from R_β: certainly empty.
  const RangeUpdate u3 = observe_once(u2.range, {5, 0.6}, 0.05, {0, 0}, {10, 0}, 0.05, 0.01);
  CHECK(u3.kind == RangeKind::empty);
  CHECK(u3.range.outer.empty());
  // update() is pure: the range passed in is untouched and can be kept.
  CHECK(u2.range.observations == 2);
  CHECK(u2.range.kind() == RangeKind::nonempty);
}

TEST_CASE("contact edge (29): the estimated edge of a type-B contact", "[edge]") {
  // Wall (5.2, 0) → (5.2, −15): outward normal (−1, 0), ψ_W = π. Estimate
  // V_e = (5.2, −5), β_e = 0: d_W = −5.2 (the line x = 5.2). In {T} at
  // c_o = (0.2, −5, 0): ψ_T = ψ_W − φ − π = 0, V_e in {T} = (5, 0), d_T = 5.
  const Task t = default_task();
  const Config c_o{0.2, -5.0, 0.0};
  const ObservedContact o = observe_contact(contact_features(t, {ContactType::B, 1, 3, 0}), c_o);
  const ContactVertex cv = contact_vertex(o);
  const EstimatedEdge e = estimated_edge(o, {0.0, 0.0}, cv.estimate);
  REQUIRE(e.input == InputStatus::ok);
  check_value(e.psi_W, M_PI);
  check_value(e.d_W, -5.2);
  check_value(e.psi_T, 0.0);
  check_value(e.d_T, 5.0);
  // β_e = 0.01: the line turns about V_e: d_W = cos(π + 0.01)·5.2 + sin(π + 0.01)·(−5).
  const EstimatedEdge e2 = estimated_edge(o, {0.01, 0.0}, cv.estimate);
  check_value(e2.d_W, std::cos(M_PI + 0.01) * 5.2 + std::sin(M_PI + 0.01) * -5.0);
}

TEST_CASE("erratum (30): d_T must use the estimated vertex expressed in {T}", "[edge][errata]") {
  // Type-A: A's edge 1, (5, 0) → (5, 40) in {T} (outward normal (1, 0),
  // ψ_T = 0, d_T = 5), against B's vertex 3 = (5.2, 0), at c_o = (0.2, −10, 0).
  // V_e = (5.2, 0) in {W} (D = 0), β_e = 0. The definition: the line in {T}
  // through V_e expressed in {T}, R(0)ᵀ((5.2, 0) − (0.2, −10)) = (5, 10):
  // d_Te = 5 (the nominal edge, as it must be with β_e = 0 and D = 0). The
  // printed (30) uses the {W} coordinates: 5.2·cos 0 + 0·sin 0 = 5.2.
  // Consequence for (32): d_fe = x_ve cos ψ_We + y_ve sin ψ_We + d_Te with
  // ψ_We = ψ_T + φ + π = π: with d_Te = 5, d_fe = −5.2 + 5 = −0.2 = n_We·c_o
  // (the modified C-face passes through the observed configuration, SPEC
  // §4); with the printed 5.2, d_fe = 0 ≠ −0.2.
  const Task t = default_task();
  const Config c_o{0.2, -10.0, 0.0};
  const ObservedContact o = observe_contact(contact_features(t, {ContactType::A, 3, 1, 0}), c_o);
  const ContactVertex cv = contact_vertex(o);
  const EstimatedEdge e = estimated_edge(o, {0.0, 0.0}, cv.estimate);
  check_value(e.psi_T, 0.0);
  check_value(e.d_T, 5.0);
  check_value(e.psi_W, M_PI);
  const double printed =
      cv.estimate.p.x * std::cos(e.psi_T.value) + cv.estimate.p.y * std::sin(e.psi_T.value);
  CHECK(std::fabs(printed - 5.2) < 1e-13);
  const Vec2 nW{std::cos(e.psi_W.value), std::sin(e.psi_W.value)};
  const double through_c = dot(nW, c_o.position());
  CHECK(std::fabs(dot(nW, cv.estimate.p) + e.d_T.value - through_c) < 1e-12);
  CHECK(std::fabs(dot(nW, cv.estimate.p) + printed - through_c) > 0.1);
}

TEST_CASE("contact edge: bad inputs get a typed result and never a NaN", "[edge]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ObservedContact bad =
      observe_contact(features_b({2, nan}, 0.05, {0, 0}, {10, 0}, 0.05), Config{});
  const EdgeObservation obs = edge_observation(bad);
  CHECK(obs.input == InputStatus::not_finite);
  const BetaRange r0 = BetaRange::initial(beta_max(10.0, 0.05, 0.01));
  const RangeUpdate up = update(r0, obs);
  CHECK(up.input == InputStatus::not_finite);
  CHECK(up.range == r0);
  const ObservedContact good =
      observe_contact(features_b({2, 0.08}, 0.05, {0, 0}, {10, 0}, 0.05), Config{});
  const EstimatedEdge e = estimated_edge(good, {nan, 0.0}, {{2, 0.08}, 0.0});
  CHECK(e.input == InputStatus::not_finite);
  CHECK_FALSE(std::isnan(e.d_W.value));
  CHECK(estimated_edge(bad, {0.0, 0.0}, {{2, 0.08}, 0.0}).input == InputStatus::not_finite);
  const PairBound p = pair_bound({0, 0}, {10, 0}, {0, 0}, 0.0, {nan, 0}, 0.0, 0.05, 0.05);
  CHECK(p.kind == PairKind::uncertain);
  CHECK(p.outer_all);
  CHECK_FALSE(std::isnan(p.delta.value));
  // An invalid β_max gives the whole circle outer and nothing certain inside.
  const BetaRange whole = BetaRange::initial(beta_max(nan, 0.05, 0.01));
  CHECK(whole.outer.contains(3.14159));
  CHECK(whole.kind() == RangeKind::uncertain);
  CHECK(std::string(to_string(RangeKind::empty)) == "empty");
}
