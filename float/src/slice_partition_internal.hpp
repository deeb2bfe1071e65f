// The float C-item list's solver (float/src/slice_partition*.cpp): the
// chart and sector geometry, the C-face lines of the potential candidates as
// polynomials, the roots of the event polynomials, and the Solver whose
// stages (docs/cell-partition.md §10) the slice_partition_*.cpp files hold:
//   slice_partition_candidates.cpp  the potential candidates, the candidacy
//                                   cells and where each pair can meet;
//   slice_partition_events.cpp      the event polynomials and their roots;
//   slice_partition_breakpoints.cpp the breakpoints (merged root enclosures);
//   slice_partition_items.cpp       one slice per interval, the critical
//                                   breakpoints and the C-items;
//   slice_partition.cpp             the stages in order, and the public API.
//
// Orientations are handled on the unrolled angle θ ∈ [−π/2, 3π/2): chart 1,
// t = tan(φ/2) ∈ [−1, 1], covers θ = φ ∈ [−π/2, π/2]; chart 2,
// x = 1/t = tan((π − θ)/2) ∈ [−1, 1], covers θ ∈ [π/2, 3π/2] (θ = π at
// x = 0). A polynomial P(t) of nominal degree d is x^d·P(1/x) on chart 2.
// The two charts overlap by a sliver around θ = ±π/2 (chart 1 reaches
// |t| ≤ 1 + 2⁻¹⁹, chart 2 |x| ≤ 1 − 2⁻²⁰) so that no root falls between them.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gur/fast/bounds.hpp"
#include "gur/fast/budget.hpp"
#include "gur/fast/slice_partition.hpp"
#include "slice_poly.hpp"

namespace gur::fast::partition_detail {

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
inline double down(double v) {
  return v - (std::fabs(v) * (2.0 * kLibmRelative + 8.0 * u) + 0x1p-1000);
}
inline double up(double v) {
  return v + (std::fabs(v) * (2.0 * kLibmRelative + 8.0 * u) + 0x1p-1000);
}

// θ of a chart coordinate, rounded outward.
inline double theta_lo(int chart, double x_lo, double x_hi) {
  return chart == 0 ? down(2.0 * std::atan(x_lo)) : down(kPiLo - up(2.0 * std::atan(x_hi)));
}
inline double theta_hi(int chart, double x_lo, double x_hi) {
  return chart == 0 ? up(2.0 * std::atan(x_hi)) : up(kPiHi - down(2.0 * std::atan(x_lo)));
}
// An enclosure moved by k turns: 2π is not a double and the sum rounds, so
// each end moves outward by 2⁻⁴⁸ (> 2 ulps at |θ| < 8 plus the error of
// the double 2π times |k| ≤ 2).
constexpr double kTurnSlack = 0x1p-48;
inline double turn_lo(double v, int k) { return v + k * (2 * kPi) - kTurnSlack; }
inline double turn_hi(double v, int k) { return v + k * (2 * kPi) + kTurnSlack; }

// ---------------------------------------------------------------------------
// Interval arithmetic with outward rounding (for the filters): mr::Interval
// of gur/fast/midrad.hpp.

using Iv = mr::Interval;
inline Iv iv_of(const BPoly& p, double lo, double hi) {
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

// θ of an axis angle (the double nearest to it).
inline double theta_of_axis(AxisAngle a) {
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

// One of the kSectors chart ranges the roots are isolated on.
struct Sector {
  int chart = 0;
  double x_lo = 0.0, x_hi = 0.0;
  double lo = 0.0, hi = 0.0;  // θ range, outward
};

// Circular overlap of θ ranges.
inline bool overlaps(double a_lo, double a_hi, double b_lo, double b_hi) {
  for (const double shift : {0.0, 2 * kPi, -2 * kPi}) {
    if (a_lo <= b_hi + shift + 1e-15 && b_lo + shift <= a_hi + 1e-15) return true;
  }
  return false;
}

// ---------------------------------------------------------------------------
// What the stages hand on.

// Where each pair of candidates can meet (indices i, j into `pots`; the
// matrices are symmetric, row-major np × np).
struct Pairs {
  std::vector<std::size_t> pots;  // the contacts that are candidates somewhere
  std::size_t np = 0;             // pots.size()
  std::vector<Mask> meet_mask;    // sectors where both are candidates and may meet
  std::vector<char> parallel;     // lines identically parallel (or not proved otherwise)
  std::vector<char> shared;       // a segment end in common
};

// An end event: a vertex–vertex point on a line, for every candidate
// segment ending at that point.
struct EndpointEvent {
  std::vector<std::size_t> segments;  // candidates ending at the point
  std::vector<int> ends;
  int end = 0;
  Mask mask = 0;
};
// Keyed by (vertex–vertex point, line).
using EndpointEvents =
    std::map<std::pair<std::array<std::uint32_t, 3>, std::size_t>, EndpointEvent>;

// A breakpoint's roots: indices into the sorted roots, their θ enclosure.
struct Cluster {
  double lo, hi;
  std::vector<std::size_t> members;
};

// A C-face between two C-edges, as a slice shows it.
struct SigInfo {
  std::vector<Contact> face, from, to;
};
// The slices of the intervals: per interval, how many pieces of each
// signature; and each signature's contacts.
struct Samples {
  std::vector<std::map<std::string, int>> counts;
  std::map<std::string, SigInfo> info;
};

// The task scaled so that its bounds hold (slice_partition.cpp).
Task normalized(const Task& task);
// The sectors of both charts, in order (slice_partition.cpp).
std::vector<Sector> make_sectors();

// Breakpoint angles normalized to φ ∈ (−π, π] (slice_partition_breakpoints.cpp).
void normalize_angles(Partition& out);
// The C-items of the interval slices, sorted (slice_partition_items.cpp).
void c_items(const Samples& samples, Partition& out);
// The uncertain decisions of the partition (slice_partition_items.cpp).
void count_uncertain(Partition& out);

// ---------------------------------------------------------------------------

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
  StageProgress progress_{guard_, "parallel-edge events"};
  void stage(const char* name, std::size_t total) { progress_.begin(name, total); }
  void step() { progress_.step(); }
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

  // Roots of the event polynomials (slice_partition_events.cpp).
  template <class ExactFn>
  void solve(const BPoly& p, ExactFn exact_fn, Mask mask, const EventId& id,
             std::vector<Root>& out);
  void axis_roots(const std::vector<std::pair<int, int>>& exact_roots, int chart, Mask mask,
                  const EventId& id, std::vector<Root>& out) const;
  XPoly exact_poly(const EventId& id);
  bool same_root(const Root& x, const Root& y);
  void isolate_chart(const BPoly& p, int chart, Mask mask, std::vector<RootRegion>& out) const;

  // Candidates (slice_partition_candidates.cpp).
  void potential_candidates();
  void candidacy_cells(const std::vector<Root>& par);
  void cell_candidacy(const std::vector<Root>& par);
  std::vector<std::size_t> candidates();
  Pairs meeting_pairs(std::vector<std::size_t> pots) const;

  // Events (slice_partition_events.cpp).
  std::vector<Root> parallel_edge_roots();
  EndpointEvents pair_events(const Pairs& pairs);
  void coincident_roots(std::size_t pi, std::size_t qi, Mask m);
  void collect_endpoint_events(std::size_t pi, std::size_t qi, Mask m,
                               EndpointEvents& events) const;
  void endpoint_events(const EndpointEvents& events);
  void triple_events(const Pairs& pairs);
  void half_turn();
  bool compat_at(std::size_t pot, const Root& r) const;
  Iv seg_param(std::size_t pot, const Root& r, Iv x, Iv y) const;
  bool certainly_off(std::size_t pot, const Root& r, Iv x, Iv y) const;
  Iv eval_iv(const BPoly& p1, const BPoly& p2, const Root& r) const {
    return r.chart == 0 ? iv_of(p1, r.x_lo, r.x_hi) : iv_of(p2, r.x_lo, r.x_hi);
  }

  // Breakpoints (slice_partition_breakpoints.cpp).
  std::vector<Cluster> root_clusters();
  void breakpoints(const std::vector<Cluster>& cl, Partition& out);

  // Slices and critical breakpoints (slice_partition_items.cpp).
  Samples interval_slices(const std::vector<Cluster>& cl, Partition& out);
  void critical_breakpoints(const Samples& samples, Partition& out);
};

}  // namespace gur::fast::partition_detail
