// libm against MPFR (libm.hpp). The only place of gur::exact that calls the
// double-precision math library, and only to measure it.
#include <mpfr.h>

#include <cmath>
#include <cstdint>

#include "gur/exact/libm.hpp"

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

const char* to_string(LibmFunction f) noexcept {
  switch (f) {
    case LibmFunction::sin:
      return "sin";
    case LibmFunction::cos:
      return "cos";
    case LibmFunction::atan:
      return "atan";
    case LibmFunction::asin:
      return "asin";
    case LibmFunction::acos:
      return "acos";
    case LibmFunction::atan2:
      return "atan2";
    case LibmFunction::hypot:
      return "hypot";
  }
  return "unknown";
}

namespace {

constexpr mpfr_prec_t kPrec = 256;

struct Fr {
  mpfr_t v;
  Fr() { mpfr_init2(v, kPrec); }
  ~Fr() { mpfr_clear(v); }
  Fr(const Fr&) = delete;
  Fr& operator=(const Fr&) = delete;
};

}  // namespace

double libm_error_ulps(LibmFunction f, double x, double y) {
  double got = 0.0;
  Fr exact, a, b;
  mpfr_set_d(a.v, x, MPFR_RNDN);  // exact: 256 ≥ 53 bits
  mpfr_set_d(b.v, y, MPFR_RNDN);
  switch (f) {
    case LibmFunction::sin:
      got = std::sin(x);
      mpfr_sin(exact.v, a.v, MPFR_RNDN);
      break;
    case LibmFunction::cos:
      got = std::cos(x);
      mpfr_cos(exact.v, a.v, MPFR_RNDN);
      break;
    case LibmFunction::atan:
      got = std::atan(x);
      mpfr_atan(exact.v, a.v, MPFR_RNDN);
      break;
    case LibmFunction::asin:
      got = std::asin(x);
      mpfr_asin(exact.v, a.v, MPFR_RNDN);
      break;
    case LibmFunction::acos:
      got = std::acos(x);
      mpfr_acos(exact.v, a.v, MPFR_RNDN);
      break;
    case LibmFunction::atan2:
      // atan2(y, x): y is the first argument of the function, passed as `y`.
      got = std::atan2(y, x);
      mpfr_atan2(exact.v, b.v, a.v, MPFR_RNDN);
      break;
    case LibmFunction::hypot:
      got = std::hypot(x, y);
      mpfr_hypot(exact.v, a.v, b.v, MPFR_RNDN);
      break;
  }
  const bool got_nan = std::isnan(got);
  const bool exact_nan = mpfr_nan_p(exact.v) != 0;
  if (got_nan || exact_nan) return got_nan == exact_nan ? 0.0 : HUGE_VAL;
  // Overflow: when the exact value rounds to ±∞ in binary64 (hypot of two
  // huge numbers), the correctly rounded result is ±∞.
  const double rounded = mpfr_get_d(exact.v, MPFR_RNDN);
  if (std::isinf(rounded) || std::isinf(got)) return got == rounded ? 0.0 : HUGE_VAL;
  // ulp of the exact value in binary64.
  Fr ulp, err;
  if (mpfr_zero_p(exact.v)) {
    mpfr_set_ui_2exp(ulp.v, 1, -1074, MPFR_RNDN);
  } else {
    const long e = mpfr_get_exp(exact.v) - 1;  // 2^e ≤ |v| < 2^(e+1)
    mpfr_set_ui_2exp(ulp.v, 1, e - 52 < -1074 ? -1074 : e - 52, MPFR_RNDN);
  }
  // |got − exact| / ulp, plus the 256-bit rounding of `exact` (≤ 2^-256
  // relative, i.e. far below 2^-200 ulp), rounded up.
  mpfr_set_d(err.v, got, MPFR_RNDN);
  mpfr_sub(err.v, err.v, exact.v, MPFR_RNDN);  // relative 2^-256: inside the slack
  mpfr_abs(err.v, err.v, MPFR_RNDU);
  mpfr_div(err.v, err.v, ulp.v, MPFR_RNDU);
  Fr slack;
  mpfr_set_ui_2exp(slack.v, 1, -200, MPFR_RNDN);
  mpfr_add(err.v, err.v, slack.v, MPFR_RNDU);
  return mpfr_get_d(err.v, MPFR_RNDU);
}

double nearest_multiple_of_half_pi(std::uint64_t n, int scale_exponent) {
  Fr x;
  mpfr_const_pi(x.v, MPFR_RNDN);
  mpfr_div_2ui(x.v, x.v, 1, MPFR_RNDN);
  Fr m;
  static_assert(sizeof(unsigned long) >= sizeof(std::uint64_t));
  mpfr_set_ui(m.v, static_cast<unsigned long>(n), MPFR_RNDN);
  mpfr_mul_2si(m.v, m.v, scale_exponent, MPFR_RNDN);
  mpfr_mul(x.v, x.v, m.v, MPFR_RNDN);
  return mpfr_get_d(x.v, MPFR_RNDN);
}

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
