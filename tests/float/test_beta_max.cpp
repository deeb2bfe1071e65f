// β_max (10)–(11): hand-worked cases of each case of (11), the unbounded
// case, the case boundaries, degenerate and bad inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "gur/fast/beta_max.hpp"
#include "gur/fast/task.hpp"

using namespace gur::fast;

namespace {
// |value − expected| ≤ err, and err small.
void check_value(const BetaMax& b, double expected, double max_err = 1e-14) {
  INFO("value " << b.value.value << " ± " << b.value.err << ", expected " << expected);
  CHECK(std::fabs(b.value.value - expected) <= b.value.err);
  CHECK(b.value.err <= max_err);
}
}  // namespace

TEST_CASE("beta_max (11) first case: the peg-in-hole wall", "[beta_max]") {
  // Hole wall, edge 3 of the default task: (5.2, 0) → (5.2, −15), l₀ = 15,
  // ε_e = 0.05, ε_te = 0.01. Tangent margin g = l₀ε_te − ε_te² − ε_e²
  // = 0.15 − 0.0001 − 0.0025 = 0.1474 ≥ 0, so the tangent case:
  // β_max = arcsin(2·0.05/15) = arcsin(1/150) = 1/150 + (1/150)³/6 + …
  // = 0.0066667160503704.
  const Task t = default_task();
  const BetaMax b = beta_max(edge_feature(t.statics[0], 3));
  REQUIRE(b.input == InputStatus::ok);
  CHECK(b.kind == BetaMaxCase::tangent);
  check_value(b, 0.0066667160503704);
  CHECK(std::fabs(b.tangent_margin.value - 0.1474) <= 1e-15);
}

TEST_CASE("beta_max (11) second case: the length tolerance binds", "[beta_max]") {
  // l₀ = 10, ε_e = 1, ε_te = 0: g = −1 < 0. sin²(β/2) = (1 − 0)/(10·10) so
  // β_max = 2·arcsin(0.1) = 0.20033484232311968 — below the tangent bound
  // arcsin(0.2) = 0.2013579207903308, as it must (fewer realizations).
  const BetaMax b = beta_max(10.0, 1.0, 0.0);
  CHECK(b.kind == BetaMaxCase::length);
  check_value(b, 0.20033484232311968);
  CHECK(b.value.value < std::asin(0.2));
}

TEST_CASE("beta_max: l0 = 2 eps_e is still bounded (60 degrees)", "[beta_max]") {
  // l₀ = 2ε_e = 2, ε_te = 0: the first case has no meaning (the tangent
  // point is at length 0), the second gives sin²(β/2) = 1/(2·2) = 1/4,
  // β_max = 2·30° = π/3. The validator's "orientation_unbounded" warning
  // (l₀ ≤ 2ε_e) does not mean kind == unbounded.
  const BetaMax b = beta_max(2.0, 1.0, 0.0);
  CHECK(b.kind == BetaMaxCase::length);
  check_value(b, M_PI / 3.0);
  // l₀ < 2ε_e, ε_te = 0.25: L = 1.5 − 0.5 = 1, sin² = (1 − 1/16)/(1.5·1) = 0.625,
  // β_max = 2·asin(√0.625) = 1.8234765819369751 (over 90°).
  const BetaMax c = beta_max(1.5, 1.0, 0.25);
  CHECK(c.kind == BetaMaxCase::length);
  check_value(c, 1.8234765819369751);
}

TEST_CASE("beta_max: unbounded when l0 <= eps_e + eps_te", "[beta_max]") {
  // l₀ = 0.5 ≤ 0.75 + 0.25: every orientation (β_max = π).
  const BetaMax b = beta_max(0.5, 0.75, 0.25);
  CHECK(b.kind == BetaMaxCase::unbounded);
  check_value(b, M_PI);
  // l₀ < 2ε_te: the length may be zero.
  CHECK(beta_max(0.4, 0.25, 0.25).kind == BetaMaxCase::unbounded);
  // A zero-length edge with zero radii: margin exactly 0 (computed exactly),
  // still unbounded (l₀ ≤ ε_e + ε_te holds with equality).
  CHECK(beta_max(0.0, 0.0, 0.0).kind == BetaMaxCase::unbounded);
}

TEST_CASE("beta_max: at the case boundary the two formulas agree and the kind is uncertain",
          "[beta_max]") {
  // ε_te = 1, ε_e = 2, l₀ = 5: g = 5 − 1 − 4 = 0 exactly. Both cases give the
  // same value: arcsin(4/5) = 0.9272952180016122 and 2·arcsin(√(3/15))
  // = 2·arcsin(√0.2) = 0.9272952180016122. The float margin is 0 with a
  // positive bound, so the kind is uncertain and the value encloses both.
  const BetaMax b = beta_max(5.0, 2.0, 1.0);
  CHECK(b.kind == BetaMaxCase::uncertain);
  check_value(b, 0.9272952180016122);
  // Slightly off the boundary each side decides.
  CHECK(beta_max(5.001, 2.0, 1.0).kind == BetaMaxCase::tangent);
  CHECK(beta_max(4.999, 2.0, 1.0).kind == BetaMaxCase::length);
}

TEST_CASE("beta_max: near the unbounded threshold the kind is uncertain and pi is enclosed",
          "[beta_max]") {
  // l₀ = ε_e + ε_te exactly (0.5 + 0.5 = 1): the margin is computed exactly
  // (two-sum), 0, so unbounded is decided. With l₀ known only within 10⁻¹⁵
  // (as for a length computed from coordinates) the same margin is within
  // its bound: uncertain, and the enclosure holds π.
  CHECK(beta_max(1.0, 0.5, 0.5).kind == BetaMaxCase::unbounded);
  const BetaMax b = beta_max(1.0, 0.5, 0.5, 1e-15);
  CHECK(b.kind == BetaMaxCase::uncertain);
  CHECK(std::fabs(b.value.value - M_PI) <= b.value.err);
  // ε_e = 0.75, ε_te = 0.25 and l₀ one ulp above their sum: bounded (the
  // margin 2⁻⁵² is exact), g = 0.25(0.75 + δ) − 0.5625 < 0: the length case
  // with sin²(β/2) = 0.5/((1 + δ)(0.5 + δ)) ≈ 1 − 3δ, so β_max is within
  // ~10⁻⁸ of π: the arcsin argument is within rounding of 1, the bound must
  // stay finite and honest.
  const BetaMax c = beta_max(std::nextafter(1.0, 2.0), 0.75, 0.25);
  CHECK(c.kind == BetaMaxCase::length);
  CHECK(std::isfinite(c.value.err));
  CHECK(c.value.value + c.value.err >= 3.14);
}

TEST_CASE("beta_max: zero radii", "[beta_max]") {
  // ε_e = ε_te = 0: no deviation at all; g = 0 exactly with zero bound.
  const BetaMax b = beta_max(3.0, 0.0, 0.0);
  CHECK(b.kind == BetaMaxCase::tangent);
  CHECK(b.value.value == 0.0);
  CHECK(b.value.err <= 1e-300);
  // ε_te = ε_e: the length is unconstrained in effect; g = ε(l₀ − ε) − ε²
  // = ε(l₀ − 2ε) > 0 for l₀ > 2ε: the tangent case arcsin(2ε/l₀).
  const BetaMax c = beta_max(10.0, 0.5, 0.5);
  CHECK(c.kind == BetaMaxCase::tangent);
  check_value(c, std::asin(0.1));
}

TEST_CASE("beta_max: bad inputs get a typed result and never a NaN", "[beta_max]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(beta_max(nan, 0.1, 0.0).input == InputStatus::not_finite);
  CHECK(beta_max(10.0, inf, 0.0).input == InputStatus::not_finite);
  CHECK(beta_max(10.0, 0.1, nan).input == InputStatus::not_finite);
  CHECK(beta_max(10.0, -0.1, 0.0).input == InputStatus::negative_radius);
  CHECK(beta_max(-10.0, 0.1, 0.0).input == InputStatus::negative_radius);
  CHECK(beta_max(10.0, 0.1, 0.2).input == InputStatus::tolerance_exceeds_radius);
  CHECK(beta_max(0x1p600, 0.1, 0.0).input == InputStatus::out_of_range);
  CHECK(beta_max(10.0, 0x1p-500, 0.0).input == InputStatus::out_of_range);
  for (const BetaMax& b : {beta_max(nan, 0.1, 0.0), beta_max(10.0, -1.0, 0.0)}) {
    CHECK(b.value.value == 0.0);
    CHECK(std::isinf(b.value.err));
    CHECK_FALSE(std::isnan(b.tangent_margin.value));
  }
  EdgeFeature e;
  e.a = e.b = {1.0, 2.0};
  e.eps = 0.1;
  CHECK(beta_max(e).input == InputStatus::degenerate_edge);
  CHECK(std::string(to_string(BetaMaxCase::length)) == "length");
}
