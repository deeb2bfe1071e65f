// RapidCheck generators of random VALID tasks (gur::fast::Task), for any
// test suite: validate() reports no error on what they produce.
//
//   star_polygon(center, radius, min_n, max_n)  a simple counter-clockwise
//       polygon, star-shaped about `center`: sorted angles with gaps below π,
//       radii in [0.3, 1]·radius; with `snap`, coordinates are multiples of
//       1/64 (integer-valued and short decimals, as hand-written files have).
//   radii_for(polygon)  eps (one number or one per vertex) and eps_t <= eps,
//       every edge longer than 2·eps.
//   valid_task()  a moving polygon and 1–3 static ones placed apart, each
//       scaled by a random power of two (exact, so the geometry is unchanged
//       and the numbers span many binades).
//
// Also the all-pairs simplicity test that the sweep in validate() is checked
// against.
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include "gur/fast/predicates.hpp"
#include "gur/fast/task.hpp"

namespace gur::testing {

using gur::fast::Polygon;
using gur::fast::Task;
using gur::fast::Vec2;

/// Vertices only (eps/eps_t empty); see star_polygon().
inline rc::Gen<std::vector<Vec2>> star_vertices(Vec2 center, double radius, int min_n, int max_n,
                                                bool snap) {
  return rc::gen::exec([=] {
    const int n = *rc::gen::inRange(min_n, max_n + 1);
    const double turn = *rc::gen::inRange(0, 1000) / 1000.0;
    std::vector<Vec2> v;
    v.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      // Angle gaps lie in 2π/n·[0.55, 1.45]: sorted, and below π even for n = 3.
      const double u = *rc::gen::inRange(0, 1000) / 1000.0;
      const double theta = 2.0 * std::numbers::pi * (i + turn + 0.45 * u) / n;
      const double r = radius * (0.3 + 0.7 * (*rc::gen::inRange(0, 1001) / 1000.0));
      Vec2 p{center.x + r * std::cos(theta), center.y + r * std::sin(theta)};
      if (snap) p = {std::round(p.x * 64.0) / 64.0, std::round(p.y * 64.0) / 64.0};
      v.push_back(p);
    }
    return v;
  });
}

/// eps and eps_t for `p` (vertices set): one number or one per vertex each,
/// 0 <= eps_t <= eps, and 2·eps below every edge length.
inline rc::Gen<Polygon> with_radii(Polygon poly) {
  return rc::gen::exec([poly] {
    Polygon p = poly;
    const std::size_t n = p.size();
    double min_len = INFINITY;
    for (std::size_t j = 0; j < n; ++j) {
      min_len = std::min(min_len, gur::fast::norm(p.vertices[(j + 1) % n] - p.vertices[j]));
    }
    const double cap = 0.45 * min_len;  // 2·eps <= 0.9·(shortest edge)
    auto fraction = [] { return *rc::gen::inRange(0, 1001) / 1000.0; };
    const bool eps_scalar = *rc::gen::arbitrary<bool>();
    const bool eps_t_scalar = *rc::gen::arbitrary<bool>();
    if (eps_scalar) {
      p.eps.assign(n, cap * fraction());
    } else {
      p.eps.clear();
      for (std::size_t i = 0; i < n; ++i) p.eps.push_back(cap * fraction());
    }
    const double min_eps = *std::min_element(p.eps.begin(), p.eps.end());
    if (eps_t_scalar) {
      p.eps_t.assign(n, min_eps * fraction());
    } else {
      p.eps_t.clear();
      for (std::size_t i = 0; i < n; ++i) p.eps_t.push_back(p.eps[i] * fraction());
    }
    return p;
  });
}

/// A random simple counter-clockwise polygon with valid radii.
inline rc::Gen<Polygon> star_polygon(Vec2 center, double radius, int min_n, int max_n,
                                     bool snap = false) {
  return rc::gen::exec([=] {
    Polygon p;
    p.vertices = *star_vertices(center, radius, min_n, max_n, snap);
    return *with_radii(std::move(p));
  });
}

/// Scales coordinates and radii by 2^e: exact, so validity is unchanged.
inline Polygon scaled(Polygon p, int e) {
  for (Vec2& v : p.vertices) v = {std::ldexp(v.x, e), std::ldexp(v.y, e)};
  for (double& r : p.eps) r = std::ldexp(r, e);
  for (double& r : p.eps_t) r = std::ldexp(r, e);
  return p;
}

/// Names with quotes, escapes, control characters and multi-byte UTF-8.
inline rc::Gen<std::string> task_name() {
  return rc::gen::map(rc::gen::container<std::vector<int>>(rc::gen::inRange(0, 12)),
                      [](const std::vector<int>& ks) {
                        static const char* const kPieces[] = {
                            "peg", "-",  "hole",         " ",  "\xC3\xA9", "\"",
                            "\\",  "\n", "\xE2\x86\x92", "\t", "\x7E",     "\xF0\x9F\x98\x80"};
                        std::string s;
                        for (const int k : ks) s += kPieces[k];
                        return s;
                      });
}

/// A valid task: moving polygon and 1–3 static objects on disjoint discs.
inline rc::Gen<Task> valid_task() {
  return rc::gen::exec([] {
    Task t;
    t.name = *task_name();
    t.units = *rc::gen::element<std::string>("mm", "m", "in", "\xC2\xB5m", "");
    const bool snap = *rc::gen::arbitrary<bool>();
    const int e = *rc::gen::inRange(-12, 13);
    const double radius = snap ? 8.0 : 1.0;
    t.moving = scaled(*star_polygon({*rc::gen::inRange(-5, 6) * 1.0, 0.5}, radius, 3, 12, snap), e);
    const int statics = *rc::gen::inRange(1, 4);
    for (int k = 0; k < statics; ++k) {
      // Discs of radius `radius` centred 2.5·radius apart never meet.
      const Vec2 c{2.5 * radius * k, *rc::gen::inRange(-3, 4) * 0.25 * radius};
      t.statics.push_back(scaled(*star_polygon(c, radius, 3, 12, snap), e));
    }
    return t;
  });
}

/// Whether the polygon is simple, by testing every pair of edges (O(n²)):
/// consecutive edges may share only their common vertex (no fold-back),
/// other edges nothing. Precondition: no two consecutive vertices equal.
inline bool simple_by_all_pairs(const std::vector<Vec2>& v) {
  using gur::fast::orient2d;
  using gur::fast::Sign;
  const std::size_t n = v.size();
  auto same_ray = [](Vec2 s, Vec2 p, Vec2 q) {
    auto sgn = [](double a, double b) { return (a > b) - (a < b); };
    return sgn(p.x, s.x) == sgn(q.x, s.x) && sgn(p.y, s.y) == sgn(q.y, s.y);
  };
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const bool a_then_b = (a + 1) % n == b;
      const bool b_then_a = (b + 1) % n == a;
      if (a_then_b || b_then_a) {
        const std::size_t shared = a_then_b ? b : a;
        const Vec2 p = v[(shared + n - 1) % n];
        const Vec2 s = v[shared];
        const Vec2 q = v[(shared + 1) % n];
        if (orient2d(p, s, q) == Sign::zero && same_ray(s, p, q)) return false;
      } else if (gur::fast::segments_intersect(v[a], v[(a + 1) % n], v[b], v[(b + 1) % n])) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace gur::testing
