// Actual geometry inside the tolerances and realized contacts (actual.hpp).
#include "gur/fast/actual.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "gur/fast/bounds.hpp"

namespace gur::fast {

namespace {

using LD = long double;

struct LV {
  LD x = 0;
  LD y = 0;
};
LV operator+(LV a, LV b) { return {a.x + b.x, a.y + b.y}; }
LV operator-(LV a, LV b) { return {a.x - b.x, a.y - b.y}; }
LV operator*(LD s, LV a) { return {s * a.x, s * a.y}; }
LD dotl(LV a, LV b) { return a.x * b.x + a.y * b.y; }
LD crossl(LV a, LV b) { return a.x * b.y - a.y * b.x; }
LD norml(LV a) { return std::sqrt(a.x * a.x + a.y * a.y); }
LV lv(Vec2 p) { return {p.x, p.y}; }
Vec2 dv(LV p) { return {static_cast<double>(p.x), static_cast<double>(p.y)}; }
LV rot(LD phi, LV p) {
  if (phi == 0) return p;
  const LD c = std::cos(phi);
  const LD s = std::sin(phi);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}
LV perp_cw(LV a) { return {a.y, -a.x}; }

// Uniform in [0, 1) from the raw 64 bits (53 of them).
LD u01(std::mt19937_64& g) { return static_cast<LD>(g() >> 11) * 0x1p-53L; }
bool chance(std::mt19937_64& g, double p) { return u01(g) < p; }

LV in_unit_disk(std::mt19937_64& g) {
  for (;;) {
    const LV q{2 * u01(g) - 1, 2 * u01(g) - 1};
    if (dotl(q, q) <= 1) return q;
  }
}

LV on_unit_circle(std::mt19937_64& g) {
  for (;;) {
    const LV q{2 * u01(g) - 1, 2 * u01(g) - 1};
    const LD r2 = dotl(q, q);
    if (r2 > 1e-4L && r2 <= 1) return (1 / std::sqrt(r2)) * q;
  }
}

// A value in [lo, hi]: an end with probability pb, else uniform.
LD in_range(std::mt19937_64& g, LD lo, LD hi, double pb) {
  if (chance(g, pb)) return chance(g, 0.5) ? lo : hi;
  return lo + (hi - lo) * u01(g);
}

// The constraint set of one polygon (actual.hpp), with margin `m`.
struct Limits {
  std::vector<LV> p;     // nominal vertices
  std::vector<LD> r;     // disk radii ε_i(1 − m)
  std::vector<LD> lmin;  // admissible length of edge j
  std::vector<LD> lmax;
  std::vector<LD> rt;  // fallback radii min(ε_i, ε_t,i)(1 − m)
};

LD edge_tolerance(const Polygon& poly, std::size_t j) {
  const std::size_t k = (j + 1) % poly.size();
  return 2 * static_cast<LD>(std::max(poly.eps_t[j], poly.eps_t[k]));
}

Limits limits(const Polygon& poly, LD m) {
  Limits L;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    L.p.push_back(lv(poly.vertices[i]));
    L.r.push_back(static_cast<LD>(poly.eps[i]) * (1 - m));
    L.rt.push_back(static_cast<LD>(std::min(poly.eps[i], poly.eps_t[i])) * (1 - m));
  }
  for (std::size_t j = 0; j < n; ++j) {
    const LD l = norml(L.p[(j + 1) % n] - L.p[j]);
    const LD tol = edge_tolerance(poly, j) * (1 - m);
    L.lmin.push_back(std::max<LD>(0, l - tol));
    L.lmax.push_back(l + tol);
  }
  return L;
}

// Vertex i on the circle of radius in [lmin, lmax] around `from`, inside the
// disk (p, r); false when the two do not meet.
bool next_vertex(std::mt19937_64& g, LV from, LV p, LD r, LD lmin, LD lmax, double pb, LV& out) {
  const LV d = p - from;
  const LD dd = norml(d);
  if (r == 0) {
    out = p;
    return dd >= lmin && dd <= lmax;
  }
  const LD lo = std::max(lmin, dd - r);
  const LD hi = std::min(lmax, dd + r);
  if (lo > hi || hi <= 0) return false;
  const LD len = in_range(g, std::max<LD>(lo, 0), hi, pb);
  if (dd == 0) {
    out = from + len * on_unit_circle(g);
    return true;
  }
  // The arc of the circle |z − from| = len inside the disk: angles θ₀ ± h.
  const LD ch = std::clamp((dd * dd + len * len - r * r) / (2 * dd * len), LD(-1), LD(1));
  const LD h = std::acos(ch);
  const LD th0 = std::atan2(d.y, d.x);
  const LD s = chance(g, pb) ? (chance(g, 0.5) ? LD(1) : LD(-1)) : 2 * u01(g) - 1;
  const LD th = th0 + h * s;
  out = from + len * LV{std::cos(th), std::sin(th)};
  return true;
}

// The last vertex: on circles around `c1` (edge n−2) and `c2` (edge n−1,
// back to vertex 0), inside its disk.
bool last_vertex(std::mt19937_64& g, const Limits& L, LV c1, LV c2, double pb, LV& out) {
  const std::size_t n = L.p.size();
  const std::size_t k = n - 1;
  if (L.r[k] == 0) {
    out = L.p[k];
    const LD l1 = norml(out - c1);
    const LD l2 = norml(c2 - out);
    return l1 >= L.lmin[n - 2] && l1 <= L.lmax[n - 2] && l2 >= L.lmin[n - 1] && l2 <= L.lmax[n - 1];
  }
  for (int attempt = 0; attempt < 32; ++attempt) {
    const LD r1 = in_range(g, L.lmin[n - 2], L.lmax[n - 2], pb);
    const LD r2 = in_range(g, L.lmin[n - 1], L.lmax[n - 1], pb);
    const LV d = c2 - c1;
    const LD dd = norml(d);
    if (dd == 0 || dd > r1 + r2 || dd < std::fabs(r1 - r2)) continue;
    const LD a = (r1 * r1 - r2 * r2 + dd * dd) / (2 * dd);
    const LD h = std::sqrt(std::max<LD>(0, r1 * r1 - a * a));
    const LV ex = (1 / dd) * d;
    const LV base = c1 + a * ex;
    const LV ey{-ex.y, ex.x};
    const LV cand[2] = {base + h * ey, base - h * ey};
    const bool in0 = norml(cand[0] - L.p[k]) <= L.r[k];
    const bool in1 = norml(cand[1] - L.p[k]) <= L.r[k];
    if (in0 && in1) {
      out = cand[chance(g, 0.5) ? 0 : 1];
      return true;
    }
    if (in0 || in1) {
      out = cand[in0 ? 0 : 1];
      return true;
    }
  }
  return false;
}

// The rounding allowance of a length whose endpoints were rounded to
// doubles: each endpoint moves by at most u·(|x| + |y|) (one rounding per
// coordinate), so the length by at most the sum over both endpoints; taken
// twice over.
LD rounding_allowance(Vec2 a, Vec2 b) {
  const LD u = 0x1p-53L;
  return 2 * u *
         (std::fabs(static_cast<LD>(a.x)) + std::fabs(static_cast<LD>(a.y)) +
          std::fabs(static_cast<LD>(b.x)) + std::fabs(static_cast<LD>(b.y)));
}

// Whether rounded vertices are inside the constraint set with margin m.
bool inside(const Polygon& poly, const std::vector<Vec2>& v, LD m) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y)) return false;
    if (norml(lv(v[i]) - lv(poly.vertices[i])) > static_cast<LD>(poly.eps[i]) * (1 - m)) {
      return false;
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = (j + 1) % n;
    const LD l0 = norml(lv(poly.vertices[k]) - lv(poly.vertices[j]));
    const LD l = norml(lv(v[k]) - lv(v[j]));
    if (std::fabs(l - l0) > edge_tolerance(poly, j) * (1 - m) + rounding_allowance(v[j], v[k])) {
      return false;
    }
  }
  return true;
}

std::vector<Vec2> draw_polygon(const Polygon& poly, std::mt19937_64& g, const ActualOptions& opt,
                               bool& fallback) {
  const LD m = static_cast<LD>(std::clamp(opt.margin, 0.0, 0.5));
  const double pb = std::clamp(opt.boundary_probability, 0.0, 1.0);
  const Limits L = limits(poly, m);
  const std::size_t n = poly.size();
  std::vector<LV> v(n);
  std::vector<Vec2> out(n);
  fallback = false;
  for (int attempt = 0; attempt < std::max(1, opt.max_restarts); ++attempt) {
    v[0] = L.r[0] == 0 ? L.p[0]
                       : L.p[0] + L.r[0] * (chance(g, pb) ? on_unit_circle(g) : in_unit_disk(g));
    bool ok = true;
    for (std::size_t i = 1; ok && i + 1 < n; ++i) {
      ok = next_vertex(g, v[i - 1], L.p[i], L.r[i], L.lmin[i - 1], L.lmax[i - 1], pb, v[i]);
    }
    if (ok) ok = last_vertex(g, L, v[n - 2], v[0], pb, v[n - 1]);
    if (!ok) continue;
    for (std::size_t i = 0; i < n; ++i) out[i] = dv(v[i]);
    if (inside(poly, out, m / 2)) return out;
  }
  // The fallback: every vertex within min(ε_i, ε_t,i)(1 − m) of nominal.
  fallback = true;
  for (int attempt = 0; attempt < 16; ++attempt) {
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = dv(L.p[i] + L.rt[i] * in_unit_disk(g));
    }
    if (inside(poly, out, m / 2)) return out;
  }
  return poly.vertices;  // the nominal polygon is always inside
}

// The actual edge and vertex of a contact, in their own frames.
struct ContactParts {
  LV a, b;            // actual edge
  LV a0, b0;          // nominal edge
  LV v;               // actual vertex
  const Polygon* vp;  // the vertex's polygon (actual)
  std::size_t vi;
};

ContactParts parts(const Task& nominal, const Task& actual, const Contact& c) {
  ContactParts p;
  if (c.type == ContactType::B) {
    const Polygon& e = actual.statics[c.object];
    const Polygon& e0 = nominal.statics[c.object];
    const std::size_t n = e.size();
    p.a = lv(e.vertices[c.edge]);
    p.b = lv(e.vertices[(c.edge + 1) % n]);
    p.a0 = lv(e0.vertices[c.edge]);
    p.b0 = lv(e0.vertices[(c.edge + 1) % n]);
    p.vp = &actual.moving;
  } else {
    const Polygon& e = actual.moving;
    const Polygon& e0 = nominal.moving;
    const std::size_t n = e.size();
    p.a = lv(e.vertices[c.edge]);
    p.b = lv(e.vertices[(c.edge + 1) % n]);
    p.a0 = lv(e0.vertices[c.edge]);
    p.b0 = lv(e0.vertices[(c.edge + 1) % n]);
    p.vp = &actual.statics[c.object];
  }
  p.vi = c.vertex;
  p.v = lv(p.vp->vertices[p.vi]);
  return p;
}

LD beta_of(const ContactParts& p) {
  const LV e0 = p.b0 - p.a0;
  const LV e = p.b - p.a;
  return std::atan2(crossl(e0, e), dotl(e0, e));
}

// Everything of a realized contact at position `pos` (long double), φ and t.
RealizedContact finish(const ContactParts& p, ContactType type, LV pos, double phi, LD t) {
  RealizedContact r;
  const LV e = p.b - p.a;
  const LD len = norml(e);
  if (!(len > 0) || !std::isfinite(pos.x) || !std::isfinite(pos.y) || !std::isfinite(phi)) {
    return r;
  }
  r.ok = true;
  r.c = {static_cast<double>(pos.x), static_cast<double>(pos.y), phi};
  const LV cp{r.c.x, r.c.y};  // the rounded configuration
  const LV n_own = (1 / len) * perp_cw(e);
  LV vw, a_w, n_w;
  if (type == ContactType::B) {
    vw = cp + rot(phi, p.v);
    a_w = p.a;
    n_w = n_own;
  } else {
    vw = p.v;
    a_w = cp + rot(phi, p.a);
    n_w = rot(phi, n_own);
  }
  r.vertex_own = dv(p.v);
  r.vertex_W = dv(vw);
  r.edge_a = dv(p.a);
  r.edge_b = dv(p.b);
  r.beta = static_cast<double>(beta_of(p));
  r.t = static_cast<double>(t);
  r.residual = static_cast<double>(dotl(n_w, vw - a_w));
  // The wedge of the vertex's polygon at the vertex, in {W}.
  if (t > 0 && t < 1) {
    const Polygon& vp = *p.vp;
    const std::size_t n = vp.size();
    LV out = lv(vp.vertices[(p.vi + 1) % n]) - p.v;
    LV in = lv(vp.vertices[(p.vi + n - 1) % n]) - p.v;
    if (type == ContactType::B) {
      out = rot(phi, out);
      in = rot(phi, in);
    }
    r.free_side = dotl(n_w, out) >= 0 && dotl(n_w, in) >= 0 && crossl(out, in) >= 0;
  }
  return r;
}

}  // namespace

ActualTask draw_actual_task(const Task& nominal, std::mt19937_64& rng, const ActualOptions& opt) {
  ActualTask out;
  out.task = nominal;
  bool fb = false;
  out.task.moving.vertices = draw_polygon(nominal.moving, rng, opt, fb);
  out.fallbacks += fb ? 1 : 0;
  for (std::size_t k = 0; k < nominal.statics.size(); ++k) {
    out.task.statics[k].vertices = draw_polygon(nominal.statics[k], rng, opt, fb);
    out.fallbacks += fb ? 1 : 0;
  }
  return out;
}

ActualTask draw_actual_task(const Task& nominal, std::uint64_t seed, const ActualOptions& opt) {
  std::mt19937_64 rng(seed);
  return draw_actual_task(nominal, rng, opt);
}

ToleranceCheck check_tolerances(const Task& nominal, const Task& actual) {
  ToleranceCheck out;
  if (nominal.statics.size() != actual.statics.size()) {
    out.worst = "the number of static objects differs";
    return out;
  }
  bool structure = true;
  double worst = -1.0;
  auto note = [&](double ratio, double& field, const std::string& name) {
    field = std::max(field, ratio);
    if (ratio > worst) {
      worst = ratio;
      out.worst = name;
    }
  };
  auto one = [&](const Polygon& p0, const Polygon& p, const std::string& path) {
    const std::size_t n = p0.size();
    if (p.size() != n || p0.eps.size() != n || p0.eps_t.size() != n) {
      structure = false;
      out.worst = path + ": the structure differs";
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const LD d = norml(lv(p.vertices[i]) - lv(p0.vertices[i]));
      const LD eps = p0.eps[i];
      const double ratio = d == 0 ? 0.0 : (eps > 0 ? static_cast<double>(d / eps) : kInfinity);
      note(ratio, out.vertex_ratio, path + ".vertices[" + std::to_string(i) + "]");
    }
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = (j + 1) % n;
      const LD l0 = norml(lv(p0.vertices[k]) - lv(p0.vertices[j]));
      const LD l = norml(lv(p.vertices[k]) - lv(p.vertices[j]));
      const LD dev =
          std::max<LD>(0, std::fabs(l - l0) - rounding_allowance(p.vertices[j], p.vertices[k]));
      const LD tol = edge_tolerance(p0, j);
      const double ratio = dev == 0 ? 0.0 : (tol > 0 ? static_cast<double>(dev / tol) : kInfinity);
      note(ratio, out.length_ratio, path + ".edges[" + std::to_string(j) + "] (length)");
    }
  };
  one(nominal.moving, actual.moving, "moving");
  for (std::size_t k = 0; k < nominal.statics.size() && structure; ++k) {
    one(nominal.statics[k], actual.statics[k], "static[" + std::to_string(k) + "]");
  }
  out.inside = structure && out.vertex_ratio <= 1.0 && out.length_ratio <= 1.0;
  return out;
}

double actual_beta(const Task& nominal, const Task& actual, const Contact& c) {
  return static_cast<double>(beta_of(parts(nominal, actual, c)));
}

// Whether c exists in both tasks, with the same polygon sizes.
static bool usable(const Task& nominal, const Task& actual, const Contact& c) {
  if (!in_range(nominal, c) || !in_range(actual, c)) return false;
  if (actual.moving.size() != nominal.moving.size()) return false;
  return actual.statics[c.object].size() == nominal.statics[c.object].size();
}

RealizedContact realize_contact(const Task& nominal, const Task& actual, const Contact& c,
                                double phi, double t) {
  if (!usable(nominal, actual, c) || !std::isfinite(t)) return {};
  const ContactParts p = parts(nominal, actual, c);
  const LD tl = t;
  LV pos;
  if (c.type == ContactType::B) {
    // A's vertex v placed onto B's edge point q: (x, y) + R(φ)v = q.
    const LV q = p.a + tl * (p.b - p.a);
    pos = q - rot(phi, p.v);
  } else {
    // A's edge point q (in {T}) placed onto B's vertex w: (x, y) + R(φ)q = w.
    const LV q = p.a + tl * (p.b - p.a);
    pos = p.v - rot(phi, q);
  }
  return finish(p, c.type, pos, phi, tl);
}

RealizedContact realize_contact_near(const Task& nominal, const Task& actual, const Contact& c,
                                     const Config& approx) {
  if (!usable(nominal, actual, c) || !std::isfinite(approx.x) || !std::isfinite(approx.y)) {
    return {};
  }
  const ContactParts p = parts(nominal, actual, c);
  const LV e = p.b - p.a;
  const LD len = norml(e);
  if (!(len > 0)) return {};
  const LV n_own = (1 / len) * perp_cw(e);
  const LV c0{approx.x, approx.y};
  const LD phi = approx.phi;
  LV pos;
  LD t = 0;
  if (c.type == ContactType::B) {
    // The placed vertex moves with the position: move it onto the line.
    const LV vw = c0 + rot(phi, p.v);
    const LD s = dotl(n_own, vw - p.a);
    pos = c0 - s * n_own;
    t = dotl(vw - s * n_own - p.a, e) / (len * len);
  } else {
    // The placed edge moves with the position: move it onto B's vertex.
    const LV n_w = rot(phi, n_own);
    const LV a_w = c0 + rot(phi, p.a);
    const LD s = dotl(n_w, p.v - a_w);
    pos = c0 + s * n_w;
    const LV q = rot(-phi, p.v - pos);  // B's vertex in {T}
    t = dotl(q - p.a, e) / (len * len);
  }
  return finish(p, c.type, pos, approx.phi, t);
}

}  // namespace gur::fast
