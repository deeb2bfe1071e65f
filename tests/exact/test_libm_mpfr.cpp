// The libm assumption of gur/fast/bounds.hpp, checked against MPFR: sin, cos,
// atan, asin, acos, atan2 and hypot within kLibmUlps (2) units in the last
// place, on seeded random and on extreme arguments.
//
// Range. The float path accepts magnitudes up to 2⁵⁰⁰ (cspace.hpp's
// kMaxMagnitude, uncertainty.hpp's kObservationMaxMagnitude), φ included, so
// the assumption is checked for every |x| ≤ 2⁵⁰⁰, including the doubles
// nearest to multiples of π/2 (where sin or cos is tiny and argument
// reduction is hardest). Beyond that range it does not hold on every libm:
// glibc 2.36's cos is 7.95 ulp off at x = 0x1.6ac5b262ca1ffp+849 =
// 6381956970095103·2⁷⁹⁷, the worst case of argument reduction for binary64
// (|cos x| ≈ 4.7·10⁻¹⁹); the last test reports it without failing.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "gur/exact/libm.hpp"
#include "gur/fast/bounds.hpp"

namespace ex = gur::exact;

namespace {

constexpr double kAccepted = 0x1p500;  // the float path's magnitude limit

// A finite double with a uniformly random bit pattern (every binade equally
// likely), within the accepted range.
double random_bits(std::mt19937_64& g) {
  for (;;) {
    const double d = std::bit_cast<double>(g());
    if (std::isfinite(d) && std::fabs(d) <= kAccepted) return d;
  }
}

double uniform(std::mt19937_64& g, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(g);
}

struct Worst {
  double ulps = 0.0;
  double x = 0.0;
  double y = 0.0;
};

Worst worst(ex::LibmFunction f, const std::vector<std::pair<double, double>>& args) {
  Worst w;
  for (const auto& [x, y] : args) {
    const double e = ex::libm_error_ulps(f, x, y);
    if (e > w.ulps) w = {e, x, y};
  }
  return w;
}

std::vector<double> extremes() {
  std::vector<double> v{0.0,
                        -0.0,
                        std::numeric_limits<double>::denorm_min(),
                        std::numeric_limits<double>::min(),
                        1.0,
                        std::nextafter(1.0, 0.0),
                        std::nextafter(1.0, 2.0),
                        0x1p-26,
                        0x1p-500,
                        kAccepted,
                        3.141592653589793,
                        1.5707963267948966,
                        6.283185307179586,
                        1e22};
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) v.push_back(-v[i]);
  return v;
}

// The doubles nearest n·π/2 over the accepted range of magnitudes.
std::vector<double> near_multiples_of_half_pi(std::mt19937_64& g) {
  std::vector<double> v;
  for (std::uint64_t n = 1; n < 2000; ++n) v.push_back(ex::nearest_multiple_of_half_pi(n));
  for (int e = -60; e <= 440; e += 2) {
    for (int i = 0; i < 8; ++i) {
      const std::uint64_t n = (g() >> 11) | (std::uint64_t{1} << 52);  // 53-bit odd-ish integers
      v.push_back(ex::nearest_multiple_of_half_pi(n, e));
    }
  }
  return v;
}

void check(ex::LibmFunction f, const std::vector<std::pair<double, double>>& args) {
  const Worst w = worst(f, args);
  INFO(ex::to_string(f) << ": worst " << w.ulps << " ulp at x = " << w.x << ", y = " << w.y);
  CHECK(w.ulps <= gur::fast::kLibmUlps);
}

}  // namespace

TEST_CASE("libm: one-argument functions within kLibmUlps of MPFR") {
  std::mt19937_64 g(20260101);
  const std::vector<double> zeros = near_multiples_of_half_pi(g);
  for (ex::LibmFunction f : {ex::LibmFunction::sin, ex::LibmFunction::cos, ex::LibmFunction::atan,
                             ex::LibmFunction::asin, ex::LibmFunction::acos}) {
    std::vector<std::pair<double, double>> args;
    for (double x : extremes()) args.push_back({x, 0.0});
    for (int i = 0; i < 4000; ++i) args.push_back({random_bits(g), 0.0});
    const bool inverse_trig = f == ex::LibmFunction::asin || f == ex::LibmFunction::acos;
    for (int i = 0; i < 4000; ++i) {
      args.push_back({inverse_trig ? uniform(g, -1.0, 1.0) : uniform(g, -10.0, 10.0), 0.0});
    }
    if (f == ex::LibmFunction::sin || f == ex::LibmFunction::cos) {
      for (double x : zeros) {
        args.push_back({x, 0.0});
        args.push_back({std::nextafter(x, 0.0), 0.0});
        args.push_back({-x, 0.0});
      }
    }
    // A few ulps from ±1 (asin, acos), and tiny arguments down to subnormals.
    double x = 1.0;
    for (int i = 0; i < 64; ++i) {
      x = std::nextafter(x, 0.0);
      args.push_back({x, 0.0});
      args.push_back({-x, 0.0});
    }
    for (int e = -1074; e < 0; e += 7) args.push_back({std::ldexp(1.2345, e), 0.0});
    check(f, args);
  }
}

TEST_CASE("libm: atan2 and hypot within kLibmUlps of MPFR") {
  std::mt19937_64 g(20260102);
  for (ex::LibmFunction f : {ex::LibmFunction::atan2, ex::LibmFunction::hypot}) {
    std::vector<std::pair<double, double>> args;
    std::vector<double> ext = extremes();
    ext.push_back(std::numeric_limits<double>::max());  // hypot overflows: ∞ is right
    ext.push_back(-std::numeric_limits<double>::max());
    for (double a : ext) {
      for (double b : ext) args.push_back({a, b});
    }
    for (int i = 0; i < 4000; ++i) args.push_back({random_bits(g), random_bits(g)});
    for (int i = 0; i < 4000; ++i) args.push_back({uniform(g, -10, 10), uniform(g, -10, 10)});
    // Nearly equal magnitudes of opposite signs, and ratios near 2^±60.
    for (int i = 0; i < 500; ++i) {
      const double a = uniform(g, 0.5, 2.0);
      args.push_back({a, -std::nextafter(a, 3.0)});
      args.push_back({a, a * 0x1p-60});
      args.push_back({-a * 0x1p60, a});
    }
    check(f, args);
  }
}

TEST_CASE("libm: the measure itself, on exactly known values") {
  CHECK(ex::libm_error_ulps(ex::LibmFunction::sin, 0.0) <= 1e-50);
  CHECK(ex::libm_error_ulps(ex::LibmFunction::atan2, -1.0, 0.0) <= 0.5);  // atan2(0, −1) = π
  CHECK(ex::libm_error_ulps(ex::LibmFunction::hypot, 3.0, 4.0) <= 1e-50);
  CHECK(ex::libm_error_ulps(ex::LibmFunction::asin, 2.0) == 0.0);  // NaN from both
  // The double nearest π/2 is 0x1.921fb54442d18p+0.
  CHECK(ex::nearest_multiple_of_half_pi(1) == 0x1.921fb54442d18p+0);
}

TEST_CASE("libm: beyond the accepted range, at the worst case of argument reduction") {
  const double x = 0x1.6ac5b262ca1ffp+849;
  const double e = ex::libm_error_ulps(ex::LibmFunction::cos, x);
  WARN("cos at 6381956970095103*2^797 (outside the float path's accepted range): " << e << " ulp");
  CHECK(std::isfinite(e));
  CHECK(x > kAccepted);
}
