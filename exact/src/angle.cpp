// φ mod 2π and the words of 1/(2π) by MPFR (angle.hpp).
#include <gmp.h>
#include <mpfr.h>

#include <cmath>
#include <stdexcept>

#include "gur/exact/angle.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

namespace {

constexpr mpfr_prec_t kReducePrec = 1600;

struct Fr {
  mpfr_t v;
  explicit Fr(mpfr_prec_t p) { mpfr_init2(v, p); }
  ~Fr() { mpfr_clear(v); }
  Fr(const Fr&) = delete;
  Fr& operator=(const Fr&) = delete;
};

struct Z {
  mpz_t v;
  Z() { mpz_init(v); }
  ~Z() { mpz_clear(v); }
  Z(const Z&) = delete;
  Z& operator=(const Z&) = delete;
};

// floor(x·2^shift) into z (x·2^shift is exact: a power-of-two scaling).
void floor_scaled(Z& z, const Fr& x, unsigned long shift, mpfr_prec_t p) {
  Fr s(p);
  mpfr_mul_2ui(s.v, x.v, shift, MPFR_RNDN);
  mpfr_get_z(z.v, s.v, MPFR_RNDD);
}

std::vector<std::uint64_t> words_of(const Z& z, std::size_t n) {
  std::vector<std::uint64_t> out(n, 0);
  Z t;
  mpz_set(t.v, z.v);
  for (std::size_t j = n; j-- > 0;) {
    out[j] = static_cast<std::uint64_t>(mpz_getlimbn(t.v, 0));
    mpz_fdiv_q_2exp(t.v, t.v, 64);
  }
  return out;
}

// x reduced to [−π, π] (a two_pi of the same precision).
void reduce(Fr& x, const Fr& two_pi) {
  Fr q(kReducePrec);
  mpfr_div(q.v, x.v, two_pi.v, MPFR_RNDN);
  mpfr_round(q.v, q.v);  // k, exact: |k| < 2^1022 fits in 1600 bits
  Fr kp(kReducePrec);
  mpfr_mul(kp.v, q.v, two_pi.v, MPFR_RNDN);
  mpfr_sub(x.v, x.v, kp.v, MPFR_RNDN);
}

}  // namespace

std::vector<std::uint64_t> certified_inv_two_pi_words(std::size_t n) {
  static_assert(sizeof(mp_limb_t) == 8, "64-bit GMP limbs");
  const mpfr_prec_t p = static_cast<mpfr_prec_t>(64 * n + 128);
  Fr lo(p), hi(p), c_lo(p), c_hi(p);
  mpfr_const_pi(lo.v, MPFR_RNDD);  // lo ≤ π ≤ hi
  mpfr_const_pi(hi.v, MPFR_RNDU);
  mpfr_mul_2ui(lo.v, lo.v, 1, MPFR_RNDN);  // exact
  mpfr_mul_2ui(hi.v, hi.v, 1, MPFR_RNDN);
  mpfr_ui_div(c_lo.v, 1, hi.v, MPFR_RNDD);  // c_lo ≤ 1/(2π) ≤ c_hi
  mpfr_ui_div(c_hi.v, 1, lo.v, MPFR_RNDU);
  Z a, b;
  floor_scaled(a, c_lo, 64 * n, p);
  floor_scaled(b, c_hi, 64 * n, p);
  if (mpz_cmp(a.v, b.v) != 0) throw std::runtime_error("1/(2π): the enclosure is too wide");
  return words_of(a, n);
}

std::array<std::uint64_t, 2> certified_two_pi_words() {
  const mpfr_prec_t p = 256;
  Fr lo(p), hi(p);
  mpfr_const_pi(lo.v, MPFR_RNDD);
  mpfr_const_pi(hi.v, MPFR_RNDU);
  Z a, b;
  floor_scaled(a, lo, 126, p);  // 2π·2^125 = π·2^126
  floor_scaled(b, hi, 126, p);
  if (mpz_cmp(a.v, b.v) != 0) throw std::runtime_error("2π: the enclosure is too wide");
  const std::vector<std::uint64_t> w = words_of(a, 2);
  return {w[0], w[1]};
}

double reduce_two_pi(double phi) {
  if (!std::isfinite(phi)) throw std::invalid_argument("reduce_two_pi: phi is not finite");
  Fr two_pi(kReducePrec), x(kReducePrec);
  mpfr_const_pi(two_pi.v, MPFR_RNDN);
  mpfr_mul_2ui(two_pi.v, two_pi.v, 1, MPFR_RNDN);
  mpfr_set_d(x.v, phi, MPFR_RNDN);  // exact
  reduce(x, two_pi);
  return mpfr_get_d(x.v, MPFR_RNDN);
}

double reduction_error(double phi, double r) {
  if (!std::isfinite(phi) || !std::isfinite(r)) return HUGE_VAL;
  Fr two_pi(kReducePrec), x(kReducePrec), d(kReducePrec);
  mpfr_const_pi(two_pi.v, MPFR_RNDN);
  mpfr_mul_2ui(two_pi.v, two_pi.v, 1, MPFR_RNDN);
  mpfr_set_d(x.v, phi, MPFR_RNDN);  // exact
  reduce(x, two_pi);                // within 2^−570 of φ − 2πk
  mpfr_set_d(d.v, r, MPFR_RNDN);
  mpfr_sub(d.v, d.v, x.v, MPFR_RNDN);
  reduce(d, two_pi);  // r and φ − 2πk may lie on either side of ±π
  mpfr_abs(d.v, d.v, MPFR_RNDN);
  // The value is within 2^−560 of the exact distance; round up past that.
  mpfr_add_d(d.v, d.v, 0x1p-500, MPFR_RNDU);
  return mpfr_get_d(d.v, MPFR_RNDU);
}

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
