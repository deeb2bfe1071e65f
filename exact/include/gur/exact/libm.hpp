// The accuracy of the C library's math functions against MPFR: the
// assumption of gur/fast/bounds.hpp (sin, cos, atan2, atan, asin, acos and
// hypot within kLibmUlps = 2 units in the last place) is checked by the exact
// test suite with these functions.
#pragma once

#include <cstdint>

namespace gur::exact {
inline namespace GUR_EXACT_ONLINE {

enum class LibmFunction : std::uint8_t { sin, cos, atan, asin, acos, atan2, hypot };
const char* to_string(LibmFunction f) noexcept;

/// The error of the libm result f(x) (f(y, x) for atan2, f(x, y) for hypot)
/// in units of the last place of the exact value: |libm − exact| / ulp(exact),
/// with ulp(v) = 2^(e − 52) for 2^e ≤ |v| < 2^(e+1) and 2⁻¹⁰⁷⁴ below the
/// normal range. The exact value is MPFR's at 256 bits (its own error, below
/// 2⁻²⁵⁰ relative, is added to the result, which is rounded up). For
/// arguments outside the function's domain both results must be NaN; then
/// 0 is returned, and +∞ when only one of them is. When the exact value
/// rounds to ±∞ (overflow), libm must return that infinity (0), else +∞.
///
/// Also: the double nearest n·π/2 for an integer n ≥ 1 (n < 2⁶⁴), by MPFR:
/// the arguments where sin or cos is tiny and argument reduction is hardest.
double nearest_multiple_of_half_pi(std::uint64_t n, int scale_exponent = 0);
double libm_error_ulps(LibmFunction f, double x, double y = 0.0);

}  // namespace GUR_EXACT_ONLINE
}  // namespace gur::exact
