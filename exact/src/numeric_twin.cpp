// The rationals of the interval twin (numeric.hpp, GUR_EXACT_TWIN): Q is a
// double interval (CGAL::Interval_nt, rounded outward), QS the interval of
// a + b√k. A sign or comparison the interval does not decide throws
// Undecided, so that the twin either takes the reference's decision or none.
// The reference's own rationals are numeric_q.cpp's.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "numeric.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {
namespace detail {

namespace {

// √ of an interval k ≥ 0 (the part ≥ 0).
Q sqrt_nonneg(const Q& k) {
  if (k.sup() < 0.0) throw std::logic_error("gur::exact: √ of a negative rational");
  return Q(CGAL::sqrt(Q::I(std::max(0.0, k.inf()), k.sup())));
}

}  // namespace

Q ratio(long num, long den) { return Q(static_cast<double>(num)) / Q(static_cast<double>(den)); }

Q nearest_integer(const Q& q) {
  if (!q.is_point()) throw std::logic_error("gur::exact: nearest_integer of a wide interval");
  return Q(std::floor(q.inf() + 0.5));  // any integer serves: the choice is the caller's
}

Q exact_q(mpfr_srcptr f) {
  const double d = mpfr_get_d(f, MPFR_RNDN);
  if (!std::isfinite(d) || mpfr_cmp_d(f, d) != 0) {
    throw std::logic_error("gur::exact: an MPFR value that is not a double in the twin");
  }
  return Q(d);
}

Q to_q(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("gur::exact: a non-finite number");
  return Q(v);
}

int sign(const Q& q) {
  if (q.inf() > 0.0) return 1;
  if (q.sup() < 0.0) return -1;
  if (q.inf() == 0.0 && q.sup() == 0.0) return 0;
  throw Undecided();
}

std::string str(const Q& q) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g]", q.inf(), q.sup());
  return buf;
}

QS qs(const Q& a) { return QS{a}; }

QS qs(const Q& a, const Q& b, const Q& k) {
  // k ≥ 0 by construction (the reference checks it): refused only when
  // certainly negative, and its part ≥ 0 taken.
  if (k.sup() < 0.0) throw std::logic_error("gur::exact: √ of a negative rational");
  return QS{a + b * sqrt_nonneg(k)};
}

int sign(const QS& x) { return sign(x.v); }
QS operator+(const QS& x, const QS& y) { return QS{x.v + y.v}; }
QS operator-(const QS& x, const QS& y) { return QS{x.v - y.v}; }
QS operator-(const QS& x) { return QS{-x.v}; }
QS operator*(const QS& x, const QS& y) { return QS{x.v * y.v}; }
QS operator*(const Q& s, const QS& x) { return QS{s * x.v}; }

QS operator/(const QS& x, const QS& y) {
  if (sign(y.v) == 0) throw std::domain_error("gur::exact: division by zero in Q(√k)");
  return QS{x.v / y.v};
}

int compare(const QS& x, const QS& y) { return sign(x.v - y.v); }

std::string str(const QS& x) { return str(x.v); }

bool cert_equal(const QS& x, const QS& y) {
  const Q d = x.v - y.v;
  return d.inf() <= 0.0 && 0.0 <= d.sup();
}
bool cert_le(const QS& x, const QS& y) { return (x.v - y.v).inf() <= 0.0; }
bool cert_nonneg(const QS& x) { return x.v.sup() >= 0.0; }
bool identical(const Q& x, const Q& y) {
  return std::bit_cast<std::uint64_t>(x.inf()) == std::bit_cast<std::uint64_t>(y.inf()) &&
         std::bit_cast<std::uint64_t>(x.sup()) == std::bit_cast<std::uint64_t>(y.sup());
}
QS clamp01(const QS& x) {
  auto c = [](double v) { return std::min(1.0, std::max(0.0, v)); };
  return QS{Q::hull(c(x.v.inf()), c(x.v.sup()))};
}
QS min_of(const QS& x, const QS& y) {
  return QS{Q::hull(std::min(x.v.inf(), y.v.inf()), std::min(x.v.sup(), y.v.sup()))};
}

Q rational_part(const QS& x) { return x.v; }

int sign_minus_times_sqrt(const Q& d, const QS& C, const Q& n) {
  return sign(d - C.v * sqrt_nonneg(n));
}

int sign2(const Q& a, const Q& b, const Q& c, const Q& d, const Q& k1, const Q& k2) {
  const Q r1 = sqrt_nonneg(k1);
  const Q r2 = sqrt_nonneg(k2);
  return sign(a + b * r1 + c * r2 + d * (r1 * r2));
}

QS dot(const QS2& u, const Q2& w) { return w.x * u.x + w.y * u.y; }
QS cross(const QS2& u, const Q2& w) { return w.y * u.x - w.x * u.y; }
QS norm2(const QS2& u) { return u.x * u.x + u.y * u.y; }
QS2 operator-(const QS2& u) { return {-u.x, -u.y}; }
QS2 operator+(const QS2& u, const Q2& w) { return {u.x + qs(w.x), u.y + qs(w.y)}; }
QS2 operator-(const QS2& u, const Q2& w) { return {u.x - qs(w.x), u.y - qs(w.y)}; }

int cross_sign(const QS2& u, const QS2& v) { return sign(u.x.v * v.y.v - u.y.v * v.x.v); }

Ival::Ival(const Q& q, mpfr_prec_t prec) {
  mpfi_init2(v_, std::max<mpfr_prec_t>(prec, 53));
  mpfi_interv_d(v_, q.inf(), q.sup());
}

Ival::Ival(const QS& x, mpfr_prec_t prec) : Ival(x.v, prec) {}

namespace {
double end_of(mpfr_srcptr f, mpfr_rnd_t rnd) {
  if (!mpfr_number_p(f)) throw std::domain_error("gur::exact: non-finite interval end");
  const double d = mpfr_get_d(f, rnd);
  if (!std::isfinite(d)) throw Undecided();  // beyond a double's range
  return d;
}
}  // namespace

Q mid_q(const Ival& a) {
  mpfr_t m;
  mpfr_init2(m, a.prec() + 2);
  mpfi_mid(m, a.get());
  const double d = end_of(m, MPFR_RNDN);
  mpfr_clear(m);
  return Q(d);
}

Q hi_q(const Ival& a) {
  mpfr_t h;
  mpfr_init2(h, a.prec());
  mpfi_get_right(h, a.get());
  const double d = end_of(h, MPFR_RNDU);
  mpfr_clear(h);
  return Q(d);
}

Q lo_q(const Ival& a) {
  mpfr_t l;
  mpfr_init2(l, a.prec());
  mpfi_get_left(l, a.get());
  const double d = end_of(l, MPFR_RNDD);
  mpfr_clear(l);
  return Q(d);
}

}  // namespace detail
}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
