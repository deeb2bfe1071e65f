// The soundness property of the uncertainty model (SPEC §5): with an actual
// geometry drawn inside the tolerances and actual contacts realized with it,
// the actual contact vertex lies in the computed region V_v ∩ E(0) of every
// observation, and the actual β lies in the accumulated R_β, for sequences
// of observations.
//
// Frames. For type-B the actual vertex is A's (in {T}), the actual edge B's
// (in {W}); the observation c_o is a configuration at which the ACTUAL vertex
// lies on the ACTUAL edge segment, and the region is built from the NOMINAL
// geometry placed at c_o. For type-A the actual edge is A's (in {T}) and the
// actual vertex B's (in {W}).
//
// The actual geometry and the contacts are built in long double. The actual
// offsets stay inside their disks by a relative margin of 2⁻²⁰ (and the
// radii are at least 10⁻⁶ of the scale), which covers the rounding of the
// observed configuration to doubles: the realized contact is then a contact
// of an actual geometry strictly inside the model. Zero radii, where no such
// margin exists, are covered with exact dyadic contacts at φ = 0 below.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

#include <rapidcheck/catch.h>

#include "gur/fast/beta_max.hpp"
#include "gur/fast/contact_edge.hpp"
#include "gur/fast/contact_vertex.hpp"
#include "gur/fast/uncertainty.hpp"

using namespace gur::fast;

namespace {

using LD = long double;
constexpr LD kMargin = 1.0L - 0x1p-20L;

struct LVec {
  LD x = 0, y = 0;
};
LVec operator+(LVec a, LVec b) { return {a.x + b.x, a.y + b.y}; }
LVec operator-(LVec a, LVec b) { return {a.x - b.x, a.y - b.y}; }
LVec operator*(LD s, LVec a) { return {s * a.x, s * a.y}; }
LVec rot(LD phi, LVec p) {
  const LD c = std::cos(phi), s = std::sin(phi);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}
LVec lv(Vec2 p) { return {p.x, p.y}; }
Vec2 dv(LVec p) { return {static_cast<double>(p.x), static_cast<double>(p.y)}; }

// One scenario: a nominal contact, an actual geometry, the observations.
struct Scenario {
  std::uint64_t seed = 0;
  ContactType type = ContactType::B;
  Vec2 a, b, v;  // nominal: edge in its own frame, vertex in its own
  double eps_e = 0, eps_te = 0, eps_v = 0;
  LVec a_act, b_act, v_act;  // actual, same frames
  LD beta_act = 0;           // actual deviation of the edge
  std::vector<Config> obs;   // observed configurations
  std::vector<LD> t;         // contact parameter on the actual edge

  std::string describe() const {
    std::ostringstream s;
    s.precision(21);
    s << "seed " << seed << " type " << (type == ContactType::B ? "B" : "A") << "\n nominal edge ("
      << a.x << ", " << a.y << ") -> (" << b.x << ", " << b.y << ") eps_e " << eps_e << " eps_te "
      << eps_te << "\n nominal vertex (" << v.x << ", " << v.y << ") eps_v " << eps_v
      << "\n actual edge (" << a_act.x << ", " << a_act.y << ") -> (" << b_act.x << ", " << b_act.y
      << ") beta " << beta_act << "\n actual vertex (" << v_act.x << ", " << v_act.y << ")\n";
    for (std::size_t i = 0; i < obs.size(); ++i) {
      s << " obs " << i << ": t " << t[i] << " c_o (" << obs[i].x << ", " << obs[i].y << ", "
        << obs[i].phi << ")\n";
    }
    return s.str();
  }
};

Scenario draw(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  auto uni = [&g](LD lo, LD hi) {
    return lo + (hi - lo) * static_cast<LD>(std::uniform_real_distribution<double>(0, 1)(g));
  };
  auto logu = [&uni](LD lo, LD hi) { return std::exp(uni(std::log(lo), std::log(hi))); };
  auto chance = [&uni](double p) { return uni(0, 1) < p; };
  auto to_d = [](LD x) { return static_cast<double>(x); };

  Scenario s;
  s.seed = seed;
  s.type = chance(0.5) ? ContactType::B : ContactType::A;
  const LD scale = chance(0.3) ? 1.0L : logu(1e-3L, 1e3L);
  // Radii: ε_e log-uniform, ε_v equal to it or independent, ε_te in {0, ε_e, between}.
  s.eps_e = to_d(scale * logu(1e-6L, 0.5L));
  s.eps_v = chance(0.3) ? s.eps_e : to_d(scale * logu(1e-6L, 0.5L));
  const LD pt = uni(0, 1);
  s.eps_te = pt < 0.25 ? 0.0 : (pt < 0.5 ? s.eps_e : to_d(s.eps_e * uni(0, 1)));
  // Nominal edge: axis-aligned or not; length from below 2ε_e to long.
  const LD l0 = std::max<LD>(s.eps_e * logu(0.3L, 1e4L), 1e-3L * scale);
  const LD theta = chance(0.3) ? M_PI / 2 * std::floor(uni(0, 4)) : uni(-M_PI, M_PI);
  const LVec a{scale * uni(-10, 10), scale * uni(-10, 10)};
  s.a = dv(a);
  s.b = dv(a + l0 * LVec{std::cos(theta), std::sin(theta)});
  if (s.a.x == s.b.x && s.a.y == s.b.y) s.b.x += scale;
  s.v = {to_d(scale * uni(-10, 10)), to_d(scale * uni(-10, 10))};

  // Actual edge: length L within the tolerance, edge vector w = e + 2z with
  // |z| ≤ ε_e·margin, midpoint shift m with |m| + |z| ≤ ε_e·margin.
  const LVec e = lv(s.b) - lv(s.a);
  const LD len = std::hypot(e.x, e.y);
  const LD rho = 2 * s.eps_e * kMargin;
  const LD dl = 2 * s.eps_te * kMargin;
  LD L = s.eps_te == 0 ? len : uni(std::max<LD>(len - dl, 1e-3L * len), len + dl);
  L = std::min(std::max(L, len - rho), len + rho);
  const LD cmin = (L * L + len * len - rho * rho) / (2 * L * len);
  const LD th_max = cmin >= 1 ? 0 : std::acos(std::max<LD>(-1, cmin));
  const LD u = uni(0, 1);
  const LD th = u < 0.2 ? th_max * kMargin : (u < 0.4 ? -th_max * kMargin : uni(-th_max, th_max));
  const LVec ue{e.x / len, e.y / len};
  const LVec w = L * LVec{ue.x * std::cos(th) - ue.y * std::sin(th),
                          ue.x * std::sin(th) + ue.y * std::cos(th)};
  LVec z = 0.5L * (w - e);
  const LD zn = std::hypot(z.x, z.y);
  if (zn > s.eps_e * kMargin) z = (s.eps_e * kMargin / zn) * z;  // rounding guard
  const LD room = std::max<LD>(0, s.eps_e * kMargin - std::hypot(z.x, z.y));
  const LD mr = chance(0.3) ? room : room * uni(0, 1);
  const LD ma = uni(-M_PI, M_PI);
  const LVec m = mr * LVec{std::cos(ma), std::sin(ma)};
  s.a_act = lv(s.a) + (m - z);
  s.b_act = lv(s.b) + (m + z);
  const LVec ea = s.b_act - s.a_act;
  s.beta_act = std::atan2(e.x * ea.y - e.y * ea.x, e.x * ea.x + e.y * ea.y);
  // Actual vertex.
  const LD vr = s.eps_v * kMargin * (chance(0.3) ? 1.0L : uni(0, 1));
  const LD va = uni(-M_PI, M_PI);
  s.v_act = lv(s.v) + vr * LVec{std::cos(va), std::sin(va)};

  // Observations: contacts of the actual vertex with the actual segment.
  const int k = 1 + static_cast<int>(uni(0, 5));
  for (int i = 0; i < k; ++i) {
    const LD q = uni(0, 1);
    const LD t = q < 0.15 ? 0.0L : (q < 0.3 ? 1.0L : uni(0, 1));
    const LD pp = uni(0, 1);
    const double phi = pp < 0.3 ? 0.0 : (pp < 0.4 ? M_PI / 2 : to_d(uni(-M_PI, M_PI)));
    const LVec p = s.a_act + t * (s.b_act - s.a_act);  // on the actual edge, own frame
    LVec c;
    if (s.type == ContactType::B) {
      c = p - rot(phi, s.v_act);  // A's vertex placed onto B's edge point p
    } else {
      c = s.v_act - rot(phi, p);  // A's edge point p placed onto B's vertex
    }
    s.obs.push_back({to_d(c.x), to_d(c.y), phi});
    s.t.push_back(t);
  }
  return s;
}

ContactFeatures features(const Scenario& s) {
  ContactFeatures f;
  f.type = s.type;
  f.vertex.p = s.v;
  f.vertex.eps = s.eps_v;
  f.edge.a = s.a;
  f.edge.b = s.b;
  f.edge.eps = s.eps_e;
  f.edge.eps_t = s.eps_te;
  return f;
}

// The actual contact vertex in {W} at observation c.
LVec actual_vertex_W(const Scenario& s, const Config& c) {
  if (s.type == ContactType::B) return LVec{c.x, c.y} + rot(c.phi, s.v_act);
  return s.v_act;
}

// Runs one scenario; returns an empty string or what failed.
std::string check(const Scenario& s) {
  const ContactFeatures f = features(s);
  BetaRange range;
  bool first = true;
  for (std::size_t i = 0; i < s.obs.size(); ++i) {
    const ObservedContact o = observe_contact(f, s.obs[i]);
    if (o.input != InputStatus::ok) return std::string("input refused: ") + to_string(o.input);
    if (first) {
      const BetaMax bm = beta_max(o);
      if (std::fabs(static_cast<double>(s.beta_act)) > bm.value.value + bm.value.err) {
        return "actual beta beyond beta_max";
      }
      range = BetaRange::initial(bm);
      first = false;
    }
    const ContactVertex cv = contact_vertex(o);
    const Vec2 pv = dv(actual_vertex_W(s, s.obs[i]));
    if (cv.kind == RegionKind::empty) return "observation " + std::to_string(i) + ": region empty";
    if (contains(cv.region, pv) == Membership::outside) {
      return "observation " + std::to_string(i) + ": actual vertex outside the region";
    }
    const EdgeObservation eo = edge_observation(o);
    // The directed actual β also lies in the principal copy [δ − ξ, δ + ξ]
    // of every pair that bounds it (docs/float-uncertainty.md: P − a' is
    // within ε_e + ε_v of r, and e·r ≥ 0 whenever the region is not empty),
    // so the printed (21)–(22), which ignore the copies k ≠ 0 of the
    // definition, lose no actual β.
    for (const PairBound* pb : {&eo.a, &eo.b}) {
      if (pb->kind == PairKind::bounds && !pb->outer_all) {
        const double b = static_cast<double>(s.beta_act);
        if (b < pb->outer_lo || b > pb->outer_hi) {
          return "observation " + std::to_string(i) + ": actual beta outside a principal copy";
        }
      }
    }
    const RangeUpdate up = update(range, eo);
    if (up.kind == RangeKind::empty) return "observation " + std::to_string(i) + ": R_beta empty";
    range = up.range;
    if (!range.outer.contains(static_cast<double>(s.beta_act))) {
      std::ostringstream m;
      m.precision(17);
      m << "observation " << i << ": actual beta not in R_beta (hull [" << range.outer.lo() << ", "
        << range.outer.hi() << "], " << int(range.outer.n) << " intervals)";
      return m.str();
    }
  }
  return {};
}

std::uint64_t env_or(const char* name, std::uint64_t dflt) {
  const char* v = std::getenv(name);
  return v ? std::strtoull(v, nullptr, 10) : dflt;
}

}  // namespace

TEST_CASE("soundness: the actual vertex is in V_v ∩ E(0) and the actual beta in R_beta",
          "[soundness]") {
  rc::prop(
      "soundness: an actual contact is never rejected; the actual vertex lies in the "
      "reduced region and the actual beta in the accumulated R_beta",
      [](std::uint64_t seed) {
        const Scenario s = draw(seed);
        const std::string failure = check(s);
        RC_LOG() << s.describe();
        RC_ASSERT(failure == std::string{});
      });
}

TEST_CASE("soundness: many seeded scenarios (GUR_SOUNDNESS_CASES, GUR_SOUNDNESS_SEED)",
          "[soundness]") {
  // A seeded sweep, cheaper than the property per case; the failing
  // scenario is printed in full with the seed that reproduces it:
  //   GUR_SOUNDNESS_SEED=<seed> GUR_SOUNDNESS_CASES=1 gur_fast_tests "[soundness]"
  const std::uint64_t base = env_or("GUR_SOUNDNESS_SEED", 20261213);
  const std::uint64_t cases = env_or("GUR_SOUNDNESS_CASES", 20000);
  std::uint64_t failures = 0;
  for (std::uint64_t i = 0; i < cases; ++i) {
    const Scenario s = draw(base + i);
    const std::string failure = check(s);
    if (!failure.empty()) {
      if (++failures <= 3) FAIL_CHECK(failure << "\n" << s.describe());
    }
  }
  CHECK(failures == 0);
}

TEST_CASE("soundness: zero radii with exact dyadic contacts at phi = 0", "[soundness]") {
  // With ε = 0 there is no margin: the contact must be exact. Dyadic
  // coordinates (multiples of 1/8 below 2⁸) and φ = 0 make every placement
  // and every contact exact, so the float path must never say "empty".
  rc::prop("zero radii: an exact contact is never rejected", [](int ax, int ay, int dx, int dy,
                                                                int vx, int vy, int tj,
                                                                bool type_a) {
    const auto q = [](int k) { return static_cast<double>(k % 2048) / 8.0; };
    const Vec2 a{q(ax), q(ay)};
    Vec2 b{a.x + q(dx), a.y + q(dy)};
    if (b.x == a.x && b.y == a.y) b.x += 1.0;
    const double t = static_cast<double>(std::abs(tj) % 9) / 8.0;
    // The contact point on the edge is exact: a + t(b − a) with t a multiple
    // of 1/8 and coordinates multiples of 1/8 needs 1/64: still exact.
    const Vec2 p = a + t * (b - a);
    const Vec2 v{q(vx), q(vy)};
    ContactFeatures f;
    f.type = type_a ? ContactType::A : ContactType::B;
    f.vertex.p = v;
    f.edge.a = a;
    f.edge.b = b;
    // type-B: c_o = p − v (A's vertex v onto B's edge point p); type-A:
    // c_o = v − p (A's edge point p onto B's vertex v).
    const Config c = type_a ? Config{v.x - p.x, v.y - p.y, 0.0} : Config{p.x - v.x, p.y - v.y, 0.0};
    const ObservedContact o = observe_contact(f, c);
    RC_ASSERT(o.input == InputStatus::ok);
    RC_ASSERT(contact_vertex(o).kind != RegionKind::empty);
    const RangeUpdate up = update(BetaRange::initial(beta_max(o)), edge_observation(o));
    RC_ASSERT(up.kind != RangeKind::empty);
    RC_ASSERT(up.range.outer.contains(0.0));
  });
}
