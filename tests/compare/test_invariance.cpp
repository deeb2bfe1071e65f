// Invariants at the cross-check level (the reference's own invariance is in
// tests/exact/test_invariance_exact.cpp):
//   * scaling a whole case by 2^k (every coordinate, radius and observed
//     position; φ unchanged) is exact in floating point, so the float
//     estimator takes the same decisions, its angles are bit-identical and
//     its lengths scale by exactly 2^k — and both cases certify;
//   * a rigid motion of the whole task with the rational rotation
//     Q = [[3/5, −4/5], [4/5, 3/5]] on a grid where it is exact (and A's
//     vertices turned with it, so that A placed at (Qc + t, φ) is the moved
//     placement of A at c) keeps every exact decision; the float path, whose
//     normals are no longer axis-aligned, may become uncertain but never
//     decides differently, and both cases certify.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "compare_test_util.hpp"
#include "gur/compare/crosscheck.hpp"
#include "gur/compare/generators.hpp"
#include "gur/fast/estimator.hpp"
#include "gur/fast/uncertainty.hpp"
#include "gur/fast/validate.hpp"

namespace cmp = gur::compare;
namespace fa = gur::fast;

namespace {

bool certifies(const cmp::CaseResult& r) {
  for (const cmp::Failure& f : r.failures) {
    if (f.detail.rfind("undecided", 0) != 0 && !compare_test::known_issue(f)) return false;
  }
  for (const cmp::Tally& t : r.tally) {
    if (t.soundness_failures > 0) return false;
  }
  return true;
}

fa::Polygon scaled(fa::Polygon p, int k) {
  for (fa::Vec2& v : p.vertices) v = {std::ldexp(v.x, k), std::ldexp(v.y, k)};
  for (double& e : p.eps) e = std::ldexp(e, k);
  for (double& e : p.eps_t) e = std::ldexp(e, k);
  return p;
}

cmp::Case scaled(const cmp::Case& c, int k) {
  cmp::Case s = c;
  s.task.moving = scaled(c.task.moving, k);
  for (fa::Polygon& b : s.task.statics) b = scaled(b, k);
  for (fa::Config& o : s.observations) o = {std::ldexp(o.x, k), std::ldexp(o.y, k), o.phi};
  s.cspace.reset();
  s.physical.reset();
  return s;
}

// Every non-zero magnitude of the case inside the range the float path's
// bounds are derived for (a tiny observed coordinate of an unscaled case,
// say 1e-112, leaves it when scaled by 2^-40: invalid_input, by contract).
bool in_float_range(const cmp::Case& c) {
  const auto ok = [](double x) { return fa::in_observation_range(x); };
  const auto polygon_ok = [&](const fa::Polygon& p) {
    for (const fa::Vec2& v : p.vertices) {
      if (!ok(v.x) || !ok(v.y)) return false;
    }
    for (double e : p.eps) {
      if (!ok(e)) return false;
    }
    for (double e : p.eps_t) {
      if (!ok(e)) return false;
    }
    return true;
  };
  if (!polygon_ok(c.task.moving)) return false;
  for (const fa::Polygon& b : c.task.statics) {
    if (!polygon_ok(b)) return false;
  }
  for (const fa::Config& o : c.observations) {
    if (!ok(o.x) || !ok(o.y) || !ok(o.phi)) return false;
  }
  return true;
}

// Q on grid coordinates 5·n·2^e: (3x − 4y, 4x + 3y)/5, exact.
fa::Vec2 rotate_grid(fa::Vec2 p) {
  return {(3.0 * p.x - 4.0 * p.y) / 5.0, (4.0 * p.x + 3.0 * p.y) / 5.0};
}

// The nearest point of the grid 5·2^e ℤ².
fa::Vec2 to_grid(fa::Vec2 p, double unit) {
  return {5.0 * unit * std::round(p.x / (5.0 * unit)), 5.0 * unit * std::round(p.y / (5.0 * unit))};
}

}  // namespace

TEST_CASE("invariance: scaling a case by 2^k", "[crosscheck][invariance][property]") {
  rc::prop(
      "scaling by 2^k leaves every float decision and angle bit for bit, scales every length by "
      "2^k, and both cases certify",
      [] {
        const auto g = *rc::gen::element(cmp::Generator::random, cmp::Generator::axis_aligned,
                                         cmp::Generator::near_threshold);
        const cmp::Case a = cmp::generate(g, *rc::gen::inRange<std::uint64_t>(0, 1u << 30),
                                          *rc::gen::inRange<std::uint64_t>(0, 1u << 20));
        const int k = *rc::gen::inRange(-40, 41);
        const cmp::Case b = scaled(a, k);
        RC_PRE(in_float_range(a) && in_float_range(b));
        RC_ASSERT(!fa::has_errors(fa::validate(b.task)));
        auto ea = *fa::ContactEstimator::create(a.task, a.contact).estimator;
        auto eb = *fa::ContactEstimator::create(b.task, b.contact).estimator;
        RC_ASSERT(ea.beta_max().kind == eb.beta_max().kind);
        RC_ASSERT(ea.beta_max().value.value == eb.beta_max().value.value);
        for (std::size_t i = 0; i < a.observations.size(); ++i) {
          const auto sa = ea.observe(a.observations[i]);
          const auto sb = eb.observe(b.observations[i]);
          RC_LOG() << "observation " << i << ": " << fa::to_string(sa) << " / "
                   << fa::to_string(sb);
          RC_ASSERT(sa == sb);
          RC_ASSERT(ea.vertex().kind == eb.vertex().kind);
          RC_ASSERT(ea.vertex().estimate_case == eb.vertex().estimate_case);
          RC_ASSERT(std::ldexp(ea.vertex().estimate.p.x, k) == eb.vertex().estimate.p.x);
          RC_ASSERT(std::ldexp(ea.vertex().estimate.p.y, k) == eb.vertex().estimate.p.y);
          RC_ASSERT(std::ldexp(ea.vertex().radius.value, k) == eb.vertex().radius.value);
          RC_ASSERT(ea.beta_range().outer == eb.beta_range().outer);
          RC_ASSERT(ea.beta_e().value == eb.beta_e().value);
          RC_ASSERT(ea.edge().psi_W.value == eb.edge().psi_W.value);
        }
        RC_ASSERT(certifies(cmp::cross_check(a)));
        RC_ASSERT(certifies(cmp::cross_check(b)));
      });
}

TEST_CASE("invariance: a rigid motion of the whole task", "[crosscheck][invariance][property]") {
  rc::prop(
      "after a rigid motion the float path decides nothing differently (it may become "
      "uncertain) and both cases certify",
      [] {
        std::mt19937_64 rng(*rc::gen::inRange<std::uint64_t>(0, 1u << 30));
        const int e = *rc::gen::inRange(-3, 5);
        cmp::Case a;
        a.task = cmp::axis_aligned_task(rng, e);
        const double unit = std::ldexp(1.0, e - 10);
        // Every vertex on the grid 5·unit·ℤ² (the task stays rectilinear and valid).
        auto grid_polygon = [&](fa::Polygon& p) {
          for (fa::Vec2& v : p.vertices) v = {5.0 * v.x, 5.0 * v.y};
        };
        grid_polygon(a.task.moving);
        for (fa::Polygon& b : a.task.statics) grid_polygon(b);
        RC_PRE(!fa::has_errors(fa::validate(a.task)));
        const std::vector<fa::Contact> all = fa::enumerate_contacts(a.task);
        a.contact = all[*rc::gen::inRange<std::size_t>(0, all.size())];
        const fa::ContactFeatures f = fa::contact_features(a.task, a.contact);
        const int n = *rc::gen::inRange(1, 4);
        for (int i = 0; i < n; ++i) {
          const double t = *rc::gen::inRange(0, 17) / 16.0;
          const double s = *rc::gen::inRange(-6, 7) * (f.vertex.eps + f.edge.eps) / 4.0;
          const fa::Vec2 p = f.edge.a + t * (f.edge.b - f.edge.a) + s * f.edge.normal;
          const double phi = *rc::gen::element(0.0, 0.01, -0.2);
          fa::Config c = cmp::configuration_for(f, phi, p);
          const fa::Vec2 q = to_grid({c.x, c.y}, std::ldexp(1.0, e - 16));
          a.observations.push_back({q.x, q.y, phi});
        }
        const fa::Vec2 shift{5.0 * unit * *rc::gen::inRange(-500, 501),
                             5.0 * unit * *rc::gen::inRange(-500, 501)};
        cmp::Case b = a;
        for (fa::Vec2& v : b.task.moving.vertices) v = rotate_grid(v);
        for (fa::Polygon& poly : b.task.statics) {
          for (fa::Vec2& v : poly.vertices) v = rotate_grid(v) + shift;
        }
        for (fa::Config& o : b.observations) {
          const fa::Vec2 q = rotate_grid({o.x, o.y}) + shift;
          o = {q.x, q.y, o.phi};
        }
        RC_ASSERT(!fa::has_errors(fa::validate(b.task)));
        auto ea = *fa::ContactEstimator::create(a.task, a.contact).estimator;
        auto eb = *fa::ContactEstimator::create(b.task, b.contact).estimator;
        for (std::size_t i = 0; i < a.observations.size(); ++i) {
          fa::EstimatorStep sa, sb;
          ea.observe(a.observations[i], sa);
          eb.observe(b.observations[i], sb);
          RC_LOG() << "observation " << i << ": " << fa::to_string(sa.status) << " / "
                   << fa::to_string(sb.status);
          if (sa.region != fa::RegionKind::uncertain && sb.region != fa::RegionKind::uncertain) {
            RC_ASSERT(sa.region == sb.region);
          }
          if (sa.status == fa::EstimatorStatus::uncertain ||
              sb.status == fa::EstimatorStatus::uncertain) {
            break;  // the states part
          }
          RC_ASSERT(sa.status == sb.status);
        }
        RC_ASSERT(certifies(cmp::cross_check(a)));
        RC_ASSERT(certifies(cmp::cross_check(b)));
      });
}
