// The float C-item list over all orientations (docs/cell-partition.md §10):
// event polynomials with bounded coefficients, their roots isolated on two
// charts with an exact tier for ties, breakpoints, one float slice per
// interval, critical orientations and C-items.
//
// Orientations are handled on the unrolled angle θ ∈ [−π/2, 3π/2): chart 1,
// t = tan(φ/2) ∈ [−1, 1], covers θ = φ ∈ [−π/2, π/2]; chart 2,
// x = 1/t = tan((π − θ)/2) ∈ [−1, 1], covers θ ∈ [π/2, 3π/2] (θ = π at
// x = 0). A polynomial P(t) of nominal degree d is x^d·P(1/x) on chart 2.
// The two charts overlap by a sliver around θ = ±π/2 (chart 1 reaches
// |t| ≤ 1 + 2⁻¹⁹, chart 2 |x| ≤ 1 − 2⁻²⁰) so that no root falls between them.
#include "gur/fast/slice_partition.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

#include "gur/fast/bounds.hpp"
#include "gur/fast/budget.hpp"
#include "gur/fast/predicates.hpp"
#include "gur/fast/slice.hpp"
#include "slice_poly.hpp"

namespace gur::fast {

namespace {

using namespace slice_detail;

constexpr double kPi = std::numbers::pi;
// Enclosure of π by adjacent doubles.
constexpr double kPiLo = 0x1.921fb54442d18p+1;
constexpr double kPiHi = 0x1.921fb54442d19p+1;
constexpr double kChart1 = 1.0 + 0x1p-19;
constexpr double kChart2 = 1.0 - 0x1p-20;
constexpr int kSectorsPerChart = 32;
// The index in sectors_ of sector k of chart `chart` (both ≥ 0).
constexpr std::size_t sector_index(int chart, int k) noexcept {
  return static_cast<std::size_t>(chart) * kSectorsPerChart + static_cast<std::size_t>(k);
}
constexpr int kSectors = 2 * kSectorsPerChart;
using Mask = std::uint64_t;
constexpr Mask kAllSectors = ~Mask{0};

// Outward rounding of a value computed with a few libm calls and roundings.
double down(double v) { return v - (std::fabs(v) * (2.0 * kLibmRelative + 8.0 * u) + 0x1p-1000); }
double up(double v) { return v + (std::fabs(v) * (2.0 * kLibmRelative + 8.0 * u) + 0x1p-1000); }

// θ of a chart coordinate, rounded outward.
double theta_lo(int chart, double x_lo, double x_hi) {
  return chart == 0 ? down(2.0 * std::atan(x_lo)) : down(kPiLo - up(2.0 * std::atan(x_hi)));
}
double theta_hi(int chart, double x_lo, double x_hi) {
  return chart == 0 ? up(2.0 * std::atan(x_hi)) : up(kPiHi - down(2.0 * std::atan(x_lo)));
}
// A chart coordinate of θ (not rounded: for samples only).
std::pair<int, double> chart_of(double theta) {
  if (theta <= kPi / 2 && theta >= -kPi / 2) return {0, std::tan(theta / 2)};
  return {1, std::tan((kPi - theta) / 2)};
}
// An enclosure moved by k turns: 2π is not a double and the sum rounds, so
// each end moves outward by 2⁻⁴⁸ (> 2 ulps at |θ| < 8 plus the error of
// the double 2π times |k| ≤ 2).
constexpr double kTurnSlack = 0x1p-48;
double turn_lo(double v, int k) { return v + k * (2 * kPi) - kTurnSlack; }
double turn_hi(double v, int k) { return v + k * (2 * kPi) + kTurnSlack; }

// φ ∈ (−π, π] of θ.
double phi_of(double theta) {
  double p = theta;
  while (p > kPi) p -= 2 * kPi;
  while (p <= -kPi) p += 2 * kPi;
  return p;
}

// ---------------------------------------------------------------------------
// Interval arithmetic with outward rounding (for the filters): mr::Interval
// of gur/fast/midrad.hpp.

using Iv = mr::Interval;
Iv iv_of(const BPoly& p, double lo, double hi) {
  const Range r = enclose(p, lo, hi);
  return {r.lo, r.hi};
}

// ---------------------------------------------------------------------------
// The potential candidates and their polynomials, over either ring.

template <class R>
struct V2 {
  typename R::T x, y;
};
template <class R>
struct PV2 {
  Poly<R> x, y;
};

template <class R>
V2<R> vec(Vec2 p) {
  return {R::of(p.x), R::of(p.y)};
}
// The outward normal of the edge a → b: (b − a) turned by −90°.
template <class R>
V2<R> normal_of(Vec2 a, Vec2 b) {
  return {R::sub(R::of(b.y), R::of(a.y)), R::neg(R::sub(R::of(b.x), R::of(a.x)))};
}
template <class R>
typename R::T dot(const V2<R>& a, const V2<R>& b) {
  return R::add(R::mul(a.x, b.x), R::mul(a.y, b.y));
}
template <class R>
Poly<R> constant(const typename R::T& c) {
  return poly<R>({c});
}
template <class R>
Poly<R> w_poly() {
  return poly<R>({R::of(1.0), R::zero(), R::of(1.0)});
}
// R̃ v = (1 + t²) R(φ) v: x = v.x(1 − t²) − v.y·2t, y = v.x·2t + v.y(1 − t²).
template <class R>
PV2<R> rot(const V2<R>& v) {
  return {poly<R>({v.x, R::times(v.y, -2), R::neg(v.x)}),
          poly<R>({v.y, R::times(v.x, 2), R::neg(v.y)})};
}

// The C-face line α x + β y + γ = 0 and the segment's ends (X/w, Y/w), all
// times w = 1 + t², as polynomials of nominal degree 2.
template <class R>
struct Lines {
  Poly<R> al, be, ga, x0, y0, x1, y1;
};
// The candidacy conditions: k1 ≥ 0, k2 ≥ 0 and (d1 > 0 or d2 > 0).
template <class R>
struct Cone {
  Poly<R> k1, k2, d1, d2;
};

struct PotInfo {
  Contact contact;
  bool rotating = false;  // type-A: the line's normal turns with A
  Vec2 n0, n1;            // the edge whose normal is the line's (B's for type-B, A's for type-A)
  std::array<std::uint32_t, 3> end0{}, end1{};  // (A vertex, object, B vertex)
  Vec2 b0, a0, b1, a1;                          // the ends are b0 − R a0 and b1 − R a1
};

template <class R>
void build(const Task& task, const PotInfo& info, Lines<R>& l, Cone<R>* cone) {
  const std::vector<Vec2>& a = task.moving.vertices;
  const std::size_t na = a.size();
  const Contact& c = info.contact;
  const std::vector<Vec2>& b = task.statics[c.object].vertices;
  const std::size_t nb = b.size();
  const Poly<R> w = w_poly<R>();
  if (c.type == ContactType::A) {
    const Vec2 ai = a[c.edge], ai1 = a[(c.edge + 1) % na], bj = b[c.vertex];
    const V2<R> m = normal_of<R>(ai, ai1);
    const PV2<R> rm = rot(m);
    const PV2<R> ra0 = rot(vec<R>(ai)), ra1 = rot(vec<R>(ai1));
    l.al = rm.x;
    l.be = rm.y;
    l.ga = scale(dot(m, vec<R>(ai)), w) - (scale(R::of(bj.x), rm.x) + scale(R::of(bj.y), rm.y));
    l.x0 = scale(R::of(bj.x), w) - ra0.x;
    l.y0 = scale(R::of(bj.y), w) - ra0.y;
    l.x1 = scale(R::of(bj.x), w) - ra1.x;
    l.y1 = scale(R::of(bj.y), w) - ra1.y;
    if (cone) {
      const V2<R> n1 = normal_of<R>(b[(c.vertex + nb - 1) % nb], bj);
      const V2<R> n2 = normal_of<R>(bj, b[(c.vertex + 1) % nb]);
      const PV2<R> uu{neg(rm.x), neg(rm.y)};
      cone->k1 = scale(n1.x, uu.y) - scale(n1.y, uu.x);
      cone->k2 = scale(n2.y, uu.x) - scale(n2.x, uu.y);
      cone->d1 = scale(n1.x, uu.x) + scale(n1.y, uu.y);
      cone->d2 = scale(n2.x, uu.x) + scale(n2.y, uu.y);
    }
  } else {
    const Vec2 ai = a[c.vertex], b0 = b[c.edge], b1 = b[(c.edge + 1) % nb];
    const V2<R> n = normal_of<R>(b0, b1);
    const PV2<R> ra = rot(vec<R>(ai));
    l.al = scale(n.x, w);
    l.be = scale(n.y, w);
    l.ga = (scale(n.x, ra.x) + scale(n.y, ra.y)) - scale(dot(n, vec<R>(b0)), w);
    l.x0 = scale(R::of(b0.x), w) - ra.x;
    l.y0 = scale(R::of(b0.y), w) - ra.y;
    l.x1 = scale(R::of(b1.x), w) - ra.x;
    l.y1 = scale(R::of(b1.y), w) - ra.y;
    if (cone) {
      const PV2<R> m1 = rot(normal_of<R>(a[(c.vertex + na - 1) % na], ai));
      const PV2<R> m2 = rot(normal_of<R>(ai, a[(c.vertex + 1) % na]));
      const V2<R> uu{R::neg(n.x), R::neg(n.y)};
      cone->k1 = scale(uu.y, m1.x) - scale(uu.x, m1.y);
      cone->k2 = scale(uu.x, m2.y) - scale(uu.y, m2.x);
      cone->d1 = scale(uu.x, m1.x) + scale(uu.y, m1.y);
      cone->d2 = scale(uu.x, m2.x) + scale(uu.y, m2.y);
    }
  }
}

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

// Exact sign of cross(p1 − p0, q1 − q0).
int exact_cross_sign(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1, bool& ok) {
  const Expansion dx = Expansion(p1.x) - Expansion(p0.x), dy = Expansion(p1.y) - Expansion(p0.y);
  const Expansion ex = Expansion(q1.x) - Expansion(q0.x), ey = Expansion(q1.y) - Expansion(q0.y);
  const Expansion c = dx * ey - dy * ex;
  if (c.inexact) ok = false;
  return c.sign();
}

// ---------------------------------------------------------------------------

// Which event polynomial: the kind and its contacts (indices into the
// potential candidates; for parallel edges: A's edge, the object, B's edge).
struct EventId {
  EventKind kind = EventKind::half_turn;
  std::size_t a = 0, b = 0, c = 0;
  int end = 0;
};

// A root of one event polynomial, in chart coordinates and in θ.
struct Root {
  EventId id;
  int chart = 0;
  double x_lo = 0.0, x_hi = 0.0;
  double lo = 0.0, hi = 0.0;  // θ enclosure
  EventKind kind = EventKind::parallel_edges;
  AxisAngle exact = AxisAngle::none;
  bool simple = true;
};

AxisAngle axis_of(int chart, int x0) {
  if (chart == 1) return AxisAngle::pi;
  return x0 == 0 ? AxisAngle::zero : (x0 == 1 ? AxisAngle::half_pi : AxisAngle::minus_half_pi);
}
double theta_of_axis(AxisAngle a) {
  switch (a) {
    case AxisAngle::zero:
      return 0.0;
    case AxisAngle::half_pi:
      return kPi / 2;
    case AxisAngle::minus_half_pi:
      return -kPi / 2;
    case AxisAngle::pi:
      return kPi;
    case AxisAngle::none:
      break;
  }
  return 0.0;
}
Rotation rotation_of_axis(AxisAngle a) {
  switch (a) {
    case AxisAngle::zero:
      return {1.0, 0.0};
    case AxisAngle::half_pi:
      return {0.0, 1.0};
    case AxisAngle::minus_half_pi:
      return {0.0, -1.0};
    case AxisAngle::pi:
      return {-1.0, 0.0};
    case AxisAngle::none:
      break;
  }
  return {1.0, 0.0};
}

struct Sector {
  int chart = 0;
  double x_lo = 0.0, x_hi = 0.0;
  double lo = 0.0, hi = 0.0;  // θ range, outward
};

std::vector<Sector> make_sectors() {
  std::vector<Sector> s;
  for (int chart = 0; chart < 2; ++chart) {
    const double ext = chart == 0 ? kChart1 : kChart2;
    for (int k = 0; k < kSectorsPerChart; ++k) {
      Sector sc;
      sc.chart = chart;
      sc.x_lo = k == 0 ? -ext : -1.0 + 2.0 * k / kSectorsPerChart;
      sc.x_hi = k == kSectorsPerChart - 1 ? ext : -1.0 + 2.0 * (k + 1) / kSectorsPerChart;
      sc.lo = theta_lo(chart, sc.x_lo, sc.x_hi) - 1e-12;
      sc.hi = theta_hi(chart, sc.x_lo, sc.x_hi) + 1e-12;
      s.push_back(sc);
    }
  }
  return s;
}

// Circular overlap of θ ranges.
bool overlaps(double a_lo, double a_hi, double b_lo, double b_hi) {
  for (const double shift : {0.0, 2 * kPi, -2 * kPi}) {
    if (a_lo <= b_hi + shift + 1e-15 && b_lo + shift <= a_hi + 1e-15) return true;
  }
  return false;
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

std::string signature(const Slice& s, const ContactPiece& p) {
  std::string out = label(p.contact);
  out += " |";
  for (const Contact& c : s.vertices[p.source].contacts) {
    out += ' ';
    out += label(c);
  }
  out += " |";
  for (const Contact& c : s.vertices[p.target].contacts) {
    out += ' ';
    out += label(c);
  }
  return out;
}

struct SigInfo {
  std::vector<Contact> face, from, to;
};

// ---------------------------------------------------------------------------

// The task times 2^k, with k such that the largest coordinate magnitude
// lies in [1, 2), when that magnitude is outside [2^−32, 2^32] and every
// number scales exactly (no bit lost to the
// subnormal range); the task itself otherwise. The partition does not change
// under a uniform scaling (its output holds orientations and contacts, no
// coordinate), but its bounds do: the event polynomials have coefficients of
// degree up to 3 in the coordinates, whose error bounds carry absolute
// floors near the underflow threshold (tiny tasks: every value within its
// bound of zero, no root isolated, the subdivision running to its budget on
// every polynomial) and which overflow for large ones. At scale 1 they are
// the bounds the partition was built for.
Task normalized(const Task& task) {
  double m = 0.0;
  const auto each = [&](const auto& f) {
    f(task.moving);
    for (const Polygon& b : task.statics) f(b);
  };
  each([&](const Polygon& p) {
    for (const Vec2& v : p.vertices) m = std::max({m, std::fabs(v.x), std::fabs(v.y)});
  });
  // Ordinary magnitudes are left alone (the results are the same; this keeps
  // them bit for bit what they were).
  if (!(m > 0.0) || !std::isfinite(m) || (m >= 0x1p-32 && m <= 0x1p32)) return task;
  const int k = -std::ilogb(m);
  Task t = task;
  bool exact = true;
  const auto sc = [&](double& x) {
    const double y = std::ldexp(x, k);
    exact = exact && std::isfinite(y) && std::ldexp(y, -k) == x;
    x = y;
  };
  const auto scale = [&](Polygon& p) {
    for (Vec2& v : p.vertices) {
      sc(v.x);
      sc(v.y);
    }
    for (double& e : p.eps) sc(e);
    for (double& e : p.eps_t) sc(e);
  };
  scale(t.moving);
  for (Polygon& b : t.statics) scale(b);
  return exact ? t : task;
}

class Solver {
 public:
  Solver(const Task& task, const Budget& budget)
      : task_(normalized(task)), sectors_(make_sectors()), guard_(budget) {}

  Partition run();

 private:
  const Task task_;
  std::vector<Sector> sectors_;
  BudgetGuard guard_;
  // The stage the budget checks report, and how far it is.
  const char* stage_ = "parallel-edge events";
  std::size_t done_ = 0, total_ = 0;
  void stage(const char* name, std::size_t total) {
    stage_ = name;
    done_ = 0;
    total_ = total;
    guard_.check(stage_, done_, total_);
  }
  void step() { guard_.check(stage_, ++done_, total_); }
  std::vector<PotInfo> info_;
  std::vector<Lines<BRing>> lines_;
  std::vector<Lines<BRing>> lines2_;  // chart 2 (reversed)
  std::vector<Cone<BRing>> cones_, cones2_;
  std::vector<std::optional<Lines<XRing>>> exact_lines_;
  std::vector<Root> roots_;
  // Candidacy cells: the clusters of the parallel-edge roots and the open
  // cells between them, in θ order.
  struct Cell {
    double lo, hi;
    bool open;
    std::vector<std::size_t> roots;  // cluster cells: their parallel roots
    double sample = 0.0;             // open cells
  };
  std::vector<Cell> cells_;
  std::vector<std::vector<char>> compat_;  // per pot, per cell
  std::vector<Mask> sector_compat_;        // per pot
  PartitionStats stats_;

  const Lines<XRing>& exact_lines(std::size_t p) {
    if (!exact_lines_[p]) {
      Lines<XRing> l;
      build<XRing>(task_, info_[p], l, nullptr);
      exact_lines_[p] = std::move(l);
    }
    return *exact_lines_[p];
  }

  template <class ExactFn>
  void solve(const BPoly& p, ExactFn exact_fn, Mask mask, const EventId& id,
             std::vector<Root>& out);
  XPoly exact_poly(const EventId& id);
  bool same_root(const Root& x, const Root& y);
  void isolate_chart(const BPoly& p, int chart, Mask mask, std::vector<RootRegion>& out) const;

  void potential_candidates();
  void candidacy_cells();
  bool compat_at(std::size_t pot, const Root& r) const;
  Iv seg_param(std::size_t pot, const Root& r, Iv x, Iv y) const;
  bool certainly_off(std::size_t pot, const Root& r, Iv x, Iv y) const;
  Iv eval_iv(const BPoly& p1, const BPoly& p2, const Root& r) const {
    return r.chart == 0 ? iv_of(p1, r.x_lo, r.x_hi) : iv_of(p2, r.x_lo, r.x_hi);
  }
};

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
  guard_.check(stage_, done_, total_);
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

void Solver::candidacy_cells() {
  // The parallel-edge roots.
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
  // Clusters (circular).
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

  // Candidacy per cell.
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

Partition Solver::run() {
  const auto start = std::chrono::steady_clock::now();
  Partition out;
  potential_candidates();
  stage("parallel-edge events", 0);
  candidacy_cells();

  // Drop contacts that are never candidates.
  std::vector<std::size_t> pots;
  for (std::size_t p = 0; p < info_.size(); ++p) {
    if (std::any_of(compat_[p].begin(), compat_[p].end(), [](char c) { return c != 0; })) {
      pots.push_back(p);
    }
  }
  stats_.potential_candidates = pots.size();

  // Where each pair can meet: sectors in which both are candidates and
  // their swept bounding boxes overlap.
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

  std::vector<Root> rs;
  // The end events, keyed by (vertex–vertex point, line).
  struct EndpointEvent {
    std::vector<std::size_t> segments;  // candidates ending at the point
    std::vector<int> ends;
    int end = 0;
    Mask mask = 0;
  };
  std::map<std::pair<std::array<std::uint32_t, 3>, std::size_t>, EndpointEvent> endpoint_events;
  // Pairs: coincident faces and ends on faces.
  stage("pair events (candidate contacts)", np);
  for (std::size_t i = 0; i < np; ++i, step()) {
    for (std::size_t j = i + 1; j < np; ++j) {
      const Mask m = meet_mask[i * np + j];
      if (!m) continue;
      const std::size_t pi = pots[i], qi = pots[j];
      if (parallel[i * np + j]) {
        rs.clear();
        solve(
            ev_coincident(info_[pi], lines_[pi], info_[qi], lines_[qi]),
            [&] { return ev_coincident(info_[pi], exact_lines(pi), info_[qi], exact_lines(qi)); },
            m, {EventKind::coincident_faces, pi, qi, 0, 0}, rs);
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
      for (int dir = 0; dir < 2; ++dir) {
        const std::size_t sp = dir == 0 ? pi : qi;  // the segment whose end moves
        const std::size_t l = dir == 0 ? qi : pi;   // the line
        for (int end = 0; end < 2; ++end) {
          const auto& eid = end == 0 ? info_[sp].end0 : info_[sp].end1;
          if (eid == info_[l].end0 || eid == info_[l].end1) continue;  // always on l's line
          // A vertex–vertex point ends up to four candidates: one event per
          // (point, line), wherever one of them meets the line.
          EndpointEvent& ev = endpoint_events[{eid, l}];
          if (ev.segments.empty()) ev.end = end;
          if (ev.segments.empty() || ev.segments.front() != sp) {
            ev.segments.push_back(sp);
            ev.ends.push_back(end);
          }
          ev.mask |= m;
        }
      }
    }
  }
  stage("endpoint events", endpoint_events.size());
  for (auto& [key, ev] : endpoint_events) {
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
  // Triples: three C-face lines through one point. A triple with two
  // contacts sharing a segment end (a vertex–vertex contact V) is skipped:
  // their lines meet only at V (or are parallel), so its roots are those of
  // "V on the third line" and of a parallel-edge event, both listed.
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

  // The half turn, always a breakpoint.
  {
    Root h;
    h.chart = 1;
    h.lo = kPiLo;
    h.hi = kPiHi;
    h.kind = EventKind::half_turn;
    h.exact = AxisAngle::pi;
    roots_.push_back(h);
  }
  stats_.roots = roots_.size();

  // Breakpoints: overlapping root enclosures merged, circularly.
  std::sort(roots_.begin(), roots_.end(), [](const Root& x, const Root& y) { return x.lo < y.lo; });
  struct Cluster {
    double lo, hi;
    std::vector<std::size_t> members;
  };
  std::vector<Cluster> cl;
  for (std::size_t i = 0; i < roots_.size(); ++i) {
    if (!cl.empty() && roots_[i].lo <= cl.back().hi) {
      cl.back().hi = std::max(cl.back().hi, roots_[i].hi);
      cl.back().members.push_back(i);
    } else {
      cl.push_back({roots_[i].lo, roots_[i].hi, {i}});
    }
  }
  while (cl.size() > 1 && cl.back().hi - 2 * kPi >= cl.front().lo) {
    Cluster& f = cl.front();
    f.lo = turn_lo(cl.back().lo, -1);
    f.members.insert(f.members.end(), cl.back().members.begin(), cl.back().members.end());
    cl.pop_back();
  }
  // Start at the cluster holding the half turn.
  std::size_t first = 0;
  for (std::size_t c = 0; c < cl.size(); ++c) {
    for (std::size_t m : cl[c].members) {
      if (roots_[m].kind == EventKind::half_turn) first = c;
    }
  }
  std::rotate(cl.begin(), cl.begin() + static_cast<std::ptrdiff_t>(first), cl.end());
  // Unroll so that the θ ranges increase from the half turn on.
  for (std::size_t c = 1; c < cl.size(); ++c) {
    while (cl[c].lo < cl[c - 1].lo) {
      cl[c].lo = turn_lo(cl[c].lo, 1);
      cl[c].hi = turn_hi(cl[c].hi, 1);
    }
  }
  const std::size_t nb = cl.size();
  stage("breakpoints", nb);
  for (const Cluster& c : cl) {
    step();
    Breakpoint b;
    b.lo = c.lo;
    b.hi = c.hi;
    AxisAngle ax = roots_[c.members.front()].exact;
    bool all_exact = true;
    for (std::size_t m : c.members) {
      const Root& r = roots_[m];
      b.events.push_back(r.kind);
      if (r.exact == AxisAngle::none || r.exact != ax) all_exact = false;
    }
    std::sort(b.events.begin(), b.events.end());
    b.events.erase(std::unique(b.events.begin(), b.events.end()), b.events.end());
    if (all_exact) {
      b.exact = ax;
    } else {
      b.multiple = std::any_of(c.members.begin(), c.members.end(),
                               [&](std::size_t m) { return !roots_[m].simple; });
      // Several simple roots: one orientation when each is proved equal to
      // the first (an exact common factor with a root in both enclosures).
      for (std::size_t m = 1; m < c.members.size() && !b.multiple; ++m) {
        if (!same_root(roots_[c.members.front()], roots_[c.members[m]])) b.multiple = true;
      }
    }
    b.phi = 0.5 * (b.lo + b.hi);
    if (b.exact != AxisAngle::none) {
      // The axis angle, moved by the turns the cluster was unrolled by.
      b.phi = theta_of_axis(b.exact);
      while (b.phi < b.lo - 1.0) b.phi += 2 * kPi;
      while (b.phi > b.hi + 1.0) b.phi -= 2 * kPi;
    }
    out.breakpoints.push_back(b);
  }

  // One float slice inside each interval between breakpoints.
  std::vector<std::map<std::string, int>> counts(nb);
  std::map<std::string, SigInfo> info;
  stage("slices", nb);
  for (std::size_t k = 0; k < nb; ++k) {
    step();
    const double a = cl[k].hi;
    const double b = k + 1 < nb ? cl[k + 1].lo : cl[0].lo + 2 * kPi;
    // Away from the interval's middle (symmetric tasks have ties there that
    // concern the free cells, not C_contact), retried where the pieces of
    // the slice are uncertain: the combinatorics are the same all along.
    double phi = 0.0;
    Slice s;
    for (const double f : {0.4142135623730950, 0.2928932188134524, 0.6180339887498949,
                           0.1464466094067262, 0.8535533905932738}) {
      phi = phi_of(a + f * (b - a));
      s = compute_slice(task_, phi);
      ++stats_.slices;
      if (s.uncertain_decisions == s.uncertain_cell_decisions) break;
    }
    out.samples.push_back(phi);
    out.sample_uncertain.push_back(s.uncertain_decisions > s.uncertain_cell_decisions);
    for (const ContactPiece& p : s.pieces) {
      const std::string sig = signature(s, p);
      ++counts[k][sig];
      info.try_emplace(
          sig, SigInfo{{p.contact}, s.vertices[p.source].contacts, s.vertices[p.target].contacts});
    }
  }
  // Critical breakpoints: breakpoint k lies between intervals k − 1 and k.
  for (std::size_t k = 0; k < nb; ++k) {
    Breakpoint& b = out.breakpoints[k];
    const std::size_t before = (k + nb - 1) % nb, after = k;
    b.critical = nb > 1 && counts[before] != counts[after];
    b.uncertain = out.sample_uncertain[before] || out.sample_uncertain[after];
    if (b.exact != AxisAngle::none) {
      guard_.check(stage_, done_, total_);
      const Slice s = compute_slice(task_, rotation_of_axis(b.exact), 0.0);
      ++stats_.slices;
      if (s.uncertain_decisions == s.uncertain_cell_decisions) {
        std::map<std::string, int> here;
        for (const ContactPiece& p : s.pieces) ++here[signature(s, p)];
        b.point_known = true;
        b.point_differs = here != counts[before] || here != counts[after];
        b.critical = b.critical || b.point_differs;
      }
    }
  }
  // Normalize the public angles to φ ∈ (−π, π] (the enclosure moves along).
  for (Breakpoint& b : out.breakpoints) {
    if (b.exact == AxisAngle::pi) {
      b.phi = kPi;
      b.lo = kPiLo;
      b.hi = kPiHi;
      continue;
    }
    int turns = 0;
    while (b.phi + turns * (2 * kPi) > kPi) --turns;
    while (b.phi + turns * (2 * kPi) <= -kPi) ++turns;
    if (b.exact != AxisAngle::none) {
      // Proved exact: the axis angle's own enclosure.
      b.phi = theta_of_axis(b.exact);
      b.lo = b.exact == AxisAngle::zero ? 0.0 : std::nextafter(b.phi, -kInfinity);
      b.hi = b.exact == AxisAngle::zero ? 0.0 : std::nextafter(b.phi, kInfinity);
      continue;
    }
    if (turns == 0) continue;
    b.phi += turns * (2 * kPi);
    b.lo = turn_lo(b.lo, turns);
    b.hi = turn_hi(b.hi, turns);
  }

  // C-items: maximal cyclic runs of intervals showing a signature.
  for (const auto& entry : info) {
    // Not a structured binding: clang 14 (the fuzz preset) cannot capture
    // one in a lambda.
    const auto& sig = entry.first;
    const auto& si = entry.second;
    int levels = 0;
    for (const auto& c : counts) {
      const auto it = c.find(sig);
      if (it != c.end()) levels = std::max(levels, it->second);
    }
    for (int level = 1; level <= levels; ++level) {
      std::vector<bool> present(nb);
      for (std::size_t k = 0; k < nb; ++k) {
        const auto it = counts[k].find(sig);
        present[k] = it != counts[k].end() && it->second >= level;
      }
      const auto make = [&](std::size_t first_interval) {
        PartitionItem item;
        item.face = si.face;
        item.edge_from = si.from;
        item.edge_to = si.to;
        item.sample_phi = out.samples[first_interval];
        return item;
      };
      if (std::all_of(present.begin(), present.end(), [](bool x) { return x; })) {
        PartitionItem item = make(0);
        item.full_circle = true;
        item.uncertain = std::any_of(out.sample_uncertain.begin(), out.sample_uncertain.end(),
                                     [](bool x) { return x; });
        out.items.push_back(std::move(item));
        continue;
      }
      for (std::size_t k = 0; k < nb; ++k) {
        if (!present[k] || present[(k + nb - 1) % nb]) continue;
        std::size_t e = k;
        while (present[(e + 1) % nb]) e = (e + 1) % nb;
        PartitionItem item = make(k);
        item.from = static_cast<std::uint32_t>(k);
        item.to = static_cast<std::uint32_t>((e + 1) % nb);
        bool unc = out.sample_uncertain[(k + nb - 1) % nb] || out.sample_uncertain[(e + 1) % nb];
        for (std::size_t x = k;; x = (x + 1) % nb) {
          unc = unc || out.sample_uncertain[x] || out.breakpoints[x].multiple;
          if (x == e) break;
        }
        unc = unc || out.breakpoints[item.to].multiple || out.breakpoints[item.from].multiple;
        item.uncertain = unc;
        out.items.push_back(std::move(item));
      }
    }
  }
  std::stable_sort(out.items.begin(), out.items.end(),
                   [&](const PartitionItem& x, const PartitionItem& y) {
                     const std::string lx = label(x.face.front()), ly = label(y.face.front());
                     if (lx != ly) return lx < ly;
                     const double px = x.full_circle ? -kPi : out.breakpoints[x.from].phi;
                     const double py = y.full_circle ? -kPi : out.breakpoints[y.from].phi;
                     return px < py;
                   });

  for (const Breakpoint& b : out.breakpoints) {
    if (b.multiple) ++out.uncertain_decisions;
    if (b.uncertain) ++out.uncertain_decisions;
  }
  for (bool s : out.sample_uncertain) {
    if (s) ++out.uncertain_decisions;
  }
  out.uncertain = out.uncertain_decisions > 0;
  stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.stats = stats_;
  return out;
}

}  // namespace

const char* to_string(EventKind k) noexcept {
  switch (k) {
    case EventKind::parallel_edges:
      return "parallel_edges";
    case EventKind::concurrent_faces:
      return "concurrent_faces";
    case EventKind::coincident_faces:
      return "coincident_faces";
    case EventKind::endpoint_on_face:
      return "endpoint_on_face";
    case EventKind::half_turn:
      return "half_turn";
  }
  return "unknown";
}

std::vector<std::uint32_t> Partition::critical() const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t k = 0; k < breakpoints.size(); ++k) {
    if (breakpoints[k].critical) out.push_back(k);
  }
  return out;
}

Partition compute_partition(const Task& task) { return Solver(task, Budget{}).run(); }
Partition compute_partition(const Task& task, const Budget& budget) {
  return Solver(task, budget).run();
}

std::string citem_table(const Partition& p) {
  std::ostringstream os;
  os.precision(17);
  os << "face\tedge_from\tedge_to\tphi_from\tphi_to\tfrom_lo\tfrom_hi\tto_lo\tto_hi\tstatus\n";
  const auto labels = [](const std::vector<Contact>& cs) {
    std::string s = "{";
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (i) s += ',';
      s += label(cs[i]);
    }
    s += '}';
    return s;
  };
  for (const PartitionItem& it : p.items) {
    os << labels(it.face) << '\t' << labels(it.edge_from) << '\t' << labels(it.edge_to) << '\t';
    if (it.full_circle) {
      os << "all\tall\t\t\t\t\t";
    } else {
      const Breakpoint& f = p.breakpoints[it.from];
      const Breakpoint& t = p.breakpoints[it.to];
      os << f.phi << '\t' << t.phi << '\t' << f.lo << '\t' << f.hi << '\t' << t.lo << '\t' << t.hi
         << '\t';
    }
    os << (it.uncertain ? "uncertain" : "certified") << '\n';
  }
  return os.str();
}

}  // namespace gur::fast
