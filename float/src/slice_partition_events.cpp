// The event polynomials of the float C-item list (docs/cell-partition.md
// §5.1, §10.1) and their roots: the float tier with an exact tier for ties,
// the parallel-edge, pair, endpoint and triple events with their filters,
// and the half turn.
#include <algorithm>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "slice_partition_internal.hpp"

namespace gur::fast::partition_detail {

namespace {

// The event polynomials (docs/cell-partition.md §5.1, §10.1).
template <class R>
Poly<R> ev_parallel(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  // cross(R̃ d, e) = cross(d, e)(1 − t²) − 2t·dot(d, e).
  const V2<R> d{R::sub(R::of(a1.x), R::of(a0.x)), R::sub(R::of(a1.y), R::of(a0.y))};
  const V2<R> e{R::sub(R::of(b1.x), R::of(b0.x)), R::sub(R::of(b1.y), R::of(b0.y))};
  const typename R::T cr = R::sub(R::mul(d.x, e.y), R::mul(d.y, e.x));
  const typename R::T dt = dot(d, e);
  return poly<R>({cr, R::times(dt, -2), R::neg(cr)});
}
template <class R>
Poly<R> ev_endpoint(const Lines<R>& s, int end, const Lines<R>& l) {
  const Poly<R>& x = end == 0 ? s.x0 : s.x1;
  const Poly<R>& y = end == 0 ? s.y0 : s.y1;
  return (l.al * x + l.be * y) + l.ga * w_poly<R>();
}
// Two identically parallel lines (normals n_p ∥ n_q, fixed) coincide where
// |n_p|² γ_q − (n_p·n_q) γ_p = 0 (= −|n_p|²(λγ_p − γ_q) with n_q = λ n_p).
template <class R>
Poly<R> ev_coincident(const PotInfo& p, const Lines<R>& lp, const PotInfo& q, const Lines<R>& lq) {
  const V2<R> np = normal_of<R>(p.n0, p.n1), nq = normal_of<R>(q.n0, q.n1);
  return scale(dot(np, np), lq.ga) - scale(dot(np, nq), lp.ga);
}
template <class R>
Poly<R> ev_concurrent(const Lines<R>& p, const Lines<R>& q, const Lines<R>& r) {
  return (p.al * (q.be * r.ga - r.be * q.ga) - p.be * (q.al * r.ga - r.al * q.ga)) +
         p.ga * (q.al * r.be - r.al * q.be);
}

AxisAngle axis_of(int chart, int x0) {
  if (chart == 1) return AxisAngle::pi;
  return x0 == 0 ? AxisAngle::zero : (x0 == 1 ? AxisAngle::half_pi : AxisAngle::minus_half_pi);
}

}  // namespace

void Solver::isolate_chart(const BPoly& p, int chart, Mask mask,
                           std::vector<RootRegion>& out) const {
  // Maximal runs of consecutive sectors of this chart.
  int k = 0;
  while (k < kSectorsPerChart) {
    const int bit = chart * kSectorsPerChart + k;
    if (!(mask >> bit & 1u)) {
      ++k;
      continue;
    }
    int e = k;
    while (e + 1 < kSectorsPerChart && (mask >> (bit + (e + 1 - k)) & 1u)) ++e;
    isolate(p, sectors_[sector_index(chart, k)].x_lo, sectors_[sector_index(chart, e)].x_hi, out);
    k = e + 1;
  }
}

// Solves one event polynomial: the float tier, and the exact tier where the
// float tier is within its bounds of a tie (a possibly zero polynomial, a
// root region containing an axis angle, an uncertain region).
template <class ExactFn>
void Solver::solve(const BPoly& p1, ExactFn exact_fn, Mask mask, const EventId& id,
                   std::vector<Root>& out) {
  progress_.check();
  const EventKind kind = id.kind;
  std::optional<XPoly> exact;
  const auto get_exact = [&]() -> const XPoly* {
    if (!exact) {
      exact = exact_fn();
      ++stats_.exact_tier_calls;
    }
    return inexact(*exact) ? nullptr : &*exact;
  };
  BPoly p = p1;
  if (maybe_zero(p)) {
    const XPoly* x = get_exact();
    if (x && is_zero(*x)) return;  // identically zero: no event
    if (x) p = rounded(*x);
  }
  ++stats_.event_polynomials;
  for (int chart = 0; chart < 2; ++chart) {
    if (!(mask >> (chart * kSectorsPerChart) & ((Mask{1} << kSectorsPerChart) - 1))) continue;
    const BPoly pc = chart == 0 ? p : reversed(p);
    std::vector<RootRegion> regions;
    isolate_chart(pc, chart, mask, regions);
    if (regions.empty()) continue;
    const std::vector<int> specials = chart == 0 ? std::vector<int>{-1, 0, 1} : std::vector<int>{0};
    bool touches_special = false, any_uncertain = false;
    for (const RootRegion& r : regions) {
      any_uncertain |= !r.simple;
      for (int x0 : specials) touches_special |= r.lo <= x0 && x0 <= r.hi;
    }
    std::vector<std::pair<int, int>> exact_roots;  // (x0, multiplicity)
    if (touches_special || any_uncertain) {
      if (const XPoly* x = get_exact()) {
        XPoly xc = chart == 0 ? *x : reversed(*x);
        for (int x0 : specials) {
          int mult = 0;
          while (xc.n > 1 && value_at(xc, x0).is_zero() && !is_zero(xc)) {
            xc = deflate(xc, x0);
            ++mult;
          }
          if (mult > 0) exact_roots.push_back({x0, mult});
        }
        regions.clear();
        isolate_chart(rounded(xc), chart, mask, regions);
      }
    }
    axis_roots(exact_roots, chart, mask, id, out);
    for (const RootRegion& g : regions) {
      Root r;
      r.chart = chart;
      r.x_lo = g.lo;
      r.x_hi = g.hi;
      r.lo = theta_lo(chart, g.lo, g.hi);
      r.hi = theta_hi(chart, g.lo, g.hi);
      r.kind = kind;
      r.simple = g.simple;
      r.id = id;
      out.push_back(r);
    }
  }
}

// The roots proved exactly at an axis angle x0 (any multiplicity) of chart
// `chart`, where the sectors of `mask` cover x0.
void Solver::axis_roots(const std::vector<std::pair<int, int>>& exact_roots, int chart, Mask mask,
                        const EventId& id, std::vector<Root>& out) const {
  const EventKind kind = id.kind;
  for (const auto& [x0, mult] : exact_roots) {
    (void)mult;  // any multiplicity: the root is exactly x0
    // Only where the domain covers it.
    bool covered = false;
    for (int k = 0; k < kSectorsPerChart; ++k) {
      const Sector& s = sectors_[sector_index(chart, k)];
      if ((mask >> (chart * kSectorsPerChart + k) & 1u) && s.x_lo <= x0 && x0 <= s.x_hi) {
        covered = true;
      }
    }
    if (!covered) continue;
    Root r;
    r.chart = chart;
    r.x_lo = r.x_hi = x0;
    r.exact = axis_of(chart, x0);
    const double th = theta_of_axis(r.exact);
    if (r.exact == AxisAngle::zero) {
      r.lo = r.hi = 0.0;
    } else if (r.exact == AxisAngle::pi) {
      r.lo = kPiLo;
      r.hi = kPiHi;
    } else {  // ±π/2, between adjacent doubles
      r.lo = std::nextafter(th, -kInfinity);
      r.hi = std::nextafter(th, kInfinity);
    }
    r.kind = kind;
    r.simple = true;
    r.id = id;
    out.push_back(r);
  }
}

XPoly Solver::exact_poly(const EventId& id) {
  switch (id.kind) {
    case EventKind::parallel_edges: {
      const std::vector<Vec2>& a = task_.moving.vertices;
      const std::vector<Vec2>& b = task_.statics[id.b].vertices;
      return ev_parallel<XRing>(a[id.a], a[(id.a + 1) % a.size()], b[id.c],
                                b[(id.c + 1) % b.size()]);
    }
    case EventKind::coincident_faces:
      return ev_coincident(info_[id.a], exact_lines(id.a), info_[id.b], exact_lines(id.b));
    case EventKind::endpoint_on_face:
      return ev_endpoint(exact_lines(id.a), id.end, exact_lines(id.b));
    case EventKind::concurrent_faces:
      return ev_concurrent(exact_lines(id.a), exact_lines(id.b), exact_lines(id.c));
    case EventKind::half_turn:
      break;
  }
  return {};
}

// Whether two simple roots of different event polynomials, with
// overlapping enclosures on one chart, are the same number: their exact gcd
// has a certified sign change inside both enclosures (then that root of the
// gcd is the only root of each polynomial in its enclosure).
bool Solver::same_root(const Root& x, const Root& y) {
  if (x.chart != y.chart || !x.simple || !y.simple || x.kind == EventKind::half_turn ||
      y.kind == EventKind::half_turn) {
    return false;
  }
  const double lo = std::max(x.x_lo, y.x_lo), hi = std::min(x.x_hi, y.x_hi);
  if (!(lo <= hi)) return false;
  ++stats_.exact_tier_calls;
  XPoly px = exact_poly(x.id), py = exact_poly(y.id);
  if (x.chart == 1) {
    px = reversed(px);
    py = reversed(py);
  }
  const XPoly g = gcd(px, py);
  if (inexact(g) || degree(g) < 1) return false;
  const BPoly gb = rounded(g);
  const int sl = certain_sign(gb, lo), sh = certain_sign(gb, hi);
  return sl != 0 && sh != 0 && sl != sh;
}

// The parallel-edge roots, sorted by θ (and listed among the roots).
std::vector<Root> Solver::parallel_edge_roots() {
  std::vector<Root> par;
  const std::vector<Vec2>& a = task_.moving.vertices;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2 a0 = a[i], a1 = a[(i + 1) % a.size()];
    for (std::size_t k = 0; k < task_.statics.size(); ++k) {
      const std::vector<Vec2>& b = task_.statics[k].vertices;
      for (std::size_t j = 0; j < b.size(); ++j) {
        const Vec2 b0 = b[j], b1 = b[(j + 1) % b.size()];
        solve(
            ev_parallel<BRing>(a0, a1, b0, b1), [&] { return ev_parallel<XRing>(a0, a1, b0, b1); },
            kAllSectors, {EventKind::parallel_edges, i, k, j, 0}, par);
      }
    }
  }
  std::sort(par.begin(), par.end(), [](const Root& x, const Root& y) { return x.lo < y.lo; });
  roots_.insert(roots_.end(), par.begin(), par.end());
  return par;
}

bool Solver::compat_at(std::size_t pot, const Root& r) const {
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    if (compat_[pot][c] && overlaps(r.lo, r.hi, cells_[c].lo, cells_[c].hi)) return true;
  }
  return false;
}

// The parameter of (x, y) along the segment of `pot` at the root.
Iv Solver::seg_param(std::size_t pot, const Root& r, Iv x, Iv y) const {
  const Lines<BRing>& l1 = lines_[pot];
  const Lines<BRing>& l2 = lines2_[pot];
  const BPoly w1 = w_poly<BRing>();
  const Iv w = eval_iv(w1, w1, r);  // w is its own reversal
  const auto at = [&](const BPoly& a, const BPoly& b) -> std::optional<Iv> {
    return eval_iv(a, b, r) / w;
  };
  const auto x0 = at(l1.x0, l2.x0), y0 = at(l1.y0, l2.y0), x1 = at(l1.x1, l2.x1),
             y1 = at(l1.y1, l2.y1);
  if (!x0 || !y0 || !x1 || !y1) return {-kInfinity, kInfinity};
  const Iv dx = *x1 - *x0, dy = *y1 - *y0;
  const Iv num = (x - *x0) * dx + (y - *y0) * dy;
  const Iv den = dx * dx + dy * dy;
  const auto par = num / den;
  if (!par || !finite(*par)) return {-kInfinity, kInfinity};
  return *par;
}
bool Solver::certainly_off(std::size_t pot, const Root& r, Iv x, Iv y) const {
  const Iv par = seg_param(pot, r, x, y);
  return par.hi < 0.0 || par.lo > 1.0;
}

// Pairs: coincident faces and ends on faces. The end events are only
// collected here (one per vertex–vertex point and line); endpoint_events
// solves them.
EndpointEvents Solver::pair_events(const Pairs& pairs) {
  const std::size_t np = pairs.np;
  const std::vector<std::size_t>& pots = pairs.pots;
  EndpointEvents events;
  stage("pair events (candidate contacts)", np);
  for (std::size_t i = 0; i < np; ++i, step()) {
    for (std::size_t j = i + 1; j < np; ++j) {
      const Mask m = pairs.meet_mask[i * np + j];
      if (!m) continue;
      const std::size_t pi = pots[i], qi = pots[j];
      if (pairs.parallel[i * np + j]) coincident_roots(pi, qi, m);
      collect_endpoint_events(pi, qi, m, events);
    }
  }
  return events;
}

// The coincident-face roots of the identically parallel candidates pi and
// qi in the sectors m, dropped when the segments are certainly apart along
// the line.
void Solver::coincident_roots(std::size_t pi, std::size_t qi, Mask m) {
  std::vector<Root> rs;
  solve(
      ev_coincident(info_[pi], lines_[pi], info_[qi], lines_[qi]),
      [&] { return ev_coincident(info_[pi], exact_lines(pi), info_[qi], exact_lines(qi)); }, m,
      {EventKind::coincident_faces, pi, qi, 0, 0}, rs);
  for (const Root& r : rs) {
    if (!compat_at(pi, r) || !compat_at(qi, r)) continue;
    // Dropped when the segments are certainly apart along the line.
    const auto ends = [&](std::size_t pot, int e) {
      const Lines<BRing>& l1 = lines_[pot];
      const Lines<BRing>& l2 = lines2_[pot];
      const BPoly w = w_poly<BRing>();
      const Iv wv = eval_iv(w, w, r);
      const auto x = eval_iv(e == 0 ? l1.x0 : l1.x1, e == 0 ? l2.x0 : l2.x1, r) / wv;
      const auto y = eval_iv(e == 0 ? l1.y0 : l1.y1, e == 0 ? l2.y0 : l2.y1, r) / wv;
      return std::pair(x.value_or(Iv{-kInfinity, kInfinity}),
                       y.value_or(Iv{-kInfinity, kInfinity}));
    };
    bool apart = true;
    for (int e = 0; e < 2; ++e) {
      const auto [qx, qy] = ends(qi, e);
      const auto [px, py] = ends(pi, e);
      apart = apart && certainly_off(pi, r, qx, qy) && certainly_off(qi, r, px, py);
    }
    if (!apart) roots_.push_back(r);
  }
}

// The end events of the pair (pi, qi): each segment's ends on the other's
// line, in the sectors m.
void Solver::collect_endpoint_events(std::size_t pi, std::size_t qi, Mask m,
                                     EndpointEvents& events) const {
  for (int dir = 0; dir < 2; ++dir) {
    const std::size_t sp = dir == 0 ? pi : qi;  // the segment whose end moves
    const std::size_t l = dir == 0 ? qi : pi;   // the line
    for (int end = 0; end < 2; ++end) {
      const auto& eid = end == 0 ? info_[sp].end0 : info_[sp].end1;
      if (eid == info_[l].end0 || eid == info_[l].end1) continue;  // always on l's line
      // A vertex–vertex point ends up to four candidates: one event per
      // (point, line), wherever one of them meets the line.
      EndpointEvent& ev = events[{eid, l}];
      if (ev.segments.empty()) ev.end = end;
      if (ev.segments.empty() || ev.segments.front() != sp) {
        ev.segments.push_back(sp);
        ev.ends.push_back(end);
      }
      ev.mask |= m;
    }
  }
}

// The end events: a vertex–vertex point on a line, kept where the line and
// one of the segments ending at the point are candidates and the point is
// not certainly off the line's segment.
void Solver::endpoint_events(const EndpointEvents& events) {
  std::vector<Root> rs;
  stage("endpoint events", events.size());
  for (const auto& [key, ev] : events) {
    step();
    const std::size_t sp = ev.segments.front(), l = key.second;
    const int end = ev.ends.front();
    rs.clear();
    solve(
        ev_endpoint(lines_[sp], end, lines_[l]),
        [&] { return ev_endpoint(exact_lines(sp), end, exact_lines(l)); }, ev.mask,
        {EventKind::endpoint_on_face, sp, l, 0, end}, rs);
    for (const Root& r : rs) {
      if (!compat_at(l, r)) continue;
      bool any = false;
      for (std::size_t s2 : ev.segments) any = any || compat_at(s2, r);
      if (!any) continue;
      const BPoly w = w_poly<BRing>();
      const Iv wv = eval_iv(w, w, r);
      const auto x = eval_iv(end == 0 ? lines_[sp].x0 : lines_[sp].x1,
                             end == 0 ? lines2_[sp].x0 : lines2_[sp].x1, r) /
                     wv;
      const auto y = eval_iv(end == 0 ? lines_[sp].y0 : lines_[sp].y1,
                             end == 0 ? lines2_[sp].y0 : lines2_[sp].y1, r) /
                     wv;
      if (x && y && certainly_off(l, r, *x, *y)) continue;
      roots_.push_back(r);
    }
  }
}

// Triples: three C-face lines through one point. A triple with two
// contacts sharing a segment end (a vertex–vertex contact V) is skipped:
// their lines meet only at V (or are parallel), so its roots are those of
// "V on the third line" and of a parallel-edge event, both listed.
void Solver::triple_events(const Pairs& pairs) {
  const std::size_t np = pairs.np;
  const std::vector<std::size_t>& pots = pairs.pots;
  const std::vector<Mask>& meet_mask = pairs.meet_mask;
  const std::vector<char>& parallel = pairs.parallel;
  const std::vector<char>& shared = pairs.shared;
  std::vector<Root> rs;
  stage("triple events (candidate contacts)", np);
  for (std::size_t i = 0; i < np; ++i, step()) {
    for (std::size_t j = i + 1; j < np; ++j) {
      const Mask mij = meet_mask[i * np + j];
      if (!mij || parallel[i * np + j] || shared[i * np + j]) continue;
      for (std::size_t k = j + 1; k < np; ++k) {
        const Mask m = mij & meet_mask[i * np + k] & meet_mask[j * np + k];
        if (!m || parallel[i * np + k] || parallel[j * np + k] || shared[i * np + k] ||
            shared[j * np + k]) {
          continue;
        }
        const std::size_t a = pots[i], b = pots[j], c = pots[k];
        rs.clear();
        solve(
            ev_concurrent(lines_[a], lines_[b], lines_[c]),
            [&] { return ev_concurrent(exact_lines(a), exact_lines(b), exact_lines(c)); }, m,
            {EventKind::concurrent_faces, a, b, c, 0}, rs);
        for (const Root& r : rs) {
          if (!compat_at(a, r) || !compat_at(b, r) || !compat_at(c, r)) continue;
          const auto L = [&](std::size_t p) -> const Lines<BRing>& { return lines_[p]; };
          const auto L2 = [&](std::size_t p) -> const Lines<BRing>& { return lines2_[p]; };
          const Iv al1 = eval_iv(L(a).al, L2(a).al, r), be1 = eval_iv(L(a).be, L2(a).be, r),
                   ga1 = eval_iv(L(a).ga, L2(a).ga, r);
          const Iv al2 = eval_iv(L(b).al, L2(b).al, r), be2 = eval_iv(L(b).be, L2(b).be, r),
                   ga2 = eval_iv(L(b).ga, L2(b).ga, r);
          const Iv d = al1 * be2 - al2 * be1;
          const auto x = (be1 * ga2 - be2 * ga1) / d;
          const auto y = (ga1 * al2 - ga2 * al1) / d;
          if (x && y &&
              (certainly_off(a, r, *x, *y) || certainly_off(b, r, *x, *y) ||
               certainly_off(c, r, *x, *y))) {
            continue;
          }
          roots_.push_back(r);
        }
      }
    }
  }
}

// The half turn, always a breakpoint.
void Solver::half_turn() {
  Root h;
  h.chart = 1;
  h.lo = kPiLo;
  h.hi = kPiHi;
  h.kind = EventKind::half_turn;
  h.exact = AxisAngle::pi;
  roots_.push_back(h);
}

}  // namespace gur::fast::partition_detail
