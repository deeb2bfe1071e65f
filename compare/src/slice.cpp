// The cross-check of one float C-slice against the exact one
// (docs/cell-partition.md §9.1).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "gur/compare/slice_check.hpp"
#include "gur/exact/slice_minkowski.hpp"

namespace gur::compare {

namespace {

// The distance from x to the enclosure [r.lo, r.hi] (0 inside).
double off(double x, const exact::Rational& r) {
  return x < r.lo ? r.lo - x : (x > r.hi ? x - r.hi : 0.0);
}

std::string exact_signature(const exact::Slice& s, const exact::ContactPiece& p) {
  return exact::cedge_label(p.contacts) + " " + exact::cedge_label(s.vertices[p.source].contacts) +
         " " + exact::cedge_label(s.vertices[p.target].contacts);
}

std::string float_signature(const fast::Slice& s, const fast::ContactPiece& p) {
  return exact::cedge_label({p.contact}) + " " + exact::cedge_label(s.vertices[p.source].contacts) +
         " " + exact::cedge_label(s.vertices[p.target].contacts);
}

// (min, max) by value (std::minmax returns references, which must not
// outlive converted temporaries).
std::pair<std::int64_t, std::int64_t> ordered(std::int64_t a, std::int64_t b) {
  return a < b ? std::pair(a, b) : std::pair(b, a);
}

std::string num(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

}  // namespace

std::string_view to_string(SliceQuantity q) noexcept {
  switch (q) {
    case SliceQuantity::slice_pieces:
      return "slice.pieces";
    case SliceQuantity::slice_vertices:
      return "slice.vertices";
    case SliceQuantity::slice_cells:
      return "slice.cells";
    case SliceQuantity::slice_free_graph:
      return "slice.free_graph";
    case SliceQuantity::slice_contact_graph:
      return "slice.contact_graph";
    case SliceQuantity::slice_minkowski:
      return "slice.minkowski";
    case SliceQuantity::partition_critical:
      return "partition.critical";
    case SliceQuantity::partition_items:
      return "partition.items";
    case SliceQuantity::count_:
      break;
  }
  return "unknown";
}

void SliceCount::merge(const SliceCount& o) noexcept {
  checks += o.checks;
  certified += o.certified;
  uncertain += o.uncertain;
  violations += o.violations;
}

void SliceReport::merge(const SliceReport& o) {
  for (std::size_t q = 0; q < kSliceQuantityCount; ++q) counts[q].merge(o.counts[q]);
  for (const std::string& m : o.violations) {
    if (violations.size() < kMaxSliceMessages) violations.push_back(m);
  }
  violation_count += o.violation_count;
}

void SliceReport::add(SliceQuantity q, bool certified, bool uncertain, const std::string& why) {
  SliceCount& c = (*this)[q];
  ++c.checks;
  if (uncertain) {
    ++c.uncertain;
  } else if (certified) {
    ++c.certified;
  } else {
    ++c.violations;
    ++violation_count;
    if (violations.size() < kMaxSliceMessages) {
      violations.push_back(std::string(to_string(q)) + ": " + why);
    }
  }
}

SliceCount SliceReport::total() const noexcept {
  SliceCount t;
  for (const SliceCount& c : counts) t.merge(c);
  return t;
}

FloatRotation float_rotation(const exact::Slice& s) {
  return {{s.cos.value, s.sin.value}, std::max(s.cos.hi - s.cos.lo, s.sin.hi - s.sin.lo)};
}

namespace {

// Pieces: the multisets of signatures. Returns whether they are equal (and
// unique) and the float piece → exact piece map.
struct PieceMatch {
  bool equal = false;
  std::vector<std::int64_t> piece_map;  // float piece → exact piece
};

PieceMatch check_pieces(const exact::Slice& ex, const fast::Slice& fl, const std::string& where,
                        bool pieces_uncertain, SliceReport& rep) {
  PieceMatch m;
  std::multiset<std::string> es, fs;
  std::map<std::string, std::uint32_t> exact_piece;  // signature → exact piece
  for (std::uint32_t i = 0; i < ex.pieces.size(); ++i) {
    const exact::ContactPiece& p = ex.pieces[i];
    if (p.kind != exact::PieceKind::boundary) continue;
    const std::string sig = exact_signature(ex, p);
    es.insert(sig);
    exact_piece.emplace(sig, i);
  }
  m.piece_map.assign(fl.pieces.size(), -1);
  for (std::size_t i = 0; i < fl.pieces.size(); ++i) {
    const std::string sig = float_signature(fl, fl.pieces[i]);
    fs.insert(sig);
    const auto it = exact_piece.find(sig);
    if (it != exact_piece.end()) m.piece_map[i] = it->second;
  }
  m.equal = es == fs;
  std::string why;
  if (!m.equal) {
    std::vector<std::string> only_e, only_f;
    std::set_difference(es.begin(), es.end(), fs.begin(), fs.end(), std::back_inserter(only_e));
    std::set_difference(fs.begin(), fs.end(), es.begin(), es.end(), std::back_inserter(only_f));
    why = where + ": " + std::to_string(only_e.size()) + " exact pieces missing (" +
          (only_e.empty() ? std::string() : only_e.front()) + "), " +
          std::to_string(only_f.size()) + " extra (" +
          (only_f.empty() ? std::string() : only_f.front()) + ")";
  }
  // Signatures identify pieces only when they are unique (always at a
  // certified slice: two segments cross at most once).
  if (m.equal && exact_piece.size() != es.size()) {
    m.equal = false;
    why = where + ": two exact pieces with one signature";
  }
  rep.add(SliceQuantity::slice_pieces, m.equal, pieces_uncertain, why);
  return m;
}

// Vertices of the float pieces: an exact twin with the same contacts,
// within the bound.
void check_vertices(const exact::Slice& ex, const fast::Slice& fl, const std::string& where,
                    bool pieces_uncertain, SliceReport& rep) {
  std::vector<char> used(fl.vertices.size(), 0);
  for (const auto& p : fl.pieces) used[p.source] = used[p.target] = 1;
  for (std::size_t v = 0; v < fl.vertices.size(); ++v) {
    if (!used[v]) continue;
    const fast::SliceVertex& fv = fl.vertices[v];
    const auto it =
        std::find_if(ex.vertices.begin(), ex.vertices.end(),
                     [&](const exact::SliceVertex& e) { return e.contacts == fv.contacts; });
    bool ok = it != ex.vertices.end();
    std::string vwhy;
    if (!ok) {
      vwhy = where + ": float vertex " + exact::cedge_label(fv.contacts) + " has no exact twin";
    } else if (off(fv.p.x, it->p.x) > fv.err || off(fv.p.y, it->p.y) > fv.err) {
      ok = false;
      vwhy = where + ": vertex " + exact::cedge_label(fv.contacts) + " at (" + num(fv.p.x) + ", " +
             num(fv.p.y) + ") is farther than " + num(fv.err) + " from (" + num(it->p.x.value) +
             ", " + num(it->p.y.value) + ")";
    }
    rep.add(SliceQuantity::slice_vertices, ok, pieces_uncertain, vwhy);
  }
}

// Cells: bottom and top pieces mapped, walls within the bound. Returns the
// float cell → exact cell map (−1: no twin).
std::vector<std::int64_t> check_cells(const exact::Slice& ex, const fast::Slice& fl,
                                      const std::string& where,
                                      const std::vector<std::int64_t>& piece_map,
                                      SliceReport& rep) {
  const auto wall_matches = [&](bool fl_unbounded, double x, double err, bool ex_unbounded,
                                const exact::Rational& xr) {
    if (fl_unbounded || ex_unbounded) return fl_unbounded == ex_unbounded;
    return off(x, xr) <= err;
  };
  const auto mapped = [&](std::int32_t p) -> std::int64_t {
    return p < 0 ? -1 : piece_map[static_cast<std::size_t>(p)];
  };
  std::vector<std::int64_t> cell_map(fl.cells.size(), -1);
  std::vector<char> exact_taken(ex.cells.size(), 0);
  for (std::size_t c = 0; c < fl.cells.size(); ++c) {
    const fast::FreeCell& f = fl.cells[c];
    for (std::size_t e = 0; e < ex.cells.size(); ++e) {
      const exact::FreeCell& x = ex.cells[e];
      if (exact_taken[e] || mapped(f.bottom) != x.bottom || mapped(f.top) != x.top) continue;
      if (!wall_matches(f.left_unbounded, f.x_left, f.x_err, x.left_unbounded, x.x_left) ||
          !wall_matches(f.right_unbounded, f.x_right, f.x_err, x.right_unbounded, x.x_right)) {
        continue;
      }
      cell_map[c] = static_cast<std::int64_t>(e);
      exact_taken[e] = 1;
      break;
    }
    rep.add(SliceQuantity::slice_cells, cell_map[c] >= 0, false,
            where + ": float cell " + std::to_string(c) + " (pieces " + std::to_string(f.bottom) +
                "/" + std::to_string(f.top) + ", x " + num(f.x_left) + " .. " + num(f.x_right) +
                ") has no exact twin");
  }
  for (std::size_t e = 0; e < ex.cells.size(); ++e) {
    if (!exact_taken[e]) {
      rep.add(SliceQuantity::slice_cells, false, false,
              where + ": exact cell " + std::to_string(e) + " has no float twin");
    }
  }
  return cell_map;
}

// G_free: the arcs through the cell correspondence, and the components.
void check_free_graph(const exact::Slice& ex, const fast::Slice& fl, const std::string& where,
                      const std::vector<std::int64_t>& cell_map, SliceReport& rep) {
  std::set<std::pair<std::int64_t, std::int64_t>> fa, ea;
  for (const auto& a : fl.free_adjacency) {
    fa.insert(ordered(cell_map[a.a], cell_map[a.b]));
  }
  for (const auto& a : ex.free_adjacency) {
    ea.insert(ordered(a.a, a.b));
  }
  const bool ok = fa == ea && fl.free_components == ex.free_components;
  rep.add(SliceQuantity::slice_free_graph, ok, false,
          where + ": G_free differs (" + std::to_string(fa.size()) + " float arcs, " +
              std::to_string(ea.size()) + " exact; components " +
              std::to_string(fl.free_components) + " / " + std::to_string(ex.free_components) +
              ")");
}

// G_contact: arcs between mapped pieces at vertices with the same label.
void check_contact_graph(const exact::Slice& ex, const fast::Slice& fl, const std::string& where,
                         const std::vector<std::int64_t>& piece_map, SliceReport& rep) {
  std::set<std::tuple<std::int64_t, std::int64_t, std::string>> fa, ea;
  for (const auto& a : fl.contact_adjacency) {
    const auto [x, y] = ordered(piece_map[a.a], piece_map[a.b]);
    fa.insert({x, y, exact::cedge_label(fl.vertices[a.vertex].contacts)});
  }
  for (const auto& a : ex.contact_adjacency) {
    if (ex.pieces[a.a].kind != exact::PieceKind::boundary ||
        ex.pieces[a.b].kind != exact::PieceKind::boundary) {
      continue;
    }
    const auto [x, y] = ordered(a.a, a.b);
    ea.insert({x, y, exact::cedge_label(ex.vertices[a.vertex].contacts)});
  }
  const bool ok = fa == ea && fl.contact_components == ex.contact_components;
  rep.add(SliceQuantity::slice_contact_graph, ok, false,
          where + ": G_contact differs (" + std::to_string(fa.size()) + " float arcs, " +
              std::to_string(ea.size()) + " exact; components " +
              std::to_string(fl.contact_components) + " / " +
              std::to_string(ex.contact_components) + ")");
}

}  // namespace

SliceReport check_slice(const exact::Slice& ex, const fast::Slice& fl, const std::string& context) {
  SliceReport rep;
  const std::string where =
      (context.empty() ? std::string() : context + ", ") + "t = " + ex.t.str();
  const bool pieces_uncertain = fl.uncertain_decisions > fl.uncertain_cell_decisions;
  const bool cells_uncertain = fl.uncertain;

  const PieceMatch pieces = check_pieces(ex, fl, where, pieces_uncertain, rep);
  check_vertices(ex, fl, where, pieces_uncertain, rep);
  if (cells_uncertain) {
    const std::size_t n = std::max(fl.cells.size(), std::size_t{1});
    for (std::size_t i = 0; i < n; ++i) rep.add(SliceQuantity::slice_cells, false, true);
    rep.add(SliceQuantity::slice_free_graph, false, true);
    rep.add(SliceQuantity::slice_contact_graph, false, true);
    return rep;
  }
  // Without the piece correspondence (a violation already counted) the
  // cells cannot be matched.
  if (!pieces.equal) return rep;
  const std::vector<std::int64_t> cell_map = check_cells(ex, fl, where, pieces.piece_map, rep);
  check_free_graph(ex, fl, where, cell_map, rep);
  check_contact_graph(ex, fl, where, pieces.piece_map, rep);
  return rep;
}

SliceReport check_slice(const fast::Task& task, const exact::HalfAngle& t, bool minkowski,
                        const std::string& context) {
  const exact::Slice ex = exact::compute_slice(task, t);
  const FloatRotation fr = float_rotation(ex);
  const fast::Slice fl = fast::compute_slice(task, fr.r, fr.err);
  SliceReport rep = check_slice(ex, fl, context);
  if (minkowski) {
    const exact::MinkowskiCheck mc = exact::check_minkowski(task, ex);
    bool ok = true;
    std::string why;
    for (const exact::StrategyResult& r : mc.strategies) {
      if (!r.applicable || r.failed) continue;  // CGAL 5.5.1 crashes are CGAL's (§4)
      // CGAL issue 5830: reduced convolution may drop a hole, nothing else.
      if (r.strategy == exact::MinkowskiStrategy::reduced_convolution && !r.agrees &&
          r.extra.empty() && r.holes < mc.slice_holes) {
        continue;
      }
      if (!r.agrees) {
        ok = false;
        why = (context.empty() ? std::string() : context + ", ") + "t = " + t.str() + ": " +
              mc.summary();
      }
    }
    rep.add(SliceQuantity::slice_minkowski, ok, false, why);
  }
  return rep;
}

}  // namespace gur::compare
