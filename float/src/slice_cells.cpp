// The vertical decomposition of the interior of C_free in the float C-slice
// (docs/cell-partition.md §8.2): walls through the vertices of C_contact,
// the trapezoids between consecutive walls and the boundary pieces above
// and below, merged across walls that no vertex blocks, and the graphs
// G_free and G_contact. It mirrors exact/src/slice.cpp's decompose_free
// decision for decision; each decision is certified against its bound or
// counted as uncertain (and then taken by its float value).
//
// The decisions and their bounds:
//   * the order of two abscissae: equal when their XKeys are (same double
//     computation of equal exact values), otherwise certainly_less with the
//     vertices' per-coordinate bounds;
//   * the order of two vertices on one wall: certainly_less on y;
//   * a vertex against a piece crossing its wall: the sign of orient() of
//     the piece's ends and the vertex, each within its vertex's bound (the
//     vertex is never on the piece: it would split it);
//   * two pieces crossing one wall: the sign of orient() of the piece whose
//     left end is further right against the other piece (that end lies in
//     the other's x-range, and pieces do not cross between vertices).
// Everything else (which gaps are free, which cells continue across a wall,
// which cells are adjacent) follows from these orders combinatorially.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include "slice_internal.hpp"

namespace gur::fast::slice_detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct PieceGeom {
  std::uint32_t left = 0;  // vertex indices
  std::uint32_t right = 0;
  std::int32_t gl = -1;  // wall of the left and right ends
  std::int32_t gr = -1;
  bool vertical = false;
  bool free_above = false;  // non-vertical: the free side is above
};

// An element of a wall, bottom to top: a vertex on it, or a piece crossing it.
struct Element {
  bool is_vertex = false;
  std::uint32_t index = 0;  // vertex or piece
};

struct Gap {
  std::int32_t bottom = -1;
  std::int32_t top = -1;
  std::uint32_t cell = 0;
};

class Decomposer {
 public:
  Decomposer(Slice& s, const std::vector<XKey>& keys) : s_(s), keys_(keys) {}

  void run() {
    if (!build_walls()) return;
    build_pieces();
    const std::size_t nw = s_.walls.size();
    order_size_.reserve(nw);
    vertex_rank_.assign(nw * s_.vertices.size(), -1);
    cross_rank_.assign(nw * pg_.size(), -1);
    vertical_first_.reserve(nw + 1);
    for (std::size_t w = 0; w < nw; ++w) order_wall(w);
    sweep();
    finish_cells();
  }

  std::size_t uncertain = 0;

 private:
  Slice& s_;
  const std::vector<XKey>& keys_;
  std::vector<std::int32_t> wall_of_;  // per vertex
  std::vector<PieceGeom> pg_;
  // Per wall w, in flat arrays (one allocation each, not one per wall): the
  // number of elements on it; the rank of each vertex (or −1) at
  // vertex_rank_[w·|V| + v] and of each crossing piece (or −1) at
  // cross_rank_[w·|P| + p]; the rank spans of its vertical pieces at
  // verticals_[vertical_first_[w], vertical_first_[w + 1]).
  std::vector<std::int32_t> order_size_;
  std::vector<std::int32_t> vertex_rank_;
  std::vector<std::int32_t> cross_rank_;
  std::vector<std::pair<std::int32_t, std::int32_t>> verticals_;
  std::vector<std::size_t> vertical_first_{0};
  std::vector<Element> el_;  // order_wall's buffer
  std::vector<std::int32_t> cell_left_, cell_right_;

  const SliceVertex& vx(std::uint32_t v) const { return s_.vertices[v]; }

  // 1. Walls: the used vertices grouped by abscissa.
  bool build_walls() {
    std::vector<char> used(s_.vertices.size(), 0);
    for (const ContactPiece& p : s_.pieces) {
      if (p.source >= used.size() || p.target >= used.size()) return false;
      used[p.source] = used[p.target] = 1;
    }
    std::vector<std::uint32_t> ids;
    ids.reserve(s_.vertices.size());
    for (std::uint32_t v = 0; v < used.size(); ++v) {
      if (!used[v]) continue;
      if (!std::isfinite(vx(v).p.x) || !std::isfinite(vx(v).p.y) || !std::isfinite(vx(v).err)) {
        ++uncertain;
        return false;
      }
      ids.push_back(v);
    }
    const auto key_tuple = [&](std::uint32_t v) {
      const XKey& k = keys_[v];
      return std::tuple(vx(v).p.x, !k.structural, k.structural ? k.a_vertex : k.id,
                        k.structural ? k.bx : 0.0);
    };
    std::sort(ids.begin(), ids.end(),
              [&](std::uint32_t a, std::uint32_t b) { return key_tuple(a) < key_tuple(b); });
    wall_of_.assign(s_.vertices.size(), -1);
    // A wall per run of vertices whose keys equal the run's first, its
    // vertex list allocated once.
    s_.walls.reserve(ids.size());
    for (std::size_t n = 0; n < ids.size();) {
      std::size_t end = n + 1;
      while (end < ids.size() && keys_[ids[n]] == keys_[ids[end]]) ++end;
      Wall w{vx(ids[n]).p.x, vx(ids[n]).err,
             std::vector<std::uint32_t>(ids.begin() + static_cast<std::ptrdiff_t>(n),
                                        ids.begin() + static_cast<std::ptrdiff_t>(end))};
      for (const std::uint32_t v : w.vertices) {
        w.err = std::max(w.err, vx(v).err);
        wall_of_[v] = static_cast<std::int32_t>(s_.walls.size());
      }
      s_.walls.push_back(std::move(w));
      n = end;
    }
    // Consecutive walls must be certainly apart.
    for (std::size_t w = 1; w < s_.walls.size(); ++w) {
      if (!certainly_less(s_.walls[w - 1].x, s_.walls[w - 1].err, s_.walls[w].x, s_.walls[w].err)) {
        ++uncertain;
      }
    }
    return true;
  }

  // 2. Pieces: ends by wall, vertical or with their free side.
  void build_pieces() {
    pg_.reserve(s_.pieces.size());
    for (const ContactPiece& p : s_.pieces) {
      PieceGeom g;
      const std::int32_t ws = wall_of_[p.source], wt = wall_of_[p.target];
      g.vertical = ws == wt;
      if (ws <= wt) {
        g.left = p.source;
        g.right = p.target;
      } else {
        g.left = p.target;
        g.right = p.source;
      }
      g.gl = std::min(ws, wt);
      g.gr = std::max(ws, wt);
      // CB on the left of source → target: going right, CB is above.
      g.free_above = ws > wt;
      pg_.push_back(g);
    }
  }

  double err3(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return std::max({vx(a).err, vx(b).err, vx(c).err});
  }

  // Whether vertex v is above piece p (p crosses v's wall, or v is in p's
  // x-range off p).
  bool vertex_above(std::uint32_t v, std::uint32_t p) {
    const PieceGeom& g = pg_[p];
    const Orient o = orient(vx(g.left).p, vx(g.right).p, vx(v).p, err3(g.left, g.right, v));
    if (!o.certain()) ++uncertain;
    return o.value > 0;
  }

  bool vertex_below_vertex(std::uint32_t a, std::uint32_t b) {
    const double ya = vx(a).p.y, yb = vx(b).p.y;
    if (certainly_less(ya, vx(a).err, yb, vx(b).err)) return true;
    if (certainly_less(yb, vx(b).err, ya, vx(a).err)) return false;
    ++uncertain;
    return ya < yb;
  }

  // Whether piece p is below piece q where both span a common x-range.
  bool piece_below(std::uint32_t p, std::uint32_t q) {
    const PieceGeom& a = pg_[p];
    const PieceGeom& b = pg_[q];
    if (a.left == b.left) {
      if (a.gr == b.gr) return vertex_below_vertex(a.right, b.right);
      // The shorter one's right end lies in the other's x-range.
      if (a.gr < b.gr) return !vertex_above(a.right, q);
      return vertex_above(b.right, p);
    }
    if (a.gl == b.gl) return vertex_below_vertex(a.left, b.left);
    if (b.gl > a.gl) return vertex_above(b.left, p);
    return !vertex_above(a.left, q);
  }

  bool element_below(const Element& x, const Element& y) {
    if (x.is_vertex && y.is_vertex) return vertex_below_vertex(x.index, y.index);
    if (x.is_vertex) return !vertex_above(x.index, y.index);
    if (y.is_vertex) return vertex_above(y.index, x.index);
    return piece_below(x.index, y.index);
  }

  // 3. The elements of each wall, bottom to top (insertion sort: robust to
  // an uncertain, possibly inconsistent comparison).
  void order_wall(std::size_t w) {
    std::vector<Element>& el = el_;
    el.clear();
    for (std::uint32_t v : s_.walls[w].vertices) el.push_back({true, v});
    for (std::uint32_t p = 0; p < pg_.size(); ++p) {
      if (!pg_[p].vertical && pg_[p].gl < static_cast<std::int32_t>(w) &&
          pg_[p].gr > static_cast<std::int32_t>(w)) {
        el.push_back({false, p});
      }
    }
    for (std::size_t i = 1; i < el.size(); ++i) {
      for (std::size_t j = i; j > 0 && element_below(el[j], el[j - 1]); --j) {
        std::swap(el[j], el[j - 1]);
      }
    }
    std::int32_t* const vr = vertex_rank_.data() + w * s_.vertices.size();
    std::int32_t* const cr = cross_rank_.data() + w * pg_.size();
    for (std::size_t r = 0; r < el.size(); ++r) {
      (el[r].is_vertex ? vr : cr)[el[r].index] = static_cast<std::int32_t>(r);
    }
    for (const PieceGeom& g : pg_) {
      if (g.vertical && g.gl == static_cast<std::int32_t>(w)) {
        verticals_.push_back(std::minmax(vr[g.left], vr[g.right]));
      }
    }
    vertical_first_.push_back(verticals_.size());
    order_size_.push_back(static_cast<std::int32_t>(el.size()));
  }

  std::int32_t vertex_rank(std::size_t w, std::uint32_t v) const {
    return vertex_rank_[w * s_.vertices.size() + v];
  }

  // The rank of piece p at wall w (its end there, or its crossing); −1 /
  // size for the unbounded bottom / top.
  std::int32_t rank_at(std::int32_t p, std::size_t w, bool top) const {
    if (p < 0) return top ? order_size_[w] : -1;
    const PieceGeom& g = pg_[static_cast<std::size_t>(p)];
    if (g.gl == static_cast<std::int32_t>(w)) return vertex_rank(w, g.left);
    if (g.gr == static_cast<std::int32_t>(w)) return vertex_rank(w, g.right);
    return cross_rank_[w * pg_.size() + static_cast<std::size_t>(p)];
  }

  double y_at(std::int32_t p, double x) const {
    if (p < 0) return kNaN;
    const PieceGeom& g = pg_[static_cast<std::size_t>(p)];
    const Vec2 l = vx(g.left).p, r = vx(g.right).p;
    if (r.x == l.x) return 0.5 * (l.y + r.y);
    return l.y + (r.y - l.y) * ((x - l.x) / (r.x - l.x));
  }

  // 4. The sweep over the slabs between consecutive walls.
  void sweep() {
    const std::size_t m = s_.walls.size();
    // Reused across slabs: the pieces crossing the slab, the free gaps
    // between them, and the previous slab's gaps.
    std::vector<std::uint32_t> active;
    std::vector<Gap> gaps, prev;
    active.reserve(pg_.size());
    gaps.reserve(pg_.size() + 1);
    prev.reserve(pg_.size() + 1);
    // A capacity guess only (the counts are known after the sweep): as many
    // cells as pieces plus one, twice as many G_free arcs.
    s_.cells.reserve(pg_.size() + 1);
    cell_left_.reserve(pg_.size() + 1);
    cell_right_.reserve(pg_.size() + 1);
    s_.free_adjacency.reserve(2 * pg_.size() + 2);
    for (std::size_t sl = 0; sl <= m; ++sl) {
      const bool left_inf = sl == 0, right_inf = sl == m;
      double xm = 0.0;
      if (m == 0) {
        xm = 0.0;
      } else if (left_inf) {
        xm = s_.walls[0].x - 1.0;
      } else if (right_inf) {
        xm = s_.walls[m - 1].x + 1.0;
      } else {
        xm = 0.5 * (s_.walls[sl - 1].x + s_.walls[sl].x);
      }
      active.clear();
      if (!left_inf && !right_inf) {
        for (std::uint32_t p = 0; p < pg_.size(); ++p) {
          if (!pg_[p].vertical && pg_[p].gl <= static_cast<std::int32_t>(sl - 1) &&
              pg_[p].gr >= static_cast<std::int32_t>(sl)) {
            active.push_back(p);
          }
        }
        const std::size_t wl = sl - 1, wr = sl;
        std::sort(active.begin(), active.end(), [&](std::uint32_t a, std::uint32_t b) {
          const auto ka = std::pair(rank_at(static_cast<std::int32_t>(a), wl, false),
                                    rank_at(static_cast<std::int32_t>(a), wr, false));
          const auto kb = std::pair(rank_at(static_cast<std::int32_t>(b), wl, false),
                                    rank_at(static_cast<std::int32_t>(b), wr, false));
          return ka < kb;
        });
        // The orders at the two walls must agree (pieces do not cross
        // inside a slab; two may meet at a vertex on either wall, not on
        // both); a disagreement comes from an uncertain decision.
        for (std::size_t i = 1; i < active.size(); ++i) {
          const auto p = static_cast<std::int32_t>(active[i - 1]);
          const auto q = static_cast<std::int32_t>(active[i]);
          const bool same_left = rank_at(p, wl, false) == rank_at(q, wl, false);
          const std::int32_t rp = rank_at(p, wr, false), rq = rank_at(q, wr, false);
          if (rp > rq || (same_left && rp == rq)) ++uncertain;
        }
      }
      gaps.clear();
      for (std::size_t g = 0; g <= active.size(); ++g) {
        Gap gap;
        gap.bottom = g == 0 ? -1 : static_cast<std::int32_t>(active[g - 1]);
        gap.top = g == active.size() ? -1 : static_cast<std::int32_t>(active[g]);
        const bool free_b = g == 0 || pg_[active[g - 1]].free_above;
        const bool free_t = g == active.size() || !pg_[active[g]].free_above;
        if (free_b != free_t) ++uncertain;  // only after an uncertain decision
        if (free_b) gaps.push_back(gap);
      }

      for (Gap& gap : gaps) {
        bool merged = false;
        if (sl > 0) {
          const std::size_t w = sl - 1;
          for (std::size_t i = 0; i < prev.size(); ++i) {
            if (prev[i].bottom != gap.bottom || prev[i].top != gap.top) continue;
            const std::int32_t lo = rank_at(gap.bottom, w, false);
            const std::int32_t hi = rank_at(gap.top, w, true);
            bool blocked = false;
            for (std::uint32_t v : s_.walls[w].vertices) {
              const std::int32_t r = vertex_rank(w, v);
              if (r > lo && r < hi) blocked = true;
            }
            if (!blocked) {
              gap.cell = prev[i].cell;
              merged = true;
            }
            break;
          }
        }
        if (!merged) {
          FreeCell cell;
          cell.left_unbounded = left_inf;
          if (!left_inf) {
            cell.left_wall = static_cast<std::int32_t>(sl - 1);
            cell.x_left = s_.walls[sl - 1].x;
          }
          const double yb = y_at(gap.bottom, xm), yt = y_at(gap.top, xm);
          double ys = 0.0;
          if (gap.bottom >= 0 && gap.top >= 0) {
            ys = 0.5 * (yb + yt);
          } else if (gap.bottom >= 0) {
            ys = yb + 1.0;
          } else if (gap.top >= 0) {
            ys = yt - 1.0;
          }
          cell.sample = {xm, ys};
          cell.bottom = gap.bottom;
          cell.top = gap.top;
          gap.cell = static_cast<std::uint32_t>(s_.cells.size());
          s_.cells.push_back(cell);
          cell_left_.push_back(left_inf ? -1 : static_cast<std::int32_t>(sl - 1));
          cell_right_.push_back(-1);
        }
        cell_right_[gap.cell] = right_inf ? -1 : static_cast<std::int32_t>(sl);
      }

      if (sl > 0) adjacency(sl - 1, prev, gaps);
      std::swap(prev, gaps);
    }
  }

  // G_free arcs across wall w: cells on both sides whose wall stretches
  // overlap with positive length not covered by vertical pieces.
  void adjacency(std::size_t w, const std::vector<Gap>& prev, const std::vector<Gap>& gaps) {
    for (const Gap& a : prev) {
      for (const Gap& b : gaps) {
        if (a.cell == b.cell) continue;
        const std::int32_t lo = std::max(rank_at(a.bottom, w, false), rank_at(b.bottom, w, false));
        const std::int32_t hi = std::min(rank_at(a.top, w, true), rank_at(b.top, w, true));
        if (lo >= hi) continue;
        bool open = false;
        for (std::int32_t r = lo; r < hi && !open; ++r) {
          bool covered = false;
          for (std::size_t k = vertical_first_[w]; k < vertical_first_[w + 1]; ++k) {
            const auto [y0, y1] = verticals_[k];
            if (y0 <= r && y1 >= r + 1) covered = true;
          }
          if (!covered) open = true;
        }
        if (open) {
          s_.free_adjacency.push_back(
              {std::min(a.cell, b.cell), std::max(a.cell, b.cell), static_cast<std::uint32_t>(w)});
        }
      }
    }
  }

  void finish_cells() {
    for (std::size_t c = 0; c < s_.cells.size(); ++c) {
      FreeCell& cell = s_.cells[c];
      cell.right_unbounded = cell_right_[c] < 0;
      if (!cell.right_unbounded) {
        cell.right_wall = cell_right_[c];
        cell.x_right = s_.walls[static_cast<std::size_t>(cell_right_[c])].x;
      }
      double err = 0.0;
      if (cell.left_wall >= 0) err = s_.walls[static_cast<std::size_t>(cell.left_wall)].err;
      if (cell.right_wall >= 0) {
        err = std::max(err, s_.walls[static_cast<std::size_t>(cell.right_wall)].err);
      }
      cell.x_err = err;
      const double xl = cell.left_unbounded ? kNaN : cell.x_left;
      const double xr = cell.right_unbounded ? kNaN : cell.x_right;
      cell.y_bottom_left = cell.left_unbounded ? kNaN : y_at(cell.bottom, xl);
      cell.y_bottom_right = cell.right_unbounded ? kNaN : y_at(cell.bottom, xr);
      cell.y_top_left = cell.left_unbounded ? kNaN : y_at(cell.top, xl);
      cell.y_top_right = cell.right_unbounded ? kNaN : y_at(cell.top, xr);
    }
    auto& fa = s_.free_adjacency;
    std::sort(fa.begin(), fa.end(), [](const FreeAdjacency& a, const FreeAdjacency& b) {
      return std::pair(a.a, a.b) < std::pair(b.a, b.b);
    });
    fa.erase(std::unique(fa.begin(), fa.end(),
                         [](const FreeAdjacency& a, const FreeAdjacency& b) {
                           return a.a == b.a && a.b == b.b;
                         }),
             fa.end());
  }
};

// Connected components of n nodes joined by arcs (union–find), numbered in
// order of their smallest node; returns their count and calls
// number(x, component of x) for every node x in increasing order. A root is
// always the smallest node of its set (a union links the larger root to the
// smaller), so a node is its set's first iff it is its own root.
template <class Arcs, class Ends, class Number>
std::size_t components(std::size_t n, const Arcs& arcs, Ends ends, Number number,
                       std::vector<std::uint32_t>& parent) {
  parent.resize(n);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& arc : arcs) {
    const auto [a, b] = ends(arc);
    const std::uint32_t ra = find(a), rb = find(b);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
  std::size_t count = 0;
  for (std::uint32_t x = 0; x < n; ++x) {
    const std::uint32_t r = find(x);
    number(x, r, r == x ? static_cast<std::uint32_t>(count++) : UINT32_MAX);
  }
  return count;
}

}  // namespace

void decompose_free(Slice& s, const std::vector<XKey>& keys, bool cells) {
  if (cells) {
    Decomposer d(s, keys);
    d.run();
    s.uncertain_cell_decisions += d.uncertain;
    s.uncertain_decisions += d.uncertain;
  }

  // G_contact: pieces meeting at a vertex. The pieces at vertex v are
  // at[first[v], first[v + 1]), in increasing order (a piece with both ends
  // at v listed once).
  const std::size_t nv = s.vertices.size();
  std::vector<std::uint32_t> first(nv + 1, 0);
  for (const ContactPiece& p : s.pieces) {
    if (p.source < nv) ++first[p.source + 1];
    if (p.target < nv) ++first[p.target + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  std::vector<std::uint32_t> at(first[nv]), fill(first.begin(), first.end() - 1);
  for (std::uint32_t p = 0; p < s.pieces.size(); ++p) {
    if (s.pieces[p].source < nv) at[fill[s.pieces[p].source]++] = p;
    if (s.pieces[p].target < nv) at[fill[s.pieces[p].target]++] = p;
  }
  for (std::uint32_t v = 0; v < nv; ++v) {
    const auto begin = at.begin() + first[v];
    const auto end = std::unique(begin, at.begin() + first[v + 1]);  // already increasing
    for (auto i = begin; i != end; ++i) {
      for (auto j = i + 1; j != end; ++j) s.contact_adjacency.push_back({*i, *j, v});
    }
  }
  // number(x, root, new id or UINT32_MAX): a root r < x is numbered already.
  std::vector<std::uint32_t>& parent = first;  // reused
  s.free_components = components(
      s.cells.size(), s.free_adjacency, [](const FreeAdjacency& a) { return std::pair(a.a, a.b); },
      [&](std::uint32_t x, std::uint32_t r, std::uint32_t id) {
        s.cells[x].component = r == x ? id : s.cells[r].component;
      },
      parent);
  s.contact_components = components(
      s.pieces.size(), s.contact_adjacency,
      [](const ContactAdjacency& a) { return std::pair(a.a, a.b); },
      [](std::uint32_t, std::uint32_t, std::uint32_t) {}, parent);
}

}  // namespace gur::fast::slice_detail
