// The rationals of the on-line reference (numeric.hpp): CGAL::Gmpq, and
// Q(√k) over it. Its interval twin has numeric_twin.cpp instead.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "numeric.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {
namespace detail {
// ---------------------------------------------------------------------------
// Rationals
// ---------------------------------------------------------------------------

Q ratio(long num, long den) { return Q(num, den); }

Q nearest_integer(const Q& q) {
  // floor(q + 1/2)
  const Q half = q + ratio(1, 2);
  mpz_t k;
  mpz_init(k);
  mpz_fdiv_q(k, mpq_numref(half.mpq()), mpq_denref(half.mpq()));
  Q kq;
  mpq_set_z(kq.mpq(), k);
  mpz_clear(k);
  return kq;
}

Q to_q(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("gur::exact: a non-finite number");
  Q q;
  mpq_set_d(q.mpq(), v);  // exact: a finite double is a dyadic rational
  return q;
}

int sign(const Q& q) { return mpq_sgn(q.mpq()); }

std::string str(const Q& q) {
  char* p = mpq_get_str(nullptr, 10, q.mpq());
  std::string s(p);
  void (*free_fn)(void*, std::size_t) = nullptr;
  mp_get_memory_functions(nullptr, nullptr, &free_fn);
  free_fn(p, std::strlen(p) + 1);
  return s;
}

namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

bool is_rational_text(const std::string& s) {
  if (s.empty()) return false;
  std::size_t i = 0;
  if (s[i] == '-' || s[i] == '+') ++i;
  std::size_t digits = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  if (digits == 0) return false;
  if (i == s.size()) return true;
  if (s[i] != '/') return false;
  ++i;
  digits = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  return digits > 0 && i == s.size();
}

// √q exactly when q ≥ 0 is the square of a rational.
bool exact_sqrt(const Q& q, Q& root) {
  if (sign(q) < 0) return false;
  mpz_srcptr num = mpq_numref(q.mpq());
  mpz_srcptr den = mpq_denref(q.mpq());
  if (!mpz_perfect_square_p(num) || !mpz_perfect_square_p(den)) return false;
  mpq_t r;
  mpq_init(r);
  mpz_sqrt(mpq_numref(r), num);
  mpz_sqrt(mpq_denref(r), den);
  mpq_canonicalize(r);
  mpq_set(root.mpq(), r);
  mpq_clear(r);
  return true;
}

}  // namespace

Q parse_q(const std::string& text) {
  std::string s = trim(text);
  if (!is_rational_text(s)) throw std::invalid_argument("gur::exact: not a rational: " + text);
  if (s[0] == '+') s.erase(0, 1);
  Q q;
  if (mpq_set_str(q.mpq(), s.c_str(), 10) != 0) {
    throw std::invalid_argument("gur::exact: not a rational: " + text);
  }
  if (mpz_sgn(mpq_denref(q.mpq())) == 0) {
    throw std::invalid_argument("gur::exact: zero denominator: " + text);
  }
  mpq_canonicalize(q.mpq());
  return q;
}

// ---------------------------------------------------------------------------
// Q(√k)
// ---------------------------------------------------------------------------

QS qs(const Q& a) { return QS{a, Q(0), Q(0)}; }

// Normal form: b = 0 ⇔ k = 0, and k is never the square of a rational (then
// the root is folded into a), so a + b√k = 0 only for a = b = 0 and the
// norm a² − b²k of a non-zero element is non-zero.
QS qs(const Q& a, const Q& b, const Q& k) {
  if (sign(k) < 0) throw std::logic_error("gur::exact: √ of a negative rational");
  if (sign(b) == 0 || sign(k) == 0) return qs(a);
  Q root;
  if (exact_sqrt(k, root)) return qs(a + b * root);
  return QS{a, b, k};
}

namespace {

int sign_qs(const Q& a, const Q& b, const Q& k) {
  const int sa = sign(a);
  const int sb = sign(k) > 0 ? sign(b) : 0;
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sa == 0 ? sb : sa;
  // Opposite signs: |a| against |b|√k.
  const Q lhs = a * a;
  const Q rhs = b * b * k;
  if (lhs > rhs) return sa;
  if (lhs < rhs) return sb;
  return 0;
}

const Q& common_k(const QS& x, const QS& y) {
  if (sign(x.b) == 0) return y.k;
  if (sign(y.b) == 0) return x.k;
  if (x.k != y.k) throw std::logic_error("gur::exact: Q(√k) operands with different k");
  return x.k;
}

}  // namespace

int sign(const QS& x) { return sign_qs(x.a, x.b, x.k); }

QS operator+(const QS& x, const QS& y) {
  const Q& k = common_k(x, y);
  return qs(x.a + y.a, x.b + y.b, k);
}

QS operator-(const QS& x, const QS& y) {
  const Q& k = common_k(x, y);
  return qs(x.a - y.a, x.b - y.b, k);
}

QS operator-(const QS& x) { return QS{-x.a, -x.b, x.k}; }

QS operator*(const QS& x, const QS& y) {
  const Q& k = common_k(x, y);
  return qs(x.a * y.a + x.b * y.b * k, x.a * y.b + x.b * y.a, k);
}

QS operator*(const Q& s, const QS& x) { return qs(s * x.a, s * x.b, x.k); }

QS operator/(const QS& x, const QS& y) {
  const Q& k = common_k(x, y);
  const Q norm = y.a * y.a - y.b * y.b * k;
  if (sign(norm) == 0) throw std::domain_error("gur::exact: division by zero in Q(√k)");
  const QS conj = qs(y.a, -y.b, k);
  const QS num = x * conj;
  return qs(num.a / norm, num.b / norm, k);
}

bool cert_equal(const QS& x, const QS& y) { return compare(x, y) == 0; }
bool cert_le(const QS& x, const QS& y) { return compare(x, y) <= 0; }
bool cert_nonneg(const QS& x) { return sign(x) >= 0; }
QS min_of(const QS& x, const QS& y) { return compare(x, y) <= 0 ? x : y; }
bool identical(const Q& x, const Q& y) { return x == y; }
QS clamp01(const QS& x) {
  if (sign(x) < 0) return qs(Q(0));
  if (compare(x, qs(Q(1))) > 0) return qs(Q(1));
  return x;
}

Q rational_part(const QS& x) {
  if (sign(x.b) != 0) throw std::logic_error("gur::exact: rational_part of an irrational");
  return x.a;
}

int sign_minus_times_sqrt(const Q& d, const QS& C, const Q& n) {
  return sign2(d, Q(0), -C.a, -C.b, C.k, n);
}

int compare(const QS& x, const QS& y) { return sign2(x.a - y.a, x.b, -y.b, Q(0), x.k, y.k); }

std::string str(const QS& x) {
  if (sign(x.b) == 0 || sign(x.k) == 0) return str(x.a);
  return str(x.a) + " + " + str(x.b) + "*sqrt(" + str(x.k) + ")";
}

QS parse_qs(const std::string& text) {
  const std::string s = trim(text);
  const auto plus = s.find(" + ");
  if (plus == std::string::npos) return qs(parse_q(s));
  const std::string a = s.substr(0, plus);
  const std::string rest = s.substr(plus + 3);
  const auto star = rest.find("*sqrt(");
  if (star == std::string::npos || rest.empty() || rest.back() != ')') {
    throw std::invalid_argument("gur::exact: not of the form a + b*sqrt(k): " + text);
  }
  const std::string b = rest.substr(0, star);
  const std::string k = rest.substr(star + 6, rest.size() - star - 7);
  const Q kq = parse_q(k);
  if (sign(kq) < 0) throw std::invalid_argument("gur::exact: negative radicand: " + text);
  return qs(parse_q(a), parse_q(b), kq);
}

int sign2(const Q& a, const Q& b, const Q& c, const Q& d, const Q& k1, const Q& k2) {
  // a + b√k₁ + c√k₂ + d√(k₁k₂) = X + Y√k₂ with X = a + b√k₁, Y = c + d√k₁.
  const int sx = sign_qs(a, b, k1);
  const int sy = sign(k2) > 0 ? sign_qs(c, d, k1) : 0;
  if (sy == 0) return sx;
  if (sx == 0) return sy;
  if (sx == sy) return sx;
  // Opposite signs: the sign of X² − Y²k₂ (in Q(√k₁)) says which dominates.
  const Q r = a * a + b * b * k1 - (c * c + d * d * k1) * k2;
  const Q i = Q(2) * (a * b - c * d * k2);
  const int s = sign_qs(r, i, k1);
  if (s > 0) return sx;
  if (s < 0) return sy;
  return 0;
}

namespace {
const Q& vec_k(const QS2& u) {
  if (sign(u.x.b) != 0) return u.x.k;
  return u.y.k;
}
}  // namespace

QS dot(const QS2& u, const Q2& w) { return w.x * u.x + w.y * u.y; }
QS cross(const QS2& u, const Q2& w) { return w.y * u.x - w.x * u.y; }
QS norm2(const QS2& u) { return u.x * u.x + u.y * u.y; }
QS2 operator-(const QS2& u) { return {-u.x, -u.y}; }
QS2 operator+(const QS2& u, const Q2& w) { return {u.x + qs(w.x), u.y + qs(w.y)}; }
QS2 operator-(const QS2& u, const Q2& w) { return {u.x - qs(w.x), u.y - qs(w.y)}; }

int cross_sign(const QS2& u, const QS2& v) {
  const Q& k1 = vec_k(u);
  const Q& k2 = vec_k(v);
  // u = u0 + u1√k₁, v = v0 + v1√k₂ componentwise.
  const Q a = u.x.a * v.y.a - u.y.a * v.x.a;
  const Q b = u.x.b * v.y.a - u.y.b * v.x.a;
  const Q c = u.x.a * v.y.b - u.y.a * v.x.b;
  const Q d = u.x.b * v.y.b - u.y.b * v.x.b;
  return sign2(a, b, c, d, k1, k2);
}

Ival::Ival(const Q& q, mpfr_prec_t prec) {
  mpfi_init2(v_, prec);
  mpfi_set_q(v_, q.mpq());
}

Ival::Ival(const QS& x, mpfr_prec_t prec) {
  mpfi_init2(v_, prec);
  mpfi_set_q(v_, x.a.mpq());
  if (sign(x.b) != 0 && sign(x.k) != 0) {
    Ival r(x.k, prec);
    mpfi_sqrt(r.v_, r.v_);
    mpfi_mul_q(r.v_, r.v_, x.b.mpq());
    mpfi_add(v_, v_, r.v_);
  }
}

Q exact_q(mpfr_srcptr f) {
  Q q;
  mpfr_get_q(q.mpq(), f);
  return q;
}

namespace {
Q fr_to_q(mpfr_srcptr f) {
  if (!mpfr_number_p(f)) throw std::domain_error("gur::exact: non-finite interval end");
  Q q;
  mpfr_get_q(q.mpq(), f);
  return q;
}
}  // namespace

Q mid_q(const Ival& a) {
  mpfr_t m;
  mpfr_init2(m, a.prec() + 2);
  mpfi_mid(m, a.get());
  Q q = fr_to_q(m);
  mpfr_clear(m);
  return q;
}

Q hi_q(const Ival& a) {
  mpfr_t h;
  mpfr_init2(h, a.prec());
  mpfi_get_right(h, a.get());
  Q q = fr_to_q(h);
  mpfr_clear(h);
  return q;
}

Q lo_q(const Ival& a) {
  mpfr_t l;
  mpfr_init2(l, a.prec());
  mpfi_get_left(l, a.get());
  Q q = fr_to_q(l);
  mpfr_clear(l);
  return q;
}

}  // namespace detail

// ---------------------------------------------------------------------------
// numbers.hpp
// ---------------------------------------------------------------------------

std::string rational_string(double v) { return detail::str(detail::to_q(v)); }

Enclosure enclose(const std::string& exact_value, unsigned bits) {
  const detail::QS x = detail::parse_qs(exact_value);
  return detail::to_enclosure(detail::Ival(x, detail::working_prec(bits)));
}

int compare_exact(const std::string& x, const std::string& y) {
  return detail::compare(detail::parse_qs(x), detail::parse_qs(y));
}

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
