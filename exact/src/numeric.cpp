// The parts of numeric.hpp both builds of the on-line reference share (the
// MPFI intervals, the rotation) and the public vocabulary functions of
// numbers.hpp. The rationals are numeric_q.cpp's (CGAL::Gmpq) in the
// reference and numeric_twin.cpp's (double intervals) in its interval twin.
#include "numeric.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

const char* to_string(InputStatus s) noexcept {
  switch (s) {
    case InputStatus::ok:
      return "ok";
    case InputStatus::not_finite:
      return "not_finite";
    case InputStatus::negative_radius:
      return "negative_radius";
    case InputStatus::tolerance_exceeds_radius:
      return "tolerance_exceeds_radius";
    case InputStatus::degenerate_edge:
      return "degenerate_edge";
  }
  return "unknown";
}

namespace detail {

// ---------------------------------------------------------------------------
// Ival
// ---------------------------------------------------------------------------

Ival::Ival(mpfr_prec_t prec) {
  mpfi_init2(v_, prec);
  mpfi_set_ui(v_, 0);
}

Ival Ival::of_double(double d, mpfr_prec_t prec) {
  Ival r(std::max<mpfr_prec_t>(prec, 53));
  mpfi_set_d(r.v_, d);
  return r;
}

Ival Ival::hull(const Q& lo, const Q& hi, mpfr_prec_t prec) {
  Ival a(lo, prec);
  Ival b(hi, prec);
  return join(a, b);
}

Ival::Ival(const Ival& o) {
  mpfi_init2(v_, o.prec());
  mpfi_set(v_, o.v_);
}

Ival::Ival(Ival&& o) noexcept {
  mpfi_init2(v_, MPFR_PREC_MIN);
  mpfi_swap(v_, o.v_);
}

Ival& Ival::operator=(const Ival& o) {
  if (this != &o) {
    mpfi_set_prec(v_, o.prec());
    mpfi_set(v_, o.v_);
  }
  return *this;
}

Ival& Ival::operator=(Ival&& o) noexcept {
  if (this != &o) mpfi_swap(v_, o.v_);
  return *this;
}

Ival::~Ival() { mpfi_clear(v_); }

bool Ival::positive() const { return mpfi_is_strictly_pos(v_) > 0; }
bool Ival::negative() const { return mpfi_is_strictly_neg(v_) > 0; }
bool Ival::nonnegative() const { return mpfi_is_nonneg(v_) > 0; }
bool Ival::has_zero() const { return mpfi_has_zero(v_) > 0; }
bool Ival::finite() const { return mpfi_bounded_p(v_) > 0; }
bool Ival::is_nan() const { return mpfi_nan_p(v_) != 0; }

namespace {
mpfr_prec_t pmax(const Ival& a, const Ival& b) { return std::max(a.prec(), b.prec()); }
}  // namespace

Ival operator+(const Ival& a, const Ival& b) {
  Ival r(pmax(a, b));
  mpfi_add(r.get(), a.get(), b.get());
  return r;
}
Ival operator-(const Ival& a, const Ival& b) {
  Ival r(pmax(a, b));
  mpfi_sub(r.get(), a.get(), b.get());
  return r;
}
Ival operator-(const Ival& a) {
  Ival r(a.prec());
  mpfi_neg(r.get(), a.get());
  return r;
}
Ival operator*(const Ival& a, const Ival& b) {
  Ival r(pmax(a, b));
  mpfi_mul(r.get(), a.get(), b.get());
  return r;
}
Ival operator/(const Ival& a, const Ival& b) {
  Ival r(pmax(a, b));
  mpfi_div(r.get(), a.get(), b.get());
  return r;
}
Ival sqr(const Ival& a) {
  Ival r(a.prec());
  mpfi_sqr(r.get(), a.get());
  return r;
}

namespace {
// a ∩ [lo, hi]; an empty intersection gives the nearer end.
Ival clip(const Ival& a, long lo, long hi) {
  Ival r(a);
  mpfr_t l, h;
  mpfr_init2(l, a.prec());
  mpfr_init2(h, a.prec());
  mpfi_get_left(l, a.get());
  mpfi_get_right(h, a.get());
  if (mpfr_cmp_si(l, lo) < 0) mpfr_set_si(l, lo, MPFR_RNDD);
  if (mpfr_cmp_si(h, hi) > 0) mpfr_set_si(h, hi, MPFR_RNDU);
  if (mpfr_cmp(l, h) > 0) mpfr_set(l, h, MPFR_RNDD);
  mpfi_interv_fr(r.get(), l, h);
  mpfr_clear(l);
  mpfr_clear(h);
  return r;
}
}  // namespace

Ival sqrt(const Ival& a) {
  mpfr_t l, h;
  mpfr_init2(l, a.prec());
  mpfr_init2(h, a.prec());
  mpfi_get_left(l, a.get());
  mpfi_get_right(h, a.get());
  if (mpfr_sgn(l) < 0) mpfr_set_zero(l, 1);
  if (mpfr_sgn(h) < 0) mpfr_set_zero(h, 1);
  Ival c(a.prec());
  mpfi_interv_fr(c.get(), l, h);
  mpfr_clear(l);
  mpfr_clear(h);
  Ival r(a.prec());
  mpfi_sqrt(r.get(), c.get());
  return r;
}
Ival abs(const Ival& a) {
  Ival r(a.prec());
  mpfi_abs(r.get(), a.get());
  return r;
}
Ival sin(const Ival& a) {
  Ival r(a.prec());
  mpfi_sin(r.get(), a.get());
  return r;
}
Ival cos(const Ival& a) {
  Ival r(a.prec());
  mpfi_cos(r.get(), a.get());
  return r;
}
Ival tan(const Ival& a) {
  Ival r(a.prec());
  mpfi_tan(r.get(), a.get());
  return r;
}
Ival atan(const Ival& a) {
  Ival r(a.prec());
  mpfi_atan(r.get(), a.get());
  return r;
}
Ival asin(const Ival& a) {
  Ival c = clip(a, -1, 1);
  Ival r(a.prec());
  mpfi_asin(r.get(), c.get());
  return r;
}
Ival acos(const Ival& a) {
  Ival c = clip(a, -1, 1);
  Ival r(a.prec());
  mpfi_acos(r.get(), c.get());
  return r;
}
Ival atan2(const Ival& y, const Ival& x) {
  Ival r(pmax(y, x));
  if (x.negative() && y.has_zero()) {
    // Across the cut at ±π: π + atan2(−y, −x), an enclosure around π that
    // may pass it (angles are enclosed modulo 2π).
    Ival ny = -y;
    Ival nx = -x;
    mpfi_atan2(r.get(), ny.get(), nx.get());
    return r + pi(r.prec());
  }
  mpfi_atan2(r.get(), y.get(), x.get());
  return r;
}
Ival pi(mpfr_prec_t prec) {
  Ival r(prec);
  mpfi_const_pi(r.get());
  return r;
}
Ival join(const Ival& a, const Ival& b) {
  Ival r(pmax(a, b));
  mpfi_union(r.get(), a.get(), b.get());
  return r;
}
Ival widen(const Ival& a, const Ival& rad) {
  Ival r(pmax(a, rad));
  mpfr_t h;
  mpfr_init2(h, rad.prec());
  mpfi_get_right(h, rad.get());
  mpfr_abs(h, h, MPFR_RNDU);
  Ival w(rad.prec());
  mpfr_t nh;
  mpfr_init2(nh, rad.prec());
  mpfr_neg(nh, h, MPFR_RNDD);
  mpfi_interv_fr(w.get(), nh, h);
  mpfi_add(r.get(), a.get(), w.get());
  mpfr_clear(h);
  mpfr_clear(nh);
  return r;
}
Ival upper(const Ival& a) {
  Ival r(a.prec());
  mpfr_t h, z;
  mpfr_init2(h, a.prec());
  mpfr_init2(z, a.prec());
  mpfi_get_right(h, a.get());
  mpfr_set_zero(z, 1);
  mpfi_interv_fr(r.get(), z, h);
  mpfr_clear(h);
  mpfr_clear(z);
  return r;
}

namespace {
void ends(const Ival& a, mpfr_t l, mpfr_t h) {
  mpfr_init2(l, a.prec());
  mpfr_init2(h, a.prec());
  mpfi_get_left(l, a.get());
  mpfi_get_right(h, a.get());
}
}  // namespace

Ival max(const Ival& a, const Ival& b) {
  mpfr_t al, ah, bl, bh;
  ends(a, al, ah);
  ends(b, bl, bh);
  Ival r(pmax(a, b));
  mpfr_t l, h;
  mpfr_init2(l, r.prec());
  mpfr_init2(h, r.prec());
  mpfr_max(l, al, bl, MPFR_RNDD);
  mpfr_max(h, ah, bh, MPFR_RNDU);
  mpfi_interv_fr(r.get(), l, h);
  for (mpfr_ptr p : {al, ah, bl, bh, l, h}) mpfr_clear(p);
  return r;
}

Ival min(const Ival& a, const Ival& b) {
  mpfr_t al, ah, bl, bh;
  ends(a, al, ah);
  ends(b, bl, bh);
  Ival r(pmax(a, b));
  mpfr_t l, h;
  mpfr_init2(l, r.prec());
  mpfr_init2(h, r.prec());
  mpfr_min(l, al, bl, MPFR_RNDD);
  mpfr_min(h, ah, bh, MPFR_RNDU);
  mpfi_interv_fr(r.get(), l, h);
  for (mpfr_ptr p : {al, ah, bl, bh, l, h}) mpfr_clear(p);
  return r;
}

Ival clamp(const Ival& a, const Ival& lo, const Ival& hi) { return min(max(a, lo), hi); }

Enclosure to_enclosure(const Ival& a) {
  mpfr_t l, h;
  ends(a, l, h);
  Enclosure e;
  if (mpfr_nan_p(l) || mpfr_nan_p(h)) {
    e.lo = -HUGE_VAL;
    e.hi = HUGE_VAL;
  } else {
    e.lo = mpfr_get_d(l, MPFR_RNDD);
    e.hi = mpfr_get_d(h, MPFR_RNDU);
    // The tails, each rounded toward the inside of the real ends' side:
    // lo + lo_tail ≤ l and hi + hi_tail ≥ h (l − lo ≥ 0 rounded down twice,
    // h − hi ≤ 0 rounded up twice).
    if (std::isfinite(e.lo) && std::isfinite(e.hi)) {
      mpfr_t r;
      mpfr_init2(r, std::max(mpfr_get_prec(l), mpfr_get_prec(h)));
      mpfr_sub_d(r, l, e.lo, MPFR_RNDD);
      e.lo_tail = std::max(0.0, mpfr_get_d(r, MPFR_RNDD));
      mpfr_sub_d(r, h, e.hi, MPFR_RNDU);
      e.hi_tail = std::min(0.0, mpfr_get_d(r, MPFR_RNDU));
      mpfr_clear(r);
    }
  }
  mpfr_clear(l);
  mpfr_clear(h);
  return e;
}

Ival of_enclosure(const Enclosure& e, mpfr_prec_t prec) {
  Ival r(std::max<mpfr_prec_t>(prec, 53));
  if (e.lo_tail == 0.0 && e.hi_tail == 0.0) {
    mpfi_interv_d(r.get(), e.lo, e.hi);
    return r;
  }
  // [lo + lo_tail, hi + hi_tail], each sum rounded outward.
  mpfr_t l, h;
  mpfr_init2(l, mpfi_get_prec(r.get()));
  mpfr_init2(h, mpfi_get_prec(r.get()));
  mpfr_set_d(l, e.lo, MPFR_RNDD);
  mpfr_add_d(l, l, e.lo_tail, MPFR_RNDD);
  mpfr_set_d(h, e.hi, MPFR_RNDU);
  mpfr_add_d(h, h, e.hi_tail, MPFR_RNDU);
  mpfi_interv_fr(r.get(), l, h);
  mpfr_clear(l);
  mpfr_clear(h);
  return r;
}
// ---------------------------------------------------------------------------
// Orientation
// ---------------------------------------------------------------------------

mpfr_prec_t working_prec(unsigned bits) {
  return static_cast<mpfr_prec_t>(std::max(bits, kMinBits)) + 16;
}

Rot::Rot() : delta(64), cos_phi(64), sin_phi(64) {}

namespace {

Rot compute_rotation(double phi, unsigned bits);

}  // namespace

// rotation() is a pure function of (φ, bits), and the cross-check asks for
// the same φ_o over and over (every reference function of one observation
// places its features at it): the last few rotations of this thread are
// kept, keyed by φ's bit pattern and the precision, and returned as copies
// of what compute_rotation() gave, so the results are the same as without
// the cache.
Rot rotation(double phi, unsigned bits) {
  if (!std::isfinite(phi)) throw std::invalid_argument("gur::exact: a non-finite orientation");
  bits = std::max(bits, kMinBits);
  struct Entry {
    std::uint64_t key = 0;
    unsigned bits = 0;
    Rot rot;
  };
  constexpr std::size_t kEntries = 8;
  thread_local std::array<Entry, kEntries> cache;
  thread_local std::size_t next = 0;
  const auto key = std::bit_cast<std::uint64_t>(phi);
  for (const Entry& e : cache) {
    if (e.bits == bits && e.key == key) return e.rot;
  }
  Entry& e = cache[next];
  next = (next + 1) % kEntries;
  e.rot = compute_rotation(phi, bits);
  e.key = key;
  e.bits = bits;
  return e.rot;
}

namespace {

Rot compute_rotation(double phi, unsigned bits) {
  const mpfr_prec_t p = working_prec(bits);
  Rot r;
  r.phi = phi;
  r.bits = bits;
  r.phi_q = to_q(phi);
  const Ival phi_iv = Ival::of_double(phi, p);
  r.cos_phi = cos(phi_iv);
  r.sin_phi = sin(phi_iv);
  if (phi == 0.0) {
    r.t = Q(0);
    r.c = Q(1);
    r.s = Q(0);
    r.exact = true;
    r.delta = Ival(Q(0), p);
    r.cos_phi = Ival(Q(1), p);
    r.sin_phi = Ival(Q(0), p);
    return r;
  }
  // t = tan(φ/2) rounded to `bits` significant bits. φ/2 is exact in binary.
  // The enclosure of tan(φ/2) is computed with extra precision; near an
  // asymptote (φ close to an odd multiple of π) it may come out unbounded,
  // and the precision is raised until it does not.
  mpfr_prec_t q = p + 64;
  for (;; q *= 2) {
    Ival half = Ival::of_double(phi, q);
    mpfi_div_2ui(half.get(), half.get(), 1);
    const Ival tn = tan(half);
    if (!tn.finite()) {
      if (q > (1 << 20)) throw std::runtime_error("gur::exact: tan(φ/2) does not converge");
      raising_precision();
      continue;
    }
#if defined(GUR_EXACT_TWIN)
    // The twin's t is the interval of tan(φ/2) itself: everything "at φ_t"
    // then encloses its value at φ, and δ = 0.
    r.t = Q::hull(lo_q(tn).inf(), hi_q(tn).sup());
    r.delta = Ival(Q(0), p);
    break;
#endif
    mpfr_t mid;
    mpfr_init2(mid, rotation_bits(bits));
    mpfr_t m2;
    mpfr_init2(m2, q + 2);
    mpfi_mid(m2, tn.get());
    mpfr_set(mid, m2, MPFR_RNDN);
    r.t = exact_q(mid);
    mpfr_clear(mid);
    mpfr_clear(m2);
    // |t − tan(φ/2)| ≤ max(t − lo, hi − t); |2atan t − 2atan t*| = 2|Δt|/(1 + ξ²)
    // for some ξ between them, and 1 + ξ² ≥ 1 + min over the hull of t and
    // the enclosure.
    const Ival tq(r.t, q);
    const Ival hull_t = join(tn, tq);
    const Ival diff = abs(hull_t - tq);
    const Ival bound = (Ival(Q(2), q) * upper(diff)) / (Ival(Q(1), q) + sqr(hull_t));
    r.delta = upper(bound);
    break;
  }
  const Q t2 = r.t * r.t;
  r.c = (Q(1) - t2) / (Q(1) + t2);
  r.s = (Q(2) * r.t) / (Q(1) + t2);
  r.exact = false;
  return r;
}

}  // namespace

Q2 rotate(const Rot& r, const Q2& p) { return {r.c * p.x - r.s * p.y, r.s * p.x + r.c * p.y}; }

Q2 rotate_inverse(const Rot& r, const Q2& p) {
  return {r.c * p.x + r.s * p.y, -r.s * p.x + r.c * p.y};
}

Q2 rotate_by_tan(const Q& tau, const Q2& v) {
  const Q t2 = tau * tau;
  const Q c = (Q(1) - t2) / (Q(1) + t2);
  const Q s = (Q(2) * tau) / (Q(1) + t2);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

}  // namespace detail

// ---------------------------------------------------------------------------
// numbers.hpp
// ---------------------------------------------------------------------------

Orientation orientation(double phi, unsigned bits) {
  const detail::Rot r = detail::rotation(phi, bits);
  Orientation o;
  o.phi = phi;
  o.bits = r.bits;
  o.t = detail::str(r.t);
  o.cos = detail::str(r.c);
  o.sin = detail::str(r.s);
  o.delta = detail::to_enclosure(r.delta).hi;
  o.exact = r.exact;
  return o;
}

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact