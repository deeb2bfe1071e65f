// Polynomials in one variable for the float C-item list
// (float/src/slice_partition.cpp): coefficients with a priori error bounds
// (gur::fast::mr, mid-rad) or exact (floating-point expansions), the
// enclosure of a polynomial over an interval, and the isolation of its real
// roots on an interval with certified or uncertain status.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "gur/fast/detail/expansion.hpp"
#include "gur/fast/midrad.hpp"
#include "slice_internal.hpp"

namespace gur::fast::slice_detail {

/// Coefficients of degree ≤ 8 (the largest event polynomial has degree 6).
inline constexpr int kMaxCoeffs = 9;

/// The number ring of the float tier: a double with a bound on its distance
/// from the real value of the same formula on the same inputs.
struct BRing {
  using T = Bounded;
  static T zero() { return {0.0, 0.0}; }
  static T of(double v) { return {v, 0.0}; }
  static T add(const T& a, const T& b) { return mr::add(a, b); }
  static T sub(const T& a, const T& b) { return mr::sub(a, b); }
  static T mul(const T& a, const T& b) { return mr::mul(a, b); }
  static T neg(const T& a) { return mr::neg(a); }
  // Multiplication by ±1, ±2 is exact.
  static T times(const T& a, int k) { return {a.value * k, a.err * std::abs(k)}; }
};

/// The exact tier's number: a floating-point expansion (gur/fast/detail/
/// expansion.hpp), used only where a float decision is within its bound of a
/// tie (whether an event polynomial is identically zero, whether it vanishes
/// exactly at t ∈ {0, ±1} or at t = ∞). An inexact one is never trusted.
using Expansion = eft::Expansion;

/// The exact tier's ring.
struct XRing {
  using T = Expansion;
  static T zero() { return Expansion(); }
  static T of(double v) { return Expansion(v); }
  static T add(const T& a, const T& b) { return a + b; }
  static T sub(const T& a, const T& b) { return a - b; }
  static T mul(const T& a, const T& b) { return a * b; }
  static T neg(const T& a) { return -a; }
  static T times(const T& a, int k) {
    T r = a;
    for (double& x : r.c) x *= k;  // exact: k ∈ {±1, ±2}
    if (k == 0) r.c.clear();
    return r;
  }
};

/// c[0] + c[1] x + … + c[n−1] x^(n−1); n is the nominal degree plus one
/// (kept when leading coefficients vanish, for the reversal of chart 2).
template <class R>
struct Poly {
  std::array<typename R::T, kMaxCoeffs> c{};
  int n = 0;
};

template <class R>
Poly<R> poly(std::initializer_list<typename R::T> cs) {
  Poly<R> p;
  for (const auto& x : cs) p.c[static_cast<std::size_t>(p.n++)] = x;
  return p;
}

template <class R>
Poly<R> operator+(const Poly<R>& a, const Poly<R>& b) {
  Poly<R> r;
  r.n = std::max(a.n, b.n);
  for (int i = 0; i < r.n; ++i) {
    const auto& x = i < a.n ? a.c[i] : R::zero();
    const auto& y = i < b.n ? b.c[i] : R::zero();
    r.c[i] = R::add(x, y);
  }
  return r;
}
template <class R>
Poly<R> operator-(const Poly<R>& a, const Poly<R>& b) {
  Poly<R> r;
  r.n = std::max(a.n, b.n);
  for (int i = 0; i < r.n; ++i) {
    const auto& x = i < a.n ? a.c[i] : R::zero();
    const auto& y = i < b.n ? b.c[i] : R::zero();
    r.c[i] = R::sub(x, y);
  }
  return r;
}
template <class R>
Poly<R> operator*(const Poly<R>& a, const Poly<R>& b) {
  Poly<R> r;
  if (a.n == 0 || b.n == 0) return r;
  r.n = a.n + b.n - 1;
  for (int i = 0; i < r.n; ++i) r.c[i] = R::zero();
  for (int i = 0; i < a.n; ++i) {
    for (int j = 0; j < b.n; ++j) r.c[i + j] = R::add(r.c[i + j], R::mul(a.c[i], b.c[j]));
  }
  return r;
}
/// s · a for a constant s.
template <class R>
Poly<R> scale(const typename R::T& s, const Poly<R>& a) {
  Poly<R> r = a;
  for (int i = 0; i < r.n; ++i) r.c[i] = R::mul(s, a.c[i]);
  return r;
}
template <class R>
Poly<R> neg(const Poly<R>& a) {
  Poly<R> r = a;
  for (int i = 0; i < r.n; ++i) r.c[i] = R::neg(a.c[i]);
  return r;
}

/// x^(n−1) p(1/x): the polynomial of chart 2 (x = 1/t), nominal degree kept.
template <class R>
Poly<R> reversed(const Poly<R>& p) {
  Poly<R> r = p;
  for (int i = 0; i < p.n; ++i) r.c[i] = p.c[p.n - 1 - i];
  return r;
}

// ---------------------------------------------------------------------------
// The float tier on Poly<BRing>.

using BPoly = Poly<BRing>;
using XPoly = Poly<XRing>;

/// p(x) with its bound, for an exact double x (Horner with mid-rad rules).
inline Bounded eval(const BPoly& p, double x) {
  if (p.n == 0) return {0.0, 0.0};
  Bounded v = p.c[p.n - 1];
  for (int i = p.n - 2; i >= 0; --i) v = mr::add(mr::mul(v, mr::exact(x)), p.c[i]);
  return v;
}

/// The coefficients of q(y) = p(m + y) (Taylor shift by repeated synthetic
/// division), each with its bound.
inline BPoly taylor_shift(const BPoly& p, double m) {
  BPoly q = p;
  const Bounded bm = mr::exact(m);
  for (int i = 0; i < q.n - 1; ++i) {
    for (int j = q.n - 2; j >= i; --j) q.c[j] = mr::add(q.c[j], mr::mul(bm, q.c[j + 1]));
  }
  return q;
}

/// Σ_{k ≥ from} w_k·(|q_k| + err_k)·r^(k−from+1), w_k = k when `weighted`
/// (else 1), rounded up. With from = 1 it bounds |q(y) − q_0| for |y| ≤ r;
/// with from = 2, weighted, it bounds |q'(y) − q_1|.
inline double tail(const BPoly& q, int from, double r, bool weighted) {
  double s = 0.0, rk = r;
  for (int k = from; k < q.n; ++k) {
    const double w = weighted ? static_cast<double>(k) : 1.0;
    s += w * (std::fabs(q.c[k].value) + q.c[k].err) * rk;
    rk *= r;
  }
  // At most 8 terms and 8 products, each rounded: far below 2⁻⁴⁰.
  return s * kSafety * (1.0 + 32.0 * u);
}

inline double half_width_up(double a, double b, double m) {
  return std::max(m - a, b - m) * (1.0 + 4.0 * u);
}

/// What the centered form at the midpoint says about p on [a, b]: whether
/// p certainly has no root there, whether p' certainly does not vanish
/// there, and whether p's value at the midpoint is within its bound of 0.
struct Analysis {
  bool excluded = false;
  bool monotone = false;
  bool flat = false;
  double lo = 0.0, hi = 0.0;  ///< the enclosure of p over [a, b]
};
inline Analysis analyze(const BPoly& p, double a, double b) {
  Analysis an;
  const double m = 0.5 * (a + b);
  const double r = half_width_up(a, b, m);
  const BPoly q = taylor_shift(p, m);
  const double v = q.n > 0 ? q.c[0].value : 0.0;
  const double e0 = q.n > 0 ? q.c[0].err : 0.0;
  const double slack = (e0 + tail(q, 1, r, false)) * kSafety;
  an.lo = v - slack;
  an.hi = v + slack;
  an.excluded = an.lo > 0.0 || an.hi < 0.0;
  an.flat = std::fabs(v) <= e0;
  if (q.n >= 2)
    an.monotone = std::fabs(q.c[1].value) > (q.c[1].err + tail(q, 2, r, true)) * kSafety;
  return an;
}

/// An enclosure [lo, hi] of p over [a, b].
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool contains_zero() const { return lo <= 0.0 && hi >= 0.0; }
};
inline Range enclose(const BPoly& p, double a, double b) {
  const Analysis an = analyze(p, a, b);
  return {an.lo, an.hi};
}
inline bool monotone(const BPoly& p, double a, double b) { return analyze(p, a, b).monotone; }

/// Whether every coefficient is within its bound of zero (the polynomial
/// may be identically zero).
inline bool maybe_zero(const BPoly& p) {
  for (int i = 0; i < p.n; ++i) {
    if (std::fabs(p.c[i].value) > p.c[i].err) return false;
  }
  return true;
}

/// A root region of p on the isolation domain: `simple` when p has exactly
/// one root there and it is simple (certified sign change and p' ≠ 0), or at
/// most one (p' ≠ 0 and an end value within its bound of zero); otherwise
/// uncertain (a possible multiple root, or roots closer than the bounds
/// resolve).
struct RootRegion {
  double lo = 0.0;
  double hi = 0.0;
  bool simple = false;
};

/// The sign of p(x) when certain (±1), 0 when within its bound.
inline int certain_sign(const BPoly& p, double x) {
  const Bounded v = eval(p, x);
  if (v.value > v.err) return 1;
  if (v.value < -v.err) return -1;
  return 0;
}

/// Isolates the real roots of p on [a, b] (subdivision with centered-form
/// exclusion, monotonicity by the derivative's enclosure, bisection of
/// certified sign changes). Regions narrower than `min_width` that cannot be
/// resolved, or narrower than `flat_width` where p is within its bound of 0
/// at the midpoint (near a multiple root), are reported uncertain. Appends to `out`, in increasing
/// order.
inline void isolate(const BPoly& p, double a, double b, std::vector<RootRegion>& out,
                    double min_width = 0x1p-40, double flat_width = 0x1p-20) {
  struct Job {
    double a, b;
  };
  std::vector<Job> stack{{a, b}};
  std::vector<RootRegion> found;
  // Subdivision steps; beyond them the rest is uncertain. Every step counts
  // (a monotone stretch whose end signs stay within their bounds would
  // otherwise be split down to min_width everywhere: 2^41 jobs).
  int budget = 20000;
  while (!stack.empty()) {
    const Job j = stack.back();
    stack.pop_back();
    if (--budget < 0) {
      found.push_back({j.a, j.b, false});
      continue;
    }
    const Analysis an = analyze(p, j.a, j.b);
    if (an.excluded) continue;
    if (an.monotone) {
      const int sa = certain_sign(p, j.a), sb = certain_sign(p, j.b);
      if (sa != 0 && sa == sb) continue;
      if (sa != 0 && sb != 0) {
        // One simple root: bisect to the precision the bounds allow.
        double lo = j.a, hi = j.b;
        for (int it = 0; it < 200; ++it) {
          const double m = 0.5 * (lo + hi);
          if (!(m > lo && m < hi)) break;
          const int sm = certain_sign(p, m);
          if (sm == 0) break;
          (sm == sa ? lo : hi) = m;
        }
        // Narrow the ends past the uncertain middle as far as signs are certain.
        for (int side = 0; side < 2; ++side) {
          for (int it = 0; it < 200; ++it) {
            const double m = 0.5 * (lo + hi);
            const double probe = side == 0 ? 0.5 * (lo + m) : 0.5 * (m + hi);
            if (!(probe > lo && probe < hi)) break;
            const int sp = certain_sign(p, probe);
            if (sp == 0) break;
            if (side == 0 && sp == sa) {
              lo = probe;
            } else if (side == 1 && sp != sa) {
              hi = probe;
            } else {
              break;
            }
          }
        }
        found.push_back({lo, hi, true});
        continue;
      }
      if (j.b - j.a <= min_width) {
        found.push_back({j.a, j.b, true});  // at most one root, near an end
        continue;
      }
    } else if (j.b - j.a <= min_width || (an.flat && j.b - j.a <= flat_width)) {
      // p is within its bound of 0 here and p' may vanish: a possible
      // multiple root (or roots closer than the bounds resolve).
      found.push_back({j.a, j.b, false});
      continue;
    }
    // Split where the sign is certain, if one of a few points allows.
    const double w = j.b - j.a;
    double m = 0.5 * (j.a + j.b);
    for (const double f : {0.5, 0.375, 0.625, 0.25, 0.75}) {
      const double c = j.a + f * w;
      if (certain_sign(p, c) != 0) {
        m = c;
        break;
      }
    }
    if (!(m > j.a && m < j.b)) {
      found.push_back({j.a, j.b, an.monotone});
      continue;
    }
    stack.push_back({m, j.b});
    stack.push_back({j.a, m});
  }
  // Regions that touch belong together (a root at a split point).
  std::sort(found.begin(), found.end(),
            [](const RootRegion& x, const RootRegion& y) { return x.lo < y.lo; });
  std::vector<RootRegion> merged;
  for (const RootRegion& r : found) {
    if (!merged.empty() && r.lo <= merged.back().hi) {
      merged.back().hi = std::max(merged.back().hi, r.hi);
      merged.back().simple = monotone(p, merged.back().lo, merged.back().hi);
    } else {
      merged.push_back(r);
    }
  }
  out.insert(out.end(), merged.begin(), merged.end());
}

// ---------------------------------------------------------------------------
// The exact tier on Poly<XRing>.

/// The value at x ∈ {−1, 0, 1} (exact sums).
inline Expansion value_at(const XPoly& p, int x) {
  Expansion s;
  for (int i = 0; i < p.n; ++i) {
    if (x == 0 && i > 0) break;
    const bool negate = x == -1 && (i % 2 == 1);
    s = s + (negate ? -p.c[i] : p.c[i]);
  }
  return s;
}

/// p / (x − x0) for x0 ∈ {−1, 0, 1} where p(x0) = 0 (synthetic division:
/// sums only, so exact); the nominal degree drops by one.
inline XPoly deflate(const XPoly& p, int x0) {
  XPoly q;
  q.n = p.n - 1;
  if (q.n <= 0) return q;
  q.c[q.n - 1] = p.c[p.n - 1];
  for (int i = q.n - 2; i >= 0; --i) {
    const Expansion& prev = q.c[i + 1];
    q.c[i] = x0 == 0 ? p.c[i + 1] : (x0 == 1 ? p.c[i + 1] + prev : p.c[i + 1] - prev);
  }
  return q;
}

inline bool is_zero(const XPoly& p) {
  for (int i = 0; i < p.n; ++i) {
    if (!p.c[i].is_zero()) return false;
  }
  return true;
}
inline bool inexact(const XPoly& p) {
  for (int i = 0; i < p.n; ++i) {
    if (p.c[i].inexact) return true;
  }
  return false;
}

/// The degree (−1 for the zero polynomial).
inline int degree(const XPoly& p) {
  int d = p.n - 1;
  while (d >= 0 && p.c[d].is_zero()) --d;
  return d;
}

/// The pseudo-remainder of a by b (deg a ≥ deg b ≥ 0): lc(b)^k·a − q·b of
/// degree < deg b, by ring operations only (exact).
inline XPoly pseudo_remainder(XPoly a, const XPoly& b) {
  const int db = degree(b);
  const Expansion& lb = b.c[db];
  for (int da = degree(a); da >= db; da = degree(a)) {
    const Expansion la = a.c[da];
    for (int i = 0; i <= da; ++i) a.c[i] = lb * a.c[i];
    for (int i = 0; i <= db; ++i) a.c[i + da - db] = a.c[i + da - db] - la * b.c[i];
    a.c[da] = Expansion();  // cancelled exactly
  }
  a.n = std::max(db, 1);
  return a;
}

/// A greatest common divisor of a and b up to a constant factor (the
/// Euclidean pseudo-remainder sequence; exact). Degrees are small (≤ 8), so
/// the coefficient growth is bounded.
inline XPoly gcd(XPoly a, XPoly b) {
  if (degree(a) < degree(b)) std::swap(a, b);
  while (degree(b) >= 0) {
    if (degree(b) == 0) return b;  // coprime
    XPoly r = pseudo_remainder(a, b);
    a = b;
    b = r;
  }
  return a;
}

/// The exact polynomial rounded to doubles, each coefficient with a bound
/// (the sum of the components is within a few ulps of the value).
inline BPoly rounded(const XPoly& p) {
  BPoly b;
  b.n = p.n;
  for (int i = 0; i < p.n; ++i) {
    const double v = p.c[i].approx();
    double tail_abs = 0.0;
    for (double x : p.c[i].c) tail_abs += std::fabs(x);
    // Summing m components in increasing magnitude: error ≤ γ_m·Σ|c|.
    const double m = static_cast<double>(p.c[i].c.size());
    b.c[i] = {v, kSafety * (m + 1.0) * u * tail_abs * (1.0 + 4.0 * u) + 0x1p-1070};
  }
  return b;
}

}  // namespace gur::fast::slice_detail
