// The usage example of docs/estimator.md ("Usage"), compiled and run. The
// lines between the two `// [usage]` markers are the document's, word for
// word: the CTest test "docs/estimator.md shows the usage example" compares
// them (tests/check_doc_example.cmake).
#include <catch2/catch.hpp>

#include <cmath>

// [usage]
#include <gur/fast.hpp>

// The estimator of one basic contact of the built-in task (vertex 0 of the
// moving object A on edge 5 of the static object B0), fed one observation.
bool estimate_left_wall(gur::fast::BoundedPoint& vertex, gur::fast::Bounded& beta_e) {
  using namespace gur::fast;
  const Task task = default_task();
  EstimatorCreated made = ContactEstimator::create(task, "B:A.v0-B0.e5");
  if (!made) return false;  // made.error and made.message say why
  ContactEstimator& est = *made.estimator;

  // Each observed contact configuration c_o = (x, y, φ): ok commits it; any
  // other status leaves the estimator unchanged (uncertain: ask gur::exact).
  const Config c_o{-0.17, -10.0, 0.0};
  if (est.observe(c_o) != EstimatorStatus::ok) return false;

  // Every estimate carries its a priori error bound.
  vertex = est.vertex_estimate();           // V_e in {W} (15), with its Euclidean bound
  beta_e = est.beta_e();                    // β_e (28)
  const CFace face = est.modified_cface();  // (31)–(33) at φ_o
  return face.status == CStatus::ok;
}
// [usage]

TEST_CASE("the usage example of docs/estimator.md estimates the contact vertex within its bound") {
  gur::fast::BoundedPoint v;
  gur::fast::Bounded b;
  REQUIRE(estimate_left_wall(v, b));
  // V = c_o + (−5, 0) = (−5.17, −10) is 0.03 inside the hole's left wall
  // x = −5.2: V_e is the centre of V_v ∩ E(0), halfway, (−5.185, −10).
  CHECK(std::fabs(v.p.x - (-5.185)) <= v.err + 1e-12);
  CHECK(v.p.y == -10.0);
  CHECK(v.err < 1e-12);
  CHECK(b.value == 0.0);
}
