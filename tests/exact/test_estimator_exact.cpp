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
  ex::ContactEstimator est(fast::default_task(), kBottom);
  CHECK(est.observations() == 0);
  CHECK_FALSE(est.has_estimate());
  CHECK(est.beta_e() == ex::Enclosure{0.0, 0.0});
  CHECK(est.geometry().vertex == est.nominal_geometry().vertex);
  ex::EstimatorStep s;
  REQUIRE(est.observe({0, -15, 0}, s) == ex::EstimatorStatus::ok);
  CHECK(est.observations() == 1);
  const ex::EstimatorState& st = est.state();
  CHECK(st.vertex.estimate_case == ex::EstimateCase::at_vertex);
  CHECK(st.beta_e.contains(0.0));
  CHECK(st.face_through_c_o);
  CHECK(st.face_residual.contains(0.0));
  // The estimated edge: normal (0, 1) (ψ_W = π/2 + β_e), through (5, −15):
  // d_W = −15 (within the outward rounding to doubles).
  CHECK(st.edge.d_W.contains(-15.0));
  CHECK(st.edge.d_W.width() < 1e-14);
  // The estimated vertex in {T} is (5, 0).
  CHECK(st.geometry.vertex.x.contains(5.0));
  CHECK(st.geometry.vertex.y.contains(0.0));
  CHECK(s.region == ex::RegionKind::nonempty);
  CHECK(s.range == ex::RangeKind::nonempty);
}

TEST_CASE("exact estimator: a rejected observation leaves the state unchanged") {
  ex::ContactEstimator est(fast::default_task(), kBottom);
  REQUIRE(est.observe({0, -15.02, 0.001}) == ex::EstimatorStatus::ok);
  const ex::EstimatorState before = est.state();
  // 0.2 below the bottom: the vertex region is empty.
  ex::EstimatorStep bad;
  CHECK(est.observe({0, -15.2, 0}, bad) == ex::EstimatorStatus::inconsistent_vertex);
  CHECK(bad.region == ex::RegionKind::empty);
  CHECK(bad.state.vertex.kind == ex::RegionKind::empty);  // this observation's stage
  CHECK(est.observations() == 1);
  CHECK(est.beta_m() == before.beta_range.beta_m);
  CHECK(est.beta_M() == before.beta_range.beta_M);
  CHECK(est.geometry().vertex.x == before.geometry.vertex.x);
  CHECK(est.geometry().edge_psi == before.geometry.edge_psi);
  CHECK(est.state().c_o == before.c_o);
  // A non-finite configuration.
  ex::EstimatorStep nan;
  CHECK(est.observe({NAN, 0, 0}, nan) == ex::EstimatorStatus::invalid_input);
  CHECK(nan.input == ex::InputStatus::not_finite);
  CHECK(est.observations() == 1);
  // evaluate() commits nothing; reset() returns to the start.
  const ex::EstimatorStep e = est.evaluate({-3, -15.01, 0});
  CHECK(e.status == ex::EstimatorStatus::ok);
  CHECK(e.state.observations == 2);
  CHECK(est.observations() == 1);
  est.reset();
  CHECK(est.observations() == 0);
  CHECK(est.beta_e() == ex::Enclosure{0.0, 0.0});
}

TEST_CASE("exact estimator: bad contacts are refused at construction") {
  CHECK_THROWS_AS(ex::ContactEstimator(fast::default_task(), {fast::ContactType::B, 9, 0, 0}),
                  std::invalid_argument);
  fast::ContactFeatures f;
  f.edge.a = {0, 0};
  f.edge.b = {0, 0};
  CHECK_THROWS_AS(ex::ContactEstimator(f), std::invalid_argument);
}

TEST_CASE("exact estimator: the modified C-face passes through the observed configuration") {
  rc::prop(
      "for every accepted observation the modified C-face at phi_o contains (x_o, y_o), "
      "exactly at phi_t, and its residual enclosure at phi_o contains 0",
      [] {
        const int which = uniform(0, 3);
        const fast::Contact c = which == 0 ? kBottom : (which == 1 ? kCorner : kSide);
        ex::ContactEstimator est(fast::default_task(), c);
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
          if (est.observe(cfg) != ex::EstimatorStatus::ok) continue;
          const ex::EstimatorState& st = est.state();
          RC_ASSERT(st.face_through_c_o);
          RC_ASSERT(st.face_residual.contains(0.0));
          RC_ASSERT(st.beta_range.verified);
        }
      });
}

TEST_CASE("exact estimator: copies are independent") {
  ex::ContactEstimator a(fast::default_task(), kBottom);
  REQUIRE(a.observe({0, -15.03, 0}) == ex::EstimatorStatus::ok);
  ex::ContactEstimator b = a;
  REQUIRE(b.observe({-5, -14.97, 0}) == ex::EstimatorStatus::ok);
  CHECK(a.observations() == 1);
  CHECK(b.observations() == 2);
}
