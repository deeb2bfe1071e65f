// The candidates of the float C-item list (docs/cell-partition.md §10): the
// potential candidate contacts and their C-face lines, the candidacy cells
// (where each contact may be a candidate), and where each pair of
// candidates can meet.
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "gur/fast/predicates.hpp"
#include "slice_partition_internal.hpp"

namespace gur::fast::partition_detail {

namespace {

// A chart coordinate of θ (not rounded: for samples only).
std::pair<int, double> chart_of(double theta) {
  if (theta <= kPi / 2 && theta >= -kPi / 2) return {0, std::tan(theta / 2)};
  return {1, std::tan((kPi - theta) / 2)};
}

// Exact sign of cross(p1 − p0, q1 − q0).
int exact_cross_sign(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1, bool& ok) {
  const Expansion dx = Expansion(p1.x) - Expansion(p0.x), dy = Expansion(p1.y) - Expansion(p0.y);
  const Expansion ex = Expansion(q1.x) - Expansion(q0.x), ey = Expansion(q1.y) - Expansion(q0.y);
  const Expansion c = dx * ey - dy * ex;
  if (c.inexact) ok = false;
  return c.sign();
}

// The bounding box of the arc b − R(φ)a, φ ∈ [lo, hi], inflated.
struct Box {
  double x0, y0, x1, y1;
};
Box arc_box(Vec2 b, Vec2 a, double lo, double hi) {
  const double r = std::hypot(a.x, a.y);
  const double al = std::atan2(-a.y, -a.x);
  Box bx{kInfinity, kInfinity, -kInfinity, -kInfinity};
  const auto add = [&](double ang) {
    const Vec2 p{b.x + r * std::cos(ang), b.y + r * std::sin(ang)};
    bx.x0 = std::min(bx.x0, p.x);
    bx.x1 = std::max(bx.x1, p.x);
    bx.y0 = std::min(bx.y0, p.y);
    bx.y1 = std::max(bx.y1, p.y);
  };
  const double s = al + lo, e = al + hi;
  add(s);
  add(e);
  for (double k = std::ceil(s / (kPi / 2)); k * (kPi / 2) <= e; k += 1.0) add(k * (kPi / 2));
  const double pad = 1e-7 * (r + std::fabs(b.x) + std::fabs(b.y) + 1.0);
  return {bx.x0 - pad, bx.y0 - pad, bx.x1 + pad, bx.y1 + pad};
}
Box join(const Box& p, const Box& q) {
  return {std::min(p.x0, q.x0), std::min(p.y0, q.y0), std::max(p.x1, q.x1), std::max(p.y1, q.y1)};
}
bool meet(const Box& p, const Box& q) {
  return p.x0 <= q.x1 && q.x0 <= p.x1 && p.y0 <= q.y1 && q.y0 <= p.y1;
}

}  // namespace

// Every contact a vertex of one polygon and an edge of the other can make,
// with its C-face line and candidacy conditions on both charts.
void Solver::potential_candidates() {
  const std::vector<Vec2>& a = task_.moving.vertices;
  const std::uint32_t na = static_cast<std::uint32_t>(a.size());
  const auto convex = [](const std::vector<Vec2>& v, std::size_t i) {
    const std::size_t n = v.size();
    return orient2d(v[(i + n - 1) % n], v[i], v[(i + 1) % n]) != Sign::negative;
  };
  for (std::uint32_t i = 0; i < na; ++i) {
    for (std::uint32_t k = 0; k < task_.statics.size(); ++k) {
      const std::vector<Vec2>& b = task_.statics[k].vertices;
      for (std::uint32_t j = 0; j < b.size(); ++j) {
        if (!convex(b, j)) continue;
        PotInfo p;
        p.contact = {ContactType::A, j, i, k};
        p.rotating = true;
        p.n0 = a[i];
        p.n1 = a[(i + 1) % na];
        p.end0 = {i, k, j};
        p.end1 = {(i + 1) % na, k, j};
        p.b0 = p.b1 = b[j];
        p.a0 = a[i];
        p.a1 = a[(i + 1) % na];
        info_.push_back(p);
      }
    }
  }
  for (std::uint32_t i = 0; i < na; ++i) {
    if (!convex(a, i)) continue;
    for (std::uint32_t k = 0; k < task_.statics.size(); ++k) {
      const std::vector<Vec2>& b = task_.statics[k].vertices;
      const std::uint32_t nb = static_cast<std::uint32_t>(b.size());
      for (std::uint32_t j = 0; j < nb; ++j) {
        PotInfo p;
        p.contact = {ContactType::B, i, j, k};
        p.rotating = false;
        p.n0 = b[j];
        p.n1 = b[(j + 1) % nb];
        p.end0 = {i, k, j};
        p.end1 = {i, k, (j + 1) % nb};
        p.b0 = b[j];
        p.b1 = b[(j + 1) % nb];
        p.a0 = p.a1 = a[i];
        info_.push_back(p);
      }
    }
  }
  for (const PotInfo& p : info_) {
    Lines<BRing> l;
    Cone<BRing> c;
    build<BRing>(task_, p, l, &c);
    lines_.push_back(l);
    lines2_.push_back({reversed(l.al), reversed(l.be), reversed(l.ga), reversed(l.x0),
                       reversed(l.y0), reversed(l.x1), reversed(l.y1)});
    cones_.push_back(c);
    cones2_.push_back({reversed(c.k1), reversed(c.k2), reversed(c.d1), reversed(c.d2)});
  }
  exact_lines_.resize(info_.size());
}

// The candidacy cells: the clusters (circular) of the parallel-edge roots
// `par` and the open cells between them.
void Solver::candidacy_cells(const std::vector<Root>& par) {
  std::vector<Cell> clusters;
  for (std::size_t i = 0; i < par.size(); ++i) {
    if (!clusters.empty() && par[i].lo <= clusters.back().hi) {
      clusters.back().hi = std::max(clusters.back().hi, par[i].hi);
      clusters.back().roots.push_back(i);
    } else {
      clusters.push_back({par[i].lo, par[i].hi, false, {i}, 0.0});
    }
  }
  if (clusters.size() > 1 && clusters.back().hi - 2 * kPi >= clusters.front().lo) {
    Cell& f = clusters.front();
    f.lo = turn_lo(clusters.back().lo, -1);
    f.roots.insert(f.roots.end(), clusters.back().roots.begin(), clusters.back().roots.end());
    clusters.pop_back();
  }
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    cells_.push_back(clusters[c]);
    const double next_lo =
        c + 1 < clusters.size() ? clusters[c + 1].lo : clusters.front().lo + 2 * kPi;
    Cell open{clusters[c].hi, next_lo, true, {}, 0.5 * (clusters[c].hi + next_lo)};
    cells_.push_back(open);
  }
  if (clusters.empty()) cells_.push_back({-kPi / 2, 3 * kPi / 2, true, {}, 0.0});
}

// Candidacy per cell, and per sector: whether each contact may be a
// candidate there.
void Solver::cell_candidacy(const std::vector<Root>& par) {
  const auto possibly = [](Iv k1, Iv k2, Iv d1, Iv d2) {
    return k1.hi >= 0.0 && k2.hi >= 0.0 && (d1.hi > 0.0 || d2.hi > 0.0);
  };
  compat_.assign(info_.size(), std::vector<char>(cells_.size(), 0));
  for (std::size_t p = 0; p < info_.size(); ++p) {
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      const Cell& cell = cells_[c];
      bool ok = false;
      if (cell.open) {
        // Not a structured binding: clang 14 cannot capture one in a lambda.
        const auto cx = chart_of(cell.sample < 3 * kPi / 2 ? cell.sample : cell.sample - 2 * kPi);
        const auto chart = cx.first;
        const auto x = cx.second;
        const Cone<BRing>& cn = chart == 0 ? cones_[p] : cones2_[p];
        const auto iv = [&](const BPoly& q) {
          const Bounded v = eval(q, x);
          return Iv{v.value - v.err, v.value + v.err};
        };
        ok = possibly(iv(cn.k1), iv(cn.k2), iv(cn.d1), iv(cn.d2));
      } else {
        for (std::size_t ri : cell.roots) {
          const Root& r = par[ri];
          const Cone<BRing>& cn = r.chart == 0 ? cones_[p] : cones2_[p];
          const auto iv = [&](const BPoly& q) { return iv_of(q, r.x_lo, r.x_hi); };
          ok = ok || possibly(iv(cn.k1), iv(cn.k2), iv(cn.d1), iv(cn.d2));
        }
      }
      compat_[p][c] = ok;
    }
  }
  sector_compat_.assign(info_.size(), 0);
  for (std::size_t s = 0; s < sectors_.size(); ++s) {
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      if (!overlaps(sectors_[s].lo, sectors_[s].hi, cells_[c].lo, cells_[c].hi)) continue;
      for (std::size_t p = 0; p < info_.size(); ++p) {
        if (compat_[p][c]) sector_compat_[p] |= Mask{1} << s;
      }
    }
  }
}

// Drop contacts that are never candidates: the contacts left.
std::vector<std::size_t> Solver::candidates() {
  std::vector<std::size_t> pots;
  for (std::size_t p = 0; p < info_.size(); ++p) {
    if (std::any_of(compat_[p].begin(), compat_[p].end(), [](char c) { return c != 0; })) {
      pots.push_back(p);
    }
  }
  stats_.potential_candidates = pots.size();
  return pots;
}

// Where each pair can meet: sectors in which both are candidates and
// their swept bounding boxes overlap.
Pairs Solver::meeting_pairs(std::vector<std::size_t> pots) const {
  const std::size_t np = pots.size();
  std::vector<std::array<Box, kSectors>> boxes(np);
  for (std::size_t i = 0; i < np; ++i) {
    const PotInfo& p = info_[pots[i]];
    for (int s = 0; s < kSectors; ++s) {
      const Sector& sc = sectors_[static_cast<std::size_t>(s)];
      boxes[i][static_cast<std::size_t>(s)] =
          join(arc_box(p.b0, p.a0, sc.lo, sc.hi), arc_box(p.b1, p.a1, sc.lo, sc.hi));
    }
  }
  std::vector<Mask> meet_mask(np * np, 0);
  std::vector<char> parallel(np * np, 0), shared(np * np, 0);
  for (std::size_t i = 0; i < np; ++i) {
    for (std::size_t j = i + 1; j < np; ++j) {
      const PotInfo& p = info_[pots[i]];
      const PotInfo& q = info_[pots[j]];
      Mask m = sector_compat_[pots[i]] & sector_compat_[pots[j]];
      for (int s = 0; s < kSectors; ++s) {
        if ((m >> s & 1u) &&
            !meet(boxes[i][static_cast<std::size_t>(s)], boxes[j][static_cast<std::size_t>(s)])) {
          m &= ~(Mask{1} << s);
        }
      }
      meet_mask[i * np + j] = meet_mask[j * np + i] = m;
      bool ok = true;
      const bool par =
          p.rotating == q.rotating && exact_cross_sign(p.n0, p.n1, q.n0, q.n1, ok) == 0;
      parallel[i * np + j] = parallel[j * np + i] = par || !ok;
      const bool sh = p.end0 == q.end0 || p.end0 == q.end1 || p.end1 == q.end0 || p.end1 == q.end1;
      shared[i * np + j] = shared[j * np + i] = sh;
    }
  }
  return {std::move(pots), np, std::move(meet_mask), std::move(parallel), std::move(shared)};
}

}  // namespace gur::fast::partition_detail
