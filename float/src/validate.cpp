// Validation of a task model (docs/task-format.md lists every code).
//
// Every geometric decision goes through the exact orientation predicate of
// predicates.hpp; where it answers `uncertain` (coordinates outside its exact
// range) the finding is `predicate_uncertain`, never a guess.
//
// Simplicity is decided by a Shamos–Hoey sweep (O(n log n)): the first pair
// of edges that meet anywhere other than at the shared vertex of two
// consecutive edges is reported. The overlap of static objects is decided
// from the edges of pairs of objects whose bounding boxes meet (see
// check_pair below for why the tests used there are sufficient).
#include "gur/fast/validate.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <numeric>
#include <optional>
#include <set>
#include <utility>

#include "gur/fast/predicates.hpp"

namespace gur::fast {

std::string to_string(const Diagnostic& d) {
  std::string s = d.severity == Severity::warning ? "warning: " : "";
  if (!d.path.empty()) s += d.path + ": ";
  return s + d.message;
}

bool has_errors(std::span<const Diagnostic> ds) noexcept {
  return std::any_of(ds.begin(), ds.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::error; });
}

namespace {

// ---------------------------------------------------------------------------
// Messages

std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string pt(Vec2 p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }

std::string at(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string edge_name(std::size_t j, std::size_t n) {
  return "edge " + std::to_string(j) + " (vertex " + std::to_string(j) + " -> vertex " +
         std::to_string((j + 1) % n) + ")";
}

struct Sink {
  std::vector<Diagnostic>& ds;
  void error(std::string path, std::string code, std::string message) {
    ds.push_back({Severity::error, std::move(path), std::move(code), std::move(message)});
  }
  void warning(std::string path, std::string code, std::string message) {
    ds.push_back({Severity::warning, std::move(path), std::move(code), std::move(message)});
  }
};

const char* const kUncertainWhy =
    "an orientation test is uncertain: the coordinates lie outside the range where gur's exact "
    "predicates are exact (mixing nonzero magnitudes more than about 2^458 apart); rescale or "
    "round the coordinates";

const char* const kTooLargeWhy =
    " exceeds 2^1020 (about 1.1e307), the largest magnitude gur supports (sums and "
    "differences of coordinates, and the C-face ends b - R(phi) a, must stay finite doubles); "
    "rescale the task (choose a larger length unit)";

// ---------------------------------------------------------------------------
// Exact geometric helpers (all on top of orient2d)

bool lex_less(Vec2 a, Vec2 b) noexcept { return a.x < b.x || (a.x == b.x && a.y < b.y); }

int cmp(double a, double b) noexcept { return a < b ? -1 : (a > b ? 1 : 0); }

// For p, q collinear with w and both different from w: whether they lie on
// the same ray from w. Exact: comparisons of the inputs only.
bool same_side(Vec2 w, Vec2 p, Vec2 q) noexcept {
  return cmp(p.x, w.x) == cmp(q.x, w.x) && cmp(p.y, w.y) == cmp(q.y, w.y);
}

// orient2d recording an uncertain answer (read as zero): the caller checks
// `uncertain` before trusting any conclusion. Segment predicates are those
// of predicates.hpp.
using Orient = OrientRecorder;
using Meet = SegmentMeet;

// Where the supporting lines of [p, q] and [r, s] meet (floating point, for
// messages only).
Vec2 crossing_point(Vec2 p, Vec2 q, Vec2 r, Vec2 s) {
  const Vec2 d1 = q - p;
  const Vec2 d2 = s - r;
  const double den = cross(d1, d2);
  if (den == 0.0) return p;
  const double t = cross(r - p, d2) / den;
  return p + t * d1;
}

bool on_segment(Vec2 p, Vec2 q, Vec2 r, Orient& orient) {
  return orient(p, q, r) == Sign::zero && on_collinear_segment(p, q, r);
}

// ---------------------------------------------------------------------------
// Simplicity: Shamos–Hoey sweep

// The sweep visits vertices in lexicographic (x, y) order; an edge is active
// from its lexicographically smaller endpoint `l` to the larger `r`.
// Precondition: the vertices are pairwise distinct (checked before).
class SimplicitySweep {
 public:
  explicit SimplicitySweep(const std::vector<Vec2>& v)
      : v_(v), n_(v.size()), status_(Less{this}), where_(n_) {
    segs_.reserve(n_);
    for (std::size_t j = 0; j < n_; ++j) {
      const Vec2 a = v_[j];
      const Vec2 b = v_[(j + 1) % n_];
      segs_.push_back(lex_less(a, b) ? Seg{a, b} : Seg{b, a});
    }
  }

  // True when the polygon is simple. Otherwise `first`/`second` name the
  // offending pair of edges, or `orient.uncertain` is set.
  bool run() {
    std::vector<std::uint32_t> order(n_);
    std::iota(order.begin(), order.end(), 0U);
    std::sort(order.begin(), order.end(),
              [this](std::uint32_t a, std::uint32_t b) { return lex_less(v_[a], v_[b]); });
    for (const std::uint32_t vi : order) {
      const Vec2 p = v_[vi];
      const std::uint32_t incident[2] = {static_cast<std::uint32_t>((vi + n_ - 1) % n_), vi};
      // Edges ending here leave before edges starting here enter.
      for (const std::uint32_t e : incident) {
        if (segs_[e].r == p && !remove(e)) return false;
      }
      for (const std::uint32_t e : incident) {
        if (segs_[e].l == p && !insert(e)) return false;
      }
      if (orient.uncertain) return false;
    }
    return !orient.uncertain;
  }

  Orient orient;
  std::uint32_t first = 0;
  std::uint32_t second = 0;

 private:
  struct Seg {
    Vec2 l;
    Vec2 r;
  };

  // Strict order of active edges from bottom to top at the sweep position.
  // One argument is always the edge being inserted, whose left endpoint is
  // the current event point; the comparison is made at that point.
  struct Less {
    SimplicitySweep* s;
    bool operator()(std::uint32_t a, std::uint32_t b) const { return s->below(a, b); }
  };

  bool below(std::uint32_t a, std::uint32_t b) {
    if (a == b) return false;
    const bool b_later = !lex_less(segs_[b].l, segs_[a].l);
    return b_later ? above(b, a) : !above(a, b);
  }

  // Whether edge s (the later one: s.l >= t.l) is above edge t. A left
  // endpoint on an active edge is a violation; it is remembered and
  // confirmed by test_pair after the insertion.
  bool above(std::uint32_t s, std::uint32_t t) {
    const Seg& S = segs_[s];
    const Seg& T = segs_[t];
    Sign o = Sign::zero;
    if (S.l == T.l) {
      o = orient(T.l, T.r, S.r);
      if (o == Sign::zero) flag(t, s);
    } else {
      o = orient(T.l, T.r, S.l);
      if (o == Sign::zero) {
        flag(t, s);
        o = orient(T.l, T.r, S.r);
      }
    }
    if (o == Sign::zero) return s > t;  // only after a violation; any fixed order
    return o == Sign::positive;
  }

  void flag(std::uint32_t a, std::uint32_t b) {
    if (!flagged_) flagged_ = std::make_pair(a, b);
  }

  bool adjacent(std::uint32_t a, std::uint32_t b) const {
    return (a + 1) % n_ == b || (b + 1) % n_ == a;
  }

  // Whether edges a and b (a != b) meet anywhere other than at the shared
  // vertex of consecutive edges. Records the pair when they do.
  bool violates(std::uint32_t a, std::uint32_t b) {
    bool bad = false;
    if (adjacent(a, b)) {
      // Consecutive edges meet elsewhere only when they fold back onto each
      // other: collinear, with both far endpoints on the same side.
      const std::uint32_t shared = (a + 1) % n_ == b ? b : a;
      const std::uint32_t first_edge = shared == b ? a : b;  // ends at `shared`
      const Vec2 s = v_[shared];
      const Vec2 p = v_[first_edge];
      const Vec2 q = v_[(shared + 1) % n_];
      bad = orient(p, s, q) == Sign::zero && same_side(s, p, q);
    } else {
      bad =
          segments_meet(v_[a], v_[(a + 1) % n_], v_[b], v_[(b + 1) % n_], orient) != Meet::disjoint;
    }
    if (bad) {
      first = std::min(a, b);
      second = std::max(a, b);
    }
    return bad && !orient.uncertain;
  }

  bool remove(std::uint32_t e) {
    const auto it = where_[e];
    const auto above_it = std::next(it);
    const bool has_below = it != status_.begin();
    const auto below_it = has_below ? std::prev(it) : status_.end();
    status_.erase(it);
    if (has_below && above_it != status_.end() && violates(*below_it, *above_it)) return false;
    return !orient.uncertain;
  }

  bool insert(std::uint32_t e) {
    flagged_.reset();
    const auto [it, inserted] = status_.insert(e);
    if (orient.uncertain) return false;
    if (flagged_ && violates(flagged_->first, flagged_->second)) return false;
    if (!inserted) {
      // The order ties only after a left endpoint fell on an active edge,
      // which violates() has just confirmed; kept for safety.
      first = std::min(e, *it);
      second = std::max(e, *it);
      return false;
    }
    where_[e] = it;
    if (it != status_.begin() && violates(*std::prev(it), e)) return false;
    const auto next = std::next(it);
    if (next != status_.end() && violates(e, *next)) return false;
    return !orient.uncertain;
  }

  const std::vector<Vec2>& v_;
  std::size_t n_;
  std::vector<Seg> segs_;
  std::set<std::uint32_t, Less> status_;
  std::vector<std::set<std::uint32_t, Less>::iterator> where_;
  std::optional<std::pair<std::uint32_t, std::uint32_t>> flagged_;
};

// Describes how edges a < b of a non-simple polygon meet.
std::string describe_self_intersection(const std::vector<Vec2>& v, std::uint32_t a,
                                       std::uint32_t b) {
  const std::size_t n = v.size();
  const std::string prefix = "the polygon is not simple: ";
  const bool consecutive = (a + 1) % n == b || (b + 1) % n == a;
  if (consecutive) {
    const std::uint32_t shared = (a + 1) % n == b ? b : a;
    return prefix + "it folds back on itself at vertex " + std::to_string(shared) + " " +
           pt(v[shared]) + ": " + edge_name(a, n) + " and " + edge_name(b, n) +
           " overlap along a line (a spike)";
  }
  const Vec2 p = v[a];
  const Vec2 q = v[(a + 1) % n];
  const Vec2 r = v[b];
  const Vec2 s = v[(b + 1) % n];
  Orient orient;
  const Sign o1 = orient(p, q, r);
  const Sign o2 = orient(p, q, s);
  if (o1 == Sign::zero && o2 == Sign::zero) {
    return prefix + edge_name(a, n) + " and " + edge_name(b, n) + " overlap along a line";
  }
  if (segments_meet(p, q, r, s, orient) == Meet::cross) {
    return prefix + edge_name(a, n) + " and " + edge_name(b, n) + " cross at about " +
           pt(crossing_point(p, q, r, s));
  }
  // A vertex of one edge lies on the other.
  const std::pair<std::size_t, std::size_t> cases[4] = {
      {b, a}, {(b + 1) % n, a}, {a, b}, {(a + 1) % n, b}};
  for (const auto& [vertex, edge] : cases) {
    Orient o;
    if (on_segment(v[edge], v[(edge + 1) % n], v[vertex], o)) {
      return prefix + "vertex " + std::to_string(vertex) + " " + pt(v[vertex]) + " lies on " +
             edge_name(edge, n);
    }
  }
  return prefix + edge_name(a, n) + " and " + edge_name(b, n) + " meet";
}

// ---------------------------------------------------------------------------
// Radii

struct RadiiCheck {
  const Polygon& poly;
  const std::string& path;
  bool eps_scalar;
  bool eps_t_scalar;
  bool ok = true;  // every radius present, finite and non-negative

  void one_array(const std::vector<double>& r, bool scalar, const char* key,
                 const char* negative_code, const char* what, Sink& out) {
    const std::string p = path + "." + key;
    const std::size_t n = poly.size();
    if (r.size() != n) {
      out.error(p, "wrong_length",
                "has " + std::to_string(r.size()) + " entries, expected " + std::to_string(n) +
                    " (one per vertex)");
      ok = false;
    }
    const std::size_t count = scalar ? std::min<std::size_t>(1, r.size()) : r.size();
    for (std::size_t i = 0; i < count; ++i) {
      const std::string where = scalar ? p : at(p, i);
      const std::string name =
          scalar ? std::string(key) : std::string(key) + "[" + std::to_string(i) + "]";
      if (!std::isfinite(r[i])) {
        out.error(where, "non_finite", name + " is not finite (" + num(r[i]) + ")");
        ok = false;
      } else if (std::fabs(r[i]) > kMaxTaskMagnitude) {
        out.error(where, "magnitude_too_large", name + " = " + num(r[i]) + kTooLargeWhy);
        ok = false;
      } else if (r[i] < 0.0) {
        out.error(where, negative_code,
                  name + " = " + num(r[i]) + " is negative; " + what + " must be >= 0");
        ok = false;
      }
    }
  }

  void run(Sink& out) {
    one_array(poly.eps, eps_scalar, "eps", "negative_eps", "an uncertainty radius", out);
    one_array(poly.eps_t, eps_t_scalar, "eps_t", "negative_eps_t", "a manufacturing tolerance",
              out);
    // eps_t <= eps, wherever both are finite.
    const std::size_t m = std::min(poly.eps.size(), poly.eps_t.size());
    const char* const why = " (a manufacturing tolerance cannot exceed the uncertainty radius)";
    auto bad = [&](std::size_t i) {
      return std::isfinite(poly.eps[i]) && std::isfinite(poly.eps_t[i]) &&
             poly.eps_t[i] > poly.eps[i];
    };
    auto eps_name = [&](std::size_t i) {
      return eps_scalar ? std::string("eps") : "eps[" + std::to_string(i) + "]";
    };
    if (eps_t_scalar) {
      std::size_t count = 0;
      std::size_t first = 0;
      for (std::size_t i = 0; i < m; ++i) {
        if (bad(i) && count++ == 0) first = i;
      }
      if (count > 0) {
        std::string msg = "eps_t = " + num(poly.eps_t[first]) + " exceeds " + eps_name(first) +
                          " = " + num(poly.eps[first]);
        if (!eps_scalar) {
          msg += count == 1 ? " (vertex " + std::to_string(first) + ")"
                            : " (vertex " + std::to_string(first) + ", and " +
                                  std::to_string(count - 1) + " more)";
        }
        out.error(path + ".eps_t", "eps_t_exceeds_eps", msg + why);
        ok = false;
      }
    } else {
      for (std::size_t i = 0; i < m; ++i) {
        if (!bad(i)) continue;
        out.error(at(path + ".eps_t", i), "eps_t_exceeds_eps",
                  "eps_t[" + std::to_string(i) + "] = " + num(poly.eps_t[i]) + " exceeds " +
                      eps_name(i) + " = " + num(poly.eps[i]) + why);
        ok = false;
      }
    }
  }
};

// ---------------------------------------------------------------------------
// One polygon

void check_geometry(const Polygon& poly, const std::string& path, bool radii_ok, Sink& out) {
  const std::vector<Vec2>& v = poly.vertices;
  const std::size_t n = v.size();
  const std::string vpath = path + ".vertices";

  // Repeated consecutive vertices, including the last repeating the first.
  bool repeated = false;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (i + 1) % n;
    if (!(v[i] == v[k])) continue;
    repeated = true;
    if (k == 0) {
      out.error(at(vpath, n - 1), "duplicate_vertex",
                "the last vertex (" + std::to_string(n - 1) + ") repeats the first " + pt(v[0]) +
                    "; do not close the polygon: the last edge runs back to vertex 0 by itself");
    } else {
      out.error(at(vpath, k), "duplicate_vertex",
                "vertex " + std::to_string(k) + " repeats vertex " + std::to_string(i) + " " +
                    pt(v[i]) + "; remove it");
    }
  }
  if (repeated) return;

  // Two non-consecutive vertices at the same point: the polygon touches
  // itself there (the sweep below assumes distinct vertices).
  {
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0U);
    std::sort(order.begin(), order.end(), [&v](std::uint32_t a, std::uint32_t b) {
      return lex_less(v[a], v[b]) || (v[a] == v[b] && a < b);
    });
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const std::uint32_t a = order[i];
      const std::uint32_t b = order[i + 1];
      if (v[a] == v[b]) {
        out.error(vpath, "self_intersection",
                  "the polygon is not simple: vertex " + std::to_string(b) +
                      " coincides with vertex " + std::to_string(a) + " at " + pt(v[a]) +
                      " (the boundary touches itself there)");
        return;
      }
    }
  }

  {
    SimplicitySweep sweep(v);
    const bool simple = sweep.run();
    if (sweep.orient.uncertain) {
      out.error(
          vpath, "predicate_uncertain",
          std::string("cannot decide exactly whether the polygon is simple: ") + kUncertainWhy);
      return;
    }
    if (!simple) {
      out.error(vpath, "self_intersection",
                describe_self_intersection(v, sweep.first, sweep.second));
      return;
    }
  }

  Orient orient;
  // Orientation, decided at the lexicographically smallest vertex: it is a
  // vertex of the convex hull, and its neighbours are not collinear with it
  // in a simple polygon (they would fold back), so the sign is never zero.
  {
    const std::size_t i =
        static_cast<std::size_t>(std::min_element(v.begin(), v.end(), lex_less) - v.begin());
    const Sign o = orient(v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
    if (orient.uncertain) {
      out.error(
          vpath, "predicate_uncertain",
          std::string("cannot decide exactly the orientation of the polygon: ") + kUncertainWhy);
      return;
    }
    if (o == Sign::negative) {
      out.error(vpath, "clockwise",
                "the vertices are in clockwise order; gur-task/1 wants them counter-clockwise: "
                "reverse the order of the vertices (and of per-vertex eps/eps_t arrays)");
    }
  }

  // Straight angles: a vertex collinear with both neighbours (between them,
  // since the polygon is simple).
  for (std::size_t i = 0; i < n; ++i) {
    const Sign o = orient(v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
    if (orient.uncertain) {
      out.error(at(vpath, i), "predicate_uncertain",
                std::string("cannot decide exactly whether vertex ") + std::to_string(i) +
                    " is collinear with its neighbours: " + kUncertainWhy);
      return;
    }
    if (o == Sign::zero) {
      out.warning(at(vpath, i), "collinear_vertex",
                  "vertex " + std::to_string(i) + " " + pt(v[i]) +
                      " lies on the straight line between its neighbours (a straight angle): "
                      "its contacts coincide with those of edges " +
                      std::to_string((i + n - 1) % n) + " and " + std::to_string(i));
    }
  }

  // Edges too short for the endpoint disks to bound their orientation. The
  // same test as EdgeFeature::orientation_bounded, so the two always agree.
  if (radii_ok) {
    for (std::size_t j = 0; j < n; ++j) {
      const EdgeFeature e = edge_feature(poly, j);
      if (e.orientation_bounded) continue;
      out.warning(at(vpath, j), "orientation_unbounded",
                  edge_name(j, n) + " has length " + num(e.length) +
                      ", not longer than 2·eps = " + num(2.0 * e.eps) +
                      ": the uncertainty disks of its endpoints overlap and do not bound its "
                      "orientation (the on-line estimator handles it; gur validate --strict "
                      "refuses it)");
    }
  }
}

// ---------------------------------------------------------------------------
// Static layout

struct Box {
  double xmin, xmax, ymin, ymax;
};

Box box_of(Vec2 a, Vec2 b) {
  return {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)};
}

Box box_of(const Polygon& p) {
  Box b{p.vertices[0].x, p.vertices[0].x, p.vertices[0].y, p.vertices[0].y};
  for (const Vec2 q : p.vertices) {
    b.xmin = std::min(b.xmin, q.x);
    b.xmax = std::max(b.xmax, q.x);
    b.ymin = std::min(b.ymin, q.y);
    b.ymax = std::max(b.ymax, q.y);
  }
  return b;
}

bool boxes_meet(const Box& a, const Box& b) {
  return a.xmin <= b.xmax && b.xmin <= a.xmax && a.ymin <= b.ymax && b.ymin <= a.ymax;
}

// The open interior wedge of a counter-clockwise polygon at boundary point w:
// the directions from ray w->s turning counter-clockwise to ray w->e.
struct Wedge {
  Vec2 w, s, e;
};

Wedge vertex_wedge(const Polygon& p, std::size_t i) {
  const std::size_t n = p.size();
  return {p.vertices[i], p.vertices[(i + 1) % n], p.vertices[(i + n - 1) % n]};
}

// The wedge at w, a point of edge j of p (an endpoint or inside it).
Wedge edge_point_wedge(const Polygon& p, std::size_t j, Vec2 w) {
  const std::size_t n = p.size();
  const std::size_t k = (j + 1) % n;
  if (w == p.vertices[j]) return vertex_wedge(p, j);
  if (w == p.vertices[k]) return vertex_wedge(p, k);
  return {w, p.vertices[k], p.vertices[j]};  // a half-plane, to the left of the edge
}

// Angular order of directions (from w) measured counter-clockwise from ray
// w->s, in [0, 2π). half(): 0 for [0, π), 1 for [π, 2π).
int half(Vec2 w, Vec2 s, Vec2 x, Orient& orient) {
  const Sign o = orient(w, s, x);
  if (o == Sign::positive) return 0;
  if (o == Sign::zero && same_side(w, s, x)) return 0;
  return 1;
}

bool angle_less(Vec2 w, Vec2 s, Vec2 x, Vec2 y, Orient& orient) {
  const int hx = half(w, s, x, orient);
  const int hy = half(w, s, y, orient);
  if (hx != hy) return hx < hy;
  return orient(w, x, y) == Sign::positive;
}

bool same_direction(Vec2 w, Vec2 p, Vec2 q, Orient& orient) {
  return orient(w, p, q) == Sign::zero && same_side(w, p, q);
}

// Whether direction w->d lies strictly inside the open wedge (w, s, e).
bool in_open_wedge(const Wedge& g, Vec2 d, Orient& orient) {
  return !same_direction(g.w, g.s, d, orient) && angle_less(g.w, g.s, d, g.e, orient);
}

// Two open angular intervals at the same point meet iff they start on the
// same ray or the start of one lies inside the other.
bool wedges_meet(const Wedge& a, const Wedge& b, Orient& orient) {
  return same_direction(a.w, a.s, b.s, orient) || in_open_wedge(a, b.s, orient) ||
         in_open_wedge(b, a.s, orient);
}

// Whether w, which is not on the boundary of p, lies inside p: parity of the
// crossings of the ray from w towards +x, decided exactly.
bool strictly_inside(const Polygon& p, Vec2 w, Orient& orient) {
  const std::size_t n = p.size();
  bool inside = false;
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2 a = p.vertices[j];
    const Vec2 b = p.vertices[(j + 1) % n];
    if ((a.y > w.y) == (b.y > w.y)) continue;
    const Sign o = orient(a, b, w);
    if ((b.y > a.y && o == Sign::positive) || (b.y < a.y && o == Sign::negative)) inside = !inside;
  }
  return inside;
}

class LayoutCheck {
 public:
  LayoutCheck(std::span<const Polygon> statics, Sink& out) : statics_(statics), out_(out) {}

  void run() {
    const std::size_t m = statics_.size();
    boxes_.reserve(m);
    for (const Polygon& p : statics_) {
      // Outside the precondition (fewer than 3 vertices): nothing to compare.
      boxes_.push_back(p.size() >= 3 ? box_of(p) : Box{INFINITY, -INFINITY, INFINITY, -INFINITY});
    }
    // Pairs of objects whose boxes meet: sweep the boxes by xmin.
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) {
      return boxes_[a].xmin < boxes_[b].xmin || (boxes_[a].xmin == boxes_[b].xmin && a < b);
    });
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    std::vector<std::size_t> active;
    for (const std::size_t k : order) {
      std::erase_if(active, [&](std::size_t a) { return boxes_[a].xmax < boxes_[k].xmin; });
      for (const std::size_t a : active) {
        if (boxes_meet(boxes_[a], boxes_[k])) pairs.emplace_back(std::min(a, k), std::max(a, k));
      }
      active.push_back(k);
    }
    // Report in document order: by the later object, then the earlier one.
    std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
      return std::pair(a.second, a.first) < std::pair(b.second, b.first);
    });
    for (const auto& [k, l] : pairs) check_pair(k, l);
  }

 private:
  struct EdgeRef {
    std::size_t object;
    std::size_t index;
    Box box;
  };

  std::string name(std::size_t k) const { return "static[" + std::to_string(k) + "]"; }

  void overlap(std::size_t k, std::size_t l, const std::string& how) {
    out_.error(name(l), "objects_overlap",
               "overlaps " + name(k) + ": " + how +
                   " (static objects may touch along their boundaries but their interiors must "
                   "be disjoint)");
  }

  void uncertain(std::size_t k, std::size_t l) {
    out_.error(name(l), "predicate_uncertain",
               "cannot decide exactly whether it overlaps " + name(k) + ": " + kUncertainWhy);
  }

  // Interiors of simple CCW polygons P = B_k and Q = B_l meet iff
  //  (a) an edge of one crosses an edge of the other at interior points, or
  //  (b) at a point where the boundaries touch (a vertex of one on the
  //      boundary of the other) their open interior wedges meet, or
  //  (c) the boundaries do not meet at all and one polygon lies inside the
  //      other.
  // Why (a)-(c) suffice: if x ∈ ∂P lies inside Q, follow ∂P from x; without
  // a crossing it can leave int Q only at a touching point y that is a vertex
  // of P or Q, and the direction back to x, which bounds P's wedge at y, lies
  // inside Q's wedge there, so the wedges meet. If neither boundary enters
  // the other's interior, the interiors are equal or disjoint, and equal
  // polygons have equal wedges at their (touching) vertices.
  void check_pair(std::size_t k, std::size_t l) {
    const Polygon& P = statics_[k];
    const Polygon& Q = statics_[l];
    std::vector<EdgeRef> edges;
    auto collect = [&edges](const Polygon& poly, std::size_t object, const Box& other) {
      const std::size_t n = poly.size();
      for (std::size_t j = 0; j < n; ++j) {
        const Box b = box_of(poly.vertices[j], poly.vertices[(j + 1) % n]);
        if (boxes_meet(b, other)) edges.push_back({object, j, b});
      }
    };
    collect(P, k, boxes_[l]);
    collect(Q, l, boxes_[k]);
    std::sort(edges.begin(), edges.end(), [](const EdgeRef& a, const EdgeRef& b) {
      return a.box.xmin < b.box.xmin ||
             (a.box.xmin == b.box.xmin &&
              std::pair(a.object, a.index) < std::pair(b.object, b.index));
    });
    std::vector<const EdgeRef*> active_p;
    std::vector<const EdgeRef*> active_q;
    Orient orient;
    bool touched = false;
    for (const EdgeRef& e : edges) {
      auto& mine = e.object == k ? active_p : active_q;
      auto& other = e.object == k ? active_q : active_p;
      std::erase_if(other, [&e](const EdgeRef* f) { return f->box.xmax < e.box.xmin; });
      for (const EdgeRef* f : other) {
        if (!boxes_meet(e.box, f->box)) continue;
        const EdgeRef& pe = e.object == k ? e : *f;  // the edge of P
        const EdgeRef& qe = e.object == k ? *f : e;  // the edge of Q
        const std::optional<std::string> how =
            examine(P, k, pe.index, Q, qe.index, orient, touched);
        if (orient.uncertain) return uncertain(k, l);
        if (how) return overlap(k, l, *how);
      }
      mine.push_back(&e);
    }
    if (touched) return;
    if (strictly_inside(Q, P.vertices[0], orient)) {
      if (orient.uncertain) return uncertain(k, l);
      return overlap(k, l, name(k) + " lies inside it");
    }
    if (strictly_inside(P, Q.vertices[0], orient)) {
      if (orient.uncertain) return uncertain(k, l);
      return overlap(k, l, "it lies inside " + name(k));
    }
    if (orient.uncertain) uncertain(k, l);
  }

  // Edge i of P against edge j of Q: a description when they show that the
  // interiors meet; sets `touched` when the boundaries meet.
  std::optional<std::string> examine(const Polygon& P, std::size_t k, std::size_t i,
                                     const Polygon& Q, std::size_t j, Orient& orient,
                                     bool& touched) {
    const Vec2 a = P.vertices[i];
    const Vec2 b = P.vertices[(i + 1) % P.size()];
    const Vec2 c = Q.vertices[j];
    const Vec2 d = Q.vertices[(j + 1) % Q.size()];
    const Meet m = segments_meet(a, b, c, d, orient);
    if (m == Meet::disjoint) return std::nullopt;
    if (m == Meet::cross) {
      return "its edge " + std::to_string(j) + " crosses edge " + std::to_string(i) + " of " +
             name(k) + " at about " + pt(crossing_point(a, b, c, d));
    }
    touched = true;
    // Every touching point of the two closed segments at an endpoint.
    auto test = [&](const Polygon& owner, std::size_t vertex, const Polygon& host, std::size_t edge,
                    Vec2 ha, Vec2 hb) -> std::optional<std::string> {
      const Vec2 w = owner.vertices[vertex];
      if (!on_segment(ha, hb, w, orient)) return std::nullopt;
      if (!wedges_meet(vertex_wedge(owner, vertex), edge_point_wedge(host, edge, w), orient)) {
        return std::nullopt;
      }
      return "their interiors meet at " + pt(w) + ", where their boundaries touch";
    };
    const std::size_t i1 = (i + 1) % P.size();
    const std::size_t j1 = (j + 1) % Q.size();
    for (auto r : {test(P, i, Q, j, c, d), test(P, i1, Q, j, c, d), test(Q, j, P, i, a, b),
                   test(Q, j1, P, i, a, b)}) {
      if (r) return r;
    }
    return std::nullopt;
  }

  std::span<const Polygon> statics_;
  Sink& out_;
  std::vector<Box> boxes_;
};

// ---------------------------------------------------------------------------
// Paths

struct PathToken {
  bool is_index = false;
  std::size_t index = 0;
  std::string_view key;
};

// Splits "static[1].vertices[3][0]" / `moving["odd key"]` into tokens.
std::vector<PathToken> tokens(std::string_view p) {
  std::vector<PathToken> out;
  std::size_t i = 0;
  auto read_key = [&]() {
    const std::size_t start = i;
    while (i < p.size() && p[i] != '.' && p[i] != '[') ++i;
    out.push_back({false, 0, p.substr(start, i - start)});
  };
  if (!p.empty() && p[0] != '[') read_key();
  while (i < p.size()) {
    if (p[i] == '.') {
      ++i;
      read_key();
    } else if (p[i] == '[') {
      ++i;
      if (i < p.size() && p[i] == '"') {
        const std::size_t start = i;
        ++i;
        while (i < p.size() && p[i] != '"') i += p[i] == '\\' ? 2 : 1;
        i = std::min(i + 1, p.size());
        out.push_back({false, 0, p.substr(start, i - start)});
      } else {
        std::size_t v = 0;
        while (i < p.size() && p[i] >= '0' && p[i] <= '9') {
          v = v * 10 + static_cast<std::size_t>(p[i] - '0');
          ++i;
        }
        out.push_back({true, v, {}});
      }
      if (i < p.size() && p[i] == ']') ++i;
    } else {
      ++i;  // not a path we write; skip the character
    }
  }
  return out;
}

int key_rank(std::string_view k) {
  static constexpr std::string_view kOrder[] = {"format", "name",     "units",  "moving",
                                                "static", "vertices", "eps",    "eps_t",
                                                "type",   "vertex",   "object", "edge"};
  for (std::size_t i = 0; i < std::size(kOrder); ++i) {
    if (kOrder[i] == k) return static_cast<int>(i);
  }
  return static_cast<int>(std::size(kOrder));
}

}  // namespace

// ---------------------------------------------------------------------------
// Public entry points

RadiiForm radii_form(const Polygon& poly) noexcept {
  auto uniform = [](const std::vector<double>& r) {
    if (r.empty()) return false;
    const auto bits = std::bit_cast<std::uint64_t>(r[0]);
    return std::all_of(r.begin(), r.end(),
                       [bits](double x) { return std::bit_cast<std::uint64_t>(x) == bits; });
  };
  return {uniform(poly.eps), uniform(poly.eps_t)};
}

std::vector<Diagnostic> validate_polygon(const Polygon& poly, const std::string& path,
                                         RadiiForm form) {
  std::vector<Diagnostic> ds;
  Sink out{ds};
  const std::size_t n = poly.size();
  bool geometry = true;
  if (n < 3) {
    out.error(path + ".vertices", "too_few_vertices",
              "a polygon needs at least 3 vertices, got " + std::to_string(n));
    geometry = false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = poly.vertices[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      out.error(at(path + ".vertices", i), "non_finite",
                "vertex " + std::to_string(i) + " " + pt(p) + " is not finite");
      geometry = false;
    } else if (std::fabs(p.x) > kMaxTaskMagnitude || std::fabs(p.y) > kMaxTaskMagnitude) {
      out.error(at(path + ".vertices", i), "magnitude_too_large",
                "vertex " + std::to_string(i) + " " + pt(p) + kTooLargeWhy);
      geometry = false;
    }
  }
  RadiiCheck radii{poly, path, form.eps_scalar && poly.eps.size() == n,
                   form.eps_t_scalar && poly.eps_t.size() == n};
  radii.run(out);
  if (geometry) check_geometry(poly, path, radii.ok, out);
  sort_by_path(ds);
  return ds;
}

std::vector<Diagnostic> validate_static_layout(std::span<const Polygon> statics) {
  std::vector<Diagnostic> ds;
  Sink out{ds};
  LayoutCheck(statics, out).run();
  sort_by_path(ds);
  return ds;
}

std::vector<Diagnostic> validate(const Task& task) {
  std::vector<Diagnostic> ds;
  // Absurd sizes are refused before any work proportional to them.
  std::size_t total = task.moving.size();
  for (std::size_t k = 0; k <= task.statics.size(); ++k) {
    if (total > kMaxTotalVertices) {
      const std::string path = k == 0 ? "moving" : "static[" + std::to_string(k - 1) + "]";
      ds.push_back({Severity::error, path + ".vertices", "too_many_vertices",
                    "the task has more than " + std::to_string(kMaxTotalVertices) +
                        " vertices (the limit, gur::fast::kMaxTotalVertices)"});
      return ds;
    }
    if (k < task.statics.size()) total += task.statics[k].size();
  }
  if (task.statics.empty()) {
    ds.push_back({Severity::error, "static", "no_static_objects",
                  "a task needs at least one static object"});
  }
  auto append = [&ds](std::vector<Diagnostic> more) {
    ds.insert(ds.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  };
  append(validate_polygon(task.moving, "moving", radii_form(task.moving)));
  for (std::size_t k = 0; k < task.statics.size(); ++k) {
    append(validate_polygon(task.statics[k], "static[" + std::to_string(k) + "]",
                            radii_form(task.statics[k])));
  }
  if (!has_errors(ds)) append(validate_static_layout(task.statics));
  sort_by_path(ds);
  return ds;
}

bool path_before(std::string_view a, std::string_view b) {
  const std::vector<PathToken> ta = tokens(a);
  const std::vector<PathToken> tb = tokens(b);
  const std::size_t m = std::min(ta.size(), tb.size());
  for (std::size_t i = 0; i < m; ++i) {
    const PathToken& x = ta[i];
    const PathToken& y = tb[i];
    if (x.is_index != y.is_index) return x.is_index;
    if (x.is_index) {
      if (x.index != y.index) return x.index < y.index;
      continue;
    }
    const int rx = key_rank(x.key);
    const int ry = key_rank(y.key);
    if (rx != ry) return rx < ry;
    if (x.key != y.key) return x.key < y.key;
  }
  return ta.size() < tb.size();
}

void sort_by_path(std::vector<Diagnostic>& ds) {
  if (ds.size() < 2) return;
  std::vector<std::size_t> order(ds.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&ds](std::size_t x, std::size_t y) {
    return path_before(ds[x].path, ds[y].path);
  });
  std::vector<Diagnostic> sorted;
  sorted.reserve(ds.size());
  for (const std::size_t i : order) sorted.push_back(std::move(ds[i]));
  ds = std::move(sorted);
}

}  // namespace gur::fast
