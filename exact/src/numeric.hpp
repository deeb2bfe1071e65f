// Private to gur::exact: the exact number types and the interval type the
// reference is built on. Included by exact/src/*.cpp only, never installed.
//
//   Q     CGAL::Gmpq, an exact rational. Every double input is converted to
//         the rational it is (mpq_set_d is exact).
//   QS    a + b·√k with rational a, b, k (k ≥ 0): an exact element of the
//         quadratic field Q(√k). Distances, inscribed radii, tangent
//         directions and the cosines of β_max are of this form.
//   Ival  an MPFI interval (RAII): certified enclosures of everything else
//         (angles, and any algebraic number for output).
//
// Sign decisions are exact: the sign of a + b√k, and of
// a + b√k₁ + c√k₂ + d√(k₁k₂), by rational arithmetic only (sign2 below).
#pragma once

#include <mpfi.h>
#include <mpfr.h>

#include <CGAL/Gmpq.h>
#include <cstdint>
#include <string>

#include "gur/exact/numbers.hpp"

namespace gur::exact {
inline namespace online {
namespace detail {

using Q = CGAL::Gmpq;

/// The rational a finite double is. Throws std::invalid_argument otherwise.
Q to_q(double v);
/// −1, 0 or 1.
int sign(const Q& q);
/// "p/q" or "p".
std::string str(const Q& q);
/// Parses "p/q", "p" (optionally signed integers). Throws on bad text.
Q parse_q(const std::string& text);

/// A vector with rational coordinates.
struct Q2 {
  Q x;
  Q y;
};
inline Q2 operator+(const Q2& a, const Q2& b) { return {a.x + b.x, a.y + b.y}; }
inline Q2 operator-(const Q2& a, const Q2& b) { return {a.x - b.x, a.y - b.y}; }
inline Q2 operator-(const Q2& a) { return {-a.x, -a.y}; }
inline Q2 operator*(const Q& s, const Q2& a) { return {s * a.x, s * a.y}; }
inline Q dot(const Q2& a, const Q2& b) { return a.x * b.x + a.y * b.y; }
inline Q cross(const Q2& a, const Q2& b) { return a.x * b.y - a.y * b.x; }
inline Q norm2(const Q2& a) { return dot(a, a); }
/// a turned by −90°: the outward normal direction of a CCW edge.
inline Q2 perp_cw(const Q2& a) { return {a.y, -a.x}; }
/// a turned by +90°.
inline Q2 perp_ccw(const Q2& a) { return {-a.y, a.x}; }
inline bool operator==(const Q2& a, const Q2& b) { return a.x == b.x && a.y == b.y; }

/// a + b·√k, k ≥ 0. Operations between two QS require the same k unless one
/// of them has b = 0 (a rational); that is checked.
struct QS {
  Q a;
  Q b;
  Q k;
};
QS qs(const Q& a);
QS qs(const Q& a, const Q& b, const Q& k);
/// Exact sign of a + b√k.
int sign(const QS& x);
QS operator+(const QS& x, const QS& y);
QS operator-(const QS& x, const QS& y);
QS operator-(const QS& x);
QS operator*(const QS& x, const QS& y);
QS operator*(const Q& s, const QS& x);
/// x / y, y ≠ 0 (by the conjugate).
QS operator/(const QS& x, const QS& y);
/// Exact sign of x − y for any two k's.
int compare(const QS& x, const QS& y);
/// "a + b*sqrt(k)", or "a" when b = 0 or k = 0.
std::string str(const QS& x);
/// Parses str()'s forms.
QS parse_qs(const std::string& text);

/// Exact sign of a + b√k₁ + c√k₂ + d√(k₁k₂) (k₁, k₂ ≥ 0).
int sign2(const Q& a, const Q& b, const Q& c, const Q& d, const Q& k1, const Q& k2);

/// A vector in Q(√k)².
struct QS2 {
  QS x;
  QS y;
};
QS dot(const QS2& u, const Q2& w);
QS cross(const QS2& u, const Q2& w);
QS norm2(const QS2& u);
QS2 operator-(const QS2& u);
QS2 operator+(const QS2& u, const Q2& w);
QS2 operator-(const QS2& u, const Q2& w);
/// Exact sign of cross(u, v) for u ∈ Q(√k₁)², v ∈ Q(√k₂)².
int cross_sign(const QS2& u, const QS2& v);

/// An MPFI interval with RAII. Every operation rounds outward, so an Ival
/// computed from exact inputs encloses the real result.
class Ival {
 public:
  explicit Ival(mpfr_prec_t prec);
  Ival(const Q& q, mpfr_prec_t prec);
  Ival(const QS& x, mpfr_prec_t prec);
  /// The double as a point interval (exact for prec ≥ 53).
  static Ival of_double(double d, mpfr_prec_t prec);
  /// [lo, hi] from two rationals, outward.
  static Ival hull(const Q& lo, const Q& hi, mpfr_prec_t prec);
  Ival(const Ival& o);
  Ival(Ival&& o) noexcept;
  Ival& operator=(const Ival& o);
  Ival& operator=(Ival&& o) noexcept;
  ~Ival();

  mpfi_ptr get() noexcept { return v_; }
  mpfi_srcptr get() const noexcept { return v_; }
  mpfr_prec_t prec() const noexcept { return mpfi_get_prec(v_); }

  bool positive() const;     ///< every point > 0
  bool negative() const;     ///< every point < 0
  bool nonnegative() const;  ///< every point ≥ 0
  bool has_zero() const;     ///< 0 ∈ interval
  bool finite() const;       ///< both ends finite (and not NaN)
  bool is_nan() const;

 private:
  mpfi_t v_;
};

Ival operator+(const Ival& a, const Ival& b);
Ival operator-(const Ival& a, const Ival& b);
Ival operator-(const Ival& a);
Ival operator*(const Ival& a, const Ival& b);
Ival operator/(const Ival& a, const Ival& b);
Ival sqr(const Ival& a);
Ival sqrt(const Ival& a);  ///< √ of the part ≥ 0
Ival abs(const Ival& a);
Ival sin(const Ival& a);
Ival cos(const Ival& a);
Ival tan(const Ival& a);
Ival atan(const Ival& a);
Ival asin(const Ival& a);  ///< of the part within [−1, 1]
Ival acos(const Ival& a);  ///< of the part within [−1, 1]
/// atan2 in (−π, π]; across the cut (x < 0, y ∋ 0) an interval around π
/// that may pass it: the angle is enclosed modulo 2π.
Ival atan2(const Ival& y, const Ival& x);
Ival pi(mpfr_prec_t prec);
/// The smallest interval holding both.
Ival join(const Ival& a, const Ival& b);
/// a widened by [−r, r] for r ≥ 0 (r's upper end is used).
Ival widen(const Ival& a, const Ival& r);
/// [0, x.hi] for an interval x ≥ 0, or x's upper end as a point-bounded interval.
Ival upper(const Ival& a);
/// max and min of two intervals (interval extensions).
Ival max(const Ival& a, const Ival& b);
Ival min(const Ival& a, const Ival& b);
/// Clamps to [lo, hi] (interval extension of the clamp).
Ival clamp(const Ival& a, const Ival& lo, const Ival& hi);

/// The enclosure of the interval, rounded outward to doubles.
Enclosure to_enclosure(const Ival& a);
/// An Ival holding an Enclosure.
Ival of_enclosure(const Enclosure& e, mpfr_prec_t prec);
/// The midpoint of the interval as a rational (exact: an MPFR value is a
/// dyadic rational).
Q mid_q(const Ival& a);
/// The upper end as a rational.
Q hi_q(const Ival& a);
Q lo_q(const Ival& a);

/// The rotation the reference works at for a double φ (numbers.hpp).
struct Rot {
  double phi = 0.0;
  unsigned bits = kDefaultBits;
  Q phi_q;  ///< φ as a rational
  Q t;      ///< tan(φ_t/2)
  Q c;      ///< cos φ_t
  Q s;      ///< sin φ_t
  bool exact = true;
  Ival delta;    ///< [0, δ], δ ≥ |φ_t − φ| (mod 2π)
  Ival cos_phi;  ///< cos φ at the double φ
  Ival sin_phi;  ///< sin φ at the double φ
  Rot();
};

/// The rotation for φ at `bits` (bits < kMinBits is raised to kMinBits).
Rot rotation(double phi, unsigned bits);
/// R(φ_t)·p and R(φ_t)ᵀ·p, exactly.
Q2 rotate(const Rot& r, const Q2& p);
Q2 rotate_inverse(const Rot& r, const Q2& p);
/// The working precision for `bits`.
mpfr_prec_t working_prec(unsigned bits);

/// The rational direction R(θ)·v for the rational τ = tan(θ/2): exact.
Q2 rotate_by_tan(const Q& tau, const Q2& v);

}  // namespace detail
}  // namespace online
}  // namespace gur::exact
