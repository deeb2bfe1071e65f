// Properties of the estimator over random tasks, actual geometries and
// observation sequences:
//   * soundness: with an actual geometry inside the tolerances
//     (draw_actual_task) and contacts realized with it, no observation is
//     ever rejected as inconsistent, and after every accepted observation
//     the actual contact vertex lies in the region V_v ∩ E(0) and the actual
//     β in the accumulated R_β, for the whole sequence;
//   * the transactional guarantee: over sequences mixing good and bad
//     observations, every rejected one leaves the estimator's bytes
//     unchanged, and every accepted one commits exactly evaluate()'s state;
//   * determinism: two estimators fed the same sequence are bit-identical;
//   * the modified C-face of every accepted observation passes through c_o,
//     and R_β always contains β = 0 (docs/estimator.md: a non-empty region
//     admits β = 0), so inconsistent_beta only follows an undecided region.
// A failing property prints its seed; GUR_ESTIMATOR_CASES and
// GUR_ESTIMATOR_SEED run the seeded sweep longer or elsewhere.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <rapidcheck/catch.h>

#include "gur/fast/actual.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/task.hpp"
#include "task_gen.hpp"
#include "test_estimator_util.hpp"

using namespace gur::fast;
using namespace estimator_test;

namespace {

using Bytes = std::array<unsigned char, sizeof(ContactEstimator)>;
Bytes bytes_of(const ContactEstimator& e) {
  Bytes b;
  std::memcpy(b.data(), &e, sizeof e);
  return b;
}

double u01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1p-53; }

// One observation of a scenario and what it is meant to be.
enum class Kind { actual, far, bad };
struct Obs {
  Kind kind = Kind::actual;
  Config c;
  RealizedContact real;  // for Kind::actual
};

struct Scenario {
  std::uint64_t seed = 0;
  Task nominal;
  ActualTask actual;
  Contact contact;
  std::vector<Obs> obs;

  std::string describe() const {
    std::ostringstream s;
    s.precision(17);
    s << "seed " << seed << ", contact " << label(contact) << "\n";
    const ContactFeatures f = contact_features(nominal, contact);
    const ContactFeatures fa = contact_features(actual.task, contact);
    s << " nominal edge (" << f.edge.a.x << ", " << f.edge.a.y << ") -> (" << f.edge.b.x << ", "
      << f.edge.b.y << ") eps_e " << f.edge.eps << " eps_te " << f.edge.eps_t
      << "\n nominal vertex (" << f.vertex.p.x << ", " << f.vertex.p.y << ") eps_v " << f.vertex.eps
      << "\n actual edge (" << fa.edge.a.x << ", " << fa.edge.a.y << ") -> (" << fa.edge.b.x << ", "
      << fa.edge.b.y << ")\n actual vertex (" << fa.vertex.p.x << ", " << fa.vertex.p.y << ")\n";
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const Obs& o = obs[i];
      s << " obs " << i << " kind " << int(o.kind) << " c_o (" << o.c.x << ", " << o.c.y << ", "
        << o.c.phi << ")";
      if (o.kind == Kind::actual) {
        s << " t " << o.real.t << " beta " << o.real.beta << " vertex_W (" << o.real.vertex_W.x
          << ", " << o.real.vertex_W.y << ") residual " << o.real.residual;
      }
      s << "\n";
    }
    return s.str();
  }
};

// A scenario on `nominal`: an actual geometry, a contact, 1–10 observations.
// With `mixed`, some observations are far from any contact or invalid.
Scenario draw(const Task& nominal, std::uint64_t seed, bool mixed) {
  std::mt19937_64 g(seed);
  Scenario s;
  s.seed = seed;
  s.nominal = nominal;
  s.actual = draw_actual_task(nominal, g);
  const std::vector<Contact> all = enumerate_contacts(nominal);
  s.contact = all[g() % all.size()];
  const int k = 1 + static_cast<int>(g() % 10);
  const double scale = characteristic_length(nominal.moving) + 1.0;
  for (int i = 0; i < k; ++i) {
    Obs o;
    const double r = u01(g);
    o.kind = !mixed || r < 0.6 ? Kind::actual : (r < 0.8 ? Kind::far : Kind::bad);
    const double p = u01(g);
    const double phi = p < 0.2 ? 0.0 : (p < 0.3 ? M_PI / 2 : (2 * u01(g) - 1) * M_PI);
    const double q = u01(g);
    const double t = q < 0.15 ? 0.0 : (q < 0.3 ? 1.0 : u01(g));
    o.real = realize_contact(nominal, s.actual.task, s.contact, phi, t);
    o.c = o.real.c;
    if (o.kind == Kind::far) {
      o.c.x += scale * (1.0 + u01(g));
      o.c.y -= scale * u01(g);
    } else if (o.kind == Kind::bad) {
      constexpr double kBad[] = {std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::infinity(), -0x1p600, 1e-320};
      (g() % 2 ? o.c.x : o.c.phi) = kBad[g() % 4];
    }
    s.obs.push_back(o);
  }
  return s;
}

// Runs the soundness check of one scenario: an empty string or what failed.
// `uncertain` counts the observations the float path could not decide.
std::string check_soundness(const Scenario& s, int& uncertain, bool* shrank = nullptr) {
  EstimatorCreated made = ContactEstimator::create(s.nominal, s.contact);
  if (!made) return "estimator refused: " + made.message;
  ContactEstimator& e = *made.estimator;
  const ContactFeatures& f = e.features();
  // With both radii zero there is no margin for the rounding of c_o to
  // doubles (uncert's test_soundness.cpp covers exact dyadic contacts).
  if (f.vertex.eps == 0.0 && f.edge.eps == 0.0) return {};
  for (std::size_t i = 0; i < s.obs.size(); ++i) {
    const Obs& o = s.obs[i];
    const std::string at = "observation " + std::to_string(i) + ": ";
    EstimatorStep step;
    const EstimatorStatus st = e.observe(o.c, step);
    if (o.kind != Kind::actual) continue;
    if (!o.real.ok) return at + "the contact could not be realized";
    if (st == EstimatorStatus::uncertain) {
      ++uncertain;
      continue;
    }
    if (st != EstimatorStatus::ok) return at + "an actual contact was rejected: " + to_string(st);
    // The actual vertex is known as a double: rounded to nearest from the
    // long double realization (u per coordinate) and off the actual edge line
    // by the residual. The region is widened by that much, which matters
    // only for a zero radius (no margin).
    VertexRegion widened = e.region();
    const Vec2 vw = o.real.vertex_W;
    const double slack =
        4.0 * kUnitRoundoff * (std::fabs(vw.x) + std::fabs(vw.y)) + std::fabs(o.real.residual);
    widened.eps_v += slack;
    widened.eps_e += slack;
    if (contains(widened, vw) == Membership::outside) {
      return at + "the actual vertex is outside V_v ∩ E(0)";
    }
    if (!e.beta_range().outer.contains(o.real.beta)) {
      std::ostringstream m;
      m.precision(17);
      m << at << "the actual beta " << o.real.beta << " is not in R_beta [" << e.beta_m().value
        << ", " << e.beta_M().value << "]";
      return m.str();
    }
  }
  if (shrank != nullptr && e.has_estimate()) {
    const BetaMax& bm = e.beta_max();
    *shrank = e.beta_range().width().value < 1.9 * bm.value.value;
  }
  return {};
}

std::uint64_t env_or(const char* name, std::uint64_t dflt) {
  const char* v = std::getenv(name);
  return v ? std::strtoull(v, nullptr, 10) : dflt;
}

}  // namespace

TEST_CASE("estimator soundness over random tasks", "[estimator][soundness]") {
  rc::prop(
      "estimator soundness: actual contacts are never rejected as inconsistent; after every "
      "accepted observation the actual vertex is in V_v ∩ E(0) and the actual beta in R_beta",
      [](std::uint64_t seed) {
        const Task t = *gur::testing::valid_task();
        const Scenario s = draw(t, seed, false);
        int uncertain = 0;
        const std::string failure = check_soundness(s, uncertain);
        RC_LOG() << s.describe();
        RC_ASSERT(failure == std::string{});
      });
}

TEST_CASE("estimator soundness: a seeded sweep on the default task", "[estimator][soundness]") {
  // Reproduce a failure with GUR_ESTIMATOR_SEED=<seed> GUR_ESTIMATOR_CASES=1.
  const std::uint64_t base = env_or("GUR_ESTIMATOR_SEED", 20261213);
  const std::uint64_t cases = env_or("GUR_ESTIMATOR_CASES", 3000);
  const Task def = default_task();
  std::uint64_t failures = 0;
  int uncertain = 0;
  std::size_t observations = 0;
  std::uint64_t shrunk = 0;
  for (std::uint64_t i = 0; i < cases; ++i) {
    const Scenario s = draw(def, base + i, false);
    observations += s.obs.size();
    bool shrank = false;
    const std::string failure = check_soundness(s, uncertain, &shrank);
    shrunk += shrank ? 1 : 0;
    if (!failure.empty() && ++failures <= 3) FAIL_CHECK(failure << "\n" << s.describe());
  }
  CHECK(failures == 0);
  // The sweep exercises R_β: in a good share of the sequences it ends
  // narrower than 95% of [−β_max, β_max].
  INFO(shrunk << " of " << cases << " sequences narrowed R_beta");
  CHECK(shrunk * 5 >= cases);
  // The float path decides nearly every actual contact of the default task:
  // its only near-ties are the contacts at the very ends of an edge.
  INFO(uncertain << " uncertain of " << observations);
  CHECK(uncertain * 100 <= static_cast<int>(observations));
}

TEST_CASE("estimator: the transactional guarantee and determinism over mixed sequences",
          "[estimator]") {
  rc::prop(
      "a rejected observation leaves the estimator bit for bit unchanged, an accepted one "
      "commits evaluate()'s state, and the same sequence gives bit-identical estimators",
      [](std::uint64_t seed) {
        const bool use_default = *rc::gen::arbitrary<bool>();
        const Task t = use_default ? default_task() : *gur::testing::valid_task();
        const Scenario s = draw(t, seed, true);
        RC_LOG() << s.describe();
        EstimatorCreated m1 = ContactEstimator::create(t, s.contact);
        EstimatorCreated m2 = ContactEstimator::create(t, s.contact);
        RC_ASSERT(m1 && m2);
        ContactEstimator& e = *m1.estimator;
        ContactEstimator& twin = *m2.estimator;
        for (const Obs& o : s.obs) {
          const Bytes before = bytes_of(e);
          const EstimatorStep predicted = e.evaluate(o.c);
          RC_ASSERT(bytes_of(e) == before);  // evaluate() is pure
          const EstimatorStatus st = e.observe(o.c);
          RC_ASSERT(st == predicted.status);
          RC_ASSERT(twin.observe(o.c) == st);
          RC_ASSERT(same_bits(e.state(), twin.state()));
          RC_ASSERT(!has_nan(predicted.state));
          if (st != EstimatorStatus::ok) {
            RC_ASSERT(bytes_of(e) == before);
            // The theorem of docs/estimator.md: a decided non-empty region
            // never empties R_β.
            if (st == EstimatorStatus::inconsistent_beta) {
              RC_ASSERT(predicted.region == RegionKind::uncertain);
            }
            if (o.kind == Kind::bad) RC_ASSERT(st == EstimatorStatus::invalid_input);
          } else {
            RC_ASSERT(same_bits(e.state(), predicted.state));
            RC_ASSERT(e.beta_range().outer.contains(0.0));
            // SPEC §4: the modified C-face passes through c_o.
            const Bounded res = e.state().face_residual;
            RC_ASSERT(std::fabs(res.value) <= res.err);
            RC_ASSERT(e.modified_cface().status == CStatus::ok);
          }
        }
        e.reset();
        RC_ASSERT(e.observations() == 0u);
        RC_ASSERT(same_bits(e.state(), ContactEstimator::create(t, s.contact).estimator->state()));
      });
}
