// The exact C-slice at a rational orientation: the labelled arrangement of
// the candidate C-face segments (CGAL Arrangement_2 with consolidated curve
// data), the exact classification of its faces, edges and vertices, the
// pieces of C_contact with their basic contacts, and the vertical
// decomposition of C_free (docs/cell-partition.md §1–§3).
#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "slice_kernel.hpp"

namespace gur::exact {

namespace {

using namespace slice_detail;

using Seg_traits = CGAL::Arr_segment_traits_2<K>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<Seg_traits, std::uint32_t>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using Halfedge_const_handle = Arrangement::Halfedge_const_handle;
using Face_const_handle = Arrangement::Face_const_handle;
using Vertex_const_handle = Arrangement::Vertex_const_handle;

// y of the non-vertical segment l–r (l.x < r.x) at abscissa x.
FT y_at(const Point_2& l, const Point_2& r, const FT& x) {
  return l.y() + (r.y() - l.y()) * (x - l.x()) / (r.x() - l.x());
}

struct EdgeGeom {
  Point_2 left;
  Point_2 right;
  bool vertical = false;
};

// A point in the interior of the bounded face f: from the midpoint of a
// non-vertical edge of its outer boundary, go vertically into the face up to
// the first curve of the arrangement; the middle of that open vertical
// segment lies in f (no curve crosses it).
Point_2 point_in_face(Face_const_handle f, const std::vector<EdgeGeom>& edges) {
  auto circ = f->outer_ccb();
  const auto start = circ;
  do {
    const Halfedge_const_handle he = circ;
    if (!he->curve().is_vertical()) {
      const Point_2 m = CGAL::midpoint(he->source()->point(), he->target()->point());
      const bool up = he->direction() == CGAL::ARR_LEFT_TO_RIGHT;  // f lies left of he
      std::optional<FT> hit;
      for (const EdgeGeom& e : edges) {
        if (e.left.x() > m.x() || e.right.x() < m.x()) continue;
        if (e.vertical) {
          // A vertical edge on the line x = m.x: its nearest end beyond m.
          const FT& y0 = e.left.y();
          const FT& y1 = e.right.y();
          if (up && y1 > m.y()) {
            const FT y = y0 > m.y() ? y0 : m.y();
            if (y > m.y() && (!hit || y < *hit)) hit = y;
          } else if (!up && y0 < m.y()) {
            const FT y = y1 < m.y() ? y1 : m.y();
            if (y < m.y() && (!hit || y > *hit)) hit = y;
          }
          continue;
        }
        const FT y = y_at(e.left, e.right, m.x());
        if (up ? (y > m.y() && (!hit || y < *hit)) : (y < m.y() && (!hit || y > *hit))) hit = y;
      }
      if (!hit) throw std::logic_error("compute_slice: a bounded face is open towards infinity");
      return Point_2(m.x(), (m.y() + *hit) / 2);
    }
  } while (++circ != start);
  throw std::logic_error("compute_slice: a bounded face without a non-vertical edge");
}

std::vector<fast::Contact> contacts_of(const std::vector<Candidate>& cands,
                                       std::vector<std::uint32_t> ids) {
  std::vector<fast::Contact> out;
  for (std::uint32_t id : ids) out.push_back(cands[id].contact);
  std::sort(out.begin(), out.end(), contact_less);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::uint32_t> data_of(Halfedge_const_handle he) {
  std::vector<std::uint32_t> ids(he->curve().data().begin(), he->curve().data().end());
  return ids;
}

double to_double_or_nan(const std::optional<FT>& v) {
  return v ? CGAL::to_double(*v) : std::numeric_limits<double>::quiet_NaN();
}

// ---------------------------------------------------------------------------
// Vertical decomposition of the interior of C_free, from the boundary pieces.

struct VPiece {
  std::int32_t index = 0;  // into Slice::pieces
  Point_2 left;
  Point_2 right;
  bool vertical = false;
  bool free_above = false;  // non-vertical: the free side is above
};

struct Gap {
  std::int32_t bottom = -1;
  std::int32_t top = -1;
  std::uint32_t cell = 0;
};

// The pieces by index, and a piece's ordinate at an abscissa (none for
// index −1: unbounded).
struct PieceTable {
  const std::vector<VPiece>& ps;

  const VPiece& piece(std::int32_t index) const {
    for (const VPiece& p : ps) {
      if (p.index == index) return p;
    }
    throw std::logic_error("decompose_free: unknown piece");
  }
  std::optional<FT> y(std::int32_t index, const FT& x) const {
    if (index < 0) return std::nullopt;
    const VPiece& p = piece(index);
    return y_at(p.left, p.right, x);
  }
};

// The boundary's vertices by abscissa, and its vertical pieces, for the
// walls between slabs.
struct Walls {
  std::map<FT, std::vector<FT>> vertices;
  std::map<FT, std::vector<std::pair<FT, FT>>> verticals;

  explicit Walls(const std::vector<VPiece>& ps) {
    for (const VPiece& p : ps) {
      vertices[p.left.x()].push_back(p.left.y());
      vertices[p.right.x()].push_back(p.right.y());
      if (p.vertical) verticals[p.left.x()].push_back({p.left.y(), p.right.y()});
    }
  }
};

// The free gaps of the slab between xs[s − 1] and xs[s] (unbounded at the
// ends), bottom to top, at its middle abscissa xm.
std::vector<Gap> slab_gaps(const std::vector<VPiece>& ps, const std::vector<FT>& xs, std::size_t s,
                           const FT& xm) {
  const std::size_t m = xs.size();
  // Active pieces: non-vertical pieces spanning the slab, bottom to top.
  std::vector<const VPiece*> active;
  if (s != 0 && s != m) {
    for (const VPiece& p : ps) {
      if (!p.vertical && p.left.x() <= xs[s - 1] && p.right.x() >= xs[s]) active.push_back(&p);
    }
    std::sort(active.begin(), active.end(), [&](const VPiece* a, const VPiece* b) {
      return y_at(a->left, a->right, xm) < y_at(b->left, b->right, xm);
    });
  }
  std::vector<Gap> gaps;
  for (std::size_t g = 0; g <= active.size(); ++g) {
    Gap gap;
    gap.bottom = g == 0 ? -1 : active[g - 1]->index;
    gap.top = g == active.size() ? -1 : active[g]->index;
    const bool free_b = g == 0 || active[g - 1]->free_above;
    const bool free_t = g == active.size() || !active[g]->free_above;
    if (free_b != free_t) {
      throw std::logic_error("compute_slice: inconsistent free sides in the vertical sweep");
    }
    if (free_b) gaps.push_back(gap);
  }
  return gaps;
}

// The cells of the sweep so far, with their exact left and right abscissae
// (none: unbounded).
struct SweepCells {
  std::vector<std::optional<FT>> x_left, x_right;
};

// Each gap of slab s continues the previous slab's cell with the same
// bounding pieces when no boundary vertex blocks the wall between them
// (at xw), or opens a new cell.
void continue_or_open(Slice& out, const PieceTable& pieces, Walls& walls, const std::vector<FT>& xs,
                      std::size_t s, const FT& xm, const std::optional<FT>& xw,
                      std::vector<Gap>& prev, std::vector<Gap>& gaps, SweepCells& sweep) {
  const std::size_t m = xs.size();
  const bool left_inf = s == 0;
  const bool right_inf = s == m;
  for (Gap& gap : gaps) {
    bool merged = false;
    if (xw) {
      for (std::size_t i = 0; i < prev.size(); ++i) {
        if (prev[i].bottom != gap.bottom || prev[i].top != gap.top) continue;
        const std::optional<FT> yb = pieces.y(gap.bottom, *xw);
        const std::optional<FT> yt = pieces.y(gap.top, *xw);
        bool blocked = false;
        for (const FT& y : walls.vertices[*xw]) {
          if ((!yb || y > *yb) && (!yt || y < *yt)) blocked = true;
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
      if (!left_inf) cell.x_left = from_ft(xs[s - 1]);
      std::optional<FT> yb = pieces.y(gap.bottom, xm);
      std::optional<FT> yt = pieces.y(gap.top, xm);
      FT ys;
      if (yb && yt) {
        ys = (*yb + *yt) / 2;
      } else if (yb) {
        ys = *yb + 1;
      } else if (yt) {
        ys = *yt - 1;
      } else {
        ys = 0;
      }
      cell.sample = from_point(Point_2(xm, ys));
      cell.bottom = gap.bottom;
      cell.top = gap.top;
      gap.cell = static_cast<std::uint32_t>(out.cells.size());
      out.cells.push_back(cell);
      sweep.x_left.push_back(left_inf ? std::nullopt : std::optional<FT>(xs[s - 1]));
      sweep.x_right.emplace_back();
    }
    sweep.x_right[gap.cell] = right_inf ? std::nullopt : std::optional<FT>(xs[s]);
  }
}

// Adjacency across the wall at xw between cells that do not continue: an
// arc where their vertical extents overlap outside the vertical boundary
// pieces.
void wall_adjacency(Slice& out, const PieceTable& pieces, Walls& walls, const FT& xw,
                    const std::vector<Gap>& prev, const std::vector<Gap>& gaps) {
  const auto& verticals = walls.verticals[xw];
  for (std::size_t i = 0; i < prev.size(); ++i) {
    for (const Gap& gap : gaps) {
      if (gap.cell == prev[i].cell) continue;
      const std::optional<FT> b1 = pieces.y(prev[i].bottom, xw), t1 = pieces.y(prev[i].top, xw);
      const std::optional<FT> b2 = pieces.y(gap.bottom, xw), t2 = pieces.y(gap.top, xw);
      std::optional<FT> lo = b1, hi = t1;
      if (b2 && (!lo || *b2 > *lo)) lo = b2;
      if (t2 && (!hi || *t2 < *hi)) hi = t2;
      if (lo && hi && !(*lo < *hi)) continue;
      // Remove the stretches covered by vertical boundary pieces.
      std::vector<std::pair<FT, FT>> cover;
      for (const auto& [y0, y1] : verticals) {
        if ((hi && y0 >= *hi) || (lo && y1 <= *lo)) continue;
        cover.push_back({y0, y1});
      }
      std::sort(cover.begin(), cover.end());
      bool open = false;
      std::optional<FT> cursor = lo;  // everything below cursor is covered or outside
      for (const auto& [y0, y1] : cover) {
        if (!cursor || y0 > *cursor) {
          open = true;
          break;
        }
        if (y1 > *cursor) cursor = y1;
      }
      if (!open) open = !hi || !cursor || *cursor < *hi;
      if (open) {
        out.free_adjacency.push_back(
            {std::min(prev[i].cell, gap.cell), std::max(prev[i].cell, gap.cell), from_ft(xw)});
      }
    }
  }
}

// The cells' right ends and corner ordinates, and one arc per pair of
// adjacent cells (two cells can meet across several walls only if they
// continue, which they then do not).
void finish_cells(Slice& out, const PieceTable& pieces, const SweepCells& sweep) {
  for (std::size_t c = 0; c < out.cells.size(); ++c) {
    FreeCell& cell = out.cells[c];
    cell.right_unbounded = !sweep.x_right[c];
    if (sweep.x_right[c]) cell.x_right = from_ft(*sweep.x_right[c]);
    const std::optional<FT>& xl = sweep.x_left[c];
    const std::optional<FT>& xr = sweep.x_right[c];
    const auto corner = [&](std::int32_t piece, const std::optional<FT>& x) {
      if (piece < 0 || !x) return std::numeric_limits<double>::quiet_NaN();
      const VPiece& p = pieces.piece(piece);
      return to_double_or_nan(y_at(p.left, p.right, *x));
    };
    cell.y_bottom_left = corner(cell.bottom, xl);
    cell.y_bottom_right = corner(cell.bottom, xr);
    cell.y_top_left = corner(cell.top, xl);
    cell.y_top_right = corner(cell.top, xr);
  }
  std::sort(out.free_adjacency.begin(), out.free_adjacency.end(),
            [](const FreeAdjacency& a, const FreeAdjacency& b) {
              return std::pair(a.a, a.b) < std::pair(b.a, b.b);
            });
  out.free_adjacency.erase(std::unique(out.free_adjacency.begin(), out.free_adjacency.end(),
                                       [](const FreeAdjacency& a, const FreeAdjacency& b) {
                                         return a.a == b.a && a.b == b.b;
                                       }),
                           out.free_adjacency.end());
}

// The sweep over the slabs between consecutive vertex abscissae.
void decompose_free(Slice& out, const std::vector<VPiece>& ps) {
  std::vector<FT> xs;
  for (const VPiece& p : ps) {
    xs.push_back(p.left.x());
    xs.push_back(p.right.x());
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  const std::size_t m = xs.size();

  const PieceTable pieces{ps};
  Walls walls(ps);
  std::vector<Gap> prev;  // free gaps of the previous slab
  SweepCells sweep;
  for (std::size_t s = 0; s <= m; ++s) {
    FT xm;
    if (m == 0) {
      xm = 0;
    } else if (s == 0) {
      xm = xs[0] - 1;
    } else if (s == m) {
      xm = xs[m - 1] + 1;
    } else {
      xm = (xs[s - 1] + xs[s]) / 2;
    }
    std::vector<Gap> gaps = slab_gaps(ps, xs, s, xm);
    // The wall between the previous slab and this one.
    std::optional<FT> xw;
    if (s > 0) xw = xs[s - 1];
    continue_or_open(out, pieces, walls, xs, s, xm, xw, prev, gaps, sweep);
    if (xw) wall_adjacency(out, pieces, walls, *xw, prev, gaps);
    prev = std::move(gaps);
  }
  finish_cells(out, pieces, sweep);
}

// Connected components of an undirected graph given by its arcs (Boost.Graph).
template <class Arcs, class Get>
std::vector<std::uint32_t> components(std::size_t n, const Arcs& arcs, Get ends,
                                      std::size_t& count) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  Graph g(n);
  for (const auto& arc : arcs) {
    const auto [a, b] = ends(arc);
    boost::add_edge(a, b, g);
  }
  std::vector<std::uint32_t> comp(n);
  count = n == 0 ? 0 : static_cast<std::size_t>(boost::connected_components(g, comp.data()));
  return comp;
}

// G_contact: pieces meeting at a vertex.
void contact_adjacency(Slice& out) {
  std::vector<std::vector<std::uint32_t>> at_vertex(out.vertices.size());
  for (std::uint32_t p = 0; p < out.pieces.size(); ++p) {
    at_vertex[out.pieces[p].source].push_back(p);
    at_vertex[out.pieces[p].target].push_back(p);
  }
  for (std::uint32_t v = 0; v < at_vertex.size(); ++v) {
    auto& list = at_vertex[v];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (std::size_t i = 0; i < list.size(); ++i) {
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        out.contact_adjacency.push_back({list[i], list[j], v});
      }
    }
  }
}

// The components of G_free (each cell's) and of G_contact.
void count_components(Slice& out) {
  std::size_t nfree = 0;
  const auto comp = components(
      out.cells.size(), out.free_adjacency,
      [](const FreeAdjacency& a) { return std::pair(a.a, a.b); }, nfree);
  for (std::size_t c = 0; c < out.cells.size(); ++c) out.cells[c].component = comp[c];
  out.free_components = nfree;
  std::size_t ncontact = 0;
  components(
      out.pieces.size(), out.contact_adjacency,
      [](const ContactAdjacency& a) { return std::pair(a.a, a.b); }, ncontact);
  out.contact_components = ncontact;
}

// The stages of compute_slice on one arrangement of the candidates: faces
// sampled and classified, contact pieces, isolated contact points, the
// contacts at each contact vertex, the pieces bounding the free interior
// (docs/cell-partition.md §2 names them).
class SliceBuilder {
 public:
  SliceBuilder(const ExactTask& et, const ExactRotation& r, const fast::BudgetGuard& guard,
               Slice& out)
      : et_(et), r_(r), guard_(guard), out_(out) {}

  // The candidates (as the slice reports them) and their arrangement.
  void arrangement() {
    cands_ = candidates(et_, r_);
    std::vector<Traits::Curve_2> curves;
    for (std::uint32_t i = 0; i < cands_.size(); ++i) {
      out_.candidates.push_back(
          {cands_[i].contact, from_point(cands_[i].source), from_point(cands_[i].target)});
      curves.emplace_back(Segment_2(cands_[i].source, cands_[i].target), i);
    }
    guard_.check("arrangement", 0, curves.size());
    CGAL::insert(arr_, curves.begin(), curves.end());
    out_.stats.arrangement_vertices = arr_.number_of_vertices();
    out_.stats.arrangement_edges = arr_.number_of_edges();
    out_.stats.arrangement_faces = arr_.number_of_faces();
    for (auto e = arr_.edges_begin(); e != arr_.edges_end(); ++e) {
      EdgeGeom g;
      g.left = e->curve().left();
      g.right = e->curve().right();
      g.vertical = e->curve().is_vertical();
      edges_.push_back(g);
    }
  }

  // Faces: a sample point each, forbidden when A there overlaps some B_k.
  void faces() {
    FT far_x = 0;
    for (const EdgeGeom& e : edges_) far_x = CGAL::max(far_x, e.right.x());
    for (auto f = arr_.faces_begin(); f != arr_.faces_end(); ++f) {
      guard_.check("faces", out_.faces.size(), arr_.number_of_faces());
      SliceFace sf;
      sf.unbounded = f->is_unbounded();
      if (sf.unbounded) {
        sf.sample = from_point(Point_2(far_x + 1, 0));
      } else {
        const Point_2 p = point_in_face(f, edges_);
        sf.sample = from_point(p);
        sf.overlapping_objects = overlapping(p, true);
        sf.forbidden = !sf.overlapping_objects.empty();
      }
      (sf.forbidden ? out_.stats.forbidden_faces : out_.stats.free_faces) += 1;
      face_id_[&*f] = static_cast<std::uint32_t>(out_.faces.size());
      out_.faces.push_back(std::move(sf));
    }
  }

  // Edges: contact pieces (boundary between CB and free, or channel inside CB).
  void pieces() {
    std::size_t edge_count = 0;
    for (auto e = arr_.edges_begin(); e != arr_.edges_end(); ++e) {
      guard_.check("pieces", edge_count++, arr_.number_of_edges());
      const Halfedge_const_handle h = e;
      const bool f1 = forbidden(h->face());
      const bool f2 = forbidden(h->twin()->face());
      if (!f1 && !f2) continue;  // free on both sides: not contact (no candidate does this)
      ContactPiece piece;
      Halfedge_const_handle dir = h;
      if (f1 != f2) {
        piece.kind = PieceKind::boundary;
        dir = f1 ? h : h->twin();  // CB on the left of the piece
      } else {
        const Point_2 mid = CGAL::midpoint(h->source()->point(), h->target()->point());
        if (!overlapping(mid, false).empty()) {
          ++out_.stats.interior_edges;
          continue;
        }
        piece.kind = PieceKind::channel;
        if (CGAL::compare_xy(h->source()->point(), h->target()->point()) == CGAL::LARGER) {
          dir = h->twin();
        }
      }
      piece.source = vertex_index(dir->source());
      piece.target = vertex_index(dir->target());
      piece.contacts = contacts_of(cands_, data_of(h));
      piece_halfedges_.push_back({dir, static_cast<std::uint32_t>(out_.pieces.size())});
      out_.pieces.push_back(std::move(piece));
    }
  }

  // Isolated contact points: a vertex surrounded by CB but not in it.
  void isolated_points() {
    for (auto v = arr_.vertices_begin(); v != arr_.vertices_end(); ++v) {
      if (vertex_id_.count(&*v)) continue;
      if (v->is_isolated()) continue;  // candidates are never degenerate
      bool all_forbidden = true;
      auto c = v->incident_halfedges();
      const auto start = c;
      do {
        if (!forbidden(c->face())) all_forbidden = false;
      } while (++c != start);
      if (!all_forbidden) continue;
      if (overlapping(v->point(), false).empty()) {
        const std::uint32_t id = vertex_index(v);
        out_.vertices[id].isolated = true;
      }
    }
  }

  // Contacts at each contact vertex: every candidate through it.
  void vertex_contacts() {
    for (auto v = arr_.vertices_begin(); v != arr_.vertices_end(); ++v) {
      const auto it = vertex_id_.find(&*v);
      if (it == vertex_id_.end()) continue;
      std::vector<std::uint32_t> ids;
      auto c = v->incident_halfedges();
      const auto start = c;
      do {
        const auto d = data_of(c);
        ids.insert(ids.end(), d.begin(), d.end());
      } while (++c != start);
      out_.vertices[it->second].contacts = contacts_of(cands_, ids);
    }
  }

  // The boundary pieces as the vertical decomposition of the free interior
  // takes them.
  std::vector<VPiece> free_boundary() const {
    std::vector<VPiece> vps;
    for (const auto& [dir, index] : piece_halfedges_) {
      if (out_.pieces[index].kind != PieceKind::boundary) continue;
      VPiece vp;
      vp.index = static_cast<std::int32_t>(index);
      vp.left = dir->curve().left();
      vp.right = dir->curve().right();
      vp.vertical = dir->curve().is_vertical();
      // CB on the left of dir: left-to-right means CB above, free below.
      vp.free_above = dir->direction() == CGAL::ARR_RIGHT_TO_LEFT;
      vps.push_back(vp);
    }
    return vps;
  }

 private:
  // A placement p is in CB iff the interiors of A at p and some B_k overlap.
  std::vector<std::uint32_t> overlapping(const Point_2& p, bool generic) {
    const std::vector<Point_2> placed = placed_moving(et_.a, r_, p);
    std::vector<std::uint32_t> ks;
    for (std::uint32_t k = 0; k < et_.b.size(); ++k) {
      const bool hit = generic ? closed_polygons_intersect(placed, et_.b[k].v)
                               : interiors_overlap_exact(placed, et_.b[k].v);
      if (hit) ks.push_back(k);
    }
    if (!generic) ++out_.stats.full_overlap_tests;
    return ks;
  }
  bool forbidden(Face_const_handle f) const { return out_.faces.at(face_id_.at(&*f)).forbidden; }
  std::uint32_t vertex_index(Vertex_const_handle v) {
    const auto [it, inserted] =
        vertex_id_.try_emplace(&*v, static_cast<std::uint32_t>(out_.vertices.size()));
    if (inserted) out_.vertices.push_back({from_point(v->point()), {}, false});
    return it->second;
  }

  const ExactTask& et_;
  const ExactRotation& r_;
  const fast::BudgetGuard& guard_;
  Slice& out_;
  std::vector<Candidate> cands_;
  Arrangement arr_;
  std::vector<EdgeGeom> edges_;
  std::unordered_map<const void*, std::uint32_t> face_id_;
  std::unordered_map<const void*, std::uint32_t> vertex_id_;
  std::vector<std::pair<Halfedge_const_handle, std::uint32_t>> piece_halfedges_;
};

}  // namespace

Slice compute_slice(const fast::Task& task, const HalfAngle& t) {
  return compute_slice(task, t, fast::Budget{});
}

Slice compute_slice(const fast::Task& task, const HalfAngle& t, const fast::Budget& budget) {
  const fast::BudgetGuard guard(budget);
  guard.check("candidates", 0);
  // Computed on the task scaled by 2^−shift (see scale_shift), the numbers
  // scaled back at the end.
  const int shift = scale_shift(task);
  const ExactTask et = exact_task(task, shift);
  const ExactRotation r = rotation(t);

  Slice out;
  out.t = t;
  out.cos = from_ft(r.c);
  out.sin = from_ft(r.s);

  SliceBuilder b(et, r, guard, out);
  b.arrangement();
  b.faces();
  b.pieces();
  b.isolated_points();
  b.vertex_contacts();
  contact_adjacency(out);
  // Vertical decomposition of the free interior.
  std::vector<VPiece> vps = b.free_boundary();
  guard.check("free cells", 0);
  decompose_free(out, vps);

  count_components(out);
  unscale(out, shift);
  return out;
}

std::string piece_signature(const Slice& slice, const ContactPiece& piece) {
  std::string s = piece.kind == PieceKind::boundary ? "boundary " : "channel ";
  s += cedge_label(piece.contacts);
  s += " ";
  s += cedge_label(slice.vertices.at(piece.source).contacts);
  s += " ";
  s += cedge_label(slice.vertices.at(piece.target).contacts);
  return s;
}

}  // namespace gur::exact
