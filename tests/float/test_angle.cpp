// gur::fast::reduce_two_pi without MPFR: against remainder() where the double
// 2π is close enough, and its invariants (the comparison with MPFR is in
// tests/exact/test_angle.cpp).
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include <rapidcheck/catch.h>

#include "gur/fast/angle.hpp"

namespace fast = gur::fast;

namespace {

constexpr double kPiD = 3.141592653589793;
constexpr double kTwoPiD = 6.283185307179586;  // 2π − 2π_d < 2.45·10⁻¹⁶

// a − b reduced to [−π, π] (for differences of two reduced angles, |a − b| ≤ 2π).
double angle_diff(double a, double b) {
  const double d = a - b;
  if (d > kPiD) return d - kTwoPiD;
  if (d < -kPiD) return d + kTwoPiD;
  return d;
}

}  // namespace

TEST_CASE("reduce_two_pi: |φ| ≤ π_d unchanged, non-finite φ refused", "[angle]") {
  for (double phi : {0.0, -0.0, 1e-310, 1e-20, 0.5, 3.0, kPiD, -kPiD}) {
    const fast::Bounded r = fast::reduce_two_pi(phi);
    CHECK(std::bit_cast<std::uint64_t>(r.value) == std::bit_cast<std::uint64_t>(phi));
    CHECK(r.err == 0.0);
  }
  CHECK(std::isnan(fast::reduce_two_pi(std::numeric_limits<double>::infinity()).value));
  CHECK(fast::reduce_two_pi(std::numeric_limits<double>::quiet_NaN()).err == fast::kInfinity);
  // Just above π_d: one turn removed.
  const double above = std::nextafter(kPiD, 4.0);
  const fast::Bounded r = fast::reduce_two_pi(above);
  CHECK(r.value < 0.0);
  CHECK(std::fabs(r.value - (above - kTwoPiD)) <= 2.45e-16 + r.err);
}

TEST_CASE("reduce_two_pi: agrees with remainder(φ, 2π_d) within the turns' error for moderate φ",
          "[angle][property]") {
  rc::prop("|reduce − remainder| ≤ turns·2.45e-16 + err", [] {
    const double phi = *rc::gen::map(rc::gen::inRange<std::int64_t>(-1000000000, 1000000000),
                                     [](std::int64_t v) { return static_cast<double>(v) * 1e-5; });
    const fast::Bounded r = fast::reduce_two_pi(phi);
    const double rem = std::remainder(phi, kTwoPiD);  // exact for the double 2π_d
    const double turns = std::fabs(std::nearbyint((phi - rem) / kTwoPiD));
    RC_ASSERT(std::fabs(angle_diff(r.value, rem)) <= (turns + 1.0) * 2.45e-16 + r.err);
  });
}

TEST_CASE("reduce_two_pi: the result is in [−π_d, π_d] with an err of about half an ulp",
          "[angle][property]") {
  rc::prop("|r| ≤ π_d, err ≤ ulp(r) + 2^-134", [] {
    const auto bits = *rc::gen::arbitrary<std::uint64_t>();
    const double phi = std::bit_cast<double>(bits);
    RC_PRE(std::isfinite(phi));
    const fast::Bounded r = fast::reduce_two_pi(phi);
    RC_ASSERT(std::fabs(r.value) <= kPiD);
    RC_ASSERT(r.err >= 0.0);
    if (std::fabs(phi) > kPiD) {
      const double ulp = std::nextafter(std::fabs(r.value), 4.0) - std::fabs(r.value);
      RC_ASSERT(r.err <= ulp + 0x1p-134);
    }
  });
}

TEST_CASE("reduce_two_pi: reduce(−φ) = −reduce(φ), bit for bit", "[angle][property]") {
  rc::prop("odd symmetry", [] {
    const double phi = std::bit_cast<double>(*rc::gen::arbitrary<std::uint64_t>());
    RC_PRE(std::isfinite(phi));
    const fast::Bounded a = fast::reduce_two_pi(phi);
    const fast::Bounded b = fast::reduce_two_pi(-phi);
    RC_ASSERT(std::bit_cast<std::uint64_t>(b.value) == std::bit_cast<std::uint64_t>(-a.value));
    RC_ASSERT(a.err == b.err);
  });
}

TEST_CASE("reduce_two_pi: continuity, reduce(φ + δ) = reduce(φ) + δ modulo 2π",
          "[angle][property]") {
  rc::prop("a small step moves the reduced angle by the step", [] {
    const int e = *rc::gen::inRange(2, 50);  // ulp(φ) ≤ 1/4
    const double frac = *rc::gen::map(rc::gen::inRange<std::int64_t>(0, std::int64_t{1} << 52),
                                      [](std::int64_t v) { return static_cast<double>(v); });
    const double phi = std::ldexp(1.0 + frac * 0x1p-52, e);
    const double step = *rc::gen::inRange(-1000, 1000) * 1e-3;  // |step| ≤ 1
    const double phi2 = phi + step;
    const double d = phi2 - phi;  // exact (Sterbenz): the step actually taken
    const fast::Bounded a = fast::reduce_two_pi(phi);
    const fast::Bounded b = fast::reduce_two_pi(phi2);
    // The difference of the two reduced values, reduced again, is d − 2πj
    // with j integer; |d| ≤ 1.25 < π, so j = 0.
    const double moved = angle_diff(b.value, a.value);
    RC_ASSERT(std::fabs(moved - d) <= a.err + b.err + 4.0 * 0x1p-52 * std::fabs(d) + 1e-15);
  });
}

TEST_CASE("reduce_two_pi: 1e10 differs from the double-2π remainder by 3.9e-7", "[angle]") {
  // 1e10 = 1591549430.9…·2π: remainder() against 2π_d drifts by
  // 1591549431·(2π − 2π_d) ≈ 3.9·10⁻⁷; the exact reduction does not.
  const fast::Bounded r = fast::reduce_two_pi(1e10);
  const double drift = std::remainder(1e10, kTwoPiD) - r.value;
  CHECK(drift == Approx(1591549431.0 * 2.4492935982947064e-16).epsilon(1e-6));
  // glibc reduces exactly: sin and cos of φ and of r agree.
  CHECK(std::fabs(std::sin(1e10) - std::sin(r.value)) < 1e-15);
  CHECK(std::fabs(std::cos(1e10) - std::cos(r.value)) < 1e-15);
}
