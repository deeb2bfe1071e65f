// gur::fast::reduce_two_pi against MPFR, and the certification of its table
// of 1/(2π) (docs/float-cspace.md, "Reduction of an input angle").
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "gur/exact/angle.hpp"
#include "gur/exact/libm.hpp"
#include "gur/exact/slice.hpp"
#include "gur/fast/angle.hpp"

namespace ex = gur::exact;
namespace fast = gur::fast;

namespace {

constexpr double kPiD = 3.141592653589793;
// reduction_error() rounds up past its own error with 2^−500.
constexpr double kMeasureSlack = 0x1p-499;

struct Worst {
  double ratio = 0.0;  // MPFR's distance / the stated err
  double phi = 0.0;
  int not_nearest = 0;  // results other than MPFR's nearest double
  int count = 0;
};

// Checks one φ: the distance (MPFR) within err, |r| ≤ π_d, and counts the
// results that are not the double nearest the exact value.
void check_one(double phi, Worst& w) {
  const fast::Bounded r = fast::reduce_two_pi(phi);
  const double d = ex::reduction_error(phi, r.value);
  INFO("phi = " << phi << " (" << std::hexfloat << phi << std::defaultfloat << "), r = " << r.value
                << ", err = " << r.err << ", MPFR distance = " << d);
  REQUIRE(std::isfinite(r.err));
  REQUIRE(std::fabs(r.value) <= kPiD);
  REQUIRE(d <= r.err + kMeasureSlack);
  if (r.err > 0.0 && d / r.err > w.ratio) {
    w.ratio = d / r.err;
    w.phi = phi;
  }
  // At ±π the two neighbours are the same angle; elsewhere the nearest.
  const double nearest = ex::reduce_two_pi(phi);
  if (r.value != nearest && !(std::fabs(r.value) == kPiD && std::fabs(nearest) == kPiD)) {
    ++w.not_nearest;
  }
  ++w.count;
}

void report(const char* what, const Worst& w) {
  INFO(what << ": " << w.count << " angles, worst distance/err " << w.ratio << " at "
            << std::hexfloat << w.phi << ", " << w.not_nearest << " not the nearest double");
  CHECK(w.ratio <= 1.0);
  CHECK(w.not_nearest == 0);
}

}  // namespace

TEST_CASE("reduce_two_pi: the committed table equals 1/(2π) from MPFR's π, word for word",
          "[angle][certified]") {
  const auto table = fast::detail::inv_two_pi_words();
  const std::vector<std::uint64_t> mpfr = ex::certified_inv_two_pi_words(table.size());
  REQUIRE(mpfr.size() == table.size());
  for (std::size_t j = 0; j < table.size(); ++j) {
    INFO("word " << j);
    CHECK(table[j] == mpfr[j]);
  }
  // Enough words for the largest exponent: the window of DBL_MAX (e = 971)
  // ends at bit 971 + 1 + 192 + 64 (the word read past it for the shift).
  CHECK(table.size() * 64 >= 971 + 1 + 192 + 64);
  const auto two_pi = fast::detail::two_pi_words();
  const std::array<std::uint64_t, 2> tp = ex::certified_two_pi_words();
  REQUIRE(two_pi.size() == 2);
  CHECK(two_pi[0] == tp[0]);
  CHECK(two_pi[1] == tp[1]);
}

TEST_CASE("reduce_two_pi: within its bound of MPFR at 1e10, 1e300, DBL_MAX and 2^1023", "[angle]") {
  Worst w;
  const double big = std::numeric_limits<double>::max();
  for (double phi : {1e10, -1e10, 1e300, -1e300, big, -big, 0x1p1023, 0x1.8p1023,
                     0x1.123456789abcdp1023, 1e22, 0x1p60, 3.1415926535897936, 4.0,
                     6.283185307179586, 6.283185307179587, -6.283185307179586, 1e5, 123456.789}) {
    check_one(phi, w);
  }
  report("extremes", w);
  // 1e10: the double 2π removed 1591549430 times would be 3.9·10⁻⁷ off.
  const double r = fast::reduce_two_pi(1e10).value;
  CHECK(std::fabs(r - std::remainder(1e10, 2.0 * kPiD)) > 3e-7);
  CHECK(r == ex::reduce_two_pi(1e10));
}

TEST_CASE("reduce_two_pi: tiny and moderate φ up to π_d are returned unchanged with err 0",
          "[angle]") {
  for (double phi : {0.0, -0.0, std::numeric_limits<double>::denorm_min(), 1e-300, 0.05, 1.0, 3.0,
                     kPiD, -kPiD, -1e-10}) {
    const fast::Bounded r = fast::reduce_two_pi(phi);
    CHECK(std::bit_cast<std::uint64_t>(r.value) == std::bit_cast<std::uint64_t>(phi));
    CHECK(r.err == 0.0);
    CHECK(ex::reduction_error(phi, r.value) <= kMeasureSlack);
  }
}

TEST_CASE("reduce_two_pi: within its bound of MPFR on random doubles of every exponent",
          "[angle][property]") {
  std::mt19937_64 g(20261221);
  Worst w;
  // Uniform bit patterns (every binade equally likely) and uniform in a few
  // ranges where angles are usually given.
  for (int i = 0; i < 20000; ++i) {
    const double d = std::bit_cast<double>(g());
    if (std::isfinite(d)) check_one(d, w);
  }
  for (int i = 0; i < 5000; ++i) {
    check_one(std::uniform_real_distribution<double>(-100.0, 100.0)(g), w);
    check_one(std::uniform_real_distribution<double>(-1e6, 1e6)(g), w);
  }
  report("random", w);
}

TEST_CASE("reduce_two_pi: within its bound of MPFR at the doubles nearest multiples of π/2",
          "[angle][hard]") {
  std::mt19937_64 g(20261222);
  Worst w;
  // The worst case of argument reduction for binary64 (Muller): within
  // 4.7·10⁻¹⁹ of a multiple of π/2.
  check_one(0x1.6ac5b262ca1ffp+849, w);
  check_one(-0x1.6ac5b262ca1ffp+849, w);
  for (std::uint64_t n = 1; n < 3000; ++n) {
    const double x = ex::nearest_multiple_of_half_pi(n);
    check_one(x, w);
    check_one(std::nextafter(x, 0.0), w);
    check_one(std::nextafter(x, 1e300), w);
  }
  for (int i = 0; i < 2000; ++i) {  // k around 2^50
    const std::uint64_t n = (std::uint64_t{1} << 50) + (g() >> 20);
    check_one(ex::nearest_multiple_of_half_pi(n), w);
    check_one(ex::nearest_multiple_of_half_pi(4 * (n >> 2)), w);  // multiples of 2π
  }
  for (int e = -40; e <= 960; e += 4) {  // 53-bit n·2^e over every exponent
    for (int i = 0; i < 6; ++i) {
      const std::uint64_t n = (g() >> 11) | (std::uint64_t{1} << 52);
      const double x = ex::nearest_multiple_of_half_pi(n, e);
      if (std::isfinite(x)) check_one(x, w);
    }
  }
  report("near multiples of pi/2", w);
}

TEST_CASE("HalfAngle::near: at 1e10 and 1e300 the exact slice's angle is the float reduction's",
          "[angle][slice]") {
  for (double phi : {1e10, -1e10, 1e300, -1e300, 7.5, 1e6}) {
    const double tol = 1e-12;
    const ex::HalfAngle t = ex::HalfAngle::near(phi, tol);
    const fast::Bounded r = fast::reduce_two_pi(phi);
    INFO("phi = " << phi << ", t = " << t.str() << ", 2 atan t = " << t.phi()
                  << ", r = " << r.value);
    REQUIRE(!t.infinite);
    // |t − tan(r/2)| ≤ tol·max(1, |t|) and dφ/dt = 2/(1 + t²) ≤ 2.
    CHECK(std::fabs(t.phi() - r.value) <= 4.0 * tol);
    CHECK(ex::reduction_error(phi, t.phi()) <= 4.0 * tol);
  }
}
