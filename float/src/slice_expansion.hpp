// The exact tier of the float C-item list (float/src/slice_partition.cpp):
// exact arithmetic on floating-point expansions (Shewchuk 1997, "Adaptive
// precision floating-point arithmetic and fast robust geometric
// predicates"), used only where a float decision is within its bound of a
// tie: whether an event polynomial is identically zero, and whether it
// vanishes exactly at t ∈ {0, ±1} or at t = ∞.
//
// An expansion is a sum of doubles, non-overlapping and increasing in
// magnitude, whose exact value is the number represented; its sign is the
// sign of its last component. Sums are exact for all finite doubles; a
// product is exact when neither factor exceeds 2⁹⁹⁶ (Veltkamp's split) and
// the product is either 0 or of magnitude ≥ 2⁻⁹⁰⁰ (then Dekker's error term
// is representable). Any operation outside that range sets `inexact`, and a
// caller never trusts an inexact expansion. Standard library only.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace gur::fast::slice_detail {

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

namespace expansion_detail {

inline void two_sum(double a, double b, double& s, double& e) noexcept {
  s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  e = (a - av) + (b - bv);
}

inline void split(double a, double& hi, double& lo) noexcept {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  const double big = c - a;
  hi = c - big;
  lo = a - hi;
}

// p + e == a·b exactly, or `bad` set.
inline void two_product(double a, double b, double& p, double& e, bool& bad) noexcept {
  p = a * b;
  if (p == 0.0) {
    e = 0.0;
    if (a != 0.0 && b != 0.0) bad = true;  // underflow to zero
    return;
  }
  if (!std::isfinite(p) || std::fabs(p) < 0x1p-900 || std::fabs(a) > 0x1p996 ||
      std::fabs(b) > 0x1p996) {
    bad = true;
  }
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  e = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
}

// Shewchuk's GROW-EXPANSION with zero elimination: e + b.
inline void grow(std::vector<double>& e, double b) {
  double q = b;
  std::size_t out = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    double s, err;
    two_sum(q, e[i], s, err);
    q = s;
    if (err != 0.0) e[out++] = err;
  }
  e.resize(out);
  if (q != 0.0) e.push_back(q);
}

// Shewchuk's SCALE-EXPANSION with zero elimination: e · b.
inline std::vector<double> scale(const std::vector<double>& e, double b, bool& bad) {
  std::vector<double> h;
  if (e.empty() || b == 0.0) return h;
  h.reserve(2 * e.size());
  double q, hh;
  two_product(e[0], b, q, hh, bad);
  if (hh != 0.0) h.push_back(hh);
  for (std::size_t i = 1; i < e.size(); ++i) {
    double t1, t0;
    two_product(e[i], b, t1, t0, bad);
    double sum, err;
    two_sum(q, t0, sum, err);
    if (err != 0.0) h.push_back(err);
    // FAST-TWO-SUM(t1, sum): |t1| ≥ |sum| holds here (Shewchuk Thm 19).
    const double qn = t1 + sum;
    const double e2 = sum - (qn - t1);
    if (e2 != 0.0) h.push_back(e2);
    q = qn;
  }
  if (q != 0.0) h.push_back(q);
  return h;
}

// Shewchuk's COMPRESS: the same value in fewer, non-adjacent components.
inline void compress(std::vector<double>& e) {
  if (e.size() < 2) return;
  const std::size_t m = e.size();
  std::vector<double> h(m);
  std::size_t bottom = m - 1;
  double q_big = e[m - 1];
  for (std::size_t i = m - 1; i-- > 0;) {
    const double qn = q_big + e[i];
    const double q = e[i] - (qn - q_big);  // FAST-TWO-SUM(Q, e_i): |Q| ≥ |e_i|
    if (q != 0.0) {
      h[bottom--] = qn;
      q_big = q;
    } else {
      q_big = qn;
    }
  }
  std::size_t top = 0;
  for (std::size_t i = bottom + 1; i < m; ++i) {
    const double qn = h[i] + q_big;
    const double q = q_big - (qn - h[i]);  // FAST-TWO-SUM(h_i, Q)
    if (q != 0.0) h[top++] = q;
    q_big = qn;
  }
  h[top++] = q_big;
  h.resize(top);
  if (h.size() == 1 && h[0] == 0.0) h.clear();
  e.swap(h);
}

}  // namespace expansion_detail

inline Expansion operator+(const Expansion& a, const Expansion& b) {
  Expansion r = a.c.size() >= b.c.size() ? a : b;
  const Expansion& o = a.c.size() >= b.c.size() ? b : a;
  r.inexact = a.inexact || b.inexact;
  for (double x : o.c) expansion_detail::grow(r.c, x);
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
    const std::vector<double> part = expansion_detail::scale(big.c, x, r.inexact);
    if (r.c.empty()) {
      r.c = part;
    } else {
      for (double y : part) expansion_detail::grow(r.c, y);
    }
  }
  expansion_detail::compress(r.c);
  return r;
}

}  // namespace gur::fast::slice_detail
