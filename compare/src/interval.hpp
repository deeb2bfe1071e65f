// A small interval arithmetic on doubles, every end rounded outward by one
// step after each operation (the operation is correctly rounded, so the
// real result lies within half a step of the computed end; one step out
// covers it). Used to carry the exact reference's enclosures through the
// few formulas the reference does not evaluate itself (v_t of a C-arc).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "gur/exact/numbers.hpp"

namespace gur::compare::detail {

struct Iv {
  double lo = 0.0;
  double hi = 0.0;

  static Iv of(const exact::Enclosure& e) { return {e.lo, e.hi}; }
  static Iv point(double v) { return {v, v}; }
  exact::Enclosure enclosure() const { return {lo, hi}; }
  bool contains_zero() const { return lo <= 0.0 && 0.0 <= hi; }
  bool finite() const { return std::isfinite(lo) && std::isfinite(hi); }
};

inline double iv_down(double x) {
  return std::nextafter(x, -std::numeric_limits<double>::infinity());
}
inline double iv_up(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }

inline Iv operator+(Iv a, Iv b) { return {iv_down(a.lo + b.lo), iv_up(a.hi + b.hi)}; }
inline Iv operator-(Iv a, Iv b) { return {iv_down(a.lo - b.hi), iv_up(a.hi - b.lo)}; }
inline Iv operator-(Iv a) { return {-a.hi, -a.lo}; }
inline Iv operator*(Iv a, Iv b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {iv_down(*std::min_element(p, p + 4)), iv_up(*std::max_element(p, p + 4))};
}
/// Precondition: b does not contain 0 (else the result is [−∞, +∞]).
inline Iv operator/(Iv a, Iv b) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (b.contains_zero()) return {-inf, inf};
  const double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return {iv_down(*std::min_element(p, p + 4)), iv_up(*std::max_element(p, p + 4))};
}
inline Iv sqr(Iv a) {
  if (a.contains_zero()) {
    return {0.0, iv_up(std::max(a.lo * a.lo, a.hi * a.hi))};
  }
  const double l = std::min(std::fabs(a.lo), std::fabs(a.hi));
  const double h = std::max(std::fabs(a.lo), std::fabs(a.hi));
  return {std::max(0.0, iv_down(l * l)), iv_up(h * h)};
}
/// Precondition: a.hi ≥ 0 (negative parts are clipped to 0).
inline Iv sqrt(Iv a) {
  return {std::max(0.0, iv_down(std::sqrt(std::max(0.0, a.lo)))),
          iv_up(std::sqrt(std::max(0.0, a.hi)))};
}

}  // namespace gur::compare::detail
