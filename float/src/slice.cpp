// The float C-slice (docs/cell-partition.md §8): candidates, their
// crossings, and the pieces of C_contact with their contacts, each decision
// certified against an a priori error bound or reported as uncertain.
#include "gur/fast/slice.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>

#include "gur/fast/bounds.hpp"
#include "gur/fast/predicates.hpp"
#include "slice_internal.hpp"

namespace gur::fast {

namespace {

using namespace slice_detail;

Tri positive(double value, double bound) {
  if (value > bound) return Tri::yes;
  if (value < -bound) return Tri::no;
  return Tri::maybe;
}
Tri non_negative(double value, double bound) {
  if (value > bound) return Tri::yes;
  if (value < -bound) return Tri::no;
  return Tri::maybe;  // within the bound of 0: the exact value may be 0, ≥ 0 or < 0
}
Tri tri_and(Tri a, Tri b) {
  if (a == Tri::no || b == Tri::no) return Tri::no;
  if (a == Tri::yes && b == Tri::yes) return Tri::yes;
  return Tri::maybe;
}
Tri tri_or(Tri a, Tri b) {
  if (a == Tri::yes || b == Tri::yes) return Tri::yes;
  if (a == Tri::no && b == Tri::no) return Tri::no;
  return Tri::maybe;
}

// Relation of two segments, each end within E of the exact one.
enum class Rel : unsigned char { disjoint, cross, uncertain };

struct Crossing {
  double s = 0.0, s_err = 0.0;  // parameter along the first segment
  double r = 0.0, r_err = 0.0;  // parameter along the second
};

// s = a / (a − b) for a, b of opposite signs, with |Δa| ≤ α, |Δb| ≤ β:
//   |Δs| ≤ (α|b| + β|a|) / ((|a| + |b|)(|a| + |b| − α − β)), plus 4u for the
//   evaluation.
std::pair<double, double> ratio(const Orient& a, const Orient& b) {
  const double sum = std::fabs(a.value) + std::fabs(b.value);
  const double s = a.value / (a.value - b.value);
  const double den = sum * (sum - a.bound - b.bound);
  const double err =
      den > 0
          ? kSafety * ((a.bound * std::fabs(b.value) + b.bound * std::fabs(a.value)) / den + 4 * u)
          : std::numeric_limits<double>::infinity();
  return {s, err};
}

Rel relate(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1, double E, Crossing* x) {
  // Bounding boxes apart by more than both errors: disjoint (this also
  // separates collinear segments, whose orientations cannot be certified).
  if (std::max(p0.x, p1.x) + 2 * E < std::min(q0.x, q1.x) ||
      std::max(q0.x, q1.x) + 2 * E < std::min(p0.x, p1.x) ||
      std::max(p0.y, p1.y) + 2 * E < std::min(q0.y, q1.y) ||
      std::max(q0.y, q1.y) + 2 * E < std::min(p0.y, p1.y)) {
    return Rel::disjoint;
  }
  const Orient o1 = orient(p0, p1, q0, E), o2 = orient(p0, p1, q1, E);
  if (o1.certain() && o2.certain() && o1.sign() == o2.sign()) return Rel::disjoint;
  const Orient o3 = orient(q0, q1, p0, E), o4 = orient(q0, q1, p1, E);
  if (o3.certain() && o4.certain() && o3.sign() == o4.sign()) return Rel::disjoint;
  if (o1.certain() && o2.certain() && o3.certain() && o4.certain() && o1.sign() != o2.sign() &&
      o3.sign() != o4.sign()) {
    if (x) {
      std::tie(x->s, x->s_err) = ratio(o3, o4);
      std::tie(x->r, x->r_err) = ratio(o1, o2);
    }
    return Rel::cross;
  }
  return Rel::uncertain;
}

// A point in a closed polygon (ray casting to +x), for a point and polygon
// both within E: yes / no / maybe.
Tri inside(Vec2 p, const std::vector<Vec2>& poly, double E) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2 a = poly[j], b = poly[(j + 1) % n];
    // Both comparisons with p.y must be certain (2E: both sides move).
    if (std::fabs(a.y - p.y) <= 2 * E || std::fabs(b.y - p.y) <= 2 * E) return Tri::maybe;
    if ((a.y > p.y) == (b.y > p.y)) continue;
    const Orient o = orient(a, b, p, E);
    if (!o.certain()) return Tri::maybe;
    // Edge going up with p on its left, or going down with p on its right:
    // the edge crosses the ray to the right of p.
    if ((b.y > a.y) == (o.sign() > 0)) in = !in;
  }
  return in ? Tri::yes : Tri::no;
}

// Whether closed polygons a (vertices within E) and b (exact) intersect, for
// a placement off every candidate (so the exact answer is overlap or a
// positive distance).
//   The answer depends only on the set of edge-pair relations (a crossing
// decides, else an uncertain pair, else the point-in-polygon tests), so the
// pairs may be visited in any order, and an edge of b whose bounding box is
// apart from a's by more than 2E is skipped: relate() would find every pair
// with it disjoint by the same comparison (a's extremes bound each of its
// edges', and the rounding of + 2E is monotone). Not when a has a
// non-finite coordinate (min/max would skip a NaN).
Tri polygons_intersect(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double E) {
  double ax0 = a.front().x, ax1 = ax0, ay0 = a.front().y, ay1 = ay0;
  bool finite = true;
  for (const Vec2& v : a) {
    ax0 = std::min(ax0, v.x);
    ax1 = std::max(ax1, v.x);
    ay0 = std::min(ay0, v.y);
    ay1 = std::max(ay1, v.y);
    finite = finite && std::isfinite(v.x) && std::isfinite(v.y);
  }
  bool all_disjoint = true;
  for (std::size_t j = 0; j < b.size(); ++j) {
    const Vec2 q0 = b[j], q1 = b[(j + 1) % b.size()];
    if (finite && (ax1 + 2 * E < std::min(q0.x, q1.x) || std::max(q0.x, q1.x) + 2 * E < ax0 ||
                   ay1 + 2 * E < std::min(q0.y, q1.y) || std::max(q0.y, q1.y) + 2 * E < ay0)) {
      continue;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Rel r = relate(a[i], a[(i + 1) % a.size()], q0, q1, E, nullptr);
      if (r == Rel::cross) return Tri::yes;
      if (r == Rel::uncertain) all_disjoint = false;
    }
  }
  if (!all_disjoint) return Tri::maybe;
  return tri_or(inside(a.front(), b, E), inside(b.front(), a, E));
}

bool contact_less(const Contact& a, const Contact& b) {
  const auto key = [](const Contact& c) {
    return c.type == ContactType::A ? std::array<std::uint32_t, 4>{0, c.edge, c.object, c.vertex}
                                    : std::array<std::uint32_t, 4>{1, c.vertex, c.object, c.edge};
  };
  return key(a) < key(b);
}

Vec2 edge_normal(const std::vector<Vec2>& v, std::size_t i) {
  const Vec2 d = v[(i + 1) % v.size()] - v[i];
  return perp_cw(d);
}

// A candidate with its structural end identities: an end of a candidate is
// the vertex–vertex contact (vertex i of A, object k, vertex j of B_k), also
// numbered by its slot i·Σ|B| + (|B_0| + … + |B_{k−1}|) + j, so that two ends
// are the same contact iff their slots are equal.
struct Cand {
  CFaceSegment seg;
  std::array<std::uint32_t, 3> end0, end1;
  std::uint32_t slot0 = 0, slot1 = 0;
  // Its crossings: [first, first + count) in the slice's crossing list, in
  // the order of the other candidate's index.
  std::uint32_t cross_first = 0, cross_count = 0;
  bool uncertain = false;
};

// A crossing as seen from one of the two candidates: its parameters along
// that candidate and the other, the other candidate, and the crossing pair's
// index (one per pair, shared by both views).
struct CrossView {
  Crossing x;
  std::uint32_t other = 0;
  std::uint32_t pair = 0;
};

// ---------------------------------------------------------------------------
// The stages of compute_slice.

// The error bounds of the rotated task.
struct SliceBounds {
  double rho = 0.0;      // the rotation's own relative error
  double rot_rel = 0.0;  // a rotated vector's error per coordinate, relative to |v|₁
  double la = 0.0;       // max |a|₁ over A's vertices
  double lb = 0.0;       // max |b|∞ over the B_k's vertices
  double E = 0.0;        // a candidate end's error per coordinate
};

SliceBounds slice_bounds(const Task& task, double rho) {
  SliceBounds k;
  k.rho = rho;
  // Error of a rotated vector R v, per coordinate, against the exact
  // rotation: the float products and sum (γ₂ on |c|·|vx| + |s|·|vy| with
  // |c|, |s| ≤ 1 + ρ) plus the rotation's own error ρ(|vx| + |vy|).
  k.rot_rel = kSafety * (gamma(2) * (1 + rho) + rho);
  for (const Vec2& v : task.moving.vertices) k.la = std::max(k.la, std::fabs(v.x) + std::fabs(v.y));
  for (const Polygon& b : task.statics) {
    for (const Vec2& v : b.vertices) {
      k.lb = std::max(k.lb, std::max(std::fabs(v.x), std::fabs(v.y)));
    }
  }
  // A candidate end b − R a: the rotation's error, then the subtraction's
  // rounding u·|b − R a| ≤ u(|b| + (1 + ρ)|a|₁).
  k.E = kSafety * (u * (k.lb + (1 + rho) * k.la) + (1 + u) * k.rot_rel * k.la);
  return k;
}

bool convex_at(const std::vector<Vec2>& v, std::size_t i) {
  const std::size_t n = v.size();
  return orient2d(v[(i + n - 1) % n], v[i], v[(i + 1) % n]) != Sign::negative;
}

// The end slots (Cand): object k's vertices start at offset[k]; which
// vertices of the B_k are convex (by end slot offset), decided once.
struct EndSlots {
  std::vector<std::uint32_t> offset;
  std::uint32_t total = 0;
  std::vector<char> convex;

  explicit EndSlots(const Task& task) : offset(task.statics.size()) {
    for (std::size_t k = 0; k < task.statics.size(); ++k) {
      offset[k] = total;
      total += static_cast<std::uint32_t>(task.statics[k].vertices.size());
    }
    convex.resize(total);
    for (std::size_t k = 0; k < task.statics.size(); ++k) {
      const std::vector<Vec2>& b = task.statics[k].vertices;
      for (std::size_t j = 0; j < b.size(); ++j) convex[offset[k] + j] = convex_at(b, j);
    }
  }
  std::uint32_t slot(const std::array<std::uint32_t, 3>& e) const {
    return e[0] * total + offset[e[1]] + e[2];
  }
};

void add_candidate(std::vector<Cand>& cands, const EndSlots& slots, Contact c, Tri ok, Vec2 s,
                   Vec2 t, std::array<std::uint32_t, 3> e0, std::array<std::uint32_t, 3> e1) {
  if (ok == Tri::no) return;
  Cand cd;
  cd.seg = {c, s, t, ok == Tri::maybe};
  cd.end0 = e0;
  cd.end1 = e1;
  cd.slot0 = slots.slot(e0);
  cd.slot1 = slots.slot(e1);
  cd.uncertain = ok == Tri::maybe;
  cands.push_back(cd);
}

// The closed-cone test tri_and(tri_and(x1, x2), tri_or(y1, y2)), its
// four pure tests evaluated lazily (a `no` from x1 or x2 decides alone).
template <class X1, class X2, class Y1, class Y2>
Tri cone(X1&& x1, X2&& x2, Y1&& y1, Y2&& y2) {
  const Tri a1 = x1();
  if (a1 == Tri::no) return Tri::no;
  const Tri a2 = x2();
  if (a2 == Tri::no) return Tri::no;
  return tri_and(tri_and(a1, a2), tri_or(y1(), y2()));
}

// Type-A: edge i of A against convex vertex j of B_k; −R m_i in the closed
// cone (n_{j−1}, n_j). cross(n, u) and dot(n, u) with u = −R m (error
// rot_rel·|m|₁ per coordinate) and exact n: γ₂ on the float products plus
// the perturbation of u times |n|₁.
void type_a_candidates(const Task& task, Rotation r, const SliceBounds& k0, const EndSlots& slots,
                       std::vector<Cand>& cands) {
  const std::vector<Vec2>& a = task.moving.vertices;
  const std::uint32_t na = static_cast<std::uint32_t>(a.size());
  for (std::uint32_t i = 0; i < na; ++i) {
    const Vec2 m = edge_normal(a, i);
    const Vec2 uu = -r.apply(m);
    const double em = k0.rot_rel * (std::fabs(m.x) + std::fabs(m.y));
    for (std::uint32_t k = 0; k < task.statics.size(); ++k) {
      const std::vector<Vec2>& b = task.statics[k].vertices;
      const std::uint32_t nb = static_cast<std::uint32_t>(b.size());
      for (std::uint32_t j = 0; j < nb; ++j) {
        if (!slots.convex[slots.offset[k] + j]) continue;
        const Vec2 n1 = edge_normal(b, (j + nb - 1) % nb), n2 = edge_normal(b, j);
        const auto bound = [&](Vec2 n) {
          return kSafety * (gamma(2) * (std::fabs(n.x * uu.y) + std::fabs(n.y * uu.x) +
                                        std::fabs(n.x * uu.x) + std::fabs(n.y * uu.y)) +
                            em * (std::fabs(n.x) + std::fabs(n.y)));
        };
        const Tri ok = cone([&] { return non_negative(cross(n1, uu), bound(n1)); },
                            [&] { return non_negative(cross(uu, n2), bound(n2)); },
                            [&] { return positive(dot(n1, uu), bound(n1)); },
                            [&] { return positive(dot(n2, uu), bound(n2)); });
        if (ok == Tri::no) continue;
        add_candidate(cands, slots, {ContactType::A, j, i, k}, ok, b[j] - r.apply(a[i]),
                      b[j] - r.apply(a[(i + 1) % na]), {i, k, j}, {(i + 1) % na, k, j});
      }
    }
  }
}

// Type-B: convex vertex i of A against edge j of B_k; −n_j in the closed
// cone (R m_{i−1}, R m_i).
void type_b_candidates(const Task& task, Rotation r, const SliceBounds& k0, const EndSlots& slots,
                       std::vector<Cand>& cands) {
  const std::vector<Vec2>& a = task.moving.vertices;
  const std::uint32_t na = static_cast<std::uint32_t>(a.size());
  for (std::uint32_t i = 0; i < na; ++i) {
    if (!convex_at(a, i)) continue;
    const Vec2 m1r = edge_normal(a, (i + na - 1) % na), m2r = edge_normal(a, i);
    const Vec2 m1 = r.apply(m1r), m2 = r.apply(m2r);
    const double e1 = k0.rot_rel * (std::fabs(m1r.x) + std::fabs(m1r.y));
    const double e2 = k0.rot_rel * (std::fabs(m2r.x) + std::fabs(m2r.y));
    for (std::uint32_t k = 0; k < task.statics.size(); ++k) {
      const std::vector<Vec2>& b = task.statics[k].vertices;
      const std::uint32_t nb = static_cast<std::uint32_t>(b.size());
      for (std::uint32_t j = 0; j < nb; ++j) {
        const Vec2 uu = -edge_normal(b, j);
        const auto bound = [&](Vec2 m, double em) {
          return kSafety * (gamma(2) * (std::fabs(m.x * uu.y) + std::fabs(m.y * uu.x) +
                                        std::fabs(m.x * uu.x) + std::fabs(m.y * uu.y)) +
                            em * (std::fabs(uu.x) + std::fabs(uu.y)));
        };
        const Tri ok = cone([&] { return non_negative(cross(m1, uu), bound(m1, e1)); },
                            [&] { return non_negative(cross(uu, m2), bound(m2, e2)); },
                            [&] { return positive(dot(m1, uu), bound(m1, e1)); },
                            [&] { return positive(dot(m2, uu), bound(m2, e2)); });
        if (ok == Tri::no) continue;
        add_candidate(cands, slots, {ContactType::B, i, j, k}, ok, b[j] - r.apply(a[i]),
                      b[(j + 1) % nb] - r.apply(a[i]), {i, k, j}, {i, k, (j + 1) % nb});
      }
    }
  }
}

// The candidates, type-A then type-B.
std::vector<Cand> candidates(const Task& task, Rotation r, const SliceBounds& k0,
                             const EndSlots& slots) {
  std::vector<Cand> cands;
  // A capacity guess: a convex pair has |A| + Σ|B| candidates; the bound
  // 2|A|·Σ|B| (one type-A and one type-B per (i, j)) would be far too much
  // memory for large tasks.
  cands.reserve(2 * (task.moving.vertices.size() + slots.total));
  type_a_candidates(task, r, k0, slots, cands);
  type_b_candidates(task, r, k0, slots, cands);
  return cands;
}

// Two candidates that continue each other through a straight vertex: the
// two edges of B_k at a straight vertex against one vertex of A, or the two
// edges of A at a straight vertex against one vertex of B_k. Their
// segments are translates (or, for A, images under one rigid motion) of
// consecutive collinear edges, so they lie on one line and meet only at
// the shared end — exactly, whatever the rotation.
bool straight_at(const std::vector<Vec2>& v, std::size_t i) {
  const std::size_t n = v.size();
  return orient2d(v[(i + n - 1) % n], v[i], v[(i + 1) % n]) == Sign::zero;
}
bool straight_continuation(const Task& task, const Contact& x, const Contact& y) {
  if (x.type != y.type || x.object != y.object) return false;
  if (x.type == ContactType::B) {
    if (x.vertex != y.vertex) return false;
    const std::vector<Vec2>& b = task.statics[x.object].vertices;
    const std::uint32_t nb = static_cast<std::uint32_t>(b.size());
    if (nb == 0) return false;  // (a valid task has ≥ 3 vertices per polygon)
    if ((x.edge + 1) % nb == y.edge) return straight_at(b, y.edge);
    if ((y.edge + 1) % nb == x.edge) return straight_at(b, x.edge);
    return false;
  }
  if (x.vertex != y.vertex) return false;
  const std::vector<Vec2>& a = task.moving.vertices;
  const std::uint32_t n = static_cast<std::uint32_t>(a.size());
  if (n == 0) return false;
  if ((x.edge + 1) % n == y.edge) return straight_at(a, y.edge);
  if ((y.edge + 1) % n == x.edge) return straight_at(a, x.edge);
  return false;
}

// A crossing of candidates i < j, seen from i.
struct PairCross {
  Crossing x;
  std::uint32_t i = 0, j = 0;
};

// Pairs ("candidate pairs" stage): shared structural ends, crossings, and
// everything else uncertain. The crossings in pair order (i < j,
// lexicographic): the n-th is the n-th crossing pair, seen from i; each
// candidate's cross_count counts its crossings.
std::vector<PairCross> pair_crossings(const Task& task, std::vector<Cand>& cands, double E,
                                      const BudgetGuard& guard) {
  const std::size_t nc = cands.size();
  std::vector<PairCross> pair_cross;
  guard.check("candidate pairs", 0, nc);
  for (std::size_t i = 0; i < nc; ++i) {
    if (i % 64 == 0) guard.check("candidate pairs", i, nc);
    for (std::size_t j = i + 1; j < nc; ++j) {
      Cand& p = cands[i];
      Cand& q = cands[j];
      const Vec2 p0 = p.seg.source, p1 = p.seg.target, q0 = q.seg.source, q1 = q.seg.target;
      const bool shared =
          p.slot0 == q.slot0 || p.slot0 == q.slot1 || p.slot1 == q.slot0 || p.slot1 == q.slot1;
      if (shared) {
        // They meet at the shared end; anything more is a collinear overlap,
        // except where they continue each other along a straight vertex.
        if (straight_continuation(task, p.seg.contact, q.seg.contact)) continue;
        const Vec2 other_q = (p.slot0 == q.slot0 || p.slot1 == q.slot0) ? q1 : q0;
        const Vec2 other_p = (p.slot0 == q.slot0 || p.slot0 == q.slot1) ? p1 : p0;
        if (!orient(p0, p1, other_q, E).certain() || !orient(q0, q1, other_p, E).certain()) {
          p.uncertain = q.uncertain = true;
        }
        continue;
      }
      Crossing x;
      const Rel rel = relate(p0, p1, q0, q1, E, &x);
      if (rel == Rel::disjoint) continue;
      if (rel == Rel::uncertain) {
        p.uncertain = q.uncertain = true;
        continue;
      }
      pair_cross.push_back({x, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
      ++p.cross_count;
      ++q.cross_count;
    }
  }
  return pair_cross;
}

// Each candidate's crossings, contiguous, in pair order (so by the other
// candidate's index: the pairs (i, c) with i < c come before (c, j)).
std::vector<CrossView> cross_views(std::vector<Cand>& cands,
                                   const std::vector<PairCross>& pair_cross) {
  std::vector<CrossView> views(2 * pair_cross.size());
  std::uint32_t first = 0;
  for (Cand& c : cands) {
    c.cross_first = first;
    first += c.cross_count;
    c.cross_count = 0;
  }
  for (std::uint32_t n = 0; n < pair_cross.size(); ++n) {
    const PairCross& pc = pair_cross[n];
    Cand& p = cands[pc.i];
    Cand& q = cands[pc.j];
    views[p.cross_first + p.cross_count++] = {pc.x, pc.j, n};
    const Crossing y{pc.x.r, pc.x.r_err, pc.x.s, pc.x.s_err};
    views[q.cross_first + q.cross_count++] = {y, pc.i, n};
  }
  return views;
}

// Vertices: structural ends and crossings, numbered in order of first use
// (kNone: not yet a vertex), by end slot and by crossing pair, with the
// abscissa keys of the vertices for the vertical decomposition
// (slice_internal.hpp): an end (i, k, j) is b_j − R a_i; a type-B candidate
// of a vertical edge of B (b_j.x == b_{j+1}.x exactly) is exactly vertical,
// at x = b_j.x − (R a_i).x.
class SliceVertices {
 public:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  SliceVertices(const Task& task, const std::vector<Cand>& cands, std::uint32_t slots,
                std::size_t crossings, double E, std::vector<SliceVertex>& vertices)
      : task_(task),
        cands_(cands),
        E_(E),
        vertices_(vertices),
        end_vertex_(task.moving.vertices.size() * slots, kNone),
        cross_vertex_(crossings, kNone) {
    vertices_.reserve(2 * cands.size() + crossings);
    keys.reserve(2 * cands.size() + crossings);
  }

  std::vector<XKey> keys;

  // The vertex at the end `id` (slot sl) of a candidate, at p.
  std::uint32_t end(const std::array<std::uint32_t, 3>& id, std::uint32_t sl, Vec2 p) {
    std::uint32_t& index = end_vertex_[sl];
    if (index == kNone) {
      index = static_cast<std::uint32_t>(vertices_.size());
      SliceVertex v;
      v.p = p;
      v.err = E_;
      std::size_t count = 0;
      for (const Cand& c : cands_) count += c.slot0 == sl || c.slot1 == sl;
      v.contacts.reserve(count);
      for (const Cand& c : cands_) {
        if (c.slot0 == sl || c.slot1 == sl) v.contacts.push_back(c.seg.contact);
      }
      std::sort(v.contacts.begin(), v.contacts.end(), contact_less);
      keys.push_back({true, id[0], task_.statics[id[1]].vertices[id[2]].x, index});
      vertices_.push_back(std::move(v));
    }
    return index;
  }

  // The vertex at the crossing `pair` of candidates i and j, at p within err.
  std::uint32_t crossing(std::uint32_t i, std::uint32_t j, std::uint32_t pair, Vec2 p, double err) {
    std::uint32_t& index = cross_vertex_[pair];
    if (index == kNone) {
      index = static_cast<std::uint32_t>(vertices_.size());
      SliceVertex v;
      v.p = p;
      v.err = err;
      v.contacts = {cands_[i].seg.contact, cands_[j].seg.contact};
      std::sort(v.contacts.begin(), v.contacts.end(), contact_less);
      XKey xk{false, 0, 0.0, index};
      for (const std::uint32_t c : {i, j}) {
        if (!vertical_b(cands_[c])) continue;
        // On an exactly vertical candidate the exact crossing has that
        // candidate's exact abscissa; its ends' double x is within E of it.
        v.p.x = cands_[c].seg.source.x;
        v.err = std::max(v.err, E_);
        xk = {true, cands_[c].seg.contact.vertex,
              task_.statics[cands_[c].seg.contact.object].vertices[cands_[c].seg.contact.edge].x,
              index};
        break;
      }
      keys.push_back(xk);
      vertices_.push_back(std::move(v));
    }
    return index;
  }

 private:
  bool vertical_b(const Cand& c) const {
    if (c.seg.contact.type != ContactType::B) return false;
    const std::vector<Vec2>& b = task_.statics[c.seg.contact.object].vertices;
    return b[c.seg.contact.edge].x == b[(c.seg.contact.edge + 1) % b.size()].x;
  }

  const Task& task_;
  const std::vector<Cand>& cands_;
  double E_;
  std::vector<SliceVertex>& vertices_;
  std::vector<std::uint32_t> end_vertex_;
  std::vector<std::uint32_t> cross_vertex_;
};

// Whether the free side of candidate ci's face is free near a point of it:
// a test placement between the face and the nearest other candidate hit by
// the ray from that point along the face's free-side normal (so inside the
// arrangement face next to the piece), certainly free, certainly
// overlapping, or maybe.
class FreeSideTest {
 public:
  FreeSideTest(const Task& task, Rotation r, const SliceBounds& k0, const std::vector<Cand>& cands)
      : task_(task), r_(r), k_(k0), cands_(cands), placed_(task.moving.vertices.size()) {
    scale_ = k0.la + k0.lb;
    if (!(scale_ > 0)) scale_ = 1;
  }

  // At the point p0 + sm·d of candidate ci's face (unit free-side normal
  // nr), the placement `frac` of the way to the nearest hit.
  Tri at(std::uint32_t ci, Vec2 p0, Vec2 d, Vec2 nr, double sm, double frac) {
    const std::vector<Vec2>& a = task_.moving.vertices;
    const std::size_t na = a.size(), nc = cands_.size();
    const double E = k_.E, rho = k_.rho, la = k_.la, rot_rel = k_.rot_rel, scale = scale_;
    const Vec2 mid = p0 + sm * d;
    double hmin = std::numeric_limits<double>::infinity();
    for (std::uint32_t o = 0; o < nc; ++o) {
      if (o == ci) continue;
      const Vec2 q0 = cands_[o].seg.source, qd = cands_[o].seg.target - q0;
      const double den = cross(nr, qd);
      const Vec2 w = q0 - mid;
      // A candidate nearly parallel to the ray: its hit distance is
      // ill-conditioned; trust no placement near it.
      if (std::fabs(den) <= 1e-6 * (std::fabs(qd.x) + std::fabs(qd.y))) {
        const double lateral = std::fabs(cross(nr, w));
        if (lateral <= 1e-6 * (std::fabs(w.x) + std::fabs(w.y) + scale)) return Tri::maybe;
        continue;
      }
      const double h = cross(w, qd) / den;
      const double along = cross(w, nr) / den;
      if (h > 0 && along >= -0.01 && along <= 1.01) hmin = std::min(hmin, h);
    }
    double delta = std::isfinite(hmin) ? frac * hmin : 0.5 * scale;
    delta = std::min(delta, 0.5 * scale);
    // The test point must be clearly off the face: far beyond the errors of
    // the face's position and of the ray's hit.
    const double margin = kSafety * (4 * E + 8 * u * (std::fabs(mid.x) + std::fabs(mid.y) + scale));
    if (!(delta > margin && (!std::isfinite(hmin) || hmin - delta > margin))) return Tri::maybe;
    const Vec2 q = mid + delta * nr;
    for (std::size_t i = 0; i < na; ++i) placed_[i] = q + r_.apply(a[i]);
    // Placed vertices: the rotation's error and one rounding of the sum.
    const double eq =
        kSafety * (u * (std::fabs(q.x) + std::fabs(q.y) + (1 + rho) * la) + (1 + u) * rot_rel * la);
    Tri any = Tri::no;
    for (const Polygon& b : task_.statics) {
      any = tri_or(any, polygons_intersect(placed_, b.vertices, eq));
    }
    return any == Tri::no ? Tri::yes : (any == Tri::yes ? Tri::no : Tri::maybe);
  }

 private:
  const Task& task_;
  Rotation r_;
  const SliceBounds k_;
  const std::vector<Cand>& cands_;
  std::vector<Vec2> placed_;
  double scale_ = 1.0;
};

// Pieces ("pieces" stage): each candidate's face cut at its crossings, each
// part kept when its free side is free (or maybe free: then uncertain).
void pieces(std::vector<Cand>& cands, std::vector<CrossView>& views, SliceVertices& vertices,
            FreeSideTest& free_side_at, double E, const BudgetGuard& guard, Slice& out) {
  const std::size_t nc = cands.size();
  out.pieces.reserve(nc + views.size());  // at most one piece per breakpoint interval
  // Breakpoints along the current face: (parameter, vertex).
  std::vector<std::pair<double, std::uint32_t>> bps;
  for (std::uint32_t ci = 0; ci < nc; ++ci) {
    if (ci % 64 == 0) guard.check("pieces", ci, nc);
    Cand& c = cands[ci];
    CrossView* const xs = views.data() + c.cross_first;
    const std::size_t nx = c.cross_count;
    std::sort(xs, xs + nx, [](const CrossView& x, const CrossView& y) { return x.x.s < y.x.s; });
    // Order along the face, and distinct from the ends, must be certain.
    for (std::size_t k = 0; k < nx; ++k) {
      const Crossing& x = xs[k].x;
      if (x.s - x.s_err <= 0 || x.s + x.s_err >= 1) c.uncertain = true;
      if (k + 1 < nx && xs[k + 1].x.s - x.s <= x.s_err + xs[k + 1].x.s_err) c.uncertain = true;
    }
    const Vec2 p0 = c.seg.source, p1 = c.seg.target, d = p1 - p0;
    const double len = norm(d);
    const Vec2 nr = (1.0 / len) * perp_cw(d);  // unit normal towards the free side
    bps.clear();
    bps.push_back({0.0, vertices.end(c.end0, c.slot0, p0)});
    for (std::size_t k = 0; k < nx; ++k) {
      const Crossing& x = xs[k].x;
      const Vec2 at = p0 + x.s * d;
      const double err = kSafety * (E + x.s_err * (std::fabs(d.x) + std::fabs(d.y)) + 2 * E +
                                    2 * u * (std::fabs(at.x) + std::fabs(at.y)));
      bps.push_back({x.s, vertices.crossing(ci, xs[k].other, xs[k].pair, at, err)});
    }
    bps.push_back({1.0, vertices.end(c.end1, c.slot1, p1)});

    for (std::size_t k = 0; k + 1 < bps.size(); ++k) {
      // Any placement in the face next to the piece decides; an exact tie at
      // one (a placed vertex exactly on an edge of B, as nice rational
      // rotations give) is retried at others.
      Tri free_side = Tri::maybe;
      for (const double f : {0.5, 0.3, 0.7, 0.2, 0.8}) {
        const double sm = bps[k].first + f * (bps[k + 1].first - bps[k].first);
        for (const double frac : {0.5, 0.25}) {
          free_side = free_side_at.at(ci, p0, d, nr, sm, frac);
          if (free_side != Tri::maybe) break;
        }
        if (free_side != Tri::maybe) break;
      }
      if (free_side == Tri::no) continue;
      ContactPiece piece;
      piece.source = bps[k].second;
      piece.target = bps[k + 1].second;
      piece.contact = c.seg.contact;
      piece.uncertain = c.uncertain || free_side == Tri::maybe;
      if (free_side == Tri::maybe) ++out.uncertain_decisions;
      out.pieces.push_back(piece);
    }
  }
}

}  // namespace

Slice compute_slice(const Task& task, double phi, const SliceOptions& options) {
  return compute_slice(task, Rotation::of(phi), kLibmRelative, options);
}

Slice compute_slice(const Task& task, Rotation r, double rho, const SliceOptions& options) {
  Slice out;
  out.rotation = r;
  out.rotation_err = rho;
  const SliceBounds k0 = slice_bounds(task, rho);
  const double E = k0.E;
  out.point_err = E;

  const EndSlots slots(task);
  std::vector<Cand> cands = candidates(task, r, k0, slots);
  const std::size_t nc = cands.size();
  const Budget unlimited;
  const BudgetGuard guard(options.budget ? *options.budget : unlimited);
  const std::vector<PairCross> pair_cross = pair_crossings(task, cands, E, guard);
  std::vector<CrossView> views = cross_views(cands, pair_cross);

  SliceVertices vertices(task, cands, slots.total, pair_cross.size(), E, out.vertices);
  FreeSideTest free_side_at(task, r, k0, cands);
  pieces(cands, views, vertices, free_side_at, E, guard, out);
  out.candidates.reserve(nc);
  for (const Cand& c : cands) {
    out.candidates.push_back(c.seg);
    if (c.uncertain) ++out.uncertain_decisions;
  }
  guard.check("free cells", 0);
  decompose_free(out, vertices.keys, options.decompose_free);
  out.uncertain = out.uncertain_decisions > 0;
  return out;
}

}  // namespace gur::fast
