// gur::exact::Estimator: transactional observations, and the property of
// SPEC §4: the modified C-face of an observed contact passes through the
// observed configuration, exactly in the reference.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "gur/exact/estimator.hpp"
#include "gur/fast/task.hpp"

namespace ex = gur::exact;
namespace fast = gur::fast;

namespace {

int uniform(int lo, int hi) { return *rc::gen::resize(100, rc::gen::inRange(lo, hi)); }

const fast::Contact kBottom{fast::ContactType::B, 1, 4, 0};  // B:A.v1-B0.e4
const fast::Contact kCorner{fast::ContactType::A, 4, 0, 0};  // A:A.e0-B0.v4
const fast::Contact kSide{fast::ContactType::A, 3, 1, 0};    // A:A.e1-B0.v3

}  // namespace

TEST_CASE("exact estimator: a first observation on the peg's bottom at phi = 0") {
  ex::Estimator est(fast::default_task(), kBottom);
  CHECK(est.observations() == 0);
  CHECK(est.beta_range().beta_e == ex::Enclosure{0.0, 0.0});
  const ex::Step s = est.observe({0, -15, 0});
  REQUIRE(s.status == ex::Status::ok);
  CHECK(est.observations() == 1);
  CHECK(s.vertex.estimate_case == ex::EstimateCase::at_vertex);
  CHECK(s.beta_range.beta_e.contains(0.0));
  CHECK(s.passes_through_observed);
  CHECK(s.modified_residual.contains(0.0));
  // The estimated edge: normal (0, 1) (ψ_W = π/2 + β_e), through (5, −15):
  // d_W = −15.
  CHECK(s.edge.d_W.contains(-15.0));
  CHECK(s.edge.d_W.width() < 1e-14);  // rounded outward to doubles
  // The estimated vertex in {T} is (5, 0).
  CHECK(s.estimated.vertex.x.contains(5.0));
  CHECK(s.estimated.vertex.y.contains(0.0));
}

TEST_CASE("exact estimator: a rejected observation leaves the state unchanged") {
  ex::Estimator est(fast::default_task(), kBottom);
  REQUIRE(est.observe({0, -15.02, 0.001}).status == ex::Status::ok);
  const ex::BetaRange before = est.beta_range();
  const ex::EnclosedGeometry g = est.estimated();
  // 0.2 below the bottom: the vertex region is empty.
  const ex::Step bad = est.observe({0, -15.2, 0});
  CHECK(bad.status == ex::Status::inconsistent_vertex);
  CHECK(est.observations() == 1);
  const ex::BetaRange after = est.beta_range();
  CHECK(after.beta_m == before.beta_m);
  CHECK(after.beta_M == before.beta_M);
  CHECK(est.estimated().vertex.x == g.vertex.x);
  CHECK(est.estimated().edge_psi == g.edge_psi);
  // A non-finite configuration.
  const ex::Step nan = est.observe({NAN, 0, 0});
  CHECK(nan.status == ex::Status::invalid_input);
  CHECK(nan.input == ex::InputStatus::not_finite);
  CHECK(est.observations() == 1);
}

TEST_CASE("exact estimator: bad contacts are refused at construction") {
  CHECK_THROWS_AS(ex::Estimator(fast::default_task(), {fast::ContactType::B, 9, 0, 0}),
                  std::invalid_argument);
  fast::ContactFeatures f;
  f.edge.a = {0, 0};
  f.edge.b = {0, 0};
  CHECK_THROWS_AS(ex::Estimator(f), std::invalid_argument);
}

TEST_CASE("exact estimator: the modified C-face passes through the observed configuration") {
  rc::prop(
      "for every accepted observation the modified C-face at phi_o contains (x_o, y_o), "
      "exactly at phi_t, and its residual enclosure at phi_o contains 0",
      [] {
        const int which = uniform(0, 3);
        const fast::Contact c = which == 0 ? kBottom : (which == 1 ? kCorner : kSide);
        ex::Estimator est(fast::default_task(), c);
        const int n = uniform(1, 5);
        for (int i = 0; i < n; ++i) {
          const double phi = uniform(-30, 31) / 10000.0;
          const double off = uniform(-90, 91) / 1000.0;
          const double along = uniform(0, 101) / 10.0;
          fast::Config cfg;
          if (which == 0) {
            cfg = {-along + 0.2, -15 + off, phi};  // the corner along the bottom
          } else if (which == 1) {
            cfg = {0.2 + along, -15 + off, phi};  // the bottom edge on the corner
          } else {
            cfg = {0.2 + off, -along * 1.5, phi};  // the side sliding on the corner
          }
          const ex::Step s = est.observe(cfg);
          if (s.status != ex::Status::ok) continue;
          RC_ASSERT(s.passes_through_observed);
          RC_ASSERT(s.modified_residual.contains(0.0));
          RC_ASSERT(s.beta_range.verified);
        }
      });
}

TEST_CASE("exact estimator: copies are independent") {
  ex::Estimator a(fast::default_task(), kBottom);
  REQUIRE(a.observe({0, -15.03, 0}).status == ex::Status::ok);
  ex::Estimator b = a;
  REQUIRE(b.observe({-5, -14.97, 0}).status == ex::Status::ok);
  CHECK(a.observations() == 1);
  CHECK(b.observations() == 2);
}
