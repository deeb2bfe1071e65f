// Test helpers for the C-space tests: a long double reference of every
// C-space quantity, computed from the definitions (SPEC §2) on the same
// double inputs, and RapidCheck generators aimed at degeneracy.
//
// Why long double is a valid referee for the bounds: on x86-64 it has a
// 64-bit significand, u_ld = 2⁻⁶⁴ = 2⁻¹¹·u. The reference runs algorithms of
// the same shape as the float path, so its own error has the same structure
// as the float bound scaled by 2⁻¹¹ (the libm long double functions are
// within a few ulps of their own precision). A float result is accepted
// when |float − reference| ≤ bound·(1 + 2⁻⁸): the factor absorbs the
// reference's error and nothing else.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>

#include <rapidcheck.h>

#include "gur/fast/cspace.hpp"

static_assert(std::numeric_limits<long double>::digits >= 64,
              "the C-space bound tests need an 80-bit (or wider) long double");

namespace gur::fast {
inline std::ostream& operator<<(std::ostream& os, const Vec2& v) {
  return os << '(' << std::hexfloat << v.x << ", " << v.y << std::defaultfloat << ')';
}
inline std::ostream& operator<<(std::ostream& os, const ContactGeometry& g) {
  return os << "{type " << (g.type == ContactType::A ? 'A' : 'B') << ", vertex " << g.vertex
            << ", normal " << g.edge_normal << ", d " << std::hexfloat << g.edge_d
            << std::defaultfloat << '}';
}
inline std::ostream& operator<<(std::ostream& os, const Bounded& b) {
  return os << std::hexfloat << b.value << " ± " << b.err << std::defaultfloat;
}
inline std::ostream& operator<<(std::ostream& os, const Config& c) {
  return os << std::hexfloat << '(' << c.x << ", " << c.y << ", " << c.phi << ')'
            << std::defaultfloat;
}
}  // namespace gur::fast

namespace cspace_test {

using gur::fast::Config;
using gur::fast::ContactGeometry;
using gur::fast::ContactType;
using gur::fast::Vec2;
using ld = long double;

inline constexpr ld kRefSlack = 1.0L + 0x1p-8L;
inline constexpr ld kPiL = 3.14159265358979323846264338327950288L;

/// |value − ref| ≤ err·(1 + 2⁻⁸), see the header comment.
inline bool within(double value, ld ref, double err) {
  return std::fabs(static_cast<ld>(value) - ref) <= static_cast<ld>(err) * kRefSlack;
}

/// The distance of two angles modulo 2π, in [0, π].
inline ld angle_distance(ld a, ld b) {
  ld d = std::fmod(std::fabs(a - b), 2.0L * kPiL);
  return d > kPiL ? 2.0L * kPiL - d : d;
}

struct LVec {
  ld x = 0.0L;
  ld y = 0.0L;
};

inline LVec lvec(Vec2 v) { return {v.x, v.y}; }
inline LVec rot(ld phi, LVec p) {
  const ld c = std::cos(phi), s = std::sin(phi);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}
inline ld dotl(LVec a, LVec b) { return a.x * b.x + a.y * b.y; }
inline ld crossl(LVec a, LVec b) { return a.x * b.y - a.y * b.x; }

/// A C-face from the definition "the vertex, placed by the configuration,
/// lies on the edge's supporting line":
///  type-B: the vertex in {W} is c + R(φ)p; on m·z = d iff m·c = d − m·R(φ)p;
///  type-A: the vertex in {T} is R(−φ)(p − c); on m·z = d iff
///          (R(φ)m)·(p − c) = d iff (−R(φ)m)·c = d + (−R(φ)m)·p.
struct RefFace {
  LVec n;
  ld d = 0.0L;
  ld dpsi = 0.0L;
  ld dd = 0.0L;
};

inline RefFace ref_face(const ContactGeometry& g, double phi) {
  RefFace f;
  const LVec m = lvec(g.edge_normal), p = lvec(g.vertex);
  const ld ph = phi;
  if (g.type == ContactType::B) {
    const LVec q = rot(ph, p);
    f.n = m;
    f.d = static_cast<ld>(g.edge_d) - dotl(m, q);
    f.dpsi = 0.0L;
    // d/dφ of −m·R(φ)p = −m·R(φ)Jp = m × R(φ)p.
    f.dd = crossl(m, q);
  } else {
    const LVec rm = rot(ph, m);
    f.n = {-rm.x, -rm.y};
    f.d = static_cast<ld>(g.edge_d) + dotl(f.n, p);
    f.dpsi = 1.0L;
    f.dd = crossl(f.n, p);
  }
  return f;
}

struct RefEdge {
  ld det = 0.0L;
  LVec point;
  LVec dpoint;
};

/// Cramer's rule in long double, and the derivative from N e' = d' − N'e.
inline RefEdge ref_edge(const ContactGeometry& gi, const ContactGeometry& gj, double phi) {
  const RefFace a = ref_face(gi, phi), b = ref_face(gj, phi);
  RefEdge e;
  e.det = crossl(a.n, b.n);
  e.point = {(a.d * b.n.y - b.d * a.n.y) / e.det, (a.n.x * b.d - b.n.x * a.d) / e.det};
  const ld ra = a.dd - a.dpsi * crossl(a.n, e.point);
  const ld rb = b.dd - b.dpsi * crossl(b.n, e.point);
  e.dpoint = {(ra * b.n.y - rb * a.n.y) / e.det, (a.n.x * rb - b.n.x * ra) / e.det};
  return e;
}

/// α of c on the C-item (projection), in long double.
inline ld ref_alpha(const gur::fast::CItem& item, const Config& c) {
  const RefEdge e1 = ref_edge(item.face, item.first, c.phi);
  const RefEdge e2 = ref_edge(item.face, item.second, c.phi);
  const LVec w{e2.point.x - e1.point.x, e2.point.y - e1.point.y};
  const LVec t{c.x - e1.point.x, c.y - e1.point.y};
  return dotl(t, w) / dotl(w, w);
}

/// e₁ + α(e₂ − e₁) at φ.
inline LVec ref_item_point(const gur::fast::CItem& item, double phi, ld alpha) {
  const RefEdge e1 = ref_edge(item.face, item.first, phi);
  const RefEdge e2 = ref_edge(item.face, item.second, phi);
  return {e1.point.x + alpha * (e2.point.x - e1.point.x),
          e1.point.y + alpha * (e2.point.y - e1.point.y)};
}

struct RefTangent {
  ld x = 0.0L, y = 0.0L, phi = 0.0L;
};

/// v_t from the definition: the derivative of the C-arc, normalized in
/// (x, y, L·φ), pointing from n_i to n_g.
inline RefTangent ref_tangent(const gur::fast::CItem& item, const Config& ni, const Config& ng,
                              const Config& current, ld length) {
  const ld ai = ref_alpha(item, ni), ag = ref_alpha(item, ng);
  RefTangent t;
  if (ni.phi == ng.phi) {
    const RefEdge e1 = ref_edge(item.face, item.first, ni.phi);
    const RefEdge e2 = ref_edge(item.face, item.second, ni.phi);
    const LVec w{e2.point.x - e1.point.x, e2.point.y - e1.point.y};
    const ld n = std::sqrt(dotl(w, w));
    const ld s = ag > ai ? 1.0L : -1.0L;
    t.x = s * w.x / n;
    t.y = s * w.y / n;
    return t;
  }
  const ld phi = current.phi;
  const ld frac = (phi - ni.phi) / (static_cast<ld>(ng.phi) - ni.phi);
  const ld alpha = ai + (ag - ai) * frac;
  const ld dalpha = (ag - ai) / (static_cast<ld>(ng.phi) - ni.phi);
  const RefEdge e1 = ref_edge(item.face, item.first, current.phi);
  const RefEdge e2 = ref_edge(item.face, item.second, current.phi);
  const ld cx =
      e1.dpoint.x + dalpha * (e2.point.x - e1.point.x) + alpha * (e2.dpoint.x - e1.dpoint.x);
  const ld cy =
      e1.dpoint.y + dalpha * (e2.point.y - e1.point.y) + alpha * (e2.dpoint.y - e1.dpoint.y);
  const ld n = std::sqrt(cx * cx + cy * cy + length * length);
  const ld s = ng.phi > ni.phi ? 1.0L : -1.0L;
  t.x = s * cx / n;
  t.y = s * cy / n;
  t.phi = s / n;
  return t;
}

// ---------------------------------------------------------------------------
// Generators
// ---------------------------------------------------------------------------

/// A double uniform in [−1, 1] on a 2⁻⁵² grid.
inline rc::Gen<double> gen_unit() {
  return rc::gen::map(
      rc::gen::inRange<std::int64_t>(-(std::int64_t{1} << 52), (std::int64_t{1} << 52) + 1),
      [](std::int64_t k) { return std::ldexp(static_cast<double>(k), -52); });
}

/// A coordinate: small integers and halves (task-like), zero, or a
/// log-uniform magnitude 2^[−20, 20] with a random sign and mantissa.
inline rc::Gen<double> gen_coord() {
  return rc::gen::exec([] {
    switch (*rc::gen::inRange(0, 5)) {
      case 0:
        return 0.0;
      case 1:
        return 0.5 * *rc::gen::inRange(-80, 81);
      case 2:
        return 0.1 * *rc::gen::inRange(-400, 401);
      default:
        return std::ldexp(*gen_unit(), *rc::gen::inRange(-20, 21));
    }
  });
}

/// An angle: exactly 0, ±k·π/2 as doubles, tiny (2^−[20, 60]), ordinary in
/// [−π, π], or large (up to 10³).
inline rc::Gen<double> gen_angle() {
  return rc::gen::exec([] {
    switch (*rc::gen::inRange(0, 6)) {
      case 0:
        return 0.0;
      case 1:
        return *rc::gen::inRange(-4, 5) * (M_PI / 2);
      case 2:
        return std::ldexp(*gen_unit(), -*rc::gen::inRange(20, 61));
      case 3:
        return 1000.0 * *gen_unit();
      default:
        return M_PI * *gen_unit();
    }
  });
}

/// A unit normal: axis-aligned exactly, from an angle (cos, sin), or from an
/// integer edge vector normalized the way edge_feature() does.
inline rc::Gen<Vec2> gen_normal() {
  return rc::gen::exec([]() -> Vec2 {
    switch (*rc::gen::inRange(0, 3)) {
      case 0: {
        const int k = *rc::gen::inRange(0, 4);
        const Vec2 axes[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        return axes[k];
      }
      case 1: {
        const double a = M_PI * *gen_unit();
        return {std::cos(a), std::sin(a)};
      }
      default: {
        const double vx = *rc::gen::inRange(-50, 51);
        double vy = *rc::gen::inRange(-50, 51);
        if (vx == 0 && vy == 0) vy = 1;
        const double len = std::hypot(vx, vy);
        const Vec2 dir{(1.0 / len) * vx, (1.0 / len) * vy};
        return {dir.y, -dir.x};
      }
    }
  });
}

inline rc::Gen<ContactGeometry> gen_geometry() {
  return rc::gen::exec([] {
    ContactGeometry g;
    g.type = *rc::gen::element(ContactType::A, ContactType::B);
    g.vertex = {*gen_coord(), *gen_coord()};
    g.edge_normal = *gen_normal();
    g.edge_d = *gen_coord();
    return g;
  });
}

/// The normal at angle θ + δ for a tiny δ: nearly parallel to (cos θ, sin θ).
inline Vec2 turned(Vec2 n, double delta) {
  const double c = std::cos(delta), s = std::sin(delta);
  return {c * n.x - s * n.y, s * n.x + c * n.y};
}

}  // namespace cspace_test
