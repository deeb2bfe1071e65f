// Certified rotations (rotation.hpp): interval arithmetic on MPFR numbers,
// every lower end rounded down and every upper end rounded up.
#include "rotation.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cmath>

namespace gur::compare::detail {

namespace {

constexpr mpfr_prec_t kPrec = 256;

class Real {
 public:
  Real() { mpfr_init2(x_, kPrec); }
  explicit Real(double d) : Real() { mpfr_set_d(x_, d, MPFR_RNDN); }  // exact
  ~Real() { mpfr_clear(x_); }
  Real(const Real&) = delete;
  Real& operator=(const Real&) = delete;
  mpfr_ptr get() { return x_; }
  mpfr_srcptr get() const { return x_; }

 private:
  mpfr_t x_;
};

// A closed interval of reals [lo, hi].
struct MI {
  Real lo, hi;
  MI() = default;
  MI(double a, double b) : lo(a), hi(b) {}
  explicit MI(const exact::Enclosure& e) : lo(e.lo), hi(e.hi) {}
};

// out = a·b.
void mul(MI& out, const MI& a, const MI& b) {
  Real p[4], q[4];
  const mpfr_srcptr as[2] = {a.lo.get(), a.hi.get()};
  const mpfr_srcptr bs[2] = {b.lo.get(), b.hi.get()};
  for (int i = 0; i < 4; ++i) {
    mpfr_mul(p[i].get(), as[i / 2], bs[i % 2], MPFR_RNDD);
    mpfr_mul(q[i].get(), as[i / 2], bs[i % 2], MPFR_RNDU);
  }
  mpfr_set(out.lo.get(), p[0].get(), MPFR_RNDD);
  mpfr_set(out.hi.get(), q[0].get(), MPFR_RNDU);
  for (int i = 1; i < 4; ++i) {
    mpfr_min(out.lo.get(), out.lo.get(), p[i].get(), MPFR_RNDD);
    mpfr_max(out.hi.get(), out.hi.get(), q[i].get(), MPFR_RNDU);
  }
}

// out = a + s·b, s = ±1.
void add(MI& out, const MI& a, const MI& b, int s) {
  if (s > 0) {
    mpfr_add(out.lo.get(), a.lo.get(), b.lo.get(), MPFR_RNDD);
    mpfr_add(out.hi.get(), a.hi.get(), b.hi.get(), MPFR_RNDU);
  } else {
    Real lo, hi;
    mpfr_sub(lo.get(), a.lo.get(), b.hi.get(), MPFR_RNDD);
    mpfr_sub(hi.get(), a.hi.get(), b.lo.get(), MPFR_RNDU);
    mpfr_set(out.lo.get(), lo.get(), MPFR_RNDD);
    mpfr_set(out.hi.get(), hi.get(), MPFR_RNDU);
  }
}

// c ⊇ cos([a, b]), s ⊇ sin([a, b]).
void cos_sin(mpfr_srcptr a, mpfr_srcptr b, MI& c, MI& s) {
  Real t;
  auto hull = [&](MI& out, bool cosine) {
    auto f = [&](mpfr_ptr r, mpfr_srcptr x, mpfr_rnd_t rnd) {
      if (cosine) {
        mpfr_cos(r, x, rnd);
      } else {
        mpfr_sin(r, x, rnd);
      }
    };
    f(out.lo.get(), a, MPFR_RNDD);
    f(t.get(), b, MPFR_RNDD);
    mpfr_min(out.lo.get(), out.lo.get(), t.get(), MPFR_RNDD);
    f(out.hi.get(), a, MPFR_RNDU);
    f(t.get(), b, MPFR_RNDU);
    mpfr_max(out.hi.get(), out.hi.get(), t.get(), MPFR_RNDU);
  };
  hull(c, true);
  hull(s, false);
  // The extrema: every m from ⌊a·2/π⌋ − 1 to ⌊b·2/π⌋ + 1 (the quotients are
  // approximate; the margin of one covers their rounding) is tested against
  // [a, b] with an enclosure of mπ/2, and the extremum of cos or sin there
  // joins the hull.
  Real half_pi;
  mpfr_const_pi(half_pi.get(), MPFR_RNDN);
  mpfr_div_2ui(half_pi.get(), half_pi.get(), 1, MPFR_RNDN);
  mpfr_div(t.get(), a, half_pi.get(), MPFR_RNDN);
  mpfr_floor(t.get(), t.get());
  const long ka = mpfr_get_si(t.get(), MPFR_RNDN) - 1;
  mpfr_div(t.get(), b, half_pi.get(), MPFR_RNDN);
  mpfr_floor(t.get(), t.get());
  const long kb = mpfr_get_si(t.get(), MPFR_RNDN) + 1;
  if (kb - ka > 8) {
    mpfr_set_si(c.lo.get(), -1, MPFR_RNDD);
    mpfr_set_si(c.hi.get(), 1, MPFR_RNDU);
    mpfr_set_si(s.lo.get(), -1, MPFR_RNDD);
    mpfr_set_si(s.hi.get(), 1, MPFR_RNDU);
    return;
  }
  for (long m = ka; m <= kb; ++m) {
    Real lo, hi;  // [lo, hi] ∋ mπ/2
    mpfr_const_pi(lo.get(), m >= 0 ? MPFR_RNDD : MPFR_RNDU);
    mpfr_const_pi(hi.get(), m >= 0 ? MPFR_RNDU : MPFR_RNDD);
    mpfr_mul_si(lo.get(), lo.get(), m, MPFR_RNDD);
    mpfr_mul_si(hi.get(), hi.get(), m, MPFR_RNDU);
    mpfr_div_2ui(lo.get(), lo.get(), 1, MPFR_RNDD);
    mpfr_div_2ui(hi.get(), hi.get(), 1, MPFR_RNDU);
    if (mpfr_cmp(hi.get(), a) < 0 || mpfr_cmp(lo.get(), b) > 0) continue;
    switch (((m % 4) + 4) % 4) {
      case 0:
        mpfr_set_si(c.hi.get(), 1, MPFR_RNDU);
        break;
      case 1:
        mpfr_set_si(s.hi.get(), 1, MPFR_RNDU);
        break;
      case 2:
        mpfr_set_si(c.lo.get(), -1, MPFR_RNDD);
        break;
      default:
        mpfr_set_si(s.lo.get(), -1, MPFR_RNDD);
        break;
    }
  }
}

// A real as a double-double bound: hi + lo ≤ x (down) or ≥ x (up).
void split(mpfr_srcptr x, bool down, double& hi, double& lo) {
  hi = mpfr_get_d(x, MPFR_RNDN);
  Real r;
  mpfr_sub_d(r.get(), x, hi, MPFR_RNDN);  // exact: x and hi are close
  lo = mpfr_get_d(r.get(), down ? MPFR_RNDD : MPFR_RNDU);
}

FineEnclosure fine(const MI& m) {
  FineEnclosure f;
  split(m.lo.get(), true, f.lo_hi, f.lo_lo);
  split(m.hi.get(), false, f.hi_hi, f.hi_lo);
  return f;
}

void of_fine(MI& out, const FineEnclosure& f) {
  mpfr_set_d(out.lo.get(), f.lo_hi, MPFR_RNDN);
  mpfr_add_d(out.lo.get(), out.lo.get(), f.lo_lo, MPFR_RNDD);
  mpfr_set_d(out.hi.get(), f.hi_hi, MPFR_RNDN);
  mpfr_add_d(out.hi.get(), out.hi.get(), f.hi_lo, MPFR_RNDU);
}

}  // namespace

FinePoint rotated(const exact::EnclosedPoint& n, double phi, const exact::Enclosure& beta) {
  Real a(phi), b(phi);
  mpfr_add_d(a.get(), a.get(), beta.lo, MPFR_RNDD);
  mpfr_add_d(b.get(), b.get(), beta.hi, MPFR_RNDU);
  MI c, s;
  cos_sin(a.get(), b.get(), c, s);
  const MI nx(n.x), ny(n.y);
  MI t1, t2, x, y;
  mul(t1, c, nx);
  mul(t2, s, ny);
  add(x, t1, t2, -1);
  mul(t1, s, nx);
  mul(t2, c, ny);
  add(y, t1, t2, 1);
  return {fine(x), fine(y)};
}

FineEnclosure cross(const FinePoint& a, const exact::EnclosedPoint& b) {
  MI ax, ay;
  of_fine(ax, a.x);
  of_fine(ay, a.y);
  const MI bx(b.x), by(b.y);
  MI t1, t2, r;
  mul(t1, ax, by);
  mul(t2, ay, bx);
  add(r, t1, t2, -1);
  return fine(r);
}

exact::Enclosure coarse(const FineEnclosure& f) {
  const double inf = std::numeric_limits<double>::infinity();
  return {f.lo_lo < 0.0 ? std::nextafter(f.lo_hi, -inf) : f.lo_hi,
          f.hi_lo > 0.0 ? std::nextafter(f.hi_hi, inf) : f.hi_hi};
}

exact::EnclosedPoint coarse(const FinePoint& p) { return {coarse(p.x), coarse(p.y)}; }

exact::Enclosure intersect(const exact::Enclosure& a, const exact::Enclosure& b, bool& disjoint) {
  const exact::Enclosure r{std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
  disjoint = r.lo > r.hi;
  return disjoint ? a : r;
}

exact::EnclosedPoint intersect(const exact::EnclosedPoint& a, const exact::EnclosedPoint& b,
                               bool& disjoint) {
  bool dx = false, dy = false;
  const exact::EnclosedPoint r{intersect(a.x, b.x, dx), intersect(a.y, b.y, dy)};
  disjoint = dx || dy;
  return disjoint ? a : r;
}

}  // namespace gur::compare::detail
