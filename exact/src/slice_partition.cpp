// The C-items over all orientations (docs/cell-partition.md §5–§6).
//
// Every C-face line, endpoint and compatibility condition has coefficients
// that are polynomials of degree ≤ 2 in t = tan(φ/2) (after multiplying by
// w = 1 + t² > 0). The events of SPEC §2 are the real roots of polynomials
// built from them:
//   parallel_edges    cross(R̃ d_i, e_j)                      (degree 2)
//   coincident_faces  (α1γ2 − α2γ1)² + (β1γ2 − β2γ1)²          (degree 8, parallel lines)
//   endpoint_on_face  α2 X1 + β2 Y1 + γ2 W1                    (degree 4)
//   concurrent_faces  det[α β γ]₁₂₃                            (degree 6)
// isolated exactly by CGAL's Algebraic_kernel_d_1. A root is kept only if
// every contact involved is a candidate there (decided exactly, per cell of
// the parallel-edge roots) and, by interval arithmetic on a refined isolating
// interval, the event point is not certainly off one of the segments. The
// slice is computed exactly at one rational sample per interval between
// kept roots and at every rational root; the signatures of its pieces give
// the C-items, and the roots where they change are the critical orientations.
// GCC 12 reports a false -Wuse-after-free inside CGAL's reference-counted
// handles (Handle_with_policy.h) once they are inlined here.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif
#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Interval_nt.h>
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic pop
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "gur/exact/slice_partition.hpp"
#include "gur/fast/budget.hpp"
#include "slice_partition_internal.hpp"

namespace gur::exact {

namespace {

using ZZ = CGAL::Gmpz;
using QQ = CGAL::Gmpq;
using AK = CGAL::Algebraic_kernel_d_1<ZZ>;
using IPoly = AK::Polynomial_1;
using Alg = AK::Algebraic_real_1;
using Bound = AK::Bound;
using I = CGAL::Interval_nt<false>;

// ---------------------------------------------------------------------------
// Polynomials in t with rational coefficients, c[i] the coefficient of t^i.

struct QPoly {
  std::vector<QQ> c;
};

QPoly trim(QPoly p) {
  while (!p.c.empty() && p.c.back() == 0) p.c.pop_back();
  return p;
}
bool is_zero(const QPoly& p) {
  return std::all_of(p.c.begin(), p.c.end(), [](const QQ& x) { return x == 0; });
}
QPoly operator+(const QPoly& a, const QPoly& b) {
  QPoly r;
  r.c.resize(std::max(a.c.size(), b.c.size()));
  for (std::size_t i = 0; i < a.c.size(); ++i) r.c[i] += a.c[i];
  for (std::size_t i = 0; i < b.c.size(); ++i) r.c[i] += b.c[i];
  return trim(r);
}
QPoly operator*(const QQ& s, const QPoly& a) {
  QPoly r = a;
  for (QQ& x : r.c) x *= s;
  return trim(r);
}
QPoly operator-(const QPoly& a, const QPoly& b) { return a + QQ(-1) * b; }
QPoly operator*(const QPoly& a, const QPoly& b) {
  if (a.c.empty() || b.c.empty()) return {};
  QPoly r;
  r.c.assign(a.c.size() + b.c.size() - 1, QQ(0));
  for (std::size_t i = 0; i < a.c.size(); ++i) {
    for (std::size_t j = 0; j < b.c.size(); ++j) r.c[i + j] += a.c[i] * b.c[j];
  }
  return trim(r);
}

QQ eval(const QPoly& p, const QQ& t) {
  QQ r = 0;
  for (std::size_t i = p.c.size(); i-- > 0;) r = r * t + p.c[i];
  return r;
}
I eval(const QPoly& p, const I& t) {
  I r = 0;
  for (std::size_t i = p.c.size(); i-- > 0;) r = r * t + I(CGAL::to_interval(p.c[i]));
  return r;
}
/// The coefficient of t^d (the value "at infinity" of a polynomial of nominal degree d).
QQ coeff(const QPoly& p, std::size_t d) { return d < p.c.size() ? p.c[d] : QQ(0); }

ZZ lcm(const ZZ& a, const ZZ& b) {
  ZZ r;
  mpz_lcm(r.mpz(), a.mpz(), b.mpz());
  return r;
}
ZZ gcd(const ZZ& a, const ZZ& b) {
  ZZ r;
  mpz_gcd(r.mpz(), a.mpz(), b.mpz());
  return r;
}

/// The primitive integer polynomial with the same roots.
IPoly to_ipoly(const QPoly& p) {
  ZZ l = 1;
  for (const QQ& x : p.c) l = lcm(l, x.denominator());
  std::vector<ZZ> z;
  ZZ g = 0;
  for (const QQ& x : p.c) {
    z.push_back(x.numerator() * (l / x.denominator()));
    g = gcd(g, z.back());
  }
  if (g != 0 && g != 1) {
    for (ZZ& x : z) x /= g;
  }
  if (z.empty()) z.push_back(ZZ(0));
  return IPoly(z.begin(), z.end());
}

struct V {
  QQ x, y;
};
struct PV {
  QPoly x, y;
};
const QPoly kT{{QQ(0), QQ(1)}};
const QPoly kW{{QQ(1), QQ(0), QQ(1)}};
const QPoly kOneMinusT2{{QQ(1), QQ(0), QQ(-1)}};
const QPoly kTwoT{{QQ(0), QQ(2)}};

/// R̃ v = (1 + t²) R(φ) v.
PV rot(const V& v) { return {v.x * kOneMinusT2 - v.y * kTwoT, v.x * kTwoT + v.y * kOneMinusT2}; }
PV neg(const PV& v) { return {QQ(-1) * v.x, QQ(-1) * v.y}; }
QPoly cross(const PV& a, const V& b) { return b.y * a.x - b.x * a.y; }
QPoly cross(const V& a, const PV& b) { return a.x * b.y - a.y * b.x; }
QPoly dot(const PV& a, const V& b) { return b.x * a.x + b.y * a.y; }
QPoly dot(const V& a, const PV& b) { return a.x * b.x + a.y * b.y; }

// ---------------------------------------------------------------------------
// The potential candidates: every basic contact whose vertex is convex.

struct Pot {
  fast::Contact contact;
  QPoly al, be, ga;          // the C-face line α x + β y + γ = 0, times w
  QPoly x0, y0, x1, y1;      // the segment's ends, times w
  QPoly k1, k2, d1, d2;      // candidate iff k1 ≥ 0, k2 ≥ 0 and (d1 > 0 or d2 > 0)
  bool rotating = false;     // type-A: the line's normal turns with A
  V normal;                  // type-B: B's edge normal (in {W}); type-A: A's edge normal (in {T})
  std::vector<char> compat;  // per cell of the parallel-edge roots
};

struct QPolygon {
  std::vector<V> v;
  std::vector<bool> convex;
  std::size_t size() const { return v.size(); }
  const V& at(std::size_t i) const { return v[i % v.size()]; }
  V edge(std::size_t i) const { return {at(i + 1).x - at(i).x, at(i + 1).y - at(i).y}; }
  V normal(std::size_t i) const {
    const V d = edge(i);
    return {d.y, QQ(-1) * d.x};
  }
};

// The polygon times 2^−shift (exactly): the event polynomials' roots do
// not change when every coordinate is scaled, and with the largest
// coordinate near 1 the interval filters below (CGAL::Interval_nt on
// coefficients of degree up to 3 in the coordinates) stay finite.
QPolygon qpolygon(const fast::Polygon& p, int shift) {
  QPolygon q;
  const QQ scale = shift == 0 ? QQ(1) : QQ(1) / QQ(std::ldexp(1.0, shift));
  for (const fast::Vec2& v : p.vertices) q.v.push_back({QQ(v.x) * scale, QQ(v.y) * scale});
  const std::size_t n = q.size();
  for (std::size_t i = 0; i < n; ++i) {
    const V a = q.edge(i + n - 1), b = q.edge(i);
    q.convex.push_back(a.x * b.y - a.y * b.x >= 0);
  }
  return q;
}

QQ qcross(const V& a, const V& b) { return a.x * b.y - a.y * b.x; }
QQ qdot(const V& a, const V& b) { return a.x * b.x + a.y * b.y; }

std::vector<Pot> potential_candidates(const QPolygon& a, const std::vector<QPolygon>& bs) {
  std::vector<Pot> out;
  const std::size_t na = a.size();
  // Type-A: edge i of A against convex vertex j of B_k.
  for (std::size_t i = 0; i < na; ++i) {
    const V m = a.normal(i);
    const PV rm = rot(m);
    const PV u = neg(rm);
    const PV ra0 = rot(a.at(i)), ra1 = rot(a.at(i + 1));
    for (std::size_t k = 0; k < bs.size(); ++k) {
      const QPolygon& b = bs[k];
      for (std::size_t j = 0; j < b.size(); ++j) {
        if (!b.convex[j]) continue;
        Pot p;
        p.contact = {fast::ContactType::A, static_cast<std::uint32_t>(j),
                     static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(k)};
        const V bj = b.at(j);
        p.al = rm.x;
        p.be = rm.y;
        p.ga = QQ(-1) * (dot(rm, bj) - qdot(m, a.at(i)) * kW);
        p.x0 = bj.x * kW - ra0.x;
        p.y0 = bj.y * kW - ra0.y;
        p.x1 = bj.x * kW - ra1.x;
        p.y1 = bj.y * kW - ra1.y;
        const V n1 = b.normal(j + b.size() - 1), n2 = b.normal(j);
        p.k1 = cross(n1, u);
        p.k2 = cross(u, n2);
        p.d1 = dot(n1, u);
        p.d2 = dot(n2, u);
        p.rotating = true;
        p.normal = m;
        out.push_back(std::move(p));
      }
    }
  }
  // Type-B: convex vertex i of A against edge j of B_k.
  for (std::size_t i = 0; i < na; ++i) {
    if (!a.convex[i]) continue;
    const PV m1 = rot(a.normal(i + na - 1)), m2 = rot(a.normal(i));
    const PV ra = rot(a.at(i));
    for (std::size_t k = 0; k < bs.size(); ++k) {
      const QPolygon& b = bs[k];
      for (std::size_t j = 0; j < b.size(); ++j) {
        Pot p;
        p.contact = {fast::ContactType::B, static_cast<std::uint32_t>(i),
                     static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(k)};
        const V n = b.normal(j);
        const V u{QQ(-1) * n.x, QQ(-1) * n.y};
        const V b0 = b.at(j), b1 = b.at(j + 1);
        p.al = n.x * kW;
        p.be = n.y * kW;
        p.ga = dot(n, ra) - qdot(n, b0) * kW;
        p.x0 = b0.x * kW - ra.x;
        p.y0 = b0.y * kW - ra.y;
        p.x1 = b1.x * kW - ra.x;
        p.y1 = b1.y * kW - ra.y;
        p.k1 = cross(m1, u);
        p.k2 = cross(u, m2);
        p.d1 = dot(m1, u);
        p.d2 = dot(m2, u);
        p.rotating = false;
        p.normal = n;
        out.push_back(std::move(p));
      }
    }
  }
  return out;
}

bool identically_parallel(const Pot& a, const Pot& b) {
  return a.rotating == b.rotating && qcross(a.normal, b.normal) == 0;
}

// ---------------------------------------------------------------------------
// Exact helpers on algebraic numbers.

const AK& ak() {
  static const AK k;
  return k;
}

bool less(const Alg& a, const Alg& b) { return ak().compare_1_object()(a, b) == CGAL::SMALLER; }
bool equal(const Alg& a, const Alg& b) { return ak().compare_1_object()(a, b) == CGAL::EQUAL; }

std::pair<Bound, Bound> approx(const Alg& r, int bits) {
  return ak().approximate_absolute_1_object()(r, bits);
}

QQ floor_q(const QQ& q) {
  ZZ f;
  mpz_fdiv_q(f.mpz(), q.numerator().mpz(), q.denominator().mpz());
  return QQ(f);
}
QQ ceil_q(const QQ& q) {
  ZZ f;
  mpz_cdiv_q(f.mpz(), q.numerator().mpz(), q.denominator().mpz());
  return QQ(f);
}

// The rational of smallest denominator in [lo, hi], 0 ≤ lo ≤ hi.
QQ simplest_in(const QQ& lo, const QQ& hi) {
  const QQ fl = floor_q(lo);
  if (fl == lo) return lo;
  if (fl + 1 <= hi) return fl + 1;
  return fl + QQ(1) / simplest_in(QQ(1) / (hi - fl), QQ(1) / (lo - fl));
}
QQ simplest(const QQ& lo, const QQ& hi) {
  if (lo <= 0 && hi >= 0) return QQ(0);
  if (hi < 0) return -simplest_in(-hi, -lo);
  return simplest_in(lo, hi);
}

// Whether the algebraic number r is rational, and which: the simplest
// rational of an isolating interval narrower than 1/lc² is the only candidate
// (rational root theorem), then checked exactly.
bool rational_value(const Alg& r, QQ& out) {
  if (r.is_rational()) {
    out = r.rational();
    return true;
  }
  const IPoly& p = r.polynomial();
  const ZZ lc = CGAL::abs(p.lcoeff());
  const int bits = static_cast<int>(mpz_sizeinbase(lc.mpz(), 2));
  const auto [lo, hi] = approx(r, 2 * bits + 4);
  const QQ s = simplest(lo, hi);
  QQ v = 0;
  for (int i = p.degree(); i >= 0; --i) v = v * s + QQ(p[i]);
  if (v != 0) return false;
  out = s;
  return true;
}

Rational to_rational(const QQ& q) {
  std::ostringstream os;
  os << q.numerator() << "/" << q.denominator();
  return parse_rational(os.str());
}

I interval_of(const Alg& r) {
  const auto [lo, hi] = approx(r, 52);
  return I(CGAL::to_interval(lo).first, CGAL::to_interval(hi).second);
}

// A rational strictly between a < b (algebraic), of small denominator.
QQ rational_between(const Alg& a, const Alg& b) {
  for (int bits = 4;; bits *= 2) {
    const QQ hi_a = approx(a, bits).second;
    const QQ lo_b = approx(b, bits).first;
    if (hi_a < lo_b) {
      const QQ d = (lo_b - hi_a) / 4;
      return simplest(hi_a + d, lo_b - d);
    }
    if (bits > 1 << 20) throw std::logic_error("rational_between: roots not separated");
  }
}

// ---------------------------------------------------------------------------
// Interval evaluation of a candidate at t ∈ T: its segment, and the
// parameter of a point along it.

struct ISeg {
  I x0, y0, x1, y1;
};
ISeg iseg(const Pot& p, const I& t) {
  const I w = eval(kW, t);
  return {eval(p.x0, t) / w, eval(p.y0, t) / w, eval(p.x1, t) / w, eval(p.y1, t) / w};
}
// Certainly outside the closed segment's parameter range [0, 1]?
bool certainly_off(const ISeg& s, const I& x, const I& y) {
  const I dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  const I num = (x - s.x0) * dx + (y - s.y0) * dy;
  const I den = dx * dx + dy * dy;
  if (den.inf() <= 0) return false;
  const I par = num / den;
  return par.sup() < 0 || par.inf() > 1;
}

// ---------------------------------------------------------------------------

struct Root {
  Alg r;
  EventKind kind;
};

AlgebraicT algebraic(const Alg& r) {
  AlgebraicT a;
  QQ q;
  if (rational_value(r, q)) {
    a.rational = true;
    a.value = to_rational(q);
    a.lo = a.hi = a.value;
    a.t = CGAL::to_double(q);
  } else {
    const auto [lo, hi] = approx(r, 30);
    a.lo = to_rational(lo);
    a.hi = to_rational(hi);
    a.t = CGAL::to_double((lo + hi) / 2);
  }
  const IPoly& p = r.polynomial();
  for (int i = 0; i <= p.degree(); ++i) {
    std::ostringstream os;
    os << p[i];
    a.polynomial.push_back(os.str());
  }
  a.phi = 2.0 * std::atan(a.t);
  return a;
}

AlgebraicT infinity_t() {
  AlgebraicT a;
  a.infinite = true;
  a.t = std::numeric_limits<double>::infinity();
  a.phi = std::numbers::pi;
  return a;
}

// ---------------------------------------------------------------------------
// The stages of compute_partition.

using partition_detail::Breakpoints;
using partition_detail::Progress;
using partition_detail::Station;

// Like the exact slice (slice_kernel.hpp: scale_shift), and for tiny tasks
// too (where the filters underflow and keep roots they could drop): 0 for a
// largest magnitude in [2^−64, 2^64), else its exponent.
int scale_shift(const fast::Task& task) {
  double m = 0.0;
  for (const fast::Vec2& v : task.moving.vertices)
    m = std::max({m, std::fabs(v.x), std::fabs(v.y)});
  for (const fast::Polygon& b : task.statics) {
    for (const fast::Vec2& v : b.vertices) m = std::max({m, std::fabs(v.x), std::fabs(v.y)});
  }
  return m >= 0x1p64 || (m > 0 && m < 0x1p-64) ? std::ilogb(m) : 0;
}

/// The real roots of event polynomials, each solve counted and checked
/// against the budget (the zero and the constant polynomials have none).
struct EventSolver {
  Progress& progress;
  PartitionStats& stats;

  void operator()(const QPoly& p, std::vector<Alg>& rs) const {
    rs.clear();
    if (is_zero(p) || p.c.size() < 2) return;
    progress.check();
    ++stats.event_polynomials;
    std::vector<std::pair<Alg, int>> sol;
    ak().solve_1_object()(to_ipoly(p), std::back_inserter(sol));
    for (auto& s : sol) rs.push_back(s.first);
  }
};

/// The cells of the parallel-edge roots, on which the candidate sets are
/// constant: 0 = t = ∞; for q roots e_0 < … < e_{q−1}: 1 = (−∞, e_0),
/// 2 + 2i = e_i, 3 + 2i = (e_i, e_{i+1}) with e_q = +∞.
struct Cells {
  std::vector<Alg> at;          ///< sorted distinct parallel-edge roots
  std::vector<QQ> open_sample;  ///< a rational in each open cell (odd index)

  std::size_t size() const { return 2 * at.size() + 2; }
  std::size_t cell_of(const Alg& r) const {
    const auto it = std::lower_bound(at.begin(), at.end(), r, less);
    const std::size_t i = static_cast<std::size_t>(it - at.begin());
    if (it != at.end() && equal(*it, r)) return 2 + 2 * i;
    return 1 + 2 * i;
  }
  /// The sign of p throughout cell c.
  int sign_in(const QPoly& p, std::size_t c) const {
    if (c == 0) return CGAL::sign(coeff(p, 2));
    if (c % 2 == 1) return CGAL::sign(eval(p, open_sample[c]));
    if (is_zero(p)) return 0;
    return ak().sign_at_1_object()(to_ipoly(p), at[(c - 2) / 2]);
  }
};

/// The parallel-edge roots ("parallel-edge events" stage), each also an
/// event root, and the cells between them.
Cells parallel_edge_cells(const QPolygon& a, const std::vector<QPolygon>& bs,
                          const EventSolver& solve, std::vector<Root>& roots) {
  Cells cells;
  std::vector<Alg> rs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const PV rd = rot(a.edge(i));
    for (const QPolygon& b : bs) {
      for (std::size_t j = 0; j < b.size(); ++j) {
        solve(cross(rd, b.edge(j)), rs);
        cells.at.insert(cells.at.end(), rs.begin(), rs.end());
      }
    }
  }
  std::sort(cells.at.begin(), cells.at.end(), less);
  cells.at.erase(std::unique(cells.at.begin(), cells.at.end(), equal), cells.at.end());
  for (const Alg& r : cells.at) roots.push_back({r, EventKind::parallel_edges});
  const std::size_t ncells = cells.size();
  cells.open_sample.resize(ncells);
  for (std::size_t c = 1; c < ncells; c += 2) {
    const std::size_t i = (c - 1) / 2;  // the open cell before e_i
    if (cells.at.empty()) {
      cells.open_sample[c] = 0;
    } else if (i == 0) {
      cells.open_sample[c] = floor_q(cells.at.front().low()) - 1;
    } else if (i == cells.at.size()) {
      cells.open_sample[c] = ceil_q(cells.at.back().high()) + 1;
    } else {
      cells.open_sample[c] = rational_between(cells.at[i - 1], cells.at[i]);
    }
  }
  return cells;
}

/// Each potential candidate's compatibility per cell; those compatible
/// nowhere are dropped.
void keep_candidates(std::vector<Pot>& pots, const Cells& cells) {
  const std::size_t ncells = cells.size();
  for (Pot& p : pots) {
    p.compat.resize(ncells);
    for (std::size_t c = 0; c < ncells; ++c) {
      p.compat[c] = cells.sign_in(p.k1, c) >= 0 && cells.sign_in(p.k2, c) >= 0 &&
                    (cells.sign_in(p.d1, c) > 0 || cells.sign_in(p.d2, c) > 0);
    }
  }
  pots.erase(std::remove_if(pots.begin(), pots.end(),
                            [](const Pot& p) {
                              return std::none_of(p.compat.begin(), p.compat.end(),
                                                  [](char c) { return c != 0; });
                            }),
             pots.end());
}

/// The candidates are all compatible in some cell.
bool share(std::initializer_list<const Pot*> ps, std::size_t ncells) {
  for (std::size_t c = 0; c < ncells; ++c) {
    if (std::all_of(ps.begin(), ps.end(), [&](const Pot* p) { return p->compat[c] != 0; })) {
      return true;
    }
  }
  return false;
}
/// The candidates are all compatible at the root r.
bool all_compatible_at(const Cells& cells, const Alg& r, std::initializer_list<const Pot*> ps) {
  const std::size_t c = cells.cell_of(r);
  return std::all_of(ps.begin(), ps.end(), [&](const Pot* p) { return p->compat[c] != 0; });
}

/// The events of two candidates ("pair events" stage): their lines
/// coinciding (identically parallel ones), and an end of one segment on the
/// other's line.
void pair_events(const std::vector<Pot>& pots, const Cells& cells, const EventSolver& solve,
                 Progress& progress, std::vector<Root>& roots) {
  const std::size_t ncells = cells.size();
  std::vector<Alg> rs;
  progress.begin("pair events (candidate contacts)", pots.size());
  for (std::size_t i = 0; i < pots.size(); ++i, progress.step()) {
    for (std::size_t j = i + 1; j < pots.size(); ++j) {
      const Pot& p = pots[i];
      const Pot& q = pots[j];
      if (!share({&p, &q}, ncells)) continue;
      if (identically_parallel(p, q)) {
        const QPoly m1 = p.al * q.ga - q.al * p.ga;
        const QPoly m2 = p.be * q.ga - q.be * p.ga;
        solve(m1 * m1 + m2 * m2, rs);
        for (const Alg& r : rs) {
          if (!all_compatible_at(cells, r, {&p, &q})) continue;
          const I t = interval_of(r);
          const ISeg sp = iseg(p, t), sq = iseg(q, t);
          const bool before = certainly_off(sp, sq.x0, sq.y0) && certainly_off(sp, sq.x1, sq.y1) &&
                              certainly_off(sq, sp.x0, sp.y0) && certainly_off(sq, sp.x1, sp.y1);
          if (!before) roots.push_back({r, EventKind::coincident_faces});
        }
      }
      // An end of one segment on the other's line.
      for (int dir = 0; dir < 2; ++dir) {
        const Pot& s = dir == 0 ? p : q;  // the segment whose end moves
        const Pot& l = dir == 0 ? q : p;  // the line
        for (int end = 0; end < 2; ++end) {
          const QPoly& x = end == 0 ? s.x0 : s.x1;
          const QPoly& y = end == 0 ? s.y0 : s.y1;
          solve(l.al * x + l.be * y + l.ga * kW, rs);
          for (const Alg& r : rs) {
            if (!all_compatible_at(cells, r, {&p, &q})) continue;
            const I t = interval_of(r);
            const I w = eval(kW, t);
            if (certainly_off(iseg(l, t), eval(x, t) / w, eval(y, t) / w)) continue;
            roots.push_back({r, EventKind::endpoint_on_face});
          }
        }
      }
    }
  }
}

/// The events of three candidates ("triple events" stage): their lines
/// through one point, kept unless the point is certainly off a segment.
void triple_events(const std::vector<Pot>& pots, const Cells& cells, const EventSolver& solve,
                   Progress& progress, std::vector<Root>& roots) {
  const std::size_t ncells = cells.size();
  std::vector<Alg> rs;
  progress.begin("triple events (candidate contacts)", pots.size());
  for (std::size_t i = 0; i < pots.size(); ++i, progress.step()) {
    for (std::size_t j = i + 1; j < pots.size(); ++j) {
      if (!share({&pots[i], &pots[j]}, ncells) || identically_parallel(pots[i], pots[j])) continue;
      for (std::size_t k = j + 1; k < pots.size(); ++k) {
        const Pot& p = pots[i];
        const Pot& q = pots[j];
        const Pot& r3 = pots[k];
        if (!share({&p, &q, &r3}, ncells) || identically_parallel(p, r3) ||
            identically_parallel(q, r3)) {
          continue;
        }
        const QPoly det = p.al * (q.be * r3.ga - r3.be * q.ga) -
                          p.be * (q.al * r3.ga - r3.al * q.ga) +
                          p.ga * (q.al * r3.be - r3.al * q.be);
        solve(det, rs);
        for (const Alg& r : rs) {
          if (!all_compatible_at(cells, r, {&p, &q, &r3})) continue;
          const I t = interval_of(r);
          const I al1 = eval(p.al, t), be1 = eval(p.be, t), ga1 = eval(p.ga, t);
          const I al2 = eval(q.al, t), be2 = eval(q.be, t), ga2 = eval(q.ga, t);
          const I d = al1 * be2 - al2 * be1;
          if (d.inf() <= 0 && d.sup() >= 0) {
            roots.push_back({r, EventKind::concurrent_faces});
            continue;
          }
          const I x = (be1 * ga2 - be2 * ga1) / d;
          const I y = (ga1 * al2 - ga2 * al1) / d;
          if (certainly_off(iseg(p, t), x, y) || certainly_off(iseg(q, t), x, y) ||
              certainly_off(iseg(r3, t), x, y)) {
            continue;
          }
          roots.push_back({r, EventKind::concurrent_faces});
        }
      }
    }
  }
}

/// The breakpoints ("sorting candidate roots" stage): t = ∞, then the
/// distinct roots, each with the events that have it; the stations between
/// them, sliced at every interval's rational sample and at every rational
/// breakpoint.
Breakpoints breakpoints(std::vector<Root>& roots, Progress& progress, PartitionStats& stats) {
  progress.begin("sorting candidate roots", roots.size());
  std::sort(roots.begin(), roots.end(),
            [](const Root& x, const Root& y) { return less(x.r, y.r); });
  std::vector<Alg> bps;
  Breakpoints bp;
  for (const Root& r : roots) {
    if (bps.empty() || !equal(bps.back(), r.r)) {
      bps.push_back(r.r);
      bp.kinds.emplace_back();
    }
    bp.kinds.back().push_back(r.kind);
  }
  for (auto& k : bp.kinds) {
    std::sort(k.begin(), k.end());
    k.erase(std::unique(k.begin(), k.end()), k.end());
  }
  stats.candidate_roots = bps.size();
  const std::size_t nb = bps.size() + 1;  // breakpoints: ∞ then the roots

  // Stations: breakpoint j at 2j, the interval after it at 2j + 1.
  std::vector<Station>& st = bp.stations;
  st.resize(2 * nb);
  bp.t.resize(nb);
  bp.t[0] = infinity_t();
  for (std::size_t j = 1; j < nb; ++j) bp.t[j] = algebraic(bps[j - 1]);
  for (std::size_t j = 0; j < nb; ++j) {
    st[2 * j].breakpoint = true;
    if (j == 0) {
      st[0].sliced = true;
      st[0].t = HalfAngle::at_infinity();
    } else if (bp.t[j].rational) {
      st[2 * j].sliced = true;
      st[2 * j].t = HalfAngle::of(bp.t[j].value);
    }
    QQ sample;
    if (nb == 1) {
      sample = 0;
    } else if (j == 0) {
      sample = floor_q(bps.front().low()) - 1;
    } else if (j == nb - 1) {
      sample = ceil_q(bps.back().high()) + 1;
    } else {
      sample = rational_between(bps[j - 1], bps[j]);
    }
    st[2 * j + 1].sliced = true;
    st[2 * j + 1].t = HalfAngle::of(to_rational(sample));
  }
  return bp;
}

}  // namespace

Partition compute_partition(const fast::Task& task) { return compute_partition(task, {}); }

Partition compute_partition(const fast::Task& task, const fast::Budget& budget) {
  const auto start = std::chrono::steady_clock::now();
  const fast::BudgetGuard guard(budget);
  Progress progress{guard, "parallel-edge events"};
  Partition out;
  // Validates the task (throws) and gives the structure at t = ∞.
  const Slice at_infinity = compute_slice(task, HalfAngle::at_infinity());

  const int shift = scale_shift(task);
  const QPolygon a = qpolygon(task.moving, shift);
  std::vector<QPolygon> bs;
  for (const fast::Polygon& b : task.statics) bs.push_back(qpolygon(b, shift));
  std::vector<Pot> pots = potential_candidates(a, bs);

  const EventSolver solve{progress, out.stats};
  std::vector<Root> roots;
  const Cells cells = parallel_edge_cells(a, bs, solve, roots);
  keep_candidates(pots, cells);
  out.stats.potential_candidates = pots.size();
  pair_events(pots, cells, solve, progress, roots);
  triple_events(pots, cells, solve, progress, roots);

  Breakpoints bp = breakpoints(roots, progress, out.stats);
  partition_detail::partition_items(task, at_infinity, bp, progress, out);
  out.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace gur::exact
