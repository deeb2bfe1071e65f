// Error-free transformations and floating-point expansions (Shewchuk 1997,
// "Adaptive precision floating-point arithmetic and fast robust geometric
// predicates"): the one kit that the exact orientation predicate
// (float/src/predicates.cpp), the exact tier of the float C-item list
// (float/src/slice_poly.hpp) and the exact comparisons of compare/ build on.
// Not part of the controller's API (hence detail/); standard library only, so
// that compare/ can reach it through gur::fast without float/ seeing CGAL.
//
// Model: binary64, round to nearest, no FMA (-ffp-contract=off), u = 2⁻⁵³.
//
// An expansion is a sum of doubles, non-overlapping and increasing in
// magnitude, without zeros, whose exact value is the number represented; its
// sign is the sign of its last (largest) component. Sums of expansions are
// exact for all finite doubles whose sums do not overflow (sums of doubles
// are exact in the subnormal range); a product is exact when neither factor
// exceeds 2⁹⁹⁶ (Veltkamp's split) and the product is either 0 or of
// magnitude ≥ 2⁻⁹⁰⁰ (then Dekker's error term is representable).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace gur::fast::eft {

/// hi + lo == the exact result; |lo| ≤ ulp(hi)/2.
struct Pair {
  double hi;
  double lo;
};

/// Knuth's two-sum: s + e == a + b exactly, for all finite a, b whose sum
/// does not overflow (no underflow issue: sums of doubles are exact in the
/// subnormal range).
inline Pair two_sum(double a, double b) noexcept {
  const double s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  return {s, (a - av) + (b - bv)};
}

/// a − b = s + e exactly: two_sum(a, −b) (negation is exact).
inline Pair two_diff(double a, double b) noexcept { return two_sum(a, -b); }

/// Dekker's fast two-sum, for |a| ≥ |b| (or a == 0): s + e == a + b exactly.
inline Pair fast_two_sum(double a, double b) noexcept {
  const double s = a + b;
  return {s, b - (s - a)};
}

/// Veltkamp's split into two 26-bit halves, hi + lo == a; exact for
/// |a| ≤ 2⁹⁹⁶.
inline Pair split(double a) noexcept {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  const double big = c - a;
  const double hi = c - big;
  return {hi, a - hi};
}

/// Dekker's two-product: p + e == a·b exactly, provided the product neither
/// overflows nor has an error term below the subnormal range (the caller
/// establishes the range: see two_product_checked, or the scaling argument
/// of orient2d_exact).
inline Pair two_product(double a, double b) noexcept {
  const double p = a * b;
  const Pair as = split(a);
  const Pair bs = split(b);
  const double err = as.lo * bs.lo - (((p - as.hi * bs.hi) - as.lo * bs.hi) - as.hi * bs.lo);
  return {p, err};
}

/// two_product with its range checked: p + e == a·b exactly, or `bad` set
/// (the product underflowed to zero, is not finite or below 2⁻⁹⁰⁰, or a
/// factor exceeds the split's range 2⁹⁹⁶). An exact zero product has e = 0.
inline Pair two_product_checked(double a, double b, bool& bad) noexcept {
  const double p = a * b;
  if (p == 0.0) {
    if (a != 0.0 && b != 0.0) bad = true;  // underflow to zero
    return {p, 0.0};
  }
  if (!std::isfinite(p) || std::fabs(p) < 0x1p-900 || std::fabs(a) > 0x1p996 ||
      std::fabs(b) > 0x1p996) {
    bad = true;
  }
  return two_product(a, b);
}

/// Shewchuk's GROW-EXPANSION with zero elimination, the one loop both
/// expansion types use: adds b to the expansion e[0..n) exactly. Writes the
/// components of the result below the largest into e[0..out) (out ≤ n) and
/// returns the largest, q (possibly 0, which the caller drops).
inline double grow_below(double* e, std::size_t n, double b, std::size_t& out) noexcept {
  double q = b;
  out = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Pair s = two_sum(q, e[i]);
    q = s.hi;
    if (s.lo != 0.0) e[out++] = s.lo;  // zero elimination keeps the expansion short
  }
  return q;
}

/// A non-overlapping expansion of at most N components on the stack
/// (allocation-free: the orientation predicate's exact stage). The caller
/// bounds the number of grow() calls by N.
template <std::size_t N>
struct FixedExpansion {
  std::array<double, N> c{};
  std::size_t n = 0;

  /// Adds b exactly.
  void grow(double b) noexcept {
    std::size_t out = 0;
    const double q = grow_below(c.data(), n, b, out);
    if (q != 0.0) c[out++] = q;
    n = out;
  }

  /// −1, 0 or +1: the sign of the most significant component.
  int sign() const noexcept {
    if (n == 0) return 0;
    return c[n - 1] > 0.0 ? 1 : -1;
  }
};

/// e + b exactly, on a vector of components.
inline void grow(std::vector<double>& e, double b) {
  std::size_t out = 0;
  const double q = grow_below(e.data(), e.size(), b, out);
  e.resize(out);
  if (q != 0.0) e.push_back(q);
}

/// Shewchuk's SCALE-EXPANSION with zero elimination: e · b, exact unless a
/// two-product is out of range (then `bad` is set).
inline std::vector<double> scale(const std::vector<double>& e, double b, bool& bad) {
  std::vector<double> h;
  if (e.empty() || b == 0.0) return h;
  h.reserve(2 * e.size());
  const Pair first = two_product_checked(e[0], b, bad);
  double q = first.hi;
  if (first.lo != 0.0) h.push_back(first.lo);
  for (std::size_t i = 1; i < e.size(); ++i) {
    const Pair t = two_product_checked(e[i], b, bad);
    const Pair s = two_sum(q, t.lo);
    if (s.lo != 0.0) h.push_back(s.lo);
    // FAST-TWO-SUM(t.hi, s.hi): |t.hi| ≥ |s.hi| holds here (Shewchuk Thm 19).
    const Pair f = fast_two_sum(t.hi, s.hi);
    if (f.lo != 0.0) h.push_back(f.lo);
    q = f.hi;
  }
  if (q != 0.0) h.push_back(q);
  return h;
}

/// Shewchuk's COMPRESS: the same value in fewer, non-adjacent components.
inline void compress(std::vector<double>& e) {
  if (e.size() < 2) return;
  const std::size_t m = e.size();
  std::vector<double> h(m);
  std::size_t bottom = m - 1;
  double q_big = e[m - 1];
  for (std::size_t i = m - 1; i-- > 0;) {
    const Pair s = fast_two_sum(q_big, e[i]);  // |Q| ≥ |e_i|
    if (s.lo != 0.0) {
      h[bottom--] = s.hi;
      q_big = s.lo;
    } else {
      q_big = s.hi;
    }
  }
  std::size_t top = 0;
  for (std::size_t i = bottom + 1; i < m; ++i) {
    const Pair s = fast_two_sum(h[i], q_big);
    if (s.lo != 0.0) h[top++] = s.lo;
    q_big = s.hi;
  }
  h[top++] = q_big;
  h.resize(top);
  if (h.size() == 1 && h[0] == 0.0) h.clear();
  e.swap(h);
}

/// An expansion of any length on the heap, with the ring operations (the
/// exact tier of the float C-item list). Any operation outside the exact
/// range sets `inexact`, and a caller never trusts an inexact expansion.
struct Expansion {
  std::vector<double> c;  ///< components, increasing magnitude, no zeros
  bool inexact = false;

  Expansion() = default;
  explicit Expansion(double v) {
    if (!std::isfinite(v)) inexact = true;
    if (v != 0.0) c.push_back(v);
  }
  bool is_zero() const noexcept { return c.empty(); }
  int sign() const noexcept { return c.empty() ? 0 : (c.back() > 0 ? 1 : -1); }
  /// The double nearest-ish the value (the sum of the components, largest
  /// last): within a few ulps of it.
  double approx() const noexcept {
    double s = 0.0;
    for (double x : c) s += x;
    return s;
  }
};

inline Expansion operator+(const Expansion& a, const Expansion& b) {
  Expansion r = a.c.size() >= b.c.size() ? a : b;
  const Expansion& o = a.c.size() >= b.c.size() ? b : a;
  r.inexact = a.inexact || b.inexact;
  for (double x : o.c) grow(r.c, x);
  return r;
}
inline Expansion operator-(const Expansion& a) {
  Expansion r = a;
  for (double& x : r.c) x = -x;
  return r;
}
inline Expansion operator-(const Expansion& a, const Expansion& b) { return a + (-b); }
inline Expansion operator*(const Expansion& a, const Expansion& b) {
  Expansion r;
  r.inexact = a.inexact || b.inexact;
  const Expansion& big = a.c.size() >= b.c.size() ? a : b;
  const Expansion& small = a.c.size() >= b.c.size() ? b : a;
  for (double x : small.c) {
    const std::vector<double> part = scale(big.c, x, r.inexact);
    if (r.c.empty()) {
      r.c = part;
    } else {
      for (double y : part) grow(r.c, y);
    }
  }
  compress(r.c);
  return r;
}

}  // namespace gur::fast::eft
