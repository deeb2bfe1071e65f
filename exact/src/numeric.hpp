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
//
// The interval twin (GUR_EXACT_TWIN; docs/certification.md, "The interval
// twin") compiles the same reference with Q a double interval
// (CGAL::Interval_nt, every operation rounded outward) and QS the interval
// of its value: every decision the code takes on them (a sign, a
// comparison, an equality) is either certain, and then the exact one, or
// throws (CGAL::Uncertain_conversion_exception, or Undecided below), so a
// twin result that comes back is the reference's, with wider enclosures.
#pragma once

#include <mpfi.h>
#include <mpfr.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#if defined(GUR_EXACT_TWIN)
#include <CGAL/Interval_nt.h>
#else
#include <CGAL/Gmpq.h>
#endif

#include "gur/exact/numbers.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {
namespace detail {

#if defined(GUR_EXACT_TWIN)
/// A double interval (CGAL::Interval_nt, each operation rounded outward)
/// whose comparisons give a bool or throw Undecided.
class IQ {
 public:
  using I = CGAL::Interval_nt<true>;
  IQ() : v_(0) {}
  IQ(int i) : v_(i) {}     // NOLINT: implicit, as Gmpq's
  IQ(double d) : v_(d) {}  // NOLINT
  explicit IQ(const I& v) : v_(v) {}
  /// [lo, hi], lo ≤ hi.
  static IQ hull(double lo, double hi) { return IQ(I(lo, hi)); }

  const I& iv() const noexcept { return v_; }
  double inf() const noexcept { return v_.inf(); }
  double sup() const noexcept { return v_.sup(); }
  bool is_point() const noexcept { return v_.is_point(); }

  friend IQ operator+(const IQ& a, const IQ& b) { return IQ(a.v_ + b.v_); }
  friend IQ operator-(const IQ& a, const IQ& b) { return IQ(a.v_ - b.v_); }
  friend IQ operator*(const IQ& a, const IQ& b) { return IQ(a.v_ * b.v_); }
  friend IQ operator/(const IQ& a, const IQ& b) { return IQ(a.v_ / b.v_); }
  friend IQ operator-(const IQ& a) { return IQ(-a.v_); }
  IQ& operator+=(const IQ& b) { return *this = *this + b; }
  IQ& operator-=(const IQ& b) { return *this = *this - b; }
  IQ& operator*=(const IQ& b) { return *this = *this * b; }
  IQ& operator/=(const IQ& b) { return *this = *this / b; }
  friend bool operator<(const IQ& a, const IQ& b) { return certain(a.v_ < b.v_); }
  friend bool operator>(const IQ& a, const IQ& b) { return certain(a.v_ > b.v_); }
  friend bool operator<=(const IQ& a, const IQ& b) { return certain(a.v_ <= b.v_); }
  friend bool operator>=(const IQ& a, const IQ& b) { return certain(a.v_ >= b.v_); }
  friend bool operator==(const IQ& a, const IQ& b) { return certain(a.v_ == b.v_); }
  friend bool operator!=(const IQ& a, const IQ& b) { return certain(a.v_ != b.v_); }

 private:
  static bool certain(CGAL::Uncertain<bool> u);
  I v_;
};
using Q = IQ;

/// The twin met a decision its intervals do not settle, or a place where
/// the reference would raise its precision: the case goes to the exact path.
class Undecided : public std::runtime_error {
 public:
  Undecided() : std::runtime_error("gur::exact: undecided in the interval twin") {}
};

inline bool IQ::certain(CGAL::Uncertain<bool> u) {
  if (!u.is_certain()) throw Undecided();
  return u.make_certain();
}
#else
using Q = CGAL::Gmpq;
#endif

/// Whether this is the interval twin's build.
#if defined(GUR_EXACT_TWIN)
inline constexpr bool kTwin = true;
#else
inline constexpr bool kTwin = false;
#endif

/// Where the reference raises its precision to decide something: nothing in
/// the reference; the twin, whose rationals more bits would not narrow,
/// throws Undecided.
inline void raising_precision() {
#if defined(GUR_EXACT_TWIN)
  throw Undecided();
#endif
}

/// num/den exactly (the twin: its enclosure).
Q ratio(long num, long den);
/// An integer nearest to q (ties up); the twin's q must be a point.
Q nearest_integer(const Q& q);
/// The exact value of an MPFR number (the twin: one of at most 53 bits).
Q exact_q(mpfr_srcptr f);
/// The precision t = tan(φ_t/2) is rounded to: `bits`, and 53 in the twin
/// (a double, so that its rational functions stay narrow intervals).
inline mpfr_prec_t rotation_bits(unsigned bits) {
#if defined(GUR_EXACT_TWIN)
  (void)bits;
  return 53;
#else
  return static_cast<mpfr_prec_t>(bits);
#endif
}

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
#if defined(GUR_EXACT_TWIN)
struct QS {
  Q v;  ///< an enclosure of a + b√k
};
#else
struct QS {
  Q a;
  Q b;
  Q k;
};
#endif
/// a of a rational x (b = 0), exactly.
Q rational_part(const QS& x);
/// Exact sign of d − C·√n (n ≥ 0).
int sign_minus_times_sqrt(const Q& d, const QS& C, const Q& n);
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

/// The reference's checks of its own constructions (the certificates of
/// β_max and of the contact vertex's estimate): x = y, x ≤ y, x ≥ 0, exactly.
/// The twin cannot decide an identity between irrationals, and asks only
/// that its enclosures do not refute it; the exact path (and --exact-only)
/// decides them exactly (docs/certification.md, "The interval twin").
bool cert_equal(const QS& x, const QS& y);
bool cert_le(const QS& x, const QS& y);
bool cert_nonneg(const QS& x);
/// Whether x and y are the same input (the keys of the caches of pure
/// functions): x == y; in the twin, the same interval bit for bit (its
/// functions are pure in the intervals).
bool identical(const Q& x, const Q& y);
inline bool identical(const Q2& x, const Q2& y) {
  return identical(x.x, y.x) && identical(x.y, y.y);
}
/// x clamped to [0, 1]: exactly; in the twin, the interval extension.
QS clamp01(const QS& x);
/// min(x, y): exactly; the twin's is the interval extension (no decision).
QS min_of(const QS& x, const QS& y);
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
}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
