// The sensing tolerance δ = (δ_p, δ_φ) of SPEC §6 (sensing.hpp and the
// estimator's options, docs/estimator.md "Sensing tolerance"):
//   * validate() refuses what SPEC §6 excludes, with a typed status, and the
//     factories refuse it as invalid_sensing;
//   * sensed_radius() is at least ε + ρ and exceeds it by at most its excess
//     (checked in long double);
//   * δ = 0 asked for explicitly is the estimator without options bit for bit;
//   * the case that shows why δ is needed: a reading 1 µm inside the actual
//     part is rejected at δ = 0 and accepted, and sound, at δ_p = 1 µm;
//   * soundness under noise: readings anywhere within δ of an actual contact
//     (its boundary included) are never rejected as inconsistent, and the
//     actual vertex and β stay in the regions; transactional and
//     deterministic at δ ≠ 0 too.
#include <catch2/catch.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <rapidcheck/catch.h>

#include "gur/fast/actual.hpp"
#include "gur/fast/contact_edge.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/identify.hpp"
#include "gur/fast/sensing.hpp"
#include "gur/fast/task.hpp"
#include "task_gen.hpp"
#include "test_estimator_util.hpp"

using namespace gur::fast;
using namespace estimator_test;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double u01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1p-53; }

using Bytes = std::array<unsigned char, sizeof(ContactEstimator)>;
Bytes bytes_of(const ContactEstimator& e) {
  Bytes b;
  std::memcpy(b.data(), &e, sizeof e);
  return b;
}

// A triangle A standing on its vertex v0 = (0, −5) on the top edge e2 of a
// rectangle B, (10, 0) → (−10, 0), whose outward normal is (0, 1); every
// ε = 0.05, ε_t = 0.01 (mm).
Task standing_triangle() {
  Task t;
  t.moving.vertices = {{0.0, -5.0}, {5.0, 5.0}, {-5.0, 5.0}};
  t.moving.eps = {0.05, 0.05, 0.05};
  t.moving.eps_t = {0.01, 0.01, 0.01};
  Polygon b;
  b.vertices = {{-10.0, -10.0}, {10.0, -10.0}, {10.0, 0.0}, {-10.0, 0.0}};
  b.eps = {0.05, 0.05, 0.05, 0.05};
  b.eps_t = {0.01, 0.01, 0.01, 0.01};
  t.statics.push_back(b);
  return t;
}

// One of the four kinds of δ a generator draws (compare/, docs/certification.md):
// zero, tiny, typical (a few µm and µrad at the default task's mm scale) and
// so large that nothing shrinks.
SensingTolerance draw_sensing(std::mt19937_64& g, int kind) {
  switch (kind) {
    case 0:
      return {};
    case 1:
      return {1e-9 * u01(g), 1e-12 * u01(g)};
    case 2:
      return {5e-3 * u01(g), 5e-6 * u01(g)};
    default:
      return {0.5 + u01(g), 0.2 + 0.3 * u01(g)};
  }
}

// c_a moved anywhere within δ, the boundary included (up to the rounding of
// the moved reading, kept inside by a relative 1e-12).
Config within(const Config& c, const SensingTolerance& s, std::mt19937_64& g) {
  const double k = 1.0 - 1e-12;
  const double r = (g() % 3 == 0 ? 1.0 : u01(g)) * s.delta_p * k;
  const double a = 2.0 * M_PI * u01(g);
  const double dphi =
      (g() % 3 == 0 ? (g() % 2 ? 1.0 : -1.0) : 2.0 * u01(g) - 1.0) * s.delta_phi * k;
  return {c.x + r * std::cos(a), c.y + r * std::sin(a), c.phi + dphi};
}

struct Outcome {
  std::string failure;
  int accepted = 0;
  int uncertain = 0;
};

// A sequence of readings within δ of realized actual contacts.
Outcome noisy_sequence(const Task& t, std::uint64_t seed, int kind, bool check_transactions) {
  Outcome out;
  std::mt19937_64 g(seed);
  const ActualTask actual = draw_actual_task(t, g);
  const std::vector<Contact> all = enumerate_contacts(t);
  const Contact c = all[g() % all.size()];
  const SensingTolerance s = draw_sensing(g, kind);
  EstimatorCreated made = ContactEstimator::create(t, c, EstimatorOptions{s});
  EstimatorCreated twin_made = ContactEstimator::create(t, c, EstimatorOptions{s});
  if (!made || !twin_made) {
    out.failure = "estimator refused: " + made.message;
    return out;
  }
  ContactEstimator& e = *made.estimator;
  ContactEstimator& twin = *twin_made.estimator;
  if (e.features().vertex.eps == 0.0 && e.features().edge.eps == 0.0 && is_zero(s)) return out;
  const int k = 1 + static_cast<int>(g() % 8);
  for (int i = 0; i < k; ++i) {
    const double phi = (2 * u01(g) - 1) * M_PI;
    const RealizedContact r = realize_contact(t, actual.task, c, phi, u01(g));
    if (!r.ok) continue;
    const Config co = within(r.c, s, g);
    std::ostringstream at;
    at.precision(17);
    at << "seed " << seed << " kind " << kind << " " << label(c) << " delta (" << s.delta_p << ", "
       << s.delta_phi << ") observation " << i << ": ";
    const Bytes before = bytes_of(e);
    const EstimatorStep predicted = e.evaluate(co);
    const EstimatorStatus st = e.observe(co);
    if (check_transactions) {
      if (st != predicted.status || twin.observe(co) != st || !same_bits(e.state(), twin.state())) {
        out.failure = at.str() + "observe() differs from evaluate() or from its twin";
        return out;
      }
      if (st != EstimatorStatus::ok && bytes_of(e) != before) {
        out.failure = at.str() + "a rejected observation changed the estimator";
        return out;
      }
    }
    if (st == EstimatorStatus::uncertain) {
      ++out.uncertain;
      continue;
    }
    if (st != EstimatorStatus::ok) {
      out.failure = at.str() + "an actual contact was rejected: " + to_string(st);
      return out;
    }
    ++out.accepted;
    VertexRegion widened = e.region();
    const Vec2 vw = r.vertex_W;
    const double slack =
        4.0 * kUnitRoundoff * (std::fabs(vw.x) + std::fabs(vw.y)) + std::fabs(r.residual);
    widened.eps_v += slack;
    widened.eps_e += slack;
    if (contains(widened, vw) == Membership::outside) {
      out.failure = at.str() + "the actual vertex is outside the region";
      return out;
    }
    if (!e.beta_range().outer.contains(r.beta)) {
      out.failure = at.str() + "the actual beta is not in R_beta";
      return out;
    }
  }
  return out;
}

}  // namespace

TEST_CASE(
    "sensing: validate refuses negative, non-finite and delta_phi >= pi/2 with a typed status",
    "[sensing]") {
  CHECK(validate(SensingTolerance{}) == SensingStatus::ok);
  CHECK(validate({-0.0, -0.0}) == SensingStatus::ok);
  CHECK(validate({1e-3, 1e-6}) == SensingStatus::ok);
  CHECK(validate({0.0, 1.5707963267948966}) == SensingStatus::ok);  // fl(π/2) < π/2
  CHECK(validate({0.0, std::nextafter(1.5707963267948966, 2.0)}) == SensingStatus::angle_too_large);
  CHECK(validate({0.0, 2.0}) == SensingStatus::angle_too_large);
  CHECK(validate({-1e-3, 0.0}) == SensingStatus::negative);
  CHECK(validate({0.0, -1e-9}) == SensingStatus::negative);
  CHECK(validate({kNaN, 0.0}) == SensingStatus::not_finite);
  CHECK(validate({0.0, kInf}) == SensingStatus::not_finite);
  CHECK(validate({-kInf, 0.0}) == SensingStatus::not_finite);
  CHECK(validate({1e-130, 0.0}) == SensingStatus::out_of_range);
  CHECK(validate({1e200, 0.0}) == SensingStatus::out_of_range);
  CHECK(std::string(to_string(SensingStatus::angle_too_large)) == "angle_too_large");
  CHECK(is_zero({-0.0, 0.0}));
  CHECK_FALSE(is_zero({0.0, 1e-300}));

  const Task t = default_task();
  const Contact c = enumerate_contacts(t).front();
  for (const SensingTolerance bad :
       {SensingTolerance{-1.0, 0.0}, SensingTolerance{0.0, kNaN}, SensingTolerance{0.0, 1.6}}) {
    const EstimatorCreated m = ContactEstimator::create(t, c, EstimatorOptions{bad});
    CHECK_FALSE(m);
    CHECK(m.error == EstimatorError::invalid_sensing);
    CHECK(std::string(to_string(m.error)) == "invalid_sensing");
    CHECK_FALSE(ContactEstimator::create(t, label(c), EstimatorOptions{bad}));
    CHECK_FALSE(ContactEstimator::from_features(contact_features(t, c), c, EstimatorOptions{bad}));
  }
}

TEST_CASE("sensing: sensed_radius is at least eps + rho and exceeds it by at most its excess",
          "[sensing]") {
  std::mt19937_64 g(12);
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::ldexp(1.0, static_cast<int>(g() % 40) - 20);
    const Vec2 q{(2 * u01(g) - 1) * scale, (2 * u01(g) - 1) * scale};
    const double eps = i % 7 == 0 ? 0.0 : u01(g) * scale * 1e-2;
    const SensingTolerance s{i % 5 == 0 ? 0.0 : u01(g) * scale * 1e-3,
                             i % 3 == 0 ? 0.0 : u01(g) * 1e-2};
    if (is_zero(s)) continue;
    const SensedRadius r = sensed_radius(eps, q, s);
    const long double h = std::hypot(static_cast<long double>(q.x), static_cast<long double>(q.y));
    const long double real = static_cast<long double>(eps) + s.delta_p +
                             (h + static_cast<long double>(eps)) * s.delta_phi;
    // long double evaluates `real` within a few of its own ulps (2⁻⁶⁴
    // relative), 2¹¹ times finer than the doubles checked.
    const long double slack = 8.0L * 0x1p-64L * real;
    INFO(i);
    REQUIRE(static_cast<long double>(r.radius) >= real - slack);
    REQUIRE(static_cast<long double>(r.radius) - real <=
            static_cast<long double>(r.excess) + slack);
    const long double rho =
        s.delta_p + (h + static_cast<long double>(eps)) * static_cast<long double>(s.delta_phi);
    REQUIRE(static_cast<long double>(r.rho) >= rho - 8.0L * 0x1p-64L * rho);
    REQUIRE(r.excess <= 1e-14 * r.radius + 1e-300);
  }
  const SensedRadius z = sensed_radius(0.05, {3.0, 4.0}, {});
  CHECK(z.radius == 0.05);
  CHECK(z.excess == 0.0);
}

TEST_CASE("sensing: the estimator's grown radii follow SPEC 6 for both contact types",
          "[sensing]") {
  const Task t = standing_triangle();
  const SensingTolerance s{1e-3, 1e-4};
  const EstimatorCreated b = ContactEstimator::create(t, "B:A.v0-B0.e2", EstimatorOptions{s});
  REQUIRE(b);
  const SensedRadii& rb = b.estimator->sensed_radii();
  CHECK(rb.active);
  // ρ_v = δ_p + (|q₀| + ε_v)·δ_φ with |q₀| = 5.
  CHECK(rb.eps_v == Approx(0.05 + 1e-3 + 5.05 * 1e-4).epsilon(1e-14));
  CHECK(rb.eps_a == 0.05);
  CHECK(rb.eps_b == 0.05);
  CHECK(rb.delta_phi == 0.0);
  const EstimatorCreated a = ContactEstimator::create(t, "A:A.e0-B0.v2", EstimatorOptions{s});
  REQUIRE(a);
  const SensedRadii& ra = a.estimator->sensed_radii();
  CHECK(ra.eps_v == 0.05);
  CHECK(ra.eps_a == Approx(0.05 + 1e-3 + 5.05 * 1e-4).epsilon(1e-14));
  CHECK(ra.eps_b == Approx(0.05 + 1e-3 + (std::sqrt(50.0) + 0.05) * 1e-4).epsilon(1e-14));
  CHECK(ra.eps_e == ra.eps_b);
  CHECK(ra.delta_phi == 1e-4);
  // β_max is the manufacturing tolerance's.
  const EstimatorCreated a0 = ContactEstimator::create(t, "A:A.e0-B0.v2");
  CHECK(a.estimator->beta_max().value.value == a0.estimator->beta_max().value.value);
  CHECK_FALSE(a0.estimator->sensed_radii().active);
}

TEST_CASE("sensing: delta = 0 asked for explicitly is the estimator without options bit for bit",
          "[sensing]") {
  rc::prop(
      "with options {0, 0} or {-0, -0} every status and state equals the estimator's without "
      "options bit for bit",
      [](std::uint64_t seed) {
        const Task t = *rc::gen::arbitrary<bool>() ? default_task() : *gur::testing::valid_task();
        std::mt19937_64 g(seed);
        const ActualTask actual = draw_actual_task(t, g);
        const std::vector<Contact> all = enumerate_contacts(t);
        const Contact c = all[g() % all.size()];
        EstimatorCreated m0 = ContactEstimator::create(t, c);
        EstimatorCreated m1 = ContactEstimator::create(t, c, EstimatorOptions{{0.0, 0.0}});
        EstimatorCreated m2 = ContactEstimator::create(t, c, EstimatorOptions{{-0.0, -0.0}});
        RC_ASSERT(m0 && m1 && m2);
        for (int i = 0; i < 10; ++i) {
          const RealizedContact r =
              realize_contact(t, actual.task, c, (2 * u01(g) - 1) * M_PI, u01(g));
          Config co = r.c;
          co.x += 1e-3 * (2 * u01(g) - 1);
          const EstimatorStatus s0 = m0.estimator->observe(co);
          RC_ASSERT(m1.estimator->observe(co) == s0);
          RC_ASSERT(m2.estimator->observe(co) == s0);
          RC_ASSERT(same_bits(m0.estimator->state(), m1.estimator->state()));
          RC_ASSERT(same_bits(m0.estimator->state(), m2.estimator->state()));
        }
      });
}

TEST_CASE(
    "sensing: a reading 1 um inside the actual part is rejected at delta = 0 and sound at "
    "delta_p = 1 um",
    "[sensing]") {
  // The actual B edge lies ε_e below the nominal one and the actual vertex
  // of A 0.99·ε_v above its nominal position: the actual contact puts the
  // nominal vertex 0.05 + 0.0495 below the nominal edge line, and a reading
  // 1 µm further down (inside the actual B) puts it 0.1005 away, beyond
  // ε_v + ε_e = 0.1.
  const Task t = standing_triangle();
  const double eps = 0.05;
  const double y_actual = 5.0 - eps - 0.99 * eps;  // c_a = (0, y_actual, 0)
  const Config c_o{0.0, y_actual - 1e-3, 0.0};
  const Vec2 actual_vertex_W{0.0, -eps};
  for (const char* contact : {"B:A.v0-B0.e2"}) {
    EstimatorCreated paper = ContactEstimator::create(t, contact);
    REQUIRE(paper);
    CHECK(paper.estimator->observe(c_o) == EstimatorStatus::inconsistent_vertex);
    for (const double dp : {1e-3, 2e-3, 1e-2}) {
      EstimatorCreated sensed =
          ContactEstimator::create(t, contact, EstimatorOptions{SensingTolerance{dp, 0.0}});
      REQUIRE(sensed);
      ContactEstimator& e = *sensed.estimator;
      INFO("delta_p " << dp);
      REQUIRE(e.observe(c_o) == EstimatorStatus::ok);
      CHECK(contains(e.region(), actual_vertex_W) != Membership::outside);
      CHECK(e.beta_range().outer.contains(0.0));
      // The modified C-face still passes through c_o (SPEC §4).
      CHECK(std::fabs(e.state().face_residual.value) <= e.state().face_residual.err);
    }
  }
}

TEST_CASE(
    "sensing: on the default task readings within delta of actual contacts are never "
    "rejected and keep the actual vertex and beta in the regions, every kind of delta",
    "[sensing]") {
  const Task def = default_task();
  for (int kind = 0; kind < 4; ++kind) {
    int failures = 0;
    int accepted = 0;
    int uncertain = 0;
    for (std::uint64_t i = 0; i < 1500; ++i) {
      const Outcome o = noisy_sequence(def, 7000 + i, kind, i % 4 == 0);
      accepted += o.accepted;
      uncertain += o.uncertain;
      if (!o.failure.empty() && ++failures <= 3) FAIL_CHECK(o.failure);
    }
    INFO("kind " << kind << ": " << accepted << " accepted, " << uncertain << " uncertain");
    CHECK(failures == 0);
    CHECK(accepted > 1000);
    CHECK(uncertain * 50 <= accepted);
  }
}

TEST_CASE(
    "sensing: on random tasks readings within delta of actual contacts are never rejected "
    "and keep the actual vertex and beta in the regions",
    "[sensing]") {
  rc::prop(
      "readings anywhere within delta of actual contacts are never rejected as inconsistent; "
      "the actual vertex stays in the region and the actual beta in R_beta; observe() is "
      "transactional and deterministic",
      [](std::uint64_t seed) {
        const Task t = *gur::testing::valid_task();
        const int kind = *rc::gen::inRange(0, 4);
        const Outcome o = noisy_sequence(t, seed, kind, true);
        RC_ASSERT(o.failure == std::string{});
      });
}

TEST_CASE(
    "sensing: a delta_phi so large that nothing shrinks leaves a type-A R_beta at "
    "[-beta_max, beta_max]",
    "[sensing]") {
  // δ_φ large on a type-A contact: every β of [−β_max, β_max] is within δ_φ
  // of a deviation the disks admit, so R_β stays [−β_max, β_max].
  const Task t = default_task();
  int unchanged = 0;
  for (const Contact& c : enumerate_contacts(t)) {
    if (c.type != ContactType::A) continue;
    EstimatorCreated m = ContactEstimator::create(t, c, EstimatorOptions{{0.0, 1.0}});
    REQUIRE(m);
    ContactEstimator& e = *m.estimator;
    const ActualTask actual = draw_actual_task(t, 3);
    const RealizedContact r = realize_contact(t, actual.task, c, 0.3, 0.5);
    REQUIRE(r.ok);
    const BetaRange before = e.beta_range();
    if (e.observe(r.c) != EstimatorStatus::ok) continue;
    CHECK(e.beta_range().outer == before.outer);
    CHECK(e.beta_range().inner == before.inner);
    ++unchanged;
  }
  CHECK(unchanged >= 4);
}

TEST_CASE(
    "sensing: edge_observation with the radii of the observation and no error is "
    "edge_observation bit for bit, and a radius error only widens",
    "[sensing]") {
  const Task t = default_task();
  std::mt19937_64 g(3);
  for (const Contact& c : enumerate_contacts(t)) {
    const PreparedContact p = prepare_contact(contact_features(t, c));
    for (int i = 0; i < 20; ++i) {
      const Config co{(2 * u01(g) - 1) * 30, (2 * u01(g) - 1) * 30, (2 * u01(g) - 1) * M_PI};
      const ObservedContact o = observe_contact(p, co);
      const EdgeObservation a = edge_observation(o);
      const EdgeObservation b = edge_observation(o, o.eps_e, o.eps_e, 0.0);
      for (const auto& [x, y] : {std::pair{a.a, b.a}, std::pair{a.b, b.b}}) {
        CHECK(x.kind == y.kind);
        CHECK(std::bit_cast<std::uint64_t>(x.outer_lo) == std::bit_cast<std::uint64_t>(y.outer_lo));
        CHECK(std::bit_cast<std::uint64_t>(x.outer_hi) == std::bit_cast<std::uint64_t>(y.outer_hi));
        CHECK(std::bit_cast<std::uint64_t>(x.inner_lo) == std::bit_cast<std::uint64_t>(y.inner_lo));
        CHECK(std::bit_cast<std::uint64_t>(x.xi.err) == std::bit_cast<std::uint64_t>(y.xi.err));
      }
      const EdgeObservation w = edge_observation(o, o.eps_e, o.eps_e, 1e-6);
      for (const auto& [x, y] : {std::pair{a.a, w.a}, std::pair{a.b, w.b}}) {
        CHECK(y.xi.err >= x.xi.err);
        CHECK(y.r_norm.value == x.r_norm.value);
        if (!y.outer_all && !x.outer_all) {
          CHECK(y.outer_lo <= x.outer_lo);
          CHECK(y.outer_hi >= x.outer_hi);
        }
      }
    }
  }
}

namespace {

// A physically realized actual contact (the vertex strictly inside the
// actual edge, the wedge on the free side), as tests/float/test_identify.cpp.
bool realize_free(const Task& t, const Task& actual, const Contact& c, std::mt19937_64& g,
                  RealizedContact& out) {
  for (int k = 0; k < 24; ++k) {
    const double phi = k < 12 ? (2 * u01(g) - 1) * 0.2 : (2 * u01(g) - 1) * M_PI;
    out = realize_contact(t, actual, c, phi, 0.02 + 0.96 * u01(g));
    if (out.ok && out.free_side) return true;
  }
  return false;
}

bool same_verdict(const ContactVerdict& a, const ContactVerdict& b) {
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  return a.contact == b.contact && a.verdict == b.verdict && a.test == b.test &&
         bits(a.amount) == bits(b.amount) && bits(a.threshold) == bits(b.threshold) &&
         a.region == b.region && bits(a.distance.value) == bits(b.distance.value) &&
         bits(a.distance.err) == bits(b.distance.err) && a.range == b.range &&
         bits(a.range_hull.lo) == bits(b.range_hull.lo) &&
         bits(a.range_hull.hi) == bits(b.range_hull.hi) && a.free_side == b.free_side &&
         bits(a.required.lo) == bits(b.required.lo) && bits(a.required.hi) == bits(b.required.hi);
}

}  // namespace

TEST_CASE("sensing: identification refuses a bad delta and is today's at delta = 0", "[sensing]") {
  const Task t = default_task();
  const IdentifierCreated bad = ContactIdentifier::create(t, EstimatorOptions{{0.0, 2.0}});
  CHECK_FALSE(bad);
  CHECK(bad.error == EstimatorError::invalid_sensing);
  const ContactIdentifier a = *ContactIdentifier::create(t).identifier;
  const ContactIdentifier b =
      *ContactIdentifier::create(t, EstimatorOptions{{-0.0, 0.0}}).identifier;
  std::mt19937_64 g(9);
  for (int i = 0; i < 300; ++i) {
    const Config c{(2 * u01(g) - 1) * 12, -20 * u01(g), (2 * u01(g) - 1) * 0.3};
    const std::vector<ContactVerdict> va = a.identify(c);
    const std::vector<ContactVerdict> vb = b.identify(c);
    REQUIRE(va.size() == vb.size());
    for (std::size_t k = 0; k < va.size(); ++k) REQUIRE(same_verdict(va[k], vb[k]));
  }
}

TEST_CASE("sensing: identification never excludes the actual contact read within delta",
          "[sensing][identify]") {
  rc::prop(
      "with readings anywhere within delta of a physically realized actual contact, "
      "identification built with delta never excludes that contact",
      [](std::uint64_t seed) {
        const Task t = *rc::gen::arbitrary<bool>() ? default_task() : *gur::testing::valid_task();
        std::mt19937_64 g(seed);
        const ActualTask a = draw_actual_task(t, g);
        const std::vector<Contact> all = enumerate_contacts(t);
        const Contact c = all[g() % all.size()];
        RealizedContact r;
        RC_PRE(realize_free(t, a.task, c, g, r));
        const ContactFeatures f = contact_features(t, c);
        RC_PRE(f.vertex.eps > 0.0 || f.edge.eps > 0.0);
        const SensingTolerance s = draw_sensing(g, *rc::gen::inRange(1, 4));
        const ContactIdentifier id = *ContactIdentifier::create(t, EstimatorOptions{s}).identifier;
        const Config co = within(r.c, s, g);
        for (const ContactVerdict& x : id.identify(co)) {
          RC_LOG() << explain(x) << "\n";
          if (x.contact == c) RC_ASSERT(x.verdict != Compatibility::excluded);
        }
      });
}
