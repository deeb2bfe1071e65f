// The hot path allocates nothing (estimator.hpp, "Hot path"): a
// counting global allocator around observe(), evaluate(), reset(), every
// accessor, the C-edge and C-arc objects and identification's span entry
// point.
//
// The counting allocator is tests/support/counting_allocator.cpp, linked
// into the whole gur_fast_tests program.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "counting_allocator.hpp"
#include "gur/fast/actual.hpp"
#include "gur/fast/angle.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/identify.hpp"
#include "gur/fast/task.hpp"
#include "test_estimator_util.hpp"

using namespace gur::fast;
using namespace estimator_test;

TEST_CASE("the counting allocator counts", "[alloc]") {
  // A direct call of the global function (a new-expression may be elided).
  const std::size_t before = gur_test::allocations();
  void* p = ::operator new(64);
  const std::size_t after = gur_test::allocations();
  ::operator delete(p);
  CHECK(after - before == 1);
}

TEST_CASE("the on-line hot path makes no heap allocation", "[alloc]") {
  // Construction may allocate (validation, the identifier's tables).
  const Task t = default_task();
  ContactEstimator b = make(t, kLeftWall);
  ContactEstimator a = make(t, kRightSide);
  ContactEstimator face = make(t, kBottomV1);
  ContactEstimator first = make(t, kRightWall);
  ContactEstimator second = make(t, Contact{ContactType::A, 3, 1, 0});
  // The same contacts under a sensing tolerance (SPEC §6): its path too.
  const EstimatorOptions noisy{{2e-3, 5e-6}};
  ContactEstimator bs = *ContactEstimator::create(t, kLeftWall, noisy).estimator;
  ContactEstimator as = *ContactEstimator::create(t, kRightSide, noisy).estimator;
  const ContactIdentifier id = *ContactIdentifier::create(t).identifier;
  const ContactIdentifier id_s = *ContactIdentifier::create(t, noisy).identifier;
  std::vector<ContactVerdict> verdicts(id.size());
  const Config good_b{-0.11, -1.0, 0.0};
  const Config good_a{0.15, -2.0, -0.001};
  const Config bad[] = {{NAN, 0.0, 0.0}, {-0.5, -5.0, 0.0}, {0.0, 0x1p600, 0.0}, {-0.1, -5.0, 0.0}};
  double sink = 0.0;
  int statuses = 0;

  const std::size_t before = gur_test::allocations();
  for (int round = 0; round < 3; ++round) {
    statuses += static_cast<int>(b.observe(good_b));
    statuses += static_cast<int>(a.observe(good_a));
    for (const Config& c : bad) {
      statuses += static_cast<int>(b.observe(c));
      statuses += static_cast<int>(a.observe(c));
      EstimatorStep step;
      statuses += static_cast<int>(b.observe(c, step));
      sink += b.evaluate(c).state.beta_e.value;
    }
    statuses += static_cast<int>(face.observe({0.0, -15.0, -0.02}));
    statuses += static_cast<int>(bs.observe(good_b)) + static_cast<int>(as.observe(good_a));
    for (const Config& c : bad) statuses += static_cast<int>(as.observe(c));
    sink += bs.evaluate(good_b).state.beta_e.value + as.evaluate(good_a).state.beta_e.value;
    for (const ContactEstimator* e : {&b, &a, &face}) {
      sink += e->beta_max().value.value + e->beta_m().value + e->beta_M().value +
              e->beta_e().value + e->vertex_estimate().p.x + e->vertex_estimate_T().h.value +
              e->vertex_radius().value + e->edge_psi().value + e->edge_d().value + e->d_f().value +
              e->geometry().edge_d + e->geometry_error().d + e->modified_cface().d.value +
              e->cface_at(0.01).d.value + e->last_observation().x + e->region().eps_v +
              e->edge().d_W.value + e->nominal_geometry().edge_d + e->nominal_geometry_error().d +
              static_cast<double>(e->observations()) + e->state().face_residual.err +
              static_cast<double>(e->has_estimate()) + e->features().edge.length +
              detail::prepared(*e).l0.value + static_cast<double>(e->contact().edge);
    }
    // The modified C-edge, C-arc and v_t.
    const CEdgeEstimator ce(b, face);
    sink += ce.at(-0.01).point.x;
    CArcEstimator arc(face, first, second, {0.02, -15.0, -0.05}, {0.0, -15.0, -0.08}, 40.0);
    statuses += static_cast<int>(arc.update());
    sink += arc.tangent({0.02, -15.0, -0.06}).x + arc.goal_cedge(-0.06).point.y +
            arc.item().face.edge_d + arc.arc().arc.alpha_start.value;
    // Identification, the non-allocating entry point and one contact.
    const IdentifySummary s = id.identify(good_b, verdicts);
    sink += static_cast<double>(id_s.identify(good_a, verdicts).compatible);
    sink += static_cast<double>(s.compatible) + id.classify(3, good_a).amount;
    // The exact reduction of an input angle, also inside identification.
    sink += reduce_two_pi(1e300).value + reduce_two_pi(-1e10).err;
    statuses += static_cast<int>(id.classify(3, {0.15, -2.0, 1e10}).verdict);
    b.reset();
    a.reset();
    bs.reset();
    as.reset();
    face.reset();
  }
  const std::size_t after = gur_test::allocations();

  CHECK(after - before == 0);
  CHECK(statuses > 0);
  CHECK(std::isfinite(sink));
}

TEST_CASE("long realized sequences allocate nothing, whether a pair narrows R_beta or not",
          "[alloc]") {
  // observe() either intersects R_β with the pairs of an observation or,
  // when both pairs certainly admit the whole committed range, keeps it
  // (estimator.cpp, pairs_keep_range): a long sequence of realized
  // observations takes both paths, and neither allocates.
  const Task t = default_task();
  const ActualTask actual = draw_actual_task(t, 20261213);
  for (const Contact& c : {kLeftWall, Contact{ContactType::A, 3, 1, 0}}) {
    ContactEstimator e = make(t, c);
    std::vector<Config> obs;
    for (int i = 0; i < 200; ++i) {
      const RealizedContact r =
          realize_contact(t, actual.task, c, -0.05 + 0.00025 * i, 0.05 + 0.0045 * i);
      if (r.ok) obs.push_back(r.c);
    }
    REQUIRE(obs.size() > 100);
    int narrowed = 0, kept = 0, accepted = 0;
    const std::size_t before = gur_test::allocations();
    for (const Config& co : obs) {
      const BetaSet old = e.beta_range().outer;
      accepted += e.observe(co) == EstimatorStatus::ok;
      if (e.beta_range().outer == old) {
        ++kept;
      } else {
        ++narrowed;
      }
    }
    const std::size_t after = gur_test::allocations();
    CHECK(after - before == 0);
    CHECK(accepted > 100);
    CHECK(narrowed > 0);
    CHECK(kept > 0);
  }
}
