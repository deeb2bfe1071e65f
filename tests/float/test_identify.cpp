// Contact identification (identify.hpp): hand-worked verdicts on the
// default peg-in-hole, each test's exclusion with its amount, soundness over
// random tasks and actual geometries (the actual contact is never
// excluded), and that far-away contacts are excluded.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <rapidcheck/catch.h>

#include "gur/fast/actual.hpp"
#include "gur/fast/angle.hpp"
#include "gur/fast/identify.hpp"
#include "gur/fast/task.hpp"
#include "task_gen.hpp"
#include "test_estimator_util.hpp"

using namespace gur::fast;
using namespace estimator_test;

namespace {

ContactIdentifier make_identifier(const Task& t) {
  IdentifierCreated made = ContactIdentifier::create(t);
  REQUIRE(made);
  return *made.identifier;
}

const ContactVerdict& find(const std::vector<ContactVerdict>& v, const Contact& c) {
  const auto it =
      std::find_if(v.begin(), v.end(), [&](const ContactVerdict& x) { return x.contact == c; });
  REQUIRE(it != v.end());
  return *it;
}

std::set<std::string> not_excluded(const std::vector<ContactVerdict>& v) {
  std::set<std::string> out;
  for (const ContactVerdict& x : v) {
    if (x.verdict != Compatibility::excluded) out.insert(label(x.contact));
  }
  return out;
}

// D = the distance of the nominal vertex placed at c from the nominal edge
// segment placed at c, in long double (independent of the float path).
long double nominal_distance(const Task& t, const Contact& c, const Config& cfg) {
  using LD = long double;
  const ContactFeatures f = contact_features(t, c);
  const LD cs = std::cos(static_cast<LD>(cfg.phi));
  const LD sn = std::sin(static_cast<LD>(cfg.phi));
  auto place_l = [&](Vec2 p, LD& x, LD& y) {
    x = cfg.x + cs * p.x - sn * p.y;
    y = cfg.y + sn * p.x + cs * p.y;
  };
  LD vx, vy, ax, ay, bx, by;
  if (c.type == ContactType::B) {
    place_l(f.vertex.p, vx, vy);
    ax = f.edge.a.x, ay = f.edge.a.y, bx = f.edge.b.x, by = f.edge.b.y;
  } else {
    vx = f.vertex.p.x, vy = f.vertex.p.y;
    place_l(f.edge.a, ax, ay);
    place_l(f.edge.b, bx, by);
  }
  const LD ex = bx - ax, ey = by - ay, rx = vx - ax, ry = vy - ay;
  const LD tt = std::clamp((rx * ex + ry * ey) / (ex * ex + ey * ey), LD(0), LD(1));
  return std::hypot(rx - tt * ex, ry - tt * ey);
}

}  // namespace

TEST_CASE("identify: A.v0 against the left wall at φ = 0 on the default task", "[identify]") {
  // c_o = (−0.2, −5, 0): A.v0 = (−5.2, −5) is on the wall w5→w6, and A's
  // left side x = −5.2 (y from −5 to 35) passes through the corner w6 =
  // (−5.2, 0). Both contacts are compatible: for A.v0 the wedge of A (rays
  // (1, 0) and (0, 1)) lies on the free side of the wall (normal (1, 0)) at
  // β = 0; for w6 the wedge of B (rays (−1, 0) and (0, −1)) lies on the free
  // side of A's left side (normal (−1, 0)) at β = 0. Every other vertex is
  // farther than ε_v + ε_e = 0.1 from the other edge.
  const Task t = default_task();
  const ContactIdentifier id = make_identifier(t);
  REQUIRE(id.size() == 64);
  const std::vector<ContactVerdict> v = id.identify({-0.2, -5.0, 0.0});
  REQUIRE(v.size() == 64);
  CHECK(not_excluded(v) == std::set<std::string>{"B:A.v0-B0.e5", "A:A.e3-B0.v6"});
  const ContactVerdict& wall = find(v, kLeftWall);
  CHECK(wall.verdict == Compatibility::compatible);
  CHECK(wall.free_side == FreeSide::fits);
  CHECK(wall.distance.value == 0.0);
  CHECK(wall.interior_angle == Approx(M_PI / 2));
  CHECK(find(v, kLeftSide).verdict == Compatibility::compatible);
  // A.v1 = (4.8, −5) is 0.4 from the right wall x = 5.2: 0.3 beyond 0.1.
  const ContactVerdict& right = find(v, kRightWall);
  CHECK(right.verdict == Compatibility::excluded);
  CHECK(right.test == ContactTest::vertex_region);
  CHECK(right.amount == Approx(0.3));
  CHECK(right.threshold == Approx(0.1));
  CHECK(explain(right) ==
        "B:A.v1-B0.e3 excluded: vertex A.v1 is 0.4 from edge B0.e3, farther than ε_v + ε_e = "
        "0.1 by 0.3 (V_v ∩ E(0) is empty)");
  CHECK_THAT(explain(wall), Catch::StartsWith("B:A.v0-B0.e5 compatible: vertex A.v0 is 0 from "
                                              "edge B0.e5"));
  // Every verdict decided (no near-ties here).
  for (const ContactVerdict& x : v) CHECK(x.verdict != Compatibility::uncertain);
}

TEST_CASE("identify: the free side excludes a corner that would penetrate the wall", "[identify]") {
  // c_o = (−0.2, −5, 0.05): A.v0 at (−5.19375…, −5.2499…) is 0.006 from the
  // left wall, but A turned counter-clockwise by 0.05 puts its left side
  // (ray (−sin 0.05, cos 0.05) from v0) into the wall. With x = θ_out − ν +
  // π/2 = 0 + 0.05 − 0 + π/2 and α = π/2, the wedge fits only for
  //   β ∈ [x + α − b_in − π, x + b_out] = [0.05 − b_in, π/2 + 0.05 + b_out],
  // b_in = β_max(A's left side, 40 long) = asin(0.1/40), b_out =
  // β_max(A's bottom, 10 long) = asin(0.1/10); R_β ⊆ [−β_max, β_max] of the
  // wall, β_max = asin(0.1/15): the gap is 0.05 − asin(0.1/40) − asin(0.1/15).
  const Task t = default_task();
  const ContactIdentifier id = make_identifier(t);
  const std::vector<ContactVerdict> v = id.identify({-0.2, -5.0, 0.05});
  const ContactVerdict& wall = find(v, kLeftWall);
  CHECK(wall.region == RegionKind::nonempty);
  CHECK(wall.verdict == Compatibility::excluded);
  CHECK(wall.test == ContactTest::free_side);
  CHECK(wall.free_side == FreeSide::excluded);
  const double gap = 0.05 - std::asin(0.1 / 40.0) - std::asin(0.1 / 15.0);
  CHECK(std::fabs(wall.amount - gap) < 1e-12);
  CHECK(std::fabs(wall.required.lo - (0.05 - std::asin(0.1 / 40.0))) < 1e-12);
  CHECK(std::fabs(wall.required.hi - (M_PI / 2 + 0.05 + std::asin(0.1 / 10.0))) < 1e-12);
  CHECK_THAT(explain(wall), Catch::Contains("cannot lie on the free side of edge B0.e5"));
  // Turned the other way (φ = −0.01, A.v0 again on the wall) it is the only
  // compatible contact: A's left side now leans away from the wall, and the
  // corner w6 would push into it (excluded by the free side as well).
  const double phi = -0.01;
  const Config c{-5.2 + 5.0 * std::cos(phi), -5.0 + 5.0 * std::sin(phi), phi};
  const std::vector<ContactVerdict> w = id.identify(c);
  CHECK(not_excluded(w) == std::set<std::string>{"B:A.v0-B0.e5"});
  CHECK(find(w, kLeftSide).test == ContactTest::free_side);
}

TEST_CASE("identify: a huge φ is the same configuration as its exact reduction", "[identify]") {
  // φ ≈ 0.05 + 1591549431 turns: the double 2π would put the free-side
  // interval 3.9·10⁻⁷ away from where the exact reduction puts it.
  const Task t = default_task();
  const ContactIdentifier id = make_identifier(t);
  const double big = 0.05 + 1591549431.0 * 6.283185307179586;
  const double r = reduce_two_pi(big).value;
  REQUIRE(std::fabs(r - 0.05) < 1e-5);
  const std::vector<ContactVerdict> a = id.identify({-0.2, -5.0, big});
  const std::vector<ContactVerdict> b = id.identify({-0.2, -5.0, r});
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO(label(a[i].contact));
    CHECK(a[i].verdict == b[i].verdict);
    CHECK(a[i].test == b[i].test);
    CHECK(a[i].free_side == b[i].free_side);
    if (a[i].free_side != FreeSide::not_applicable) {
      CHECK(std::fabs(a[i].required.lo - b[i].required.lo) < 1e-12);
      CHECK(std::fabs(a[i].required.hi - b[i].required.hi) < 1e-12);
    }
  }
  CHECK(find(a, kLeftWall).test == ContactTest::free_side);
}

TEST_CASE("identify: a reflex vertex cannot touch the interior of an edge", "[identify]") {
  // c_o = (3, −15, 0): A's bottom edge runs from (−2, −15) to (8, −15)
  // through the hole's bottom corner w4 = (5.2, −15), whose interior angle
  // in B is 270° (rays (−1, 0) to w5 and (0, 1) to w3, counter-clockwise
  // from the first to the second). The excess over π + b_in + b_out is
  // π/2 − asin(0.1/15) − asin(0.1/10.4) (edges w3→w4 and w4→w5).
  const Task t = default_task();
  const ContactIdentifier id = make_identifier(t);
  const std::vector<ContactVerdict> v = id.identify({3.0, -15.0, 0.0});
  const ContactVerdict& r = find(v, Contact{ContactType::A, 4, 0, 0});
  CHECK(r.verdict == Compatibility::excluded);
  CHECK(r.test == ContactTest::free_side);
  CHECK(r.interior_angle == Approx(1.5 * M_PI));
  CHECK(r.required.lo > r.required.hi);
  CHECK(std::fabs(r.amount - (M_PI / 2 - std::asin(0.1 / 15.0) - std::asin(0.1 / 10.4))) < 1e-12);
  CHECK(r.threshold == Approx(M_PI));
  CHECK_THAT(explain(r), Catch::Contains("B0.v4 is a reflex vertex (interior angle 270.0°"));
  // A.v0 = (−2, −15) on the hole's bottom is compatible.
  CHECK(find(v, Contact{ContactType::B, 0, 4, 0}).verdict == Compatibility::compatible);
}

TEST_CASE("identify: contacts at an edge's end skip the free-side test", "[identify]") {
  // c_o = (−0.2, 0.2, 0.05): A.v0 = R(0.05)(−5, 0) + c_o is within 0.1 of
  // the wall's top end w6, where the corner of A may wrap around the corner
  // of B: the free-side test does not apply and the contact stays compatible.
  const Task t = default_task();
  const ContactIdentifier id = make_identifier(t);
  const std::vector<ContactVerdict> v = id.identify({-0.2, 0.2, 0.05});
  const ContactVerdict& wall = find(v, kLeftWall);
  CHECK(wall.region != RegionKind::empty);
  CHECK(wall.free_side == FreeSide::not_applicable);
  CHECK(wall.verdict == Compatibility::compatible);
}

TEST_CASE("identify: invalid configurations and short buffers", "[identify]") {
  const Task t = default_task();
  const ContactIdentifier id = make_identifier(t);
  std::vector<ContactVerdict> out(id.size());
  ContactVerdict sentinel;
  sentinel.amount = 12345.0;
  std::fill(out.begin(), out.end(), sentinel);
  IdentifySummary s = id.identify({NAN, 0.0, 0.0}, out);
  CHECK(s.status == IdentifyStatus::invalid_input);
  CHECK(s.input == InputStatus::not_finite);
  CHECK(s.written == 0);
  CHECK(out[0].amount == 12345.0);  // nothing written
  s = id.identify({0.0, 0x1p600, 0.0}, out);
  CHECK(s.status == IdentifyStatus::invalid_input);
  CHECK(s.input == InputStatus::out_of_range);
  CHECK(id.identify(Config{0.0, 0.0, INFINITY}).empty());
  s = id.identify({-0.2, -5.0, 0.0}, std::span<ContactVerdict>(out).first(63));
  CHECK(s.status == IdentifyStatus::buffer_too_small);
  s = id.identify({-0.2, -5.0, 0.0}, out);
  CHECK(s.status == IdentifyStatus::ok);
  CHECK(s.written == 64);
  CHECK(s.compatible == 2);
  CHECK(s.excluded == 62);
  CHECK(s.uncertain == 0);
  CHECK(id.classify(id.size(), {-0.2, -5.0, 0.0}).verdict == Compatibility::uncertain);
  CHECK(id.classify(0, {NAN, -5.0, 0.0}).test == ContactTest::none);
  CHECK(std::string(to_string(IdentifyStatus::buffer_too_small)) == "buffer_too_small");
  CHECK(std::string(to_string(ContactTest::free_side)) == "free_side");
  CHECK(std::string(to_string(Compatibility::uncertain)) == "uncertain");
  CHECK(std::string(to_string(FreeSide::not_applicable)) == "not_applicable");
}

TEST_CASE("identify: an invalid task is refused", "[identify]") {
  Task bad = default_task();
  bad.statics[0].vertices[2] = bad.statics[0].vertices[3];  // repeated vertex
  const IdentifierCreated made = ContactIdentifier::create(bad);
  CHECK_FALSE(made);
  CHECK(made.error == EstimatorError::invalid_task);
  CHECK_THAT(made.message, Catch::StartsWith("invalid task: static[0]"));
}

namespace {

// A physically realized actual contact on `t`: the actual vertex strictly
// inside the actual edge, the wedge on the free side. Tries a few random
// orientations; false when none works.
bool realize_physical(const Task& t, const Task& actual, const Contact& c, std::mt19937_64& g,
                      RealizedContact& out) {
  auto u01 = [&g] { return static_cast<double>(g() >> 11) * 0x1p-53; };
  for (int k = 0; k < 24; ++k) {
    const double phi = k < 12 ? (2 * u01() - 1) * 0.2 : (2 * u01() - 1) * M_PI;
    const double tt = 0.02 + 0.96 * u01();
    out = realize_contact(t, actual, c, phi, tt);
    if (out.ok && out.free_side) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("identify soundness over random tasks", "[identify][soundness]") {
  rc::prop(
      "identification never excludes the actual contact, and excludes every contact whose "
      "vertex is farther than twice ε_v + ε_e from its edge",
      [](std::uint64_t seed) {
        const Task t = *gur::testing::valid_task();
        std::mt19937_64 g(seed);
        const ActualTask a = draw_actual_task(t, g);
        const std::vector<Contact> all = enumerate_contacts(t);
        const Contact c = all[g() % all.size()];
        RealizedContact r;
        RC_PRE(realize_physical(t, a.task, c, g, r));
        const ContactFeatures f = contact_features(t, c);
        RC_PRE(f.vertex.eps > 0.0 || f.edge.eps > 0.0);  // no margin with both radii 0
        const ContactIdentifier id = *ContactIdentifier::create(t).identifier;
        const std::vector<ContactVerdict> v = id.identify(r.c);
        RC_ASSERT(v.size() == all.size());
        for (const ContactVerdict& x : v) {
          RC_LOG() << explain(x) << "\n";
          if (x.contact == c) RC_ASSERT(x.verdict != Compatibility::excluded);
          const ContactFeatures fx = contact_features(t, x.contact);
          const long double d = nominal_distance(t, x.contact, r.c);
          if (d > 2.0L * (fx.vertex.eps + fx.edge.eps) + 1e-9L * characteristic_length(t.moving)) {
            RC_ASSERT(x.verdict == Compatibility::excluded);
            RC_ASSERT(x.test == ContactTest::vertex_region);
          }
        }
      });
}

TEST_CASE("identify: a seeded sweep of physical contacts on the default task",
          "[identify][soundness]") {
  // Actual peg-in-hole geometries, the contacts of the insertion (the peg's
  // corners on the walls and the bottom, its sides on the hole's corners),
  // realized physically: the actual contact is never excluded, and few
  // others survive — a configuration in the hole is near at most a handful
  // of features.
  const Task t = default_task();
  const ContactIdentifier id = make_identifier(t);
  const Contact insertion[] = {kLeftWall,  kRightWall, kBottomV1,
                               kRightSide, kLeftSide,  Contact{ContactType::B, 0, 4, 0}};
  std::vector<ContactVerdict> out(id.size());
  std::size_t cases = 0, survivors = 0, worst = 0, failures = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    std::mt19937_64 g(seed);
    const ActualTask a = draw_actual_task(t, g);
    const Contact c = insertion[seed % 6];
    RealizedContact r;
    if (!realize_physical(t, a.task, c, g, r)) continue;
    ++cases;
    const IdentifySummary s = id.identify(r.c, out);
    REQUIRE(s.status == IdentifyStatus::ok);
    for (const ContactVerdict& x : out) {
      if (x.contact == c && x.verdict == Compatibility::excluded && ++failures <= 3) {
        FAIL_CHECK("seed " << seed << ": " << explain(x));
      }
    }
    survivors += s.compatible + s.uncertain;
    worst = std::max(worst, s.compatible + s.uncertain);
  }
  CHECK(failures == 0);
  REQUIRE(cases > 300);
  INFO(cases << " cases, " << survivors << " survivors, at most " << worst);
  CHECK(2 * survivors <= 3 * cases);
  CHECK(worst <= 4);
}

TEST_CASE("identify: region_verdict excludes exactly what classify's vertex_region test excludes",
          "[identify]") {
  const Task t = default_task();
  for (const EstimatorOptions& opt : {EstimatorOptions{}, EstimatorOptions{{2e-3, 1e-5}}}) {
    const ContactIdentifier id = *ContactIdentifier::create(t, opt).identifier;
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> x(-12.0, 12.0), y(-16.0, 3.0), phi(-0.05, 0.05);
    int excluded = 0, kept = 0;
    for (int k = 0; k < 300; ++k) {
      const Config c{x(rng), y(rng), phi(rng)};
      for (std::size_t i = 0; i < id.size(); ++i) {
        const ContactVerdict v = id.classify(i, c);
        const Compatibility r = id.region_verdict(i, c);
        const bool by_region =
            v.verdict == Compatibility::excluded && v.test == ContactTest::vertex_region;
        REQUIRE((r == Compatibility::excluded) == by_region);
        if (r == Compatibility::uncertain) REQUIRE(v.region == RegionKind::uncertain);
        excluded += r == Compatibility::excluded;
        kept += r != Compatibility::excluded;
      }
    }
    CHECK(excluded > 1000);
    CHECK(kept > 20);  // random configurations are rarely near a contact
  }
  CHECK(make_identifier(t).region_verdict(1000, {0.0, 0.0, 0.0}) == Compatibility::uncertain);
  CHECK(make_identifier(t).region_verdict(0, {0.0, 0.0, NAN}) == Compatibility::uncertain);
}
