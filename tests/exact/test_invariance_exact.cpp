// Invariants of the exact reference under a rigid motion of the whole task
// and under uniform scaling (RapidCheck).
//
// A rigid motion with the rational rotation Q = [[3/5, −4/5], [4/5, 3/5]] and a
// dyadic translation t moves every point of {W} by x ↦ Qx + t; {T} turns
// with it (A's vertices p ↦ Qp) so that A placed at c' = (Qc + t, φ) is the
// moved placement of A at c: (Qc + t) + R(φ)Qp = Q(c + R(φ)p) + t since
// rotations commute. Coordinates on the grid 5ℤ/2¹⁰ stay exact doubles under
// Q. Scaling by 2^k multiplies every coordinate and radius by 2^k exactly.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "gur/exact/beta_max.hpp"
#include "gur/exact/contact_edge.hpp"
#include "gur/exact/contact_vertex.hpp"
#include "gur/fast/task.hpp"

namespace ex = gur::exact;
namespace fast = gur::fast;

namespace {

int uniform(int lo, int hi) { return *rc::gen::resize(100, rc::gen::inRange(lo, hi)); }

double grid(int k) { return 5.0 * k / 1024.0; }

// Q applied to the grid point (5k_x, 5k_y)/2¹⁰: (3k_x − 4k_y, 4k_x + 3k_y)/2¹⁰,
// exact (computed through the integers).
fast::Vec2 rot_grid(int kx, int ky) {
  return {(3.0 * kx - 4.0 * ky) / 1024.0, (4.0 * kx + 3.0 * ky) / 1024.0};
}

struct Case {
  fast::ContactFeatures f;
  std::vector<fast::Config> obs;
};

struct GridCase {
  fast::ContactType type;
  int ax, ay, bx, by, vx, vy;  // grid units (5/1024)
  double eps_v, eps_e, eps_te;
  std::vector<std::array<int, 2>> c;  // grid units
  double phi;
};

GridCase random_case() {
  GridCase g;
  g.type = uniform(0, 2) == 0 ? fast::ContactType::A : fast::ContactType::B;
  g.ax = uniform(-800, 800);
  g.ay = uniform(-800, 800);
  g.bx = g.ax + uniform(200, 1200);
  g.by = g.ay + uniform(-300, 300);
  g.vx = uniform(-400, 400);
  g.vy = uniform(-400, 400);
  g.eps_e = uniform(1, 64) / 512.0;
  g.eps_v = uniform(0, 64) / 512.0;
  g.eps_te = g.eps_e * uniform(0, 101) / 100.0;
  g.phi = uniform(0, 2) == 0 ? 0.0 : uniform(-100, 101) / 10000.0;
  const int n = uniform(1, 4);
  for (int i = 0; i < n; ++i) {
    // The vertex near a point of the edge: for type-B, c ≈ (point) − p; for
    // type-A the edge is A's: c ≈ V − (point of A's edge).
    const double s = uniform(-10, 111) / 100.0;
    const double px = g.ax + s * (g.bx - g.ax), py = g.ay + s * (g.by - g.ay);
    const int jx = uniform(-6, 7), jy = uniform(-6, 7);
    if (g.type == fast::ContactType::B) {
      g.c.push_back({static_cast<int>(std::lround(px)) - g.vx + jx,
                     static_cast<int>(std::lround(py)) - g.vy + jy});
    } else {
      g.c.push_back({g.vx - static_cast<int>(std::lround(px)) + jx,
                     g.vy - static_cast<int>(std::lround(py)) + jy});
    }
  }
  return g;
}

// The case moved by Q (rotate = true) and by the translation t (grid units,
// type-B: {W} only; the T-frame only rotates), scaled by 2^k.
Case build(const GridCase& g, bool rotate, int tx, int ty, int k) {
  const double s = std::ldexp(1.0, k);
  auto pt = [&](int x, int y) -> fast::Vec2 {
    const fast::Vec2 p = rotate ? rot_grid(x, y) : fast::Vec2{grid(x), grid(y)};
    return {s * p.x, s * p.y};
  };
  Case c;
  c.f.type = g.type;
  c.f.vertex.eps = s * g.eps_v;
  c.f.edge.eps = s * g.eps_e;
  c.f.edge.eps_t = s * g.eps_te;
  if (g.type == fast::ContactType::B) {
    // B's edge in {W} moves by the full motion; A's vertex in {T} only turns.
    c.f.edge.a = pt(g.ax + tx, g.ay + ty);
    c.f.edge.b = pt(g.bx + tx, g.by + ty);
    c.f.vertex.p = pt(g.vx, g.vy);
    // Translating the edge by t while A's vertex is fixed in {T}: the
    // configuration translates by t.
    for (const auto& q : g.c) {
      const fast::Vec2 p = pt(q[0] + tx, q[1] + ty);
      c.obs.push_back({p.x, p.y, g.phi});
    }
  } else {
    c.f.edge.a = pt(g.ax, g.ay);
    c.f.edge.b = pt(g.bx, g.by);
    c.f.vertex.p = pt(g.vx + tx, g.vy + ty);
    for (const auto& q : g.c) {
      const fast::Vec2 p = pt(q[0] + tx, q[1] + ty);
      c.obs.push_back({p.x, p.y, g.phi});
    }
  }
  return c;
}

bool close(const ex::Enclosure& a, const ex::Enclosure& b, double tol) {
  return a.lo <= b.hi + tol && b.lo <= a.hi + tol;
}

}  // namespace

TEST_CASE("exact invariance: rigid motion with a rational rotation") {
  rc::prop(
      "a rigid motion of the whole task leaves beta_max, emptiness, the inscribed radius "
      "and R_beta unchanged",
      [] {
        const GridCase g = random_case();
        const int tx = uniform(-2000, 2000), ty = uniform(-2000, 2000);
        const Case a = build(g, false, 0, 0, 0);
        const Case b = build(g, true, tx, ty, 0);
        const ex::BetaMax ba = ex::beta_max(a.f.edge), bb = ex::beta_max(b.f.edge);
        RC_ASSERT(ba.kind == bb.kind);
        RC_ASSERT(ba.value == bb.value);  // l₀² and the radii are the same rationals
        RC_ASSERT(ex::compare_exact(ba.cos_value, bb.cos_value) == 0);
        for (std::size_t i = 0; i < a.obs.size(); ++i) {
          const ex::ContactVertex va = ex::contact_vertex(a.f, a.obs[i]);
          const ex::ContactVertex vb = ex::contact_vertex(b.f, b.obs[i]);
          RC_ASSERT(va.kind == vb.kind);
          RC_ASSERT(va.estimate_case == vb.estimate_case);
          RC_ASSERT(va.beyond_end == vb.beyond_end);
          RC_ASSERT(ex::compare_exact(va.radius_exact, vb.radius_exact) == 0);
          RC_ASSERT(va.certified == vb.certified);
        }
        const ex::BetaRange ra = ex::beta_range(a.f, a.obs);
        const ex::BetaRange rb = ex::beta_range(b.f, b.obs);
        RC_ASSERT(ra.kind == rb.kind);
        RC_ASSERT(ra.intervals.size() == rb.intervals.size());
        RC_ASSERT(ra.verified);
        RC_ASSERT(rb.verified);
        if (ra.kind == ex::RangeKind::nonempty) {
          RC_ASSERT(close(ra.width, rb.width, 1e-15));
          RC_ASSERT(close(ra.beta_m, rb.beta_m, 1e-15));
          RC_ASSERT(close(ra.beta_M, rb.beta_M, 1e-15));
        }
      });
}

TEST_CASE("exact invariance: uniform scaling by a power of two") {
  rc::prop("scaling by 2^k scales lengths by 2^k and leaves angles unchanged", [] {
    const GridCase g = random_case();
    const int k = uniform(-20, 21);
    const Case a = build(g, false, 0, 0, 0);
    const Case b = build(g, false, 0, 0, k);
    const double s = std::ldexp(1.0, k);
    const ex::BetaMax ba = ex::beta_max(a.f.edge), bb = ex::beta_max(b.f.edge);
    RC_ASSERT(ba.kind == bb.kind);
    RC_ASSERT(ba.value == bb.value);
    for (std::size_t i = 0; i < a.obs.size(); ++i) {
      const ex::ContactVertex va = ex::contact_vertex(a.f, a.obs[i]);
      const ex::ContactVertex vb = ex::contact_vertex(b.f, b.obs[i]);
      RC_ASSERT(va.kind == vb.kind);
      RC_ASSERT(va.estimate_case == vb.estimate_case);
      // Correctly rounded operations commute with scaling by 2^k (no
      // overflow or underflow here), so the enclosures scale exactly, and the
      // orientation (φ_t, δ) does not depend on the scale.
      RC_ASSERT(vb.radius.lo == s * va.radius.lo);
      RC_ASSERT(vb.radius.hi == s * va.radius.hi);
      RC_ASSERT(vb.distance.lo == s * va.distance.lo);
    }
    const ex::BetaRange ra = ex::beta_range(a.f, a.obs);
    const ex::BetaRange rb = ex::beta_range(b.f, b.obs);
    RC_ASSERT(ra.kind == rb.kind);
    RC_ASSERT(ra.intervals.size() == rb.intervals.size());
    if (ra.kind == ex::RangeKind::nonempty) {
      RC_ASSERT(close(ra.beta_m, rb.beta_m, 1e-16));
      RC_ASSERT(close(ra.beta_M, rb.beta_M, 1e-16));
    }
  });
}
