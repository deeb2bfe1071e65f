// The comparisons of check.hpp: exact, with a rational fallback for the
// Euclidean distances that floating point cannot decide.
#include "gur/compare/check.hpp"

#include <gmp.h>

#include <algorithm>
#include <cmath>

#include "gur/fast/detail/expansion.hpp"
#include "gur/fast/midrad.hpp"

namespace gur::compare {

const char* to_string(Outcome o) noexcept {
  switch (o) {
    case Outcome::certified:
      return "certified";
    case Outcome::uncertain:
      return "uncertain";
    case Outcome::violation:
      return "violation";
    case Outcome::undecided:
      return "undecided";
  }
  return "unknown";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One step up / down (std::nextafter): the interval module's directed
// rounding of one rounded-to-nearest result.
using fast::mr::step_down;
using fast::mr::step_up;

int rank(Outcome o) noexcept {
  switch (o) {
    case Outcome::certified:
      return 0;
    case Outcome::uncertain:
      return 1;
    case Outcome::undecided:
      return 2;
    case Outcome::violation:
      return 3;
  }
  return 3;
}

// a − b = s + t exactly (fast::eft::two_diff; no overflow for the
// magnitudes compared here, which are checked finite by the callers).
using fast::eft::two_diff;

// a − b rounded up (exactly a − b when that is a double).
double difference_up(double a, double b) noexcept {
  const fast::eft::Pair d = two_diff(a, b);
  return d.lo > 0.0 ? step_up(d.hi) : d.hi;
}

// An upper bound on |v − y| over y ∈ [lo, hi]: max(hi − v, v − lo), rounded up.
double farthest(double v, const exact::Enclosure& x) noexcept {
  return std::max(difference_up(x.hi, v), difference_up(v, x.lo));
}

// Rational arithmetic for the undecidable corner of check_point: exact
// squared distances of doubles.
class Rational {
 public:
  Rational() { mpq_init(q_); }
  explicit Rational(double d) {
    mpq_init(q_);
    mpq_set_d(q_, d);  // exact for a finite double
  }
  ~Rational() { mpq_clear(q_); }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
  mpq_ptr get() { return q_; }
  mpq_srcptr get() const { return q_; }

 private:
  mpq_t q_;
};

// The refined ends lo + lo_tail and hi + hi_tail of an enclosure
// (exact::Enclosure), exactly.
void refined_ends(const exact::Enclosure& x, Rational& lo, Rational& hi) {
  Rational lt(x.lo_tail), ht(x.hi_tail);
  mpq_set_d(lo.get(), x.lo);
  mpq_add(lo.get(), lo.get(), lt.get());
  mpq_set_d(hi.get(), x.hi);
  mpq_add(hi.get(), hi.get(), ht.get());
}

bool has_tails(const exact::Enclosure& x) noexcept { return x.lo_tail != 0.0 || x.hi_tail != 0.0; }

// (a − p)², exactly, into out.
void square_of_difference(mpq_srcptr a, double p, Rational& out) {
  Rational qp(p);
  mpq_sub(out.get(), a, qp.get());
  mpq_mul(out.get(), out.get(), out.get());
}

// The larger of (hi − p)², (p − lo)², exactly: the farthest point of the
// enclosure (refined ends).
void farthest_square(double p, const exact::Enclosure& x, Rational& out) {
  Rational lo, hi, s1, s2;
  refined_ends(x, lo, hi);
  square_of_difference(hi.get(), p, s1);
  square_of_difference(lo.get(), p, s2);
  mpq_set(out.get(), mpq_cmp(s1.get(), s2.get()) >= 0 ? s1.get() : s2.get());
}

// The square of the distance from p to the enclosure (refined ends), exactly.
void nearest_square(double p, const exact::Enclosure& x, Rational& out) {
  Rational lo, hi, qp(p);
  refined_ends(x, lo, hi);
  if (mpq_cmp(qp.get(), lo.get()) < 0) {
    square_of_difference(lo.get(), p, out);
  } else if (mpq_cmp(qp.get(), hi.get()) > 0) {
    square_of_difference(hi.get(), p, out);
  } else {
    mpq_set_ui(out.get(), 0, 1);
  }
}

// π and 2π to 39 decimals: p/10³⁹ < value < (p + 1)/10³⁹.
constexpr const char* kPiDigits = "3141592653589793238462643383279502884197";
constexpr const char* kTwoPiDigits = "6283185307179586476925286766559005768394";
constexpr const char* kScale = "1000000000000000000000000000000000000000";

// [lo, hi] ∋ the period (π or 2π), rationally.
void period_bounds(Period p, Rational& lo, Rational& hi) {
  Rational scale;
  mpq_set_str(scale.get(), kScale, 10);
  mpz_set_str(mpq_numref(lo.get()), p == Period::pi ? kPiDigits : kTwoPiDigits, 10);
  mpz_set_ui(mpq_denref(lo.get()), 1);
  mpq_div(lo.get(), lo.get(), scale.get());
  Rational step;
  mpq_set_ui(step.get(), 1, 1);
  mpq_div(step.get(), step.get(), scale.get());
  mpq_add(hi.get(), lo.get(), step.get());
}

// max(hi − v, v − lo) over err, for the ratio of a rational comparison
// (approximate: rounded to double; err = 0 gives 0 or +∞).
double rational_ratio(double v, double err, mpq_srcptr lo, mpq_srcptr hi) {
  Rational qv(v), a, b;
  mpq_sub(a.get(), hi, qv.get());
  mpq_sub(b.get(), qv.get(), lo);
  const double d = std::max(mpq_get_d(a.get()), mpq_get_d(b.get()));
  if (err > 0.0) return d / err;
  return d <= 0.0 ? 0.0 : kInf;
}

// v ± err against the rational enclosure [lo, hi].
Outcome rational_outcome(double v, double err, mpq_srcptr lo, mpq_srcptr hi) {
  Rational qv(v), qe(err), t;
  // certified: hi − v ≤ err and v − lo ≤ err.
  mpq_sub(t.get(), hi, qv.get());
  const bool hi_in = mpq_cmp(t.get(), qe.get()) <= 0;
  mpq_sub(t.get(), qv.get(), lo);
  const bool lo_in = mpq_cmp(t.get(), qe.get()) <= 0;
  if (hi_in && lo_in) return Outcome::certified;
  // violation: lo − v > err or v − hi > err.
  mpq_sub(t.get(), lo, qv.get());
  const bool above = mpq_cmp(t.get(), qe.get()) > 0;
  mpq_sub(t.get(), qv.get(), hi);
  const bool below = mpq_cmp(t.get(), qe.get()) > 0;
  return above || below ? Outcome::violation : Outcome::undecided;
}

// x + k·P (P the period; k = 0: x itself), as rational bounds from x's
// refined ends.
void shifted_rational(const exact::Enclosure& x, int k, Period p, Rational& lo, Rational& hi) {
  Rational plo, phi, kq;
  period_bounds(p, plo, phi);
  mpq_set_si(kq.get(), k, 1);
  Rational mlo, mhi;
  mpq_mul(mlo.get(), kq.get(), k >= 0 ? plo.get() : phi.get());
  mpq_mul(mhi.get(), kq.get(), k >= 0 ? phi.get() : plo.get());
  Rational xlo, xhi;
  refined_ends(x, xlo, xhi);
  mpq_add(lo.get(), xlo.get(), mlo.get());
  mpq_add(hi.get(), xhi.get(), mhi.get());
}

bool finite_enclosure(const exact::Enclosure& x) noexcept {
  return std::isfinite(x.lo) && std::isfinite(x.hi) && x.lo <= x.hi;
}

}  // namespace

bool difference_at_most(double a, double b, double c) noexcept {
  const auto [s, t] = two_diff(a, b);
  // s is a − b rounded to nearest: if s < c then a − b < c, since a − b is
  // nearer s than the next double above s, which is ≤ c.
  return s < c || (s == c && t <= 0.0);
}

exact::Enclosure shift(const exact::Enclosure& x, int k, Period period) noexcept {
  if (k == 0 || period == Period::none) return x;
  const exact::Enclosure p = period == Period::pi ? kPi : kTwoPi;
  // k·p.lo and k·p.hi are exact for |k| ≤ 2 (a power of two times a double)
  // and rounded outward by one step for larger |k|.
  const double klo = k > 0 ? k * p.lo : k * p.hi;
  const double khi = k > 0 ? k * p.hi : k * p.lo;
  const bool exact_multiple = k == 1 || k == -1 || k == 2 || k == -2;
  const double mlo = exact_multiple ? klo : step_down(klo);
  const double mhi = exact_multiple ? khi : step_up(khi);
  return {step_down(x.lo + mlo), step_up(x.hi + mhi)};
}

Check check_value(double v, double err, const exact::Enclosure& x0, Period period) {
  if (!(err < kInf) || std::isnan(err)) return {Outcome::uncertain, kNaN};
  if (!std::isfinite(v) || err < 0.0) return {Outcome::violation, kInf};
  if (!finite_enclosure(x0)) return {Outcome::undecided, kNaN};
  exact::Enclosure x = x0;
  int k = 0;
  if (period != Period::none) {
    const double p = period == Period::pi ? kPi.lo : kTwoPi.lo;
    // An enclosure as wide as the period says nothing modulo the period.
    if (x.hi - x.lo >= p) return {Outcome::undecided, kNaN};
    const double mid = 0.5 * x.lo + 0.5 * x.hi;
    const double kd = std::nearbyint((v - mid) / p);
    if (std::fabs(kd) > 64.0) return {Outcome::undecided, kNaN};
    k = static_cast<int>(kd);
    x = shift(x, k, period);
  }
  const double dmax = farthest(v, x);
  const double ratio = err > 0.0 ? dmax / err : (x.lo == v && x.hi == v ? 0.0 : kInf);
  // certified: hi − v ≤ err and v − lo ≤ err, exactly.
  if (difference_at_most(x.hi, v, err) && difference_at_most(v, x.lo, err)) {
    return {Outcome::certified, std::min(ratio, 1.0)};
  }
  // violation: lo − v > err or v − hi > err, exactly.
  if (!difference_at_most(x.lo, v, err) || !difference_at_most(v, x.hi, err)) {
    return {Outcome::violation, std::max(ratio, step_up(1.0))};
  }
  if (k != 0 || has_tails(x0)) {
    // The shift by k periods widened the enclosure by rounding, or the
    // enclosure is finer than its double ends: redo it with rational bounds
    // on the period and the refined ends.
    Rational lo, hi;
    shifted_rational(x0, k, period, lo, hi);
    const Outcome o = rational_outcome(v, err, lo.get(), hi.get());
    const double rr = rational_ratio(v, err, lo.get(), hi.get());
    if (o == Outcome::certified) return {o, std::min(rr, 1.0)};
    if (o == Outcome::violation) return {o, std::max(rr, step_up(1.0))};
  }
  return {Outcome::undecided, ratio};
}

Check check_multiple_of_pi(double v, double err, int k) {
  if (!(err < kInf) || std::isnan(err)) return {Outcome::uncertain, kNaN};
  if (!std::isfinite(v) || err < 0.0) return {Outcome::violation, kInf};
  Rational lo, hi;
  shifted_rational({0.0, 0.0}, k, Period::pi, lo, hi);
  const double ratio = rational_ratio(v, err, lo.get(), hi.get());
  const Outcome o = rational_outcome(v, err, lo.get(), hi.get());
  if (o == Outcome::certified) return {o, std::min(ratio, 1.0)};
  if (o == Outcome::violation) return {o, std::max(ratio, step_up(1.0))};
  return {o, ratio};
}

Check check_fine(double v, double err, const FineEnclosure& x) {
  if (!(err < kInf) || std::isnan(err)) return {Outcome::uncertain, kNaN};
  if (!std::isfinite(v) || err < 0.0) return {Outcome::violation, kInf};
  if (!std::isfinite(x.lo_hi) || !std::isfinite(x.hi_hi)) return {Outcome::undecided, kNaN};
  Rational lo(x.lo_hi), lo2(x.lo_lo), hi(x.hi_hi), hi2(x.hi_lo);
  mpq_add(lo.get(), lo.get(), lo2.get());
  mpq_add(hi.get(), hi.get(), hi2.get());
  const double ratio = rational_ratio(v, err, lo.get(), hi.get());
  const Outcome o = rational_outcome(v, err, lo.get(), hi.get());
  if (o == Outcome::certified) {
    // An exact match with err = 0 has ratio 0.
    return {o, err > 0.0 ? std::min(ratio, 1.0) : 0.0};
  }
  if (o == Outcome::violation) return {o, std::max(ratio, step_up(1.0))};
  return {o, ratio};
}

Check either(const Check& a, const Check& b, bool& contradiction) {
  const bool ac = a.outcome == Outcome::certified, bc = b.outcome == Outcome::certified;
  const bool av = a.outcome == Outcome::violation, bv = b.outcome == Outcome::violation;
  contradiction = (ac && bv) || (av && bc);
  if (ac && bc) return a.ratio <= b.ratio ? a : b;
  if (ac || bc) return ac ? a : b;
  if (av || bv) return av ? a : b;
  if (a.outcome == Outcome::uncertain) return a;
  return b.outcome == Outcome::uncertain ? b : a;
}

Check check_point(fast::Vec2 p, double err, const exact::EnclosedPoint& x) {
  if (!(err < kInf) || std::isnan(err)) return {Outcome::uncertain, kNaN};
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || err < 0.0) return {Outcome::violation, kInf};
  if (!finite_enclosure(x.x) || !finite_enclosure(x.y)) return {Outcome::undecided, kNaN};
  // Upper bound of the farthest distance, lower bound of the nearest one.
  const double fx = farthest(p.x, x.x), fy = farthest(p.y, x.y);
  const double dmax = step_up(std::sqrt(step_up(step_up(fx * fx) + step_up(fy * fy))));
  auto gap = [](double v, const exact::Enclosure& e) {
    if (v < e.lo) return std::max(0.0, step_down(e.lo - v));
    if (v > e.hi) return std::max(0.0, step_down(v - e.hi));
    return 0.0;
  };
  const double nx = gap(p.x, x.x), ny = gap(p.y, x.y);
  const double dmin = std::max(
      0.0, step_down(std::sqrt(std::max(0.0, step_down(step_down(nx * nx) + step_down(ny * ny))))));
  const bool point = x.x.lo == p.x && x.x.hi == p.x && x.y.lo == p.y && x.y.hi == p.y;
  const double ratio = err > 0.0 ? dmax / err : (point ? 0.0 : kInf);
  if (dmax <= err) return {Outcome::certified, std::min(ratio, 1.0)};
  if (dmin > err) return {Outcome::violation, std::max(ratio, step_up(1.0))};
  // Floating point cannot tell: decide with rationals.
  Rational e2(err);
  mpq_mul(e2.get(), e2.get(), e2.get());
  Rational a, b, sum;
  farthest_square(p.x, x.x, a);
  farthest_square(p.y, x.y, b);
  mpq_add(sum.get(), a.get(), b.get());
  if (mpq_cmp(sum.get(), e2.get()) <= 0) {
    const double r = err > 0.0 ? std::sqrt(mpq_get_d(sum.get())) / err : 0.0;
    return {Outcome::certified, std::min(r, 1.0)};
  }
  nearest_square(p.x, x.x, a);
  nearest_square(p.y, x.y, b);
  mpq_add(sum.get(), a.get(), b.get());
  if (mpq_cmp(sum.get(), e2.get()) > 0) return {Outcome::violation, std::max(ratio, step_up(1.0))};
  return {Outcome::undecided, ratio};
}

Check check_components(fast::Vec2 p, double err, const exact::EnclosedPoint& x) {
  return worse(check_value(p.x, err, x.x), check_value(p.y, err, x.y));
}

Check check_decision(bool float_uncertain, bool exact_decided, bool equal) {
  if (float_uncertain) return {Outcome::uncertain, kNaN};
  if (!exact_decided) return {Outcome::undecided, kNaN};
  return {equal ? Outcome::certified : Outcome::violation, kNaN};
}

Check worse(const Check& a, const Check& b) {
  Check out = rank(a.outcome) >= rank(b.outcome) ? a : b;
  if (std::isnan(a.ratio)) {
    out.ratio = b.ratio;
  } else if (std::isnan(b.ratio)) {
    out.ratio = a.ratio;
  } else {
    out.ratio = std::max(a.ratio, b.ratio);
  }
  return out;
}

}  // namespace gur::compare
